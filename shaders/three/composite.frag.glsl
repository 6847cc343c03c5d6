// alchemy-ao/three, composite fragment stage: the obscurance over three's frame, for the
// post-multiply mode (blended DST_COLOR x ZERO, so the frame becomes frame x A) and for the
// "ao" display mode (unblended, the obscurance itself).
// In: alchemyAOMap, r = A (1 = unoccluded), the frame's size; alchemyAOSplit, the window x
// from which on the frame keeps no AO (the "split" display mode; past the width otherwise).
// A multiplies linear radiance. Rendered to the canvas, three's colorspace chunk encodes the
// factor with the output's transfer: for a power-law transfer, encode(c A) = encode(c) encode(A)
// exactly, and sRGB is close to one.

uniform sampler2D alchemyAOMap;
uniform float alchemyAOSplit;

void main() {
  float A = gl_FragCoord.x < alchemyAOSplit ? texelFetch(alchemyAOMap, ivec2(gl_FragCoord.xy), 0).r : 1.0;
  gl_FragColor = vec4(vec3(A), 1.0);
  #include <colorspace_fragment>
}
