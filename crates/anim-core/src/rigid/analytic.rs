//! Closed forms a rigid body's run is checked against: the torque-free period, and the flips it shows.

use glam::DVec3;

/// The period of the body-frame angular velocity of a torque-free body (Landau & Lifshitz, *Mechanics*,
/// §37): with principal moments `I₁ < I₂ < I₃` (any order is sorted here), energy `E` and `‖L‖²`,
/// `T = 4 K(k) / √((I₃ − I₂)(L² − 2E I₁) / (I₁ I₂ I₃))`, `k² = (I₂ − I₁)(2E I₃ − L²) / ((I₃ − I₂)(L² − 2E I₁))`
/// for `L² > 2E I₂` (indices 1 and 3 swapped for `L² < 2E I₂`). `K` is the complete elliptic integral of
/// the first kind, by the arithmetic–geometric mean.
///
/// A symmetric top (two equal moments `I⊥`, the third `I∥`; §33) has ω turn uniformly about its symmetry
/// axis at `Ω = ω∥ (I∥ − I⊥) / I⊥`, with `ω∥² = (L² − 2E I⊥) / (I∥ (I∥ − I⊥))`: `T = 2π / |Ω|`, the limit
/// of the general formula as two moments meet. `None` on the separatrix `L² = 2E I₂` (an infinite period),
/// for a spin that does not precess (three equal moments, or a top turning about an axis across its
/// symmetry axis), or for a body at rest.
///
/// For a spin near the intermediate axis this is the time between two flips of that axis and back (the
/// Dzhanibekov effect): twice the interval between flips.
#[must_use]
pub fn torque_free_period(inertia: DVec3, energy: f64, momentum_squared: f64) -> Option<f64> {
    let mut i = inertia.to_array();
    i.sort_by(f64::total_cmp);
    let [mut i1, i2, mut i3] = i;
    let (e2, l2) = (2.0 * energy, momentum_squared);
    if e2.is_nan() || e2 <= 0.0 || i1 == i3 {
        return None;
    }
    if i1 == i2 || i2 == i3 {
        return symmetric_top_period(if i1 == i2 { i1 } else { i3 }, if i1 == i2 { i3 } else { i1 }, e2, l2);
    }
    if l2 < e2 * i2 {
        std::mem::swap(&mut i1, &mut i3);
    }
    let num = (i2 - i1) * (e2 * i3 - l2);
    let den = (i3 - i2) * (l2 - e2 * i1);
    let k2 = num / den;
    if !(0.0..1.0).contains(&k2) {
        return None;
    }
    let rate = ((i3 - i2) * (l2 - e2 * i1) / (i1 * i2 * i3)).sqrt();
    Some(4.0 * elliptic_k(k2) / rate)
}

/// `2π / |Ω|` of a symmetric top with moments `perp` (twice) and `axial`, `2E = e2`, `L² = l2`; `None` when
/// Ω is zero or not a number (no precession).
fn symmetric_top_period(perp: f64, axial: f64, e2: f64, l2: f64) -> Option<f64> {
    let axial_w2 = (l2 - e2 * perp) / (axial * (axial - perp));
    let precession = axial_w2.max(0.0).sqrt() * (axial - perp).abs() / perp;
    (precession > 0.0 && precession.is_finite()).then(|| std::f64::consts::TAU / precession)
}

/// The complete elliptic integral of the first kind, `K(k) = π / (2 AGM(1, √(1 − k²)))` for `0 ≤ k² < 1`
/// (the torque-free period here, the pendulum's full swing in [`crate::dynamics`]).
pub(crate) fn elliptic_k(k2: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, (1.0 - k2).sqrt());
    // The AGM converges quadratically: 1e-15 relative after 6 rounds from k² = 0.999999; 40 bounds it.
    for _ in 0..40 {
        if (a - b).abs() <= 1e-16 * a {
            break;
        }
        (a, b) = (0.5 * (a + b), (a * b).sqrt());
    }
    std::f64::consts::FRAC_PI_2 / a
}

/// The times at which `values` (sampled at `times`) changes sign: `times[k]` for each sample whose value is
/// of the other sign than the last non-zero value before it (a sample of exactly 0, or not finite, has no
/// sign: it neither makes nor ends a flip). A body-frame ω component along the intermediate axis changes sign at each
/// flip of the tennis racket.
///
/// # Errors
/// [`crate::AnimError::LengthMismatch`] when the two slices differ in length.
pub fn sign_changes(times: &[f64], values: &[f64]) -> Result<Vec<f64>, crate::AnimError> {
    if times.len() != values.len() {
        return Err(crate::AnimError::LengthMismatch { name: "values", expected: times.len(), actual: values.len() });
    }
    let mut out = Vec::new();
    let mut last: Option<bool> = None;
    for (&t, &v) in times.iter().zip(values) {
        if v == 0.0 || !v.is_finite() {
            continue;
        }
        let negative = v < 0.0;
        if last.is_some_and(|l| l != negative) {
            out.push(t);
        }
        last = Some(negative);
    }
    Ok(out)
}

/// The mean interval between successive `times` (the first to the last over their count less one), or
/// `None` for fewer than two.
#[must_use]
pub fn mean_interval(times: &[f64]) -> Option<f64> {
    match times {
        [first, .., last] => Some((last - first) / (times.len() - 1) as f64),
        _ => None,
    }
}
