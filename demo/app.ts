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
import { assertNoGlError, boundingSphere, createGpuScene, createGpuTimer, createPipeline, defaultParams, ShaderError, withParams, type Camera, type GpuScene, type GpuTimer, type MeshData, type Params, type Pipeline } from 'alchemy-ao';
import { buildMover, buildPlane, filesFetch, FILES_ORIGIN, loadModel as loadModelFile, moverModel, orbitAround, orbitCamera, pickModel, PLANE, ROOM, ROOM_FILES, type BuiltinScene, type LoadProgress, type OrbitState } from 'alchemy-ao/scene';
import { createRayScene, meshGeometry, packBvh, type PackedBvh, type RayScene } from 'alchemy-ao/raytraced';
import { packBvhInWorker } from 'alchemy-ao/raytraced/worker';
import type { DemoScene } from './settings.js';
import { frameModel, radiusFor } from './framing.js';
import type { App as DemoApp } from '../harness/in-page/demo-app.js';

/** A scene as the app keeps it: CPU data (to rebuild after a context loss) and its GPU copy. */
interface SceneRecord {
  label: string;
  mesh: MeshData;
  images: Map<string, ImageBitmap>;
  gpu: GpuScene;
  /** Bounding-sphere radius, scene units: the camera's clip range and the panel's length sliders follow it. */
  boundingRadius: number;
  orbit: OrbitState;
  probes: BuiltinScene['probes'];
  /** The built-in room: the one scene the mover is placed for. */
  room: boolean;
}

export interface AppEvents {
  message(kind: 'error' | 'warning' | 'info', text: string): void;
  progress?(progress: LoadProgress): void;
  /** A new scene replaced the old one. */
  sceneChanged?(label: string, boundingRadius: number): void;
}

/** The demo app: the interface the in-page test API drives, with this demo's scenes. */
export type App = DemoApp<DemoScene>;

export const ROOM_URL = `./models/room/${ROOM_FILES.obj}`;

/** The scene slot: what is shown, replaced only by a scene that has fully loaded. */
function createSceneSlot(gl: WebGL2RenderingContext, events: AppEvents) {
  let current: SceneRecord | undefined;
  const adopt = (record: Omit<SceneRecord, 'gpu'>) => {
    const gpu = createGpuScene(gl, record.mesh, record.images);
    current?.gpu.dispose();
    current = { ...record, gpu };
    for (const warning of record.mesh.warnings) events.message('warning', warning);
    events.sceneChanged?.(record.label, record.boundingRadius);
  };
  // The load in flight: a new one abandons it, so a page holds one parse worker at most however
  // many files are dropped.
  let pending: AbortController | undefined;
  const loadModel = async (url: string, builtin?: BuiltinScene, fetchFn?: typeof fetch): Promise<boolean> => {
    pending?.abort(new Error('another model was asked for'));
    const controller = (pending = new AbortController());
    try {
      const { mesh, images } = await loadModelFile(url, { signal: controller.signal, ...(events.progress ? { onProgress: events.progress } : {}), ...(fetchFn ? { fetch: fetchFn } : {}) });
      if (controller.signal.aborted) return false;
      adopt({ label: mesh.name, mesh, images, boundingRadius: boundingSphere(mesh.bounds).radius, orbit: builtin?.orbit ?? frameModel(mesh), probes: builtin?.probes ?? {}, room: builtin === ROOM });
      return true;
    } catch (error) {
      // The load a newer one replaced says nothing: the newer one reports.
      if (!controller.signal.aborted) events.message('error', `${(error as Error).message}${current ? ` (still showing ${current.label})` : ''}`);
      return false;
    } finally {
      if (pending === controller) {
        pending = undefined;
        // Whatever the outcome, the load is over: a failed one must not leave its progress up.
        events.progress?.({ stage: 'done', done: 1, total: 1 });
      }
    }
  };
  return {
    get current() {
      return current;
    },
    adopt,
    loadModel,
    /** After a context loss: the same scene uploaded again into the new context. */
    reupload() {
      if (current) current = { ...current, gpu: createGpuScene(gl, current.mesh, current.images) };
    },
  };
}

/** The GPU side the app renders with; rebuilt by the same create path after a context loss. */
function createGpu(gl: WebGL2RenderingContext, canvas: HTMLCanvasElement) {
  return { pipeline: createPipeline(gl, canvas.width, canvas.height), timer: createGpuTimer(gl) };
}

/**
 * This page owns the context, so on a loss it asks for the context back and rendering stops;
 * on restore, `restore` runs the create path again.
 */
function watchContext(canvas: HTMLCanvasElement, events: AppEvents, restore: () => void): { readonly lost: boolean } {
  let lost = false;
  canvas.addEventListener('webglcontextlost', (event) => {
    event.preventDefault();
    lost = true;
    events.message('warning', 'WebGL context lost; waiting for it to come back');
  });
  canvas.addEventListener('webglcontextrestored', () => {
    restore();
    lost = false;
    events.message('info', 'WebGL context restored');
  });
  return {
    get lost() {
      return lost;
    },
  };
}

