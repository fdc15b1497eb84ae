//! Retargeting: a motion captured on one skeleton played on another of other proportions and joint names
//! (the next thing a student with a BVH file asks of a viewer). Joints are matched through a common set of
//! humanoid parts ([`Part`]) by name — Mixamo's `mixamorig:*`, CMU's, and the BioVision names of the bundled
//! clip — or by a hand-made map; each matched target joint is turned as its source joint is, measured from the
//! rest pose, with its bone kept pointing where the source's points:
//!
//! ```text
//! W_t(τ) = W_s(τ) · W_s,rest⁻¹ · A_t · W_t,rest      A_t: the shortest turn taking the target's rest bone
//!                                                    direction onto the source's (both in the world)
//! ```
//!
//! An unmatched target joint keeps its rest turn relative to its parent. Positions follow from the target's
//! own offsets (forward kinematics); the root moves by the source root's displacement scaled by the ratio of
//! the two skeletons' hip heights (the height of the root above the lowest joint at rest), so the feet stay on
//! the ground; in place, its horizontal displacement is dropped (the viewers' "in place" mode).

use crate::AnimError;
use crate::bounds::out_of_range;
use crate::skeleton::{Pose, Skeleton};
use glam::{DQuat, DVec3};

/// The humanoid parts a name is matched to, in the order a bone looks for the next one along its chain.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Part {
    /// The root of a humanoid: the pelvis.
    Hips,
    /// The lower spine (abdomen).
    Spine,
    /// The upper spine.
    Chest,
    /// The neck.
    Neck,
    /// The head.
    Head,
    /// The left shoulder (clavicle).
    LeftShoulder,
    /// The left upper arm.
    LeftUpperArm,
    /// The left forearm.
    LeftForearm,
    /// The left hand.
    LeftHand,
    /// The right shoulder (clavicle).
    RightShoulder,
    /// The right upper arm.
    RightUpperArm,
    /// The right forearm.
    RightForearm,
    /// The right hand.
    RightHand,
    /// The left thigh.
    LeftThigh,
    /// The left shin.
    LeftShin,
    /// The left foot.
    LeftFoot,
    /// The left toes.
    LeftToes,
    /// The right thigh.
    RightThigh,
    /// The right shin.
    RightShin,
    /// The right foot.
    RightFoot,
    /// The right toes.
    RightToes,
}

/// Each part's names in the common rigs, compared without case, with `mixamorig:` (and any `…:` namespace)
/// and `_`, `-`, `.` and spaces removed: the BioVision and Mixamo names (`LeftForeArm`), CMU's (`lForeArm`,
/// `lShldr`, `lThigh`, `lShin`), and the usual variants (`Pelvis`, `UpperArm`, `LowerArm`, `UpLeg`, `Calf`).
const NAMES: [(Part, &[&str]); 21] = [
    (Part::Hips, &["hips", "hip", "pelvis", "root"]),
    (Part::Spine, &["spine", "abdomen", "spine1", "waist"]),
    (Part::Chest, &["chest", "spine2", "upperchest", "thorax"]),
    (Part::Neck, &["neck", "neck1"]),
    (Part::Head, &["head"]),
    (Part::LeftShoulder, &["leftshoulder", "lcollar", "lclavicle", "leftclavicle", "shoulderl", "clavicleL"]),
    (Part::LeftUpperArm, &["leftarm", "lshldr", "leftupperarm", "lupperarm", "upperarml", "lhumerus"]),
    (Part::LeftForearm, &["leftforearm", "lforearm", "leftlowerarm", "llowerarm", "forearml", "lowerarml", "lradius"]),
    (Part::LeftHand, &["lefthand", "lhand", "handl", "lwrist"]),
    (Part::RightShoulder, &["rightshoulder", "rcollar", "rclavicle", "rightclavicle", "shoulderr", "clavicler"]),
    (Part::RightUpperArm, &["rightarm", "rshldr", "rightupperarm", "rupperarm", "upperarmr", "rhumerus"]),
    (
        Part::RightForearm,
        &["rightforearm", "rforearm", "rightlowerarm", "rlowerarm", "forearmr", "lowerarmr", "rradius"],
    ),
    (Part::RightHand, &["righthand", "rhand", "handr", "rwrist"]),
    (Part::LeftThigh, &["leftupleg", "lthigh", "leftthigh", "lupleg", "thighl", "lfemur", "leftupperleg"]),
    (
        Part::LeftShin,
        &["leftleg", "lshin", "leftshin", "lcalf", "leftcalf", "shinl", "calfl", "ltibia", "leftlowerleg"],
    ),
    (Part::LeftFoot, &["leftfoot", "lfoot", "footl", "lankle"]),
    (Part::LeftToes, &["lefttoebase", "lefttoe", "ltoe", "ltoes", "toel", "ltoebase"]),
    (Part::RightThigh, &["rightupleg", "rthigh", "rightthigh", "rupleg", "thighr", "rfemur", "rightupperleg"]),
    (
        Part::RightShin,
        &["rightleg", "rshin", "rightshin", "rcalf", "rightcalf", "shinr", "calfr", "rtibia", "rightlowerleg"],
    ),
    (Part::RightFoot, &["rightfoot", "rfoot", "footr", "rankle"]),
    (Part::RightToes, &["righttoebase", "righttoe", "rtoe", "rtoes", "toer", "rtoebase"]),
];

