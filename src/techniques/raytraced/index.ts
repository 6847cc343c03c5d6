/**
 * alchemy-ao/raytraced: ray-traced AO, the `raytraced` technique. Build the BVH of the static
 * scene (packBvh, here or in a worker: it is plain data), upload it (createRayScene) and hand the
 * ray scene to the frame that traces it (Pipeline.setRayScene, AOOnly.setRayScene); a three.js
 * pass takes rayTracing(packBvh(objectGeometry(scene))) and uploads it itself. This entry
 * imports three and three-mesh-bvh (for the build); the core does not. packBvhInWorker, the build in
 * a worker, is alchemy-ao/raytraced/worker: a bundler emits the worker's file for any app that
 * imports the module holding it, so only an app that asks for it gets it.
 */
export { packBvh, meshGeometry, MAX_BVH_DEPTH, type PackedBvh, type RayGeometry } from './bvh.js';
export { createRayScene, rayTracing, type RayScene } from './scene.js';
export { objectGeometry } from './objects.js';
