//! Forward and inverse dynamics (slide 3) of a planar chain of rigid links on hinges: a pendulum (one
//! link) or an arm (two or more), in the vertical x–y plane, gravity along −y.
//!
//! Joint `i` turns link `i` by `θ_i` relative to link `i − 1` (link 1 relative to the +x axis,
//! counter-clockwise): link `i`'s absolute angle is `φ_i = θ_1 + … + θ_i`. The equations of motion are
//! `M(θ) θ̈ + b(θ, θ̇) = τ` (`M` the mass matrix, `b` the Coriolis, centrifugal and gravity terms).
//! - **Inverse dynamics** ([`PlanarChain::inverse_dynamics`]): the torques `τ` that give a motion
//!   `θ, θ̇, θ̈`, by the recursive Newton–Euler algorithm (accelerations outwards from the base with gravity
//!   as an upward base acceleration, forces and moments inwards from the tip): O(n).
//! - **Forward dynamics** ([`PlanarChain::forward_dynamics`]): the accelerations that torques give,
//!   `θ̈ = M⁻¹(τ − b)`, with `b = ID(θ, θ̇, 0)` and `M`'s columns `ID(θ, 0, e_j)` without gravity (Walker
//!   and Orin's method 1), solved by Cholesky (`M` is symmetric positive definite). [`PlanarChain::step`]
//!   integrates it by the classical fourth-order Runge–Kutta rule.
//!
//! The tests check both against the two-link arm's closed-form Lagrangian equations (an independent
//! derivation), and the energy `T + V` of an unforced chain against its start.

use crate::AnimError;

crate::bounds::count_bound!(
    /// The most links a chain may have (an arm drawn on a page; the solve is `O(n³)` in the mass matrix).
    MAX_LINKS,
    LINKS_RANGE = 8
);

/// One rigid link: its mass, its length (joint to the next joint), where its centre of mass is (the
/// distance from its joint along the link) and its moment of inertia about that centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Link {
    /// kg, in `[1e-6, 1e6]`.
    pub mass: f64,
    /// m, in `[1e-6, 1e6]`.
    pub length: f64,
    /// m from the joint, in `[0, length]`.
    pub com: f64,
    /// kg·m² about the centre of mass, non-negative.
    pub inertia: f64,
}

impl Link {
    /// A uniform rod: the centre of mass halfway, `I = m l² / 12`.
    #[must_use]
    pub fn rod(mass: f64, length: f64) -> Self {
        Self { mass, length, com: 0.5 * length, inertia: mass * length * length / 12.0 }
    }
}

/// A chain of links on hinges in the vertical plane.
#[derive(Clone, Debug, PartialEq)]
pub struct PlanarChain {
    links: Vec<Link>,
    gravity: f64,
}

type Vec2 = [f64; 2];

