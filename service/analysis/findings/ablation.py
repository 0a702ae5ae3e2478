"""What made the thesis' numbers (``thesis-code-ablation/``): an agent of the thesis' code at a
cell that carries one of its findings, each of its departures from the text turned off alone
(``specs/thesis-code-ablation/<cell>-<switch>``: the switch as the code and off), each turned on
alone from every switch off (``<cell>on-<switch>``) or beside a few others (``<cell>with-<switch>``),
and every one off (``<cell>-all-off``: the correct agent, statistically). Each departure's effect
is read by the sweep's own test of its two configurations, Holm-adjusted over the cell's
departures. Mountain car's cells are quoted in goals (steps + total return), as its findings are.

A finding about a setting (trace decay, a step size) is carried by a cell of two settings: each
variant's sweep runs the thesis' settings and one other (``<cell>-code``, ``<cell>-all-off``,
``<cell>-<switch>``), and the finding is the gap between the two (second − first). A departure
makes it where, off alone, the gap changes from the code's significantly (Welch's test of the
difference of the two gaps, Holm over the cell's departures) towards every switch off's."""

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

from core import stats
from service.analysis.findings.measures import GREEK, DipSample, Measured, num, p, table, value
from service.analysis.findings.source import Block, Load
from service.analysis.report import SweepData

FOLDER = "thesis-code-ablation"


def _shown(config: dict[str, Any], digits: int) -> str:
    return f"{num(config['mean'], digits)} ± {num(config['se'], digits)}"


def alone(cell: str, switches: list[str], base: bool, digits: int = 1, goals: bool = False) -> Block:
    """The ablation table of one cell: each switch turned from ``base`` alone (``base`` True: off
    alone from the code, sweeps ``<cell>-<switch>``; False: on alone from every switch off, sweeps
    ``<cell>on-<switch>``), read by each sweep's own test, Holm-adjusted over the cell's switches;
    the lead sets the code (``<cell>-<switch>``'s) beside every switch off (``<cell>-all-off``);
    ``goals``: means in goals (mountain car)."""
    turned, start_name, name_alone = ("off", "as the code", "off alone") if base else \
        ("on", "every switch off", "on alone")

    def block(load: Load) -> str:
        code, every_off, effects, holm = _read(load, cell, switches, base, goals)
        goal = code if not base else every_off  # where turning a switch would lead, were it the whole story
        rows, moved = [], []
        for s in sorted(switches, key=lambda s: -abs(effects[s][1]["mean"] - effects[s][0]["mean"])):
            a, b, row = effects[s]
            change = b["mean"] - a["mean"]
            towards = (goal["mean"] - a["mean"]) * change > 0
            adjusted = holm[s]
            if adjusted is not None and adjusted < 0.05:
                moved.append(f"`{s}` by {num(change, digits)}")
            rows.append([f"`{s}`", _shown(a, digits), _shown(b, digits), num(change, digits),
                         f"{row['test']}, {p(row['p_value'])}", p(adjusted), "yes" if towards else "no"])
        lead = (f"As the code (every switch on): {_shown(code, digits)}; every switch off (the correct agent, "
                f"statistically): {_shown(every_off, digits)}. Each switch turned {turned} alone ({start_name} "
                f"otherwise): {len(moved)} of {len(switches)} change the mean significantly (Holm over the "
                f"{len(switches)}, p < 0.05): {'; '.join(moved) or 'none'}.")
        header = ["departure", f"{start_name} (mean ± se)", f"{name_alone} (mean ± se)", "change", "test, p",
                  "Holm", f"towards {'every switch off' if base else 'the code'}"]
        return "\n".join([lead, "", table(header, rows)])
    return block


Effect = tuple[dict[str, Any], dict[str, Any], dict[str, Any]]  # (before, after, their test)


def _read(load: Load, cell: str, switches: list[str], base: bool, goals: bool) -> tuple[
        dict[str, Any], dict[str, Any], dict[str, Effect], dict[str, float | None]]:
    """(as the code, every switch off, each switch's effect, its Holm-adjusted p) of a cell, the
    means in goals where ``goals``."""
    prefix = cell if base else f"{cell}on"
    data = load(FOLDER, [f"{prefix}-{s}" for s in switches] + [f"{cell}-all-off", f"{cell}-{switches[0]}"])
    measured = Measured.goals if goals else Measured

    def one(key: str, **where: Any) -> dict[str, Any]:
        m = measured(data[key])
        c = m.one(**where)
        return {**c, "mean": c["mean"] + m.offset}

    effects = {}
    for s in switches:
        key = f"{prefix}-{s}"
        [row] = Measured(data[key]).pairs({s: base}, {s: not base})
        effects[s] = (one(key, **{s: base}), one(key, **{s: not base}), row)
    holm = dict(zip(switches, stats.holm([effects[s][2]["p_value"] for s in switches]), strict=True))
    return one(f"{cell}-{switches[0]}", **{switches[0]: True}), one(f"{cell}-all-off"), effects, holm


