/**
 * A worker that parses a model off the main thread, so a large one does not freeze the page: OBJ
 * + MTL text, or a PLY file's bytes. It answers one message with the mesh (its arrays
 * transferred, not copied) or with the ModelError's fields.
 */
import { ModelError, parseObj, type ObjInput } from './obj.js';
import { parsePly } from './ply.js';

/** What the worker is asked to parse. */
export type ParseRequest = { obj: ObjInput } | { ply: { bytes: Uint8Array; file: string } };

self.onmessage = (event: MessageEvent<ParseRequest>) => {
  const request = event.data;
  const file = 'obj' in request ? request.obj.objFile : request.ply.file;
  try {
    const mesh = 'obj' in request ? parseObj(request.obj) : parsePly(request.ply.bytes, file);
    const transfer = [mesh.positions.buffer, mesh.normals.buffer, mesh.uvs.buffer, ...mesh.groups.map((g) => g.indices.buffer)];
    (self as unknown as Worker).postMessage({ mesh }, transfer as Transferable[]);
  } catch (error) {
    const e = error as Error;
    (self as unknown as Worker).postMessage({ error: error instanceof ModelError ? { file: error.file, line: error.line, reason: error.reason } : { file, line: 0, reason: `parser failed: ${e.message}` } });
  }
};
