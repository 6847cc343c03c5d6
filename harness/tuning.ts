/**
 * The auto-tune's grid, shared by the study (npm run study scores every candidate on its
 * training views) and the demo ("tune for this view" scores one technique's candidates against
 * the truth it traced): each technique's axes, the candidates they make, and the scene classes a
 * default must serve.
 */
import { SAMPLERS, schema, type Params } from '../src/params.js';
import { TECHNIQUE_FAMILIES, TECHNIQUES } from '../src/techniques/names.js';
import { TECHNIQUE_TUNING, type TuneAxis } from '../src/techniques/tuning.js';

/**
 * The auto-tune's search space (N = 16, the default filter): per technique the axes its folder
 * gives (src/techniques/<name>/tuning.ts), and per kernel sampler for the kernel estimators (the
 * slice estimators read no kernel). The radius itself is not searched: it is part of the truth's
 * definition (rays bounded at r). Instead every candidate is scored at several radii per view
 * (RADIUS_SCALES times the scene's), so a setting that only fits one radius loses.
 */
export function tuneGrid(quick: boolean) {
  return { quick, samplers: ['random'] as const };
}
export type TuneGrid = ReturnType<typeof tuneGrid>;

/** The radii each candidate is scored at, as multiples of the scene's radius. */
export const radiusScales = (quick: boolean): readonly number[] => (quick ? [1] : [1, 2]);

/** What the auto-tune tunes separately: each technique's variants (Alchemy in both of its sample spaces). */
export const TUNE_VARIANTS = TECHNIQUES.flatMap((technique) => TECHNIQUE_TUNING[technique].variants);
export type TuneVariant = string;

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

/** The axes of the grid a technique's candidates vary (the defaults' technique when the patch names none). */
const axesOf = (grid: TuneGrid, technique: Partial<Params>['technique']): readonly TuneAxis[] => TECHNIQUE_TUNING[technique ?? schema.technique.value].axes(grid.quick);

/** Every combination of the axes' values, the first axis outermost. */
function product(axes: readonly TuneAxis[]): Partial<Params>[] {
  return axes.reduce<Partial<Params>[]>((patches, [name, values]) => patches.flatMap((patch) => values.map((value) => ({ ...patch, [name]: value }))), [{}]);
}

/** Every candidate of the grid; each names its sampler, so the defaults with that sampler are scored the same way. */
export function candidates(grid: TuneGrid): Candidate[] {
  const out: Candidate[] = [];
  for (const variant of TUNE_VARIANTS) {
    // Only the kernel estimators read a sampler.
    const samplers = variant.patch.technique && TECHNIQUE_FAMILIES[variant.patch.technique] === 'kernel' ? grid.samplers : (['random'] as const);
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
