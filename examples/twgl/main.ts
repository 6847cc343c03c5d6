// alchemy-ao in an app that draws its own frame with twgl: the app renders depth into its own
// texture, alchemy-ao turns it into obscurance (normals reconstructed from depth), and the app
// multiplies that into its ambient term. ?ortho switches to an orthographic camera.
import * as twgl from 'twgl.js';
import { mat4, vec4 } from 'gl-matrix';
import { createAOOnly } from 'alchemy-ao';
import { buildRoom, orbitCamera, ROOM } from 'alchemy-ao/scene';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const gl = canvas.getContext('webgl2', { preserveDrawingBuffer: true })!;
const { width, height } = canvas;

// The app's scene and camera: the built-in room, seen from its default orbit.
const room = buildRoom();
const camera = orbitCamera(ROOM.orbit, width / height, 10);
const projection = new URLSearchParams(location.search).has('ortho') ? mat4.ortho(mat4.create(), -8, 8, -8, 8, camera.near, camera.far) : camera.projection;
const indices = new Uint32Array(room.groups.flatMap((g) => Array.from(g.indices)));
const geometry = twgl.createBufferInfoFromArrays(gl, { aPosition: room.positions, aNormal: room.normals, indices });

// The app's own depth pre-pass into a depth texture it owns.
const depth = twgl.createTexture(gl, { width, height, internalFormat: gl.DEPTH_COMPONENT24, format: gl.DEPTH_COMPONENT, type: gl.UNSIGNED_INT, minMag: gl.NEAREST });
const depthTarget = twgl.createFramebufferInfo(gl, [{ attachment: depth, attachmentPoint: gl.DEPTH_ATTACHMENT }], width, height);
const depthProgram = twgl.createProgramInfo(gl, [
  `#version 300 es
  in vec3 aPosition; uniform mat4 uViewProjection;
  void main() { gl_Position = uViewProjection * vec4(aPosition, 1.0); }`,
  `#version 300 es
  precision highp float; void main() {}`,
]);

// The app's shading: a key light plus an ambient term multiplied by the obscurance.
const shadeProgram = twgl.createProgramInfo(gl, [
  `#version 300 es
  in vec3 aPosition; in vec3 aNormal; uniform mat4 uViewProjection; out vec3 vNormal;
  void main() { vNormal = aNormal; gl_Position = uViewProjection * vec4(aPosition, 1.0); }`,
  `#version 300 es
  precision highp float; in vec3 vNormal; uniform sampler2D uAO; uniform float uLight; out vec4 color;
  void main() {
    float ao = texelFetch(uAO, ivec2(gl_FragCoord.xy), 0).r;
    float key = uLight * max(dot(normalize(vNormal), normalize(vec3(0.4, 1.0, 0.6))), 0.0);
    color = vec4(vec3(0.8 * ao + key), 1.0);
  }`,
]);

const ao = createAOOnly(gl, { width, height });
const viewProjection = mat4.multiply(mat4.create(), projection, camera.view);
const settings = { radius: 1 }; // any schema setting; the same object every frame costs nothing

function frame(light: number) {
  twgl.bindFramebufferInfo(gl, depthTarget);
  gl.enable(gl.DEPTH_TEST);
  gl.clear(gl.DEPTH_BUFFER_BIT);
  gl.useProgram(depthProgram.program);
  twgl.setBuffersAndAttributes(gl, depthProgram, geometry);
  twgl.setUniforms(depthProgram, { uViewProjection: viewProjection });
  twgl.drawBufferInfo(gl, geometry);

  const obscurance = ao.render({ depth, projection }, settings);

  twgl.bindFramebufferInfo(gl, null);
  gl.clearColor(0, 0, 0, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.useProgram(shadeProgram.program);
  twgl.setBuffersAndAttributes(gl, shadeProgram, geometry);
  twgl.setUniforms(shadeProgram, { uViewProjection: viewProjection, uAO: obscurance, uLight: light });
  twgl.drawBufferInfo(gl, geometry);
}

/** Window pixel of a world point, for the test that checks this example. */
function project(point: [number, number, number]): [number, number] {
  const clip = vec4.transformMat4(vec4.create(), [...point, 1], viewProjection);
  return [((clip[0] / clip[3]) * 0.5 + 0.5) * width, ((clip[1] / clip[3]) * 0.5 + 0.5) * height];
}

frame(0); // the test reads the pure ambient term
Object.assign(window, { example: { project, frame, probes: ROOM.probes, glError: gl.getError(), dispose: () => ao.dispose() } });
