//! The one error type of anim-core.

use core::fmt;

/// Below this norm a quaternion counts as zero: it has no inverse and no direction (`quat`'s divisions
/// guard it, [`AnimError::ZeroQuaternion`] quotes it; re-exported as `quat::ZERO_NORM_EPSILON`).
pub const ZERO_NORM_EPSILON: f64 = 1e-300;

/// Why a computation of anim-core could not give an answer.
///
/// Each variant names the input that is wrong, so a binding can turn it into a message for the caller.
#[derive(Clone, Debug, PartialEq)]
pub enum AnimError {
    /// A quaternion of (numerically) zero norm was given where its inverse or direction is needed.
    ZeroQuaternion,
    /// A vector of (numerically) zero length was given where a direction is needed.
    ZeroVector,
    /// Two directions that must span a plane are parallel (or one of them is zero).
    ParallelVectors,
    /// A matrix that is not a rotation (not orthonormal, or determinant not +1) within the given tolerance.
    NotARotation {
        /// `‖MᵀM − I‖_max`, how far the columns are from orthonormal.
        orthogonality_error: f64,
        /// The determinant (a rotation has +1).
        determinant: f64,
    },
    /// An interval `[u0, u1]` with `u1 <= u0`.
    EmptyInterval {
        /// Start of the interval.
        u0: f64,
        /// End of the interval.
        u1: f64,
    },
    /// A parameter outside the range it must lie in.
    OutOfRange {
        /// The parameter's name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The range it must lie in, as text (e.g. `"(0, 1)"`).
        range: &'static str,
    },
    /// Slices of mismatched lengths were given to a batch function.
    LengthMismatch {
        /// The slice's name.
        name: &'static str,
        /// The length it must have.
        expected: usize,
        /// The length it has.
        actual: usize,
    },
    /// A keyframe track with no keys, or with times not strictly increasing.
    BadKeys(&'static str),
    /// A joint tree that is not one: a parent after its child, no joints or too many, a non-finite offset.
    BadSkeleton {
        /// The joint at fault (or the joint count, when that is the fault).
        joint: usize,
        /// What is wrong with it.
        why: &'static str,
    },
    /// A simulation's step would have left its state non-finite or beyond
    /// [`crate::stepping::MAX_STATE`] ([`crate::stepping`]'s one rule): the run stops there.
    Diverged {
        /// The method that diverged (an integrator's name).
        method: &'static str,
        /// The step that would have diverged (0 for the first).
        step: usize,
    },
}

impl AnimError {
    /// The English message, with every number written by `num`: `Display` passes Rust's shortest
    /// round-trip formatting; the wasm bindings pass JavaScript's `String(x)` (the same digits), so that
    /// Rust's float formatting, about 11 kB of gzipped wasm, is not in the modules every page downloads.
    #[must_use]
    pub fn describe(&self, num: &dyn Fn(f64) -> String) -> String {
        match self {
            Self::ZeroQuaternion => {
                format!("the quaternion is zero (norm below {})", num(ZERO_NORM_EPSILON))
            }
            Self::ZeroVector => "the vector has zero length".into(),
            Self::ParallelVectors => "the two directions are parallel, so they fix no plane".into(),
            Self::NotARotation { orthogonality_error, determinant } => format!(
                "the matrix is not a rotation (max |MᵀM − I| = {}, det = {})",
                num(*orthogonality_error),
                num(*determinant)
            ),
            Self::EmptyInterval { u0, u1 } => {
                format!("the interval [{}, {}] is empty: u1 must be greater than u0", num(*u0), num(*u1))
            }
            Self::OutOfRange { name, value, range } => format!("{name} = {} is outside {range}", num(*value)),
            Self::LengthMismatch { name, expected, actual } => {
                format!("{name} has length {actual}, expected {expected}")
            }
            Self::BadKeys(why) => format!("bad keys: {why}"),
            Self::BadSkeleton { joint, why } => format!("joint {joint}: {why}"),
            Self::Diverged { method, step } => {
                format!("{method} diverged at step {step}: the state left the finite numbers (make the step smaller)")
            }
        }
    }
}

impl fmt::Display for AnimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe(&|x| x.to_string()))
    }
}

