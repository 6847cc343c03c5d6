/**
 * The one full-screen triangle every full-screen pass draws: three vertices generated from
 * gl_VertexID in shaders/fullscreen.vert.glsl, so there is no vertex buffer at all, only an
 * empty vertex array (WebGL2 wants one bound).
 */
import { createResources } from './resources.js';
import vertex from '../../shaders/fullscreen.vert.glsl?raw';

/**
 * The vertex shader's source. A const of type string, not a re-export of the `?raw` import, so
 * the published declarations name no `.glsl?raw` module (an app's compiler cannot resolve one).
 */
export const fullscreenVertex: string = vertex;

export interface FullscreenTriangle {
  /** Draws the triangle with whatever program and framebuffer are bound. */
  draw(): void;
  /** Deletes its vertex array. */
  dispose(): void;
}

/** Creates the shared full-screen triangle (an empty vertex array; positions come from gl_VertexID). */
export function createFullscreenTriangle(gl: WebGL2RenderingContext): FullscreenTriangle {
  const resources = createResources(gl);
  const vao = resources.vertexArray();
  return {
    draw() {
      gl.bindVertexArray(vao);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      gl.bindVertexArray(null);
    },
    dispose: () => resources.dispose(),
  };
}
