//! A small position-based fluid in a 2D box (slide 2's "fluid"): the double density relaxation of Clavet,
//! Beaudoin and Poulin (*Particle-based viscoelastic fluid simulation*, SCA 2005), in the `x–y` plane.
//!
//! Each step: gravity on the velocities; viscous impulses between approaching neighbours; positions
//! predicted `x ← x + Δt v`; then each particle's density `ρ = Σ (1 − r/h)²` and near-density
//! `ρⁿ = Σ (1 − r/h)³` over the neighbours within `h`, pressures `P = k (ρ − ρ₀)` and `Pⁿ = kⁿ ρⁿ`, and
//! each pair pushed apart along their line by `D = Δt² (P (1 − r/h) + Pⁿ (1 − r/h)²)`, half to each; the
//! walls; and the velocity recovered from the displacement, `v = (x − x_prev)/Δt`. The near pressure is
//! always repulsive, so particles never clump (SPH's tensile instability), and the relaxation moves
//! positions directly, so the step is stable at frame-sized Δt where an explicit SPH would need 1/20 of it.

use super::grid::Grid;
use super::{MAX_COORDINATE, Rng, out_of_range, within};
use crate::AnimError;
use glam::Vec3;

crate::bounds::count_bound!(
    /// The most particles a fluid may have.
    MAX_FLUID_PARTICLES,
    FLUID_PARTICLES_RANGE = 20000
);

/// The fluid's material and the box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FluidParams {
    /// Interaction radius `h` (m).
    pub radius: f32,
    /// Rest density `ρ₀` (dimensionless: `Σ (1 − r/h)²` of a particle at rest spacing).
    pub rest_density: f32,
    /// `k` and `kⁿ` (m/s²).
    pub stiffness: f32,
    /// `kⁿ` (m/s²).
    pub near_stiffness: f32,
    /// Linear and quadratic viscosity `σ` (1/s) and `β` (s/m).
    pub viscosity: [f32; 2],
    /// Gravity (m/s², along −y).
    pub gravity: f32,
    /// The box: `x ∈ [−width/2, width/2]`, `y ∈ [0, height]` (m).
    pub width: f32,
    /// The box's height (m).
    pub height: f32,
}

impl Default for FluidParams {
    fn default() -> Self {
        Self {
            radius: 0.08,
            rest_density: 3.0,
            stiffness: 60.0,
            near_stiffness: 150.0,
            viscosity: [0.5, 0.5],
            gravity: 9.81,
            width: 2.0,
            height: 1.2,
        }
    }
}

/// Particles of a fluid in the box.
#[derive(Clone, Debug, PartialEq)]
pub struct Fluid {
    x: Vec<f32>,
    y: Vec<f32>,
    vx: Vec<f32>,
    vy: Vec<f32>,
    prev: (Vec<f32>, Vec<f32>),
    /// Each particle's density and near-density in the last relaxation.
    density: Vec<f32>,
    near: Vec<f32>,
    zeros: Vec<f32>,
    params: FluidParams,
    grid: Grid,
    dt: f32,
    time: f64,
    accumulator: crate::stepping::Accumulator,
}

impl FluidParams {
    /// # Errors
    /// A value out of range, named: `radius` in `[0.005, 1]`, `rest_density` in `[0, 100]`, `stiffness`
    /// and `near_stiffness` in `[0, 1e4]`, `viscosity` in `[0, 100]`, `gravity` within ±1e3, `width` and
    /// `height` in `[2·radius, 100]`.
    pub fn check(&self) -> Result<(), AnimError> {
        within("radius", self.radius, 0.005, 1.0, "[0.005, 1]")?;
        within("rest_density", self.rest_density, 0.0, 100.0, "[0, 100]")?;
        within("stiffness", self.stiffness, 0.0, 1e4, "[0, 1e4]")?;
        within("near_stiffness", self.near_stiffness, 0.0, 1e4, "[0, 1e4]")?;
        for v in self.viscosity {
            within("viscosity", v, 0.0, 100.0, "[0, 100]")?;
        }
        within("gravity", self.gravity, -1e3, 1e3, "[-1e3, 1e3]")?;
        within("width", self.width, 2.0 * self.radius, 100.0, "[2 radius, 100]")?;
        within("height", self.height, 2.0 * self.radius, 100.0, "[2 radius, 100]")
    }
}

fixed_step!(Fluid, "fluid");

