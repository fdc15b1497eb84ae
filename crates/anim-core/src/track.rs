//! Keyframe tracks: positions (Hermite with explicit tangents, Catmull-Rom, ease in/out, linear) and
//! orientations (slerp, squad, or naive Euler interpolation for comparison), sampled at any time.
//!
//! Before the first key a track holds the first key's value, after the last key the last one's (clamped).

use crate::euler::{self, Ypr};
use crate::{AnimError, hermite, interp, quat};
use glam::{DQuat, DVec3};

/// A position key: at `time` the track passes through `value`; `tangent` (units per second) is used by
/// [`PositionInterp::Hermite`] only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PositionKey {
    /// When, seconds; a track's keys are strictly increasing in time.
    pub time: f64,
    /// Where the track passes at `time`.
    pub value: DVec3,
    /// The velocity there (units per second), for Hermite interpolation.
    pub tangent: DVec3,
}

/// How a position track moves between keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PositionInterp {
    /// Straight lines at constant speed per segment.
    Linear,
    /// Hermite segments with each key's own tangent.
    Hermite,
    /// Hermite segments with tangents from the neighbours, `(p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1})`
    /// (one-sided at the ends): passes through every key with continuous velocity.
    CatmullRom,
    /// Hermite segments with zero tangents: the body eases out of each key and into the next, stopping at
    /// every key (slide 4's ease-in, on both ends).
    EaseInOut,
}

/// A position track.
#[derive(Clone, Debug, PartialEq)]
pub struct PositionTrack {
    keys: Vec<PositionKey>,
    interp: PositionInterp,
}

fn check_times(times: impl Iterator<Item = f64>) -> Result<(), AnimError> {
    let mut prev = f64::NEG_INFINITY;
    let mut any = false;
    for t in times {
        if !t.is_finite() {
            return Err(AnimError::BadKeys("a key time is not finite"));
        }
        if t <= prev {
            return Err(AnimError::BadKeys("key times must be strictly increasing"));
        }
        prev = t;
        any = true;
    }
    if any { Ok(()) } else { Err(AnimError::BadKeys("a track needs at least one key")) }
}

/// `Ok((i, s))`: the segment `i` with `times[i] <= t < times[i + 1]` and the local parameter `s` in
/// `[0, 1]`; `Err(k)` outside the keys, with `k` the key to clamp to (the first or the last).
fn locate(times: &[f64], t: f64) -> Result<(usize, f64), usize> {
    let n = times.len();
    if n == 1 || t <= times[0] {
        return Err(0);
    }
    if t >= times[n - 1] {
        return Err(n - 1);
    }
    let i = times.partition_point(|&k| k <= t) - 1;
    Ok((i, (t - times[i]) / (times[i + 1] - times[i])))
}

impl PositionTrack {
    /// # Errors
    /// [`AnimError::BadKeys`] for no keys, or times not finite and strictly increasing.
    pub fn new(keys: Vec<PositionKey>, interp: PositionInterp) -> Result<Self, AnimError> {
        check_times(keys.iter().map(|k| k.time))?;
        Ok(Self { keys, interp })
    }

    /// The keys, in time order.
    #[must_use]
    pub fn keys(&self) -> &[PositionKey] {
        &self.keys
    }

    /// The velocity (units per second) the track has at key `i`.
    #[must_use]
    pub fn key_velocity(&self, i: usize) -> DVec3 {
        let k = &self.keys;
        match self.interp {
            PositionInterp::Hermite => k[i].tangent,
            PositionInterp::EaseInOut | PositionInterp::Linear => DVec3::ZERO,
            PositionInterp::CatmullRom => {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(k.len() - 1));
                if a == b { DVec3::ZERO } else { (k[b].value - k[a].value) / (k[b].time - k[a].time) }
            }
        }
    }

    /// The position at time `t` (clamped to the first and last key).
    #[must_use]
    pub fn sample(&self, t: f64) -> DVec3 {
        let times: Vec<f64> = self.keys.iter().map(|k| k.time).collect();
        match locate(&times, t) {
            Err(i) => self.keys[i].value,
            Ok((i, u)) => {
                let (a, b) = (&self.keys[i], &self.keys[i + 1]);
                if self.interp == PositionInterp::Linear {
                    return a.value.lerp(b.value, u);
                }
                // Velocities per second become velocities per unit of u: times the segment's duration.
                let d = b.time - a.time;
                hermite::curve(a.value, self.key_velocity(i) * d, self.key_velocity(i + 1) * d, b.value, u)
            }
        }
    }
}

/// How an orientation track turns between keys.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OrientationInterp {
    /// Slerp by the shortest arc per segment: constant angular speed, velocity jumps at keys.
    Slerp,
    /// Shoemake's squad: smooth across keys.
    Squad,
    /// Yaw, pitch and roll of each key ([`euler::quat_to_ypr`]) interpolated naively, for comparison:
    /// neither constant speed nor the shortest way, and wild near the gimbal lock.
    Euler,
}

