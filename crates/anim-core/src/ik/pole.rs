//! A pole target: which way a chain bends. A chain that reaches its target can still swing about the line
//! from its root to the effector (an arm's elbow can point down, out or up with the hand in one place); the
//! solvers leave it wherever their steps happened to put it. The pole picks the side: the chain is turned
//! about that line, as one rigid piece, until its bend (the joint farthest from the line) lies in the
//! half-plane towards the pole — as Blender's pole target does for a two-bone chain. The effector lies on the
//! axis of the turn, so it stays where the solver put it, and bone lengths stay as they are.

use super::turn;
use crate::AnimError;
use crate::skeleton::Skeleton;
use glam::{DQuat, DVec3};

/// Below this distance (relative to the chain's size, plus one) from the root–effector line, a bend or a pole
/// has no side: a straight chain, or a pole on the line. Then nothing is turned.
pub const POLE_DEGENERATE: f64 = 1e-9;

/// Turns the chain from `root` down to `effector` about the line through both (at the root's joint) so that
/// its bend points at `pole`; returns the angle turned (radians, in (−π, π], positive counter-clockwise
/// about root → effector). 0 when the chain is straight, the pole lies on the line, or root and effector
/// coincide. The root's limit is applied as after any solver step, so a limited root may not turn fully.
///
/// # Errors
/// [`AnimError::OutOfRange`] when `root` or `effector` is past the end, `root` is not a proper ancestor of
/// `effector`, or `pole` is not a coordinate (finite, within ±1e12).
pub fn apply_pole(skeleton: &mut Skeleton, root: usize, effector: usize, pole: DVec3) -> Result<f64, AnimError> {
    let n = skeleton.joint_count();
    let out = |name, value: usize, range| Err(AnimError::OutOfRange { name, value: value as f64, range });
    if effector >= n {
        return out("effector", effector, "[0, jointCount)");
    }
    if root >= n || root == effector || !skeleton.is_ancestor_or_self(root, effector) {
        return out("root", root, "an ancestor of the effector");
    }
    if !crate::skeleton::is_coordinate(pole) {
        return Err(AnimError::OutOfRange { name: "pole", value: pole.abs().max_element(), range: "[−1e12, 1e12]" });
    }
    let mut pose = skeleton.forward();
    let (r, e) = (pose.positions[root], pose.positions[effector]);
    let path = skeleton.path_to(effector)?;
    let inner: Vec<usize> =
        path.iter().copied().skip_while(|&j| j != root).skip(1).filter(|&j| j != effector).collect();
    let size = inner.iter().map(|&j| pose.positions[j].distance(r)).fold(r.distance(e), f64::max);
    let tiny = POLE_DEGENERATE * (1.0 + size);
    let line = e - r;
    // Root and effector in one place: no line to turn about.
    if line.length() < tiny {
        return Ok(0.0);
    }
    let axis = line / line.length();
    let off = |p: DVec3| {
        let d = p - r;
        d - axis * d.dot(axis)
    };
    // The bend: the inner joint farthest from the line.
    let bend = inner
        .iter()
        .map(|&j| off(pose.positions[j]))
        .fold(DVec3::ZERO, |a, b| if b.length() > a.length() { b } else { a });
    let towards = off(pole);
    if bend.length() < tiny || towards.length() < tiny {
        return Ok(0.0);
    }
    let angle = axis.dot(bend.cross(towards)).atan2(bend.dot(towards));
    turn(skeleton, &mut pose, root, DQuat::from_axis_angle(axis, angle));
    Ok(angle)
}
