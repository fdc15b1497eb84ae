//! FABRIK: a backward and a forward reaching pass over the chain's points, then rotations that realise
//! them (so that joint limits apply, and the pose stays a pose of the skeleton).

use super::{Context, IkGoal, aim, turn};
use crate::quat::unit_vector;
use crate::skeleton::{Pose, Skeleton};
use glam::DVec3;

/// One iteration on `path` (root first, the effector last).
///
/// Reachable target: the backward pass puts the effector's point on the target and each earlier point at
/// its bone's length from the next, along the line to where it was; the forward pass puts the root back
/// and each later point at its bone's length from the one before. Unreachable (farther than the chain's
/// length from the root): every point goes on the line from the root to the target, the chain stretched.
/// Then each joint, root first, turns by the arc from its bone to the line to its new point.
pub(super) fn iterate(s: &mut Skeleton, pose: &mut Pose, path: &[usize], goal: IkGoal, ctx: &Context) {
    let n = path.len() - 1;
    let mut p: Vec<DVec3> = path.iter().map(|&j| pose.positions[j]).collect();
    let d: Vec<f64> = path[1..].iter().map(|&j| s.bone_length(j)).collect();
    let root = p[0];
    // A point that lands on its neighbour has no direction to it: keep the bone's current direction
    // (or, for a zero-length bone, +y) rather than divide by zero (DEGENERATE_LENGTH).
    let dir = |v: DVec3, fallback: DVec3| {
        unit_vector(v, ctx.degenerate).or_else(|| unit_vector(fallback, ctx.degenerate)).unwrap_or(DVec3::Y)
    };
    let bone = |k: usize| pose.positions[path[k + 1]] - pose.positions[path[k]];
    let total: f64 = d.iter().sum();
    if root.distance(goal.target) > total {
        for k in 0..n {
            p[k + 1] = p[k] + d[k] * dir(goal.target - p[k], bone(k));
        }
    } else {
        p[n] = goal.target;
        for k in (0..n).rev() {
            p[k] = p[k + 1] + d[k] * dir(p[k] - p[k + 1], -bone(k));
        }
        p[0] = root;
        for k in 0..n {
            p[k + 1] = p[k] + d[k] * dir(p[k + 1] - p[k], bone(k));
        }
    }
    for k in 0..n {
        let j = path[k];
        let from = pose.positions[path[k + 1]] - pose.positions[j];
        let to = p[k + 1] - pose.positions[j];
        // A zero-length bone, or a new point on the joint: nothing to aim (DEGENERATE_LENGTH).
        if let Some(r) = aim(s, pose, j, from, to, ctx) {
            turn(s, pose, j, r);
        }
    }
}
