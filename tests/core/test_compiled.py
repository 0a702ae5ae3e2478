"""No reference counting in the functions a trial runs every step (core/compiled.py).

numba counts array references with atomic operations; before they were pruned from the
per-step functions they took a third of a trial's time, and an innocent-looking edit (an
early return, a view made in a branch, a call LLVM does not inline) brings them back
without changing any result.  The test reads each function's compiled LLVM code, which
numba shows only for code it has just compiled: so in a fresh process and cache."""

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

PER_STEP = {
    "core.tiles": ["tile_cells", "changed_positions"],
    "core.traces": ["add_pending", "refresh_overlaps", "move_to", "moved_committed_values", "step_group",
                    "commit_group", "committed_values", "mark_moves"],
    "core.agents": ["open_uniform", "softmax", "choose_softmax_type"],
    "core.envs.cartpole": ["cartpole_step", "cartpole_reset"],
    "core.envs.mountaincar": ["mountaincar_step", "mountaincar_reset"],
    "core.envs.pendulum": ["pendulum_step", "pendulum_reset", "pendulum_observe", "angle_normalize"],
    "core.envs.acrobot": ["acrobot_step", "acrobot_reset"],
    "core.thesis_code.learners": ["low_level_step"],  # the thesis-code agents' learners
    "core.thesis_code.tiles": ["active"],
}

COUNT = """
import importlib, json, re, sys
import core
import numpy as np
from core import envs
for env, algorithm, params in (("cartpole", "double_ac", {"shared_critic": True}),
                               ("mountaincar", "catv", {"type_target": "chosen"})):
    core.run_trial(env, algorithm, params, 50, 0, 1)
from core.thesis_code import code_trial
code_trial("mountaincar", "thesis_catv", dict(alpha_w=0.01, alpha_theta=0.1, lambda_w=0.9375, lambda_theta=0.75,
                                              alpha_r=0.0005, epsilon=0.1, truncated=False), 50, 0)
# the helpers inlined into run_agent (core.compiled.inlined) get a body of their own only when
# called on their own: compiled so, for their own code to be read
from core import params, tiles, traces, trial
resolved = params.resolve_params("mountaincar", "catv", {})
coder = tiles.make_tile_coder("mountaincar", resolved)
learners = trial.build_learners(trial.plan_learners("catv", resolved, coder), coder)
values = np.zeros(learners.critics.w.shape[1])
traces.add_pending(learners.critics, 0, values)
traces.moved_committed_values(learners.critics, learners.history, 0, 0, 0, values, values.copy())
traces.step_group(learners.critics, 0, values, values)
for env in ("pendulum", "acrobot"):  # their own compiled functions, without two more kernels to compile
    e, p = envs.environment(env), envs.constants_of(env)
    state, out = np.zeros(len(e.variables)), np.zeros(len(e.variables))
    e.reset(np.random.default_rng(0), p, state)
    e.step(state, 0.5, p)
    if e.observe is not None:
        e.observe(state, p, out)
found = {}
for module, names in json.loads(sys.argv[1]).items():
    for name in names:
        for ir in getattr(importlib.import_module(module), name).inspect_llvm().values():
            for body in re.split(r"\\n(?=define )", ir):  # the function's own body, not its callees'
                head = body.split("\\n", 1)[0]
                own = f"{len(name)}{name}B" in head and "@_ZN" in head and "cpython" not in head  # no wrappers
                if head.startswith("define") and own:
                    key = f"{module}.{name}"
                    found[key] = found.get(key, 0) + body.count("@NRT_incref(") + body.count("@NRT_decref(")
print(json.dumps(found))
"""


def test_the_per_step_functions_count_no_references(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(ROOT), "NUMBA_CACHE_DIR": str(tmp_path)}
    out = subprocess.run([sys.executable, "-c", COUNT, json.dumps(PER_STEP)], env=env, cwd=tmp_path,
                         check=True, capture_output=True, text=True)
    found = json.loads(out.stdout.splitlines()[-1])
    assert sorted(found) == sorted(f"{m}.{n}" for m, names in PER_STEP.items() for n in names)
    assert {name: n for name, n in found.items() if n} == {}
