//! Finite but extreme inputs (components near ±1.8e308, parameters far outside [0, 1], nearly parallel
//! directions): each function either gives the representable answer or, where none exists, a result the
//! binding can recognise as overflow (never a wrong finite one).

use crate::common::*;
use anim_core::{DMat3, DQuat, DVec3, batch, interp, matrix, quat};

const HUGE: f64 = 1.7976931348623145e308;

fn unit(q: DQuat) -> bool {
    (quat::norm(q) - 1.0).abs() < 1e-12
}

tests! {
    fn normalize_of_a_quaternion_whose_norm_overflows() {
        // ‖q‖ = √2·1.8e308 is beyond f64; q/‖q‖ is not.
        let q = DQuat::from_xyzw(-HUGE, 1e-152, 0.0, HUGE);
        assert!(quat::norm(q).is_infinite());
        let u = quat::normalize(q).unwrap();
        close_q(u, DQuat::from_xyzw(-1.0, 0.0, 0.0, 1.0).normalize(), 1e-15);
    }

    fn from_axis_angle_with_an_axis_whose_length_overflows() {
        // glam's `length` of this axis overflows; the direction is (0.6, 0, −0.8).
        let q = quat::from_axis_angle(DVec3::new(0.6 * HUGE, 0.0, -0.8 * HUGE), 1.0).unwrap();
        let s = 0.5f64.sin();
        close_q(q, DQuat::from_xyzw(0.6 * s, 0.0, -0.8 * s, 0.5f64.cos()), 1e-15);
    }

    fn rotate_by_a_huge_quaternion_is_the_rotation_of_its_direction() {
        // q = 2e183·(cos 45°, sin 45°·k): 90° about z. The products q·v·q⁻¹ unnormalised would overflow.
        let (c, s) = (core::f64::consts::FRAC_1_SQRT_2, core::f64::consts::FRAC_1_SQRT_2);
        let q = DQuat::from_xyzw(0.0, 0.0, s * 2e183, c * 2e183);
        let r = quat::rotate(q, DVec3::new(1e153, 0.0, 0.0)).unwrap();
        assert!((r - DVec3::new(0.0, 1e153, 0.0)).length() < 1e138, "{r}");
    }

    fn nlerp_extrapolating_far_stays_unit() {
        // t = 7e255: the chord (1 − t)a + tb overflows, its direction (that of b − a) does not.
        let (a, b) = (DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0));
        let q = interp::nlerp(a, b, 7e255);
        assert!(unit(q), "{q}");
        close_q(q, (b - a).normalize(), 1e-15);
    }

    fn nlerp_of_components_near_max_stays_unit() {
        let a = DQuat::from_xyzw(0.0, 0.0, HUGE, 0.0);
        let b = DQuat::from_xyzw(0.0, HUGE, 0.0, 0.0);
        let q = interp::nlerp(a, b, 0.5);
        close_q(q, DQuat::from_xyzw(0.0, 1.0, 1.0, 0.0).normalize(), 1e-15);
    }

    fn slerp_extrapolating_beyond_one_turn_stays_on_the_sphere() {
        let mut rng = Rng::new(31);
        for t in [1.5, -3.0, 1e6, -1e12, 7e255, HUGE, -HUGE] {
            let (a, b) = (rng.unit_quat(), rng.unit_quat());
            for q in [interp::slerp(a, b, t), interp::slerp_shortest(a, b, t)] {
                assert!(q.is_finite() && unit(q), "t = {t}: {q}");
            }
        }
    }

    fn slerp_extrapolating_one_turn_returns_to_the_start() {
        // The circle through a and b repeats after 2π/φ: t = 2π/φ·k + τ lands where τ does.
        let (a, b) = (DQuat::IDENTITY, DQuat::from_axis_angle(DVec3::Z, 1.0));
        let phi = interp::angle_4d(a, b);
        let period = core::f64::consts::TAU / phi;
        close_q(interp::slerp(a, b, 3.0 * period + 0.25), interp::slerp(a, b, 0.25), 1e-13);
    }

    fn slerp_near_parallel_extrapolated_stays_unit() {
        // φ below SLERP_PARALLEL_EPSILON: the chord's limit, which extrapolated leaves the sphere.
        let a = DQuat::IDENTITY;
        let b = DQuat::from_axis_angle(DVec3::X, 1e-9);
        let q = interp::slerp(a, b, 1e10);
        assert!(unit(q), "{q}");
    }

    fn slerp_in_zero_one_is_the_slide_formula_unchanged() {
        // The guards above touch only t outside [0, 1]: inside it slerp is the slide's two weights, to the bit.
        let mut rng = Rng::new(32);
        for _ in 0..200 {
            let (a, b, t) = (rng.unit_quat(), rng.unit_quat(), rng.next());
            let (wa, wb) = interp::slerp_weights(a, b, t).unwrap();
            assert_eq!(interp::slerp(a, b, t), a * wa + b * wb);
        }
    }

    fn slerp_weights_at_the_largest_t_are_finite() {
        let (a, b) = (DQuat::IDENTITY, DQuat::from_axis_angle(DVec3::Y, 2.0));
        let (wa, wb) = interp::slerp_weights(a, b, HUGE).unwrap();
        assert!(wa.is_finite() && wb.is_finite(), "{wa}, {wb}");
        assert!(unit(a * wa + b * wb));
    }

    fn look_rotation_nearly_parallel_up_is_still_a_rotation() {
        // sin(angle) ≈ 1e-10 between up and forward: the cross product's rounding would tilt the x axis.
        let q = quat::look_rotation(DVec3::new(1e-10, 0.0, -1.0), DVec3::new(0.0, 0.0, -1.0)).unwrap();
        assert!(unit(q), "{q}");
        let m = matrix::quat_to_mat3(q);
        assert!(matrix::is_rotation(&m, 1e-12));
    }

    fn look_rotation_parallel_within_epsilon_is_refused() {
        let f = DVec3::new(1e-22, 0.0, -1.7e141);
        assert_eq!(quat::look_rotation(f, DVec3::new(0.0, 0.0, -2.8e275)), Err(anim_core::AnimError::ParallelVectors));
    }

    fn average_of_matrices_near_max_does_not_overflow() {
        let m = DMat3::from_diagonal(DVec3::splat(HUGE));
        let avg = matrix::average(&m, &m);
        assert_eq!(avg, m);
    }

    fn quat_to_mat3_of_a_quaternion_whose_norm_overflows_is_a_rotation() {
        let m = matrix::quat_to_mat3(DQuat::from_xyzw(HUGE, -HUGE, 0.0, 0.0));
        assert!(matrix::is_rotation(&m, 1e-12), "{m}");
    }

    fn batch_range_check_finds_components_beyond_max_and_non_finite_ones() {
        let mut d = vec![0.5f32; 37];
        d[2] = batch::MAX_COMPONENT;
        d[3] = -batch::MAX_COMPONENT;
        assert_eq!(batch::first_out_of_range(&d), None);
        for (i, bad) in [(0, f32::NAN), (5, batch::MAX_COMPONENT * 1.0001), (17, -3e38), (36, f32::INFINITY)] {
            let mut e = d.clone();
            e[i] = bad;
            assert_eq!(batch::first_out_of_range(&e), Some(i), "{bad} at {i}");
        }
    }

    fn batch_mul_at_max_component_does_not_overflow() {
        let m = batch::MAX_COMPONENT;
        let (a, b) = ([m, m, m, m], [m, -m, m, -m]);
        let mut out = [0.0f32; 4];
        batch::mul(&a, &b, &mut out).unwrap();
        assert!(out.iter().all(|x| x.is_finite()), "{out:?}");
    }
}
