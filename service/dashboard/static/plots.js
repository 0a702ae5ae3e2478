// The charts, drawn by the vendored plotly.js (a global, loaded by index.html before the modules).
const Plotly = window.Plotly;
const CONFIG = { displaylogo: false, responsive: true };
const LAYOUT = { margin: { l: 70, r: 20, t: 36, b: 56 }, font: { family: "system-ui, sans-serif", size: 12 },
                 paper_bgcolor: "#fff", plot_bgcolor: "#fff", hovermode: "closest" };

/** Text for plotly, which reads a few tags in its strings: shown as written, as none. */
export function plain(value) {
  return String(value).replaceAll("&", "&amp;").replaceAll("<", "&lt;").replaceAll(">", "&gt;");
}

function logWanted(values) {
  const v = values.filter((x) => typeof x === "number");
  return v.length === values.length && v.every((x) => x > 0) && Math.max(...v) / Math.min(...v) >= 100;
}

/**
 * The thesis' sensitivity figure: mean return with standard-error bars against parameter ``x``,
 * one line per value of ``line`` (or one line), other swept parameters held at ``fixed``.
 */
export function sensitivity(el, configs, x, line, fixed) {
  const held = configs.filter((c) => c.mean !== null &&
    Object.entries(fixed).every(([k, v]) => k === x || k === line || c.params[k] === v));
  const groups = new Map();
  for (const c of held) {
    const key = line ? c.params[line] : "";
    if (!groups.has(key)) groups.set(key, []);
    groups.get(key).push(c);
  }
  const xs = [...new Set(held.map((c) => c.params[x]))];
  const numeric = xs.every((v) => typeof v === "number");
  const traces = [...groups.entries()].map(([key, cs]) => {
    cs.sort((a, b) => (numeric ? a.params[x] - b.params[x] : String(a.params[x]).localeCompare(String(b.params[x]))));
    return {
      type: "scatter", mode: "lines+markers", name: plain(line ? `${line}=${key}` : "mean"),
      x: cs.map((c) => (numeric ? c.params[x] : plain(c.params[x]))), y: cs.map((c) => c.mean),
      error_y: { type: "data", array: cs.map((c) => c.se ?? 0), visible: true },
      customdata: cs.map((c) => [c.config_id, c.n]),
      hovertemplate: `${plain(x)}=%{x}<br>mean %{y:.4g} ± %{error_y.array:.2g}<br>config %{customdata[0]}, n %{customdata[1]}<extra></extra>`,
      meta: { role: "line", value: String(key) },
    };
  });
  const layout = { ...LAYOUT, title: { text: "Total return against " + plain(x), font: { size: 14 } },
                   xaxis: { title: { text: plain(x) }, type: numeric && logWanted(xs) ? "log" : undefined,
                            exponentformat: "power" },
                   yaxis: { title: { text: "mean total return ± SE" } }, showlegend: true };
  return Plotly.react(el, traces, layout, CONFIG);
}

/** Learning curves: the mean reward rate so far with a standard-error band, per chosen configuration. */
export function curves(el, chosen, steps, names) {
  const traces = [];
  chosen.forEach((c, i) => {
    const color = PALETTE[i % PALETTE.length];
    const x = c.mean.map((_, k) => Math.round(((k + 1) * steps) / c.mean.length));
    const name = plain(`config ${c.config_id}` + (names.length ? `: ${names.map((n) => `${n}=${c.params[n]}`).join(", ")}` : ""));
    traces.push({ type: "scatter", mode: "lines", x, y: c.mean.map((m, k) => m + c.se[k]), line: { width: 0 },
                  hoverinfo: "skip", showlegend: false, legendgroup: String(c.config_id), meta: { role: "band" } });
    traces.push({ type: "scatter", mode: "lines", x, y: c.mean.map((m, k) => m - c.se[k]), line: { width: 0 },
                  fill: "tonexty", fillcolor: color + "33", hoverinfo: "skip", showlegend: false,
                  legendgroup: String(c.config_id), meta: { role: "band" } });
    traces.push({ type: "scatter", mode: "lines", x, y: c.mean, name, line: { color, width: 2 },
                  legendgroup: String(c.config_id), meta: { role: "mean", config: c.config_id },
                  hovertemplate: `config ${c.config_id}, step %{x}<br>reward rate %{y:.4g}<extra></extra>` });
  });
  const layout = { ...LAYOUT, title: { text: "Learning curves (mean ± SE over seeds)", font: { size: 14 } },
                   xaxis: { title: { text: "step" } }, yaxis: { title: { text: "reward per step so far" } },
                   legend: { orientation: "h", y: -0.25 } };
  return Plotly.react(el, traces, layout, CONFIG);
}

