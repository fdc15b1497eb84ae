//! A uniform grid over a box for neighbour search (the fluid's and the flock's): cells of the interaction
//! radius, filled by a counting sort each step, so the points within `r` of a point are among the 3×3(×3)
//! cells around it. Its arrays are sized once: rebuilding allocates nothing.

use glam::Vec3;

#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Grid {
    origin: Vec3,
    inv_cell: f32,
    dims: [usize; 3],
    /// `start[c]..start[c + 1]` indexes `order` for cell `c`.
    start: Vec<u32>,
    order: Vec<u32>,
    cell_of: Vec<u32>,
}

impl Grid {
    /// A grid of cells of side `cell` over the box `[lo, hi]` (a flat axis of the box gets one cell), for
    /// `n` points. Points outside the box are counted in its border cells.
    pub(crate) fn new(lo: Vec3, hi: Vec3, cell: f32, n: usize) -> Self {
        let dims = ((hi - lo) / cell).ceil().max(Vec3::ONE).to_array().map(|d| d as usize);
        let cells = dims[0] * dims[1] * dims[2];
        Self {
            origin: lo,
            inv_cell: 1.0 / cell,
            dims,
            start: vec![0; cells + 1],
            order: vec![0; n],
            cell_of: vec![0; n],
        }
    }

    fn coords(&self, p: Vec3) -> [usize; 3] {
        let c = ((p - self.origin) * self.inv_cell).floor().to_array();
        // NaN and −∞ cast to 0 and +∞ to usize::MAX: the clamp keeps every point in a cell.
        [0, 1, 2].map(|k| (c[k].max(0.0) as usize).min(self.dims[k] - 1))
    }

    fn index(&self, c: [usize; 3]) -> usize {
        (c[2] * self.dims[1] + c[1]) * self.dims[0] + c[0]
    }

    /// Sorts the points `(x[i], y[i], z[i])` into their cells (a counting sort: stable, by index).
    pub(crate) fn build(&mut self, x: &[f32], y: &[f32], z: &[f32]) {
        self.start.iter_mut().for_each(|s| *s = 0);
        for i in 0..x.len() {
            let c = self.index(self.coords(Vec3::new(x[i], y[i], z[i])));
            self.cell_of[i] = c as u32;
            self.start[c + 1] += 1;
        }
        for c in 1..self.start.len() {
            self.start[c] += self.start[c - 1];
        }
        // `start[c]` is used as the fill cursor of cell c, then restored by shifting back one cell.
        for i in 0..x.len() {
            let c = self.cell_of[i] as usize;
            self.order[self.start[c] as usize] = i as u32;
            self.start[c] += 1;
        }
        for c in (1..self.start.len()).rev() {
            self.start[c] = self.start[c - 1];
        }
        self.start[0] = 0;
    }

    /// Calls `f(j)` for every point in the cells around `p` (a superset of those within one cell side).
    pub(crate) fn around(&self, p: Vec3, mut f: impl FnMut(usize)) {
        let c = self.coords(p);
        let range = |k: usize| c[k].saturating_sub(1)..=(c[k] + 1).min(self.dims[k] - 1);
        for cz in range(2) {
            for cy in range(1) {
                let row = self.index([0, cy, cz]);
                let (a, b) = (row + *range(0).start(), row + *range(0).end());
                for &j in &self.order[self.start[a] as usize..self.start[b + 1] as usize] {
                    f(j as usize);
                }
            }
        }
    }
}
