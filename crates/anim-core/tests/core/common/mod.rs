//! Shared by anim-core's test files: one macro makes each test a `#[test]` natively and a
//! `wasm_bindgen_test` in the browser, so both builds run the same tests; approximate comparisons that
//! print both values and the difference.
#![allow(dead_code, unused_macros, unused_imports)]

use anim_core::{DMat3, DQuat, quat};

/// Declares tests that run natively (`cargo test`) and as wasm in headless Chromium (`wasm-pack test`).
macro_rules! tests {
    ($($(#[$meta:meta])* fn $name:ident() $body:block)*) => {
        $(
            $(#[$meta])*
            #[cfg_attr(not(target_arch = "wasm32"), test)]
            #[cfg_attr(target_arch = "wasm32", wasm_bindgen_test::wasm_bindgen_test)]
            fn $name() $body
        )*
    };
}
pub(crate) use tests;

/// Makes the file's wasm tests run in the browser rather than under Node.
macro_rules! browser {
    () => {
        #[cfg(target_arch = "wasm32")]
        wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);
    };
}
pub(crate) use browser;

/// `|a − b| <= tol`, printing both and the difference otherwise.
#[track_caller]
pub fn close(a: f64, b: f64, tol: f64) {
    assert!((a - b).abs() <= tol, "expected {b}, got {a} (difference {:e}, tolerance {tol:e})", a - b);
}

/// Component-wise, as quaternions (q and −q are different here).
#[track_caller]
pub fn close_q(a: DQuat, b: DQuat, tol: f64) {
    let d = (a - b).length();
    assert!(
        d <= tol,
        "expected {:?}, got {:?} (‖difference‖ = {d:e}, tolerance {tol:e})",
        quat::to_wxyz(b),
        quat::to_wxyz(a)
    );
}

/// How far apart two rotations are as unit quaternions, with q and −q counted as one.
pub fn rotation_distance(a: DQuat, b: DQuat) -> f64 {
    (a.normalize() - b.normalize()).length().min((a.normalize() + b.normalize()).length())
}

/// As rotations: q and −q count as the same.
#[track_caller]
pub fn same_rotation(a: DQuat, b: DQuat, tol: f64) {
    let d = rotation_distance(a, b);
    assert!(
        d <= tol,
        "expected rotation {:?}, got {:?} (distance up to sign {d:e}, tolerance {tol:e})",
        quat::to_wxyz(b),
        quat::to_wxyz(a)
    );
}

/// Entry-wise matrices.
#[track_caller]
pub fn close_m(a: &DMat3, b: &DMat3, tol: f64) {
    let d = (*a - *b).to_cols_array().iter().fold(0.0f64, |m, x| m.max(x.abs()));
    assert!(d <= tol, "expected {b:?}, got {a:?} (max |difference| = {d:e}, tolerance {tol:e})");
}

/// A deterministic stream of pseudo-random numbers (xorshift), the same natively and in wasm.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Self {
        Self(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    /// Uniform in [0, 1).
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    /// Uniform in [lo, hi).
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
    /// A unit quaternion, uniform on the 3-sphere (Shoemake's method).
    pub fn unit_quat(&mut self) -> DQuat {
        let (u1, u2, u3) = (self.next(), self.next() * std::f64::consts::TAU, self.next() * std::f64::consts::TAU);
        let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
        DQuat::from_xyzw(a * u2.sin(), a * u2.cos(), b * u3.sin(), b * u3.cos())
    }
}
