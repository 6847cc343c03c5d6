/**
 * The page tests/browser/three-pass.test.ts drives: the built-in room as a three.js scene, drawn
 * by AlchemyAOPass in three's EffectComposer or by AlchemyAOPostPass in pmndrs postprocessing's,
 * in linear output so a pixel reads as the light it holds. window.threePass is its API; pmndrs
 * postprocessing loads only when asked for, so the page also runs on a three it does not support.
 */
import * as THREE from 'three';
import { EffectComposer } from 'three/addons/postprocessing/EffectComposer.js';
import { ShaderPass } from 'three/addons/postprocessing/ShaderPass.js';
import { RenderPass } from 'three/addons/postprocessing/RenderPass.js';
import { buildRoom, orbitCamera, orbitEye, ROOM } from 'alchemy-ao/scene';
import { AlchemyAOPass, toBufferGeometry, type AOConfiguration } from 'alchemy-ao/three';
import type { RaySceneSource } from 'alchemy-ao';

export interface Setup {
  /** Which composer; the one useComposer named when left out. */
  composer?: 'three' | 'pmndrs';
  camera?: 'perspective' | 'orthographic';
  lights?: 'ambient' | 'directional' | 'both';
  logarithmicDepthBuffer?: boolean;
  reversedDepthBuffer?: boolean;
  /** A pass after ours that inverts the colour, to show the composer runs on. */
  invertAfter?: boolean;
  /** A fully transparent panel just behind the open floor. */
  transparentSlab?: boolean;
  /**
   * A block behind the open-floor probe, put there by the object's position, an instance matrix, a
   * morph target or a bone; or an alpha-tested panel there whose alpha map is clear everywhere
   * (cut away whole) or solid.
   */
  neighbour?: 'mesh' | 'instanced' | 'morphed' | 'skinned' | 'cutoutClear' | 'cutoutSolid';
  /** userData flags (AOUserData) of the neighbour, the room and the transparent panel. */
  neighbourUserData?: Record<string, boolean>;
  roomUserData?: Record<string, boolean>;
  slabUserData?: Record<string, boolean>;
  /** The room's material takes a white texture: a pass that leaves three's texture bindings stale shows another texture there. */
  textured?: boolean;
  configuration?: Partial<AOConfiguration>;
  /** A RenderPass of the composer's own in front of ours, as an app that kept it would have. */
  renderPassFirst?: boolean;
  width?: number;
  height?: number;
}

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
/** Every console warning, for the tests that expect one (or none). */
const warnings: string[] = [];
const warn = console.warn.bind(console);
console.warn = (...args: unknown[]) => {
  warnings.push(args.map(String).join(' '));
  warn(...args);
};
let renderer: THREE.WebGLRenderer | undefined;
let scene: THREE.Scene;
let camera: THREE.Camera;
let composer: { render(): void; setSize(w: number, h: number): void; dispose(): void } | undefined;
let pass: { configuration: AOConfiguration; dispose(): void; setRayScene(source: RaySceneSource | undefined): void } | undefined;
const materials: THREE.Material[] = [];

function roomScene(lights: Setup['lights'], slab: boolean, textured: boolean, neighbour: Setup['neighbour'], flags: Pick<Setup, 'neighbourUserData' | 'roomUserData' | 'slabUserData'> = {}): THREE.Scene {
  const room = buildRoom();
  const geometry = toBufferGeometry(room);
  const s = new THREE.Scene();
  const material = new THREE.MeshLambertMaterial({ color: new THREE.Color().setScalar(0.5), side: THREE.DoubleSide });
  materials.push(material);
  if (textured) {
    geometry.setAttribute('uv', new THREE.BufferAttribute(new Float32Array((room.positions.length / 3) * 2).fill(0.5), 2));
    const white = new THREE.DataTexture(new Uint8Array([255, 255, 255, 255]), 1, 1);
    white.needsUpdate = true;
    material.map = white;
    material.addEventListener('dispose', () => white.dispose());
  }
  const roomMesh = new THREE.Mesh(geometry, material);
  Object.assign(roomMesh.userData, flags.roomUserData ?? {});
  s.add(roomMesh);
  if (lights !== 'directional') s.add(new THREE.AmbientLight(0xffffff, Math.PI));
  if (lights !== 'ambient') {
    const sun = new THREE.DirectionalLight(0xffffff, 2);
    sun.position.set(2, 6, 4);
    s.add(sun);
  }
  if (slab) {
    // Upright, 0.3 m behind the open-floor probe (farther from the camera, so it never covers
    // the probe's pixel): opaque, it would occlude the floor there.
    const glass = new THREE.MeshLambertMaterial({ transparent: true, opacity: 0, depthWrite: false });
    materials.push(glass);
    const panel = new THREE.Mesh(new THREE.BoxGeometry(2, 1.2, 0.05), glass);
    const [x, , z] = ROOM.probes.openFloor!;
    panel.position.set(x, 0.6, z - 0.3);
    Object.assign(panel.userData, flags.slabUserData ?? {});
    s.add(panel);
  }
  if (neighbour) {
    const object = block(neighbour);
    Object.assign(object.userData, flags.neighbourUserData ?? {});
    s.add(object);
  }
  return s;
}

