//! Geometry of the scene elements, built once on the CPU: triangle meshes with flat normals and
//! per-vertex colours, and line lists.

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// One vertex of a lit triangle mesh or of a line: position, normal (zero for lines), linear RGB colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Pod, Zeroable)]
pub struct MeshVertex {
    /// Model-space position.
    pub position: [f32; 3],
    /// Model-space unit normal; `[0, 0, 0]` marks an unlit vertex (lines, labels).
    pub normal: [f32; 3],
    /// Linear RGB.
    pub color: [f32; 3],
}

/// Colours of the scene, linear RGB; axes follow the usual x red, y green, z blue.
pub mod palette {
    #![allow(missing_docs)]
    pub const X_AXIS: [f32; 3] = [0.85, 0.08, 0.06];
    pub const Y_AXIS: [f32; 3] = [0.10, 0.62, 0.10];
    pub const Z_AXIS: [f32; 3] = [0.06, 0.22, 0.90];
    /// The three axis colours, x first: the one list the page's drawings take them from too.
    pub const AXES: [[f32; 3]; 3] = [X_AXIS, Y_AXIS, Z_AXIS];
    pub const FUSELAGE: [f32; 3] = [0.78, 0.80, 0.84];
    pub const NOSE: [f32; 3] = [0.95, 0.40, 0.02];
    pub const WING: [f32; 3] = [0.55, 0.60, 0.68];
    pub const CANOPY: [f32; 3] = [0.04, 0.10, 0.30];
    pub const FIN: [f32; 3] = [0.95, 0.70, 0.05];
    /// Navigation lights: red on the left wing tip (+x), green on the right (−x), as on real aircraft.
    pub const LEFT_LIGHT: [f32; 3] = [0.90, 0.02, 0.02];
    pub const RIGHT_LIGHT: [f32; 3] = [0.02, 0.75, 0.10];
    pub const CAMERA_BODY: [f32; 3] = [0.30, 0.34, 0.42];
    pub const LENS: [f32; 3] = [0.05, 0.05, 0.07];
    pub const LENS_RING: [f32; 3] = [0.95, 0.40, 0.02];
    pub const UP_ARROW: [f32; 3] = [0.95, 0.85, 0.20];
    pub const WHITE: [f32; 3] = [0.90, 0.90, 0.90];
    pub const GRID: [f32; 3] = [0.035, 0.040, 0.050];
    pub const GRID_MAJOR: [f32; 3] = [0.075, 0.085, 0.10];
}

fn push_quad(out: &mut Vec<MeshVertex>, corners: [Vec3; 4], color: [f32; 3]) {
    let n = (corners[1] - corners[0]).cross(corners[2] - corners[0]).normalize_or_zero();
    for i in [0, 1, 2, 0, 2, 3] {
        out.push(MeshVertex { position: corners[i].to_array(), normal: n.to_array(), color });
    }
}

fn push_triangle(out: &mut Vec<MeshVertex>, a: Vec3, b: Vec3, c: Vec3, color: [f32; 3]) {
    let n = (b - a).cross(c - a).normalize_or_zero();
    for p in [a, b, c] {
        out.push(MeshVertex { position: p.to_array(), normal: n.to_array(), color });
    }
}

/// An axis-aligned box from `lo` to `hi`, faces wound counter-clockwise seen from outside.
fn push_box(out: &mut Vec<MeshVertex>, lo: Vec3, hi: Vec3, color: [f32; 3]) {
    let c = |x: bool, y: bool, z: bool| {
        Vec3::new(if x { hi.x } else { lo.x }, if y { hi.y } else { lo.y }, if z { hi.z } else { lo.z })
    };
    let (f, t) = (false, true);
    push_quad(out, [c(t, f, f), c(t, t, f), c(t, t, t), c(t, f, t)], color); // +x
    push_quad(out, [c(f, f, f), c(f, f, t), c(f, t, t), c(f, t, f)], color); // −x
    push_quad(out, [c(f, t, f), c(f, t, t), c(t, t, t), c(t, t, f)], color); // +y
    push_quad(out, [c(f, f, f), c(t, f, f), c(t, f, t), c(f, f, t)], color); // −y
    push_quad(out, [c(f, f, t), c(t, f, t), c(t, t, t), c(f, t, t)], color); // +z
    push_quad(out, [c(f, f, f), c(f, t, f), c(t, t, f), c(t, f, f)], color); // −z
}

