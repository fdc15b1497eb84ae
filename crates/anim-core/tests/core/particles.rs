//! Particle systems: the generator against the PCG reference stream; the emitter's births, lifetimes and
//! capacity; the update against closed forms (free fall under semi-implicit Euler, terminal velocity,
//! relaxation to the wind, a bounce's restitution, a circular orbit about an attractor); the vectorised
//! update equal to the portable one bit for bit (meaningful in the wasm build); runs repeated from a seed;
//! the fluid kept in its box, settling to its rest density; the flock's invariants (speeds within bounds,
//! no agent in an obstacle or out of its box, no NaN) and its orientations along the velocities. Edge
//! tests are named after their edge.

use crate::common;
use anim_core::AnimError;
use anim_core::particles::{
    self, Attractor, Emitter, Flock, FlockParams, Fluid, FluidParams, Forces, Ground, INSTANCE_FLOATS, MAX_ATTRACTORS,
    MAX_STEPS_PER_ADVANCE, ParticleSystem, Rng, orientation_along,
};
use glam::{Quat, Vec3};

const DT: f32 = 1.0 / 120.0;

/// An emitter that is born still at the origin with a fixed lifetime, and no forces at all.
fn still(rate: f32, life: f32) -> (Emitter, Forces) {
    let (mut e, mut f, _) = particles::fountain(rate);
    e.origin = Vec3::new(0.0, 10.0, 0.0);
    e.radius = 0.0;
    e.speed = [0.0, 0.0];
    e.lifetime = [life, life];
    f.gravity = Vec3::ZERO;
    f.drag = 0.0;
    (e, f)
}

/// A system holding exactly one particle, born at `at` with velocity `v` (the emitter then stops).
fn one_particle(at: Vec3, v: Vec3, forces: Forces, ground: Option<Ground>) -> ParticleSystem {
    let (mut e, _) = still(0.0, 100.0);
    e.origin = at;
    e.rate = 1.0 / DT;
    e.speed = [v.length(), v.length()];
    e.direction = if v.length() > 0.0 { v } else { Vec3::Y };
    e.cone = 0.0;
    let mut s = ParticleSystem::new(1, DT, 1, e, forces, ground).unwrap();
    s.step();
    assert_eq!(s.len(), 1);
    e.rate = 0.0;
    s.set_emitter(e).unwrap();
    s
}

fn no_forces() -> Forces {
    still(0.0, 1.0).1
}

fn same_state(a: &ParticleSystem, b: &ParticleSystem) -> bool {
    a.len() == b.len()
        && a.state().iter().zip(b.state()).all(|(x, y)| x.iter().zip(y).all(|(p, q)| p.to_bits() == q.to_bits()))
}