/** An upright block 0.35 m behind the open-floor probe, placed by the way `kind` names: the pre-pass must see it where the frame does. */
function block(kind: NonNullable<Setup['neighbour']>): THREE.Object3D {
  const [x, , z] = ROOM.probes.openFloor!;
  const at = new THREE.Vector3(x, 0.4, z - 0.35);
  const geometry = new THREE.BoxGeometry(1.5, 0.8, 0.1);
  const material = new THREE.MeshLambertMaterial({ color: new THREE.Color().setScalar(0.5) });
  materials.push(material);
  if (kind === 'cutoutClear' || kind === 'cutoutSolid') {
    // three reads an alpha map's green channel; 4 x 4 texels of one value.
    const alpha = new THREE.DataTexture(new Uint8Array(4 * 16).fill(kind === 'cutoutSolid' ? 255 : 0), 4, 4);
    alpha.needsUpdate = true;
    material.alphaMap = alpha;
    material.alphaTest = 0.5;
    material.side = THREE.DoubleSide;
    material.addEventListener('dispose', () => alpha.dispose());
  }
  if (kind === 'mesh' || kind === 'cutoutClear' || kind === 'cutoutSolid') {
    const mesh = new THREE.Mesh(geometry, material);
    mesh.position.copy(at);
    return mesh;
  }
  if (kind === 'instanced') {
    const mesh = new THREE.InstancedMesh(geometry, material, 1);
    mesh.setMatrixAt(0, new THREE.Matrix4().makeTranslation(at));
    mesh.frustumCulled = false;
    return mesh;
  }
  if (kind === 'morphed') {
    const moved = (geometry.attributes.position as THREE.BufferAttribute).clone();
    for (let i = 0; i < moved.count; i++) moved.setXYZ(i, moved.getX(i) + at.x, moved.getY(i) + at.y, moved.getZ(i) + at.z);
    geometry.morphAttributes.position = [moved];
    geometry.morphTargetsRelative = false;
    const mesh = new THREE.Mesh(geometry, material);
    mesh.updateMorphTargets();
    mesh.morphTargetInfluences![0] = 1;
    mesh.frustumCulled = false;
    return mesh;
  }
  const count = geometry.attributes.position!.count;
  geometry.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(new Uint16Array(count * 4), 4));
  geometry.setAttribute('skinWeight', new THREE.Float32BufferAttribute(new Float32Array(count * 4).map((_, i) => (i % 4 === 0 ? 1 : 0)), 4));
  const bone = new THREE.Bone();
  const mesh = new THREE.SkinnedMesh(geometry, material);
  mesh.add(bone);
  mesh.bind(new THREE.Skeleton([bone]));
  bone.position.copy(at);
  mesh.frustumCulled = false;
  return mesh;
}

function makeCamera(kind: Setup['camera'], aspect: number): THREE.Camera {
  const ours = orbitCamera(ROOM.orbit, aspect, 10);
  const c = kind === 'orthographic' ? new THREE.OrthographicCamera(-8 * aspect, 8 * aspect, 8, -8, 0.5, 40) : new THREE.PerspectiveCamera(ROOM.orbit.fovY, aspect, ours.near, ours.far);
  c.position.fromArray(orbitEye(ROOM.orbit) as unknown as number[]);
  c.lookAt(...ROOM.orbit.target);
  c.updateMatrixWorld();
  return c;
}

