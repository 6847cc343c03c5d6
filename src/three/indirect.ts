/**
 * Indirect-only AO: the obscurance reaches three's lit materials as their ambient-occlusion term,
 * so it darkens what three's own aoMap darkens (indirect diffuse, and indirect specular,
 * clearcoat and sheen where the material has them) and leaves direct light as it is.
 *
 * This is the one place where alchemy-ao changes three's shader code. three's `aomap_fragment`
 * chunk is taken from the running three and rewritten: its `#ifdef USE_AOMAP` guard is lifted and
 * its `float ambientOcclusion = ...;` line keeps the material's own aoMap (when it has one) and
 * multiplies alchemy-ao's obscurance in. Everything after that line is three's, so the light the
 * obscurance reaches follows three's version. A three whose chunk lacks that line gets an error
 * that says so, rather than a silently unoccluded frame.
 */
import {
  REVISION,
  ShaderChunk,
  type IUniform,
  type Material,
  type Object3D,
  type Texture,
  type WebGLProgramParametersWithUniforms,
  type WebGLRenderer,
} from 'three';

/** The uniforms every patched material reads. */
export interface IndirectUniforms {
  /** The obscurance, full frame size, r = A. */
  alchemyAOMap: IUniform<Texture | null>;
  /** Window x from which on no AO applies (the split display mode); -1 = none anywhere, so a patched material drawn by any other render is unoccluded. */
  alchemyAOSplit: IUniform<number>;
  /** The power on the obscurance (the pass's strength setting). */
  alchemyAOStrength: IUniform<number>;
}

/** No AO anywhere: what the split uniform holds between a pass's renders. */
export const NOWHERE = -1;

/**
 * One pair of uniform objects for every patched material of every pass. three keeps the uniforms
 * a program was first compiled with and reuses that program for a material whose cache key comes
 * back (a mode switched back, a pass disposed and made again): had each pass its own objects, the
 * program would read the first pass's texture for ever. Each pass writes its obscurance here just
 * before it draws and clears it after (`IndirectPatcher.draw`).
 */
const SHARED: IndirectUniforms = { alchemyAOMap: { value: null }, alchemyAOSplit: { value: NOWHERE }, alchemyAOStrength: { value: 1 } };

const AO_LINE = /^([ \t]*)float\s+ambientOcclusion\s*=\s*([^;]+);/m;
const GUARD = /#ifdef\s+USE_AOMAP/;

/**
 * three's aomap_fragment chunk rewritten to apply the obscurance (see the module comment).
 * Throws when the chunk does not have the shape this rewrite reads.
 */
export function patchAomapChunk(chunk: string, revision: string = REVISION): string {
  const line = AO_LINE.exec(chunk);
  if (!line || !GUARD.test(chunk)) {
    throw new Error(
      `alchemy-ao/three: three r${revision}'s aomap_fragment chunk has no '#ifdef USE_AOMAP' guard around 'float ambientOcclusion = ...;', which indirect-only AO rewrites; use mode 'multiply' with this three version`,
    );
  }
  const [whole, indent, materialTerm] = line as unknown as [string, string, string];
  const replacement = [
    `${indent}#ifdef USE_AOMAP`,
    `${indent}float ambientOcclusion = ${materialTerm};`,
    `${indent}#else`,
    `${indent}float ambientOcclusion = 1.0;`,
    `${indent}#endif`,
    `${indent}if (gl_FragCoord.x < alchemyAOSplit) ambientOcclusion *= pow(max(texelFetch(alchemyAOMap, ivec2(gl_FragCoord.xy), 0).r, 1e-8), alchemyAOStrength);`,
  ].join('\n');
  // The guard goes, so the code after the AO line runs for every patched material; the guard's
  // #endif then closes an #if 1 that stands in for it.
  return chunk.replace(GUARD, '#if 1').replace(whole, replacement);
}

const DECLARATIONS = 'uniform sampler2D alchemyAOMap;\nuniform float alchemyAOSplit;\nuniform float alchemyAOStrength;\n';

/** Whether three gives this material an aoMap term: its lit materials. */
export function receivesIndirectAO(material: Material): boolean {
  const m = material as Material & Record<string, unknown>;
  return m.isMeshStandardMaterial === true || m.isMeshLambertMaterial === true || m.isMeshPhongMaterial === true || m.isMeshToonMaterial === true;
}

interface Original {
  onBeforeCompile: Material['onBeforeCompile'];
  customProgramCacheKey: Material['customProgramCacheKey'];
  /** Whether the app had set each on the material itself (otherwise it was three's, from the prototype). */
  own: { onBeforeCompile: boolean; customProgramCacheKey: boolean };
}

/** A material's patch, shared by every pass that wants it patched: removed when the last lets go. */
interface Patch {
  original: Original;
  owners: Set<IndirectPatcher>;
}

/** Which materials carry the patch, across all passes of this copy of the package. */
const PATCHES = new WeakMap<Material, Patch>();

/** The uniforms three keeps for `material` in `renderer` (those of its current program), if it has drawn it. */
function keptUniforms(renderer: WebGLRenderer, material: Material): Record<string, unknown> | undefined {
  return (renderer.properties.get(material) as { uniforms?: Record<string, unknown> }).uniforms;
}

