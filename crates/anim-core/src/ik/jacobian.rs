//! The Jacobian solvers: the transpose and damped least squares, on every joint above the effectors.

use super::{Context, IkGoal, JointLimit, parent_rotation};
use crate::skeleton::{Pose, Skeleton};
use glam::{DQuat, DVec3};

/// The largest turn (radians) of one degree of freedom in one step: the Jacobian is a linearisation, and
/// a larger step overshoots (Buss 2004, §6).
pub const MAX_ANGLE_STEP: f64 = 0.5;

/// The largest error vector per effector one step aims to remove, as a fraction of the chain's reach
/// (Buss's clamping of the target distance): far targets are approached in straight steps.
pub const MAX_ERROR_STEP: f64 = 0.25;

/// Added to `JJᵀ`'s diagonal, relative to its trace, so that damped least squares with `λ = 0` (the
/// pseudo-inverse) still solves at a singular pose (a straight chain pulled along itself).
pub const SINGULAR_REGULARISATION: f64 = 1e-12;

/// One step; `damping` is `None` for the transpose, `Some(λ)` for damped least squares.
pub(super) fn iterate(
    s: &mut Skeleton,
    pose: &mut Pose,
    paths: &[Vec<usize>],
    goals: &[IkGoal],
    damping: Option<f64>,
    ctx: &Context,
) {
    // The degrees of freedom: (joint, world axis), for each joint above some effector.
    let mut joints: Vec<usize> = paths.iter().flat_map(|p| p[..p.len() - 1].iter().copied()).collect();
    joints.sort_unstable();
    joints.dedup();
    let mut dofs: Vec<(usize, DVec3)> = Vec::with_capacity(3 * joints.len());
    for &j in &joints {
        match s.limits()[j] {
            JointLimit::Hinge { axis, .. } => dofs.push((j, parent_rotation(s, pose, j) * axis)),
            JointLimit::Free | JointLimit::Ball { .. } => {
                dofs.extend([DVec3::X, DVec3::Y, DVec3::Z].map(|a| (j, a)));
            }
        }
    }
    let m = 3 * goals.len();
    let n = dofs.len();
    // J, row-major m × n; e, the clamped errors.
    let mut jac = vec![0.0; m * n];
    let mut e = vec![0.0; m];
    let clamp = MAX_ERROR_STEP * ctx.reach;
    for (g, goal) in goals.iter().enumerate() {
        let pe = pose.positions[goal.effector];
        let mut err = goal.target - pe;
        if err.length() > clamp {
            err *= clamp / err.length();
        }
        e[3 * g..3 * g + 3].copy_from_slice(&err.to_array());
        for (k, &(j, a)) in dofs.iter().enumerate() {
            if j != goal.effector && s.is_ancestor_or_self(j, goal.effector) {
                let c = a.cross(pe - pose.positions[j]);
                for r in 0..3 {
                    jac[(3 * g + r) * n + k] = c[r];
                }
            }
        }
    }
    // JJᵀ, m × m.
    let mut jjt = vec![0.0; m * m];
    for r in 0..m {
        for c in 0..m {
            jjt[r * m + c] = (0..n).map(|k| jac[r * n + k] * jac[c * n + k]).sum();
        }
    }
    // y with Δθ = Jᵀ y: y = α e (transpose) or (JJᵀ + λ²I)⁻¹ e (damped least squares).
    let y = match damping {
        None => {
            let jjte: Vec<f64> = (0..m).map(|r| (0..m).map(|c| jjt[r * m + c] * e[c]).sum()).collect();
            let num: f64 = e.iter().zip(&jjte).map(|(a, b)| a * b).sum();
            let den: f64 = jjte.iter().map(|v| v * v).sum();
            // JJᵀe = 0: the error is orthogonal to every column (a straight chain pulled along itself).
            if den <= 0.0 || !den.is_finite() {
                return;
            }
            e.iter().map(|v| v * num / den).collect()
        }
        Some(lambda) => {
            let trace: f64 = (0..m).map(|r| jjt[r * m + r]).sum();
            let reg = lambda * lambda + SINGULAR_REGULARISATION * (trace + ctx.degenerate);
            for r in 0..m {
                jjt[r * m + r] += reg;
            }
            match solve_spd(&mut jjt, &mut e, m) {
                Some(()) => e,
                None => return,
            }
        }
    };
    let mut dtheta: Vec<f64> = (0..n).map(|k| (0..m).map(|r| jac[r * n + k] * y[r]).sum()).collect();
    let biggest = dtheta.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    if biggest > MAX_ANGLE_STEP {
        dtheta.iter_mut().for_each(|v| *v *= MAX_ANGLE_STEP / biggest);
    }
    // All joints turn at once, each by its world-axis rotations at the pose the Jacobian was taken at:
    // local_j ← W_p⁻¹ · exp(ω_j) · W_j with the old W_p, W_j (first-order the same as the linear model).
    // A step that makes the error worse (the linear model overshooting near a singular pose, where the
    // damped step swings the chain across the straight line and back forever) is halved, up to
    // MAX_HALVINGS times; the last try is kept whatever it gives.
    let before: Vec<DQuat> = s.local.clone();
    let old_pose = pose.clone();
    let error = |p: &Pose| goals.iter().map(|g| p.positions[g.effector].distance(g.target)).fold(0.0, f64::max);
    let old_error = error(&old_pose);
    let mut scale = 1.0;
    for attempt in 0..=MAX_HALVINGS {
        let mut k = 0;
        for &j in &joints {
            let mut w = DVec3::ZERO;
            while k < n && dofs[k].0 == j {
                w += dofs[k].1 * dtheta[k] * scale;
                k += 1;
            }
            let angle = w.length();
            if angle > 0.0 {
                let r = DQuat::from_axis_angle(w / angle, angle);
                let wp = parent_rotation(s, &old_pose, j);
                let local = (wp.conjugate() * r * old_pose.rotations[j]).normalize();
                s.local[j] = s.limits[j].apply(local);
            }
        }
        s.forward_into(pose);
        if error(pose) <= old_error || attempt == MAX_HALVINGS {
            break;
        }
        s.local.copy_from_slice(&before);
        scale *= 0.5;
    }
}

/// How many times a step that increases the error is halved before it is taken anyway.
pub const MAX_HALVINGS: usize = 8;

/// Solves `A x = b` in place (`b` becomes `x`) for a symmetric positive definite `m × m` row-major `A`
/// by Cholesky; `None` when a pivot is not positive (not positive definite in floating point).
fn solve_spd(a: &mut [f64], b: &mut [f64], m: usize) -> Option<()> {
    for c in 0..m {
        let mut d = a[c * m + c];
        for k in 0..c {
            d -= a[c * m + k] * a[c * m + k];
        }
        // Not positive (or NaN): not positive definite in floating point.
        if d.is_nan() || d <= 0.0 {
            return None;
        }
        let d = d.sqrt();
        a[c * m + c] = d;
        for r in c + 1..m {
            let mut v = a[r * m + c];
            for k in 0..c {
                v -= a[r * m + k] * a[c * m + k];
            }
            a[r * m + c] = v / d;
        }
    }
    for r in 0..m {
        let mut v = b[r];
        for k in 0..r {
            v -= a[r * m + k] * b[k];
        }
        b[r] = v / a[r * m + r];
    }
    for r in (0..m).rev() {
        let mut v = b[r];
        for k in r + 1..m {
            v -= a[k * m + r] * b[k];
        }
        b[r] = v / a[r * m + r];
    }
    Some(())
}
