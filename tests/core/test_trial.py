"""run_trial: reproducible across processes, seed-sensitive, and strict about its inputs."""

import json
import subprocess
import sys

import numpy as np
import pytest

import core
from core.params import ParameterError, resolve_params

SCRIPT = """
import json, sys
import core
out = []
for env, alg in [("cartpole", "double_ac"), ("mountaincar", "catv"), ("cartpole", "ac")]:
    r = core.run_trial(env, alg, {"truncated": True}, 1500, 3, 15)
    out.append([r.total_return, r.events, r.curve.tolist(), r.steps])
print(json.dumps(out))
"""


def _in_fresh_process():
    done = subprocess.run([sys.executable, "-c", SCRIPT], capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


def test_identical_in_two_separate_processes():
    first, second = _in_fresh_process(), _in_fresh_process()
    assert first == second  # JSON floats round-trip exactly: bit-identical
    here = core.run_trial("cartpole", "double_ac", {"truncated": True}, 1500, 3, 15)
    assert [here.total_return, here.events, here.curve.tolist(), here.steps] == first[0]


def test_different_seeds_differ():
    curves = {tuple(core.run_trial("cartpole", "catv", {}, 2000, seed, 20).curve) for seed in range(5)}
    assert len(curves) == 5


def test_result_fields():
    r = core.run_trial("mountaincar", "ac", {}, 1000, 0, curve_points=7)
    assert r.steps == 1000 and r.curve.shape == (7,) and r.seconds > 0
    assert r.total_return == -1000.0 + r.events  # reward -1 but on goals
    assert r.curve[-1] == r.total_return / 1000


@pytest.mark.parametrize("algorithm", ["catv", "thesis_catv"])
def test_a_trial_keeps_the_cpu_time_of_its_steps_beside_their_wall_time(algorithm):
    params = {"alpha_r": 0.05, "epsilon": 0.1, "alpha_theta": 0.01, "alpha_w": 0.01, "lambda_theta": 0.75,
              "lambda_w": 0.9375, "truncated": False} if algorithm == "thesis_catv" else {}
    r = core.run_trial("mountaincar", algorithm, params, 20_000, 0, curve_points=7)
    assert 0 < r.cpu_seconds <= r.seconds * 1.05 + 0.01  # a thread's CPU time cannot outrun its wall time


class Clock:
    """``time.perf_counter`` and ``time.thread_time`` that move only when told to."""

    def __init__(self) -> None:
        self.now = 0.0

    def perf_counter(self) -> float:
        return self.now

    thread_time = perf_counter


def test_numbas_compiling_is_no_part_of_a_trials_time(monkeypatch):
    from numba.core.compiler_lock import global_compiler_lock

    import core.trial

    clock = Clock()
    monkeypatch.setattr(core.trial, "time", clock)

    def steps() -> str:
        clock.now += 1.0
        with global_compiler_lock:  # as numba holds it to compile a loop or load it from the cache
            clock.now += 10.0
            with global_compiler_lock:  # and again inside (it is re-entrant): counted once
                clock.now += 5.0
        clock.now += 2.0
        return "out"

    assert core.trial.timed(steps) == ("out", 3.0, 3.0)


FIRST_TRIAL = """
import json, time
from numba.core import event
import core
with event.install_recorder("numba:compiler_lock") as held:
    start = time.perf_counter()
    r = core.run_trial("cartpole", "ac", None, 100, 0, 10)
    whole = time.perf_counter() - start
print(json.dumps([len(held.buffer), whole, r.seconds]))
"""


def test_a_process_first_trial_leaves_out_the_loading_of_its_loop():
    core.run_trial("cartpole", "ac", None, 100, 0, 10)  # compiled and cached here, if it was not yet
    done = subprocess.run([sys.executable, "-c", FIRST_TRIAL], capture_output=True, text=True, check=True)
    events, whole, seconds = json.loads(done.stdout)
    assert events >= 2  # a new process takes numba's lock to load the cached loop: what ``timed`` leaves out
    assert 0 < seconds < whole


@pytest.mark.parametrize(
    ("env", "algorithm", "params", "name"),
    [
        ("cartpole", "ac", {"alpha_thta": 0.1}, "alpha_thta"),
        ("cartpole", "ac", {"epsilon": 0.1}, "epsilon"),  # catv's, not ac's
        ("cartpole", "catv", {"alpha_theta_hat": 0.1}, "alpha_theta_hat"),
        ("mountaincar", "ac", {"force_mag": 2.0}, "force_mag"),
        ("cartpole", "ac", {"alpha_w": 0.0}, "alpha_w"),
        ("cartpole", "ac", {"alpha_w": float("inf")}, "alpha_w"),
        ("cartpole", "ac", {"alpha_r": -1}, "alpha_r"),
        ("cartpole", "ac", {"lambda_w": 1.0}, "lambda_w"),
        ("cartpole", "ac", {"lambda_theta": -0.1}, "lambda_theta"),
        ("cartpole", "catv", {"epsilon": 1.5}, "epsilon"),
        ("cartpole", "catv", {"n_types": 0}, "n_types"),
        ("cartpole", "catv", {"n_types": 2.5}, "n_types"),
        ("cartpole", "ac", {"n_types": 2}, "n_types"),
        ("cartpole", "ac", {"truncated": "yes"}, "truncated"),
        ("cartpole", "ac", {"alpha_w": "0.1"}, "alpha_w"),
        ("cartpole", "ac", {"alpha_w": True}, "alpha_w"),
        ("cartpole", "ac", {"actor_step_scaling": "natural"}, "actor_step_scaling"),
        ("cartpole", "ac", {"low_x": 5.0}, "high_x"),
        ("cartpole", "ac", {"offsets": 64, "tiles_theta": 100}, "offsets"),  # too many weights
        ("nowhere", "ac", {}, "env"),
        ("cartpole", "sarsa", {}, "algorithm"),
    ],
)
def test_bad_parameters_are_refused_by_name(env, algorithm, params, name):
    with pytest.raises(ParameterError) as err:
        resolve_params(env, algorithm, params)
    assert err.value.name == name
    assert name in str(err.value)


@pytest.mark.parametrize(("field", "value"), [("steps", 0), ("steps", 1.5), ("seed", -1),
                                              ("curve_points", 0), ("curve_points", 2000)])
def test_bad_trial_arguments_are_refused(field, value):
    args = {"steps": 1000, "seed": 0, "curve_points": 10, field: value}
    with pytest.raises(ParameterError, match=field):
        core.run_trial("cartpole", "ac", {}, **args)


def test_resolved_parameters_are_complete():
    r = resolve_params("cartpole", "double_ac", {"alpha_r": 1})
    assert r["alpha_r"] == 1.0 and isinstance(r["alpha_r"], float)
    assert r["force_mag"] == 1.0 and r["offsets"] == 10 and r["tiles_x_dot"] == 20
    assert r["alpha_theta_hat"] == 0.01 and "epsilon" not in r
    assert resolve_params("cartpole", "ac")["n_types"] == 1
    assert list(r) == sorted(r)
    # resolving is idempotent: the stored parameters reproduce the trial
    assert resolve_params("cartpole", "double_ac", r) == r
    np.testing.assert_equal(
        core.run_trial("cartpole", "double_ac", r, 500, 1, 5).curve,
        core.run_trial("cartpole", "double_ac", {"alpha_r": 1}, 500, 1, 5).curve,
    )


def test_a_resolved_set_runs_again_as_stored_with_every_option():
    """What the store keeps (the resolved set, defaults included) is what a worker runs: it
    must pass validation again, for the type choosers too."""
    for algorithm, params in (("double_ac", {"shared_critic": True}), ("catv", {"type_target": "chosen"})):
        stored = resolve_params("mountaincar", algorithm, params)
        assert resolve_params("mountaincar", algorithm, stored) == stored
    with pytest.raises(ParameterError, match="alpha_w_hat: does not apply with shared_critic"):
        resolve_params("cartpole", "double_ac", {"shared_critic": True, "alpha_w_hat": 0.01})
