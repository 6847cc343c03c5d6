/**
 * The AO estimators and the family each belongs to. Each technique is one folder beside this file:
 *
 *   settings.ts   its settings, spread into the one schema (src/params.ts)
 *   docs.ts       their sentences, spread into PARAM_DOCS (src/param-docs.ts)
 *   uniforms.ts   settings -> what its shader reads (pure, tested in Node)
 *   pass.ts       its pass over shaders/<name>.frag.glsl
 *   reference.ts  its CPU evaluation in double precision, for the estimator test
 *   tuning.ts     the auto-tune's axes and the study's sweeps of its settings
 *
 * and the lists that read them (techniques/passes.ts, techniques/references.ts,
 * techniques/tuning.ts) are records over Technique: a technique added here without its folder,
 * or left out of one of them, does not compile. A family's folder (kernel/, slice/) holds what its
 * techniques share: the kernel estimators read a sample kernel and a noise tile, the slice
 * estimators march screen-space slices (shaders/chunks/slice.glsl).
 */
export const TECHNIQUE_FAMILIES = { alchemy: 'kernel', crytek: 'kernel', gtao: 'slice', bitmask: 'slice' } as const;

/** An AO estimator: the `technique` setting's options. */
export type Technique = keyof typeof TECHNIQUE_FAMILIES;
export type KernelTechnique = { [T in Technique]: (typeof TECHNIQUE_FAMILIES)[T] extends 'kernel' ? T : never }[Technique];
export type SliceTechnique = Exclude<Technique, KernelTechnique>;

export const TECHNIQUES: readonly Technique[] = Object.freeze(Object.keys(TECHNIQUE_FAMILIES) as Technique[]);
/** The estimators that read a sample kernel and a noise tile. */
export const KERNEL_TECHNIQUES: readonly KernelTechnique[] = Object.freeze(TECHNIQUES.filter((t): t is KernelTechnique => TECHNIQUE_FAMILIES[t] === 'kernel'));
/** The estimators that march screen-space slices (chunks/slice.glsl): GTAO's horizons and the visibility bitmask's sectors. */
export const SLICE_TECHNIQUES: readonly SliceTechnique[] = Object.freeze(TECHNIQUES.filter((t): t is SliceTechnique => TECHNIQUE_FAMILIES[t] === 'slice'));
