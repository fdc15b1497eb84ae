// The scene a demo hands to View3D, in the renderer's record: anim-render's `Body` (crates/anim-render/src/
// body.rs) is the one definition, and anim-core's `layout` the one of the particle, surface-vertex and pose
// records. The page needs the layout before any wasm has loaded (a page without a GPU builds scenes too),
// so it is written here once more, and scene.test.ts checks it against the render module's own
// `bodyLayout()`, `BodyKind` and `axisColors()` (and the bodies module's records): a change on either side
// fails the test.

/** Offsets (in floats) of a body record's fields, and the record sizes. */
export const BODY_LAYOUT = {
  floats: 16, lineVertexFloats: 6, surfaceVertexFloats: 9, particleFloats: 8, poseFloats: 7, lightingFloats: 12,
  position: 0, scale: 3, rotation: 4, tint: 8, tintAmount: 11, kind: 12, opacity: 13, axes: 14, up: 15,
} as const;

export const BODY_FLOATS = BODY_LAYOUT.floats;
export const LINE_VERTEX_FLOATS = BODY_LAYOUT.lineVertexFloats;

/** The kinds of body, as the render module's `BodyKind`. */
export const Kind = { airplane: 0, camera: 1, ring: 2, sphere: 3, arrow: 4, bone: 5, brick: 6 } as const;
export type KindName = keyof typeof Kind;

export type Vec3 = readonly [number, number, number] | Float64Array | readonly number[];
export type Rgb = readonly [number, number, number];

export interface BodyOptions {
  kind?: KindName;
  position?: Vec3;
  scale?: number;
  /** Quaternion w, x, y, z. */
  rotation: ArrayLike<number>;
  /** Flat colour over the mesh's own (amount 1), or none. */
  tint?: Rgb;
  tintAmount?: number;
  /** Below 1: drawn translucent (ghosts). */
  opacity?: number;
  /** Body-axes length in units of the scale; 0 hides them. */
  axes?: number;
  /** "Up" arrow length in units of the scale; 0 hides it. */
  up?: number;
}

/** Colours of the page's scene, linear RGB (the renderer encodes sRGB); x, y, z are the renderer's axis colours. */
export const Colors = {
  x: [0.85, 0.08, 0.06],
  y: [0.1, 0.62, 0.1],
  z: [0.06, 0.22, 0.9],
  orange: [0.95, 0.45, 0.03],
  blue: [0.2, 0.5, 1.0],
  purple: [0.55, 0.2, 0.85],
  yellow: [0.95, 0.8, 0.1],
  white: [0.85, 0.85, 0.85],
  grey: [0.35, 0.38, 0.45],
} satisfies Record<string, Rgb>;

/**
 * Writes one body per pose of `poses` (records of `BODY_LAYOUT.poseFloats`: position, then the orientation
 * w, x, y, z, as `Flock.poses()` gives them) into `out` from float `at`, all of `kind` and `scale`; the
 * other fields as `SceneBuilder.body` leaves them. `out` must hold them. Returns the bodies written.
 */
export function poseBodies(out: Float32Array, at: number, poses: ArrayLike<number>, kind: KindName, scale: number): number {
  const L = BODY_LAYOUT;
  const n = Math.floor(poses.length / L.poseFloats);
  out.fill(0, at, at + n * L.floats);
  for (let i = 0; i < n; i++) {
    const r = at + i * L.floats;
    const p = i * L.poseFloats;
    for (let k = 0; k < 3; k++) out[r + L.position + k] = poses[p + k]!;
    out[r + L.scale] = scale;
    for (let k = 0; k < 4; k++) out[r + L.rotation + k] = poses[p + 3 + k]!;
    out[r + L.kind] = Kind[kind];
    out[r + L.opacity] = 1;
  }
  return n;
}

/** Collects bodies and lines for one frame. */
export class SceneBuilder {
  private readonly b: number[] = [];
  private readonly l: number[] = [];

  body(o: BodyOptions): this {
    const L = BODY_LAYOUT;
    const r = new Array<number>(L.floats).fill(0);
    const p = o.position ?? [0, 0, 0];
    const q = o.rotation;
    const tint = o.tint ?? [0, 0, 0];
    for (let k = 0; k < 3; k++) r[L.position + k] = p[k] ?? 0;
    r[L.scale] = o.scale ?? 1;
    for (let k = 0; k < 4; k++) r[L.rotation + k] = q[k] ?? (k === 0 ? 1 : 0);
    for (let k = 0; k < 3; k++) r[L.tint + k] = tint[k]!;
    r[L.tintAmount] = o.tint ? (o.tintAmount ?? 1) : 0;
    r[L.kind] = Kind[o.kind ?? 'airplane'];
    r[L.opacity] = o.opacity ?? 1;
    r[L.axes] = o.axes ?? 0;
    r[L.up] = o.up ?? 0;
    this.b.push(...r);
    return this;
  }

  /** A small sphere at `p`. */
  point(p: Vec3, color: Rgb, radius = 0.06): this {
    return this.body({ kind: 'sphere', position: p, scale: radius, rotation: [1, 0, 0, 0], tint: color });
  }

  /** Consecutive segments through `points` (flat xyz, or a list of triples). */
  polyline(points: ArrayLike<number> | readonly Vec3[], color: Rgb): this {
    const flat: number[] = [];
    for (let i = 0; i < points.length; i++) {
      const v = (points as ArrayLike<unknown>)[i];
      if (typeof v === 'number') flat.push(v);
      else flat.push(...Array.from(v as ArrayLike<number>).slice(0, 3));
    }
    for (let i = 0; i + 5 < flat.length; i += 3) {
      this.l.push(flat[i]!, flat[i + 1]!, flat[i + 2]!, ...color, flat[i + 3]!, flat[i + 4]!, flat[i + 5]!, ...color);
    }
    return this;
  }

  /** Separate segments, 6 numbers each (two ends), as the math API's `stereographicSegments` gives them. */
  segments(ends: ArrayLike<number>, color: Rgb): this {
    for (let i = 0; i + 5 < ends.length; i += 6) {
      this.l.push(ends[i]!, ends[i + 1]!, ends[i + 2]!, ...color, ends[i + 3]!, ends[i + 4]!, ends[i + 5]!, ...color);
    }
    return this;
  }

  segment(a: Vec3, b: Vec3, color: Rgb): this {
    return this.polyline([a, b], color);
  }

  build(): { bodies: Float32Array; lines: Float32Array } {
    return { bodies: new Float32Array(this.b), lines: new Float32Array(this.l) };
  }
}
