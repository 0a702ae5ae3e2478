// The dashboard's pages, one per location hash: #/ (sweeps), #/sweeps/ID, #/compare, #/submit.
import { showProblem } from "./api.js";
import { h, fill } from "./dom.js";
import * as compare from "./pages/compare.js";
import * as submit from "./pages/submit.js";
import * as sweep from "./pages/sweep.js";
import * as sweeps from "./pages/sweeps.js";

let stop = () => {};

function route() {
  const [path, query] = (location.hash.slice(1) || "/").split("?");
  const params = new URLSearchParams(query || "");
  const parts = path.split("/").filter(Boolean);
  if (parts.length === 0) return [sweeps, params];
  if (parts[0] === "sweeps" && /^\d+$/.test(parts[1] || "")) {
    params.set("id", parts[1]);
    return [sweep, params];
  }
  if (parts[0] === "compare") return [compare, params];
  if (parts[0] === "submit") return [submit, params];
  return [null, params];
}

async function show() {
  stop();
  stop = () => {};
  showProblem(null);
  const main = document.getElementById("main");
  const [page, params] = route();
  if (!page) {
    fill(main, h("h1", {}, "Not found"), h("p", {}, h("a", { href: "#/" }, "All sweeps")));
    return;
  }
  try {
    stop = (await page.render(main, params)) || (() => {});
  } catch (error) {
    showProblem(error);
  }
}

window.addEventListener("hashchange", show);
show();
