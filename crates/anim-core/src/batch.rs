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

/// [`slerp_block`] in wasm `simd128`: one quaternion's four numbers per vector for the products and the
/// result, one lane per quaternion (after a transpose) for the dot product and the series. No fused
/// multiply–add (wasm has none in `simd128`), the operations in [`slerp_one`]'s order, so every lane's
/// result is bit for bit the scalar one's (checked by the batch tests, which also run in wasm).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod simd {
    use super::{BLOCK, SERIES_TERMS, U, V};
    use core::arch::wasm32::*;

    #[inline(always)]
    fn load(s: &[f32], at: usize) -> v128 {
        assert!(at + 4 <= s.len());
        // SAFETY: four floats from `at` are in bounds (checked above); v128_load has no alignment requirement.
        unsafe { v128_load(s.as_ptr().add(at).cast()) }
    }

    #[inline(always)]
    fn store(s: &mut [f32], at: usize, v: v128) {
        assert!(at + 4 <= s.len());
        // SAFETY: as in `load`, for writing.
        unsafe { v128_store(s.as_mut_ptr().add(at).cast(), v) }
    }

    /// Lane `k` of `v` in all four lanes.
    #[inline(always)]
    fn lane<const K: usize>(v: v128) -> v128 {
        i32x4_shuffle::<K, K, K, K>(v, v)
    }

    /// Four quaternions of a block, lane per quaternion: what the series needs, and the inputs for the mix.
    struct Four {
        a: [v128; 4],
        b: [v128; 4],
        sign: v128,
        t: v128,
        d: v128,
        tt: v128,
        dd: v128,
        xm1: v128,
    }

    #[inline(always)]
    fn four(a: &[f32], b: &[f32], at: usize, t: [f32; 4]) -> Four {
        let a = [load(a, at), load(a, at + 4), load(a, at + 8), load(a, at + 12)];
        let b = [load(b, at), load(b, at + 4), load(b, at + 8), load(b, at + 12)];
        // Products w·w, x·x, y·y, z·z per quaternion, transposed so each row holds one component of all four.
        let p = [f32x4_mul(a[0], b[0]), f32x4_mul(a[1], b[1]), f32x4_mul(a[2], b[2]), f32x4_mul(a[3], b[3])];
        let (t0, t1) = (i32x4_shuffle::<0, 4, 1, 5>(p[0], p[1]), i32x4_shuffle::<0, 4, 1, 5>(p[2], p[3]));
        let (t2, t3) = (i32x4_shuffle::<2, 6, 3, 7>(p[0], p[1]), i32x4_shuffle::<2, 6, 3, 7>(p[2], p[3]));
        let (pw, px) = (i32x4_shuffle::<0, 1, 4, 5>(t0, t1), i32x4_shuffle::<2, 3, 6, 7>(t0, t1));
        let (py, pz) = (i32x4_shuffle::<0, 1, 4, 5>(t2, t3), i32x4_shuffle::<2, 3, 6, 7>(t2, t3));
        let dot = f32x4_add(f32x4_add(f32x4_add(pw, px), py), pz);
        let one = f32x4_splat(1.0);
        let sign = v128_bitselect(f32x4_splat(-1.0), one, f32x4_lt(dot, f32x4_splat(0.0)));
        let x = f32x4_min(f32x4_mul(dot, sign), one);
        let t = f32x4(t[0], t[1], t[2], t[3]);
        let d = f32x4_sub(one, t);
        Four { a, b, sign, t, d, tt: f32x4_mul(t, t), dd: f32x4_mul(d, d), xm1: f32x4_sub(x, one) }
    }

    #[inline(always)]
    fn mix(f: &Four, ct: v128, cd: v128, out: &mut [f32], at: usize) {
        let wa = f32x4_mul(f.d, cd);
        let wb = f32x4_mul(f32x4_mul(f.t, ct), f.sign);
        let m = |wa: v128, a: v128, wb: v128, b: v128| f32x4_add(f32x4_mul(wa, a), f32x4_mul(wb, b));
        store(out, at, m(lane::<0>(wa), f.a[0], lane::<0>(wb), f.b[0]));
        store(out, at + 4, m(lane::<1>(wa), f.a[1], lane::<1>(wb), f.b[1]));
        store(out, at + 8, m(lane::<2>(wa), f.a[2], lane::<2>(wb), f.b[2]));
        store(out, at + 12, m(lane::<3>(wa), f.a[3], lane::<3>(wb), f.b[3]));
    }

    /// Sixteen quaternions as four groups of four whose series run interleaved: each series step depends
    /// on the one before, so one group alone waits on the latency of every step (measured in V8 for 1M
    /// slerps: one group 23.5 ns each, two 16.2, four 12.7). Written out, not as arrays of groups: the
    /// size-optimised build keeps such arrays in memory (four groups as an array: 17.7 ns).
    #[inline(always)]
    pub(super) fn slerp_block(a: &[f32], b: &[f32], t: [f32; BLOCK], out: &mut [f32]) {
        let f = four(a, b, 0, [t[0], t[1], t[2], t[3]]);
        let g = four(a, b, 16, [t[4], t[5], t[6], t[7]]);
        let h = four(a, b, 32, [t[8], t[9], t[10], t[11]]);
        let k = four(a, b, 48, [t[12], t[13], t[14], t[15]]);
        let one = f32x4_splat(1.0);
        let (mut fct, mut fcd, mut gct, mut gcd) = (one, one, one, one);
        let (mut hct, mut hcd, mut kct, mut kcd) = (one, one, one, one);
        let step = |c: v128, x: v128, xm1: v128, u: v128, v: v128| {
            f32x4_add(one, f32x4_mul(f32x4_mul(f32x4_sub(f32x4_mul(u, x), v), xm1), c))
        };
        let mut i = SERIES_TERMS;
        while i > 0 {
            i -= 1;
            let (u, v) = (f32x4_splat(U[i]), f32x4_splat(V[i]));
            fct = step(fct, f.tt, f.xm1, u, v);
            fcd = step(fcd, f.dd, f.xm1, u, v);
            gct = step(gct, g.tt, g.xm1, u, v);
            gcd = step(gcd, g.dd, g.xm1, u, v);
            hct = step(hct, h.tt, h.xm1, u, v);
            hcd = step(hcd, h.dd, h.xm1, u, v);
            kct = step(kct, k.tt, k.xm1, u, v);
            kcd = step(kcd, k.dd, k.xm1, u, v);
        }
        mix(&f, fct, fcd, out, 0);
        mix(&g, gct, gcd, out, 16);
        mix(&h, hct, hcd, out, 32);
        mix(&k, kct, kcd, out, 48);
    }
}
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
use simd::slerp_block;