impl std::error::Error for AnimError {}

/// A value that an error's message quotes, so that a binding can say the same in another language.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ErrorParam {
    /// A number (a value, a bound, a determinant).
    Number(f64),
    /// A count or a length.
    Count(usize),
    /// A name or a range written as text.
    Text(&'static str),
}

impl AnimError {
    /// A stable, kebab-case name of the kind of error (`"zero-quaternion"`, `"not-a-rotation"`, …), for a
    /// page that shows errors in its own language; it never changes with the English wording.
    #[must_use]
    pub fn code(&self) -> &'static str {
        match self {
            Self::ZeroQuaternion => "zero-quaternion",
            Self::ZeroVector => "zero-vector",
            Self::ParallelVectors => "parallel-vectors",
            Self::NotARotation { .. } => "not-a-rotation",
            Self::EmptyInterval { .. } => "empty-interval",
            Self::OutOfRange { .. } => "out-of-range",
            Self::LengthMismatch { .. } => "length-mismatch",
            Self::BadKeys(_) => "bad-keys",
            Self::BadSkeleton { .. } => "bad-skeleton",
            Self::Diverged { .. } => "diverged",
        }
    }

    /// The values the message quotes, by name (the names of the variant's fields).
    #[must_use]
    pub fn params(&self) -> Vec<(&'static str, ErrorParam)> {
        use ErrorParam::{Count, Number, Text};
        match *self {
            Self::ZeroQuaternion => vec![("epsilon", Number(ZERO_NORM_EPSILON))],
            Self::ZeroVector | Self::ParallelVectors => vec![],
            Self::NotARotation { orthogonality_error, determinant } => {
                vec![("orthogonalityError", Number(orthogonality_error)), ("determinant", Number(determinant))]
            }
            Self::EmptyInterval { u0, u1 } => vec![("u0", Number(u0)), ("u1", Number(u1))],
            Self::OutOfRange { name, value, range } => {
                vec![("name", Text(name)), ("value", Number(value)), ("range", Text(range))]
            }
            Self::LengthMismatch { name, expected, actual } => {
                vec![("name", Text(name)), ("expected", Count(expected)), ("actual", Count(actual))]
            }
            Self::BadKeys(why) => vec![("why", Text(why))],
            Self::BadSkeleton { joint, why } => vec![("joint", Count(joint)), ("why", Text(why))],
            Self::Diverged { method, step } => vec![("method", Text(method)), ("step", Count(step))],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every variant that quotes numbers, with values whose digits are easy to spot.
    fn with_numbers() -> [AnimError; 4] {
        [
            AnimError::ZeroQuaternion,
            AnimError::NotARotation { orthogonality_error: 0.123_456_7, determinant: 0.25 },
            AnimError::EmptyInterval { u0: 2.5, u1: 1.5 },
            AnimError::OutOfRange { name: "alpha", value: 1.75, range: "[0, 1]" },
        ]
    }

    #[test]
    fn describe_prints_every_number_through_the_printer_it_is_given() {
        for e in with_numbers() {
            let text = e.describe(&|_| "N".into());
            assert!(!text.chars().any(|c| c.is_ascii_digit() && !"01".contains(c)), "{text}");
            assert!(text.contains('N'), "{text}");
            assert_eq!(e.describe(&|x| x.to_string()), e.to_string());
        }
    }

    #[test]
    fn display_writes_the_shortest_digits_that_read_back() {
        let e = AnimError::NotARotation { orthogonality_error: 0.123_456_7, determinant: 0.25 };
        assert_eq!(e.to_string(), "the matrix is not a rotation (max |MᵀM − I| = 0.1234567, det = 0.25)");
    }
}
