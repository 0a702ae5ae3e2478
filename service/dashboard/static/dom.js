// Building the page: every text goes in as a text node, never as markup, so whatever a
// spec's name or a trial's error holds is shown as it is and runs nothing.

/** h("td", {class: "num", onclick: f}, "text", child, ...): an element. */
export function h(tag, props = {}, ...children) {
  const el = document.createElement(tag);
  for (const [key, value] of Object.entries(props)) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith("on")) el.addEventListener(key.slice(2), value);
    else if (key === "class") el.className = value;
    else if (key === "dataset") Object.assign(el.dataset, value);
    else el.setAttribute(key, value === true ? "" : String(value));
  }
  append(el, children);
  return el;
}

function append(el, children) {
  for (const child of children.flat(Infinity)) {
    if (child === undefined || child === null || child === false) continue;
    el.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
}

/** Replace an element's children. */
export function fill(el, ...children) {
  el.replaceChildren();
  append(el, children);
  return el;
}

/** A number as people read it: 4 significant digits, thousands grouped. */
export function num(x, digits = 4) {
  if (x === null || x === undefined) return "–";
  if (!Number.isFinite(x)) return String(x);
  const a = Math.abs(x);
  if (a !== 0 && (a < 1e-3 || a >= 1e7)) return x.toExponential(digits - 1);
  return x.toLocaleString("en-US", { maximumSignificantDigits: digits });
}

export function meanSe(mean, se) {
  return mean === null || mean === undefined ? "–" : `${num(mean)} ± ${num(se, 2)}`;
}

/** "[-231.4, -198.2]": an interval; "–" when there is none. */
export function interval(low, high) {
  return low === null || low === undefined ? "–" : `[${num(low)}, ${num(high)}]`;
}

/** "3 h 5 min", "42 s". */
export function duration(seconds) {
  if (!Number.isFinite(seconds) || seconds < 0) return "–";
  if (seconds < 60) return `${Math.round(seconds)} s`;
  const m = Math.floor(seconds / 60);
  if (m < 60) return `${m} min ${Math.round(seconds % 60)} s`;
  const hours = Math.floor(m / 60);
  if (hours < 48) return `${hours} h ${m % 60} min`;
  return `${Math.floor(hours / 24)} d ${hours % 24} h`;
}

export function when(iso) {
  return iso ? new Date(iso).toLocaleString() : "–";
}

/** The sweep's age: from submission to its end, or to now while it runs. */
export function runTime(sweep) {
  const end = sweep.finished_at ? new Date(sweep.finished_at) : new Date();
  return (end - new Date(sweep.created_at)) / 1000;
}

/** A parameter set as a short label, e.g. "alpha_w=0.1, lambda_w=0.9". */
export function label(params, names) {
  return names.map((n) => `${n}=${params[n]}`).join(", ");
}

/** The progress bar of a sweep: done, running, failed and cancelled of the total. */
export function progressBar(progress) {
  const total = Math.max(progress.total, 1);
  const part = (kind) => h("span", { class: kind, style: `width:${(100 * progress[kind]) / total}%` });
  const title = `${progress.done} done, ${progress.running} running, ${progress.failed} failed, ` +
    `${progress.pending} pending, ${progress.cancelled} cancelled of ${progress.total}`;
  return h("div", { class: "bar", title, role: "progressbar", "aria-valuemin": 0,
                    "aria-valuemax": progress.total, "aria-valuenow": progress.done },
           part("done"), part("running"), part("failed"), part("cancelled"));
}

export function statusBadge(status) {
  return h("span", { class: `status ${status}` }, status);
}

/** The parameters a sweep varies (its grid's keys), in the spec's order. */
export function sweptNames(spec) {
  return Object.keys(spec.grid || {});
}
