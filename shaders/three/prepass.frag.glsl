// alchemy-ao/three, pre-pass fragment stage: the G-buffer the obscurance reads, written by three
// into a two-target render target.
// Out: location 0 RGBA8, the unit view-space normal packed as n * 0.5 + 0.5; location 1 R32F,
// view-space z (negative in front of the camera; the target is cleared to 0 = background).
// View z is written rather than read back from the depth buffer, so a logarithmic or reversed
// depth buffer changes nothing downstream. The normal is the interpolated vertex normal, or,
// where the geometry has none, the face normal from the position's screen derivatives,
// n = dP/dx x dP/dy (alchemy-ao's prepare pass turns every normal to face the camera).
// An alpha-tested material (alphaTest with a map or an alphaMap: foliage, fences) cuts its shape
// here as three's own alphatest_fragment cuts it in the frame: alpha = opacity x map.a x
// alphaMap.g, discarded below alphaTest. Without USE_ALPHATEST those chunks are empty.

#include <logdepthbuf_pars_fragment>
#include <clipping_planes_pars_fragment>
#include <uv_pars_fragment>
#include <map_pars_fragment>
#include <alphamap_pars_fragment>
#include <alphatest_pars_fragment>

uniform float uOpacity;

in vec3 vAlchemyPosition;
in vec3 vAlchemyNormal;

layout(location = 0) out highp vec4 oNormal;
layout(location = 1) out highp vec4 oViewZ;

void main() {
  #include <clipping_planes_fragment>
  #ifdef USE_ALPHATEST
  vec4 diffuseColor = vec4(1.0, 1.0, 1.0, uOpacity);
  #include <map_fragment>
  #include <alphamap_fragment>
  #include <alphatest_fragment>
  #endif
  #include <logdepthbuf_fragment>
  vec3 n = vAlchemyNormal;
  if (!(dot(n, n) > 1e-20)) n = cross(dFdx(vAlchemyPosition), dFdy(vAlchemyPosition));
  n = normalize(n);
  oNormal = vec4(n * 0.5 + 0.5, 1.0);
  oViewZ = vec4(vAlchemyPosition.z, 0.0, 0.0, 1.0);
}
