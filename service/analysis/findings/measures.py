"""A sweep's numbers as the results README quotes them: configurations looked up by their
parameters, the means of a slice of the grid, the pairwise tests among a slice, and the
formatting of the prose (signed numbers with a true minus, ranges, p-values, Greek names).

``findings`` writes its sentences from these, so that a figure in them is read from the
database, never typed."""

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np

from core import stats
from service.analysis.report import Dip, SweepData, deepest_dip

GREEK = {"alpha_w": "α_w", "alpha_theta": "α_θ", "alpha_w_hat": "α̂_w", "alpha_theta_hat": "α̂_θ",
         "lambda_w": "λ_w", "lambda_theta": "λ_θ", "epsilon": "ε", "alpha_r": "α_r"}


def _matches(params: Mapping[str, Any], where: Mapping[str, Any]) -> bool:
    """``where`` maps a parameter to its value, or to a tuple of the values allowed."""
    return all(params[k] in (v if isinstance(v, tuple) else (v,)) for k, v in where.items())


@dataclass(frozen=True)
class Measured:
    """One sweep's configurations and pairwise tests; ``offset`` is added to every mean
    (mountain car is quoted in goals: steps + total return)."""

    data: SweepData
    offset: float = 0.0

    @classmethod
    def goals(cls, data: SweepData) -> "Measured":
        return cls(data, float(data.spec["steps"]))

    def configs(self, **where: Any) -> list[dict[str, Any]]:
        return [c for c in self.data.configs if c["n"] and _matches(c["params"], where)]

    def means(self, **where: Any) -> list[float]:
        found = self.configs(**where)
        if not found:
            raise LookupError(f"{self.data.key}: no configuration with {where}")
        return [c["mean"] + self.offset for c in found]

    def one(self, **where: Any) -> dict[str, Any]:
        found = self.configs(**where)
        if len(found) != 1:
            raise LookupError(f"{self.data.key}: {len(found)} configurations with {where}, not one")
        return found[0]

    def mean(self, **where: Any) -> float:
        return float(self.one(**where)["mean"]) + self.offset

    def finite(self) -> list[dict[str, Any]]:
        """The configurations with a mean (none of their runs diverged)."""
        return [c for c in self.configs() if c["mean"] is not None]

    def best(self) -> dict[str, Any]:
        """As ``stats.best``: a configuration with a diverged run is never the best."""
        return max(self.finite(), key=lambda c: c["mean"])

    def best_mean(self) -> float:
        return float(self.best()["mean"]) + self.offset

    def worst(self) -> dict[str, Any]:
        return min(self.finite(), key=lambda c: c["mean"])

    def shown(self, config: dict[str, Any], digits: int = 0) -> str:
        """A configuration's mean ± se, as quoted."""
        return f"{num(config['mean'] + self.offset, digits)} ± {num(config['se'], digits)}"

    def setting(self, config: dict[str, Any]) -> str:
        """The swept parameters of a configuration, in Greek."""
        return ", ".join(f"{GREEK.get(k, k)} {value(config['params'][k])}" for k in self.data.spec["grid"])

    def pairs(self, where_a: Mapping[str, Any] | None = None,
              where_b: Mapping[str, Any] | None = None) -> list[dict[str, Any]]:
        """The sweep's pairwise tests, or those between the configurations of two slices (one
        slice: the pairs within it)."""
        rows = self.data.significance["rows"]
        if where_a is None:
            return list(rows)
        params = {c["config_id"]: c["params"] for c in self.data.configs}
        b = where_a if where_b is None else where_b

        def between(r: dict[str, Any]) -> bool:
            pa, pb = params[r["a"]], params[r["b"]]
            return (_matches(pa, where_a) and _matches(pb, b)) or (_matches(pb, where_a) and _matches(pa, b))
        return [r for r in rows if between(r)]

    def curve(self, config: dict[str, Any]) -> list[float]:
        """A configuration's mean learning curve."""
        return next(c["mean"] for c in self.data.curves if c["config_id"] == config["config_id"])

    def dips(self, config: dict[str, Any]) -> list[Dip]:
        """Each of a configuration's done trials' worst fall and recovery (``report.deepest_dip``)."""
        return [deepest_dip(self.data.trial_curves[t["trial_id"]], self.data.spec["steps"]) for t in self.data.trials
                if t["config_id"] == config["config_id"] and t["status"] == "done"]

    def at_zero(self) -> list[dict[str, Any]]:
        """The configurations whose mean is zero: in goals (mountain car), no goal in any seed."""
        return [c for c in self.configs() if c["mean"] + self.offset == 0]

    def groups(self, rows: Iterable[dict[str, Any]]) -> list[list[dict[str, Any]]]:
        """The configurations joined by the pairs (e.g. those not significant), each group in the
        sweep's order, the groups by their first; a configuration in no pair is in no group."""
        joined: dict[int, set[int]] = {}
        for r in rows:
            group = joined.get(r["a"], {r["a"]}) | joined.get(r["b"], {r["b"]})
            for i in group:
                joined[i] = group
        by_id = {c["config_id"]: c for c in self.configs()}
        distinct = {min(g): sorted(g) for g in joined.values()}
        return [[by_id[i] for i in distinct[k]] for k in sorted(distinct)]

    def sharing(self, rows: Iterable[dict[str, Any]], name: str) -> int:
        """How many of the pairs have the same value of ``name``."""
        params = {c["config_id"]: c["params"] for c in self.data.configs}
        return sum(1 for r in rows if params[r["a"]][name] == params[r["b"]][name])


