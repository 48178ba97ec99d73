// The main-thread monitor: long tasks and the longest frame gap while a run goes on, recorded into the page's `perf` object; uses browser timing APIs only.

/**
 * The page must stay responsive while running: records long tasks (> 50 ms, with their
 * start times) into `perf.longTasks` / `perf.maxLongTaskMs`, and the longest gap between
 * animation frames while `isRunning()` into `perf.maxFrameGapRunningMs`.
 */
export function watchMainThread(perf, isRunning) {
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        if (perf.longTasks.length < 1000) perf.longTasks.push({ startMs: e.startTime, durationMs: e.duration, running: isRunning() });
        perf.maxLongTaskMs = Math.max(perf.maxLongTaskMs, e.duration);
      }
    }).observe({ type: "longtask", buffered: false });
  } catch { /* longtask timing not supported */ }
  let last = performance.now();
  const tick = (t) => {
    if (isRunning() && document.visibilityState === "visible") {
      perf.maxFrameGapRunningMs = Math.max(perf.maxFrameGapRunningMs, t - last);
    }
    last = t;
    requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
}
