// The HTTP API, as the dashboard calls it: JSON in and out, the token when the service
// needs one (asked for once, kept for this tab), and every failure shown, not swallowed.
import { fill, h } from "./dom.js";

const TOKEN_KEY = "mlsweep-token";
let needs = null; // a promise of GET /health's answer: which requests need the token, the table limit

export class ApiError extends Error {
  constructor(status, body) {
    super(body && body.detail ? body.detail : `HTTP ${status}`);
    this.status = status;
    this.body = body;
  }
}

function tokenRules() {
  if (needs === null) { // one request, however many calls wait for it
    needs = fetch("/health").then((r) => r.json()).then((body) => (
      { writes: Boolean(body.token_for_writes), reads: Boolean(body.token_for_reads),
        maxTable: Number(body.max_table_configs) }));
  }
  return needs;
}

/** The most configurations the service computes a whole-sweep table for (significance, intervals). */
export async function maxTableConfigs() {
  return (await tokenRules()).maxTable;
}

function askToken(why) {
  const dialog = document.getElementById("token-dialog");
  const input = document.getElementById("token-input");
  document.getElementById("token-why").textContent = why;
  input.value = "";
  return new Promise((resolve) => {
    const done = (value) => {
      dialog.close();
      form.removeEventListener("submit", onSubmit);
      cancel.removeEventListener("click", onCancel);
      resolve(value);
    };
    const form = document.getElementById("token-form");
    const cancel = document.getElementById("token-cancel");
    const onSubmit = (e) => { e.preventDefault(); done(input.value); };
    const onCancel = () => done(null);
    form.addEventListener("submit", onSubmit);
    cancel.addEventListener("click", onCancel);
    dialog.showModal();
    input.focus();
  });
}

/** The token for a request that needs one: the kept one, else asked for (null: none given). */
async function token(write) {
  const rules = await tokenRules();
  if (!(write ? rules.writes : rules.reads)) return null;
  let kept = sessionStorage.getItem(TOKEN_KEY);
  if (!kept) {
    kept = await askToken(write ? "Changing a sweep needs this service's API token."
                                : "Reading from this service needs its API token.");
    if (kept) sessionStorage.setItem(TOKEN_KEY, kept);
  }
  return kept;
}

/** A request; its JSON answer, or an ApiError carrying the service's error body. */
export async function call(method, path, body) {
  const write = method !== "GET";
  const headers = { Accept: "application/json" };
  const t = await token(write);
  if (t) headers.Authorization = `Bearer ${t}`;
  if (body !== undefined) headers["Content-Type"] = "application/json";
  const r = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const text = await r.text();
  let parsed = null;
  try { parsed = text ? JSON.parse(text) : null; } catch { parsed = { detail: text.slice(0, 300) }; }
  if (r.status === 401) sessionStorage.removeItem(TOKEN_KEY); // a wrong token: ask again next time
  if (!r.ok) throw new ApiError(r.status, parsed);
  return parsed;
}

export const get = (path) => call("GET", path);
export const post = (path, body) => call("POST", path, body);

/** The CSV of a sweep's trials, fetched with the token when reads need it, then saved. */
export async function download(path, filename) {
  const headers = {};
  const t = await token(false);
  if (t) headers.Authorization = `Bearer ${t}`;
  const r = await fetch(path, { headers });
  if (!r.ok) throw new ApiError(r.status, await r.json().catch(() => null));
  const url = URL.createObjectURL(await r.blob());
  const a = h("a", { href: url, download: filename });
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Show a failure at the top of the page (or clear it with null). */
export function showProblem(error) {
  const el = document.getElementById("problem");
  if (!error) { el.hidden = true; return; }
  el.hidden = false;
  fill(el, error instanceof ApiError ? `${error.status}: ${error.message}` : String(error.message || error));
}
