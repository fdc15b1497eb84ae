//! Writes the mocap demo's bundled clip: a walk along a curve (a quarter turn and more, so that the root's
//! yaw channel crosses ±180° and interpolating Euler channels spins the long way at that frame), made by
//! this project's own forward kinematics and BVH writer, not downloaded.
//!
//! `cargo run -p anim-core --example walk_bvh > web/src/demos/mocap/walk.bvh`; a test
//! (tests/sample_clip.rs) fails when the committed file is not what this writes.

use anim_core::DVec3;
use anim_core::bvh::{Bvh, BvhJoint, Channel, FrameInterp};
use std::f64::consts::{PI, TAU};

/// Frames per second and frames of the clip.
const FPS: f64 = 30.0;
const FRAMES: usize = 120;
/// One step cycle (two steps), seconds; walking speed, cm/s; turn rate, degrees per second.
const CYCLE: f64 = 1.1;
const SPEED: f64 = 110.0;
const TURN: f64 = 70.0;

fn joint(name: &str, parent: Option<usize>, offset: [f64; 3], channels: &[Channel]) -> BvhJoint {
    BvhJoint {
        name: name.into(),
        parent,
        offset: DVec3::from_array(offset),
        channels: channels.to_vec(),
        end_site: false,
        first_value: 0,
    }
}

fn end(parent: usize, offset: [f64; 3]) -> BvhJoint {
    BvhJoint { end_site: true, ..joint("End Site", Some(parent), offset, &[]) }
}

/// The hierarchy: hips, spine to head, two arms, two legs; centimetres, y up, facing +z.
fn hierarchy() -> Vec<BvhJoint> {
    use Channel::*;
    let root = [Xposition, Yposition, Zposition, Zrotation, Xrotation, Yrotation];
    let rot = [Zrotation, Xrotation, Yrotation];
    let mut j = vec![
        joint("Hips", None, [0.0, 0.0, 0.0], &root),
        joint("Spine", Some(0), [0.0, 10.0, 0.0], &rot),
        joint("Chest", Some(1), [0.0, 20.0, 0.0], &rot),
        joint("Neck", Some(2), [0.0, 22.0, 0.0], &rot),
        joint("Head", Some(3), [0.0, 10.0, 0.0], &rot),
    ];
    j.push(end(4, [0.0, 16.0, 0.0]));
    for (side, s) in [("Left", 1.0), ("Right", -1.0)] {
        let shoulder = j.len();
        j.push(joint(&format!("{side}Shoulder"), Some(2), [s * 7.0, 18.0, 0.0], &rot));
        j.push(joint(&format!("{side}Arm"), Some(shoulder), [s * 12.0, 0.0, 0.0], &rot));
        j.push(joint(&format!("{side}ForeArm"), Some(shoulder + 1), [s * 27.0, 0.0, 0.0], &rot));
        j.push(joint(&format!("{side}Hand"), Some(shoulder + 2), [s * 24.0, 0.0, 0.0], &rot));
        j.push(end(shoulder + 3, [s * 9.0, 0.0, 0.0]));
    }
    for (side, s) in [("Left", 1.0), ("Right", -1.0)] {
        let hip = j.len();
        j.push(joint(&format!("{side}UpLeg"), Some(0), [s * 9.0, -2.0, 0.0], &rot));
        j.push(joint(&format!("{side}Leg"), Some(hip), [0.0, -43.0, 0.0], &rot));
        j.push(joint(&format!("{side}Foot"), Some(hip + 1), [0.0, -42.0, 0.0], &rot));
        j.push(joint(&format!("{side}ToeBase"), Some(hip + 2), [0.0, -7.0, 12.0], &rot));
        j.push(end(hip + 3, [0.0, 0.0, 6.0]));
    }
    j
}

/// Degrees within (−180, 180], as mocap files write angles.
fn wrap(deg: f64) -> f64 {
    let w = (deg + 180.0).rem_euclid(360.0) - 180.0;
    if w == -180.0 { 180.0 } else { w }
}

