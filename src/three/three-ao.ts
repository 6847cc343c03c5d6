/**
 * alchemy-ao in a three.js frame, with no composer: what both composer passes wrap.
 *
 *   pre-pass (three renders view z + normal of the opaque meshes, with their own skinning,
 *   morphs, instancing, clipping and log depth) -> obscurance (alchemy-ao's AO-only mode)
 *   -> the frame:
 *        multiply: what receives AO -> x A (blended) -> what does not (transparent, flagged)
 *        indirect: what receives AO, lit materials reading A as their ambient-occlusion term
 *                  -> what does not (flagged objects), with no AO
 *
 * Per object, `userData` may say `cannotReceiveAO` (it occludes but is drawn after the AO, as in
 * N8AO), `cannotCastAO` (left out of the pre-pass and drawn after the AO: with one depth layer its
 * pixels hold no AO of their own) or `treatAsOpaque` (a transparent object that casts and
 * receives, as in N8AO). Alpha-tested materials (alphaTest with a map or an alphaMap) cut their
 * shape in the pre-pass as in the frame.
 *
 * GL state: alchemy-ao's passes issue their own GL calls, so three's state cache is reset before
 * and after them (`renderer.resetState()`), and everything three's render reads (render target,
 * clear colour, auto-clear, the scene's background, the shadow map's auto-update, materials) is
 * put back as it was.
 */
import {
  BufferAttribute,
  BufferGeometry,
  Color,
  CustomBlending,
  DoubleSide,
  BackSide,
  FrontSide,
  Matrix3,
  DstColorFactor,
  ExternalTexture,
  FloatType,
  GLSL3,
  LinearSRGBColorSpace,
  Mesh,
  MeshBasicMaterial,
  NearestFilter,
  NoBlending,
  OrthographicCamera,
  RedFormat,
  RGBAFormat,
  ShaderMaterial,
  UnsignedByteType,
  WebGLRenderTarget,
  ZeroFactor,
  type Camera,
  type Material,
  type Object3D,
  type Side,
  type Texture,
  type WebGLRenderer,
} from 'three';
import { createAOOnly, DisposedError, type AOOnly, type PresetName, type RaySceneSource } from 'alchemy-ao';
import { checkFrameSize } from 'alchemy-ao/internals';
import { IndirectPatcher, NOWHERE, type IndirectUniforms } from './indirect.js';
import { createStillness } from './stillness.js';
import { createConfiguration, type AOConfiguration, type Configuration, type DisplayMode, type QualityMode } from './settings.js';
import { webglTextureOf } from './webgl-texture.js';
import type { AOControls } from './controls.js';
import prepassVertex from '../../shaders/three/prepass.vert.glsl?raw';
import prepassFragment from '../../shaders/three/prepass.frag.glsl?raw';
import compositeVertex from '../../shaders/three/composite.vert.glsl?raw';
import compositeFragment from '../../shaders/three/composite.frag.glsl?raw';

type Drawable = Object3D & { isMesh?: boolean; material?: Material | Material[] };

/** What an object's `userData` may say about AO (N8AO's names where N8AO has the setting). */
export interface AOUserData {
  /** It occludes what is around it, but is drawn after the AO and receives none (N8AO's name). */
  cannotReceiveAO?: boolean;
  /** Left out of the pre-pass, so it occludes nothing; drawn after the AO, so it receives none either (one depth layer: its pixels hold no AO of their own). */
  cannotCastAO?: boolean;
  /** A transparent object that casts and receives AO as an opaque one does (N8AO's name). */
  treatAsOpaque?: boolean;
}

/** Anything that reads as "AO everywhere" for the split uniform. */
const EVERYWHERE = 1e9;

/**
 * The drawing-buffer size three hands over (CSS pixels times the pixel ratio, so not always whole),
 * rounded to pixels and checked as the core checks its own (checkFrameSize).
 */
function checkSize(gl: WebGL2RenderingContext, where: string, width: unknown, height: unknown): [number, number] {
  const pixels = (value: unknown) => (typeof value === 'number' ? Math.round(value) : value);
  const [w, h] = [pixels(width), pixels(height)];
  checkFrameSize(gl, `AlchemyAOPass ${where}`, w, h);
  return [w as number, h as number];
}

