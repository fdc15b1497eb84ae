//! `f32` batch versions of the hot paths, over flat slices, for what the GPU draws.
//!
//! Layout: a quaternion is 4 consecutive floats `w, x, y, z`; a 3×3 matrix 9 floats row-major. Each
//! function processes `n` items, checks that every slice has the length `n` implies, and writes `out`.
//! Loops are written over plain arrays so that LLVM vectorises them (wasm `simd128` when the build
//! enables it, SSE/AVX natively); no trigonometric function is called.

use crate::AnimError;

fn check(name: &'static str, slice_len: usize, expected: usize) -> Result<(), AnimError> {
    if slice_len == expected { Ok(()) } else { Err(AnimError::LengthMismatch { name, expected, actual: slice_len }) }
}

/// Terms of Eberly's series for the slerp weights ("A Fast and Accurate Algorithm for Computing SLERP",
/// D. Eberly, 2011): `sin(tθ)/sin θ = t·(1 + b₁(1 + b₂(1 + …)))` with `bᵢ = (uᵢt² − vᵢ)(cos θ − 1)`,
/// `uᵢ = 1/(i(2i+1))`, `vᵢ = i/(2i+1)`, the last pair scaled by [`SERIES_MU`] to absorb the truncated tail.
///
/// Sixteen terms: measured over θ ∈ [0°, 90°] and t ∈ [0, 1] (the range after the shortest-arc flip) the
/// weights' error is 3.1·10⁻⁸ in exact arithmetic, below half an `f32` ulp of 1; with eight terms it
/// would be 2·10⁻⁵, visible in the sixth digit.
pub const SERIES_TERMS: usize = 16;

/// The scale of the last term, fitted for [`SERIES_TERMS`] = 16 (Eberly's 1.853 is for 8 terms).
pub const SERIES_MU: f64 = 1.918;

const fn series() -> ([f32; SERIES_TERMS], [f32; SERIES_TERMS]) {
    let mut u = [0.0f32; SERIES_TERMS];
    let mut v = [0.0f32; SERIES_TERMS];
    let mut i = 0;
    while i < SERIES_TERMS {
        let k = (i + 1) as f64;
        let scale = if i + 1 == SERIES_TERMS { SERIES_MU } else { 1.0 };
        u[i] = (scale / (k * (2.0 * k + 1.0))) as f32;
        v[i] = (scale * k / (2.0 * k + 1.0)) as f32;
        i += 1;
    }
    (u, v)
}

const U: [f32; SERIES_TERMS] = series().0;
const V: [f32; SERIES_TERMS] = series().1;

/// The slerp weights `sin((1−t)θ)/sin θ` and `sin(tθ)/sin θ` for `cos θ = x ∈ [0, 1]`, without any
/// trigonometric call (see [`SERIES_TERMS`] for the accuracy).
#[inline(always)]
fn slerp_weights(x: f32, t: f32) -> (f32, f32) {
    let xm1 = x - 1.0;
    let d = 1.0 - t;
    let (tt, dd) = (t * t, d * d);
    let mut ct = 1.0f32;
    let mut cd = 1.0f32;
    let mut i = SERIES_TERMS;
    while i > 0 {
        i -= 1;
        ct = 1.0 + (U[i] * tt - V[i]) * xm1 * ct;
        cd = 1.0 + (U[i] * dd - V[i]) * xm1 * cd;
    }
    (d * cd, t * ct)
}

#[inline(always)]
fn slerp_one(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) {
    let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    // The q/−q flip for the shortest arc, as a sign on b's weight (branch-free).
    let sign = if dot < 0.0 { -1.0 } else { 1.0 };
    let (wa, wb) = slerp_weights((dot * sign).min(1.0), t);
    let wb = wb * sign;
    for k in 0..4 {
        out[k] = wa * a[k] + wb * b[k];
    }
}

/// Quaternions per block of [`slerp_block`]: sixteen, four 128-bit vectors of four (wasm `simd128`, SSE)
/// or two of eight (AVX). With one quaternion at a time the series of [`slerp_weights`] is a chain of dependent
/// scalar operations; independent chains side by side in lane arrays are what vectorises, and more than one
/// vector's worth hides each step's latency.
const BLOCK: usize = 16;

