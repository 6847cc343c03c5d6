/**
 * The peers a user would pick instead of alchemy-ao, on the same geometry and camera as
 * bench/main.ts: three.js GTAOPass, SAOPass and SSAOPass, and N8AO, each in three's
 * EffectComposer after a RenderPass, and pmndrs postprocessing's SSAOEffect in its own composer
 * (after its RenderPass and NormalPass), at their own defaults; and alchemy-ao's own three.js pass
 * (alchemy-ao/three) in both its modes, in the same composer on the same three scene. Timed as whole frames (GPU timer
 * query around composer.render, and readPixels-synced wall time), because their passes are not
 * ours to split. window.alchemyPeers is what bench/run.ts calls.
 */
import * as THREE from 'three';
import { EffectComposer } from 'three/examples/jsm/postprocessing/EffectComposer.js';
import { RenderPass } from 'three/examples/jsm/postprocessing/RenderPass.js';
import { GTAOPass } from 'three/examples/jsm/postprocessing/GTAOPass.js';
import { SAOPass } from 'three/examples/jsm/postprocessing/SAOPass.js';
import { SSAOPass } from 'three/examples/jsm/postprocessing/SSAOPass.js';
import { OutputPass } from 'three/examples/jsm/postprocessing/OutputPass.js';
import { N8AOPass } from 'n8ao';
import { BlendFunction, EffectComposer as PmndrsComposer, EffectPass, NormalPass, RenderPass as PmndrsRenderPass, SSAOEffect } from 'postprocessing';
import { AlchemyAOPass, toBufferGeometry } from 'alchemy-ao/three';
import { createGpuTimer } from 'alchemy-ao';
import { objectGeometry, packBvh, rayTracing, type PackedBvh } from 'alchemy-ao/raytraced';
import { buildRoom, orbitCamera, orbitEye, ROOM } from 'alchemy-ao/scene';
import { canvasToPngBase64 } from '../harness/in-page/encode.js';
import { settleTimer } from '../harness/in-page/timing.js';
import { isOurs, OUR_THREE_ROWS, PEERS, type Peer } from '../harness/peer-names.js';


const canvas = document.getElementById('canvas') as HTMLCanvasElement;
let renderer: THREE.WebGLRenderer | undefined;
let composer: EffectComposer | undefined;
/** pmndrs postprocessing's composer, for its SSAOEffect (which runs in no other). */
let pmndrs: PmndrsComposer | undefined;
/** One frame through whichever composer the peer runs in. */
const renderFrame = () => (pmndrs ? pmndrs.render() : composer!.render());
let aoOnly: (() => void) | undefined;
/** Applies a peer's own settings (the study's tuning) to the pass in the composer. */
let configure: ((settings: Record<string, number>) => void) | undefined;

/** Each scene's packed BVH, built once, when our pass first draws 'raytraced' (the other rows never build one). */
const bvhOf = new WeakMap<THREE.Scene, PackedBvh>();
const rayTracingOf = (scene: THREE.Scene) => (gl: WebGL2RenderingContext) => {
  if (!bvhOf.has(scene)) {
    scene.updateMatrixWorld(true);
    bvhOf.set(scene, packBvh(objectGeometry(scene)));
  }
  return rayTracing(bvhOf.get(scene)!)(gl);
};

function sceneOf(mesh: Parameters<typeof toBufferGeometry>[0]): THREE.Scene {
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(toBufferGeometry(mesh), new THREE.MeshLambertMaterial({ color: 0xcccccc, side: THREE.DoubleSide })));
  scene.add(new THREE.AmbientLight(0xffffff, 0.6), new THREE.DirectionalLight(0xffffff, 0.8));
  return scene;
}

