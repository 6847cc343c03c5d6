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
import type { PresetName } from 'alchemy-ao';
import { createConfiguration, type AOConfiguration, type Configuration } from './settings.js';
import { ThreeAO } from './three-ao.js';

export { ThreeAO, type AOUserData } from './three-ao.js';
export { toBufferGeometry } from './geometry.js';
export { PASS_SETTINGS, AO_SETTING_NAMES, MODES, DISPLAY_MODES, type AOConfiguration, type AOSettingName, type Mode, type DisplayMode } from './settings.js';
export { patchAomapChunk, receivesIndirectAO } from './indirect.js';
export { THREE_RANGE } from './webgl-texture.js';
export { PRESETS, PRESET_NAMES, type PresetName } from 'alchemy-ao';

/**
 * The composer side both composers share: the configuration exists from construction (so it can
 * be set before the first frame), the GL work from the first render, when the renderer is known.
 */
export class ComposerAO {
  private readonly settings: Configuration = createConfiguration();
  private ao: ThreeAO | undefined;
  private size: [number, number];

  constructor(
    public scene: Object3D,
    public camera: Camera,
    width: number,
    height: number,
  ) {
    this.size = [width, height];
  }

  get configuration(): AOConfiguration {
    return this.settings.values;
  }

  /** Applies a named preset's AO and filter settings, whole or not at all. */
  setPreset(name: PresetName): void {
    this.settings.setPreset(name);
  }

  /** With `temporal` on: the next frame starts a new history (a camera cut). */
  resetHistory(): void {
    this.ao?.resetHistory();
  }

  /** The drawing-buffer size to render at (the composers pass it). */
  setSize(width: number, height: number): void {
    this.size = [width, height];
    this.ao?.setSize(width, height);
  }

  /** Renders the scene with AO into `target` (null: the canvas); the GL work is created on the first call. */
  render(renderer: WebGLRenderer, target: WebGLRenderTarget | null, clear: boolean): void {
    if (this.ao && this.ao.renderer !== renderer) throw new Error('alchemy-ao/three: the pass was first rendered with another WebGLRenderer; make one pass per renderer');
    // A lost context has no extensions to build on: wait for it to come back.
    if (!this.ao && renderer.getContext().isContextLost()) return;
    this.ao ??= new ThreeAO(renderer, this.scene, this.camera, this.size[0], this.size[1], this.settings);
    this.ao.scene = this.scene;
    this.ao.camera = this.camera;
    this.ao.render(target, clear);
  }

  /** Deletes the GL work; a later render creates it again. */
  dispose(): void {
    this.ao?.dispose();
    this.ao = undefined;
  }
}

/** Renders `scene` from `camera` with AO, in place of three's RenderPass. */
export class AlchemyAOPass extends Pass {
  private readonly work: ComposerAO;

  constructor(scene: Object3D, camera: Camera, width: number, height: number) {
    super();
    this.work = new ComposerAO(scene, camera, width, height);
    // As RenderPass: it draws into the read buffer and clears it first.
    this.needsSwap = false;
    this.clear = true;
  }

  /** The AO and filter settings of alchemy-ao's schema, and mode, displayMode, transparent. */
  get configuration(): AOConfiguration {
    return this.work.configuration;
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

  /** Applies a named preset's AO and filter settings (`PRESETS`), whole or not at all. */
  setPreset(name: PresetName): void {
    this.work.setPreset(name);
  }

  /** With `temporal` on: the next frame starts a new history (call it on a camera cut). */
  resetHistory(): void {
    this.work.resetHistory();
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
