//! Elastic objects (slide 2) as mass–spring systems: a cloth sheet and a jelly cube, point masses joined by
//! structural, shear and bending springs with damping, under gravity, above a ground, some points pinned.
//!
//! Forces on each point: gravity `m g`, air drag `−c_air v`, and for each spring between `a` and `b`
//! (rest length `L`, stiffness `k`, damping `c`): `F_a = −(k (|d| − L) + c (v_a − v_b)·d̂) d̂`, `F_b = −F_a`,
//! with `d = x_a − x_b`. Three integrators, each one force evaluation a step:
//! - [`Integrator::ExplicitEuler`]: `x ← x + Δt v`, `v ← v + Δt a(x, v)` (both from the old state). For an
//!   undamped spring it multiplies the energy by exactly `1 + ω²Δt²` each step: it always blows up, sooner as
//!   the stiffness or `Δt` grows.
//! - [`Integrator::SemiImplicitEuler`] (symplectic): `v ← v + Δt a(x, v)`, then `x ← x + Δt v` with the new
//!   `v`. Its energy oscillates around the true value instead of growing; stable while `ω Δt < 2`.
//! - [`Integrator::Verlet`] (Störmer–Verlet, positions only): `x ← 2x − x_prev + Δt² a(x, v)`, with
//!   `v = (x − x_prev)/Δt` for the damping; the same stability bound, second order in the positions.
//!
//! A step that would leave the state non-finite or beyond [`crate::stepping::MAX_STATE`] is not taken
//! ([`Stepped::Diverged`], [`crate::stepping`]'s one rule): a page shows the blow-up and resets instead of
//! drawing NaN.

mod presets;
mod surface;

pub use crate::stepping::Stepped;

use crate::bounds::{count_bound, finite_vector, out_of_range, symmetric_bound};
use glam::DVec3;

symmetric_bound!(
    /// The largest coordinate (m) a point may be given (a start position, a pinned point, the ground).
    MAX_COORDINATE,
    COORDINATE_RANGE = 1e6
);
/// The share of the structural stiffness a shear spring has in [`Material::with_stiffness`].
pub const SHEAR_RATIO: f64 = 0.5;
/// The share of the structural stiffness a bending spring has in [`Material::with_stiffness`].
pub const BEND_RATIO: f64 = 0.1;
count_bound!(
    /// The most points a system may have (a 64 × 64 cloth is 4,096; a 16³ jelly 4,096).
    MAX_POINTS,
    POINTS_RANGE = 65536
);

/// How the points are advanced in time (see the module's documentation).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integrator {
    /// Position and velocity from the old state: energy grows by `1 + ω²Δt²` a step.
    ExplicitEuler,
    /// Velocity first, then position with the new velocity: symplectic.
    SemiImplicitEuler,
    /// Position Verlet: `x ← 2x − x_prev + Δt² a`.
    Verlet,
}

/// The three families of springs, each with its own stiffness.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SpringKind {
    /// Between neighbours along the grid's axes: resists stretching.
    Structural,
    /// Across the diagonals: resists shearing.
    Shear,
    /// Between points two apart along an axis: resists bending (folding).
    Bend,
}

/// A spring between points `a` and `b`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spring {
    /// One end.
    pub a: u32,
    /// The other end.
    pub b: u32,
    /// Rest length (m).
    pub rest: f64,
    /// Which family (and so which stiffness) it belongs to.
    pub kind: SpringKind,
}

/// The material: stiffness per family (N/m), damping along the springs (N·s/m) and air drag (N·s/m per
/// point), gravity (m/s², along −y), and the ground's height (m; points stay above it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    /// Stiffness of structural, shear and bending springs.
    pub stiffness: [f64; 3],
    /// Damping along every spring.
    pub damping: f64,
    /// Drag on every point's velocity.
    pub drag: f64,
    /// Gravity.
    pub gravity: f64,
    /// The ground's height, or `None` for no ground.
    pub ground: Option<f64>,
}

