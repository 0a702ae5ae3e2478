"""The results database on SQLite and on PostgreSQL: migrations, the queue, results."""

import hashlib
import json
import multiprocessing as mp
import threading
from datetime import timedelta

import numpy as np
import pytest
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from scipy import stats as sp
from sqlalchemy import func, inspect, select, text

import core
from service.store import queue, results
from service.store.engine import make_engine, make_sessionmaker, session_scope
from service.store.migrate import downgrade, upgrade
from service.store.models import Base, Trial, TrialStatus, utcnow
from service.store.specs import SweepSpec, expand

pytestmark = pytest.mark.filterwarnings("ignore::DeprecationWarning")


def enqueue(session, **spec):
    """The sweep of ``spec`` (small mountain car CATV trials unless it says otherwise), as enqueue_sweep returns it."""
    spec.setdefault("name", "test")
    spec.setdefault("env", "mountaincar")
    spec.setdefault("algorithm", "catv")
    spec.setdefault("steps", 200)
    spec.setdefault("curve_points", 4)
    s = SweepSpec(**spec)
    configs, seeds = expand(s, max_trials=1_000_000)
    return queue.enqueue_sweep(session=session, name=s.name, spec=s.model_dump(mode="json"), configs=configs,
                               seeds=seeds)


def submit(sessions, **spec):
    with session_scope(sessions) as session:
        return enqueue(session, **spec).id


def run_all(sessions, worker="w", batch=50):
    """A tiny dispatcher: claim, run core.run_trial, record; returns the trials it ran."""
    ran = []
    while True:
        with session_scope(sessions) as session:
            claimed = queue.claim_pending_trials(session=session, worker=worker, limit=batch, lease_seconds=60)
        if not claimed:
            return ran
        for c in claimed:
            result = core.run_trial(c.env, c.algorithm, c.params, c.steps, c.seed, c.curve_points)
            with session_scope(sessions) as session:
                queue.record_result(session=session, trial_id=c.trial_id, result=result)
            ran.append((c.config_id, c.seed))


def test_migrations_match_the_models_and_go_both_ways(own_db_url):
    db_url, engine = own_db_url, make_engine(own_db_url)
    with engine.connect() as conn:
        diff = compare_metadata(MigrationContext.configure(conn), Base.metadata)
    assert diff == []
    downgrade(db_url)
    assert set(inspect(make_engine(db_url)).get_table_names()) <= {"alembic_version"}
    upgrade(db_url)
    assert {"sweep", "config", "trial", "sweep_config", "sweep_trial"} <= set(
        inspect(make_engine(db_url)).get_table_names())
    engine.dispose()


def test_migration_0002_keeps_the_stored_trials_of_revision_0001_reusable(own_db_url):
    """A database of revision 0001 (hashes without the results version, CATV without
    greedy_type) comes out of the migration hashing as expand hashes now: a sweep submitted
    again finds all its finished trials."""
    db_url, engine = own_db_url, make_engine(own_db_url)
    sessions = make_sessionmaker(engine)
    grid = {"epsilon": [0.0, 0.1]}
    first = submit(sessions, grid=grid, seeds=2)
    submit(sessions, algorithm="ac", grid={"alpha_w": [0.01, 0.1]}, seeds=2)
    assert len(run_all(sessions)) == 8
    downgrade(db_url, "0001")

    def hash_of_revision_0001(c):
        old = {k: v for k, v in c["params"].items() if k not in ("greedy_type", "type_target", "shared_critic")}
        fields = {"env": c["env"], "algorithm": c["algorithm"], "params": old, "steps": c["steps"],
                  "curve_points": c["curve_points"]}
        return hashlib.sha256(json.dumps(fields, sort_keys=True, separators=(",", ":")).encode()).hexdigest()

    with engine.connect() as conn:
        rows = [dict(r._mapping) for r in conn.execute(text("SELECT * FROM config"))]
    assert "results_version" not in rows[0]
    for row in rows:
        row["params"] = json.loads(row["params"]) if isinstance(row["params"], str) else row["params"]
        assert "greedy_type" not in row["params"]
        expanded = expand(SweepSpec(name="x", env=row["env"], algorithm=row["algorithm"], steps=row["steps"],
                                    curve_points=row["curve_points"], params=row["params"], seeds=1), 10)[0][0]
        assert row["hash"] == hash_of_revision_0001(expanded.__dict__)
    upgrade(db_url)
    again = submit(sessions, grid=grid, seeds=2)
    submit(sessions, algorithm="ac", grid={"alpha_w": [0.01, 0.1]}, seeds=2)
    assert run_all(sessions) == []
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=again) == queue.progress(session=session, sweep_id=first)
    engine.dispose()


