# mobility_practice with the planar formula (3 per body) used for the spatial 3-RPS too.
# expect: likely mistake (planar m for a spatial mechanism)
mobility_practice = [3 * (6 - 1 - 7) + 7, 3 * (8 - 1 - 9) + 3 * (1 + 1 + 3)]
