"""Trials keep their results from one version of core to the next.

A results database reuses a stored trial whenever the same configuration and seed come
again, so a change to core that alters any trial's arithmetic (a new summation order,
say) would mix two versions' numbers in one table. These fingerprints -- every step's
action type and action, and the curve -- were taken from the code that computed the
committed reports (docs/results); a speed-up must leave them as they are. If one fails
on purpose, bump ``core.RESULTS_VERSION`` (new configurations' hashes then differ from the
stored ones, and the trials run again) and take the new fingerprints.

The types and events are compared exactly, the totals to 12 significant digits, the actions and the
curve to 10: their last bits can depend on the machine's C library, which picks its exp, cos and pow
by the CPU's features (``test_another_variant_of_the_math_library_has_the_same_fingerprints``).
Until the trace decays were computed by that library's pow (``core.traces.decays``) they were
NumPy's, which uses AVX-512 routines on a CPU that has them: the same commit's bytes differed
between an Intel Xeon and an AMD EPYC, and one trial's failures (below).
"""

import hashlib
import os
import subprocess
import sys

import numpy as np
import pytest

from core.trial import RESULTS_VERSION, run_trial_recorded

VERSION = 1  # the results version these fingerprints belong to

CASES = [
    ("cartpole", "ac", {}, 3000, -69.0, 69, "f0414ed439030960"),
    ("cartpole", "catv", {"truncated": True}, 3000, -79.0, 79, "bc12982ba084959f"),
    # -48 on the Intel Xeon that computed the committed reports (the trace decays by NumPy's AVX-512
    # power, the likeliest cause); -56 wherever the decays are the C library's pow, as they are now
    ("cartpole", "double_ac", {"lambda_theta": 0.9375, "n_types": 3}, 3000, -56.0, 56, "e40765ffb85a30c9"),
    ("mountaincar", "ac", {"alpha_w": 0.01, "alpha_theta": 0.1, "lambda_theta": 0}, 20000, -20000.0, 0,
     "9ff78689d6e5f969"),
    ("mountaincar", "catv", {"alpha_w": 0.01, "alpha_theta": 0.01, "alpha_r": 0.0005, "lambda_theta": 0}, 20000,
     -19997.0, 3, "917b9cf1cd93783e"),
    ("mountaincar", "double_ac", {"truncated": True, "type_features": "weighted"}, 20000, -20000.0, 0,
     "05ad4ddf3cbba840"),
    # types that switch often (thousands of times), with the actor steps that do not need
    # an unchosen type's preferences (lambda_theta 0, or no variance scaling)
    ("mountaincar", "catv", {"n_types": 3, "epsilon": 0.2, "lambda_theta": 0, "alpha_theta": 0.1, "alpha_w": 0.05},
     20000, -20000.0, 0, "4bbc553bda55c1b7"),
    ("mountaincar", "double_ac", {"lambda_theta": 0, "alpha_theta_hat": 0.05}, 20000, -19997.0, 3,
     "35f3ce60d8e9fc9e"),
    ("cartpole", "catv", {"n_types": 3, "epsilon": 0.3, "actor_step_scaling": "none"}, 3000, -81.0, 81,
     "b75fd255081dedc2"),
    ("cartpole", "double_ac", {"n_types": 3, "actor_step_scaling": "none", "alpha_theta_hat": 0.05}, 3000, -94.0, 94,
     "ce5da48ceffc64a7"),
    # the problems added later (design §1), taken from the code that computed docs/results/next; trials
    # that the other variant of the C library keeps (the acrobot is chaotic: where an arm swings up, the last
    # bits of a cos decide when, and such trials' fingerprints are the library's)
    ("pendulum", "ac", {"lambda_theta": 0}, 5000, -22546.467538738638, 209, "690445b71ba2024c"),
    ("pendulum", "catv", {"lambda_theta": 0, "alpha_w": 0.001, "alpha_theta": 0.01}, 5000, -35641.6000523573, 196,
     "9c4f3aa34d8f5104"),
    ("pendulum", "double_ac", {"lambda_theta": 0}, 5000, -40510.33946662458, 0, "6b0144942c263e17"),
    ("pendulum", "catv", {"lambda_theta": 0, "type_target": "chosen", "alpha_w": 0.01}, 5000, -34564.614329991935,
     191, "c4b518a350718bd6"),
    ("acrobot", "ac", {"lambda_theta": 0, "alpha_w": 0.01}, 5000, -5000.0, 0, "e70bd94236b3a5e4"),
    ("acrobot", "catv", {"lambda_theta": 0, "alpha_w": 0.01, "alpha_theta": 0.01, "truncated": True}, 5000, -5000.0,
     0, "97e88029461d1c59"),
    ("acrobot", "double_ac", {"lambda_theta": 0.9375}, 5000, -5000.0, 0, "3c5377c51c13a304"),
]


@pytest.mark.parametrize(("env", "algorithm", "params", "steps", "total", "events", "fingerprint"), CASES,
                         ids=[f"{c[0]}-{c[1]}" for c in CASES])
def test_results_are_those_of_the_committed_reports(env, algorithm, params, steps, total, events, fingerprint):
    result, record = run_trial_recorded(env, algorithm, params, steps, 11, 20, record=True)
    # pendulum's rewards are not whole numbers: their sum's last bits are the C library's
    assert (result.total_return, result.events) == (pytest.approx(total, rel=1e-12, abs=0), events)
    assert fingerprint_of(record, result.curve) == fingerprint


def fingerprint_of(record: np.ndarray, curve: np.ndarray) -> str:
    """Every step's type and action and the curve, to 10 significant digits (the types exactly)."""
    text = "\n".join(np.char.mod("%.10g", np.concatenate([record.ravel(), curve])))
    return hashlib.sha256(text.encode()).hexdigest()[:16]


FINGERPRINTS = """
import hashlib, sys
sys.path.insert(0, {tests!r})
from test_golden import CASES, fingerprint_of
from core.trial import run_trial_recorded
for env, algorithm, params, steps, *_ in CASES:
    result, record = run_trial_recorded(env, algorithm, params, steps, 11, 20, record=True)
    print(hashlib.sha256(record.tobytes() + result.curve.tobytes()).hexdigest(), fingerprint_of(record, result.curve))
"""


def test_another_variant_of_the_math_library_has_the_same_fingerprints():
    """glibc without its FMA routines (the tunable masks the CPU feature) computes other last bits
    for some of these trials; their fingerprints stay."""
    tests = os.path.dirname(__file__)

    def run(extra: dict[str, str]) -> list[list[str]]:
        out = subprocess.run([sys.executable, "-c", FINGERPRINTS.format(tests=tests)], env={**os.environ, **extra},
                             capture_output=True, text=True, check=True).stdout
        return [line.split() for line in out.splitlines()]

    plain, masked = run({}), run({"GLIBC_TUNABLES": "glibc.cpu.hwcaps=-FMA,-AVX2"})
    assert [f for _, f in plain] == [f for _, f in masked] == [c[-1] for c in CASES]
    if " fma " in open("/proc/cpuinfo").read().replace("\n", " "):  # else the tunable changes nothing
        assert any(a != b for (a, _), (b, _) in zip(plain, masked, strict=True))  # bytes that did differ


def test_the_fingerprints_are_those_of_the_current_results_version():
    assert RESULTS_VERSION == VERSION
