"""Result queries for the endpoints: per-configuration summaries, significance tables
(within a sweep and between two), best configurations, learning curves."""

from collections.abc import Collection
from dataclasses import asdict, dataclass
from itertools import combinations
from typing import Any

import numpy as np
from sqlalchemy import ColumnElement, Float, Select, and_, cast, func, select
from sqlalchemy.orm import Session

from core import stats
from service.errors import NotFound, Unprocessable
from service.store.engine import driver_rows
from service.store.models import Config, SweepConfig, SweepTrial, Trial, TrialStatus


@dataclass(frozen=True)
class ConfigSamples:
    config_id: int
    params: dict[str, Any]
    returns: np.ndarray
    events: np.ndarray


@dataclass(frozen=True)
class DoneRuns:
    """A sweep's done trials as flat arrays sorted by (configuration, seed): the run of
    configuration ``ids[k]`` is rows ``starts[k]`` up to ``starts[k + 1]``."""

    ids: np.ndarray
    starts: np.ndarray
    returns: np.ndarray
    events: np.ndarray

    def by_config(self) -> dict[int, tuple[np.ndarray, np.ndarray]]:
        if len(self.ids) == 0:
            return {}
        cuts = self.starts[1:]
        return {int(cid): (r, e) for cid, r, e in
                zip(self.ids, np.split(self.returns, cuts), np.split(self.events, cuts), strict=True)}


def _configs(session: Session, sweep_id: int) -> list[tuple[int, dict[str, Any]]]:
    """The sweep's configurations (id, parameters) in grid order."""
    return [(cid, params) for cid, params in session.execute(
        select(Config.id, Config.params).join(SweepConfig, SweepConfig.config_id == Config.id)
        .where(SweepConfig.sweep_id == sweep_id).order_by(SweepConfig.position)).tuples()]


def _done(sweep_id: int) -> ColumnElement[bool]:
    """The condition that a trial is one of the sweep's done trials."""
    return and_(SweepTrial.trial_id == Trial.id, SweepTrial.sweep_id == sweep_id,
                Trial.status == TrialStatus.done.value)


def done_runs(*, session: Session, sweep_id: int, configs: Collection[int] | None = None) -> DoneRuns:
    """The sweep's done trials' returns and events (of ``configs`` among its configurations),
    sorted here rather than by the database (its ORDER BY was half of the time of reading a million)."""
    query = select(Trial.config_id, Trial.seed, Trial.total_return, Trial.events).where(_done(sweep_id))
    if configs is not None:
        query = query.where(Trial.config_id.in_(list(configs)))
    rows = driver_rows(session, query)
    if not rows:
        empty = np.empty(0)
        return DoneRuns(np.empty(0, dtype=np.int64), np.empty(0, dtype=np.intp), empty, empty)
    table = np.array(rows, dtype=float)  # a diverged run's none becomes NaN
    table = table[np.lexsort((table[:, 1], table[:, 0]))]
    ids = table[:, 0].astype(np.int64)
    starts = np.flatnonzero(np.diff(ids, prepend=ids[0] - 1))
    return DoneRuns(ids[starts], starts, table[:, 2], table[:, 3])


def sweep_samples(*, session: Session, sweep_id: int) -> list[ConfigSamples]:
    """Every configuration of the sweep (grid order) with its done trials' returns and events."""
    return _samples(_configs(session, sweep_id), done_runs(session=session, sweep_id=sweep_id))


def _samples(configs: list[tuple[int, dict[str, Any]]], runs: DoneRuns) -> list[ConfigSamples]:
    empty = np.empty(0)
    by_config = runs.by_config()
    return [ConfigSamples(cid, params, *by_config.get(cid, (empty, empty))) for cid, params in configs]


def summarize(samples: list[ConfigSamples]) -> list[dict[str, Any]]:
    """Each configuration's n, mean, sd and standard error of its returns, and of its events."""
    return [_summary(s.config_id, s.params, stats.summarize(s.returns), stats.summarize(s.events)) for s in samples]


def _summary(config_id: int, params: dict[str, Any], r: stats.Summary, e: stats.Summary) -> dict[str, Any]:
    return {"config_id": config_id, "params": params, "n": r.n, "mean": r.mean, "sd": r.sd,
            "se": r.se, "diverged": r.diverged, "events_mean": e.mean, "events_se": e.se}


