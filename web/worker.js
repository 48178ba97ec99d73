// One model's run, in a module Web Worker: the worker owns the Simulation, the page only
// posts a case and draws what comes back. The page runs one worker per model, so USLL
// and LL use two cores at once; Cancel is `worker.terminate()`, which stops at once.
//
// A free wake on a cross-origin isolated page, given more than one thread (`threads`: the
// page divides the cores among the models it runs side by side), runs on the threaded
// engine (web/pkg-threads, built with wasm atomics): its tree code shares the wake's
// points over a pool of that many Web Workers, which wasm-bindgen-rayon starts from this
// worker. Every point's sum is the one-thread sum, so the numbers are the plain engine's to
// the bit. Anywhere else (no COOP/COEP headers, no threaded build, one thread, any other
// run) the plain engine.
//
// Messages to the page (kept small while running):
//   { type: "started", model, totalSteps, threads }  threads: the tree code's threads
//   { type: "progress", model, stepsDone, totalSteps, elapsedMs, hist }  hist: the new
//       history samples since the last message only (rotor: time_s, azimuth_deg,
//       thrust_n, torque_nm, power_w; wing: time_s, lift_n, cl) and `from`, the index of
//       the first one
//   { type: "wake", model, stepsDone, wake }  a free wake's geometry at the end of every
//       revolution while it runs (a wing's: every 50 steps), the same arrays as "done"'s
//   { type: "done", model, stepsDone, elapsedMs, resultJson, wake }  wake: Float32Arrays
//       (segments, circulation, outline), transferred, not copied
//   { type: "error", model, message, stepsDone, resultJson }  resultJson: the histories so
//       far (null when the run never started)
//
// A trimmed case (operation.trim) is one Simulation too: the engine makes the trim's runs
// one after another inside it (driver::trim), so stepsDone counts all of them against
// totalSteps (the trim's runs at most) and the histories are the run going on.
//
// A sweep chain ({ type: "chain", caseJsons, model }: neighbouring points of a sweep, the
// chain `ullt sweep` runs, driver::sweep::chains) runs its points one after another, each
// started from the point before (`Simulation.continued`), and posts per point
//   { type: "point", k, model, resultJson }  or  { type: "point-error", k, model, message, resultJson }
//   { type: "progress", k, model, stepsDone, totalSteps }  (no histories)
// and { type: "chain-done", model } at the end.

/** The engine for this run (see the header), initialised; its tree code's threads set. */
async function loadEngine(msg) {
  if (msg.freeWake && msg.engineThreadsUrl && self.crossOriginIsolated && msg.threads > 1) {
    try {
      const engine = await import(msg.engineThreadsUrl);
      await engine.default();
      await engine.initThreadPool(msg.threads);
      engine.set_engine_threads(msg.threads);
      return engine;
    } catch (e) {
      console.warn(`threaded engine unavailable (${e?.message ?? e}); running on one thread`);
    }
  }
  const engine = await import(msg.engineUrl);
  await engine.default();
  return engine;
}

/** Milliseconds of computing between two progress messages. */
const POST_EVERY_MS = 80;

/** A sweep chain (see the header): its points in order, each continued from the one before. */
async function runChain(msg) {
  const { model } = msg;
  const engine = await loadEngine(msg);
  let prev = null;
  try {
    for (let k = 0; k < msg.caseJsons.length; k++) {
      let sim = null;
      try {
        sim = prev ? engine.Simulation.continued(msg.caseJsons[k], model, prev) : new engine.Simulation(msg.caseJsons[k], model);
        const totalSteps = sim.total_steps();
        let chunk = 1;
        while (!sim.done()) {
          const c0 = performance.now();
          const stepsDone = sim.advance(chunk);
          const perStep = (performance.now() - c0) / Math.max(1, chunk);
          chunk = Math.max(1, Math.min(10_000, Math.round(POST_EVERY_MS / Math.max(perStep, 1e-3))));
          self.postMessage({ type: "progress", k, model, stepsDone, totalSteps });
        }
        self.postMessage({ type: "point", k, model, resultJson: sim.result_json() });
      } catch (e) {
        let resultJson = null;
        try { resultJson = sim?.result_json() ?? null; } catch { /* nothing to hand back */ }
        self.postMessage({ type: "point-error", k, model, message: String(e?.message ?? e), resultJson });
      }
      // The next point starts from this one, as `ullt sweep` does (also after an error).
      try { prev?.free(); } catch { /* already gone */ }
      prev = sim;
    }
  } finally {
    try { prev?.free(); } catch { /* already gone */ }
  }
  self.postMessage({ type: "chain-done", model });
}

