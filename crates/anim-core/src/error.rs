//! The one error type of anim-core.

use core::fmt;

/// Why a computation of anim-core could not give an answer.
///
/// Each variant names the input that is wrong, so a binding can turn it into a message for the caller.
#[derive(Clone, Debug, PartialEq)]
pub enum AnimError {
    /// A quaternion of (numerically) zero norm was given where its inverse or direction is needed.
    ZeroQuaternion,
    /// A vector of (numerically) zero length was given where a direction is needed.
    ZeroVector,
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
}

impl fmt::Display for AnimError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::ZeroQuaternion => {
                write!(f, "the quaternion is zero (norm below {:e})", crate::quat::ZERO_NORM_EPSILON)
            }
            Self::ZeroVector => write!(f, "the vector has zero length"),
            Self::NotARotation { orthogonality_error, determinant } => write!(
                f,
                "the matrix is not a rotation (max |MᵀM − I| = {orthogonality_error:.3e}, det = {determinant:.6})"
            ),
            Self::EmptyInterval { u0, u1 } => {
                write!(f, "the interval [{u0}, {u1}] is empty: u1 must be greater than u0")
            }
            Self::OutOfRange { name, value, range } => {
                write!(f, "{name} = {value} is outside {range}")
            }
            Self::LengthMismatch { name, expected, actual } => {
                write!(f, "{name} has length {actual}, expected {expected}")
            }
            Self::BadKeys(why) => write!(f, "bad keys: {why}"),
        }
    }
}

impl std::error::Error for AnimError {}
