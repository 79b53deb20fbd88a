"""Shared pytest configuration: one hypothesis profile for the whole suite.

``derandomize=True`` makes every property test draw the same examples on every run (a fixed seed),
and ``deadline=None`` keeps a slow first call (imports, BLAS warm-up) from failing a test. Tests
that need fewer or more examples say so with their own ``@settings(max_examples=...)``.
"""

from hypothesis import HealthCheck, settings

settings.register_profile("kinematics", deadline=None, derandomize=True, max_examples=50,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("kinematics")
