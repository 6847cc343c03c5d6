/** The glTF / GLB parse worker (see parse.ts): the glTF reader is fetched only by a page that loads glTF. */
import { gltfReferences, parseGltf } from './gltf.js';
import { answerRequests, type ParseRequest } from './parse.js';

answerRequests(
  (request: ParseRequest) => {
    if ('gltf' in request) return parseGltf(request.gltf);
    throw new Error('this worker reads glTF; OBJ and PLY go to parse-worker.ts');
  },
  ({ bytes, file }) => gltfReferences(bytes, file),
);
