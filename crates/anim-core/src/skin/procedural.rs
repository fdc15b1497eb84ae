//! A skin for any skeleton: a capsule around every bone (a tube of rings with rounded ends), weighted to the
//! bone's joint and blended smoothly into the neighbouring bones' joints near each end, so that every
//! motion-capture clip plays as a skinned figure. The rings are kept by bone, so that a page can measure a
//! joint's narrowest cross-section (the candy wrapper of linear blend skinning).
//!
//! A bone runs from joint `j` to its child `c`; joint `j`'s transform moves it. A ring at the fraction `s`
//! of the bone (0 at `j`, 1 at `c`) weighs `w_p = ½(1 − s/b)²` to `j`'s parent for `s < b`, and
//! `w_c = ½((s − 1 + b)/b)²` to `c` for `s > 1 − b` (where `c` has bones of its own), the rest to `j`: ½ and ½
//! at each joint, a smooth (C¹) hand-over, and one joint alone in the middle. `b` is [`Options::blend`].

use super::{INFLUENCES, Influence, Skin};
use crate::AnimError;
use glam::{DQuat, DVec3};

/// The shape of a procedural skin.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Rings along each bone (at least 2: its two ends).
    pub rings: usize,
    /// Vertices around each ring (at least 3).
    pub sides: usize,
    /// Rings of each rounded end (0: flat ends).
    pub cap_rings: usize,
    /// A bone's radius as a share of its length …
    pub thickness: f64,
    /// … at most this share of the skeleton's size (its bounding box's largest side), so that long bones
    /// are not fat.
    pub max_radius: f64,
    /// The share of a bone, at each end, over which its weights hand over to the next joint (0 to ½).
    pub blend: f64,
}

impl Default for Options {
    fn default() -> Self {
        Self { rings: 12, sides: 16, cap_rings: 3, thickness: 0.18, max_radius: 0.04, blend: 0.35 }
    }
}

/// One ring of a procedural skin: which bone (its joint and child), where along it, and its vertices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ring {
    /// The joint that moves the bone.
    pub joint: usize,
    /// The bone's far joint.
    pub child: usize,
    /// The fraction of the bone (0 at `joint`, 1 at `child`).
    pub at: f64,
    /// The index of its first vertex; `sides` vertices follow.
    pub first: u32,
    /// Its vertex count.
    pub sides: u32,
    /// Its radius in the bind pose.
    pub radius: f64,
}

/// A procedural skin and its rings.
#[derive(Clone, Debug, PartialEq)]
pub struct ProceduralSkin {
    /// The mesh, its normals and influences.
    pub skin: Skin,
    /// The tube rings of every bone (not the rounded ends'), bone after bone.
    pub rings: Vec<Ring>,
}

/// The most rings or sides a procedural skin takes (a figure's worth of detail; more draws nothing new).
pub const MAX_DETAIL: usize = 64;

/// Two unit vectors perpendicular to `a` (unit) and to each other: a ring's plane.
fn frame(a: DVec3) -> (DVec3, DVec3) {
    // The world axis least along `a` gives a first perpendicular that is never near zero.
    let helper = if a.x.abs() < 0.6 {
        DVec3::X
    } else if a.y.abs() < 0.6 {
        DVec3::Y
    } else {
        DVec3::Z
    };
    let u = a.cross(helper).normalize();
    (u, a.cross(u))
}

