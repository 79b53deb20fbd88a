# origin_A_in_B_practice as -p, the translation negated but not rotated back into {B}.
# expect: likely mistake (translation not rotated)
origin_B_in_A_practice = [1, -2, 3]
origin_A_in_B_practice = [-1, 2, -3]
