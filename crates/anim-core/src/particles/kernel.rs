//! The particle update: one fixed step of every live particle, on struct-of-arrays `f32` storage. The
//! portable loop is the reference; in wasm with `simd128` four particles go through the same operations in
//! the same order (no fused multiply–add in either), so both give the same numbers bit for bit (the
//! particle tests run in both builds and compare runs).

use super::MAX_COORDINATE;
use glam::Vec3;

/// The most attractors a system has (an unused one has strength 0).
pub const MAX_ATTRACTORS: usize = 2;

/// `1 / 2π`, for the sine's range reduction.
const INV_TAU: f32 = 0.159_154_94;
/// Radians of swirl phase per 1/s of inverse lifetime: each particle sees the swirls shifted by its own
/// (random) inverse lifetime times this, so particles born at one place spread apart instead of following
/// one streamline (a 3–5 s lifetime spreads the phases over 5 rad). Still a divergence-free field for each.
const PHASE_SPREAD: f32 = 37.0;
/// `1.5 · 2²³`: `(x + ROUND) − ROUND` is `x` rounded to the nearest integer, ties to even, for
/// `|x| < 2²²` (the sum's last bit is the units' place), with additions alone — which vectorise on every
/// target (SSE2 has no rounding instruction). Beyond it the remainder is clamped to ±½ turn (a phase of
/// 10⁶ turns and more is noise anyway).
const ROUND: f32 = 12_582_912.0;
/// `π / 2`: `cos x = sin(x + π/2)`.
const HALF_PI: f32 = core::f32::consts::FRAC_PI_2;

/// Everything one step applies to every particle (the emitter's forces with the time-dependent parts —
/// the gusting wind, the advected swirls — already evaluated for this step).
#[derive(Clone, Copy, Debug)]
pub(crate) struct StepForces {
    pub dt: f32,
    pub gravity: Vec3,
    /// Buoyancy at birth (m/s² along +y); it fades linearly to 0 at the end of a particle's life.
    pub buoyancy: f32,
    /// The rate (1/s) at which a particle's velocity relaxes to the air's.
    pub drag: f32,
    /// The air's mean velocity this step (the wind with its gust).
    pub air: Vec3,
    /// Amplitude of the swirling air (m/s) and its wave number (1/m).
    pub turbulence: f32,
    pub wave: f32,
    /// The swirls' phase offset, `−k · wind · t` (they drift with the wind).
    pub shift: Vec3,
    /// Attractors: positions, strengths (m³/s²; negative repels), squared softening lengths (m²).
    pub attractor: [Vec3; MAX_ATTRACTORS],
    pub strength: [f32; MAX_ATTRACTORS],
    pub soft2: [f32; MAX_ATTRACTORS],
    /// How many of them are in use (the first ones): a system without attractors pays nothing for them.
    pub attractors: usize,
    /// The ground's height (−∞ for none), restitution and the tangential speed kept at a bounce.
    pub ground: f32,
    pub restitution: f32,
    pub keep: f32,
}

/// The particles' arrays, each of the live count.
pub(crate) struct Lanes<'a> {
    pub x: &'a mut [f32],
    pub y: &'a mut [f32],
    pub z: &'a mut [f32],
    pub vx: &'a mut [f32],
    pub vy: &'a mut [f32],
    pub vz: &'a mut [f32],
    pub age: &'a mut [f32],
    pub inv_life: &'a [f32],
}

impl Lanes<'_> {
    /// The particle count, after checking every array has it (which also lets the compiler drop the
    /// loop's bounds checks, and so vectorise it natively).
    fn same_length(&self) -> usize {
        let n = self.x.len();
        assert!(
            [
                self.y.len(),
                self.z.len(),
                self.vx.len(),
                self.vy.len(),
                self.vz.len(),
                self.age.len(),
                self.inv_life.len()
            ]
            .iter()
            .all(|&k| k == n)
        );
        n
    }
}

