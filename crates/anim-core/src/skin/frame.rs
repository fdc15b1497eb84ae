//! A skin as a page draws it frame after frame: its bind pose in the `f32` layouts of [`super::batch`],
//! the skinning transforms of the last pose (after an optional twist of one joint about its bone), the
//! skinned vertices, and what a page reads off them (the renderer's surface, a joint's narrowest
//! cross-section, the enclosed volume, a joint's screw).

use super::procedural::{self, ProceduralSkin, Ring};
use super::{DualQuat, Method, Screw, Skin, batch, volume};
use crate::AnimError;
use crate::layout::{Record, SurfaceVertex};
use glam::{DQuat, DVec3};

/// A twist of one joint about its bone before skinning: `joint`'s subtree turned by `angle` (radians) about
/// the line from `joint` to `child` ([`procedural::twist`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist {
    /// The joint twisted.
    pub joint: usize,
    /// The far end of its bone (the twist's axis runs from `joint` to it).
    pub child: usize,
    /// Radians.
    pub angle: f64,
}

/// A skin, its rings and its skeleton's bind pose, with the last pose skinned.
#[derive(Clone, Debug)]
pub struct FrameSkin {
    skin: Skin,
    rings: Vec<Ring>,
    parents: Vec<Option<usize>>,
    bind_rotations: Vec<DQuat>,
    bind_positions: Vec<DVec3>,
    positions: Vec<f32>,
    normals: Vec<f32>,
    joints: Vec<u32>,
    weights: Vec<f32>,
    /// The last pose (twisted): world rotations and positions.
    posed_rotations: Vec<DQuat>,
    posed_positions: Vec<DVec3>,
    duals: Vec<DualQuat>,
    transforms: Vec<f32>,
    out_positions: Vec<f32>,
    out_normals: Vec<f32>,
    rest_volume: f64,
}

impl FrameSkin {
    /// A procedural skin ([`procedural::around`]) around a skeleton in its bind pose (world positions, no
    /// turns: a BVH clip's rest pose), in its bind pose until the first [`FrameSkin::pose`].
    ///
    /// # Errors
    /// As [`procedural::around`].
    pub fn around(
        parents: &[Option<usize>],
        positions: &[DVec3],
        options: &procedural::Options,
    ) -> Result<Self, AnimError> {
        let ProceduralSkin { skin, rings } = procedural::around(parents, positions, options)?;
        let f = |v: &[DVec3]| v.iter().flat_map(|p| p.as_vec3().to_array()).collect::<Vec<f32>>();
        let n = parents.len();
        let ps = f(skin.positions());
        let rest_volume = volume(skin.positions(), skin.triangles());
        Ok(Self {
            positions: ps.clone(),
            normals: f(skin.normals()),
            joints: skin.influences().iter().flat_map(|i| i.joints).collect(),
            weights: skin.influences().iter().flat_map(|i| i.weights.map(|w| w as f32)).collect(),
            out_normals: f(skin.normals()),
            out_positions: ps,
            skin,
            rings,
            parents: parents.to_vec(),
            bind_rotations: vec![DQuat::IDENTITY; n],
            bind_positions: positions.to_vec(),
            posed_rotations: vec![DQuat::IDENTITY; n],
            posed_positions: positions.to_vec(),
            duals: vec![DualQuat::IDENTITY; n],
            transforms: Vec::new(),
            rest_volume,
        })
    }

    /// The skin and its rings.
    #[must_use]
    pub fn skin(&self) -> &Skin {
        &self.skin
    }

    /// The tube rings, bone after bone.
    #[must_use]
    pub fn rings(&self) -> &[Ring] {
        &self.rings
    }

    /// Skins the mesh for a pose (world rotations and positions, one each per joint), twisted first by
    /// `twist` where given.
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when the pose is not one rotation and one position per joint; the
    /// twist's errors ([`procedural::twist`]); [`AnimError::OutOfRange`] for a rotation that is not unit (to
    /// 1e-6) or not finite, or a position not finite or beyond ±1e12. Nothing changes then.
    pub fn pose(
        &mut self,
        method: Method,
        rotations: &[DQuat],
        positions: &[DVec3],
        twist: Option<Twist>,
    ) -> Result<(), AnimError> {
        let n = self.parents.len();
        for (name, len) in [("rotations", rotations.len()), ("positions", positions.len())] {
            if len != n {
                return Err(AnimError::LengthMismatch { name, expected: n, actual: len });
            }
        }
        if let Some(q) = rotations.iter().find(|q| !(q.is_finite() && (q.length() - 1.0).abs() <= 1e-6)) {
            return Err(crate::bounds::out_of_range("rotations", q.length(), "unit quaternions (|q| = 1 to 1e-6)"));
        }
        super::coordinates("positions", positions)?;
        let (mut r, mut p) = (rotations.to_vec(), positions.to_vec());
        if let Some(t) = twist {
            procedural::twist(&self.parents, &mut r, &mut p, t.joint, t.child, t.angle)?;
        }
        self.duals = super::skinning_duals(&r, &p, &self.bind_rotations, &self.bind_positions)?;
        self.posed_rotations = r;
        self.posed_positions = p;
        self.transforms.clear();
        match method {
            Method::Linear => {
                self.transforms.extend(self.duals.iter().flat_map(|d| d.to_mat4().as_mat4().to_cols_array()));
                batch::skin_linear_f32(
                    &self.positions,
                    &self.normals,
                    &self.joints,
                    &self.weights,
                    &self.transforms,
                    &mut self.out_positions,
                    &mut self.out_normals,
                )
            }
            Method::DualQuaternion => {
                self.transforms.extend(self.duals.iter().flat_map(|d| {
                    [d.real.w, d.real.x, d.real.y, d.real.z, d.dual.w, d.dual.x, d.dual.y, d.dual.z].map(|v| v as f32)
                }));
                batch::skin_dual_f32(
                    &self.positions,
                    &self.normals,
                    &self.joints,
                    &self.weights,
                    &self.transforms,
                    &mut self.out_positions,
                    &mut self.out_normals,
                )
            }
        }
    }

