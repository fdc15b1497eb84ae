//! One stepping contract for every simulation of anim-core — rigid bodies ([`crate::rigid`]), mass–spring
//! systems ([`crate::elastic`]), the particle systems, the fluid and the flock ([`crate::particles`]) and
//! the planar chain ([`crate::dynamics`]) — after rapier's `IntegrationParameters` (one parameter type for
//! a step) and its `quarantine.rs` (one rule, in one place, for a state that leaves the finite numbers).
//!
//! - [`StepParams`]: the fixed step, its sub-steps, and the most steps one [`Accumulator::due`] may owe.
//! - [`Accumulator`]: wall time in, fixed steps out; the one accumulator of every `advance(elapsed)`.
//! - [`is_bounded`] and [`MAX_STATE`]: the divergence rule. A step whose result fails it is rolled back
//!   (the state is the one from before the step) and reported as [`Stepped::Diverged`], or, by the runs
//!   that return a whole trajectory, as [`AnimError::Diverged`] naming the method and the step.

use crate::AnimError;
use crate::bounds::{count_bound, interval, out_of_range, symmetric_bound};

symmetric_bound!(
    /// The largest magnitude any component of a simulation's state may reach (a position in metres, a
    /// momentum, an angle, a velocity): a step that would pass it, or leave a non-finite number, diverged.
    /// Beyond it the next steps overflow `f64` soon, and a page has nothing meaningful to draw.
    MAX_STATE,
    STATE_RANGE = 1e12
);

count_bound!(
    /// The most fixed steps one [`Accumulator::due`] may owe (a slow frame falls behind rather than
    /// freezing the page: the time beyond is dropped, not owed).
    MAX_STEPS_PER_ADVANCE,
    STEPS_PER_ADVANCE_RANGE = 1000
);

count_bound!(
    /// The most sub-steps a step may be split into.
    MAX_SUBSTEPS,
    SUBSTEPS_RANGE = 64
);

interval!(
    /// The shortest and longest step any simulation takes (s); each simulation narrows it to what its
    /// method is stable and meaningful for.
    MIN_DT,
    MAX_DT,
    DT_RANGE = [1e-9, 1.0]: f64
);

/// Whether `x` is within the divergence rule: finite and at most [`MAX_STATE`] in magnitude.
#[must_use]
pub fn is_sound(x: f64) -> bool {
    x.is_finite() && x.abs() <= MAX_STATE
}

/// The divergence rule over a whole state: every number [`is_sound`].
#[must_use]
pub fn is_bounded(state: impl IntoIterator<Item = f64>) -> bool {
    state.into_iter().all(is_sound)
}

/// What a step did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[must_use]
pub enum Stepped {
    /// The state advanced and passes [`is_bounded`].
    Ok,
    /// The step would have left the state non-finite or beyond [`MAX_STATE`]; the state is the one from
    /// before the step (explicit Euler with a large `Δt` or a stiff spring gets here).
    Diverged,
}

/// How a simulation steps: the fixed step `dt` (s), split into `substeps` equal sub-steps, and the most
/// steps one [`Accumulator::due`] may owe.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepParams {
    /// The fixed step (s), in [`DT_RANGE`] (and in the simulation's own narrower range).
    pub dt: f64,
    /// Sub-steps each step is split into, in [`SUBSTEPS_RANGE`]; 1 for none.
    pub substeps: usize,
    /// The most steps one `advance(elapsed)` takes, in [`STEPS_PER_ADVANCE_RANGE`].
    pub max_steps_per_advance: usize,
}

impl StepParams {
    /// Steps of `dt` with no sub-steps, at most `max_steps_per_advance` per advance.
    ///
    /// # Errors
    /// As [`StepParams::check`].
    pub fn new(dt: f64, max_steps_per_advance: usize) -> Result<Self, AnimError> {
        let p = Self { dt, substeps: 1, max_steps_per_advance };
        p.check()?;
        Ok(p)
    }

    /// `Ok` when every field is in its range.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] naming `dt`, `substeps` or `maxStepsPerAdvance`.
    pub fn check(&self) -> Result<(), AnimError> {
        if !(self.dt >= MIN_DT && self.dt <= MAX_DT) {
            return Err(out_of_range("dt", self.dt, DT_RANGE));
        }
        if !(1..=MAX_SUBSTEPS).contains(&self.substeps) {
            return Err(out_of_range("substeps", self.substeps as f64, SUBSTEPS_RANGE));
        }
        if !(1..=MAX_STEPS_PER_ADVANCE).contains(&self.max_steps_per_advance) {
            return Err(out_of_range("maxStepsPerAdvance", self.max_steps_per_advance as f64, STEPS_PER_ADVANCE_RANGE));
        }
        Ok(())
    }

    /// The length of one sub-step, `dt / substeps`.
    #[must_use]
    pub fn substep_dt(&self) -> f64 {
        self.dt / self.substeps as f64
    }
}

/// Wall time owed to a simulation that advances in fixed steps.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Accumulator {
    owed: f64,
}

