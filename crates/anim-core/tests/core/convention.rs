//! The converter's conventions: the rotation vector against nalgebra's scaled axis (an independent
//! implementation) and its own inverse, the other Euler triple of every one of the 24 orders against the
//! rotation itself, the lock distance at each kind's lock, and the mirrored frame (Unity's) against
//! `M R M` applied to vectors.

use crate::common::*;
use anim_core::convention::mirror;
use anim_core::euler::EulerOrder;
use anim_core::quat::{from_rotation_vector, rotate, to_rotation_vector};
use anim_core::{DMat3, DQuat, DVec3};
use core::f64::consts::PI;

fn na(q: DQuat) -> nalgebra::UnitQuaternion<f64> {
    nalgebra::UnitQuaternion::from_quaternion(nalgebra::Quaternion::new(q.w, q.x, q.y, q.z))
}

tests! {
    fn rotation_vector_is_nalgebras_scaled_axis_and_comes_back() {
        let mut rng = Rng::new(21);
        for _ in 0..1000 {
            let q = rng.unit_quat();
            let r = to_rotation_vector(q).unwrap();
            let want = na(q).scaled_axis();
            assert!((r - DVec3::new(want.x, want.y, want.z)).length() < 1e-12, "{r} vs {want}");
            assert!(r.length() <= PI + 1e-15);
            same_rotation(from_rotation_vector(r), q, 1e-12);
        }
    }

    fn rotation_vector_of_the_identity_is_zero_and_of_a_tiny_turn_keeps_its_digits() {
        assert_eq!(to_rotation_vector(DQuat::IDENTITY).unwrap(), DVec3::ZERO);
        assert_eq!(to_rotation_vector(-DQuat::IDENTITY).unwrap(), DVec3::ZERO);
        let tiny = DQuat::from_axis_angle(DVec3::Y, 1e-10);
        assert!((to_rotation_vector(tiny).unwrap().y - 1e-10).abs() < 1e-25);
        same_rotation(from_rotation_vector(DVec3::new(1e-12, 0.0, 0.0)), DQuat::from_axis_angle(DVec3::X, 1e-12), 1e-20);
        // q and −q: one vector.
        let q = DQuat::from_axis_angle(DVec3::new(1.0, 2.0, 2.0).normalize(), 2.5);
        assert!((to_rotation_vector(-q).unwrap() - to_rotation_vector(q).unwrap()).length() < 1e-15);
    }

    fn other_euler_triple_is_the_same_rotation_in_all_24_orders() {
        let mut rng = Rng::new(23);
        for order in EulerOrder::all() {
            for _ in 0..200 {
                let (a, b, c) = (rng.range(-PI, PI), rng.range(-PI, PI), rng.range(-PI, PI));
                let (a2, b2, c2) = order.equivalent(a, b, c);
                same_rotation(order.to_quat(a2, b2, c2), order.to_quat(a, b, c), 1e-12);
                // A different triple, in range.
                assert!((a2 - a).abs() > 1.0 && [a2, b2, c2].iter().all(|x| x.abs() <= PI + 1e-15), "{}", order.name());
            }
        }
    }

    fn lock_distance_is_zero_at_each_kinds_lock() {
        let tb = EulerOrder::new([1, 0, 2], true).unwrap();
        let proper = EulerOrder::new([2, 0, 2], true).unwrap();
        assert!(tb.lock_distance(PI / 2.0) < 1e-15 && proper.lock_distance(0.0) == 0.0);
        assert!((tb.lock_distance(0.0) - 1.0).abs() < 1e-15 && (proper.lock_distance(PI / 2.0) - 1.0).abs() < 1e-15);
        // At the lock the outer angles turn about one axis: only one combination of them (their sum or their
        // difference, by the order's signs) is kept, so triples that share it are one rotation.
        let q1 = tb.to_quat(0.3, PI / 2.0, 0.2);
        let q2 = tb.to_quat(0.5, PI / 2.0, 0.0);
        let q3 = tb.to_quat(0.4, PI / 2.0, 0.3);
        let same12 = rotation_distance(q1, q2) < 1e-12;
        let same13 = rotation_distance(q1, q3) < 1e-12;
        // q₂ shares q₁'s sum a + c, q₃ its difference a − c: YXZ at +90° is R_y(a − c)·R_x(90°).
        assert!(!same12 && same13, "at YXZ's lock a − c is kept (q₁ ~ q₂: {same12}, q₁ ~ q₃: {same13})");
    }

    fn mirrored_frame_is_m_r_m_on_vectors_and_mirroring_twice_is_the_identity() {
        let mut rng = Rng::new(29);
        for axis in 0..3 {
            let mut m = DMat3::IDENTITY;
            m.col_mut(axis)[axis] = -1.0;
            for _ in 0..200 {
                let q = rng.unit_quat();
                let v = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
                // In the mirrored frame the vector is M v; the mirrored rotation turns it to M (R v).
                let there = rotate(mirror(q, axis), m * v).unwrap();
                assert!((there - m * rotate(q, v).unwrap()).length() < 1e-12);
                close_q(mirror(mirror(q, axis), axis), q, 0.0);
            }
        }
        // Unity (x mirrored): our yaw of +90° (nose z towards our +x, the left wing) is Unity's −90° about y.
        let yaw = DQuat::from_axis_angle(DVec3::Y, PI / 2.0);
        close_q(mirror(yaw, 0), DQuat::from_axis_angle(DVec3::Y, -PI / 2.0), 1e-15);
    }
}