/// [`slerp_one`] on [`BLOCK`] quaternions at once (`a`, `b`, `out`: 4·BLOCK floats; `t`: one per quaternion). The
/// same arithmetic in the same order per lane, so the results equal [`slerp_one`]'s bit for bit.
///
/// Portable form, for native builds (optimised for speed, where LLVM vectorises it). The wasm build is
/// optimised for size (`opt-level = "z"`), which turns LLVM's vectorisers off, so there [`simd`] writes the
/// same block with `simd128` instructions.
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
#[inline(always)]
fn slerp_block(a: &[f32], b: &[f32], t: [f32; BLOCK], out: &mut [f32]) {
    let mut x = [0.0f32; BLOCK];
    let mut sign = [0.0f32; BLOCK];
    for l in 0..BLOCK {
        let (a, b) = (&a[4 * l..4 * l + 4], &b[4 * l..4 * l + 4]);
        let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        sign[l] = if dot < 0.0 { -1.0 } else { 1.0 };
        x[l] = (dot * sign[l]).min(1.0);
    }
    let mut ct = [1.0f32; BLOCK];
    let mut cd = [1.0f32; BLOCK];
    let mut tt = [0.0f32; BLOCK];
    let mut dd = [0.0f32; BLOCK];
    let mut d = [0.0f32; BLOCK];
    for l in 0..BLOCK {
        d[l] = 1.0 - t[l];
        tt[l] = t[l] * t[l];
        dd[l] = d[l] * d[l];
    }
    let mut i = SERIES_TERMS;
    while i > 0 {
        i -= 1;
        for l in 0..BLOCK {
            let xm1 = x[l] - 1.0;
            ct[l] = 1.0 + (U[i] * tt[l] - V[i]) * xm1 * ct[l];
            cd[l] = 1.0 + (U[i] * dd[l] - V[i]) * xm1 * cd[l];
        }
    }
    for l in 0..BLOCK {
        let (wa, wb) = (d[l] * cd[l], t[l] * ct[l] * sign[l]);
        for k in 0..4 {
            out[4 * l + k] = wa * a[4 * l + k] + wb * b[4 * l + k];
        }
    }
}

/// The wasm `simd128` form of the slerp block and the finiteness scan (see `batch/simd.rs`).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
pub(crate) mod simd;
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use simd::{all_finite, slerp_block};

/// The index of the first float in `d` that is NaN or infinite, if any. The common case (all finite) is
/// one pass of lane-wise sums of `x·0`, which vectorise (`x·0` is ±0 for a finite `x` and NaN otherwise);
/// only a failing input is searched again for the index.
#[must_use]
pub fn first_non_finite(d: &[f32]) -> Option<usize> {
    if all_finite(d, 1.0) { None } else { d.iter().position(|x| !x.is_finite()) }
}

/// The largest component magnitude the quaternion batches accept: `f32::MAX / 2⁶⁸ ≈ 1.15·10¹⁸` (about
/// 2⁶⁰). Products of two such components, and sums of four products (a Hamilton product, a dot), stay
/// below `f32::MAX` (4·2¹²⁰ = 2¹²² < 2¹²⁸), so no finite input overflows a kernel.
pub const MAX_COMPONENT: f32 = f32::MAX / RANGE_SCALE;

/// `2⁶⁸`: `x·2⁶⁸` overflows to ±∞ exactly when `|x| > MAX_COMPONENT`, which lets one vectorised pass
/// check finiteness and range together.
const RANGE_SCALE: f32 = 295_147_905_179_352_825_856.0;

/// The index of the first float in `d` that is NaN, infinite or beyond ±[`MAX_COMPONENT`], if any: the
/// same single pass as [`first_non_finite`], on `x·2⁶⁸`.
#[must_use]
pub fn first_out_of_range(d: &[f32]) -> Option<usize> {
    if all_finite(d, RANGE_SCALE) { None } else { d.iter().position(|x| x.is_nan() || x.abs() > MAX_COMPONENT) }
}

/// Whether `x·scale` is finite for every float `x` of `d`: lane-wise sums of `x·scale·0` (±0 when finite,
/// NaN for NaN and ±∞), portable form (vectorised natively).
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
fn all_finite(d: &[f32], scale: f32) -> bool {
    const LANES: usize = 16;
    let mut acc = [0.0f32; LANES];
    let mut chunks = d.chunks_exact(LANES);
    for c in &mut chunks {
        for l in 0..LANES {
            acc[l] += c[l] * scale * 0.0;
        }
    }
    chunks.remainder().iter().all(|x| (x * scale).is_finite()) && acc.iter().all(|&s| s == 0.0)
}

/// The loop of [`slerp`] and [`slerp_each`]: blocks of four, then the rest one by one.
fn slerp_loop(a: &[f32], b: &[f32], t: impl Fn(usize) -> f32, out: &mut [f32]) {
    let blocks = a.len() / (4 * BLOCK);
    let split = blocks * 4 * BLOCK;
    let (oh, ot) = out.split_at_mut(split);
    for (j, ((a, b), o)) in a[..split]
        .chunks_exact(4 * BLOCK)
        .zip(b[..split].chunks_exact(4 * BLOCK))
        .zip(oh.chunks_exact_mut(4 * BLOCK))
        .enumerate()
    {
        let i = j * BLOCK;
        slerp_block(a, b, core::array::from_fn(|k| t(i + k)), o);
    }
    for (j, ((a, b), o)) in
        a[split..].chunks_exact(4).zip(b[split..].chunks_exact(4)).zip(ot.chunks_exact_mut(4)).enumerate()
    {
        slerp_one(a, b, t(blocks * BLOCK + j), o);
    }
}