fn cross(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn check_len(name: &'static str, v: &[f64], n: usize) -> Result<(), AnimError> {
    if v.len() != n {
        return Err(AnimError::LengthMismatch { name, expected: n, actual: v.len() });
    }
    for &x in v {
        if !x.is_finite() {
            return Err(AnimError::OutOfRange { name, value: x, range: "finite numbers" });
        }
    }
    Ok(())
}

impl PlanarChain {
    /// A chain of `links` (1 to [`MAX_LINKS`]) under gravity `g` (m/s², along −y; 0 for none).
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for no links or too many, a mass or length outside `[1e-6, 1e6]`, a centre of mass outside the link, a negative inertia, or a gravity that is not finite.
    pub fn new(links: &[Link], gravity: f64) -> Result<Self, AnimError> {
        if links.is_empty() || links.len() > MAX_LINKS {
            return Err(AnimError::OutOfRange { name: "links", value: links.len() as f64, range: LINKS_RANGE });
        }
        for l in links {
            // From a milligram and a micrometre up: below, M's entries fall towards the subnormals and the
            // accelerations it gives overflow.
            let ok = |v: f64| v.is_finite() && (1e-6..=1e6).contains(&v);
            if !ok(l.mass) {
                return Err(AnimError::OutOfRange { name: "mass", value: l.mass, range: "[1e-6, 1e6]" });
            }
            if !ok(l.length) {
                return Err(AnimError::OutOfRange { name: "length", value: l.length, range: "[1e-6, 1e6]" });
            }
            if !(l.com.is_finite() && (0.0..=l.length).contains(&l.com)) {
                return Err(AnimError::OutOfRange { name: "com", value: l.com, range: "[0, length]" });
            }
            if !(l.inertia.is_finite() && (0.0..=1e12).contains(&l.inertia)) {
                return Err(AnimError::OutOfRange { name: "inertia", value: l.inertia, range: "[0, 1e12]" });
            }
        }
        if !(gravity.is_finite() && gravity.abs() <= 1e3) {
            return Err(AnimError::OutOfRange { name: "gravity", value: gravity, range: "[-1000, 1000]" });
        }
        Ok(Self { links: links.to_vec(), gravity })
    }

    /// The number of links (and joints).
    #[must_use]
    pub fn len(&self) -> usize {
        self.links.len()
    }

    /// Never true: a chain has at least one link.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.links.is_empty()
    }

    /// The links.
    #[must_use]
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// g (m/s²).
    #[must_use]
    pub fn gravity(&self) -> f64 {
        self.gravity
    }

    /// The torques `τ = M(θ) θ̈ + b(θ, θ̇)` at each joint (N·m) that give accelerations `qdd` at angles `q`
    /// and velocities `qd` (radians, per second, per second squared).
    ///
    /// # Errors
    /// [`AnimError::LengthMismatch`] for a slice whose length is not the chain's, [`AnimError::OutOfRange`]
    /// for a number that is not finite.
    pub fn inverse_dynamics(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Result<Vec<f64>, AnimError> {
        let n = self.len();
        check_len("q", q, n)?;
        check_len("qd", qd, n)?;
        check_len("qdd", qdd, n)?;
        let mut tau = vec![0.0; n];
        self.rnea(q, qd, qdd, self.gravity, &mut tau);
        Ok(tau)
    }

    /// Newton–Euler, lengths already checked: `tau` gets `M θ̈ + b` with gravity `g`.
    fn rnea(&self, q: &[f64], qd: &[f64], qdd: &[f64], g: f64, tau: &mut [f64]) {
        let n = self.len();
        // Outwards: each link's direction u, angular velocity ω and acceleration α (scalars in the plane),
        // the acceleration of its joint and of its centre of mass. Gravity enters as the base accelerating
        // upwards at g (then every m·a below is the force the joint must supply).
        let mut u = [[0.0; 2]; MAX_LINKS];
        let mut alpha = [0.0; MAX_LINKS];
        let mut a_com = [[0.0; 2]; MAX_LINKS];
        let (mut phi, mut omega, mut acc) = (0.0, 0.0, 0.0);
        let mut a_joint: Vec2 = [0.0, g];
        for i in 0..n {
            phi += q[i];
            omega += qd[i];
            acc += qdd[i];
            let (s, c) = phi.sin_cos();
            u[i] = [c, s];
            alpha[i] = acc;
            // a(p + r u) = a(p) + α k × (r u) − ω² r u, with k × u = (−u_y, u_x).
            let at = |r: f64| -> Vec2 {
                [a_joint[0] - acc * r * s - omega * omega * r * c, a_joint[1] + acc * r * c - omega * omega * r * s]
            };
            a_com[i] = at(self.links[i].com);
            a_joint = at(self.links[i].length);
        }
        // Inwards: the force f_i link i − 1 exerts on link i at joint i, and the moment about joint i.
        let mut f_next: Vec2 = [0.0, 0.0];
        let mut n_next = 0.0;
        for i in (0..n).rev() {
            let l = &self.links[i];
            let ma = [l.mass * a_com[i][0], l.mass * a_com[i][1]];
            let r_com = [l.com * u[i][0], l.com * u[i][1]];
            let r_end = [l.length * u[i][0], l.length * u[i][1]];
            let moment = n_next + cross(r_com, ma) + cross(r_end, f_next) + l.inertia * alpha[i];
            tau[i] = moment;
            f_next = [ma[0] + f_next[0], ma[1] + f_next[1]];
            n_next = moment;
        }
    }

    /// The mass matrix `M(θ)`, `n × n` row-major (symmetric, positive definite).
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`], for `q`.
    pub fn mass_matrix(&self, q: &[f64]) -> Result<Vec<f64>, AnimError> {
        let n = self.len();
        check_len("q", q, n)?;
        Ok(self.mass_matrix_unchecked(q))
    }

    fn mass_matrix_unchecked(&self, q: &[f64]) -> Vec<f64> {
        let n = self.len();
        let zero = [0.0; MAX_LINKS];
        let mut m = vec![0.0; n * n];
        let mut col = [0.0; MAX_LINKS];
        for j in 0..n {
            let mut e = [0.0; MAX_LINKS];
            e[j] = 1.0;
            self.rnea(q, &zero[..n], &e[..n], 0.0, &mut col[..n]);
            for i in 0..n {
                m[i * n + j] = col[i];
            }
        }
        // Symmetric by theory; averaged so that round-off cannot make the Cholesky factor fail.
        for i in 0..n {
            for j in 0..i {
                let s = 0.5 * (m[i * n + j] + m[j * n + i]);
                m[i * n + j] = s;
                m[j * n + i] = s;
            }
        }
        m
    }

    /// The accelerations `θ̈ = M⁻¹(τ − b(θ, θ̇))` that torques `tau` give.
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`], for `q`, `qd` and `tau`.
    pub fn forward_dynamics(&self, q: &[f64], qd: &[f64], tau: &[f64]) -> Result<Vec<f64>, AnimError> {
        let n = self.len();
        check_len("q", q, n)?;
        check_len("qd", qd, n)?;
        check_len("tau", tau, n)?;
        let mut out = vec![0.0; n];
        self.forward_unchecked(q, qd, tau, &mut out);
        Ok(out)
    }

    fn forward_unchecked(&self, q: &[f64], qd: &[f64], tau: &[f64], out: &mut [f64]) {
        let n = self.len();
        let zero = [0.0; MAX_LINKS];
        let mut bias = [0.0; MAX_LINKS];
        self.rnea(q, qd, &zero[..n], self.gravity, &mut bias[..n]);
        let m = self.mass_matrix_unchecked(q);
        for i in 0..n {
            out[i] = tau[i] - bias[i];
        }
        cholesky_solve(&m, n, out);
    }

    /// Kinetic and potential energy `(T, V)`: `T = Σ ½ m_i |v_ci|² + ½ I_i φ̇_i²`, `V = Σ m_i g y_ci` (zero
    /// at the base's height).
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`], for `q` and `qd`.
    pub fn energy(&self, q: &[f64], qd: &[f64]) -> Result<(f64, f64), AnimError> {
        let n = self.len();
        check_len("q", q, n)?;
        check_len("qd", qd, n)?;
        let (mut t, mut v) = (0.0, 0.0);
        let (mut phi, mut omega) = (0.0, 0.0);
        let (mut p, mut vp): (Vec2, Vec2) = ([0.0; 2], [0.0; 2]);
        for (i, l) in self.links.iter().enumerate() {
            phi += q[i];
            omega += qd[i];
            let (s, c) = phi.sin_cos();
            let vel = |r: f64| -> Vec2 { [vp[0] - omega * r * s, vp[1] + omega * r * c] };
            let vc = vel(l.com);
            t += 0.5 * l.mass * (vc[0] * vc[0] + vc[1] * vc[1]) + 0.5 * l.inertia * omega * omega;
            v += l.mass * self.gravity * (p[1] + l.com * s);
            vp = vel(l.length);
            p = [p[0] + l.length * c, p[1] + l.length * s];
        }
        Ok((t, v))
    }

    /// The joints' positions and the tip's, `n + 1` points `(x, y)` from the base at the origin.
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`], for `q`.
    pub fn joint_positions(&self, q: &[f64]) -> Result<Vec<[f64; 2]>, AnimError> {
        check_len("q", q, self.len())?;
        let mut out = Vec::with_capacity(self.len() + 1);
        let (mut phi, mut p) = (0.0, [0.0, 0.0]);
        out.push(p);
        for (i, l) in self.links.iter().enumerate() {
            phi += q[i];
            let (s, c) = f64::sin_cos(phi);
            p = [p[0] + l.length * c, p[1] + l.length * s];
            out.push(p);
        }
        Ok(out)
    }

    /// One step of `dt` by fourth-order Runge–Kutta: `q`, `qd` advance in place under torques `tau(t)`
    /// (called at the step's start, middle and end with the time since the step began: 0, dt/2, dt).
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`]; [`AnimError::OutOfRange`] for a `dt` outside `(0, 1]` or torques
    /// that are not finite. Nothing changes on an error.
    pub fn step(
        &self,
        q: &mut [f64],
        qd: &mut [f64],
        dt: f64,
        mut tau: impl FnMut(f64) -> Vec<f64>,
    ) -> Result<(), AnimError> {
        let n = self.len();
        check_len("q", q, n)?;
        check_len("qd", qd, n)?;
        if !(dt.is_finite() && dt > 0.0 && dt <= 1.0) {
            return Err(AnimError::OutOfRange { name: "dt", value: dt, range: "(0, 1]" });
        }
        let taus = [tau(0.0), tau(0.5 * dt), tau(dt)];
        for t in &taus {
            check_len("tau", t, n)?;
        }
        let mut acc = [[0.0; MAX_LINKS]; 4];
        let mut vel = [[0.0; MAX_LINKS]; 4];
        let mut qs = [0.0; MAX_LINKS];
        let mut qds = [0.0; MAX_LINKS];
        for (k, (h, t)) in [(0.0, &taus[0]), (0.5, &taus[1]), (0.5, &taus[1]), (1.0, &taus[2])].into_iter().enumerate()
        {
            for i in 0..n {
                let (dq, dqd) = if k == 0 { (0.0, 0.0) } else { (vel[k - 1][i], acc[k - 1][i]) };
                qs[i] = q[i] + h * dt * dq;
                qds[i] = qd[i] + h * dt * dqd;
            }
            vel[k][..n].copy_from_slice(&qds[..n]);
            let mut a = [0.0; MAX_LINKS];
            self.forward_unchecked(&qs[..n], &qds[..n], t, &mut a[..n]);
            acc[k] = a;
        }
        for i in 0..n {
            q[i] += dt / 6.0 * (vel[0][i] + 2.0 * vel[1][i] + 2.0 * vel[2][i] + vel[3][i]);
            qd[i] += dt / 6.0 * (acc[0][i] + 2.0 * acc[1][i] + 2.0 * acc[2][i] + acc[3][i]);
        }
        Ok(())
    }
}

/// The name a diverged RK4 run reports.
const METHOD: &str = "rk4";

/// A forward run under constant torques: `steps + 1` states, the start included.
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// The angles, `n` per time (rad).
    pub angles: Vec<f64>,
    /// The angular velocities, `n` per time (rad/s).
    pub velocities: Vec<f64>,
    /// The total energy `T + V` per time (J).
    pub energy: Vec<f64>,
    /// `E − E(0)` per time (J).
    pub energy_change: Vec<f64>,
    /// The work the constant torques have done since the start, `Σ τᵢ (θᵢ − θᵢ(0))`, per time (J): with no
    /// friction, `E − E(0)` equals it (the balance a run is checked by).
    pub work: Vec<f64>,
}

impl PlanarChain {
    /// `steps` RK4 steps of `dt` from angles `q0` and velocities `qd0` under constant torques `tau`.
    ///
    /// # Errors
    /// As [`Self::step`]; [`AnimError::OutOfRange`] for `steps` outside `1..=MAX_RUN_STEPS`;
    /// [`AnimError::Diverged`] (method `"rk4"`, the step) when a step leaves [`crate::stepping`]'s bound.
    pub fn simulate(
        &self,
        q0: &[f64],
        qd0: &[f64],
        tau: &[f64],
        dt: f64,
        steps: usize,
    ) -> Result<Trajectory, AnimError> {
        let n = self.len();
        check_len("q0", q0, n)?;
        check_len("qd0", qd0, n)?;
        check_len("tau", tau, n)?;
        if !(1..=MAX_RUN_STEPS).contains(&steps) {
            return Err(crate::bounds::out_of_range("steps", steps as f64, RUN_STEPS_RANGE));
        }
        crate::bounds::finite_vector(
            "q0",
            q0.iter().copied(),
            crate::stepping::MAX_STATE,
            crate::stepping::STATE_RANGE,
        )?;
        crate::bounds::finite_vector(
            "qd0",
            qd0.iter().copied(),
            crate::stepping::MAX_STATE,
            crate::stepping::STATE_RANGE,
        )?;
        let mut run = Trajectory {
            angles: Vec::with_capacity((steps + 1) * n),
            velocities: Vec::with_capacity((steps + 1) * n),
            energy: Vec::with_capacity(steps + 1),
            energy_change: Vec::with_capacity(steps + 1),
            work: Vec::with_capacity(steps + 1),
        };
        let (mut q, mut qd) = (q0.to_vec(), qd0.to_vec());
        for k in 0..=steps {
            run.angles.extend_from_slice(&q);
            run.velocities.extend_from_slice(&qd);
            let (t, v) = self.energy(&q, &qd)?;
            run.energy.push(t + v);
            run.energy_change.push(t + v - run.energy[0]);
            run.work.push(tau.iter().zip(&q).zip(q0).map(|((t, q), q0)| t * (q - q0)).sum());
            if k < steps {
                self.step(&mut q, &mut qd, dt, |_| tau.to_vec())?;
                if !crate::stepping::is_bounded(q.iter().chain(&qd).copied()) {
                    return Err(crate::stepping::diverged(METHOD, k));
                }
            }
        }
        Ok(run)
    }

    /// Each link's angle from the +x axis, `φᵢ = q₁ + … + qᵢ` (the joint angles are relative to the link
    /// before): what a drawing turns each rod by.
    ///
    /// # Errors
    /// As [`Self::inverse_dynamics`], for `q`.
    pub fn link_angles(&self, q: &[f64]) -> Result<Vec<f64>, AnimError> {
        check_len("q", q, self.len())?;
        Ok(q.iter()
            .scan(0.0, |phi, &qi| {
                *phi += qi;
                Some(*phi)
            })
            .collect())
    }
}

/// The periods of a physical pendulum (a one-link chain) let go at rest from some angle: the
/// small-oscillation period of its linearisation and the exact one of the full swing.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PendulumPeriods {
    /// The swing's amplitude: the start's angle from the hanging rest, in `[0, π)` (rad).
    pub amplitude: f64,
    /// `T₀ = 2π √(I_O / (m g c))` (s), `I_O = I + m c²` the moment about the pivot, `c` the centre of mass's
    /// distance from it: the period of `θ̈ = −(m g c / I_O) sin θ` with `sin θ ≈ θ`.
    pub small: f64,
    /// The full swing's period (s), `T = T₀ · (2/π) K(sin(θ₀/2)) = T₀ / AGM(1, cos(θ₀/2))` (`K` the complete
    /// elliptic integral of the first kind, by Gauss's arithmetic–geometric mean): longer than `T₀` by
    /// about `θ₀²/16`.
    pub exact: f64,
}

impl PlanarChain {
    /// The periods of this one-link chain swinging freely (no torque) from rest at joint angle `start`
    /// (rad, from +x as the joint's angle is): the amplitude is `start`'s angle from the hanging rest
    /// (`−π/2`, or `+π/2` for a gravity along +y). `None` where it does not swing: no gravity, the centre of
    /// mass on the pivot, or a start upright (amplitude π, balanced: no period).
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a chain of more than one link (name `links`) or a `start` that is not
    /// finite.
    pub fn pendulum_periods(&self, start: f64) -> Result<Option<PendulumPeriods>, AnimError> {
        if self.len() != 1 {
            return Err(AnimError::OutOfRange { name: "links", value: self.len() as f64, range: "1 (a pendulum)" });
        }
        if !start.is_finite() {
            return Err(AnimError::OutOfRange { name: "start", value: start, range: "finite numbers" });
        }
        let l = self.links[0];
        let stiffness = l.mass * self.gravity.abs() * l.com;
        let pivot_inertia = l.inertia + l.mass * l.com * l.com;
        let rest = -core::f64::consts::FRAC_PI_2 * self.gravity.signum();
        // The angle from the rest, wrapped into [0, π].
        let amplitude = (start - rest).rem_euclid(core::f64::consts::TAU);
        let amplitude = amplitude.min(core::f64::consts::TAU - amplitude);
        // Upright (or within round-off of it) is an equilibrium, not a swing.
        if stiffness <= 0.0 || stiffness.is_nan() || core::f64::consts::PI - amplitude < 1e-12 {
            return Ok(None);
        }
        let small = core::f64::consts::TAU * (pivot_inertia / stiffness).sqrt();
        let k = (0.5 * amplitude).sin();
        let exact = small * crate::rigid::elliptic_k(k * k) / core::f64::consts::FRAC_PI_2;
        Ok(Some(PendulumPeriods { amplitude, small, exact }))
    }
}

impl Trajectory {
    /// The period of joint `joint`'s swing in this run of steps `dt` (s): twice the mean interval between
    /// its turning points, the times its velocity changes sign (each placed between its two samples by
    /// linear interpolation, so that the period is not rounded to the step); `None` for fewer than two.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] for a joint the run does not have or a `dt` that is not positive.
    pub fn swing_period(&self, joint: usize, dt: f64) -> Result<Option<f64>, AnimError> {
        let samples = self.energy.len();
        let n = self.velocities.len().checked_div(samples).unwrap_or(0);
        if joint >= n {
            return Err(AnimError::OutOfRange { name: "joint", value: joint as f64, range: "[0, links)" });
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(AnimError::OutOfRange { name: "dt", value: dt, range: "(0, 1]" });
        }
        let v: Vec<f64> = self.velocities.iter().skip(joint).step_by(n).copied().collect();
        let mut turns = Vec::new();
        for k in 1..v.len() {
            let (a, b) = (v[k - 1], v[k]);
            // A strict change of sign: the start at rest (exactly 0) is no turning point.
            if a * b < 0.0 {
                turns.push((k as f64 - 1.0 + a / (a - b)) * dt);
            }
        }
        Ok(crate::rigid::mean_interval(&turns).map(|half| 2.0 * half))
    }
}

crate::bounds::count_bound!(
    /// The most steps one [`PlanarChain::simulate`] takes.
    MAX_RUN_STEPS,
    RUN_STEPS_RANGE = 100000
);

/// Solves `M x = b` in place (`b` becomes `x`) for a symmetric positive definite `n × n` row-major `M`.
#[allow(clippy::needless_range_loop)] // the factorisation reads clearest with the textbook's indices
fn cholesky_solve(m: &[f64], n: usize, b: &mut [f64]) {
    let mut l = [[0.0; MAX_LINKS]; MAX_LINKS];
    for i in 0..n {
        for j in 0..=i {
            let mut s = m[i * n + j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            if i == j {
                // A positive definite M has s > 0; the floor guards a chain whose links are all massless
                // about a joint (excluded by `new`), so the division below never meets 0.
                l[i][i] = s.max(f64::MIN_POSITIVE).sqrt();
            } else {
                l[i][j] = s / l[j][j];
            }
        }
    }
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * b[k];
        }
        b[i] = s / l[i][i];
    }
    for i in (0..n).rev() {
        let mut s = b[i];
        for k in i + 1..n {
            s -= l[k][i] * b[k];
        }
        b[i] = s / l[i][i];
    }
}

/// A motion eased from rest at `from` to rest at `to` (slide 4's ease-in with zero start velocity, per
/// joint) over `duration` seconds, the torques inverse dynamics gives for it, and the motion those torques
/// give when fed forward: `samples + 1` times `k · duration / samples`.
#[derive(Clone, Debug, PartialEq)]
pub struct EasedMotion {
    /// Seconds.
    pub times: Vec<f64>,
    /// The desired angles, `n` per time.
    pub desired: Vec<f64>,
    /// The torques that give them, `n` per time.
    pub torques: Vec<f64>,
    /// The angles forward dynamics reaches from the same start under those torques (RK4, the torques
    /// evaluated at each sub-step's time), `n` per time.
    pub replayed: Vec<f64>,
    /// `max |replayed − desired|` over every joint and time (radians).
    pub max_error: f64,
}

/// How the torques given to the real chain are formed from the model's inverse dynamics while a desired
/// motion `θ_d(t)` is followed, with the tracking error `e = θ_d − θ`, `ė = θ̇_d − θ̇`.
///
/// With feedback the controller is digital, as on a real arm: it reads the state at the start of every
/// step and holds its torque over the step (a zero-order hold at the rate `1/Δt`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Feedback {
    /// Open loop: `τ = ID_model(θ_d, θ̇_d, θ̈_d)`, the model's torques replayed with no look at the state (a
    /// model error makes the motion drift away, and nothing brings it back).
    None,
    /// PD on top of the feed-forward torques: `τ = ID_model(θ_d, θ̇_d, θ̈_d) + K_p e + K_d ė` (`kp` in
    /// N·m/rad, `kd` in N·m·s/rad, the same for every joint).
    Pd {
        /// The stiffness of the correction, N·m/rad.
        kp: f64,
        /// Its damping, N·m·s/rad.
        kd: f64,
    },
    /// Computed torque (inverse dynamics in the loop): `τ = ID_model(θ, θ̇, θ̈_d + K_d ė + K_p e)`. With an
    /// exact model the error obeys `ë + K_d ė + K_p e = 0` (`kp` in s⁻², `kd` in s⁻¹; `K_d = 2√K_p` is
    /// critically damped); a model error leaves a small residue instead of a drift.
    ComputedTorque {
        /// s⁻².
        kp: f64,
        /// s⁻¹.
        kd: f64,
    },
}

impl Feedback {
    /// PD gains for the demo's arms (links of 1–2 kg and about a metre; `M`'s diagonal from 0.2 to 3 kg·m²):
    /// `K_p = 300` N·m/rad, `K_d = 20` N·m·s/rad. The held torque of a sampled loop is stable while
    /// `K_d Δt / M < 2` for the lightest joint: 0.5 at the demo's longest step of 5 ms.
    pub const DEFAULT_PD: Self = Self::Pd { kp: 300.0, kd: 20.0 };
    /// Computed torque with a critically damped error of natural frequency 10 rad/s: `K_p = 100` s⁻²,
    /// `K_d = 20` s⁻¹ (the error settles in about half a second, well within the demo's motions).
    pub const DEFAULT_COMPUTED_TORQUE: Self = Self::ComputedTorque { kp: 100.0, kd: 20.0 };

    /// Open loop and the two controllers with their default gains, in the order the JS API lists them.
    pub const ALL: [Self; 3] = [Self::None, Self::DEFAULT_PD, Self::DEFAULT_COMPUTED_TORQUE];
    /// Their names ([`Feedback::name`]), for a choice argument.
    pub const NAMES: [&'static str; 3] = ["none", "pd", "computed-torque"];

    /// The name the JS API uses: `"none"`, `"pd"`, `"computed-torque"`.
    #[must_use]
    pub fn name(self) -> &'static str {
        match self {
            Self::None => Self::NAMES[0],
            Self::Pd { .. } => Self::NAMES[1],
            Self::ComputedTorque { .. } => Self::NAMES[2],
        }
    }

    /// The feedback named `name` ([`Feedback::name`]) with its default gains, or `None`.
    #[must_use]
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|f| f.name() == name)
    }

    /// `(K_p, K_d)`; `(0, 0)` for open loop.
    #[must_use]
    pub fn gains(self) -> (f64, f64) {
        match self {
            Self::None => (0.0, 0.0),
            Self::Pd { kp, kd } | Self::ComputedTorque { kp, kd } => (kp, kd),
        }
    }

    /// The same kind of feedback with the gains `kp`, `kd` (open loop has none and stays open loop).
    #[must_use]
    pub fn with_gains(self, kp: f64, kd: f64) -> Self {
        match self {
            Self::None => Self::None,
            Self::Pd { .. } => Self::Pd { kp, kd },
            Self::ComputedTorque { .. } => Self::ComputedTorque { kp, kd },
        }
    }

    fn check(self) -> Result<(), AnimError> {
        if self == Self::None {
            return Ok(());
        }
        let (kp, kd) = self.gains();
        for (name, v) in [("kp", kp), ("kd", kd)] {
            // Beyond 1e6 the correction of a milliradian is a kilonewton-metre: RK4 at the demo's steps diverges.
            if !(v.is_finite() && (0.0..=1e6).contains(&v)) {
                return Err(AnimError::OutOfRange { name, value: v, range: "[0, 1e6]" });
            }
        }
        Ok(())
    }
}

/// The eased motion of [`EasedMotion`] for `chain`; `model` is the chain the torques are computed for (the
/// same one, or one with wrong masses to show what an open-loop replay does with a model error), and
/// `feedback` how they are given ([`Feedback`]; `EasedMotion::torques` holds the torques applied).
///
/// # Errors
/// [`AnimError::LengthMismatch`] for angles of the wrong length or a model with another number of links;
/// [`AnimError::OutOfRange`] for a duration outside `(0, 600]`, `samples` outside `1..=100_000`, angles
/// that are not finite, or gains outside `[0, 1e6]`; [`AnimError::Diverged`] when the replay leaves
/// [`crate::stepping`]'s bound (too long a step for the chain, or too stiff a gain for the step).
pub fn eased_motion(
    chain: &PlanarChain,
    model: &PlanarChain,
    from: &[f64],
    to: &[f64],
    duration: f64,
    samples: usize,
    feedback: Feedback,
) -> Result<EasedMotion, AnimError> {
    use crate::hermite::{ease_in, ease_in_acceleration, ease_in_velocity};
    let n = chain.len();
    check_len("from", from, n)?;
    check_len("to", to, n)?;
    if model.len() != n {
        return Err(AnimError::LengthMismatch { name: "model", expected: n, actual: model.len() });
    }
    if !(duration.is_finite() && duration > 0.0 && duration <= 600.0) {
        return Err(AnimError::OutOfRange { name: "duration", value: duration, range: "(0, 600]" });
    }
    if !(1..=MAX_RUN_STEPS).contains(&samples) {
        return Err(AnimError::OutOfRange { name: "samples", value: samples as f64, range: RUN_STEPS_RANGE });
    }
    feedback.check()?;
    // The desired motion at time t, per joint: angle, velocity, acceleration.
    type Joints = [f64; MAX_LINKS];
    let desired = |t: f64| -> Result<(Joints, Joints, Joints), AnimError> {
        let (mut q, mut qd, mut qdd) = ([0.0; MAX_LINKS], [0.0; MAX_LINKS], [0.0; MAX_LINKS]);
        for i in 0..n {
            q[i] = ease_in(from[i], 0.0, to[i], 0.0, duration, t)?;
            qd[i] = ease_in_velocity(from[i], 0.0, to[i], 0.0, duration, t)?;
            qdd[i] = ease_in_acceleration(from[i], 0.0, to[i], 0.0, duration, t)?;
        }
        Ok((q, qd, qdd))
    };
    let torque = |t: f64| -> Vec<f64> {
        // `desired` only fails for an empty interval, excluded above.
        let (q, qd, qdd) = desired(t).unwrap_or(([0.0; MAX_LINKS], [0.0; MAX_LINKS], [0.0; MAX_LINKS]));
        let mut tau = vec![0.0; n];
        model.rnea(&q[..n], &qd[..n], &qdd[..n], model.gravity, &mut tau);
        tau
    };
    let dt = duration / samples as f64;
    let mut out = EasedMotion {
        times: Vec::with_capacity(samples + 1),
        desired: Vec::new(),
        torques: Vec::new(),
        replayed: Vec::new(),
        max_error: 0.0,
    };
    let mut q = from.to_vec();
    let mut qd = vec![0.0; n];
    for k in 0..=samples {
        let t = k as f64 * dt;
        let (d, dv, da) = desired(t)?;
        out.times.push(t);
        out.desired.extend_from_slice(&d[..n]);
        out.replayed.extend_from_slice(&q);
        for i in 0..n {
            out.max_error = out.max_error.max((q[i] - d[i]).abs());
        }
        // The controller's reading of this sample: the held correction (PD) or the whole held torque
        // (computed torque); open loop reads nothing.
        let e: Vec<f64> = (0..n).map(|i| d[i] - q[i]).collect();
        let ed: Vec<f64> = (0..n).map(|i| dv[i] - qd[i]).collect();
        let held = match feedback {
            Feedback::None => None,
            Feedback::Pd { kp, kd } => Some((0..n).map(|i| kp * e[i] + kd * ed[i]).collect::<Vec<f64>>()),
            Feedback::ComputedTorque { kp, kd } => {
                let a: Vec<f64> = (0..n).map(|i| da[i] + kd * ed[i] + kp * e[i]).collect();
                let mut tau = vec![0.0; n];
                model.rnea(&q, &qd, &a, model.gravity, &mut tau);
                Some(tau)
            }
        };
        let applied = |h: f64| -> Vec<f64> {
            match (&held, feedback) {
                (Some(tau), Feedback::ComputedTorque { .. }) => tau.clone(),
                (Some(c), _) => torque(t + h).iter().zip(c).map(|(f, c)| f + c).collect(),
                (None, _) => torque(t + h),
            }
        };
        out.torques.extend(applied(0.0));
        if k < samples {
            // The feed-forward torques are a function of time: RK4 samples them where it samples the state.
            chain.step(&mut q, &mut qd, dt, applied)?;
            // A stiff chain (a light link carrying heavy ones) with too few samples makes RK4 diverge.
            if !crate::stepping::is_bounded(q.iter().chain(&qd).copied()) {
                return Err(crate::stepping::diverged(METHOD, k));
            }
        }
    }
    Ok(out)
}