/// `sin x` to about 1e-3 with multiplications and additions (what vectorises): `x` reduced to `r ∈ [−½, ½]`
/// turns, a parabola through sin's zeros and peak, refined once (the classic
/// `0.225 (y|y| − y) + y`). Good for the swirling air; never used where a student reads a number.
#[inline(always)]
pub(crate) fn sin_approx(x: f32) -> f32 {
    let turns = x * INV_TAU;
    let r = (turns - ((turns + ROUND) - ROUND)).clamp(-0.5, 0.5);
    let y = 16.0 * r * (0.5 - r.abs());
    0.225 * (y * y.abs() - y) + y
}

/// One particle, the reference form: forces, semi-implicit Euler, the ground, the age.
#[inline(always)]
fn one(f: &StepForces, l: &mut Lanes<'_>, i: usize) {
    let (px, py, pz) = (l.x[i], l.y[i], l.z[i]);
    let (mut vx, mut vy, mut vz) = (l.vx[i], l.vy[i], l.vz[i]);
    let fresh = 1.0 - l.age[i] * l.inv_life[i];
    // The air: the wind plus an Arnold–Beltrami–Childress flow (divergence-free swirls) carried by it.
    let phase = l.inv_life[i] * PHASE_SPREAD;
    let (sx, sy, sz) =
        (f.wave * px + f.shift.x + phase, f.wave * py + f.shift.y + phase, f.wave * pz + f.shift.z + phase);
    let ux = f.air.x + f.turbulence * (sin_approx(sz) + sin_approx(sy + HALF_PI));
    let uy = f.air.y + f.turbulence * (sin_approx(sx) + sin_approx(sz + HALF_PI));
    let uz = f.air.z + f.turbulence * (sin_approx(sy) + sin_approx(sx + HALF_PI));
    let mut ax = f.gravity.x + f.drag * (ux - vx);
    let mut ay = f.gravity.y + f.buoyancy * fresh + f.drag * (uy - vy);
    let mut az = f.gravity.z + f.drag * (uz - vz);
    for k in 0..f.attractors {
        let (dx, dy, dz) = (f.attractor[k].x - px, f.attractor[k].y - py, f.attractor[k].z - pz);
        let d2 = dx * dx + dy * dy + dz * dz + f.soft2[k];
        let s = f.strength[k] / (d2 * d2.sqrt());
        ax += s * dx;
        ay += s * dy;
        az += s * dz;
    }
    vx += ax * f.dt;
    vy += ay * f.dt;
    vz += az * f.dt;
    let (nx, mut ny, nz) = (px + vx * f.dt, py + vy * f.dt, pz + vz * f.dt);
    // Below the ground: put back on it; a falling particle bounces (restitution) and loses tangential speed.
    if ny < f.ground {
        ny = f.ground;
        if vy < 0.0 {
            vy *= -f.restitution;
        }
        vx *= f.keep;
        vz *= f.keep;
    }
    l.x[i] = nx;
    l.y[i] = ny;
    l.z[i] = nz;
    l.vx[i] = vx;
    l.vy[i] = vy;
    l.vz[i] = vz;
    l.age[i] += f.dt;
}

/// Whether a particle goes (past its life, or not `inside`), and whether it is inside: every coordinate
/// within ±[`MAX_COORDINATE`], every speed finite (NaN fails both). Non-short-circuit, to vectorise.
#[allow(clippy::too_many_arguments)] // one particle's eight numbers
#[inline(always)]
pub(crate) fn gone(x: f32, y: f32, z: f32, vx: f32, vy: f32, vz: f32, age: f32, inv_life: f32) -> (bool, bool) {
    let m = MAX_COORDINATE;
    // `|v| ≤ f32::MAX` is false for ±∞ and NaN: finiteness by comparison.
    let inside = (x.abs() <= m)
        & (y.abs() <= m)
        & (z.abs() <= m)
        & (vx.abs() <= f32::MAX)
        & (vy.abs() <= f32::MAX)
        & (vz.abs() <= f32::MAX);
    (!inside | (age * inv_life >= 1.0), inside)
}

