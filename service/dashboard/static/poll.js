// Refreshing a page while something runs: one timer, stopped when the page goes.
import { showProblem } from "./api.js";

/** Run ``refresh`` now and then every ``every(result)`` ms (null: stop); returns the stopper. */
export function poll(refresh, every) {
  let timer = null;
  let stopped = false;
  const tick = async () => {
    let next = 15000;
    try {
      const result = await refresh();
      next = every(result);
    } catch (error) {
      showProblem(error);
    }
    if (!stopped && next !== null) timer = setTimeout(tick, next);
  };
  tick();
  return () => { stopped = true; clearTimeout(timer); };
}

export const busy = (status) => status === "running" || status === "pending";
