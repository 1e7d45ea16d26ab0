"""Settings shared by the whole suite."""

from hypothesis import settings

# Property tests assert behaviour, not speed (speed is measured by bench/): no per-example
# deadline. The first example of a test can include numba's compile of a kernel on a cold
# cache: 1386 ms for cbf.barriers.input_box on a fresh clone (2026-12-19), which the default
# 200 ms deadline reported as a failure of test_input_box_is_never_empty_and_respects_rates.
settings.register_profile("suite", deadline=None)
settings.load_profile("suite")