/** The scene from the camera with AO, into a render target or the canvas; see the module comment. */
export class ThreeAO implements AOControls {
  readonly configuration: AOConfiguration;
  private readonly settings: Configuration;
  private ao: AOOnly;
  private readonly prepass: WebGLRenderTarget;
  private readonly prepassMaterials: Record<Side, ShaderMaterial>;
  private readonly hidden = new MeshBasicMaterial({ visible: false });
  private readonly composite: ShaderMaterial;
  private readonly quad: Mesh;
  private readonly quadCamera = new OrthographicCamera();
  private readonly aoTexture = new ExternalTexture();
  /** The composite's uniforms (multiply and the AO display); patched materials read the patcher's shared pair. */
  private readonly uniforms: IndirectUniforms & { alchemyAOColor: { value: Color } } = {
    alchemyAOMap: { value: this.aoTexture },
    alchemyAOSplit: { value: NOWHERE },
    alchemyAOStrength: { value: 1 },
    alchemyAOColor: { value: new Color(0, 0, 0) },
  };
  private patcher: IndirectPatcher | undefined;
  // Per-frame bookkeeping kept between frames rather than made again for every object.
  private readonly swappedObjects: Drawable[] = [];
  private readonly swappedMaterials: (Material | Material[])[] = [];
  private readonly swappedArrays: Material[][] = [];
  /** The pre-pass material of each alpha-tested material seen (its own map, alpha map and threshold). */
  private readonly cutouts = new Map<Material, ShaderMaterial>();
  /** How each cut-out goes: on its material's dispose event, or the pass's dispose. */
  private readonly cutoutReleases = new Map<Material, () => void>();
  private readonly clearColor = new Color();
  private disposed = false;
  /** Whether the scene graph shows anything moved since the last frame (with `temporal`). */
  private readonly stillness = createStillness();
  /** Where the ray tracer's scene comes from (setRayScene), and the one made from it on this context. */
  private raySource: RaySceneSource | undefined;
  private rays: ReturnType<RaySceneSource> | undefined;

  constructor(
    readonly renderer: WebGLRenderer,
    public scene: Object3D,
    public camera: Camera,
    width: number,
    height: number,
    settings: Configuration = createConfiguration(),
  ) {
    const gl = renderer.getContext();
    if (typeof WebGL2RenderingContext === 'undefined' || !(gl instanceof WebGL2RenderingContext))
      throw new TypeError('alchemy-ao/three: the renderer must be a WebGLRenderer on a WebGL2 context');
    const [w, h] = checkSize(gl, 'size', width, height);
    this.ao = this.createObscurance(w, h);
    this.settings = settings;
    this.configuration = settings.values;
    this.prepass = new WebGLRenderTarget(w, h, { count: 2, depthBuffer: true, minFilter: NearestFilter, magFilter: NearestFilter, generateMipmaps: false });
    const [normal, viewZ] = this.prepass.textures as [typeof this.prepass.texture, typeof this.prepass.texture];
    normal.format = RGBAFormat;
    normal.type = UnsignedByteType;
    viewZ.format = RedFormat;
    viewZ.type = FloatType;
    this.prepassMaterials = {
      [FrontSide]: this.makePrepassMaterial(FrontSide),
      [BackSide]: this.makePrepassMaterial(BackSide),
      [DoubleSide]: this.makePrepassMaterial(DoubleSide),
    } as Record<Side, ShaderMaterial>;
    this.composite = new ShaderMaterial({
      name: 'alchemy-ao composite',
      vertexShader: compositeVertex,
      fragmentShader: compositeFragment,
      uniforms: this.uniforms as unknown as Record<string, { value: unknown }>,
      depthTest: false,
      depthWrite: false,
      toneMapped: false,
      blending: CustomBlending,
      blendSrc: DstColorFactor,
      blendDst: ZeroFactor,
    });
    const triangle = new BufferGeometry();
    triangle.setAttribute('position', new BufferAttribute(new Float32Array(9), 3));
    this.quad = new Mesh(triangle, this.composite);
    this.quad.frustumCulled = false;
  }

  get width(): number {
    return this.prepass.width;
  }

  get height(): number {
    return this.prepass.height;
  }

  setPreset(name: PresetName): void {
    this.settings.setPreset(name);
  }

  resetHistory(): void {
    this.ao.resetHistory();
  }

  setRayScene(source: RaySceneSource | undefined): void {
    if (this.disposed) throw new DisposedError('AlchemyAOPass', 'setRayScene');
    if (source !== undefined && typeof source !== 'function')
      throw new TypeError('alchemy-ao/three: setRayScene needs rayTracing(bvh) from alchemy-ao/raytraced, or undefined');
    this.ao.setRayScene(undefined);
    if (!this.renderer.getContext().isContextLost()) this.rays?.dispose();
    this.rays = undefined;
    this.raySource = source;
  }

  setDisplayMode(mode: DisplayMode | 'Combined' | 'AO' | 'No AO' | 'Split'): void {
    this.settings.setDisplayMode(mode);
  }