const invert = {
  uniforms: { tDiffuse: { value: null }, inputBuffer: { value: null } },
  vertexShader: 'varying vec2 vUv; void main() { vUv = uv; gl_Position = vec4(position.xy, 0.0, 1.0); }',
  fragmentShader: 'uniform sampler2D tDiffuse; uniform sampler2D inputBuffer; varying vec2 vUv; void main() { gl_FragColor = vec4(1.0 - texture2D(INPUT, vUv).rgb, 1.0); }',
};

let defaultComposer: NonNullable<Setup['composer']> = 'three';

const api = {
  revision: THREE.REVISION,
  useComposer(composer: NonNullable<Setup['composer']>) {
    defaultComposer = composer;
  },
  async setup(options: Setup) {
    api.dispose();
    const width = options.width ?? 256;
    const height = options.height ?? 256;
    canvas.width = width;
    canvas.height = height;
    renderer = new THREE.WebGLRenderer({ canvas, antialias: false, logarithmicDepthBuffer: options.logarithmicDepthBuffer ?? false, reversedDepthBuffer: options.reversedDepthBuffer ?? false, preserveDrawingBuffer: true } as THREE.WebGLRendererParameters);
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    // Linear output, no tone mapping: a pixel is the light it holds.
    renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    renderer.toneMapping = THREE.NoToneMapping;
    scene = roomScene(options.lights ?? 'ambient', options.transparentSlab ?? false, options.textured ?? false, options.neighbour, options);
    camera = makeCamera(options.camera, width / height);
    const define = (name: string) => ({ ...invert, fragmentShader: invert.fragmentShader.replace('INPUT', name) });
    if ((options.composer ?? defaultComposer) === 'three') {
      const c = new EffectComposer(renderer);
      c.setPixelRatio(1);
      c.setSize(width, height);
      const p = new AlchemyAOPass(scene, camera, width, height);
      if (options.renderPassFirst) c.addPass(new RenderPass(scene, camera));
      c.addPass(p);
      if (options.invertAfter) c.addPass(new ShaderPass(define('tDiffuse')));
      composer = c;
      pass = p;
    } else {
      const pp = await import('postprocessing');
      const { AlchemyAOPostPass } = await import('alchemy-ao/three/postprocessing');
      const c = new pp.EffectComposer(renderer, { frameBufferType: THREE.HalfFloatType });
      const p = new AlchemyAOPostPass(scene, camera, width, height);
      if (options.renderPassFirst) c.addPass(new pp.RenderPass(scene, camera));
      c.addPass(p);
      if (options.invertAfter) c.addPass(new pp.ShaderPass(new THREE.ShaderMaterial(define('inputBuffer')), 'inputBuffer'));
      c.setSize(width, height, false);
      composer = c;
      pass = p;
    }
    Object.assign(pass.configuration, options.configuration ?? {});
  },
  /** Sets configuration entries; returns the error message of the first refused one. */
  configure(patch: Record<string, unknown>): string | null {
    try {
      Object.assign(pass!.configuration, patch);
      return null;
    } catch (error) {
      return String((error as Error).message);
    }
  },
  frame() {
    composer!.render();
  },
  /** three's own render of the scene to the canvas (cleared first), and a checksum of every pixel. */
  plain(): number {
    renderer!.setRenderTarget(null);
    // Cleared first: pmndrs' composer turns the renderer's autoClear off for good.
    renderer!.clear();
    renderer!.render(scene, camera);
    return api.checksum();
  },
  checksum(): number {
    const gl = renderer!.getContext();
    const pixels = new Uint8Array(canvas.width * canvas.height * 4);
    gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let hash = 0;
    for (let i = 0; i < pixels.length; i++) hash = (hash * 31 + pixels[i]!) >>> 0;
    return hash;
  },
  /** The red channel (0..1) averaged over 3 x 3 pixels at a probe of the room. */
  read(probe: string): number {
    const point = new THREE.Vector3(...(ROOM.probes[probe] as [number, number, number])).project(camera);
    const x = Math.floor((point.x * 0.5 + 0.5) * canvas.width);
    const y = Math.floor((point.y * 0.5 + 0.5) * canvas.height);
    const gl = renderer!.getContext();
    const pixel = new Uint8Array(4 * 9);
    gl.readPixels(x - 1, y - 1, 3, 3, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    let sum = 0;
    for (let i = 0; i < 9; i++) sum += pixel[i * 4]!;
    return sum / 9 / 255;
  },
  /** Every probe, after one frame with `patch` applied. */
  probes(patch: Record<string, unknown> = {}): Record<string, number> {
    Object.assign(pass!.configuration, patch);
    api.frame();
    return { corner: api.read('corner'), openFloor: api.read('openFloor') };
  },
  glError: () => renderer!.getContext().getError(),
  /** Adds what three renders though an app left it careless: a mesh whose userData is null, one whose material list holds a null; then a frame in multiply and in indirect mode. Answers the error, if any. */
  careless(): string {
    const box = new THREE.BoxGeometry(0.3, 0.3, 0.3);
    const a = new THREE.Mesh(box, new THREE.MeshStandardMaterial());
    (a as unknown as { userData: unknown }).userData = null;
    a.position.set(0.5, 0.15, 0.5);
    const grouped = box.clone();
    grouped.clearGroups();
    grouped.addGroup(0, 18, 0);
    grouped.addGroup(18, Infinity, 1);
    const b = new THREE.Mesh(grouped, [new THREE.MeshStandardMaterial(), null as unknown as THREE.Material]);
    b.position.set(-0.5, 0.15, 0.5);
    scene.add(a, b);
    try {
      for (const mode of ['multiply', 'indirect']) {
        Object.assign(pass!.configuration, { mode });
        api.frame();
      }
      return 'no error';
    } catch (error) {
      return String(error);
    } finally {
      Object.assign(pass!.configuration, { mode: 'multiply' });
      scene.remove(a, b);
    }
  },
  /**
   * The frames the ray tracer's history counts after `frames` frames with temporal (read from the
   * AO-only mode inside the pass: the g channel of its history), in a still view, or with a small
   * mesh moving far out of view (which changes no pixel, but is motion the pass must assume).
   */
  countedFrames(moving: boolean, frames: number): number {
    const mover = new THREE.Mesh(new THREE.BoxGeometry(0.01, 0.01, 0.01), new THREE.MeshBasicMaterial());
    mover.position.set(0, -1000, 0);
    if (moving) scene.add(mover);
    try {
      Object.assign(pass!.configuration, { technique: 'raytraced', rays: 1, temporal: true, temporalBlend: 0.1, displayMode: 'ao' });
      (pass as unknown as { resetHistory(): void }).resetHistory();
      for (let i = 0; i < frames; i++) {
        mover.position.x += 0.01;
        api.frame();
      }
      const inner = (pass as unknown as { work: { ao: { ao: { readObscurance(): Float32Array } } } }).work.ao.ao;
      const data = inner.readObscurance();
      let most = 0;
      for (let i = 1; i < data.length; i += 4) most = Math.max(most, data[i]!);
      return most;
    } finally {
      scene.remove(mover);
      mover.geometry.dispose();
      mover.material.dispose();
      Object.assign(pass!.configuration, { technique: 'gtao', temporal: false, displayMode: 'combined' });
    }
  },
  /** Hands the pass the BVH of the room's meshes, as an app does for 'raytraced' (`drop`: takes it away). */
  async rayTrace(drop = false) {
    if (drop) return pass!.setRayScene(undefined);
    const { objectGeometry, packBvh, rayTracing } = await import('alchemy-ao/raytraced');
    scene.updateMatrixWorld();
    pass!.setRayScene(rayTracing(packBvh(objectGeometry(scene))));
  },
  /**
   * Runs a snippet as an app's setup code, with THREE, N8AOPass, AlchemyAOPass, scene, camera, an
   * empty three EffectComposer, width and height in scope; it must leave a pass in `n8aopass`.
   * Renders a frame and answers the error, if any, and the pass's configuration.
   */
  async runSnippet(code: string) {
    const { N8AOPass } = await import('n8ao');
    const c = new EffectComposer(renderer!);
    c.setPixelRatio(1);
    c.setSize(canvas.width, canvas.height);
    try {
      const made = new Function('THREE', 'N8AOPass', 'AlchemyAOPass', 'scene', 'camera', 'composer', 'width', 'height', `${code}\nreturn n8aopass;`)(THREE, N8AOPass, AlchemyAOPass, scene, camera, c, canvas.width, canvas.height) as { configuration: Record<string, unknown>; dispose(): void };
      c.render();
      const configuration = JSON.parse(JSON.stringify(made.configuration)) as Record<string, unknown>;
      made.dispose();
      return { configuration, glError: renderer!.getContext().getError() };
    } catch (error) {
      return { error: String((error as Error).message) };
    } finally {
      c.dispose();
    }
  },
  setDisplayMode: (mode: string) => (pass as unknown as { setDisplayMode(m: string): void }).setDisplayMode(mode),
  /** The console warnings since the last call. */
  warnings: () => warnings.splice(0),
  /** Whether the scene carries an onBeforeRender of its own (the app's, or something left behind). */
  sceneHooked: () => Object.prototype.hasOwnProperty.call(scene, 'onBeforeRender'),
  /** Loses the context and restores it (WEBGL_lose_context); resolves once three has restored it. */
  async loseAndRestoreContext() {
    const gl = renderer!.getContext();
    const extension = gl.getExtension('WEBGL_lose_context')!;
    const restored = new Promise<void>((resolve) => canvas.addEventListener('webglcontextrestored', () => setTimeout(resolve, 0), { once: true }));
    // Resolved a task after the event, once every listener (three's preventDefault among them)
    // has run: a restore asked for during the dispatch is ignored.
    const lost = new Promise<void>((resolve) => canvas.addEventListener('webglcontextlost', () => setTimeout(resolve, 0), { once: true }));
    extension.loseContext();
    await lost;
    // A frame while lost draws nothing and throws nothing.
    composer!.render();
    extension.restoreContext();
    await restored;
  },
  /**
   * Disposes everything after a restored context and clears GL's error flag: three deletes each
   * render target and geometry made before the loss twice, once through the listener of the
   * renderer state it had before the restore, whose objects went with the lost context, and GL
   * answers those deletes with INVALID_OPERATION. That is three's, and must not land on the next test.
   */
  disposeAfterRestore() {
    const gl = renderer!.getContext();
    api.dispose();
    while (gl.getError() !== gl.NO_ERROR);
  },
  capabilities: () => ({ logarithmicDepthBuffer: renderer!.capabilities.logarithmicDepthBuffer, reversedDepthBuffer: (renderer!.capabilities as { reversedDepthBuffer?: boolean }).reversedDepthBuffer === true }),
  current: (name: string) => (pass!.configuration as unknown as Record<string, unknown>)[name],
  resize(width: number, height: number) {
    canvas.width = width;
    canvas.height = height;
    renderer!.setSize(width, height, false);
    composer!.setSize(width, height);
    if ((camera as THREE.PerspectiveCamera).isPerspectiveCamera) {
      (camera as THREE.PerspectiveCamera).aspect = width / height;
      (camera as THREE.PerspectiveCamera).updateProjectionMatrix();
    }
  },
  live: () => (window as unknown as { __glLive?: () => Record<string, number> }).__glLive?.() ?? {},
  disposePass() {
    pass?.dispose();
    composer?.dispose();
    pass = undefined;
    composer = undefined;
  },
  /**
   * Indirect mode through an app's lifecycle, each frame compared with the first frame of a fresh
   * pass: the mode switched back and forth, the pass disposed and made again, a second pass over
   * the same scene, the material replaced and given needsUpdate. Answers the largest channel
   * difference (0-255) of each frame, the GL error, and the live GL objects at the start (after one
   * switch, so every program a switch needs exists) and after the switches and re-creations.
   */
  async indirectLifecycle() {
    const gl = renderer!.getContext();
    const pixels = () => {
      const p = new Uint8Array(canvas.width * canvas.height * 4);
      gl.readPixels(0, 0, canvas.width, canvas.height, gl.RGBA, gl.UNSIGNED_BYTE, p);
      return p;
    };
    const maxDiff = (a: Uint8Array, b: Uint8Array) => {
      let m = 0;
      for (let i = 0; i < a.length; i++) m = Math.max(m, Math.abs(a[i]! - b[i]!));
      return m;
    };
    const indirect = () => {
      pass!.configuration.mode = 'indirect';
      composer!.render();
      return pixels();
    };
    const multiply = () => {
      pass!.configuration.mode = 'multiply';
      composer!.render();
    };
    const fresh = indirect();
    multiply();
    indirect();
    const baseline = api.live();
    const diffs = { toggle: [] as number[], recreate: [] as number[], twoPasses: [] as number[], replaced: 0, needsUpdate: 0 };
    for (let i = 0; i < 5; i++) {
      multiply();
      diffs.toggle.push(maxDiff(indirect(), fresh));
    }
    for (let i = 0; i < 5; i++) {
      await api.replacePass();
      diffs.recreate.push(maxDiff(indirect(), fresh));
    }
    // The last pass as the baseline's was: one switch made (three builds what a mode draws lazily).
    multiply();
    indirect();
    const afterCycles = api.live();
    // A second composer and pass over the same scene, drawn in turn with the first.
    const first = { composer: composer!, pass: pass! };
    await api.replacePass(true);
    const second = { composer: composer!, pass: pass! };
    for (let i = 0; i < 3; i++) {
      for (const which of [first, second]) {
        composer = which.composer;
        pass = which.pass;
        diffs.twoPasses.push(maxDiff(indirect(), fresh));
      }
    }
    second.pass.dispose();
    second.composer.dispose();
    composer = first.composer;
    pass = first.pass;
    // The app replaces a material, and marks one for recompiling.
    const mesh = scene.children.find((o) => (o as THREE.Mesh).isMesh) as THREE.Mesh;
    const old = mesh.material as THREE.Material;
    mesh.material = old.clone();
    materials.push(mesh.material as THREE.Material);
    old.dispose();
    diffs.replaced = maxDiff(indirect(), fresh);
    (mesh.material as THREE.Material).needsUpdate = true;
    diffs.needsUpdate = maxDiff(indirect(), fresh);
    return { diffs, glError: gl.getError(), baseline, after: afterCycles };
  },
  /** Disposes the pass and puts a new one where it was (a GUI toggle, a remount, a hot reload); with `beside`, keeps it and makes a second composer with a second pass instead. */
  async replacePass(beside = false) {
    const width = canvas.width;
    const height = canvas.height;
    if (!beside) pass!.dispose();
    if (defaultComposer === 'three') {
      const c = beside ? new EffectComposer(renderer!) : (composer as EffectComposer);
      if (beside) {
        c.setPixelRatio(1);
        c.setSize(width, height);
      } else c.removePass(pass as unknown as AlchemyAOPass);
      const p = new AlchemyAOPass(scene, camera, width, height);
      c.insertPass(p, 0);
      composer = c;
      pass = p;
    } else {
      const pp = await import('postprocessing');
      const { AlchemyAOPostPass } = await import('alchemy-ao/three/postprocessing');
      const c = beside ? new pp.EffectComposer(renderer!, { frameBufferType: THREE.HalfFloatType }) : (composer as unknown as InstanceType<typeof pp.EffectComposer>);
      if (!beside) c.removePass(pass as unknown as InstanceType<typeof pp.Pass>);
      const p = new AlchemyAOPostPass(scene, camera, width, height);
      c.addPass(p, 0);
      c.setSize(width, height, false);
      composer = c;
      pass = p;
    }
  },
  /** The scene's materials, released (and so their programs). */
  disposeMaterials() {
    for (const m of materials.splice(0)) m.dispose();
  },
  dispose() {
    api.disposePass();
    api.disposeMaterials();
    // The next setup's renderer shares this canvas's context and assumes GL's default state.
    renderer?.resetState();
    renderer?.dispose();
    renderer = undefined;
  },
};

Object.assign(window, { threePass: api, threePassReady: true });
