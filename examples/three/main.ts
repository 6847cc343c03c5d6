// alchemy-ao in a three.js app: AlchemyAOPass in place of the RenderPass, then three's
// OutputPass. The select switches between AO multiplied over the frame (what a post-process AO
// does) and AO on indirect light only (three's lit materials take it as their ambient-occlusion
// term: the sunlit floor keeps its sunlight). Query: ?mode=indirect, ?display=ao|off|split,
// ?ortho (an orthographic camera), ?test (256 x 256), ?size=WxH.
import * as THREE from 'three';
import { EffectComposer } from 'three/addons/postprocessing/EffectComposer.js';
import { OutputPass } from 'three/addons/postprocessing/OutputPass.js';
import { buildRoom, orbitEye, ROOM } from 'alchemy-ao/scene';
import { AlchemyAOPass, DISPLAY_MODES, MODES, toBufferGeometry, type DisplayMode, type Mode } from 'alchemy-ao/three';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const query = new URLSearchParams(location.search);
// ?test: the size the browser tests render at (SwiftShader draws on the CPU); ?size=WxH any other.
const size = query.has('test') ? [256, 256] : /^(\d+)x(\d+)$/.exec(query.get('size') ?? '')?.slice(1).map(Number);
if (size) [canvas.width, canvas.height] = size as [number, number];
const { width, height } = canvas;
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
renderer.setPixelRatio(1);
renderer.setSize(width, height, false);
renderer.shadowMap.enabled = true;

// The built-in room as three geometry, in a lit material, with a sky and a sun that casts shadows.
const room = buildRoom();
const geometry = toBufferGeometry(room);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0x20242c);
const mesh = new THREE.Mesh(geometry, new THREE.MeshStandardMaterial({ color: 0xd8d4cc, roughness: 0.9, side: THREE.DoubleSide }));
mesh.castShadow = mesh.receiveShadow = true;
scene.add(mesh);
scene.add(new THREE.HemisphereLight(0xcfe0ff, 0x806850, 1.6));
const sun = new THREE.DirectionalLight(0xfff2dd, 2.2);
sun.position.set(6, 10, 5);
sun.castShadow = true;
sun.shadow.mapSize.set(1024, 1024);
sun.shadow.bias = -0.0005;
sun.shadow.normalBias = 0.03;
Object.assign(sun.shadow.camera, { left: -8, right: 8, top: 8, bottom: -8, near: 1, far: 30 });
scene.add(sun);

const camera = query.has('ortho') ? new THREE.OrthographicCamera(-8 * (width / height), 8 * (width / height), 8, -8, 0.5, 40) : new THREE.PerspectiveCamera(ROOM.orbit.fovY, width / height, 0.5, 40);
camera.position.fromArray(orbitEye(ROOM.orbit) as unknown as number[]);
camera.lookAt(...ROOM.orbit.target);
camera.updateMatrixWorld();

const composer = new EffectComposer(renderer);
composer.setPixelRatio(1);
composer.setSize(width, height);
const pass = new AlchemyAOPass(scene, camera, width, height);
pass.configuration.mode = (query.get('mode') as Mode) ?? 'multiply';
pass.configuration.displayMode = (query.get('display') as DisplayMode) ?? 'combined';
composer.addPass(pass);
composer.addPass(new OutputPass());

// The switch: a select per setting, from the pass's own lists.
function select<T extends string>(label: string, options: readonly T[], value: T, onChange: (value: T) => void) {
  const element = document.createElement('select');
  element.setAttribute('aria-label', label);
  for (const option of options) element.add(new Option(`${label}: ${option}`, option, false, option === value));
  element.addEventListener('change', () => {
    onChange(element.value as T);
    frame();
  });
  document.getElementById('controls')!.append(element);
}
select('AO on', MODES, pass.configuration.mode, (mode) => (pass.configuration.mode = mode));
select('show', DISPLAY_MODES, pass.configuration.displayMode, (display) => (pass.configuration.displayMode = display));

function frame() {
  composer.render();
}

/** Window pixel of a world point, for the test that checks this example. */
function project(point: [number, number, number]): [number, number] {
  const p = new THREE.Vector3(...point).project(camera);
  return [(p.x * 0.5 + 0.5) * width, (p.y * 0.5 + 0.5) * height];
}

frame();
Object.assign(window, { example: { project, frame, pass, probes: ROOM.probes, glError: renderer.getContext().getError(), dispose: () => pass.dispose() } });
