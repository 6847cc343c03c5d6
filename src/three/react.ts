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
import { schema, type ParamName, type PresetName } from 'alchemy-ao';
import { AlchemyAOPostPass } from './postprocessing.js';
import { PASS_SETTINGS } from './pass-settings.js';
import type { AOConfiguration } from './settings.js';

/** The pass's configuration as props (each optional: a prop left out is the default), and a preset applied first. */
export type AlchemyAOProps = Partial<AOConfiguration> & {
  /** A preset of PRESETS, applied before the other props. */
  preset?: PresetName;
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
  // The props set last: a prop that goes away puts its setting back to the default.
  const applied = useRef(new Set<string>());
  useLayoutEffect(() => {
    const { preset, ...settings } = props as AlchemyAOProps & { children?: unknown };
    delete (settings as { children?: unknown }).children;
    const names = Object.keys(settings);
    const configuration = pass.configuration as unknown as Record<string, unknown>;
    for (const name of [...applied.current]) if (!names.includes(name)) configuration[name] = defaultOf(name);
    if (preset !== undefined) pass.setPreset(preset);
    for (const name of order(names)) configuration[name] = (settings as Record<string, unknown>)[name];
    applied.current = new Set(names);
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
