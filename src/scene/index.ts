/**
 * alchemy-ao/scene: what the demo, the command-line renderer, the study and the examples use to
 * get something on screen, kept out of the AO entries so that an app that brings its own
 * geometry pays for none of it: OBJ, MTL, PLY, glTF and GLB loading (and the parse worker the loader
 * starts), picked and dropped files, the procedural and built-in scenes, orbit cameras and camera
 * paths, and the demo's URL state and take-home snippets.
 */
export { parseObj, prepareObj, parseMtl, ModelError, type ObjInput } from './obj.js';
export {
  loadModel,
  loadObj,
  referenceAllowed,
  defaultParseTimeout,
  type LoadedModel,
  type LoadProgress,
  type LoadOptions,
  type ReferencePolicy,
} from './load.js';
export { parsePly } from './ply.js';
export { aoRadiusFor } from './mesh.js';
export { filesFetch, pickModel, pickObj, FILES_ORIGIN } from './files.js';
export { type GltfImage } from './gltf.js';
export {
  buildRoom,
  buildPlane,
  buildCrease,
  buildPole,
  buildAnalytic,
  ANALYTIC,
  buildMover,
  moverModel,
  MOVER_PERIOD,
  ROOM,
  ROOM_FILES,
  PLANE,
  CREASE,
  POLE,
  type BuiltinScene,
  type AnalyticScene,
} from './builtin.js';
export {
  orbitCamera,
  orbitRotate,
  orbitZoom,
  orbitEye,
  orbitAround,
  cameraPath,
  CAMERA_PATHS,
  CAMERA_PATH_FRAMES,
  type CameraPath,
  type OrbitState,
} from './camera.js';
export { stateToQuery, stateFromQuery, parseCamera, formatCamera } from '../url-state.js';
export { aoPatch, settingsSnippet, settingsJson, type SnippetTarget } from '../take-home.js';
