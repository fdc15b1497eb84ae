//! Bounds and their range texts written once: each macro defines a constant and the text an error quotes
//! from one literal, so that no range text is copied beside its constant and none can drift from it.

/// `symmetric_bound!(MAX, MAX_RANGE = 1e12)` defines `pub const MAX: f64 = 1e12` and
/// `pub const MAX_RANGE: &str = "[-1e12, 1e12]"`.
macro_rules! symmetric_bound {
    ($(#[$doc:meta])* $max:ident, $range:ident = $v:literal) => {
        $(#[$doc])*
        pub const $max: f64 = $v;
        #[doc = concat!("[`", stringify!($max), "`] as the range an error quotes: `[-", stringify!($v), ", ", stringify!($v), "]`.")]
        pub const $range: &str = concat!("[-", stringify!($v), ", ", stringify!($v), "]");
    };
}

/// `interval!(LO, HI, RANGE = [a, b]: T)` defines `pub const LO: T = a`, `pub const HI: T = b` and
/// `pub const RANGE: &str = "[a, b]"`.
macro_rules! interval {
    ($(#[$doc:meta])* $lo:ident, $hi:ident, $range:ident = [$a:literal, $b:literal]: $t:ty) => {
        $(#[$doc])*
        pub const $lo: $t = $a;
        #[doc = concat!("The upper end of the range [`", stringify!($range), "`].")]
        pub const $hi: $t = $b;
        #[doc = concat!("The range an error quotes: `[", stringify!($a), ", ", stringify!($b), "]`.")]
        pub const $range: &str = concat!("[", stringify!($a), ", ", stringify!($b), "]");
    };
}

/// `count_bound!(MAX, MAX_RANGE = 4)` defines `pub const MAX: usize = 4` and
/// `pub const MAX_RANGE: &str = "[1, 4]"`.
macro_rules! count_bound {
    ($(#[$doc:meta])* $max:ident, $range:ident = $v:literal) => {
        $(#[$doc])*
        pub const $max: usize = $v;
        #[doc = concat!("[`", stringify!($max), "`] as the range an error quotes: `[1, ", stringify!($v), "]`.")]
        pub const $range: &str = concat!("[1, ", stringify!($v), "]");
    };
}

pub(crate) use {count_bound, interval, symmetric_bound};

/// The error for parameter `name` of value `value` outside `range`: the one constructor every module's
/// checks use.
pub(crate) fn out_of_range(name: &'static str, value: f64, range: &'static str) -> crate::AnimError {
    crate::AnimError::OutOfRange { name, value, range }
}

/// `Ok` when every component of `v` is finite and at most `bound` in magnitude, else the first that is not
/// as [`out_of_range`] (the one finite-vector check).
pub(crate) fn finite_vector(
    name: &'static str,
    v: impl IntoIterator<Item = f64>,
    bound: f64,
    range: &'static str,
) -> Result<(), crate::AnimError> {
    for x in v {
        if !(x.is_finite() && x.abs() <= bound) {
            return Err(out_of_range(name, x, range));
        }
    }
    Ok(())
}
