// The downloads, made in memory from the state shown: config.toml (the configuration in
// force), route.toml (the designer's route with the dragon that performs it),
// perform.json (the performance of the route shown, once it is in), and from the server
// the floor plan's PDF and the contest's workbooks. Every file offered is kept in a list,
// for a check of the files.

import { post, download } from "./api.js";
import { toToml } from "./toml.js";
import { currentPerformance } from "./perform.js";

const $ = (id) => document.getElementById(id);

/** The configuration in force as a config.toml. */
export function configToml(state) {
  return toToml(state.config, "bench-dragon configuration, from the live explorer: dragon --config this-file");
}

/**
 * The route file: the designer's [route] and the dragon that performs it, which
 * `dragon perform --route route.toml` lays over its configuration as it is.
 */
export function routeToml(state, designer) {
  const tables = { dragon: state.config.dragon || {}, route: state.config.route || designer.table() };
  return toToml(tables, "bench-dragon route, from the route designer: dragon perform --route route.toml");
}

/**
 * The download buttons' handlers, of `state` and `designer`; the list they return grows by
 * { name, text, size, blob } with every file offered (text is null for a PDF or workbook).
 */
export function attachDownloads(state, designer) {
  const downloads = [];
  function offer(name, blob, text) {
    downloads.push({ name, text, size: blob.size, blob });
    download(name, blob);
  }

  $("dl-toml").addEventListener("click", () => {
    const text = configToml(state);
    offer("config.toml", new Blob([text], { type: "application/toml" }), text);
  });
  $("dl-route").addEventListener("click", () => {
    const text = routeToml(state, designer);
    offer("route.toml", new Blob([text], { type: "application/toml" }), text);
  });
  $("dl-perform").addEventListener("click", () => {
    const p = currentPerformance(state);
    if (!p) { $("dl-msg").textContent = "perform.json: the performance of this route is not in yet"; return; }
    const text = JSON.stringify(p, null, 2);
    offer("perform.json", new Blob([text], { type: "application/json" }), text);
  });
  $("dl-floor-plan").addEventListener("click", async () => {
    const button = $("dl-floor-plan");
    button.disabled = true;
    $("dl-msg").textContent = "";
    try {
      const blob = await post("floor-plan", { config: state.config }, { timeoutMs: 60000 });
      offer("floor-plan.pdf", blob, null);
    } catch (e) {
      $("dl-msg").textContent = e.message;
    } finally {
      button.disabled = false;
    }
  });
  document.querySelectorAll(".dl-xlsx").forEach((button) => {
    button.addEventListener("click", async () => {
      const name = button.dataset.name;
      button.disabled = true;
      $("dl-msg").textContent = "";
      try {
        const blob = await post("workbook", { config: state.config, name });
        offer(`${name}.xlsx`, blob, null);
      } catch (e) {
        $("dl-msg").textContent = e.message;
      } finally {
        button.disabled = false;
      }
    });
  });
  return downloads;
}
