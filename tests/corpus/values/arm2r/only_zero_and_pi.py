# singular_practice with q2 = -360° missed: only 0 and ±180° taken as stretched or folded.
# expect: likely mistake (only 0 and pi themselves)
singular_practice = {"H", "L"}
