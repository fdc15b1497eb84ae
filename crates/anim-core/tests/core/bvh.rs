//! BVH: reading (CRLF, tabs, any channel order), the channel composition checked against nalgebra,
//! writing and reading back, sampling between frames, and every error the reader names.

use crate::common::*;
use anim_core::bvh::{Bvh, BvhErrorKind, BvhLimits, Channel, FrameInterp};
use anim_core::{DQuat, DVec3};
use nalgebra::{UnitQuaternion, Vector3};

const ARM: &str = "HIERARCHY\r\nROOT Hips\r\n{\r\n\tOFFSET 1 2 3\r\n\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\r\n\tJOINT Left Arm\r\n\t{\r\n\t\tOFFSET  0  10\t0\r\n\t\tCHANNELS 3 Yrotation Xrotation Zrotation\r\n\t\tEnd Site\r\n\t\t{\r\n\t\t\tOFFSET 0 5 0\r\n\t\t}\r\n\t}\r\n}\r\nMOTION\r\nFrames: 3\r\nFrame Time: 0.5\r\n0 0 0 0 0 0 0 0 0\r\n10 20 30 90 0 0 0 0 45\r\n   \r\n-1.5e1 0 0 170 10 20 30 -40 50\r\n";

fn na_axis(c: Channel) -> nalgebra::Unit<Vector3<f64>> {
    [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()][c.axis() as usize]
}

/// R = R_ch1 · R_ch2 · R_ch3, multiplied out with nalgebra.
fn na_rotation(channels: &[Channel], values: &[f64]) -> DQuat {
    let mut r = UnitQuaternion::identity();
    for (c, v) in channels.iter().zip(values) {
        if c.is_rotation() {
            r *= UnitQuaternion::from_axis_angle(&na_axis(*c), v.to_radians());
        }
    }
    DQuat::from_xyzw(r.i, r.j, r.k, r.w)
}

fn error_of(text: &str) -> (usize, usize, BvhErrorKind) {
    let e = Bvh::parse(text).expect_err("should be refused");
    (e.line, e.column, e.kind)
}

