//! Sampling a clip at any time: between frames by slerp per joint, by interpolating the Euler channels
//! (slide 12's argument, on real data), or stepped.

use super::Bvh;
use super::parse::{joint_rotation, joint_translation};
use crate::interp::slerp_shortest;
use crate::skeleton::{Pose, Skeleton};
use glam::{DQuat, DVec3};

/// How a pose between two frames is made.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FrameInterp {
    /// Each joint's rotation by the shortest-arc slerp between the two frames' rotations.
    Slerp,
    /// Each channel's value (degrees for rotations) linearly, then composed: what interpolating Euler
    /// angles does (a joint crossing ±180° in one channel spins the long way round).
    Euler,
    /// The earlier frame's pose, unchanged until the next frame.
    Step,
}

impl FrameInterp {
    /// All three.
    pub const ALL: [FrameInterp; 3] = [Self::Slerp, Self::Euler, Self::Step];

    /// `"slerp"`, `"euler"` or `"step"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Slerp => "slerp",
            Self::Euler => "euler",
            Self::Step => "step",
        }
    }

    /// The mode named `name`, or `None`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// Every joint's local rotation and translation at one time: what [`Bvh::local_pose_into`] fills, and
/// the scratch space of [`Bvh::world_pose_into`] (kept between calls so that sampling allocates nothing).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct LocalPose {
    /// Local rotations, unit quaternions.
    pub rotations: Vec<DQuat>,
    /// Translations (position channels), added to the offsets.
    pub translations: Vec<DVec3>,
}

/// How many ulps (relative to the frame number) a time may be off a frame's own time and still be that
/// frame: a product and a quotient each round by at most half an ulp, so a few cover both, and a time a
/// player means to fall between two frames is never that close to one.
const FRAME_TIME_ULPS: f64 = 4.0;

impl Bvh {
    /// The two frames around `time` (seconds, clamped to `[0, duration]`) and the fraction `u ∈ [0, 1)`
    /// between them; `None` for a clip with no frames. A frame's own time, `k × frame_time` computed in
    /// floating point, is frame `k` with `u = 0`, though the division may give `k − 1 + 0.999…`.
    #[must_use]
    pub fn frames_at(&self, time: f64) -> Option<(usize, usize, f64)> {
        if self.frames == 0 {
            return None;
        }
        let last = self.frames - 1;
        let mut f = if time.is_nan() { 0.0 } else { (time / self.frame_time).clamp(0.0, last as f64) };
        // Guards the rounding of a frame's own time: `k × frame_time / frame_time` lands within a few ulps
        // of k, on either side; below it, the floor would show the frame before.
        let nearest = f.round();
        if (f - nearest).abs() <= FRAME_TIME_ULPS * f64::EPSILON * nearest.max(1.0) {
            f = nearest;
        }
        let k = (f.floor() as usize).min(last);
        Some((k, (k + 1).min(last), f - k as f64))
    }

    /// The skeleton of the hierarchy (parents and offsets), in the rest pose.
    ///
    /// # Panics
    /// Never for a parsed clip (its hierarchy is a tree of at most the joint limit).
    #[must_use]
    pub fn skeleton(&self) -> Skeleton {
        let parents: Vec<Option<usize>> = self.joints.iter().map(|j| j.parent).collect();
        let offsets: Vec<DVec3> = self.joints.iter().map(|j| j.offset).collect();
        Skeleton::new(&parents, &offsets).expect("a parsed hierarchy is a tree")
    }

    /// Joint `j`'s translation in its parent's frame for a local pose: its offset plus its position channels
    /// (a glTF node's `translation`).
    #[must_use]
    pub fn node_translation(&self, j: usize, local: &LocalPose) -> DVec3 {
        self.joints[j].offset + local.translations.get(j).copied().unwrap_or(DVec3::ZERO)
    }

    /// Every joint's local rotation and translation at `time`, into the given vectors (reused).
    pub fn local_pose_into(&self, time: f64, interp: FrameInterp, local: &mut LocalPose) {
        let LocalPose { rotations, translations } = local;
        let n = self.joints.len();
        rotations.clear();
        translations.clear();
        let Some((k0, k1, u)) = self.frames_at(time) else {
            rotations.resize(n, DQuat::IDENTITY);
            translations.resize(n, DVec3::ZERO);
            return;
        };
        let (r0, r1) = (self.frame(k0), self.frame(k1));
        let cached = if interp == FrameInterp::Euler { &[][..] } else { self.frame_rotations() };
        let (q0, q1) =
            if cached.is_empty() { (&[][..], &[][..]) } else { (&cached[k0 * n..][..n], &cached[k1 * n..][..n]) };
        for (i, j) in self.joints.iter().enumerate() {
            let t0 = joint_translation(j, r0);
            let (q, t) = match interp {
                FrameInterp::Step => (q0[i], t0),
                FrameInterp::Slerp => {
                    let (a, b) = (q0[i], q1[i]);
                    // On a frame, or a joint that does not turn (an end site): nothing to interpolate.
                    let q = if u == 0.0 || a == b { a } else { slerp_shortest(a, b, u) };
                    let t = if j.channels.iter().any(|c| !c.is_rotation()) {
                        t0.lerp(joint_translation(j, r1), u)
                    } else {
                        t0
                    };
                    (q, t)
                }
                FrameInterp::Euler => {
                    let mut row = [0.0; 6];
                    let k = j.channels.len();
                    for c in 0..k {
                        let (a, b) = (r0[j.first_value + c], r1[j.first_value + c]);
                        row[c] = a + (b - a) * u;
                    }
                    let local = super::BvhJoint { first_value: 0, ..j.clone() };
                    (joint_rotation(&local, &row[..k]), joint_translation(&local, &row[..k]))
                }
            };
            rotations.push(q);
            translations.push(t);
        }
    }

    /// Every frame's local rotations (frame after frame, a joint each), composed from the channels on
    /// the first call and kept.
    fn frame_rotations(&self) -> &[DQuat] {
        self.rotations.get_or_init(|| {
            let mut out = Vec::with_capacity(self.frames * self.joints.len());
            for f in 0..self.frames {
                let row = self.frame(f);
                out.extend(self.joints.iter().map(|j| joint_rotation(j, row)));
            }
            out
        })
    }

    /// The world pose (positions in the file's units, rotations) of every joint at `time`, into `pose`
    /// (reused): the skeleton's forward kinematics on [`Bvh::local_pose_into`]'s locals.
    pub fn world_pose_into(&self, time: f64, interp: FrameInterp, scratch: &mut LocalPose, pose: &mut Pose) {
        self.local_pose_into(time, interp, scratch);
        crate::skeleton::forward_kinematics(
            self.joints.len(),
            |i| self.joints[i].parent,
            |i| self.joints[i].offset + scratch.translations[i],
            |i| scratch.rotations[i],
            pose,
        );
    }

    /// [`Bvh::world_pose_into`], allocating.
    #[must_use]
    pub fn world_pose(&self, time: f64, interp: FrameInterp) -> Pose {
        let mut pose = Pose::default();
        self.world_pose_into(time, interp, &mut LocalPose::default(), &mut pose);
        pose
    }
}
