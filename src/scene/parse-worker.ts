/**
 * A worker that parses OBJ + MTL text off the main thread, so a large model does not freeze the
 * page. It answers one message with the mesh (its arrays transferred, not copied) or with the
 * ModelError's fields.
 */
import { ModelError, parseObj, type ObjInput } from './obj.js';

self.onmessage = (event: MessageEvent<ObjInput>) => {
  try {
    const mesh = parseObj(event.data);
    const transfer = [mesh.positions.buffer, mesh.normals.buffer, mesh.uvs.buffer, ...mesh.groups.map((g) => g.indices.buffer)];
    (self as unknown as Worker).postMessage({ mesh }, transfer as Transferable[]);
  } catch (error) {
    const e = error as Error;
    (self as unknown as Worker).postMessage({ error: error instanceof ModelError ? { file: error.file, line: error.line, reason: error.reason } : { file: event.data.objFile, line: 0, reason: `parser failed: ${e.message}` } });
  }
};
