//! Quaternion ↔ rotation matrix (slide 17), `is_rotation`, and the nearest rotation of any matrix (slide 9).

use crate::quat;
use glam::{DMat3, DQuat, DVec3};

/// `q` (normalised) as the rotation matrix of slide 17 (column-major [`DMat3`]; the slide's rows are rows).
///
/// For a unit `q`: `m₀₀ = q0² + q1² − q2² − q3²`, `m₀₁ = 2q1q2 − 2q3q0`, … exactly as printed.
/// A zero `q` gives the identity (there is no rotation to show); use [`quat::normalize`] to detect it.
pub fn quat_to_mat3(q: DQuat) -> DMat3 {
    let q = quat::normalize(q).unwrap_or(DQuat::IDENTITY);
    let (q0, q1, q2, q3) = (q.w, q.x, q.y, q.z);
    DMat3::from_cols(
        DVec3::new(
            q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3,
            2.0 * (q1 * q2 + q3 * q0),
            2.0 * (q1 * q3 - q2 * q0),
        ),
        DVec3::new(
            2.0 * (q1 * q2 - q3 * q0),
            q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3,
            2.0 * (q2 * q3 + q1 * q0),
        ),
        DVec3::new(
            2.0 * (q1 * q3 + q2 * q0),
            2.0 * (q2 * q3 - q1 * q0),
            q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3,
        ),
    )
}
