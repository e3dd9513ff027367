r"""The practice variants' pseudo-random generator, the same in Python and in the browser.

``./run variant --seed N`` and the Practice page's "New data" button must draw
the same data for the same seed on any machine, so the generator is not
numpy's (whose streams are not specified outside numpy) but a small one
whose every step is an operation on 32-bit unsigned integers, which Python's
integers and JavaScript's ``Math.imul`` and ``>>> 0`` compute alike. The
browser's copy is ``_ext/static/play/draw.js`` (``R1DRAW.Rng``);
``tests/test_draw_js.py`` runs it in Node and compares its draws, and the
data of hundreds of seeds, with this module's.

The generator
-------------
* **State**: xoshiro128** (Blackman and Vigna, 2018), four 32-bit words.
* **Seeding**: a seed ``0 <= N < 2**53`` (the integers a JavaScript number
  holds exactly) is split into its low and high 32-bit words; splitmix32
  run from the low word gives the four state words, each then XORed with the
  output of splitmix32 run from the complement of the high word (``hi ^ 0xFFFFFFFF``:
  were it run from the high word itself, the seeds ``lo + 2**32 hi`` and
  ``hi + 2**32 lo`` would give the same state). (An all-zero state, which
  xoshiro cannot leave, is replaced by ``(1, 0, 0, 0)``; no seed is known to
  give it.)
* :meth:`Rng.next_u32`: the next 32-bit output.
* :meth:`Rng.random`: a float in [0, 1) from 53 bits of two outputs,
  ``((a >> 5) * 2**26 + (b >> 6)) / 2**53``, exact in both languages.
* :meth:`Rng.integers`: ``low + x % n`` for ``n = high - low``, with ``x``
  an output below the largest multiple of ``n`` under ``2**32`` (outputs
  above it are drawn again: no bias).
* :meth:`Rng.choice`: an entry at a uniform index; without replacement, the
  first ``size`` entries of a partial Fisher-Yates shuffle (for ``i`` in
  ``0 .. size-1``, swap entry ``i`` with one drawn in ``[i, len)``).

The methods are named as numpy's ``Generator``'s (the exercises' ``draw``
functions call ``integers``, ``random`` and ``choice``) but return plain
Python values.

Examples
--------
>>> rng = Rng(1)
>>> [rng.next_u32() for _ in range(3)]
[4036778484, 295238817, 2850517926]
>>> rng = Rng(2024)
>>> rng.integers(-11, 12), rng.integers(3), rng.choice(["a", "b", "c"]), rng.integers(0, 5, size=3)
(-9, 1, 'a', [4, 0, 1])
>>> round(Rng(7).random(), 12)
0.023312182767
>>> Rng(2**53)
Traceback (most recent call last):
...
ValueError: seed: expected an integer 0 <= seed < 2**53 (9007199254740992), got 9007199254740992.
"""

from __future__ import annotations

import operator

__all__ = ["Rng", "SEED_LIMIT"]

#: seeds are integers below this (JavaScript numbers hold every integer below it exactly)
SEED_LIMIT = 2 ** 53
_M = 0xFFFFFFFF


def _splitmix32(state: int):
    """One step of splitmix32: the next state and its output (both 32-bit)."""
    state = (state + 0x9E3779B9) & _M
    z = state
    z = ((z ^ (z >> 16)) * 0x85EBCA6B) & _M
    z = ((z ^ (z >> 13)) * 0xC2B2AE35) & _M
    return state, z ^ (z >> 16)


def _rotl(x: int, k: int) -> int:
    return ((x << k) | (x >> (32 - k))) & _M


class Rng:
    """xoshiro128** seeded from ``seed`` (see the module's docstring): the same draws as
    ``R1DRAW.Rng`` in the browser."""

    def __init__(self, seed: int):
        try:
            seed = operator.index(seed)
        except TypeError:
            raise ValueError(f"seed: expected an integer 0 <= seed < 2**53 ({SEED_LIMIT}), got {seed!r}.") from None
        if not 0 <= seed < SEED_LIMIT:
            raise ValueError(f"seed: expected an integer 0 <= seed < 2**53 ({SEED_LIMIT}), got {seed}.")
        lo, hi = seed & _M, (seed >> 32) ^ _M
        words = []
        for _ in range(4):
            lo, a = _splitmix32(lo)
            hi, b = _splitmix32(hi)
            words.append(a ^ b)
        self._s = words if any(words) else [1, 0, 0, 0]

    def next_u32(self) -> int:
        """The next output, an integer in ``[0, 2**32)``."""
        s = self._s
        result = (_rotl((s[1] * 5) & _M, 7) * 9) & _M
        t = (s[1] << 9) & _M
        s[2] ^= s[0]
        s[3] ^= s[1]
        s[1] ^= s[2]
        s[0] ^= s[3]
        s[2] ^= t
        s[3] = _rotl(s[3], 11)
        return result

    def random(self) -> float:
        """A float in ``[0, 1)``, from 53 bits of two outputs."""
        a, b = self.next_u32() >> 5, self.next_u32() >> 6
        return (a * 67108864 + b) / 9007199254740992

    def _below(self, n: int) -> int:
        if not 1 <= n <= 2 ** 32:
            raise ValueError(f"Expected a range of 1 to 2**32 integers, got {n}.")
        limit = 2 ** 32 - (2 ** 32 % n)
        while True:
            x = self.next_u32()
            if x < limit:
                return x % n

    def integers(self, low: int, high: int | None = None, size: int | None = None):
        """An integer in ``[low, high)`` (``[0, low)`` if ``high`` is None), uniform; a list of
        ``size`` of them if ``size`` is given."""
        if high is None:
            low, high = 0, low
        low, high = operator.index(low), operator.index(high)
        if size is not None:
            return [low + self._below(high - low) for _ in range(size)]
        return low + self._below(high - low)

    def choice(self, options, size: int | None = None, replace: bool = True):
        """An entry of ``options`` at a uniform index; ``size`` of them (a list), distinct entries
        if ``replace`` is False (a partial Fisher-Yates shuffle)."""
        options = list(options)
        n = len(options)
        if size is None:
            return options[self._below(n)]
        if replace:
            return [options[self._below(n)] for _ in range(size)]
        if size > n:
            raise ValueError(f"Expected at most {n} entries drawn without replacement, got size={size}.")
        for i in range(size):
            j = i + self._below(n - i)
            options[i], options[j] = options[j], options[i]
        return options[:size]
