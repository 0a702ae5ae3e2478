"""The thesis' sweeps (design §7) ship as ready specs that expand to the thesis' grids."""

import json
from pathlib import Path

import pytest

from service.analysis.findings import ablation
from service.store.specs import SweepSpec, expand

SPECS = Path(__file__).resolve().parents[2] / "specs" / "thesis"
# id: (env, algorithm, configurations); all with 30 seeds
EXPECTED = {
    "cp-trace": ("cartpole", "double_ac", 9), "cp-high-step": ("cartpole", "double_ac", 16),
    "cp-avg-reward": ("cartpole", "double_ac", 9), "cp-epsilon": ("cartpole", "catv", 8),
    "cp-low-step-truncated": ("cartpole", "double_ac", 16), "cp-low-step-clipped": ("cartpole", "double_ac", 16),
    "cp-single": ("cartpole", "ac", 16), "mc-trace": ("mountaincar", "catv", 9),
    "mc-epsilon": ("mountaincar", "catv", 8), "mc-avg-reward": ("mountaincar", "catv", 9),
    "mc-low-step-clipped": ("mountaincar", "catv", 16), "mc-low-step-truncated": ("mountaincar", "catv", 16),
    "mc-single": ("mountaincar", "ac", 16), "mc-double-ac": ("mountaincar", "double_ac", 16),
}


def test_every_spec_file_is_expected():
    assert {p.stem for p in SPECS.glob("*.json")} == set(EXPECTED)


@pytest.mark.parametrize("sweep_id", sorted(EXPECTED))
def test_spec_validates_and_expands_to_the_thesis_grid(sweep_id):
    spec = SweepSpec(**json.loads((SPECS / f"{sweep_id}.json").read_text()))
    env, algorithm, n_configs = EXPECTED[sweep_id]
    configs, seeds = expand(spec, max_trials=10_000)
    assert (spec.env, spec.algorithm, len(configs), len(seeds)) == (env, algorithm, n_configs, 30)
    assert spec.steps == (10_000 if env == "cartpole" else 1_000_000)
    fixed = {k: v for k, v in spec.params.items()}
    for c in configs:  # the fixed parameters hold in every configuration
        assert all(c.params[k] == v for k, v in fixed.items())


@pytest.mark.parametrize("path", sorted((SPECS.parent / "extra").glob("*.json")), ids=lambda p: p.stem)
def test_extra_spec_validates_and_expands(path):
    spec = SweepSpec(**json.loads(path.read_text()))
    configs, seeds = expand(spec, max_trials=10_000)
    assert spec.name.startswith(f"{path.stem}: ") and configs and len(seeds) == 30


GREEDY = {"greedy_type": "first"}
FIXED_START = {"start_low": -0.5, "start_high": -0.5}
# specs/extra/<id>: (its thesis sweep, the parameters it changes)
VARIANTS = {
    "mc-epsilon-thesis-greedy": ("mc-epsilon", GREEDY),
    "mc-low-step-clipped-thesis-greedy": ("mc-low-step-clipped", GREEDY),
    "mc-low-step-truncated-thesis-greedy": ("mc-low-step-truncated", GREEDY),
    "mc-low-step-clipped-fixed-start": ("mc-low-step-clipped", FIXED_START),
    "mc-single-fixed-start": ("mc-single", FIXED_START),
}


@pytest.mark.parametrize("sweep_id", sorted(VARIANTS))
def test_a_variant_is_its_thesis_sweep_with_only_the_named_parameters_changed(sweep_id):
    def load(path):
        return SweepSpec(**json.loads(path.read_text()))

    base_id, changed = VARIANTS[sweep_id]
    variant, thesis = load(SPECS.parent / "extra" / f"{sweep_id}.json"), load(SPECS / f"{base_id}.json")
    assert variant.model_dump(exclude={"name", "params"}) == thesis.model_dump(exclude={"name", "params"})
    assert variant.params == {**thesis.params, **changed}


def test_every_comparison_names_shipped_sweeps():
    from service.analysis.report import load_comparisons

    comparisons = load_comparisons(SPECS.parent / "comparisons.yaml")
    shipped = {p.stem for p in SPECS.parent.glob("*/*.json")}
    assert comparisons.tables and comparisons.curves
    for title, keys, settings in comparisons.tables:
        assert set(keys) <= shipped, title
        for key in keys:  # the settings compared are swept by every sweep of the comparison (the thesis-code
            # sweeps share the thesis' ids; their double actor-critic's step sizes are named as the code used them)
            path = next(p for p in sorted(SPECS.parent.glob(f"*/{key}.json")) if p.parent.name != "thesis-code")
            assert set(settings) <= set(json.loads(path.read_text())["grid"])
    for name, keys in comparisons.curves:
        assert set(keys) <= shipped and len(keys) == 2, name


# the thesis' label of a double actor-critic step size -> what the flag it was passed as drives in the
# code (docs/design.md §13: the thesis' DAC labels are swapped)
CODE_NAMES = {"alpha_theta": "alpha_w_hat", "alpha_w": "alpha_theta_hat", "alpha_theta_hat": "alpha_theta",
              "alpha_w_hat": "alpha_w"}


