// The sample kernel and the per-pixel rotation, shared by the AO estimators that read a kernel
// (Alchemy, in either sample space, and Crytek).
//
// A kernel point: xyz in the tangent-space unit hemisphere (z along the normal), w its estimator
// weight relative to the uniform estimator (src/sampling/kernel.ts). KERNEL_IN_UNIFORMS 1: the
// points are the uniform array uKernelPoints (a fetch-free read; WebGL2 guarantees room for
// N <= 64 beside the other uniforms); 0: the SAMPLE_COUNT x 1 RGBA32F texture uKernel (any N).
// uNoise: NOISE_SIZE x NOISE_SIZE RG32F, a unit vector in the tangent plane per texel, tiled over
// the screen (Rouabeh 2018, §4.3.3, §4.4.2.2).

#if KERNEL_IN_UNIFORMS
uniform vec4 uKernelPoints[SAMPLE_COUNT];
#else
uniform sampler2D uKernel;
#endif
uniform sampler2D uNoise;
// (cos, sin) of the frame's turn of every tile vector: (1, 0) for a still image; with temporal
// accumulation successive frames turn the kernel by the R2 sequence (src/uniforms.ts), so the
// history averages rotations the tile alone never shows.
uniform vec2 uNoiseTurn;

vec4 kernel_point(int i) {
#if KERNEL_IN_UNIFORMS
  return uKernelPoints[i];
#else
  return texelFetch(uKernel, ivec2(i, 0), 0);
#endif
}

// The noise tile's unit vector at this pixel, (cos, sin) of its rotation angle. uNoise repeats, so
// the tile is read at gl_FragCoord / NOISE_SIZE with no integer modulo.
vec2 kernel_rotation() {
  vec2 v = texture(uNoise, gl_FragCoord.xy / float(NOISE_SIZE)).xy;
  return vec2(v.x * uNoiseTurn.x - v.y * uNoiseTurn.y, v.x * uNoiseTurn.y + v.y * uNoiseTurn.x);
}

// TBN by Gram-Schmidt from the normal and the noise tile's vector at this pixel: the kernel turns
// about the normal by a different angle in each pixel of the tile.
mat3 kernel_tangentBasis(vec3 n) {
  vec3 noise = vec3(kernel_rotation(), 0.0);
  vec3 t = noise - n * dot(noise, n);
  // The noise vector can be parallel to a normal that lies in the view plane: pick another axis.
  if (dot(t, t) < 1e-6) t = abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) - n * n.x : vec3(0.0, 1.0, 0.0) - n * n.y;
  t = normalize(t);
  return mat3(t, cross(n, t), n);
}