/** Performance profiles: the fraction of runs above each threshold, with its bootstrap band. */
export function profiles(el, answer, names) {
  const traces = [];
  answer.profiles.forEach((p, i) => {
    const color = PALETTE[i % PALETTE.length];
    const x = answer.thresholds;
    traces.push({ type: "scatter", mode: "lines", x, y: p.high, line: { width: 0 }, hoverinfo: "skip",
                  showlegend: false, meta: { role: "band" } });
    traces.push({ type: "scatter", mode: "lines", x, y: p.low, line: { width: 0 }, fill: "tonexty",
                  fillcolor: color + "33", hoverinfo: "skip", showlegend: false, meta: { role: "band" } });
    traces.push({ type: "scatter", mode: "lines", x, y: p.fraction, line: { color, width: 2, shape: "hv" },
                  name: plain(`${names[i] ?? ""} (config ${p.config_id}, n ${p.n})`),
                  meta: { role: "profile", config: p.config_id },
                  hovertemplate: "return > %{x:.4g}: %{y:.2f} of the runs<extra></extra>" });
  });
  const layout = { ...LAYOUT, title: { text: `Fraction of runs above each return (${answer.level * 100}% bands)`,
                                       font: { size: 14 } },
                   xaxis: { title: { text: "total return" } }, yaxis: { title: { text: "fraction of runs" }, range: [0, 1.02] },
                   legend: { orientation: "h", y: -0.25 } };
  return Plotly.react(el, traces, layout, CONFIG);
}

/** The pairwise significance matrix: a heat map of p-values, significant pairs in red. */
export function significance(el, ids, rows, alpha, holm, labels) {
  const at = new Map(ids.map((id, i) => [id, i]));
  const z = ids.map(() => ids.map(() => null));
  const text = ids.map(() => ids.map(() => ""));
  for (const r of rows) {
    const i = at.get(r.a), j = at.get(r.b);
    if (i === undefined || j === undefined) continue;
    const p = holm ? r.p_holm : r.p_value;
    const note = `config ${r.a} (mean ${fmt(r.mean_a)}) vs config ${r.b} (mean ${fmt(r.mean_b)})<br>` +
      `${r.test === "welch" ? "Welch's" : "Student's"} t-test (${r.variance_test}: ${r.equal_var ? "equal" : "unequal"} variances), ` +
      `p = ${fmt(r.p_value)}${holm ? `, Holm-adjusted ${fmt(r.p_holm)}` : ""}`;
    z[i][j] = z[j][i] = p;
    text[i][j] = text[j][i] = note;
  }
  const names = ids.map((id) => plain(labels.get(id)));
  const short = ids.map(String); // the columns by id, the rows by id and parameters
  const trace = { type: "heatmap", x: short, y: names, z, text, zmin: 0, zmax: 1, hoverongaps: false,
                  hovertemplate: "%{text}<extra></extra>", meta: { role: "matrix", configs: ids.length },
                  colorscale: [[0, "#b2182b"], [alpha, "#ef8a62"], [alpha, "#d1e5f0"], [1, "#f7f7f7"]],
                  colorbar: { title: { text: holm ? "p (Holm)" : "p" } } };
  const layout = { ...LAYOUT, title: { text: `p-values, pairs below ${alpha} in red`, font: { size: 14 } },
                   height: Math.max(360, 140 + 24 * ids.length), margin: { l: 160, r: 20, t: 36, b: 60 },
                   xaxis: { type: "category", automargin: true, title: { text: "config" } },
                   yaxis: { type: "category", automargin: true, autorange: "reversed", dtick: 1 } };
  return Plotly.react(el, [trace], layout, CONFIG);
}

function fmt(x) {
  return x === null || x === undefined ? "–" : Number(x).toPrecision(4);
}

const PALETTE = ["#2d6cdf", "#d9480f", "#2f8f5b", "#8e44ad", "#c0392b", "#16a085", "#b7950b", "#34495e"];
