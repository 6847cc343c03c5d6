// Colour-space helpers. Shading happens in linear RGB; the canvas expects sRGB-encoded values.

vec3 color_linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}