def _makers(load: Load, cell: str, switches: list[str], base: bool, digits: int, goals: bool) -> str:
    """The switches whose turning alone moves the cell significantly towards the other end (off
    alone: towards every switch off; on alone: towards the code), with their evidence."""
    if not switches:
        return "not run"
    code, every_off, effects, holm = _read(load, cell, switches, base, goals)
    goal = every_off if base else code
    out = []
    for s in sorted(switches, key=lambda s: -abs(effects[s][1]["mean"] - effects[s][0]["mean"])):
        a, b, row = effects[s]
        adjusted = holm[s]
        if adjusted is not None and adjusted < 0.05 and (goal["mean"] - a["mean"]) * (b["mean"] - a["mean"]) > 0:
            out.append(f"`{s}` ({_shown(a, digits)} → {_shown(b, digits)}, Holm p = {p(adjusted)})")
    return "; ".join(out) or "none"


class Gap(NamedTuple):
    """A variant of a cell of two settings: its two configurations and the sweep's own test of them."""

    first: dict[str, Any]
    second: dict[str, Any]
    test: dict[str, Any]

    @property
    def size(self) -> float:
        return float(self.second["mean"] - self.first["mean"])

    @property
    def se(self) -> float:
        return float((self.first["se"] ** 2 + self.second["se"] ** 2) ** 0.5)


class Alone(NamedTuple):
    """A switch off alone at a cell of two settings: its gap, Welch's test of that gap against the
    code's, and the test's Holm-adjusted p."""

    gap: Gap
    test: stats.Contrast | None
    holm: float | None


class _Ablated:
    """A cell read by one number per variant (a gap, a depth): what its switches off alone did.
    Each kind says how far a switch moves that number (``change``) and whether towards every
    switch off's (``towards``); ``alone`` holds each switch's reading with its Holm-adjusted p."""

    alone: Mapping[str, Any]

    def change(self, s: str) -> float:
        raise NotImplementedError

    def towards(self, s: str) -> bool:
        raise NotImplementedError

    def by_change(self) -> list[str]:
        """The switches, the largest change first."""
        return sorted(self.alone, key=lambda s: -abs(self.change(s)))

    def makers(self) -> list[str]:
        """The switches whose removal alone moves the number significantly (Holm p < 0.05) towards
        every switch off's, the largest change first."""
        return [s for s in self.by_change()
                if (holm := self.alone[s].holm) is not None and holm < 0.05 and self.towards(s)]


@dataclass(frozen=True)
class Gaps(_Ablated):
    """A cell of two settings read: the code, every switch off, and each switch off alone."""

    values: tuple[Any, Any]
    code: Gap
    every_off: Gap
    alone: dict[str, Alone]

    def change(self, s: str) -> float:
        """How far switch ``s`` off alone moves the gap from the code's."""
        return self.alone[s].gap.size - self.code.size

    def towards(self, s: str) -> bool:
        return (self.every_off.size - self.code.size) * self.change(s) > 0


def _summary(config: dict[str, Any]) -> stats.Summary:
    return stats.summary_of(config["n"], config["mean"], config["sd"], config["diverged"])


def read_gaps(load: Load, cell: str, setting: str, switches: list[str]) -> Gaps:
    keys = [f"{cell}-code", f"{cell}-all-off", *(f"{cell}-{s}" for s in switches)]
    data = load(FOLDER, keys)
    first, second = data[keys[0]].spec["grid"][setting]

    def gap(key: str) -> Gap:
        m = Measured(data[key])
        [row] = m.pairs({setting: first}, {setting: second})
        return Gap(m.one(**{setting: first}), m.one(**{setting: second}), row)

    code = gap(keys[0])
    variants = {s: gap(f"{cell}-{s}") for s in switches}
    changes = {s: stats.contrast([_summary(c) for c in (code.first, code.second, g.first, g.second)], [1, -1, -1, 1])
               for s, g in variants.items()}
    holm = stats.holm([None if c is None else c.p_value for c in changes.values()])
    alone = {s: Alone(variants[s], changes[s], h) for s, h in zip(switches, holm, strict=True)}
    return Gaps((first, second), code, gap(keys[1]), alone)


