/**
 * The auto-tune's grid, shared by the study (npm run study scores every candidate on its
 * training views) and the demo ("tune for this view" scores one technique's candidates against
 * the truth it traced): each technique's axes, the candidates they make, and the scene classes a
 * default must serve.
 */
import { KERNEL_TECHNIQUES, SAMPLERS, type Params, type Technique } from '../src/params.js';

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