/// How many particles of `l` are due to go ([`gone`]): a pass without branches, before the removal's.
pub(crate) fn count_gone(l: &Lanes<'_>) -> usize {
    let n = l.same_length();
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    let (start, mut due) = simd::count_gone(l);
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    let (start, mut due) = (0, 0);
    for i in start..n {
        due += usize::from(gone(l.x[i], l.y[i], l.z[i], l.vx[i], l.vy[i], l.vz[i], l.age[i], l.inv_life[i]).0);
    }
    due
}

/// Advances every particle of `l` by one step of `f`.
pub(crate) fn step(f: &StepForces, l: &mut Lanes<'_>) {
    let n = l.same_length();
    #[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
    let start = simd::step(f, l);
    #[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
    let start = 0;
    for i in start..n {
        one(f, l, i);
    }
}

/// [`step`] without the vectorised part (the reference it is tested against).
pub(crate) fn step_portable(f: &StepForces, l: &mut Lanes<'_>) {
    for i in 0..l.same_length() {
        one(f, l, i);
    }
}

/// The same step, four particles at a time in `simd128`.
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    use super::{HALF_PI, INV_TAU, Lanes, MAX_COORDINATE, PHASE_SPREAD, ROUND, StepForces};
    use crate::batch::simd::{load, store};
    use core::arch::wasm32::*;

    #[inline(always)]
    fn sin4(x: v128) -> v128 {
        let turns = f32x4_mul(x, f32x4_splat(INV_TAU));
        let round = f32x4_sub(f32x4_add(turns, f32x4_splat(ROUND)), f32x4_splat(ROUND));
        let r = f32x4_pmin(f32x4_pmax(f32x4_sub(turns, round), f32x4_splat(-0.5)), f32x4_splat(0.5));
        let y = f32x4_mul(f32x4_mul(f32x4_splat(16.0), r), f32x4_sub(f32x4_splat(0.5), f32x4_abs(r)));
        f32x4_add(f32x4_mul(f32x4_splat(0.225), f32x4_sub(f32x4_mul(y, f32x4_abs(y)), y)), y)
    }

    /// [`super::count_gone`] on groups of four: where the scalar loop takes over, and the count so far.
    pub(super) fn count_gone(l: &Lanes<'_>) -> (usize, usize) {
        let n = l.x.len() / 4 * 4;
        let (m, big) = (f32x4_splat(MAX_COORDINATE), f32x4_splat(f32::MAX));
        let mut count = i32x4_splat(0);
        let mut at = 0;
        while at < n {
            let within = |v: v128, limit: v128| f32x4_le(f32x4_abs(v), limit);
            let inside = v128_and(
                v128_and(v128_and(within(load(l.x, at), m), within(load(l.y, at), m)), within(load(l.z, at), m)),
                v128_and(
                    v128_and(within(load(l.vx, at), big), within(load(l.vy, at), big)),
                    within(load(l.vz, at), big),
                ),
            );
            let old = f32x4_ge(f32x4_mul(load(l.age, at), load(l.inv_life, at)), f32x4_splat(1.0));
            // A lane's mask is −1 where it goes: subtracting counts it.
            count = i32x4_sub(count, v128_or(v128_not(inside), old));
            at += 4;
        }
        let c = [
            i32x4_extract_lane::<0>(count),
            i32x4_extract_lane::<1>(count),
            i32x4_extract_lane::<2>(count),
            i32x4_extract_lane::<3>(count),
        ];
        (n, c.iter().map(|&k| k as usize).sum())
    }

    /// Steps the particles in groups of four; returns where the scalar loop takes over.
    pub(super) fn step(f: &StepForces, l: &mut Lanes<'_>) -> usize {
        let n = l.x.len() / 4 * 4;
        let s = f32x4_splat;
        let (dt, drag, turb, wave) = (s(f.dt), s(f.drag), s(f.turbulence), s(f.wave));
        let half_pi = s(HALF_PI);
        let mut at = 0;
        while at < n {
            let (px, py, pz) = (load(l.x, at), load(l.y, at), load(l.z, at));
            let (mut vx, mut vy, mut vz) = (load(l.vx, at), load(l.vy, at), load(l.vz, at));
            let age = load(l.age, at);
            let inv_life = load(l.inv_life, at);
            let fresh = f32x4_sub(s(1.0), f32x4_mul(age, inv_life));
            let phase = f32x4_mul(inv_life, s(PHASE_SPREAD));
            let sx = f32x4_add(f32x4_add(f32x4_mul(wave, px), s(f.shift.x)), phase);
            let sy = f32x4_add(f32x4_add(f32x4_mul(wave, py), s(f.shift.y)), phase);
            let sz = f32x4_add(f32x4_add(f32x4_mul(wave, pz), s(f.shift.z)), phase);
            let ux = f32x4_add(s(f.air.x), f32x4_mul(turb, f32x4_add(sin4(sz), sin4(f32x4_add(sy, half_pi)))));
            let uy = f32x4_add(s(f.air.y), f32x4_mul(turb, f32x4_add(sin4(sx), sin4(f32x4_add(sz, half_pi)))));
            let uz = f32x4_add(s(f.air.z), f32x4_mul(turb, f32x4_add(sin4(sy), sin4(f32x4_add(sx, half_pi)))));
            let mut ax = f32x4_add(s(f.gravity.x), f32x4_mul(drag, f32x4_sub(ux, vx)));
            let mut ay = f32x4_add(
                f32x4_add(s(f.gravity.y), f32x4_mul(s(f.buoyancy), fresh)),
                f32x4_mul(drag, f32x4_sub(uy, vy)),
            );
            let mut az = f32x4_add(s(f.gravity.z), f32x4_mul(drag, f32x4_sub(uz, vz)));
            for k in 0..f.attractors {
                let dx = f32x4_sub(s(f.attractor[k].x), px);
                let dy = f32x4_sub(s(f.attractor[k].y), py);
                let dz = f32x4_sub(s(f.attractor[k].z), pz);
                let d2 = f32x4_add(
                    f32x4_add(f32x4_add(f32x4_mul(dx, dx), f32x4_mul(dy, dy)), f32x4_mul(dz, dz)),
                    s(f.soft2[k]),
                );
                let g = f32x4_div(s(f.strength[k]), f32x4_mul(d2, f32x4_sqrt(d2)));
                ax = f32x4_add(ax, f32x4_mul(g, dx));
                ay = f32x4_add(ay, f32x4_mul(g, dy));
                az = f32x4_add(az, f32x4_mul(g, dz));
            }
            vx = f32x4_add(vx, f32x4_mul(ax, dt));
            vy = f32x4_add(vy, f32x4_mul(ay, dt));
            vz = f32x4_add(vz, f32x4_mul(az, dt));
            let nx = f32x4_add(px, f32x4_mul(vx, dt));
            let mut ny = f32x4_add(py, f32x4_mul(vy, dt));
            let nz = f32x4_add(pz, f32x4_mul(vz, dt));
            let below = f32x4_lt(ny, s(f.ground));
            ny = v128_bitselect(s(f.ground), ny, below);
            let falling = v128_and(below, f32x4_lt(vy, s(0.0)));
            vy = v128_bitselect(f32x4_mul(s(-f.restitution), vy), vy, falling);
            vx = v128_bitselect(f32x4_mul(vx, s(f.keep)), vx, below);
            vz = v128_bitselect(f32x4_mul(vz, s(f.keep)), vz, below);
            store(l.x, at, nx);
            store(l.y, at, ny);
            store(l.z, at, nz);
            store(l.vx, at, vx);
            store(l.vy, at, vy);
            store(l.vz, at, vz);
            store(l.age, at, f32x4_add(age, dt));
            at += 4;
        }
        n
    }
}
