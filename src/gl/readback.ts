/**
 * Reading a colour texture back to the CPU: float formats as stored, 8-bit ones divided by 255
 * (or decoded, for packed formats). readTexture stalls until the GPU has drawn everything before
 * it, so only tests and tools call it; readTextureAsync does not, for a page that must keep drawing.
 */
import { FORMATS, type TargetFormat } from './formats.js';
import { ContextLostError } from './lifecycle.js';

/**
 * Reads `width` x `height` texels of `texture` (of `format`) from texel (x, y) through
 * `framebuffer`, which it attaches the texture to and detaches again: 4 floats per pixel, rows
 * bottom-up (GL order).
 */
export function readTexture(
  gl: WebGL2RenderingContext,
  framebuffer: WebGLFramebuffer,
  texture: WebGLTexture,
  format: TargetFormat,
  width: number,
  height: number,
  x = 0,
  y = 0,
): Float32Array {
  const data = storage(format, width, height);
  readInto(gl, framebuffer, texture, () => gl.readPixels(x, y, width, height, gl.RGBA, FORMATS[format].float ? gl.FLOAT : gl.UNSIGNED_BYTE, data));
  return decoded(format, data);
}

/** How often a pending readTextureAsync asks its fence whether the copy is done. */
const POLL_MS = 4;

/**
 * The same read without the stall: readPixels copies the texels into a pixel-pack buffer in the
 * GPU's own order of work, and a fence says when that copy is done; the fence is polled (never
 * waited on), and only then are the bytes fetched, so the page keeps drawing meanwhile. The
 * texels are those the texture holds when this is called, whatever is drawn after. Rejects with
 * ContextLostError (naming `where`) when the context is lost before the copy is fetched.
 */
export function readTextureAsync(
  gl: WebGL2RenderingContext,
  framebuffer: WebGLFramebuffer,
  texture: WebGLTexture,
  format: TargetFormat,
  width: number,
  height: number,
  x = 0,
  y = 0,
  where = 'readTextureAsync',
): Promise<Float32Array> {
  const data = storage(format, width, height);
  const buffer = gl.createBuffer();
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
  gl.bufferData(gl.PIXEL_PACK_BUFFER, data.byteLength, gl.STREAM_READ);
  readInto(gl, framebuffer, texture, () => gl.readPixels(x, y, width, height, gl.RGBA, FORMATS[format].float ? gl.FLOAT : gl.UNSIGNED_BYTE, 0));
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  const fence = gl.fenceSync(gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
  // Without a flush the fence may sit in the command buffer until the next frame's commands push it out.
  gl.flush();
  return new Promise((resolve, reject) => {
    const poll = () => {
      // The buffer and the fence went with a lost context: nothing to fetch or delete.
      if (gl.isContextLost() || !fence) return reject(new ContextLostError(where));
      const status = gl.clientWaitSync(fence, 0, 0);
      if (status === gl.TIMEOUT_EXPIRED) return void setTimeout(poll, POLL_MS);
      gl.deleteSync(fence);
      if (status !== gl.WAIT_FAILED) {
        gl.bindBuffer(gl.PIXEL_PACK_BUFFER, buffer);
        gl.getBufferSubData(gl.PIXEL_PACK_BUFFER, 0, data);
        gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
      }
      gl.deleteBuffer(buffer);
      if (status === gl.WAIT_FAILED) reject(new Error(`alchemy-ao: ${where}: the GPU did not finish the copy (clientWaitSync failed)`));
      else resolve(decoded(format, data));
    };
    setTimeout(poll, 0);
  });
}

function storage(format: TargetFormat, width: number, height: number): Float32Array | Uint8Array {
  return FORMATS[format].float ? new Float32Array(width * height * 4) : new Uint8Array(width * height * 4);
}

function decoded(format: TargetFormat, data: Float32Array | Uint8Array): Float32Array {
  if (data instanceof Float32Array) return data;
  const decode = FORMATS[format].decode;
  return decode ? decode(data) : Float32Array.from(data, (b) => b / 255);
}

/** Runs `read` with `texture` as the read framebuffer's colour, and detaches it again. */
function readInto(gl: WebGL2RenderingContext, framebuffer: WebGLFramebuffer, texture: WebGLTexture, read: () => void): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  gl.readBuffer(gl.COLOR_ATTACHMENT0);
  read();
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, null, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
}
