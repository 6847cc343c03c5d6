/**
 * One sentence per setting of the schema (src/params.ts), as a user reads it in the panel's
 * tooltip, the README and docs/parameters.md. Apart from the schema so that an app's bundle,
 * which validates settings but never explains them, carries none of this prose; typed over the
 * schema's names, so a setting without its sentence does not compile.
 */
import type { ParamName } from './params.js';
import { KERNEL_DOCS } from './techniques/kernel/docs.js';
import { SLICE_DOCS } from './techniques/slice/docs.js';
import { SLICE_MAX_STEPS } from './techniques/slice/layout.js';
import { ALCHEMY_DOCS } from './techniques/alchemy/docs.js';
import { CRYTEK_DOCS } from './techniques/crytek/docs.js';
import { GTAO_DOCS } from './techniques/gtao/docs.js';
import { BITMASK_DOCS } from './techniques/bitmask/docs.js';
import { RAYTRACED_DOCS } from './techniques/raytraced/docs.js';

/**
 * The shared settings' sentences; the estimators' are merged in below by a call marked pure. (An
 * object spread may run getters, so an app's bundler keeps a bare spread, and every sentence it
 * spreads, even where nothing reads PARAM_DOCS; an unused pure call it drops.)
 */
const SHARED_DOCS = {
  technique:
    "Screen-space AO estimator: Alchemy ambient obscurance (McGuire et al. 2011), Crytek SSAO (Mittring 2007), horizon-based GTAO (Jimenez et al. 2016), the visibility bitmask (Therrien et al. 2023), which counts occupied sectors of each slice instead of keeping a horizon, so thin occluders let light pass and accumulated frames converge; or ray-traced AO, rays against the scene's triangles (the definition itself, where the screen cannot see: it needs a ray scene, alchemy-ao/raytraced).",
  samples: `Alchemy's and Crytek's kernel points per pixel; GTAO's and the bitmask's depth reads, N / (2 slices) steps along each side of each slice, rounded and at least 1: at most ${SLICE_MAX_STEPS} steps a side, so an N past 2 x slices x ${SLICE_MAX_STEPS} is refused with those techniques (the demo's panel shows the reads).`,
  resolution:
    'half: the AO and its filter run at half width and height on a subsampled G-buffer, then a depth-aware upsample brings the obscurance back to full size.',
  guardBand:
    "The G-buffer is drawn this fraction of the viewport's height past every edge (rounded to whole 4-pixel tiles), so occluders just off screen count; the AO and its filter still run only over the viewport (SAO's guard band). The full pipeline only: the AO-only mode and the three.js passes read a depth buffer the size of the viewport.",
  radius:
    "World-space sampling radius, in scene units: any positive length, so a scene in millimetres or kilometres takes its own (the panel's slider follows the loaded scene's size).",
  range:
    "Halo suppression: an occluder farther than R r from the shaded point counts nothing, its weight falling linearly from 1 at 3/4 R r (Crytek keeps its own depth-range check beside it); the bitmask cuts each sample's slab at R r exactly, as the truth's rays stop at r. 0 = no limit, the estimators as their papers and the thesis wrote them.",
  filter:
    "Denoising filter on the raw AO: none; the thesis' 2D bilateral (range on AO); a separable depth- and normal-aware bilateral; a separable Gaussian; the 4x4 box.",
  blurRadius:
    "Taps either side of the centre, per direction for the separable filters and per axis for the 2D bilateral (a #define). The thesis' Gaussian kernel size 8 is radius 4.",
  blurSigma: "Spatial standard deviation of the Gaussian and bilateral filters, in pixels (the thesis' Gaussian 'strength').",
  blurRangeSigma: "2D bilateral only: standard deviation of the range term on AO differences. The thesis' 3 makes it flat, i.e. a Gaussian.",
  blurDepthTolerance: "Separable bilateral only: relative depth difference at which a neighbour's weight falls to 1/e.",
  blurNormalPower: "Separable bilateral only: exponent on the normals' dot product in the blur weight; 0 ignores normals (and reads none).",
  temporal:
    "Temporal accumulation: the kernel turns every frame, and the filtered obscurance is blended with last frame's, reprojected through motion vectors (the camera's and each object's), rejected where depth or normal disagree and clamped to this frame's neighbourhood.",
  temporalBlend:
    'With temporal: the weight of the newest frame once the history has filled (a running mean over the first 1 / alpha frames, then exponential); 1 keeps no history.',
  aoEnabled: 'Multiply the ambient term by the AO (off: ambient is unoccluded).',
  ambient: 'Ambient light colour, multiplied by the albedo and the AO.',
  lightColor: 'Directional light colour (Id = Is), multiplied by Kd and Ks.',
  lightAzimuth: 'Direction the light comes from, degrees about the world up axis.',
  lightElevation: 'Angle of the light above the horizon, degrees.',
  debugView:
    "Which buffer is shown: the final frame, the final frame split (AO left of the centre, none right of it, as the three.js pass's split display mode), the AO after or before the filter, clay (every surface one light grey, lit as the frame is, with the AO on its ambient term), or a G-buffer channel.",
};

export const PARAM_DOCS: { readonly [K in ParamName]: string } = /* @__PURE__ */ Object.assign(
  {},
  SHARED_DOCS,
  KERNEL_DOCS,
  SLICE_DOCS,
  ALCHEMY_DOCS,
  CRYTEK_DOCS,
  GTAO_DOCS,
  BITMASK_DOCS,
  RAYTRACED_DOCS,
);
