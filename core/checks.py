"""What a parameter is and which values it allows, said once for validation and for JSON Schema.

Environments (``core.envs``) and the agent parameters (``core.params``) declare their
parameters with these; the service renders the same objects as JSON Schema and as the
catalogue of ``GET /envs``.
"""

import math
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Range:
    """The allowed values of a number (always finite), checked here and said as JSON Schema."""

    text: str  # what the error says, e.g. "must be in [0, 1)"
    low: float | None = None
    high: float | None = None
    low_open: bool = False
    high_open: bool = False

    def __call__(self, v: float) -> str | None:
        try:
            ok = math.isfinite(v)
        except OverflowError:  # an integer beyond every float
            return self.text
        if self.low is not None:
            ok = ok and (v > self.low if self.low_open else v >= self.low)
        if self.high is not None:
            ok = ok and (v < self.high if self.high_open else v <= self.high)
        return None if ok else self.text

    def json_schema(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        if self.low is not None:
            out["exclusiveMinimum" if self.low_open else "minimum"] = self.low
        if self.high is not None:
            out["exclusiveMaximum" if self.high_open else "maximum"] = self.high
        return out


@dataclass(frozen=True)
class Choice:
    """One of a few strings."""

    choices: tuple[str, ...]

    def __call__(self, v: str) -> str | None:
        return None if v in self.choices else f"must be one of {', '.join(map(repr, self.choices))}"

    def json_schema(self) -> dict[str, Any]:
        return {"enum": list(self.choices)}


@dataclass(frozen=True)
class Anything:
    """Every value of the parameter's type."""

    def __call__(self, v: Any) -> str | None:
        return None

    def json_schema(self) -> dict[str, Any]:
        return {}


Check = Range | Choice | Anything
JSON_TYPES = {float: "number", int: "integer", bool: "boolean", str: "string"}


@dataclass(frozen=True)
class Param:
    name: str
    default: Any
    kind: type
    check: Check
    doc: str

    def json_schema(self) -> dict[str, Any]:
        """The parameter as JSON Schema: type, range or choices, default and meaning."""
        return {"type": JSON_TYPES[self.kind], **self.check.json_schema(), "default": self.default,
                "description": self.doc}


positive = Range("must be positive and finite", low=0, low_open=True)
finite = Range("must be finite")
non_negative = Range("must be non-negative and finite", low=0)
unit_open_right = Range("must be in [0, 1)", 0, 1, high_open=True)
unit_closed = Range("must be in [0, 1]", 0, 1)
unit_open = Range("must be in (0, 1)", 0, 1, low_open=True, high_open=True)
anything = Anything()


def int_range(lo: int, hi: int) -> Range:
    return Range(f"must be an integer from {lo} to {hi}", lo, hi)


def one_of(*choices: str) -> Choice:
    return Choice(choices)