def test_migration_0003_keeps_the_stored_trials_of_revision_0002_reusable(own_db_url):
    """CATV and double_ac trials stored before the type choosers (type_target, shared_critic)
    are found again by the same sweeps after the migration, and a downgrade refuses
    configurations that revision 0002 cannot hold."""
    db_url, engine = own_db_url, make_engine(own_db_url)
    sessions = make_sessionmaker(engine)
    specs = [{"grid": {"epsilon": [0.0, 0.1]}}, {"algorithm": "double_ac", "grid": {"alpha_w": [0.01, 0.1]}}]
    firsts = [submit(sessions, seeds=2, **s) for s in specs]
    assert len(run_all(sessions)) == 8
    downgrade(db_url, "0002")
    with engine.connect() as conn:
        rows = conn.execute(text("SELECT params FROM config"))
        stored = [json.loads(p) if isinstance(p, str) else p for (p,) in rows]
    assert stored and not any({"type_target", "shared_critic"} & set(p) for p in stored)
    upgrade(db_url)
    agains = [submit(sessions, seeds=2, **s) for s in specs]
    assert run_all(sessions) == []
    with session_scope(sessions) as session:
        for first, again in zip(firsts, agains, strict=True):
            assert queue.progress(session=session, sweep_id=again) == queue.progress(session=session, sweep_id=first)
    submit(sessions, seeds=1, grid={"type_target": ["chosen"]})
    with pytest.raises(RuntimeError, match="cannot downgrade: 1 configurations with a type chooser"):
        downgrade(db_url, "0002")
    engine.dispose()


def test_migration_0005_keeps_the_stored_thesis_double_ac_trials_reusable(own_db_url):
    """thesis_double_ac trials stored before its four actor switches are found again by the same
    sweep after the migration; a downgrade refuses a configuration with one of them off."""
    db_url, engine = own_db_url, make_engine(own_db_url)
    sessions = make_sessionmaker(engine)
    spec = {"env": "cartpole", "algorithm": "thesis_double_ac", "steps": 30, "grid": {"alpha_w_hat": [0.01, 0.1]}}
    first = submit(sessions, seeds=2, **spec)
    assert len(run_all(sessions)) == 4
    downgrade(db_url, "0004")
    with engine.connect() as conn:
        rows = conn.execute(text("SELECT params FROM config"))
        stored = [json.loads(p) if isinstance(p, str) else p for (p,) in rows]
    assert stored and not any("shared_range" in p for p in stored)
    upgrade(db_url)
    again = submit(sessions, seeds=2, **spec)
    assert run_all(sessions) == []
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=again) == queue.progress(session=session, sweep_id=first)
    submit(sessions, seeds=1, **{**spec, "grid": {"shared_range": [False]}})
    with pytest.raises(RuntimeError, match="cannot downgrade: 1 thesis_double_ac configurations"):
        downgrade(db_url, "0004")
    engine.dispose()


def test_a_worker_runs_only_the_trials_of_its_results_version(sessions, monkeypatch):
    submit(sessions, seeds=2)
    monkeypatch.setattr(queue, "RESULTS_VERSION", core.RESULTS_VERSION + 1)
    assert run_all(sessions) == []
    monkeypatch.undo()
    assert len(run_all(sessions)) == 2