/**
 * Patches and unpatches materials. A patched material keeps the app's own onBeforeCompile (run
 * first) and program cache key (extended), and gets both back when the last pass that wants it
 * patched lets go (a mode switch, dispose). Nothing of the patch outlives that.
 */
export class IndirectPatcher {
  private readonly mine = new Set<Material>();
  /** The materials this frame wants patched: kept between frames, so update allocates nothing once the scene is steady. */
  private readonly wanted = new Set<Material>();
  private readonly chunk: string;

  constructor(private readonly renderer: WebGLRenderer) {
    this.chunk = patchAomapChunk(ShaderChunk.aomap_fragment);
  }

  /** Patches the lit materials of `scene`'s meshes that `receives` picks, and lets go of the ones that no longer qualify. */
  update(scene: Object3D, receives: (object: Object3D, material: Material) => boolean): void {
    const { wanted } = this;
    wanted.clear();
    scene.traverseVisible((object) => {
      const material = (object as Object3D & { isMesh?: boolean; material?: Material | Material[] }).material;
      if (!(object as { isMesh?: boolean }).isMesh || !material) return;
      if (!Array.isArray(material)) {
        if (receivesIndirectAO(material) && receives(object, material)) wanted.add(material);
        return;
      }
      // three skips a null entry of a material list; so does the patch.
      for (const m of material) if (m && receivesIndirectAO(m) && receives(object, m)) wanted.add(m);
    });
    // Deleting the entry being visited is safe in a Set's iteration.
    for (const material of this.mine) if (!wanted.has(material)) this.release(material);
    for (const material of wanted) if (!this.mine.has(material)) this.acquire(material);
  }

  /** Runs `render` with `texture` as the obscurance of every patched material, raised to `strength`, applied left of window x `split`. */
  draw(texture: Texture, split: number, strength: number, render: () => void): void {
    SHARED.alchemyAOMap.value = texture;
    SHARED.alchemyAOSplit.value = split;
    SHARED.alchemyAOStrength.value = strength;
    try {
      render();
    } finally {
      SHARED.alchemyAOSplit.value = NOWHERE;
      SHARED.alchemyAOMap.value = null;
    }
  }

  /** How many materials this patcher holds patched now. */
  get size(): number {
    return this.mine.size;
  }

  /** Lets go of every material (each gets its own shader back once no other pass holds it). */
  clear(): void {
    for (const material of this.mine) this.release(material);
  }

  private acquire(material: Material): void {
    let patch = PATCHES.get(material);
    if (!patch) {
      patch = { original: install(material, this.chunk), owners: new Set() };
      PATCHES.set(material, patch);
      // three reuses a program it compiled for this material before (this cache key, an earlier
      // patch) with the uniforms of whatever program it compiled last: put ours there too, so the
      // reused program finds them.
      const kept = keptUniforms(this.renderer, material);
      if (kept) Object.assign(kept, SHARED);
    }
    patch.owners.add(this);
    this.mine.add(material);
  }

  private release(material: Material): void {
    this.mine.delete(material);
    const patch = PATCHES.get(material);
    if (!patch) return;
    patch.owners.delete(this);
    if (patch.owners.size > 0) return;
    PATCHES.delete(material);
    uninstall(material, patch.original);
    const kept = keptUniforms(this.renderer, material);
    if (kept) for (const name of Object.keys(SHARED)) delete kept[name];
  }
}

function install(material: Material, chunk: string): Original {
  const has = (key: string) => Object.prototype.hasOwnProperty.call(material, key);
  const original: Original = {
    onBeforeCompile: material.onBeforeCompile,
    customProgramCacheKey: material.customProgramCacheKey,
    own: { onBeforeCompile: has('onBeforeCompile'), customProgramCacheKey: has('customProgramCacheKey') },
  };
  material.onBeforeCompile = function (this: Material, shader: WebGLProgramParametersWithUniforms, renderer: WebGLRenderer) {
    original.onBeforeCompile.call(this, shader, renderer);
    if (!shader.fragmentShader.includes('#include <aomap_fragment>')) return;
    shader.uniforms.alchemyAOMap = SHARED.alchemyAOMap;
    shader.uniforms.alchemyAOSplit = SHARED.alchemyAOSplit;
    shader.uniforms.alchemyAOStrength = SHARED.alchemyAOStrength;
    shader.fragmentShader = DECLARATIONS + shader.fragmentShader.replace('#include <aomap_fragment>', chunk);
  };
  material.customProgramCacheKey = function (this: Material) {
    return `${original.customProgramCacheKey.call(this)}|alchemy-ao indirect`;
  };
  material.needsUpdate = true;
  return original;
}

function uninstall(material: Material, original: Original): void {
  const m = material as unknown as Record<string, unknown>;
  if (original.own.onBeforeCompile) material.onBeforeCompile = original.onBeforeCompile;
  else delete m.onBeforeCompile;
  if (original.own.customProgramCacheKey) material.customProgramCacheKey = original.customProgramCacheKey;
  else delete m.customProgramCacheKey;
  material.needsUpdate = true;
}
