/**
 * The work both composers' passes share (AlchemyAOPass, AlchemyAOPostPass): the configuration
 * exists from construction, so it can be set before the first frame, and the GL work (a ThreeAO)
 * from the first render, when the renderer is known. Not exported: each pass holds one.
 */
import type { Camera, Object3D, WebGLRenderer, WebGLRenderTarget } from 'three';
import type { PresetName, RaySceneSource } from 'alchemy-ao';
import type { AOControls } from './controls.js';
import { createConfiguration, type AOConfiguration, type Configuration, type DisplayMode, type QualityMode } from './settings.js';
import { ThreeAO } from './three-ao.js';

/** See the module comment. */
export class ComposerAO implements AOControls {
  private readonly settings: Configuration = createConfiguration();
  private ao: ThreeAO | undefined;
  private size: [number, number];
  private readonly watch = new RenderPassWatch();
  private raySource: RaySceneSource | undefined;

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

  setPreset(name: PresetName): void {
    this.settings.setPreset(name);
  }

  resetHistory(): void {
    this.ao?.resetHistory();
  }

  // Kept until the GL work exists, then handed to it.
  setRayScene(source: RaySceneSource | undefined): void {
    if (source !== undefined && typeof source !== 'function')
      throw new TypeError('alchemy-ao/three: setRayScene needs rayTracing(bvh) from alchemy-ao/raytraced, or undefined');
    this.raySource = source;
    this.ao?.setRayScene(source);
  }

  setDisplayMode(mode: DisplayMode | 'Combined' | 'AO' | 'No AO' | 'Split'): void {
    this.settings.setDisplayMode(mode);
  }

  setQualityMode(level: QualityMode): void {
    this.settings.setQualityMode(level);
  }

  /** The drawing-buffer size to render at (the composers pass it). */
  setSize(width: number, height: number): void {
    this.size = [width, height];
    this.ao?.setSize(width, height);
  }

  /** Renders the scene with AO into `target` (null: the canvas); the GL work is created on the first call. */
  render(renderer: WebGLRenderer, target: WebGLRenderTarget | null, clear: boolean): void {
    if (this.ao && this.ao.renderer !== renderer)
      throw new Error('alchemy-ao/three: the pass was first rendered with another WebGLRenderer; make one pass per renderer');
    // A lost context has no extensions to build on: wait for it to come back.
    if (!this.ao && renderer.getContext().isContextLost()) return;
    if (!this.ao) {
      this.ao = new ThreeAO(renderer, this.scene, this.camera, this.size[0], this.size[1], this.settings);
      this.ao.setRayScene(this.raySource);
    }
    this.ao.scene = this.scene;
    this.ao.camera = this.camera;
    this.watch.before(renderer, this.scene, this.camera);
    try {
      this.ao.render(target, clear);
    } finally {
      this.watch.after();
    }
  }

  /** Deletes the GL work; a later render creates it again. */
  dispose(): void {
    this.watch.stop();
    this.ao?.dispose();
    this.ao = undefined;
  }
}

/** How many frames the watch looks for a RenderPass in front of the pass before it lets go. */
const WATCH_FRAMES = 3;

/**
 * Says once, on the console, when something drew the pass's scene with its camera in the render
 * just before the pass's own (a RenderPass left in front of it in the composer): the pass draws
 * the scene itself, so the frame pays for it twice. It watches through the scene's
 * onBeforeRender for the first few frames only, chaining the app's own, and gives it back after.
 */
class RenderPassWatch {
  private scene: Object3D | undefined;
  private restore: (() => void) | undefined;
  /** renderer.info.render.frame after the last render of the scene that was not the pass's. */
  private foreignFrame = -1;
  private inside = false;
  private frames = 0;
  private done = false;

  before(renderer: WebGLRenderer, scene: Object3D, camera: Camera): void {
    if (this.done) return;
    if (this.scene !== scene) this.install(scene, camera);
    // three counts every render() in info.render.frame: equal means nothing was drawn in between.
    if (renderer.info.render.frame === this.foreignFrame) {
      console.warn(
        'alchemy-ao/three: the scene was drawn with this camera just before the pass ran (a RenderPass in front of it?). AlchemyAOPass and AlchemyAOPostPass draw the scene themselves, in place of a RenderPass: remove the RenderPass, or every frame draws the scene twice.',
      );
      this.stop();
      return;
    }
    if (++this.frames > WATCH_FRAMES) this.stop();
    else this.inside = true;
  }

  after(): void {
    this.inside = false;
  }

  /** Gives the scene its own onBeforeRender back; the watch is over. */
  stop(): void {
    this.restore?.();
    this.restore = undefined;
    this.done = true;
  }

  private install(scene: Object3D, camera: Camera): void {
    this.restore?.();
    this.scene = scene;
    const own = Object.prototype.hasOwnProperty.call(scene, 'onBeforeRender');
    const original = scene.onBeforeRender;
    const watch = this;
    scene.onBeforeRender = function (this: Object3D, ...args: Parameters<Object3D['onBeforeRender']>) {
      const [renderer, , seenBy] = args as unknown as [WebGLRenderer, unknown, Camera];
      // Called before render() counts itself: that render will be frame + 1.
      if (!watch.inside && seenBy === camera) watch.foreignFrame = renderer.info.render.frame + 1;
      return original.apply(this, args);
    };
    this.restore = () => {
      if (own) scene.onBeforeRender = original;
      else delete (scene as unknown as Record<string, unknown>).onBeforeRender;
    };
  }
}
