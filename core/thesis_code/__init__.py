"""The thesis' own C++ code as its own agents (design §13): ``thesis_ac``, ``thesis_catv`` and
``thesis_double_ac`` compute what that code computes, kept apart from the correct agents.

Every departure of the code from the thesis' text that an agent is subject to is a switch
(``SWITCHES[agent]``: name -> what it does), True as the code does, so that each can be
turned off alone for the ablation. Parameters name what they drive, whatever the code's flags
were called.
"""

from collections.abc import Mapping
from functools import cache
from typing import Any

import numpy as np

from core.envs import environment
from core.thesis_code.agents import AC, CARTPOLE, CATV, DOUBLE_AC, MOUNTAINCAR, Code, TypeLevel, run_code, type_level
from core.thesis_code.learners import Actors, Critics, actors, traces
from core.thesis_code.mt19937 import mt19937
from core.thesis_code.tiles import CODERS, CodeTiles, code_tiles, grid_tiles

AGENTS = {"thesis_ac": AC, "thesis_catv": CATV, "thesis_double_ac": DOUBLE_AC}
ENVS = {"cartpole": CARTPOLE, "mountaincar": MOUNTAINCAR}

# the departures of the code's tile coder and simulators, which every agent is subject to
_CODER_AND_SIMULATORS = {
    "code_tiles": "the code's tile coder: theta's tiles 0.0836 rad wide (else 0.0838), twice the ranges of x, "
                  "theta and mountain car's velocity, unbounded speeds aliasing their extreme cells (else the "
                  "correct agents' coder with the environment's default ranges, tiles and offsets)",
    "rounded_angle": "cart pole: it fails past 0.2095 rad (else 12 degrees, 0.20944)",
    "goal_at_any_speed": "mountain car: the goal is p >= 0.45 whatever the speed (else also v >= 0)",
}

SWITCHES: dict[str, dict[str, str]] = {
    "thesis_ac": {
        "terminal_value_zero": "at a failure or goal V(s') is 0 though learning continues (else the reset "
                               "state's value)",
        "tenfold_action": "cart pole: the action sent is 10 a (then clipped to a force of +-1 N)",
        "shared_decay": "cart pole: the critic decays with lambda_theta",
        "single_level_tiles": "its own tile coder (cart pole 8 tiles x 8 offsets, mountain car 10 offsets), not "
                              "the multilevel agents' (10 x 10, 16)",
        "absolute_sigma": "sigma in [1/64, 1/2] from 1/8 (else W/64, W/4, W/8 of its width W = 2)",
        **_CODER_AND_SIMULATORS,
    },
    "thesis_catv": {
        "terminal_value_zero": "at a failure or goal V(s') is 0 though learning continues (else the reset "
                               "state's value)",
        "greedy_nan": "the greedy type is always backward (the code compares NaNs)",
        "ties_backward": "with greedy_nan off: a tie of the type values is backward, as the code's '>' (else at "
                         "random, from the exploration stream)",
        "shared_exploration": "the exploration stream is seeded 0 for every trial (else from the trial's seed)",
        "stale_unchosen": "the unchosen critic neither decays nor steps, the unchosen actor relearns its last "
                          "sample (else every trace decays, only the chosen adds, every learner steps)",
        "unconfined_types": "an untruncated sample is not clipped to its type's interval",
        "no_average_reward": "cart pole: the TD error has no average reward",
        "shared_decay": "cart pole: the critics decay with lambda_theta",
        "shared_range": "cart pole: both types act on [-1, 1] (else forward [0, 1], backward [-1, 0])",
        "absolute_sigma": "sigma in [1/64, 1/4] from 1/8, whatever the type's width (else W/64, W/4, W/8)",
        "off_center_mean": "cart pole: the means start at +-0.5 (else mid-interval)",
        **_CODER_AND_SIMULATORS,
    },
    "thesis_double_ac": {
        "terminal_value_zero": "at a failure or goal V(s') is 0 though learning continues (else the reset "
                               "state's value)",
        "type_level_average": "the average reward moves with the type level's error (else the low level's)",
        "raw_low_reward": "the low level learns from the raw reward (else r - r_bar)",
        "best_type_bootstrap": "the low level bootstraps from the best type's value at s' (else the chosen type's)",
        "eligibility_at_next": "the softmax's probabilities and eligibility are taken at s' (else at s)",
        "type_decay_theta": "the type critic's trace decays with lambda_theta (else lambda_w)",
        "stale_unchosen": "the unchosen critic neither decays nor steps, the unchosen actor relearns its last "
                          "sample",
        "shared_exploration": "the type stream is seeded 0 for every trial (else from the trial's seed)",
        "shared_range": "both types act on [-1, 1], on mountain car too (else forward [0, 1], backward [-1, 0])",
        "off_center_mean": "the means start at +-0.5 (else mid-interval)",
        "absolute_sigma": "sigma in [1/64, 1/4] from 1/8, whatever the type's width (else W/64, W/4, W/8)",
        "unconfined_types": "with shared_range off: an untruncated sample is not clipped to its type's "
                            "interval",
        **_CODER_AND_SIMULATORS,
    },
}


# what a step size the thesis names drove in the code, where the two differ: the thesis' double
# actor-critic labels are swapped (its low-level step sizes were the flags that drive the type level)
THESIS_LABELS: dict[str, dict[str, str]] = {
    "thesis_double_ac": {"alpha_theta": "alpha_w_hat", "alpha_w": "alpha_theta_hat", "alpha_theta_hat": "alpha_theta",
                         "alpha_w_hat": "alpha_w"},
}


