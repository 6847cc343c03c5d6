/**
 * The AO estimators, the family each belongs to and the name prose gives it. Each technique is one
 * folder beside this file:
 *
 *   settings.ts   its settings, spread into the one schema (src/params.ts)
 *   docs.ts       their sentences, spread into PARAM_DOCS (src/param-docs.ts)
 *   uniforms.ts   settings -> what its shader reads (pure, tested in Node)
 *   pass.ts       its pass over shaders/<name>.frag.glsl
 *   reference.ts  its CPU evaluation in double precision, for the estimator test
 *   tuning.ts     the auto-tune's axes and the study's sweeps of its settings
 *
 * Adding a technique is its folder and its line in TECHNIQUE_INFO: the lists that read the folders
 * (techniques/settings.ts, passes.ts, references.ts, tuning.ts) are records over Technique, so
 * one that leaves it out does not compile. A family's folder (kernel/, slice/) holds what its
 * techniques share: the kernel estimators read a sample kernel and a noise tile, the slice
 * estimators march screen-space slices (shaders/chunks/slice.glsl).
 */
export const TECHNIQUE_INFO = {
  alchemy: { family: 'kernel', title: 'Alchemy' },
  crytek: { family: 'kernel', title: 'Crytek' },
  gtao: { family: 'slice', title: 'GTAO' },
  bitmask: { family: 'slice', title: 'visibility bitmask' },
  raytraced: { family: 'ray', title: 'ray-traced' },
} as const;

/** An AO estimator: the `technique` setting's options. */
export type Technique = keyof typeof TECHNIQUE_INFO;
/** Each technique's family. */
export const TECHNIQUE_FAMILIES: { readonly [T in Technique]: (typeof TECHNIQUE_INFO)[T]['family'] } = Object.fromEntries(
  Object.entries(TECHNIQUE_INFO).map(([name, info]) => [name, info.family]),
) as never;
/** Each technique's name as prose and tables write it. */
export const techniqueTitle = (technique: Technique): string => TECHNIQUE_INFO[technique].title;
export type KernelTechnique = { [T in Technique]: (typeof TECHNIQUE_INFO)[T]['family'] extends 'kernel' ? T : never }[Technique];
export type SliceTechnique = { [T in Technique]: (typeof TECHNIQUE_INFO)[T]['family'] extends 'slice' ? T : never }[Technique];
/** The estimators that read only the frame's depth and normals (every one but the ray tracer, which reads the scene's triangles too). */
export type ScreenTechnique = KernelTechnique | SliceTechnique;

export const TECHNIQUES: readonly Technique[] = Object.freeze(Object.keys(TECHNIQUE_INFO) as Technique[]);
/** The estimators that read a sample kernel and a noise tile. */
export const KERNEL_TECHNIQUES: readonly KernelTechnique[] = Object.freeze(TECHNIQUES.filter((t): t is KernelTechnique => TECHNIQUE_FAMILIES[t] === 'kernel'));
/** The estimators that march screen-space slices (chunks/slice.glsl): GTAO's horizons and the visibility bitmask's sectors. */
export const SLICE_TECHNIQUES: readonly SliceTechnique[] = Object.freeze(TECHNIQUES.filter((t): t is SliceTechnique => TECHNIQUE_FAMILIES[t] === 'slice'));
/** The screen-space estimators: their passes ship in the core (EVERY_ESTIMATOR); the ray tracer's comes with its ray scene (alchemy-ao/raytraced). */
export const SCREEN_TECHNIQUES: readonly ScreenTechnique[] = Object.freeze(TECHNIQUES.filter((t): t is ScreenTechnique => TECHNIQUE_FAMILIES[t] !== 'ray'));
