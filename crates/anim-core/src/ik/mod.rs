//! Inverse kinematics: the local rotations that bring end effectors to targets, by four solvers side by
//! side, each with the same contract ([`solve`]).
//!
//! - [`IkMethod::Ccd`], cyclic coordinate descent: from the joint nearest the effector to the root, turn
//!   each joint by the arc that points it from the effector at the target (a hinge: about its axis only).
//! - [`IkMethod::Fabrik`], forward and backward reaching (Aristidou & Lasenby 2011): move the chain's points
//!   along lines, keeping bone lengths, from the target back to the root and forward again; then turn each
//!   joint by the arc that points its bone at its new point.
//! - [`IkMethod::JacobianTranspose`]: `Δθ = α Jᵀe` with Buss's step `α = ⟨e, JJᵀe⟩ / ‖JJᵀe‖²`.
//! - [`IkMethod::DampedLeastSquares`]: `Δθ = Jᵀ (JJᵀ + λ² I)⁻¹ e`, `λ` = [`IkOptions::damping`].
//!
//! [`apply_pole`] turns a solved chain about its root–effector line so that it bends towards a pole target.
//!
//! [`two_link`] is the closed form of the two-link planar arm (the law of cosines, elbow up and down): the
//! reference the four iterative solvers are compared with.
//!
//! The Jacobian's column for a rotational degree of freedom about the world axis `a` at joint `j` and an
//! effector at `P_e` is `a × (P_e − P_j)` when `j` is an ancestor of the effector, zero otherwise; free and
//! ball joints have three (the world axes), hinges one. Every solver takes up to [`MAX_GOALS`] effectors
//! on one tree: the Jacobian solvers stack them into one system; CCD and FABRIK, whose step is a chain's,
//! take each chain in turn within every iteration (as three.js's `CCDIKSolver` does), so that a shared
//! joint (a torso) is pulled by both and settles between them. After every step each joint is clamped to
//! its [`JointLimit`] (in [`crate::limits`], the skeleton's data, not the solver's).

mod ccd;
mod fabrik;
mod jacobian;
mod pole;
mod two_link;

pub use crate::limits::{JointLimit, TWIST_UNDEFINED_EPSILON, swing_angle, swing_twist, twist_angle};
pub use pole::{POLE_DEGENERATE, apply_pole};
pub use two_link::{MAX_TWO_LINK_LENGTH, TwoLink, TwoLinkPose, two_link};

use crate::AnimError;
use crate::skeleton::{Pose, Skeleton};
use glam::{DQuat, DVec3};

crate::bounds::count_bound!(
    /// At most this many effectors per solve (the Jacobian system `JJᵀ` is `3·goals` square).
    MAX_GOALS,
    GOALS_RANGE = 4
);

/// At most this many iterations per solve, whatever the options ask.
pub const MAX_ITERATIONS: usize = 10_000;

/// Below this length, relative to the chain's reach (plus one, so a zero-length chain works too), a
/// vector from a joint to an effector or target has no direction: the solvers leave that joint as it is
/// (a target at the joint, a zero-length bone).
pub const DEGENERATE_LENGTH: f64 = 1e-12;

/// The solvers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum IkMethod {
    /// Cyclic coordinate descent.
    Ccd,
    /// Forward and backward reaching inverse kinematics.
    Fabrik,
    /// The Jacobian transpose.
    JacobianTranspose,
    /// Damped least squares (Levenberg–Marquardt on the Jacobian).
    DampedLeastSquares,
}

impl IkMethod {
    /// All four, in the order the demo lists them.
    pub const ALL: [IkMethod; 4] = [Self::Ccd, Self::Fabrik, Self::JacobianTranspose, Self::DampedLeastSquares];

    /// The name the JS API and the URL use: `"ccd"`, `"fabrik"`, `"jacobian-transpose"`, `"dls"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::Ccd => "ccd",
            Self::Fabrik => "fabrik",
            Self::JacobianTranspose => "jacobian-transpose",
            Self::DampedLeastSquares => "dls",
        }
    }

    /// The method named `name` ([`IkMethod::name`]), or `None`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }
}

