// One sweep: its progress, results table (with bootstrap intervals), sensitivity plot and
// summary, learning curves, significance matrix and failed trials; refreshed while it runs.
import { download, get, maxTableConfigs, post, showProblem } from "../api.js";
import { duration, fill, h, interval, label, meanSe, num, progressBar, runTime, statusBadge, sweptNames, when }
  from "../dom.js";
import * as plots from "../plots.js";
import { busy, poll } from "../poll.js";

const ROWS = 100; // results rows per page of the table
const MATRIX = 30; // the significance matrix shows at most this many configurations (the best)
const CURVES = 3; // curves shown at first: the best configurations
const LEVEL = 0.95; // of every interval shown

export async function render(main, params) {
  const id = Number(params.get("id"));
  const view = new SweepView(main, id);
  return poll(() => view.refresh(), (sweep) => (busy(sweep.status) ? 2000 : null));
}

class SweepView {
  constructor(main, id) {
    this.id = id;
    this.sort = { key: "mean", dir: -1 };
    this.page = 0;
    this.chosen = null; // configuration ids whose curves are shown
    this.alpha = 0.05;
    this.holm = false;
    this.results = [];
    this.estimator = "mean"; // whose interval the table shows: "mean" or "iqm"
    this.intervals = new Map(); // config id -> {estimate, low, high}
    this.intervalNote = "";
    this.curveData = new Map(); // config id -> its curve, for the data as it is now
    this.lastN = -1;
    this.el = {
      head: h("div", { class: "card", id: "sweep-head" }),
      table: h("div", { id: "results" }),
      sensControls: h("div", { class: "row" }), sens: h("div", { class: "plot", id: "sensitivity" }),
      sensSummary: h("div", { id: "sensitivity-summary" }),
      curves: h("div", { class: "plot", id: "curves" }),
      sigControls: h("div", { class: "row" }), sig: h("div", { class: "plot", id: "significance" }),
      sigNote: h("p", { class: "muted" }),
      failed: h("div", { id: "failed" }),
    };
    fill(main, this.el.head,
         h("h2", {}, "Results"), this.el.table,
         h("div", { class: "grid2" },
           h("div", { class: "card" }, h("h2", {}, "Sensitivity"), this.el.sensControls, this.el.sens,
             this.el.sensSummary),
           h("div", { class: "card" }, h("h2", {}, "Learning curves"),
             h("p", { class: "muted" }, "Tick configurations in the table to add or remove their curves."),
             this.el.curves)),
         h("div", { class: "card" }, h("h2", {}, "Pairwise significance"), this.el.sigControls, this.el.sigNote,
           this.el.sig),
         h("h2", {}, "Failed trials"), this.el.failed);
  }

  async refresh() {
    const [sweep, { configs }] = await Promise.all([get(`/sweeps/${this.id}`), get(`/sweeps/${this.id}/results`)]);
    this.sweep = sweep;
    this.names = sweptNames(sweep.spec);
    this.renderHead();
    this.results = configs;
    const n = configs.reduce((s, c) => s + c.n, 0);
    this.best = bestOf(configs);
    let loading = null;
    if (n !== this.lastN) { // something finished: the plots and tables that depend on it
      this.lastN = n;
      this.curveData = new Map();
      loading = Promise.all([this.loadIntervals(), this.loadCurves(), this.loadSignificance(), this.loadFailed(),
                             this.loadSensitivitySummary()]);
      await new Promise((resolve) => setTimeout(resolve, 0)); // their requests leave before the drawing below
    }
    this.renderTable();
    if (loading) {
      await afterPaint(); // the table first: it is what a reader reads, the plots come after it
      this.renderSensitivity();
      await loading;
    }
    return sweep;
  }

  renderHead() {
    const s = this.sweep;
    const p = s.progress;
    const buttons = h("div", { class: "row" },
      h("button", { id: "download-csv", onclick: () => download(`/sweeps/${s.id}/trials?format=csv`,
                                                                   `sweep-${s.id}.csv`).catch(showProblem) },
        "Download CSV"),
      busy(s.status) ? this.cancelButton() : null);
    fill(this.el.head,
         h("h1", { id: "sweep-name" }, s.name),
         h("div", { class: "row" },
           h("span", {}, `#${s.id}`), h("span", {}, `${s.spec.env} · ${s.spec.algorithm}`),
           h("span", {}, `${Number(s.spec.steps).toLocaleString("en-US")} steps · ${s.spec.seeds} seeds`),
           h("span", { id: "sweep-status" }, statusBadge(s.status)), progressBar(p),
           h("span", { class: "done-count" }, `${p.done} / ${p.total} done`),
           p.failed ? h("span", {}, `${p.failed} failed`) : null,
           h("span", { class: "muted" }, `submitted ${when(s.created_at)}, ${duration(runTime(s))}`)),
         buttons);
  }

