//! A crowd as boids (Reynolds, *Flocks, herds and schools*, SIGGRAPH 1987; slide 2's "crowd"): each agent
//! steers by what it sees within its perception radius — **separation** (away from those too close,
//! weighted `1/d`), **alignment** (towards their mean velocity), **cohesion** (towards their centre) — and
//! away from spherical **obstacles** ahead of it and the walls of its box; its speed is kept within
//! `[min, max]` and its orientation is the quaternion that turns the body's forward axis `+z` onto its
//! velocity with its `+y` as close to the world's up as that allows (no roll: wings level).

use super::grid::Grid;
use super::{MAX_COORDINATE, Rng, within};
use crate::AnimError;
use glam::{Mat3, Quat, Vec3};

crate::bounds::count_bound!(
    /// The most agents a flock may have.
    MAX_AGENTS,
    AGENTS_RANGE = 20000
);
/// The flock's step unless given (s): 60 Hz, one step a 60 Hz frame.
pub const DEFAULT_DT: f64 = 1.0 / 60.0;
/// The most obstacles.
pub const MAX_OBSTACLES: usize = 4;

/// How the agents steer.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlockParams {
    /// How far an agent sees (m).
    pub perception: f32,
    /// Closer than this (m), separation pushes.
    pub separation_radius: f32,
    /// The three rules' weights (1/s²-ish: each rule's steering is its vector times its weight).
    pub separation: f32,
    /// Alignment's weight.
    pub alignment: f32,
    /// Cohesion's weight.
    pub cohesion: f32,
    /// Obstacle and wall avoidance's weight.
    pub avoidance: f32,
    /// Speed bounds (m/s), `0 < min ≤ max`.
    pub speed: [f32; 2],
    /// The most steering acceleration (m/s²).
    pub max_force: f32,
    /// The box the agents keep to: `[−half, half]` on each axis (m).
    pub half: Vec3,
    /// Spheres to avoid: centre and radius (m); an unused slot has radius 0.
    pub obstacles: [(Vec3, f32); MAX_OBSTACLES],
}

impl Default for FlockParams {
    fn default() -> Self {
        Self {
            perception: 0.6,
            separation_radius: 0.25,
            separation: 6.0,
            alignment: 2.0,
            cohesion: 1.0,
            avoidance: 12.0,
            speed: [0.8, 1.6],
            max_force: 6.0,
            half: Vec3::new(3.0, 1.5, 3.0),
            obstacles: [
                (Vec3::new(0.0, 0.0, 0.0), 0.7),
                (Vec3::new(1.8, -0.3, -1.2), 0.5),
                (Vec3::ZERO, 0.0),
                (Vec3::ZERO, 0.0),
            ],
        }
    }
}

impl FlockParams {
    /// # Errors
    /// A value out of range, named: `perception` in `[0.01, 100]`, `separation_radius` in
    /// `[0, perception]`, the weights in `[0, 1e3]`, `speed` `0.001 ≤ min ≤ max ≤ 1e3`, `max_force` in
    /// `[0.001, 1e4]`, `half` in `[0.1, 1e4]`, an obstacle's radius in `[0, 1e4]` and centre within ±1e6.
    pub fn check(&self) -> Result<(), AnimError> {
        within("perception", self.perception, 0.01, 100.0, "[0.01, 100]")?;
        within("separation_radius", self.separation_radius, 0.0, self.perception, "[0, perception]")?;
        for (name, w) in [
            ("separation", self.separation),
            ("alignment", self.alignment),
            ("cohesion", self.cohesion),
            ("avoidance", self.avoidance),
        ] {
            within(name, w, 0.0, 1e3, "[0, 1e3]")?;
        }
        within("speed", self.speed[0], 1e-3, 1e3, "[0.001, 1e3]")?;
        within("speed", self.speed[1], self.speed[0], 1e3, "[speed min, 1e3]")?;
        within("max_force", self.max_force, 1e-3, 1e4, "[0.001, 1e4]")?;
        for c in self.half.to_array() {
            within("half", c, 0.1, 1e4, "[0.1, 1e4]")?;
        }
        for (c, r) in self.obstacles {
            within("obstacle", r, 0.0, 1e4, "[0, 1e4]")?;
            for k in c.to_array() {
                within("obstacle", k, -MAX_COORDINATE, MAX_COORDINATE, super::COORDINATE_RANGE)?;
            }
        }
        Ok(())
    }
}