self.onmessage = async (ev) => {
  const msg = ev.data;
  if (msg?.type === "chain") return runChain(msg);
  if (msg?.type !== "run") return;
  const { model } = msg;
  let sim = null;
  let stepsDone = 0;
  try {
    const engine = await loadEngine(msg);
    const t0 = performance.now();
    sim = new engine.Simulation(msg.caseJson, model);
    const totalSteps = sim.total_steps();
    self.postMessage({ type: "started", model, totalSteps, threads: engine.engine_threads() });
    // Every history the result file has, so that a cancelled run can still be exported.
    const fields = msg.kind === "wing" ? ["time_s", "lift_n", "cl"] : ["time_s", "azimuth_deg", "thrust_n", "torque_nm", "power_w"];
    let posted = 0;
    let chunk = 1;
    // A free wake's shape is the news while it runs: send it every revolution (wing: 50 steps).
    const wakeEvery = msg.freeWake ? (sim.steps_per_rev() || 50) : 0;
    let wakesSent = 0;
    while (!sim.done()) {
      const c0 = performance.now();
      stepsDone = sim.advance(chunk);
      const dt = performance.now() - c0;
      // Adapt the chunk so that one advance() takes about POST_EVERY_MS.
      const perStep = dt / Math.max(1, chunk);
      chunk = Math.max(1, Math.min(10_000, Math.round(POST_EVERY_MS / Math.max(perStep, 1e-3))));
      // A free wake's chunks end at revolution boundaries, so that every revolution's wake is sent.
      if (wakeEvery) chunk = Math.min(chunk, wakeEvery - (stepsDone % wakeEvery));
      const h = JSON.parse(sim.history_json());
      // A trim's next run starts its histories afresh: send them from their start.
      if ((h[fields[0]] ?? []).length < posted) posted = 0;
      const hist = { from: posted };
      for (const f of fields) hist[f] = (h[f] ?? []).slice(posted);
      posted = (h[fields[0]] ?? []).length;
      self.postMessage({ type: "progress", model, stepsDone, totalSteps, elapsedMs: performance.now() - t0, hist });
      if (wakeEvery && !sim.done() && Math.floor(stepsDone / wakeEvery) > wakesSent) {
        wakesSent = Math.floor(stepsDone / wakeEvery);
        const wake = { segments: sim.wake_segments(), circulation: sim.wake_circulation(), outline: sim.blade_outline() };
        self.postMessage({ type: "wake", model, stepsDone, wake }, [wake.segments.buffer, wake.circulation.buffer, wake.outline.buffer]);
      }
    }
    const resultJson = sim.result_json();
    const segments = sim.wake_segments();
    const circulation = sim.wake_circulation();
    const outline = sim.blade_outline();
    const elapsedMs = performance.now() - t0;
    self.postMessage(
      { type: "done", model, stepsDone, elapsedMs, resultJson, wake: { segments, circulation, outline } },
      [segments.buffer, circulation.buffer, outline.buffer],
    );
  } catch (e) {
    // A run that stops (diverged) still hands back the histories computed so far.
    let resultJson = null;
    try { resultJson = sim?.result_json() ?? null; } catch { /* nothing to hand back */ }
    self.postMessage({ type: "error", model, stepsDone, message: String(e?.message ?? e), resultJson });
  } finally {
    try { sim?.free(); } catch { /* already gone */ }
  }
};
