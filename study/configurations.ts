/**
 * What the study measures: the configurations of each study (Rouabeh 2018, §4.5 and beyond), and the
 * auto-tune's grid of candidates per technique and sampler. Every configuration is a patch over
 * the defaults; harness/settings.ts turns one into the full settings a cell records.
 */
import { FILTERS, SAMPLERS, type Params } from '../src/params.js';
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
  out.push({ study: 'techniques', label: 'alchemy', patch: { technique: 'alchemy', samples: 16 } });
  // The thesis' sampling (a normal-oriented hemisphere) against the paper's (a disk facing the camera, the default).
  out.push({ study: 'techniques', label: 'alchemy, hemisphere samples', patch: { technique: 'alchemy', sampleSpace: 'hemisphere', samples: 16 } });
  out.push({ study: 'techniques', label: 'crytek', patch: { technique: 'crytek', samples: 16 } });
  out.push({ study: 'techniques', label: 'gtao', patch: { technique: 'gtao', samples: 16 } });
  out.push({ study: 'techniques', label: 'bitmask', patch: { technique: 'bitmask', samples: 16 } });
  // The thesis' units: sigma, epsilon and the Crytek bias in scene units rather than relative to r.
  out.push({ study: 'techniques', label: 'alchemy, absolute units', patch: { technique: 'alchemy', samples: 16, relativeToRadius: false } });
  out.push({ study: 'techniques', label: 'crytek, absolute units', patch: { technique: 'crytek', samples: 16, relativeToRadius: false } });
  // How much the AO is worth at all: the error of shading with none (obscurance 1 everywhere).
  out.push({ study: 'techniques', label: 'AO off', patch: { samples: 16 }, off: true });
  for (const resolution of ['full', 'half'] as const) out.push({ study: 'resolution', label: `${resolution} resolution`, patch: { samples: 16, resolution } });
  // Halo suppression: each technique without a range limit (its paper's form) and at R = 1 and 2.
  for (const technique of ['alchemy', 'crytek', 'gtao', 'bitmask'] as const) for (const range of [0, 1, 2]) out.push({ study: 'range', label: `${technique}, R = ${range}`, patch: { technique, samples: 16, range } });
  // What more samples buy GTAO (its cost per sample differs from the kernel estimators').
  for (const samples of [8, 16, 32]) out.push({ study: 'gtao samples', label: `gtao N=${samples}`, patch: { technique: 'gtao', samples } });
  // The three.js pass's quality levels (its setQualityMode, N8AO's names) on the defaults, for their cost and error.
  for (const [level, patch] of Object.entries(QUALITY_MODES)) out.push({ study: 'quality modes', label: level, patch: { samples: 16, ...patch } });
  // The bitmask's thickness (in r) and what more samples buy it (at the default range).
  for (const thickness of quick ? [0.25, 1] : [0.1, 0.25, 0.5, 1, 2, 4]) out.push({ study: 'bitmask thickness', label: `bitmask, thickness ${thickness}`, patch: { technique: 'bitmask', samples: 16, thickness } });
  for (const samples of [8, 16, 32]) out.push({ study: 'bitmask samples', label: `bitmask N=${samples}`, patch: { technique: 'bitmask', samples } });
  // The defaults piece by piece: without the guard band and the filter's normal weight, then with each.
  out.push({ study: 'defaults', label: 'no guard band, no normal weight', patch: { samples: 16, guardBand: 0, blurNormalPower: 0 } });
  out.push({ study: 'defaults', label: 'normal weight, no guard band', patch: { samples: 16, guardBand: 0 } });
  out.push({ study: 'defaults', label: 'the defaults', patch: { samples: 16 } });
  // The separable bilateral's normal weight: creases the depth weight lets the blur cross.
  for (const blurNormalPower of quick ? [0, 8] : [0, 4, 8, 16]) out.push({ study: 'blur normal power', label: `normal power ${blurNormalPower}`, patch: { samples: 16, blurNormalPower } });
  // GTAO's power (XeGTAO's final value power) at the default range and the truth's own.
  for (const range of quick ? [2] : [1, 2]) for (const gtaoPower of quick ? [1, 2] : [1, 1.25, 1.5, 2]) out.push({ study: 'gtao power', label: `gtao, R = ${range}, power ${gtaoPower}`, patch: { technique: 'gtao', samples: 16, range, gtaoPower } });
  // The guard band: occluders past the screen's edge, at the defaults, full and half resolution.
  for (const resolution of quick ? (['full'] as const) : (['full', 'half'] as const)) for (const guardBand of quick ? [0, 0.1] : [0, 0.05, 0.1, 0.2]) out.push({ study: 'guard band', label: `${resolution === 'half' ? 'half resolution, ' : ''}guard band ${guardBand}`, patch: { samples: 16, resolution, guardBand } });
  return only ? out.filter((c) => c.study.toLowerCase().includes(only.toLowerCase())) : out;
}