/// A flock of agents in a box.
#[derive(Clone, Debug, PartialEq)]
pub struct Flock {
    x: Vec<f32>,
    y: Vec<f32>,
    z: Vec<f32>,
    vx: Vec<f32>,
    vy: Vec<f32>,
    vz: Vec<f32>,
    /// Scratch: each agent's steering this step (all computed from the same state, then applied).
    steer: Vec<Vec3>,
    params: FlockParams,
    grid: Grid,
    dt: f32,
    time: f64,
    accumulator: crate::stepping::Accumulator,
}

/// `v` shortened to at most `max`.
fn clamp_length(v: Vec3, max: f32) -> Vec3 {
    let l2 = v.length_squared();
    if l2 > max * max { v * (max / l2.sqrt()) } else { v }
}

fixed_step!(Flock, "flock");

impl Flock {
    /// `n` agents at uniformly random places in the box (outside the obstacles) flying in random
    /// directions at the middle of the speed range, from `seed`; stepped `dt` s at a time.
    ///
    /// # Errors
    /// `n` outside `[1, MAX_AGENTS]`, `dt` outside `[1e-4, 0.1]`, or invalid `params`.
    pub fn new(n: usize, params: FlockParams, dt: f32, seed: u64) -> Result<Self, AnimError> {
        params.check()?;
        if n == 0 || n > MAX_AGENTS {
            return Err(AnimError::OutOfRange { name: "count", value: n as f64, range: AGENTS_RANGE });
        }
        within("dt", dt, 1e-4, 0.1, "[1e-4, 0.1]")?;
        let mut rng = Rng::new(seed);
        let mut s = Self {
            x: Vec::with_capacity(n),
            y: Vec::with_capacity(n),
            z: Vec::with_capacity(n),
            vx: Vec::with_capacity(n),
            vy: Vec::with_capacity(n),
            vz: Vec::with_capacity(n),
            steer: vec![Vec3::ZERO; n],
            params,
            grid: Grid::new(-params.half, params.half, params.perception, n),
            dt,
            time: 0.0,
            accumulator: crate::stepping::Accumulator::default(),
        };
        let speed = 0.5 * (params.speed[0] + params.speed[1]);
        while s.x.len() < n {
            let p = Vec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)) * params.half;
            // A direction uniform on the sphere (z uniform in [−1, 1], angle uniform).
            let (cz, phi) = (rng.range(-1.0, 1.0), core::f32::consts::TAU * rng.unit());
            let r = (1.0 - cz * cz).max(0.0).sqrt();
            let v = Vec3::new(r * phi.cos(), r * phi.sin(), cz) * speed;
            if params.obstacles.iter().any(|&(c, rad)| (p - c).length() < rad) {
                continue;
            }
            s.x.push(p.x);
            s.y.push(p.y);
            s.z.push(p.z);
            s.vx.push(v.x);
            s.vy.push(v.y);
            s.vz.push(v.z);
        }
        Ok(s)
    }

    /// Changes how the agents steer from the next step (the box and perception stay: they fix the grid).
    ///
    /// # Errors
    /// As [`FlockParams::check`], or a different perception or box; nothing changes then.
    pub fn set_params(&mut self, p: FlockParams) -> Result<(), AnimError> {
        p.check()?;
        if p.perception != self.params.perception || p.half != self.params.half {
            return Err(AnimError::OutOfRange {
                name: "perception",
                value: f64::from(p.perception),
                range: "the flock's own perception and box",
            });
        }
        self.params = p;
        Ok(())
    }

    fn position(&self, i: usize) -> Vec3 {
        Vec3::new(self.x[i], self.y[i], self.z[i])
    }

    fn velocity(&self, i: usize) -> Vec3 {
        Vec3::new(self.vx[i], self.vy[i], self.vz[i])
    }

    /// The steering of agent `i` from the present state.
    fn steering(&self, i: usize) -> Vec3 {
        let p = &self.params;
        let (pi, vi) = (self.position(i), self.velocity(i));
        let (mut count, mut sum_v, mut sum_p, mut away) = (0u32, Vec3::ZERO, Vec3::ZERO, Vec3::ZERO);
        let r2 = p.perception * p.perception;
        self.grid.around(pi, |j| {
            if j == i {
                return;
            }
            let d = pi - self.position(j);
            let d2 = d.length_squared();
            if d2 < r2 {
                count += 1;
                sum_v += self.velocity(j);
                sum_p += self.position(j);
                if d2 < p.separation_radius * p.separation_radius && d2 > 1e-12 {
                    // 1/d along the unit direction: d / d².
                    away += d / d2;
                }
            }
        });
        let mut a = p.separation * away * p.separation_radius;
        if count > 0 {
            let n = count as f32;
            a += p.alignment * (sum_v / n - vi) + p.cohesion * (sum_p / n - pi);
        }
        // Obstacles within one perception of the surface push along their normal, harder the closer.
        for &(c, rad) in &p.obstacles {
            if rad <= 0.0 {
                continue;
            }
            let d = pi - c;
            let dist = d.length();
            let gap = dist - rad;
            if gap < p.perception && dist > 1e-6 {
                a += p.avoidance * (1.0 - gap.max(0.0) / p.perception) * (d / dist) * p.speed[1];
            }
        }
        // The walls likewise, from within one perception of each.
        for k in 0..3 {
            let (pk, h) = (pi[k], p.half[k]);
            let near = |gap: f32| (1.0 - gap.max(0.0) / p.perception).max(0.0);
            a[k] += p.avoidance * p.speed[1] * (near(pk + h) - near(h - pk));
        }
        clamp_length(a, p.max_force)
    }

    /// One step: every agent's steering from the same state, then semi-implicit Euler with the speed kept
    /// in its bounds; an agent inside an obstacle or out of the box is put back on its surface (the
    /// steering makes this rare; the invariant is then exact).
    pub fn step(&mut self) {
        self.grid.build(&self.x, &self.y, &self.z);
        for i in 0..self.x.len() {
            self.steer[i] = self.steering(i);
        }
        let p = self.params;
        for i in 0..self.x.len() {
            let mut v = self.velocity(i) + self.steer[i] * self.dt;
            let s = v.length();
            v = if s > 1e-6 { v * (s.clamp(p.speed[0], p.speed[1]) / s) } else { Vec3::Z * p.speed[0] };
            let mut x = (self.position(i) + v * self.dt).clamp(-p.half, p.half);
            for &(c, rad) in &p.obstacles {
                let d = x - c;
                let dist = d.length();
                if rad > 0.0 && dist < rad {
                    let n = if dist > 1e-6 { d / dist } else { Vec3::Y };
                    x = c + n * rad;
                    // Slide along the surface: no speed into it (the speed bound is restored next step).
                    let inward = v.dot(n).min(0.0);
                    v -= n * inward;
                }
            }
            (self.x[i], self.y[i], self.z[i]) = (x.x, x.y, x.z);
            (self.vx[i], self.vy[i], self.vz[i]) = (v.x, v.y, v.z);
        }
        self.time += f64::from(self.dt);
    }

    /// How many agents.
    #[must_use]
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are none (never).
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// The steering parameters.
    #[must_use]
    pub fn params(&self) -> FlockParams {
        self.params
    }

    /// Simulated seconds.
    #[must_use]
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Agent `i`'s position and velocity, if it exists.
    #[must_use]
    pub fn agent(&self, i: usize) -> Option<(Vec3, Vec3)> {
        (i < self.len()).then(|| (self.position(i), self.velocity(i)))
    }

    /// The flock's order parameter `|Σ v̂| / n`: 1 when all fly the same way, about `1/√n` at random.
    #[must_use]
    pub fn polarization(&self) -> f32 {
        let sum: Vec3 = (0..self.len()).map(|i| self.velocity(i).normalize_or_zero()).sum();
        sum.length() / self.len() as f32
    }

    /// Agent `i`'s orientation: `+z` onto its velocity, `+y` as near the world's up as that allows.
    #[must_use]
    pub fn orientation(&self, i: usize) -> Quat {
        orientation_along(self.velocity(i))
    }

    /// Writes each agent as a [`crate::layout::Pose`] — position, orientation `w, x, y, z` — into `out`;
    /// returns how many floats.
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] when `out` is shorter than `POSE_FLOATS · len()`.
    pub fn write_poses(&self, out: &mut [f32]) -> Result<usize, AnimError> {
        crate::layout::write_records(out, self.len(), |i| {
            let q = self.orientation(i);
            crate::layout::Pose { position: [self.x[i], self.y[i], self.z[i]], orientation: [q.w, q.x, q.y, q.z] }
        })
    }
}

/// The rotation taking `+z` onto `v`'s direction with `+y` as near the world's `+y` as possible: the
/// columns `(right, up, forward)` with `right = ŷ × f / |ŷ × f|`. Straight up or down (`ŷ × f` ≈ 0, the
/// heading undefined), `+x` is kept as the right axis. A zero `v` gives the identity.
#[must_use]
pub fn orientation_along(v: Vec3) -> Quat {
    let Some(f) = v.try_normalize() else { return Quat::IDENTITY };
    let side = Vec3::Y.cross(f);
    let right = if side.length_squared() > 1e-8 { side.normalize() } else { Vec3::X };
    let up = f.cross(right);
    Quat::from_mat3(&Mat3::from_cols(right, up, f)).normalize()
}
