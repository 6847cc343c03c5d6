/**
 * Writes the built-in room to public/models/room/: room.obj, room.mtl and floor.png (a tile
 * texture). Run with `npm run generate`; tests/unit/room.test.ts fails when the committed files
 * differ from what this script writes, so the scene and its generator cannot drift apart.
 */
import { mkdirSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { buildRoom, ROOM_FILES } from '../src/scene/builtin.js';
import { roomTexturePng, roomHeader } from './room-assets.js';
import { toMtl, toObj } from '../src/scene/procedural.js';
import { repoRoot } from '../harness/paths.js';

const dir = join(repoRoot, 'public/models/room');
mkdirSync(dir, { recursive: true });
const mesh = buildRoom();
writeFileSync(join(dir, ROOM_FILES.obj), toObj(mesh, ROOM_FILES.mtl, roomHeader));
writeFileSync(join(dir, ROOM_FILES.mtl), toMtl(mesh.materials, roomHeader));
writeFileSync(join(dir, ROOM_FILES.floorTexture), roomTexturePng());
console.log(`wrote ${dir}: ${mesh.positions.length / 3} vertices, ${mesh.groups.reduce((s, g) => s + g.indices.length / 3, 0)} triangles`);