/// The brick of [`crate::Kind::Brick`]: edges 0.5 × 1 × 1.5 centred on the origin, each pair of faces in
/// its axis's colour mixed with white (the + face 45% colour, the − face 20%).
pub fn brick_mesh() -> Vec<MeshVertex> {
    let h = Vec3::new(0.25, 0.5, 0.75);
    let c = |x: bool, y: bool, z: bool| {
        Vec3::new(if x { h.x } else { -h.x }, if y { h.y } else { -h.y }, if z { h.z } else { -h.z })
    };
    let mix = |axis: [f32; 3], amount: f32| axis.map(|a| a * amount + palette::WHITE[0] * (1.0 - amount));
    let (f, t) = (false, true);
    let [x, y, z] = palette::AXES;
    let mut m = Vec::with_capacity(36);
    push_quad(&mut m, [c(t, f, f), c(t, t, f), c(t, t, t), c(t, f, t)], mix(x, 0.45)); // +x
    push_quad(&mut m, [c(f, f, f), c(f, f, t), c(f, t, t), c(f, t, f)], mix(x, 0.2)); // −x
    push_quad(&mut m, [c(f, t, f), c(f, t, t), c(t, t, t), c(t, t, f)], mix(y, 0.45)); // +y
    push_quad(&mut m, [c(f, f, f), c(t, f, f), c(t, f, t), c(f, f, t)], mix(y, 0.2)); // −y
    push_quad(&mut m, [c(f, f, t), c(t, f, t), c(t, t, t), c(f, t, t)], mix(z, 0.45)); // +z
    push_quad(&mut m, [c(f, f, f), c(f, t, f), c(t, t, f), c(t, f, f)], mix(z, 0.2)); // −z
    m
}

/// A four-sided pyramid with its square base (half-size `r`) centred at `base` facing −`dir`,
/// its apex at `base + dir`. `dir` must be along a coordinate axis.
fn push_pyramid(out: &mut Vec<MeshVertex>, base: Vec3, dir: Vec3, r: f32, color: [f32; 3]) {
    let axis = dir.normalize();
    let u = axis.any_orthonormal_vector();
    let v = axis.cross(u);
    let corners = [base + r * (u + v), base + r * (-u + v), base + r * (-u - v), base + r * (u - v)];
    let apex = base + dir;
    for i in 0..4 {
        push_triangle(out, corners[i], corners[(i + 1) % 4], apex, color);
    }
    push_quad(out, [corners[3], corners[2], corners[1], corners[0]], color);
}

/// The airplane: nose along +z (orange cone), top along +y (dark canopy and yellow tail fin), left wing
/// along +x (red tip light), right wing along −x (green tip light). About 2.4 units long and wide.
pub fn airplane_mesh() -> Vec<MeshVertex> {
    use palette::*;
    let mut m = Vec::with_capacity(512);
    let v = Vec3::new;
    push_box(&mut m, v(-0.13, -0.13, -1.0), v(0.13, 0.13, 0.8), FUSELAGE);
    push_pyramid(&mut m, v(0.0, 0.0, 0.8), v(0.0, 0.0, 0.45), 0.13, NOSE);
    push_box(&mut m, v(-0.09, 0.13, 0.25), v(0.09, 0.24, 0.62), CANOPY);
    push_box(&mut m, v(-1.05, -0.03, -0.22), v(1.05, 0.03, 0.28), WING);
    push_box(&mut m, v(1.05, -0.045, -0.22), v(1.2, 0.045, 0.28), LEFT_LIGHT);
    push_box(&mut m, v(-1.2, -0.045, -0.22), v(-1.05, 0.045, 0.28), RIGHT_LIGHT);
    push_box(&mut m, v(-0.45, -0.025, -1.0), v(0.45, 0.025, -0.72), WING);
    push_box(&mut m, v(-0.025, 0.13, -1.0), v(0.025, 0.62, -0.66), FIN);
    m
}

/// The three body axes as arrows of length `len` from the origin: x red, y green, z blue, each ending in a
/// pointed head so that the positive direction reads at a glance.
pub fn axes_mesh(len: f32) -> Vec<MeshVertex> {
    use palette::*;
    let mut m = Vec::with_capacity(256);
    let (w, head, head_r) = (0.025 * len, 0.18 * len, 0.06 * len);
    let shaft = len - head;
    for (dir, color) in [(Vec3::X, X_AXIS), (Vec3::Y, Y_AXIS), (Vec3::Z, Z_AXIS)] {
        let lo = Vec3::splat(-w) + dir * w;
        let hi = Vec3::splat(w) + dir * (shaft - w);
        push_box(&mut m, lo.min(hi), lo.max(hi), color);
        push_pyramid(&mut m, dir * shaft, dir * head, head_r, color);
    }
    // Labels just beyond each tip, made of strokes (thin boxes) in the plane the axis leaves from.
    let s = 0.09 * len;
    let at = |d: Vec3| d * (len + 1.4 * s);
    push_glyph(&mut m, 'x', at(Vec3::X) + Vec3::new(0.0, 1.2 * s, 0.0), Vec3::X, Vec3::Y, s, X_AXIS);
    push_glyph(&mut m, 'y', at(Vec3::Y), Vec3::X, Vec3::Y, s, Y_AXIS);
    push_glyph(&mut m, 'z', at(Vec3::Z) + Vec3::new(0.0, 1.2 * s, 0.0), Vec3::Z, Vec3::Y, s, Z_AXIS);
    m
}

