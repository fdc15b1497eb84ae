//! Forward and inverse dynamics of planar chains: Newton–Euler against the two-link arm's closed-form
//! Lagrangian equations (an independent derivation: Spong, Hutchinson & Vidyasagar, *Robot Modeling and
//! Control*, §7.4), forward as the inverse of inverse, the energy of an unforced double pendulum under RK4,
//! a physical pendulum's small-swing period, holding torques, and slide 4's ease-in turned into torques
//! and fed forward again. Edge tests are named after their edge.

use crate::common;
use crate::common::*;
use anim_core::AnimError;
use anim_core::dynamics::{Feedback, Link, MAX_LINKS, PlanarChain, eased_motion};
use anim_core::hermite::{ease_in_acceleration, ease_in_velocity};
use std::f64::consts::{FRAC_PI_2, PI};

const G: f64 = 9.81;

fn arm(m1: f64, l1: f64, m2: f64, l2: f64) -> PlanarChain {
    PlanarChain::new(&[Link::rod(m1, l1), Link::rod(m2, l2)], G).unwrap()
}

/// The two-link arm's equations of motion written out (absolute first angle from +x, relative second):
/// `M θ̈ + C θ̇ + G = τ`.
fn lagrangian(links: &[Link; 2], q: [f64; 2], qd: [f64; 2], qdd: [f64; 2]) -> [f64; 2] {
    let [a, b] = links;
    let (m1, c1, i1, l1) = (a.mass, a.com, a.inertia, a.length);
    let (m2, c2, i2) = (b.mass, b.com, b.inertia);
    let (s2, cos2) = q[1].sin_cos();
    let m11 = m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2.0 * l1 * c2 * cos2) + i1 + i2;
    let m12 = m2 * (c2 * c2 + l1 * c2 * cos2) + i2;
    let m22 = m2 * c2 * c2 + i2;
    let h = -m2 * l1 * c2 * s2;
    let coriolis = [h * (2.0 * qd[0] * qd[1] + qd[1] * qd[1]), -h * qd[0] * qd[0]];
    let g1 = (m1 * c1 + m2 * l1) * G * q[0].cos() + m2 * c2 * G * (q[0] + q[1]).cos();
    let g2 = m2 * c2 * G * (q[0] + q[1]).cos();
    [m11 * qdd[0] + m12 * qdd[1] + coriolis[0] + g1, m12 * qdd[0] + m22 * qdd[1] + coriolis[1] + g2]
}

