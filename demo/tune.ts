/**
 * "Tune for this view": the study's auto-tune grid (harness/tuning.ts) for the technique on
 * screen, each candidate rendered and scored against the truth traced for this view
 * (demo/truth.ts) at the traced points, one candidate a frame so the page keeps drawing. The
 * frame's own settings are a candidate too, so the result is never further from the truth than
 * what the user had. The kernel sampler and N stay the user's: the grid tunes what a technique's
 * estimate depends on, not its cost.
 */
import { withParams, type Params } from 'alchemy-ao';
import { candidates, tuneGrid, TUNE_VARIANTS, type Candidate } from '../harness/tuning.js';
import type { App } from './app.js';
import { rescore, type TruthImage } from './truth.js';

export interface TuneResult {
  /** The settings that came closest (the user's own when none came closer). */
  best: Params;
  rmse: number;
  /** The RMSE of the settings the frame had when tuning began. */
  before: number;
  /** Candidates scored. */
  scored: number;
}

/** The settings that make a candidate's variant, as [name, value] pairs. */
const variantOf = (candidate: Candidate) => Object.entries(TUNE_VARIANTS.find((v) => v.name === candidate.technique)!.patch) as [keyof Params, unknown][];

/** The RMSE against the truth of the frame `app` draws with `params`, at the traced points. */
async function scoreOf(app: App, params: Params, image: TruthImage): Promise<number> {
  app.setParams(params);
  app.render();
  return (await rescore(app, image)).rmse;
}

/**
 * Scores the grid's candidates for the current technique, one per animation frame; applies the
 * best and resolves with it, or resolves undefined (the settings as they were) when `signal`
 * aborts.
 */
export async function tuneForView(app: App, image: TruthImage, onProgress: (done: number, total: number, best: number) => void, signal?: AbortSignal): Promise<TuneResult | undefined> {
  const start = app.params;
  const { samples, sampler } = start;
  const patches = candidates(tuneGrid(false))
    // The candidates of the variant the frame is in (a technique, or one of its modes: Alchemy's sample space).
    .filter((c) => variantOf(c).every(([name, value]) => start[name] === value) && (c.sampler === sampler || c.sampler === 'random'))
    .map((c) => ({ ...c.patch, samples, sampler }));
  const unique = [...new Map(patches.map((p) => [JSON.stringify(p), p])).values()];
  const before = await scoreOf(app, start, image);
  let best = { params: start, rmse: before };
  let done = 0;
  try {
    for (const patch of unique) {
      await new Promise((resolve) => requestAnimationFrame(resolve));
      if (signal?.aborted) return undefined;
      const params = withParams(start, patch);
      const score = await scoreOf(app, params, image);
      if (score < best.rmse) best = { params, rmse: score };
      onProgress(++done, unique.length, best.rmse);
    }
  } finally {
    // The frame keeps what it had unless tuning finished: an aborted or failed tune changes nothing.
    app.setParams(signal?.aborted ? start : best.params);
  }
  return { best: best.params, rmse: best.rmse, before, scored: done };
}
