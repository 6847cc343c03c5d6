/**
 * alchemy-ao in a three.js frame, with no composer: what both composer passes wrap.
 *
 *   pre-pass (three renders view z + normal of the opaque meshes, with their own skinning,
 *   morphs, instancing, clipping and log depth) -> obscurance (alchemy-ao's AO-only mode)
 *   -> the frame:
 *        multiply: opaque objects -> x A (blended) -> transparent objects
 *        indirect: every object, lit materials reading A as their ambient-occlusion term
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
  DstColorFactor,
  ExternalTexture,
  FloatType,
  GLSL3,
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
  type WebGLRenderer,
} from 'three';
import { createAOOnly, DisposedError, type AOOnly, type PresetName } from 'alchemy-ao';
import { IndirectPatcher, NOWHERE, type IndirectUniforms } from './indirect.js';
import { createConfiguration, type AOConfiguration, type Configuration } from './settings.js';
import { webglTextureOf } from './webgl-texture.js';
import prepassVertex from '../../shaders/three/prepass.vert.glsl?raw';
import prepassFragment from '../../shaders/three/prepass.frag.glsl?raw';
import compositeVertex from '../../shaders/three/composite.vert.glsl?raw';
import compositeFragment from '../../shaders/three/composite.frag.glsl?raw';

type Drawable = Object3D & { isMesh?: boolean; material?: Material | Material[] };

/** Anything that reads as "AO everywhere" for the split uniform. */
const EVERYWHERE = 1e9;

function checkSize(width: unknown, height: unknown, where: string): [number, number] {
  for (const [name, value] of [['width', width], ['height', height]] as const) {
    if (typeof value !== 'number' || !Number.isFinite(value) || value < 1) throw new RangeError(`alchemy-ao/three: ${where} ${name} = ${String(value)} must be a number >= 1`);
  }
  return [Math.round(width as number), Math.round(height as number)];
}

/** The scene from the camera with AO, into a render target or the canvas; see the module comment. */
export class ThreeAO {
  /** The settings (see settings.ts): assign to change; a bad value throws and changes nothing. */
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
  private readonly uniforms: IndirectUniforms = { alchemyAOMap: { value: this.aoTexture }, alchemyAOSplit: { value: NOWHERE } };
  private patcher: IndirectPatcher | undefined;
  // Per-frame bookkeeping kept between frames, so a frame allocates nothing per object.
  private readonly swappedObjects: Drawable[] = [];
  private readonly swappedMaterials: (Material | Material[])[] = [];
  private readonly swappedArrays: Material[][] = [];
  private readonly toggled = new Set<Material>();
  private readonly clearColor = new Color();
  private disposed = false;

