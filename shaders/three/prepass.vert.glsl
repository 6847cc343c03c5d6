// alchemy-ao/three, pre-pass vertex stage: the view-space position and normal of every opaque
// surface, as three's own materials place it. three compiles this (as a GLSL3 ShaderMaterial),
// so it writes #version and its prefix; the #include <...> lines are three's shader chunks,
// which is how skinned, morphed, instanced and batched meshes get the same vertices here as in
// the frame, and a logarithmic depth buffer the same depth.
// Out: vAlchemyPosition (view space), vAlchemyNormal (view space, not normalised: zero length
// where the geometry has no normals, and the fragment stage then takes the face's normal), and
// for alpha-tested materials three's map and alpha-map coordinates (uv_vertex).

#include <common>
#include <uv_pars_vertex>
#include <batching_pars_vertex>
#include <morphtarget_pars_vertex>
#include <skinning_pars_vertex>
#include <logdepthbuf_pars_vertex>
#include <clipping_planes_pars_vertex>

out vec3 vAlchemyPosition;
out vec3 vAlchemyNormal;

void main() {
  #include <uv_vertex>
  #include <batching_vertex>
  #include <beginnormal_vertex>
  #include <morphinstance_vertex>
  #include <morphnormal_vertex>
  #include <skinbase_vertex>
  #include <skinnormal_vertex>
  #include <defaultnormal_vertex>
  #include <begin_vertex>
  #include <morphtarget_vertex>
  #include <skinning_vertex>
  #include <project_vertex>
  #include <logdepthbuf_vertex>
  #include <clipping_planes_vertex>
  vAlchemyPosition = mvPosition.xyz;
  vAlchemyNormal = transformedNormal;
}