def test_progress_counts_the_pending_trials_of_another_results_version(sessions, monkeypatch):
    sid = submit(sessions, seeds=3, grid={"epsilon": [0.0, 0.1]})
    assert len(run_all(sessions, batch=2)) == 6
    sid2 = submit(sessions, seeds=5, grid={"epsilon": [0.0, 0.1]})  # 4 more trials, pending
    monkeypatch.setattr(queue, "RESULTS_VERSION", core.RESULTS_VERSION + 1)  # an upgraded service
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=sid)["pending_other_version"] == 0  # all done
        p = queue.progress(session=session, sweep_id=sid2)
    assert (p["pending"], p["done"], p["pending_other_version"]) == (4, 6, 4)
    monkeypatch.undo()
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=sid2)["pending_other_version"] == 0


def test_sqlite_runs_in_wal_mode_with_foreign_keys(tmp_path):
    url = f"sqlite:///{tmp_path / 'x.db'}"
    upgrade(url)
    with make_engine(url).connect() as conn:
        assert conn.exec_driver_sql("PRAGMA journal_mode").scalar() == "wal"
        assert conn.exec_driver_sql("PRAGMA foreign_keys").scalar() == 1
        assert conn.exec_driver_sql("PRAGMA busy_timeout").scalar() > 0


def test_enqueue_expands_the_grid(sessions):
    sid = submit(sessions, grid={"epsilon": [0.0, 0.1], "alpha_r": [0.01, 0.05, 0.1]}, seeds=4)
    with session_scope(sessions) as session:
        p = queue.progress(session=session, sweep_id=sid)
        assert p == {"pending": 24, "running": 0, "done": 0, "failed": 0, "cancelled": 0, "total": 24,
                     "pending_other_version": 0}
        rows = results.summaries(session=session, sweep_id=sid)
    assert [(r["params"]["epsilon"], r["params"]["alpha_r"]) for r in rows] == [
        (0.0, 0.01), (0.0, 0.05), (0.0, 0.1), (0.1, 0.01), (0.1, 0.05), (0.1, 0.1)]
    assert rows[0]["params"]["lambda_w"] == 0.9375  # resolved, defaults included
    assert all(r["n"] == 0 and r["mean"] is None for r in rows)


def _claim_loop(url, worker, out, batch=7, ready=None):
    sessions = make_sessionmaker(make_engine(url))
    if ready is not None:  # start together: on a busy machine one could finish before the other began
        ready.wait(timeout=60)
    while True:
        with session_scope(sessions) as session:
            got = queue.claim_pending_trials(session=session, worker=worker, limit=batch, lease_seconds=60)
        if not got:
            break
        if ready is not None and not out:
            # and go on together after a first claim each: SQLite's lock is not fair, and on a fast
            # machine one thread took all 2,000 while the other's busy handler slept
            ready.wait(timeout=60)
        out.extend(c.trial_id for c in got)


def _claim_process(url, worker, conn, ready):
    ids = []
    _claim_loop(url, worker, ids, ready=ready)
    conn.send(ids)
    conn.close()