/// A name as [`NAMES`] compares it: the part after the last `:` (a namespace such as `mixamorig:`), lower
/// case, without `_`, `-`, `.` and spaces.
fn normalise(name: &str) -> String {
    let base = name.rsplit(':').next().unwrap_or(name);
    base.chars().filter(|c| !matches!(c, '_' | '-' | '.' | ' ')).flat_map(char::to_lowercase).collect()
}

impl Part {
    /// The part a joint's name names, if any of the common rigs' names ([`NAMES`]).
    #[must_use]
    pub fn of(name: &str) -> Option<Part> {
        let n = normalise(name);
        NAMES.iter().find(|(_, names)| names.iter().any(|m| normalise(m) == n)).map(|(p, _)| *p)
    }
}

/// A motion retargeted from one skeleton to another (see the module's documentation).
#[derive(Clone, Debug, PartialEq)]
pub struct Retarget {
    /// For each target joint, its source joint.
    map: Vec<Option<usize>>,
    /// For each matched target joint, `W_s,rest⁻¹ · A_t · W_t,rest`.
    correction: Vec<DQuat>,
    target: Skeleton,
    target_rest: Pose,
    source_root_rest: DVec3,
    /// Target hip height over the source's.
    scale: f64,
}

/// Options of a retarget.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RetargetOptions {
    /// Drop the root's horizontal motion (x and z): the figure walks on the spot.
    pub in_place: bool,
}

/// The height of the root above the lowest joint, at rest (its hip height), or the skeleton's size when flat.
fn hip_height(rest: &Pose) -> f64 {
    let lowest = rest.positions.iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
    let h = rest.positions.first().map_or(0.0, |r| r.y - lowest);
    if h > 0.0 { h } else { 1.0 }
}

