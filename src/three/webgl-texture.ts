/**
 * The one private three.js field alchemy-ao reads: the WebGLTexture behind a render target's
 * texture, which three keeps in `renderer.properties.get(texture).__webglTexture` and offers no
 * public getter for. alchemy-ao's passes read the pre-pass's view z and normals through it.
 * (The other direction is public: three samples alchemy-ao's obscurance as an ExternalTexture.)
 * tests/browser/three-pass.test.ts checks it on every three version of the supported range, and
 * a three that renames it gets this error instead of a black frame.
 */
import { REVISION, type Texture, type WebGLRenderer } from 'three';

/** The three versions the pass is tested on (package.json's peerDependencies say the same). */
export const THREE_RANGE = '>=0.180.0 <0.188.0';

export function webglTextureOf(renderer: WebGLRenderer, texture: Texture): WebGLTexture {
  const handle = (renderer.properties.get(texture) as { __webglTexture?: unknown }).__webglTexture;
  if (typeof WebGLTexture === 'undefined' || !(handle instanceof WebGLTexture)) {
    throw new Error(
      `alchemy-ao/three: three r${REVISION} keeps no WebGLTexture at renderer.properties.get(texture).__webglTexture after rendering into it; alchemy-ao/three supports three ${THREE_RANGE}`,
    );
  }
  return handle;
}
