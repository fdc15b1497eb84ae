//! Mass–spring systems: each integrator against the harmonic oscillator's closed forms (explicit Euler's
//! energy grows by exactly `1 + ω²Δt²` a step, the symplectic ones keep it bounded and the period right,
//! both go unstable past `ω Δt = 2`), then the cloth and the jelly: pinned points stay, nothing goes through
//! the ground, the damped motion settles, a blow-up is refused without losing the state, runs repeat bit
//! for bit. Edge tests are named after their edge.

use crate::common;
use anim_core::AnimError;
use anim_core::DVec3;
use anim_core::elastic::{self, Integrator, Material, Spring, SpringKind, SpringSystem, Stepped};
use std::f64::consts::PI;

const ALL: [Integrator; 3] = [Integrator::ExplicitEuler, Integrator::SemiImplicitEuler, Integrator::Verlet];

/// One free point of mass `m` on a spring of stiffness `k` to a pinned point, no gravity, drag or
/// damping: a harmonic oscillator of ω = √(k/m), started stretched by 0.1.
fn oscillator(k: f64, m: f64, integrator: Integrator) -> SpringSystem {
    let material = Material { stiffness: [k, 0.0, 0.0], damping: 0.0, drag: 0.0, gravity: 0.0, ground: None };
    let spring = Spring { a: 0, b: 1, rest: 1.0, kind: SpringKind::Structural };
    let mut s =
        SpringSystem::new(&[DVec3::ZERO, DVec3::new(1.1, 0.0, 0.0)], m, &[spring], material, integrator).unwrap();
    s.pin(0, Some(DVec3::ZERO)).unwrap();
    s
}

fn total(s: &SpringSystem) -> f64 {
    let (k, e, g) = s.energy();
    k + e + g
}

fn lowest(s: &SpringSystem) -> f64 {
    s.positions().iter().map(|p| p.y).fold(f64::INFINITY, f64::min)
}

