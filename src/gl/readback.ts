/**
 * Reading a colour texture back to the CPU: float formats as stored, 8-bit ones divided by 255
 * (or decoded, for packed formats). It stalls the GPU, so only tests and tools call it.
 */
import { FORMATS, type TargetFormat } from './formats.js';

/**
 * Reads `width` x `height` texels of `texture` (of `format`) from texel (x, y) through
 * `framebuffer`, which it attaches the texture to and detaches again: 4 floats per pixel, rows
 * bottom-up (GL order).
 */
export function readTexture(gl: WebGL2RenderingContext, framebuffer: WebGLFramebuffer, texture: WebGLTexture, format: TargetFormat, width: number, height: number, x = 0, y = 0): Float32Array {
  const info = FORMATS[format];
  gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
  gl.readBuffer(gl.COLOR_ATTACHMENT0);
  let out: Float32Array;
  if (info.float) {
    out = new Float32Array(width * height * 4);
    gl.readPixels(x, y, width, height, gl.RGBA, gl.FLOAT, out);
  } else {
    const bytes = new Uint8Array(width * height * 4);
    gl.readPixels(x, y, width, height, gl.RGBA, gl.UNSIGNED_BYTE, bytes);
    out = info.decode ? info.decode(bytes) : Float32Array.from(bytes, (b) => b / 255);
  }
  gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, null, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return out;
}