/** The renderer and the peer's composer for `scene` seen by `camera`. */
function build(width: number, height: number, peer: Peer, scene: THREE.Scene, camera: THREE.PerspectiveCamera) {
  composer?.dispose();
  pmndrs?.dispose();
  pmndrs = undefined;
  renderer?.dispose();
  canvas.width = width;
  canvas.height = height;
  renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
  renderer.setPixelRatio(1);
  renderer.setSize(width, height, false);
  composer = new EffectComposer(renderer);
  composer.setPixelRatio(1);
  composer.setSize(width, height);
  // N8AOPass renders the scene itself ("N8AOPass replaces RenderPass", its README), and so does
  // AlchemyAOPass; the others post-process a RenderPass's frame.
  const rendersScene = peer.startsWith('N8AO') || isOurs(peer) || peer === 'pmndrs SSAOEffect';
  if (!rendersScene) composer.addPass(new RenderPass(scene, camera));
  aoOnly = undefined;
  configure = undefined;
  if (peer === 'pmndrs SSAOEffect') {
    // Its own composer, as its documentation sets it up: the scene, its normals, the effect
    // (which multiplies the frame by its AO); the last pass encodes the output as three's
    // OutputPass does for the others.
    pmndrs = new PmndrsComposer(renderer);
    pmndrs.setSize(width, height, false);
    pmndrs.addPass(new PmndrsRenderPass(scene, camera));
    const normals = new NormalPass(scene, camera);
    pmndrs.addPass(normals);
    const ssao = new SSAOEffect(camera, normals.texture);
    pmndrs.addPass(new EffectPass(camera, ssao));
    // AO alone: the effect's output replaces the frame, and the frame's luminance (which by
    // default lightens the AO on bright surfaces) plays no part.
    aoOnly = () => {
      ssao.blendMode.blendFunction = BlendFunction.SET;
      // (Its type declaration says boolean; the setter takes the uniform's number.)
      (ssao as unknown as { luminanceInfluence: number }).luminanceInfluence = 0;
    };
    configure = (settings) => {
      const { worldProximityThreshold, worldProximityFalloff, bias, fade, ...rest } = settings;
      Object.assign(ssao, rest);
      if (worldProximityThreshold !== undefined) ssao.ssaoMaterial.worldProximityThreshold = worldProximityThreshold;
      if (worldProximityFalloff !== undefined) ssao.ssaoMaterial.worldProximityFalloff = worldProximityFalloff;
      if (bias !== undefined) ssao.ssaoMaterial.bias = bias;
      if (fade !== undefined) ssao.ssaoMaterial.fade = fade;
    };
    return;
  }
  if (peer === 'three GTAOPass') {
    const pass = new GTAOPass(scene, camera, width, height);
    composer.addPass(pass);
    aoOnly = () => (pass.output = GTAOPass.OUTPUT.Denoise);
    configure = (settings) => pass.updateGtaoMaterial(settings);
  } else if (peer === 'three SAOPass') {
    const pass = new SAOPass(scene, camera, new THREE.Vector2(width, height));
    composer.addPass(pass);
    aoOnly = () => (pass.params.output = SAOPass.OUTPUT.SAO);
    configure = (settings) => Object.assign(pass.params, settings);
  } else if (peer === 'three SSAOPass') {
    const pass = new SSAOPass(scene, camera, width, height);
    composer.addPass(pass);
    aoOnly = () => (pass.output = SSAOPass.OUTPUT.Blur);
    configure = (settings) => Object.assign(pass, settings);
  } else if (peer.startsWith('N8AO')) {
    const pass = new N8AOPass(scene, camera, width, height);
    // OutputPass encodes the frame after it: N8AO's own gamma correction would encode it twice
    // (its README: turn it off when a later pass corrects), and its AO would read too light.
    pass.configuration.gammaCorrection = false;
    if (peer === 'N8AO 8 samples') {
      pass.configuration.aoSamples = 8;
      pass.configuration.denoiseSamples = 4;
    }
    composer.addPass(pass);
    aoOnly = () => (pass.configuration.renderMode = 1);
    configure = (settings) => Object.assign(pass.configuration, settings);
  } else if (isOurs(peer)) {
    const pass = new AlchemyAOPass(scene, camera, width, height);
    pass.setRayScene(rayTracingOf(scene));
    Object.assign(pass.configuration, OUR_THREE_ROWS[peer]);
    composer.addPass(pass);
    aoOnly = () => (pass.configuration.displayMode = 'ao');
    configure = (settings) => Object.assign(pass.configuration, settings);
  }
  composer.addPass(new OutputPass());
}

