// Every sweep, a page at a time, with its progress; refreshed while any of them runs.
import { get } from "../api.js";
import { duration, fill, h, progressBar, runTime, statusBadge, when } from "../dom.js";
import { busy, poll } from "../poll.js";

const PAGE = 50;

export async function render(main, params) {
  const after = Number(params.get("after") || 0);
  const table = h("tbody");
  const pager = h("div", { class: "pager" });
  fill(main, h("h1", {}, "Sweeps"),
       h("table", { id: "sweeps" },
         h("thead", {}, h("tr", {}, ["id", "name", "environment", "algorithm", "status", "progress", "done",
                                     "submitted", "run time"].map((c) => h("th", {}, c)))),
         table),
       pager);
  return poll(async () => {
    const page = await get(`/sweeps?limit=${PAGE}&after=${after}`);
    fill(table, page.sweeps.length ? page.sweeps.map(row)
                                   : h("tr", {}, h("td", { colspan: 9, class: "muted" }, "No sweeps yet.")));
    fill(pager,
         after > 0 ? h("a", { href: "#/" }, "« first page") : null,
         page.next !== null ? h("a", { href: `#/?after=${page.next}`, id: "next-page" }, "next page »") : null);
    return page.sweeps.some((s) => busy(s.status)) ? 2000 : 10000;
  }, (every) => every);
}

function row(s) {
  const p = s.progress;
  return h("tr", { dataset: { sweep: s.id } },
    h("td", { class: "num" }, s.id),
    h("td", { class: "name" }, h("a", { href: `#/sweeps/${s.id}` }, s.name)),
    h("td", {}, s.spec.env), h("td", {}, s.spec.algorithm),
    h("td", {}, statusBadge(s.status)),
    h("td", {}, progressBar(p)),
    h("td", { class: "num done-count" }, `${p.done} / ${p.total}`),
    h("td", { class: "when" }, when(s.created_at)),
    h("td", { class: "num" }, duration(runTime(s))));
}
