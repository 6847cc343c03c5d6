/**
 * G-buffer pass (SPEC section 1, pass 1): rasterises the scene once into view-space depth,
 * view-space normal and albedo + specular (shaders/gbuffer.*.glsl say what each channel holds).
 */
import { mat3, mat4 } from 'gl-matrix';
import { createProgram } from '../gl/program.js';
import { createResources } from '../gl/resources.js';
import type { GpuScene } from '../scene/gpu.js';
import { bindOutput, type Output, type Pass } from './types.js';
import vertex from '../../shaders/gbuffer.vert.glsl?raw';
import fragment from '../../shaders/gbuffer.frag.glsl?raw';

export interface GBufferInputs {
  scene: GpuScene;
  output: Output;
}

const CLEAR_DEPTH = new Float32Array([0, 0, 0, 0]); // z = 0 marks background
const CLEAR_ZERO = new Float32Array([0, 0, 0, 0]);
const CLEAR_FAR = new Float32Array([1]);

/** Creates the G-buffer pass: it rasterises a scene into the pipeline's depth, normal and albedo targets. */
export function createGBufferPass(gl: WebGL2RenderingContext): Pass<GBufferInputs> {
  const resources = createResources(gl);
  const program = createProgram(gl, resources, { name: 'gbuffer', vertex, fragment });
  const modelView = mat4.create();
  const normalMatrix = mat3.create();
  return {
    render({ scene, output }, { camera }) {
      bindOutput(gl, output);
      gl.clearBufferfv(gl.COLOR, 0, CLEAR_DEPTH);
      gl.clearBufferfv(gl.COLOR, 1, CLEAR_ZERO);
      gl.clearBufferfv(gl.COLOR, 2, CLEAR_ZERO);
      gl.clearBufferfv(gl.DEPTH, 0, CLEAR_FAR);
      gl.enable(gl.DEPTH_TEST);
      gl.depthFunc(gl.LESS);
      // Both faces: open meshes (the room's walls, the teapot) are seen from behind.
      gl.disable(gl.CULL_FACE);
      mat4.multiply(modelView, camera.view, scene.model);
      mat3.normalFromMat4(normalMatrix, modelView);
      for (const draw of scene.draws) {
        program.use({
          uModelView: modelView,
          uNormalMatrix: normalMatrix,
          uProjection: camera.projection,
          uDiffuse: draw.material.diffuse,
          uDiffuseMap: draw.diffuseMap,
          uSpecular: draw.material.specular,
          uShininess: draw.material.shininess,
        });
        gl.bindVertexArray(draw.vertexArray);
        gl.drawElements(gl.TRIANGLES, draw.count, gl.UNSIGNED_INT, draw.offset);
      }
      gl.bindVertexArray(null);
      gl.disable(gl.DEPTH_TEST);
    },
    dispose: () => resources.dispose(),
  };
}
