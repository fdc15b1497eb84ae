//! A mass–spring system's points as the GPU draws them: the positions, and a grid's surface of
//! [`SurfaceVertex`] records (the colour is the caller's: no ramp here).

use super::SpringSystem;
use crate::layout::SurfaceVertex;
use glam::DVec3;

impl SpringSystem {
    /// The positions as `f32`, 3 per point, into `out` (resized), for the GPU.
    pub fn positions_f32(&self, out: &mut Vec<f32>) {
        out.clear();
        out.extend(self.x.iter().flat_map(|p| p.as_vec3().to_array()));
    }

    /// The triangles of an `n × n` grid of these points (a cloth made by [`Self::cloth`]) with per-vertex
    /// normals averaged over the faces around each point, as the renderer's surface ([`SurfaceVertex`]
    /// records of `color`), into `out` (resized). Nothing is written unless the system has `n²` points.
    pub fn grid_surface_f32(&self, n: usize, color: [f32; 3], out: &mut Vec<f32>) {
        out.clear();
        if n < 2 || n * n != self.len() {
            return;
        }
        let at = |i: usize, j: usize| self.x[j * n + i];
        let mut normals = vec![DVec3::ZERO; n * n];
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                // Two triangles a cell; their (area-weighted) normals summed into their corners.
                for tri in [[(i, j), (i + 1, j), (i + 1, j + 1)], [(i, j), (i + 1, j + 1), (i, j + 1)]] {
                    let [p, q, r] = tri.map(|(a, b)| at(a, b));
                    let face = (q - p).cross(r - p);
                    for (a, b) in tri {
                        normals[b * n + a] += face;
                    }
                }
            }
        }
        out.reserve(2 * (n - 1) * (n - 1) * 3 * crate::layout::SURFACE_VERTEX_FLOATS);
        for j in 0..n - 1 {
            for i in 0..n - 1 {
                for tri in [[(i, j), (i + 1, j), (i + 1, j + 1)], [(i, j), (i + 1, j + 1), (i, j + 1)]] {
                    for (a, b) in tri {
                        let v = SurfaceVertex {
                            position: at(a, b).as_vec3().to_array(),
                            normal: normals[b * n + a].normalize_or_zero().as_vec3().to_array(),
                            color,
                        };
                        let start = out.len();
                        out.resize(start + crate::layout::SURFACE_VERTEX_FLOATS, 0.0);
                        crate::layout::Record::write(&v, &mut out[start..]);
                    }
                }
            }
        }
    }
}