/** The ways a scene arrives; each resolves to the orbit that frames it, or undefined when it failed (the old scene stays). */
function createLoaders(scene: ReturnType<typeof createSceneSlot>, events: AppEvents) {
  const inMemory = (label: string, mesh: MeshData, orbit: OrbitState, probes: BuiltinScene['probes'] = {}) => {
    scene.adopt({ label, mesh, images: new Map(), boundingRadius: boundingSphere(mesh.bounds).radius, orbit, probes, room: false });
    return orbit;
  };
  const fromUrl = async (url: string, builtin?: BuiltinScene, fetchFn?: typeof fetch) => ((await scene.loadModel(url, builtin, fetchFn)) ? scene.current!.orbit : undefined);
  return {
    builtin: (name: DemoScene) => (name === 'room' ? fromUrl(ROOM_URL, ROOM) : Promise.resolve(inMemory('plane', buildPlane(), PLANE.orbit, PLANE.probes))),
    url: (url: string) => fromUrl(url),
    async files(files: readonly File[]) {
      let obj: File;
      try {
        obj = pickModel(files);
      } catch (error) {
        events.message('error', (error as Error).message);
        return undefined;
      }
      return fromUrl(new URL(obj.name, FILES_ORIGIN).href, undefined, filesFetch(files));
    },
    mesh: (mesh: MeshData, label: string, orbit?: OrbitState) => inMemory(label, mesh, orbit ?? orbitAround(mesh.bounds)),
  };
}

