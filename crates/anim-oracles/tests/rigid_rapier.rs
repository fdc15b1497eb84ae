//! The rigid body against an independent engine, rapier3d (f64), for the cases where the two models
//! coincide: free flight under gravity (both semi-implicit Euler: the same numbers), a spin about a
//! principal axis (no gyroscopic term; rapier turns its quaternion by `normalize((1 + ½ωΔt) q)`, which is
//! our renormalised quaternion Euler step to the last digits), and a tumbling box (rapier updates ω by an
//! explicit gyroscopic term with |L| kept, we keep L and take ω from the orientation: different schemes of
//! the same motion, which must agree better as Δt shrinks).
#![cfg(not(target_arch = "wasm32"))]

use anim_core::rigid::{Ground, Integrator, RigidBody, Stepped, cuboid_inertia};
use anim_core::{DQuat, DVec3};
use rapier3d_f64::prelude as rp;

const SIZE: DVec3 = DVec3::new(1.0, 2.0, 3.0);
const MASS: f64 = 6.0;

/// One dynamic box in an empty rapier world: density 1 (mass 6 for 1 × 2 × 3), no damping, no sleeping,
/// one solver iteration (so one substep: the same Δt as ours), no velocity cap.
struct Rapier {
    world: rp::PhysicsWorld,
    body: rp::RigidBodyHandle,
}

fn v(a: DVec3) -> rp::Vector {
    rp::Vector::new(a.x, a.y, a.z)
}

impl Rapier {
    fn new(dt: f64, gravity: DVec3, x: DVec3, vel: DVec3, w: DVec3) -> Self {
        let mut world = rp::PhysicsWorld { gravity: v(gravity), ..Default::default() };
        world.integration_parameters.dt = dt;
        world.integration_parameters.num_solver_iterations = 1;
        world.integration_parameters.normalized_max_linear_velocity = f64::INFINITY;
        let (body, _) = world.insert(
            rp::RigidBodyBuilder::dynamic()
                .translation(v(x))
                .linvel(v(vel))
                .angvel(v(w))
                .can_sleep(false)
                .gyroscopic_forces_enabled(true),
            rp::ColliderBuilder::cuboid(SIZE.x / 2.0, SIZE.y / 2.0, SIZE.z / 2.0).density(1.0),
        );
        assert!((world.bodies[body].mass() - MASS).abs() < 1e-12, "rapier's mass {}", world.bodies[body].mass());
        Self { world, body }
    }

    fn step(&mut self) {
        self.world.step();
    }

    fn position(&self) -> DVec3 {
        let t = self.world.bodies[self.body].translation();
        DVec3::new(t.x, t.y, t.z)
    }

    fn orientation(&self) -> DQuat {
        let r = self.world.bodies[self.body].rotation();
        DQuat::from_xyzw(r.x, r.y, r.z, r.w)
    }
}

fn ours(integrator: Integrator, x: DVec3, vel: DVec3, w: DVec3) -> RigidBody {
    let mut b = RigidBody::new(MASS, cuboid_inertia(MASS, SIZE).unwrap(), integrator).unwrap();
    b.set_state(x, DQuat::IDENTITY, vel, w).unwrap();
    b
}

/// The angle of the rotation between two orientations (q and −q are one rotation here).
fn angle(a: DQuat, b: DQuat) -> f64 {
    2.0 * a.dot(b).abs().min(1.0).acos()
}

#[test]
fn free_flight_under_gravity_is_the_same_trajectory() {
    let (dt, g) = (1.0 / 60.0, DVec3::new(0.0, -9.81, 0.0));
    let (x0, v0) = (DVec3::new(0.0, 20.0, 0.0), DVec3::new(3.0, 8.0, -1.0));
    let mut r = Rapier::new(dt, g, x0, v0, DVec3::ZERO);
    let mut b = ours(Integrator::ExponentialMap, x0, v0, DVec3::ZERO);
    for n in 0..600 {
        r.step();
        assert_eq!(b.step(dt, g * MASS, DVec3::ZERO).unwrap(), Stepped::Ok);
        let d = (r.position() - b.position()).length();
        assert!(d < 1e-9, "step {n}: {} vs {}", r.position(), b.position());
    }
}

