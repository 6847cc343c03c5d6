/**
 * Checks a texture an app hands over (the AO-only mode's depth and normals) once, when it is
 * first seen or the sizes change, not every frame: WebGL cannot ask a texture its format or size,
 * so the texture is attached to a scratch framebuffer beside a target of the expected size, and
 * completeness says the rest (WebGL reports attachments of different sizes as
 * INCOMPLETE_DIMENSIONS). Every binding it touches is put back.
 */

/** What the texture must be. */
export type InputRole =
  /** A depth buffer (DEPTH_COMPONENT16/24/32F, or DEPTH24_STENCIL8), read with texelFetch. */
  | 'depth'
  /** A float colour texture whose r is view z (R16F/R32F/RGBA16F/RGBA32F). */
  | 'view-z'
  /** A normalised or float colour texture (RGBA8, RGBA16F, ...), xyz the view-space normal. */
  | 'normal'
  /** A float colour texture (RGBA16F/RGBA32F): rg the texture-coordinate motion, b last frame's view z. */
  | 'motion';

const STATUS: Record<number, string> = {
  0x8cd6: 'not a format that can be attached this way, or it has no storage (texImage2D / texStorage2D was never called)',
  0x8cd7: 'it has no storage',
  0x8cd9: 'its size is not the size the AO was created or resized to',
  0x8cdd: 'its format is not supported here',
};

/**
 * Throws TypeError naming `name` and what is wrong, unless `texture` is a live texture of `gl`
 * fit for `role` and of `reference`'s size (`reference`: one of our own targets, colour-renderable,
 * at the size the input must have).
 */
export function checkInputTexture(
  gl: WebGL2RenderingContext,
  scratch: WebGLFramebuffer,
  reference: WebGLTexture,
  texture: unknown,
  role: InputRole,
  name: string,
): void {
  const fail = (why: string): never => {
    throw new TypeError(`alchemy-ao: AOOnly.render input '${name}': ${why}`);
  };
  if (typeof WebGLTexture !== 'undefined' && !(texture instanceof WebGLTexture))
    fail(`must be a WebGLTexture, got ${texture === null ? 'null' : typeof texture}`);
  // False for a deleted texture, one of another context, and one never bound (so never made).
  if (!gl.isTexture(texture as WebGLTexture)) fail('is not a live texture of this context (deleted, never bound, or made on another context)');
  const tex = texture as WebGLTexture;
  const unit = gl.getParameter(gl.ACTIVE_TEXTURE) as number;
  gl.activeTexture(gl.TEXTURE0);
  const bound = gl.getParameter(gl.TEXTURE_BINDING_2D) as WebGLTexture | null;
  gl.bindTexture(gl.TEXTURE_2D, tex);
  // A texture made for another target (a cube map) does not bind to TEXTURE_2D.
  const is2d = gl.getParameter(gl.TEXTURE_BINDING_2D) === tex;
  const min = gl.getTexParameter(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER) as number;
  const mag = gl.getTexParameter(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER) as number;
  const compare = gl.getTexParameter(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE) as number;
  gl.bindTexture(gl.TEXTURE_2D, bound);
  gl.activeTexture(unit);
  if (!is2d) fail('is not a 2D texture');
  const mips: number[] = [gl.NEAREST_MIPMAP_NEAREST, gl.NEAREST_MIPMAP_LINEAR, gl.LINEAR_MIPMAP_NEAREST, gl.LINEAR_MIPMAP_LINEAR];
  if (mips.includes(min))
    fail('has a mipmap minification filter (the default); set TEXTURE_MIN_FILTER to NEAREST: without mip levels the texture is incomplete and reads as 0');
  if (role !== 'normal' && (min !== gl.NEAREST || mag !== gl.NEAREST))
    fail(
      `is LINEAR-filtered; ${role === 'motion' ? 'motion vectors' : 'depth'} must be NEAREST (a depth texture is incomplete with LINEAR, and values between texels mean nothing)`,
    );
  if (role === 'depth' && compare !== gl.NONE) fail('has TEXTURE_COMPARE_MODE set (a shadow-map sampler); set it to NONE');

  const previous = gl.getParameter(gl.FRAMEBUFFER_BINDING) as WebGLFramebuffer | null;
  gl.bindFramebuffer(gl.FRAMEBUFFER, scratch);
  const attachment = role === 'depth' ? gl.DEPTH_ATTACHMENT : gl.COLOR_ATTACHMENT0;
  const referenceAt = role === 'depth' ? gl.COLOR_ATTACHMENT0 : gl.COLOR_ATTACHMENT1;
  gl.framebufferTexture2D(gl.FRAMEBUFFER, attachment, gl.TEXTURE_2D, tex, 0);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, referenceAt, gl.TEXTURE_2D, reference, 0);
  const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
  const type =
    status === gl.FRAMEBUFFER_COMPLETE && role !== 'depth'
      ? (gl.getFramebufferAttachmentParameter(gl.FRAMEBUFFER, attachment, gl.FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE) as number)
      : 0;
  gl.framebufferTexture2D(gl.FRAMEBUFFER, attachment, gl.TEXTURE_2D, null, 0);
  gl.framebufferTexture2D(gl.FRAMEBUFFER, referenceAt, gl.TEXTURE_2D, null, 0);
  gl.bindFramebuffer(gl.FRAMEBUFFER, previous);
  if (status !== gl.FRAMEBUFFER_COMPLETE) {
    const expected =
      role === 'depth'
        ? 'a depth texture (DEPTH_COMPONENT16/24/32F)'
        : role === 'view-z'
          ? 'a float texture (R32F)'
          : role === 'motion'
            ? 'a float texture (RGBA16F)'
            : 'a colour texture (RGBA8)';
    fail(`${STATUS[status] ?? `framebuffer status 0x${status.toString(16)}`}; expected ${expected} of the AO's size`);
  }
  if (type === gl.INT || type === gl.UNSIGNED_INT) fail('is an integer texture; a sampler2D cannot read it');
  if (role === 'view-z' && type !== gl.FLOAT) fail("must be a float texture (R32F or R16F) holding view z with depthEncoding 'view-z'");
  if (role === 'motion' && type !== gl.FLOAT) fail('must be a float texture (RGBA16F or RGBA32F): motion vectors are fractions of a texel');
}