export async function createApp(canvas: HTMLCanvasElement, initial: Partial<Params>, initialOrbit: OrbitState | undefined, events: AppEvents, checked: boolean, firstScene: DemoScene = 'room'): Promise<App> {
  const context = canvas.getContext('webgl2', { antialias: false, alpha: false, preserveDrawingBuffer: false });
  if (!context) throw new Error('alchemy-ao demo: this browser has no WebGL2');
  const gl = context;
  let params = withParams(defaultParams(), initial);
  /** The last settings a frame rendered with: where a failed shader build falls back to. */
  let lastGood = params;
  let gpu = createGpu(gl, canvas);
  const scene = createSceneSlot(gl, events);
  const load = createLoaders(scene, events);
  let orbit: OrbitState = ROOM.orbit;
  /** The radius the last loaded model set (its scale), while nobody has changed it since. */
  let scaledRadius: number | undefined;
  /**
   * Shows the orbit a load framed the new scene with; false when the load failed. A model's file
   * (`model`) also sets the radius to its scale, and says so; a built-in scene after one puts the
   * default back, unless the radius was changed by hand since.
   */
  const framed = (next: OrbitState | undefined, model = false) => {
    if (!next) return false;
    orbit = next;
    const record = scene.current!;
    if (model) {
      scaledRadius = radiusFor(record.mesh);
      params = withParams(params, { radius: scaledRadius });
      events.message('info', `radius r = ${scaledRadius}: a tenth of ${record.label}'s bounding radius (change it in the panel)`);
    } else if (scaledRadius !== undefined && params.radius === scaledRadius) {
      params = withParams(params, { radius: defaultParams().radius });
      scaledRadius = undefined;
    }
    return true;
  };
  let mover = false;
  let moverTime: number | undefined;
  /** The mover's GPU copy, made the first time it is shown (again after a context loss). */
  let moverGpu: GpuScene | undefined;
  /** The mover's mesh on the CPU, for the ray-traced truth. */
  let moverMesh: MeshData | undefined;
  /** The ray scene of the scene shown, built the first time 'raytraced' draws it (again after a context loss). */
  let rays: { mesh: MeshData; gpu: GpuScene; scene: RayScene } | undefined;
  const contextState = watchContext(canvas, events, () => {
    gpu = createGpu(gl, canvas);
    scene.reupload();
    moverGpu = undefined;
    // Its textures went with the old context.
    rays = undefined;
  });
  /** The BVH being built off the page's thread, for which scene. */
  let building: { record: SceneRecord; controller: AbortController } | undefined;
  const adoptRays = (record: SceneRecord, bvh: PackedBvh, started: number) => {
    const next = createRayScene(gl, bvh);
    gpu.pipeline.setRayScene(next, [record.gpu]);
    rays?.scene.dispose();
    rays = { mesh: record.mesh, gpu: record.gpu, scene: next };
    events.message('info', `ray-traced: ${record.label}'s BVH of ${next.triangleCount} triangles built in ${Math.round(performance.now() - started)} ms, ${(next.bytes / 2 ** 20).toFixed(1)} MiB of textures`);
  };
  /**
   * With 'raytraced', the pipeline holds the BVH of the scene shown (the static scene: the mover is
   * not in it, so it receives traced AO and casts its own through GTAO). The page builds it in a
   * worker and draws GTAO until it is there; the test mode (`checked`) builds it at once, so that
   * every frame a test asks for is the one its settings say.
   * @returns whether this frame can trace.
   */
  const traceable = (record: SceneRecord): boolean => {
    if (params.technique !== 'raytraced' || !params.aoEnabled || (rays?.mesh === record.mesh && rays.gpu === record.gpu)) return true;
    const started = performance.now();
    if (checked) {
      adoptRays(record, packBvh(meshGeometry(record.mesh)), started);
      return true;
    }
    if (building?.record !== record) {
      building?.controller.abort();
      const controller = new AbortController();
      building = { record, controller };
      events.message('info', `ray-traced: building ${record.label}'s BVH of ${record.mesh.groups.reduce((n, g) => n + g.indices.length / 3, 0)} triangles in a worker (GTAO until it is there)`);
      packBvhInWorker(meshGeometry(record.mesh), { signal: controller.signal }).then(
        (bvh) => {
          if (building?.controller !== controller || contextState.lost || scene.current !== record) return;
          building = undefined;
          adoptRays(record, bvh, started);
        },
        (error: Error) => {
          if (building?.controller !== controller) return;
          building = undefined;
          events.message('error', `ray-traced: ${record.label}'s BVH: ${error.message} (drawing GTAO instead)`);
          params = withParams(params, { technique: 'gtao' });
        },
      );
    }
    return false;
  };
  /** What a frame draws while the BVH is being built: GTAO, with every other setting as it is. */
  let waiting: { from: Params; params: Params } | undefined;
  const whileBuilding = () => {
    if (waiting?.from !== params) waiting = { from: params, params: withParams(params, { technique: 'gtao', temporal: false }) };
    return waiting.params;
  };
  /** What a frame draws: the scene, and in the room the mover placed at its time. */
  const objects = (record: SceneRecord): GpuScene | GpuScene[] => {
    if (!mover || !record.room) return record.gpu;
    moverGpu ??= createGpuScene(gl, buildMover());
    moverModel(moverTime ?? performance.now() / 1000, moverGpu.model);
    return [record.gpu, moverGpu];
  };

  /** One frame; a program that fails to build for these settings falls back to the last good ones. */
  const renderFrame = (record: SceneRecord) => {
    if (!traceable(record)) {
      gpu.pipeline.render(objects(record), app.camera(), whileBuilding(), undefined, gpu.timer);
      return;
    }
    try {
      gpu.pipeline.render(objects(record), app.camera(), params, undefined, gpu.timer);
      lastGood = params;
    } catch (error) {
      // A driver's loop or uniform limit: say so, go back to the last settings that rendered.
      if (!(error instanceof ShaderError) || params === lastGood) throw error;
      events.message('error', `${error.message.split('\n')[0]} (settings reverted)`);
      params = lastGood;
      gpu.pipeline.render(objects(record), app.camera(), params, undefined, gpu.timer);
    }
  };

  const app: App = {
    gl,
    get params() {
      return params;
    },
    get sceneLabel() {
      return scene.current?.label ?? 'no scene';
    },
    get sceneRadius() {
      return scene.current?.boundingRadius ?? 10;
    },
    get orbit() {
      return orbit;
    },
    set orbit(next) {
      orbit = next;
    },
    get pipeline() {
      return gpu.pipeline;
    },
    get rayScene() {
      return rays?.scene;
    },
    get lost() {
      return contextState.lost;
    },
    get timer() {
      return gpu.timer;
    },
    get mover() {
      return mover;
    },
    set mover(on) {
      mover = on;
    },
    get moverTime() {
      return moverTime;
    },
    set moverTime(seconds) {
      moverTime = seconds;
    },
    setParams(patch) {
      params = withParams(params, patch);
    },
    loadBuiltin: async (name) => void framed(await load.builtin(name)),
    loadUrl: async (url) => framed(await load.url(url), true),
    loadFiles: async (files) => framed(await load.files(files), true),
    loadMesh: (mesh, label, meshOrbit) => void framed(load.mesh(mesh, label, meshOrbit)),
    camera: () => orbitCamera(orbit, canvas.width / canvas.height, app.sceneRadius),
    render() {
      const record = scene.current;
      if (contextState.lost || !record) return 0;
      const start = performance.now();
      gpu.pipeline.resize(canvas.width, canvas.height);
      renderFrame(record);
      if (checked) assertNoGlError(gl, 'the frame');
      return performance.now() - start;
    },
    project(point) {
      const camera = app.camera();
      const clip = vec4.transformMat4(vec4.create(), [point[0], point[1], point[2], 1], mat4.multiply(mat4.create(), camera.projection, camera.view));
      return [((clip[0] / clip[3]) * 0.5 + 0.5) * canvas.width, ((clip[1] / clip[3]) * 0.5 + 0.5) * canvas.height];
    },
    probes: () => scene.current?.probes ?? {},
    sceneGeometry() {
      const record = scene.current;
      if (!record) return undefined;
      if (!mover || !record.room || !moverGpu) return { mesh: record.mesh };
      moverMesh ??= buildMover();
      return { mesh: record.mesh, parts: [{ mesh: moverMesh, model: Array.from(moverGpu.model) }] };
    },
  };
  await app.loadBuiltin(firstScene);
  if (initialOrbit) orbit = initialOrbit;
  return app;
}
