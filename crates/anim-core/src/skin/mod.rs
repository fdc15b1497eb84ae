//! Skinning (the skin that motion capture and the lecture's quaternions lead to): a mesh whose vertices
//! follow up to four joints each, by linear blend skinning (every engine's default) or dual-quaternion
//! skinning (Kavan et al. 2008), which keeps a twisted joint's volume where the linear blend collapses it
//! into a "candy wrapper".
//!
//! A joint's skinning transform `S_j = W_j · B_j⁻¹` takes a vertex from the bind pose (where the mesh was
//! made) to where the joint now is: `B_j` is the joint's world transform in the bind pose, `W_j` its world
//! transform now. For a vertex `v` with joints `jₖ` and weights `wₖ` (normalised to sum to 1):
//! - linear blend: `v' = (Σ wₖ S_{jₖ}) v`, normals by the same blended matrix, then normalised;
//! - dual quaternions: `b̂ = Σ wₖ sₖ q̂_{jₖ}` with `sₖ = ±1` so that every `q̂_{jₖ}` lies in the hemisphere of
//!   the vertex's first one (`r₁ · rₖ ≥ 0`: q̂ and −q̂ are one transform, and a blend across hemispheres
//!   would take the long way round), then `b̂/‖b̂‖` ([`DualQuat::normalize`]) applied to `v` and its normal.
//!
//! [`Skin`] holds the bind pose; the `f64` functions here are the reference, [`batch`] the `f32` paths a
//! frame draws with, [`procedural`] a skin built around any skeleton's bones.

pub mod batch;
mod dual_quat;
mod frame;
pub mod procedural;

pub use dual_quat::{DualQuat, Screw};
pub use frame::{FrameSkin, Twist};

use crate::AnimError;
use glam::{DMat4, DQuat, DVec3};

/// Influences per vertex at most (glTF's `JOINTS_0` / `WEIGHTS_0`).
pub const INFLUENCES: usize = 4;

/// How a skin follows its joints.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Linear blend skinning: the weighted sum of the joints' matrices.
    Linear,
    /// Dual-quaternion skinning: the weighted, hemisphere-aligned sum of the joints' unit dual quaternions.
    DualQuaternion,
}

impl Method {
    /// Every method, in the order a page lists them.
    pub const ALL: [Method; 2] = [Method::Linear, Method::DualQuaternion];

    /// The name a page and the JS API use: `"linear"`, `"dual-quaternion"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Method::Linear => "linear",
            Method::DualQuaternion => "dual-quaternion",
        }
    }

    /// The method of a name ([`Method::name`]'s inverse).
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// A vertex's influences: up to [`INFLUENCES`] joints and their weights (unused slots weigh 0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Influence {
    /// The joints' indices (an unused slot names any joint; its weight is 0).
    pub joints: [u32; INFLUENCES],
    /// Not negative, not all zero; normalised to sum to 1 when the skin is made.
    pub weights: [f64; INFLUENCES],
}

/// A mesh in its bind pose with each vertex's influences.
#[derive(Clone, Debug, PartialEq)]
pub struct Skin {
    positions: Vec<DVec3>,
    normals: Vec<DVec3>,
    influences: Vec<Influence>,
    triangles: Vec<[u32; 3]>,
    /// One more than the largest joint index a vertex names: the transforms a pose must give at least.
    joints: usize,
}

/// The most vertices a skin may have.
pub const MAX_VERTICES: usize = 1 << 22;