/// An end effector (a joint) and where it should be.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkGoal {
    /// The effector joint; it must have a parent.
    pub effector: usize,
    /// The target, world units.
    pub target: DVec3,
}

/// How long and how precisely to solve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions {
    /// Iterations at most (a sweep over the chain for CCD, a backward and forward pass for FABRIK, a step
    /// for the Jacobian solvers), at most [`MAX_ITERATIONS`].
    pub max_iterations: usize,
    /// The error (world units) at or below which the target counts as reached.
    pub tolerance: f64,
    /// `λ` of damped least squares, world units (0 is the pseudo-inverse, regularised at singular poses).
    pub damping: f64,
}

impl Default for IkOptions {
    /// 100 iterations, tolerance 1e-4, damping 0.1.
    fn default() -> Self {
        Self { max_iterations: 100, tolerance: 1e-4, damping: 0.1 }
    }
}

/// What a solve did.
#[derive(Clone, Debug, PartialEq)]
pub struct IkReport {
    /// Iterations used.
    pub iterations: usize,
    /// The final error: the largest distance of an effector from its target, world units.
    pub error: f64,
    /// `error ≤ tolerance`.
    pub reached: bool,
    /// Whether every target lies within its chain's reach by bone lengths alone (between
    /// `max(0, 2·longest − total)` and `total` from the chain's root), ignoring limits and the other
    /// goals. An unreachable target leaves the chain stretched toward it.
    pub reachable: bool,
    /// The error before the first iteration and after each one (`iterations + 1` values), for a
    /// convergence plot.
    pub history: Vec<f64>,
}

/// Solves for `goals` by `method`, changing `skeleton`'s local rotations (within their limits); returns
/// what it did. The skeleton's translations, offsets and root positions never change, so bone lengths
/// are kept exactly.
///
/// Stops when every effector is within `tolerance`, after `max_iterations`, or when an iteration changes
/// the error by less than `1e-12` of it twice running (stuck: an unreachable target, a limit).
///
/// # Errors
/// [`AnimError::OutOfRange`] for no goals or more than [`MAX_GOALS`], an
/// effector past the end or without a parent, a target not finite or beyond ±1e12
/// ([`crate::skeleton::MAX_COORDINATE`]), a negative or non-finite tolerance or
/// damping, or more than [`MAX_ITERATIONS`] iterations.
pub fn solve(
    skeleton: &mut Skeleton,
    method: IkMethod,
    goals: &[IkGoal],
    options: &IkOptions,
) -> Result<IkReport, AnimError> {
    if goals.is_empty() || goals.len() > MAX_GOALS {
        return Err(AnimError::OutOfRange { name: "goals", value: goals.len() as f64, range: GOALS_RANGE });
    }
    let out = |name, value, range| Err(AnimError::OutOfRange { name, value, range });
    if !(options.tolerance.is_finite() && options.tolerance >= 0.0) {
        return out("tolerance", options.tolerance, "[0, ∞)");
    }
    if !(options.damping.is_finite() && options.damping >= 0.0) {
        return out("damping", options.damping, "[0, ∞)");
    }
    if options.max_iterations > MAX_ITERATIONS {
        return out("maxIterations", options.max_iterations as f64, "[0, 10000]");
    }
    let mut paths = Vec::with_capacity(goals.len());
    for g in goals {
        if g.effector >= skeleton.joint_count() {
            return out("effector", g.effector as f64, "[0, jointCount)");
        }
        if skeleton.parents()[g.effector].is_none() {
            return out("effector", g.effector as f64, "joints with a parent");
        }
        if !crate::skeleton::is_coordinate(g.target) {
            return out("target", g.target.abs().max_element(), "[−1e12, 1e12]");
        }
        paths.push(skeleton.path_to(g.effector)?);
    }
    let mut pose = skeleton.forward();
    let reach: f64 = paths.iter().map(|p| chain_reach(skeleton, p)).fold(0.0, f64::max);
    let reachable = goals.iter().zip(&paths).all(|(g, p)| within_reach(skeleton, &pose, p, g.target));
    let ctx = Context { degenerate: DEGENERATE_LENGTH * (1.0 + reach), reach };
    let mut history = vec![max_error(&pose, goals)];
    let mut stalled = 0;
    while history.len() <= options.max_iterations && history[history.len() - 1] > options.tolerance {
        match method {
            // Each chain in turn: the later chains start from the pose the earlier ones left.
            IkMethod::Ccd => {
                for (path, &goal) in paths.iter().zip(goals) {
                    ccd::iterate(skeleton, &mut pose, path, goal, &ctx);
                }
            }
            IkMethod::Fabrik => {
                for (path, &goal) in paths.iter().zip(goals) {
                    fabrik::iterate(skeleton, &mut pose, path, goal, &ctx);
                }
            }
            IkMethod::JacobianTranspose => jacobian::iterate(skeleton, &mut pose, &paths, goals, None, &ctx),
            IkMethod::DampedLeastSquares => {
                jacobian::iterate(skeleton, &mut pose, &paths, goals, Some(options.damping), &ctx)
            }
        }
        let e = max_error(&pose, goals);
        let before = history[history.len() - 1];
        history.push(e);
        stalled = if (before - e).abs() <= 1e-12 * before { stalled + 1 } else { 0 };
        if stalled >= 2 {
            break;
        }
    }
    let error = history[history.len() - 1];
    Ok(IkReport { iterations: history.len() - 1, error, reached: error <= options.tolerance, reachable, history })
}

