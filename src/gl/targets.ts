/**
 * Render targets: textures sized to the canvas and the framebuffers that bind them. Formats are
 * named, each with what it needs from the context; a framebuffer is checked for completeness
 * whenever its attachments' storage changes.
 */
import { requireExtension } from './context.js';
import { checkFrameSize } from './lifecycle.js';
import { FORMATS, type TargetFormat } from './formats.js';
import { readTexture } from './readback.js';
import type { Resources } from './resources.js';

export type { TargetFormat } from './formats.js';

/** A target's declaration: what it stores, in which space. */
export interface TargetSpec {
  format: TargetFormat;
  /** Channel contents and space, shown in the docs and the debug views. */
  doc: string;
  /**
   * Bilinear filtering for passes that read it with texture() between texels (the separable
   * filter's paired taps). A float target gets it only where the context has
   * OES_texture_float_linear; `Targets.linear` says whether it did. texelFetch ignores it.
   */
  linear?: boolean;
  /** 'half': half the width and height (rounded up), for the half-resolution obscurance. */
  scale?: 'full' | 'half';
}

/** A rectangle of pixels: its lower-left corner (GL order) and its size. */
export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The size of a target of `spec` in a frame of width x height. */
export function targetSize(spec: TargetSpec, width: number, height: number): { width: number; height: number } {
  return spec.scale === 'half' ? { width: Math.ceil(width / 2), height: Math.ceil(height / 2) } : { width, height };
}

export interface Targets<Name extends string> {
  readonly textures: Readonly<Record<Name, WebGLTexture>>;
  /** Whether each target is bilinear-filtered (asked for with `linear` and supported). */
  readonly linear: Readonly<Record<Name, boolean>>;
  readonly width: number;
  readonly height: number;
  /** The size of one target (the frame's, or half of it for a 'half' target). */
  sizeOf(name: Name): { width: number; height: number };
  /** A framebuffer with `colors` as COLOR_ATTACHMENT0.. in order and an optional depth target (all of one scale). */
  framebuffer(colors: readonly Name[], depth?: Name): WebGLFramebuffer;
  /** Re-specifies every texture's storage; returns false (and does nothing) when the size is unchanged. */
  resize(width: number, height: number): boolean;
  /**
   * Reads a colour target back as 4 floats per pixel, rows bottom-up (GL order): float formats
   * as stored, 8-bit ones divided by 255. With `rect`, only that part (in the target's own
   * texels). For tests and the study; it stalls the GPU.
   */
  read(name: Name, rect?: Rect): Float32Array;
}

const STATUS: Record<number, string> = {
  0x8cd6: 'INCOMPLETE_ATTACHMENT',
  0x8cd7: 'INCOMPLETE_MISSING_ATTACHMENT',
  0x8cd9: 'INCOMPLETE_DIMENSIONS',
  0x8cdd: 'UNSUPPORTED',
  0x8d56: 'INCOMPLETE_MULTISAMPLE',
};

/** Throws, naming the framebuffer's attachments, unless `fbo` is complete (or the context is lost). */
function checkComplete(gl: WebGL2RenderingContext, fbo: WebGLFramebuffer, label: string): void {
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) {
    throw new Error(`alchemy-ao: framebuffer [${label}] is not complete: ${STATUS[status] ?? `0x${status.toString(16)}`}`);
  }
}

/**
 * One texture per target, with its sampling state set once. Passes read targets at texel
 * centres (texelFetch, or texture() at the centre): nearest, clamped, no mips; bilinear only
 * where a pass asks for it between texels and the context can filter that format.
 */
function allocateTextures<Name extends string>(gl: WebGL2RenderingContext, resources: Resources, specs: Readonly<Record<Name, TargetSpec>>) {
  const names = Object.keys(specs) as Name[];
  const textures = {} as Record<Name, WebGLTexture>;
  const linear = {} as Record<Name, boolean>;
  const floatLinear = names.some((name) => specs[name].linear && FORMATS[specs[name].format].float) && gl.getExtension('OES_texture_float_linear') !== null;
  for (const name of names) {
    const texture = resources.texture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    linear[name] = Boolean(specs[name].linear) && (!FORMATS[specs[name].format].float || floatLinear);
    const filter = linear[name] ? gl.LINEAR : gl.NEAREST;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, filter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    textures[name] = texture;
  }
  gl.bindTexture(gl.TEXTURE_2D, null);
  return { textures, linear };
}

