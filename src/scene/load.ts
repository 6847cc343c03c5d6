/**
 * Fetching a model: the OBJ, its MTL libraries and their diffuse maps. Parsing is
 * src/scene/obj.ts; this file only finds and fetches files and decodes images, so a missing MTL
 * or texture is a warning with a fallback, and a missing or broken OBJ a {@link ModelError}.
 */
import type { MeshData } from './mesh.js';
import { ModelError, parseObj, type ObjInput } from './obj.js';
import type { ParseRequest } from './parse-worker.js';
import { parsePly } from './ply.js';

export interface LoadedModel {
  mesh: MeshData;
  /** Decoded diffuse maps by the name the MTL gives them. */
  images: Map<string, ImageBitmap>;
}

export interface LoadProgress {
  /** What is being fetched or parsed now. */
  stage: string;
  /** Files done of files known so far. */
  done: number;
  total: number;
}

export interface LoadOptions {
  fetch?: typeof fetch;
  onProgress?: (progress: LoadProgress) => void;
  /** Parse on the calling thread instead of a worker (where workers are unavailable, this is the default). */
  mainThread?: boolean;
}

/** Parses a request on the calling thread: what the worker does, where there is none. */
const parseHere = (request: ParseRequest): MeshData => ('obj' in request ? parseObj(request.obj) : parsePly(request.ply.bytes, request.ply.file));

/**
 * Parses in a module worker, so that a large model (Sibenik is 6.7 MB of OBJ text, the full
 * dragon 34 MB of PLY) does not block the page while it is read. Falls back to the calling
 * thread where there is no Worker (Node) or it cannot start.
 */
export function parseOffThread(request: ParseRequest): Promise<MeshData> {
  let worker: Worker;
  try {
    worker = new Worker(new URL('./parse-worker.ts', import.meta.url), { type: 'module', name: 'alchemy-ao model parser' });
  } catch {
    return Promise.resolve().then(() => parseHere(request));
  }
  return new Promise<MeshData>((resolve, reject) => {
    worker.onmessage = (event: MessageEvent<{ mesh?: MeshData; error?: { file: string; line: number; reason: string } }>) => {
      worker.terminate();
      const { mesh, error } = event.data;
      if (mesh) resolve(mesh);
      else reject(new ModelError(error!.file, error!.line, error!.reason));
    };
    worker.onerror = (event) => {
      worker.terminate();
      // A worker that failed to start (a bundler that did not emit it): parse here instead.
      event.preventDefault();
      try {
        resolve(parseHere(request));
      } catch (error) {
        reject(error);
      }
    };
    worker.postMessage(request);
  });
}

/** The file name of a URL or path, as a person would read it (percent-escapes decoded). */
const baseName = (path: string) => {
  const name = path.replace(/[?#].*$/, '').replace(/^.*\//, '');
  try {
    return decodeURIComponent(name);
  } catch {
    return name;
  }
};

async function fetchOk(url: string, doFetch: typeof fetch): Promise<Response> {
  let response: Response;
  try {
    response = await doFetch(url);
  } catch (error) {
    throw new ModelError(baseName(url), 0, `could not be fetched (${(error as Error).message})`);
  }
  if (!response.ok) throw new ModelError(baseName(url), 0, `could not be fetched (HTTP ${response.status})`);
  return response;
}

const fetchText = async (url: string, doFetch: typeof fetch) => (await fetchOk(url, doFetch)).text();

/** The `mtllib` names of an OBJ, read without parsing the rest (that happens off the main thread). */
function mtllibNames(text: string): string[] {
  return [...text.matchAll(/^[ \t]*mtllib[ \t]+(.+?)[ \t]*\r?$/gm)].flatMap((m) => m[1]!.split(/\s+/));
}

/**
 * Loads the OBJ (or PLY, ASCII or binary, by its extension) at `url`. MTL files are looked up
 * by the OBJ's `mtllib` names, then by the OBJ's own name with .mtl (Sibenik's OBJ names a file
 * that does not exist); texture paths are resolved against the MTL's URL.
 */
export async function loadObj(url: string, options: LoadOptions = {}): Promise<LoadedModel> {
  const doFetch = options.fetch ?? fetch.bind(globalThis);
  const progress = (stage: string, done: number, total: number) => options.onProgress?.({ stage, done, total });
  const objFile = baseName(url);
  const absolute = new URL(url, globalThis.location?.href ?? 'http://localhost/');
  const parse = (request: ParseRequest) => (typeof Worker === 'undefined' || options.mainThread ? parseHere(request) : parseOffThread(request));
  progress(`fetching ${objFile}`, 0, 1);
  // Stanford PLY (the scanned models' own format): geometry only, no materials or textures.
  if (/\.ply$/i.test(objFile)) {
    const bytes = new Uint8Array(await (await fetchOk(absolute.href, doFetch)).arrayBuffer());
    progress(`parsing ${objFile}`, 1, 2);
    const mesh = await parse({ ply: { bytes, file: objFile } });
    progress('done', 1, 1);
    return { mesh, images: new Map() };
  }
  const objText = await fetchText(absolute.href, doFetch);
  const materialLibraries = mtllibNames(objText);

  const warnings: string[] = [];
  const mtl: { text: string; file: string }[] = [];
  const missing: string[] = [];
  const tryMtl = async (name: string) => {
    try {
      mtl.push({ text: await fetchText(new URL(name, absolute).href, doFetch), file: name });
      return true;
    } catch {
      return false;
    }
  };
  for (const name of materialLibraries) if (!(await tryMtl(name))) missing.push(name);
  const ownName = `${objFile.replace(/\.obj$/i, '')}.mtl`;
  if (mtl.length === 0 && materialLibraries.length > 0) {
    if (!materialLibraries.includes(ownName) && (await tryMtl(ownName))) warnings.push(`${objFile}: mtllib ${missing.join(', ')} not found; used ${ownName}`);
    else warnings.push(`${objFile}: mtllib ${missing.join(', ')} not found; every material is grey`);
  } else if (missing.length > 0) {
    warnings.push(`${objFile}: mtllib ${missing.join(', ')} not found`);
  }

  progress(`parsing ${objFile}`, 1, 2);
  const input: ObjInput = { obj: objText, objFile, mtl, warnings };
  const mesh = await parse({ obj: input });
  const maps = [...new Set(mesh.materials.flatMap((m) => (m.diffuseMap ? [m.diffuseMap] : [])))];
  const images = new Map<string, ImageBitmap>();
  let done = 0;
  for (const map of maps) {
    progress(`texture ${map}`, done, maps.length);
    // Map paths are relative to the MTL, which sits beside the OBJ in every layout we load.
    const textureUrl = new URL(map, absolute);
    try {
      const response = await doFetch(textureUrl.href);
      if (!response.ok) throw new Error(`HTTP ${response.status}`);
      // OBJ's v runs bottom-up; flip on decode so texture row 0 is v = 0.
      images.set(map, await createImageBitmap(await response.blob(), { imageOrientation: 'flipY' }));
    } catch (error) {
      mesh.warnings.push(`${map}: texture could not be loaded (${(error as Error).message}); using the material colour`);
    }
    done++;
  }
  progress('done', 1, 1);
  return { mesh, images };
}
