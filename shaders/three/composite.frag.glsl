// alchemy-ao/three, composite fragment stage: the obscurance over three's frame, for the
// post-multiply mode (blended DST_COLOR x ZERO, so the frame becomes frame x A) and for the
// "ao" display mode (unblended, the obscurance itself).
// In: alchemyAOMap, r = A (1 = unoccluded), the frame's size; alchemyAOSplit, the window x
// from which on the frame keeps no AO (the "split" display mode; past the width otherwise);
// alchemyAOStrength s, a power on A (s = 0: no AO); alchemyAOColor, the linear colour full
// occlusion fades to. Out: mix(color, 1, A^s), white where A = 1 whatever the colour.
// A multiplies linear radiance. Rendered to the canvas, three's colorspace chunk encodes the
// factor with the output's transfer: for a power-law transfer, encode(c A) = encode(c) encode(A)
// exactly, and sRGB is close to one.

uniform sampler2D alchemyAOMap;
uniform float alchemyAOSplit;
uniform float alchemyAOStrength;
uniform vec3 alchemyAOColor;

void main() {
  float A = gl_FragCoord.x < alchemyAOSplit ? texelFetch(alchemyAOMap, ivec2(gl_FragCoord.xy), 0).r : 1.0;
  // pow(0, s) is undefined for s <= 0 in GLSL: A is kept above 0, and s = 0 gives 1.
  A = pow(max(A, 1e-8), alchemyAOStrength);
  gl_FragColor = vec4(mix(alchemyAOColor, vec3(1.0), A), 1.0);
  #include <colorspace_fragment>
}