  setQualityMode(level: QualityMode): void {
    this.settings.setQualityMode(level);
  }

  /** Resizes the pre-pass and the AO targets (drawing-buffer pixels); does nothing when unchanged. */
  setSize(width: number, height: number): void {
    if (this.disposed) throw new DisposedError('AlchemyAOPass', 'setSize');
    const [w, h] = checkSize(this.renderer.getContext() as WebGL2RenderingContext, 'setSize', width, height);
    if (w === this.prepass.width && h === this.prepass.height) return;
    this.prepass.setSize(w, h);
    this.ao.resize(w, h);
  }

  /**
   * Renders the scene with AO into `target` (null: the canvas), cleared first when `clear`.
   * Throws after dispose. While the context is lost it draws nothing; after it is restored,
   * three re-creates its own objects and this its passes.
   */
  render(target: WebGLRenderTarget | null, clear = true): void {
    if (this.disposed) throw new DisposedError('AlchemyAOPass', 'render');
    const { renderer, configuration: c } = this;
    const gl = renderer.getContext();
    if (gl.isContextLost()) return;
    const last = this.aoTexture.sourceTexture as WebGLTexture | null;
    if (last && !gl.isTexture(last)) {
      // The context was lost and restored since the last frame: the passes' objects went with
      // it (deleting them now would be a GL error), so they are made again, as at creation.
      this.ao = this.createObscurance(this.prepass.width, this.prepass.height);
      this.aoTexture.sourceTexture = null;
      this.rays = undefined;
    }
    if (c.technique === 'raytraced' && this.raySource && !this.rays) {
      this.rays = this.raySource(gl as WebGL2RenderingContext);
      this.ao.setRayScene(this.rays);
    }
    const autoClear = renderer.autoClear;
    renderer.autoClear = false;
    // three's state cache may not be the context's state (another renderer or library drew on
    // this context since): the pre-pass must not inherit, say, a blend that multiplies its output
    // by zero.
    renderer.resetState();
    try {
      if (c.displayMode !== 'off') this.renderObscurance();
      renderer.setRenderTarget(target);
      if (clear) renderer.clear();
      if (c.displayMode === 'ao') {
        this.drawComposite(false);
        return;
      }
      const split = c.displayMode === 'off' ? NOWHERE : c.displayMode === 'split' ? (target ? target.width : renderer.domElement.width) / 2 : EVERYWHERE;
      if (c.mode === 'indirect') {
        // Transparent materials are not patched (unless asked), so they take no AO in the same
        // render; flagged objects are drawn after it, with none.
        this.patcher ??= new IndirectPatcher(renderer);
        this.patcher.update(this.scene, (object, material) => !this.isLate(object, material, true));
        let late = 0;
        this.patcher.draw(this.aoTexture, split, c.strength, () => {
          late = this.withMaterials(
            (object, material) => (this.isLate(object, material, false) ? this.hidden : undefined),
            () => renderer.render(this.scene, this.camera),
          );
        });
        if (late > 0) this.renderLate(false);
        return;
      }
      this.patcher?.clear();
      // multiply: what receives AO, times A, then what does not over it.
      const late = this.withMaterials(
        (object, material) => (this.isLate(object, material, true) ? this.hidden : undefined),
        () => renderer.render(this.scene, this.camera),
      );
      if (split !== NOWHERE) {
        this.uniforms.alchemyAOSplit.value = split;
        this.drawComposite(true);
      }
      if (late > 0) this.renderLate(true);
    } finally {
      renderer.autoClear = autoClear;
    }
  }

