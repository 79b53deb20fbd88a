# ik_solutions_practice counting the target on the outer circle twice (both elbows).
# expect: likely mistake (boundary counted as two)
ik_solutions_practice = [2, 2, 0]
