/**
 * Counts live WebGL objects in a page: installed before any page script runs
 * (page.evaluateOnNewDocument(installGlCounter)), it wraps every create* and delete* of
 * WebGL2RenderingContext and keeps the set of objects created and not yet deleted.
 * window.__glLive() returns the count per kind. Leak tests compare it before and after;
 * window.__glCreated() returns how many of each kind were ever created (a rebuilt program shows
 * there, not in the live count).
 */
export function installGlCounter(): void {
  const kinds = ['Texture', 'Framebuffer', 'Renderbuffer', 'Buffer', 'VertexArray', 'Program', 'Shader', 'Query', 'Sampler'];
  const live = new Map<string, Set<object>>();
  const created = new Map<string, number>();
  const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown>;
  for (const kind of kinds) {
    const set = new Set<object>();
    live.set(kind, set);
    const create = proto[`create${kind}`]!;
    const remove = proto[`delete${kind}`]!;
    proto[`create${kind}`] = function (this: unknown, ...args: unknown[]) {
      const object = create.apply(this, args);
      if (object) set.add(object as object);
      created.set(kind, (created.get(kind) ?? 0) + 1);
      return object;
    };
    proto[`delete${kind}`] = function (this: unknown, object: unknown) {
      if (object) set.delete(object as object);
      return remove.call(this, object);
    };
  }
  // Context-loss listeners added to any canvas: the package must add none (the app owns them).
  const w = window as unknown as { __contextListeners: number };
  w.__contextListeners = 0;
  const addEventListener = HTMLCanvasElement.prototype.addEventListener;
  HTMLCanvasElement.prototype.addEventListener = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
    if (type.startsWith('webglcontext')) w.__contextListeners++;
    return (addEventListener as (...args: unknown[]) => void).call(this, type, ...rest);
  } as typeof addEventListener;
  (window as unknown as { __glLive: () => Record<string, number> }).__glLive = () => Object.fromEntries([...live].map(([kind, set]) => [kind, set.size]));
  (window as unknown as { __glCreated: () => Record<string, number> }).__glCreated = () => Object.fromEntries(created);
}

export type GlLive = Record<string, number>;

export const totalLive = (live: GlLive) => Object.values(live).reduce((a, b) => a + b, 0);