common::tests! {
    fn newton_euler_matches_the_two_link_lagrangian_on_random_states() {
        let mut rng = Rng::new(7);
        for _ in 0..500 {
            let links = [
                Link { mass: rng.range(0.2, 5.0), length: rng.range(0.2, 2.0), com: 0.0, inertia: rng.range(0.0, 0.5) },
                Link { mass: rng.range(0.2, 5.0), length: rng.range(0.2, 2.0), com: 0.0, inertia: rng.range(0.0, 0.5) },
            ];
            let links = links.map(|mut l| {
                l.com = rng.range(0.0, l.length);
                l
            });
            let chain = PlanarChain::new(&links, G).unwrap();
            let q = [rng.range(-PI, PI), rng.range(-PI, PI)];
            let qd = [rng.range(-5.0, 5.0), rng.range(-5.0, 5.0)];
            let qdd = [rng.range(-20.0, 20.0), rng.range(-20.0, 20.0)];
            let tau = chain.inverse_dynamics(&q, &qd, &qdd).unwrap();
            let want = lagrangian(&links, q, qd, qdd);
            for k in 0..2 {
                close(tau[k], want[k], 1e-10 * (1.0 + want[k].abs()));
            }
        }
    }

    fn the_mass_matrix_is_the_closed_form_and_symmetric() {
        let chain = arm(2.0, 1.2, 1.0, 0.9);
        let links: [Link; 2] = [chain.links()[0], chain.links()[1]];
        for q2 in [-2.0, -0.5, 0.0, 0.7, 3.0] {
            let q = [0.3, q2];
            let m = chain.mass_matrix(&q).unwrap();
            // Column j of M is the Lagrangian's τ for θ̈ = e_j without velocity, less its gravity column.
            let g = lagrangian(&links, q, [0.0; 2], [0.0; 2]);
            for j in 0..2 {
                let mut e = [0.0; 2];
                e[j] = 1.0;
                let col = lagrangian(&links, q, [0.0; 2], e);
                for i in 0..2 {
                    close(m[2 * i + j], col[i] - g[i], 1e-12);
                }
            }
            assert_eq!(m[1], m[2], "symmetric");
        }
    }

    fn forward_dynamics_inverts_inverse_dynamics() {
        let mut rng = Rng::new(11);
        for n in 1..=MAX_LINKS {
            let links: Vec<Link> = (0..n).map(|_| Link::rod(rng.range(0.3, 3.0), rng.range(0.3, 1.5))).collect();
            let chain = PlanarChain::new(&links, G).unwrap();
            for _ in 0..20 {
                let q: Vec<f64> = (0..n).map(|_| rng.range(-PI, PI)).collect();
                let qd: Vec<f64> = (0..n).map(|_| rng.range(-3.0, 3.0)).collect();
                let qdd: Vec<f64> = (0..n).map(|_| rng.range(-10.0, 10.0)).collect();
                let tau = chain.inverse_dynamics(&q, &qd, &qdd).unwrap();
                let back = chain.forward_dynamics(&q, &qd, &tau).unwrap();
                for k in 0..n {
                    close(back[k], qdd[k], 1e-7 * (1.0 + qdd[k].abs()));
                }
            }
        }
    }

    fn an_unforced_double_pendulum_keeps_its_energy_under_rk4() {
        // A chaotic swing from horizontal: 10 s at 1 ms. RK4's error is fourth order; measured 5e-9.
        let chain = arm(1.0, 1.0, 1.0, 1.0);
        let (mut q, mut qd) = (vec![0.0, 0.0], vec![0.0, 0.0]);
        let (t0, v0) = chain.energy(&q, &qd).unwrap();
        let e0 = t0 + v0;
        let scale = 1.0 * G * 1.0 + 1.0 * G * 2.0; // m g times the heights the links can fall
        let mut worst = 0.0f64;
        for _ in 0..10_000 {
            chain.step(&mut q, &mut qd, 1e-3, |_| vec![0.0, 0.0]).unwrap();
            let (t, v) = chain.energy(&q, &qd).unwrap();
            worst = worst.max((t + v - e0).abs() / scale);
        }
        eprintln!("double pendulum, 10 s at 1 ms by RK4: energy drift {worst:e} of m g h");
        assert!(worst < 1e-7, "energy drift {worst:e} of m g h");
        assert!(q[1].abs() > 0.1, "the second link swung");
    }

    fn a_physical_pendulum_swings_at_the_textbook_period() {
        // T = 2π √((I + m c²) / (m g c)) for small swings (the next term, θ₀²/16, is 6e-6 here).
        let link = Link::rod(2.0, 1.5);
        let chain = PlanarChain::new(&[link], G).unwrap();
        let period = 2.0 * PI * ((link.inertia + link.mass * link.com * link.com) / (link.mass * G * link.com)).sqrt();
        let (mut q, mut qd) = (vec![-FRAC_PI_2 + 0.01], vec![0.0]);
        let (dt, mut t, mut crossings) = (1e-4, 0.0, Vec::new());
        let mut last = q[0] + FRAC_PI_2;
        while crossings.len() < 5 {
            chain.step(&mut q, &mut qd, dt, |_| vec![0.0]).unwrap();
            t += dt;
            let x = q[0] + FRAC_PI_2;
            if x.signum() != last.signum() {
                // Interpolated to the step: a crossing between t − dt and t.
                crossings.push(t - dt * x / (x - last));
            }
            last = x;
        }
        let measured = (crossings[4] - crossings[0]) / 2.0;
        close(measured, period, 2e-5 * period);
    }

    fn pendulum_periods_give_the_textbook_small_period_and_the_elliptic_one_of_a_wide_swing() {
        let link = Link::rod(2.0, 1.5);
        let chain = PlanarChain::new(&[link], G).unwrap();
        // A uniform rod about its end: T₀ = 2π √(2L / 3g).
        let t0 = 2.0 * PI * (2.0 * 1.5 / (3.0 * G)).sqrt();
        let small = chain.pendulum_periods(-FRAC_PI_2 + 0.01).unwrap().unwrap();
        close(small.small, t0, 1e-14 * t0);
        close(small.amplitude, 0.01, 1e-15);
        // The series T = T₀ (1 + θ₀²/16 + 11 θ₀⁴/3072 + …) for a small amplitude.
        close(small.exact, t0 * (1.0 + 1e-4 / 16.0 + 11e-8 / 3072.0), 1e-12 * t0);
        // Let go horizontally (θ₀ = 90°): T / T₀ = 2 K(1/√2) / π = 1.18034059901610 (Abramowitz & Stegun 17.3,
        // K(sin 45°) = 1.85407467730137), from either side, and a start given a turn further round alike.
        for start in [0.0, -PI, 2.0 * PI] {
            let wide = chain.pendulum_periods(start).unwrap().unwrap();
            close(wide.amplitude, FRAC_PI_2, 1e-12);
            close(wide.exact / wide.small, 1.180_340_599_016_10, 1e-13);
        }
    }

    fn pendulum_periods_against_the_simulated_swing_of_a_wide_amplitude() {
        // RK4 at 1 ms from 60° off the hanging rest, 10 s: the run's turning points against the elliptic period.
        let chain = PlanarChain::new(&[Link::rod(2.0, 1.0)], G).unwrap();
        let start = -FRAC_PI_2 + PI / 3.0;
        let p = chain.pendulum_periods(start).unwrap().unwrap();
        let run = chain.simulate(&[start], &[0.0], &[0.0], 1e-3, 10_000).unwrap();
        let measured = run.swing_period(0, 1e-3).unwrap().unwrap();
        close(measured, p.exact, 1e-6 * p.exact);
        // 60° makes the swing 7.3% slower than the small-oscillation period says.
        assert!(measured / p.small > 1.07 && measured / p.small < 1.08, "{}", measured / p.small);
    }

    fn pendulum_periods_of_an_upright_start_or_no_gravity_are_none_and_of_an_arm_an_error() {
        let chain = PlanarChain::new(&[Link::rod(2.0, 1.0)], G).unwrap();
        assert_eq!(chain.pendulum_periods(FRAC_PI_2).unwrap(), None);
        let weightless = PlanarChain::new(&[Link::rod(2.0, 1.0)], 0.0).unwrap();
        assert_eq!(weightless.pendulum_periods(0.0).unwrap(), None);
        // Gravity along +y: the rest is at +π/2.
        let up = PlanarChain::new(&[Link::rod(2.0, 1.0)], -G).unwrap();
        close(up.pendulum_periods(FRAC_PI_2 - 0.2).unwrap().unwrap().amplitude, 0.2, 1e-14);
        assert!(matches!(arm(2.0, 1.0, 1.0, 0.8).pendulum_periods(0.0), Err(AnimError::OutOfRange { name: "links", .. })));
        assert!(matches!(chain.pendulum_periods(f64::NAN), Err(AnimError::OutOfRange { name: "start", .. })));
    }

    fn swing_period_of_a_run_without_two_turning_points_is_none() {
        let chain = PlanarChain::new(&[Link::rod(2.0, 1.0)], G).unwrap();
        // At rest hanging: the velocity stays 0, no turning point.
        let run = chain.simulate(&[-FRAC_PI_2], &[0.0], &[0.0], 1e-3, 100).unwrap();
        assert_eq!(run.swing_period(0, 1e-3).unwrap(), None);
        assert!(matches!(run.swing_period(1, 1e-3), Err(AnimError::OutOfRange { name: "joint", .. })));
    }

    fn an_arm_hanging_at_rest_needs_no_torque() {
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        let tau = chain.inverse_dynamics(&[-FRAC_PI_2, 0.0], &[0.0, 0.0], &[0.0, 0.0]).unwrap();
        assert!(tau[0].abs() < 1e-12 && tau[1].abs() < 1e-12, "{tau:?}");
    }

    fn a_horizontal_arm_is_held_by_the_weights_times_their_lever_arms() {
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        let tau = chain.inverse_dynamics(&[0.0, 0.0], &[0.0, 0.0], &[0.0, 0.0]).unwrap();
        close(tau[0], G * (2.0 * 0.5 + 1.0 * (1.0 + 0.4)), 1e-12);
        close(tau[1], G * 1.0 * 0.4, 1e-12);
    }

    fn ease_in_acceleration_is_the_derivative_of_its_velocity() {
        let (p0, v0, p1, u0, u1) = (0.3, 0.7, 2.0, 1.0, 3.0);
        for k in 1..40 {
            let u = u0 + (u1 - u0) * k as f64 / 40.0;
            let h = 1e-6;
            let fd = (ease_in_velocity(p0, v0, p1, u0, u1, u + h).unwrap() - ease_in_velocity(p0, v0, p1, u0, u1, u - h).unwrap()) / (2.0 * h);
            close(ease_in_acceleration(p0, v0, p1, u0, u1, u).unwrap(), fd, 1e-6);
        }
        assert_eq!(ease_in_acceleration(p0, v0, p1, u0, u1, 5.0).unwrap(), 0.0, "stopped after u1");
    }

    fn an_eased_motion_turned_into_torques_replays_itself() {
        // Inverse dynamics of slide 4's ease-in per joint, fed forward by RK4 with the torques taken at the
        // sub-steps' times: measured 9e-8 rad at 200 samples over 2 s (the torque jumps at both ends).
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        let (from, to) = ([-FRAC_PI_2, 0.0], [0.4, 1.3]);
        let m = eased_motion(&chain, &chain, &from, &to, 2.0, 200, Feedback::None).unwrap();
        assert_eq!(m.times.len(), 201);
        eprintln!("eased motion replayed from its torques: {:e} rad off at most", m.max_error);
        assert!(m.max_error < 1e-6, "replayed {:e} rad off", m.max_error);
        close(m.desired[400], to[0], 1e-12);
        close(m.desired[401], to[1], 1e-12);
        // At rest at the end, the torque is the holding torque of the final pose.
        let hold = chain.inverse_dynamics(&to, &[0.0, 0.0], &[0.0, 0.0]).unwrap();
        let last = [m.torques[400], m.torques[401]];
        // (the eased acceleration at the end is −6(p1 − p0)/d², not zero: the torque differs by M θ̈.)
        let decel: Vec<f64> = (0..2).map(|i| -6.0 * (to[i] - from[i]) / 4.0).collect();
        let tau_end = chain.inverse_dynamics(&to, &[0.0, 0.0], &decel).unwrap();
        close(last[0], tau_end[0], 1e-9);
        close(last[1], tau_end[1], 1e-9);
        assert!((last[0] - hold[0]).abs() > 0.1);
    }

    fn torques_from_a_wrong_model_drift_open_loop() {
        // The torques of a model whose links are 10% heavier, fed to the real arm: the motion overshoots.
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        let model = arm(2.2, 1.0, 1.1, 0.8);
        let m = eased_motion(&chain, &model, &[-FRAC_PI_2, 0.0], &[0.4, 1.3], 2.0, 200, Feedback::None).unwrap();
        eprintln!("torques of a model 10% heavier: {} rad off", m.max_error);
        assert!(m.max_error > 0.05, "only {} rad off", m.max_error);
    }

    fn feedback_closes_the_drift_of_a_wrong_model() {
        // The same 10%-heavy model as open loop above, its torques given through feedback read every 2 ms
        // step (the demo's 1000 samples over 2 s): PD on top of them, or inverse dynamics in the loop
        // (computed torque, ω_n = 10 rad/s).
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        let model = arm(2.2, 1.0, 1.1, 0.8);
        let run = |f| eased_motion(&chain, &model, &[-FRAC_PI_2, 0.0], &[0.4, 1.3], 2.0, 1000, f).unwrap();
        let open = run(Feedback::None).max_error;
        let pd = run(Feedback::DEFAULT_PD).max_error;
        let ct = run(Feedback::DEFAULT_COMPUTED_TORQUE).max_error;
        eprintln!("10% model error: open loop {open:.4} rad, PD {pd:.5} rad, computed torque {ct:.5} rad");
        assert!(pd < open / 10.0, "PD {pd} against open loop {open}");
        assert!(ct < open / 10.0, "computed torque {ct} against open loop {open}");
        // With the exact model, computed torque follows to what the held torque costs over a step.
        let exact = eased_motion(&chain, &chain, &[-FRAC_PI_2, 0.0], &[0.4, 1.3], 2.0, 1000, Feedback::DEFAULT_COMPUTED_TORQUE).unwrap();
        assert!(exact.max_error < 5e-3, "{}", exact.max_error);
        // Zero gains of PD are the open loop, to the step's own difference (the feed-forward is the same).
        close(run(Feedback::Pd { kp: 0.0, kd: 0.0 }).max_error, open, 1e-12);
    }

    fn feedback_gains_beyond_their_range_are_named() {
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        let bad = |f| match eased_motion(&chain, &chain, &[0.0, 0.0], &[1.0, 1.0], 1.0, 10, f) {
            Err(AnimError::OutOfRange { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(bad(Feedback::Pd { kp: -1.0, kd: 0.0 }), "kp");
        assert_eq!(bad(Feedback::ComputedTorque { kp: 1.0, kd: f64::NAN }), "kd");
        assert_eq!(bad(Feedback::Pd { kp: 2e6, kd: 0.0 }), "kp");
        // Every name reads back as its feedback with the default gains; open loop takes no gains.
        for f in Feedback::ALL {
            assert_eq!(Feedback::from_name(f.name()), Some(f));
        }
        assert_eq!(Feedback::from_name("pid"), None);
        assert_eq!(Feedback::DEFAULT_PD.with_gains(1.0, 2.0), Feedback::Pd { kp: 1.0, kd: 2.0 });
        assert_eq!(Feedback::None.with_gains(1.0, 2.0).gains(), (0.0, 0.0));
    }

    fn bad_chains_and_arguments_are_named() {
        let name = |e: AnimError| match e {
            AnimError::OutOfRange { name, .. } | AnimError::LengthMismatch { name, .. } => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(PlanarChain::new(&[], G).unwrap_err()), "links");
        assert_eq!(name(PlanarChain::new(&[Link::rod(1.0, 1.0); 9], G).unwrap_err()), "links");
        assert_eq!(name(PlanarChain::new(&[Link::rod(0.0, 1.0)], G).unwrap_err()), "mass");
        assert_eq!(name(PlanarChain::new(&[Link::rod(1.0, f64::NAN)], G).unwrap_err()), "length");
        assert_eq!(name(PlanarChain::new(&[Link { com: 2.0, ..Link::rod(1.0, 1.0) }], G).unwrap_err()), "com");
        assert_eq!(name(PlanarChain::new(&[Link::rod(1.0, 1.0)], f64::INFINITY).unwrap_err()), "gravity");
        let chain = arm(1.0, 1.0, 1.0, 1.0);
        assert_eq!(name(chain.inverse_dynamics(&[0.0], &[0.0, 0.0], &[0.0, 0.0]).unwrap_err()), "q");
        assert_eq!(name(chain.forward_dynamics(&[0.0, 0.0], &[0.0, f64::NAN], &[0.0, 0.0]).unwrap_err()), "qd");
        let (mut q, mut qd) = (vec![0.1, 0.2], vec![0.0, 0.0]);
        assert_eq!(name(chain.step(&mut q, &mut qd, 0.0, |_| vec![0.0, 0.0]).unwrap_err()), "dt");
        assert_eq!(name(chain.step(&mut q, &mut qd, 0.01, |_| vec![0.0]).unwrap_err()), "tau");
        assert_eq!(q, vec![0.1, 0.2], "nothing changes on an error");
        assert_eq!(name(eased_motion(&chain, &chain, &[0.0, 0.0], &[1.0, 1.0], 0.0, 10, Feedback::None).unwrap_err()), "duration");
    }

    fn a_massless_inertia_link_with_its_mass_at_the_joint_still_solves() {
        // The second link's mass sits on its joint and it has no inertia: M is singular in the second joint
        // (nothing resists turning it). The Cholesky floor keeps the answer finite instead of NaN.
        let chain = PlanarChain::new(&[Link::rod(1.0, 1.0), Link { mass: 1.0, length: 1.0, com: 0.0, inertia: 0.0 }], G).unwrap();
        let qdd = chain.forward_dynamics(&[0.3, 0.2], &[0.0, 0.0], &[0.0, 0.0]).unwrap();
        assert!(qdd.iter().all(|x| x.is_finite()), "{qdd:?}");
    }

    fn simulate_gives_an_energy_change_equal_to_the_work_of_the_torques() {
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        let (q0, tau) = ([0.3, -0.4], [3.0, -1.5]);
        let run = chain.simulate(&q0, &[0.0, 0.0], &tau, 1e-3, 3000).unwrap();
        assert_eq!((run.angles.len(), run.energy.len(), run.work.len()), (2 * 3001, 3001, 3001));
        for k in (0..=3000).step_by(100) {
            let w = tau[0] * (run.angles[2 * k] - q0[0]) + tau[1] * (run.angles[2 * k + 1] - q0[1]);
            assert_eq!(run.work[k], w);
            let change = run.energy[k] - run.energy[0];
            assert_eq!(run.energy_change[k], change);
            // RK4 at 1 ms: 1e-8 J of drift over 3 s (measured) on energies of ~10 J.
            assert!((change - run.work[k]).abs() < 1e-6, "t = {} s: ΔE {change} vs W {}", k as f64 * 1e-3, run.work[k]);
        }
        // The same steps as `step` by hand.
        let (mut q, mut qd) = (q0.to_vec(), vec![0.0, 0.0]);
        for _ in 0..3000 {
            chain.step(&mut q, &mut qd, 1e-3, |_| tau.to_vec()).unwrap();
        }
        assert_eq!(&run.angles[6000..], &q[..]);
    }

    fn a_run_that_leaves_the_bound_is_reported_with_its_method_and_step() {
        let chain = arm(2.0, 1.0, 1.0, 0.8);
        match chain.simulate(&[0.0, 0.0], &[1e11, -1e11], &[0.0, 0.0], 1.0, 1000) {
            Err(AnimError::Diverged { method: "rk4", step }) => assert!(step < 1000, "{step}"),
            other => panic!("{other:?}"),
        }
        assert!(matches!(chain.simulate(&[0.0], &[0.0, 0.0], &[0.0, 0.0], 1e-3, 10), Err(AnimError::LengthMismatch { name: "q0", .. })));
        assert!(matches!(chain.simulate(&[0.0, 0.0], &[0.0, 0.0], &[0.0, 0.0], 1e-3, 0), Err(AnimError::OutOfRange { name: "steps", .. })));
    }

    fn link_angles_are_the_running_sums_of_the_joint_angles() {
        let chain = PlanarChain::new(&[Link::rod(1.0, 1.0), Link::rod(1.0, 1.0), Link::rod(1.0, 0.5)], G).unwrap();
        let q = [0.5, -0.25, 1.0];
        assert_eq!(chain.link_angles(&q).unwrap(), vec![0.5, 0.25, 1.25]);
        // The tip of each link is where joint_positions puts it.
        let p = chain.joint_positions(&q).unwrap();
        let phi = chain.link_angles(&q).unwrap();
        for i in 0..3 {
            let l = chain.links()[i].length;
            assert!((p[i + 1][0] - p[i][0] - l * phi[i].cos()).abs() < 1e-15);
            assert!((p[i + 1][1] - p[i][1] - l * phi[i].sin()).abs() < 1e-15);
        }
    }
}