def test_two_dispatchers_claim_disjoint_sets_covering_everything(db_url, sessions, engine):
    submit(sessions, grid={"alpha_r": [0.001 * (i + 1) for i in range(100)]}, seeds=20)  # 2,000 trials
    if engine.dialect.name == "sqlite":  # threads on SQLite
        got, ready = [[], []], threading.Barrier(2)
        threads = [threading.Thread(target=_claim_loop, args=(db_url, f"w{i}", got[i], 7, ready)) for i in range(2)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
    else:  # separate processes on PostgreSQL
        ctx = mp.get_context("spawn")
        pipes, ready = [ctx.Pipe() for _ in range(2)], ctx.Barrier(2)
        procs = [ctx.Process(target=_claim_process, args=(db_url, f"w{i}", pipes[i][1], ready)) for i in range(2)]
        for p in procs:
            p.start()
        got = [pipes[i][0].recv() for i in range(2)]
        for p in procs:
            p.join()
    a, b = set(got[0]), set(got[1])
    assert len(got[0]) == len(a) and len(got[1]) == len(b)
    assert not a & b
    with session_scope(sessions) as session:
        everything = set(session.scalars(select(Trial.id)))
    assert a | b == everything and len(everything) == 2000
    assert a and b  # both really took part


def test_a_result_reported_twice_is_stored_once(sessions):
    submit(sessions, seeds=2)
    with session_scope(sessions) as session:
        c = queue.claim_pending_trials(session=session, worker="w", limit=1, lease_seconds=60)[0]
    first = core.run_trial(c.env, c.algorithm, c.params, c.steps, c.seed, c.curve_points)
    other = core.TrialResult(-1.0, 99, np.zeros(4), 200, 1.0)
    with session_scope(sessions) as session:
        assert queue.record_result(session=session, trial_id=c.trial_id, result=first)
    with session_scope(sessions) as session:
        assert not queue.record_result(session=session, trial_id=c.trial_id, result=other)
        t = session.get(Trial, c.trial_id)
        assert (t.status, t.total_return, t.events) == ("done", first.total_return, first.events)
        assert np.array_equal(np.frombuffer(t.curve, "<f8"), first.curve)


def test_expired_lease_is_rerun_once(sessions):
    sid = submit(sessions, seeds=3)
    with session_scope(sessions) as session:
        lost = queue.claim_pending_trials(session=session, worker="dead", limit=2, lease_seconds=1)
    with session_scope(sessions) as session:  # not yet expired: nothing returns
        assert queue.requeue_expired(session=session) == 0
    with session_scope(sessions) as session:
        assert queue.requeue_expired(session=session, now=utcnow() + timedelta(seconds=5)) == 2
    ran = run_all(sessions, worker="alive")
    assert len(ran) == 3  # the two lost ones and the one never claimed
    # the dead dispatcher wakes up and reports late: nothing changes
    for c in lost:
        late = core.TrialResult(123.0, 1, np.zeros(4), 200, 1.0)
        with session_scope(sessions) as session:
            assert not queue.record_result(session=session, trial_id=c.trial_id, result=late)
    with session_scope(sessions) as session:
        done = session.execute(select(Trial.config_id, Trial.seed, Trial.attempts, Trial.total_return)
                               .where(Trial.status == TrialStatus.done)).all()
        assert len(done) == 3 == len({(r.config_id, r.seed) for r in done})
        assert sorted(r.attempts for r in done) == [1, 2, 2]
        assert all(r.total_return != 123.0 for r in done)
        assert queue.progress(session=session, sweep_id=sid)["done"] == 3


def test_failure_is_recorded_and_the_rest_goes_on(sessions):
    sid = submit(sessions, seeds=3)
    with session_scope(sessions) as session:
        c = queue.claim_pending_trials(session=session, worker="w", limit=1, lease_seconds=60)[0]
        assert queue.record_failure(session=session, trial_id=c.trial_id, error="ZeroDivisionError: boom")
    run_all(sessions)
    with session_scope(sessions) as session:
        assert session.get(Trial, c.trial_id).error == "ZeroDivisionError: boom"
        assert queue.progress(session=session, sweep_id=sid)["failed"] == 1
        assert queue.refresh_sweep_status(session=session, sweep_id=sid) == "failed"


def test_top_up_reuses_finished_trials(sessions):
    grid = {"alpha_r": [0.0005, 0.05]}
    first = submit(sessions, env="cartpole", steps=300, grid=grid, seeds=10, name="ten")
    assert len(run_all(sessions)) == 20
    second = submit(sessions, env="cartpole", steps=300, grid=grid, seeds=30, name="thirty")
    ran = run_all(sessions)
    assert len(ran) == 40 and all(seed >= 10 for _, seed in ran)  # only the missing seeds
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=first)["done"] == 20
        assert queue.progress(session=session, sweep_id=second)["done"] == 60
        assert queue.refresh_sweep_status(session=session, sweep_id=second) == "done"
        summary = results.summaries(session=session, sweep_id=second)
        table = results.significance(session=session, sweep_id=second)
        samples = {s.config_id: s for s in results.sweep_samples(session=session, sweep_id=second)}
        n_trials = session.scalar(select(func.count()).select_from(Trial))
    assert n_trials == 60  # nothing stored twice
    with session_scope(sessions) as session:  # every trial done already: the sweep it returns says so
        again = enqueue(session, env="cartpole", steps=300, grid=grid, seeds=30, name="again")
        assert (again.status, again.finished_at is not None) == ("done", True)
    for row in summary:
        x = samples[row["config_id"]].returns
        assert row["n"] == 30 and row["mean"] == pytest.approx(np.mean(x), rel=1e-12)
        assert row["se"] == pytest.approx(sp.sem(x), rel=1e-12)
    (row,) = table
    a, b = samples[row["a"]].returns, samples[row["b"]].returns
    assert row["p_value"] == sp.ttest_ind(a, b, equal_var=row["equal_var"]).pvalue
    var_test = sp.bartlett if row["variance_test"] == "bartlett" else sp.levene
    assert row["variance_p"] == var_test(a, b).pvalue
    # every stored result is core.run_trial with the stored parameters
    with session_scope(sessions) as session:
        t = session.scalars(select(Trial).where(Trial.seed == 17)).first()
        again = core.run_trial("cartpole", "catv", t.config.params, 300, 17, 4)
        assert t.total_return == again.total_return and t.events == again.events