impl Material {
    /// The default material with structural stiffness `k` (N/m), shear `SHEAR_RATIO · k` and bending
    /// `BEND_RATIO · k`: a cloth resists stretching most, folding least.
    #[must_use]
    pub fn with_stiffness(k: f64) -> Self {
        Self { stiffness: [k, SHEAR_RATIO * k, BEND_RATIO * k], ..Self::default() }
    }
}

impl Default for Material {
    fn default() -> Self {
        // For points of a few grams (a 0.5 kg cloth of 16 × 16): spring damping and drag are integrated
        // explicitly by every rule here, so their rates c/m times Δt must stay well under 2.
        Self { stiffness: [400.0, 200.0, 40.0], damping: 0.01, drag: 0.002, gravity: 9.81, ground: Some(-2.0) }
    }
}

/// Point masses and springs.
#[derive(Clone, Debug)]
pub struct SpringSystem {
    x: Vec<DVec3>,
    v: Vec<DVec3>,
    /// Verlet's previous positions.
    prev: Vec<DVec3>,
    mass: f64,
    pinned: Vec<bool>,
    springs: Vec<Spring>,
    material: Material,
    integrator: Integrator,
    /// Scratch: forces of the current step (kept to allocate nothing per step).
    force: Vec<DVec3>,
    /// Scratch: the step's new positions, velocities and previous positions, swapped in when sound.
    next: (Vec<DVec3>, Vec<DVec3>, Vec<DVec3>),
    /// Wall time owed to [`Self::advance`].
    accumulator: crate::stepping::Accumulator,
}

/// Two systems are equal when their state, masses, springs, material and integrator are (the scratch
/// buffers are not part of the state).
impl PartialEq for SpringSystem {
    fn eq(&self, o: &Self) -> bool {
        self.x == o.x
            && self.v == o.v
            && self.prev == o.prev
            && self.mass == o.mass
            && self.pinned == o.pinned
            && self.springs == o.springs
            && self.material == o.material
            && self.integrator == o.integrator
    }
}

impl SpringSystem {
    /// Points at `positions` (each of `mass` kg, at rest) joined by `springs`.
    ///
    /// # Errors
    /// [`crate::AnimError::OutOfRange`] for no points or more than [`MAX_POINTS`], a position that is not
    /// finite or beyond [`MAX_COORDINATE`], a mass outside `[1e-6, 1e6]`, a spring whose end is not a point
    /// or whose ends coincide, or a material value that is negative or not finite.
    pub fn new(
        positions: &[DVec3],
        mass: f64,
        springs: &[Spring],
        material: Material,
        integrator: Integrator,
    ) -> Result<Self, crate::AnimError> {
        if positions.is_empty() || positions.len() > MAX_POINTS {
            return Err(out_of_range("positions", positions.len() as f64, POINTS_RANGE));
        }
        finite_vector("positions", positions.iter().flat_map(|p| p.to_array()), MAX_COORDINATE, COORDINATE_RANGE)?;
        if !(mass.is_finite() && (1e-6..=1e6).contains(&mass)) {
            return Err(out_of_range("mass", mass, "[1e-6, 1e6]"));
        }
        for s in springs {
            let n = positions.len() as u32;
            if s.a >= n || s.b >= n {
                return Err(out_of_range("springs", f64::from(s.a.max(s.b)), "point indices"));
            }
            if !(s.rest.is_finite() && s.rest > 0.0) {
                return Err(out_of_range("springs", s.rest, "a positive rest length"));
            }
        }
        check_material(&material)?;
        let n = positions.len();
        Ok(Self {
            x: positions.to_vec(),
            v: vec![DVec3::ZERO; n],
            prev: positions.to_vec(),
            mass,
            pinned: vec![false; n],
            springs: springs.to_vec(),
            material,
            integrator,
            force: vec![DVec3::ZERO; n],
            next: (vec![DVec3::ZERO; n], vec![DVec3::ZERO; n], vec![DVec3::ZERO; n]),
            accumulator: crate::stepping::Accumulator::default(),
        })
    }

