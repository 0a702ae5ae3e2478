"""Result queries for the endpoints: per-configuration summaries, significance tables
(within a sweep and between two), best configurations, learning curves."""

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from sqlalchemy import select
from sqlalchemy.orm import Session

from core import stats
from service.errors import NotFound, Unprocessable
from service.store.models import Config, SweepConfig, SweepTrial, Trial, TrialStatus


@dataclass(frozen=True)
class ConfigSamples:
    config_id: int
    params: dict[str, Any]
    returns: np.ndarray
    events: np.ndarray


def sweep_samples(*, session: Session, sweep_id: int) -> list[ConfigSamples]:
    """Every configuration of the sweep (grid order) with its done trials' returns and events."""
    configs = session.execute(
        select(Config.id, Config.params).join(SweepConfig, SweepConfig.config_id == Config.id)
        .where(SweepConfig.sweep_id == sweep_id).order_by(SweepConfig.position)).all()
    rows = session.execute(
        select(Trial.config_id, Trial.total_return, Trial.events)
        .join(SweepTrial, SweepTrial.trial_id == Trial.id)
        .where(SweepTrial.sweep_id == sweep_id, Trial.status == TrialStatus.done)
        .order_by(Trial.config_id, Trial.seed)).all()
    by_config: dict[int, tuple[list[float], list[int]]] = {cid: ([], []) for cid, _ in configs}
    for cid, ret, ev in rows:
        by_config[cid][0].append(ret)
        by_config[cid][1].append(ev)
    return [ConfigSamples(cid, params, np.array(by_config[cid][0], dtype=float),
                          np.array(by_config[cid][1], dtype=float)) for cid, params in configs]


def summaries(*, session: Session, sweep_id: int) -> list[dict[str, Any]]:
    out = []
    for s in sweep_samples(session=session, sweep_id=sweep_id):
        r, e = stats.summarize(s.returns), stats.summarize(s.events)
        out.append({"config_id": s.config_id, "params": s.params, "n": r.n, "mean": r.mean, "sd": r.sd,
                    "se": r.se, "events_mean": e.mean, "events_se": e.se})
    return out


def _row(a: int, b: int, c: stats.Comparison) -> dict[str, Any]:
    row = {"a": a, "b": b}
    row.update({k: v for k, v in asdict(c).items() if k not in ("n_a", "n_b")})
    row["n_a"], row["n_b"] = c.n_a, c.n_b
    return row


def _with_holm(rows: list[dict[str, Any]], alpha: float) -> list[dict[str, Any]]:
    """Each row with its p-value Holm-adjusted over the whole table (the family)."""
    for row, p in zip(rows, stats.holm([r["p_value"] for r in rows]), strict=True):
        row["p_holm"], row["significant_holm"] = p, p < alpha
    return rows


def significance(*, session: Session, sweep_id: int, alpha: float = 0.05, configs: tuple[int, ...] | None = None,
                 top: int | None = None, max_configs: int | None = None) -> list[dict[str, Any]]:
    """Every pair of the sweep's configurations, compared as thesis §4.2.2: of all of them (at
    most ``max_configs``: the table grows with the square of their number), of ``configs``
    among them (grid order), or of the ``top`` by mean (best first; unrun ones never)."""
    samples = sweep_samples(session=session, sweep_id=sweep_id)
    if configs is not None:
        _check_known(configs, {s.config_id for s in samples}, sweep_id)
        wanted = set(configs)
        samples = [s for s in samples if s.config_id in wanted]
    elif top is not None:
        ran = [s for s in samples if len(s.returns)]
        samples = sorted(ran, key=lambda s: -float(np.mean(s.returns)))[:top]
    elif max_configs is not None and len(samples) > max_configs:
        pairs = len(samples) * (len(samples) - 1) // 2
        raise Unprocessable(
            f"sweep {sweep_id} has {len(samples):,} configurations, {pairs:,} pairs: ask for the best k with "
            f"?top=k, or for some with ?configs=ID,... (a whole table is computed up to {max_configs:,})",
            [{"loc": ["query", "top"], "msg": "needed for a sweep this large", "type": "too_large"}])
    data = {s.config_id: s.returns for s in samples}
    return _with_holm([_row(a, b, c) for a, b, c in stats.significance_table(data, alpha)], alpha)


def compare_sweeps(*, session: Session, sweep_a: int, sweep_b: int, alpha: float = 0.05) -> dict[str, Any]:
    """Every configuration of one sweep against every one of the other, and best against best."""
    a = {s.config_id: s.returns for s in sweep_samples(session=session, sweep_id=sweep_a)}
    b = {s.config_id: s.returns for s in sweep_samples(session=session, sweep_id=sweep_b)}
    rows = _with_holm([_row(ka, kb, stats.compare(a[ka], b[kb], alpha)) for ka in a for kb in b], alpha)
    best = None
    if any(len(v) for v in a.values()) and any(len(v) for v in b.values()):
        ba, bb = stats.best(a), stats.best(b)
        best = _with_holm([_row(ba, bb, stats.compare(a[ba], b[bb], alpha))], alpha)[0]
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
        _check_known(configs, {cid for cid, _ in chosen}, sweep_id)
    trials = (select(Trial.config_id, Trial.curve).join(SweepTrial, SweepTrial.trial_id == Trial.id)
              .where(SweepTrial.sweep_id == sweep_id, Trial.status == TrialStatus.done))
    if configs is not None:
        trials = trials.where(Trial.config_id.in_(configs))
    by_config: dict[int, list[np.ndarray]] = {cid: [] for cid, _ in chosen}
    for cid, blob in session.execute(trials).all():
        by_config[cid].append(np.frombuffer(blob, dtype="<f8"))
    out = []
    for cid, params in chosen:
        mean, se = stats.curve_summary(np.array(by_config[cid]))
        out.append({"config_id": cid, "params": params, "n": len(by_config[cid]), "mean": mean.tolist(),
                    "se": se.tolist()})
    return out


def _check_known(asked: tuple[int, ...], known: set[int], sweep_id: int) -> None:
    """A 404 naming the asked-for configurations that are not the sweep's."""
    if unknown := sorted(set(asked) - known):
        raise NotFound(f"configurations {unknown} not found in sweep {sweep_id}",
                       [{"loc": ["query", "configs"], "msg": f"not in sweep {sweep_id}: {unknown}",
                         "type": "not_found"}])
