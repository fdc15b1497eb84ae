//! Retargeting the bundled walk: onto itself it is the identity; onto a copy twice as large with Mixamo's
//! names every joint turns the same and lands at twice the distance, the feet on the (scaled) ground; onto a
//! figure whose arms hang down at rest (an A-pose against the walk's T-pose) each matched bone still points
//! where the source's points; in place the root stays over its rest; the common rigs' names are matched.
//! Edge tests are named after their edge.

use crate::common::{self, *};
use anim_core::bvh::{Bvh, FrameInterp};
use anim_core::retarget::{Part, Retarget, RetargetOptions};
use anim_core::skeleton::{Pose, Skeleton};
use anim_core::{AnimError, DQuat, DVec3};

const WALK: &str = include_str!("../../../../web/src/demos/mocap/walk.bvh");

fn walk() -> (Bvh, Skeleton, Vec<String>) {
    let b = Bvh::parse(WALK).unwrap();
    let sk = b.skeleton();
    let names = b.joints().iter().map(|j| j.name.clone()).collect();
    (b, sk, names)
}

/// The walk's skeleton with every offset scaled by `k` and each named joint renamed by `rename`.
fn copy(b: &Bvh, k: f64, rename: impl Fn(&str) -> String) -> (Skeleton, Vec<String>) {
    let parents: Vec<Option<usize>> = b.joints().iter().map(|j| j.parent).collect();
    let offsets: Vec<DVec3> = b.joints().iter().map(|j| j.offset * k).collect();
    (
        Skeleton::new(&parents, &offsets).unwrap(),
        b.joints().iter().map(|j| if j.end_site { j.name.clone() } else { rename(&j.name) }).collect(),
    )
}

fn times(b: &Bvh) -> Vec<f64> {
    (0..24).map(|k| (k as f64 + 0.3) / 24.0 * b.duration()).collect()
}

