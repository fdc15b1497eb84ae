//! The two-link planar arm solved in closed form: the reference the iterative solvers of [`super`] are
//! compared with (an arm of two bones has at most two answers, and the law of cosines gives both).
//!
//! The base is at the origin of the plane; joint 1's angle `θ₁` is measured from +x counter-clockwise,
//! joint 2's `θ₂` relative to bone 1 (as [`crate::dynamics`] measures them). For a target at distance
//! `d`, the triangle of sides `l₁`, `l₂`, `d` gives
//! ```text
//! cos θ₂ = (d² − l₁² − l₂²) / (2 l₁ l₂),   θ₁ = atan2(y, x) − atan2(l₂ sin θ₂, l₁ + l₂ cos θ₂),
//! ```
//! with `θ₂ = ± arccos(…)`: two mirror answers, the elbow on either side of the line from the base to the
//! target. Outside the reach (`d > l₁ + l₂`, or `d < |l₁ − l₂|`) the cosine is clamped to ±1: the arm lies
//! straight towards the target, or folded, as near as bones of those lengths can come.

use crate::AnimError;

/// One answer of the two-link arm: its joint angles and where its elbow (joint 2) and tip end up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoLinkPose {
    /// `[θ₁, θ₂]` (rad): `θ₁` from +x counter-clockwise, `θ₂` relative to bone 1, in `[−π, π]`.
    pub angles: [f64; 2],
    /// The elbow, `l₁ (cos θ₁, sin θ₁)`.
    pub elbow: [f64; 2],
    /// The tip, `elbow + l₂ (cos(θ₁ + θ₂), sin(θ₁ + θ₂))`: the target itself when it is reachable.
    pub tip: [f64; 2],
}

/// Both answers of [`two_link`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TwoLink {
    /// The target lies within the reach: `|l₁ − l₂| ≤ d ≤ l₁ + l₂`.
    pub reachable: bool,
    /// `θ₂ ≤ 0`: the elbow counter-clockwise of the line from the base to the target (above it for a
    /// target on +x, with y up).
    pub elbow_up: TwoLinkPose,
    /// `θ₂ ≥ 0`: the mirror answer, the elbow clockwise of that line.
    pub elbow_down: TwoLinkPose,
}

impl TwoLink {
    /// Which answer an elbow at `elbow` (from another solver) is nearer, and its distance from it:
    /// `(true, d)` for [`TwoLink::elbow_up`], `(false, d)` for [`TwoLink::elbow_down`] (up on a tie).
    #[must_use]
    pub fn nearest(&self, elbow: [f64; 2]) -> (bool, f64) {
        let dist = |p: &TwoLinkPose| (elbow[0] - p.elbow[0]).hypot(elbow[1] - p.elbow[1]);
        let (up, down) = (dist(&self.elbow_up), dist(&self.elbow_down));
        if up <= down { (true, up) } else { (false, down) }
    }
}

/// The largest bone length and target coordinate [`two_link`] takes (beyond it `d²` loses the digits
/// the cosine needs).
pub const MAX_TWO_LINK_LENGTH: f64 = 1e6;

/// The closed-form inverse kinematics of two bones of lengths `l1`, `l2` reaching for `target` in the
/// plane of the arm, base at the origin: both answers (see the module's documentation).
///
/// # Errors
/// [`AnimError::OutOfRange`] for a bone length outside `(0, 1e6]` (names `l1`, `l2`) or a target
/// coordinate not finite or beyond ±1e6 (name `target`).
pub fn two_link(l1: f64, l2: f64, target: [f64; 2]) -> Result<TwoLink, AnimError> {
    for (name, l) in [("l1", l1), ("l2", l2)] {
        if !(l.is_finite() && l > 0.0 && l <= MAX_TWO_LINK_LENGTH) {
            return Err(AnimError::OutOfRange { name, value: l, range: "(0, 1e6]" });
        }
    }
    for &c in &target {
        if !(c.is_finite() && c.abs() <= MAX_TWO_LINK_LENGTH) {
            return Err(AnimError::OutOfRange { name: "target", value: c, range: "[-1e6, 1e6]" });
        }
    }
    let [x, y] = target;
    let d2 = x * x + y * y;
    let d = d2.sqrt();
    // Within the reach up to round-off of the lengths: a target exactly at full stretch is reachable.
    let slack = 1e-12 * (l1 + l2);
    let reachable = d <= l1 + l2 + slack && d >= (l1 - l2).abs() - slack;
    // Outside the reach the triangle does not close: the nearest pose is straight (cos θ₂ = 1) or
    // folded (cos θ₂ = −1), which the clamp gives.
    let cos2 = ((d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2)).clamp(-1.0, 1.0);
    let bend = cos2.acos();
    // A target at the base has no direction: the arm points along +x (any direction is as good).
    let towards = if d > 0.0 { y.atan2(x) } else { 0.0 };
    let pose = |t2: f64| {
        let t1 = towards - (l2 * t2.sin()).atan2(l1 + l2 * t2.cos());
        let t1 = (t1 + core::f64::consts::PI).rem_euclid(core::f64::consts::TAU) - core::f64::consts::PI;
        let elbow = [l1 * t1.cos(), l1 * t1.sin()];
        let tip = [elbow[0] + l2 * (t1 + t2).cos(), elbow[1] + l2 * (t1 + t2).sin()];
        TwoLinkPose { angles: [t1, t2], elbow, tip }
    };
    Ok(TwoLink { reachable, elbow_up: pose(-bend), elbow_down: pose(bend) })
}