    /// The number of points.
    #[must_use]
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Never true: a system has at least one point.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// The points' positions.
    #[must_use]
    pub fn positions(&self) -> &[DVec3] {
        &self.x
    }

    /// The points' velocities (Verlet: `(x − x_prev)/Δt` of the last step).
    #[must_use]
    pub fn velocities(&self) -> &[DVec3] {
        &self.v
    }

    /// The springs.
    #[must_use]
    pub fn springs(&self) -> &[Spring] {
        &self.springs
    }

    /// Whether point `i` is pinned (held where it is).
    #[must_use]
    pub fn is_pinned(&self, i: usize) -> bool {
        self.pinned.get(i).copied().unwrap_or(false)
    }

    /// The material.
    #[must_use]
    pub fn material(&self) -> Material {
        self.material
    }

    /// Changes the material (stiffness, damping, gravity, ground) from the next step on.
    ///
    /// # Errors
    /// [`crate::AnimError::OutOfRange`] for a negative or non-finite value; nothing changes then.
    pub fn set_material(&mut self, material: Material) -> Result<(), crate::AnimError> {
        check_material(&material)?;
        self.material = material;
        Ok(())
    }

    /// Pins point `i` at `at` (it stays there, at rest: a dragged point), or releases it (`None`).
    ///
    /// # Errors
    /// [`crate::AnimError::OutOfRange`] for an index that is not a point's or a position beyond
    /// [`MAX_COORDINATE`].
    pub fn pin(&mut self, i: usize, at: Option<DVec3>) -> Result<(), crate::AnimError> {
        if i >= self.len() {
            return Err(out_of_range("i", i as f64, "a point index"));
        }
        match at {
            Some(p) => {
                finite_vector("at", p.to_array(), MAX_COORDINATE, COORDINATE_RANGE)?;
                self.pinned[i] = true;
                self.x[i] = p;
                self.prev[i] = p;
                self.v[i] = DVec3::ZERO;
            }
            None => self.pinned[i] = false,
        }
        Ok(())
    }

    /// Lets point `i` go moving at `velocity` (m/s): a thrown point, the pointer's velocity when it let go.
    /// Verlet carries no velocity, only the previous position: it is set to `x − velocity·dt`, so that a step
    /// of `dt` starts the point at `velocity` under every integrator alike.
    ///
    /// # Errors
    /// [`crate::AnimError::OutOfRange`] for an index that is not a point's, a velocity not finite or beyond
    /// [`crate::stepping::MAX_STATE`], or `dt` outside `[1e-9, 0.1]` (the steps' own range); nothing changes then.
    pub fn release(&mut self, i: usize, velocity: DVec3, dt: f64) -> Result<(), crate::AnimError> {
        if i >= self.len() {
            return Err(out_of_range("i", i as f64, "a point index"));
        }
        finite_vector("velocity", velocity.to_array(), crate::stepping::MAX_STATE, crate::stepping::STATE_RANGE)?;
        if !(dt.is_finite() && (1e-9..=0.1).contains(&dt)) {
            return Err(out_of_range("dt", dt, "[1e-9, 0.1]"));
        }
        self.pinned[i] = false;
        self.v[i] = velocity;
        self.prev[i] = self.x[i] - velocity * dt;
        Ok(())
    }

