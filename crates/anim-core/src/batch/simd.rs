//! The slerp block ([`super::BLOCK`] quaternions) and the finiteness scan in wasm `simd128`. The block: one quaternion's four numbers per vector for the products and the
//! result, one lane per quaternion (after a transpose) for the dot product and the series. No fused
//! multiply–add (wasm has none in `simd128`), the operations in `slerp_one`'s order, so every lane's
//! result is bit for bit the scalar one's (checked by the batch tests, which also run in wasm).

use super::{BLOCK, SERIES_TERMS, U, V};
use core::arch::wasm32::*;

/// Four floats of `s` from `at` (also the particle kernel's).
#[inline(always)]
pub(crate) fn load(s: &[f32], at: usize) -> v128 {
    assert!(at + 4 <= s.len());
    // SAFETY: four floats from `at` are in bounds (checked above); v128_load has no alignment requirement.
    unsafe { v128_load(s.as_ptr().add(at).cast()) }
}

/// Writes four floats into `s` from `at` (also the particle kernel's).
#[inline(always)]
pub(crate) fn store(s: &mut [f32], at: usize, v: v128) {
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

/// Whether `x·scale` is finite for every float `x` of `d`, as the portable `all_finite` in `batch.rs`
/// (sums of `x·scale·0`), in `simd128`: the size-optimised build does not vectorise the portable form.
pub(super) fn all_finite(d: &[f32], scale: f32) -> bool {
    let zero = f32x4_splat(0.0);
    let s = f32x4_splat(scale);
    let mut acc = zero;
    let mut chunks = d.chunks_exact(4);
    for c in &mut chunks {
        // SAFETY: `c` is four floats; v128_load has no alignment requirement.
        let v = unsafe { v128_load(c.as_ptr().cast()) };
        acc = f32x4_add(acc, f32x4_mul(f32x4_mul(v, s), zero));
    }
    chunks.remainder().iter().all(|x| (x * scale).is_finite()) && i32x4_all_true(f32x4_eq(acc, zero))
}
