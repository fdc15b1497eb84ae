//! The mocap demo's bundled clip (web/src/demos/mocap/walk.bvh) is what examples/walk_bvh.rs writes with
//! this project's forward kinematics and BVH writer: regenerate it with
//! `cargo run -p anim-core --example walk_bvh > web/src/demos/mocap/walk.bvh` when the generator changes.
#![cfg(not(target_arch = "wasm32"))]

#[path = "../../examples/walk_bvh.rs"]
mod walk_bvh;

use anim_core::bvh::{Bvh, FrameInterp};

const COMMITTED: &str = include_str!("../../../../web/src/demos/mocap/walk.bvh");

#[test]
fn committed_clip_is_what_the_generator_writes() {
    assert!(COMMITTED == walk_bvh::walk(), "walk.bvh is stale: rerun the example (see this file's doc)");
}

#[test]
fn clip_reads_back_walks_and_keeps_a_foot_on_the_ground() {
    let b = Bvh::parse(COMMITTED).unwrap();
    assert_eq!((b.joint_count(), b.frame_count()), (26, 120));
    let feet: Vec<usize> = (0..b.joint_count())
        .filter(|&i| b.joints()[i].name.ends_with("Foot") || b.joints()[i].end_site && b.joints()[i].offset.z > 0.0)
        .collect();
    for k in 0..b.frame_count() {
        let pose = b.world_pose(k as f64 * b.frame_time(), FrameInterp::Step);
        let lowest = feet.iter().map(|&i| pose.positions[i].y).fold(f64::INFINITY, f64::min);
        assert!((lowest - 1.5).abs() < 1e-3, "frame {k}: the lowest foot is at {lowest}");
    }
    // The root's yaw channel crosses ±180° once: the frame pair where Euler interpolation spins.
    let yaw = |k: usize| b.frame(k)[5];
    let wraps = (1..b.frame_count()).filter(|&k| (yaw(k) - yaw(k - 1)).abs() > 180.0).count();
    assert_eq!(wraps, 1);
}
