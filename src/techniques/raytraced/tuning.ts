/**
 * The ray tracer in the study: nothing to auto-tune (more rays are always closer to the truth, and
 * its offset follows the truth's own rule), so no variants and no axes; the study measures its
 * error per ray count for one frame.
 */
import type { TechniqueTuning } from '../tuning.js';

export const RAYTRACED_TUNING: TechniqueTuning = {
  variants: [],
  axes: () => [],
  studies: (quick) => [
    { study: 'techniques', label: 'raytraced', patch: { technique: 'raytraced' } },
    ...(quick ? [1, 4] : [1, 4, 16]).map((rays) => ({
      study: 'raytraced rays',
      label: `raytraced, ${rays} rays`,
      patch: { technique: 'raytraced', rays } as const,
    })),
  ],
};
