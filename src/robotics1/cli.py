"""The ``robotics1`` command: ``robotics1 solve ...``, ``robotics1 variant ...`` and ``robotics1 student ...``.

``./run solve``, ``./run variant`` and ``./run student`` call it (``python -m robotics1``); an
installed wheel has it as the console command ``robotics1``.

"""

from __future__ import annotations

SOLVE_HELP = """Solve any data: ``./run solve EXERCISE key=value ... [--json]``
(or ``robotics1 solve ...``).

Prints every answer of one exercise of the midterm of 22 November 2024 for
the data given, as text (``--decimals``, default 4) or, with ``--json``, as
one JSON object at full precision. Values are numbers or expressions
(``pi/6``, ``-3*pi/4``, ``7.1e-4``, ``sqrt(2)/2``); ``axis`` is three of
them separated by commas. ``--exam`` takes the exam's own data (from
the package's exam/data/midterm-2024-11-22.toml) for every key not given; for ``ex5``
name the target too (``--exam r_d1``).

Keys (each exercise's specification, robotics1.exam.exN):
{keys}

Bad data (a missing or unknown key, a workspace rectangle narrower than 2L,
a zero axis, a negative radius, ...) print a one-line error naming the datum
and exit with code 2.

Examples:
  ./run solve ex1 alpha=pi/2 beta=pi/4 gamma=-pi/4 axis=0,-sqrt(2)/2,sqrt(2)/2 theta=pi/6
  ./run solve ex5 L=1.5 p_x=2 p_y=2 p_z=4 alpha=-pi/4 --json
  ./run solve ex4 --exam pulse_rate=250
"""

USAGE = """usage: robotics1 solve EXERCISE key=value ... [--json] [--decimals N] [--exam [TARGET]]
       robotics1 variant --seed N [--out DIR] | --practice DIR
       robotics1 student [--out DIR] [--book DIR]

  solve    every answer of one exercise for other data (robotics1 solve --help)
  variant  a seeded practice variant, checked (robotics1 variant --help)
  student  the student notebooks of the chapters and Practice sets (robotics1 student --help)"""


import json
import os
import sys

from robotics1 import exam


def solve_help() -> str:
    """``robotics1 solve --help``: the usage, and each exercise's keys with what they are,
    their units and assumptions, from the specifications."""
    keys = "\n".join(spec.help() for spec in exam.EXERCISES.values())
    return SOLVE_HELP.strip().replace("{keys}", keys)


def solve_main(argv: list[str]) -> int:
    """``robotics1 solve``: print every answer of one exercise (exit code 0), or a
    one-line error naming the datum (exit code 2)."""
    if not argv or argv[0] in ("-h", "--help"):
        print(solve_help())
        return 0 if argv else 2
    exercise, rest = argv[0], argv[1:]
    as_json, decimals, use_exam, target, data = False, 4, False, None, {}
    try:
        k = 0
        while k < len(rest):
            arg = rest[k]
            if arg == "--json":
                as_json = True
            elif arg == "--decimals":
                k += 1
                decimals = int(rest[k]) if k < len(rest) and rest[k].isascii() and rest[k].isdigit() else None
                if decimals is None or not 0 <= decimals <= 15:
                    raise exam.DataError("--decimals: expected a whole number 0..15.")
            elif arg == "--exam":
                use_exam = True
                if exercise == "ex5" and k + 1 < len(rest) and "=" not in rest[k + 1] \
                        and not rest[k + 1].startswith("--"):
                    k += 1
                    target = rest[k]
            elif "=" in arg and not arg.startswith("-"):
                key, _, value = arg.partition("=")
                if key in data:
                    raise exam.DataError(f"{key if key.isidentifier() else repr(key)}: given twice.")
                data[key] = value
            else:
                raise exam.DataError(f"{arg}: expected key=value, --json, --decimals N or --exam "
                                     f"(see ./run solve --help).")
            k += 1
        if exercise not in exam.KEYS:
            raise exam.DataError(f"exercise: expected one of {', '.join(exam.KEYS)}, got {exercise!r}.")
        if use_exam:
            given = data
            defaults = exam.exam_data(exercise, target or ("r_d1" if exercise == "ex5" else None))
            if exercise == "ex5" and target is not None and target not in exam.load_data()["ex5"]["targets"]:
                raise exam.DataError(f"--exam: expected a target r_d1 ... r_d4, got {target!r}.")
            data = {**defaults, **given}
        answers = exam.solve(exercise, data)
    except (exam.DataError, KeyError) as err:
        message = err.args[0] if isinstance(err, exam.DataError) else f"--exam: unknown target {err}."
        print(_one_line(f"./run solve {exercise}: {message}"), file=sys.stderr)
        return 2
    except ValueError as err:   # the package's own check of the data (named in its message)
        print(_one_line(f"./run solve {exercise}: {err}"), file=sys.stderr)
        return 2
    if as_json:
        print(json.dumps(answers))
    else:
        print(exam.format_text(exercise, answers, decimals))
    return 0


def _one_line(text: str) -> str:
    """An error as one line: a line break or other control character typed in
    an argument (``$'ex\\n1'``) is shown escaped."""
    return "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)


def main(argv: list[str]) -> int:
    """``robotics1 COMMAND ...``: the command's exit code (2 for an unknown command)."""
    if not argv or argv[0] in ("-h", "--help"):
        print(USAGE)
        return 0 if argv else 2
    command, rest = argv[0], argv[1:]
    if command == "solve":
        return solve_main(rest)
    if command == "variant":
        from . import variants   # matplotlib and scipy: only for this command

        return variants.main(rest, prog="robotics1 variant")
    if command == "student":
        from . import student

        return student.main(rest, prog="robotics1 student")
    print(_one_line(f"robotics1: unknown command {command!r} (expected solve, variant or student)."),
          file=sys.stderr)
    print(USAGE, file=sys.stderr)
    return 2


def run(argv: list[str]) -> int:
    """``main``, quiet when the reader closes the pipe (``./run solve ... | head``)."""
    try:
        code = main(argv)
        sys.stdout.flush()
    except BrokenPipeError:
        # the reader stopped reading: nothing is wrong with the data, so no
        # traceback; stdout goes to /dev/null so that the flush at exit does
        # not raise again, and the exit code is a success's
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        code = 0
    return code


def run_main() -> None:
    """The console command ``robotics1`` (``[project.scripts]``)."""
    sys.exit(run(sys.argv[1:]))