common::tests! {
    fn explicit_euler_multiplies_the_energy_by_one_plus_omega_dt_squared_each_step() {
        // ωΔt = 0.1: ×1.01 a step; 200 steps (×7.3) keep the swing short of the pinned point.
        let (k, m, dt) = (100.0, 1.0, 0.01);
        let mut s = oscillator(k, m, Integrator::ExplicitEuler);
        let mut e = total(&s);
        for _ in 0..200 {
            assert_eq!(s.step(dt).unwrap(), Stepped::Ok);
            e *= 1.0 + k / m * dt * dt;
            let got = total(&s);
            assert!((got / e - 1.0).abs() < 1e-9, "{got} vs {e}");
        }
        assert!(total(&s) > 7.0 * 0.5 * k * 0.01, "it grew: {}", total(&s));
    }

    fn explicit_euler_growth_is_the_eigenvalue_modulus_whose_square_the_energy_takes_each_step() {
        // ω = √(k/m) = 10 rad/s, Δt = 0.01: |1 ± 0.1i| = √1.01; the oscillator's energy ratio per step is its square.
        let (k, m, dt) = (100.0f64, 1.0, 0.01);
        let g = SpringSystem::explicit_euler_growth((k / m).sqrt(), dt);
        assert!((g - 1.01f64.sqrt()).abs() < 1e-15, "{g}");
        let mut s = oscillator(k, m, Integrator::ExplicitEuler);
        let e0 = total(&s);
        assert_eq!(s.step(dt).unwrap(), Stepped::Ok);
        assert!((total(&s) / e0 - g * g).abs() < 1e-12, "{} vs {}", total(&s) / e0, g * g);
        // Above 1 for any step, and exactly 1 only without one.
        assert!(SpringSystem::explicit_euler_growth(1.0, 1e-4) > 1.0);
        assert_eq!(SpringSystem::explicit_euler_growth(0.0, 0.01), 1.0);
    }

    fn the_symplectic_integrators_keep_the_energy_bounded_over_10000_steps() {
        for i in [Integrator::SemiImplicitEuler, Integrator::Verlet] {
            let mut s = oscillator(100.0, 1.0, i);
            let e0 = total(&s);
            let mut worst = 0.0f64;
            for _ in 0..10_000 {
                assert_eq!(s.step(0.01).unwrap(), Stepped::Ok);
                worst = worst.max((total(&s) / e0 - 1.0).abs());
            }
            // The energy measured from x and the step's v oscillates by about ωΔt/2 = 5% and never drifts.
            assert!(worst < 0.06, "{i:?}: energy off by up to {worst}");
        }
    }

    fn the_symplectic_integrators_swing_at_the_oscillators_period() {
        // ω = 10: T = 0.6283 s. The discrete rules turn by 2·asin(ωΔt/2) a step: 1.25e-5 relative at Δt = 0.5 ms.
        for i in [Integrator::SemiImplicitEuler, Integrator::Verlet] {
            let mut s = oscillator(100.0, 1.0, i);
            let dt = 5e-4;
            let (mut t, mut last, mut crossings) = (0.0, 0.1f64, Vec::new());
            while crossings.len() < 5 {
                assert_eq!(s.step(dt).unwrap(), Stepped::Ok);
                t += dt;
                let x = s.positions()[1].x - 1.0;
                if x.signum() != last.signum() {
                    crossings.push(t - dt * x / (x - last));
                }
                last = x;
            }
            let period = (crossings[4] - crossings[0]) / 2.0;
            assert!((period / (2.0 * PI / 10.0) - 1.0).abs() < 1e-3, "{i:?}: {period}");
        }
    }

    fn past_omega_dt_of_two_the_symplectic_integrators_blow_up_and_below_they_do_not() {
        // ω = 100: ωΔt = 1.9 at Δt = 19 ms, 2.1 at 21 ms.
        for i in [Integrator::SemiImplicitEuler, Integrator::Verlet] {
            let mut stable = oscillator(10_000.0, 1.0, i);
            for _ in 0..10_000 {
                assert_eq!(stable.step(0.019).unwrap(), Stepped::Ok, "{i:?} at ωΔt = 1.9");
            }
            let mut unstable = oscillator(10_000.0, 1.0, i);
            let diverged = (0..10_000).any(|_| unstable.step(0.021).unwrap() == Stepped::Diverged);
            assert!(diverged, "{i:?} at ωΔt = 2.1 stayed finite");
        }
    }

    fn a_diverged_step_keeps_the_state_before_it() {
        let mut s = SpringSystem::cloth(8, 1.0, 0.5, 1.0, Material { stiffness: [5e4, 5e4, 5e4], ..Material::default() }, Integrator::ExplicitEuler).unwrap();
        for _ in 0..10_000 {
            let before = s.clone();
            if s.step(0.01).unwrap() == Stepped::Diverged {
                assert_eq!(s, before);
                assert!(s.positions().iter().all(|p| p.is_finite()));
                return;
            }
        }
        panic!("explicit Euler on a stiff cloth never diverged");
    }

    fn a_cloth_falls_and_hangs_from_its_pins() {
        for i in [Integrator::SemiImplicitEuler, Integrator::Verlet] {
            let mut s = SpringSystem::cloth(16, 1.0, 0.5, 1.0, Material::default(), i).unwrap();
            let pins: Vec<DVec3> = [0, 15].iter().map(|&k| s.positions()[k]).collect();
            for _ in 0..3000 {
                assert_eq!(s.step(1e-3).unwrap(), Stepped::Ok, "{i:?}");
            }
            assert_eq!(s.positions()[0], pins[0]);
            assert_eq!(s.positions()[15], pins[1]);
            assert!(lowest(&s) < 1.0 - 0.8, "{i:?}: the cloth hangs down to {}", lowest(&s));
            // Every structural spring within 15% of its rest length (a cloth barely stretches).
            for sp in s.springs().iter().filter(|sp| sp.kind == SpringKind::Structural) {
                let len = (s.positions()[sp.a as usize] - s.positions()[sp.b as usize]).length();
                assert!((len / sp.rest - 1.0).abs() < 0.15, "{i:?}: stretched {}", len / sp.rest);
            }
        }
    }

    fn a_jelly_dropped_on_the_ground_lands_and_settles_above_it() {
        let material = Material { stiffness: [800.0, 400.0, 100.0], damping: 0.05, ground: Some(0.0), ..Material::default() };
        let mut s = SpringSystem::jelly(5, 0.5, 1.0, 0.8, material, Integrator::SemiImplicitEuler).unwrap();
        let e_start = total(&s);
        for _ in 0..4000 {
            assert_eq!(s.step(1e-3).unwrap(), Stepped::Ok);
            assert!(lowest(&s) >= 0.0, "through the ground: {}", lowest(&s));
        }
        let centre = s.positions().iter().map(|p| p.y).sum::<f64>() / s.len() as f64;
        assert!((centre - 0.25).abs() < 0.08, "it rests on the ground, centre at {centre}");
        let (kinetic, _, _) = s.energy();
        assert!(kinetic < 1e-3 && total(&s) < e_start, "settled: kinetic {kinetic}");
    }

    fn runs_repeat_bit_for_bit() {
        let run = || {
            let mut s = SpringSystem::cloth(10, 1.0, 0.5, 1.0, Material::default(), Integrator::Verlet).unwrap();
            for _ in 0..500 {
                let _ = s.step(2e-3).unwrap();
            }
            s
        };
        assert_eq!(run(), run());
    }

    fn a_dragged_point_goes_where_it_is_pinned_and_pulls_its_neighbours() {
        let mut s = SpringSystem::cloth(8, 1.0, 0.5, 1.0, Material { gravity: 0.0, ground: None, ..Material::default() }, Integrator::SemiImplicitEuler).unwrap();
        let corner = 63;
        let before = s.positions()[corner - 1];
        let target = s.positions()[corner] + DVec3::new(0.0, 0.6, 0.0);
        s.pin(corner, Some(target)).unwrap();
        for _ in 0..500 {
            let _ = s.step(1e-3).unwrap();
        }
        assert_eq!(s.positions()[corner], target);
        assert!(s.positions()[corner - 1].y > before.y + 0.1, "the neighbour followed");
        s.pin(corner, None).unwrap();
        assert!(!s.is_pinned(corner));
    }

    fn the_grid_surface_has_two_triangles_a_cell_with_unit_normals() {
        let s = SpringSystem::cloth(6, 1.0, 0.5, 1.0, Material::default(), Integrator::Verlet).unwrap();
        let mut out = Vec::new();
        s.grid_surface_f32(6, [0.8, 0.3, 0.2], &mut out);
        assert_eq!(out.len(), 2 * 5 * 5 * 3 * 9);
        for v in out.chunks_exact(9) {
            let n = (v[3] * v[3] + v[4] * v[4] + v[5] * v[5]).sqrt();
            assert!((n - 1.0).abs() < 1e-5, "normal length {n}");
        }
        s.grid_surface_f32(5, [0.8, 0.3, 0.2], &mut out);
        assert!(out.is_empty(), "a grid that is not this system's draws nothing");
    }

    fn explicit_euler_blows_up_where_the_symplectic_ones_hang_still() {
        // The same stiff cloth, the same 0.5 ms step (its fastest mode at ωΔt ≈ 1, under the symplectic
        // rules' bound of 2): semi-implicit and Verlet hang; explicit Euler grows that mode ×2 a step.
        let stiff = Material { stiffness: [2000.0, 1000.0, 200.0], ..Material::default() };
        let mut outcomes = Vec::new();
        for i in ALL {
            let mut s = SpringSystem::cloth(12, 1.0, 0.5, 1.0, stiff, i).unwrap();
            outcomes.push((0..2000).any(|_| s.step(5e-4).unwrap() == Stepped::Diverged));
        }
        assert_eq!(outcomes, [true, false, false]);
    }

    fn bad_systems_and_arguments_are_named() {
        let name = |e: AnimError| match e {
            AnimError::OutOfRange { name, .. } => name,
            other => panic!("{other:?}"),
        };
        let m = Material::default();
        assert_eq!(name(SpringSystem::cloth(1, 1.0, 1.0, 1.0, m, Integrator::Verlet).unwrap_err()), "n");
        assert_eq!(name(SpringSystem::cloth(8, -1.0, 1.0, 1.0, m, Integrator::Verlet).unwrap_err()), "size");
        assert_eq!(name(SpringSystem::jelly(17, 1.0, 1.0, 1.0, m, Integrator::Verlet).unwrap_err()), "n");
        assert_eq!(name(SpringSystem::cloth(8, 1.0, 0.0, 1.0, m, Integrator::Verlet).unwrap_err()), "mass");
        let bad = Material { stiffness: [f64::NAN, 1.0, 1.0], ..m };
        assert_eq!(name(SpringSystem::cloth(8, 1.0, 1.0, 1.0, bad, Integrator::Verlet).unwrap_err()), "stiffness");
        let mut s = SpringSystem::cloth(4, 1.0, 1.0, 1.0, m, Integrator::Verlet).unwrap();
        assert_eq!(name(s.step(0.0).unwrap_err()), "dt");
        assert_eq!(name(s.step(0.5).unwrap_err()), "dt");
        assert_eq!(name(s.pin(16, None).unwrap_err()), "i");
        assert_eq!(name(s.pin(3, Some(DVec3::new(f64::INFINITY, 0.0, 0.0))).unwrap_err()), "at");
        assert_eq!(name(s.set_material(Material { damping: -1.0, ..m }).unwrap_err()), "damping");
        let coincident = Spring { a: 0, b: 1, rest: 0.0, kind: SpringKind::Bend };
        assert_eq!(name(SpringSystem::new(&[DVec3::ZERO, DVec3::X], 1.0, &[coincident], m, Integrator::Verlet).unwrap_err()), "springs");
    }

    fn the_frequency_bound_is_above_the_oscillators_frequency_and_within_twice_it() {
        // One spring to a pinned point: ω = √(k/m) = 10; the bound is √(2k/m) = 14.1.
        let s = oscillator(100.0, 1.0, Integrator::Verlet);
        let b = s.frequency_bound();
        assert!((b - (200.0f64).sqrt()).abs() < 1e-12, "{b}");
        // And the cloth that explicit Euler loses at 0.5 ms but the symplectic rules hold: bound·Δt < 2.
        let cloth = SpringSystem::cloth(12, 1.0, 0.5, 1.0, Material { stiffness: [2000.0, 1000.0, 200.0], ..Material::default() }, Integrator::Verlet).unwrap();
        assert!(cloth.frequency_bound() * 5e-4 < 2.0, "{}", cloth.frequency_bound() * 5e-4);
        assert!((cloth.point_mass() - 0.5 / 144.0).abs() < 1e-15);
    }

    fn with_stiffness_gives_shear_and_bending_their_named_shares() {
        let m = Material::with_stiffness(300.0);
        assert_eq!(m.stiffness, [300.0, 300.0 * elastic::SHEAR_RATIO, 300.0 * elastic::BEND_RATIO]);
        assert_eq!(m.stiffness, [300.0, 150.0, 30.0]);
        assert_eq!(Material { stiffness: Material::default().stiffness, ..m }, Material::default());
    }

    fn nearest_is_the_point_at_the_least_distance_and_the_first_of_equals() {
        let s = SpringSystem::cloth(4, 1.0, 0.5, 1.0, Material::default(), Integrator::Verlet).unwrap();
        for (i, p) in s.positions().iter().enumerate() {
            assert_eq!(s.nearest(*p + DVec3::new(1e-3, 0.0, 0.0)), i);
        }
        let far = DVec3::new(100.0, 0.0, 0.0);
        let by_hand = (0..s.len()).min_by(|&a, &b| s.positions()[a].distance(far).total_cmp(&s.positions()[b].distance(far))).unwrap();
        assert_eq!(s.nearest(far), by_hand);
    }

    fn advance_takes_the_steps_wall_time_owes_and_stops_where_a_step_diverges() {
        use anim_core::stepping::{Advanced, StepParams};
        let mut a = SpringSystem::cloth(6, 1.0, 0.5, 1.0, Material::default(), Integrator::Verlet).unwrap();
        let mut b = a.clone();
        let p = StepParams::new(1e-3, 400).unwrap();
        assert_eq!(a.advance(0.0165, &p).unwrap(), Advanced { steps: 16, diverged: false });
        for _ in 0..16 {
            assert_eq!(b.step(1e-3).unwrap(), Stepped::Ok);
        }
        assert_eq!(a.positions(), b.positions());
        // The half step owed is taken with the next frame's time.
        assert_eq!(a.advance(0.0165, &p).unwrap().steps, 17);
        let mut stiff = SpringSystem::cloth(6, 1.0, 0.5, 1.0, Material::with_stiffness(1e6), Integrator::ExplicitEuler).unwrap();
        let before = stiff.positions().to_vec();
        let r = stiff.advance(1.0, &StepParams::new(0.05, 20).unwrap()).unwrap();
        assert!(r.diverged, "{r:?}");
        assert!(stiff.positions().iter().all(|p| p.is_finite()));
        assert_ne!(stiff.positions(), &before[..]);
        assert!(a.advance(-1.0, &p).is_err());
    }

    fn a_released_point_leaves_at_the_given_velocity_under_every_integrator() {
        // One free point, nothing acting on it: a step of dt after the release moves it by velocity·dt under
        // each integrator (Verlet's previous position set from the velocity), and it stays free.
        let v = DVec3::new(1.5, -2.0, 0.25);
        let dt = 0.01;
        for integrator in ALL {
            let material = Material { stiffness: [0.0; 3], damping: 0.0, drag: 0.0, gravity: 0.0, ground: None };
            let mut s = SpringSystem::new(&[DVec3::new(0.5, 1.0, 0.0)], 1.0, &[], material, integrator).unwrap();
            s.pin(0, Some(DVec3::new(0.5, 1.0, 0.0))).unwrap();
            s.release(0, v, dt).unwrap();
            assert!(!s.is_pinned(0));
            for k in 1..=3 {
                assert_eq!(s.step(dt).unwrap(), Stepped::Ok);
                let want = DVec3::new(0.5, 1.0, 0.0) + v * (dt * f64::from(k));
                assert!(s.positions()[0].distance(want) < 1e-12, "{integrator:?} step {k}: {:?} vs {want:?}", s.positions()[0]);
            }
        }
    }

    fn a_release_with_a_bad_index_velocity_or_step_is_named_and_changes_nothing() {
        let mut s = SpringSystem::cloth(4, 1.0, 0.5, 1.0, Material::default(), Integrator::Verlet).unwrap();
        s.pin(3, Some(DVec3::new(0.0, 1.0, 0.0))).unwrap();
        let before = s.clone();
        let named = |r: Result<(), AnimError>, name: &str| match r {
            Err(AnimError::OutOfRange { name: n, .. }) => assert_eq!(n, name),
            other => panic!("{name}: {other:?}"),
        };
        named(s.release(16, DVec3::ZERO, 0.01), "i");
        named(s.release(3, DVec3::new(f64::NAN, 0.0, 0.0), 0.01), "velocity");
        named(s.release(3, DVec3::new(1e13, 0.0, 0.0), 0.01), "velocity");
        named(s.release(3, DVec3::ZERO, 0.0), "dt");
        named(s.release(3, DVec3::ZERO, 0.5), "dt");
        assert!(s == before, "a refused release changed the system");
        assert!(s.is_pinned(3));
    }
}
