/**
 * Fetching a model: the OBJ, its MTL libraries and their diffuse maps. Parsing is
 * src/scene/obj.ts; this file only finds and fetches files and decodes images, so a missing MTL
 * or texture is a warning with a fallback, and a missing or broken OBJ a {@link ModelError}.
 */
import type { MeshData } from './mesh.js';
import { ModelError, parseObj, prepareObj } from './obj.js';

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

async function fetchText(url: string, doFetch: typeof fetch): Promise<string> {
  let response: Response;
  try {
    response = await doFetch(url);
  } catch (error) {
    throw new ModelError(baseName(url), 0, `could not be fetched (${(error as Error).message})`);
  }
  if (!response.ok) throw new ModelError(baseName(url), 0, `could not be fetched (HTTP ${response.status})`);
  return response.text();
}

/**
 * Loads the OBJ at `url`. MTL files are looked up by the OBJ's `mtllib` names, then by the OBJ's
 * own name with .mtl (Sibenik's OBJ names a file that does not exist); texture paths are
 * resolved against the MTL's URL.
 */
export async function loadObj(url: string, options: LoadOptions = {}): Promise<LoadedModel> {
  const doFetch = options.fetch ?? fetch.bind(globalThis);
  const progress = (stage: string, done: number, total: number) => options.onProgress?.({ stage, done, total });
  const objFile = baseName(url);
  const absolute = new URL(url, globalThis.location?.href ?? 'http://localhost/');
  progress(`fetching ${objFile}`, 0, 1);
  const objText = await fetchText(absolute.href, doFetch);
  progress(`reading ${objFile}`, 1, 2);
  const { materialLibraries } = prepareObj(objText, objFile);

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

  const mesh = parseObj({ obj: objText, objFile, mtl, warnings });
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