def test_trials_have_their_parents_and_lie_in_grid_order(sessions):
    """What the dropped foreign keys (migration 0006) held, after overlapping sweeps, a
    top-up and a cancel: every trial has its configuration, every membership its sweep and
    trial; and a sweep's new trials are numbered configuration by configuration in grid order."""
    first = submit(sessions, grid={"alpha_r": [0.5, 0.05]}, seeds=3, name="first")
    second = submit(sessions, grid={"alpha_r": [0.05, 0.005, 0.5]}, seeds=5, name="second")
    with session_scope(sessions) as session:
        queue.cancel_sweep(session=session, sweep_id=first)
        orphans = session.execute(text(
            "SELECT (SELECT count(*) FROM trial WHERE config_id NOT IN (SELECT id FROM config)),"
            " (SELECT count(*) FROM sweep_trial WHERE sweep_id NOT IN (SELECT id FROM sweep)),"
            " (SELECT count(*) FROM sweep_trial WHERE trial_id NOT IN (SELECT id FROM trial))")).one()
        rows = session.execute(text(
            "SELECT c.params, t.seed FROM trial t JOIN config c ON c.id = t.config_id ORDER BY t.id")).all()
    assert tuple(orphans) == (0, 0, 0)
    order = [(json.loads(p) if isinstance(p, str) else p)["alpha_r"] for p, _ in rows]
    seeds = [seed for _, seed in rows]
    assert order == [0.5] * 3 + [0.05] * 3 + [0.05] * 2 + [0.005] * 5 + [0.5] * 2
    assert seeds == [0, 1, 2] * 2 + [3, 4] + [0, 1, 2, 3, 4] + [3, 4]
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=second)["total"] == 15