/// A skin of capsules around the bones of a skeleton in its bind pose: each joint's parent (`None` for a
/// root) and world position. Bones shorter than a millionth of the skeleton's size are skipped (a BVH root's
/// zero offset). Triangles face outward.
///
/// # Errors
/// [`AnimError::LengthMismatch`] when the parents and positions differ in length; [`AnimError::OutOfRange`]
/// for a parent that does not come before its child, a position not finite or beyond ±1e12, options out of their ranges
/// (`rings` 2–64, `sides` 3–64, `cap_rings` 0–64, `thickness` and `max_radius` positive and finite, `blend`
/// 0–½), or a skeleton with no bone.
pub fn around(parents: &[Option<usize>], positions: &[DVec3], o: &Options) -> Result<ProceduralSkin, AnimError> {
    use crate::bounds::out_of_range;
    let n = positions.len();
    if parents.len() != n {
        return Err(AnimError::LengthMismatch { name: "positions", expected: parents.len(), actual: n });
    }
    for (i, p) in parents.iter().enumerate() {
        if let Some(p) = *p
            && p >= i
        {
            return Err(out_of_range("parents", p as f64, "an earlier joint's index"));
        }
    }
    super::coordinates("positions", positions)?;
    // Each range as its error quotes it, its lower end beside it (the upper one is MAX_DETAIL).
    let whole = |name: &'static str, v: usize, lo: usize, range: &'static str| {
        if (lo..=MAX_DETAIL).contains(&v) { Ok(()) } else { Err(out_of_range(name, v as f64, range)) }
    };
    whole("rings", o.rings, 2, "[2, 64]")?;
    whole("sides", o.sides, 3, "[3, 64]")?;
    whole("cap_rings", o.cap_rings, 0, "[0, 64]")?;
    for (name, v) in [("thickness", o.thickness), ("max_radius", o.max_radius)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(out_of_range(name, v, "(0, ∞)"));
        }
    }
    if !(0.0..=0.5).contains(&o.blend) {
        return Err(out_of_range("blend", o.blend, "[0, 0.5]"));
    }
    let (lo, hi) =
        positions.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let size = (hi - lo).max_element();
    let has_bones =
        |j: usize| (0..n).any(|c| parents[c] == Some(j) && positions[c].distance(positions[j]) > 1e-6 * size);

    let mut ps = Vec::new();
    let mut ns = Vec::new();
    let mut infs = Vec::new();
    let mut tris: Vec<[u32; 3]> = Vec::new();
    let mut rings = Vec::new();
    let sides = o.sides;
    for c in 0..n {
        let Some(j) = parents[c] else { continue };
        let (a, b) = (positions[j], positions[c]);
        let length = a.distance(b);
        // A zero-length bone (a root's zero offset) has no direction to build a tube along.
        if length <= 1e-6 * size {
            continue;
        }
        let axis = (b - a) / length;
        let (u, v) = frame(axis);
        let radius = (o.thickness * length).min(o.max_radius * size);
        let weights = |s: f64| -> Influence {
            let mut joints = [j as u32; INFLUENCES];
            let mut weights = [0.0; INFLUENCES];
            let mut k = 1;
            let mut rest = 1.0;
            if let Some(p) = parents[j]
                && o.blend > 0.0
                && s < o.blend
            {
                let w = 0.5 * (1.0 - s / o.blend).powi(2);
                joints[k] = p as u32;
                weights[k] = w;
                rest -= w;
                k += 1;
            }
            if has_bones(c) && o.blend > 0.0 && s > 1.0 - o.blend {
                let w = 0.5 * ((s - 1.0 + o.blend) / o.blend).powi(2);
                joints[k] = c as u32;
                weights[k] = w;
                rest -= w;
            }
            weights[0] = rest;
            Influence { joints, weights }
        };
        // The profile: the rounded start's rings, the tube's, the rounded end's; (axial offset, radius, s).
        let mut profile = Vec::new();
        for k in (1..=o.cap_rings).rev() {
            let t = k as f64 / (o.cap_rings + 1) as f64 * std::f64::consts::FRAC_PI_2;
            profile.push((-radius * t.sin(), radius * t.cos(), 0.0, false));
        }
        for k in 0..o.rings {
            let s = k as f64 / (o.rings - 1) as f64;
            profile.push((s * length, radius, s, true));
        }
        for k in 1..=o.cap_rings {
            let t = k as f64 / (o.cap_rings + 1) as f64 * std::f64::consts::FRAC_PI_2;
            profile.push((length + radius * t.sin(), radius * t.cos(), 1.0, false));
        }
        let base = ps.len() as u32;
        for &(x, r, s, tube) in &profile {
            let first = ps.len() as u32;
            let inf = weights(s);
            for k in 0..sides {
                let phi = k as f64 / sides as f64 * std::f64::consts::TAU;
                let radial = u * phi.cos() + v * phi.sin();
                ps.push(a + axis * x + radial * r);
                // A capsule's normal: radial along the tube, tilted toward the axis over the rounded ends.
                let normal =
                    if tube { radial } else { (radial * r + axis * if x < 0.0 { x } else { x - length }).normalize() };
                ns.push(normal);
                infs.push(inf);
            }
            if tube {
                rings.push(Ring { joint: j, child: c, at: s, first, sides: sides as u32, radius });
            }
        }
        // The tube's quads between consecutive rings, and a fan to a pole at each end.
        let count = profile.len() as u32;
        let side = sides as u32;
        for r in 0..count - 1 {
            for k in 0..side {
                let (k1, r0, r1) = ((k + 1) % side, base + r * side, base + (r + 1) * side);
                tris.push([r0 + k, r0 + k1, r1 + k1]);
                tris.push([r0 + k, r1 + k1, r1 + k]);
            }
        }
        let start = ps.len() as u32;
        ps.push(a - axis * radius);
        ns.push(-axis);
        infs.push(weights(0.0));
        let end = ps.len() as u32;
        ps.push(b + axis * radius);
        ns.push(axis);
        infs.push(weights(1.0));
        let last = base + (count - 1) * side;
        for k in 0..side {
            let k1 = (k + 1) % side;
            tris.push([start, base + k1, base + k]);
            tris.push([end, last + k, last + k1]);
        }
    }
    if rings.is_empty() {
        return Err(out_of_range("positions", n as f64, "a skeleton with at least one bone"));
    }
    Ok(ProceduralSkin { skin: Skin::new(ps, ns, infs, tris)?, rings })
}

