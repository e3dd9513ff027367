"""pytest configuration of the tests: the hypothesis profiles.

``ci`` (the default, what ``./run test`` runs): derandomized, so every run
tries the same examples, and bounded, so the property tests stay within the
test-speed targets. ``fuzz`` (``./run fuzz``, or ``HYPOTHESIS_PROFILE=fuzz``):
random and long, to look for new failures; a failure it finds becomes an
ordinary regression test (``tests/test_properties.py`` lists them).
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, settings

#: Examples per property in the fixed profile: enough for every strategy's
#: edge values (zero, tiny, huge, one ulp either side of a boundary) to come
#: up, few enough for the fixed profile to add a few seconds to ./run test.
CI_EXAMPLES = 25

#: Examples per property in the long profile (HYPOTHESIS_EXAMPLES=N sets another number).
FUZZ_EXAMPLES = int(os.environ.get("HYPOTHESIS_EXAMPLES", "2000"))

settings.register_profile("ci", derandomize=True, max_examples=CI_EXAMPLES, deadline=None, print_blob=True,
                          database=None, suppress_health_check=[HealthCheck.too_slow])
settings.register_profile("fuzz", max_examples=FUZZ_EXAMPLES, deadline=None, print_blob=True, database=None,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_configure(config):
    config.addinivalue_line("markers", "property: a property-based test (hypothesis, or a seeded Node fuzz); "
                                       "./run fuzz runs these in the long profile")
    config.addinivalue_line("markers", "wheel: builds the package's wheel, installs it in a new environment outside "
                                       "the repository and runs its command (tests/test_wheel.py, about 9 s of CPU)")