def test_cancel_stops_pending_but_keeps_trials_another_sweep_needs(sessions):
    grid = {"alpha_r": [0.0005, 0.05]}
    keep = submit(sessions, grid=grid, seeds=2, name="keep")
    gone = submit(sessions, grid={"alpha_r": [0.0005, 0.05, 0.5]}, seeds=4, name="gone")
    with session_scope(sessions) as session:
        cancelled = queue.cancel_sweep(session=session, sweep_id=gone)
    assert cancelled == 12 - 4  # the 4 trials of "keep" stay pending
    ran = run_all(sessions)
    assert len(ran) == 4
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=gone)["cancelled"] == 8
        assert queue.refresh_sweep_status(session=session, sweep_id=gone) == "cancelled"
        assert queue.refresh_sweep_status(session=session, sweep_id=keep) == "done"
    # a later sweep over cancelled work brings it back
    again = submit(sessions, grid={"alpha_r": [0.5]}, seeds=4, name="again")
    assert len(run_all(sessions)) == 4
    with session_scope(sessions) as session:
        assert queue.progress(session=session, sweep_id=again)["done"] == 4


def test_compare_two_sweeps_and_best(sessions):
    a = submit(sessions, env="cartpole", steps=300, grid={"alpha_r": [0.0005, 0.05]}, seeds=5, name="a")
    b = submit(sessions, env="cartpole", steps=300, algorithm="ac", grid={"alpha_r": [0.0005, 0.05, 0.5]},
               seeds=5, name="b")
    run_all(sessions)
    with session_scope(sessions) as session:
        out = results.compare_sweeps(session=session, sweep_a=a, sweep_b=b)
        sa = {s.config_id: s.returns for s in results.sweep_samples(session=session, sweep_id=a)}
        sb = {s.config_id: s.returns for s in results.sweep_samples(session=session, sweep_id=b)}
        curves = results.curves(session=session, sweep_id=a)
    assert len(out["rows"]) == 6
    best_a = max(sa, key=lambda k: np.mean(sa[k]))
    best_b = max(sb, key=lambda k: np.mean(sb[k]))
    assert (out["best"]["a"], out["best"]["b"]) == (best_a, best_b)
    assert len(curves) == 2 and len(curves[0]["mean"]) == 4 and curves[0]["n"] == 5


@pytest.mark.postgres
def test_postgres_connections_survive_a_server_side_drop(pg_database):
    # what a restarted server does to a pool: every connection it held is gone
    engine = make_engine(pg_database)
    with engine.connect() as conn:
        assert conn.exec_driver_sql("SELECT 1").scalar() == 1
    with make_engine(pg_database).connect() as admin:
        admin.exec_driver_sql(
            "SELECT pg_terminate_backend(pid) FROM pg_stat_activity "
            "WHERE datname = current_database() AND pid <> pg_backend_pid()")
        admin.commit()
    with engine.connect() as conn:  # pre-ping finds the dead connection and opens a new one
        assert conn.exec_driver_sql("SELECT 1").scalar() == 1
    engine.dispose()


@pytest.mark.postgres
@pytest.mark.parametrize("own_db_url", ["postgres"], indirect=True)  # PostgreSQL's planner
def test_a_large_sweep_on_postgres_is_claimed_through_the_pending_index(own_db_url):
    """A large sweep renews the planner's statistics of every table a claim joins: believing the
    new configurations a few dozen rows, it would sort every pending trial at each claim."""
    sessions = make_sessionmaker(make_engine(own_db_url))
    grid = {"alpha_r": [1e-5 * (i + 1) for i in range(50)], "alpha_w": [1e-5 * (i + 1) for i in range(20)]}
    seeds = 60
    assert 50 * 20 * seeds >= queue.ANALYZE_AFTER  # large enough for enqueue to renew the statistics
    submit(sessions, seeds=seeds, grid=grid)
    with session_scope(sessions) as session:
        connection = session.connection()
        claim = queue._CLAIM.compile(dialect=connection.dialect)
        plan = "\n".join(row[0] for row in connection.exec_driver_sql(f"EXPLAIN {claim}", {
            **claim.params, "c_version": core.RESULTS_VERSION, "c_limit": 500, "c_worker": "w", "c_now": utcnow(),
            "c_until": utcnow()}))
    assert "ix_trial_pending" in plan and "Sort" not in plan, plan
