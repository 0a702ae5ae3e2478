"""What made the thesis' numbers (``thesis-code-ablation/``): an agent of the thesis' code at a
cell that carries one of its findings, each of its departures from the text turned off alone
(``specs/thesis-code-ablation/<cell>-<switch>``: the switch as the code and off), and every one
off (``<cell>-all-off``: the correct agent, statistically). Each departure's effect is read by the
sweep's own test of its two configurations, Holm-adjusted over the cell's departures."""

from core import stats
from service.analysis.findings.measures import Measured, num, p, table
from service.analysis.findings.source import Block, Load
from service.analysis.report import SweepData

FOLDER = "thesis-code-ablation"
HEADER = ["departure off alone", "as the code (mean ± se)", "off alone (mean ± se)", "change", "test, p",
          "Holm over the cell's departures", "towards every switch off"]


def _effect(data: SweepData, switch: str) -> tuple[dict, dict, dict]:
    """(as the code, off, their test) of one switch's sweep."""
    m = Measured(data)
    code, off = m.one(**{switch: True}), m.one(**{switch: False})
    [row] = m.pairs({switch: True}, {switch: False})
    return code, off, row


def departures(cell: str, switches: list[str], digits: int = 1) -> Block:
    """The ablation table of one cell (its sweeps ``<cell>-<switch>`` and ``<cell>-all-off``)."""
    def block(load: Load) -> str:
        data = load(FOLDER, [f"{cell}-{s}" for s in switches] + [f"{cell}-all-off"])
        every_off = Measured(data[f"{cell}-all-off"]).one()
        effects = {s: _effect(data[f"{cell}-{s}"], s) for s in switches}
        holm = dict(zip(switches, stats.holm([effects[s][2]["p_value"] for s in switches]), strict=True))
        code = Measured(data[f"{cell}-{switches[0]}"]).one(**{switches[0]: True})
        rows, moved = [], []
        for s in sorted(switches, key=lambda s: -abs(effects[s][1]["mean"] - effects[s][0]["mean"])):
            a, b, row = effects[s]
            change = b["mean"] - a["mean"]
            towards = (every_off["mean"] - a["mean"]) * change > 0
            adjusted = holm[s]
            if adjusted is not None and adjusted < 0.05:
                moved.append((s, change, towards))
            rows.append([f"`{s}`", _shown(a, digits), _shown(b, digits), num(change, digits),
                         f"{row['test']}, {p(row['p_value'])}", p(adjusted), "yes" if towards else "no"])
        lead = (f"As the code (every switch on): {_shown(code, digits)}; every switch off (the correct agent, "
                f"statistically): {_shown(every_off, digits)}. Off alone, {len(moved)} of {len(switches)} "
                f"departures change it significantly (Holm, p < 0.05): "
                + ("; ".join(f"`{s}` by {num(c, digits)} ({'towards' if t else 'away from'} every switch off)"
                             for s, c, t in moved) or "none") + ".")
        return "\n".join([lead, "", table(HEADER, rows)])
    return block


def _shown(config: dict, digits: int) -> str:
    return f"{num(config['mean'], digits)} ± {num(config['se'], digits)}"


CARTPOLE_DAC = ["terminal_value_zero", "type_level_average", "raw_low_reward", "best_type_bootstrap",
                "eligibility_at_next", "type_decay_theta", "stale_unchosen", "shared_exploration", "shared_range",
                "off_center_mean", "absolute_sigma", "code_tiles", "rounded_angle"]

BLOCKS: dict[str, Block] = {"ablation-cartpole-dac": departures("cp-dac", CARTPOLE_DAC)}
