/**
 * The demo application: one WebGL2 context, one pipeline, the current scene and settings. The
 * interactive page (demo/main.ts) and the headless tests drive the same object, so every view
 * the demo can show can be rendered and checked headless.
 *
 * Bad input never loses the frame: a settings patch is validated before it replaces the current
 * one, a model replaces the current scene only once it has loaded, and a shader that fails to
 * build leaves the last good settings in place.
 */
import { mat4, vec4 } from 'gl-matrix';
import { assertNoGlError, describeContext } from '../src/gl/context.js';
import { ShaderError } from '../src/gl/program.js';
import { defaultParams, withParams, type Params } from '../src/params.js';
import { createPipeline, type Pipeline } from '../src/pipeline.js';
import { PLANE, ROOM, ROOM_FILES, buildPlane, type BuiltinScene } from '../src/scene/builtin.js';
import { orbitAround, orbitCamera, type Camera, type OrbitState } from '../src/scene/camera.js';
import { createGpuScene, type GpuScene } from '../src/scene/gpu.js';
import { loadObj, type LoadProgress } from '../src/scene/load.js';
import { FILES_ORIGIN, filesFetch, pickObj } from '../src/scene/files.js';
import { createGpuTimer, type GpuTimer } from '../src/gl/timer.js';
import { boundingSphere, type MeshData } from '../src/scene/mesh.js';

/** A scene as the app keeps it: CPU data (to rebuild after a context loss) and its GPU copy. */
interface SceneRecord {
  label: string;
  mesh: MeshData;
  images: Map<string, ImageBitmap>;
  gpu: GpuScene;
  radius: number;
  orbit: OrbitState;
  probes: BuiltinScene['probes'];
}

export interface AppEvents {
  message(kind: 'error' | 'warning' | 'info', text: string): void;
  progress?(progress: LoadProgress): void;
}

export interface App {
  readonly gl: WebGL2RenderingContext;
  readonly params: Params;
  readonly sceneLabel: string;
  orbit: OrbitState;
  readonly pipeline: Pipeline;
  /** Validates and applies a patch; throws (and changes nothing) when a value is invalid. */
  setParams(patch: Partial<Params>): void;
  /** Loads a built-in scene; on failure the current scene stays. */
  loadBuiltin(name: Params['scene']): Promise<void>;
  /** Loads an OBJ by URL; on failure the current scene stays and the error is reported. */
  loadUrl(url: string): Promise<boolean>;
  /** Loads an OBJ (with its MTL and textures) from picked or dropped files. */
  loadFiles(files: readonly File[]): Promise<boolean>;
  /** GPU time per pass of the latest measured frame (empty without timer queries). */
  readonly timer: GpuTimer;
  camera(): Camera;
  /** Renders one frame and returns its CPU time in ms. Throws on a GL error in `checked` mode. */
  render(): number;
  /** Window-space pixel (x right, y up, GL order) of a world-space point of the current scene. */
  project(point: readonly [number, number, number]): [number, number];
  probes(): BuiltinScene['probes'];
  readonly lost: boolean;
}

export const ROOM_URL = `./models/room/${ROOM_FILES.obj}`;


