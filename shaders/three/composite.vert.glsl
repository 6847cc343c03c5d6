// alchemy-ao/three, composite vertex stage: one triangle that covers the viewport, from
// gl_VertexID alone (the geometry holds three vertices only so that three draws them).

void main() {
  gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, 0.0, 1.0);
}
