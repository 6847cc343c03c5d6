/**
 * alchemy-ao for react-three-fiber: `<AlchemyAO />` inside @react-three/postprocessing's
 * `<EffectComposer>`, as N8AO's `<N8AO />` is used there, with every setting of the pass as a prop.
 *
 *   <EffectComposer>
 *     <AlchemyAO radius={0.5} mode="indirect" />
 *     <Bloom />
 *   </EffectComposer>
 *
 * It is an AlchemyAOPostPass, which draws the scene itself: while it is mounted the composer's own
 * RenderPass is switched off (it would draw the scene a second time), and on unmount it is
 * switched back on and every GL object and material patch of the pass goes with it. react,
 * @react-three/fiber and @react-three/postprocessing are optional peers: only this entry imports them.
 */
import { EffectComposerContext } from '@react-three/postprocessing';
import { RenderPass } from 'postprocessing';
import { createElement, forwardRef, useContext, useEffect, useLayoutEffect, useMemo, useRef } from 'react';
import { PRESETS, schema, type ParamName, type Params, type PresetName, type RaySceneSource } from 'alchemy-ao';
import { AlchemyAOPostPass } from './postprocessing.js';
import { PASS_SETTINGS } from './pass-settings.js';
import type { AOConfiguration } from './settings.js';

/** The pass's configuration as props (each optional: a prop left out is the default), and a preset applied first. */
export type AlchemyAOProps = Partial<AOConfiguration> & {
  /** A preset of PRESETS, applied before the other props. */
  preset?: PresetName;
  /**
   * The static scene `technique: 'raytraced'` traces: rayTracing(packBvh(objectGeometry(scene)))
   * from alchemy-ao/raytraced (keep it in a useMemo: a new source uploads again).
   */
  rayScene?: RaySceneSource;
};

/** The default of a configuration entry: the schema's, or the pass's own. */
function defaultOf(name: string): unknown {
  if (name in PASS_SETTINGS) {
    const value = PASS_SETTINGS[name as keyof typeof PASS_SETTINGS].value;
    return Array.isArray(value) ? [...value] : value;
  }
  return schema[name as ParamName]?.value;
}

/** Settings in the order they can be set: the technique and the mode first, since others are checked against them. */
const order = (names: string[]) => names.sort((a, b) => Number(b === 'technique' || b === 'mode') - Number(a === 'technique' || a === 'mode'));

/** `<AlchemyAO />`: see the module comment. A bad prop throws as assigning it to `configuration` does, naming it. */
export const AlchemyAO = forwardRef<AlchemyAOPostPass, AlchemyAOProps>(function AlchemyAO(props, ref) {
  const { composer, scene, camera } = useContext(EffectComposerContext);
  const pass = useMemo(() => new AlchemyAOPostPass(scene, camera), [scene, camera]);
  useEffect(() => () => pass.dispose(), [pass]);
  // The props set last, and the preset: a prop that goes away puts its setting back to the
  // default, and so does a preset that goes away (or gives way to another) for every setting it set.
  const applied = useRef(new Set<string>());
  const appliedPreset = useRef<PresetName | undefined>(undefined);
  const appliedRays = useRef<RaySceneSource | undefined>(undefined);
  useLayoutEffect(() => {
    const { preset, rayScene, ...settings } = props as AlchemyAOProps & { children?: unknown };
    if (rayScene !== appliedRays.current) {
      pass.setRayScene(rayScene);
      appliedRays.current = rayScene;
    }
    delete (settings as { children?: unknown }).children;
    const names = Object.keys(settings);
    const configuration = pass.configuration as unknown as Record<string, unknown>;
    const gone = new Set([...applied.current].filter((name) => !names.includes(name)));
    if (appliedPreset.current !== undefined && appliedPreset.current !== preset) {
      for (const name of Object.keys(PRESETS[appliedPreset.current] as Partial<Params>)) if (name in configuration && !names.includes(name)) gone.add(name);
    }
    // Back to the defaults while the technique that reads them is still set: the technique last.
    for (const name of order([...gone]).reverse()) configuration[name] = defaultOf(name);
    if (preset !== undefined && preset !== appliedPreset.current) pass.setPreset(preset);
    for (const name of order(names)) configuration[name] = (settings as Record<string, unknown>)[name];
    applied.current = new Set(names);
    appliedPreset.current = preset;
  });
  useLayoutEffect(() => {
    const renderPass = composer.passes.find((p) => p instanceof RenderPass);
    if (!renderPass || !renderPass.enabled) return;
    renderPass.enabled = false;
    return () => {
      renderPass.enabled = true;
    };
  }, [composer]);
  return createElement('primitive', { ref, object: pass, dispose: null });
});
