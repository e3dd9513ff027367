"""pytest configuration of the tests: their markers.

The hypothesis profiles are set where hypothesis is used, in
``tests/test_properties.py``: this file is read by every pytest process
(the browser and JupyterLab tests' too), which then need not import
hypothesis.
"""

from __future__ import annotations


def pytest_configure(config):
    config.addinivalue_line("markers", "property: a property-based test (hypothesis, or a seeded Node fuzz); "
                                       "./run fuzz runs these in the long profile")
    config.addinivalue_line("markers", "wheel: builds the package's wheel, installs it in a new environment outside "
                                       "the repository and runs its command (tests/test_wheel.py, about 9 s of CPU)")
