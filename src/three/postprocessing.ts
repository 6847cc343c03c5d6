/**
 * alchemy-ao for pmndrs postprocessing's EffectComposer (react-three-fiber's): `AlchemyAOPostPass`
 * renders the scene with AO in place of its RenderPass, with the same configuration as
 * `AlchemyAOPass` from 'alchemy-ao/three'.
 *
 *   import { AlchemyAOPostPass } from 'alchemy-ao/three/postprocessing';
 *   composer.addPass(new AlchemyAOPostPass(scene, camera, width, height));
 */
import type { Camera, Object3D, Scene, WebGLRenderer, WebGLRenderTarget } from 'three';
import { Pass } from 'postprocessing';
import type { PresetName, RaySceneSource } from 'alchemy-ao';
import { ComposerAO } from './index.js';
import type { AOConfiguration, DisplayMode, QualityMode } from './settings.js';

/** Renders `scene` from `camera` with AO, in place of postprocessing's RenderPass; the same configuration as AlchemyAOPass. */
export class AlchemyAOPostPass extends Pass {
  private readonly work: ComposerAO;
  /** Whether the input buffer is cleared first (as RenderPass's clearPass). */
  clear = true;

  constructor(scene: Object3D, camera: Camera, width = 1, height = 1) {
    super('AlchemyAOPostPass', scene as Scene, camera);
    this.work = new ComposerAO(scene, camera, width, height);
    this.needsSwap = false;
  }

  /** The AO and filter settings of alchemy-ao's schema, and mode, displayMode, transparent. */
  get configuration(): AOConfiguration {
    return this.work.configuration;
  }

  /** Applies a named preset's AO and filter settings (`PRESETS`), whole or not at all. */
  setPreset(name: PresetName): void {
    this.work.setPreset(name);
  }

  /** With `temporal` on: the next frame starts a new history (call it on a camera cut). */
  resetHistory(): void {
    this.work.resetHistory();
  }

  /**
   * The static scene `technique: 'raytraced'` traces, or undefined to drop it:
   * `pass.setRayScene(rayTracing(packBvh(objectGeometry(scene))))` with alchemy-ao/raytraced.
   * Uploaded when 'raytraced' first draws; rebuild it (a new source) when the static scene changes.
   */
  setRayScene(source: RaySceneSource | undefined): void {
    this.work.setRayScene(source);
  }

  /** Sets `displayMode` by our name or N8AO's ('Combined', 'AO', 'No AO', 'Split'): N8AO's setDisplayMode. */
  setDisplayMode(mode: DisplayMode | 'Combined' | 'AO' | 'No AO' | 'Split'): void {
    this.work.setDisplayMode(mode);
  }

  /** N8AO's quality levels ('Performance', 'Low', 'Medium', 'High', 'Ultra': QUALITY_MODES): N8AO's setQualityMode. */
  setQualityMode(level: QualityMode): void {
    this.work.setQualityMode(level);
  }

  /** Called by the composer with the drawing-buffer size. */
  override setSize(width: number, height: number): void {
    this.work.setSize(width, height);
  }

  /** Called by the composer: the scene with AO into the input buffer, or the canvas when last. */
  override render(renderer: WebGLRenderer, inputBuffer: WebGLRenderTarget | null): void {
    this.work.scene = this.scene;
    this.work.camera = this.camera;
    this.work.render(renderer, this.renderToScreen ? null : inputBuffer, this.clear);
  }

  /** Deletes every GL object the pass created and gives patched materials their shaders back. */
  override dispose(): void {
    this.work.dispose();
    super.dispose();
  }
}