/// A thin box from `a` to `b` (a stroke of a glyph) of half-thickness `w`.
fn push_stroke(out: &mut Vec<MeshVertex>, a: Vec3, b: Vec3, w: f32, color: [f32; 3]) {
    let d = b - a;
    let len = d.length();
    if len == 0.0 {
        return;
    }
    let f = d / len;
    let u = f.any_orthonormal_vector();
    let v = f.cross(u);
    let c = |s: f32, t: f32, e: Vec3| e + w * (s * u + t * v);
    let (p, q) = (a, b);
    let quads = [
        [c(-1.0, -1.0, p), c(1.0, -1.0, p), c(1.0, -1.0, q), c(-1.0, -1.0, q)],
        [c(1.0, -1.0, p), c(1.0, 1.0, p), c(1.0, 1.0, q), c(1.0, -1.0, q)],
        [c(1.0, 1.0, p), c(-1.0, 1.0, p), c(-1.0, 1.0, q), c(1.0, 1.0, q)],
        [c(-1.0, 1.0, p), c(-1.0, -1.0, p), c(-1.0, -1.0, q), c(-1.0, 1.0, q)],
    ];
    for quad in quads {
        push_quad(out, quad, color);
    }
}

/// A straight stroke of a glyph, from one point to another, in glyph units (the glyph spans [−1, 1]).
type Stroke = ((f32, f32), (f32, f32));

/// The letter `x`, `y` or `z` of height `2s` centred at `c`, in the plane of `right` and `up`.
fn push_glyph(out: &mut Vec<MeshVertex>, letter: char, c: Vec3, right: Vec3, up: Vec3, s: f32, color: [f32; 3]) {
    let p = |x: f32, y: f32| c + s * (x * right + y * up);
    let w = 0.12 * s;
    let strokes: &[Stroke] = match letter {
        'x' => &[((-0.7, -1.0), (0.7, 1.0)), ((-0.7, 1.0), (0.7, -1.0))],
        'y' => &[((-0.7, 1.0), (0.0, 0.0)), ((0.7, 1.0), (0.0, 0.0)), ((0.0, 0.0), (0.0, -1.0))],
        _ => &[((-0.7, 1.0), (0.7, 1.0)), ((0.7, 1.0), (-0.7, -1.0)), ((-0.7, -1.0), (0.7, -1.0))],
    };
    for ((ax, ay), (bx, by)) in strokes {
        push_stroke(out, p(*ax, *ay), p(*bx, *by), w, color);
    }
}

/// A spaceship-like camera: a box with a dark lens and an orange lens ring at the front (+z), a fin and a
/// handle on top (+y), a yellow stripe on its left side (+x). About 1.6 long.
pub fn camera_mesh() -> Vec<MeshVertex> {
    use palette::*;
    let mut m = Vec::with_capacity(512);
    let v = Vec3::new;
    push_box(&mut m, v(-0.35, -0.3, -0.7), v(0.35, 0.3, 0.45), CAMERA_BODY);
    push_box(&mut m, v(-0.24, -0.24, 0.45), v(0.24, 0.24, 0.62), LENS_RING);
    push_box(&mut m, v(-0.17, -0.17, 0.62), v(0.17, 0.17, 0.8), LENS);
    push_box(&mut m, v(-0.03, 0.3, -0.65), v(0.03, 0.62, -0.15), FIN);
    push_box(&mut m, v(0.35, -0.06, -0.6), v(0.38, 0.06, 0.35), UP_ARROW);
    push_box(&mut m, v(-0.38, -0.06, -0.6), v(-0.35, 0.06, 0.35), WHITE);
    m
}

