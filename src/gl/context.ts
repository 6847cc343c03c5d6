/** Context checks: extensions that must be there, GL errors that must not. */

/** The error thrown for a missing capability; it names the extension and why it is needed. */
export class MissingExtensionError extends Error {
  constructor(
    readonly extension: string,
    why: string,
  ) {
    super(`alchemy-ao: this WebGL2 context lacks ${extension}, needed ${why}`);
    this.name = 'MissingExtensionError';
  }
}

/** Enables `name` or throws {@link MissingExtensionError}. */
export function requireExtension<T = unknown>(gl: WebGL2RenderingContext, name: string, why: string): T {
  const extension = gl.getExtension(name) as T | null;
  if (extension === null) throw new MissingExtensionError(name, why);
  return extension;
}

const GL_ERRORS: Record<number, string> = {
  0x0500: 'INVALID_ENUM',
  0x0501: 'INVALID_VALUE',
  0x0502: 'INVALID_OPERATION',
  0x0505: 'OUT_OF_MEMORY',
  0x0506: 'INVALID_FRAMEBUFFER_OPERATION',
  0x9242: 'CONTEXT_LOST_WEBGL',
};

/**
 * Throws if the context has recorded an error since the last call. getError stalls the GPU
 * pipeline, so this is for tests and debug mode, not for every frame of a shipping app.
 */
export function assertNoGlError(gl: WebGL2RenderingContext, where: string): void {
  const error = gl.getError();
  if (error !== gl.NO_ERROR) {
    throw new Error(`alchemy-ao: GL error ${GL_ERRORS[error] ?? `0x${error.toString(16)}`} after ${where}`);
  }
}

/** Renderer and vendor strings, unmasked where the browser allows it. */
export function describeContext(gl: WebGL2RenderingContext): { renderer: string; vendor: string; version: string } {
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return {
    renderer: String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER)),
    vendor: String(gl.getParameter(info ? info.UNMASKED_VENDOR_WEBGL : gl.VENDOR)),
    version: String(gl.getParameter(gl.VERSION)),
  };
}