def _gap_shown(g: Gap, digits: int) -> str:
    return f"{num(g.size, digits)} ± {num(g.se, digits)} ({g.test['test']}, p = {p(g.test['p_value'])})"


def _gap_makers(cell: Gaps, digits: int) -> str:
    return "; ".join(f"`{s}` (gap {num(cell.code.size, digits)} → {num(cell.alone[s].gap.size, digits)}, "
                     f"Holm p = {p(cell.alone[s].holm)})" for s in cell.makers()) or "none"


def between(cell: str, setting: str, switches: list[str], thesis_name: str = "", digits: int = 1) -> Block:
    """The ablation table of a cell of two settings: the gap between them (second − first) as the
    code, with every switch off, and with each switch off alone, its change from the code's tested
    by Welch's test of the two gaps, Holm-adjusted over the cell's switches. ``thesis_name``: the
    parameter as the thesis names it, where the code's agent takes it under another name."""
    def block(load: Load) -> str:
        c = read_gaps(load, cell, setting, switches)
        name = GREEK.get(thesis_name or setting, thesis_name or setting)
        first, second = (f"{name} {value(v)}" for v in c.values)
        moved = [f"`{s}` by {num(c.change(s), digits)}" for s in c.makers()]
        lead = (f"The gap from {first} to {second} (the second's mean less the first's), each variant's own test "
                f"of the two: as the code (every switch on) {_gap_shown(c.code, digits)}; every switch off (the "
                f"correct agent, statistically) {_gap_shown(c.every_off, digits)}. Each switch turned off alone "
                f"(as the code otherwise): {len(moved)} of {len(switches)} change the gap significantly (Welch's "
                f"test of the two gaps, Holm over the {len(switches)}, p < 0.05) towards every switch off's: "
                f"{'; '.join(moved) or 'none'}.")

        def cells(g: Gap) -> list[str]:
            return [_shown(g.first, digits), _shown(g.second, digits), num(g.size, digits),
                    f"{g.test['test']}, {p(g.test['p_value'])}"]
        rows = [["as the code", *cells(c.code), "", "", ""], ["every switch off", *cells(c.every_off), "", "", ""]]
        for s in c.by_change():
            g, test, holm = c.alone[s]
            rows.append([f"`{s}` off", *cells(g), num(c.change(s), digits),
                         f"{p(None if test is None else test.p_value)}, Holm {p(holm)}",
                         "yes" if c.towards(s) else "no"])
        header = ["departure", f"{first} (mean ± se)", f"{second} (mean ± se)", "gap", "its test, p",
                  "change of the gap", "Welch p, Holm", "towards every switch off"]
        return "\n".join([lead, "", table(header, rows)])
    return block


def _dip_sample(data: SweepData, **where: Any) -> DipSample:
    m = Measured.goals(data)
    return DipSample.of(m, m.one(**where))


def _described(sample: DipSample, digits: int) -> str:
    return f"{sample.shown(digits)} ({sample.falls()}; goals {_shown(sample.config, digits)})"


class DipAlone(NamedTuple):
    """A switch off alone at a cell read by its trials' dips, the test of its depths against the
    code's and its Holm-adjusted p."""

    sample: DipSample
    test: stats.Comparison
    holm: float | None


@dataclass(frozen=True)
class Dips(_Ablated):
    """A cell read by how far each trial's goal rate falls and recovers at its worst: the code,
    every switch off, and each switch off alone."""

    stretch: int  # steps in each of a trial's twenty stretches
    code: DipSample
    every_off: DipSample
    alone: dict[str, DipAlone]

    def change(self, s: str) -> float:
        """How far switch ``s`` off alone moves the mean depth from the code's."""
        return self.alone[s].sample.depth() - self.code.depth()

    def towards(self, s: str) -> bool:
        return (self.every_off.depth() - self.code.depth()) * self.change(s) > 0


