/** Binary PLY files for the tests: float x, y, z per vertex, then a uchar-counted int index list per face. */
export function binaryPly(vertices: readonly (readonly [number, number, number])[], faces: readonly (readonly number[])[], endian: 'little' | 'big' = 'little'): Uint8Array {
  const head = new TextEncoder().encode(`ply\nformat binary_${endian}_endian 1.0\nelement vertex ${vertices.length}\nproperty float x\nproperty float y\nproperty float z\nelement face ${faces.length}\nproperty list uchar int vertex_indices\nend_header\n`);
  const body = new DataView(new ArrayBuffer(vertices.length * 12 + faces.reduce((n, f) => n + 1 + 4 * f.length, 0)));
  const little = endian === 'little';
  let at = 0;
  for (const v of vertices) for (const c of v) (body.setFloat32(at, c, little), (at += 4));
  for (const f of faces) {
    body.setUint8(at++, f.length);
    for (const i of f) (body.setInt32(at, i, little), (at += 4));
  }
  const out = new Uint8Array(head.length + body.byteLength);
  out.set(head);
  out.set(new Uint8Array(body.buffer), head.length);
  return out;
}
