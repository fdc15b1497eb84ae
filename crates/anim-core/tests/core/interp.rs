//! Interpolation: lerp, nlerp, slerp (slide 18), their endpoints, speed and edge cases.

use crate::common::*;
use anim_core::interp::{self, SLERP_PARALLEL_EPSILON};
use anim_core::{DQuat, quat};
use std::f64::consts::{FRAC_PI_2, PI};

const I: DQuat = DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0);
const ONE: DQuat = DQuat::IDENTITY;

tests! {
    /// Slide 18's figure: from 1 to i, α = 1/3. Slerp: (cos 30°, sin 30°, 0, 0); lerp: (2/3, 1/3, 0, 0).
    fn slide18_alpha_one_third_points() {
        let s = interp::slerp(ONE, I, 1.0 / 3.0);
        close_q(s, DQuat::from_xyzw(0.5, 0.0, 0.0, 3f64.sqrt() / 2.0), 1e-15);
        let l = interp::lerp(ONE, I, 1.0 / 3.0);
        close_q(l, DQuat::from_xyzw(1.0 / 3.0, 0.0, 0.0, 2.0 / 3.0), 1e-15);
        // Not the same rotation: slerp's is 60° about x, lerp's (normalised) 2·atan(1/2) ≈ 53.13°.
        close(quat::to_axis_angle(s).unwrap().1, PI / 3.0, 1e-15);
        close(quat::to_axis_angle(l).unwrap().1, 2.0 * 0.5f64.atan(), 1e-15);
        assert!(quat::rotation_angle_between(s, l) > 0.1);
    }

    fn slerp_endpoints() {
        let mut rng = Rng::new(1);
        for _ in 0..200 {
            let (a, b) = (rng.unit_quat(), rng.unit_quat());
            close_q(interp::slerp(a, b, 0.0), a, 1e-15);
            close_q(interp::slerp(a, b, 1.0), b, 1e-15);
            close_q(interp::slerp_shortest(a, b, 0.0), a, 1e-15);
            same_rotation(interp::slerp_shortest(a, b, 1.0), b, 1e-15);
        }
    }

    /// Equal steps of t turn the body by equal angles.
    fn slerp_constant_speed() {
        let mut rng = Rng::new(2);
        for _ in 0..50 {
            let (a, b) = (rng.unit_quat(), rng.unit_quat());
            let samples: Vec<_> = (0..=64).map(|i| interp::slerp_shortest(a, b, i as f64 / 64.0)).collect();
            let speed = interp::angular_speed(&samples, 1.0 / 64.0);
            let total = quat::rotation_angle_between(a, b);
            for v in speed {
                close(v, total, 1e-6);
            }
        }
    }

    fn slerp_unit_in_unit_out() {
        let mut rng = Rng::new(3);
        for _ in 0..500 {
            let (a, b, t) = (rng.unit_quat(), rng.unit_quat(), rng.range(-0.5, 1.5));
            close(interp::slerp(a, b, t).length(), 1.0, 1e-14);
            close(interp::slerp_shortest(a, b, t).length(), 1.0, 1e-14);
            close(interp::nlerp(a, b, t).length(), 1.0, 1e-14);
        }
    }

    /// φ below the threshold and just above it: no NaN, unit length, and the midpoint half-way.
    fn slerp_near_parallel() {
        for phi in [0.0, 1e-300, 1e-16, 1e-12, SLERP_PARALLEL_EPSILON * 0.5, SLERP_PARALLEL_EPSILON * 2.0, 1e-6] {
            let b = DQuat::from_axis_angle(anim_core::DVec3::Z, 2.0 * phi);
            let m = interp::slerp(ONE, b, 0.5);
            assert!(m.is_finite(), "φ = {phi}: {m:?}");
            close(m.length(), 1.0, 1e-15);
            same_rotation(m, DQuat::from_axis_angle(anim_core::DVec3::Z, phi), 1e-15);
        }
    }

    /// b = −a: the slide's formula is 0/0; slerp takes a great circle through a·k (a full turn of the body),
    /// slerp_shortest sees the same rotation and stays put.
    fn slerp_antipodal() {
        let mut rng = Rng::new(4);
        for _ in 0..100 {
            let a = rng.unit_quat();
            for t in [0.0, 0.25, 0.5, 0.75, 1.0] {
                let s = interp::slerp(a, -a, t);
                assert!(s.is_finite());
                close(s.length(), 1.0, 1e-14);
                // The 4D angle from a grows linearly to π.
                close(a.dot(s).clamp(-1.0, 1.0).acos(), t * PI, 1e-7);
                close_q(interp::slerp_shortest(a, -a, t), a, 1e-15);
            }
        }
    }

    /// The slide's formula goes the long way when q1·q2 < 0; slerp_shortest does not.
    fn slerp_long_way_when_dot_negative() {
        let a = ONE;
        let b = -DQuat::from_axis_angle(anim_core::DVec3::Y, FRAC_PI_2); // 90° about y, written with w < 0
        assert!(a.dot(b) < 0.0);
        let long: Vec<_> = (0..=10).map(|i| interp::slerp(a, b, i as f64 / 10.0)).collect();
        let short: Vec<_> = (0..=10).map(|i| interp::slerp_shortest(a, b, i as f64 / 10.0)).collect();
        let turned = |v: &[DQuat]| interp::angular_speed(v, 0.1).iter().sum::<f64>() * 0.1;
        close(turned(&short), FRAC_PI_2, 1e-12);
        close(turned(&long), 2.0 * PI - FRAC_PI_2, 1e-12);
    }

    /// glam's own slerp (shortest arc) agrees with slerp_shortest away from its near-parallel fallback.
    fn slerp_shortest_matches_glam() {
        let mut rng = Rng::new(5);
        for _ in 0..1000 {
            let (a, b, t) = (rng.unit_quat(), rng.unit_quat(), rng.next());
            if a.dot(b).abs() > 0.999 { continue; }
            same_rotation(interp::slerp_shortest(a, b, t), a.slerp(b, t), 1e-12);
        }
    }

    fn lerp_is_the_raw_chord() {
        let m = interp::lerp(ONE, I, 0.5);
        close(m.length(), 2f64.sqrt() / 2.0, 1e-15);
        close_q(interp::nlerp(ONE, I, 0.5), DQuat::from_xyzw(1.0, 0.0, 0.0, 1.0).normalize(), 1e-15);
    }
}