    /// Each joint's inverse bind matrix `B_j⁻¹` (16 `f32`, column-major: glTF's `inverseBindMatrices`).
    #[must_use]
    pub fn inverse_bind_matrices(&self) -> Vec<f32> {
        self.bind_rotations
            .iter()
            .zip(&self.bind_positions)
            .flat_map(|(r, p)| {
                DualQuat::from_rotation_translation(*r, *p).inverse().to_mat4().as_mat4().to_cols_array()
            })
            .collect()
    }

    /// The skinned vertices of the last pose, 3 `f32` a vertex (the bind pose before any).
    #[must_use]
    pub fn positions_f32(&self) -> &[f32] {
        &self.out_positions
    }

    /// Their normals, 3 `f32` a vertex.
    #[must_use]
    pub fn normals_f32(&self) -> &[f32] {
        &self.out_normals
    }

    /// The bind-pose vertices and normals, 3 `f32` a vertex each (a glTF mesh's `POSITION` and `NORMAL`).
    #[must_use]
    pub fn bind_f32(&self) -> (&[f32], &[f32]) {
        (&self.positions, &self.normals)
    }

    /// The last pose's world positions, after the twist.
    #[must_use]
    pub fn posed_positions(&self) -> &[DVec3] {
        &self.posed_positions
    }

    /// The last pose's world rotations, after the twist.
    #[must_use]
    pub fn posed_rotations(&self) -> &[DQuat] {
        &self.posed_rotations
    }

    fn skinned(&self) -> Vec<DVec3> {
        self.out_positions.chunks_exact(3).map(|c| DVec3::new(c[0].into(), c[1].into(), c[2].into())).collect()
    }

    /// The renderer's surface of the last pose: three [`SurfaceVertex`] records a triangle, each position
    /// `p · scale + offset` (the scene's units, a second figure beside the first), in `color` (linear RGB),
    /// into `out` (resized).
    pub fn surface_f32(&self, color: [f32; 3], scale: f32, offset: [f32; 3], out: &mut Vec<f32>) {
        out.clear();
        out.resize(self.skin.triangles().len() * 3 * SurfaceVertex::FLOATS, 0.0);
        let (p, n) = (&self.out_positions, &self.out_normals);
        for (t, chunk) in self.skin.triangles().iter().flatten().zip(out.chunks_exact_mut(SurfaceVertex::FLOATS)) {
            let i = 3 * *t as usize;
            SurfaceVertex {
                position: [p[i] * scale + offset[0], p[i + 1] * scale + offset[1], p[i + 2] * scale + offset[2]],
                normal: [n[i], n[i + 1], n[i + 2]],
                color,
            }
            .write(chunk);
        }
    }

    /// Joint `j`'s narrowest cross-section in the last pose, as a share of its bind-pose radius
    /// ([`procedural::narrowest`]); None when no bone meets `j`.
    #[must_use]
    pub fn narrowest(&self, j: usize) -> Option<f64> {
        procedural::narrowest(&self.rings, j, &self.skinned())
    }

    /// The volume the skin encloses in the last pose.
    #[must_use]
    pub fn volume(&self) -> f64 {
        volume(&self.skinned(), self.skin.triangles())
    }

    /// The volume it encloses in the bind pose.
    #[must_use]
    pub fn rest_volume(&self) -> f64 {
        self.rest_volume
    }

    /// Joint `j`'s skinning transform in the last pose as a screw ([`DualQuat::screw`]) — or, given `from`,
    /// the transform from joint `from`'s to `j`'s, `S_from⁻¹ · S_j` (for `from` the parent: what a vertex
    /// blended between the two must average; the linear blend loses most as its angle nears 180°). None past
    /// the joints.
    #[must_use]
    pub fn screw(&self, j: usize, from: Option<usize>) -> Option<Screw> {
        let q = self.duals.get(j)?;
        match from {
            None => Some(q.screw()),
            Some(f) => self.duals.get(f).map(|p| p.inverse().mul(q).screw()),
        }
    }
}