/// The index of the first float in `d` that is NaN or infinite, if any. The common case (all finite) is
/// one pass of lane-wise sums of `x·0`, which vectorise (`x·0` is ±0 for a finite `x` and NaN otherwise);
/// only a failing input is searched again for the index.
#[must_use]
pub fn first_non_finite(d: &[f32]) -> Option<usize> {
    if all_finite(d) { None } else { d.iter().position(|x| !x.is_finite()) }
}

/// Whether every float of `d` is finite: lane-wise sums of `x·0` (±0 for a finite `x`, NaN for NaN and
/// ±∞), portable form (vectorised natively).
#[cfg(not(all(target_arch = "wasm32", target_feature = "simd128")))]
fn all_finite(d: &[f32]) -> bool {
    const LANES: usize = 16;
    let mut acc = [0.0f32; LANES];
    let mut chunks = d.chunks_exact(LANES);
    for c in &mut chunks {
        for l in 0..LANES {
            acc[l] += c[l] * 0.0;
        }
    }
    chunks.remainder().iter().all(|x| x.is_finite()) && acc.iter().all(|&s| s == 0.0)
}

/// [`all_finite`] in wasm `simd128` (the size-optimised build does not vectorise the portable form).
#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
fn all_finite(d: &[f32]) -> bool {
    use core::arch::wasm32::*;
    let zero = f32x4_splat(0.0);
    let mut acc = zero;
    let mut chunks = d.chunks_exact(4);
    for c in &mut chunks {
        // SAFETY: `c` is four floats; v128_load has no alignment requirement.
        let v = unsafe { v128_load(c.as_ptr().cast()) };
        acc = f32x4_add(acc, f32x4_mul(v, zero));
    }
    chunks.remainder().iter().all(|x| x.is_finite()) && i32x4_all_true(f32x4_eq(acc, zero))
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