const fromBase64 = <T>(text: string, Type: new (buffer: ArrayBuffer) => T): T => new Type(Uint8Array.from(atob(text), (c) => c.charCodeAt(0)).buffer);
let viewScene: THREE.Scene | undefined;

const api = {
  peers: () => [...PEERS],
  /** The bench: the built-in room from its default orbit. */
  setup(width: number, height: number, peer: Peer) {
    const scene = sceneOf(buildRoom());
    // The same camera as alchemy-ao's bench: the room's default orbit, its near and far.
    const ours = orbitCamera(ROOM.orbit, width / height, 10);
    const camera = new THREE.PerspectiveCamera(ROOM.orbit.fovY, width / height, ours.near, ours.far);
    camera.position.fromArray(orbitEye(ROOM.orbit) as unknown as number[]);
    camera.lookAt(...ROOM.orbit.target);
    build(width, height, peer, scene, camera);
  },
  /** The study: a mesh (little-endian base64 arrays), kept for every view of it that follows. */
  loadMesh(positions: string, normals: string, indices: string) {
    viewScene = sceneOf({ positions: fromBase64(positions, Float32Array), normals: fromBase64(normals, Float32Array), groups: [{ material: 0, indices: fromBase64(indices, Uint32Array) }] });
  },
  /**
   * The study: the loaded mesh seen exactly as the study's view sees it (its view and projection
   * matrices, column-major; near, far, field of view and aspect read back from the projection,
   * which three's peers read), through `peer`, showing its AO alone.
   */
  setupView(width: number, height: number, peer: Peer, view: number[], projection: number[]) {
    const p = projection;
    const near = p[14]! / (p[10]! - 1);
    const far = p[14]! / (p[10]! + 1);
    const camera = new THREE.PerspectiveCamera((2 * Math.atan(1 / p[5]!) * 180) / Math.PI, p[5]! / p[0]!, near, far);
    const world = new THREE.Matrix4().fromArray(view).invert();
    world.decompose(camera.position, camera.quaternion, camera.scale);
    camera.updateMatrixWorld(true);
    build(width, height, peer, viewScene!, camera);
    aoOnly?.();
  },
  /** The peer's AO-only image with `settings` (its own names), PNG base64. */
  async aoWith(settings: Record<string, number>) {
    configure?.(settings);
    renderFrame();
    return canvasToPngBase64(canvas);
  },
  async run(frames: number, warmup: number) {
    const gl = renderer!.getContext() as WebGL2RenderingContext;
    const timer = createGpuTimer(gl);
    /** Every timed frame's GPU ms, once the GPU has answered them all. */
    const drain = async () => (await settleTimer(timer)).map((f) => f.get('frame')!);
    const pixel = new Uint8Array(4);
    const draw = () => {
      timer.begin('frame');
      renderFrame();
      timer.end();
      timer.endFrame();
    };
    for (let i = 0; i < warmup; i++) draw();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    await drain(); // the warm-up frames' answers are not part of the result
    const wall: number[] = [];
    for (let i = 0; i < frames; i++) {
      const start = performance.now();
      draw();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      wall.push(performance.now() - start);
    }
    const gpu = await drain();
    timer.dispose();
    return { passes: gpu.length ? { frame: gpu } : {}, wall };
  },
  /** The peer's AO-only output, PNG base64 (the plain render: its frame). */
  async aoImage() {
    aoOnly?.();
    renderFrame();
    return canvasToPngBase64(canvas);
  },
};

Object.assign(window, { alchemyPeers: api, alchemyPeersReady: true });
