//! Rigid bodies: what each orientation integrator does to `‖q‖`, `det R` and the energy, measured against
//! closed forms (a spin about a principal axis, free fall) and the analytic torque-free period (Landau &
//! Lifshitz §37, elliptic functions) of the Dzhanibekov flip. Edge tests are named after their edge.

use crate::common;
use anim_core::rigid::{
    Ground, Integrator, RigidBody, Stepped, cuboid_inertia, mean_interval, sign_changes, torque_free_period,
};
use anim_core::{AnimError, DQuat, DVec3};

const RENORM: Integrator = Integrator::QuaternionEuler { renormalize: true };
const RAW: Integrator = Integrator::QuaternionEuler { renormalize: false };
const ALL: [Integrator; 4] = [Integrator::MatrixEuler, RAW, RENORM, Integrator::ExponentialMap];

/// A 1 × 2 × 3 box of mass 6 (principal moments 6.5, 5, 2.5: z smallest, y intermediate, x largest).
fn racket(integrator: Integrator) -> RigidBody {
    RigidBody::new(6.0, cuboid_inertia(6.0, DVec3::new(1.0, 2.0, 3.0)).unwrap(), integrator).unwrap()
}

/// Spinning mostly about the intermediate axis (y), slightly off it: the tennis-racket flip.
fn tumbling(integrator: Integrator) -> RigidBody {
    let mut b = racket(integrator);
    b.set_state(DVec3::ZERO, DQuat::IDENTITY, DVec3::ZERO, DVec3::new(0.01, 4.0, 0.01)).unwrap();
    b
}

