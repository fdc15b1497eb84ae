//! Skeletons and forward kinematics: a tree of joints, each an orientation (slides 13–17) placed at an
//! offset from its parent, and the world pose of every joint from the local ones in one pass.
//!
//! A joint `i` has a parent `p` (or none: a root), a rest `offset` from the parent's origin in the parent's
//! frame, an optional `translation` added to it (a mocap file's position channels) and a `local` rotation
//! that turns everything below it. With `W` the world rotation and `P` the world position:
//!
//! ```text
//! W_i = W_p · local_i            P_i = P_p + W_p · (offset_i + translation_i)
//! W_root = local_root            P_root = offset_root + translation_root
//! ```
//!
//! which is `world_i = world_p ∘ (offset_i, local_i)` with rigid transforms. Parents come before their
//! children (`parent < i`), so one pass in index order computes every joint: a chain is the special case
//! `parent(i) = i − 1`. A joint's own rotation does not move the joint, only its children; an end effector
//! is a joint with no children (a BVH "End Site").

use crate::AnimError;
use crate::limits::JointLimit;
use glam::{DQuat, DVec3};

/// At most this many joints in one skeleton: a full-body mocap rig has 20–70, a hand 20 more; the limit
/// keeps a hostile file or argument from asking for gigabytes.
pub const MAX_JOINTS: usize = 1024;

/// The largest coordinate (of an offset, a translation or an IK target) a skeleton accepts: 1e12 world
/// units. Far beyond any scene (a kilometre in millimetres is 1e6), and small enough that sums and
/// squared distances of a thousand joints stay far from `f64`'s overflow.
pub const MAX_COORDINATE: f64 = 1e12;

/// Whether every component of `v` is finite and within ±[`MAX_COORDINATE`].
#[must_use]
pub fn is_coordinate(v: DVec3) -> bool {
    // `max_element` skips NaN: finiteness first.
    v.is_finite() && v.abs().max_element() <= MAX_COORDINATE
}

/// A tree of joints with their local rotations and translations: the pose a solver changes and
/// [`Skeleton::forward`] turns into world positions and rotations.
#[derive(Clone, Debug, PartialEq)]
pub struct Skeleton {
    parents: Vec<Option<usize>>,
    offsets: Vec<DVec3>,
    /// Local rotations, unit quaternions (the rest pose is all identity).
    pub(crate) local: Vec<DQuat>,
    translations: Vec<DVec3>,
    pub(crate) limits: Vec<JointLimit>,
}

/// World positions and rotations of every joint, in the skeleton's joint order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Pose {
    /// `P_i`, world units.
    pub positions: Vec<DVec3>,
    /// `W_i`, unit quaternions.
    pub rotations: Vec<DQuat>,
}

impl Skeleton {
    /// A skeleton from each joint's parent (`None` for a root) and rest offset, in the rest pose
    /// (identity rotations, zero translations, no limits).
    ///
    /// # Errors
    /// [`AnimError::BadSkeleton`] when there are no joints or more than [`MAX_JOINTS`], when the lengths
    /// differ, when a parent does not come before its child (which also rules out cycles), or when an
    /// offset is not finite or beyond ±[`MAX_COORDINATE`].
    pub fn new(parents: &[Option<usize>], offsets: &[DVec3]) -> Result<Self, AnimError> {
        if parents.is_empty() || parents.len() > MAX_JOINTS {
            return Err(AnimError::BadSkeleton { joint: parents.len(), why: "needs 1 to 1024 joints" });
        }
        if offsets.len() != parents.len() {
            return Err(AnimError::LengthMismatch { name: "offsets", expected: parents.len(), actual: offsets.len() });
        }
        for (i, p) in parents.iter().enumerate() {
            if p.is_some_and(|p| p >= i) {
                return Err(AnimError::BadSkeleton { joint: i, why: "a parent must come before its child" });
            }
            if !is_coordinate(offsets[i]) {
                return Err(AnimError::BadSkeleton { joint: i, why: "the offset is not finite or beyond ±1e12" });
            }
        }
        let n = parents.len();
        Ok(Self {
            parents: parents.to_vec(),
            offsets: offsets.to_vec(),
            local: vec![DQuat::IDENTITY; n],
            translations: vec![DVec3::ZERO; n],
            limits: vec![JointLimit::Free; n],
        })
    }

    /// A chain: joint 0 at `origin`, each next joint at `offsets[i]` from the one before.
    ///
    /// # Errors
    /// As [`Skeleton::new`].
    pub fn chain(offsets: &[DVec3]) -> Result<Self, AnimError> {
        let parents: Vec<Option<usize>> = (0..offsets.len()).map(|i| i.checked_sub(1)).collect();
        Self::new(&parents, offsets)
    }

    /// How many joints.
    #[must_use]
    pub fn joint_count(&self) -> usize {
        self.parents.len()
    }

    /// Each joint's parent, `None` for a root.
    #[must_use]
    pub fn parents(&self) -> &[Option<usize>] {
        &self.parents
    }

    /// Each joint's rest offset from its parent, in the parent's frame.
    #[must_use]
    pub fn offsets(&self) -> &[DVec3] {
        &self.offsets
    }

    /// Each joint's local rotation (unit quaternions).
    #[must_use]
    pub fn local_rotations(&self) -> &[DQuat] {
        &self.local
    }

