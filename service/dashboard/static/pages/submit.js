// Submitting a spec: pasted or uploaded, JSON or YAML; the API's validation errors shown
// item by item; the parameters of each environment and algorithm from GET /envs.
import { ApiError, get, post } from "../api.js";
import { fill, h } from "../dom.js";
import { load as loadYaml } from "../vendor/js-yaml-5.6.0.min.mjs";

export async function render(main) {
  const { envs } = await get("/envs");
  const text = h("textarea", { id: "spec", spellcheck: "false",
                               placeholder: "a sweep spec, JSON or YAML (see the parameters below)" });
  const file = h("input", { type: "file", id: "spec-file", accept: ".json,.yaml,.yml,application/json,text/yaml" });
  file.addEventListener("change", async () => { if (file.files[0]) text.value = await file.files[0].text(); });
  const out = h("div", { id: "submit-result" });
  const envSel = h("select", { id: "env" }, envs.map((e) => h("option", { value: e.name }, e.name)));
  const algSel = h("select", { id: "algorithm" });
  const paramTable = h("div", { id: "parameters" });
  const showParams = () => {
    const env = envs.find((e) => e.name === envSel.value);
    if (!Object.keys(env.algorithms).includes(algSel.value)) {
      fill(algSel, Object.keys(env.algorithms).map((a) => h("option", { value: a }, a)));
    }
    fill(paramTable, h("p", {}, env.doc, h("br"), h("span", { class: "muted" },
           `action: ${env.action}; types: ${env.type_split}; events: ${env.events}`)),
         h("table", { class: "params" },
           h("thead", {}, h("tr", {}, ["parameter", "default", "allowed", "meaning"].map((c) => h("th", {}, c)))),
           h("tbody", {}, env.algorithms[algSel.value].map((p) => h("tr", {},
             h("td", {}, h("code", {}, p.name)), h("td", {}, JSON.stringify(p.default)),
             h("td", {}, allowed(p)), h("td", {}, p.meaning))))));
  };
  envSel.addEventListener("change", showParams);
  algSel.addEventListener("change", showParams);
  const template = () => {
    text.value = JSON.stringify({ name: `${envSel.value} ${algSel.value} sweep`, env: envSel.value,
                                  algorithm: algSel.value, steps: 10000, seeds: 10, params: {},
                                  grid: { alpha_w: [0.001, 0.01], alpha_theta: [0.001, 0.01] } }, null, 2);
  };
  fill(main, h("h1", {}, "Submit a sweep"),
       h("div", { class: "row" }, h("label", {}, "Upload: ", file),
         h("label", {}, "environment: ", envSel), h("label", {}, "algorithm: ", algSel),
         h("button", { id: "template", onclick: template }, "Start from a template")),
       text,
       h("div", { class: "row" }, h("button", { class: "primary", id: "submit", onclick: () => submit(text.value, out) },
         "Submit")),
       out,
       h("h2", {}, "Parameters"), paramTable);
  showParams();
}

function allowed(p) {
  if (p.choices) return p.choices.join(", ");
  if (p.type === "boolean") return "true, false";
  const lo = p.minimum === null ? "" : `${p.minimum}${p.exclusive_minimum ? " <" : " ≤"} `;
  const hi = p.maximum === null ? "" : ` ${p.exclusive_maximum ? "<" : "≤"} ${p.maximum}`;
  return lo || hi ? `${lo}${p.name}${hi}` : p.type;
}

/** The spec as an object: JSON when it parses as JSON, else YAML; a message when neither. */
function parse(source) {
  const trimmed = source.trim();
  if (!trimmed) throw new Error("The spec is empty.");
  try { return JSON.parse(trimmed); } catch (jsonError) {
    if (trimmed.startsWith("{") || trimmed.startsWith("[")) throw new Error(`Not valid JSON: ${jsonError.message}`);
  }
  try { return loadYaml(trimmed); } catch (yamlError) { throw new Error(`Not valid YAML: ${yamlError.message}`); }
}

async function submit(source, out) {
  let spec;
  try { spec = parse(source); } catch (error) { fill(out, h("p", { class: "errors" }, error.message)); return; }
  try {
    const created = await post("/sweeps", spec);
    fill(out, h("p", { class: "ok" }, `Submitted: sweep ${created.id}, ${created.n_configs} configurations, ` +
                 `${created.n_trials} trials. `, h("a", { href: `#/sweeps/${created.id}`, id: "created" }, "Watch it run")));
  } catch (error) {
    if (!(error instanceof ApiError)) throw error;
    const items = (error.body && error.body.errors) || [];
    fill(out, h("div", { class: "card", id: "submit-errors" }, h("p", {}, `${error.status}: ${error.message}`),
      items.length ? h("ul", { class: "errors" }, items.map((e) => h("li", {}, h("code", {}, (e.loc || []).join(".")),
                                                                     `: ${e.msg}`))) : null));
  }
}