  cancelButton() {
    let armed = false;
    const button = h("button", { class: "danger", id: "cancel" }, "Cancel sweep");
    button.addEventListener("click", async () => {
      if (!armed) { armed = true; button.textContent = "Click again to cancel"; return; }
      button.disabled = true;
      try {
        await post(`/sweeps/${this.id}/cancel`);
        await this.refresh();
      } catch (error) {
        showProblem(error);
        button.disabled = false;
      }
    });
    return button;
  }

  renderTable() {
    const { key, dir } = this.sort;
    const value = (c) => (key === "mean" ? c.mean : key === "events" ? c.events_mean : key === "n" ? c.n
      : key === "config_id" ? c.config_id : c.params[key]);
    const rows = [...this.results].sort((a, b) => {
      const va = value(a), vb = value(b);
      if (va === vb) return a.config_id - b.config_id;
      if (va === null || va === undefined) return 1;
      if (vb === null || vb === undefined) return -1;
      return (va < vb ? -1 : 1) * dir;
    });
    const pages = Math.max(1, Math.ceil(rows.length / ROWS));
    this.page = Math.min(this.page, pages - 1);
    const shown = rows.slice(this.page * ROWS, (this.page + 1) * ROWS);
    const chosen = new Set(this.chosenIds());
    const th = (k, text, cls = "") => h("th", {
      class: `sortable ${cls}`, dataset: { key: k }, title: "sort",
      onclick: () => { this.sort = { key: k, dir: this.sort.key === k ? -this.sort.dir : (k === "mean" ? -1 : 1) };
                       this.renderTable(); } },
      text + (key === k ? (dir > 0 ? " ▲" : " ▼") : ""));
    const ciHead = this.estimator === "mean" ? `${LEVEL * 100}% CI of the mean` : `IQM [${LEVEL * 100}% CI]`;
    const ciText = (ci) => (!ci ? "–" : this.estimator === "mean" ? interval(ci.low, ci.high)
      : `${num(ci.estimate)} ${interval(ci.low, ci.high)}`);
    const table = h("table", { id: "results-table" },
      h("thead", {}, h("tr", {}, h("th", {}, ""), th("config_id", "config", "num"),
                       this.names.map((n) => th(n, n, "num")), th("n", "n", "num"),
                       th("mean", "mean ± SE", "num"), h("th", { class: "num", title: "percentile bootstrap over "
                         + "the seeds (GET /sweeps/{id}/results?ci=)" }, ciHead),
                       th("events", "events ± SE", "num"), h("th", {}, "curve"))),
      h("tbody", {}, shown.map((c) => h("tr", { class: c.config_id === this.best ? "best" : "",
                                                dataset: { config: c.config_id } },
        h("td", { title: c.config_id === this.best ? "the best configuration (highest mean)" : "" },
          c.config_id === this.best ? "★" : ""),
        h("td", { class: "num" }, c.config_id),
        this.names.map((n) => h("td", { class: "num" }, String(c.params[n]))),
        h("td", { class: "num" }, c.n),
        h("td", { class: "num mean", dataset: { mean: c.mean ?? "", se: c.se ?? "" },
               title: c.diverged ? "runs whose learning diverged (a return that is not a number)" : "" },
          c.diverged ? `diverged (${c.diverged} of ${c.n})` : meanSe(c.mean, c.se)),
        ciCell(this.intervals.get(c.config_id), ciText),
        h("td", { class: "num" }, meanSe(c.events_mean, c.events_se)),
        h("td", {}, h("input", { type: "checkbox", checked: chosen.has(c.config_id), "aria-label": "show its curve",
                                 onchange: (e) => this.toggleCurve(c.config_id, e.target.checked) }))))));
    const pager = pages > 1 ? h("div", { class: "pager" },
      h("button", { disabled: this.page === 0, onclick: () => { this.page--; this.renderTable(); } }, "« previous"),
      h("span", {}, `rows ${this.page * ROWS + 1}–${Math.min(rows.length, (this.page + 1) * ROWS)} of ${rows.length}`),
      h("button", { disabled: this.page >= pages - 1, onclick: () => { this.page++; this.renderTable(); } }, "next »"))
      : null;
    const estimator = h("label", {}, "interval of the: ",
      h("select", { id: "estimator", onchange: (e) => { this.estimator = e.target.value;
                                                         this.loadIntervals().catch(showProblem); } },
        [["mean", "mean"], ["iqm", "interquartile mean"]].map(([v, t]) =>
          h("option", { value: v, selected: v === this.estimator }, t))));
    fill(this.el.table, h("div", { class: "row" }, estimator, this.intervalNote ?
      h("span", { class: "muted" }, this.intervalNote) : null), table, pager);
  }

