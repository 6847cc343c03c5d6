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
import type { PresetName } from 'alchemy-ao';
import { ComposerAO } from './index.js';
import type { AOConfiguration } from './settings.js';

export class AlchemyAOPostPass extends Pass {
  private readonly work: ComposerAO;
  /** Whether the input buffer is cleared first (as RenderPass's clearPass). */
  clear = true;

  constructor(scene: Object3D, camera: Camera, width = 1, height = 1) {
    super('AlchemyAOPostPass', scene as Scene, camera);
    this.work = new ComposerAO(scene, camera, width, height);
    this.needsSwap = false;
  }

  get configuration(): AOConfiguration {
    return this.work.configuration;
  }

  setPreset(name: PresetName): void {
    this.work.setPreset(name);
  }

  override setSize(width: number, height: number): void {
    this.work.setSize(width, height);
  }

  override render(renderer: WebGLRenderer, inputBuffer: WebGLRenderTarget | null): void {
    this.work.scene = this.scene;
    this.work.camera = this.camera;
    this.work.render(renderer, this.renderToScreen ? null : inputBuffer, this.clear);
  }

  override dispose(): void {
    this.work.dispose();
    super.dispose();
  }
}
