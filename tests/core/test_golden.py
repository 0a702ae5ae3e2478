"""Trials keep their results from one version of core to the next.

A results database reuses a stored trial whenever the same configuration and seed come
again, so a change to core that alters any trial's arithmetic (a new summation order,
say) would mix two versions' numbers in one table. These fingerprints -- every step's
action type and action, and the curve -- were taken from the code that computed the
committed reports (docs/results); a speed-up must leave them as they are. If one fails
on purpose, bump ``core.RESULTS_VERSION`` (new configurations' hashes then differ from the
stored ones, and the trials run again) and take the new fingerprints.
"""

import hashlib

import pytest

from core.trial import RESULTS_VERSION, run_trial_recorded

VERSION = 1  # the results version these fingerprints belong to

CASES = [
    ("cartpole", "ac", {}, 3000, -69.0, 69, "6e0f4892356bcf82"),
    ("cartpole", "catv", {"truncated": True}, 3000, -79.0, 79, "4fff60448a124f19"),
    ("cartpole", "double_ac", {"lambda_theta": 0.9375, "n_types": 3}, 3000, -48.0, 48, "fb98b74df308aaa3"),
    ("mountaincar", "ac", {"alpha_w": 0.01, "alpha_theta": 0.1, "lambda_theta": 0}, 20000, -20000.0, 0,
     "07d0e0912a201306"),
    ("mountaincar", "catv", {"alpha_w": 0.01, "alpha_theta": 0.01, "alpha_r": 0.0005, "lambda_theta": 0}, 20000,
     -19997.0, 3, "feca333349ed8979"),
    ("mountaincar", "double_ac", {"truncated": True, "type_features": "weighted"}, 20000, -20000.0, 0,
     "73f7d4faac94e8be"),
    # types that switch often (thousands of times), with the actor steps that do not need
    # an unchosen type's preferences (lambda_theta 0, or no variance scaling)
    ("mountaincar", "catv", {"n_types": 3, "epsilon": 0.2, "lambda_theta": 0, "alpha_theta": 0.1, "alpha_w": 0.05},
     20000, -20000.0, 0, "4026fdc12897dee4"),
    ("mountaincar", "double_ac", {"lambda_theta": 0, "alpha_theta_hat": 0.05}, 20000, -19997.0, 3,
     "5fbe056be6bb45d0"),
    ("cartpole", "catv", {"n_types": 3, "epsilon": 0.3, "actor_step_scaling": "none"}, 3000, -81.0, 81,
     "eefce34f489b16f5"),
    ("cartpole", "double_ac", {"n_types": 3, "actor_step_scaling": "none", "alpha_theta_hat": 0.05}, 3000, -94.0, 94,
     "405ed4a95be2b4e2"),
]


@pytest.mark.parametrize(("env", "algorithm", "params", "steps", "total", "events", "fingerprint"), CASES,
                         ids=[f"{c[0]}-{c[1]}" for c in CASES])
def test_results_are_those_of_the_committed_reports(env, algorithm, params, steps, total, events, fingerprint):
    result, record = run_trial_recorded(env, algorithm, params, steps, 11, 20, record=True)
    assert (result.total_return, result.events) == (total, events)
    assert hashlib.sha256(record.tobytes() + result.curve.tobytes()).hexdigest()[:16] == fingerprint


def test_the_fingerprints_are_those_of_the_current_results_version():
    assert RESULTS_VERSION == VERSION
