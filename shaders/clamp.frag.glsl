#version 300 es
#define SHADER_NAME clamp
// The AO-only mode's last step when no filter ran: the raw estimate, copied into the R8 target
// clamped to [0, 1], the range its texture promises. The slice estimators leave their quadrature
// unclamped (a pixel's few slices can sum past 1, and the filter's average of them is what
// converges: gtao.frag.glsl), which only a filter may average; without one, a value past 1 would
// brighten an app's ambient term.
// In: uAO (r: obscurance). Out: r clamped to [0, 1].
precision highp float;

uniform sampler2D uAO;

out float oObscurance;

void main() {
  oObscurance = clamp(texelFetch(uAO, ivec2(gl_FragCoord.xy), 0).r, 0.0, 1.0);
}