/// What every solver's step needs to know about the problem's scale.
pub(crate) struct Context {
    /// [`DEGENERATE_LENGTH`] scaled to the chain.
    pub degenerate: f64,
    /// The longest chain's total bone length.
    pub reach: f64,
}

fn max_error(pose: &Pose, goals: &[IkGoal]) -> f64 {
    goals.iter().map(|g| pose.positions[g.effector].distance(g.target)).fold(0.0, f64::max)
}

/// The sum of the bone lengths along `path` (root first), not counting the root's own offset.
fn chain_reach(s: &Skeleton, path: &[usize]) -> f64 {
    path[1..].iter().map(|&j| s.bone_length(j)).sum()
}

fn within_reach(s: &Skeleton, pose: &Pose, path: &[usize], target: DVec3) -> bool {
    let total = chain_reach(s, path);
    let longest = path[1..].iter().map(|&j| s.bone_length(j)).fold(0.0, f64::max);
    let d = pose.positions[path[0]].distance(target);
    let tiny = 1e-12 * (1.0 + total);
    d <= total + tiny && d + tiny >= (2.0 * longest - total).max(0.0)
}

/// The world rotation of `j`'s parent (identity for a root).
pub(crate) fn parent_rotation(s: &Skeleton, pose: &Pose, j: usize) -> DQuat {
    s.parents()[j].map_or(DQuat::IDENTITY, |p| pose.rotations[p])
}

/// Turns joint `j` by the world rotation `r` (about the joint), clamps it to its limit and updates the
/// pose: `local_j ← limit(W_p⁻¹ · r · W_j)`.
pub(crate) fn turn(s: &mut Skeleton, pose: &mut Pose, j: usize, r: DQuat) {
    let wp = parent_rotation(s, pose, j);
    let local = (wp.conjugate() * r * pose.rotations[j]).normalize();
    s.local[j] = s.limits[j].apply(local);
    s.forward_into(pose);
}

/// The world rotation about joint `j` that points `from` (a vector from the joint) along `to`: the
/// shortest arc, or for a hinge the turn about its (world) axis that brings their projections together.
/// `None` when either is shorter than `ctx.degenerate` (or its projection is, for a hinge).
pub(crate) fn aim(s: &Skeleton, pose: &Pose, j: usize, from: DVec3, to: DVec3, ctx: &Context) -> Option<DQuat> {
    if from.length() < ctx.degenerate || to.length() < ctx.degenerate {
        return None;
    }
    if let JointLimit::Hinge { axis, .. } = s.limits()[j] {
        let a = parent_rotation(s, pose, j) * axis;
        let (f, t) = (from - a * from.dot(a), to - a * to.dot(a));
        if f.length() < ctx.degenerate || t.length() < ctx.degenerate {
            return None;
        }
        let angle = a.dot(f.cross(t)).atan2(f.dot(t));
        return Some(DQuat::from_axis_angle(a, angle));
    }
    crate::quat::from_rotation_arc(from, to).ok()
}
