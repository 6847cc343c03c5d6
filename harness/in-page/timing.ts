/**
 * GPU timings in a page, for the tests' timing calls, the bench and its peers: waiting until the
 * GPU has answered every frame a timer has in flight (timer queries answer a few frames late),
 * and the per-pass medians of what came back.
 */
import type { GpuTimer } from 'alchemy-ao';

/** The longest a page waits for the GPU's answers: 2000 turns of the event loop. */
const SETTLE_TRIES = 2000;

/**
 * Yields to the event loop until `timer` has no frame in flight (or SETTLE_TRIES have passed),
 * then returns every frame it completed meanwhile, oldest first.
 */
export async function settleTimer(timer: GpuTimer): Promise<ReadonlyMap<string, number>[]> {
  const frames: ReadonlyMap<string, number>[] = [];
  for (let tries = 0; timer.pending > 0 && tries < SETTLE_TRIES; tries++) {
    timer.endFrame();
    frames.push(...timer.drain());
    await new Promise((resolve) => setTimeout(resolve, 0));
  }
  frames.push(...timer.drain());
  return frames;
}

/** Each label's values over `frames`, in the order they came. */
export function byLabel(frames: readonly ReadonlyMap<string, number>[]): Record<string, number[]> {
  const out: Record<string, number[]> = {};
  for (const frame of frames) for (const [label, ms] of frame) (out[label] ??= []).push(ms);
  return out;
}

/** The median (upper median for an even count), min and max of `values`. */
export function spread(values: readonly number[]): { median: number; min: number; max: number } {
  const sorted = [...values].sort((a, b) => a - b);
  return { median: sorted[sorted.length >> 1]!, min: sorted[0]!, max: sorted[sorted.length - 1]! };
}
