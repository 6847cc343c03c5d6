/**
 * What the loader asks a parser for, and the answer, whichever thread parses: OBJ + MTL text, a
 * PLY file's bytes, or a glTF / GLB with the files it names. The workers (parse-worker.ts for
 * OBJ and PLY, gltf-worker.ts for glTF, kept apart so a page that loads OBJ never fetches the
 * glTF reader) and the main-thread fallback all answer through parseRequest's parsers.
 */
import type { GltfImage, GltfInput } from './gltf.js';
import type { MeshData } from './mesh.js';
import { ModelError, type ObjInput } from './obj.js';

/** What a parser is asked to parse. */
export type ParseRequest = { obj: ObjInput } | { ply: { bytes: Uint8Array; file: string } } | { gltf: GltfInput };

/** What it answers: the mesh, and for glTF the images its materials read. */
export interface ParseResult {
  mesh: MeshData;
  images?: GltfImage[];
}

/**
 * The glTF worker's other question: the URIs a .gltf's JSON names for its buffers and images
 * (undefined where one has none, or a data: URI, which needs no fetch), so that the page fetches
 * them without parsing the JSON itself (a .gltf can carry its buffers inline, tens of megabytes).
 */
export interface GltfReferencesRequest {
  gltfReferences: { bytes: Uint8Array; file: string };
}
export interface GltfReferences {
  buffers: (string | undefined)[];
  images: (string | undefined)[];
}

/**
 * The most vertices and triangles a glTF's nodes may place, their instances included (a small
 * file naming one mesh from ten thousand nodes would otherwise fill the memory): by default the
 * size of the study's largest scenes several times over, so that what the reader builds stays
 * near a gigabyte at most. LoadOptions.limits changes them.
 */
export interface GltfLimits {
  vertices: number;
  triangles: number;
}
export const DEFAULT_GLTF_LIMITS: Readonly<GltfLimits> = { vertices: 4_000_000, triangles: 8_000_000 };

/** The file a request parses, for its errors. */
export const requestFile = (request: ParseRequest | GltfReferencesRequest) =>
  'obj' in request ? request.obj.objFile : 'ply' in request ? request.ply.file : 'gltf' in request ? request.gltf.file : request.gltfReferences.file;

/** Parses a request on this thread: the workers do this, and the loader where there is no worker. */
export async function parseRequest(request: ParseRequest): Promise<ParseResult> {
  if ('obj' in request) return { mesh: (await import('./obj.js')).parseObj(request.obj) };
  if ('ply' in request) return { mesh: (await import('./ply.js')).parsePly(request.ply.bytes, request.ply.file) };
  return (await import('./gltf.js')).parseGltf(request.gltf);
}

/**
 * Inside a worker: answers each message with `parse`'s result (the mesh's arrays and the images'
 * bytes transferred, not copied) or with the ModelError's fields.
 */
export function answerRequests(
  parse: (request: ParseRequest) => Promise<ParseResult> | ParseResult,
  references?: (request: GltfReferencesRequest['gltfReferences']) => GltfReferences,
): void {
  self.onmessage = async (event: MessageEvent<ParseRequest | GltfReferencesRequest>) => {
    const request = event.data;
    try {
      if ('gltfReferences' in request) {
        if (!references) throw new Error('this worker does not read glTF');
        (self as unknown as Worker).postMessage({ references: references(request.gltfReferences) });
        return;
      }
      const { mesh, images } = await parse(request);
      const transfer = [
        mesh.positions.buffer,
        mesh.normals.buffer,
        mesh.uvs.buffer,
        ...mesh.groups.map((g) => g.indices.buffer),
        ...(images ?? []).map((i) => i.bytes.buffer),
      ];
      (self as unknown as Worker).postMessage({ mesh, images }, transfer as Transferable[]);
    } catch (error) {
      const e = error as Error;
      (self as unknown as Worker).postMessage({
        error:
          error instanceof ModelError
            ? { file: error.file, line: error.line, reason: error.reason }
            : { file: requestFile(request), line: 0, reason: `parser failed: ${e.message}` },
      });
    }
  };
}
