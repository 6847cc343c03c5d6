/**
 * What the study measures: the configurations of each study (Rouabeh 2018, §4.5 and beyond), and the
 * auto-tune's grid of candidates per technique and sampler. Every configuration is a patch over
 * the defaults; harness/settings.ts turns one into the full settings a cell records.
 */
import { FILTERS, KERNEL_TECHNIQUES, SAMPLERS, type Params, type Technique } from '../src/params.js';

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

/**
 * The auto-tune's search space (N = 16, the default filter): per technique its own settings,
 * relative to r, and the range R for every technique; per kernel sampler for the kernel
 * estimators (the slice estimators read no kernel). The radius itself is not searched: it is part of the truth's
 * definition (rays bounded at r). Instead every candidate is scored at several radii per view
 * (RADIUS_SCALES times the scene's), so a setting that only fits one radius loses.
 */
export function tuneGrid(quick: boolean) {
  return quick
    ? { samplers: ['random'] as const, sigma: [0.125, 0.5], k: [2, 4], beta: [0.002], p: [1, 2], cb: [0.02], range: [0, 2], gtaoRange: [1, 2], slices: [2], thin: [0], gtaoPower: [1, 2], thickness: [0.25, 1], normalPower: [0] }
    : { samplers: ['random'] as const, sigma: [0.125, 0.25, 0.5], k: [2, 4, 6], beta: [0.002], p: [1, 2, 3], cb: [0.02, 0.05], range: [0, 2], gtaoRange: [1, 1.5, 2], slices: [1, 2], thin: [0], gtaoPower: [1, 1.25, 1.5, 2], thickness: [0.25, 0.5, 1, 2], normalPower: [0, 8] };
}
export type TuneGrid = ReturnType<typeof tuneGrid>;

/** The radii each candidate is scored at, as multiples of the scene's radius. */
export const radiusScales = (quick: boolean): readonly number[] => (quick ? [1] : [1, 2]);

/** What the auto-tune tunes separately: each technique, and Alchemy in both of its sample spaces. */
export const TUNE_VARIANTS = [
  { name: 'alchemy', patch: { technique: 'alchemy', sampleSpace: 'screen' } },
  { name: 'alchemy, hemisphere', patch: { technique: 'alchemy', sampleSpace: 'hemisphere' } },
  { name: 'crytek', patch: { technique: 'crytek' } },
  { name: 'gtao', patch: { technique: 'gtao' } },
  { name: 'bitmask', patch: { technique: 'bitmask' } },
] as const satisfies readonly { name: string; patch: Partial<Params> }[];
export type TuneVariant = (typeof TUNE_VARIANTS)[number]['name'];

/** The study's scene classes: a default must serve the worst of them. */
export const SCENE_CLASSES = { interiors: ['sibenik', 'sponza'], rooms: ['room', 'cornell_box'], objects: ['bunny', 'teapot', 'dragon'] } as const;
export type SceneClass = keyof typeof SCENE_CLASSES;
export const classOf = (scene: string): SceneClass | undefined => (Object.keys(SCENE_CLASSES) as SceneClass[]).find((c) => (SCENE_CLASSES[c] as readonly string[]).includes(scene));

export interface Candidate {
  technique: TuneVariant;
  sampler: (typeof SAMPLERS)[number];
  patch: Partial<Params>;
  /** The defaults with this technique and sampler: what the tuned settings are measured against. */
  baseline?: boolean;
}

/**
 * The axes of the grid each technique's candidates vary, outermost first. A record over every
 * technique, so a new one cannot fall into another's branch: it does not compile without its own.
 */
const AXES: Record<Technique, (grid: TuneGrid) => [keyof Params, readonly number[]][]> = {
  alchemy: (grid) => [['intensity', grid.sigma], ['contrast', grid.k], ['bias', grid.beta], ['range', grid.range]],
  crytek: (grid) => [['crytekPower', grid.p], ['crytekBias', grid.cb], ['range', grid.range]],
  gtao: (grid) => [['range', grid.gtaoRange], ['slices', grid.slices], ['thinOccluder', grid.thin], ['gtaoPower', grid.gtaoPower], ['blurNormalPower', grid.normalPower]],
  bitmask: (grid) => [['range', grid.gtaoRange], ['slices', grid.slices], ['thickness', grid.thickness], ['blurNormalPower', grid.normalPower]],
};

/** The axes of the grid a technique's candidates vary. */
const axesOf = (grid: TuneGrid, technique: Partial<Params>['technique']): [keyof Params, readonly number[]][] => AXES[technique ?? 'gtao'](grid);

/** Every combination of the axes' values, the first axis outermost. */
function product(axes: readonly [keyof Params, readonly number[]][]): Partial<Params>[] {
  return axes.reduce<Partial<Params>[]>((patches, [name, values]) => patches.flatMap((patch) => values.map((value) => ({ ...patch, [name]: value }))), [{}]);
}

/** Every candidate of the grid; each names its sampler, so the defaults with that sampler are scored the same way. */
export function candidates(grid: TuneGrid): Candidate[] {
  const out: Candidate[] = [];
  for (const variant of TUNE_VARIANTS) {
    // Only the kernel estimators read a sampler.
    const samplers = (KERNEL_TECHNIQUES as readonly string[]).includes(variant.patch.technique) ? grid.samplers : (['random'] as const);
    for (const sampler of samplers) {
      const base = { ...variant.patch, sampler, samples: 16 };
      out.push({ technique: variant.name, sampler, patch: base, baseline: true });
      for (const patch of product(axesOf(grid, variant.patch.technique))) out.push({ technique: variant.name, sampler, patch: { ...base, ...patch } });
    }
  }
  return out;
}

/** The parameters a tuned patch has at the edge of the grid: the optimum may lie beyond. */
export function onGridEdge(grid: TuneGrid, patch: Partial<Params>): string[] {
  return axesOf(grid, patch.technique)
    .filter(([k, values]) => values.length > 1 && (patch[k] === values[0] || patch[k] === values[values.length - 1]))
    .map(([k]) => `${k} ${String(patch[k])}`);
}