impl Fluid {
    /// A dam break: `columns × rows` particles spaced `spacing` m in a block against the box's left wall,
    /// on its floor, each jittered by up to 5% of the spacing (from `seed`, so the block is not a perfect
    /// lattice), at rest; stepped `dt` s at a time.
    ///
    /// # Errors
    /// No particles or more than [`MAX_FLUID_PARTICLES`], `spacing` outside `[0.002, radius]` or a block
    /// that does not fit the box, `dt` outside `[1e-4, 0.05]`, or invalid `params`.
    pub fn dam_break(
        columns: usize,
        rows: usize,
        spacing: f32,
        params: FluidParams,
        dt: f32,
        seed: u64,
    ) -> Result<Self, AnimError> {
        params.check()?;
        let n = columns.saturating_mul(rows);
        if n == 0 || n > MAX_FLUID_PARTICLES {
            return Err(out_of_range("count", n as f32, FLUID_PARTICLES_RANGE));
        }
        within("spacing", spacing, 0.002, params.radius, "[0.002, radius]")?;
        within("dt", dt, 1e-4, 0.05, "[1e-4, 0.05]")?;
        let (w, h) = (columns as f32 * spacing, rows as f32 * spacing);
        if w > params.width || h > params.height {
            return Err(out_of_range("columns", columns as f32, "a block within the box"));
        }
        let mut rng = Rng::new(seed);
        let (mut x, mut y) = (Vec::with_capacity(n), Vec::with_capacity(n));
        for r in 0..rows {
            for c in 0..columns {
                x.push(-0.5 * params.width + (c as f32 + 0.5) * spacing + rng.range(-0.05, 0.05) * spacing);
                y.push((r as f32 + 0.5) * spacing + rng.range(-0.05, 0.05) * spacing);
            }
        }
        let grid = Grid::new(
            Vec3::new(-0.5 * params.width, 0.0, 0.0),
            Vec3::new(0.5 * params.width, params.height, 0.0),
            params.radius,
            n,
        );
        Ok(Self {
            vx: vec![0.0; n],
            vy: vec![0.0; n],
            prev: (x.clone(), y.clone()),
            density: vec![0.0; n],
            near: vec![0.0; n],
            zeros: vec![0.0; n],
            x,
            y,
            params,
            grid,
            dt,
            time: 0.0,
            accumulator: crate::stepping::Accumulator::default(),
        })
    }

    /// Changes the material from the next step (the box stays).
    ///
    /// # Errors
    /// As [`FluidParams::check`], or a different radius or box (they fix the grid); nothing changes then.
    pub fn set_params(&mut self, p: FluidParams) -> Result<(), AnimError> {
        p.check()?;
        if p.radius != self.params.radius || p.width != self.params.width || p.height != self.params.height {
            return Err(out_of_range("radius", p.radius, "the fluid's own radius and box"));
        }
        self.params = p;
        Ok(())
    }

    /// One step (see the module's documentation).
    pub fn step(&mut self) {
        let n = self.x.len();
        let dt = self.dt;
        let h = self.params.radius;
        for v in &mut self.vy {
            *v -= dt * self.params.gravity;
        }
        self.viscosity();
        for i in 0..n {
            self.prev.0[i] = self.x[i];
            self.prev.1[i] = self.y[i];
            self.x[i] += dt * self.vx[i];
            self.y[i] += dt * self.vy[i];
        }
        self.grid.build(&self.x, &self.y, &self.zeros);
        let (k, kn, rho0) = (self.params.stiffness, self.params.near_stiffness, self.params.rest_density);
        for i in 0..n {
            let (xi, yi) = (self.x[i], self.y[i]);
            let (mut rho, mut near) = (0.0f32, 0.0f32);
            let (x, y) = (&self.x, &self.y);
            self.grid.around(Vec3::new(xi, yi, 0.0), |j| {
                let r2 = (x[j] - xi) * (x[j] - xi) + (y[j] - yi) * (y[j] - yi);
                if j != i && r2 < h * h {
                    let q = 1.0 - r2.sqrt() / h;
                    rho += q * q;
                    near += q * q * q;
                }
            });
            self.density[i] = rho;
            self.near[i] = near;
            let (p, pn) = (k * (rho - rho0), kn * near);
            let (mut dx, mut dy) = (0.0f32, 0.0f32);
            let (x, y) = (&mut self.x, &mut self.y);
            // Neighbours are moved as the loop goes (Gauss–Seidel, as in the paper): the grid's cells are
            // those of the predicted positions, within one cell of the moves.
            let mut push = |j: usize| {
                let (ex, ey) = (x[j] - xi, y[j] - yi);
                let r2 = ex * ex + ey * ey;
                if j != i && r2 < h * h && r2 > 1e-12 {
                    let r = r2.sqrt();
                    let q = 1.0 - r / h;
                    let d = dt * dt * (p * q + pn * q * q) * 0.5 / r;
                    x[j] += d * ex;
                    y[j] += d * ey;
                    dx -= d * ex;
                    dy -= d * ey;
                }
            };
            self.grid.around(Vec3::new(xi, yi, 0.0), &mut push);
            self.x[i] += dx;
            self.y[i] += dy;
        }
        let (lo, hi, top) = (-0.5 * self.params.width, 0.5 * self.params.width, self.params.height);
        for i in 0..n {
            // The walls: back inside; the step's velocity then has no component into the wall.
            self.x[i] = self.x[i].clamp(lo, hi);
            self.y[i] = self.y[i].clamp(0.0, top);
            self.vx[i] = (self.x[i] - self.prev.0[i]) / dt;
            self.vy[i] = (self.y[i] - self.prev.1[i]) / dt;
            if !(self.vx[i].is_finite() && self.vy[i].is_finite() && self.x[i].abs() <= MAX_COORDINATE) {
                // Not reachable from a sound state (every move is bounded by the box); kept so that a
                // fault can never spread NaN to the neighbours.
                (self.x[i], self.y[i], self.vx[i], self.vy[i]) = (self.prev.0[i], self.prev.1[i], 0.0, 0.0);
            }
        }
        self.time += f64::from(dt);
    }

