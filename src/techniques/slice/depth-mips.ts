/**
 * The depth MIP chain the slice estimators' far steps read (shaders/depth-mips.frag.glsl, read in
 * shaders/chunks/slice.glsl): levels 1 to DEPTH_MIP_LEVELS of the G-buffer's depth, each texel one
 * real G-buffer point (its view z and its pixel) of the block it covers, as RG32UI (fewer levels
 * for a frame too small to have them). The chain's
 * texture is the pass's own, made again when the depth's size changes; level k of the chain is
 * the texture's level k - 1.
 */
import { fullscreenVertex, type FullscreenTriangle } from '../../gl/fullscreen.js';
import { createProgramSlot } from '../../gl/program.js';
import { createResources } from '../../gl/resources.js';
import { bindOutput, type Output } from '../../passes/types.js';
import { depthMipSizes } from './layout.js';
import fragment from '../../../shaders/depth-mips.frag.glsl?raw';

export interface DepthMipChain {
  /** Builds the chain from `depth` (R32F view z, width x height) and answers its texture and its levels (DEPTH_MIP_LEVELS unless the frame is tiny). */
  render(depth: WebGLTexture, width: number, height: number): { readonly texture: WebGLTexture; readonly levels: number };
  dispose(): void;
}

export function createDepthMipChain(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): DepthMipChain {
  const resources = createResources(gl);
  const fromDepth = createProgramSlot(gl, resources, { name: 'depth-mips', vertex: fullscreenVertex, fragment });
  const fromChain = createProgramSlot(gl, resources, { name: 'depth-mips', vertex: fullscreenVertex, fragment });
  const framebuffer = resources.framebuffer();
  // The #defines of the two programs, and the programs themselves, made now: a frame builds no
  // record for them, and a setting switched on later costs no compile in the middle of a frame.
  const FIRST = { FROM_DEPTH: 1 };
  const LATER = { FROM_DEPTH: 0 };
  fromDepth.get(FIRST);
  fromChain.get(LATER);
  /** The chain's texture: storage is immutable, so a new size is a new texture (made at the first frame). */
  let texture: WebGLTexture = resources.texture();
  /** Where each level is drawn (index k - 1 for level k), for the depth size the texture was made for. */
  let outputs: Output[] = [];
  let madeWidth = 0;
  let madeHeight = 0;
  /** What render answers, written when the texture is made again. */
  const chain = { texture, levels: 0 };
  const allocate = (width: number, height: number) => {
    if (madeWidth > 0) {
      resources.release(texture);
      texture = resources.texture();
    }
    const sizes = depthMipSizes(width, height);
    outputs = sizes.map((size) => ({ framebuffer, ...size }));
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, sizes.length, gl.RG32UI, sizes[0]!.width, sizes[0]!.height);
    // Integer textures are read with texelFetch only; NEAREST keeps them complete.
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    [madeWidth, madeHeight] = [width, height];
    chain.texture = texture;
    chain.levels = sizes.length;
  };
  /** Restricts the levels the chain's texture may be sampled at, so a draw into one level never reads it. */
  const levels = (base: number, max: number) => {
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_BASE_LEVEL, base);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, max);
    gl.bindTexture(gl.TEXTURE_2D, null);
  };
  return {
    render(depth, width, height) {
      if (width !== madeWidth || height !== madeHeight) allocate(width, height);
      for (let level = 1; level <= outputs.length; level++) {
        bindOutput(gl, outputs[level - 1]!);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, level - 1);
        if (level === 1) {
          fromDepth.get(FIRST).use({ uDepth: depth });
        } else {
          // Only the level below may be bound for sampling while this one is drawn.
          levels(level - 2, level - 2);
          fromChain.get(LATER).use({ uChain: texture });
        }
        triangle.draw();
      }
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, null, 0);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      levels(0, outputs.length - 1);
      return chain;
    },
    dispose: () => resources.dispose(),
  };
}
