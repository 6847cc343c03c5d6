/**
 * What every long-lived object of the package does at its edges: it refuses to be made on a
 * lost context, refuses use after its dispose() or after the context it was made on was lost
 * (its GL objects are gone even once the context is restored), frees what it made when its
 * create fails half-way, and checks sizes against the context's limits before it allocates.
 */

/** Thrown by any create, render or resize while the context is lost, and by any object made before a loss. */
export class ContextLostError extends Error {
  constructor(where: string, detail = 'the WebGL context is lost; wait for webglcontextrestored, then create it again') {
    super(`alchemy-ao: ${where}: ${detail}`);
    this.name = 'ContextLostError';
  }
}

/** Thrown by any use of an object after its dispose(). */
export class DisposedError extends Error {
  constructor(what: string, operation: string) {
    super(`alchemy-ao: ${what}.${operation}() after ${what}.dispose()`);
    this.name = 'DisposedError';
  }
}

/** Throws ContextLostError when `gl` is lost. */
export function assertContext(gl: WebGL2RenderingContext, where: string): void {
  if (gl.isContextLost()) throw new ContextLostError(where);
}

export interface Lifecycle {
  /**
   * Throws DisposedError after dispose, ContextLostError while the context is lost or when this
   * object was made before a loss. Two GL queries that do not stall: cheap enough for each frame.
   */
  check(operation: string): void;
  /**
   * Marks the object disposed. True when its GL objects should now be deleted; false when it was
   * disposed already (dispose() is safe to call twice) or its GL objects died with a lost
   * context (deleting those would be INVALID_OPERATION on the restored one).
   */
  end(): boolean;
}

/**
 * The guard of one object named `what`. `witness` is one of its own live textures: after a loss
 * and restore, isTexture answers false for every object of the old context.
 */
export function createLifecycle(gl: WebGL2RenderingContext, what: string, witness: WebGLTexture): Lifecycle {
  let disposed = false;
  return {
    check(operation) {
      if (disposed) throw new DisposedError(what, operation);
      if (gl.isContextLost()) throw new ContextLostError(`${what}.${operation}`);
      if (!gl.isTexture(witness))
        throw new ContextLostError(
          `${what}.${operation}`,
          `this ${what} was made before the context was lost and restored, and its GL objects went with it; create a new one`,
        );
    },
    end() {
      if (disposed) return false;
      disposed = true;
      return !gl.isContextLost() && gl.isTexture(witness);
    },
  };
}

/** Anything with a dispose(). */
export interface Disposable {
  /** Deletes what it made. */
  dispose(): void;
}

/** What buildOwned made, and the way to undo it. */
export interface Owned<T> {
  /** What `build` returned. */
  value: T;
  /** Disposes every part, newest first. */
  dispose(): void;
}

/**
 * Builds an object from parts and owns them: `build` registers each part with `own` as it makes
 * it; if `build` throws, every part made so far is disposed (newest first) before the error goes
 * on, so a failed create leaves the context as it found it. The returned dispose() disposes them
 * all the same way.
 */
export function buildOwned<T>(build: (own: <D extends Disposable>(part: D) => D) => T): Owned<T> {
  const parts: Disposable[] = [];
  const dispose = () => {
    for (const part of parts.splice(0).reverse()) part.dispose();
  };
  try {
    const value = build((part) => {
      parts.push(part);
      return part;
    });
    return { value, dispose };
  } catch (error) {
    dispose();
    throw error;
  }
}

/**
 * Checks a frame size before anything is allocated: integers of at least 1 and at most what the
 * context can hold (MAX_TEXTURE_SIZE, and the viewport's limit, where a device is smaller than
 * the caller expects).
 */
export function checkFrameSize(gl: WebGL2RenderingContext | undefined, where: string, width: unknown, height: unknown): void {
  const max = gl
    ? Math.min(gl.getParameter(gl.MAX_TEXTURE_SIZE) as number, ...((gl.getParameter(gl.MAX_VIEWPORT_DIMS) as Int32Array | null) ?? [Infinity]))
    : Infinity;
  for (const [name, value] of [
    ['width', width],
    ['height', height],
  ] as const) {
    if (typeof value !== 'number') throw new TypeError(`alchemy-ao: ${where} ${name} must be a number, got ${String(value)}`);
    if (!Number.isInteger(value) || value < 1) throw new RangeError(`alchemy-ao: ${where} ${name} = ${value} must be a whole number of pixels, at least 1`);
    if (value > max) throw new RangeError(`alchemy-ao: ${where} ${name} = ${value} is larger than this context's largest texture (${max} pixels)`);
  }
}
