/**
 * What the study measures: the configurations of each study (Rouabeh 2018, §4.5 and beyond), and the
 * auto-tune's grid of candidates per technique and sampler. Every configuration is a patch over
 * the defaults; harness/settings.ts turns one into the full settings a cell records.
 */
import { FILTERS, SAMPLERS, type Params } from '../src/params.js';
import { SCREEN_TECHNIQUES, TECHNIQUES } from '../src/techniques/names.js';
import { TECHNIQUE_TUNING } from '../src/techniques/tuning.js';
import { QUALITY_MODES } from '../src/three/pass-settings.js';

export { candidates, classOf, onGridEdge, radiusScales, SCENE_CLASSES, TUNE_VARIANTS, tuneGrid, type Candidate, type SceneClass, type TuneGrid, type TuneVariant } from '../harness/tuning.js';

export interface Configuration {
  study: string;
  label: string;
  patch: Partial<Params>;
  /** AO off: the frame shaded with obscurance 1 everywhere. */
  off?: boolean;
}

/** The configurations of each study; with `only`, those whose study name contains it. */
export function configurations(quick: boolean, only?: string): Configuration[] {
  const out: Configuration[] = [];
  // The kernel's samplers and sizes: the thesis' question, asked of its technique (GTAO reads no kernel).
  for (const sampler of SAMPLERS) out.push({ study: 'A: samplers', label: sampler, patch: { technique: 'alchemy', sampler, samples: 16 } });
  for (const sampler of quick ? (['random', 'hammersley'] as const) : SAMPLERS) for (const samples of [8, 16, 32, 64]) out.push({ study: 'B: kernel size', label: `${sampler} N=${samples}`, patch: { technique: 'alchemy', sampler, samples } });
  for (const filter of FILTERS) out.push({ study: 'filters', label: filter, patch: { filter, samples: 16 } });
  // Each technique's row, and the sweeps of its own settings (src/techniques/<name>/tuning.ts).
  for (const technique of TECHNIQUES) out.push(...TECHNIQUE_TUNING[technique].studies(quick));
  // How much the AO is worth at all: the error of shading with none (obscurance 1 everywhere).
  out.push({ study: 'techniques', label: 'AO off', patch: { samples: 16 }, off: true });
  for (const resolution of ['full', 'half'] as const) out.push({ study: 'resolution', label: `${resolution} resolution`, patch: { samples: 16, resolution } });
  // Halo suppression: each technique without a range limit (its paper's form) and at R = 1 and 2.
  for (const technique of SCREEN_TECHNIQUES) for (const range of [0, 1, 2]) out.push({ study: 'range', label: `${technique}, R = ${range}`, patch: { technique, samples: 16, range } });
  // The three.js pass's quality levels (its setQualityMode, N8AO's names) on the defaults, for their cost and error.
  for (const [level, patch] of Object.entries(QUALITY_MODES)) out.push({ study: 'quality modes', label: level, patch: { samples: 16, ...patch } });
  // The defaults piece by piece: without the guard band and the filter's normal weight, then with each.
  out.push({ study: 'defaults', label: 'no guard band, no normal weight', patch: { samples: 16, guardBand: 0, blurNormalPower: 0 } });
  out.push({ study: 'defaults', label: 'normal weight, no guard band', patch: { samples: 16, guardBand: 0 } });
  out.push({ study: 'defaults', label: 'the defaults', patch: { samples: 16 } });
  // The separable bilateral's normal weight: creases the depth weight lets the blur cross.
  for (const blurNormalPower of quick ? [0, 8] : [0, 4, 8, 16]) out.push({ study: 'blur normal power', label: `normal power ${blurNormalPower}`, patch: { samples: 16, blurNormalPower } });
  // The guard band: occluders past the screen's edge, at the defaults, full and half resolution.
  for (const resolution of quick ? (['full'] as const) : (['full', 'half'] as const)) for (const guardBand of quick ? [0, 0.1] : [0, 0.05, 0.1, 0.2]) out.push({ study: 'guard band', label: `${resolution === 'half' ? 'half resolution, ' : ''}guard band ${guardBand}`, patch: { samples: 16, resolution, guardBand } });
  return only ? out.filter((c) => c.study.toLowerCase().includes(only.toLowerCase())) : out;
}

