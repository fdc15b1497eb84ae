//! The `f32` skinning paths a frame draws with, over flat slices: positions and normals 3 floats a vertex,
//! joints 4 indices and weights 4 floats a vertex (as glTF's `JOINTS_0` / `WEIGHTS_0`; the weights used
//! as they are — a [`super::Skin`]'s are normalised), matrices 16 floats a joint (column-major, as glTF and
//! the GPU), dual quaternions 8 floats a joint (`w, x, y, z` of the real part, then of the dual). Plain
//! loops, no trigonometry: LLVM vectorises them (wasm `simd128` where the build enables it). They equal
//! [`super::Skin::skin_linear`] and [`super::Skin::skin_dual`] to `f32` rounding.

use crate::AnimError;

fn len(name: &'static str, actual: usize, expected: usize) -> Result<(), AnimError> {
    if actual == expected { Ok(()) } else { Err(AnimError::LengthMismatch { name, expected, actual }) }
}

/// The lengths every path checks: `n` vertices, `per` floats a joint in `transforms`; a joint index past
/// the transforms given is named.
#[allow(clippy::too_many_arguments)] // every slice of a call, checked in one place
fn check(
    positions: &[f32],
    normals: &[f32],
    joints: &[u32],
    weights: &[f32],
    transforms: &[f32],
    per: usize,
    out_p: &[f32],
    out_n: &[f32],
) -> Result<usize, AnimError> {
    let n = positions.len() / 3;
    len("positions", positions.len(), 3 * n)?;
    len("normals", normals.len(), 3 * n)?;
    len("joints", joints.len(), 4 * n)?;
    len("weights", weights.len(), 4 * n)?;
    len("out_positions", out_p.len(), 3 * n)?;
    len("out_normals", out_n.len(), 3 * n)?;
    let count = transforms.len() / per;
    len("transforms", transforms.len(), per * count)?;
    if let Some(&j) = joints.iter().find(|&&j| j as usize >= count) {
        return Err(crate::bounds::out_of_range("joints", f64::from(j), "a joint index below the transforms given"));
    }
    Ok(n)
}

/// Linear blend skinning (see the module's documentation for the layouts).
///
/// # Errors
/// [`AnimError::LengthMismatch`] for slices whose lengths disagree with the vertex count (`positions.len() / 3`)
/// or matrices not a whole number of 16; [`AnimError::OutOfRange`] for a joint index without its matrix.
#[allow(clippy::too_many_arguments)] // the layouts of one call, as the GPU takes them
pub fn skin_linear_f32(
    positions: &[f32],
    normals: &[f32],
    joints: &[u32],
    weights: &[f32],
    matrices: &[f32],
    out_positions: &mut [f32],
    out_normals: &mut [f32],
) -> Result<(), AnimError> {
    let n = check(positions, normals, joints, weights, matrices, 16, out_positions, out_normals)?;
    for v in 0..n {
        let mut m = [0.0f32; 12];
        for k in 0..4 {
            let w = weights[4 * v + k];
            // An unused slot (most vertices of a skin follow one or two joints): nothing to add.
            if w == 0.0 {
                continue;
            }
            let j = 16 * joints[4 * v + k] as usize;
            // The upper 3×4 (columns 0–3, rows 0–2); the last row of a transform is 0 0 0 1.
            for c in 0..4 {
                for r in 0..3 {
                    m[3 * c + r] += w * matrices[j + 4 * c + r];
                }
            }
        }
        let (px, py, pz) = (positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        let (nx, ny, nz) = (normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
        for r in 0..3 {
            out_positions[3 * v + r] = m[r] * px + m[3 + r] * py + m[6 + r] * pz + m[9 + r];
        }
        let t =
            [m[0] * nx + m[3] * ny + m[6] * nz, m[1] * nx + m[4] * ny + m[7] * nz, m[2] * nx + m[5] * ny + m[8] * nz];
        let l2 = t[0] * t[0] + t[1] * t[1] + t[2] * t[2];
        // A normal the blend squashed to nothing stays zero (no direction to give it).
        let inv = if l2 > 0.0 { 1.0 / l2.sqrt() } else { 0.0 };
        for r in 0..3 {
            out_normals[3 * v + r] = t[r] * inv;
        }
    }
    Ok(())
}

/// `a × b`.
#[inline(always)]
fn cross(a: [f32; 3], b: [f32; 3]) -> [f32; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

/// `v` turned by the unit quaternion `(w, u)`: `v + 2u × (u × v + w v)`.
#[inline(always)]
fn turn(w: f32, u: [f32; 3], v: [f32; 3]) -> [f32; 3] {
    let c = cross(u, v);
    let t = cross(u, [c[0] + w * v[0], c[1] + w * v[1], c[2] + w * v[2]]);
    [v[0] + 2.0 * t[0], v[1] + 2.0 * t[1], v[2] + 2.0 * t[2]]
}

/// Dual-quaternion skinning (see the module's documentation for the layouts and [`super`]'s for the
/// method): each joint's dual quaternion flipped into the first one's hemisphere, blended, normalised by
/// the real part's length; the translation `2(r_w d_v − d_w r_v + r_v × d_v)`. A vertex whose blend cancels
/// (opposite rotations, equal weights) takes its first joint's transform, as the `f64` path.
///
/// # Errors
/// As [`skin_linear_f32`], with 8 floats a joint.
#[allow(clippy::too_many_arguments)] // the layouts of one call, as the GPU takes them
pub fn skin_dual_f32(
    positions: &[f32],
    normals: &[f32],
    joints: &[u32],
    weights: &[f32],
    duals: &[f32],
    out_positions: &mut [f32],
    out_normals: &mut [f32],
) -> Result<(), AnimError> {
    let n = check(positions, normals, joints, weights, duals, 8, out_positions, out_normals)?;
    for v in 0..n {
        let f = 8 * joints[4 * v] as usize;
        let first = [duals[f], duals[f + 1], duals[f + 2], duals[f + 3]];
        let mut b = [0.0f32; 8];
        for k in 0..4 {
            let w = weights[4 * v + k];
            if w == 0.0 {
                continue;
            }
            let j = 8 * joints[4 * v + k] as usize;
            let dot = first[0] * duals[j] + first[1] * duals[j + 1] + first[2] * duals[j + 2] + first[3] * duals[j + 3];
            let s = if dot < 0.0 { -w } else { w };
            for c in 0..8 {
                b[c] += s * duals[j + c];
            }
        }
        let l2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3];
        if !(l2 > 0.0 && l2.is_finite()) {
            b.copy_from_slice(&duals[f..f + 8]);
        } else {
            let inv = 1.0 / l2.sqrt();
            for c in &mut b {
                *c *= inv;
            }
        }
        let (rw, rv, dw, dv) = (b[0], [b[1], b[2], b[3]], b[4], [b[5], b[6], b[7]]);
        let rd = cross(rv, dv);
        let t = [
            2.0 * (rw * dv[0] - dw * rv[0] + rd[0]),
            2.0 * (rw * dv[1] - dw * rv[1] + rd[1]),
            2.0 * (rw * dv[2] - dw * rv[2] + rd[2]),
        ];
        let p = turn(rw, rv, [positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]]);
        let q = turn(rw, rv, [normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]]);
        for r in 0..3 {
            out_positions[3 * v + r] = p[r] + t[r];
            out_normals[3 * v + r] = q[r];
        }
    }
    Ok(())
}