def _run_summaries(runs: DoneRuns) -> dict[int, tuple[stats.Summary, stats.Summary]]:
    """Each configuration's summaries of returns and events, all in one pass."""
    r = stats.summarize_runs(runs.returns, runs.starts)
    e = stats.summarize_runs(runs.events, runs.starts)
    return dict(zip(runs.ids.tolist(), zip(r, e, strict=True), strict=True))


def _database_summaries(session: Session, sweep_id: int) -> dict[int, tuple[stats.Summary, stats.Summary]]:
    """``_run_summaries`` computed by PostgreSQL, whose ``stddev_samp`` is accurate (Youngs and
    Cramer's updates, not a sum of squares): ten thousand rows sent instead of a million. A
    diverged run's return is none, so the count of returns falls short of the count of runs."""
    events = cast(Trial.events, Float)
    rows = driver_rows(session, select(
        Trial.config_id, func.count(), func.count(Trial.total_return), func.avg(Trial.total_return),
        func.stddev_samp(Trial.total_return), func.avg(events), func.stddev_samp(events))
        .where(_done(sweep_id)).group_by(Trial.config_id))
    return {cid: (stats.summary_of(n, r_mean, r_sd, n - finite), stats.summary_of(n, e_mean, e_sd))
            for cid, n, finite, r_mean, r_sd, e_mean, e_sd in rows}


def _summaries_by_config(session: Session, sweep_id: int) -> dict[int, tuple[stats.Summary, stats.Summary]]:
    if session.get_bind().dialect.name == "postgresql":
        return _database_summaries(session, sweep_id)
    return _run_summaries(done_runs(session=session, sweep_id=sweep_id))  # SQLite has no stddev


def summaries(*, session: Session, sweep_id: int) -> list[dict[str, Any]]:
    """``summarize`` of the sweep's samples, without holding them: a million trials' worth."""
    none = (stats.summarize([]), stats.summarize([]))
    by_config = _summaries_by_config(session, sweep_id)
    return [_summary(cid, params, *by_config.get(cid, none)) for cid, params in _configs(session, sweep_id)]


def _row(a: int, b: int, x: np.ndarray, y: np.ndarray, alpha: float) -> dict[str, Any]:
    """The thesis' test of a against b, and P(a run of a beats one of b)."""
    c = stats.compare(x, y, alpha)
    row: dict[str, Any] = {"a": a, "b": b}
    row.update({k: v for k, v in asdict(c).items() if k not in ("n_a", "n_b")})
    row["n_a"], row["n_b"] = c.n_a, c.n_b
    row["p_improvement"] = stats.probability_of_improvement(x, y)
    return row


def _adjusted(rows: list[dict[str, Any]], alpha: float) -> list[dict[str, Any]]:
    """Each row with its p-value adjusted over the whole table (the family): Holm's, and
    Benjamini–Hochberg's."""
    p = [r["p_value"] for r in rows]
    for row, holm, bh in zip(rows, stats.holm(p), stats.benjamini_hochberg(p), strict=True):
        row["p_holm"], row["significant_holm"] = holm, holm is not None and holm < alpha
        row["p_bh"], row["significant_bh"] = bh, bh is not None and bh < alpha
    return rows


def significance(*, session: Session, sweep_id: int, alpha: float = 0.05, configs: tuple[int, ...] | None = None,
                 top: int | None = None, max_configs: int | None = None) -> list[dict[str, Any]]:
    """Every pair of the sweep's configurations, compared as thesis §4.2.2: of all of them (at
    most ``max_configs``: the table grows with the square of their number), of ``configs``
    among them (grid order), or of the ``top`` by mean (best first; unrun or diverged ones never)."""
    if top is not None and configs is None:  # the summaries choose; only the chosen are read
        means = {cid: r.mean for cid, (r, _) in _summaries_by_config(session, sweep_id).items() if r.mean is not None}
        grid = _configs(session, sweep_id)
        chosen = sorted((cid for cid, _ in grid if cid in means), key=lambda cid: -means[cid])[:top]
        params = dict(grid)
        by_config = done_runs(session=session, sweep_id=sweep_id, configs=chosen).by_config()
        return _table([ConfigSamples(cid, params[cid], *by_config[cid]) for cid in chosen], alpha)
    samples = sweep_samples(session=session, sweep_id=sweep_id)
    if configs is not None:
        samples = chosen_samples(samples, configs, sweep_id)
    elif max_configs is not None and len(samples) > max_configs:
        pairs = len(samples) * (len(samples) - 1) // 2
        raise Unprocessable(
            f"sweep {sweep_id} has {len(samples):,} configurations, {pairs:,} pairs: ask for the best k with "
            f"?top=k, or for some with ?configs=ID,... (a whole table is computed up to {max_configs:,})",
            [{"loc": ["query", "top"], "msg": "needed for a sweep this large", "type": "too_large"}])
    return _table(samples, alpha)