SHIFT = {"cartpole": (0.0, 0.0, 0.0, 0.0), "mountaincar": (1.2, 0.0)}  # the code's coordinates less Gymnasium's


@cache
def tiles_of(env: str, which: str) -> CodeTiles:
    """The code's tile coder of ``env``: "single" (its single-level agent's), "multi", or
    "correct" (the correct agents' default coder, in the code's coordinates)."""
    if which != "correct":
        return code_tiles(CODERS[(env, which)])
    e = environment(env)
    shift = np.array(SHIFT[env])
    return grid_tiles(np.array([v.low for v in e.variables]) + shift, np.array([v.high for v in e.variables]) + shift,
                      np.array([v.tiles for v in e.variables]), e.offsets)


def _critics(k: int, tiles: CodeTiles, decay: float, alpha: float) -> Critics:
    t = len(tiles.base)
    return Critics(traces(k, tiles.total, t, decay, np.zeros(k)), np.zeros((k, t), dtype=np.int64), np.array([alpha]))


def _sigmas(width: float, absolute: bool, widest: float) -> tuple[float, float, float]:
    return (1 / 64, widest, 1 / 8) if absolute else (width / 64, width / 4, width / 8)


def build(env: str, agent: str, p: Mapping[str, Any],
          seed: int) -> tuple[Code, CodeTiles, Critics, Actors, TypeLevel, np.ndarray]:
    """(the loop's settings, tile coder, critics, actors, type level, type stream) of an agent."""
    on = {name: bool(p.get(name, True)) for name in SWITCHES[agent]}
    cartpole = env == "cartpole"
    kind = AGENTS[agent]
    single = kind == AC and on["single_level_tiles"]
    tiles = tiles_of(env, ("single" if single else "multi") if on["code_tiles"] else "correct")
    fw, n, truncated = tiles.weights, tiles.total, bool(p["truncated"])
    shared_decay = kind != DOUBLE_AC and cartpole and on["shared_decay"]
    lambda_w = p["lambda_theta"] if shared_decay else p["lambda_w"]
    if kind == AC:
        ranges, mu0 = [(-1.0, 1.0)], [0.0]
        sig = [_sigmas(2.0, on["absolute_sigma"], 1 / 2)]
    else:  # the CATV's cart pole file has the shared range and the means at +-0.5; the DAC's, a copy, everywhere
        code_file = cartpole or kind == DOUBLE_AC
        ranges = [(-1.0, 1.0)] * 2 if code_file and on["shared_range"] else [(0.0, 1.0), (-1.0, 0.0)]
        off_center = code_file and on["off_center_mean"]
        mu0 = [0.5, -0.5] if off_center else [(lo + hi) / 2 for lo, hi in ranges]
        sig = [_sigmas(hi - lo, on["absolute_sigma"], 1 / 4) for lo, hi in ranges]
    bounds = np.array([[lo, hi, s[0], s[1]] for (lo, hi), s in zip(ranges, sig, strict=True)])
    ac = actors(bounds, np.array(mu0), np.array([s[2] for s in sig]), fw, n, p["lambda_theta"], p["alpha_theta"],
                truncated)
    cr = _critics(len(ranges), tiles, lambda_w, p["alpha_w"])
    dac = kind == DOUBLE_AC
    code = Code(
        kind=kind, env=ENVS[env], fixed_start=bool(p.get("fixed_start", True)),
        angle_limit=0.2095 if on["rounded_angle"] else environment("cartpole").constants().failure_angle,
        goal_at_any_speed=on["goal_at_any_speed"],
        scale=10.0 if kind == AC and cartpole and on["tenfold_action"] else 1.0,
        epsilon=float(p.get("epsilon", 0.0)) if kind == CATV else 0.0, alpha_r=float(p["alpha_r"]),
        average_reward=not (kind == CATV and cartpole and on["no_average_reward"]),
        confine=kind != AC and not truncated and not on["unconfined_types"],
        greedy_nan=kind == CATV and on["greedy_nan"], ties_backward=kind != CATV or on["ties_backward"],
        stale=kind == AC or on["stale_unchosen"], best_bootstrap=not dac or on["best_type_bootstrap"],
        eligibility_at_next=dac and on["eligibility_at_next"], raw_low_reward=dac and on["raw_low_reward"],
        type_level_average=dac and on["type_level_average"], terminal_zero=on["terminal_value_zero"],
        lam=float(p["lambda_theta"]),
        lam_w=float(p["lambda_theta"] if dac and on["type_decay_theta"] else p["lambda_w"]),
        alpha_w_hat=float(p.get("alpha_w_hat", 0.0)), alpha_theta_hat=float(p.get("alpha_theta_hat", 0.0)))
    shared = kind == AC or on["shared_exploration"]
    types = mt19937(0 if shared else seed + 1_000_003)
    tl = type_level(n if dac else 0, len(tiles.base))
    return code, tiles, cr, ac, tl, types


def code_trial(env: str, agent: str, p: Mapping[str, Any], steps: int, seed: int, curve_points: int = 100,
               record: bool = False) -> tuple[float, int, np.ndarray, np.ndarray]:
    """(total return, failures or goals, curve, each step's type and action if ``record``) of a
    continuing run as the code's framework runs it, its two streams std::mt19937(seed)."""
    code, tiles, cr, ac, tl, types = build(env, agent, p, seed)
    out = np.zeros((steps if record else 0, 2))
    total, events, curve = run_code(code, tiles, cr, ac, tl, steps, curve_points, mt19937(seed), mt19937(seed), types,
                                    out)
    return float(total), int(events), curve, out
