/**
 * Procedural geometry: a builder of indexed triangles per material, the primitives the built-in
 * scenes are made of, and an OBJ/MTL writer (so the generated room goes through the same OBJ path
 * as every other model). All y-up, right-handed, counter-clockwise front faces.
 */
import { computeBounds, type MaterialData, type MeshData } from './mesh.js';

type Vec3 = [number, number, number];

const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalize = (a: Vec3): Vec3 => scale(a, 1 / Math.hypot(...a));

export class MeshBuilder {
  private positions: number[] = [];
  private normals: number[] = [];
  private uvs: number[] = [];
  private groups = new Map<number, number[]>();
  readonly materials: MaterialData[] = [];

  constructor(readonly name: string) {}

  /** Registers a material and returns its index. */
  material(material: MaterialData): number {
    this.materials.push(material);
    return this.materials.length - 1;
  }

  vertex(position: Vec3, normal: Vec3, uv: [number, number]): number {
    this.positions.push(...position);
    this.normals.push(...normal);
    this.uvs.push(...uv);
    return this.positions.length / 3 - 1;
  }

  triangle(material: number, a: number, b: number, c: number): void {
    let list = this.groups.get(material);
    if (!list) this.groups.set(material, (list = []));
    list.push(a, b, c);
  }

  /**
   * A flat quad with corners origin, origin + u, origin + u + v, origin + v; its normal is
   * u x v. UVs are world-sized: `uvScale` texture repeats per scene unit.
   */
  quad(material: number, origin: Vec3, u: Vec3, v: Vec3, uvScale = 0.5): void {
    const n = normalize(cross(u, v));
    const lu = Math.hypot(...u) * uvScale;
    const lv = Math.hypot(...v) * uvScale;
    const a = this.vertex(origin, n, [0, 0]);
    const b = this.vertex(add(origin, u), n, [lu, 0]);
    const c = this.vertex(add(add(origin, u), v), n, [lu, lv]);
    const d = this.vertex(add(origin, v), n, [0, lv]);
    this.triangle(material, a, b, c);
    this.triangle(material, a, c, d);
  }

  /** An axis-aligned box of half-size `half` around `center`, turned by `yaw` degrees about y. */
  box(material: number, center: Vec3, half: Vec3, yaw = 0): void {
    const c = Math.cos((yaw * Math.PI) / 180);
    const s = Math.sin((yaw * Math.PI) / 180);
    const ax: Vec3 = [c * half[0], 0, -s * half[0]];
    const ay: Vec3 = [0, half[1], 0];
    const az: Vec3 = [s * half[2], 0, c * half[2]];
    const corner = (sx: number, sy: number, sz: number): Vec3 => add(center, add(scale(ax, sx), add(scale(ay, sy), scale(az, sz))));
    const faces: [Vec3, Vec3, Vec3][] = [
      [corner(1, -1, 1), scale(az, -2), scale(ay, 2)], // +x
      [corner(-1, -1, -1), scale(az, 2), scale(ay, 2)], // -x
      [corner(-1, 1, 1), scale(ax, 2), scale(az, -2)], // +y
      [corner(-1, -1, -1), scale(ax, 2), scale(az, 2)], // -y
      [corner(-1, -1, 1), scale(ax, 2), scale(ay, 2)], // +z
      [corner(1, -1, -1), scale(ax, -2), scale(ay, 2)], // -z
    ];
    for (const [origin, u, v] of faces) this.quad(material, origin, u, v);
  }

  /** A capped cylinder standing on `base`, smooth sides, flat caps. */
  cylinder(material: number, base: Vec3, radius: number, height: number, segments = 32): void {
    const ring: number[][] = [[], []];
    for (let i = 0; i <= segments; i++) {
      const a = (i / segments) * 2 * Math.PI;
      const n: Vec3 = [Math.sin(a), 0, Math.cos(a)];
      for (let k = 0; k < 2; k++) {
        ring[k]!.push(this.vertex(add(base, [n[0] * radius, k * height, n[2] * radius]), n, [(i / segments) * 2, k * height * 0.5]));
      }
    }
    for (let i = 0; i < segments; i++) {
      this.triangle(material, ring[0]![i]!, ring[0]![i + 1]!, ring[1]![i + 1]!);
      this.triangle(material, ring[0]![i]!, ring[1]![i + 1]!, ring[1]![i]!);
    }
    for (const [y, ny] of [
      [0, -1],
      [height, 1],
    ] as const) {
      const centre = this.vertex(add(base, [0, y, 0]), [0, ny, 0], [0.5, 0.5]);
      const edge: number[] = [];
      for (let i = 0; i <= segments; i++) {
        const a = (i / segments) * 2 * Math.PI;
        edge.push(this.vertex(add(base, [Math.sin(a) * radius, y, Math.cos(a) * radius]), [0, ny, 0], [0.5 + Math.sin(a) / 2, 0.5 + Math.cos(a) / 2]));
      }
      for (let i = 0; i < segments; i++) {
        if (ny > 0) this.triangle(material, centre, edge[i]!, edge[i + 1]!);
        else this.triangle(material, centre, edge[i + 1]!, edge[i]!);
      }
    }
  }