    /// Viscous impulses between approaching neighbours (on the velocities, before the prediction).
    fn viscosity(&mut self) {
        let [sigma, beta] = self.params.viscosity;
        if sigma == 0.0 && beta == 0.0 {
            return;
        }
        let (h, dt) = (self.params.radius, self.dt);
        self.grid.build(&self.x, &self.y, &self.zeros);
        for i in 0..self.x.len() {
            let (xi, yi) = (self.x[i], self.y[i]);
            let (x, y) = (&self.x, &self.y);
            let (vx, vy) = (&mut self.vx, &mut self.vy);
            self.grid.around(Vec3::new(xi, yi, 0.0), |j| {
                let (ex, ey) = (x[j] - xi, y[j] - yi);
                let r2 = ex * ex + ey * ey;
                if j > i && r2 < h * h && r2 > 1e-12 {
                    let r = r2.sqrt();
                    let (ux, uy) = (ex / r, ey / r);
                    let u = (vx[i] - vx[j]) * ux + (vy[i] - vy[j]) * uy;
                    if u > 0.0 {
                        let m = 0.5 * dt * (1.0 - r / h) * (sigma * u + beta * u * u);
                        vx[i] -= m * ux;
                        vy[i] -= m * uy;
                        vx[j] += m * ux;
                        vy[j] += m * uy;
                    }
                }
            });
        }
    }

    /// How many particles.
    #[must_use]
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are none (never: a fluid has at least one).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// The material and the box.
    #[must_use]
    pub fn params(&self) -> FluidParams {
        self.params
    }

    /// Simulated seconds.
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// The step (s).
    #[must_use]
    pub fn dt(&self) -> f32 {
        self.dt
    }

    /// Particle `i`'s position and velocity (in the `x–y` plane), if it exists.
    #[must_use]
    pub fn particle(&self, i: usize) -> Option<([f32; 2], [f32; 2])> {
        (i < self.len()).then(|| ([self.x[i], self.y[i]], [self.vx[i], self.vy[i]]))
    }

    /// Each particle's density `ρ` in the last step's relaxation (before its push).
    #[must_use]
    pub fn densities(&self) -> &[f32] {
        &self.density
    }

    /// The mean of [`Self::densities`] (0 before the first step), to compare with the rest density.
    #[must_use]
    pub fn mean_density(&self) -> f64 {
        if self.density.is_empty() {
            return 0.0;
        }
        self.density.iter().map(|&d| f64::from(d)).sum::<f64>() / self.density.len() as f64
    }

    /// `Σ ½|v|²` (per unit mass) and `Σ g y`: kinetic and potential energy per unit mass (J/kg).
    #[must_use]
    pub fn energy(&self) -> (f64, f64) {
        let k = (0..self.len()).map(|i| 0.5 * f64::from(self.vx[i] * self.vx[i] + self.vy[i] * self.vy[i])).sum();
        let g = self.y.iter().map(|y| f64::from(self.params.gravity) * f64::from(*y)).sum();
        (k, g)
    }

    /// The kinetic and potential energy together (J/kg, summed over the particles): it only falls, spent by
    /// viscosity, the walls and the position-based relaxation itself.
    #[must_use]
    pub fn total_energy(&self) -> f64 {
        let (k, g) = self.energy();
        k + g
    }

    /// Writes each particle as [`super::INSTANCE_FLOATS`] floats — position (z = 0), diameter `0.6 h`, and
    /// a colour from deep to light blue as its speed goes from 0 to 2 m/s — into `out`; returns how many.
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when `out` is too short.
    pub fn write_instances(&self, out: &mut [f32]) -> Result<usize, AnimError> {
        crate::layout::write_records(out, self.len(), |i| {
            let s = ((self.vx[i] * self.vx[i] + self.vy[i] * self.vy[i]).sqrt() * 0.5).min(1.0);
            crate::layout::ParticleInstance {
                position: [self.x[i], self.y[i], 0.0],
                diameter: 0.6 * self.params.radius,
                color: [0.02 + 0.5 * s, 0.18 + 0.55 * s, 0.55 + 0.4 * s, 1.0],
            }
        })
    }
}