def read_dips(load: Load, cell: str, switches: list[str]) -> Dips:
    """Each switch off alone from the code (sweeps ``<cell>-<switch>``) by the test the sweeps use
    for their own pairs (``core.stats.compare``) of the trials' depths, Holm over the switches."""
    data = load(FOLDER, [f"{cell}-{s}" for s in switches] + [f"{cell}-all-off"])
    code = _dip_sample(data[f"{cell}-{switches[0]}"], **{switches[0]: True})
    alone = {s: _dip_sample(data[f"{cell}-{s}"], **{s: False}) for s in switches}
    tests = [stats.compare(code.depths, alone[s].depths) for s in switches]
    holm = stats.holm([t.p_value for t in tests])
    return Dips(data[f"{cell}-all-off"].spec["steps"] // 20, code, _dip_sample(data[f"{cell}-all-off"]),
                {s: DipAlone(alone[s], t, h) for s, t, h in zip(switches, tests, holm, strict=True)})


def dips(cell: str, switches: list[str], digits: int = 1) -> Block:
    """A cell whose finding is the shape of a learning curve, read by how far each trial's goal rate
    falls and recovers at its worst (``report.deepest_dip``, goals per twentieth of the trial)."""
    def block(load: Load) -> str:
        c = read_dips(load, cell, switches)
        rows = []
        for s in c.by_change():
            a = c.alone[s]
            rows.append([f"`{s}`", a.sample.shown(digits), num(c.change(s), digits),
                         f"{a.test.test}, {p(a.test.p_value)}", p(a.holm), "yes" if c.towards(s) else "no",
                         a.sample.falls(), _shown(a.sample.config, digits)])
        moved = [f"`{s}` by {num(c.change(s), digits)}" for s in c.makers()]
        lead = (f"The deepest fall and recovery of the goals per {num(c.stretch)} steps, as the code (every switch "
                f"on): {_described(c.code, digits)}; every switch off: {_described(c.every_off, digits)}. Each switch "
                f"turned off alone: {len(moved)} of {len(switches)} change the depth significantly (Holm over the "
                f"{len(switches)}, p < 0.05) towards every switch off's: {'; '.join(moved) or 'none'}.")
        header = ["departure", "depth, off alone (mean ± se)", "change", "test, p", "Holm",
                  "towards every switch off", "off alone: the trials' falls", "goals, off alone"]
        return "\n".join([lead, "", table(header, rows)])
    return block


class DipWith(NamedTuple):
    """One switch turned on beside others from every switch off (sweep ``<cell>with-<switch>``):
    the trials' dips without it and with it, and the test of their depths."""

    without: DipSample
    with_it: DipSample
    test: stats.Comparison

    def makes(self) -> bool:
        """Whether turning it on deepens the dip significantly."""
        p_value = self.test.p_value
        return p_value is not None and p_value < 0.05 and self.with_it.depth() > self.without.depth()


def read_dip_with(load: Load, cell: str, switch: str) -> DipWith:
    key = f"{cell}with-{switch}"
    data = load(FOLDER, [key])[key]
    without, with_it = _dip_sample(data, **{switch: False}), _dip_sample(data, **{switch: True})
    return DipWith(without, with_it, stats.compare(without.depths, with_it.depths))


def _listed(names: Sequence[str]) -> str:
    quoted = [f"`{n}`" for n in names]
    return " and ".join(quoted) if len(quoted) < 3 else f"{', '.join(quoted[:-1])} and {quoted[-1]}"


def _dip_with_shown(c: DipWith, switch: str, together: Sequence[str], digits: int) -> str:
    return (f"`{switch}` with {_listed(together)} (depth {c.without.shown(digits)} → {c.with_it.shown(digits)}, "
            f"p = {p(c.test.p_value)})")


def dip_with(cell: str, switch: str, together: Sequence[str], digits: int = 1) -> Block:
    """A switch turned on beside ``together`` (the departures it acts with) from every switch off,
    read by the trials' dips: whether those departures together make the dip."""
    def block(load: Load) -> str:
        c = read_dip_with(load, cell, switch)
        return (f"Every switch off but {_listed(together)}: with `{switch}` off, the deepest fall and recovery "
                f"{_described(c.without, digits)}; with it on, {_described(c.with_it, digits)}; {c.test.test}, "
                f"p = {p(c.test.p_value)}.")
    return block


def _dip_makers(cell: Dips, digits: int) -> str:
    return "; ".join(f"`{s}` (depth {cell.code.shown(digits)} → {cell.alone[s].sample.shown(digits)}, "
                     f"Holm p = {p(cell.alone[s].holm)})" for s in cell.makers()) or "none"


class Finding(NamedTuple):
    """A row of the summary: the thesis' finding, what the correct agents find, the cell that carries
    it, the switches turned off alone from the code and those turned on alone from every one off."""

    finding: str
    correct: str
    cell: str
    off: list[str]
    on: list[str]
    goals: bool = False  # means in goals (mountain car)
    setting: str = ""  # a cell of two settings: the parameter they differ in
    dip: bool = False  # a cell read by its trials' dips (the finding is a learning curve's shape)
    together: tuple[str, ...] = ()  # a dip cell: ``on`` turned on beside these (sweeps ``<cell>with-<switch>``)


