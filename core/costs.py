"""What a trial costs: for packing small trials into Ray tasks of about the same work, and
for the estimate of a sweep's work that a submit prints before anything runs.

A trial's time is a set-up (its parameters resolved, its learners built, its result sent)
plus a cost per step that depends on the environment and the algorithm -- and on what the
agent learns, which no table knows in advance: so both are learnt from the trials that
finish (an exponentially weighted mean, quick to follow a sweep whose agents speed up or
slow down), starting from what the database's finished trials measured (``from_observed``) or, on an
empty one, from priors measured on the thesis' own configurations on 2-core machines of ours.

Priors hold for the kind of CPU they were measured on, and not by one factor: on a Zen 3 the
thesis' trials took 1.70-2.27 times their time on a Zen 5 by kind (cart pole's double actor-critic
least, mountain car's AC most).  So each kind of CPU the sweeps have run on has priors of its own
(``PRIORS``, by the name of the CPU numba compiles for), at the speed full reproductions ran there
(``bench/bench_core.py --calibrate-from`` their databases), and they are used as they are.  Any
other CPU takes the default ones scaled by a probe -- a short fixed trial timed here against its
time where they were measured (``machine_scale``) -- for trials that run on this machine, or else
by what a database's trials measured against them.  A probe is not used where priors of the
CPU's own kind exist: on a shared VM half a second catches a moment, not a run (on Zen 5s the
probe timed at a full reproduction's start read 1.27-2.10 times its fast moments, while the
reproductions' trials then ran at 1.21-1.34 times), and once a sweep's trials finish, what they
measured takes over.
"""

import os
import statistics
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cache
from typing import Any, NamedTuple


class Priors(NamedTuple):
    """What trials cost on one kind of CPU where none of their kind has finished yet: seconds per
    step by environment and algorithm, and the probe's CPU time alone (``PROBE``) on a machine
    that ran them so."""

    per_step: Mapping[tuple[str, str], float]
    probe_seconds: float

    def scaled(self, factor: float) -> "Priors":
        """The same priors on a machine ``factor`` times slower."""
        return Priors({k: v * factor for k, v in self.per_step.items()}, self.probe_seconds * factor)


# A 2-core AMD EPYC Zen 5 VM. Cart pole and mountain car as two full reproductions of the thesis
# measured them on 2026-12-25 (`bench/bench_core.py --calibrate-from` their databases: the CPU time of
# 5,220 trials each), each run's costs brought to the probe's 0.0524 s by the probe `mlsweep
# reproduce` had timed at its start (0.0649 and 0.0631 s), and the two averaged: a probe timed at
# the start, on a machine that had idled, reads faster than the machine then runs (probes timed in
# new processes after those runs read 1.35-1.61 times 0.0524, 1.21-1.24 at their starts), so priors
# set against probes timed after a run, as before, estimated full reproductions 13-19 % low. From
# 2026-12-24, the same machine kind: pendulum and acrobot from `--calibrate --specs specs/next`
# (every configuration of each sweep at seed 0); the thesis code's agents (dense loops) from
# `--calibrate --quick --specs specs/thesis-code` (4 configurations of each sweep at seed 0),
# thesis_double_ac on mountain car, which no sweep runs, the median of 3 runs of 100,000 steps at its
# defaults; the probe, the median of 10, each in a new process as `mlsweep reproduce` times it, around
# the calibrations that day (0.0518-0.0553 s)
ZEN5_AT_PROBE = Priors(
    {("cartpole", "ac"): 1.32e-6, ("cartpole", "catv"): 1.86e-6, ("cartpole", "double_ac"): 2.34e-6,
     ("mountaincar", "ac"): 1.20e-6, ("mountaincar", "catv"): 1.19e-6, ("mountaincar", "double_ac"): 1.38e-6,
     ("pendulum", "ac"): 1.03e-6, ("pendulum", "catv"): 1.52e-6, ("pendulum", "double_ac"): 2.04e-6,
     ("acrobot", "ac"): 2.50e-6, ("acrobot", "catv"): 2.57e-6, ("acrobot", "double_ac"): 3.51e-6,
     ("cartpole", "thesis_ac"): 12.3e-6, ("cartpole", "thesis_catv"): 35.1e-6,
     ("cartpole", "thesis_double_ac"): 152e-6, ("mountaincar", "thesis_ac"): 3.23e-6,
     ("mountaincar", "thesis_catv"): 9.71e-6, ("mountaincar", "thesis_double_ac"): 138e-6},
    probe_seconds=0.0524)
# Those are the machine in its fast moments, as its probe read 0.0524 s. The four full reproductions
# on Zen 5s after them (2026-12-25, out of sample) ran their trials at 1.34, 1.30, 1.28 and 1.21 times
# them by CPU time, 1.28 on average, while the probes timed at their starts read 1.75, 1.49, 1.27 and
# 2.10: the priors of this kind stand at that average
ZEN5_RUN_SPEED = 1.28
ZEN5 = ZEN5_AT_PROBE.scaled(ZEN5_RUN_SPEED)
# A 2-core AMD EPYC Zen 3 VM, 2026-12-24, the same ways: cart pole and mountain car from a full
# reproduction (its 5,220 trials took 1.70-2.27 of their Zen 5 priors by kind, 2.06 in all), the
# others at seed 0; the probe the median of 10 in new processes (0.0952-0.1063 s)
ZEN3 = Priors({("cartpole", "ac"): 2.02e-6, ("cartpole", "catv"): 3.07e-6, ("cartpole", "double_ac"): 4.43e-6,
               ("mountaincar", "ac"): 1.85e-6, ("mountaincar", "catv"): 2.31e-6, ("mountaincar", "double_ac"): 2.59e-6,
               ("pendulum", "ac"): 2.31e-6, ("pendulum", "catv"): 3.13e-6, ("pendulum", "double_ac"): 4.82e-6,
               ("acrobot", "ac"): 5.44e-6, ("acrobot", "catv"): 5.45e-6, ("acrobot", "double_ac"): 8.01e-6,
               ("cartpole", "thesis_ac"): 30.8e-6, ("cartpole", "thesis_catv"): 97.7e-6,
               ("cartpole", "thesis_double_ac"): 330e-6, ("mountaincar", "thesis_ac"): 6.13e-6,
               ("mountaincar", "thesis_catv"): 21.5e-6, ("mountaincar", "thesis_double_ac"): 281e-6},
              probe_seconds=0.0989)