/** Re-specifies each target's storage for a frame of w x h. */
function specifyStorage<Name extends string>(
  gl: WebGL2RenderingContext,
  specs: Readonly<Record<Name, TargetSpec>>,
  textures: Record<Name, WebGLTexture>,
  w: number,
  h: number,
): void {
  for (const name of Object.keys(specs) as Name[]) {
    const info = FORMATS[specs[name].format];
    const size = targetSize(specs[name], w, h);
    gl.bindTexture(gl.TEXTURE_2D, textures[name]);
    gl.texImage2D(gl.TEXTURE_2D, 0, info.internalFormat, size.width, size.height, 0, info.format, info.type, null);
  }
  gl.bindTexture(gl.TEXTURE_2D, null);
}

/**
 * A framebuffer over `colors` (attachments 0, 1, ... in order, every one drawn to) and, when
 * given, a depth texture, recorded in `resources`. Targets.framebuffer makes its own with it; a
 * pass that writes a target of its own beside one it is handed (the bitmask's masks) makes one
 * too. With `label`, it must be complete now.
 */
export function createFramebuffer(
  gl: WebGL2RenderingContext,
  resources: Resources,
  colors: readonly WebGLTexture[],
  depth?: WebGLTexture,
  label?: string,
): WebGLFramebuffer {
  const fbo = resources.framebuffer();
  gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
  colors.forEach((texture, i) => gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.TEXTURE_2D, texture, 0));
  if (depth !== undefined) gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, depth, 0);
  gl.drawBuffers(colors.map((_, i) => gl.COLOR_ATTACHMENT0 + i));
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  if (label !== undefined) checkComplete(gl, fbo, label);
  return fbo;
}

/**
 * Creates the textures of `specs` and, on demand, framebuffers over them. Requires
 * EXT_color_buffer_float when any target is a float format. Storage is given on the first
 * resize().
 */
export function createTargets<Name extends string>(gl: WebGL2RenderingContext, resources: Resources, specs: Readonly<Record<Name, TargetSpec>>): Targets<Name> {
  const names = Object.keys(specs) as Name[];
  const floats = names.filter((n) => FORMATS[specs[n].format].float);
  if (floats.length) requireExtension(gl, 'EXT_color_buffer_float', `to render to the float targets (${floats.join(', ')})`);
  const { textures, linear } = allocateTextures(gl, resources, specs);
  const framebuffers: { fbo: WebGLFramebuffer; label: string }[] = [];
  let readBuffer: WebGLFramebuffer | undefined;
  let width = 0;
  let height = 0;
  // Each target's size, worked out once per resize: passes ask for it every frame.
  const sizes = {} as Record<Name, { width: number; height: number }>;

  return {
    textures,
    linear,
    get width() {
      return width;
    },
    get height() {
      return height;
    },
    sizeOf: (name) => sizes[name]!,
    framebuffer(colors, depth) {
      const all = [...colors, ...(depth !== undefined ? [depth] : [])];
      if (new Set(all.map((name) => specs[name].scale ?? 'full')).size > 1)
        throw new Error(`alchemy-ao: framebuffer [${colors.join(', ')}] mixes full- and half-size targets`);
      const fbo = createFramebuffer(
        gl,
        resources,
        colors.map((name) => textures[name]),
        depth !== undefined ? textures[depth] : undefined,
      );
      const label = all.join(', ');
      framebuffers.push({ fbo, label });
      if (width > 0) checkComplete(gl, fbo, label);
      return fbo;
    },
    read(name, rect) {
      const format = specs[name].format;
      if (FORMATS[format].depth) throw new Error(`alchemy-ao: target '${name}' is a depth buffer and cannot be read as colour`);
      if (FORMATS[format].integer) throw new Error(`alchemy-ao: target '${name}' holds integer bit masks and cannot be read as colour`);
      readBuffer ??= resources.framebuffer();
      const { x, y, width: w, height: h } = rect ?? { x: 0, y: 0, ...targetSize(specs[name], width, height) };
      return readTexture(gl, readBuffer, textures[name], format, w, h, x, y);
    },
    resize(w, h) {
      if (w === width && h === height) return false;
      checkFrameSize(gl, 'target', w, h);
      specifyStorage(gl, specs, textures, w, h);
      try {
        for (const { fbo, label } of framebuffers) checkComplete(gl, fbo, label);
      } catch (error) {
        // The size that failed is not kept: the targets go back to the last one that worked.
        if (width > 0) specifyStorage(gl, specs, textures, width, height);
        throw error;
      }
      width = w;
      height = h;
      for (const name of names) sizes[name] = targetSize(specs[name], w, h);
      return true;
    },
  };
}

/** A 1 x 1 R8 texture holding `value` (0-255): a constant input for a pass that needs one. */
export function createConstantTexture(gl: WebGL2RenderingContext, resources: Resources, value: number): WebGLTexture {
  const texture = resources.texture();
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 1);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.R8, 1, 1, 0, gl.RED, gl.UNSIGNED_BYTE, new Uint8Array([value]));
  gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
  gl.bindTexture(gl.TEXTURE_2D, null);
  return texture;
}