    fn accumulate_forces(&mut self) {
        let m = self.material;
        let g = DVec3::new(0.0, -m.gravity * self.mass, 0.0);
        for (f, v) in self.force.iter_mut().zip(&self.v) {
            *f = g - *v * m.drag;
        }
        for s in &self.springs {
            let (a, b) = (s.a as usize, s.b as usize);
            let d = self.x[a] - self.x[b];
            let len = d.length();
            // Coincident ends have no direction: the spring pushes nowhere this step (it cannot be at rest
            // length 0, `new` refuses that, so the next step separates them through their neighbours).
            if len <= 1e-12 {
                continue;
            }
            let dir = d / len;
            let k = m.stiffness[s.kind as usize];
            let magnitude = k * (len - s.rest) + m.damping * (self.v[a] - self.v[b]).dot(dir);
            let f = dir * magnitude;
            self.force[a] -= f;
            self.force[b] += f;
        }
    }

    /// Runs the steps of `params.dt` that `elapsed` seconds of wall time owe ([`crate::stepping`]'s one
    /// accumulator, at most `params.max_steps_per_advance`), each split into `params.substeps`; stops at a
    /// step that would diverge (the state is the one before it, and the time owed is dropped).
    ///
    /// # Errors
    /// As [`crate::stepping::Accumulator::due`] and [`StepParams::check`](crate::stepping::StepParams::check),
    /// and a sub-step outside [`Self::step`]'s range.
    pub fn advance(
        &mut self,
        elapsed: f64,
        params: &crate::stepping::StepParams,
    ) -> Result<crate::stepping::Advanced, crate::AnimError> {
        params.check()?;
        let h = params.substep_dt();
        if !(h.is_finite() && (1e-9..=0.1).contains(&h)) {
            return Err(out_of_range("dt", h, "[1e-9, 0.1]"));
        }
        let due = self.accumulator.due(elapsed, params)?;
        for k in 0..due {
            for _ in 0..params.substeps {
                if self.step(h)? == Stepped::Diverged {
                    self.accumulator = crate::stepping::Accumulator::default();
                    return Ok(crate::stepping::Advanced { steps: k, diverged: true });
                }
            }
        }
        Ok(crate::stepping::Advanced { steps: due, diverged: false })
    }

    /// Advances by `dt` seconds.
    ///
    /// # Errors
    /// [`crate::AnimError::OutOfRange`] for a `dt` outside `[1e-9, 0.1]`. A blow-up is not an error of the
    /// caller: it returns [`Stepped::Diverged`] and leaves the state as it was.
    pub fn step(&mut self, dt: f64) -> Result<Stepped, crate::AnimError> {
        if !(dt.is_finite() && (1e-9..=0.1).contains(&dt)) {
            return Err(out_of_range("dt", dt, "[1e-9, 0.1]"));
        }
        self.accumulate_forces();
        let inv_m = 1.0 / self.mass;
        // The step is written into the scratch buffers and swapped in only when it is sound: a blow-up
        // leaves the state as it was, and a steady step copies and allocates nothing.
        let ground = self.material.ground;
        for i in 0..self.len() {
            let (x, v, prev) = (self.x[i], self.v[i], self.prev[i]);
            let (mut nx, mut nv, mut np) = (x, v, prev);
            if !self.pinned[i] {
                let a = self.force[i] * inv_m;
                match self.integrator {
                    Integrator::ExplicitEuler => {
                        nx = x + v * dt;
                        nv = v + a * dt;
                    }
                    Integrator::SemiImplicitEuler => {
                        nv = v + a * dt;
                        nx = x + nv * dt;
                    }
                    Integrator::Verlet => {
                        nx = x * 2.0 - prev + a * (dt * dt);
                        np = x;
                        nv = (nx - x) / dt;
                    }
                }
                if let Some(g) = ground
                    && nx.y < g
                {
                    // Inelastic contact with friction: the point is put back on the ground and loses its
                    // downward and most of its sideways speed.
                    nx.y = g;
                    nv = DVec3::new(nv.x * 0.5, nv.y.max(0.0), nv.z * 0.5);
                    np = nx - nv * dt;
                }
            }
            self.next.0[i] = nx;
            self.next.1[i] = nv;
            self.next.2[i] = np;
        }
        // Speeds within the bound too, so that the energy stays finite.
        let next = self.next.0.iter().chain(&self.next.1).flat_map(|p| p.to_array());
        if crate::stepping::is_bounded(next) {
            std::mem::swap(&mut self.x, &mut self.next.0);
            std::mem::swap(&mut self.v, &mut self.next.1);
            std::mem::swap(&mut self.prev, &mut self.next.2);
            Ok(Stepped::Ok)
        } else {
            Ok(Stepped::Diverged)
        }
    }

