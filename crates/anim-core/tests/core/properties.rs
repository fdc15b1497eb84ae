//! Properties over random inputs (proptest; native only: proptest needs an OS random source). Each
//! property runs 2,000 cases at full count (`npm run test:soak`) and `FUZZ_SCALE` times that where the
//! variable is set (`npm test` sets 0.1); proptest draws new inputs on every run either way.
#![cfg(not(target_arch = "wasm32"))]

use crate::common::rotation_distance;
use anim_core::euler::{self, GIMBAL_LOCK_EPSILON};
use anim_core::{DQuat, DVec3, batch, interp, matrix, quat};
use proptest::prelude::*;
use std::f64::consts::{FRAC_PI_2, PI};

/// `full` cases scaled by `FUZZ_SCALE` (a number in (0, 1]; unset: 1), at least one. A value that is not
/// such a number panics, naming the variable, rather than silently running some other count.
fn cases(full: u32) -> u32 {
    let scale = match std::env::var("FUZZ_SCALE") {
        Err(_) => 1.0,
        Ok(s) if s.is_empty() => 1.0,
        Ok(s) => match s.parse::<f64>() {
            Ok(x) if x > 0.0 && x <= 1.0 => x,
            _ => panic!("FUZZ_SCALE must be a number in (0, 1], got {s:?}"),
        },
    };
    ((f64::from(full) * scale).round() as u32).max(1)
}

fn unit_quat() -> impl Strategy<Value = DQuat> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not near zero", |(a, b, c, d)| a * a + b * b + c * c + d * d > 1e-3)
        .prop_map(|(a, b, c, d)| DQuat::from_xyzw(a, b, c, d).normalize())
}

fn unit_axis() -> impl Strategy<Value = DVec3> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not near zero", |(a, b, c)| a * a + b * b + c * c > 1e-3)
        .prop_map(|(a, b, c)| DVec3::new(a, b, c).normalize())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(2000), ..ProptestConfig::default() })]

    #[test]
    fn unit_in_unit_out(a in unit_quat(), b in unit_quat(), t in -1.0..2.0f64) {
        prop_assert!((interp::slerp(a, b, t).length() - 1.0).abs() < 1e-13);
        prop_assert!((interp::slerp_shortest(a, b, t).length() - 1.0).abs() < 1e-13);
        prop_assert!((quat::mul(a, b).length() - 1.0).abs() < 1e-14);
        let (q, _) = matrix::mat3_to_quat(&matrix::quat_to_mat3(a)).unwrap();
        prop_assert!((q.length() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn slerp_endpoints_and_constant_speed(a in unit_quat(), b in unit_quat(), t in 0.0..1.0f64) {
        prop_assert!((interp::slerp(a, b, 0.0) - a).length() < 1e-14);
        prop_assert!((interp::slerp(a, b, 1.0) - b).length() < 1e-14);
        let total = quat::rotation_angle_between(a, b);
        let part = quat::rotation_angle_between(a, interp::slerp_shortest(a, b, t));
        prop_assert!((part - t * total).abs() < 1e-7, "{part} vs {}", t * total);
    }

    #[test]
    fn ypr_round_trips(y in -PI..PI, p in -FRAC_PI_2..FRAC_PI_2, r in -PI..PI) {
        let q = euler::ypr_to_quat(y, p, r);
        let a = euler::quat_to_ypr(q).unwrap();
        prop_assert!(rotation_distance(euler::ypr_to_quat(a.yaw, a.pitch, a.roll), q) < 1e-12);
        // Away from the lock the angles themselves come back.
        if p.cos() > 1e-4 {
            prop_assert!((a.pitch - p).abs() < 1e-9 && (euler::wrap_angle(a.yaw - y)).abs() < 1e-9 && (euler::wrap_angle(a.roll - r)).abs() < 1e-9);
        }
        let m = euler::ypr_to_mat3(y, p, r);
        prop_assert!(rotation_distance(matrix::mat3_to_quat(&m).unwrap().0, q) < 1e-14);
    }

    #[test]
    fn euler_extraction_near_the_lock_reproduces_the_rotation(y in -PI..PI, r in -PI..PI, off in -1e-6..1e-6f64, sign in prop::bool::ANY) {
        let p = if sign { FRAC_PI_2 } else { -FRAC_PI_2 } + off;
        let q = euler::ypr_to_quat(y, p, r);
        let a = euler::quat_to_ypr(q).unwrap();
        prop_assert!(rotation_distance(euler::ypr_to_quat(a.yaw, a.pitch, a.roll), q) < 1e-8, "{:?}", a);
        let exactly = euler::ypr_to_quat(y, if sign { FRAC_PI_2 } else { -FRAC_PI_2 }, r);
        let b = euler::quat_to_ypr(exactly).unwrap();
        prop_assert!(rotation_distance(euler::ypr_to_quat(b.yaw, b.pitch, b.roll), exactly) < 1e-8);
        prop_assert!(euler::is_gimbal_locked(b.pitch, GIMBAL_LOCK_EPSILON) || b.roll != 0.0 || b.pitch.cos() < 1e-6);
    }

    #[test]
    fn matrix_to_quat_near_180_degrees(axis in unit_axis(), eps in 0.0..1e-4f64) {
        let q = quat::from_axis_angle(axis, PI - eps).unwrap();
        let m = matrix::quat_to_mat3(q);
        let (r, branch) = matrix::mat3_to_quat(&m).unwrap();
        prop_assert!(rotation_distance(r, q) < 1e-14);
        prop_assert!(branch != matrix::QuatBranch::W);
    }

    #[test]
    fn axis_angle_round_trip(axis in unit_axis(), angle in 1e-6..(2.0 * PI - 1e-6)) {
        let q = quat::from_axis_angle(axis, angle).unwrap();
        let (u, theta) = quat::to_axis_angle(q).unwrap();
        prop_assert!((theta - angle).abs() < 1e-12);
        prop_assert!((u - axis).length() < 1e-9);
    }

    #[test]
    fn inverse_is_inverse(w in -5.0..5.0f64, x in -5.0..5.0f64, y in -5.0..5.0f64, z in -5.0..5.0f64) {
        let q = DQuat::from_xyzw(x, y, z, w);
        prop_assume!(quat::norm(q) > 1e-3);
        let p = quat::mul(q, quat::inverse(q).unwrap());
        prop_assert!((p - DQuat::IDENTITY).length() < 1e-12);
    }

    #[test]
    fn batch_slerp_unit_out(a in unit_quat(), b in unit_quat(), t in 0.0..1.0f32) {
        let fa: Vec<f32> = quat::to_wxyz(a).iter().map(|c| *c as f32).collect();
        let fb: Vec<f32> = quat::to_wxyz(b).iter().map(|c| *c as f32).collect();
        let mut out = [0.0f32; 4];
        batch::slerp(&fa, &fb, t, &mut out).unwrap();
        let len = out.iter().map(|c| c * c).sum::<f32>().sqrt();
        prop_assert!((len - 1.0).abs() < 2e-6);
    }
}