tests! {
    fn a_frames_own_time_is_that_frame_not_the_one_before() {
        // 30 frames a second as files write it, 0.0333333 s: k × frame_time / frame_time is k − 1 + 0.999…
        // for some k, and a player that steps to a frame's time would show the frame before.
        let frames = 2000;
        let mut text = String::from("HIERARCHY\nROOT Hips\n{\n\tOFFSET 0 0 0\n\tCHANNELS 1 Zrotation\n\tEnd Site\n\t{\n\t\tOFFSET 0 1 0\n\t}\n}\nMOTION\n");
        text.push_str(&format!("Frames: {frames}\nFrame Time: 0.0333333\n"));
        for k in 0..frames {
            text.push_str(&format!("{}\n", k % 90));
        }
        let b = Bvh::parse(&text).unwrap();
        let wrong: Vec<usize> = (0..frames)
            .filter(|&k| {
                let (k0, _, u) = b.frames_at(k as f64 * b.frame_time()).unwrap();
                k0 != k || u != 0.0
            })
            .collect();
        assert!(wrong.is_empty(), "frames shown as another at their own time: {wrong:?}");
        // Halfway between frames is still halfway.
        let (k0, k1, u) = b.frames_at(10.5 * b.frame_time()).unwrap();
        assert_eq!((k0, k1), (10, 11));
        assert!((u - 0.5).abs() < 1e-9);
    }

    fn reads_crlf_tabs_names_with_spaces_and_blank_rows() {
        let b = Bvh::parse(ARM).unwrap();
        assert_eq!(b.joint_count(), 3);
        assert_eq!(b.frame_count(), 3);
        assert_eq!(b.frame_time(), 0.5);
        assert_eq!(b.duration(), 1.0);
        assert_eq!(b.channel_count(), 9);
        let names: Vec<&str> = b.joints().iter().map(|j| j.name.as_str()).collect();
        assert_eq!(names, ["Hips", "Left Arm", "End Site"]);
        assert_eq!(b.joints()[1].offset, DVec3::new(0.0, 10.0, 0.0));
        assert!(b.joints()[2].end_site);
        assert_eq!(b.joints()[2].parent, Some(1));
        assert_eq!(b.frame(2)[0], -15.0);
        assert_eq!(b.joints()[1].channels, [Channel::Yrotation, Channel::Xrotation, Channel::Zrotation]);
    }

    fn rotation_channels_compose_in_the_listed_order_and_positions_add_to_the_offset() {
        let b = Bvh::parse(ARM).unwrap();
        for k in 0..3 {
            let time = k as f64 * 0.5;
            let pose = b.world_pose(time, FrameInterp::Step);
            let row = b.frame(k);
            let r0 = na_rotation(&b.joints()[0].channels, &row[..6]);
            let r1 = na_rotation(&b.joints()[1].channels, &row[6..]);
            same_rotation(pose.rotations[0], r0, 1e-14);
            same_rotation(pose.rotations[1], r0 * r1, 1e-14);
            let root = DVec3::new(1.0 + row[0], 2.0 + row[1], 3.0 + row[2]);
            assert!(pose.positions[0].distance(root) < 1e-13);
            let arm = root + r0 * DVec3::new(0.0, 10.0, 0.0);
            assert!(pose.positions[1].distance(arm) < 1e-13);
            assert!(pose.positions[2].distance(arm + r0 * r1 * DVec3::new(0.0, 5.0, 0.0)) < 1e-13);
        }
    }

    fn every_channel_order_composes_as_listed() {
        let mut rng = Rng::new(21);
        let rotations = [Channel::Xrotation, Channel::Yrotation, Channel::Zrotation];
        for perm in [[0, 1, 2], [0, 2, 1], [1, 0, 2], [1, 2, 0], [2, 0, 1], [2, 1, 0]] {
            let chans: Vec<Channel> = perm.iter().map(|&i| rotations[i]).collect();
            let names: Vec<&str> = chans.iter().map(|c| c.name()).collect();
            let v = [rng.range(-180.0, 180.0), rng.range(-90.0, 90.0), rng.range(-180.0, 180.0)];
            let text = format!(
                "HIERARCHY\nROOT a\n{{\nOFFSET 0 0 0\nCHANNELS 3 {}\nEnd Site\n{{\nOFFSET 0 1 0\n}}\n}}\nMOTION\nFrames: 1\nFrame Time: 1\n{} {} {}\n",
                names.join(" "), v[0], v[1], v[2]
            );
            let b = Bvh::parse(&text).unwrap();
            same_rotation(b.world_pose(0.0, FrameInterp::Slerp).rotations[0], na_rotation(&chans, &v), 1e-14);
        }
    }

    fn write_then_read_gives_the_same_clip() {
        let b = Bvh::parse(ARM).unwrap();
        let text = b.to_string();
        let again = Bvh::parse(&text).unwrap();
        assert_eq!(again, b);
        assert_eq!(again.to_string(), text);
        // Numbers that need all 17 digits survive too.
        let tricky = ARM.replace("10 20 30 90", "0.1 2.220446049250313e-16 -1234567.891011121 89.99999999999999");
        let b = Bvh::parse(&tricky).unwrap();
        assert_eq!(Bvh::parse(&b.to_string()).unwrap(), b);
    }

    fn sampling_passes_through_the_frames_and_slerps_between() {
        let b = Bvh::parse(ARM).unwrap();
        for interp in FrameInterp::ALL {
            for k in 0..3 {
                let at = b.world_pose(k as f64 * 0.5, interp);
                let step = b.world_pose(k as f64 * 0.5, FrameInterp::Step);
                for (a, s) in at.rotations.iter().zip(&step.rotations) {
                    same_rotation(*a, *s, 1e-14);
                }
            }
        }
        // Half way between frames 1 and 2, the arm's slerp is the midpoint of its two rotations.
        let (q1, q2) = (b.world_pose(0.5, FrameInterp::Step), b.world_pose(1.0, FrameInterp::Step));
        let mid = b.world_pose(0.75, FrameInterp::Slerp);
        let local = |p: &anim_core::skeleton::Pose| p.rotations[0].inverse() * p.rotations[1];
        let want = anim_core::interp::slerp_shortest(local(&q1), local(&q2), 0.5);
        same_rotation(local(&mid), want, 1e-12);
        // Stepped holds the earlier frame; clamped before 0 and after the end.
        same_rotation(b.world_pose(0.74, FrameInterp::Step).rotations[1], q1.rotations[1], 0.0);
        same_rotation(b.world_pose(-3.0, FrameInterp::Slerp).rotations[1], b.world_pose(0.0, FrameInterp::Step).rotations[1], 0.0);
        same_rotation(b.world_pose(99.0, FrameInterp::Euler).rotations[1], q2.rotations[1], 1e-15);
        // The root's Zrotation goes 90 → 170: Euler channels interpolate that angle linearly (130° half way).
        let e = b.world_pose(0.75, FrameInterp::Euler);
        let lin = na_rotation(&b.joints()[0].channels, &[0.0, 0.0, 0.0, 130.0, 5.0, 10.0]);
        same_rotation(e.rotations[0], lin, 1e-14);
        assert!(anim_core::quat::rotation_angle_between(e.rotations[1], mid.rotations[1]) > 1e-3);
    }

    fn euler_channels_spin_the_long_way_across_180() {
        // One joint, Yrotation 170 → −170: a 20° turn. Slerp turns 10° half way; the channels 180° away.
        let text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\nCHANNELS 1 Yrotation\nEnd Site\n{\nOFFSET 0 0 1\n}\n}\nMOTION\nFrames: 2\nFrame Time: 1\n170\n-170\n";
        let b = Bvh::parse(text).unwrap();
        let s = b.world_pose(0.5, FrameInterp::Slerp).rotations[0];
        let e = b.world_pose(0.5, FrameInterp::Euler).rotations[0];
        same_rotation(s, DQuat::from_rotation_y(std::f64::consts::PI), 1e-14);
        same_rotation(e, DQuat::IDENTITY, 1e-14);
    }

    fn unknown_channel_names_its_line_and_column() {
        let t = ARM.replace("Yrotation Xrotation Zrotation", "Yrotation Wrotation Zrotation");
        assert_eq!(error_of(&t), (9, 24, BvhErrorKind::UnknownChannel(String::from("Wrotation"))));
    }

    fn row_with_the_wrong_count_names_its_line() {
        let t = ARM.replace("10 20 30 90 0 0 0 0 45", "10 20 30 90 0 0 0 0");
        let (line, _, kind) = error_of(&t);
        assert_eq!((line, kind), (20, BvhErrorKind::WrongValueCount { expected: 9, found: 8 }));
        let t = ARM.replace("10 20 30 90 0 0 0 0 45", "10 20 30 90 0 0 0 0 45 7");
        assert_eq!(error_of(&t), (20, 24, BvhErrorKind::WrongValueCount { expected: 9, found: 10 }));
    }

    fn non_number_names_its_line_and_column() {
        let t = ARM.replace("10 20 30 90", "10 2O 30 90");
        assert_eq!(error_of(&t), (20, 4, BvhErrorKind::BadNumber(String::from("2O"))));
        let t = ARM.replace("10 20 30 90", "10 NaN 30 90");
        assert_eq!(error_of(&t).2, BvhErrorKind::BadNumber(String::from("NaN")));
        let t = ARM.replace("OFFSET 1 2 3", "OFFSET 1 2e13 3");
        assert_eq!(error_of(&t), (4, 11, BvhErrorKind::BadNumber(String::from("2e13"))));
        let t = ARM.replace("OFFSET 1 2 3", "OFFSET 1 x 3");
        assert_eq!(error_of(&t), (4, 11, BvhErrorKind::BadNumber(String::from("x"))));
    }

    fn missing_motion_is_named() {
        let end = ARM.find("MOTION").unwrap();
        assert_eq!(error_of(&ARM[..end]).2, BvhErrorKind::MissingMotion);
    }

    fn unbalanced_braces_are_named() {
        let t = ARM.replacen("\t}\r\n}\r\nMOTION", "\t}\r\nMOTION", 1);
        let (_, _, kind) = error_of(&t);
        assert!(matches!(kind, BvhErrorKind::Expected { expected: "JOINT, End Site or }", .. }), "{kind:?}");
        let t = ARM.replacen("}\r\nMOTION", "}\r\n}\r\nMOTION", 1);
        assert!(matches!(error_of(&t), (16, 1, BvhErrorKind::Unbalanced(_))));
        let end = ARM.find("\t}\r\n}\r\nMOTION").unwrap();
        assert!(matches!(error_of(&ARM[..end]).2, BvhErrorKind::Unbalanced(_)));
    }

    fn fewer_or_more_rows_than_declared_are_named() {
        let t = ARM.replace("Frames: 3", "Frames: 4");
        assert_eq!(error_of(&t).2, BvhErrorKind::FrameCountMismatch { declared: 4, found: 3 });
        let t = ARM.replace("Frames: 3", "Frames: 2");
        assert_eq!(error_of(&t), (22, 1, BvhErrorKind::FrameCountMismatch { declared: 2, found: 3 }));
    }

    fn missing_keywords_say_what_was_expected() {
        assert!(matches!(error_of("").2, BvhErrorKind::Expected { expected: "HIERARCHY", .. }));
        assert!(matches!(error_of("HIERARCHY\nMOTION\n").2, BvhErrorKind::Expected { expected: "ROOT", .. }));
        let t = ARM.replace("\tCHANNELS 6", "\tCHANELS 6");
        assert!(matches!(error_of(&t), (5, 2, BvhErrorKind::Expected { expected: "CHANNELS", .. })));
        let t = ARM.replace("Frame Time: 0.5", "Frame Time: 0");
        assert_eq!(error_of(&t).2, BvhErrorKind::BadNumber(String::from("0")));
        let t = ARM.replace("CHANNELS 3", "CHANNELS 7");
        assert!(matches!(error_of(&t).2, BvhErrorKind::Expected { expected: "a channel count from 0 to 6", .. }));
        let t = ARM.replace("Yrotation Xrotation Zrotation", "Yrotation Xrotation Yrotation");
        assert!(matches!(error_of(&t).2, BvhErrorKind::BadHierarchy(_)));
    }

    fn limits_refuse_too_many_joints_or_frames() {
        let few = BvhLimits { max_joints: 2, ..BvhLimits::default() };
        assert_eq!(Bvh::parse_with(ARM, &few).unwrap_err().kind, BvhErrorKind::TooManyJoints(2));
        let short = BvhLimits { max_frames: 2, ..BvhLimits::default() };
        assert_eq!(Bvh::parse_with(ARM, &short).unwrap_err().kind, BvhErrorKind::TooManyFrames(2));
        // A huge declared count is refused before anything is allocated for it.
        let t = ARM.replace("Frames: 3", "Frames: 999999999999");
        assert!(matches!(error_of(&t).2, BvhErrorKind::TooManyFrames(_)));
    }

    fn a_utf8_byte_order_mark_and_lf_files_read_the_same() {
        let lf = ARM.replace("\r\n", "\n");
        assert_eq!(Bvh::parse(&format!("\u{feff}{lf}")).unwrap(), Bvh::parse(ARM).unwrap());
    }
}