export async function createApp(canvas: HTMLCanvasElement, initial: Partial<Params>, initialOrbit: OrbitState | undefined, events: AppEvents, checked: boolean): Promise<App> {
  const context = canvas.getContext('webgl2', { antialias: false, alpha: false, preserveDrawingBuffer: false });
  if (!context) throw new Error('alchemy-ao demo: this browser has no WebGL2');
  const gl = context;
  let params = withParams(defaultParams(), initial);
  /** The last settings a frame rendered with: where a failed shader build falls back to. */
  let lastGood = params;
  let pipeline = createPipeline(gl, canvas.width, canvas.height);
  let timer = createGpuTimer(gl);
  let scene: SceneRecord | undefined;
  let orbit: OrbitState = ROOM.orbit;
  let lost = false;

  const upload = (mesh: MeshData, images: Map<string, ImageBitmap>) => createGpuScene(gl, mesh, images);

  const adopt = (record: Omit<SceneRecord, 'gpu'>) => {
    const gpu = upload(record.mesh, record.images);
    scene?.gpu.dispose();
    scene = { ...record, gpu };
    orbit = record.orbit;
    for (const warning of record.mesh.warnings) events.message('warning', warning);
  };

  const loadModel = async (url: string, builtin?: BuiltinScene, fetchFn?: typeof fetch): Promise<boolean> => {
    try {
      const { mesh, images } = await loadObj(url, { ...(events.progress ? { onProgress: events.progress } : {}), ...(fetchFn ? { fetch: fetchFn } : {}) });
      adopt({
        label: mesh.name,
        mesh,
        images,
        radius: boundingSphere(mesh.bounds).radius,
        orbit: builtin?.orbit ?? orbitAround(mesh.bounds),
        probes: builtin?.probes ?? {},
      });
      return true;
    } catch (error) {
      events.message('error', `${(error as Error).message}${scene ? ` (still showing ${scene.label})` : ''}`);
      return false;
    }
  };

  canvas.addEventListener('webglcontextlost', (event) => {
    // This page owns the context, so it asks for it back; rendering stops until then.
    event.preventDefault();
    lost = true;
    events.message('warning', 'WebGL context lost; waiting for it to come back');
  });
  canvas.addEventListener('webglcontextrestored', () => {
    // The same create path as start-up: new pipeline, the current scene uploaded again.
    pipeline = createPipeline(gl, canvas.width, canvas.height);
    timer = createGpuTimer(gl);
    if (scene) scene = { ...scene, gpu: upload(scene.mesh, scene.images) };
    lost = false;
    events.message('info', 'WebGL context restored');
  });

  const app: App = {
    gl,
    get params() {
      return params;
    },
    get sceneLabel() {
      return scene?.label ?? 'no scene';
    },
    get orbit() {
      return orbit;
    },
    set orbit(next) {
      orbit = next;
    },
    get pipeline() {
      return pipeline;
    },
    get lost() {
      return lost;
    },
    get timer() {
      return timer;
    },
    setParams(patch) {
      const next = withParams(params, patch);
      const sceneChanged = next.scene !== params.scene;
      params = next;
      if (sceneChanged) void app.loadBuiltin(next.scene);
    },
    async loadBuiltin(name) {
      if (name === 'room') {
        await loadModel(ROOM_URL, ROOM);
      } else {
        const mesh = buildPlane();
        adopt({ label: 'plane', mesh, images: new Map(), radius: boundingSphere(mesh.bounds).radius, orbit: PLANE.orbit, probes: PLANE.probes });
      }
    },
    loadUrl: (url) => loadModel(url),
    async loadFiles(files) {
      let obj: File;
      try {
        obj = pickObj(files);
      } catch (error) {
        events.message('error', (error as Error).message);
        return false;
      }
      return loadModel(new URL(obj.name, FILES_ORIGIN).href, undefined, filesFetch(files));
    },
    camera() {
      return orbitCamera(orbit, canvas.width / canvas.height, scene?.radius ?? 10);
    },
    render() {
      if (lost || !scene) return 0;
      const start = performance.now();
      pipeline.resize(canvas.width, canvas.height);
      try {
        pipeline.render(scene.gpu, app.camera(), params, undefined, timer);
        lastGood = params;
      } catch (error) {
        // A program that fails to build for these settings (a driver's loop or uniform limit):
        // say so, go back to the last settings that rendered, and render those instead.
        if (!(error instanceof ShaderError) || params === lastGood) throw error;
        events.message('error', `${error.message.split('\n')[0]} (settings reverted)`);
        params = lastGood;
        pipeline.render(scene.gpu, app.camera(), params, undefined, timer);
      }
      if (checked) assertNoGlError(gl, 'the frame');
      return performance.now() - start;
    },
    project(point) {
      const camera = app.camera();
      const clip = vec4.transformMat4(vec4.create(), [point[0], point[1], point[2], 1], mat4.multiply(mat4.create(), camera.projection, camera.view));
      return [((clip[0] / clip[3]) * 0.5 + 0.5) * canvas.width, ((clip[1] / clip[3]) * 0.5 + 0.5) * canvas.height];
    },
    probes: () => scene?.probes ?? {},
  };
  await app.loadBuiltin(params.scene);
  if (initialOrbit) orbit = initialOrbit;
  return app;
}

export { describeContext };
