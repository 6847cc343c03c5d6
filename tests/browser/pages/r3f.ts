/**
 * The page tests/browser/r3f.test.ts drives: the built-in room in a react-three-fiber root, with
 * @react-three/postprocessing's EffectComposer and alchemy-ao's <AlchemyAO /> in it, rendered a
 * frame at a time (frameloop 'never', advance()). window.r3f is its API: mount with props,
 * re-render with other props, unmount, read pixels.
 */
import * as THREE from 'three';
import { createElement } from 'react';
import { advance, createRoot, extend, type ReconcilerRoot } from '@react-three/fiber';
import { EffectComposer } from '@react-three/postprocessing';
import { buildRoom, orbitEye, ROOM } from 'alchemy-ao/scene';
import { toBufferGeometry } from 'alchemy-ao/three';
import { AlchemyAO, type AlchemyAOProps } from 'alchemy-ao/three/react';

// The intrinsic elements the tree uses (react-three-fiber registers none by itself).
extend({ Group: THREE.Group });

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const size = { width: 256, height: 256, top: 0, left: 0 };

const camera = new THREE.PerspectiveCamera(ROOM.orbit.fovY, 1, 0.5, 40);
camera.position.fromArray(orbitEye(ROOM.orbit) as unknown as number[]);
camera.lookAt(...ROOM.orbit.target);
camera.updateMatrixWorld();
(camera as THREE.PerspectiveCamera & { manual?: boolean }).manual = true;

const room = new THREE.Group();
room.add(new THREE.Mesh(toBufferGeometry(buildRoom()), new THREE.MeshLambertMaterial({ color: new THREE.Color().setScalar(0.5), side: THREE.DoubleSide })));
room.add(new THREE.AmbientLight(0xffffff, Math.PI));

let root: ReconcilerRoot<HTMLCanvasElement> | undefined;
let time = 0;
let gl: THREE.WebGLRenderer | undefined;

/** The tree: the room, and the composer with <AlchemyAO {...props} /> when props are given. */
const tree = (props: AlchemyAOProps | null) =>
  createElement(
    'group',
    null,
    createElement('primitive', { object: room }),
    // The composer stays mounted either way: only <AlchemyAO /> comes and goes, as in an app that toggles it.
    createElement(EffectComposer, { multisampling: 0, children: props ? createElement(AlchemyAO, props) : [] }),
  );

/** The room's BVH, as an app hands <AlchemyAO rayScene /> (made once). */
let rays: AlchemyAOProps['rayScene'];

const api = {
  /** Props with the room's ray scene (built on first use) added. */
  async traced(props: AlchemyAOProps): Promise<AlchemyAOProps> {
    if (!rays) {
      const { objectGeometry, packBvh, rayTracing } = await import('alchemy-ao/raytraced');
      room.updateMatrixWorld();
      rays = rayTracing(packBvh(objectGeometry(room)));
    }
    return { ...props, rayScene: rays };
  },
  async start() {
    root = createRoot(canvas);
    await root.configure({
      gl: { preserveDrawingBuffer: true, antialias: false },
      camera,
      size,
      dpr: 1,
      frameloop: 'never',
      linear: true,
      flat: true,
      onCreated: (state) => {
        gl = state.gl;
      },
    });
  },
  /** Renders the tree with `props` (null: without <AlchemyAO />), then `frames` frames. */
  async show(props: AlchemyAOProps | null, frames = 3) {
    root!.render(tree(props));
    // React commits in tasks, and the composer collects its passes in a second commit: a task
    // before each frame lets every commit land.
    for (let i = 0; i < frames; i++) {
      await new Promise((resolve) => setTimeout(resolve, 0));
      advance((time += 16));
    }
  },
  pixels(): number[] {
    const context = gl!.getContext();
    const out = new Uint8Array(size.width * size.height * 4);
    context.readPixels(0, 0, size.width, size.height, context.RGBA, context.UNSIGNED_BYTE, out);
    return Array.from(out);
  },
  read(probe: string): number {
    const point = new THREE.Vector3(...(ROOM.probes[probe] as [number, number, number])).project(camera);
    const x = Math.floor((point.x * 0.5 + 0.5) * size.width);
    const y = Math.floor((point.y * 0.5 + 0.5) * size.height);
    const context = gl!.getContext();
    const pixel = new Uint8Array(4);
    context.readPixels(x, y, 1, 1, context.RGBA, context.UNSIGNED_BYTE, pixel);
    return pixel[0]! / 255;
  },
  glError: () => gl!.getContext().getError(),
  /** Releases the room's material (three keeps a compiled program per material until then); it compiles again at the next frame. */
  releaseMaterials() {
    room.traverse((o) => (o as THREE.Mesh).isMesh && ((o as THREE.Mesh).material as THREE.Material).dispose());
  },
  live: () => (window as unknown as { __glLive?: () => Record<string, number> }).__glLive?.() ?? {},
};

Object.assign(window, { r3f: api, r3fReady: true });
