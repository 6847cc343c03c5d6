import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { defaultParams, withParams } from '../../src/params.js';
import { alchemyUniforms, bilateral2dUniforms, crytekUniforms, lightDirectionWorld, separableBlurUniforms, shadingUniforms } from '../../src/uniforms.js';
import { orbitCamera, orbitEye } from '../../src/scene/camera.js';

const camera = orbitCamera({ target: [0, 0, 0], distance: 10, azimuth: 30, elevation: 20, fovY: 60 }, 1.5, 5);

describe('toUniforms', () => {
  it('folds 2 sigma / N into one constant and passes the rest through', () => {
    const params = withParams(defaultParams(), { intensity: 0.3, samples: 24, radius: 0.7, bias: 0.01, contrast: 3, epsilon: 2e-4 });
    const u = alchemyUniforms(params, camera);
    expect(u.uIntensityScale).toBeCloseTo((2 * 0.3) / 24, 12);
    expect([u.uRadius, u.uBias, u.uContrast, u.uEpsilon]).toEqual([0.7, 0.01, 3, 2e-4]);
    expect(u.uProjection).toBe(camera.projection);
  });

  it('gives each filter exactly the uniforms its shader declares', () => {
    const params = withParams(defaultParams(), { blurRadius: 6, blurRangeSigma: 0.5 });
    expect(Object.keys(separableBlurUniforms(params, false))).toEqual(['uWeights']);
    expect(Object.keys(separableBlurUniforms(params, true)).sort()).toEqual(['uDepthTolerance', 'uNormalPower', 'uWeights']);
    expect((separableBlurUniforms(params, false).uWeights as Float32Array).length).toBe(7);
    // The table is built once per setting, not once per frame.
    expect(separableBlurUniforms(params, true).uWeights).toBe(separableBlurUniforms(params, false).uWeights);
    expect(separableBlurUniforms(withParams(params, { blurSigma: 2 }), true).uWeights).not.toBe(separableBlurUniforms(params, true).uWeights);
    const b = bilateral2dUniforms(params);
    expect(b.uRangeFactor).toBeCloseTo(1 / (2 * 0.25), 12);
    // The 2D spatial weights w[|dx|] w[|dy|] over the (2R+1)^2 window sum to 1.
    let total = 0;
    for (let dy = -6; dy <= 6; dy++) for (let dx = -6; dx <= 6; dx++) total += b.uWeights[Math.abs(dx)]! * b.uWeights[Math.abs(dy)]!;
    expect(total).toBeCloseTo(1, 6);
  });

  it('gives Crytek 1/N and its own bias and power', () => {
    const u = crytekUniforms(withParams(defaultParams(), { samples: 32, crytekBias: 0.05, crytekPower: 3, radius: 0.1 }), camera);
    expect([u.uInvCount, u.uDepthBias, u.uPower, u.uRadius]).toEqual([1 / 32, 0.05, 3, 0.1]);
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
    expect(shadingUniforms(withParams(defaultParams(), { debugView: 'normals' }), camera).uView).toBe(5);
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
