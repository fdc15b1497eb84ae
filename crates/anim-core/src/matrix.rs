//! Quaternion ↔ rotation matrix (slide 17), `is_rotation`, and the nearest rotation of any matrix (slide 9).

use crate::{AnimError, quat};
use glam::{DMat3, DQuat, DVec3};

/// `q` (normalised) as the rotation matrix of slide 17 (column-major [`DMat3`]; the slide's rows are rows).
///
/// For a unit `q`: `m₀₀ = q0² + q1² − q2² − q3²`, `m₀₁ = 2q1q2 − 2q3q0`, … exactly as printed.
/// A zero `q` gives the identity (there is no rotation to show); use [`quat::normalize`] to detect it.
#[must_use]
pub fn quat_to_mat3(q: DQuat) -> DMat3 {
    let q = quat::normalize(q).unwrap_or(DQuat::IDENTITY);
    let (q0, q1, q2, q3) = (q.w, q.x, q.y, q.z);
    DMat3::from_cols(
        DVec3::new(q0 * q0 + q1 * q1 - q2 * q2 - q3 * q3, 2.0 * (q1 * q2 + q3 * q0), 2.0 * (q1 * q3 - q2 * q0)),
        DVec3::new(2.0 * (q1 * q2 - q3 * q0), q0 * q0 - q1 * q1 + q2 * q2 - q3 * q3, 2.0 * (q2 * q3 + q1 * q0)),
        DVec3::new(2.0 * (q1 * q3 + q2 * q0), 2.0 * (q2 * q3 - q1 * q0), q0 * q0 - q1 * q1 - q2 * q2 + q3 * q3),
    )
}

/// Which formula [`mat3_to_quat`] used: the component with the largest magnitude is recovered from the
/// diagonal (slide 17's `2m_ii − Tr M = 4q_i² − 1`, or `Tr M = 4q0² − 1`), the others from sums and
/// differences of off-diagonal entries divided by it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QuatBranch {
    /// `q0` first, from the trace: the usual formula, good away from 180°.
    W,
    /// `q1` first, from `m00`: rotations near 180° about an axis close to x.
    X,
    /// `q2` first, from `m11`.
    Y,
    /// `q3` first, from `m22`.
    Z,
}

/// The tolerance of [`is_rotation`] and [`mat3_to_quat`]: `|MᵀM − I|` entry-wise and `|det M − 1|`.
///
/// `1e-6` accepts matrices typed by hand to 6 decimals (as students copy them from the page) and anything
/// computed in `f64`, and refuses slide 9's average (its columns have length `√2/2`, its determinant is 1/4).
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// The lengths of `m`'s three columns (1 each for a rotation; slide 9's average has `√2/2`).
#[must_use]
pub fn column_lengths(m: &DMat3) -> [f64; 3] {
    [m.x_axis.length(), m.y_axis.length(), m.z_axis.length()]
}

/// `(max |MᵀM − I|, det M)`: how far `m` is from orthonormal, and its determinant.
#[must_use]
pub fn rotation_defect(m: &DMat3) -> (f64, f64) {
    let e = (m.transpose() * *m - DMat3::IDENTITY).to_cols_array().iter().fold(0.0f64, |a, x| a.max(x.abs()));
    (e, m.determinant())
}

/// Whether `m` is a rotation: orthonormal and `det M = +1`, each within `tolerance`.
#[must_use]
pub fn is_rotation(m: &DMat3, tolerance: f64) -> bool {
    let (e, det) = rotation_defect(m);
    e <= tolerance && (det - 1.0).abs() <= tolerance
}

/// `Ok` when `m` is a rotation within [`ROTATION_TOLERANCE`]: the one check that every function taking a
/// rotation matrix applies (here and in the bindings).
///
/// # Errors
/// [`AnimError::NotARotation`] with how far `m` is from one.
pub fn ensure_rotation(m: &DMat3) -> Result<(), AnimError> {
    let (orthogonality_error, determinant) = rotation_defect(m);
    if is_rotation(m, ROTATION_TOLERANCE) {
        Ok(())
    } else {
        Err(AnimError::NotARotation { orthogonality_error, determinant })
    }
}

