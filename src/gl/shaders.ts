/**
 * Every GLSL file of the project, as text (Vite's ?raw). Passes import their stage sources from
 * here; chunks are looked up by name by the #include resolver.
 */
const chunkFiles = import.meta.glob('../../shaders/chunks/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

/** Chunk name (file name without .glsl) -> source. */
export const chunks: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(chunkFiles).map(([path, text]) => [path.replace(/^.*\/(.*)\.glsl$/, '$1'), text]),
);
