# tricycle_trace_practice giving where the front wheel ends, not the middle of the rear axle.
# expect: likely mistake (front wheel tracked)
tricycle_trace_practice = [0.0839, 0.9093, 2.0]