impl Accumulator {
    /// Adds `elapsed` seconds and takes from them the whole steps of `params.dt` now due, at most
    /// `params.max_steps_per_advance` (a frame of 16.7 ms at `dt` = 1/120 s owes two steps; the remainder
    /// waits for the next frame). When the cap is reached the time beyond one step is dropped, not owed.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for an `elapsed` that is negative or not finite (nothing changes).
    pub fn due(&mut self, elapsed: f64, params: &StepParams) -> Result<usize, AnimError> {
        if !(elapsed >= 0.0 && elapsed.is_finite()) {
            return Err(out_of_range("elapsed", elapsed, "[0, ∞)"));
        }
        let dt = params.dt;
        self.owed += elapsed;
        // A millionth of a step of slack guards the rounding of a dt stored as f32 (1/120 rounds up): a
        // 60 Hz frame of exactly 1/60 s must still owe its two steps.
        let whole = (self.owed / dt + 1e-6).floor();
        let steps = whole.min(params.max_steps_per_advance as f64) as usize;
        self.owed = (self.owed - steps as f64 * dt).max(0.0);
        if steps == params.max_steps_per_advance {
            self.owed = self.owed.min(dt);
        }
        Ok(steps)
    }

    /// The seconds owed and not yet stepped (less than one step, after a [`due`](Self::due)).
    #[must_use]
    pub fn owed(&self) -> f64 {
        self.owed
    }
}

/// A simulation that advances in fixed steps by wall time: its parameters, its accumulator, and one step.
pub trait FixedStep {
    /// The method's name, as a diverged run reports it.
    fn method(&self) -> &'static str;
    /// How it steps.
    fn step_params(&self) -> StepParams;
    /// Its accumulator.
    fn accumulator(&mut self) -> &mut Accumulator;
    /// One step of `step_params().dt`.
    fn step_once(&mut self) -> Stepped;
}

/// What one [`advance`] did.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Advanced {
    /// Steps taken.
    pub steps: usize,
    /// Whether the last step was refused ([`Stepped::Diverged`]): the state is the one from before it, and
    /// the time owed is dropped.
    pub diverged: bool,
}

/// Runs the steps that `elapsed` seconds of wall time owe `sim` (see [`Accumulator::due`]): the one
/// `advance(elapsed)` of every fixed-step simulation.
///
/// # Errors
/// As [`Accumulator::due`].
pub fn advance<S: FixedStep + ?Sized>(sim: &mut S, elapsed: f64) -> Result<Advanced, AnimError> {
    let params = sim.step_params();
    let due = sim.accumulator().due(elapsed, &params)?;
    for k in 0..due {
        if sim.step_once() == Stepped::Diverged {
            *sim.accumulator() = Accumulator::default();
            return Ok(Advanced { steps: k, diverged: true });
        }
    }
    Ok(Advanced { steps: due, diverged: false })
}

/// The error of a run that returns a whole trajectory and met a step that diverged.
#[must_use]
pub fn diverged(method: &'static str, step: usize) -> AnimError {
    AnimError::Diverged { method, step }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_range_texts_are_the_constants() {
        assert_eq!(STATE_RANGE, format!("[-{MAX_STATE:e}, {MAX_STATE:e}]"));
        assert_eq!(STEPS_PER_ADVANCE_RANGE, format!("[1, {MAX_STEPS_PER_ADVANCE}]"));
        assert_eq!(DT_RANGE, format!("[{MIN_DT:e}, {MAX_DT:.1}]"));
    }

    #[test]
    fn a_sixty_hertz_frame_owes_two_steps_of_an_f32_one_hundred_twentieth() {
        let p = StepParams::new(f64::from(1.0_f32 / 120.0), 4).unwrap();
        let mut a = Accumulator::default();
        let steps: Vec<usize> = (0..60).map(|_| a.due(1.0 / 60.0, &p).unwrap()).collect();
        assert!(steps.iter().all(|&s| s == 2), "{steps:?}");
    }

    #[test]
    fn time_beyond_the_cap_is_dropped_not_owed() {
        let p = StepParams::new(0.01, 4).unwrap();
        let mut a = Accumulator::default();
        assert_eq!(a.due(10.0, &p).unwrap(), 4);
        assert!(a.owed() <= 0.01);
        assert!(a.due(0.0, &p).unwrap() <= 1);
    }

    #[test]
    fn a_negative_or_infinite_elapsed_is_refused_and_changes_nothing() {
        let p = StepParams::new(0.01, 4).unwrap();
        let mut a = Accumulator::default();
        a.due(0.005, &p).unwrap();
        for bad in [-1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(a.due(bad, &p), Err(AnimError::OutOfRange { name: "elapsed", .. })));
        }
        assert_eq!(a.owed(), 0.005);
    }

    #[test]
    fn the_rule_refuses_the_bound_exceeded_and_the_non_finite() {
        assert!(is_bounded([0.0, -MAX_STATE, MAX_STATE]));
        assert!(!is_bounded([0.0, MAX_STATE * 1.000_001]));
        assert!(!is_bounded([f64::NAN]));
        assert!(!is_bounded([f64::NEG_INFINITY]));
    }

    struct Doubling {
        x: f64,
        acc: Accumulator,
    }
    impl FixedStep for Doubling {
        fn method(&self) -> &'static str {
            "doubling"
        }
        fn step_params(&self) -> StepParams {
            StepParams::new(0.1, 8).unwrap()
        }
        fn accumulator(&mut self) -> &mut Accumulator {
            &mut self.acc
        }
        fn step_once(&mut self) -> Stepped {
            let next = self.x * 1e4;
            if is_sound(next) {
                self.x = next;
                Stepped::Ok
            } else {
                Stepped::Diverged
            }
        }
    }

    #[test]
    fn advance_stops_at_the_step_that_diverges_and_keeps_the_state_before_it() {
        let mut d = Doubling { x: 1.0, acc: Accumulator::default() };
        let r = advance(&mut d, 0.8).unwrap();
        assert_eq!(r, Advanced { steps: 3, diverged: true });
        assert_eq!(d.x, 1e12);
        assert_eq!(d.acc.owed(), 0.0);
    }
}
