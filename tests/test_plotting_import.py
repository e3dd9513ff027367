"""Importing robotics1.plotting has no side effects (issue 19): no IPython hook, no backend chosen.

The figure-legibility metadata (robotics1.plotting.pngmeta) is switched on by
the tool that stores the outputs (tools/refresh.py, in each kernel), never by
an import.
"""

import subprocess
import sys
import textwrap

PROBE = textwrap.dedent("""
    import json, pkgutil, importlib
    from IPython.core.interactiveshell import InteractiveShell
    import matplotlib, matplotlib.text
    shell = InteractiveShell.instance()
    png = shell.display_formatter.formatters["image/png"]
    def state():
        return {
            "printers": sorted(map(repr, png.type_printers)),
            "deferred": sorted(map(repr, png.deferred_printers)),
            "png_enabled": png.enabled,
            "callbacks": {e: [getattr(c, "__name__", repr(c)) for c in cs]
                          for e, cs in shell.events.callbacks.items()},
            "backend": matplotlib.rcParams._get_backend_or_none(),
            "text_draw": matplotlib.text.Text.draw.__qualname__,
        }
    before = state()
    import robotics1.plotting
    names = [m.name for m in pkgutil.iter_modules(robotics1.plotting.__path__)]
    for name in names:
        importlib.import_module("robotics1.plotting." + name)
    print(json.dumps({"before": before, "after": state(), "modules": names}))
""")


def test_importing_plotting_registers_nothing():
    import json
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True,
                         env={"MPLBACKEND": "", "PATH": "/usr/bin:/bin"})
    seen = json.loads(out.stdout)
    assert "pngmeta" in seen["modules"] and "frames" in seen["modules"]
    assert seen["after"] == seen["before"]
    assert seen["after"]["backend"] is None          # no backend resolved by the import
    assert not any("robotics1" in c for cs in seen["after"]["callbacks"].values() for c in cs)
