//! The lecture's own numbers, slide by slide.

use crate::common::*;
use anim_core::euler::{self, Ypr};
use anim_core::matrix::{self, QuatBranch};
use anim_core::{DMat3, DQuat, DVec3, hermite, interp, quat};
use std::f64::consts::{FRAC_PI_2, PI, SQRT_2};

const DEG: f64 = PI / 180.0;
const H: f64 = SQRT_2 / 2.0;

fn wxyz(w: f64, x: f64, y: f64, z: f64) -> DQuat {
    quat::from_wxyz([w, x, y, z])
}

/// Row-major, as printed on the slides.
fn rows(r: [[f64; 3]; 3]) -> DMat3 {
    DMat3::from_cols_array_2d(&r).transpose()
}

tests! {
    /// Slide 5's table: values at 0 and 1, slopes at 0 and 1.
    fn slide5_hermite_table() {
        let (h0, h1) = (hermite::basis(0.0), hermite::basis(1.0));
        let (d0, d1) = (hermite::basis_derivative(0.0), hermite::basis_derivative(1.0));
        assert_eq!(h0, [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(d0, [0.0, 1.0, 0.0, 0.0]);
        assert_eq!(d1, [0.0, 0.0, 1.0, 0.0]);
        assert_eq!(h1, [0.0, 0.0, 0.0, 1.0]);
    }

    /// The derivative formulas are the derivatives: central differences agree.
    fn slide5_hermite_derivatives_are_derivatives() {
        for i in 0..=20 {
            let u = i as f64 / 20.0;
            let e = 1e-6;
            let (a, b) = (hermite::basis(u + e), hermite::basis(u - e));
            let d = hermite::basis_derivative(u);
            for k in 0..4 {
                close(d[k], (a[k] - b[k]) / (2.0 * e), 1e-8);
            }
        }
    }

    /// Slide 4: at u0 the object is at p0 with velocity v0; at u1 it is at p1 and stopped.
    fn slide4_ease_in_on_an_interval() {
        let (p0, v0, p1) = (DVec3::new(1.0, 2.0, 0.0), DVec3::new(3.0, -1.0, 0.5), DVec3::new(5.0, 0.0, 1.0));
        let (u0, u1) = (2.0, 4.5);
        let q = |u| hermite::ease_in(p0, v0, p1, u0, u1, u).unwrap();
        let v = |u| hermite::ease_in_velocity(p0, v0, p1, u0, u1, u).unwrap();
        assert!((q(u0) - p0).length() < 1e-15);
        assert!((q(u1) - p1).length() < 1e-15);
        assert!((v(u0) - v0).length() < 1e-14, "{:?}", v(u0));
        assert!(v(u1).length() < 1e-14);
        // Numerically, too: the factor (u1 − u0) makes v0 a velocity per unit of u.
        let e = 1e-6;
        assert!(((q(u0 + e) - q(u0)) / e - v0).length() < 1e-4);
        // Clamped outside: stopped at p1 after u1, waiting at p0 before u0.
        assert_eq!(q(10.0), p1);
        assert_eq!(q(0.0), p0);
        assert!(hermite::ease_in(p0, v0, p1, 1.0, 1.0, 1.0).is_err());
    }

    /// Slide 5: the Bézier curve in the Hermite basis equals de Casteljau's construction.
    fn slide5_bezier_through_hermite() {
        let p = [DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 2.0, 0.0), DVec3::new(3.0, 3.0, 1.0), DVec3::new(4.0, 0.0, 2.0)];
        for i in 0..=10 {
            let u = i as f64 / 10.0;
            let a = hermite::bezier(p[0], p[1], p[2], p[3], u);
            let b = hermite::bezier_de_casteljau(p[0], p[1], p[2], p[3], u);
            assert!((a - b).length() < 1e-14, "u = {u}: {a:?} vs {b:?}");
        }
        let (x0, v0, v1, x1) = hermite::bezier_to_hermite(p[0], p[1], p[2], p[3]);
        let back = hermite::hermite_to_bezier(x0, v0, v1, x1);
        for (a, b) in [back.0, back.1, back.2, back.3].iter().zip(p) {
            assert!((*a - b).length() < 1e-15);
        }
    }

    /// Slide 9: the average of a 90° turn about y and one about z, its determinant 1/4, not a rotation.
    fn slide9_average_of_two_rotations() {
        let ry = rows([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]]);
        let rz = rows([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]);
        close_m(&euler::ypr_to_mat3(90.0 * DEG, 0.0, 0.0), &ry, 1e-15);
        close_m(&euler::ypr_to_mat3(0.0, 0.0, 90.0 * DEG), &rz, 1e-15);
        let avg = (ry + rz) * 0.5;
        close_m(&avg, &rows([[0.0, -0.5, 0.5], [0.5, 0.5, 0.0], [-0.5, 0.0, 0.5]]), 0.0);
        close(avg.determinant(), 0.25, 1e-16);
        for c in 0..3 {
            close(avg.col(c).length(), H, 1e-16);
        }
        assert_eq!(matrix::column_lengths(&avg), [0, 1, 2].map(|c| avg.col(c).length()));
        assert!(!matrix::is_rotation(&avg, matrix::ROTATION_TOLERANCE));
        assert!(matrix::mat3_to_quat(&avg).is_err());
        // The nearest true rotation is the slerp midpoint of the two.
        let (q, r) = matrix::nearest_rotation(&avg);
        let qy = matrix::mat3_to_quat(&ry).unwrap().0;
        let qz = matrix::mat3_to_quat(&rz).unwrap().0;
        same_rotation(q, interp::slerp_shortest(qy, qz, 0.5), 1e-12);
        assert!(matrix::is_rotation(&r, 1e-12));
    }

    /// Slide 11: the matrix is R_y(θy)·R_x(θp)·R_z(θr); the slide's printed (1,2) and (3,2) entries are misprints.
    fn slide11_matrix_is_the_product_and_the_misprints() {
        let (y, p, r) = (0.7, -0.4, 1.9);
        let product = DMat3::from_rotation_y(y) * DMat3::from_rotation_x(p) * DMat3::from_rotation_z(r);
        let m = euler::ypr_to_mat3(y, p, r);
        close_m(&m, &product, 1e-15);
        same_rotation(euler::ypr_to_quat(y, p, r), DQuat::from_mat3(&product), 1e-15);
        // As printed: m01 = s_y s_p c_r − c_y c_p and m21 = c_y s_p c_r + s_y c_r. Not orthogonal:
        let (sy, cy, sp, cp, cr) = (y.sin(), y.cos(), p.sin(), p.cos(), r.cos());
        let mut printed = m;
        printed.y_axis.x = sy * sp * cr - cy * cp;
        printed.y_axis.z = cy * sp * cr + sy * cr;
        assert!(!matrix::is_rotation(&printed, 1e-3));
    }

    /// Slide 10: positive yaw steers left (+x), positive pitch dips the nose, positive roll dips the right wing.
    fn slide10_directions_of_the_angles() {
        let nose = DVec3::Z;
        let right_wing = -DVec3::X;
        assert!(euler::ypr_to_mat3(0.3, 0.0, 0.0).mul_vec3(nose).x > 0.0);
        assert!(euler::ypr_to_mat3(0.0, 0.3, 0.0).mul_vec3(nose).y < 0.0);
        assert!(euler::ypr_to_mat3(0.0, 0.0, 0.3).mul_vec3(right_wing).y < 0.0);
        // The aviation convention: positive pitch nose up, positive yaw to the right, same roll.
        let av = euler::ypr_from_aviation(0.3, 0.2, 0.1);
        let m = euler::ypr_to_mat3(av.yaw, av.pitch, av.roll);
        let only_pitch = euler::ypr_from_aviation(0.0, 0.2, 0.0);
        assert!(euler::ypr_to_mat3(only_pitch.yaw, only_pitch.pitch, 0.0).mul_vec3(nose).y > 0.0);
        let only_yaw = euler::ypr_from_aviation(0.3, 0.0, 0.0);
        assert!(euler::ypr_to_mat3(only_yaw.yaw, 0.0, 0.0).mul_vec3(nose).x < 0.0);
        assert!(matrix::is_rotation(&m, 1e-12));
        let (a, b, c) = euler::ypr_to_aviation(av);
        close(a, 0.3, 0.0);
        close(b, 0.2, 0.0);
        close(c, 0.1, 0.0);
    }

    /// Slide 12: 170° → −170° naively turns 340°, the short way 20° through 180°.
    fn slide12_wrap_170_to_minus_170() {
        let (a, b) = (170.0 * DEG, -170.0 * DEG);
        close(euler::lerp_angle_naive(a, b, 0.5), 0.0, 1e-15);
        close(euler::lerp_angle_shortest(a, b, 0.5), PI, 1e-14);
        close(euler::lerp_angle_shortest(a, b, 1.0), 190.0 * DEG, 1e-14);
        close(euler::wrap_angle(190.0 * DEG), -170.0 * DEG, 1e-14);
        close(euler::wrap_angle(-PI), PI, 0.0);
    }

    /// Slide 12: (θy + 180°, 180° − θp, θr + 180°) is the same rotation.
    fn slide12_two_triples_one_pose() {
        for (y, p, r) in [(10.0, 20.0, 30.0), (-150.0, 80.0, 170.0), (0.0, 0.0, 0.0), (90.0, -45.0, -120.0)] {
            let a = Ypr::new(y * DEG, p * DEG, r * DEG);
            let b = euler::equivalent_ypr(a);
            assert!((b.pitch - a.pitch).abs() > 1e-6 || (a.pitch - FRAC_PI_2).abs() < 1e-12);
            same_rotation(euler::ypr_to_quat(b.yaw, b.pitch, b.roll), euler::ypr_to_quat(a.yaw, a.pitch, a.roll), 1e-15);
        }
    }

    /// Slide 12's gimbal lock: (90°, −90°, −90°) is a pure pitch of −90°; Euler's midpoint (45°, −45°, −45°)
    /// is not on the shortest path, slerp's midpoint is pitch −45° alone.
    fn slide12_gimbal_lock_example() {
        let end = euler::ypr_to_quat(90.0 * DEG, -90.0 * DEG, -90.0 * DEG);
        same_rotation(end, euler::ypr_to_quat(0.0, -90.0 * DEG, 0.0), 1e-15);
        assert!(euler::is_gimbal_locked(-90.0 * DEG, euler::GIMBAL_LOCK_EPSILON));
        let euler_mid = euler::ypr_to_quat(45.0 * DEG, -45.0 * DEG, -45.0 * DEG);
        let slerp_mid = interp::slerp_shortest(DQuat::IDENTITY, end, 0.5);
        same_rotation(slerp_mid, euler::ypr_to_quat(0.0, -45.0 * DEG, 0.0), 1e-15);
        let apart = quat::rotation_angle_between(euler_mid, slerp_mid) / DEG;
        // 33.684232472598° computed independently, by quaternion products in plain Python.
        close(apart, 33.684232472598, 1e-9);
        // Extraction at the lock reproduces the rotation (roll set to 0).
        let a = euler::quat_to_ypr(end).unwrap();
        close(a.pitch, -FRAC_PI_2, 1e-7);
        assert_eq!(a.roll, 0.0);
        same_rotation(euler::ypr_to_quat(a.yaw, a.pitch, a.roll), end, 1e-12);
    }

    /// Slide 13: axis–angle and back; θ = 2 arccos q0; q and −q rotate alike.
    fn slide13_axis_angle() {
        let axis = DVec3::new(1.0, 2.0, 2.0) / 3.0;
        let q = quat::from_axis_angle(axis * 7.0, 100.0 * DEG).unwrap();
        close_q(q, wxyz((50.0 * DEG).cos(), (50.0 * DEG).sin() / 3.0, (50.0 * DEG).sin() * 2.0 / 3.0, (50.0 * DEG).sin() * 2.0 / 3.0), 1e-15);
        let (u, theta) = quat::to_axis_angle(q).unwrap();
        close(theta, 100.0 * DEG, 1e-15);
        close(theta, 2.0 * q.w.acos(), 1e-15);
        assert!((u - axis).length() < 1e-15);
        let v = DVec3::new(0.3, -1.0, 2.0);
        assert!((quat::rotate(q, v).unwrap() - quat::rotate(-q, v).unwrap()).length() < 1e-15);
        assert_eq!(quat::to_axis_angle(DQuat::IDENTITY).unwrap(), (DVec3::X, 0.0));
        assert!(quat::from_axis_angle(DVec3::ZERO, 1.0).is_err());
    }

    /// Slide 14: the table of i, j, k.
    fn slide14_product_table() {
        let (one, i, j, k) = (wxyz(1.0, 0.0, 0.0, 0.0), wxyz(0.0, 1.0, 0.0, 0.0), wxyz(0.0, 0.0, 1.0, 0.0), wxyz(0.0, 0.0, 0.0, 1.0));
        let m = quat::mul;
        for (a, b, c) in [(i, i, -one), (i, j, k), (i, k, -j), (j, i, -k), (j, j, -one), (j, k, i), (k, i, j), (k, j, -i), (k, k, -one)] {
            assert_eq!(m(a, b), c, "{a:?}·{b:?}");
        }
    }

    /// Slide 15: every exercise with q_α = √2/2 + √2/2·j, q_β = √2/2 + √2/2·k, q_γ = 2.
    fn slide15_exercises() {
        let qa = wxyz(H, 0.0, H, 0.0);
        let qb = wxyz(H, 0.0, 0.0, H);
        let qg = wxyz(2.0, 0.0, 0.0, 0.0);
        let e = 1e-15;
        close_q(quat::add(qa, qb), wxyz(SQRT_2, 0.0, H, H), e);
        close_q(quat::sub(qa, qb), wxyz(0.0, 0.0, H, -H), e);
        close_q(quat::add(qa, qg), wxyz(H + 2.0, 0.0, H, 0.0), e);
        close_q(quat::sub(qa, qg), wxyz(H - 2.0, 0.0, H, 0.0), e);
        close_q(quat::mul(qa, qb), wxyz(0.5, 0.5, 0.5, 0.5), e);
        close_q(quat::mul(qb, qa), wxyz(0.5, -0.5, 0.5, 0.5), e);
        close_q(quat::mul(qa, qg), wxyz(SQRT_2, 0.0, SQRT_2, 0.0), e);
        close_q(quat::mul(qg, qa), wxyz(SQRT_2, 0.0, SQRT_2, 0.0), e);
        close_q(quat::conj(qa), wxyz(H, 0.0, -H, 0.0), 0.0);
        close_q(quat::conj(qb), wxyz(H, 0.0, 0.0, -H), 0.0);
        close_q(quat::conj(qg), qg, 0.0);
        close(quat::norm(qa), 1.0, e);
        close(quat::norm(qb), 1.0, e);
        close(quat::norm(qg), 2.0, 0.0);
        close_q(quat::inverse(qa).unwrap(), quat::conj(qa), 1e-15);
        close_q(quat::inverse(qb).unwrap(), quat::conj(qb), 1e-15);
        close_q(quat::inverse(qg).unwrap(), wxyz(0.5, 0.0, 0.0, 0.0), 0.0);
        assert!(quat::inverse(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).is_err());
    }

    /// Slide 16: R_{θ,u}·v = q·v·q⁻¹, against the rotation matrix, for non-unit q too.
    fn slide16_rotation_theorem() {
        let q = quat::from_axis_angle(DVec3::Z, FRAC_PI_2).unwrap();
        assert!((quat::rotate(q, DVec3::X).unwrap() - DVec3::Y).length() < 1e-15);
        let mut rng = Rng::new(16);
        for _ in 0..200 {
            let q = rng.unit_quat();
            let v = DVec3::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
            let m = matrix::quat_to_mat3(q);
            assert!((quat::rotate(q * 3.5, v).unwrap() - m.mul_vec3(v)).length() < 1e-14);
        }
    }

    /// Slide 17: the relations between entries and components (1-based on the slide), and the round trip.
    fn slide17_relations_and_round_trip() {
        let q = quat::normalize(wxyz(0.4, -0.3, 0.8, 0.2)).unwrap();
        let m = matrix::quat_to_mat3(q);
        let e = |r: usize, c: usize| m.col(c - 1)[r - 1];
        let (q0, q1, q2, q3) = (q.w, q.x, q.y, q.z);
        close(e(2, 1) + e(1, 2), 4.0 * q1 * q2, 1e-15);
        close(e(1, 3) + e(3, 1), 4.0 * q1 * q3, 1e-15);
        close(e(3, 2) + e(2, 3), 4.0 * q2 * q3, 1e-15);
        close(e(2, 1) - e(1, 2), 4.0 * q3 * q0, 1e-15);
        close(e(1, 3) - e(3, 1), 4.0 * q2 * q0, 1e-15);
        close(e(3, 2) - e(2, 3), 4.0 * q1 * q0, 1e-15);
        let tr = e(1, 1) + e(2, 2) + e(3, 3);
        close(tr, 4.0 * q0 * q0 - 1.0, 4e-15); // the slide's "2m₀,₀ − Tr M" line, corrected
        close(2.0 * e(1, 1) - tr, 4.0 * q1 * q1 - 1.0, 4e-15);
        close(2.0 * e(2, 2) - tr, 4.0 * q2 * q2 - 1.0, 4e-15);
        close(2.0 * e(3, 3) - tr, 4.0 * q3 * q3 - 1.0, 4e-15);
        let (back, branch) = matrix::mat3_to_quat(&m).unwrap();
        same_rotation(back, q, 1e-15);
        assert!(back.w >= 0.0);
        assert_eq!(branch, QuatBranch::Y);
    }

    /// Near and at 180° the naive formula divides by q0 → 0; the robust one takes another branch.
    fn slide17_near_180_degrees() {
        for (axis, branch) in [(DVec3::X, QuatBranch::X), (DVec3::Y, QuatBranch::Y), (DVec3::Z, QuatBranch::Z)] {
            let q = quat::from_axis_angle(axis + DVec3::splat(0.01), PI).unwrap();
            let m = matrix::quat_to_mat3(q);
            let (r, b) = matrix::mat3_to_quat(&m).unwrap();
            assert_eq!(b, branch);
            same_rotation(r, q, 1e-15);
            let naive = matrix::mat3_to_quat_naive(&m);
            assert!(!naive.is_finite() || quat::rotation_angle_between(naive, q) > 1e-3, "{naive:?}");
        }
        let (r, b) = matrix::mat3_to_quat(&DMat3::IDENTITY).unwrap();
        assert_eq!((r, b), (DQuat::IDENTITY, QuatBranch::W));
    }

    /// Slide 8: a camera looking along a direction with an "up": its z is the direction, its y leans up.
    fn slide8_look_rotation_with_up() {
        let f = DVec3::new(1.0, -0.5, 2.0);
        let q = quat::look_rotation(f, DVec3::Y).unwrap();
        assert!((quat::rotate(q, DVec3::Z).unwrap() - f.normalize()).length() < 1e-15);
        let y = quat::rotate(q, DVec3::Y).unwrap();
        assert!(y.y > 0.0 && y.dot(f).abs() < 1e-15);
        // Its x is horizontal: no roll.
        assert!(quat::rotate(q, DVec3::X).unwrap().y.abs() < 1e-15);
        assert!(quat::look_rotation(DVec3::Y, DVec3::Y).is_err());
    }
}
