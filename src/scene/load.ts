/**
 * Fetching a model: the OBJ, its MTL libraries and their diffuse maps; a PLY; a glTF or GLB and
 * the buffers and images it names. Parsing is src/scene/obj.ts, ply.ts and gltf.ts, in the parse
 * worker; this file only finds and fetches files and decodes images, so a missing MTL or texture
 * is a warning with a fallback, and a missing or broken model a {@link ModelError}.
 */
import type { GltfImage } from './gltf.js';
import type { MeshData } from './mesh.js';
import { ModelError, type ObjInput } from './obj.js';
import { DEFAULT_GLTF_LIMITS, requestFile, type GltfReferences, type GltfReferencesRequest, type ParseRequest, type ParseResult } from './parse.js';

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
  /** The fetch every file goes through (default: the page's); `filesFetch` answers from picked files. */
  fetch?: typeof fetch;
  /** Called as each file is fetched and parsed. */
  onProgress?: (progress: LoadProgress) => void;
  /** Parse on the calling thread instead of a worker (where workers are unavailable, this is the default). */
  mainThread?: boolean;
  /** Abandons the load: fetches stop, the parse worker is terminated, and the promise rejects with an AbortError. */
  signal?: AbortSignal;
  /**
   * How long the parse worker may take before it is terminated and the load fails with a
   * ModelError (default: 20 s plus 2 s per MB, far above what a healthy file of that size takes).
   * Infinity: no limit.
   */
  parseTimeoutMs?: number;
  /** Where the files the model names may come from (see {@link ReferencePolicy}); default 'folder'. */
  references?: ReferencePolicy;
  /**
   * The most vertices and triangles a glTF's nodes may place, instances counted each time (a small
   * file naming one mesh from ten thousand nodes would otherwise fill the memory). Default 4,000,000
   * vertices and 8,000,000 triangles; past them the load is a ModelError that says so.
   */
  limits?: { vertices?: number; triangles?: number };
}

/** The parse worker's time limit for a file of `bytes` (see LoadOptions.parseTimeoutMs). */
export const defaultParseTimeout = (bytes: number) => 20_000 + (bytes / 1e6) * 2_000;

const aborted = (signal: AbortSignal | undefined) =>
  new DOMException(`the load was abandoned${signal?.reason instanceof Error ? ` (${signal.reason.message})` : ''}`, 'AbortError');

/** Parses a request on the calling thread: what the worker does, where there is none (loaded only then). */
const parseHere = async (request: ParseRequest): Promise<ParseResult> => (await import('./parse.js')).parseRequest(request);

const requestBytes = (request: ParseRequest | GltfReferencesRequest) =>
  'obj' in request
    ? request.obj.obj.length + (request.obj.mtl ?? []).reduce((n, m) => n + m.text.length, 0)
    : 'ply' in request
      ? request.ply.bytes.length
      : 'gltfReferences' in request
        ? request.gltfReferences.bytes.length
        : (request.gltf.glb?.length ?? request.gltf.gltf?.length ?? 0) + Object.values(request.gltf.resources).reduce((n, r) => n + r.length, 0);

/**
 * Parses in a module worker, so that a large model (Sibenik is 6.7 MB of OBJ text, the full
 * dragon 34 MB of PLY) does not block the page while it is read. Falls back to the calling
 * thread where there is no Worker (Node) or it cannot start. The worker is terminated when it
 * answers, when `signal` aborts, or after `timeoutMs`: the parsers are bounded by their input's
 * size, and the limit stands behind them so that no page is left with a worker spinning.
 */
export function parseOffThread(request: ParseRequest, options: { signal?: AbortSignal; timeoutMs?: number } = {}): Promise<ParseResult> {
  return inWorker<ParseResult>(
    request,
    (data: { mesh?: MeshData; images?: GltfImage[] }) =>
      data.mesh ? (data.images ? { mesh: data.mesh, images: data.images } : { mesh: data.mesh }) : undefined,
    () => parseHere(request),
    options,
  );
}

