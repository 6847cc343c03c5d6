/**
 * G-buffer pass (Rouabeh 2018, §4.3-4.4, pass 1): rasterises the scene once into view-space depth,
 * view-space normal and albedo + specular (shaders/gbuffer.*.glsl say what each channel holds),
 * and, for temporal accumulation, a motion vector per pixel: where the surface drawn there was on
 * screen one frame ago, through last frame's camera and each object's last model matrix.
 */
import { DisposedError } from '../gl/lifecycle.js';
import type { mat4 } from 'gl-matrix';
import { mat3Create, mat3NormalFromMat4, mat4Create, mat4ExactEquals, mat4Invert, mat4Multiply } from '../math.js';
import { createProgramSlot } from '../gl/program.js';
import { createResources } from '../gl/resources.js';
import type { Camera } from '../scene/camera.js';
import type { GpuScene } from '../scene/gpu.js';
import { bindOutput, type Output, type Pass } from './types.js';
import vertex from '../../shaders/gbuffer.vert.glsl?raw';
import fragment from '../../shaders/gbuffer.frag.glsl?raw';

/** What the G-buffer draws: one scene, or several objects each placed by its own model matrix. */
export type SceneInput = GpuScene | readonly GpuScene[];

/** Last frame, for motion vectors: its camera, and each object's model matrix then. */
export interface MotionInputs {
  camera: Camera;
  /** The object's model matrix as last frame drew it (its own `previousModel` where the app set one). */
  previousModel(scene: GpuScene): mat4;
}

export interface GBufferInputs {
  scene: SceneInput;
  /** Three colour targets (depth, normal, albedo), or four with `motion` (and a motion target). */
  output: Output;
  motion?: MotionInputs;
  /**
   * With `motion`: the objects the ray tracer's BVH holds. Every other object is marked in the
   * motion target's alpha, as an occluder the screen estimates (the ray tracer cannot see it).
   * Absent: none is marked.
   */
  traced?: ReadonlySet<GpuScene>;
}

/** The objects of a scene input, as a list. */
export const objectsOf = (scene: SceneInput): readonly GpuScene[] => ('draws' in scene ? [scene as GpuScene] : (scene as readonly GpuScene[]));

const CLEAR_DEPTH = new Float32Array([0, 0, 0, 0]); // z = 0 marks background
const CLEAR_ZERO = new Float32Array([0, 0, 0, 0]);
const CLEAR_FAR = new Float32Array([1]);
/** The three programs: no motion; an object that moved (motion per vertex); one that stayed (motion from its view position). */
const PLAIN = Object.freeze({ MOTION: 0 });
const MOVED = Object.freeze({ MOTION: 1 });
const STAYED = Object.freeze({ MOTION: 2 });

/** Creates the G-buffer pass: it rasterises a scene into the pipeline's depth, normal and albedo targets (and motion, when asked). */
export function createGBufferPass(gl: WebGL2RenderingContext): Pass<GBufferInputs> {
  const resources = createResources(gl);
  const source = { name: 'gbuffer', vertex, fragment };
  // One slot per variant: a frame with one moving object among static ones switches between two
  // programs per draw, and a single slot would rebuild at each switch.
  const slots = {
    plain: createProgramSlot(gl, resources, source),
    moved: createProgramSlot(gl, resources, source),
    stayed: createProgramSlot(gl, resources, source),
  };
  const modelView = mat4Create();
  const previousModelView = mat4Create();
  const previousClip = mat4Create();
  const inverseView = mat4Create();
  const viewToPreviousClip = mat4Create();
  const inverseSize = new Float32Array(2);
  const previousDepthRow = new Float32Array(2);
  const normalMatrix = mat3Create();
  return {
    render({ scene, output, motion, traced }, { camera }) {
      bindOutput(gl, output);
      if (motion) {
        inverseSize[0] = 1 / output.width;
        inverseSize[1] = 1 / output.height;
        previousDepthRow[0] = motion.camera.projection[10]!;
        previousDepthRow[1] = motion.camera.projection[14]!;
        mat4Invert(inverseView, camera.view);
        mat4Multiply(viewToPreviousClip, motion.camera.view, inverseView);
        mat4Multiply(viewToPreviousClip, motion.camera.projection, viewToPreviousClip);
      }
      gl.clearBufferfv(gl.COLOR, 0, CLEAR_DEPTH);
      gl.clearBufferfv(gl.COLOR, 1, CLEAR_ZERO);
      gl.clearBufferfv(gl.COLOR, 2, CLEAR_ZERO);
      if (motion) gl.clearBufferfv(gl.COLOR, 3, CLEAR_ZERO);
      gl.clearBufferfv(gl.DEPTH, 0, CLEAR_FAR);
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LESS);
      // Both faces: open meshes (the room's walls, the teapot) are seen from behind.
      gl.disable(gl.CULL_FACE);
      for (const object of objectsOf(scene)) {
        if (object.disposed) throw new DisposedError('GpuScene', 'render (drawn by the pipeline)');
        if (object.gl !== gl)
          throw new Error(
            `alchemy-ao: GpuScene '${object.mesh.name}' was made on another WebGL context than this pipeline's: make it with createGpuScene on the pipeline's context`,
          );
        mat4Multiply(modelView, camera.view, object.model);
        mat3NormalFromMat4(normalMatrix, modelView);
        const previous = motion?.previousModel(object);
        const moved = previous !== undefined && !mat4ExactEquals(previous, object.model);
        if (moved) {
          // Folded on the CPU once per object: the vertex stage adds one matrix, the fragment stage one varying.
          mat4Multiply(previousModelView, motion!.camera.view, previous);
          mat4Multiply(previousClip, motion!.camera.projection, previousModelView);
        }
        const program = !motion ? slots.plain.get(PLAIN) : moved ? slots.moved.get(MOVED) : slots.stayed.get(STAYED);
        const uOnScreen = traced !== undefined && !traced.has(object) ? 1 : 0;
        const motionUniforms = !motion
          ? undefined
          : moved
            ? { uPreviousModelViewProjection: previousClip, uInverseSize: inverseSize, uPreviousDepthRow: previousDepthRow, uOnScreen }
            : { uViewToPreviousClip: viewToPreviousClip, uInverseSize: inverseSize, uPreviousDepthRow: previousDepthRow, uOnScreen };
        for (const draw of object.draws) {
          const uniforms = {
            uModelView: modelView,
            uNormalMatrix: normalMatrix,
            uProjection: camera.projection,
            uDiffuse: draw.material.diffuse,
            uDiffuseMap: draw.diffuseMap,
            uSpecular: draw.material.specular,
            uShininess: draw.material.shininess,
          };
          program.use(motionUniforms ? { ...uniforms, ...motionUniforms } : uniforms);
          gl.bindVertexArray(draw.vertexArray);
          gl.drawElements(gl.TRIANGLES, draw.count, gl.UNSIGNED_INT, draw.offset);
        }
      }
      gl.bindVertexArray(null);
      gl.disable(gl.DEPTH_TEST);
    },
    dispose: () => resources.dispose(),
  };
}