def summary(findings: list[Finding], digits: int = 1) -> Block:
    """The table finding → departures that make it → evidence: for each finding, the code and every
    switch off at its cell, the departures whose removal alone moves it towards every switch off,
    and those that alone move every switch off towards the code."""
    def block(load: Load) -> str:
        rows = []
        for f in findings:
            if f.setting:
                cell = read_gaps(load, f.cell, f.setting, f.off)
                ends = f"gap {_gap_shown(cell.code, digits)} / {_gap_shown(cell.every_off, digits)}"
                off = _gap_makers(cell, digits)
            elif f.dip:
                dipping = read_dips(load, f.cell, f.off)
                ends = f"depth {dipping.code.shown(digits)} / {dipping.every_off.shown(digits)}"
                off = _dip_makers(dipping, digits)
            else:
                code, every_off, _, _ = _read(load, f.cell, f.off, True, f.goals)
                ends = f"{_shown(code, digits)} / {_shown(every_off, digits)}"
                off = _makers(load, f.cell, f.off, True, digits, f.goals)
            if f.dip and f.on:
                made = [(s, c) for s in f.on if (c := read_dip_with(load, f.cell, s)).makes()]
                on = "; ".join(_dip_with_shown(c, s, f.together, digits) for s, c in made) or "none"
            else:
                on = _makers(load, f.cell, f.on, False, digits, f.goals)
            rows.append([f.finding, f.correct, ends, off, on])
        return table(["thesis' finding", "correct agents", "the code's agent at the cell: as the code / every "
                      "switch off", "off alone, moves it towards every switch off", "on alone (or with those named; "
                      "every other off), moves it towards the code"], rows)
    return block


CARTPOLE_DAC = ["terminal_value_zero", "type_level_average", "raw_low_reward", "best_type_bootstrap",
                "eligibility_at_next", "type_decay_theta", "stale_unchosen", "shared_exploration", "shared_range",
                "off_center_mean", "absolute_sigma", "unconfined_types", "code_tiles", "rounded_angle"]

CARTPOLE_DAC_OFF = [s for s in CARTPOLE_DAC if s != "unconfined_types"]  # moot with the code's shared range

MOUNTAINCAR_TRUNCATED = ["fixed_start", "terminal_value_zero", "greedy_nan", "shared_exploration", "stale_unchosen",
                         "absolute_sigma", "code_tiles", "goal_at_any_speed"]

# the clipped agent is also subject to the code's unclipped samples
MOUNTAINCAR_AVGREWARD = [*MOUNTAINCAR_TRUNCATED, "unconfined_types"]

# how the code's clipped agent climbs: its greedy type stuck "backward", whose samples push forward too
MOUNTAINCAR_CLIMBING = ("greedy_nan", "unconfined_types")

