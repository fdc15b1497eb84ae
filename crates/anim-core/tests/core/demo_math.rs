//! What the demos compute beyond a single formula, moved here from TypeScript: slerp's φ and its q/−q flip,
//! slide 9's average, the gimbal rings of a triple, the follow demo's target paths, lags and headings.

use crate::common::*;
use anim_core::follow::{self, TargetPath};
use anim_core::{DQuat, DVec3, euler, interp, matrix, quat};

const D: f64 = std::f64::consts::PI / 180.0;

tests! {
    /// Slide 18: between 1 and i, φ = 90° (cos φ = 1·i = 0); a rotation by 2φ = 180°.
    fn angle_4d_of_the_slide_figure() {
        let (one, i) = (DQuat::IDENTITY, quat::from_wxyz([0.0, 1.0, 0.0, 0.0]));
        close(interp::angle_4d(one, i), 90.0 * D, 1e-15);
        close(quat::dot(one, i), 0.0, 0.0);
        close(quat::rotation_angle_between(one, i), 180.0 * D, 1e-15);
    }

    /// φ agrees with arccos(a·b) where arccos is accurate, and keeps its digits near 0 where it is not.
    fn angle_4d_matches_arccos_and_near_parallel() {
        let a = euler::ypr_to_quat(0.3, -0.2, 1.1);
        let b = euler::ypr_to_quat(-1.0, 0.4, 0.2);
        close(interp::angle_4d(a, b), quat::dot(a, b).clamp(-1.0, 1.0).acos(), 1e-14);
        let tiny = euler::ypr_to_quat(0.3 + 2e-9, -0.2, 1.1);
        // A yaw difference of 2e-9 rad is a 4D angle of 1e-9 (half the rotation angle).
        close(interp::angle_4d(a, tiny), 1e-9, 1e-16);
    }

    /// Slide 18's weights put back together give slerp; at the ends 1, 0 and 0, 1; antipodal: none.
    fn slerp_weights_rebuild_slerp() {
        let a = euler::ypr_to_quat(0.3, -0.2, 1.1);
        let b = euler::ypr_to_quat(-1.0, 0.4, 0.2);
        for t in [0.0, 0.25, 1.0 / 3.0, 0.9, 1.0] {
            let (wa, wb) = interp::slerp_weights(a, b, t).unwrap();
            close_q(a * wa + b * wb, interp::slerp(a, b, t), 1e-15);
        }
        assert_eq!(interp::slerp_weights(a, b, 0.0), Some((1.0, 0.0)));
        // Slide 18's α = 1/3 from 1 to i: sin(60°)/sin(90°) and sin(30°)/sin(90°).
        let (wa, wb) = interp::slerp_weights(DQuat::IDENTITY, quat::from_wxyz([0.0, 1.0, 0.0, 0.0]), 1.0 / 3.0).unwrap();
        close(wa, 3f64.sqrt() / 2.0, 1e-15);
        close(wb, 0.5, 1e-15);
        assert_eq!(interp::slerp_weights(a, -a, 0.5), None);
    }

    /// The q/−q flip: the end in a's hemisphere; the same rotation either way.
    fn shortest_end_flips_only_when_the_dot_is_negative() {
        let a = euler::ypr_to_quat(-30.0 * D, 0.0, 0.0);
        let b = euler::ypr_to_quat(170.0 * D, 10.0 * D, 0.0);
        assert!(quat::dot(a, b) < 0.0);
        close_q(interp::shortest_end(a, b), -b, 0.0);
        close_q(interp::shortest_end(a, -b), -b, 0.0);
        same_rotation(interp::shortest_end(a, b), b, 1e-15);
        close_q(interp::slerp_shortest(a, b, 0.3), interp::slerp(a, interp::shortest_end(a, b), 0.3), 0.0);
    }

    /// Slide 9: the average of R_y(90°) and R_z(90°) has determinant 1/4 and columns of length √2/2.
    fn slide9_average_is_not_a_rotation() {
        let ry = euler::ypr_to_mat3(90.0 * D, 0.0, 0.0);
        let rz = euler::ypr_to_mat3(0.0, 0.0, 90.0 * D);
        let avg = matrix::average(&ry, &rz);
        close(avg.determinant(), 0.25, 1e-15);
        for c in 0..3 {
            close(avg.col(c).length(), std::f64::consts::FRAC_1_SQRT_2, 1e-15);
        }
        assert!(!matrix::is_rotation(&avg, matrix::ROTATION_TOLERANCE));
        close_m(&matrix::average(&ry, &ry), &ry, 0.0);
    }

    /// Each ring's axis (its local z) is the gimbal's axis: world y, then the yaw ring's x, then body z.
    fn gimbal_rings_axes() {
        let a = euler::Ypr::new(30.0 * D, -25.0 * D, 40.0 * D);
        let [yaw, pitch, roll] = euler::gimbal_rings(a);
        let axis = |q: DQuat| quat::rotate(q, DVec3::Z).unwrap();
        close_v(axis(yaw), DVec3::Y, 1e-15);
        close_v(axis(pitch), quat::rotate(euler::ypr_to_quat(a.yaw, 0.0, 0.0), DVec3::X).unwrap(), 1e-15);
        close_v(axis(roll), quat::rotate(euler::ypr_to_quat(a.yaw, a.pitch, a.roll), DVec3::Z).unwrap(), 1e-15);
    }

    /// At pitch −90° the roll ring's axis lies along the yaw ring's: the lock.
    fn gimbal_rings_at_the_lock() {
        let [yaw, _, roll] = euler::gimbal_rings(euler::Ypr::new(30.0 * D, -90.0 * D, 0.0));
        let axis = |q: DQuat| quat::rotate(q, DVec3::Z).unwrap();
        close(axis(yaw).cross(axis(roll)).length(), 0.0, 1e-15);
    }

    /// The target paths: where they start, their period, the stop-and-go's pauses.
    fn target_paths() {
        close_v(follow::target_position(TargetPath::Circle, 0.0, 8.0), DVec3::new(3.0, 0.0, 0.0), 0.0);
        close_v(follow::target_position(TargetPath::Circle, 2.0, 8.0), DVec3::new(0.0, 0.0, 3.0), 1e-15);
        close_v(follow::target_position(TargetPath::FigureEight, 8.0, 8.0), DVec3::ZERO, 1e-14);
        let still = follow::target_position(TargetPath::StopAndGo, 1.0, 8.0);
        close_v(follow::target_position(TargetPath::StopAndGo, 1.7, 8.0), still, 0.0);
        close_v(still, DVec3::new(2.5, 0.0, -2.5), 1e-15);
        close_v(follow::target_position(TargetPath::StopAndGo, 8.0, 8.0), DVec3::new(-2.5, 0.0, -2.5), 1e-15);
    }

    /// A drawn path is walked at constant speed, by arc length, once per period.
    fn drawn_path_by_arc_length() {
        let pts = [[0.0, 0.0], [3.0, 0.0], [3.0, 1.0]];
        let at = |t: f64| follow::target_position(TargetPath::Drawn(&pts), t, 4.0);
        close_v(at(0.0), DVec3::ZERO, 0.0);
        close_v(at(1.5), DVec3::new(1.5, 0.0, 0.0), 1e-15);
        close_v(at(3.5), DVec3::new(3.0, 0.0, 0.5), 1e-15);
        close_v(at(4.0), DVec3::ZERO, 0.0);
    }

    /// Edge: a drawn path of one point, or of zero length, keeps the target still; none at the origin.
    fn drawn_path_degenerate() {
        close_v(follow::target_position(TargetPath::Drawn(&[]), 1.0, 8.0), DVec3::ZERO, 0.0);
        let one = [[1.0, 2.0]];
        close_v(follow::target_position(TargetPath::Drawn(&one), 1.0, 8.0), DVec3::new(1.0, 0.0, 2.0), 0.0);
        let same = [[1.0, 2.0], [1.0, 2.0]];
        close_v(follow::target_position(TargetPath::Drawn(&same), 3.0, 8.0), DVec3::new(1.0, 0.0, 2.0), 0.0);
    }

    /// The lag after each step is ‖c_{i+1} − T_{i+1}‖; the lengths must fit simulate's output.
    fn lag_distances_pair_each_camera_with_its_target() {
        let targets = [DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 0.0, 0.0)];
        let cams = follow::simulate(DVec3::ZERO, &targets, 0.5, follow::Filter::Simple).unwrap();
        let d = follow::lag_distances(&cams, &targets).unwrap();
        close(d[0], 0.5, 1e-15);
        close(d[1], 0.75, 1e-15);
        assert!(follow::lag_distances(&cams[1..], &targets).is_err());
    }

    /// A target flies nose first; at rest it keeps the identity instead of a NaN.
    fn heading_along_velocity_and_at_rest() {
        let q = follow::heading(DVec3::new(1.0, 0.0, 0.0));
        close_v(quat::rotate(q, DVec3::Z).unwrap(), DVec3::X, 1e-15);
        close_q(follow::heading(DVec3::ZERO), DQuat::IDENTITY, 0.0);
        close_q(follow::heading(DVec3::splat(1e-12)), DQuat::IDENTITY, 0.0);
    }
}

#[track_caller]
fn close_v(a: DVec3, b: DVec3, tol: f64) {
    assert!((a - b).length() <= tol, "expected {b:?}, got {a:?} (tolerance {tol:e})");
}
