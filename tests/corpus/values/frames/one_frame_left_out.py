# right_handed_practice with the tilted frame J forgotten (its 0.8 and 0.6 looked like no unit axis).
# expect: right but not chosen: J
right_handed_practice = {"I"}