  /** Every configuration's bootstrap interval (of a sweep the service computes them for at once). */
  async loadIntervals() {
    const limit = await maxTableConfigs();
    if (this.results.length > limit) {
      this.intervals = new Map();
      this.intervalNote = `Intervals are computed for up to ${limit} configurations at once; this sweep has ` +
        `${this.results.length}.`;
    } else {
      const { configs } = await get(`/sweeps/${this.id}/results?ci=${LEVEL}&estimator=${this.estimator}`);
      this.intervals = new Map(configs.map((c) => [c.config_id, c.ci]));
      this.intervalNote = "";
    }
    this.renderTable();
  }

  /** Which parameter the result depends on: per value the best configuration, and their spread. */
  async loadSensitivitySummary() {
    if (!this.names.length) { fill(this.el.sensSummary); return; }
    if (this.results.length > await maxTableConfigs()) {
      fill(this.el.sensSummary, h("p", { class: "muted" }, "The sensitivity summary is computed for smaller sweeps."));
      return;
    }
    const { parameters } = await get(`/sweeps/${this.id}/sensitivity?ci=${LEVEL}`);
    fill(this.el.sensSummary,
      h("p", { class: "muted" }, "Per value of a parameter, the best configuration's mean (the others tuned); the "
        + `spread is the highest of those minus the lowest, with its ${LEVEL * 100}% bootstrap interval.`),
      h("table", { id: "sensitivity-table" },
        h("thead", {}, h("tr", {}, ["parameter", "spread of the best means", "best mean per value"]
          .map((c) => h("th", {}, c)))),
        h("tbody", {}, parameters.map((p) => h("tr", { dataset: { parameter: p.name } },
          h("td", {}, p.name),
          h("td", { class: "num spread", dataset: { estimate: p.spread.estimate ?? "", low: p.spread.low ?? "",
                                                    high: p.spread.high ?? "" } },
            `${num(p.spread.estimate)} ${interval(p.spread.low, p.spread.high)}`),
          h("td", {}, p.values.map((v) => `${v.value}: ${num(v.estimate)}`).join(" · ")))))));
  }

  renderSensitivity() {
    const names = this.names;
    if (!names.length) { fill(this.el.sensControls, h("span", { class: "muted" }, "The sweep varies no parameter.")); return; }
    if (!this.sens || !names.includes(this.sens.x)) this.sens = defaultAxes(this.sweep.spec.grid);
    const select = (value, options, onchange, id) => h("select", { id, onchange: (e) => onchange(e.target.value) },
      options.map((o) => h("option", { value: o, selected: o === value }, o || "(none)")));
    const others = names.filter((n) => n !== this.sens.x && n !== this.sens.line);
    const bestParams = (this.results.find((c) => c.config_id === this.best) || this.results[0] || { params: {} }).params;
    const fixed = Object.fromEntries(others.map((n) => [n, bestParams[n]]));
    fill(this.el.sensControls,
         h("label", {}, "x: ", select(this.sens.x, names, (v) => { this.sens.x = v; this.renderSensitivity(); }, "sens-x")),
         h("label", {}, "one line per: ",
           select(this.sens.line, ["", ...names.filter((n) => n !== this.sens.x)],
                  (v) => { this.sens.line = v; this.renderSensitivity(); }, "sens-line")),
         others.length ? h("span", { class: "muted" }, `others held at the best: ${label(fixed, others)}`) : null);
    plots.sensitivity(this.el.sens, this.results, this.sens.x, this.sens.line, fixed);
  }

  chosenIds() {
    if (this.chosen === null) {
      return [...this.results].filter((c) => c.mean !== null).sort((a, b) => b.mean - a.mean)
        .slice(0, CURVES).map((c) => c.config_id);
    }
    return this.chosen;
  }

