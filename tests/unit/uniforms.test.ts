import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { defaultParams, settingsProblem, validateParams, withParams } from '../../src/params.js';
import { bilateral2dUniforms, debugViewIndex, lightDirectionWorld, projectionConstants, rangeFade, separableBlurUniforms, shadingUniforms } from '../../src/uniforms.js';
import { alchemyUniforms } from '../../src/techniques/alchemy/uniforms.js';
import { crytekUniforms } from '../../src/techniques/crytek/uniforms.js';
import { SLICE_MAX_STEPS, sliceLayout } from '../../src/techniques/slice/layout.js';
import { gaussianWeights, pairedTaps } from '../../src/sampling/gaussian.js';
import { orbitCamera, orbitEye } from '../../src/scene/camera.js';

const camera = orbitCamera({ target: [0, 0, 0], distance: 10, azimuth: 30, elevation: 20, fovY: 60 }, 1.5, 5);

describe('toUniforms', () => {
  it('folds 2 sigma / N into one constant and passes the rest through (absolute units)', () => {
    const params = withParams(defaultParams(), { relativeToRadius: false, intensity: 0.3, samples: 24, radius: 0.7, bias: 0.01, contrast: 3, epsilon: 2e-4 });
    const u = alchemyUniforms(params);
    expect(u.uIntensityScale).toBeCloseTo((2 * 0.3) / 24, 12);
    expect([u.uRadius, u.uBias, u.uContrast, u.uEpsilon]).toEqual([0.7, 0.01, 3, 2e-4]);
  });

  it('relative to r, scales sigma by r and epsilon by r^2, so a scene scaled by s renders the same with r scaled by s', () => {
    const params = withParams(defaultParams(), { intensity: 0.3, samples: 24, radius: 0.7, epsilon: 2e-4 });
    const u = alchemyUniforms(params);
    expect(u.uIntensityScale).toBeCloseTo((2 * 0.3 * 0.7) / 24, 12);
    expect(u.uEpsilon).toBeCloseTo(2e-4 * 0.49, 15);
    // The estimator's term (v.n + z beta) / (v.v + epsilon) scales as 1 / s when every length
    // does: (2 sigma r / N) times it is unchanged.
    const small = alchemyUniforms(withParams(params, { radius: 0.007 }));
    const s = 0.01;
    const term = (vn: number, vv: number, eps: number) => vn / (vv + eps);
    expect(small.uIntensityScale * term(0.3 * s, 0.2 * s * s, small.uEpsilon)).toBeCloseTo(u.uIntensityScale * term(0.3, 0.2, u.uEpsilon), 12);
  });

  // The GLSL of chunks/kernel.glsl, in TypeScript: project to texture coordinates, and back.
  const toTexture = (c: Float32Array, S: number[]) => {
    const w = c[6]! * S[2]! + c[7]!;
    return [(S[0]! * c[0]! + S[2]! * c[2]! + c[4]!) / w + 0.5, (S[1]! * c[1]! + S[2]! * c[3]! + c[5]!) / w + 0.5];
  };
  const toView = (t: Float32Array, v: Float32Array, uv: number[], z: number) => {
    const w = t[6]! * z + t[7]!;
    return [w * (uv[0]! * v[0]! + v[2]!) + z * v[4]! + v[6]!, w * (uv[1]! * v[1]! + v[3]!) + z * v[5]! + v[7]!, z];
  };
  for (const [name, projection] of [
    ['perspective', mat4.perspective(mat4.create(), 1, 1.5, 0.1, 50)],
    ['off-centre frustum', mat4.frustum(mat4.create(), -0.1, 0.2, -0.05, 0.12, 0.1, 50)],
    ['orthographic', mat4.ortho(mat4.create(), -3, 5, -2, 4, 0.1, 50)],
  ] as const) {
    it(`folds the ${name} projection into constants that agree with the matrix, both ways`, () => {
      const { uToTexture, uToView } = projectionConstants(projection);
      for (const S of [[0.3, -0.2, -2], [-1.5, 1, -7], [2, 2.5, -30]]) {
        const clip = [0, 1, 3].map((r) => projection[r]! * S[0]! + projection[4 + r]! * S[1]! + projection[8 + r]! * S[2]! + projection[12 + r]!);
        const uv = toTexture(uToTexture, S);
        expect(uv[0]).toBeCloseTo(clip[0]! / clip[2]! / 2 + 0.5, 9);
        expect(uv[1]).toBeCloseTo(clip[1]! / clip[2]! / 2 + 0.5, 9);
        const back = toView(uToTexture, uToView, uv, S[2]!);
        for (let i = 0; i < 3; i++) expect(back[i]).toBeCloseTo(S[i]!, 6);
      }
    });
  }

  it('pairs Gaussian taps into bilinear reads that give the same blur', () => {
    for (const [radius, sigma] of [[4, 3], [2, 1.7], [5, 2], [1, 1]] as const) {
      const weights = gaussianWeights(radius, sigma);
      const taps = pairedTaps(weights);
      expect(taps.length).toBe(2 * Math.ceil(radius / 2));
      // A bilinear read at offset o = k + f returns (1 - f) A[k] + f A[k + 1]; summed over the
      // pairs this must reproduce each tap's weight exactly.
      const implied = new Float64Array(radius + 2);
      for (let k = 0; k < taps.length; k += 2) {
        const o = taps[k]!;
        const base = Math.floor(o);
        implied[base] = implied[base]! + taps[k + 1]! * (1 - (o - base));
        implied[base + 1] = implied[base + 1]! + taps[k + 1]! * (o - base);
      }
      for (let i = 1; i <= radius; i++) expect(implied[i]).toBeCloseTo(weights[i]!, 6);
      expect(implied[radius + 1]).toBeCloseTo(0, 9);
    }
  });

  it('gives each filter exactly the uniforms its shader declares', () => {
    const params = withParams(defaultParams(), { blurRadius: 6, blurRangeSigma: 0.5 });
    expect(Object.keys(separableBlurUniforms(params, false)).sort()).toEqual(['uCentreWeight', 'uTaps']);
    expect(Object.keys(separableBlurUniforms(withParams(params, { blurNormalPower: 8 }), true)).sort()).toEqual(['uCentreWeight', 'uDepthTolerance', 'uNormalPower', 'uTaps']);
    expect(Object.keys(separableBlurUniforms(withParams(params, { blurNormalPower: 0 }), true)).sort()).toEqual(['uCentreWeight', 'uDepthTolerance', 'uTaps']);
    expect((separableBlurUniforms(params, false).uTaps as Float32Array).length).toBe(6);
    // The table is built once per setting, not once per frame.
    expect(separableBlurUniforms(params, true).uTaps).toBe(separableBlurUniforms(params, false).uTaps);
    expect(separableBlurUniforms(withParams(params, { blurSigma: 2 }), true).uTaps).not.toBe(separableBlurUniforms(params, true).uTaps);
    const b = bilateral2dUniforms(params);
    expect(b.uRangeFactor).toBeCloseTo(1 / (2 * 0.25), 12);
    // The 2D spatial weights w[|dx|] w[|dy|] over the (2R+1)^2 window sum to 1.
    let total = 0;
    for (let dy = -6; dy <= 6; dy++) for (let dx = -6; dx <= 6; dx++) total += b.uWeights[Math.abs(dx)]! * b.uWeights[Math.abs(dy)]!;
    expect(total).toBeCloseTo(1, 6);
  });

  it('gives Crytek 1/N and its own bias and power', () => {
    const u = crytekUniforms(withParams(defaultParams(), { relativeToRadius: false, samples: 32, crytekBias: 0.05, crytekPower: 3, radius: 0.1 }));
    expect([u.uInvCount, u.uDepthBias, u.uPower, u.uRadius]).toEqual([1 / 32, 0.05, 3, 0.1]);
    expect(crytekUniforms(withParams(defaultParams(), { crytekBias: 0.05, radius: 0.1 })).uDepthBias).toBeCloseTo(0.005, 15);
  });

  it('moves the light into view space as a unit vector', () => {
    const params = withParams(defaultParams(), { lightAzimuth: 0, lightElevation: 90 });
    const u = shadingUniforms(params, camera);
    expect(vec3.length(u.uLightDirection)).toBeCloseTo(1, 6);
    // World up seen from a camera 20 degrees above the horizon: mostly view +y, tilted towards +z.
    const up = vec3.transformMat4(vec3.create(), [0, 1, 0], camera.view);
    const origin = vec3.transformMat4(vec3.create(), [0, 0, 0], camera.view);
    const expected = vec3.normalize(vec3.create(), vec3.subtract(vec3.create(), up, origin));
    for (let i = 0; i < 3; i++) expect(u.uLightDirection[i]).toBeCloseTo(expected[i]!, 5);
    expect(lightDirectionWorld(90, 0)[0]).toBeCloseTo(1, 6);
  });

  it('maps the debug view to its index in the schema', () => {
    expect(debugViewIndex('normals')).toBe(6);
    expect(shadingUniforms(defaultParams(), camera).uAOEnabled).toBe(1);
  });
});

