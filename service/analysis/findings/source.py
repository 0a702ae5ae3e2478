"""What a findings block reads: the committed sweeps of a results folder, and the thesis'
comparisons computed from them once (a block and the table beside it read the same ones)."""

from collections.abc import Callable
from dataclasses import dataclass
from functools import cache

from service.analysis.findings.measures import setting
from service.analysis.report import Reading, SweepData, readings

Load = Callable[[str, list[str]], dict[str, SweepData]]  # (results subfolder, spec ids) -> their sweeps
Block = Callable[[Load], str]  # a block's text from the sweeps it loads

STEP_SIZES = ["alpha_w", "alpha_theta"]  # the settings of the thesis' algorithm comparisons
LOW_EPSILON = (0, 0.0001, 0.0005, 0.001, 0.005, 0.01)  # the ε sweeps' values up to 0.01


@dataclass(frozen=True)
class Compared:
    title: str
    a: str
    b: str
    rows: list[Reading]  # the settings, then best against best

    @property
    def settings(self) -> list[Reading]:
        return self.rows[:-1]

    @property
    def best(self) -> Reading:
        return self.rows[-1]


def count(rows: list[Reading], field: str, verdict: str) -> int:
    """How many of the rows read ``verdict`` ("A", "B" or "same") by ``field`` (by_test, by_holm, by_interval)."""
    return sum(1 for r in rows if getattr(r, field) == verdict)


def agreeing(c: Compared) -> int:
    """How many of the comparison's rows the t-test and the interval read alike."""
    return sum(1 for r in c.rows if r.by_test == r.by_interval)


def read_as(c: Compared, verdict: str) -> list[str]:
    """The settings the comparison's t-test reads as ``verdict``, in Greek."""
    return [setting(r.setting) for r in c.settings if r.by_test == verdict]


def compared(title: str, a: SweepData, b: SweepData, keys: list[str] = STEP_SIZES) -> Compared:
    return Compared(title, a.key, b.key, readings([a, b], keys))


def cached(load: Load) -> Load:
    """``load`` reading each folder's sweeps once, however many blocks ask for them."""
    @cache
    def one(folder: str, keys: tuple[str, ...]) -> dict[str, SweepData]:
        return load(folder, list(keys))
    return lambda folder, keys: one(folder, tuple(sorted(keys)))