# by the name of the CPU that numba compiles the kernels for (LLVM's)
PRIORS = {"znver5": ZEN5, "znver3": ZEN3}
DEFAULT_PRIORS = ZEN5  # on any other CPU, scaled by the probe
UNKNOWN_PER_STEP = 10e-6  # a plug-in environment's, until one of its trials finishes
# the probe: mountain car's CATV at the thesis' settings (the cost of most of the thesis' work)
PROBE = ("mountaincar", "catv", {"alpha_w": 0.01, "alpha_theta": 0.0001, "lambda_w": 0.9375, "lambda_theta": 0.0,
                                 "epsilon": 0.1, "alpha_r": 0.0005}, 50_000)
PROBE_REPEATS = 5
PRIOR_SETUP = 1e-3  # seconds a trial costs besides its steps (0.2-0.3 ms on cart pole in a task; learnt)
WEIGHT = 0.2  # of the newest trial in the running means


def host_cpu() -> str:
    """The CPU the kernels are compiled for, by LLVM's name (numba's NUMBA_CPU_NAME where it is set)."""
    import llvmlite.binding as llvm

    return os.environ.get("NUMBA_CPU_NAME") or llvm.get_host_cpu_name()


@cache
def machine_priors(cpu: str | None = None) -> Priors:
    """The priors of ``cpu``'s kind (this machine's by default), the default ones for a CPU of no known kind."""
    return PRIORS.get(cpu if cpu is not None else host_cpu(), DEFAULT_PRIORS)


@dataclass
class CostModel:
    per_step: dict[tuple[str, str], float] = field(default_factory=dict)
    setup: float = PRIOR_SETUP
    prior_scale: float = 1.0  # this machine's time for a step over the priors' machine's
    priors: Mapping[tuple[str, str], float] = field(default_factory=lambda: machine_priors().per_step)

    @classmethod
    def from_observed(cls, observed: Mapping[tuple[str, str], tuple[float, int]],
                      prior_scale: float | None = None) -> "CostModel":
        """A model that starts from measured (seconds, steps) per environment and algorithm; the
        priors of the others scaled by ``prior_scale`` or, without one, as the measured kinds
        that have priors ran against theirs."""
        model = cls(per_step={k: seconds / steps for k, (seconds, steps) in observed.items() if steps > 0})
        if prior_scale is None:
            known = [(seconds, steps * model.priors[k]) for k, (seconds, steps) in observed.items()
                     if k in model.priors and steps > 0]
            expected = sum(e for _, e in known)
            prior_scale = sum(s for s, _ in known) / expected if expected > 0 else 1.0
        model.prior_scale = prior_scale
        return model

    def estimate(self, env: str, algorithm: str, steps: int) -> float:
        """Seconds the trial is expected to take in a task."""
        key = (env, algorithm)
        rate = self.per_step[key] if key in self.per_step else \
            self.prior_scale * self.priors.get(key, UNKNOWN_PER_STEP)
        return self.setup + steps * rate

    def observe(self, env: str, algorithm: str, steps: int, kernel_seconds: float, setup_seconds: float) -> None:
        """A finished trial: its steps took ``kernel_seconds`` (CPU time, where it is known), the
        rest of it (building its learners, the task around it) ``setup_seconds``."""
        key = (env, algorithm)
        rate = kernel_seconds / steps
        self.per_step[key] = rate if key not in self.per_step else (1 - WEIGHT) * self.per_step[key] + WEIGHT * rate
        self.setup = (1 - WEIGHT) * self.setup + WEIGHT * max(0.0, setup_seconds)


def work(model: CostModel, trials: Iterable[tuple[str, str, int, int]]) -> float:
    """Seconds of work of (env, algorithm, steps, how many trials) groups, on one CPU."""
    return sum(n * model.estimate(env, algorithm, steps) for env, algorithm, steps, n in trials)


def trial_cpu_seconds(env: str, algorithm: str, params: Mapping[str, Any], steps: int, seed: int = 0,
                      curve_points: int = 1) -> float:
    """CPU time of one trial's steps run here (its wall time where the CPU time is not known)."""
    from core.trial import run_trial  # the trials' code, only where a trial is timed

    result = run_trial(env, algorithm, params, steps, seed, curve_points)
    return result.cpu_seconds if result.cpu_seconds is not None else result.seconds


def probe_seconds() -> float:
    """CPU time of the probe trial here, the median of a few runs (a short one first compiles it)."""
    env, algorithm, params, steps = PROBE
    trial_cpu_seconds(env, algorithm, params, 10)
    return statistics.median(trial_cpu_seconds(env, algorithm, params, steps, seed) for seed in range(PROBE_REPEATS))


@cache
def machine_scale() -> float:
    """How much longer than its priors a step takes here: 1 on a kind of CPU with priors of its
    own; on any other, the probe's time here over its time with the default priors (once a
    process: ~0.5 s)."""
    if host_cpu() in PRIORS:
        return 1.0
    return probe_seconds() / DEFAULT_PRIORS.probe_seconds
