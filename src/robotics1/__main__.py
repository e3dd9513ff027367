"""``python -m robotics1 solve ...`` / ``python -m robotics1 variant ...``: the
``robotics1`` command (:mod:`robotics1.cli`), as ``./run solve`` and ``./run variant`` call it."""

from robotics1.cli import run_main

run_main()