impl Skin {
    /// A skin from its bind-pose vertices, unit normals, influences (weights normalised here) and triangles.
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when the normals or influences are not one per vertex;
    /// [`AnimError::OutOfRange`] for more than [`MAX_VERTICES`] vertices, a position or normal not finite,
    /// a weight negative or not finite, a vertex whose weights are all zero, or a triangle's corner that is
    /// not a vertex.
    pub fn new(
        positions: Vec<DVec3>,
        normals: Vec<DVec3>,
        influences: Vec<Influence>,
        triangles: Vec<[u32; 3]>,
    ) -> Result<Self, AnimError> {
        let n = positions.len();
        if n > MAX_VERTICES {
            return Err(crate::bounds::out_of_range("positions", n as f64, "at most 4194304 vertices"));
        }
        if normals.len() != n {
            return Err(AnimError::LengthMismatch { name: "normals", expected: n, actual: normals.len() });
        }
        if influences.len() != n {
            return Err(AnimError::LengthMismatch { name: "influences", expected: n, actual: influences.len() });
        }
        if let Some(p) = positions.iter().chain(&normals).find(|p| !p.is_finite()) {
            let bad = p.to_array().into_iter().find(|v| !v.is_finite()).unwrap_or(f64::NAN);
            return Err(crate::bounds::out_of_range("positions", bad, "finite numbers"));
        }
        let mut influences = influences;
        let mut joints = 0;
        for inf in &mut influences {
            if let Some(&w) = inf.weights.iter().find(|w| !(w.is_finite() && **w >= 0.0)) {
                return Err(crate::bounds::out_of_range("weights", w, "[0, ∞)"));
            }
            let sum: f64 = inf.weights.iter().sum();
            if !(sum > 0.0 && sum.is_finite()) {
                return Err(crate::bounds::out_of_range("weights", sum, "a positive sum for every vertex"));
            }
            for (w, j) in inf.weights.iter_mut().zip(inf.joints) {
                *w /= sum;
                if *w > 0.0 {
                    joints = joints.max(j as usize + 1);
                }
            }
        }
        if let Some(&c) = triangles.iter().flatten().find(|&&c| c as usize >= n) {
            return Err(crate::bounds::out_of_range("triangles", f64::from(c), "a vertex index"));
        }
        Ok(Self { positions, normals, influences, triangles, joints })
    }

    /// The bind-pose vertices.
    #[must_use]
    pub fn positions(&self) -> &[DVec3] {
        &self.positions
    }

    /// The bind-pose normals.
    #[must_use]
    pub fn normals(&self) -> &[DVec3] {
        &self.normals
    }

    /// Each vertex's influences (weights summing to 1).
    #[must_use]
    pub fn influences(&self) -> &[Influence] {
        &self.influences
    }

    /// The triangles, counter-clockwise seen from outside.
    #[must_use]
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The joint transforms a pose must give at least (one more than the largest joint index weighted).
    #[must_use]
    pub fn joints_needed(&self) -> usize {
        self.joints
    }

    fn check_pose(&self, given: usize, out_len: usize) -> Result<(), AnimError> {
        if given < self.joints {
            return Err(AnimError::LengthMismatch { name: "transforms", expected: self.joints, actual: given });
        }
        if out_len != self.positions.len() {
            return Err(AnimError::LengthMismatch { name: "out", expected: self.positions.len(), actual: out_len });
        }
        Ok(())
    }

    /// Linear blend skinning by the joints' skinning matrices `S_j` (see the module's documentation) into
    /// `out` (positions, normals; one each per vertex).
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when there are fewer matrices than [`Skin::joints_needed`] or `out`'s
    /// lengths are not the vertex count.
    pub fn skin_linear(&self, skin: &[DMat4], out: &mut [(DVec3, DVec3)]) -> Result<(), AnimError> {
        self.check_pose(skin.len(), out.len())?;
        for (((p, n), inf), o) in self.positions.iter().zip(&self.normals).zip(&self.influences).zip(out.iter_mut()) {
            let mut m = DMat4::ZERO;
            for (j, w) in inf.joints.iter().zip(inf.weights) {
                if w > 0.0 {
                    m += skin[*j as usize] * w;
                }
            }
            *o = (m.transform_point3(*p), m.transform_vector3(*n).normalize_or_zero());
        }
        Ok(())
    }

    /// Dual-quaternion skinning by the joints' unit dual quaternions (see the module's documentation).
    ///
    /// # Errors
    /// As [`Skin::skin_linear`].
    pub fn skin_dual(&self, skin: &[DualQuat], out: &mut [(DVec3, DVec3)]) -> Result<(), AnimError> {
        self.check_pose(skin.len(), out.len())?;
        for (((p, n), inf), o) in self.positions.iter().zip(&self.normals).zip(&self.influences).zip(out.iter_mut()) {
            let b = blend_dual(skin, inf);
            *o = (b.transform_point(*p), b.transform_vector(*n).normalize_or_zero());
        }
        Ok(())
    }
}