def significant(rows: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    return [r for r in rows if r["significant"]]


def same(rows: Iterable[dict[str, Any]]) -> list[dict[str, Any]]:
    return [r for r in rows if not r["significant"]]


class DipSample(NamedTuple):
    """A configuration read by its trials' dips: each trial's depth and where its deepest fall
    starts (0: none), and the configuration, its mean with the sweep's offset (in goals)."""

    depths: list[float]
    starts: list[int]
    config: dict[str, Any]

    @classmethod
    def of(cls, m: Measured, config: dict[str, Any]) -> "DipSample":
        dips = m.dips(config)
        return cls([d.depth for d in dips], [d.start for d in dips], {**config, "mean": config["mean"] + m.offset})

    def depth(self) -> float:
        return float(np.mean(self.depths))

    def shown(self, digits: int) -> str:
        """The mean depth ± its standard error."""
        s = stats.summarize(self.depths)
        return f"{num(s.mean or 0.0, digits)} ± {num(s.se or 0.0, digits)}"

    def falling(self) -> list[int]:
        """Where the deepest fall starts, of each trial that falls and recovers at all."""
        return [s for s in self.starts if s > 0]

    def falls(self) -> str:
        """How many trials fall and recover at all, and where their deepest falls start."""
        falling = self.falling()
        if not falling:
            return f"none of {len(self.starts)} trials falls"
        first, last = min(falling), max(falling)
        at = num(first) if first == last else f"{num(first)} … {num(last)}"
        return f"{len(falling)} of {len(self.starts)} trials fall, starting at step {at}"


def num(x: float, digits: int = 0) -> str:
    """A number as the prose prints it: thousands separated, a true minus sign."""
    return f"{x:,.{digits}f}".replace("-", "−")


def span(values: Iterable[float], digits: int = 0) -> str:
    """The range of some numbers, low to high (one number if they round alike)."""
    vs = sorted(values)
    low, high = num(vs[0], digits), num(vs[-1], digits)
    return low if low == high else f"{low} … {high}"


def _power(text: str) -> str:
    """1e-04 as 1e-4."""
    if "e" not in text:
        return text
    mantissa, exponent = text.split("e")
    return f"{mantissa}e{int(exponent)}"


def p(x: float | None) -> str:
    """A p-value; "no test" where it is not defined (a diverged run)."""
    return "no test" if x is None else _power(f"{x:.2g}")


def value(v: Any) -> str:
    """A parameter's value: small ones as powers of ten (1e-4), the rest as written."""
    if isinstance(v, float) and 0 < abs(v) < 1e-3:
        return _power(f"{v:.0e}")
    return f"{v:g}" if isinstance(v, float) else str(v)


def params_of(text: str) -> dict[str, float]:
    """A comparison's setting ("alpha_w=0.0001, alpha_theta=0.01") as parameters."""
    return {k: float(v) for k, v in (kv.split("=") for kv in text.split(", "))}


def setting(text: str) -> str:
    """A comparison's setting in Greek ("α_w 1e-4, α_θ 0.01")."""
    return ", ".join(f"{GREEK.get(k, k)} {value(v)}" for k, v in params_of(text).items())


def g(x: float | None) -> str:
    """Hedges' g as quoted."""
    return "-" if x is None else num(x, 2)


def table(header: list[str], rows: list[list[str]]) -> str:
    """A Markdown table."""
    return "\n".join(["| " + " | ".join(header) + " |", "|" + "---|" * len(header),
                      *("| " + " | ".join(r) + " |" for r in rows)])