BLOCKS: dict[str, Block] = {
    "ablation-summary": summary([
        Finding("Cart pole (fig. 4.9, ch. 5): the double actor-critic beats single-level at the thesis' settings",
                "at the thesis' type-level settings the double actor-critic stays near the untrained policy; "
                "single-level's best is better", "cp-dac", CARTPOLE_DAC_OFF, CARTPOLE_DAC),
        Finding("Cart pole (fig. 4.2): λ_w does not matter at a given λ_θ (here λ_w 0.9375 against 0.75)",
                "λ_w 0.9375 is the worst critic decay whatever λ_θ", "cp-lamw", CARTPOLE_DAC_OFF, [],
                setting="lambda_w"),
        Finding("Cart pole (fig. 4.3): not very sensitive to the type-level step sizes (here α̂_w 0.001 against "
                "1e-4)",
                "very sensitive to α̂_w — but the flag the thesis varied as α̂_w drove the low-level critic in the "
                "code (its labels), whose step hardly matters with every switch off too: the labels make this finding",
                "cp-typestep", CARTPOLE_DAC_OFF, [], setting="alpha_w"),
        Finding("Cart pole (fig. 4.4): high sensitivity to α_r, the peak at 0.05 (here α_r 0.05 against 1e-4)",
                "little sensitivity: every α_r near the untrained policy", "cp-avgr", CARTPOLE_DAC_OFF, [],
                setting="alpha_r"),
        Finding("Cart pole (fig. 4.6): the low-level actor's step matters (here α_θ 0.001 against 0.1)",
                "hardly any effect of the low-level step sizes — but the flag the thesis varied as α_θ drove the "
                "type-level critic in the code, whose step matters with every switch off too (a smaller gap)",
                "cp-lowstep",
                CARTPOLE_DAC_OFF, [], setting="alpha_w_hat"),
        Finding("Mountain car (fig. 4.15): truncated actors reach no goal except at α_w = 0.1",
                "truncated CATV reaches the goal at every setting of the figure's grid, as clipped CATV does",
                "mc-truncated", MOUNTAINCAR_TRUNCATED, ["greedy_nan"], goals=True),
        Finding("Mountain car (fig. 4.13): clipped CATV reaches no goal at α_r = 0.01",
                "clipped CATV reaches the goal at every α_r of the figure (14 … 342 goals)",
                "mc-avgreward", MOUNTAINCAR_AVGREWARD, ["greedy_nan"], goals=True),
        Finding("Mountain car (fig. 4.12): CATV at the low ε 0, 1e-4 and 5e-4 a cluster at (almost) no goal",
                "clipped CATV reaches the goal at every ε of the figure, the low ones hundreds of times or more",
                "mc-epsilon", MOUNTAINCAR_AVGREWARD, ["greedy_nan"], goals=True),
        Finding("Mountain car (fig. 4.14): clipped CATV at 8 of its 16 step-size settings at zero return (here "
                "α_w 0.001, α_θ 0.001)",
                "clipped CATV reaches the goal at every setting of the figure's grid",
                "mc-clipped", MOUNTAINCAR_AVGREWARD, ["greedy_nan"], goals=True),
        Finding("Mountain car (fig. 4.18): CATV's learning curve dips near 400,000 steps in every trial (here "
                "α_w 0.01, α_θ 0.01; the deepest fall and recovery of a trial's goals per 50,000 steps)",
                "no dip in the mean curve: a correct clipped CATV's seeds fall, if at all, at scattered times",
                "mc-dip", MOUNTAINCAR_AVGREWARD, ["stale_unchosen"], goals=True, dip=True,
                together=MOUNTAINCAR_CLIMBING)]),
    "ablation-cartpole-dac-off": alone("cp-dac", CARTPOLE_DAC_OFF, base=True),
    "ablation-cartpole-dac-on": alone("cp-dac", CARTPOLE_DAC, base=False),
    "ablation-mountaincar-truncated-off": alone("mc-truncated", MOUNTAINCAR_TRUNCATED, base=True, goals=True),
    "ablation-mountaincar-avgreward-off": alone("mc-avgreward", MOUNTAINCAR_AVGREWARD, base=True, goals=True),
    # the double actor-critic's sweeps store the code's step-size labels (THESIS_LABELS); shown as the thesis' names
    "ablation-cartpole-trace": between("cp-lamw", "lambda_w", CARTPOLE_DAC_OFF),
    "ablation-cartpole-type-steps": between("cp-typestep", "alpha_w", CARTPOLE_DAC_OFF, "alpha_w_hat"),
    "ablation-cartpole-avg-reward": between("cp-avgr", "alpha_r", CARTPOLE_DAC_OFF),
    "ablation-cartpole-low-steps": between("cp-lowstep", "alpha_w_hat", CARTPOLE_DAC_OFF, "alpha_theta"),
    "ablation-mountaincar-epsilon-off": alone("mc-epsilon", MOUNTAINCAR_AVGREWARD, base=True, goals=True),
    "ablation-mountaincar-clipped-off": alone("mc-clipped", MOUNTAINCAR_AVGREWARD, base=True, goals=True),
    # on mountain car only the one departure that off alone made the finding is turned on alone
    "ablation-mountaincar-truncated-on": alone("mc-truncated", ["greedy_nan"], base=False, goals=True),
    "ablation-mountaincar-avgreward-on": alone("mc-avgreward", ["greedy_nan"], base=False, goals=True),
    "ablation-mountaincar-epsilon-on": alone("mc-epsilon", ["greedy_nan"], base=False, goals=True),
    "ablation-mountaincar-clipped-on": alone("mc-clipped", ["greedy_nan"], base=False, goals=True),
    "ablation-mountaincar-dip-off": dips("mc-dip", MOUNTAINCAR_AVGREWARD),
    "ablation-mountaincar-dip-with": dip_with("mc-dip", "stale_unchosen", MOUNTAINCAR_CLIMBING),
}