/// `n` slerps by the shortest arc, one `t` for all: `out[i] = slerp_shortest(a[i], b[i], t)`.
/// Inputs should be unit quaternions; results are unit to about 10⁻⁶.
///
/// # Errors
/// [`AnimError::LengthMismatch`] unless `a`, `b`, `out` have the same length, a multiple of 4.
pub fn slerp(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> Result<(), AnimError> {
    let n4 = a.len() - a.len() % 4;
    check("a", a.len(), n4)?;
    check("b", b.len(), n4)?;
    check("out", out.len(), n4)?;
    slerp_loop(a, b, |_| t, out);
    Ok(())
}

/// `n` slerps by the shortest arc with one `t` each: `out[i] = slerp_shortest(a[i], b[i], t[i])`.
///
/// # Errors
/// [`AnimError::LengthMismatch`] unless `a`, `b`, `out` have `4n` floats and `t` has `n`.
pub fn slerp_each(a: &[f32], b: &[f32], t: &[f32], out: &mut [f32]) -> Result<(), AnimError> {
    let n = t.len();
    check("a", a.len(), 4 * n)?;
    check("b", b.len(), 4 * n)?;
    check("out", out.len(), 4 * n)?;
    slerp_loop(a, b, |i| t[i], out);
    Ok(())
}

/// `n` normalised lerps by the shortest arc (the chord with b flipped when `a·b < 0`, then normalised).
///
/// # Errors
/// [`AnimError::LengthMismatch`] unless `a`, `b`, `out` have the same length, a multiple of 4.
pub fn nlerp(a: &[f32], b: &[f32], t: f32, out: &mut [f32]) -> Result<(), AnimError> {
    let n4 = a.len() - a.len() % 4;
    check("a", a.len(), n4)?;
    check("b", b.len(), n4)?;
    check("out", out.len(), n4)?;
    for ((a, b), o) in a.chunks_exact(4).zip(b.chunks_exact(4)).zip(out.chunks_exact_mut(4)) {
        let dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
        let wb = if dot < 0.0 { -t } else { t };
        let wa = 1.0 - t;
        let mut c = [0.0f32; 4];
        for k in 0..4 {
            c[k] = wa * a[k] + wb * b[k];
        }
        let len2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3];
        // A zero chord (antipodal at t = 1/2 cannot happen after the flip; zero inputs can) stays zero.
        let inv = if len2 > 0.0 { 1.0 / len2.sqrt() } else { 0.0 };
        for k in 0..4 {
            o[k] = c[k] * inv;
        }
    }
    Ok(())
}

/// `n` Hamilton products `out[i] = a[i]·b[i]`.
///
/// # Errors
/// [`AnimError::LengthMismatch`] unless `a`, `b`, `out` have the same length, a multiple of 4.
pub fn mul(a: &[f32], b: &[f32], out: &mut [f32]) -> Result<(), AnimError> {
    let n4 = a.len() - a.len() % 4;
    check("a", a.len(), n4)?;
    check("b", b.len(), n4)?;
    check("out", out.len(), n4)?;
    for ((a, b), o) in a.chunks_exact(4).zip(b.chunks_exact(4)).zip(out.chunks_exact_mut(4)) {
        let (a0, a1, a2, a3) = (a[0], a[1], a[2], a[3]);
        let (b0, b1, b2, b3) = (b[0], b[1], b[2], b[3]);
        o[0] = a0 * b0 - a1 * b1 - a2 * b2 - a3 * b3;
        o[1] = a0 * b1 + a1 * b0 + a2 * b3 - a3 * b2;
        o[2] = a0 * b2 - a1 * b3 + a2 * b0 + a3 * b1;
        o[3] = a0 * b3 + a1 * b2 - a2 * b1 + a3 * b0;
    }
    Ok(())
}

/// `n` rotation matrices (9 floats each, row-major) of unit quaternions, by slide 17's formula.
/// The quaternions are not normalised (that would cost a square root each); give unit ones.
///
/// # Errors
/// [`AnimError::LengthMismatch`] unless `q` has `4n` floats and `out` `9n`.
pub fn quat_to_mat3(q: &[f32], out: &mut [f32]) -> Result<(), AnimError> {
    let n = q.len() / 4;
    check("q", q.len(), 4 * n)?;
    check("out", out.len(), 9 * n)?;
    for (q, m) in q.chunks_exact(4).zip(out.chunks_exact_mut(9)) {
        let (w, x, y, z) = (q[0], q[1], q[2], q[3]);
        let (xx, yy, zz) = (x * x, y * y, z * z);
        let (xy, xz, yz, wx, wy, wz) = (x * y, x * z, y * z, w * x, w * y, w * z);
        m[0] = 1.0 - 2.0 * (yy + zz);
        m[1] = 2.0 * (xy - wz);
        m[2] = 2.0 * (xz + wy);
        m[3] = 2.0 * (xy + wz);
        m[4] = 1.0 - 2.0 * (xx + zz);
        m[5] = 2.0 * (yz - wx);
        m[6] = 2.0 * (xz - wy);
        m[7] = 2.0 * (yz + wx);
        m[8] = 1.0 - 2.0 * (xx + yy);
    }
    Ok(())
}