/// The vertex's blended, normalised dual quaternion: each joint's in the first one's hemisphere.
fn blend_dual(skin: &[DualQuat], inf: &Influence) -> DualQuat {
    let first = skin[inf.joints[0] as usize].real;
    let mut b = DualQuat { real: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), dual: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0) };
    for (j, w) in inf.joints.iter().zip(inf.weights) {
        if w > 0.0 {
            let q = skin[*j as usize];
            // Antipodality: −q̂ is the same transform; blending it as it is would cancel instead of average.
            let s = if first.dot(q.real) < 0.0 { -w } else { w };
            b = b.add(&q.scale(s));
        }
    }
    // Weights summing to 1 in one hemisphere: ‖r‖ ≥ the largest weight's share, never 0 for rotations
    // under 180° apart; opposite ones (exactly 180°, equal weights) fall back to the first joint's.
    b.normalize().unwrap_or(skin[inf.joints[0] as usize])
}

/// The skinning matrices `S_j = W_j · B_j⁻¹` of a pose: world rotations and positions now and in the bind
/// pose (one each per joint).
///
/// # Errors
/// [`AnimError::LengthMismatch`] when the four slices' lengths differ.
pub fn skinning_matrices(
    rotations: &[DQuat],
    positions: &[DVec3],
    bind_rotations: &[DQuat],
    bind_positions: &[DVec3],
) -> Result<Vec<DMat4>, AnimError> {
    Ok(skinning_duals(rotations, positions, bind_rotations, bind_positions)?.iter().map(DualQuat::to_mat4).collect())
}

/// The skinning transforms of a pose as unit dual quaternions (see [`skinning_matrices`]).
///
/// # Errors
/// As [`skinning_matrices`].
pub fn skinning_duals(
    rotations: &[DQuat],
    positions: &[DVec3],
    bind_rotations: &[DQuat],
    bind_positions: &[DVec3],
) -> Result<Vec<DualQuat>, AnimError> {
    let n = rotations.len();
    for (name, len) in [
        ("positions", positions.len()),
        ("bind_rotations", bind_rotations.len()),
        ("bind_positions", bind_positions.len()),
    ] {
        if len != n {
            return Err(AnimError::LengthMismatch { name, expected: n, actual: len });
        }
    }
    Ok((0..n)
        .map(|j| {
            let now = DualQuat::from_rotation_translation(rotations[j], positions[j]);
            let bind = DualQuat::from_rotation_translation(bind_rotations[j], bind_positions[j]);
            now.mul(&bind.inverse())
        })
        .collect())
}

/// `Ok` when every position is a skeleton's coordinate (finite, within ±[`crate::skeleton::MAX_COORDINATE`]:
/// what `f32` batches and volumes still hold), else the out-of-range error about `name`.
fn coordinates(name: &'static str, positions: &[DVec3]) -> Result<(), AnimError> {
    let Some(p) = positions.iter().find(|p| !crate::skeleton::is_coordinate(**p)) else { return Ok(()) };
    let bad = p
        .to_array()
        .into_iter()
        .find(|v| !(v.is_finite() && v.abs() <= crate::skeleton::MAX_COORDINATE))
        .unwrap_or(f64::NAN);
    Err(crate::bounds::out_of_range(name, bad, "finite, within ±1e12"))
}

/// The signed volume a closed mesh encloses (the divergence theorem: `Σ a · (b × c) / 6` over its
/// triangles, counter-clockwise from outside); for several closed parts, the sum of theirs.
#[must_use]
pub fn volume(positions: &[DVec3], triangles: &[[u32; 3]]) -> f64 {
    triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| positions.get(i as usize).copied().unwrap_or(DVec3::ZERO));
            a.dot(b.cross(c))
        })
        .sum::<f64>()
        / 6.0
}
