//! Cyclic coordinate descent: one sweep from the effector's parent to the root.

use super::{Context, IkGoal, aim, turn};
use crate::skeleton::{Pose, Skeleton};

/// One sweep: for each joint `j` of `path` but the effector, nearest the effector first, the turn about
/// `j` that points the effector at the target (the effector moves along at once, so each joint sees the
/// previous joints' work).
pub(super) fn iterate(s: &mut Skeleton, pose: &mut Pose, path: &[usize], goal: IkGoal, ctx: &Context) {
    for &j in path[..path.len() - 1].iter().rev() {
        let from = pose.positions[goal.effector] - pose.positions[j];
        let to = goal.target - pose.positions[j];
        // A target or effector at the joint: no direction to turn toward (DEGENERATE_LENGTH).
        if let Some(r) = aim(s, pose, j, from, to, ctx) {
            turn(s, pose, j, r);
        }
    }
}
