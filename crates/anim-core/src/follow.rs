//! A camera easing towards a moving target (slides 6–7).

use crate::AnimError;
use crate::hermite::Point;
use glam::{DQuat, DVec3};

/// The simple filter of slide 6: `c_{i+1} = (1 − α)·c_i + α·T_{i+1}`.
///
/// `α ∈ [0, 1]`: 0 never moves, near 0 the camera lags far behind, 1 jumps onto the target (a run of
/// [`simulate`] takes the open interval, where the filter smooths). Behind a target moving at constant
/// velocity `v` (per step) it settles at a constant lag of `v·(1 − α)/α`.
#[inline]
pub fn step<P: Point>(c: P, target: P, alpha: f64) -> P {
    c * (1.0 - alpha) + target * alpha
}

/// The speed-regulated filter of slide 7: the camera first predicts `c' = 2c_i − c_{i−1}` (its own velocity
/// kept for one step), then eases towards the target: `c_{i+1} = (1 − α)(2c_i − c_{i−1}) + α·T_{i+1}`.
///
/// Behind a target at constant velocity it catches up completely (zero lag), at the price of overshoot when
/// the target stops or turns: the gap to a still target obeys `e_{i+1} = (1 − α)(2e_i − e_{i−1})`, whose
/// poles are complex with modulus `√(1 − α)`, so it always oscillates and converges for every `α ∈ (0, 1)`,
/// slowly for small `α`.
#[inline]
pub fn step_predictive<P: Point>(c_prev: P, c: P, target: P, alpha: f64) -> P {
    (c * 2.0 - c_prev) * (1.0 - alpha) + target * alpha
}

/// The `α` that gives the same smoothing at any frame rate: `α = 1 − exp(−dt/τ)` for a time constant `τ`
/// (seconds until the gap to a still target has shrunk to `1/e`) and a step `dt` (seconds).
///
/// With a fixed `α`, halving `dt` (doubling the frame rate) makes the camera twice as eager; with this `α`,
/// `n` steps of `dt` close the same gap as one step of `n·dt`.
///
/// # Errors
/// [`AnimError::OutOfRange`] unless `τ > 0` and `dt > 0`, both finite.
pub fn alpha_from_time_constant(tau: f64, dt: f64) -> Result<f64, AnimError> {
    if !(tau > 0.0 && tau.is_finite()) {
        return Err(AnimError::OutOfRange { name: "tau", value: tau, range: "(0, ∞)" });
    }
    if !(dt > 0.0 && dt.is_finite()) {
        return Err(AnimError::OutOfRange { name: "dt", value: dt, range: "(0, ∞)" });
    }
    Ok(-(-dt / tau).exp_m1())
}

/// Which filter [`simulate`] uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Filter {
    /// [`step`].
    Simple,
    /// [`step_predictive`].
    Predictive,
}

/// The camera's positions along a target path: `c_0 = start` (and `c_{−1} = start`, a camera at rest),
/// then one step per target sample `T_1, T_2, …` (`targets[i]` is `T_{i+1}`). Returns `targets.len() + 1`
/// positions, `c_0` first.
///
/// # Errors
/// [`AnimError::OutOfRange`] unless `0 < α < 1`.
pub fn simulate<P: Point>(start: P, targets: &[P], alpha: f64, filter: Filter) -> Result<Vec<P>, AnimError> {
    if !(alpha > 0.0 && alpha < 1.0) {
        return Err(AnimError::OutOfRange { name: "alpha", value: alpha, range: "(0, 1)" });
    }
    let mut out = Vec::with_capacity(targets.len() + 1);
    out.push(start);
    let (mut prev, mut c) = (start, start);
    for &t in targets {
        let next = match filter {
            Filter::Simple => step(c, t, alpha),
            Filter::Predictive => step_predictive(prev, c, t, alpha),
        };
        prev = c;
        c = next;
        out.push(c);
    }
    Ok(out)
}

