//! The slerp demo's scene, rendered offscreen on the software adapter and compared with its reference.

mod common;

use anim_core::{euler, interp};
use anim_render::Kind;
use common::*;

/// The demo's default orientations (yaw, pitch, roll in degrees), as in web/src/demos/slerp/state.ts.
const Q0_YPR: [f64; 3] = [-30.0, 0.0, 0.0];
const Q1_YPR: [f64; 3] = [120.0, -35.0, 60.0];

fn scene_bodies(t: f64) -> Vec<f32> {
    let q = |ypr: [f64; 3]| euler::ypr_to_quat(ypr[0].to_radians(), ypr[1].to_radians(), ypr[2].to_radians());
    let q = interp::slerp_shortest(q(Q0_YPR), q(Q1_YPR), t);
    bodies(&[body(Kind::Airplane, q).with_axes(1.7).with_up(1.3)])
}

#[test]
fn slerp_scene_matches_reference() {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, 320, 240);
    r.set_bodies(&scene_bodies(0.5)).unwrap();
    let px = render_rgba(&gpu, &mut r, 320, 240);
    assert_matches_reference(&gpu, "slerp-scene-t0.5", &px, 320, 240, TOL);
}

#[test]
fn slerp_scene_changes_between_t0_and_t1() {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, 160, 120);
    r.set_bodies(&scene_bodies(0.0)).unwrap();
    let a = render_rgba(&gpu, &mut r, 160, 120);
    r.set_bodies(&scene_bodies(1.0)).unwrap();
    let b = render_rgba(&gpu, &mut r, 160, 120);
    assert!(non_background_fraction(&a) > 0.05, "the body covers too little of the picture");
    let changed = a.chunks_exact(4).zip(b.chunks_exact(4)).filter(|(p, q)| p != q).count();
    assert!(changed as f64 / (160.0 * 120.0) > 0.02, "t = 0 and t = 1 look the same ({changed} pixels differ)");
}

#[test]
fn body_data_of_wrong_length_is_refused_and_keeps_the_old_bodies() {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, 64, 64);
    r.set_bodies(&scene_bodies(0.0)).unwrap();
    let before = render_rgba(&gpu, &mut r, 64, 64);
    assert!(r.set_bodies(&[0.0; 15]).is_err());
    let mut nan = scene_bodies(0.0);
    nan[0] = f32::NAN;
    assert!(r.set_bodies(&nan).is_err());
    let mut bad_kind = scene_bodies(0.0);
    bad_kind[12] = 9.0;
    assert!(r.set_bodies(&bad_kind).is_err());
    assert!(r.set_lines(&[0.0; 6]).is_err());
    assert_eq!(render_rgba(&gpu, &mut r, 64, 64), before);
}

#[test]
fn zero_sized_target_is_clamped_not_a_panic() {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, 0, 0);
    assert_eq!(r.size(), (1, 1));
    r.resize(0, 50);
    assert_eq!(r.size(), (1, 50));
}