/// Rounded to 1e-4, so the file reads as mocap files do (and stays tens of kilobytes).
fn r(v: f64) -> f64 {
    // + 0.0 turns −0 into 0, so the file never says "-0".
    (v * 1e4).round() / 1e4 + 0.0
}

/// The channel values of frame `f`, with the root at height `lift` and at `(x, z)`.
fn frame(f: usize, joints: &[BvhJoint], x: f64, z: f64, lift: f64) -> Vec<f64> {
    let t = f as f64 / FPS;
    let p = TAU * t / CYCLE;
    let heading = TURN * t;
    let mut row = Vec::new();
    for j in joints {
        if j.end_site {
            continue;
        }
        let name = j.name.as_str();
        let side = if name.starts_with("Left") { 1.0 } else { -1.0 };
        let ph = if name.starts_with("Right") { p + PI } else { p };
        // (Z, X, Y) rotations in degrees, in the order of the channels.
        let (rz, rx, ry) = match name {
            "Hips" => (2.5 * p.sin(), 3.0, wrap(heading + 5.0 * p.sin())),
            "Spine" => (0.0, 2.0, -4.0 * p.sin()),
            "Chest" => (-1.5 * p.sin(), 1.0, -3.0 * p.sin()),
            "Neck" | "Head" => (0.0, -2.0, 3.0 * p.sin()),
            _ if name.ends_with("Shoulder") => (side * 3.0 * ph.cos(), 0.0, 0.0),
            _ if name.ends_with("ForeArm") => (0.0, 0.0, -side * (18.0 + 8.0 * (1.0 - ph.cos()))),
            _ if name.ends_with("Arm") => (-side * 78.0, -18.0 * ph.sin(), 0.0),
            _ if name.ends_with("Hand") => (-side * 5.0, 0.0, 0.0),
            _ if name.ends_with("UpLeg") => (0.0, 24.0 * ph.sin() - 4.0, 0.0),
            _ if name.ends_with("Leg") => (0.0, 8.0 + 26.0 * (0.5 + 0.5 * (ph - 1.3).sin()).powi(2) * 1.6, 0.0),
            _ if name.ends_with("Foot") => (0.0, -12.0 * ph.sin() - 6.0, 0.0),
            _ => (0.0, 10.0 * (0.5 - 0.5 * ph.cos()), 0.0),
        };
        if j.parent.is_none() {
            row.extend([r(x), r(lift), r(z)]);
        }
        row.extend([r(rz), r(rx), r(ry)]);
    }
    row
}

/// The clip's text.
pub fn walk() -> String {
    let joints = hierarchy();
    let dt = 1.0 / FPS;
    let tips: Vec<usize> =
        joints.iter().enumerate().filter(|(_, j)| j.end_site && j.offset.z > 0.0).map(|(i, _)| i).collect();
    let feet: Vec<usize> =
        joints.iter().enumerate().filter(|(_, j)| j.name.ends_with("Foot")).map(|(i, _)| i).collect();
    // The root's path: forward along its heading at constant speed (the heading turns TURN °/s).
    let mut rows = Vec::new();
    let (mut x, mut z) = (0.0, 0.0);
    for f in 0..FRAMES {
        let heading = (TURN * f as f64 * dt).to_radians();
        // Forward kinematics of the pose with the root at height 0 finds how far below it the lowest
        // foot is: the root is lifted by that, so a foot is always on the ground (y = 0).
        let probe = Bvh::from_parts(joints.clone(), dt, frame(f, &joints, 0.0, 0.0, 0.0)).expect("a valid frame");
        let pose = probe.world_pose(0.0, FrameInterp::Step);
        let lowest = feet.iter().chain(&tips).map(|&i| pose.positions[i].y).fold(f64::INFINITY, f64::min);
        rows.extend(frame(f, &joints, x, z, -lowest + 1.5));
        x += SPEED * dt * heading.sin();
        z += SPEED * dt * heading.cos();
    }
    Bvh::from_parts(joints, r(dt * 1e3) / 1e3, rows).expect("a valid clip").to_string()
}

#[allow(dead_code)]
fn main() {
    print!("{}", walk());
}
