// Two sweeps side by side: setting by setting (the same values of the parameters either
// sweep varies) and best against best, with the probability of improvement and the two best
// configurations' performance profiles, as GET /compare serves them.
import { get } from "../api.js";
import { fill, h, interval, label, num, sweptNames } from "../dom.js";
import * as plots from "../plots.js";

export async function render(main, params) {
  const { sweeps } = await get("/sweeps?limit=1000");
  const a = params.get("a") || (sweeps[1] ? String(sweeps[sweeps.length - 2].id) : "");
  const b = params.get("b") || (sweeps[0] ? String(sweeps[sweeps.length - 1].id) : "");
  const pick = (id, value) => h("select", { id }, sweeps.map((s) =>
    h("option", { value: s.id, selected: String(s.id) === value }, `#${s.id} ${s.name}`)));
  const selA = pick("compare-a", a), selB = pick("compare-b", b);
  const out = h("div", { id: "comparison" });
  fill(main, h("h1", {}, "Compare two sweeps"),
       h("div", { class: "row" }, h("label", {}, "A: ", selA), h("label", {}, "B: ", selB),
         h("button", { class: "primary", id: "compare-go",
                       onclick: () => { location.hash = `#/compare?a=${selA.value}&b=${selB.value}`; } }, "Compare")),
       out);
  if (!a || !b) { fill(out, h("p", { class: "muted" }, "Needs two sweeps.")); return; }
  const [sa, sb, cmp, ra, rb] = await Promise.all([get(`/sweeps/${a}`), get(`/sweeps/${b}`),
    get(`/compare?sweeps=${a},${b}`), get(`/sweeps/${a}/results`), get(`/sweeps/${b}/results`)]);
  const paramsA = new Map(ra.configs.map((c) => [c.config_id, c.params]));
  const paramsB = new Map(rb.configs.map((c) => [c.config_id, c.params]));
  const names = [...new Set([...sweptNames(sa.spec), ...sweptNames(sb.spec)])];
  const same = cmp.rows.filter((r) => names.length > 0 &&
    names.every((n) => paramsA.get(r.a)[n] === paramsB.get(r.b)[n]));
  const row = (r) => h("tr", {},
    h("td", {}, names.length ? label(paramsA.get(r.a), names) : "–"),
    h("td", { class: "num" }, `${r.a} / ${r.b}`),
    h("td", { class: "num" }, num(r.mean_a)), h("td", { class: "num" }, num(r.mean_b)),
    h("td", {}, r.test), h("td", { class: "num" }, num(r.p_value)),
    h("td", {}, verdict(r)), h("td", { class: "num improvement" }, num(r.p_improvement, 3)));
  const head = h("thead", {}, h("tr", {}, ["setting", "configs A / B", "mean A", "mean B", "test", "p", `at alpha ${cmp.alpha}`,
                                           "P(A > B)"].map((c) => h("th", {}, c))));
  const imp = cmp.best_improvement;
  const profiles = h("div", { class: "plot", id: "profiles" });
  fill(out,
       h("p", {}, h("b", {}, "A: "), h("a", { href: `#/sweeps/${sa.id}` }, sa.name), ` (${sa.spec.env}, ${sa.spec.algorithm})`),
       h("p", {}, h("b", {}, "B: "), h("a", { href: `#/sweeps/${sb.id}` }, sb.name), ` (${sb.spec.env}, ${sb.spec.algorithm})`),
       h("h2", {}, "Best against best"),
       cmp.best ? h("table", { id: "best-vs-best" }, head.cloneNode(true), h("tbody", {}, bestRow(cmp.best, paramsA, paramsB)))
                : h("p", { class: "muted" }, "Needs finished trials in both."),
       imp ? h("p", { id: "best-improvement", dataset: { probability: imp.probability, low: imp.low, high: imp.high } },
               `P(a run of A's best beats one of B's best) = ${num(imp.probability, 3)}, `
               + `${imp.level * 100}% interval ${interval(imp.low, imp.high)}: `
               + `${readings(cmp.best, imp)}.`)
           : null,
       cmp.profiles ? h("div", { class: "card" }, h("h2", {}, "Performance profiles of the two best"), profiles) : null,
       h("h2", {}, "Setting by setting"),
       same.length ? h("table", { id: "setting-by-setting" }, head, h("tbody", {}, same.map(row)))
                   : h("p", { class: "muted" }, "The two sweeps share no setting of the parameters they vary."));
  if (cmp.profiles) plots.profiles(profiles, cmp.profiles, [`A: ${sa.name}`, `B: ${sb.name}`]);
}

function bestRow(r, paramsA, paramsB) {
  const pa = paramsA.get(r.a), pb = paramsB.get(r.b);
  const differ = Object.keys(pa).filter((k) => pa[k] !== pb[k]);
  return h("tr", {},
    h("td", {}, differ.length ? `A: ${label(pa, differ)}; B: ${label(pb, differ)}` : "the same parameters"),
    h("td", { class: "num" }, `${r.a} / ${r.b}`),
    h("td", { class: "num" }, num(r.mean_a)), h("td", { class: "num" }, num(r.mean_b)),
    h("td", {}, r.test), h("td", { class: "num" }, num(r.p_value)),
    h("td", {}, verdict(r)), h("td", { class: "num improvement" }, num(r.p_improvement, 3)));
}

/** The interval's verdict on best against best, and whether the t-test's agrees with it. */
function readings(best, imp) {
  const byInterval = imp.low > 0.5 ? "A better" : imp.high < 0.5 ? "B better" : "not different";
  const byTest = best ? verdict(best) : null;
  const said = byInterval === "not different" ? "the interval holds ½: no difference shown" : `${byInterval[0]} is better`;
  if (byTest === null) return said;
  return `${said}; the t-test says ${byTest}: the two readings ${byTest === byInterval ? "agree" : "disagree"}`;
}

function verdict(r) {
  return r.significant ? (r.mean_a > r.mean_b ? "A better" : "B better") : "not different";
}
