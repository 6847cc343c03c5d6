/**
 * The glTF fixtures the loader is tested on, written with glTF-Transform (the library the loader
 * reads them with, so the files are what a well-behaved exporter writes): a floor with a
 * texture-mapped base colour (a red/blue checker, so a test can see the texture) and two boxes,
 * one placed by a node with a translation, a rotation and a scale. As .gltf with a separate .bin
 * and .png, and as one .glb (and quantized, as another). `npm run generate` writes them to tests/fixtures/gltf/;
 * tests/unit/gltf.test.ts fails when the committed files differ from what this writes.
 */
import { Document, type Material, type Node } from '@gltf-transform/core';
import { KHRMeshQuantization } from '@gltf-transform/extensions';
import { PNG } from 'pngjs';

/** An 8 x 8 checker of 2 x 2 red and blue squares. */
export function checkerPng(): Uint8Array {
  const png = new PNG({ width: 8, height: 8 });
  for (let y = 0; y < 8; y++) {
    for (let x = 0; x < 8; x++) {
      const red = ((x >> 1) + (y >> 1)) % 2 === 0;
      png.data.set(red ? [220, 40, 30, 255] : [30, 60, 220, 255], (y * 8 + x) * 4);
    }
  }
  return new Uint8Array(PNG.sync.write(png, { colorType: 6 }));
}

/** A box of half extents `h` centred at the origin: 24 vertices (flat normals), 12 triangles. */
function box(document: Document, material: Material, h: [number, number, number], name: string): Node {
  const positions: number[] = [];
  const normals: number[] = [];
  const uvs: number[] = [];
  const indices: number[] = [];
  for (const axis of [0, 1, 2]) {
    for (const sign of [-1, 1]) {
      const u = (axis + 1) % 3;
      const v = (axis + 2) % 3;
      const base = positions.length / 3;
      for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]] as const) {
        const p = [0, 0, 0];
        p[axis] = sign * h[axis]!;
        p[u] = a * h[u]!;
        p[v] = b * h[v]!;
        positions.push(...p);
        const n = [0, 0, 0];
        n[axis] = sign;
        normals.push(...n);
        uvs.push((a + 1) / 2, (b + 1) / 2);
      }
      // Counter-clockwise seen from outside.
      if (sign > 0) indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
      else indices.push(base, base + 2, base + 1, base, base + 3, base + 2);
    }
  }
  const buffer = document.getRoot().listBuffers()[0]!;
  const primitive = document
    .createPrimitive()
    .setAttribute('POSITION', document.createAccessor().setType('VEC3').setArray(new Float32Array(positions)).setBuffer(buffer))
    .setAttribute('NORMAL', document.createAccessor().setType('VEC3').setArray(new Float32Array(normals)).setBuffer(buffer))
    .setAttribute('TEXCOORD_0', document.createAccessor().setType('VEC2').setArray(new Float32Array(uvs)).setBuffer(buffer))
    .setIndices(document.createAccessor().setType('SCALAR').setArray(new Uint16Array(indices)).setBuffer(buffer))
    .setMaterial(material);
  return document.createNode(name).setMesh(document.createMesh(name).addPrimitive(primitive));
}

/** The fixture scene: a 4 m textured floor (its top at y = 0), a 1 m box on it, and a second box placed by its node's transform. */
export function fixtureDocument(binName: string, textureName: string): Document {
  const document = new Document();
  document.createBuffer('data').setURI(binName);
  const texture = document.createTexture('checker').setImage(checkerPng()).setMimeType('image/png').setURI(textureName);
  const floor = document.createMaterial('floor').setBaseColorFactor([1, 1, 1, 1]).setBaseColorTexture(texture).setRoughnessFactor(0.9).setMetallicFactor(0);
  const grey = document.createMaterial('box').setBaseColorFactor([0.6, 0.6, 0.6, 1]).setRoughnessFactor(0.5).setMetallicFactor(0);
  const scene = document.createScene('fixture');
  scene.addChild(box(document, floor, [2, 0.05, 2], 'floor').setTranslation([0, -0.05, 0]));
  scene.addChild(box(document, grey, [0.5, 0.5, 0.5], 'box').setTranslation([-0.8, 0.5, -0.8]));
  // Half-size, turned 45 degrees about y, standing on the floor: the node's matrix must be applied.
  scene.addChild(box(document, grey, [0.5, 0.5, 0.5], 'turned box').setTranslation([0.9, 0.25, 0.6]).setRotation([0, Math.sin(Math.PI / 8), 0, Math.cos(Math.PI / 8)]).setScale([0.5, 0.5, 0.5]));
  document.getRoot().setDefaultScene(scene);
  return document;
}

/**
 * The fixture scene with its vertex data quantized as KHR_mesh_quantization allows (required):
 * positions as 16-bit integers in millimetres, scaled back to metres by a node of their own;
 * normals as normalized 8-bit and texture coordinates as normalized 16-bit integers. What a
 * quantizing exporter (gltfpack, glTF-Transform's quantize) writes.
 */
export function quantizedDocument(): Document {
  const document = fixtureDocument('boxes.bin', 'checker.png');
  document.createExtension(KHRMeshQuantization).setRequired(true);
  const buffer = document.getRoot().listBuffers()[0]!;
  for (const node of document.getRoot().listNodes()) {
    const mesh = node.getMesh();
    if (!mesh) continue;
    for (const primitive of mesh.listPrimitives()) {
      const convert = (name: string, make: (values: Float32Array) => { array: Int16Array | Int8Array | Uint16Array; normalized: boolean }) => {
        const old = primitive.getAttribute(name)!;
        const { array, normalized } = make(old.getArray() as Float32Array);
        primitive.setAttribute(name, document.createAccessor().setType(old.getType()).setArray(array).setNormalized(normalized).setBuffer(buffer));
        old.dispose();
      };
      convert('POSITION', (v) => ({ array: Int16Array.from(v, (x) => Math.round(x * 1000)), normalized: false }));
      convert('NORMAL', (v) => ({ array: Int8Array.from(v, (x) => Math.round(x * 127)), normalized: true }));
      convert('TEXCOORD_0', (v) => ({ array: Uint16Array.from(v, (x) => Math.round(x * 65535)), normalized: true }));
    }
    // The millimetres back to metres: the mesh moves to a child node scaled by 1 / 1000.
    node.addChild(document.createNode(`${node.getName()} (dequantized)`).setScale([0.001, 0.001, 0.001]).setMesh(mesh));
    node.setMesh(null);
  }
  return document;
}
