/**
 * alchemy-ao for three.js's EffectComposer: `AlchemyAOPass` renders the scene with AO, in place
 * of a RenderPass (as N8AOPass does), so it is a two-line change from N8AO:
 *
 *   import { AlchemyAOPass } from 'alchemy-ao/three';
 *   composer.addPass(new AlchemyAOPass(scene, camera, width, height));
 *
 * pmndrs postprocessing's composer takes `AlchemyAOPostPass` from 'alchemy-ao/three/postprocessing'.
 * `ThreeAO` is the same work with no composer at all.
 */
import type { Camera, Object3D, WebGLRenderer, WebGLRenderTarget } from 'three';
import { Pass } from 'three/addons/postprocessing/Pass.js';
import { ComposerAO } from './composer-ao.js';
import { forwardControls, type AOControls } from './controls.js';

export { ThreeAO, type AOUserData } from './three-ao.js';
export { type AOControls } from './controls.js';
export { toBufferGeometry } from './geometry.js';
export {
  PASS_SETTINGS,
  THREE_SETTING_NAMES,
  MODES,
  DISPLAY_MODES,
  QUALITY_MODES,
  displayModeOf,
  type QualityMode,
  type AOConfiguration,
  type ThreeSettingName,
  type Mode,
  type DisplayMode,
} from './settings.js';
export { patchAomapChunk, receivesIndirectAO } from './indirect.js';
export { THREE_RANGE } from './webgl-texture.js';
export { PRESETS, PRESET_NAMES, type PresetName } from 'alchemy-ao';

/** Renders `scene` from `camera` with AO, in place of three's RenderPass; its controls are AOControls. */
export interface AlchemyAOPass extends AOControls {}

/** Renders `scene` from `camera` with AO, in place of three's RenderPass. */
export class AlchemyAOPass extends Pass {
  /** The work the pass's controls and frames go to (AOControls, forwarded: forwardControls). */
  private readonly work: ComposerAO;

  static {
    forwardControls(this);
  }

  constructor(scene: Object3D, camera: Camera, width: number, height: number) {
    super();
    this.work = new ComposerAO(scene, camera, width, height);
    // As RenderPass: it draws into the read buffer and clears it first.
    this.needsSwap = false;
    this.clear = true;
  }

  get scene(): Object3D {
    return this.work.scene;
  }

  set scene(scene: Object3D) {
    this.work.scene = scene;
  }

  get camera(): Camera {
    return this.work.camera;
  }

  set camera(camera: Camera) {
    this.work.camera = camera;
  }

  /** Called by the composer with the drawing-buffer size. */
  override setSize(width: number, height: number): void {
    this.work.setSize(width, height);
  }

  /** Called by the composer: the scene with AO into the read buffer, or the canvas when last. */
  override render(renderer: WebGLRenderer, _writeBuffer: WebGLRenderTarget, readBuffer: WebGLRenderTarget): void {
    this.work.render(renderer, this.renderToScreen ? null : readBuffer, this.clear);
  }

  /** Deletes every GL object the pass created and gives patched materials their shaders back. */
  override dispose(): void {
    this.work.dispose();
  }
}
