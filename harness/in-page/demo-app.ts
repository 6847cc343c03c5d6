/**
 * The demo app as the in-page test API drives it: its interface, declared here, below both, so
 * that the demo implements it (demo/app.ts) and the test API reads it without either importing
 * the other. Types only.
 */
import type { Camera, GpuTimer, MeshData, Params, Pipeline, RayTracedScene } from 'alchemy-ao';
import type { BuiltinScene, OrbitState } from 'alchemy-ao/scene';

/** `Scene`: the names of the built-in scenes the app offers. */
export interface App<Scene extends string = string> {
  readonly gl: WebGL2RenderingContext;
  readonly params: Params;
  readonly sceneLabel: string;
  /** The current scene's bounding-sphere radius, scene units. */
  readonly sceneRadius: number;
  orbit: OrbitState;
  readonly pipeline: Pipeline;
  /** The ray scene the pipeline traces ('raytraced': built by the first frame that needs it), or undefined. */
  readonly rayScene: RayTracedScene | undefined;
  /** Validates and applies a patch; throws (and changes nothing) when a value is invalid. */
  setParams(patch: Partial<Params>): void;
  /** Loads a built-in scene; on failure the current scene stays. */
  loadBuiltin(name: Scene): Promise<void>;
  /** Loads an OBJ by URL; on failure the current scene stays and the error is reported. */
  loadUrl(url: string): Promise<boolean>;
  /** Loads an OBJ (with its MTL and textures) from picked or dropped files. */
  loadFiles(files: readonly File[]): Promise<boolean>;
  /** Shows a mesh built in memory, framed by its bounds. */
  loadMesh(mesh: MeshData, label: string, orbit?: OrbitState): void;
  /** GPU time per pass of the latest measured frame (empty without timer queries). */
  readonly timer: GpuTimer;
  camera(): Camera;
  /** Renders one frame and returns its CPU time in ms. Throws on a GL error in `checked` mode. */
  render(): number;
  /** Window-space pixel (x right, y up, GL order) of a world-space point of the current scene. */
  project(point: readonly [number, number, number]): [number, number];
  probes(): BuiltinScene['probes'];
  readonly lost: boolean;
  /** The room's moving object (buildMover): drawn in the built-in room only, while true. */
  mover: boolean;
  /** The mover's clock, seconds; undefined (the default) follows the page's clock. */
  moverTime: number | undefined;
  /** What the last frame drew, in world space: the scene's mesh, and the mover placed where it was drawn. */
  sceneGeometry(): { mesh: MeshData; parts?: { mesh: MeshData; model: ArrayLike<number> }[] } | undefined;
}