def _table(samples: list[ConfigSamples], alpha: float) -> list[dict[str, Any]]:
    return _adjusted([_row(x.config_id, y.config_id, x.returns, y.returns, alpha)
                      for x, y in combinations(samples, 2)], alpha)


def compare_sweeps(*, session: Session, sweep_a: int, sweep_b: int, alpha: float = 0.05) -> dict[str, Any]:
    """Every configuration of one sweep against every one of the other, and best against best."""
    return compare_samples(sweep_samples(session=session, sweep_id=sweep_a),
                           sweep_samples(session=session, sweep_id=sweep_b), alpha)


def compare_samples(samples_a: list[ConfigSamples], samples_b: list[ConfigSamples], alpha: float) -> dict[str, Any]:
    """``compare_sweeps`` of two sweeps' samples, read already."""
    a = {s.config_id: s.returns for s in samples_a}
    b = {s.config_id: s.returns for s in samples_b}
    rows = _adjusted([_row(ka, kb, a[ka], b[kb], alpha) for ka in a for kb in b], alpha)
    best = None
    if any(len(v) for v in a.values()) and any(len(v) for v in b.values()):
        ba, bb = stats.best(a), stats.best(b)
        best = _adjusted([_row(ba, bb, a[ba], b[bb], alpha)], alpha)[0]
    return {"alpha": alpha, "rows": rows, "best": best}


def curves(*, session: Session, sweep_id: int, configs: tuple[int, ...] | None = None) -> list[dict[str, Any]]:
    """Mean learning curve and its standard error per configuration (done trials), of every
    configuration or of ``configs`` among them (a large sweep's curves are megabytes)."""
    query = (select(Config.id, Config.params).join(SweepConfig, SweepConfig.config_id == Config.id)
             .where(SweepConfig.sweep_id == sweep_id).order_by(SweepConfig.position))
    if configs is not None:
        query = query.where(Config.id.in_(configs))
    chosen = session.execute(query).all()
    if configs is not None:
        check_known(configs, {cid for cid, _ in chosen}, sweep_id)
    trials = _done_curves(sweep_id)
    if configs is not None:
        trials = trials.where(Trial.config_id.in_(configs))
    by_config: dict[int, list[np.ndarray]] = {cid: [] for cid, _ in chosen}
    for _, cid, blob in session.execute(trials).all():
        by_config[cid].append(np.frombuffer(blob, dtype="<f8"))
    out = []
    for cid, params in chosen:
        mean, se = stats.curve_summary(np.array(by_config[cid]))
        out.append({"config_id": cid, "params": params, "n": len(by_config[cid]), "mean": mean.tolist(),
                    "se": se.tolist()})
    return out


def trial_curves(*, session: Session, sweep_id: int) -> dict[int, np.ndarray]:
    """Each done trial's learning curve, by trial id (a curve's shape is read from its trials,
    not from the means)."""
    return {tid: np.frombuffer(blob, dtype="<f8") for tid, _, blob in session.execute(_done_curves(sweep_id)).all()}


def _done_curves(sweep_id: int) -> Select[tuple[int, int, bytes | None]]:
    """(trial id, configuration id, curve) of the sweep's done trials."""
    return (select(Trial.id, Trial.config_id, Trial.curve).join(SweepTrial, SweepTrial.trial_id == Trial.id)
            .where(SweepTrial.sweep_id == sweep_id, Trial.status == TrialStatus.done))


def chosen_samples(samples: list[ConfigSamples], configs: tuple[int, ...], sweep_id: int) -> list[ConfigSamples]:
    """The samples of ``configs`` (in the sweep's order), or a 404 naming those not in it."""
    check_known(configs, {s.config_id for s in samples}, sweep_id)
    wanted = set(configs)
    return [s for s in samples if s.config_id in wanted]


def check_known(asked: tuple[int, ...], known: set[int], sweep_id: int) -> None:
    """A 404 naming the asked-for configurations that are not the sweep's."""
    if unknown := sorted(set(asked) - known):
        raise NotFound(f"configurations {unknown} not found in sweep {sweep_id}",
                       [{"loc": ["query", "configs"], "msg": f"not in sweep {sweep_id}: {unknown}",
                         "type": "not_found"}])
