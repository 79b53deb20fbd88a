# circle_wheels_practice with the whole axle d where each wheel is d/2 from the centre.
# expect: likely mistake (whole axle for each wheel)
r, d, v, R = 0.0205, 0.052, 0.1, 0.2
omega = v / R
circle_wheels_practice = ((v - omega * d) / r, (v + omega * d) / r)
