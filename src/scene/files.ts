/**
 * Loading a model from files the user picked or dropped (an OBJ with its MTL and textures, a
 * glTF with its .bin and images, several at once): a fetch over those files, so loadObj reads them exactly as it reads URLs.
 */

/** The origin the picked files appear under; never fetched over the network. */
export const FILES_ORIGIN = 'http://local-files.invalid/';

const baseName = (path: string) => decodeURIComponent(path.replace(/[?#].*$/, '').replace(/^.*[\\/]/, ''));

/**
 * A fetch that answers from `files` by file name (MTL and texture paths often carry folders the
 * user did not keep, so only the last path segment counts; an exact-case match wins over a
 * case-insensitive one), and 404 for anything else.
 */
export function filesFetch(files: readonly File[]): typeof fetch {
  const byName = new Map(files.map((f) => [f.name, f]));
  const byLowerName = new Map(files.map((f) => [f.name.toLowerCase(), f]));
  return (async (input: RequestInfo | URL) => {
    const url = typeof input === 'string' ? input : input instanceof URL ? input.href : input.url;
    const name = baseName(new URL(url).pathname);
    const file = byName.get(name) ?? byLowerName.get(name.toLowerCase());
    return file ? new Response(file) : new Response(null, { status: 404, statusText: 'not among the picked files' });
  }) as typeof fetch;
}

/** The model (an OBJ, a PLY, a glTF or a GLB) among the picked files, or an error that says what was picked instead. */
export function pickModel(files: readonly File[]): File {
  const models = files.filter((f) => /\.(obj|ply|gltf|glb)$/i.test(f.name));
  if (models.length === 0)
    throw new Error(`no .obj, .ply, .gltf or .glb among the ${files.length} picked file(s): ${files.map((f) => f.name).join(', ') || 'none'}`);
  if (models.length > 1) throw new Error(`pick one model (.obj, .ply, .gltf or .glb) at a time (got ${models.map((f) => f.name).join(', ')})`);
  return models[0]!;
}

/** The name this had when it picked OBJ and PLY alone. */
export const pickObj = pickModel;
