/**
 * What every alchemy-ao three.js object answers besides drawing, declared and documented once:
 * ThreeAO does the work, ComposerAO keeps it until the GL work exists, and the composers' passes
 * (AlchemyAOPass, AlchemyAOPostPass) get each method from their ComposerAO (forwardControls), so
 * that no method is written or documented again for a composer.
 */
import type { PresetName, RaySceneSource } from 'alchemy-ao';
import type { AOConfiguration, DisplayMode, QualityMode } from './settings.js';

export interface AOControls {
  /** The AO and filter settings of alchemy-ao's schema, and mode, displayMode, transparent: assign to change; a bad value throws and changes nothing. */
  readonly configuration: AOConfiguration;
  /** Applies a named preset's AO and filter settings (`PRESETS`, as in the demo's panel), whole or not at all. */
  setPreset(name: PresetName): void;
  /** With `temporal` on: the next frame starts a new history (call it on a camera cut). */
  resetHistory(): void;
  /**
   * The static scene `technique: 'raytraced'` traces, or undefined to drop it:
   * `setRayScene(rayTracing(packBvh(objectGeometry(scene))))` with alchemy-ao/raytraced. Uploaded
   * when 'raytraced' first draws (and again after a context loss); the upload is deleted with the
   * pass or the next source. Rebuild it (a new source) when the static scene changes.
   */
  setRayScene(source: RaySceneSource | undefined): void;
  /** Sets `displayMode` by our name or N8AO's ('Combined', 'AO', 'No AO', 'Split'): N8AO's setDisplayMode. */
  setDisplayMode(mode: DisplayMode | 'Combined' | 'AO' | 'No AO' | 'Split'): void;
  /** N8AO's quality levels ('Performance', 'Low', 'Medium', 'High', 'Ultra': QUALITY_MODES): N8AO's setQualityMode; each changes only what it names. */
  setQualityMode(level: QualityMode): void;
}

const METHODS = ['setPreset', 'resetHistory', 'setRayScene', 'setDisplayMode', 'setQualityMode'] as const satisfies readonly (keyof AOControls)[];

/**
 * Gives a composer's pass class the AOControls of the object in its `work` field: each method and
 * `configuration` does what `work`'s does. Called from the class's static block, so it runs
 * wherever the class is bundled. The class declares `interface Pass extends AOControls {}` beside
 * itself for the types.
 */
export function forwardControls(pass: { prototype: object }): void {
  for (const name of METHODS) {
    Object.defineProperty(pass.prototype, name, {
      value(this: { work: AOControls }, argument: never) {
        return this.work[name](argument);
      },
      writable: true,
      configurable: true,
    });
  }
  Object.defineProperty(pass.prototype, 'configuration', {
    get(this: { work: AOControls }) {
      return this.work.configuration;
    },
    configurable: true,
  });
}
