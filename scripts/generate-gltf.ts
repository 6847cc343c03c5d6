/**
 * Writes the glTF fixtures (scripts/gltf-fixtures.ts) to tests/fixtures/gltf/: boxes.gltf with
 * boxes.bin and checker.png beside it, boxes.glb with everything inside, and broken.glb (that GLB
 * cut short), boxes-meshopt.glb (its data meshopt-compressed) and boxes-quantized.glb (its vertex
 * data quantized: KHR_mesh_quantization). Run by `npm run generate`.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { NodeIO } from '@gltf-transform/core';
import { EXTMeshoptCompression, KHRMeshQuantization } from '@gltf-transform/extensions';
import { MeshoptEncoder } from 'meshoptimizer/encoder';
import { repoRoot } from '../harness/paths.js';
import { fixtureDocument, quantizedDocument } from './gltf-fixtures.js';

export const GLTF_FIXTURES = join(repoRoot, 'tests/fixtures/gltf');

/** The fixture files by name, as this script writes them. */
export async function gltfFixtureFiles(): Promise<Record<string, Uint8Array>> {
  const io = new NodeIO();
  const { json, resources } = await io.writeJSON(fixtureDocument('boxes.bin', 'checker.png'));
  const glb = await io.writeBinary(fixtureDocument('boxes.bin', 'checker.png'));
  // The GLB cut off inside its binary chunk: the header says more bytes than the file holds.
  const broken = glb.slice(0, glb.length - 1000);
  // The same scene with its vertex and index data meshopt-compressed (EXT_meshopt_compression, required).
  await MeshoptEncoder.ready;
  const compressed = fixtureDocument('boxes.bin', 'checker.png');
  compressed.createExtension(EXTMeshoptCompression).setRequired(true).setEncoderOptions({ method: EXTMeshoptCompression.EncoderMethod.QUANTIZE });
  const meshopt = await new NodeIO().registerExtensions([EXTMeshoptCompression]).registerDependencies({ 'meshopt.encoder': MeshoptEncoder }).writeBinary(compressed);
  const quantized = await new NodeIO().registerExtensions([KHRMeshQuantization]).writeBinary(quantizedDocument());
  return { 'boxes.gltf': new TextEncoder().encode(`${JSON.stringify(json, null, 2)}\n`), ...resources, 'boxes.glb': glb, 'broken.glb': broken, 'boxes-meshopt.glb': meshopt, 'boxes-quantized.glb': quantized };
}

if (process.argv[1]?.endsWith('generate-gltf.ts')) {
  mkdirSync(GLTF_FIXTURES, { recursive: true });
  for (const [name, bytes] of Object.entries(await gltfFixtureFiles())) writeFileSync(join(GLTF_FIXTURES, name), bytes);
  console.log(`wrote ${GLTF_FIXTURES}`);
}