/// The unit quaternion (with `w ≥ 0`) of a rotation matrix, and which branch computed it.
///
/// Slide 17's relations give `4q_i² − 1` from the diagonal and `4q_iq_j` from off-diagonal sums and
/// differences (the slide indexes rows and columns 1–3 there; its `2m₀,₀ − Tr M = 4q0² − 1` should read
/// `Tr M = 4q0² − 1`). Dividing by `q0` alone fails near 180°, where `q0 → 0` (see
/// [`mat3_to_quat_naive`]); here the largest of `q0² … q3²` is taken from the diagonal and the rest divided
/// by it, which is never smaller than 1/2 (Shepperd, 1978). The result is exact to a few ulps for any
/// rotation.
///
/// # Errors
/// [`AnimError::NotARotation`] unless `is_rotation(m, ROTATION_TOLERANCE)`.
pub fn mat3_to_quat(m: &DMat3) -> Result<(DQuat, QuatBranch), AnimError> {
    ensure_rotation(m)?;
    Ok(mat3_to_quat_unchecked(m))
}

/// [`mat3_to_quat`] without the check: for a non-rotation the result is a unit quaternion of no meaning.
#[must_use]
pub fn mat3_to_quat_unchecked(m: &DMat3) -> (DQuat, QuatBranch) {
    let e = |r: usize, c: usize| m.col(c)[r];
    let candidates = branch_candidates(m);
    let best = (0..4).fold(0, |b, i| if candidates[i] > candidates[b] { i } else { b });
    let s = 2.0 * candidates[best].max(0.0).sqrt(); // s = 4·q_best
    let (q, branch) = match best {
        0 => ([s / 4.0, (e(2, 1) - e(1, 2)) / s, (e(0, 2) - e(2, 0)) / s, (e(1, 0) - e(0, 1)) / s], QuatBranch::W),
        1 => ([(e(2, 1) - e(1, 2)) / s, s / 4.0, (e(0, 1) + e(1, 0)) / s, (e(0, 2) + e(2, 0)) / s], QuatBranch::X),
        2 => ([(e(0, 2) - e(2, 0)) / s, (e(0, 1) + e(1, 0)) / s, s / 4.0, (e(1, 2) + e(2, 1)) / s], QuatBranch::Y),
        _ => ([(e(1, 0) - e(0, 1)) / s, (e(0, 2) + e(2, 0)) / s, (e(1, 2) + e(2, 1)) / s, s / 4.0], QuatBranch::Z),
    };
    let q = quat::from_wxyz(q).normalize();
    // The sign convention of the JS API: w ≥ 0 (w = 0: leave the sign the branch gave).
    (if q.w < 0.0 { -q } else { q }, branch)
}

/// `[4q0², 4q1², 4q2², 4q3²]` as the diagonal gives them: `1 + Tr M`, `1 + m00 − m11 − m22`,
/// `1 − m00 + m11 − m22`, `1 − m00 − m11 + m22`. [`mat3_to_quat`] divides by the largest.
#[must_use]
pub fn branch_candidates(m: &DMat3) -> [f64; 4] {
    let (m00, m11, m22) = (m.x_axis.x, m.y_axis.y, m.z_axis.z);
    let tr = m00 + m11 + m22;
    [1.0 + tr, 1.0 + m00 - m11 - m22, 1.0 - m00 + m11 - m22, 1.0 - m00 - m11 + m22]
}

/// The textbook formula only: `q0 = √(1 + Tr M)/2`, then `q1 = (m21 − m12)/(4q0)`, … — the W branch for
/// every matrix. For the quat-matrix demo, to show why it fails: near 180° `q0 → 0` and the division
/// amplifies rounding; at exactly 180° it is `0/0` (NaN).
#[must_use]
pub fn mat3_to_quat_naive(m: &DMat3) -> DQuat {
    let e = |r: usize, c: usize| m.col(c)[r];
    let q0 = (1.0 + e(0, 0) + e(1, 1) + e(2, 2)).max(0.0).sqrt() / 2.0;
    let d = 4.0 * q0;
    quat::from_wxyz([q0, (e(2, 1) - e(1, 2)) / d, (e(0, 2) - e(2, 0)) / d, (e(1, 0) - e(0, 1)) / d])
}