/// A ring (torus) of radius 1 about the z axis, in the xy plane, with tube radius `tube`, white (tinted
/// per instance), and four tick marks so that its turning is visible.
pub fn ring_mesh(tube: f32) -> Vec<MeshVertex> {
    let (seg, sides) = (72, 10);
    let mut m = Vec::with_capacity(seg * sides * 6 + 64);
    let point = |i: usize, j: usize| {
        let a = i as f32 / seg as f32 * core::f32::consts::TAU;
        let b = j as f32 / sides as f32 * core::f32::consts::TAU;
        let centre = Vec3::new(a.cos(), a.sin(), 0.0);
        let n = centre * b.cos() + Vec3::Z * b.sin();
        (centre + tube * n, n)
    };
    for i in 0..seg {
        for j in 0..sides {
            let corners = [point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)];
            for k in [0, 1, 2, 0, 2, 3] {
                let (p, n) = corners[k];
                m.push(MeshVertex { position: p.to_array(), normal: n.to_array(), color: palette::WHITE });
            }
        }
    }
    for k in 0..4 {
        let a = k as f32 * core::f32::consts::FRAC_PI_2;
        let d = Vec3::new(a.cos(), a.sin(), 0.0);
        push_box(
            &mut m,
            d * (1.0 - 2.5 * tube) - Vec3::splat(1.5 * tube),
            d * (1.0 - 2.5 * tube) + Vec3::splat(1.5 * tube),
            palette::WHITE,
        );
    }
    m
}

/// A sphere of radius 1 (latitude–longitude, smooth normals), white (tinted per instance).
pub fn sphere_mesh(rings: usize, segments: usize) -> Vec<MeshVertex> {
    let mut m = Vec::with_capacity(rings * segments * 6);
    let p = |i: usize, j: usize| {
        let th = i as f32 / rings as f32 * core::f32::consts::PI;
        let ph = j as f32 / segments as f32 * core::f32::consts::TAU;
        Vec3::new(th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin())
    };
    for i in 0..rings {
        for j in 0..segments {
            let c = [p(i, j), p(i + 1, j), p(i + 1, j + 1), p(i, j + 1)];
            for k in [0, 2, 1, 0, 3, 2] {
                m.push(MeshVertex { position: c[k].to_array(), normal: c[k].to_array(), color: palette::WHITE });
            }
        }
    }
    m
}

/// An arrow of length 1 along +y from the origin (the "up" direction), yellow.
pub fn up_arrow_mesh() -> Vec<MeshVertex> {
    let mut m = Vec::with_capacity(64);
    push_box(&mut m, Vec3::new(-0.03, 0.0, -0.03), Vec3::new(0.03, 0.78, 0.03), palette::UP_ARROW);
    push_pyramid(&mut m, Vec3::new(0.0, 0.78, 0.0), Vec3::new(0.0, 0.22, 0.0), 0.08, palette::UP_ARROW);
    m
}

/// An octahedral bone along +y from the head `(0, 0, 0)` to the tail `(0, 1, 0)`, its four-cornered waist
/// (half-width 0.1) at `y = 0.1`; flat-shaded, white (tinted per instance). A bone of length `l` is drawn
/// scaled by `l` and turned so that +y points from the joint to its child.
pub fn bone_mesh() -> Vec<MeshVertex> {
    let mut m = Vec::with_capacity(24);
    let (head, tail) = (Vec3::ZERO, Vec3::Y);
    let w = 0.1;
    let waist = [Vec3::new(w, 0.1, 0.0), Vec3::new(0.0, 0.1, w), Vec3::new(-w, 0.1, 0.0), Vec3::new(0.0, 0.1, -w)];
    let centre = Vec3::new(0.0, 0.1, 0.0);
    for i in 0..4 {
        let (a, b) = (waist[i], waist[(i + 1) % 4]);
        for apex in [head, tail] {
            // Wound so that the face's normal points away from the bone's axis (outside).
            let n = (b - a).cross(apex - a);
            if n.dot((a + b + apex) / 3.0 - centre) >= 0.0 {
                push_triangle(&mut m, a, b, apex, palette::WHITE);
            } else {
                push_triangle(&mut m, b, a, apex, palette::WHITE);
            }
        }
    }
    m
}

/// A square ground grid at height `y` of half-size `half` with lines every `step`, as a line list;
/// every fifth line, and the two through the origin, brighter.
pub fn grid_lines(y: f32, half: f32, step: f32) -> Vec<MeshVertex> {
    let n = (half / step).round() as i32;
    let mut out = Vec::with_capacity((4 * (2 * n + 1)) as usize);
    for i in -n..=n {
        let s = i as f32 * step;
        let color = if i % 5 == 0 { palette::GRID_MAJOR } else { palette::GRID };
        let line = |a: Vec3, b: Vec3| [a, b].map(|p| MeshVertex { position: p.to_array(), normal: [0.0; 3], color });
        out.extend(line(Vec3::new(s, y, -half), Vec3::new(s, y, half)));
        out.extend(line(Vec3::new(-half, y, s), Vec3::new(half, y, s)));
    }
    out
}