common::tests! {
    fn the_common_rigs_names_name_the_same_parts() {
        for (names, part) in [
            (["LeftForeArm", "mixamorig:LeftForeArm", "lForeArm", "left_forearm"], Part::LeftForearm),
            (["Hips", "mixamorig:Hips", "hip", "Pelvis"], Part::Hips),
            (["RightUpLeg", "mixamorig:RightUpLeg", "rThigh", "Right Thigh"], Part::RightThigh),
            (["LeftShoulder", "mixamorig:LeftShoulder", "lCollar", "l_clavicle"], Part::LeftShoulder),
        ] {
            for n in names {
                assert_eq!(Part::of(n), Some(part), "{n}");
            }
        }
        assert_eq!(Part::of("End Site"), None);
        assert_eq!(Part::of("Tail"), None);
    }

    fn onto_itself_a_retarget_is_the_identity() {
        let (b, sk, names) = walk();
        let r = Retarget::new(&sk, &names, &sk, &names, &[]).unwrap();
        assert_eq!(r.scale(), 1.0);
        let mut out = Pose::default();
        for t in times(&b) {
            let pose = b.world_pose(t, FrameInterp::Slerp);
            r.apply(&pose, &RetargetOptions::default(), &mut out).unwrap();
            for j in 0..sk.joint_count() {
                same_rotation(out.rotations[j], pose.rotations[j], 1e-12);
                assert!(out.positions[j].distance(pose.positions[j]) < 1e-9, "joint {j} at {t}");
            }
        }
    }

    fn onto_a_copy_twice_as_large_with_mixamos_names_every_joint_turns_alike_at_twice_the_distance() {
        let (b, sk, names) = walk();
        let (big, big_names) = copy(&b, 2.0, |n| format!("mixamorig:{n}"));
        let r = Retarget::new(&sk, &names, &big, &big_names, &[]).unwrap();
        close(r.scale(), 2.0, 1e-12);
        // Every named joint matched (end sites have no part; they follow their parents).
        for (j, m) in r.map().iter().enumerate() {
            if names[j] != "End Site" {
                assert_eq!(*m, Some(j), "{}", big_names[j]);
            }
        }
        let mut out = Pose::default();
        let rest_root = sk.forward().positions[0];
        for t in times(&b) {
            let pose = b.world_pose(t, FrameInterp::Slerp);
            r.apply(&pose, &RetargetOptions::default(), &mut out).unwrap();
            for j in 0..sk.joint_count() {
                same_rotation(out.rotations[j], pose.rotations[j], 1e-12);
                // Relative to the rest root, everything twice as far: the feet on a ground twice as low.
                let want = rest_root * 2.0 + (pose.positions[j] - rest_root) * 2.0;
                assert!(out.positions[j].distance(want) < 1e-9, "joint {j} at {t}: {:?} vs {want:?}", out.positions[j]);
            }
        }
    }

    fn onto_an_a_posed_figure_each_matched_bone_points_where_the_sources_points() {
        let (b, sk, names) = walk();
        // The arms hang 45° down at rest: the upper arms' offsets of their children turned about z.
        let parents: Vec<Option<usize>> = b.joints().iter().map(|j| j.parent).collect();
        let mut offsets: Vec<DVec3> = b.joints().iter().map(|j| j.offset).collect();
        for (i, j) in b.joints().iter().enumerate() {
            let p = j.parent.map(|p| b.joints()[p].name.as_str()).unwrap_or("");
            if p == "LeftArm" {
                offsets[i] = DQuat::from_rotation_z(-std::f64::consts::FRAC_PI_4) * offsets[i];
            }
            if p == "RightArm" {
                offsets[i] = DQuat::from_rotation_z(std::f64::consts::FRAC_PI_4) * offsets[i];
            }
        }
        let target = Skeleton::new(&parents, &offsets).unwrap();
        let r = Retarget::new(&sk, &names, &target, &names, &[]).unwrap();
        let mut out = Pose::default();
        let arms: Vec<(usize, usize)> = (0..names.len()).filter(|&j| names[j] == "LeftArm" || names[j] == "RightArm").map(|j| (j, j + 1)).collect();
        assert_eq!(arms.len(), 2);
        for t in times(&b) {
            let pose = b.world_pose(t, FrameInterp::Slerp);
            r.apply(&pose, &RetargetOptions::default(), &mut out).unwrap();
            for &(a, f) in &arms {
                let src = (pose.positions[f] - pose.positions[a]).normalize();
                let dst = (out.positions[f] - out.positions[a]).normalize();
                assert!(src.dot(dst) > 1.0 - 1e-12, "{} at {t}: {src:?} vs {dst:?}", names[a]);
            }
        }
    }

    fn in_place_the_root_stays_over_its_rest_and_keeps_its_height() {
        let (b, sk, names) = walk();
        let r = Retarget::new(&sk, &names, &sk, &names, &[]).unwrap();
        let rest = sk.forward().positions[0];
        let mut out = Pose::default();
        let mut spread = 0.0f64;
        for t in times(&b) {
            let pose = b.world_pose(t, FrameInterp::Slerp);
            r.apply(&pose, &RetargetOptions { in_place: true }, &mut out).unwrap();
            close(out.positions[0].x, rest.x, 1e-12);
            close(out.positions[0].z, rest.z, 1e-12);
            close(out.positions[0].y, pose.positions[0].y, 1e-9);
            spread = spread.max((pose.positions[0] - rest).length());
        }
        // The source did walk away from its rest: in place is not the identity here.
        assert!(spread > 10.0, "{spread}");
    }

    fn a_hand_made_pair_overrides_the_names_and_nothing_matched_is_named() {
        let (_, sk, names) = walk();
        let strangers: Vec<String> = (0..names.len()).map(|i| format!("bone{i}")).collect();
        assert!(matches!(Retarget::new(&sk, &names, &sk, &strangers, &[]), Err(AnimError::OutOfRange { name: "target_names", .. })));
        let r = Retarget::new(&sk, &names, &sk, &strangers, &[(0, 0), (3, 5)]).unwrap();
        assert_eq!(r.map()[3], Some(5));
        assert_eq!(r.map()[4], None);
        assert!(matches!(Retarget::new(&sk, &names, &sk, &strangers, &[(999, 0)]), Err(AnimError::OutOfRange { name: "map", .. })));
        assert!(matches!(Retarget::new(&sk, &names[1..], &sk, &names, &[]), Err(AnimError::LengthMismatch { name: "source_names", .. })));
    }
}
