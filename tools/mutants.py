"""./run mutants [MODULE...]: mutation testing of the numeric modules and the models.

A report, not part of ./run test or CI. It runs mutmut (pinned in requirements.txt;
its configuration is [tool.mutmut] in pyproject.toml) on the mutants of each
module named (default: all of MODULES, in that order), then prints, per module and in all, how many mutants the tests killed
and lists every survivor by name (``mutmut show NAME`` prints its diff). The
score is killed / (killed + survived + no tests); a timeout counts as killed
(the mutant made the tests hang), a mutant not yet checked is counted apart.

Mutation runs are CPU heavy: one worker by default; MUTANT_JOBS=N for more.
Results accumulate in mutants/ (gitignored): a second run only checks what
changed or was not checked (mutmut itself re-runs whatever it is given by
name, so only the unchecked names are given); ``--recheck`` checks the
survivors again (after new tests); ``--report`` prints the report of what has been checked,
without running anything.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
MODULES = ["transmission", "_backend", "validation", "results", "checks", "printing",
           "models.gear_train", "models.rolling_cylinder", "models.ppr_robot", "transforms",
           "models.rppr_robot", "dh", "rotations", "workspace", "exam.grading", "exam.prng"]

# mutmut's exit codes (mutmut/stats.py), grouped for the score. -9 (SIGKILL),
# which mutmut files as "segfault", counts as killed: mutmut's hard CPU limit
# sends it one second after SIGXCPU to tests that still run (a mutant that made
# them hang, as _lower_left_staircase's loop mutants do); the kernel's
# out-of-memory killer sends it too. Either way the mutant broke the tests.
KILLED = {1, 3, 36, 24, -24, 152, 255, -9}
SURVIVED = {0}
NO_TESTS = {5, 33}


def meta_file(module: str) -> Path:
    return ROOT / "mutants" / "src" / "robotics1" / (module.replace(".", "/") + ".py.meta")


def statuses(module: str) -> dict:
    path = meta_file(module)
    if not path.exists():
        return {}
    return json.loads(path.read_text())["exit_code_by_key"]


def kind(code) -> str:
    if code is None:
        return "not checked"
    if code in KILLED:
        return "killed"
    if code in SURVIVED:
        return "survived"
    if code in NO_TESTS:
        return "no tests"
    return "other"


def recheck(module: str) -> int:
    """Mark the module's surviving mutants unchecked, so that the next run
    checks them again against the current tests; returns how many."""
    path = meta_file(module)
    if not path.exists():
        return 0
    meta = json.loads(path.read_text())
    codes = meta["exit_code_by_key"]
    again = [k for k, c in codes.items() if kind(c) in ("survived", "no tests", "other")]
    for k in again:
        codes[k] = None
    path.write_text(json.dumps(meta, indent=4))
    return len(again)


def unchecked(module: str) -> list:
    """The names of the module's mutants that have no result yet."""
    return sorted(k for k, c in statuses(module).items() if c is None)


def run_unchecked(module: str, mutmut: str, jobs: str, rounds: int = 3) -> None:
    """Have mutmut check the module's mutants that have no result yet.

    mutmut re-runs every mutant it is given by name or pattern, whatever its
    result, so a pattern is given only on a module's first run (no results
    yet); afterwards the unchecked names. A run first regenerates the mutants
    of functions whose source changed (their results are reset, and their
    names can be new), so the unchecked names are read again after each run,
    up to ``rounds`` runs."""
    if not meta_file(module).exists():
        subprocess.run([mutmut, "run", "--max-children", jobs, f"robotics1.{module}.*"], cwd=ROOT,
                       stdout=sys.stderr, check=False)
    for _ in range(rounds):
        names = unchecked(module)
        if not names:
            return
        subprocess.run([mutmut, "run", "--max-children", jobs, *names], cwd=ROOT, stdout=sys.stderr,
                       check=False)


def main(argv: list[str]) -> int:
    again = "--recheck" in argv
    report_only = "--report" in argv
    argv = [a for a in argv if a not in ("--recheck", "--report")]
    modules = argv or MODULES
    unknown = [m for m in modules if m not in MODULES]
    if unknown:
        print(f"Expected modules among {', '.join(MODULES)}, got {', '.join(unknown)}.", file=sys.stderr)
        return 2
    if again:
        print(f"[mutants] re-checking {sum(recheck(m) for m in modules)} survivors", file=sys.stderr)
    jobs = os.environ.get("MUTANT_JOBS", "1")
    mutmut = str(Path(sys.executable).parent / "mutmut")
    # one mutmut run per module (mutmut's run over many modules at once
    # stopped in its clean test run here), its progress on stderr
    for module in [] if report_only else modules:
        print(f"[mutants] {module} ({jobs} worker(s))", file=sys.stderr, flush=True)
        run_unchecked(module, mutmut, jobs)
    total, survivors = Counter(), []
    print(f"\n{'module':28s} {'mutants':>8s} {'killed':>7s} {'survived':>9s} {'no tests':>9s} "
          f"{'unchecked':>9s} {'score':>7s}")
    for module in MODULES:
        codes = statuses(module)
        if not codes:
            continue
        counts = Counter(kind(c) for c in codes.values())
        total.update(counts)
        survivors += sorted(k for k, c in codes.items() if kind(c) in ("survived", "no tests", "other"))
        judged = counts["killed"] + counts["survived"] + counts["no tests"] + counts["other"]
        score = f"{100 * counts['killed'] / judged:.1f}%" if judged else "-"
        print(f"{module:28s} {len(codes):8d} {counts['killed']:7d} {counts['survived']:9d} "
              f"{counts['no tests']:9d} {counts['not checked']:9d} {score:>7s}")
    judged = total["killed"] + total["survived"] + total["no tests"] + total["other"]
    if judged:
        print(f"{'all':28s} {sum(total.values()):8d} {total['killed']:7d} {total['survived']:9d} "
              f"{total['no tests']:9d} {total['not checked']:9d} {100 * total['killed'] / judged:6.1f}%")
    print(f"\nsurvivors ({len(survivors)}; `.venv/bin/mutmut show NAME` prints the diff):")
    for name in survivors:
        print(f"  {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
