// alchemy-ao in a three.js scene: three renders the scene into a render target with a depth
// texture, alchemy-ao reads that depth texture (normals reconstructed) with three's projection
// matrix, and the obscurance is multiplied over three's frame. ?ortho: orthographic camera.
import * as THREE from 'three';
import { buildRoom, createAOOnly, orbitEye, ROOM } from 'alchemy-ao';

const canvas = document.getElementById('canvas') as HTMLCanvasElement;
const { width, height } = canvas;
const renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
const gl = renderer.getContext() as WebGL2RenderingContext;

// A three scene: the built-in room as one BufferGeometry in an unlit grey, so the frame shows AO.
const room = buildRoom();
const geometry = new THREE.BufferGeometry();
geometry.setAttribute('position', new THREE.BufferAttribute(room.positions, 3));
geometry.setIndex(new THREE.BufferAttribute(new Uint32Array(room.groups.flatMap((g) => Array.from(g.indices))), 1));
const scene = new THREE.Scene();
scene.add(new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ color: new THREE.Color().setScalar(0.8), side: THREE.DoubleSide })));

const ortho = new URLSearchParams(location.search).has('ortho');
const camera = ortho ? new THREE.OrthographicCamera(-8, 8, 8, -8, 0.5, 40) : new THREE.PerspectiveCamera(ROOM.orbit.fovY, width / height, 0.5, 40);
camera.position.fromArray(orbitEye(ROOM.orbit) as unknown as number[]);
camera.lookAt(...ROOM.orbit.target);
camera.updateMatrixWorld();

// three renders depth into a texture it owns; alchemy-ao reads the WebGLTexture behind it.
const target = new THREE.WebGLRenderTarget(width, height, { depthTexture: new THREE.DepthTexture(width, height), depthBuffer: true });
const ao = createAOOnly(gl, { width, height });

// Multiplies the AO over the canvas: one full-screen triangle with blend DST_COLOR x ZERO.
const compile = (type: number, source: string) => {
  const shader = gl.createShader(type)!;
  gl.shaderSource(shader, source);
  gl.compileShader(shader);
  return shader;
};
const multiply = gl.createProgram()!;
gl.attachShader(multiply, compile(gl.VERTEX_SHADER, '#version 300 es\nvoid main() { gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, 0.0, 1.0); }'));
gl.attachShader(multiply, compile(gl.FRAGMENT_SHADER, '#version 300 es\nprecision highp float; uniform sampler2D uAO; out vec4 color;\nvoid main() { color = vec4(vec3(texelFetch(uAO, ivec2(gl_FragCoord.xy), 0).r), 1.0); }'));
gl.linkProgram(multiply);

function frame() {
  renderer.setRenderTarget(target);
  renderer.render(scene, camera);
  renderer.setRenderTarget(null);
  renderer.render(scene, camera);

  const depth = (renderer.properties.get(target.depthTexture!) as { __webglTexture: WebGLTexture }).__webglTexture;
  const obscurance = ao.render({ depth, projection: camera.projectionMatrix.elements });
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  gl.viewport(0, 0, width, height);
  gl.disable(gl.DEPTH_TEST);
  gl.enable(gl.BLEND);
  gl.blendFunc(gl.DST_COLOR, gl.ZERO);
  gl.useProgram(multiply);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, obscurance);
  gl.uniform1i(gl.getUniformLocation(multiply, 'uAO'), 0);
  gl.drawArrays(gl.TRIANGLES, 0, 3);
  gl.disable(gl.BLEND);
  renderer.resetState(); // three tracks GL state; tell it we touched it
}

/** Window pixel of a world point, for the test that checks this example. */
function project(point: [number, number, number]): [number, number] {
  const p = new THREE.Vector3(...point).project(camera);
  return [(p.x * 0.5 + 0.5) * width, (p.y * 0.5 + 0.5) * height];
}

frame();
Object.assign(window, { example: { project, frame, probes: ROOM.probes, glError: gl.getError(), dispose: () => ao.dispose() } });
