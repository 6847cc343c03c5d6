/**
 * Time bounds that scale with the machine, for the tests that hold a parser or a page to
 * "bounded time": a hostile input is held to a multiple of what a benign one of its kind takes
 * here and now, not to a number of milliseconds, so a busy machine (a build beside the tests, CI
 * beside another job) slows the bound with the work, and only a change of complexity (a loop over
 * a promised 1e300 rows, a quadratic lookup) fails.
 */

/** Milliseconds `work` takes here and now: the fastest of `runs` runs (the least disturbed). */
export function timeOf(work: () => unknown, runs = 3): number {
  let fastest = Infinity;
  for (let i = 0; i < runs; i++) {
    const started = performance.now();
    work();
    fastest = Math.min(fastest, performance.now() - started);
  }
  return fastest;
}

/** As timeOf, for asynchronous work. */
export async function timeOfAsync(work: () => Promise<unknown>, runs = 3): Promise<number> {
  let fastest = Infinity;
  for (let i = 0; i < runs; i++) {
    const started = performance.now();
    await work();
    fastest = Math.min(fastest, performance.now() - started);
  }
  return fastest;
}

/**
 * The bound for work of the same kind as a baseline that took `baselineMs`: `factor` times it,
 * plus `slackMs` for a timer's resolution and a collection that lands on one run.
 */
export const budget = (baselineMs: number, factor: number, slackMs = 50) => factor * baselineMs + slackMs;