/** The URIs a .gltf names (GltfReferences), its JSON parsed in the glTF worker: on the page's thread only where there is no worker. */
function gltfReferencesOffThread(
  bytes: Uint8Array,
  file: string,
  options: { signal?: AbortSignal; timeoutMs?: number; mainThread?: boolean },
): Promise<GltfReferences> {
  const here = async () => (await import('./gltf.js')).gltfReferences(bytes, file);
  if (typeof Worker === 'undefined' || options.mainThread) return here();
  return inWorker<GltfReferences>({ gltfReferences: { bytes, file } }, (data: { references?: GltfReferences }) => data.references, here, options);
}

/**
 * Runs `request` in its worker (the glTF worker for glTF, else the OBJ / PLY one) and answers
 * what `answer` reads from the worker's reply (undefined: the reply is the ModelError's fields),
 * or runs `here` where a worker cannot start; terminated on the answer, on abort or at the limit.
 */
function inWorker<T>(
  request: ParseRequest | GltfReferencesRequest,
  answer: (data: never) => T | undefined,
  here: () => Promise<T>,
  options: { signal?: AbortSignal; timeoutMs?: number },
): Promise<T> {
  const { signal } = options;
  if (signal?.aborted) return Promise.reject(aborted(signal));
  let worker: Worker;
  try {
    // Two workers, each its own literal so that bundlers emit both: glTF's reader is large, and a
    // page that loads OBJ or PLY never fetches it.
    worker =
      'gltf' in request || 'gltfReferences' in request
        ? new Worker(new URL('./gltf-worker.ts', import.meta.url), { type: 'module', name: 'alchemy-ao glTF parser' })
        : new Worker(new URL('./parse-worker.ts', import.meta.url), { type: 'module', name: 'alchemy-ao model parser' });
  } catch {
    return Promise.resolve().then(here);
  }
  const timeoutMs = options.timeoutMs ?? defaultParseTimeout(requestBytes(request));
  return new Promise<T>((resolve, reject) => {
    const finish = () => {
      worker.terminate();
      clearTimeout(timer);
      signal?.removeEventListener('abort', onAbort);
    };
    const onAbort = () => {
      finish();
      reject(aborted(signal));
    };
    // setTimeout takes at most 2^31 - 1 ms (past it, it fires at once): beyond that, no limit.
    const timer =
      timeoutMs < 2 ** 31
        ? setTimeout(() => {
            finish();
            reject(new ModelError(requestFile(request), 0, `parsing took longer than ${(timeoutMs / 1000).toFixed(1)} s and was stopped`));
          }, timeoutMs)
        : undefined;
    signal?.addEventListener('abort', onAbort, { once: true });
    worker.onmessage = (event: MessageEvent<{ error?: { file: string; line: number; reason: string } }>) => {
      finish();
      const result = answer(event.data as never);
      if (result !== undefined) resolve(result);
      else reject(new ModelError(event.data.error!.file, event.data.error!.line, event.data.error!.reason));
    };
    worker.onerror = (event) => {
      finish();
      // A worker that failed to start (a bundler that did not emit it): parse here instead.
      event.preventDefault();
      here().then(resolve, reject);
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

/**
 * Where the files a model names (its MTL libraries, their textures) may come from:
 * - 'folder' (the default): the model's own folder and the folders below it, on its origin;
 * - 'origin': anywhere on the model's origin;
 * - 'any': any http(s), data: or blob: URL, for apps that load models whose textures live elsewhere.
 * A model file is data someone else wrote: without an opt-in it cannot make the page fetch another
 * host (a local service, a cloud metadata address) or a file beside the app.
 */
export type ReferencePolicy = 'folder' | 'origin' | 'any';

/** Whether `target` is a URL the model at `model` may name under `policy`. */
export function referenceAllowed(target: URL, model: URL, policy: ReferencePolicy): boolean {
  if (policy === 'any') return ['http:', 'https:', 'data:', 'blob:'].includes(target.protocol) || target.origin === model.origin;
  if (target.origin !== model.origin || target.protocol !== model.protocol || target.username !== '' || target.password !== '') return false;
  if (policy === 'origin') return true;
  const folder = model.pathname.slice(0, model.pathname.lastIndexOf('/') + 1);
  // URL parsing has already folded '.' and '..' segments, escaped ones ('%2e%2e') included.
  return target.pathname.startsWith(folder);
}

/** A name the model gives (an mtllib or a map_Kd), where it gave it. */
interface Reference {
  name: string;
  file: string;
  line: number;
}

/**
 * The URL a reference is fetched from, or undefined with a warning when the policy refuses it.
 * A refused name's file name beside the model is tried instead: absolute paths of the machine
 * that exported the file (`C:\textures\wall.png`) are the common case, and the file name alone
 * can never leave the model's folder.
 */
function resolveReference(ref: Reference, model: URL, policy: ReferencePolicy, warnings: string[]): URL[] {
  let target: URL | undefined;
  try {
    target = new URL(ref.name, model);
  } catch {
    target = undefined;
  }
  if (target && referenceAllowed(target, model, policy)) return [target];
  const fallback = new URL(encodeURIComponent(baseName(ref.name.replace(/\\/g, '/'))), model);
  warnings.push(
    `${ref.file}:${ref.line}: '${ref.name}' ${target ? `resolves to ${target.href}, outside the model's ${policy === 'origin' ? 'origin' : 'folder'}` : 'is not a URL'}; not fetched (LoadOptions.references 'origin' or 'any' allows it)${baseName(fallback.pathname) ? `, looking for ${baseName(fallback.pathname)} beside the model instead` : ''}`,
  );
  return baseName(fallback.pathname) ? [fallback] : [];
}

async function fetchOk(url: string, doFetch: typeof fetch, signal?: AbortSignal): Promise<Response> {
  let response: Response;
  try {
    response = await doFetch(url, signal ? { signal } : undefined);
  } catch (error) {
    if (signal?.aborted) throw aborted(signal);
    throw new ModelError(baseName(url), 0, `could not be fetched (${(error as Error).message})`);
  }
  if (!response.ok) throw new ModelError(baseName(url), 0, `could not be fetched (HTTP ${response.status})`);
  return response;
}

/**
 * The `mtllib` names of an OBJ with their lines, read without parsing the rest (that happens
 * off the main thread). Lines end at \n alone, as the OBJ parser reads them: a U+2028 inside a
 * name is part of the name.
 */
function mtllibReferences(text: string, file: string): Reference[] {
  const out: Reference[] = [];
  const lines = text.split('\n');
  for (let i = 0; i < lines.length; i++) {
    const m = /^[ \t]*mtllib[ \t]+([^\r]+?)[ \t]*\r?$/.exec(lines[i]!);
    if (m) for (const name of m[1]!.split(/[ \t]+/)) out.push({ name, file, line: i + 1 });
  }
  return out;
}

/** Where an MTL names `map` as a diffuse map (the first such line), for warnings. */
function mapReference(map: string, mtl: readonly { text: string; file: string }[]): Reference {
  for (const { text, file } of mtl) {
    const lines = text.split('\n');
    for (let i = 0; i < lines.length; i++)
      if (/^[ \t]*map_Kd[ \t]/.test(lines[i]!) && lines[i]!.replace(/\\/g, '/').includes(map)) return { name: map, file, line: i + 1 };
  }
  return { name: map, file: mtl[0]?.file ?? '?', line: 0 };
}

/** The JSON chunk of a GLB (its first chunk), read without the rest: what the loader needs to find the files it names. */
function glbJsonChunk(bytes: Uint8Array, file: string): Uint8Array {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (bytes.length < 20 || view.getUint32(0, true) !== 0x46546c67) throw new ModelError(file, 0, 'is not a GLB (no glTF magic in its first 4 bytes)');
  const length = view.getUint32(12, true);
  if (view.getUint32(16, true) !== 0x4e4f534a || 20 + length > bytes.length)
    throw new ModelError(file, 0, 'is a GLB whose first chunk is not its JSON, or is cut short');
  return bytes.slice(20, 20 + length);
}

/**
 * A glTF or GLB: its JSON read here for the buffers and images it names, each checked against
 * the reference policy and fetched (a missing buffer is a ModelError, a missing image a warning
 * and the material colour), then parsed in the worker (src/scene/gltf.ts).
 */
async function loadGltf(
  model: URL,
  file: string,
  doFetch: typeof fetch,
  policy: ReferencePolicy,
  parse: (request: ParseRequest) => Promise<ParseResult>,
  progress: (stage: string, done: number, total: number) => void,
  options: LoadOptions,
): Promise<LoadedModel> {
  const { signal } = options;
  const bytes = new Uint8Array(await (await fetchOk(model.href, doFetch, signal)).arrayBuffer());
  const glb = /\.glb$/i.test(file);
  // The JSON is read in the glTF worker, not here: a .gltf may carry its buffers inline as data:
  // URIs, tens of megabytes that would hold the page still while they parse.
  const references = await gltfReferencesOffThread(glb ? glbJsonChunk(bytes, file) : bytes, file, { ...options, ...(signal ? { signal } : {}) });
  const warnings: string[] = [];
  const resources: Record<string, Uint8Array> = {};
  const named = [
    ...references.buffers.map((uri, i) => ({ uri, what: `buffer ${i}`, required: true })),
    ...references.images.map((uri, i) => ({ uri, what: `image ${i}`, required: false })),
  ].filter((r): r is { uri: string; what: string; required: boolean } => r.uri !== undefined);
  let done = 0;
  for (const { uri, what, required } of named) {
    progress(`fetching ${uri}`, done++, named.length);
    let reason = 'not found';
    const warned = warnings.length;
    for (const target of resolveReference({ name: uri, file: `${file} (${what})`, line: 0 }, model, policy, warnings)) {
      try {
        resources[uri] = new Uint8Array(await (await fetchOk(target.href, doFetch, signal)).arrayBuffer());
      } catch (error) {
        if (signal?.aborted) throw error;
        reason = error instanceof ModelError ? error.reason.replace(/^could not be fetched \((.*)\)$/, '$1') : (error as Error).message;
      }
    }
    if (resources[uri]) continue;
    // A name the reference policy refused says so, rather than the 404 of the bare name tried instead.
    const refusal = warnings.slice(warned).join('; ');
    if (required) throw new ModelError(file, 0, `its ${what} '${uri}' could not be loaded (${reason})${refusal ? `: ${refusal}` : ''}`);
    warnings.push(`${file}: ${what} '${uri}' could not be loaded (${reason}); its materials use their colour`);
  }
  progress(`parsing ${file}`, 1, 2);
  const limits = { vertices: options.limits?.vertices ?? DEFAULT_GLTF_LIMITS.vertices, triangles: options.limits?.triangles ?? DEFAULT_GLTF_LIMITS.triangles };
  const { mesh, images = [] } = await parse({ gltf: { file, ...(glb ? { glb: bytes } : { gltf: bytes }), limits, resources, warnings } });
  const decoded = new Map<string, ImageBitmap>();
  for (const image of images) {
    try {
      // glTF's texture coordinates start at the image's top row: decoded as stored, row 0 is v = 0.
      decoded.set(image.name, await createImageBitmap(new Blob([image.bytes as Uint8Array<ArrayBuffer>], { type: image.mimeType })));
    } catch (error) {
      mesh.warnings.push(`${file}: texture '${image.name}' could not be decoded (${(error as Error).message}); using the material colour`);
    }
  }
  progress('done', 1, 1);
  return { mesh, images: decoded };
}

/** Throws TypeError or RangeError, naming the option, for a LoadOptions entry of the wrong kind. */
function checkLoadOptions(options: LoadOptions): void {
  if (typeof options !== 'object' || options === null)
    throw new TypeError(`alchemy-ao: loadModel options must be an object, got ${options === null ? 'null' : typeof options}`);
  const { fetch: f, onProgress, signal, parseTimeoutMs, mainThread } = options;
  if (f !== undefined && typeof f !== 'function')
    throw new TypeError(`alchemy-ao: loadModel option 'fetch' must be a function (fetch's signature), got ${typeof f}`);
  if (onProgress !== undefined && typeof onProgress !== 'function')
    throw new TypeError(`alchemy-ao: loadModel option 'onProgress' must be a function, got ${typeof onProgress}`);
  if (
    signal !== undefined &&
    (typeof signal !== 'object' || signal === null || typeof signal.aborted !== 'boolean' || typeof signal.addEventListener !== 'function')
  )
    throw new TypeError("alchemy-ao: loadModel option 'signal' must be an AbortSignal (an AbortController's signal)");
  if (mainThread !== undefined && typeof mainThread !== 'boolean')
    throw new TypeError(`alchemy-ao: loadModel option 'mainThread' must be true or false, got ${String(mainThread)}`);
  if (parseTimeoutMs !== undefined && (typeof parseTimeoutMs !== 'number' || !(parseTimeoutMs > 0)))
    throw new RangeError(
      `alchemy-ao: loadModel option 'parseTimeoutMs' = ${String(parseTimeoutMs)} must be a number of milliseconds above 0 (Infinity: no limit)`,
    );
  const { limits } = options;
  if (limits !== undefined) {
    if (typeof limits !== 'object' || limits === null)
      throw new TypeError(`alchemy-ao: loadModel option 'limits' must be an object { vertices?, triangles? }, got ${String(limits)}`);
    for (const key of Object.keys(limits))
      if (key !== 'vertices' && key !== 'triangles')
        throw new TypeError(`alchemy-ao: loadModel option 'limits' has '${key}'; it takes 'vertices' and 'triangles'`);
    for (const key of ['vertices', 'triangles'] as const) {
      const value = limits[key];
      if (value !== undefined && !(Number.isInteger(value) && value > 0))
        throw new RangeError(`alchemy-ao: loadModel option 'limits.${key}' = ${String(value)} must be a whole number above 0`);
    }
  }
}

/**
 * Loads the model at `url`, by its extension: OBJ (with its MTL files and textures), PLY (ASCII
 * or binary), or glTF 2.0 / GLB (with the buffers and images it names). MTL files are looked up
 * by the OBJ's `mtllib` names, then by the OBJ's own name with .mtl (Sibenik's OBJ names a file
 * that does not exist); texture paths are resolved against the OBJ's URL. Every name the model
 * gives is checked against `options.references` (default: the model's own folder) before it is
 * fetched.
 */
export async function loadModel(url: string, options: LoadOptions = {}): Promise<LoadedModel> {
  checkLoadOptions(options);
  const doFetch = options.fetch ?? fetch.bind(globalThis);
  const { signal } = options;
  const policy = options.references ?? 'folder';
  if (policy !== 'folder' && policy !== 'origin' && policy !== 'any')
    throw new RangeError(`alchemy-ao: loadModel option 'references' = '${String(policy)}' is not one of 'folder', 'origin', 'any'`);
  const progress = (stage: string, done: number, total: number) => options.onProgress?.({ stage, done, total });
  const objFile = baseName(url);
  const absolute = new URL(url, globalThis.location?.href ?? 'http://localhost/');
  const parse = (request: ParseRequest) => {
    if (signal?.aborted) return Promise.reject(aborted(signal));
    if (typeof Worker === 'undefined' || options.mainThread) return parseHere(request);
    return parseOffThread(request, { ...(signal ? { signal } : {}), ...(options.parseTimeoutMs !== undefined ? { timeoutMs: options.parseTimeoutMs } : {}) });
  };
  progress(`fetching ${objFile}`, 0, 1);
  // Stanford PLY (the scanned models' own format): geometry only, no materials or textures.
  if (/\.ply$/i.test(objFile)) {
    const bytes = new Uint8Array(await (await fetchOk(absolute.href, doFetch, signal)).arrayBuffer());
    progress(`parsing ${objFile}`, 1, 2);
    const { mesh } = await parse({ ply: { bytes, file: objFile } });
    progress('done', 1, 1);
    return { mesh, images: new Map() };
  }
  if (/\.(gltf|glb)$/i.test(objFile)) return loadGltf(absolute, objFile, doFetch, policy, parse, progress, options);
  const objText = await (await fetchOk(absolute.href, doFetch, signal)).text();
  const materialLibraries = mtllibReferences(objText, objFile);

  const warnings: string[] = [];
  const mtl: { text: string; file: string }[] = [];
  const missing: string[] = [];
  const tryMtl = async (ref: Reference) => {
    for (const target of resolveReference(ref, absolute, policy, warnings)) {
      try {
        mtl.push({ text: await (await fetchOk(target.href, doFetch, signal)).text(), file: ref.name });
        return true;
      } catch (error) {
        if (signal?.aborted) throw error;
      }
    }
    return false;
  };
  for (const ref of materialLibraries) if (!(await tryMtl(ref))) missing.push(ref.name);
  const ownName = `${objFile.replace(/\.obj$/i, '')}.mtl`;
  if (mtl.length === 0 && materialLibraries.length > 0) {
    if (!missing.includes(ownName) && (await tryMtl({ name: ownName.replace(/[%#?]/g, encodeURIComponent), file: objFile, line: 0 })))
      warnings.push(`${objFile}: mtllib ${missing.join(', ')} not found; used ${ownName}`);
    else warnings.push(`${objFile}: mtllib ${missing.join(', ')} not found; every material is grey`);
  } else if (missing.length > 0) {
    warnings.push(`${objFile}: mtllib ${missing.join(', ')} not found`);
  }

  progress(`parsing ${objFile}`, 1, 2);
  const input: ObjInput = { obj: objText, objFile, mtl, warnings };
  const { mesh } = await parse({ obj: input });
  const maps = [...new Set(mesh.materials.flatMap((m) => (m.diffuseMap ? [m.diffuseMap] : [])))];
  const images = new Map<string, ImageBitmap>();
  let done = 0;
  for (const map of maps) {
    progress(`texture ${map}`, done, maps.length);
    // Map paths are relative to the MTL, which sits beside the OBJ in every layout we load.
    let reason = 'not found';
    for (const target of resolveReference(mapReference(map, mtl), absolute, policy, mesh.warnings)) {
      try {
        const response = await fetchOk(target.href, doFetch, signal);
        // OBJ's v runs bottom-up; flip on decode so texture row 0 is v = 0.
        images.set(map, await createImageBitmap(await response.blob(), { imageOrientation: 'flipY' }));
      } catch (error) {
        if (signal?.aborted) throw error;
        reason = error instanceof ModelError ? error.reason.replace(/^could not be fetched \((.*)\)$/, '$1') : (error as Error).message;
      }
    }
    if (!images.has(map)) mesh.warnings.push(`${map}: texture could not be loaded (${reason}); using the material colour`);
    done++;
  }
  progress('done', 1, 1);
  return { mesh, images };
}

/** The name this loader had when it read OBJ alone; it reads every format loadModel does. */
export const loadObj = loadModel;