describe('orbit camera', () => {
  it('looks at the target from the stated distance, down view -z', () => {
    const state = { target: [1, 2, 3] as [number, number, number], distance: 7, azimuth: 40, elevation: 25, fovY: 50 };
    const eye = orbitEye(state);
    expect(vec3.distance(eye, state.target)).toBeCloseTo(7, 6);
    const cam = orbitCamera(state, 1, 2);
    const target = vec3.transformMat4(vec3.create(), state.target, cam.view);
    expect(target[0]).toBeCloseTo(0, 5);
    expect(target[1]).toBeCloseTo(0, 5);
    expect(target[2]).toBeCloseTo(-7, 5);
    expect(cam.near).toBeGreaterThan(0);
    expect(cam.far).toBeGreaterThan(7 + 2);
    // The view matrix is rigid, so view-space lengths are world-space lengths.
    const m = mat4.clone(cam.view);
    expect(Math.hypot(m[0]!, m[1]!, m[2]!)).toBeCloseTo(1, 6);
  });
});

describe('the range weight and the GTAO layout', () => {
  const weight = ([a, b]: [number, number], d: number) => Math.min(1, Math.max(0, a - b * d));
  it('weighs occluders 1 up to 3/4 R r, 0 from R r, linearly between, and 1 everywhere with R = 0', () => {
    const params = withParams(defaultParams(), { radius: 2, range: 1.5 });
    const fade = rangeFade(params);
    expect(weight(fade, 0)).toBe(1);
    expect(weight(fade, 0.75 * 3)).toBeCloseTo(1, 12);
    expect(weight(fade, 0.875 * 3)).toBeCloseTo(0.5, 12);
    expect(weight(fade, 3)).toBeCloseTo(0, 12);
    expect(weight(fade, 30)).toBe(0);
    expect(rangeFade(withParams(params, { range: 0 }))).toEqual([1, 0]);
  });

  it('splits N into slices x steps each way, at least one step and at most SLICE_MAX_STEPS', () => {
    const layout = (samples: number, slices: number) => sliceLayout(withParams(defaultParams(), { samples, slices }));
    expect(layout(16, 2)).toEqual({ slices: 2, steps: 4 });
    expect(layout(16, 4)).toEqual({ slices: 4, steps: 2 });
    expect(layout(4, 16)).toEqual({ slices: 16, steps: 1 });
    expect(layout(64, 2)).toEqual({ slices: 2, steps: SLICE_MAX_STEPS });
    expect(layout(32, 3)).toEqual({ slices: 3, steps: 5 });
  });

  it('refuses N past what a slice estimator marches, by every way in, and takes it for a kernel estimator', () => {
    const most = 2 * 2 * SLICE_MAX_STEPS;
    expect(() => withParams(defaultParams(), { samples: most + 1, slices: 2 })).toThrow(new RegExp(`at most ${SLICE_MAX_STEPS} steps a side, so 2 x 2 x ${SLICE_MAX_STEPS} = ${most} reads`));
    expect(() => withParams(defaultParams(), { technique: 'bitmask', samples: 576 })).toThrow(RangeError);
    expect(() => validateParams({ ...defaultParams(), samples: 576 })).toThrow(/lower samples or raise slices/);
    expect(withParams(defaultParams(), { samples: 512, slices: 16 }).samples).toBe(512);
    const kernel = withParams(defaultParams(), { technique: 'alchemy', samples: 576 });
    expect(kernel.samples).toBe(576);
    // A kernel estimator's N turned slice estimator is refused, and the settings stay as they were.
    expect(() => withParams(kernel, { technique: 'gtao' })).toThrow(/'gtao' reads with slices = 2/);
    expect(settingsProblem(withParams(kernel, { technique: 'gtao', slices: 16, samples: 512 }))).toBeUndefined();
  });
});
