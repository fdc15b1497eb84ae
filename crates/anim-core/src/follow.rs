//! A camera easing towards a moving target (slides 6–7).

use crate::AnimError;
use crate::hermite::Point;

/// The simple filter of slide 6: `c_{i+1} = (1 − α)·c_i + α·T_{i+1}`.
///
/// `α ∈ (0, 1)`: near 0 the camera lags far behind, near 1 it jumps onto the target. Behind a target moving at
/// constant velocity `v` (per step) it settles at a constant lag of `v·(1 − α)/α`.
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