/// The rotation nearest to any matrix `m` in the Frobenius norm: the `R ∈ SO(3)` that maximises `tr(Rᵀm)`,
/// as a unit quaternion (`w ≥ 0`) and a matrix.
///
/// For slide 9's average of two rotations (not a rotation itself) this is the rotation a student would
/// want instead. Computed as the eigenvector of the largest eigenvalue of Horn's symmetric 4×4 matrix
/// (B. K. P. Horn, 1987), by Jacobi rotations: no SVD, and `det R = +1` by construction, also for a
/// reflection or a singular `m`. When the largest eigenvalue is repeated (e.g. `m = 0`) every rotation of
/// the eigenspace is nearest and one of them is returned.
#[must_use]
pub fn nearest_rotation(m: &DMat3) -> (DQuat, DMat3) {
    // Horn's S = Σ aᵢbᵢᵀ for pairs aᵢ ↦ bᵢ; maximising tr(Rᵀm) = tr(R mᵀ) means S = mᵀ, S_xy = m_yx.
    let s = |x: usize, y: usize| m.col(x)[y];
    let (sxx, sxy, sxz) = (s(0, 0), s(0, 1), s(0, 2));
    let (syx, syy, syz) = (s(1, 0), s(1, 1), s(1, 2));
    let (szx, szy, szz) = (s(2, 0), s(2, 1), s(2, 2));
    let n = [
        [sxx + syy + szz, syz - szy, szx - sxz, sxy - syx],
        [syz - szy, sxx - syy - szz, sxy + syx, szx + sxz],
        [szx - sxz, sxy + syx, -sxx + syy - szz, syz + szy],
        [sxy - syx, szx + sxz, syz + szy, -sxx - syy + szz],
    ];
    let (values, vectors) = jacobi_eigen4(n);
    let best = (0..4).fold(0, |b, i| if values[i] > values[b] { i } else { b });
    let v = [vectors[0][best], vectors[1][best], vectors[2][best], vectors[3][best]];
    let q = quat::from_wxyz(v).normalize();
    let q = if q.w < 0.0 { -q } else { q };
    (q, quat_to_mat3(q))
}

/// Eigenvalues and eigenvectors (as columns) of a symmetric 4×4 matrix by cyclic Jacobi rotations.
// Rows p and q are updated together, entry by entry: an index loop says that most plainly.
#[allow(clippy::needless_range_loop)]
fn jacobi_eigen4(mut a: [[f64; 4]; 4]) -> ([f64; 4], [[f64; 4]; 4]) {
    let mut v = [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]];
    for _sweep in 0..50 {
        let off: f64 = (0..4)
            .flat_map(|i| (0..4).filter(move |&j| j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j] * a[i][j])
            .sum();
        let scale: f64 = (0..4).map(|i| a[i][i] * a[i][i]).sum::<f64>() + off;
        // Converged: the off-diagonal part is below rounding of the whole.
        if off <= 1e-32 * scale || off == 0.0 {
            break;
        }
        for p in 0..3 {
            for q in p + 1..4 {
                if a[p][q] == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let c = 1.0 / (t * t + 1.0).sqrt();
                let s = t * c;
                for row in a.iter_mut() {
                    let (akp, akq) = (row[p], row[q]);
                    row[p] = c * akp - s * akq;
                    row[q] = s * akp + c * akq;
                }
                for k in 0..4 {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for row in v.iter_mut() {
                    let (vp, vq) = (row[p], row[q]);
                    row[p] = c * vp - s * vq;
                    row[q] = s * vp + c * vq;
                }
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2], a[3][3]], v)
}

/// The entry-by-entry mean `(A + B)/2` of two matrices: slide 9's naive "average of two orientations",
/// which in general is not a rotation (for `R_y(90°)` and `R_z(90°)` its determinant is 1/4 and its columns
/// have length √2/2). [`nearest_rotation`] turns it into one; slerp gives the true midpoint.
#[must_use]
pub fn average(a: &DMat3, b: &DMat3) -> DMat3 {
    // Halved first: (a + b)/2 of entries near ±1.8e308 would overflow, a/2 + b/2 cannot (and halving is exact).
    *a * 0.5 + *b * 0.5
}