/// A path for the target the camera follows, periodic in time (the follow demo's choices).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TargetPath<'a> {
    /// A circle of radius 3 in the ground plane (`y = 0`), once around per period.
    Circle,
    /// A figure eight, 6 wide and 4 deep, bobbing up and down by 0.3, once around per period.
    FigureEight,
    /// Along the sides of a square of side 5 in the ground plane: 1 s moving (eased in and out), 1 s still,
    /// whatever the period. The case where slide 7's filter overshoots.
    StopAndGo,
    /// A polyline drawn in the ground plane, points `[x, z]`, walked at constant speed once per period.
    Drawn(&'a [[f64; 2]]),
}

/// Where the target is at time `t` (seconds) on `path`, with `period` seconds per lap.
///
/// A drawn path with fewer than two points, or of zero length, keeps the target at its first point (or at
/// the origin when it has none).
#[must_use]
pub fn target_position(path: TargetPath<'_>, t: f64, period: f64) -> DVec3 {
    let w = core::f64::consts::TAU / period;
    match path {
        TargetPath::Circle => DVec3::new(3.0 * (w * t).cos(), 0.0, 3.0 * (w * t).sin()),
        TargetPath::FigureEight => {
            DVec3::new(3.0 * (w * t).sin(), 0.3 * (2.0 * w * t).sin(), 2.0 * (2.0 * w * t).sin())
        }
        TargetPath::StopAndGo => {
            const CORNERS: [[f64; 2]; 4] = [[-2.5, -2.5], [2.5, -2.5], [2.5, 2.5], [-2.5, 2.5]];
            let side = (t / 2.0).floor().rem_euclid(4.0) as usize;
            let f = t.rem_euclid(2.0).min(1.0);
            let s = f * f * (3.0 - 2.0 * f);
            let (a, b) = (CORNERS[side], CORNERS[(side + 1) % 4]);
            DVec3::new(a[0] + (b[0] - a[0]) * s, 0.0, a[1] + (b[1] - a[1]) * s)
        }
        TargetPath::Drawn(points) => walk_polyline(points, (t / period).rem_euclid(1.0)),
    }
}

/// The point at fraction `f ∈ [0, 1)` of the way along a polyline in the ground plane, by arc length.
fn walk_polyline(points: &[[f64; 2]], f: f64) -> DVec3 {
    let ground = |p: [f64; 2]| DVec3::new(p[0], 0.0, p[1]);
    let Some(&first) = points.first() else { return DVec3::ZERO };
    let lengths: Vec<f64> = points.windows(2).map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1])).collect();
    let total: f64 = lengths.iter().sum();
    // Fewer than two points, or all at one place: no way to walk.
    if total <= 0.0 {
        return ground(first);
    }
    let mut d = f * total;
    for (i, &len) in lengths.iter().enumerate() {
        if d <= len || i == lengths.len() - 1 {
            let s = if len > 0.0 { (d / len).min(1.0) } else { 0.0 };
            return ground(points[i]).lerp(ground(points[i + 1]), s);
        }
        d -= len;
    }
    ground(first)
}

/// The distance from the camera to the target after each step: `‖c_{i+1} − T_{i+1}‖` for the positions
/// [`simulate`] returns (`cameras`, one more than `targets`).
///
/// # Errors
/// [`AnimError::LengthMismatch`] unless `cameras.len() == targets.len() + 1`.
pub fn lag_distances(cameras: &[DVec3], targets: &[DVec3]) -> Result<Vec<f64>, AnimError> {
    if cameras.len() != targets.len() + 1 {
        return Err(AnimError::LengthMismatch { name: "cameras", expected: targets.len() + 1, actual: cameras.len() });
    }
    Ok(cameras[1..].iter().zip(targets).map(|(c, t)| c.distance(*t)).collect())
}

/// Below this speed (length of the velocity) a target has no heading, and [`heading`] keeps the identity.
pub const HEADING_MIN_SPEED: f64 = 1e-9;

/// The orientation of a target that flies nose first (+z) along `velocity`: the shortest rotation from +z
/// onto it; the identity for a target (nearly) at rest, shorter than [`HEADING_MIN_SPEED`].
#[must_use]
pub fn heading(velocity: DVec3) -> DQuat {
    if velocity.length() < HEADING_MIN_SPEED {
        return DQuat::IDENTITY;
    }
    crate::quat::from_rotation_arc(DVec3::Z, velocity).unwrap_or(DQuat::IDENTITY)
}