  constructor(
    readonly renderer: WebGLRenderer,
    public scene: Object3D,
    public camera: Camera,
    width: number,
    height: number,
    settings: Configuration = createConfiguration(),
  ) {
    const gl = renderer.getContext();
    if (typeof WebGL2RenderingContext === 'undefined' || !(gl instanceof WebGL2RenderingContext)) throw new TypeError('alchemy-ao/three: the renderer must be a WebGLRenderer on a WebGL2 context');
    const [w, h] = checkSize(width, height, 'size');
    this.ao = this.createObscurance(w, h);
    this.settings = settings;
    this.configuration = settings.values;
    this.prepass = new WebGLRenderTarget(w, h, { count: 2, depthBuffer: true, minFilter: NearestFilter, magFilter: NearestFilter, generateMipmaps: false });
    const [normal, viewZ] = this.prepass.textures as [typeof this.prepass.texture, typeof this.prepass.texture];
    normal.format = RGBAFormat;
    normal.type = UnsignedByteType;
    viewZ.format = RedFormat;
    viewZ.type = FloatType;
    const prepassMaterial = (side: Side) => new ShaderMaterial({ name: 'alchemy-ao prepass', glslVersion: GLSL3, vertexShader: prepassVertex, fragmentShader: prepassFragment, side });
    this.prepassMaterials = { [FrontSide]: prepassMaterial(FrontSide), [BackSide]: prepassMaterial(BackSide), [DoubleSide]: prepassMaterial(DoubleSide) } as Record<Side, ShaderMaterial>;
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

  /** Applies a named preset's AO and filter settings (PRESETS, as in the demo's panel). */
  setPreset(name: PresetName): void {
    this.settings.setPreset(name);
  }

  /** With `temporal` on: the next frame starts a new history (call it on a camera cut). */
  resetHistory(): void {
    this.ao.resetHistory();
  }

  /** Resizes the pre-pass and the AO targets (drawing-buffer pixels); does nothing when unchanged. */
  setSize(width: number, height: number): void {
    if (this.disposed) throw new DisposedError('AlchemyAOPass', 'setSize');
    const [w, h] = checkSize(width, height, 'setSize');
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
        this.patcher ??= new IndirectPatcher(renderer);
        this.patcher.update(this.scene, c.transparent);
        this.patcher.draw(this.aoTexture, split, () => renderer.render(this.scene, this.camera));
        return;
      }
      this.patcher?.clear();
      // multiply: the opaque frame, times A, then what is transparent over it.
      const transparentHidden = c.transparent ? 0 : this.toggleMaterials((m) => m.transparent);
      renderer.render(this.scene, this.camera);
      this.restoreToggled();
      if (split !== NOWHERE) {
        this.uniforms.alchemyAOSplit.value = split;
        this.drawComposite(true);
      }
      if (transparentHidden > 0) this.renderTransparent();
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
    this.prepass.dispose();
    for (const material of Object.values(this.prepassMaterials)) material.dispose();
    this.hidden.dispose();
    this.composite.dispose();
    this.quad.geometry.dispose();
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
    // where the depth says.
    const prepassOf = (m: Material, mesh: boolean) => (!mesh || !m.visible || !m.colorWrite || (m.transparent && !transparent) ? this.hidden : this.prepassMaterials[m.side]);
    const { swappedObjects, swappedMaterials, swappedArrays } = this;
    scene.traverse((object: Drawable) => {
      const original = object.material;
      if (!original) return;
      const mesh = object.isMesh === true;
      if (Array.isArray(original)) {
        // A group's material list: one reused array per multi-material object.
        const k = swappedObjects.length;
        const list = (swappedArrays[k] ??= []);
        list.length = original.length;
        for (let i = 0; i < original.length; i++) list[i] = prepassOf(original[i]!, mesh);
        object.material = list;
      } else {
        object.material = prepassOf(original, mesh);
      }
      swappedObjects.push(object);
      swappedMaterials.push(original);
    });
    if (background !== undefined) (scene as unknown as { background: unknown }).background = null;
    if (overrideMaterial !== undefined) (scene as unknown as { overrideMaterial: Material | null }).overrideMaterial = null;
    // The frame's render updates the shadow maps; the pre-pass has no use for them.
    renderer.shadowMap.autoUpdate = false;
    try {
      renderer.setRenderTarget(this.prepass);
      renderer.setClearColor(0x000000, 0);
      renderer.clear(true, true, true);
      renderer.render(scene, this.camera);
    } finally {
      for (let i = 0; i < swappedObjects.length; i++) swappedObjects[i]!.material = swappedMaterials[i]!;
      swappedObjects.length = 0;
      swappedMaterials.length = 0;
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
      this.aoTexture.sourceTexture = this.ao.render({ depth, normal: normals, projection: this.camera.projectionMatrix.elements, view: this.camera.matrixWorldInverse.elements }, this.settings.patch);
    } finally {
      renderer.resetState();
    }
  }

  /** The full-screen triangle over the current target: blended (frame x A) or as A itself. */
  private drawComposite(multiply: boolean): void {
    if (!multiply) this.uniforms.alchemyAOSplit.value = EVERYWHERE;
    this.composite.blending = multiply ? CustomBlending : NoBlending;
    this.renderer.render(this.quad, this.quadCamera);
    this.uniforms.alchemyAOSplit.value = NOWHERE;
  }

  /** After the AO: the transparent objects alone, over the opaque frame and against its depth. */
  private renderTransparent(): void {
    const { renderer, scene } = this;
    const background = (scene as { background?: unknown }).background;
    const shadowAutoUpdate = renderer.shadowMap.autoUpdate;
    this.toggleMaterials((m) => !m.transparent);
    if (background !== undefined) (scene as unknown as { background: unknown }).background = null;
    // The shadow maps are the opaque render's: with the opaque objects hidden they would lose their casters.
    renderer.shadowMap.autoUpdate = false;
    try {
      renderer.render(scene, this.camera);
    } finally {
      this.restoreToggled();
      if (background !== undefined) (scene as unknown as { background: unknown }).background = background;
      renderer.shadowMap.autoUpdate = shadowAutoUpdate;
    }
  }

  /** Hides every visible material that `hide` picks (material.visible, so children stay); returns how many. */
  private toggleMaterials(hide: (m: Material) => boolean): number {
    const toggle = (m: Material) => {
      if (m.visible && hide(m)) {
        m.visible = false;
        this.toggled.add(m);
      }
    };
    this.scene.traverse((object: Drawable) => {
      const material = object.material;
      if (Array.isArray(material)) for (const m of material) toggle(m);
      else if (material) toggle(material);
    });
    return this.toggled.size;
  }

  private restoreToggled(): void {
    for (const m of this.toggled) m.visible = true;
    this.toggled.clear();
  }
}
