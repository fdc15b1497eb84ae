//! The single-call fast path. A JS wrapper (the page's `app/fast-math.ts`) writes a call's numbers into
//! a scratch area of wasm memory and calls [`scratch_call`] with the operation; the results come back in
//! the same area: no argument conversion, no array crossing the boundary, no allocation.
//!
//! The wrapper takes this path only for arguments it has seen to be finite numbers in arrays of the right
//! length. Every operation here then does what its documented function does after its argument checks,
//! and refuses (returns 0) wherever that function would throw, so that the wrapper calls the documented
//! function and its error reaches the caller unchanged: one place for every check and message.

use anim_core::{DQuat, DVec3, euler, interp, matrix, quat};
use std::cell::UnsafeCell;
use wasm_bindgen::prelude::*;

/// Where the results start in the scratch area; the arguments start at 0.
const OUT: usize = 16;
/// The scratch area's length in `f64`s.
const LEN: usize = 32;

struct Scratch(UnsafeCell<[f64; LEN]>);
// SAFETY: wasm32 without threads: there is one thread, and only `scratch_call` touches the area while
// it runs (JS cannot run in between).
unsafe impl Sync for Scratch {}

static SCRATCH: Scratch = Scratch(UnsafeCell::new([0.0; LEN]));

/// The operations of the fast path, with the documented function each one stands for.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub enum ScratchOp {
    /// `quatMul(a, b)`.
    QuatMul = 0,
    /// `quatAdd(a, b)`.
    QuatAdd = 1,
    /// `quatSub(a, b)`.
    QuatSub = 2,
    /// `quatConj(q)`.
    QuatConj = 3,
    /// `quatInv(q)`.
    QuatInv = 4,
    /// `quatNorm(q)`.
    QuatNorm = 5,
    /// `quatDot(a, b)`.
    QuatDot = 6,
    /// `quatRotate(q, v)`.
    QuatRotate = 7,
    /// `lerp(a, b, t)`.
    Lerp = 8,
    /// `nlerp(a, b, t)`.
    Nlerp = 9,
    /// `slerp(a, b, t)`.
    Slerp = 10,
    /// `slerpShortest(a, b, t)`.
    SlerpShortest = 11,
    /// `quatToMat3(q)`.
    QuatToMat3 = 12,
    /// `yprToQuat(yaw, pitch, roll)`.
    YprToQuat = 13,
    /// `quatToYpr(q)`.
    QuatToYpr = 14,
    /// `quatFromAxisAngle(axis, angle)`.
    QuatFromAxisAngle = 15,
}

/// The byte offset in wasm memory of the scratch area: [`LEN`] `f64`s, arguments from 0, results from 16.
#[wasm_bindgen(js_name = __scratch)]
pub fn scratch() -> u32 {
    SCRATCH.0.get() as u32
}

/// Runs `op` (a [`ScratchOp`]) on the arguments in the scratch area; returns how many results it wrote
/// from index 16, or 0 when the documented function would throw (or `op` is unknown).
#[wasm_bindgen(js_name = __scratchCall)]
pub fn scratch_call(op: u32) -> u32 {
    // SAFETY: see `Scratch`: nothing else holds a reference to the area while this runs.
    let s = unsafe { &mut *SCRATCH.0.get() };
    run(op, s).unwrap_or(0) as u32
}

fn q(s: &[f64; LEN], at: usize) -> DQuat {
    quat::from_wxyz([s[at], s[at + 1], s[at + 2], s[at + 3]])
}

/// `q` at `at`, when it is a quaternion the documented function accepts as non-zero.
fn nonzero(s: &[f64; LEN], at: usize) -> Option<DQuat> {
    let q = q(s, at);
    quat::normalize(q).ok().map(|_| q)
}

fn v3(s: &[f64; LEN], at: usize) -> DVec3 {
    DVec3::new(s[at], s[at + 1], s[at + 2])
}

/// Writes the results, or refuses (`None`) when one is not finite: there the documented function throws its
/// `overflow` error.
fn put(s: &mut [f64; LEN], values: &[f64]) -> Option<usize> {
    if !values.iter().all(|x| x.is_finite()) {
        return None;
    }
    s[OUT..OUT + values.len()].copy_from_slice(values);
    Some(values.len())
}

fn put_quat(s: &mut [f64; LEN], q: DQuat) -> Option<usize> {
    put(s, &quat::to_wxyz(q))
}

fn run(op: u32, s: &mut [f64; LEN]) -> Option<usize> {
    use ScratchOp as O;
    let is = |o: O| op == o as u32;
    if is(O::QuatMul) {
        put_quat(s, quat::mul(q(s, 0), q(s, 4)))
    } else if is(O::QuatAdd) {
        put_quat(s, quat::add(q(s, 0), q(s, 4)))
    } else if is(O::QuatSub) {
        put_quat(s, quat::sub(q(s, 0), q(s, 4)))
    } else if is(O::QuatConj) {
        put_quat(s, quat::conj(q(s, 0)))
    } else if is(O::QuatInv) {
        put_quat(s, quat::inverse(nonzero(s, 0)?).ok()?)
    } else if is(O::QuatNorm) {
        put(s, &[quat::norm(q(s, 0))])
    } else if is(O::QuatDot) {
        put(s, &[quat::dot(q(s, 0), q(s, 4))])
    } else if is(O::QuatRotate) {
        put(s, &quat::rotate(nonzero(s, 0)?, v3(s, 4)).ok()?.to_array())
    } else if is(O::Lerp) {
        put_quat(s, interp::lerp(q(s, 0), q(s, 4), s[8]))
    } else if is(O::Nlerp) {
        put_quat(s, interp::nlerp(q(s, 0), q(s, 4), s[8]))
    } else if is(O::Slerp) {
        put_quat(s, interp::slerp(nonzero(s, 0)?, nonzero(s, 4)?, s[8]))
    } else if is(O::SlerpShortest) {
        put_quat(s, interp::slerp_shortest(nonzero(s, 0)?, nonzero(s, 4)?, s[8]))
    } else if is(O::QuatToMat3) {
        put(s, &matrix::quat_to_mat3(nonzero(s, 0)?).transpose().to_cols_array())
    } else if is(O::YprToQuat) {
        put_quat(s, euler::ypr_to_quat(s[0], s[1], s[2]))
    } else if is(O::QuatToYpr) {
        let a = euler::quat_to_ypr(nonzero(s, 0)?).ok()?;
        put(s, &[a.yaw, a.pitch, a.roll])
    } else if is(O::QuatFromAxisAngle) {
        put_quat(s, quat::from_axis_angle(v3(s, 0), s[3]).ok()?)
    } else {
        None
    }
}