/// An orientation key: at `time` the body has orientation `rotation` (any non-zero quaternion; normalised).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrientationKey {
    /// When, seconds; a track's keys are strictly increasing in time.
    pub time: f64,
    /// The orientation at `time` (any non-zero quaternion; normalised).
    pub rotation: DQuat,
}

/// An orientation track.
#[derive(Clone, Debug, PartialEq)]
pub struct OrientationTrack {
    times: Vec<f64>,
    /// Normalised, and each on the same side as the previous (`q_i·q_{i+1} ≥ 0`).
    keys: Vec<DQuat>,
    /// Squad's inner controls leaving and entering each key.
    controls_out: Vec<DQuat>,
    controls_in: Vec<DQuat>,
    angles: Vec<Ypr>,
    interp: OrientationInterp,
}

impl OrientationTrack {
    /// # Errors
    /// [`AnimError::BadKeys`] for no keys or bad times; [`AnimError::ZeroQuaternion`] for a zero rotation.
    pub fn new(keys: &[OrientationKey], interp: OrientationInterp) -> Result<Self, AnimError> {
        check_times(keys.iter().map(|k| k.time))?;
        let mut qs: Vec<DQuat> = Vec::with_capacity(keys.len());
        for k in keys {
            let q = quat::normalize(k.rotation)?;
            // The q/−q choice: keep neighbours on one hemisphere, so slerp and squad take the short way.
            let q = match qs.last() {
                Some(p) if p.dot(q) < 0.0 => -q,
                _ => q,
            };
            qs.push(q);
        }
        let times: Vec<f64> = keys.iter().map(|k| k.time).collect();
        let (controls_out, controls_in) = squad_controls(&times, &qs);
        // Each key is unit (normalised above), so this never fails; `?` rather than `expect`, which would
        // format the error's numbers (Rust's float formatting in every wasm module).
        let angles = qs.iter().map(|q| euler::quat_to_ypr(*q)).collect::<Result<_, _>>()?;
        Ok(Self { times, keys: qs, controls_out, controls_in, angles, interp })
    }

    /// The orientation at time `t` (clamped to the first and last key), a unit quaternion.
    #[must_use]
    pub fn sample(&self, t: f64) -> DQuat {
        match locate(&self.times, t) {
            Err(i) => self.keys[i],
            Ok((i, u)) => match self.interp {
                OrientationInterp::Slerp => interp::slerp(self.keys[i], self.keys[i + 1], u),
                OrientationInterp::Squad => {
                    interp::squad(self.keys[i], self.controls_out[i], self.controls_in[i + 1], self.keys[i + 1], u)
                        .normalize()
                }
                OrientationInterp::Euler => {
                    let a = euler::lerp_ypr(self.angles[i], self.angles[i + 1], u);
                    euler::ypr_to_quat(a.yaw, a.pitch, a.roll)
                }
            },
        }
    }
}

/// Squad's controls for keys at uneven times, so that the angular velocity (per second, not per segment)
/// is continuous at every key.
///
/// In the log space around key `q_i`, with `a = log(q_i⁻¹q_{i−1})` at time `−h₀` and `b = log(q_i⁻¹q_{i+1})`
/// at `+h₁`, the angular velocity is taken as `ω = (b − a)/(h₀ + h₁)` (one-sided at the ends). Squad leaves
/// `q_i` with velocity `b + 2·log(q_i⁻¹s_out)` per unit of `u` and arrives with `−a − 2·log(q_i⁻¹s_in)`;
/// setting these to `ω·h₁` and `ω·h₀` gives the controls. For even spacing both reduce to Shoemake's
/// [`interp::squad_control`].
fn squad_controls(times: &[f64], qs: &[DQuat]) -> (Vec<DQuat>, Vec<DQuat>) {
    let n = qs.len();
    let mut out = Vec::with_capacity(n);
    let mut inn = Vec::with_capacity(n);
    for i in 0..n {
        let q = qs[i];
        let qi = quat::conj(q);
        let (a, h0) = if i > 0 {
            (interp::log_unit(quat::mul(qi, qs[i - 1])), times[i] - times[i - 1])
        } else {
            (DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.0)
        };
        let (b, h1) = if i + 1 < n {
            (interp::log_unit(quat::mul(qi, qs[i + 1])), times[i + 1] - times[i])
        } else {
            (DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), 0.0)
        };
        let omega = if h0 + h1 > 0.0 { (b - a) * (1.0 / (h0 + h1)) } else { b * 0.0 };
        out.push(quat::mul(q, interp::exp_pure((omega * h1 - b) * 0.5)));
        inn.push(quat::mul(q, interp::exp_pure((-a - omega * h0) * 0.5)));
    }
    (out, inn)
}
