"""Typed answers for the answer keys' tests (tests/test_grading.py, the Node agreement test and
the Practice pages' browser test): every right alternative of a group filled in several ways, and
every near miss, from the key itself."""

from __future__ import annotations

import math
import random

from robotics1 import variants
from robotics1.exam.grading import Alternative, Group, answer_key

EXERCISES = ("ex1", "ex2", "ex3", "ex4", "ex5")


def keys_of(seeds=(1, 2, 3, 4, 5, 6)):
    """The exam's keys and those of a few drawn variants (which hold the edge cases: a singular
    YXY case, targets on the singular cylinder and outside the workspace), by a name."""
    out = {f"exam-{ex}": answer_key(ex) for ex in EXERCISES}
    for seed in seeds:
        d = variants.draw(seed)["data"]
        for ex in EXERCISES:
            out[f"seed{seed}-{ex}"] = answer_key(ex, d[ex])
    return out


def _text(value: float, decimals, rng) -> str:
    d = 4 if decimals is None else decimals
    x = round(value, d)
    form = rng.randrange(4)
    if form == 0:
        return f"{x:.{d}f}"
    if form == 1:
        return f"{x:.{d}f}".replace(".", ",").replace("-", "\N{MINUS SIGN}")
    if form == 2:
        return f"  {x:.{d + 2}f} "
    return repr(value)


def fill(group: Group, alt: Alternative, rng: random.Random, base: dict | None = None, turns=True) -> dict:
    """Typed values that meet every condition of ``alt`` (the other boxes from ``base``): angles
    shifted by whole turns at random (when ``turns``; an angle in degrees always), words in any case, and a combination
    (``phi + psi = c``) met by a random first value."""
    dec = {b.key: b.decimals for b in group.boxes}
    typed = dict(base or {})
    for c in alt.conditions:
        if isinstance(c.value, str):
            typed[c.keys[0]] = rng.choice([c.value, c.value.upper(), f" {c.value.title()} "])
        elif len(c.terms) == 1:
            shift = 2 * math.pi * rng.choice([-1, 0, 1]) if (c.angle and turns) else 0.0
            if c.period:              # a "degrees" near miss: any turn of it (180 for -180)
                shift = c.period * rng.choice([-1, 0, 1])
            typed[c.keys[0]] = _text(c.value + shift, dec[c.keys[0]] if c.tol is None else 6, rng)
        else:
            (k1, c1), (k2, c2) = c.terms
            d1, d2 = dec[k1], dec[k2]
            u = round(rng.uniform(-3, 3), d1)
            typed[k1] = f"{u:.{d1}f}"
            typed[k2] = f"{(c.value - c1 * u) / c2:.{d2}f}"
    return typed


def right_cases(group: Group, rng, per_alt=3):
    """Typed answers that are right: each alternative filled ``per_alt`` ways."""
    return [fill(group, alt, rng) for alt in group.right for _ in range(per_alt)]


def miss_cases(group: Group, rng):
    """(typed, miss) for each near miss: its values, the other boxes from the first right alternative."""
    base = fill(group, group.right[0], rng, turns=False)
    return [(fill(group, miss, rng, base, turns=False), miss) for miss in group.misses]


def garbage(group: Group, rng):
    """Typed answers a reader may also produce: empty boxes, words, garbage, values just outside."""
    out = []
    keys = [b.key for b in group.boxes]
    for _ in range(3):
        typed = {}
        for k in keys:
            typed[k] = rng.choice(["", " ", "abc", "free", "none", "1e999", "-0", "NaN", "\u22121,5", "..",
                                   f"{rng.uniform(-5, 5):.3f}", "regular"])
        out.append(typed)
    alt = group.right[0]
    typed = fill(group, alt, rng, turns=False)
    for c in alt.conditions:          # one value just outside its tolerance
        if isinstance(c.value, float) and len(c.terms) == 1:
            b = next(b for b in group.boxes if b.key == c.keys[0])
            typed[b.key] = repr(c.value + rng.choice([1, -1]) * 1.02 * b.tol)
            break
    out.append(typed)
    partial = dict(typed)
    partial[keys[0]] = ""
    out.append(partial)
    return out