fn run(b: &mut RigidBody, dt: f64, steps: usize) {
    for _ in 0..steps {
        assert_eq!(b.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
    }
}

/// Relative energy drift `max |E/E₀ − 1|` over `steps` steps.
fn energy_drift(integrator: Integrator, dt: f64, steps: usize) -> f64 {
    let mut b = tumbling(integrator);
    let e0 = b.kinetic_energy();
    let mut worst = 0.0f64;
    for _ in 0..steps {
        assert_eq!(b.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
        worst = worst.max((b.kinetic_energy() / e0 - 1.0).abs());
    }
    worst
}

fn run_with(b: &mut RigidBody, dt: f64, steps: usize, torque: DVec3) {
    for _ in 0..steps {
        assert_eq!(b.step(dt, DVec3::ZERO, torque).unwrap(), Stepped::Ok);
    }
}

const HALF: DVec3 = DVec3::new(0.5, 1.0, 1.5);
const G: DVec3 = DVec3::new(0.0, -9.81, 0.0);

/// Steps the racket under gravity with ground contact for `seconds`; the deepest any corner went below the
/// ground (m), and the largest kinetic energy after `settle_after` seconds.
fn drop_box(b: &mut RigidBody, ground: Ground, dt: f64, seconds: f64) -> f64 {
    let mut deepest = 0.0f64;
    for _ in 0..(seconds / dt).round() as usize {
        assert_eq!(b.step(dt, G * b.mass(), DVec3::ZERO).unwrap(), Stepped::Ok);
        let r = b.matrix();
        for c in 0..8 {
            let local = DVec3::new(
                if c & 1 == 0 { -HALF.x } else { HALF.x },
                if c & 2 == 0 { -HALF.y } else { HALF.y },
                if c & 4 == 0 { -HALF.z } else { HALF.z },
            );
            deepest = deepest.max(ground.height - (b.position() + r * local).y);
        }
        b.collide_with_ground(HALF, ground).unwrap();
    }
    deepest
}

common::tests! {
    fn det_growth_is_what_one_step_does_to_det_r() {
        // From the identity, ω = I⁻¹ L exactly; one step multiplies det R by det(I + Δt[ω]×) = 1 + |ω|²Δt²
        // (matrix Euler) or ‖q‖⁶'s growth (the quaternion without renormalising); glam's determinant checks it.
        for integrator in ALL {
            let mut b = tumbling(integrator);
            let w = b.angular_velocity();
            let dt = 0.05;
            let want = integrator.det_growth(w, dt);
            assert_eq!(b.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
            let got = b.rotation_defect().1;
            assert!((got - want).abs() < 1e-13, "{integrator:?}: det R {got}, det_growth {want}");
        }
        let w = DVec3::new(1.0, 2.0, 2.0);
        let skew = anim_core::DMat3::from_cols_array(&[0.0, w.z, -w.y, -w.z, 0.0, w.x, w.y, -w.x, 0.0]);
        let direct = (anim_core::DMat3::IDENTITY + skew * 0.1).determinant();
        assert!((Integrator::MatrixEuler.det_growth(w, 0.1) - direct).abs() < 1e-15, "{direct}");
        assert!((direct - 1.09).abs() < 1e-14, "1 + 9 · 0.01 = {direct}");
        assert_eq!(Integrator::ExponentialMap.det_growth(w, 0.1), 1.0);
    }

    fn cuboid_inertia_is_the_textbook_formula() {
        let i = cuboid_inertia(6.0, DVec3::new(1.0, 2.0, 3.0)).unwrap();
        assert_eq!(i, DVec3::new(6.0 * 13.0 / 12.0, 6.0 * 10.0 / 12.0, 6.0 * 5.0 / 12.0));
    }

    fn exponential_map_keeps_q_unit_over_10000_steps_without_renormalising() {
        let mut b = tumbling(Integrator::ExponentialMap);
        run(&mut b, 0.01, 10_000);
        let n = b.quaternion_norm().unwrap();
        assert!((n - 1.0).abs() < 1e-12, "‖q‖ − 1 = {:e}", n - 1.0);
        let (ortho, det) = b.rotation_defect();
        assert!(ortho < 1e-12 && (det - 1.0).abs() < 1e-12, "{ortho:e} {det}");
    }

    fn renormalised_quaternion_euler_keeps_q_unit() {
        let mut b = tumbling(RENORM);
        run(&mut b, 0.01, 10_000);
        assert!((b.quaternion_norm().unwrap() - 1.0).abs() < 1e-14);
    }

    fn unrenormalised_quaternion_euler_grows_by_the_predicted_factor_each_step() {
        // A spin about a principal axis: ω is constant while q stays on its great circle, and each Euler step
        // q + ½Δt ω q has norm ‖q‖ √(1 + (|ω|Δt/2)²) (the increment is orthogonal to q). ω itself is computed
        // with R = ‖q‖²R̂, so it grows as ‖q‖⁴: the prediction multiplies step by step.
        let mut b = racket(RAW);
        b.set_state(DVec3::ZERO, DQuat::IDENTITY, DVec3::ZERO, DVec3::new(0.0, 0.0, 2.0)).unwrap();
        let (dt, mut predicted) = (0.01, 1.0f64);
        for _ in 0..500 {
            let w = b.angular_velocity().length();
            predicted *= (1.0 + (0.5 * w * dt).powi(2)).sqrt();
            assert_eq!(b.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
        }
        let n = b.quaternion_norm().unwrap();
        assert!((n / predicted - 1.0).abs() < 1e-12, "{n} vs {predicted}");
        assert!(n > 1.002, "‖q‖ = {n}: the drift is there to see");
    }

    fn matrix_euler_leaves_so3_and_its_determinant_grows_each_step() {
        // det(I + Δt[ω]×) = 1 + (|ω|Δt)²: each step multiplies det R by exactly that.
        let mut b = tumbling(Integrator::MatrixEuler);
        let mut det = 1.0f64;
        for _ in 0..1000 {
            let w = b.angular_velocity().length();
            det *= 1.0 + (w * 0.01).powi(2);
            assert_eq!(b.step(0.01, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
        }
        let (ortho, measured) = b.rotation_defect();
        assert!((measured / det - 1.0).abs() < 1e-9, "det R {measured} vs {det}");
        assert!(measured > 1.1 && ortho > 0.01, "det R = {measured}, max |RᵀR − I| = {ortho}");
    }

    fn energy_drift_over_10000_steps_per_integrator() {
        let drift: Vec<f64> = ALL.iter().map(|&i| energy_drift(i, 0.001, 10_000)).collect();
        eprintln!("energy drift over 10,000 steps of 1 ms (matrix, raw q, renormalised q, exp map): {drift:?}");
        let [matrix, raw, renorm, exp] = drift[..] else { unreachable!() };
        // The two that stay on SO(3): about 1% over ten seconds of a 4 rad/s tumble for Euler (first order),
        // far less for the exponential map at its half step (second order).
        assert!(renorm < 0.05 && exp < 1e-3 * renorm, "{renorm:e} {exp:e}");
        // A growing ‖q‖ scales R = ‖q‖²R̂ and with it ω and E ∝ ‖q‖⁴: ten times the drift of the unit ones.
        assert!(raw > 5.0 * exp, "{raw:e} vs {exp:e}");
        // The matrix's columns grow only across ω (the Euler step is [ω]×R), and Rᵀ L with L ∥ ω barely
        // changes: its energy drifts about as much as the renormalised Euler's (det R is where it shows).
        assert!(matrix >= 0.99 * renorm, "{matrix:e} vs {renorm:e}");
    }

    fn energy_drift_is_first_order_for_euler_and_second_order_for_the_exponential_map() {
        for (i, range) in [(RENORM, 1.6..2.5), (Integrator::ExponentialMap, 3.2..5.0)] {
            let coarse = energy_drift(i, 0.002, 2_500);
            let fine = energy_drift(i, 0.001, 5_000);
            let ratio = coarse / fine;
            assert!(range.contains(&ratio), "{i:?}: halving Δt divides the drift by {ratio}");
        }
    }

    fn angular_momentum_is_kept_exactly_without_torque() {
        for i in ALL {
            let mut b = tumbling(i);
            let l0 = b.angular_momentum();
            // 300 steps: beyond about 600 the unrenormalised q runs away (‖q‖ grows faster as ω grows with it).
            run(&mut b, 0.01, 300);
            assert_eq!(b.angular_momentum(), l0, "{i:?}");
        }
    }

    fn body_frame_momentum_keeps_its_length_only_on_so3() {
        let mut exp = tumbling(Integrator::ExponentialMap);
        let mut mat = tumbling(Integrator::MatrixEuler);
        let l = exp.angular_momentum().length();
        run(&mut exp, 0.01, 1000);
        run(&mut mat, 0.01, 1000);
        assert!((exp.body_angular_momentum().length() / l - 1.0).abs() < 1e-12);
        assert!(mat.body_angular_momentum().length() / l - 1.0 > 0.01);
    }

    fn dzhanibekov_flips_at_the_analytic_period() {
        // The intermediate axis's body-frame angular velocity changes sign twice a period; measured with the
        // exponential map at Δt = 0.1 ms against T = 4K(k)/rate from the energy and momentum of the start.
        // The start is 0.25% off the intermediate axis, near the separatrix (T → ∞ as log 1/(1 − k²)): only a
        // second-order rule holds the energy close enough (L² − 2E I₂ is 1e-5 of L² here).
        let mut b = tumbling(Integrator::ExponentialMap);
        let period = torque_free_period(b.inertia(), b.kinetic_energy(), b.angular_momentum().length_squared()).unwrap();
        let dt = 1e-4;
        let (mut t, mut last, mut flips) = (0.0, b.body_angular_velocity().y, Vec::new());
        while flips.len() < 5 {
            assert_eq!(b.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
            t += dt;
            let y = b.body_angular_velocity().y;
            if y.signum() != last.signum() {
                flips.push(t);
            }
            last = y;
            assert!(t < 10.0 * period, "no flips by t = {t}");
        }
        let measured = flips[4] - flips[0];
        eprintln!("Dzhanibekov: two periods measured {measured:.5} s, analytic {:.5} s", 2.0 * period);
        assert!((measured / (2.0 * period) - 1.0).abs() < 5e-5, "{measured} vs {}", 2.0 * period);
    }

    fn torque_free_period_of_a_spin_near_the_largest_axis_uses_the_other_branch() {
        // L² > 2E I₂ (near the largest axis) and L² < 2E I₂ (near the smallest): both finite and positive.
        let i = DVec3::new(6.5, 5.0, 2.5);
        for w in [DVec3::new(3.0, 0.5, 0.1), DVec3::new(0.1, 0.5, 3.0)] {
            let (e, l2) = (0.5 * (i * w).dot(w), (i * w).length_squared());
            let t = torque_free_period(i, e, l2).unwrap();
            assert!(t.is_finite() && t > 0.0, "{w}: {t}");
        }
    }

    fn torque_free_period_of_a_symmetric_top_is_two_pi_over_its_precession() {
        // Two equal moments I⊥ and a third I∥: ω turns about the symmetry axis at Ω = ω∥ (I∥ − I⊥) / I⊥
        // (Landau & Lifshitz §33). An oblate top (I∥ = 3 on z) and a prolate one (I∥ = 3 on x, I⊥ = 1).
        for (i, w, omega) in [
            (DVec3::new(2.0, 2.0, 3.0), DVec3::new(1.0, 0.5, 2.0), 2.0 * (3.0 - 2.0) / 2.0),
            (DVec3::new(3.0, 1.0, 1.0), DVec3::new(0.7, 1.0, -1.0), 0.7 * (3.0 - 1.0) / 1.0),
        ] {
            let (e, l2) = (0.5 * (i * w).dot(w), (i * w).length_squared());
            let t = torque_free_period(i, e, l2).expect("a symmetric top precesses");
            let want = std::f64::consts::TAU / omega;
            assert!((t / want - 1.0).abs() < 1e-12, "{i}, {w}: {t} vs 2π/Ω = {want}");
            // The limit of the general formula as two moments meet.
            let near = i + DVec3::new(0.0, 1e-9, 0.0) * if i.x == 3.0 { -1.0 } else { 1.0 };
            let general = torque_free_period(near, 0.5 * (near * w).dot(w), (near * w).length_squared()).unwrap();
            assert!((general / want - 1.0).abs() < 1e-6, "{near}: {general} vs {want}");
        }
        // A top turning about an axis across its symmetry axis does not precess.
        let (i, w) = (DVec3::new(2.0, 2.0, 3.0), DVec3::new(1.0, 0.5, 0.0));
        assert_eq!(torque_free_period(i, 0.5 * (i * w).dot(w), (i * w).length_squared()), None);
    }

    fn torque_free_period_on_the_separatrix_is_none() {
        let i = DVec3::new(6.5, 5.0, 2.5);
        let w = DVec3::new(0.0, 2.0, 0.0);
        assert_eq!(torque_free_period(i, 0.5 * (i * w).dot(w), (i * w).length_squared()), None);
        assert_eq!(torque_free_period(DVec3::new(1.5, 1.5, 1.5), 1.0, 3.0), None, "three equal moments");
        assert_eq!(torque_free_period(i, 0.0, 0.0), None, "at rest");
    }

    fn spin_about_a_principal_axis_is_the_exact_rotation_for_the_exponential_map() {
        let mut b = racket(Integrator::ExponentialMap);
        let w = DVec3::new(0.0, 0.0, 3.0);
        b.set_state(DVec3::ZERO, DQuat::IDENTITY, DVec3::ZERO, w).unwrap();
        run(&mut b, 0.01, 1000);
        let exact = DQuat::from_axis_angle(DVec3::Z, 3.0 * 10.0);
        assert!(b.orientation().dot(exact).abs() > 1.0 - 1e-12, "{} vs {exact}", b.orientation());
    }

    fn free_fall_is_semi_implicit_euler_in_closed_form() {
        // v_n = v₀ + n g Δt, x_n = x₀ + n v₀ Δt + g Δt² n(n+1)/2 (momentum first, then position).
        let mut b = racket(RENORM);
        let (x0, v0, g) = (DVec3::new(0.0, 10.0, 0.0), DVec3::new(1.0, 2.0, 0.0), DVec3::new(0.0, -9.81, 0.0));
        b.set_state(x0, DQuat::IDENTITY, v0, DVec3::ZERO).unwrap();
        let (dt, n) = (0.01, 300.0);
        for _ in 0..300 {
            assert_eq!(b.step(dt, g * b.mass(), DVec3::ZERO).unwrap(), Stepped::Ok);
        }
        let x = x0 + v0 * (n * dt) + g * (dt * dt * n * (n + 1.0) / 2.0);
        assert!((b.position() - x).length() < 1e-10, "{} vs {x}", b.position());
        assert!((b.velocity() - (v0 + g * (n * dt))).length() < 1e-10);
    }

    fn a_torque_changes_the_angular_momentum_by_its_impulse() {
        let mut b = racket(Integrator::ExponentialMap);
        let tau = DVec3::new(0.5, -1.0, 2.0);
        run_with(&mut b, 0.01, 100, tau);
        assert!((b.angular_momentum() - tau).length() < 1e-12, "{}", b.angular_momentum());
    }

    fn diverged_step_keeps_the_state_before_it() {
        // Explicit Euler on the matrix with a large step: det R multiplies by 1 + (|ω|Δt)² a step while ω grows
        // with R², so it leaves f64 within a few dozen steps.
        let mut b = racket(Integrator::MatrixEuler);
        b.set_state(DVec3::ZERO, DQuat::IDENTITY, DVec3::ZERO, DVec3::new(3.0, 20.0, 1.0)).unwrap();
        for n in 0..10_000 {
            let before = b.clone();
            match b.step(0.1, DVec3::ZERO, DVec3::ZERO).unwrap() {
                Stepped::Ok => {}
                Stepped::Diverged => {
                    assert_eq!(b, before, "the state is the one before the step");
                    assert!(b.kinetic_energy().is_finite() && n > 2);
                    return;
                }
            }
        }
        panic!("never diverged");
    }

    fn zero_angular_velocity_is_no_rotation() {
        for i in ALL {
            let mut b = racket(i);
            run(&mut b, 0.01, 100);
            assert_eq!(b.orientation(), DQuat::IDENTITY, "{i:?}");
        }
    }

    fn bad_arguments_are_named() {
        let name = |e: AnimError| match e {
            AnimError::OutOfRange { name, .. } => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(RigidBody::new(0.0, DVec3::ONE, RENORM).unwrap_err()), "mass");
        assert_eq!(name(RigidBody::new(1.0, DVec3::new(1.0, f64::NAN, 1.0), RENORM).unwrap_err()), "inertia.y");
        assert_eq!(
            name(RigidBody::new(1.0, DVec3::new(3.0, 1.0, 1.0), RENORM).unwrap_err()),
            "inertia.x",
            "triangle inequality"
        );
        assert_eq!(name(cuboid_inertia(1.0, DVec3::new(1.0, 0.0, 1.0)).unwrap_err()), "size.y");
        let mut b = racket(RENORM);
        assert_eq!(name(b.step(0.0, DVec3::ZERO, DVec3::ZERO).unwrap_err()), "dt");
        assert_eq!(name(b.step(2.0, DVec3::ZERO, DVec3::ZERO).unwrap_err()), "dt");
        assert_eq!(name(b.step(0.01, DVec3::new(f64::INFINITY, 0.0, 0.0), DVec3::ZERO).unwrap_err()), "force");
        assert_eq!(
            name(b.set_state(DVec3::ZERO, DQuat::IDENTITY, DVec3::ZERO, DVec3::splat(1e300)).unwrap_err()),
            "angularVelocity"
        );
        assert_eq!(
            b.set_state(DVec3::ZERO, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), DVec3::ZERO, DVec3::ZERO).unwrap_err(),
            AnimError::ZeroQuaternion
        );
        assert_eq!(b, racket(RENORM), "refused calls change nothing");
    }

    fn a_thin_plate_meets_the_triangle_inequality_with_equality() {
        let i = cuboid_inertia(2.0, DVec3::new(1.0, 3.0, 1e-9)).unwrap();
        assert!(RigidBody::new(2.0, i, RENORM).is_ok(), "{i}");
    }

    fn a_box_dropped_flat_bounces_back_with_the_restitution() {
        // Falling on its largest face (the y half-extent is 1, so the bottom is at y − 1), from 2 m up.
        let mut b = racket(Integrator::ExponentialMap);
        b.set_state(DVec3::new(0.0, 3.0, 0.0), DQuat::IDENTITY, DVec3::ZERO, DVec3::ZERO).unwrap();
        let ground = Ground { height: 0.0, restitution: 0.5, friction: 0.5 };
        let dt = 1e-3;
        let mut before = 0.0;
        for _ in 0..2000 {
            let v = b.velocity().y;
            assert_eq!(b.step(dt, G * b.mass(), DVec3::ZERO).unwrap(), Stepped::Ok);
            let vy = b.velocity().y;
            if b.collide_with_ground(HALF, ground).unwrap() > 0 {
                before = vy.min(v);
                break;
            }
        }
        assert!(before < -5.0, "it fell: {before}");
        // Sequential impulses over the four touching corners converge geometrically: 1e-5 after 32 passes.
        common::close(b.velocity().y, -0.5 * before, 1e-4 * before.abs());
        assert!(b.angular_velocity().length() < 1e-3, "a flat landing does not spin it: {}", b.angular_velocity());
    }

    fn a_tumbling_box_lands_and_comes_to_rest_on_a_face() {
        let mut b = racket(Integrator::ExponentialMap);
        b.set_state(DVec3::new(0.0, 4.0, 0.0), DQuat::from_euler(glam::EulerRot::XYZ, 0.4, 0.3, 0.2), DVec3::new(1.0, 0.0, 0.0), DVec3::new(2.0, 1.0, 3.0)).unwrap();
        let ground = Ground { height: 0.0, restitution: 0.3, friction: 0.6 };
        let deepest = drop_box(&mut b, ground, 1e-3, 6.0);
        assert!(deepest < 0.03, "a corner went {deepest} m into the ground");
        assert!(b.kinetic_energy() < 1e-4, "still moving: E = {}", b.kinetic_energy());
        // At rest on a face: the centre is one of the half-extents above the ground.
        let y = b.position().y;
        assert!([0.5, 1.0, 1.5].iter().any(|h| (y - h).abs() < 0.01), "resting with its centre at {y}");
    }

    fn with_full_restitution_and_no_friction_a_flat_drop_keeps_its_energy() {
        let mut b = racket(Integrator::ExponentialMap);
        b.set_state(DVec3::new(0.0, 3.0, 0.0), DQuat::IDENTITY, DVec3::ZERO, DVec3::ZERO).unwrap();
        let total = |b: &RigidBody| b.kinetic_energy() - b.mass() * G.y * b.position().y;
        let e0 = total(&b);
        let _ = drop_box(&mut b, Ground { height: 0.0, restitution: 1.0, friction: 0.0 }, 1e-4, 1.2);
        assert!((total(&b) / e0 - 1.0).abs() < 0.01, "{} vs {e0}", total(&b));
    }

    fn ground_arguments_are_named() {
        let mut b = racket(RENORM);
        let ok = Ground { height: 0.0, restitution: 0.5, friction: 0.5 };
        let name = |e: AnimError| match e {
            AnimError::OutOfRange { name, .. } => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(b.collide_with_ground(DVec3::new(0.0, 1.0, 1.0), ok).unwrap_err()), "half.x");
        assert_eq!(name(b.collide_with_ground(HALF, Ground { restitution: 1.5, ..ok }).unwrap_err()), "restitution");
        assert_eq!(name(b.collide_with_ground(HALF, Ground { friction: -1.0, ..ok }).unwrap_err()), "friction");
        assert_eq!(name(b.collide_with_ground(HALF, Ground { height: f64::NAN, ..ok }).unwrap_err()), "height");
        assert_eq!(b.collide_with_ground(HALF, Ground { height: -10.0, ..ok }).unwrap(), 0, "far above the ground");
    }

    fn flips_found_by_sign_changes_are_the_ones_counted_by_hand() {
        let mut b = tumbling(Integrator::ExponentialMap);
        let period = b.torque_free_period().unwrap();
        assert_eq!(Some(period), torque_free_period(b.inertia(), b.rotational_energy(), b.angular_momentum().length_squared()));
        let dt = 1e-3;
        let (mut times, mut values, mut by_hand) = (vec![0.0], vec![b.body_angular_velocity().y], Vec::new());
        for k in 1..=(3.0 * period / dt) as usize {
            assert_eq!(b.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
            let y = b.body_angular_velocity().y;
            if y.signum() != values[values.len() - 1].signum() {
                by_hand.push(k as f64 * dt);
            }
            times.push(k as f64 * dt);
            values.push(y);
        }
        let flips = sign_changes(&times, &values).unwrap();
        assert_eq!(flips, by_hand);
        assert!(flips.len() >= 4, "{flips:?}");
        // Two flips a period.
        let half = mean_interval(&flips).unwrap();
        assert!((2.0 * half / period - 1.0).abs() < 0.02, "{} vs {period}", 2.0 * half);
    }

    fn a_zero_sample_neither_makes_nor_ends_a_flip() {
        assert_eq!(sign_changes(&[0.0, 1.0, 2.0, 3.0], &[1.0, 0.0, 1.0, -1.0]).unwrap(), vec![3.0]);
        assert_eq!(sign_changes(&[0.0, 1.0, 2.0], &[1.0, 0.0, -1.0]).unwrap(), vec![2.0]);
        assert_eq!(sign_changes(&[0.0, 1.0, 2.0], &[0.0, 0.0, -1.0]).unwrap(), Vec::<f64>::new());
        assert_eq!(sign_changes(&[0.0, 1.0, 2.0], &[1.0, f64::NAN, -1.0]).unwrap(), vec![2.0]);
        assert!(matches!(sign_changes(&[0.0], &[]), Err(AnimError::LengthMismatch { name: "values", .. })));
        assert_eq!(mean_interval(&[1.0]), None);
        assert_eq!(mean_interval(&[1.0, 2.0, 4.0]), Some(1.5));
    }

    fn total_energy_adds_the_potential_m_g_y_to_the_kinetic() {
        let mut b = racket(Integrator::ExponentialMap);
        b.set_state(DVec3::new(0.0, 2.0, 0.0), DQuat::IDENTITY, DVec3::new(1.0, 0.0, 0.0), DVec3::new(0.0, 0.0, 2.0)).unwrap();
        // ½ m v² = 3 J; ½ I_z ω_z² = ½ · 2.5 · 4 = 5 J; m g y = 6 · 9.81 · 2.
        assert!((b.rotational_energy() - 5.0).abs() < 1e-12);
        assert!((b.kinetic_energy() - 8.0).abs() < 1e-12);
        assert!((b.total_energy(9.81) - (8.0 + 6.0 * 9.81 * 2.0)).abs() < 1e-12);
        assert_eq!(b.total_energy(0.0), b.kinetic_energy());
        assert_eq!(b.body_momentum_norm(), b.body_angular_momentum().length());
        assert_eq!(anim_core::rigid::half_extents(DVec3::new(1.0, 2.0, 3.0)), DVec3::new(0.5, 1.0, 1.5));
    }
}
