/**
 * What the study measures: the configurations of each study (SPEC section 6 and beyond), and the
 * auto-tune's grid of candidates per technique and sampler. Every configuration is a patch over
 * the defaults; harness/settings.ts turns one into the full settings a cell records.
 */
import { FILTERS, SAMPLERS, type Params } from '../src/params.js';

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
  for (const sampler of SAMPLERS) out.push({ study: 'A: samplers', label: sampler, patch: { sampler, samples: 16 } });
  for (const sampler of quick ? (['random', 'hammersley'] as const) : SAMPLERS) for (const samples of [8, 16, 32, 64]) out.push({ study: 'B: kernel size', label: `${sampler} N=${samples}`, patch: { sampler, samples } });
  for (const filter of FILTERS) out.push({ study: 'filters', label: filter, patch: { filter, samples: 16 } });
  out.push({ study: 'techniques', label: 'alchemy', patch: { technique: 'alchemy', samples: 16 } });
  // The thesis' sampling (a normal-oriented hemisphere) against the paper's (a disk facing the camera, the default).
  out.push({ study: 'techniques', label: 'alchemy, hemisphere samples', patch: { technique: 'alchemy', sampleSpace: 'hemisphere', samples: 16 } });
  out.push({ study: 'techniques', label: 'crytek', patch: { technique: 'crytek', samples: 16 } });
  // The thesis' units: sigma, epsilon and the Crytek bias in scene units rather than relative to r.
  out.push({ study: 'techniques', label: 'alchemy, absolute units', patch: { technique: 'alchemy', samples: 16, relativeToRadius: false } });
  out.push({ study: 'techniques', label: 'crytek, absolute units', patch: { technique: 'crytek', samples: 16, relativeToRadius: false } });
  // How much the AO is worth at all: the error of shading with none (obscurance 1 everywhere).
  out.push({ study: 'techniques', label: 'AO off', patch: { samples: 16 }, off: true });
  for (const resolution of ['full', 'half'] as const) out.push({ study: 'resolution', label: `${resolution} resolution`, patch: { samples: 16, resolution } });
  return only ? out.filter((c) => c.study.toLowerCase().includes(only.toLowerCase())) : out;
}

/**
 * The auto-tune's search space, per technique and sampler (N = 16, the default filter): sigma, k
 * and beta for Alchemy, power and bias for Crytek, each relative to r (the default). The radius
 * is not searched: it is part of the truth's definition (rays bounded at r).
 */
export function tuneGrid(quick: boolean) {
  return quick
    ? { samplers: ['random', 'hammersley'] as const, sigma: [0.5, 1.5], k: [1, 2], beta: [0.005], p: [1, 2], cb: [0.02] }
    : { samplers: SAMPLERS, sigma: [0.0625, 0.125, 0.25, 0.5, 1], k: [1, 2, 3, 4, 6], beta: [0, 0.002, 0.01], p: [0.5, 1, 2, 3], cb: [0.001, 0.002, 0.005, 0.02, 0.05] };
}
export type TuneGrid = ReturnType<typeof tuneGrid>;

/** What the auto-tune tunes separately: each technique, and Alchemy in both of its sample spaces. */
export const TUNE_VARIANTS = [
  { name: 'alchemy', patch: { technique: 'alchemy', sampleSpace: 'screen' } },
  { name: 'alchemy, hemisphere', patch: { technique: 'alchemy', sampleSpace: 'hemisphere' } },
  { name: 'crytek', patch: { technique: 'crytek' } },
] as const satisfies readonly { name: string; patch: Partial<Params> }[];

export interface Candidate {
  /** A TUNE_VARIANTS name. */
  technique: (typeof TUNE_VARIANTS)[number]['name'];
  sampler: (typeof SAMPLERS)[number];
  patch: Partial<Params>;
  /** The defaults with this technique and sampler: what the tuned settings are measured against. */
  baseline?: boolean;
}

/** Every candidate of the grid; each names its sampler, so the defaults with that sampler are scored the same way. */
export function candidates(grid: TuneGrid): Candidate[] {
  const out: Candidate[] = [];
  for (const sampler of grid.samplers) {
    for (const variant of TUNE_VARIANTS) {
      const base = { ...variant.patch, sampler, samples: 16 };
      out.push({ technique: variant.name, sampler, patch: base, baseline: true });
      if (variant.patch.technique === 'alchemy') for (const intensity of grid.sigma) for (const contrast of grid.k) for (const bias of grid.beta) out.push({ technique: variant.name, sampler, patch: { ...base, intensity, contrast, bias } });
      else for (const crytekPower of grid.p) for (const crytekBias of grid.cb) out.push({ technique: variant.name, sampler, patch: { ...base, crytekPower, crytekBias } });
    }
  }
  return out;
}

/** The parameters a tuned patch has at the edge of the grid: the optimum may lie beyond. */
export function onGridEdge(grid: TuneGrid, patch: Partial<Params>): string[] {
  const axes: [keyof Params, readonly number[]][] = patch.technique === 'crytek' ? [['crytekPower', grid.p], ['crytekBias', grid.cb]] : [['intensity', grid.sigma], ['contrast', grid.k], ['bias', grid.beta]];
  return axes.filter(([k, values]) => values.length > 1 && (patch[k] === values[0] || patch[k] === values[values.length - 1])).map(([k]) => `${k} ${String(patch[k])}`);
}
