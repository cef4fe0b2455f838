"""The range of values over which a single change of D succeeds, and the round value offered in it.

``cemrs diagnose`` probes an entry at several values (``Probe``); ``sides`` turns the probes
into at most one ``Span`` per side of the value in D (``side``). For an amount (a trait or a
requirement) coverage alone decides, and it changes only at the probed edges (the sums
of the coalitions), so a span of amounts is exact. For a speed the probes are samples:
the end nearest the value in D is bisected to 1 %, and every value tried inside succeeds.
The meaning of the fields is documented in docs/reference/cli.md (``cemrs diagnose``).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import dataclass

OFFER_DIGITS = 2  # significant digits of the value offered inside a span: 16.37 -> 16
SHOWN_DIGITS = 3  # significant digits of a span's ends in a text, rounded inwards: 16.3695 -> 16.3


@dataclass(frozen=True)
class Probe:
    """A value of one entry and whether the change to it succeeds; ``edge``: success may
    change at this value (an amount's breakpoint), else only between edges."""

    value: float
    success: bool
    edge: bool = False


@dataclass(frozen=True)
class Span:
    """The values of one entry under which the change succeeds, on one side of the value in D.

    ``low``/``high`` are the ends, None where the span runs to the domain's limit (an
    amount: 0 or the largest amount) or, for a speed, where every value tried beyond
    succeeded; ``*_strict`` leaves the end itself out. ``near`` is the end nearest the
    value in D (the smallest change that succeeds); ``deepest`` the value tried farthest
    from it inside the span. ``exact``: an amount's span, true of every value inside.
    """

    low: float | None
    high: float | None
    low_strict: bool
    high_strict: bool
    exact: bool
    deepest: float
    down: bool

    @property
    def near(self) -> float:
        end = self.high if self.down else self.low
        assert end is not None  # the end nearest the value in D is always found
        return end

    @property
    def near_strict(self) -> bool:
        return self.high_strict if self.down else self.low_strict

    def contains(self, v: float) -> bool:
        above = self.low is None or (v > self.low if self.low_strict else v >= self.low)
        below = self.high is None or (v < self.high if self.high_strict else v <= self.high)
        return above and below

    def to_json(self) -> dict[str, float | bool | None]:
        """The ends, and as a text shows them (``*_shown``): rounded inwards to 3 significant
        digits, so that what a reader is told lies inside the span."""
        return {"low": self.low, "high": self.high, "low_strict": self.low_strict, "high_strict": self.high_strict,
                "exact": self.exact, "deepest": self.deepest,
                "low_shown": None if self.low is None else rounded(self.low, SHOWN_DIGITS, up=True),
                "high_shown": None if self.high is None else rounded(self.high, SHOWN_DIGITS, up=False)}


def rounded(x: float, digits: int, up: bool) -> float:
    """``x`` to ``digits`` significant digits, rounded up (towards +inf) or down."""
    if x == 0 or not math.isfinite(x):
        return x
    step = 10.0 ** (math.floor(math.log10(abs(x))) - digits + 1)
    q = x / step
    n = math.ceil(q - 1e-9) if up else math.floor(q + 1e-9)  # x already round stays x
    return float(f"{n * step:.12g}")


def side(old: float, probes: Iterable[Probe], exact: bool, down: bool) -> Span | None:
    """The span below (``down``) or above ``old`` that holds the successful probe nearest to
    it; None when no probe on that side succeeds."""
    out = sorted((p for p in probes if (p.value < old if down else p.value > old)),
                 key=lambda p: abs(p.value - old))
    first = next((i for i, p in enumerate(out) if p.success), None)
    if first is None:
        return None
    # an amount's success changes at edges only: a success off an edge starts just past the
    # edge before it (the value in D itself when no probe lies between)
    near, near_strict = out[first].value, False
    if exact and not out[first].edge:
        near, near_strict = (out[first - 1].value if first else old), True
    last = first
    while last + 1 < len(out) and out[last + 1].success:
        last += 1
    far: float | None = None
    far_strict = False
    if last + 1 < len(out):  # a failure beyond: the span ends there
        far = out[last].value
        if exact and not out[last].edge:
            far, far_strict = out[last + 1].value, True
    low, high = (far, near) if down else (near, far)
    low_strict, high_strict = (far_strict, near_strict) if down else (near_strict, far_strict)
    return Span(low, high, low_strict, high_strict, exact, out[last].value, down)


def offer(span: Span) -> float:
    """A round value inside ``span`` near its near end: that end rounded inwards to 2
    significant digits (3, 4, ... when the span is narrower), else the end itself."""
    near = span.near
    for digits in range(OFFER_DIGITS, 7):
        v = rounded(near, digits, up=not span.down)
        if span.contains(v):
            return v
        if v == near and span.near_strict:  # a strict end: one step further in
            step = 10.0 ** (math.floor(math.log10(abs(near))) - digits + 1) if near else 10.0 ** -digits
            v = float(f"{(near - step if span.down else near + step):.12g}")
            if span.contains(v):
                return v
    if not span.near_strict:
        return near
    far = span.low if span.down else span.high
    return (near + far) / 2 if far is not None else near * (0.5 if span.down else 2.0)
