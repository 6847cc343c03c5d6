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
import { bindOutput } from '../../passes/types.js';
import { depthMipSizes } from './layout.js';
import fragment from '../../../shaders/depth-mips.frag.glsl?raw';


export interface DepthMipChain {
  /** Builds the chain from `depth` (R32F view z, width x height) and answers its texture and its levels (DEPTH_MIP_LEVELS unless the frame is tiny). */
  render(depth: WebGLTexture, width: number, height: number): { texture: WebGLTexture; levels: number };
  dispose(): void;
}

export function createDepthMipChain(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): DepthMipChain {
  const resources = createResources(gl);
  const fromDepth = createProgramSlot(gl, resources, { name: 'depth-mips', vertex: fullscreenVertex, fragment });
  const fromChain = createProgramSlot(gl, resources, { name: 'depth-mips', vertex: fullscreenVertex, fragment });
  const framebuffer = resources.framebuffer();
  // Built now, not at the first frame that turns the chain on: a setting switched on later then
  // costs no compile in the middle of a frame, and the pass holds the same GL objects throughout.
  fromDepth.get({ FROM_DEPTH: 1 });
  fromChain.get({ FROM_DEPTH: 0 });
  /** The chain's texture: storage is immutable, so a new size is a new texture (made at the first frame). */
  let texture: WebGLTexture = resources.texture();
  /** The chain's level sizes (index k - 1 for level k), for the depth size it was made for. */
  let sizes: { width: number; height: number }[] = [];
  let madeFor = '';
  const allocate = (width: number, height: number) => {
    if (madeFor !== '') {
      resources.release(texture);
      texture = resources.texture();
    }
    sizes = depthMipSizes(width, height);
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, sizes.length, gl.RG32UI, sizes[0]!.width, sizes[0]!.height);
    // Integer textures are read with texelFetch only; NEAREST keeps them complete.
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST_MIPMAP_NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.bindTexture(gl.TEXTURE_2D, null);
    madeFor = `${width}x${height}`;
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
      if (madeFor !== `${width}x${height}`) allocate(width, height);
      const chain = texture;
      for (let level = 1; level <= sizes.length; level++) {
        gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, chain, level - 1);
        bindOutput(gl, { framebuffer, ...sizes[level - 1]! });
        if (level === 1) {
          fromDepth.get({ FROM_DEPTH: 1 }).use({ uDepth: depth });
        } else {
          // Only the level below may be bound for sampling while this one is drawn.
          levels(level - 2, level - 2);
          fromChain.get({ FROM_DEPTH: 0 }).use({ uChain: chain });
        }
        triangle.draw();
      }
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, null, 0);
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
      levels(0, sizes.length - 1);
      return { texture: chain, levels: sizes.length };
    },
    dispose: () => resources.dispose(),
  };
}
