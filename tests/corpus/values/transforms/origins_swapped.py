# the two origins swapped: B's origin taken from the inverse.
# expect: likely mistake (inverse taken)
origin_B_in_A_practice = [-1, -3, -2]
origin_A_in_B_practice = [-1, -3, -2]