#[test]
fn spin_about_a_principal_axis_is_the_same_rotation_as_renormalised_quaternion_euler() {
    for axis in [DVec3::X, DVec3::Y, DVec3::Z] {
        let w = axis * 5.0;
        let (dt, steps) = (1.0 / 120.0, 1200);
        let mut r = Rapier::new(dt, DVec3::ZERO, DVec3::ZERO, DVec3::ZERO, w);
        let mut euler = ours(Integrator::QuaternionEuler { renormalize: true }, DVec3::ZERO, DVec3::ZERO, w);
        let mut exp = ours(Integrator::ExponentialMap, DVec3::ZERO, DVec3::ZERO, w);
        for _ in 0..steps {
            r.step();
            assert_eq!(euler.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
            assert_eq!(exp.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
        }
        let a = angle(r.orientation(), euler.orientation());
        assert!(a < 1e-10, "about {axis}: {a:e} rad apart after 10 s");
        // The linearised step turns by 2·atan(|ω|Δt/2) instead of |ω|Δt: the exponential map's rotation
        // runs ahead by exactly the difference.
        let lag = steps as f64 * (5.0 * dt - 2.0 * (2.5 * dt).atan());
        let gap = angle(exp.orientation(), euler.orientation());
        assert!((gap - lag).abs() < 1e-9, "about {axis}: {gap:e} vs {lag:e}");
    }
}

#[test]
fn tumbling_box_agrees_as_the_step_shrinks() {
    // Ten seconds of a tumble off every axis: the largest distance between the orientations, for three step
    // sizes. Rapier's scheme is first order, so the distance must shrink about in proportion to Δt.
    let w = DVec3::new(1.0, 2.0, 0.5);
    // Bounds at 1 ms: both first order, Euler 0.075 rad apart and the exponential map (second order, so the
    // gap is rapier's own error) 0.009 rad, measured.
    for (integrator, bound) in
        [(Integrator::QuaternionEuler { renormalize: true }, 0.1), (Integrator::ExponentialMap, 0.015)]
    {
        let mut gaps = Vec::new();
        for dt in [4e-3, 2e-3, 1e-3] {
            let mut r = Rapier::new(dt, DVec3::ZERO, DVec3::ZERO, DVec3::ZERO, w);
            let mut b = ours(integrator, DVec3::ZERO, DVec3::ZERO, w);
            let steps = (10.0 / dt).round() as usize;
            let mut worst = 0.0f64;
            for _ in 0..steps {
                r.step();
                assert_eq!(b.step(dt, DVec3::ZERO, DVec3::ZERO).unwrap(), Stepped::Ok);
                worst = worst.max(angle(r.orientation(), b.orientation()));
            }
            gaps.push(worst);
        }
        eprintln!("tumbling box, ours ({integrator:?}) vs rapier over 10 s, Δt = 4, 2, 1 ms: {gaps:?} rad");
        assert!(gaps[2] < bound, "{gaps:?}");
        assert!(gaps[0] > 1.6 * gaps[1] && gaps[1] > 1.6 * gaps[2], "the gap shrinks with Δt: {gaps:?}");
    }
}

#[test]
fn a_tilted_box_dropped_on_the_ground_comes_to_rest_on_the_same_face_as_in_rapier() {
    // Dropped from 1.5 m, tilted 20° about x and 10° about z, no bounce, friction 0.6; 4 s at 1/120 s.
    // Both must rest on the same face (the same body axis up) at the same height, to rapier's contact
    // softness (it lets a resting box sink by a few millimetres).
    let dt = 1.0 / 120.0;
    let tilt = DQuat::from_euler(glam::EulerRot::XYZ, 20f64.to_radians(), 0.0, 10f64.to_radians());
    let start = DVec3::new(0.0, 1.5 + SIZE.y / 2.0, 0.0);
    let mut world = rp::PhysicsWorld { gravity: rp::Vector::new(0.0, -9.81, 0.0), ..Default::default() };
    world.integration_parameters.dt = dt;
    world.insert(
        rp::RigidBodyBuilder::fixed().translation(rp::Vector::new(0.0, -0.5, 0.0)),
        rp::ColliderBuilder::cuboid(20.0, 0.5, 20.0).friction(0.6).restitution(0.0),
    );
    let (handle, _) = world.insert(
        rp::RigidBodyBuilder::dynamic().translation(v(start)).rotation(v(tilt.to_scaled_axis())).can_sleep(false),
        rp::ColliderBuilder::cuboid(SIZE.x / 2.0, SIZE.y / 2.0, SIZE.z / 2.0)
            .density(1.0)
            .friction(0.6)
            .restitution(0.0),
    );
    let mut b = RigidBody::new(MASS, cuboid_inertia(MASS, SIZE).unwrap(), Integrator::ExponentialMap).unwrap();
    b.set_state(start, tilt, DVec3::ZERO, DVec3::ZERO).unwrap();
    let ground = Ground { height: 0.0, restitution: 0.0, friction: 0.6 };
    for _ in 0..480 {
        world.step();
        assert_eq!(b.step(dt, DVec3::new(0.0, -9.81 * MASS, 0.0), DVec3::ZERO).unwrap(), Stepped::Ok);
        b.collide_with_ground(SIZE / 2.0, ground).unwrap();
    }
    let rb = &world.bodies[handle];
    let r_q = {
        let r = rb.rotation();
        DQuat::from_xyzw(r.x, r.y, r.z, r.w)
    };
    let up = |q: DQuat| [DVec3::X, DVec3::Y, DVec3::Z].map(|a| (q * a).y.abs());
    let (ours_up, theirs_up) = (up(b.orientation()), up(r_q));
    let axis = |u: [f64; 3]| (0..3).max_by(|&i, &j| u[i].total_cmp(&u[j])).unwrap();
    eprintln!(
        "resting: ours y = {:.4} up axis {} ({:?}), rapier y = {:.4} up axis {} ({:?})",
        b.position().y,
        axis(ours_up),
        ours_up,
        rb.translation().y,
        axis(theirs_up),
        theirs_up
    );
    assert_eq!(axis(ours_up), axis(theirs_up), "a different face down");
    assert!(ours_up[axis(ours_up)] > 0.999 && theirs_up[axis(theirs_up)] > 0.999, "both flat on a face");
    assert!((b.position().y - rb.translation().y).abs() < 0.01, "{} vs {}", b.position().y, rb.translation().y);
    assert!(b.kinetic_energy() < 1e-4);
}
