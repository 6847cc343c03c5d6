/**
 * Visibility-bitmask pass: occupied sectors of GTAO's slices (Therrien et al. 2023;
 * shaders/bitmask.frag.glsl). It owns what it keeps between frames: while frames accumulate in a
 * view whose owner can tell that nothing moved (Frame.still, the pipeline), it writes each
 * slice's sector mask beside the obscurance, into one of two mask textures of its own, and in a
 * still view ORs the masks of the frame before into them, so the union grows towards the dense
 * march's. Anything that moved, a cut or a change of settings makes Frame.still false, and the
 * next still frame starts the union again.
 */
import type { FullscreenTriangle } from '../../gl/fullscreen.js';
import { createResources } from '../../gl/resources.js';
import { createFramebuffer, createTargets } from '../../gl/targets.js';
import type { AOPassInputs, Frame, Output, Pass } from '../../passes/types.js';
import { createSlicePass } from '../slice/pass.js';
import { sliceLayout } from '../slice/layout.js';
import { temporalJitter } from '../../uniforms.js';
import { bitmaskUniforms, type BitmaskUniforms } from './uniforms.js';
import fragment from '../../../shaders/bitmask.frag.glsl?raw';

/** What every AO estimator reads (passes/types.ts). */
export type BitmaskInputs = AOPassInputs;

/** Most slices whose sector masks the pass keeps: one 32-bit mask a channel of an rg32ui texel (REFINE_SLICES in the shader). */
export const REFINE_MAX_SLICES = 2;

const MASKS = {
  masks0: { format: 'rg32ui', doc: "the bitmask's sector masks, written on even refining frames (r: slice 1, g: slice 2)" },
  masks1: { format: 'rg32ui', doc: 'as masks0, written on odd refining frames' },
} as const;

/** The bitmask's own #defines, refining or not (made once: the slice pass asks each frame). */
const REFINING = { REFINE: true, REFINE_SLICES: REFINE_MAX_SLICES } as const;
const MARCHING = { REFINE: false, REFINE_SLICES: REFINE_MAX_SLICES } as const;

/** The masks a refining frame reads and writes, written in place each frame. */
interface Refine {
  history: WebGLTexture;
  hasHistory: boolean;
  still: boolean;
}

/** Creates the visibility-bitmask pass (raw visibility from view-space depth and normals); its slices and steps are GTAO's for the same N. */
export function createBitmaskPass(gl: WebGL2RenderingContext, triangle: FullscreenTriangle): Pass<BitmaskInputs> {
  const jitter: [number, number] = [0, 0];
  let scalars: BitmaskUniforms | undefined;
  /** Whether these settings let it keep masks: at full resolution, with few enough slices. */
  let refinable = false;
  const march = createSlicePass<BitmaskInputs & { refine?: Refine }>(gl, triangle, {
    name: 'bitmask',
    fragment,
    configure(settings) {
      scalars = bitmaskUniforms(settings, 0, jitter);
      refinable = settings.resolution === 'full' && sliceLayout(settings).slices <= REFINE_MAX_SLICES;
    },
    defines: ({ refine }) => (refine ? REFINING : MARCHING),
    uniforms: (frameIndex, { refine }) => {
      temporalJitter(frameIndex, jitter);
      return refine ? { ...scalars, uMaskHistory: refine.history, uHasMaskHistory: refine.hasHistory ? 1 : 0, uStill: refine.still ? 1 : 0 } : scalars!;
    },
  });
  // The masks, made when a frame first keeps them and kept until dispose.
  const resources = createResources(gl);
  let masks: ReturnType<typeof createTargets<keyof typeof MASKS>> | undefined;
  /** The framebuffers [the output's texture, masks0] and [..., masks1], for the texture they were made for. */
  let framebuffers: { texture: WebGLTexture; pair: [WebGLFramebuffer, WebGLFramebuffer] } | undefined;
  let write: 0 | 1 = 0;
  /** Whether the last frame grew the union of a still view (the masks `write` does not point at hold it). */
  let grown = false;
  /** What the march reads while it keeps masks, made with the masks and written in place each frame. */
  let refine: Refine | undefined;
  const refineOutput: Output = { framebuffer: null, width: 0, height: 0 };

  const pairFor = (texture: WebGLTexture, targets: NonNullable<typeof masks>): [WebGLFramebuffer, WebGLFramebuffer] => {
    if (framebuffers?.texture === texture) return framebuffers.pair;
    if (framebuffers) for (const fbo of framebuffers.pair) resources.release(fbo);
    const make = (mask: 'masks0' | 'masks1') => createFramebuffer(gl, resources, [texture, targets.textures[mask]], undefined, `the output, ${mask}`);
    framebuffers = { texture, pair: [make('masks0'), make('masks1')] };
    return framebuffers.pair;
  };

  /** Whether this frame keeps masks: accumulating where stillness is known, into a target whose texture it is given, with settings that allow it. */
  const keepsMasks = (inputs: BitmaskInputs, frame: Frame): boolean => frame.still !== undefined && refinable && inputs.output.texture !== undefined;

  return {
    configure: march.configure,
    render(inputs, frame) {
      if (!keepsMasks(inputs, frame)) {
        grown = false;
        march.render(inputs, frame);
        return;
      }
      const { output } = inputs;
      masks ??= createTargets(gl, resources, MASKS);
      refine ??= { history: masks.textures.masks1, hasHistory: false, still: false };
      // A new size re-specifies the masks: what they held is gone.
      if (masks.resize(output.width, output.height)) grown = false;
      const pair = pairFor(output.texture!, masks);
      refine.still = frame.still === true;
      refine.hasHistory = refine.still && grown;
      refine.history = write === 0 ? masks.textures.masks1 : masks.textures.masks0;
      refineOutput.framebuffer = pair[write];
      refineOutput.width = output.width;
      refineOutput.height = output.height;
      refineOutput.region = output.region;
      march.render({ ...inputs, refine, output: refineOutput }, frame);
      write = write === 0 ? 1 : 0;
      grown = refine.still;
    },
    dispose() {
      march.dispose();
      resources.dispose();
    },
  };
}