def test_the_reports_read_the_thesis_labels_as_the_code_took_them():
    from core.thesis_code import THESIS_LABELS

    assert THESIS_LABELS == {"thesis_double_ac": CODE_NAMES}


@pytest.mark.parametrize("sweep_id", sorted(set(EXPECTED) - {"mc-double-ac"}))
def test_a_thesis_code_sweep_is_its_thesis_sweep_run_by_the_codes_agent(sweep_id):
    thesis = json.loads((SPECS / f"{sweep_id}.json").read_text())
    code = SweepSpec(**json.loads((SPECS.parent / "thesis-code" / f"{sweep_id}.json").read_text()))
    assert code.algorithm == f"thesis_{thesis['algorithm']}" and code.name.startswith(f"{sweep_id}: ")
    names = CODE_NAMES if thesis["algorithm"] == "double_ac" else {}
    assert code.params == {names.get(k, k): v for k, v in thesis["params"].items()}
    assert code.grid == {names.get(k, k): v for k, v in thesis["grid"].items()}
    assert (code.env, code.steps, code.seeds) == (thesis["env"], thesis["steps"], thesis["seeds"])
    assert len(expand(code, max_trials=10_000)[0]) == EXPECTED[sweep_id][2]


ABLATION = sorted((SPECS.parent / "thesis-code-ablation").glob("*.json"))
# cells of two settings: <cell>-code, <cell>-all-off and <cell>-<switch> (that switch off alone) each run the base
# cell's configuration beside one at another setting, where the finding shows
SETTING_CELLS = {"cp-lamw": "cp-dac", "cp-typestep": "cp-dac", "cp-avgr": "cp-dac", "cp-lowstep": "cp-dac"}
# <cell>with-<switch>: every switch off but these (with <cell>'s other parameters), that switch off and on
WITH_CELLS = {"mc-dipwith": ("mc-dip", set(ablation.MOUNTAINCAR_CLIMBING))}


def base_config(cell: str, which: str) -> dict:
    """The base cell's configuration as the code ("code"), every switch off ("all-off") or one switch off."""
    name = {"code": "terminal_value_zero"}.get(which, which)  # any of its sweeps has the code first
    spec = SweepSpec(**json.loads((SPECS.parent / "thesis-code-ablation" / f"{cell}-{name}.json").read_text()))
    configs = [c.params for c in expand(spec, max_trials=10_000)[0]]
    return configs[0] if which in ("code", "all-off") else configs[1]


@pytest.mark.parametrize("path", ABLATION, ids=lambda p: p.stem)
def test_an_ablation_spec_turns_one_switch_off_at_its_cell(path):
    """specs/thesis-code-ablation/<cell>-<switch>: the cell's parameters, that switch as the code
    and off, or (cells ``*on``) every other switch off and that one off and on (cells ``*with``:
    every other off but a few, WITH_CELLS); <cell>-all-off every switch off; its cell the same in
    every spec. A cell of two settings (SETTING_CELLS): that switch off at both, its first the base
    cell's configuration."""
    from core.thesis_code import SWITCHES

    spec = SweepSpec(**json.loads(path.read_text()))
    configs, seeds = expand(spec, max_trials=10_000)
    assert spec.name.startswith(f"{path.stem}: ") and len(seeds) == 30
    cell, switch = "-".join(path.stem.split("-")[:2]), path.stem.split("-", 2)[2]
    # the departures: the agent's switches, and mountain car's fixed start
    toggles = set(SWITCHES[spec.algorithm]) | ({"fixed_start"} if spec.env == "mountaincar" else set())
    base, together = WITH_CELLS.get(cell, (cell, set()))
    siblings = [json.loads(p.read_text()) for p in ABLATION if p.stem.startswith((f"{cell}-", f"{base}-"))]
    steps = {name: value for name, value in spec.params.items() if name not in toggles}
    assert all({k: v for k, v in s["params"].items() if k not in toggles} == steps for s in siblings)
    (setting, values), = spec.grid.items()
    if setting not in toggles:
        assert cell in SETTING_CELLS and switch in {"code", "all-off", *toggles}
        off = toggles if switch == "all-off" else set() if switch == "code" else {switch}
        assert all(c.params[name] == (name not in off) for c in configs for name in toggles)
        assert [c.params[setting] for c in configs] == values
        assert configs[0].params == base_config(SETTING_CELLS[cell], switch)
    elif switch == "all-off":
        assert all(not c.params[name] for c in configs for name in toggles)
    else:  # off alone from the code (True, False), or on alone from every switch off (False, True)
        code_first = spec.grid == {switch: [True, False]}
        assert (code_first and not together) or spec.grid == {switch: [False, True]}
        assert [c.params[switch] for c in configs] == spec.grid[switch]
        assert all(c.params[name] == (code_first or name in together)
                   for c in configs for name in toggles if name != switch)