    /// The index of the point nearest `p` (the first of equals), for picking a point to drag.
    #[must_use]
    pub fn nearest(&self, p: DVec3) -> usize {
        let mut best = (0, f64::INFINITY);
        for (i, x) in self.x.iter().enumerate() {
            let d = x.distance_squared(p);
            if d < best.1 {
                best = (i, d);
            }
        }
        best.0
    }

    /// The mass of each point (kg).
    #[must_use]
    pub fn point_mass(&self) -> f64 {
        self.mass
    }

    /// An upper bound of the fastest vibration's angular frequency (rad/s): `√(2 max_i Σ_j k_ij / m)`, the
    /// Gershgorin bound of the stiffness matrix (each spring's 3 × 3 block `k d̂ d̂ᵀ` has norm `k`, and a
    /// row of blocks sums to at most twice a point's total stiffness). The symplectic integrators are
    /// stable for `ω Δt < 2` (without damping), so this bound times `Δt` below 2 is enough.
    #[must_use]
    pub fn frequency_bound(&self) -> f64 {
        let mut total = vec![0.0; self.len()];
        for s in &self.springs {
            let k = self.material.stiffness[s.kind as usize];
            total[s.a as usize] += k;
            total[s.b as usize] += k;
        }
        (2.0 * total.iter().fold(0.0f64, |a, &b| a.max(b)) / self.mass).sqrt()
    }

    /// How much one undamped explicit Euler step enlarges a vibration of angular frequency `omega`
    /// (rad/s) with step `dt` (s): the modulus of its eigenvalues `1 ± iωΔt`, `√(1 + ω²Δt²)`, always above 1
    /// (the energy, a square, grows by its square each step). Why explicit Euler is stable for no `Δt`.
    #[must_use]
    pub fn explicit_euler_growth(omega: f64, dt: f64) -> f64 {
        (omega * dt).hypot(1.0)
    }

    /// `(kinetic, spring, gravity)` energy (J; gravity's zero at y = 0).
    #[must_use]
    pub fn energy(&self) -> (f64, f64, f64) {
        let kinetic: f64 = self.v.iter().map(|v| 0.5 * self.mass * v.length_squared()).sum();
        let spring: f64 = self
            .springs
            .iter()
            .map(|s| {
                let stretch = (self.x[s.a as usize] - self.x[s.b as usize]).length() - s.rest;
                0.5 * self.material.stiffness[s.kind as usize] * stretch * stretch
            })
            .sum();
        let gravity: f64 = self.x.iter().map(|p| self.mass * self.material.gravity * p.y).sum();
        (kinetic, spring, gravity)
    }
}

fn check_material(m: &Material) -> Result<(), crate::AnimError> {
    for (name, v) in [
        ("stiffness", m.stiffness[0]),
        ("stiffness", m.stiffness[1]),
        ("stiffness", m.stiffness[2]),
        ("damping", m.damping),
        ("drag", m.drag),
        ("gravity", m.gravity),
    ] {
        if !(v.is_finite() && (0.0..=1e9).contains(&v)) {
            return Err(out_of_range(name, v, "[0, 1e9]"));
        }
    }
    if let Some(g) = m.ground
        && !(g.is_finite() && g.abs() <= MAX_COORDINATE)
    {
        return Err(out_of_range("ground", g, COORDINATE_RANGE));
    }
    Ok(())
}
