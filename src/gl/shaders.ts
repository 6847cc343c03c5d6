/**
 * The shared GLSL chunks (shaders/chunks/*.glsl) as text, by name, for the #include resolver.
 * Each pass imports its own stage sources directly (Vite's ?raw).
 */
const chunkFiles = import.meta.glob('../../shaders/chunks/*.glsl', { query: '?raw', import: 'default', eager: true }) as Record<string, string>;

/** Chunk name (file name without .glsl) -> source. */
export const chunks: Readonly<Record<string, string>> = Object.fromEntries(
  Object.entries(chunkFiles).map(([path, text]) => [path.replace(/^.*\/(.*)\.glsl$/, '$1'), text]),
);