  toggleCurve(id, on) {
    const ids = new Set(this.chosenIds());
    if (on) ids.add(id); else ids.delete(id);
    this.chosen = [...ids];
    this.loadCurves().catch(showProblem);
  }

  /** The chosen configurations' curves: only those are fetched (a large sweep's are megabytes). */
  async loadCurves() {
    const ids = this.chosenIds();
    const missing = ids.filter((id) => !this.curveData.has(id));
    if (missing.length) {
      for (const c of (await get(`/sweeps/${this.id}/curves?configs=${missing.join(",")}`)).curves) {
        this.curveData.set(c.config_id, c);
      }
    }
    await afterPaint();
    const chosen = this.chosenIds().map((id) => this.curveData.get(id)).filter((c) => c && c.n > 0);
    plots.curves(this.el.curves, chosen, this.sweep.spec.steps, this.names);
  }

  async loadSignificance() {
    const ranked = [...this.results].filter((c) => c.mean !== null).sort((a, b) => b.mean - a.mean);
    const ids = ranked.slice(0, MATRIX).map((c) => c.config_id);
    const controls = h("div", { class: "row" },
      h("label", {}, "alpha: ", h("select", { id: "alpha", onchange: (e) => { this.alpha = Number(e.target.value);
                                                                            this.loadSignificance().catch(showProblem); } },
        [0.01, 0.05, 0.1].map((a) => h("option", { value: a, selected: a === this.alpha }, a)))),
      h("label", {}, h("input", { type: "checkbox", id: "holm", checked: this.holm,
                                  onchange: (e) => { this.holm = e.target.checked; this.loadSignificance().catch(showProblem); } }),
        " Holm-adjusted (over the pairs shown)"));
    fill(this.el.sigControls, controls);
    if (ids.length < 2) {
      fill(this.el.sigNote, "Needs two configurations with a mean (finished trials, none diverged).");
      return;
    }
    fill(this.el.sigNote, ranked.length > MATRIX ? `The ${MATRIX} best of ${ranked.length} configurations, best first.`
                                                 : "Configurations best first.");
    const query = ranked.length > MATRIX ? `&configs=${ids.join(",")}` : "";
    const { rows } = await get(`/sweeps/${this.id}/significance?alpha=${this.alpha}${query}`);
    await afterPaint();
    const labels = new Map(ranked.map((c) => [c.config_id, this.names.length ? `${c.config_id}: ${label(c.params, this.names)}`
                                                                              : `config ${c.config_id}`]));
    plots.significance(this.el.sig, ids, rows, this.alpha, this.holm, labels);
  }

  async loadFailed() {
    if (!this.sweep.progress.failed) { fill(this.el.failed, h("p", { class: "muted" }, "None.")); return; }
    const { trials } = await get(`/sweeps/${this.id}/trials?status=failed&limit=100`);
    fill(this.el.failed, h("table", { id: "failed-table" },
      h("thead", {}, h("tr", {}, ["trial", "config", "seed", "attempts", "error"].map((c) => h("th", {}, c)))),
      h("tbody", {}, trials.map((t) => h("tr", {},
        h("td", { class: "num" }, t.trial_id), h("td", { class: "num" }, t.config_id), h("td", { class: "num" }, t.seed),
        h("td", { class: "num" }, t.attempts), h("td", {}, h("pre", { class: "error" }, t.error || "")))))),
      this.sweep.progress.failed > trials.length ? h("p", { class: "muted" }, `the first ${trials.length} of ${num(this.sweep.progress.failed)}`) : null);
  }
}

function ciCell(ci, text) {
  return h("td", { class: "num ci", dataset: ci ? { estimate: ci.estimate ?? "", low: ci.low ?? "",
                                                    high: ci.high ?? "" } : {} }, text(ci));
}

function bestOf(configs) {
  let best = null;
  for (const c of configs) if (c.mean !== null && (best === null || c.mean > best.mean)) best = c;
  return best ? best.config_id : null;
}

/** Once the browser has painted what is on the page: each plot is drawn in a task of its own. */
function afterPaint() {
  return new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 0)));
}

/** The thesis' figure: the parameter with the most values along x, one line per value of the
 *  one with the fewest (none when it has more than 10: a legend of more is not read). */
function defaultAxes(grid) {
  const names = Object.keys(grid).sort((a, b) => grid[b].length - grid[a].length);
  const line = names.length > 1 && grid[names[names.length - 1]].length <= 10 ? names[names.length - 1] : "";
  return { x: names[0], line };
}
