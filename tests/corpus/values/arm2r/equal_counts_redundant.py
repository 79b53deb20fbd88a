# redundant_practice with "at least as many DoF as the task" for "more".
# expect: likely mistake (equal counts called redundant)
redundant_practice = {"G", "I", "J"}
