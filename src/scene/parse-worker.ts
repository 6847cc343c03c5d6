/** The OBJ and PLY parse worker: a large model is read off the main thread (see parse.ts). */
import { parseObj } from './obj.js';
import { answerRequests, type ParseRequest } from './parse.js';
import { parsePly } from './ply.js';

answerRequests((request: ParseRequest) => {
  if ('obj' in request) return { mesh: parseObj(request.obj) };
  if ('ply' in request) return { mesh: parsePly(request.ply.bytes, request.ply.file) };
  throw new Error('this worker reads OBJ and PLY; glTF goes to gltf-worker.ts');
});
