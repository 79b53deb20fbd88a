# holonomic_practice with only the constraints written on positions: the integrable rates left out.
# expect: likely mistake (every velocity constraint non-holonomic)
holonomic_practice = {"G"}