  /** Deletes everything this created (three's targets and materials, alchemy-ao's passes) and gives patched materials their shaders back. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.patcher?.clear();
    this.ao.dispose();
    if (!this.renderer.getContext().isContextLost()) this.rays?.dispose();
    this.prepass.dispose();
    for (const material of Object.values(this.prepassMaterials)) material.dispose();
    this.hidden.dispose();
    // Each release disposes its cut-out and takes its listener off the app's material.
    for (const release of [...this.cutoutReleases.values()]) release();
    this.cutoutReleases.clear();
    this.composite.dispose();
    this.quad.geometry.dispose();
  }

  private makePrepassMaterial(side: Side): ShaderMaterial {
    return new ShaderMaterial({ name: 'alchemy-ao prepass', glslVersion: GLSL3, vertexShader: prepassVertex, fragmentShader: prepassFragment, side });
  }

  private createObscurance(width: number, height: number): AOOnly {
    return createAOOnly(this.renderer.getContext() as WebGL2RenderingContext, { width, height, normalEncoding: 'unit', depthEncoding: 'view-z' });
  }

  /** The pre-pass and the obscurance; leaves the AO texture in `aoTexture`. */
  private renderObscurance(): void {
    const { renderer, scene } = this;
    const transparent = this.configuration.transparent;
    const background = (scene as { background?: unknown }).background;
    const overrideMaterial = (scene as { overrideMaterial?: Material | null }).overrideMaterial;
    const shadowAutoUpdate = renderer.shadowMap.autoUpdate;
    renderer.getClearColor(this.clearColor);
    const clearAlpha = renderer.getClearAlpha();
    // Points, lines and sprites are not surfaces; transparent and invisible materials are not
    // where the depth says; objects flagged cannotCastAO occlude nothing.
    const prepassOf = (object: Drawable, m: Material) => (this.casts(object, m) ? this.prepassMaterial(m) : this.hidden);
    if (background !== undefined) (scene as unknown as { background: unknown }).background = null;
    if (overrideMaterial !== undefined) (scene as unknown as { overrideMaterial: Material | null }).overrideMaterial = null;
    // The frame's render updates the shadow maps; the pre-pass has no use for them.
    renderer.shadowMap.autoUpdate = false;
    try {
      renderer.setRenderTarget(this.prepass);
      renderer.setClearColor(0x000000, 0);
      renderer.clear(true, true, true);
      this.withMaterials(prepassOf, () => renderer.render(scene, this.camera));
    } finally {
      if (background !== undefined) (scene as unknown as { background: unknown }).background = background;
      if (overrideMaterial !== undefined) (scene as unknown as { overrideMaterial: Material | null }).overrideMaterial = overrideMaterial;
      renderer.shadowMap.autoUpdate = shadowAutoUpdate;
      renderer.setClearColor(this.clearColor, clearAlpha);
    }
    const [normal, viewZ] = this.prepass.textures;
    const depth = webglTextureOf(renderer, viewZ!);
    const normals = webglTextureOf(renderer, normal!);
    renderer.resetState();
    try {
      // The graph's world matrices are this frame's now (the pre-pass updated them).
      const still = this.configuration.temporal ? this.stillness(scene) : undefined;
      this.aoTexture.sourceTexture = this.ao.render(
        { depth, normal: normals, projection: this.camera.projectionMatrix.elements, view: this.camera.matrixWorldInverse.elements, still },
        this.settings.patch,
      );
    } finally {
      renderer.resetState();
    }
  }

  /** The full-screen triangle over the current target: blended (frame x A) or as A itself. */
  private drawComposite(multiply: boolean): void {
    const { strength, color } = this.configuration;
    this.uniforms.alchemyAOStrength.value = strength;
    // Linear components as given: the composite works in linear light.
    this.uniforms.alchemyAOColor.value.setRGB(color[0], color[1], color[2], LinearSRGBColorSpace);
    if (!multiply) this.uniforms.alchemyAOSplit.value = EVERYWHERE;
    this.composite.blending = multiply ? CustomBlending : NoBlending;
    this.renderer.render(this.quad, this.quadCamera);
    this.uniforms.alchemyAOSplit.value = NOWHERE;
  }

  /** After the AO: what takes none (transparent and flagged objects) alone, over the frame and against its depth. */
  private renderLate(transparentLate: boolean): void {
    const { renderer, scene } = this;
    const background = (scene as { background?: unknown }).background;
    const shadowAutoUpdate = renderer.shadowMap.autoUpdate;
    if (background !== undefined) (scene as unknown as { background: unknown }).background = null;
    // The shadow maps are the first render's: with the other objects hidden they would lose their casters.
    renderer.shadowMap.autoUpdate = false;
    try {
      this.withMaterials(
        (object, material) => (this.isLate(object, material, transparentLate) ? undefined : this.hidden),
        () => renderer.render(scene, this.camera),
      );
    } finally {
      if (background !== undefined) (scene as unknown as { background: unknown }).background = background;
      renderer.shadowMap.autoUpdate = shadowAutoUpdate;
    }
  }

