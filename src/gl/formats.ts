/**
 * The texture formats a render target can have, by name, with what each needs from the context
 * and how its texels read back.
 */
import { decodeNormalBytes } from './normal-encoding.js';

export type TargetFormat = 'r8' | 'r32f' | 'rg32f' | 'rgba16f' | 'rgba32f' | 'srgba8' | 'normal8' | 'depth24' | 'rg32ui';

export interface FormatInfo {
  internalFormat: number;
  format: number;
  type: number;
  /** Rendering to it needs EXT_color_buffer_float; reading it back gives floats as stored. */
  float: boolean;
  /** A depth format: an attachment, never read back as colour. */
  depth?: boolean;
  /** An unsigned-integer format (bit masks): read with texelFetch by a usampler, never filtered or read back as colour. */
  integer?: boolean;
  /** For an 8-bit format whose bytes are not plain unorm values: what its texels read back as (4 floats each). */
  decode?: (bytes: Uint8Array) => Float32Array;
}

export const FORMATS: Readonly<Record<TargetFormat, FormatInfo>> = {
  r8: { internalFormat: 0x8229 /* R8 */, format: 0x1903 /* RED */, type: 0x1401 /* UNSIGNED_BYTE */, float: false },
  r32f: { internalFormat: 0x822e /* R32F */, format: 0x1903 /* RED */, type: 0x1406 /* FLOAT */, float: true },
  rg32f: { internalFormat: 0x8230 /* RG32F */, format: 0x8227 /* RG */, type: 0x1406 /* FLOAT */, float: true },
  rgba16f: { internalFormat: 0x881a /* RGBA16F */, format: 0x1908 /* RGBA */, type: 0x140b /* HALF_FLOAT */, float: true },
  rgba32f: { internalFormat: 0x8814 /* RGBA32F */, format: 0x1908 /* RGBA */, type: 0x1406 /* FLOAT */, float: true },
  // Linear values in, sRGB-encoded storage: 8 bits without banding in the darks.
  srgba8: { internalFormat: 0x8c43 /* SRGB8_ALPHA8 */, format: 0x1908 /* RGBA */, type: 0x1401 /* UNSIGNED_BYTE */, float: false },
  // RGBA8 holding a packed unit normal (rgb) and a material byte (a): shaders/chunks/normal.glsl.
  // Read back, it gives the decoded vector in rgb.
  normal8: { internalFormat: 0x8058 /* RGBA8 */, format: 0x1908 /* RGBA */, type: 0x1401 /* UNSIGNED_BYTE */, float: false, decode: decodeNormalBytes },
  depth24: { internalFormat: 0x81a6 /* DEPTH_COMPONENT24 */, format: 0x1902 /* DEPTH_COMPONENT */, type: 0x1405 /* UNSIGNED_INT */, float: false, depth: true },
  // Two 32-bit masks a texel (colour-renderable in WebGL2 itself, no extension).
  rg32ui: { internalFormat: 0x823c /* RG32UI */, format: 0x8228 /* RG_INTEGER */, type: 0x1405 /* UNSIGNED_INT */, float: false, integer: true },
};
