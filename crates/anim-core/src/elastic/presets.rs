//! The two bodies of the elastic demo: a cloth hung from two corners and a jelly cube.

use super::{Integrator, Material, Spring, SpringKind, SpringSystem};
use crate::bounds::out_of_range;
use glam::DVec3;

impl SpringSystem {
    /// A `n × n` cloth of side `size` (m) and total mass `mass`, starting flat (in the x–z plane, tilted a
    /// little) at height `top` with the two corners of its first edge pinned, so that it falls and swings
    /// down to hang from them; springs: structural to the 4 neighbours, shear across both diagonals,
    /// bending two apart.
    ///
    /// # Errors
    /// [`crate::AnimError::OutOfRange`] for `n` outside `2..=128`, a size or mass that is not positive, or a
    /// bad material.
    pub fn cloth(
        n: usize,
        size: f64,
        mass: f64,
        top: f64,
        material: Material,
        integrator: Integrator,
    ) -> Result<Self, crate::AnimError> {
        let h = grid_spacing(n, 128, "2 to 128", size)?;
        let index = |i: usize, j: usize| (j * n + i) as u32;
        // A slight tilt (y falls with the row) so the sheet does not fall in an unstable flat balance.
        let positions: Vec<DVec3> = (0..n * n)
            .map(|k| {
                let (i, j) = (k % n, k / n);
                DVec3::new(i as f64 * h - 0.5 * size, top - j as f64 * h * 0.05, j as f64 * h)
            })
            .collect();
        let mut springs = Vec::new();
        let mut add = |a: u32, b: u32, kind: SpringKind, p: &[DVec3]| {
            springs.push(Spring { a, b, rest: (p[a as usize] - p[b as usize]).length(), kind });
        };
        for j in 0..n {
            for i in 0..n {
                if i + 1 < n {
                    add(index(i, j), index(i + 1, j), SpringKind::Structural, &positions);
                }
                if j + 1 < n {
                    add(index(i, j), index(i, j + 1), SpringKind::Structural, &positions);
                }
                if i + 1 < n && j + 1 < n {
                    add(index(i, j), index(i + 1, j + 1), SpringKind::Shear, &positions);
                    add(index(i + 1, j), index(i, j + 1), SpringKind::Shear, &positions);
                }
                if i + 2 < n {
                    add(index(i, j), index(i + 2, j), SpringKind::Bend, &positions);
                }
                if j + 2 < n {
                    add(index(i, j), index(i, j + 2), SpringKind::Bend, &positions);
                }
            }
        }
        let mut s = Self::new(&positions, mass / (n * n) as f64, &springs, material, integrator)?;
        s.pinned[index(0, 0) as usize] = true;
        s.pinned[index(n - 1, 0) as usize] = true;
        Ok(s)
    }

    /// A jelly cube of `n × n × n` points, edge `size` (m), total mass `mass`, its lowest corner at
    /// `(−size/2, bottom, −size/2)`: structural springs to the 6 neighbours, shear across every face's and the
    /// cube cell's diagonals, bending two apart.
    ///
    /// # Errors
    /// As [`Self::cloth`], with `n` in `2..=16`.
    pub fn jelly(
        n: usize,
        size: f64,
        mass: f64,
        bottom: f64,
        material: Material,
        integrator: Integrator,
    ) -> Result<Self, crate::AnimError> {
        let h = grid_spacing(n, 16, "2 to 16", size)?;
        let index = |i: usize, j: usize, k: usize| ((k * n + j) * n + i) as u32;
        let positions: Vec<DVec3> = (0..n * n * n)
            .map(|p| {
                let (i, j, k) = (p % n, (p / n) % n, p / (n * n));
                DVec3::new(i as f64 * h - 0.5 * size, bottom + j as f64 * h, k as f64 * h - 0.5 * size)
            })
            .collect();
        let mut springs = Vec::new();
        for k in 0..n {
            for j in 0..n {
                for i in 0..n {
                    let a = index(i, j, k);
                    // Every neighbour in the cube cell ahead (offsets in {0, 1}³ less the origin), and two
                    // apart along each axis.
                    for (di, dj, dk) in [
                        (1, 0, 0),
                        (0, 1, 0),
                        (0, 0, 1),
                        (1, 1, 0),
                        (1, 0, 1),
                        (0, 1, 1),
                        (1, 1, 1),
                        (1, -1, 0),
                        (1, 0, -1),
                        (0, 1, -1),
                        (1, 1, -1),
                        (1, -1, 1),
                        (-1, 1, 1),
                        (2, 0, 0),
                        (0, 2, 0),
                        (0, 0, 2),
                    ] {
                        let (bi, bj, bk) = (i as i64 + di, j as i64 + dj, k as i64 + dk);
                        if bi < 0 || bj < 0 || bk < 0 || bi >= n as i64 || bj >= n as i64 || bk >= n as i64 {
                            continue;
                        }
                        let b = index(bi as usize, bj as usize, bk as usize);
                        let steps = di.abs() + dj.abs() + dk.abs();
                        let kind = if di.abs() == 2 || dj.abs() == 2 || dk.abs() == 2 {
                            SpringKind::Bend
                        } else if steps == 1 {
                            SpringKind::Structural
                        } else {
                            SpringKind::Shear
                        };
                        springs.push(Spring {
                            a,
                            b,
                            rest: (positions[a as usize] - positions[b as usize]).length(),
                            kind,
                        });
                    }
                }
            }
        }
        Self::new(&positions, mass / (n * n * n) as f64, &springs, material, integrator)
    }
}

/// The spacing of a grid of `n` points a side (2 to `most`) across `size` m (positive, at most 1 km).
fn grid_spacing(n: usize, most: usize, range: &'static str, size: f64) -> Result<f64, crate::AnimError> {
    if !(2..=most).contains(&n) {
        return Err(out_of_range("n", n as f64, range));
    }
    if !(size.is_finite() && size > 0.0 && size <= 1e3) {
        return Err(out_of_range("size", size, "(0, 1000]"));
    }
    Ok(size / (n - 1) as f64)
}