  /**
   * Runs `render` with the material of every object that has one replaced by `choose(object,
   * material)` (undefined keeps it; a multi-material list is chosen item by item), and puts every
   * material back after, whatever happens. Per object, not per material, so a material shared by a
   * flagged and an unflagged object is drawn as each needs. Returns how many were replaced.
   */
  private withMaterials(choose: (object: Drawable, material: Material) => Material | undefined, render: () => void): number {
    const { swappedObjects, swappedMaterials, swappedArrays } = this;
    let replaced = 0;
    this.scene.traverse((object: Drawable) => {
      const original = object.material;
      if (!original) return;
      if (Array.isArray(original)) {
        // A group's material list: one reused array per multi-material object.
        const list = (swappedArrays[swappedObjects.length] ??= []);
        list.length = original.length;
        let changed = false;
        for (let i = 0; i < original.length; i++) {
          // three draws nothing for a null entry of a material list; neither does the pass.
          const chosen = original[i] ? choose(object, original[i]!) : undefined;
          list[i] = chosen ?? original[i]!;
          if (chosen) changed = true;
        }
        if (!changed) return;
        object.material = list;
      } else {
        const chosen = choose(object, original);
        if (!chosen) return;
        object.material = chosen;
      }
      replaced++;
      swappedObjects.push(object);
      swappedMaterials.push(original);
    });
    try {
      render();
    } finally {
      for (let i = 0; i < swappedObjects.length; i++) swappedObjects[i]!.material = swappedMaterials[i]!;
      swappedObjects.length = 0;
      swappedMaterials.length = 0;
    }
    return replaced;
  }

  /** Whether `material` on `object` is drawn after the AO, with none (transparent ones only when `transparentLate`). */
  private isLate(object: Drawable, material: Material, transparentLate: boolean): boolean {
    const flags = flagsOf(object);
    if (flags.cannotReceiveAO === true || flags.cannotCastAO === true) return true;
    return transparentLate && material.transparent && !this.configuration.transparent && flags.treatAsOpaque !== true;
  }

  /** Whether `material` on `object` is in the pre-pass, so that it occludes. */
  private casts(object: Drawable, material: Material): boolean {
    if (object.isMesh !== true || !material.visible || !material.colorWrite) return false;
    const flags = flagsOf(object);
    if (flags.cannotCastAO === true) return false;
    return !material.transparent || this.configuration.transparent || flags.treatAsOpaque === true;
  }

  /** The pre-pass material for `material`: the shared one for its side, or its own when it is alpha-tested with a map or an alpha map. */
  private prepassMaterial(material: Material): ShaderMaterial {
    const m = material as Material & { map?: Texture | null; alphaMap?: Texture | null };
    const map = m.map ?? null;
    const alphaMap = m.alphaMap ?? null;
    if (!(material.alphaTest > 0) || (!map && !alphaMap)) return this.prepassMaterials[material.side];
    let cutout = this.cutouts.get(material);
    if (!cutout) {
      const made = this.makePrepassMaterial(material.side);
      Object.assign(made.uniforms, {
        map: { value: null },
        mapTransform: { value: new Matrix3() },
        alphaMap: { value: null },
        alphaMapTransform: { value: new Matrix3() },
        alphaTest: { value: 0 },
        uOpacity: { value: 1 },
      });
      // The app's material goes, and its cut-out with it: an app that replaces materials leaves none behind.
      const release = () => {
        made.dispose();
        this.cutouts.delete(material);
        this.cutoutReleases.delete(material);
        material.removeEventListener('dispose', release);
      };
      material.addEventListener('dispose', release);
      this.cutouts.set(material, (cutout = made));
      this.cutoutReleases.set(material, release);
    }
    const c = cutout as ShaderMaterial & { map?: Texture | null; alphaMap?: Texture | null };
    // three turns USE_MAP / USE_ALPHAMAP / USE_ALPHATEST on from these, as for its own materials.
    if (c.map !== map || c.alphaMap !== alphaMap || c.side !== material.side) {
      c.map = map;
      c.alphaMap = alphaMap;
      c.side = material.side;
      c.needsUpdate = true;
    }
    c.alphaTest = material.alphaTest;
    const u = cutout.uniforms as Record<string, { value: unknown }>;
    setMap(u.map!, u.mapTransform!, map);
    setMap(u.alphaMap!, u.alphaMapTransform!, alphaMap);
    u.alphaTest!.value = material.alphaTest;
    u.uOpacity!.value = material.opacity;
    return cutout;
  }
}

const NO_FLAGS: AOUserData = Object.freeze({});
/** An object's AO flags: its userData, which an app (and three) may leave null. */
const flagsOf = (object: Drawable): AOUserData => (object.userData ?? NO_FLAGS) as AOUserData;

/** Points a cut-out's map uniform (and its transform, as three's own refreshTransformUniform does) at `texture`. */
function setMap(uniform: { value: unknown }, transform: { value: unknown }, texture: Texture | null): void {
  uniform.value = texture;
  if (!texture) return;
  if (texture.matrixAutoUpdate) texture.updateMatrix();
  (transform.value as Matrix3).copy(texture.matrix);
}
