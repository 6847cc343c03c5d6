/**
 * The peers a user would pick instead of alchemy-ao, on the same geometry and camera as
 * bench/main.ts: three.js GTAOPass, SAOPass and SSAOPass, and N8AO, each in three's
 * EffectComposer after a RenderPass, at their own defaults; and alchemy-ao's own three.js pass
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
import { AlchemyAOPass } from 'alchemy-ao/three';
import { buildRoom, createGpuTimer, orbitCamera, orbitEye, ROOM } from 'alchemy-ao';
import { canvasToPngBase64 } from '../harness/in-page/encode.js';
import { settleTimer } from '../harness/in-page/timing.js';
import { PEERS, type Peer } from './peer-names.js';


const canvas = document.getElementById('canvas') as HTMLCanvasElement;
let renderer: THREE.WebGLRenderer | undefined;
let composer: EffectComposer | undefined;
let aoOnly: (() => void) | undefined;

function roomScene(): THREE.Scene {
  const room = buildRoom();
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(room.positions, 3));
  geometry.setAttribute('normal', new THREE.BufferAttribute(room.normals, 3));
  geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(room.groups.flatMap((g) => Array.from(g.indices))), 1));
  const scene = new THREE.Scene();
  scene.add(new THREE.Mesh(geometry, new THREE.MeshLambertMaterial({ color: 0xcccccc, side: THREE.DoubleSide })));
  scene.add(new THREE.AmbientLight(0xffffff, 0.6), new THREE.DirectionalLight(0xffffff, 0.8));
  return scene;
}

const api = {
  peers: () => [...PEERS],
  setup(width: number, height: number, peer: Peer) {
    composer?.dispose();
    renderer?.dispose();
    canvas.width = width;
    canvas.height = height;
    renderer = new THREE.WebGLRenderer({ canvas, antialias: false });
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    const scene = roomScene();
    // The same camera as alchemy-ao's bench: the room's default orbit, its near and far.
    const ours = orbitCamera(ROOM.orbit, width / height, 10);
    const camera = new THREE.PerspectiveCamera(ROOM.orbit.fovY, width / height, ours.near, ours.far);
    camera.position.fromArray(orbitEye(ROOM.orbit) as unknown as number[]);
    camera.lookAt(...ROOM.orbit.target);
    composer = new EffectComposer(renderer);
    composer.setPixelRatio(1);
    composer.setSize(width, height);
    // N8AOPass renders the scene itself ("N8AOPass replaces RenderPass", its README), and so does
    // AlchemyAOPass; the others post-process a RenderPass's frame.
    const rendersScene = peer.startsWith('N8AO') || peer.startsWith('alchemy-ao');
    if (!rendersScene) composer.addPass(new RenderPass(scene, camera));
    aoOnly = undefined;
    if (peer === 'three GTAOPass') {
      const pass = new GTAOPass(scene, camera, width, height);
      composer.addPass(pass);
      aoOnly = () => (pass.output = GTAOPass.OUTPUT.Denoise);
    } else if (peer === 'three SAOPass') {
      const pass = new SAOPass(scene, camera, new THREE.Vector2(width, height));
      composer.addPass(pass);
      aoOnly = () => (pass.params.output = SAOPass.OUTPUT.SAO);
    } else if (peer === 'three SSAOPass') {
      const pass = new SSAOPass(scene, camera, width, height);
      composer.addPass(pass);
      aoOnly = () => (pass.output = SSAOPass.OUTPUT.Blur);
    } else if (peer.startsWith('N8AO')) {
      const pass = new N8AOPass(scene, camera, width, height);
      if (peer === 'N8AO 8 samples') {
        pass.configuration.aoSamples = 8;
        pass.configuration.denoiseSamples = 4;
      }
      composer.addPass(pass);
      aoOnly = () => (pass.configuration.renderMode = 1);
    } else if (peer.startsWith('alchemy-ao')) {
      const pass = new AlchemyAOPass(scene, camera, width, height);
      pass.configuration.mode = peer.endsWith('indirect') ? 'indirect' : 'multiply';
      composer.addPass(pass);
      aoOnly = () => (pass.configuration.displayMode = 'ao');
    }
    composer.addPass(new OutputPass());
  },
  async run(frames: number, warmup: number) {
    const gl = renderer!.getContext() as WebGL2RenderingContext;
    const timer = createGpuTimer(gl);
    /** Every timed frame's GPU ms, once the GPU has answered them all. */
    const drain = async () => (await settleTimer(timer)).map((f) => f.get('frame')!);
    const pixel = new Uint8Array(4);
    const draw = () => {
      timer.begin('frame');
      composer!.render();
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
    composer!.render();
    return canvasToPngBase64(canvas);
  },
};

Object.assign(window, { alchemyPeers: api, alchemyPeersReady: true });
