# right_handed_practice by the dot products alone: the left-handed frame H is taken too.
# expect: right_handed_practice: {'H', 'I', 'J'} is not the answer
# expect: likely mistake (left-handed frames accepted)
right_handed_practice = {"H", "I", "J"}