impl Retarget {
    /// Matches `target`'s joints to `source`'s: by `pairs` first (target joint, source joint), then by the parts
    /// both joints' names name ([`Part::of`]); both skeletons in their rest poses.
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when a names list is not one per joint; [`AnimError::OutOfRange`] for a pair
    /// naming no joint (`"map"`), or when no joint is matched (`"target_names"`).
    pub fn new(
        source: &Skeleton,
        source_names: &[String],
        target: &Skeleton,
        target_names: &[String],
        pairs: &[(usize, usize)],
    ) -> Result<Self, AnimError> {
        let (ns, nt) = (source.joint_count(), target.joint_count());
        if source_names.len() != ns {
            return Err(AnimError::LengthMismatch { name: "source_names", expected: ns, actual: source_names.len() });
        }
        if target_names.len() != nt {
            return Err(AnimError::LengthMismatch { name: "target_names", expected: nt, actual: target_names.len() });
        }
        let mut map: Vec<Option<usize>> = vec![None; nt];
        for &(t, s) in pairs {
            if t >= nt {
                return Err(out_of_range("map", t as f64, "a target joint's index"));
            }
            if s >= ns {
                return Err(out_of_range("map", s as f64, "a source joint's index"));
            }
            map[t] = Some(s);
        }
        let source_parts: Vec<Option<Part>> = source_names.iter().map(|n| Part::of(n)).collect();
        let target_parts: Vec<Option<Part>> = target_names.iter().map(|n| Part::of(n)).collect();
        for t in 0..nt {
            if map[t].is_none()
                && let Some(p) = target_parts[t]
            {
                map[t] = source_parts.iter().position(|q| *q == Some(p));
            }
        }
        // Two skeletons with one root each: their roots match when nothing else says so.
        if map[0].is_none()
            && target.parents()[0].is_none()
            && source.parents()[0].is_none()
            && map.iter().any(Option::is_some)
        {
            map[0] = Some(0);
        }
        if map.iter().all(Option::is_none) {
            return Err(out_of_range("target_names", 0.0, "names of which at least one is matched"));
        }
        let (source_rest, target_rest) = (source.forward(), target.forward());
        let correction = (0..nt)
            .map(|t| match map[t] {
                Some(s) => {
                    // The bone towards the nearest matched descendant, in both skeletons at rest.
                    let align = nearest_matched(target, &map, t)
                        .and_then(|d| {
                            let dt = target_rest.positions[d] - target_rest.positions[t];
                            let ds = source_rest.positions[map[d]?] - source_rest.positions[s];
                            crate::quat::from_rotation_arc(dt, ds).ok()
                        })
                        .unwrap_or(DQuat::IDENTITY);
                    (source_rest.rotations[s].conjugate() * align * target_rest.rotations[t]).normalize()
                }
                None => DQuat::IDENTITY,
            })
            .collect();
        let scale = hip_height(&target_rest) / hip_height(&source_rest);
        Ok(Self {
            map,
            correction,
            target: target.clone(),
            source_root_rest: source_rest.positions[0],
            target_rest,
            scale,
        })
    }

    /// Each target joint's source joint.
    #[must_use]
    pub fn map(&self) -> &[Option<usize>] {
        &self.map
    }

    /// The target's hip height over the source's: the scale of the root's motion.
    #[must_use]
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The target's world pose for the source's world pose `source` (its joints' rotations and positions), into
    /// `out`.
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when `source` is not the source skeleton's size.
    pub fn apply(&self, source: &Pose, options: &RetargetOptions, out: &mut Pose) -> Result<(), AnimError> {
        let ns = self.map.iter().flatten().max().map_or(0, |m| m + 1);
        if source.rotations.len() < ns || source.positions.len() < ns || source.positions.is_empty() {
            return Err(AnimError::LengthMismatch {
                name: "source",
                expected: ns.max(1),
                actual: source.rotations.len().min(source.positions.len()),
            });
        }
        let n = self.map.len();
        out.rotations.resize(n, DQuat::IDENTITY);
        out.positions.resize(n, DVec3::ZERO);
        let parents = self.target.parents();
        let offsets = self.target.offsets();
        for t in 0..n {
            let rotation = match (self.map[t], parents[t]) {
                (Some(s), _) => (source.rotations[s] * self.correction[t]).normalize(),
                // Unmatched: its rest turn relative to its parent.
                (None, Some(p)) => {
                    (out.rotations[p] * self.target_rest.rotations[p].conjugate() * self.target_rest.rotations[t])
                        .normalize()
                }
                (None, None) => self.target_rest.rotations[t],
            };
            out.rotations[t] = rotation;
            out.positions[t] = match parents[t] {
                Some(p) => out.positions[p] + out.rotations[p] * offsets[t],
                None => {
                    // The root: the source root's displacement from its rest, scaled (in place: only its height).
                    let src = self.map[t].map_or(source.positions[0], |s| source.positions[s]);
                    let mut d = (src - self.source_root_rest) * self.scale;
                    if options.in_place {
                        d.x = 0.0;
                        d.z = 0.0;
                    }
                    self.target_rest.positions[t] + d
                }
            };
        }
        Ok(())
    }
}

/// Target joint `t`'s nearest descendant with a source joint (fewest bones down, then the earliest joint).
fn nearest_matched(sk: &Skeleton, map: &[Option<usize>], t: usize) -> Option<usize> {
    let parents = sk.parents();
    let depth = |mut j: usize| {
        let mut d = 0;
        while j != t {
            match parents[j] {
                Some(p) => {
                    j = p;
                    d += 1;
                }
                None => return None,
            }
        }
        Some(d)
    };
    (t + 1..parents.len()).filter(|&j| map[j].is_some()).filter_map(|j| depth(j).map(|d| (d, j))).min().map(|(_, j)| j)
}