common::tests! {
    fn pcg32_matches_the_reference_stream() {
        // pcg32_srandom_r(42, 54), the reference code's demo (pcg-c-basic).
        let mut r = Rng::with_stream(42, 54);
        let expected = [0xa15c_02b7u32, 0x7b47_f409, 0xba1d_3330, 0x83d2_f293, 0xbfa4_784b, 0xcbed_606e];
        for e in expected {
            assert_eq!(r.next_u32(), e);
        }
    }

    fn rng_unit_is_uniform_on_zero_to_one() {
        let mut r = Rng::new(7);
        let mut bins = [0u32; 10];
        for _ in 0..100_000 {
            let u = r.unit();
            assert!((0.0..1.0).contains(&u));
            bins[(u * 10.0) as usize] += 1;
        }
        // χ² with 9 degrees of freedom: 27.9 is its 0.1% tail.
        let chi2: f64 = bins.iter().map(|&b| (f64::from(b) - 10_000.0).powi(2) / 10_000.0).sum();
        assert!(chi2 < 27.9, "χ² = {chi2}, bins {bins:?}");
    }

    fn births_follow_the_rate_and_deaths_the_lifetime() {
        let (e, f) = still(600.0, 0.5);
        let mut s = ParticleSystem::new(10_000, DT, 3, e, f, None).unwrap();
        for step in 1..=120 {
            s.step();
            let t = step as f32 * DT;
            // Alive: born within the last lifetime (600/s × min(t, 0.5 s)), to one step's births.
            let expected = 600.0 * t.min(0.5);
            assert!((s.len() as f32 - expected).abs() <= 5.0 + 1e-3, "t = {t}: {} alive, expected {expected}", s.len());
        }
        assert_eq!(s.born(), 600);
        for i in 0..s.len() {
            let (_, _, age) = s.particle(i).unwrap();
            assert!(age < 0.5 + 1e-6, "a particle outlived its lifetime: {age}");
        }
    }

    fn births_stop_at_the_capacity() {
        let (e, f) = still(10_000.0, 5.0);
        let mut s = ParticleSystem::new(500, DT, 3, e, f, None).unwrap();
        for _ in 0..60 {
            s.step();
        }
        assert_eq!(s.len(), 500);
        assert_eq!(s.born(), 500);
    }

    fn free_fall_is_semi_implicit_eulers_closed_form() {
        let mut forces = no_forces();
        forces.gravity = Vec3::new(0.0, -9.81, 0.0);
        let mut s = one_particle(Vec3::new(0.0, 100.0, 0.0), Vec3::ZERO, forces, None);
        let (y0, v0, _) = s.particle(0).unwrap();
        for n in 1..=240u32 {
            s.step();
            let (p, v, _) = s.particle(0).unwrap();
            // v_n = v₀ + n g Δt, y_n = y₀ + Δt Σ v_k = y₀ + n Δt v₀ + g Δt² n(n+1)/2.
            let (nf, g, dt) = (f64::from(n), -9.81f64, f64::from(DT));
            let vy = f64::from(v0.y) + nf * g * dt;
            let y = f64::from(y0.y) + nf * dt * f64::from(v0.y) + g * dt * dt * nf * (nf + 1.0) / 2.0;
            common::close(f64::from(v.y), vy, 2e-4);
            common::close(f64::from(p.y), y, 2e-4);
        }
    }

    fn drag_gives_the_terminal_velocity_g_over_c() {
        let mut forces = no_forces();
        forces.gravity = Vec3::new(0.0, -9.81, 0.0);
        forces.drag = 2.0;
        let mut s = one_particle(Vec3::new(0.0, 1000.0, 0.0), Vec3::ZERO, forces, None);
        for _ in 0..2400 {
            s.step();
        }
        common::close(f64::from(s.particle(0).unwrap().1.y), -9.81 / 2.0, 1e-4);
    }

    fn drag_relaxes_the_velocity_to_the_wind() {
        let mut forces = no_forces();
        forces.drag = 1.5;
        forces.wind = Vec3::new(0.7, 0.0, -0.3);
        let mut s = one_particle(Vec3::ZERO, Vec3::new(0.0, 2.0, 0.0), forces, None);
        for _ in 0..2400 {
            s.step();
        }
        let v = s.particle(0).unwrap().1;
        assert!((v - forces.wind).length() < 1e-5, "{v} vs the wind {}", forces.wind);
    }

    fn a_bounce_keeps_restitution_squared_of_the_height() {
        let mut forces = no_forces();
        forces.gravity = Vec3::new(0.0, -9.81, 0.0);
        let ground = Ground { height: 0.0, restitution: 0.6, friction: 0.0 };
        let mut s = one_particle(Vec3::new(0.0, 2.0, 0.0), Vec3::ZERO, forces, Some(ground));
        let (mut bounced, mut apex) = (false, 0.0f32);
        for _ in 0..600 {
            s.step();
            let (p, v, _) = s.particle(0).unwrap();
            assert!(p.y >= 0.0, "below the ground: {}", p.y);
            if v.y > 0.0 {
                bounced = true;
            }
            if bounced {
                apex = apex.max(p.y);
            }
            if bounced && v.y < 0.0 && p.y < 0.5 * apex {
                break;
            }
        }
        // e² h = 0.72 m, to the discretisation (the contact step loses up to g Δt of the speed).
        assert!((apex - 0.72).abs() < 0.03, "apex after the bounce {apex}, expected 0.72");
    }

    fn an_attractor_holds_a_circular_orbit() {
        // G M = 2 m³/s² at 1 m: circular speed √2 m/s, period 2π/√2 s; semi-implicit Euler is symplectic,
        // so the radius stays close over many turns.
        let mut forces = no_forces();
        forces.attractors[0] = Some(Attractor { position: Vec3::ZERO, strength: 2.0, softening: 1e-3 });
        let mut s = one_particle(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 0.0, 2f32.sqrt()), forces, None);
        for _ in 0..(10.0 * 4.443 / DT) as usize {
            s.step();
            let r = s.particle(0).unwrap().0.length();
            assert!((r - 1.0).abs() < 0.01, "radius {r}");
        }
        assert_eq!(MAX_ATTRACTORS, 2);
    }

    fn the_vectorised_update_equals_the_portable_one_bit_for_bit() {
        // Natively both are the portable loop; in the wasm build (simd128) `step` runs four at a time.
        for (e, f, g) in [particles::smoke(3000.0), particles::fountain(3000.0)] {
            let mut f = f;
            f.attractors[1] = Some(Attractor { position: Vec3::new(0.5, 1.0, 0.0), strength: -0.3, softening: 0.1 });
            let mut a = ParticleSystem::new(20_000, DT, 11, e, f, g).unwrap();
            let mut b = a.clone();
            for _ in 0..300 {
                a.step();
                b.step_portable();
            }
            assert!(a.len() > 1000, "{}", a.len());
            assert!(same_state(&a, &b), "the vectorised and portable updates differ");
        }
    }

    fn the_same_seed_repeats_a_run_and_another_seed_does_not() {
        let run = |seed: u64| {
            let (e, f, g) = particles::smoke(2000.0);
            let mut s = ParticleSystem::new(50_000, DT, seed, e, f, g).unwrap();
            for _ in 0..360 {
                s.step();
            }
            s
        };
        assert!(same_state(&run(5), &run(5)));
        assert!(!same_state(&run(5), &run(6)));
    }

    fn the_presets_lose_no_particle_and_stay_finite_over_ten_seconds() {
        for (name, (e, f, g)) in [("smoke", particles::smoke(4000.0)), ("fountain", particles::fountain(4000.0))] {
            let mut s = ParticleSystem::new(100_000, DT, 2, e, f, g).unwrap();
            for _ in 0..1200 {
                s.step();
            }
            assert_eq!(s.lost(), 0, "{name}");
            assert!(s.len() > 10_000, "{name}: {}", s.len());
            for i in 0..s.len() {
                let (p, v, _) = s.particle(i).unwrap();
                assert!(p.is_finite() && v.is_finite(), "{name}: particle {i}");
                assert!(p.y >= 0.0, "{name}: below the ground");
            }
        }
    }

    fn smoke_rises_and_drifts_with_the_wind() {
        let (e, f, g) = particles::smoke(2000.0);
        let mut s = ParticleSystem::new(50_000, DT, 9, e, f, g).unwrap();
        for _ in 0..480 {
            s.step();
        }
        let n = s.len() as f32;
        let (mean, _) = (0..s.len()).fold((Vec3::ZERO, 0), |(m, k), i| (m + s.particle(i).unwrap().0 / n, k + 1));
        assert!(mean.y > 0.5 && mean.x > 0.2, "mean position {mean}");
    }

    fn instances_interpolate_size_and_colour_over_life() {
        let (e, f) = still(1200.0, 1.0);
        let mut s = ParticleSystem::new(10_000, DT, 3, e, f, None).unwrap();
        for _ in 0..60 {
            s.step();
        }
        let mut out = vec![0.0; s.len() * INSTANCE_FLOATS];
        assert_eq!(s.write_instances(&mut out).unwrap(), out.len());
        for (i, o) in out.chunks_exact(INSTANCE_FLOATS).enumerate() {
            let (p, _, age) = s.particle(i).unwrap();
            let t = age / s.lifetime(i).unwrap();
            assert_eq!(&o[..3], &p.to_array());
            common::close(f64::from(o[3]), f64::from(e.size[0] + (e.size[1] - e.size[0]) * t), 1e-6);
            common::close(f64::from(o[7]), f64::from(e.color[0][3] + (e.color[1][3] - e.color[0][3]) * t), 1e-6);
        }
        let mut short = vec![0.0; 3];
        assert!(matches!(s.write_instances(&mut short), Err(AnimError::LengthMismatch { name: "out", .. })));
    }

    fn advance_takes_whole_steps_and_carries_the_rest() {
        let (e, f) = still(0.0, 1.0);
        let mut s = ParticleSystem::new(10, DT, 3, e, f, None).unwrap();
        assert_eq!(s.advance(1.0 / 60.0).unwrap(), 2);
        assert_eq!(s.advance(0.004).unwrap(), 0);
        assert_eq!(s.advance(0.005).unwrap(), 1);
    }

    fn advance_after_a_stalled_tab_drops_the_backlog() {
        let (e, f) = still(0.0, 1.0);
        let mut s = ParticleSystem::new(10, DT, 3, e, f, None).unwrap();
        assert_eq!(s.advance(30.0).unwrap(), MAX_STEPS_PER_ADVANCE);
        assert!(s.advance(0.0).unwrap() <= 1);
    }

    fn bad_parameters_are_named() {
        let (e, f) = still(10.0, 1.0);
        let name = |r: Result<ParticleSystem, AnimError>| match r {
            Err(AnimError::OutOfRange { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        assert_eq!(name(ParticleSystem::new(0, DT, 1, e, f, None)), "capacity");
        assert_eq!(name(ParticleSystem::new(10, 0.0, 1, e, f, None)), "dt");
        assert_eq!(name(ParticleSystem::new(10, DT, 1, Emitter { rate: f32::NAN, ..e }, f, None)), "rate");
        assert_eq!(name(ParticleSystem::new(10, DT, 1, Emitter { lifetime: [2.0, 1.0], ..e }, f, None)), "lifetime");
        assert_eq!(name(ParticleSystem::new(10, DT, 1, e, Forces { drag: -1.0, ..f }, None)), "drag");
        let g = Ground { height: 0.0, restitution: 1.5, friction: 0.0 };
        assert_eq!(name(ParticleSystem::new(10, DT, 1, e, f, Some(g))), "restitution");
        let mut s = ParticleSystem::new(10, DT, 1, e, f, None).unwrap();
        assert!(s.set_emitter(Emitter { cone: 4.0, ..e }).is_err());
        assert_eq!(s.emitter(), e, "a refused emitter changes nothing");
        assert!(matches!(s.advance(f64::NAN), Err(AnimError::OutOfRange { name: "elapsed", .. })));
    }

    fn zero_direction_is_refused() {
        let (e, f) = still(10.0, 1.0);
        assert_eq!(ParticleSystem::new(10, DT, 1, Emitter { direction: Vec3::ZERO, ..e }, f, None).unwrap_err(), AnimError::ZeroVector);
    }

    fn the_fluid_stays_in_its_box_and_settles() {
        let p = FluidParams::default();
        let mut f = Fluid::dam_break(20, 30, 0.03, p, DT, 1).unwrap();
        let mut peak = 0.0f64;
        for _ in 0..1200 {
            f.step();
            peak = peak.max(f.energy().0);
            for i in 0..f.len() {
                let ([x, y], [vx, vy]) = f.particle(i).unwrap();
                assert!(vx.is_finite() && vy.is_finite());
                assert!(x.abs() <= 0.5 * p.width && (0.0..=p.height).contains(&y), "out of the box: {x}, {y}");
            }
        }
        let (k, _) = f.energy();
        assert!(k < 0.02 * peak, "still moving: {k} of a peak {peak}");
    }

    fn the_dam_break_front_stays_behind_the_shallow_water_bound() {
        // Ritter's solution: a dam break's front moves at 2√(g H). The block: 0.9 m high, its face at
        // x = −0.4 m; the fluid's front must reach the far wall, but never outrun the bound.
        let p = FluidParams::default();
        let mut f = Fluid::dam_break(20, 30, 0.03, p, DT, 1).unwrap();
        let bound = 2.0 * (9.81f32 * 0.9).sqrt();
        let front = |f: &Fluid| (0..f.len()).map(|i| f.particle(i).unwrap().0[0]).fold(f32::MIN, f32::max);
        let start = front(&f);
        let mut reached = None;
        for step in 1..=240 {
            f.step();
            let t = step as f32 * DT;
            assert!(front(&f) <= start + bound * t + 0.05, "t = {t}: front {} beyond {}", front(&f), start + bound * t);
            if reached.is_none() && front(&f) >= 0.5 * p.width - 1e-3 {
                reached = Some(t);
            }
        }
        assert!(reached.is_some(), "the front never reached the far wall in 2 s");
    }

    fn the_settled_fluid_keeps_its_area() {
        // Near-incompressible: the settled layer covers about the block's area (20 × 30 at 3 cm = 0.54 m²).
        let p = FluidParams::default();
        let mut f = Fluid::dam_break(20, 30, 0.03, p, DT, 1).unwrap();
        for _ in 0..1200 {
            f.step();
        }
        let mut ys: Vec<f32> = (0..f.len()).map(|i| f.particle(i).unwrap().0[1]).collect();
        ys.sort_by(f32::total_cmp);
        let surface = ys[ys.len() - 20];
        let area = surface * p.width;
        assert!((area / 0.54 - 1.0).abs() < 0.2, "settled area {area} m² (surface at {surface} m)");
    }

    fn the_fluid_repeats_from_its_seed() {
        let run = |seed| {
            let mut f = Fluid::dam_break(12, 12, 0.03, FluidParams::default(), DT, seed).unwrap();
            for _ in 0..120 {
                f.step();
            }
            (0..f.len()).map(|i| f.particle(i).unwrap()).collect::<Vec<_>>()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }

    fn the_flock_keeps_its_speeds_box_and_obstacles() {
        let p = FlockParams::default();
        let mut fl = Flock::new(1000, p, 1.0 / 60.0, 5).unwrap();
        for _ in 0..1200 {
            fl.step();
            for i in 0..fl.len() {
                let (x, v) = fl.agent(i).unwrap();
                assert!(x.is_finite() && v.is_finite(), "agent {i}");
                let s = v.length();
                // The speed bound holds to rounding, except just after sliding off an obstacle.
                assert!(s <= p.speed[1] * (1.0 + 1e-5), "agent {i} at {s} m/s");
                assert!(x.abs().cmple(p.half * (1.0 + 1e-6)).all(), "agent {i} out of the box: {x}");
                for (c, r) in p.obstacles {
                    assert!(r == 0.0 || (x - c).length() >= r * (1.0 - 1e-5), "agent {i} inside an obstacle");
                }
            }
        }
        let slow = (0..fl.len()).filter(|&i| fl.agent(i).unwrap().1.length() < p.speed[0] * (1.0 - 1e-5)).count();
        assert!(slow < fl.len() / 20, "{slow} agents below the minimum speed");
    }

    fn alignment_alone_lines_the_flock_up() {
        let mut p = FlockParams { separation: 0.0, cohesion: 0.0, alignment: 3.0, perception: 1.0, ..FlockParams::default() };
        p.obstacles = [(Vec3::ZERO, 0.0); 4];
        p.half = Vec3::splat(3.0);
        let mut aligned = Flock::new(600, p, 1.0 / 60.0, 8).unwrap();
        let mut free = Flock::new(600, FlockParams { alignment: 0.0, ..p }, 1.0 / 60.0, 8).unwrap();
        assert!(aligned.polarization() < 0.15);
        for _ in 0..600 {
            aligned.step();
            free.step();
        }
        assert!(aligned.polarization() > 0.8, "polarization {}", aligned.polarization());
        assert!(free.polarization() < 0.3, "without alignment {}", free.polarization());
    }

    fn agents_face_along_their_velocity_wings_level() {
        let mut r = Rng::new(4);
        for _ in 0..1000 {
            let v = Vec3::new(r.range(-1.0, 1.0), r.range(-1.0, 1.0), r.range(-1.0, 1.0));
            let q = orientation_along(v);
            assert!((q.length() - 1.0).abs() < 1e-6);
            assert!((q * Vec3::Z - v.normalize()).length() < 1e-5, "{v}: nose {}", q * Vec3::Z);
            let (right, up) = (q * Vec3::X, q * Vec3::Y);
            assert!(right.y.abs() < 1e-5, "rolled: right wing {right}");
            assert!(up.y >= -1e-6, "upside down: {up}");
        }
    }

    fn straight_up_or_zero_velocity_gives_a_rotation_not_nan() {
        for v in [Vec3::Y, -Vec3::Y, Vec3::ZERO, Vec3::new(1e-30, 1.0, 0.0)] {
            let q = orientation_along(v);
            assert!(q.is_finite() && (q.length() - 1.0).abs() < 1e-6, "{v}: {q}");
            if v != Vec3::ZERO {
                assert!((q * Vec3::Z - v.normalize()).length() < 1e-5);
            } else {
                assert_eq!(q, Quat::IDENTITY);
            }
        }
    }

    fn the_flock_repeats_from_its_seed() {
        let run = |seed| {
            let mut fl = Flock::new(200, FlockParams::default(), 1.0 / 60.0, seed).unwrap();
            for _ in 0..120 {
                fl.step();
            }
            (0..fl.len()).map(|i| fl.agent(i).unwrap()).collect::<Vec<_>>()
        };
        assert_eq!(run(1), run(1));
        assert_ne!(run(1), run(2));
    }

    fn poses_are_positions_and_orientations() {
        let fl = Flock::new(50, FlockParams::default(), 1.0 / 60.0, 1).unwrap();
        let mut out = vec![0.0; 7 * 50];
        fl.write_poses(&mut out).unwrap();
        for (i, o) in out.chunks_exact(7).enumerate() {
            let (x, _) = fl.agent(i).unwrap();
            let q = fl.orientation(i);
            assert_eq!(&o[..3], &x.to_array());
            assert_eq!(&o[3..], &[q.w, q.x, q.y, q.z]);
        }
    }

    fn the_fluid_and_the_flock_advance_by_wall_time_as_the_emitter_does() {
        let mut f = Fluid::dam_break(6, 6, 0.03, FluidParams::default(), DT, 1).unwrap();
        let mut g = f.clone();
        assert_eq!(f.advance(1.0 / 60.0).unwrap(), 2);
        g.step();
        g.step();
        assert_eq!(f.particle(7), g.particle(7));
        let mean = f.densities().iter().map(|&d| f64::from(d)).sum::<f64>() / 36.0;
        assert!((f.mean_density() - mean).abs() < 1e-12 && mean > 0.0);
        assert_eq!(f.advance(30.0).unwrap(), MAX_STEPS_PER_ADVANCE);
        let mut flock = Flock::new(20, FlockParams::default(), 1.0 / 60.0, 3).unwrap();
        assert_eq!(flock.advance(0.01).unwrap(), 0);
        assert_eq!(flock.advance(0.01).unwrap(), 1);
        assert!(flock.advance(-1.0).is_err());
    }

    fn the_coordinate_range_text_is_the_bound() {
        let m = particles::MAX_COORDINATE;
        assert_eq!(particles::COORDINATE_RANGE, format!("[-{m:e}, {m:e}]"));
    }

    fn a_filling_rate_keeps_the_capacity_alive_over_a_mean_lifetime() {
        let (e, _, _) = particles::smoke(0.0);
        assert_eq!(e.mean_lifetime(), 4.0);
        assert_eq!(e.filling_rate(10_000), 2_500.0);
    }

    fn smoke_opacity_falls_with_the_square_root_of_the_count_under_its_cap() {
        assert!((particles::smoke_opacity(10_000) - 0.05).abs() < 1e-7);
        assert!((particles::smoke_opacity(2_500) - 0.1).abs() < 1e-7);
        assert!((particles::smoke_opacity(40_000) - 0.025).abs() < 1e-7);
        assert_eq!(particles::smoke_opacity(100), 0.3);
        assert_eq!(particles::smoke_opacity(0), 0.3);
    }

    fn the_dam_breaks_kinetic_energy_first_rises_then_falls_and_the_total_only_falls() {
        let mut f = Fluid::dam_break(20, 30, 0.03, FluidParams::default(), DT, 1).unwrap();
        let (k0, _) = f.energy();
        let e0 = f.total_energy();
        assert_eq!(k0, 0.0, "the column starts at rest");
        let mut kinetic = Vec::new();
        for _ in 0..1200 {
            f.step();
            kinetic.push(f.energy().0);
            assert_eq!(f.total_energy(), f.energy().0 + f.energy().1);
        }
        let (peak_at, peak) = kinetic.iter().enumerate().fold((0, 0.0), |b, (i, &k)| if k > b.1 { (i, k) } else { b });
        assert!(peak_at > 10 && peak > 1.0, "the kinetic energy rises first: peak {peak} at step {peak_at}");
        assert!(kinetic[kinetic.len() - 1] < 0.2 * peak, "then falls: {} of {peak}", kinetic[kinetic.len() - 1]);
        assert!(f.total_energy() < e0, "the total falls: {} from {e0}", f.total_energy());
    }
}