/// The mean distance of a ring's vertices from their centroid: its cross-section's radius in `positions`
/// (the skinned vertices).
#[must_use]
pub fn ring_radius(ring: &Ring, positions: &[DVec3]) -> f64 {
    let vs = &positions[ring.first as usize..(ring.first + ring.sides) as usize];
    let centroid = vs.iter().copied().sum::<DVec3>() / vs.len() as f64;
    vs.iter().map(|p| p.distance(centroid)).sum::<f64>() / vs.len() as f64
}

/// The narrowest cross-section about joint `j` (the rings of the bones into and out of it) in `positions`,
/// as a share of its bind-pose radius; None when no bone meets `j`.
#[must_use]
pub fn narrowest(rings: &[Ring], j: usize, positions: &[DVec3]) -> Option<f64> {
    rings
        .iter()
        .filter(|r| r.joint == j || r.child == j)
        .map(|r| ring_radius(r, positions) / r.radius)
        .min_by(f64::total_cmp)
}

/// Joint `j`'s subtree turned by `angle` (radians) about the line through `j` along its bone to `child`, in a
/// world pose (rotations and positions, one each per joint): a twist of the joint about its bone.
///
/// # Errors
/// [`AnimError::OutOfRange`] for `j` or `child` not a joint, `child` not `j`'s child, a bone of zero length
/// or `angle` not finite; [`AnimError::LengthMismatch`] when the slices differ.
pub fn twist(
    parents: &[Option<usize>],
    rotations: &mut [DQuat],
    positions: &mut [DVec3],
    j: usize,
    child: usize,
    angle: f64,
) -> Result<(), AnimError> {
    use crate::bounds::out_of_range;
    let n = parents.len();
    if rotations.len() != n || positions.len() != n {
        return Err(AnimError::LengthMismatch {
            name: "positions",
            expected: n,
            actual: rotations.len().min(positions.len()),
        });
    }
    if j >= n {
        return Err(out_of_range("joint", j as f64, "a joint index"));
    }
    if child >= n || parents[child] != Some(j) {
        return Err(out_of_range("child", child as f64, "a child of the joint"));
    }
    if !angle.is_finite() {
        return Err(out_of_range("angle", angle, "finite"));
    }
    let axis = (positions[child] - positions[j]).normalize_or_zero();
    if axis == DVec3::ZERO {
        return Err(out_of_range("child", child as f64, "a child at a distance from the joint"));
    }
    let r = DQuat::from_axis_angle(axis, angle);
    let pivot = positions[j];
    // Joints come after their parents: one pass marks the subtree.
    let mut inside = vec![false; n];
    inside[j] = true;
    for k in j + 1..n {
        if let Some(p) = parents[k] {
            inside[k] = inside[p];
        }
    }
    for k in 0..n {
        if inside[k] {
            rotations[k] = (r * rotations[k]).normalize();
            positions[k] = pivot + r * (positions[k] - pivot);
        }
    }
    Ok(())
}
