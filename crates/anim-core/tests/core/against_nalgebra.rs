//! Thousands of random inputs compared with nalgebra, an independent implementation (its own quaternion,
//! rotation, slerp and SVD code, not built on glam). Rotations are compared up to q ≡ −q.

use crate::common::*;
use anim_core::euler::{self, EulerOrder};
use anim_core::{DMat3, DQuat, DVec3, interp, matrix, quat};
use nalgebra::{Matrix3, Quaternion, Rotation3, UnitQuaternion, Vector3};

fn to_na(q: DQuat) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(q.w, q.x, q.y, q.z))
}

fn from_na(q: &UnitQuaternion<f64>) -> DQuat {
    DQuat::from_xyzw(q.i, q.j, q.k, q.w)
}

fn mat_to_na(m: &DMat3) -> Matrix3<f64> {
    Matrix3::from_fn(|r, c| m.col(c)[r])
}

fn axis(i: u8) -> nalgebra::Unit<Vector3<f64>> {
    [Vector3::x_axis(), Vector3::y_axis(), Vector3::z_axis()][i as usize]
}

tests! {
    fn ypr_matches_nalgebra_composition() {
        let mut rng = Rng::new(100);
        for _ in 0..3000 {
            let (y, p, r) = (rng.range(-3.2, 3.2), rng.range(-1.6, 1.6), rng.range(-3.2, 3.2));
            let na = UnitQuaternion::from_axis_angle(&Vector3::y_axis(), y)
                * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), p)
                * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), r);
            same_rotation(euler::ypr_to_quat(y, p, r), from_na(&na), 1e-14);
            let m = euler::ypr_to_mat3(y, p, r);
            let nm = na.to_rotation_matrix();
            for rr in 0..3 {
                for c in 0..3 {
                    close(m.col(c)[rr], nm[(rr, c)], 1e-14);
                }
            }
        }
    }

    /// All 24 orders over a 15° grid: to_quat equals nalgebra's product; from_quat gives back the rotation.
    fn euler_orders_on_a_15_degree_grid() {
        let steps: Vec<f64> = (-12..=12).step_by(2).map(|i| i as f64 * 15f64.to_radians()).collect();
        for order in EulerOrder::all() {
            for &a in &steps {
                for &b in &steps {
                    for &c in &steps {
                        let r = |i: usize, angle: f64| UnitQuaternion::from_axis_angle(&axis(order.axes[i]), angle);
                        let na = if order.intrinsic { r(0, a) * r(1, b) * r(2, c) } else { r(2, c) * r(1, b) * r(0, a) };
                        let q = order.to_quat(a, b, c);
                        same_rotation(q, from_na(&na), 1e-14);
                        let (x, y, z) = order.from_quat(q);
                        same_rotation(order.to_quat(x, y, z), q, 1e-9);
                    }
                }
            }
        }
        assert_eq!(EulerOrder::all().len(), 24);
        // The lecture's order is glam's intrinsic YXZ.
        same_rotation(EulerOrder::YPR.to_quat(0.3, 0.2, 0.1), euler::ypr_to_quat(0.3, 0.2, 0.1), 1e-15);
    }

    fn mat3_to_ypr_round_trip() {
        let mut rng = Rng::new(101);
        for _ in 0..3000 {
            let q = rng.unit_quat();
            let m = matrix::quat_to_mat3(q);
            let a = euler::mat3_to_ypr(&m);
            close_m(&euler::ypr_to_mat3(a.yaw, a.pitch, a.roll), &m, 1e-13);
            assert!(a.pitch.abs() <= std::f64::consts::FRAC_PI_2 + 1e-15);
        }
    }

    fn quaternion_algebra_matches_nalgebra() {
        let mut rng = Rng::new(102);
        for _ in 0..3000 {
            let a = DQuat::from_xyzw(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
            let b = DQuat::from_xyzw(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
            let (na, nb) = (Quaternion::new(a.w, a.x, a.y, a.z), Quaternion::new(b.w, b.x, b.y, b.z));
            let p = na * nb;
            close_q(quat::mul(a, b), DQuat::from_xyzw(p.i, p.j, p.k, p.w), 1e-13);
            let inv = na.try_inverse().unwrap();
            close_q(quat::inverse(a).unwrap(), DQuat::from_xyzw(inv.i, inv.j, inv.k, inv.w), 1e-12);
            close(quat::norm(a), na.norm(), 1e-14);
            let v = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let nv = UnitQuaternion::from_quaternion(na) * Vector3::new(v.x, v.y, v.z);
            assert!((quat::rotate(a, v).unwrap() - DVec3::new(nv.x, nv.y, nv.z)).length() < 1e-13);
        }
    }

    fn matrix_conversions_match_nalgebra() {
        let mut rng = Rng::new(103);
        for i in 0..3000 {
            // Every third one within 1e-6 rad of 180°, where the naive formula breaks.
            let q = if i % 3 == 0 {
                let u = rng.unit_quat();
                quat::from_axis_angle(DVec3::new(u.x, u.y, u.z), std::f64::consts::PI - rng.range(0.0, 1e-6)).unwrap()
            } else {
                rng.unit_quat()
            };
            let m = matrix::quat_to_mat3(q);
            let nm = to_na(q).to_rotation_matrix();
            for r in 0..3 {
                for c in 0..3 {
                    close(m.col(c)[r], nm[(r, c)], 1e-14);
                }
            }
            let (back, _) = matrix::mat3_to_quat(&m).unwrap();
            let na_back = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(mat_to_na(&m)));
            same_rotation(back, from_na(&na_back), 1e-12);
            same_rotation(back, q, 1e-14);
            assert!(back.w >= 0.0);
        }
    }

    fn slerp_matches_nalgebra() {
        let mut rng = Rng::new(104);
        for _ in 0..3000 {
            let (a, b, t) = (rng.unit_quat(), rng.unit_quat(), rng.next());
            if a.dot(b).abs() > 1.0 - 1e-9 { continue; }
            let na = to_na(a).slerp(&to_na(b), t);
            same_rotation(interp::slerp_shortest(a, b, t), from_na(&na), 1e-12);
        }
    }

    /// The nearest rotation by Horn's method equals nalgebra's SVD answer U·diag(1, 1, det UVᵀ)·Vᵀ.
    fn nearest_rotation_matches_svd() {
        let mut rng = Rng::new(105);
        for _ in 0..2000 {
            let m = DMat3::from_cols_array(&std::array::from_fn(|_| rng.range(-2.0, 2.0)));
            let svd = mat_to_na(&m).svd(true, true);
            let (u, vt) = (svd.u.unwrap(), svd.v_t.unwrap());
            let d = (u * vt).determinant().signum();
            let r = u * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * vt;
            // Skip nearly-degenerate cases where the nearest rotation is not unique.
            let s = svd.singular_values;
            if (s[1] + d * s[2]).abs() < 1e-3 { continue; }
            let (_, ours) = matrix::nearest_rotation(&m);
            for rr in 0..3 {
                for c in 0..3 {
                    close(ours.col(c)[rr], r[(rr, c)], 1e-9);
                }
            }
        }
    }

    fn rotation_arc_matches_nalgebra() {
        let mut rng = Rng::new(106);
        for i in 0..2000 {
            let a = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0));
            let b = if i % 10 == 0 { -a * 2.0 } else { DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) };
            let q = quat::from_rotation_arc(a, b).unwrap();
            assert!((quat::rotate(q, a.normalize()).unwrap() - b.normalize()).length() < 1e-12);
            if i % 10 != 0 {
                let na = UnitQuaternion::rotation_between(&Vector3::new(a.x, a.y, a.z), &Vector3::new(b.x, b.y, b.z)).unwrap();
                same_rotation(q, from_na(&na), 1e-12);
            }
        }
        assert!(quat::from_rotation_arc(DVec3::ZERO, DVec3::X).is_err());
    }
}
