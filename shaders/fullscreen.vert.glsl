#version 300 es
#define SHADER_NAME fullscreen-triangle
// One triangle that covers the viewport: vertices (-1,-1), (3,-1), (-1,3) from gl_VertexID, so no
// vertex buffer is needed. Full-screen passes find their pixel from gl_FragCoord.

void main() {
  vec2 corner = vec2(float((gl_VertexID & 1) << 2), float((gl_VertexID & 2) << 1));
  gl_Position = vec4(corner - 1.0, 0.0, 1.0);
}