  /** A UV sphere. */
  sphere(material: number, center: Vec3, radius: number, rings = 24, segments = 48): void {
    const grid: number[][] = [];
    for (let r = 0; r <= rings; r++) {
      const theta = (r / rings) * Math.PI;
      const row: number[] = [];
      for (let s = 0; s <= segments; s++) {
        const phi = (s / segments) * 2 * Math.PI;
        const n: Vec3 = [Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)];
        row.push(this.vertex(add(center, scale(n, radius)), n, [s / segments, 1 - r / rings]));
      }
      grid.push(row);
    }
    for (let r = 0; r < rings; r++) {
      for (let s = 0; s < segments; s++) {
        const a = grid[r]![s]!,
          b = grid[r + 1]![s]!,
          c = grid[r + 1]![s + 1]!,
          d = grid[r]![s + 1]!;
        if (r > 0) this.triangle(material, a, b, d);
        if (r < rings - 1) this.triangle(material, d, b, c);
      }
    }
  }

  /**
   * A (p, q) torus knot: a tube of radius `tube` around the curve
   * ((2 + cos(q t)) cos(p t), (2 + cos(q t)) sin(p t), sin(q t)) * size / 3, frames by parallel
   * transport so the tube does not twist.
   */
  torusKnot(material: number, center: Vec3, size: number, tube: number, p = 2, q = 3, steps = 256, sides = 16): void {
    const curve = (t: number): Vec3 => {
      const r = 2 + Math.cos(q * t);
      return scale([r * Math.cos(p * t), Math.sin(q * t), r * Math.sin(p * t)], size / 3);
    };
    const points: Vec3[] = [];
    const tangents: Vec3[] = [];
    for (let i = 0; i <= steps; i++) {
      const t = (i / steps) * 2 * Math.PI;
      points.push(curve(t));
      tangents.push(normalize(sub(curve(t + 1e-4), curve(t - 1e-4))));
    }
    let normal = normalize(cross(tangents[0]!, [0, 1, 0]));
    const frames: [Vec3, Vec3][] = [];
    for (let i = 0; i <= steps; i++) {
      const t = tangents[i]!;
      normal = normalize(sub(normal, scale(t, dot(normal, t))));
      frames.push([normal, cross(t, normal)]);
    }
    // Parallel transport does not close the loop exactly: spread the leftover twist over the tube.
    const [n0] = frames[0]!;
    const [nEnd, bEnd] = frames[steps]!;
    const twist = Math.atan2(dot(n0, bEnd), dot(n0, nEnd));
    const grid: number[][] = [];
    for (let i = 0; i <= steps; i++) {
      const [n, b] = frames[i]!;
      const extra = (twist * i) / steps;
      const row: number[] = [];
      for (let j = 0; j <= sides; j++) {
        const a = (j / sides) * 2 * Math.PI + extra;
        const dir = add(scale(n, Math.cos(a)), scale(b, Math.sin(a)));
        row.push(this.vertex(add(center, add(points[i]!, scale(dir, tube))), dir, [(i / steps) * 8, j / sides]));
      }
      grid.push(row);
    }
    for (let i = 0; i < steps; i++) {
      for (let j = 0; j < sides; j++) {
        const a = grid[i]![j]!,
          b = grid[i + 1]![j]!,
          c = grid[i + 1]![j + 1]!,
          d = grid[i]![j + 1]!;
        this.triangle(material, a, d, c);
        this.triangle(material, a, c, b);
      }
    }
  }

  build(): MeshData {
    const positions = Float32Array.from(this.positions);
    return {
      name: this.name,
      positions,
      normals: Float32Array.from(this.normals),
      uvs: Float32Array.from(this.uvs),
      groups: [...this.groups].map(([material, indices]) => ({ material, indices: Uint32Array.from(indices) })),
      materials: this.materials,
      bounds: computeBounds(positions),
      warnings: [],
    };
  }
}

const fmt = (x: number) => {
  const s = x.toFixed(5).replace(/\.?0+$/, '');
  return s === '-0' ? '0' : s;
};

/** Writes mesh data as OBJ text: shared v/vt/vn indices, one `usemtl` block per group. */
export function toObj(mesh: MeshData, mtlFile: string, header: string): string {
  const lines = [...header.split('\n').map((line) => `# ${line}`), `mtllib ${mtlFile}`, `o ${mesh.name}`];
  const count = mesh.positions.length / 3;
  for (let i = 0; i < count; i++) lines.push(`v ${fmt(mesh.positions[i * 3]!)} ${fmt(mesh.positions[i * 3 + 1]!)} ${fmt(mesh.positions[i * 3 + 2]!)}`);
  for (let i = 0; i < count; i++) lines.push(`vt ${fmt(mesh.uvs[i * 2]!)} ${fmt(mesh.uvs[i * 2 + 1]!)}`);
  for (let i = 0; i < count; i++) lines.push(`vn ${fmt(mesh.normals[i * 3]!)} ${fmt(mesh.normals[i * 3 + 1]!)} ${fmt(mesh.normals[i * 3 + 2]!)}`);
  for (const group of mesh.groups) {
    lines.push(`usemtl ${mesh.materials[group.material]!.name}`);
    for (let i = 0; i < group.indices.length; i += 3) {
      const corner = (k: number) => {
        const v = group.indices[i + k]! + 1;
        return `${v}/${v}/${v}`;
      };
      lines.push(`f ${corner(0)} ${corner(1)} ${corner(2)}`);
    }
  }
  return `${lines.join('\n')}\n`;
}

/** Writes the materials as MTL text. */
export function toMtl(materials: readonly MaterialData[], header: string): string {
  const lines = header.split('\n').map((line) => `# ${line}`);
  for (const m of materials) {
    lines.push(
      '',
      `newmtl ${m.name}`,
      `Kd ${m.diffuse.map(fmt).join(' ')}`,
      `Ks ${fmt(m.specular)} ${fmt(m.specular)} ${fmt(m.specular)}`,
      `Ns ${fmt(m.shininess)}`,
    );
    if (m.diffuseMap) lines.push(`map_Kd ${m.diffuseMap}`);
  }
  return `${lines.join('\n')}\n`;
}
