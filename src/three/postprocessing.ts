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
import { ComposerAO } from './composer-ao.js';
import { forwardControls, type AOControls } from './controls.js';

/** Renders `scene` from `camera` with AO, in place of postprocessing's RenderPass; its controls are AOControls, as AlchemyAOPass's. */
export interface AlchemyAOPostPass extends AOControls {}

/** Renders `scene` from `camera` with AO, in place of postprocessing's RenderPass; the same configuration as AlchemyAOPass. */
export class AlchemyAOPostPass extends Pass {
  /** The work the pass's controls and frames go to (AOControls, forwarded: forwardControls). */
  private readonly work: ComposerAO;
  /** Whether the input buffer is cleared first (as RenderPass's clearPass). */
  clear = true;

  static {
    forwardControls(this);
  }

  constructor(scene: Object3D, camera: Camera, width = 1, height = 1) {
    super('AlchemyAOPostPass', scene as Scene, camera);
    this.work = new ComposerAO(scene, camera, width, height);
    this.needsSwap = false;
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