    /// Each joint's translation (added to its offset).
    #[must_use]
    pub fn translations(&self) -> &[DVec3] {
        &self.translations
    }

    /// Each joint's limit.
    #[must_use]
    pub fn limits(&self) -> &[JointLimit] {
        &self.limits
    }

    /// Sets joint `i`'s local rotation to `q` (normalised), clamped to the joint's limit.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a joint index past the end; [`AnimError::ZeroQuaternion`] for a zero
    /// or non-finite `q`.
    pub fn set_local_rotation(&mut self, i: usize, q: DQuat) -> Result<(), AnimError> {
        self.check_index(i)?;
        if !q.is_finite() {
            return Err(AnimError::ZeroQuaternion);
        }
        let q = crate::quat::normalize(q)?;
        self.local[i] = self.limits[i].apply(q);
        Ok(())
    }

    /// Sets joint `i`'s translation (added to its offset; a mocap file's position channels).
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a joint index past the end or a translation not finite or beyond
    /// ±[`MAX_COORDINATE`].
    pub fn set_translation(&mut self, i: usize, t: DVec3) -> Result<(), AnimError> {
        self.check_index(i)?;
        if !is_coordinate(t) {
            let value = t.abs().max_element();
            return Err(AnimError::OutOfRange { name: "translation", value, range: "[−1e12, 1e12]" });
        }
        self.translations[i] = t;
        Ok(())
    }

    /// Sets joint `i`'s limit and clamps its current rotation to it.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a joint index past the end; the limit's own errors
    /// ([`JointLimit::validate`]).
    pub fn set_limit(&mut self, i: usize, limit: JointLimit) -> Result<(), AnimError> {
        self.check_index(i)?;
        let limit = limit.validate()?;
        self.local[i] = limit.apply(self.local[i]);
        self.limits[i] = limit;
        Ok(())
    }

    /// Puts every joint back in the rest pose (identity rotations, limits permitting).
    pub fn reset(&mut self) {
        for (q, l) in self.local.iter_mut().zip(&self.limits) {
            *q = l.apply(DQuat::IDENTITY);
        }
    }

    fn check_index(&self, i: usize) -> Result<(), AnimError> {
        if i < self.joint_count() {
            Ok(())
        } else {
            Err(AnimError::OutOfRange { name: "joint", value: i as f64, range: "[0, jointCount)" })
        }
    }

    /// The world pose of every joint, in one pass (see the module's formulas).
    #[must_use]
    pub fn forward(&self) -> Pose {
        let mut pose = Pose::default();
        self.forward_into(&mut pose);
        pose
    }

    /// [`Skeleton::forward`] into `pose`, reusing its storage.
    pub fn forward_into(&self, pose: &mut Pose) {
        forward_kinematics(
            self.joint_count(),
            |i| self.parents[i],
            |i| self.offsets[i] + self.translations[i],
            |i| self.local[i],
            pose,
        );
    }

    /// The joints from the root of `effector`'s tree down to `effector`, root first.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a joint index past the end.
    pub fn path_to(&self, effector: usize) -> Result<Vec<usize>, AnimError> {
        self.check_index(effector)?;
        let mut path = vec![effector];
        let mut j = effector;
        while let Some(p) = self.parents[j] {
            path.push(p);
            j = p;
        }
        path.reverse();
        Ok(path)
    }

    /// Whether joint `a` is `b` or one of `b`'s ancestors (so that turning `a` moves `b`).
    #[must_use]
    pub fn is_ancestor_or_self(&self, a: usize, b: usize) -> bool {
        let mut j = Some(b);
        while let Some(k) = j {
            if k == a {
                return true;
            }
            if k < a {
                return false;
            }
            j = self.parents[k];
        }
        false
    }

    /// The length of the bone from joint `i`'s parent to `i`: `‖offset_i + translation_i‖`.
    #[must_use]
    pub fn bone_length(&self, i: usize) -> f64 {
        (self.offsets[i] + self.translations[i]).length()
    }
}

/// Forward kinematics, the one pass every joint tree uses (a [`Skeleton`], a BVH clip's frame): for each
/// joint `i` in order (each parent before its child), with `o_i` its offset plus translation and `r_i` its
/// local rotation, `W_i = W_p · r_i` and `P_i = P_p + W_p o_i` (a root: `W_i = r_i`, `P_i = o_i`), into
/// `pose` (resized to `n`).
pub fn forward_kinematics(
    n: usize,
    parent: impl Fn(usize) -> Option<usize>,
    offset: impl Fn(usize) -> DVec3,
    local: impl Fn(usize) -> DQuat,
    pose: &mut Pose,
) {
    pose.positions.resize(n, DVec3::ZERO);
    pose.rotations.resize(n, DQuat::IDENTITY);
    for i in 0..n {
        let (o, r) = (offset(i), local(i));
        match parent(i) {
            None => {
                pose.positions[i] = o;
                pose.rotations[i] = r;
            }
            Some(p) => {
                let wp = pose.rotations[p];
                pose.positions[i] = pose.positions[p] + wp * o;
                // Renormalised: a product of unit quaternions drifts by an ulp per level, and a 70-joint
                // rig would carry 70 of them into its fingertips.
                pose.rotations[i] = (wp * r).normalize();
            }
        }
    }
}
