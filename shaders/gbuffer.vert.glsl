#version 300 es
#define SHADER_NAME gbuffer
// G-buffer pass, vertex stage (Rouabeh 2018, §4.3-4.4, pass 1).
// In: model-space position, normal, UV. Out: view-space position and normal (normal matrix =
// inverse transpose of the model-view's upper 3x3), clip-space position.
// MOTION 1 (temporal accumulation, an object that moved): also the vertex's clip position one
// frame ago, through last frame's camera and the object's last model matrix: the fragment stage
// turns it into a motion vector (gbuffer.frag.glsl). MOTION 2 (an object that stayed) needs
// nothing more here: the fragment stage carries its view position into last frame's clip space.
// Defines: MOTION.

layout(location = 0) in vec3 aPosition; // locations fixed here and in src/scene/gpu.ts ATTRIBUTES
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUV;

uniform mat4 uModelView;
uniform mat3 uNormalMatrix;
uniform mat4 uProjection;
#if MOTION == 1
uniform mat4 uPreviousModelViewProjection; // last frame's projection x view x this object's model
out vec4 vPreviousClip;
#endif

out vec3 vViewPosition;
out vec3 vViewNormal;
out vec2 vUV;

void main() {
  vec4 viewPosition = uModelView * vec4(aPosition, 1.0);
  vViewPosition = viewPosition.xyz;
  vViewNormal = uNormalMatrix * aNormal;
  vUV = aUV;
  gl_Position = uProjection * viewPosition;
#if MOTION == 1
  vPreviousClip = uPreviousModelViewProjection * vec4(aPosition, 1.0);
#endif
}
