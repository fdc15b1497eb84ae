//! One reference image per scene element and one composed scene, on the software adapter; plus the
//! extremes (0 and 10,000 bodies) and the orbit camera.

mod common;

use anim_core::{DQuat, DVec3, euler, interp, quat};
use anim_render::{Body, Kind, OrbitCamera};
use common::*;

const W: u32 = 320;
const H: u32 = 240;
const D: f64 = std::f64::consts::PI / 180.0;

fn ypr(y: f64, p: f64, r: f64) -> DQuat {
    euler::ypr_to_quat(y * D, p * D, r * D)
}

fn render(name: &str, data: &[f32], lines: &[f32], camera: Option<OrbitCamera>, grid: bool) -> Vec<u8> {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, W, H);
    r.set_bodies(data).unwrap();
    r.set_lines(lines).unwrap();
    r.set_show_grid(grid);
    if let Some(c) = camera {
        r.set_camera(c);
    }
    let px = render_rgba(&gpu, &mut r, W, H);
    assert!(non_background_fraction(&px) > 0.02, "{name}: the picture is nearly empty");
    assert_matches_reference(&gpu, name, &px, W, H, TOL);
    px
}

/// The airplane with its body axes (labelled) and up arrow: nose, wings, fin and top readable.
#[test]
fn element_airplane() {
    render(
        "element-airplane",
        &bodies(&[body(Kind::Airplane, ypr(20.0, -15.0, 25.0)).with_axes(1.7).with_up(1.3)]),
        &[],
        None,
        true,
    );
}

/// The spaceship-like camera with its axes and up arrow.
#[test]
fn element_camera() {
    render(
        "element-camera",
        &bodies(&[body(Kind::Camera, ypr(-35.0, 10.0, 0.0)).scaled(1.6).with_axes(1.1).with_up(0.9)]),
        &[],
        None,
        true,
    );
}

/// Gimbal rings in the lecture's order (yaw outermost about y, pitch about x, roll innermost about z),
/// at pitch −90°: the roll ring has turned into the yaw ring's plane.
#[test]
fn element_gimbal_rings_locked() {
    let (y, p, r) = (30.0, -90.0, 0.0);
    let [yaw_ring, pitch_ring, roll_ring] = euler::gimbal_rings(euler::Ypr::new(y * D, p * D, r * D));
    let data = bodies(&[
        body(Kind::Ring, yaw_ring).scaled(2.0).tinted([0.10, 0.62, 0.10], 1.0),
        body(Kind::Ring, pitch_ring).scaled(1.75).tinted([0.85, 0.08, 0.06], 1.0),
        body(Kind::Ring, roll_ring).scaled(1.5).tinted([0.06, 0.22, 0.90], 1.0),
        body(Kind::Airplane, ypr(y, p, r)).scaled(0.55),
    ]);
    render("element-gimbal-locked", &data, &[], None, true);
}

/// The unit sphere (translucent) with points, a great-circle arc (slerp) and the chord (lerp) between them.
#[test]
fn element_sphere_arc_chord() {
    let (a, b) = (DVec3::new(1.0, 0.0, 0.0), DVec3::new(0.0, 0.6, 0.8));
    let qa = DQuat::from_xyzw(a.x, a.y, a.z, 0.0);
    let qb = DQuat::from_xyzw(b.x, b.y, b.z, 0.0);
    let pt = |q: DQuat| [q.x as f32 * 2.0, q.y as f32 * 2.0, q.z as f32 * 2.0];
    let arc: Vec<[f32; 3]> = (0..=48).map(|i| pt(interp::slerp(qa, qb, i as f64 / 48.0))).collect();
    let chord: Vec<[f32; 3]> = (0..=1).map(|i| pt(interp::lerp(qa, qb, i as f64))).collect();
    let lines = polylines(&[(arc, [0.95, 0.5, 0.05]), (chord, [0.3, 0.6, 1.0])]);
    let third = interp::slerp(qa, qb, 1.0 / 3.0);
    let lerp_third = interp::lerp(qa, qb, 1.0 / 3.0);
    let data = bodies(&[
        body(Kind::Sphere, DQuat::IDENTITY).scaled(2.0).tinted([0.5, 0.55, 0.65], 1.0).with_opacity(0.18),
        body(Kind::Sphere, DQuat::IDENTITY).at(pt(third)).scaled(0.07).tinted([0.95, 0.5, 0.05], 1.0),
        body(Kind::Sphere, DQuat::IDENTITY).at(pt(lerp_third)).scaled(0.07).tinted([0.3, 0.6, 1.0], 1.0),
        body(Kind::Arrow, DQuat::IDENTITY).scaled(2.0).tinted([0.9, 0.9, 0.9], 1.0),
    ]);
    render("element-sphere", &data, &lines, None, false);
}

/// A bent arm and a branch as octahedral bones (head at the joint, tail at the child), with each joint's
/// world axes on a small sphere: forward kinematics from anim-core drawn as Blender draws bones.
#[test]
fn element_bones() {
    use anim_core::skeleton::Skeleton;
    let parents = [None, Some(0), Some(1), Some(2), Some(1), Some(4)];
    let offsets = [
        DVec3::new(0.0, -1.4, 0.0),
        DVec3::new(0.0, 1.2, 0.0),
        DVec3::new(0.0, 1.0, 0.0),
        DVec3::new(0.0, 0.8, 0.0),
        DVec3::new(0.0, 0.9, 0.0),
        DVec3::new(0.0, 0.7, 0.0),
    ];
    let mut s = Skeleton::new(&parents, &offsets).unwrap();
    for (i, q) in
        [(0, ypr(20.0, 0.0, -15.0)), (1, ypr(0.0, 0.0, 35.0)), (2, ypr(0.0, 30.0, 25.0)), (4, ypr(0.0, 0.0, -70.0))]
    {
        s.set_local_rotation(i, q).unwrap();
    }
    let pose = s.forward();
    let v = |p: DVec3| p.as_vec3().to_array();
    let mut list = Vec::new();
    for (i, parent) in parents.iter().enumerate() {
        list.push(
            body(Kind::Sphere, pose.rotations[i])
                .at(v(pose.positions[i]))
                .scaled(0.07)
                .tinted([0.95, 0.8, 0.1], 1.0)
                .with_axes(4.0),
        );
        if let Some(p) = *parent {
            let d = pose.positions[i] - pose.positions[p];
            let q = quat::from_rotation_arc(DVec3::Y, d).unwrap();
            list.push(
                body(Kind::Bone, q).at(v(pose.positions[p])).scaled(d.length() as f32).tinted([0.62, 0.66, 0.74], 1.0),
            );
        }
    }
    render("element-bones", &bodies(&list), &[], None, true);
}

/// Rigid bodies from anim-core after two seconds (steps of 20 ms) of the same tumble: the exponential map (left, a rotation),
/// and explicit Euler on the matrix (right), drawn by its nearest rotation with the wireframe of the
/// matrix as integrated around it (sheared and grown: off SO(3)).
#[test]
fn element_rigid_bricks() {
    use anim_core::rigid::{Integrator, RigidBody, cuboid_inertia};
    let mut list = Vec::new();
    let mut lines = Vec::new();
    for (integrator, x) in [(Integrator::ExponentialMap, -1.3f32), (Integrator::MatrixEuler, 1.3)] {
        let mut b = RigidBody::new(1.0, cuboid_inertia(1.0, DVec3::new(0.5, 1.0, 1.5)).unwrap(), integrator).unwrap();
        b.set_state(DVec3::ZERO, ypr(30.0, 20.0, 10.0), DVec3::ZERO, DVec3::new(1.0, 4.0, 0.5)).unwrap();
        for _ in 0..100 {
            let _ = b.step(0.02, DVec3::ZERO, DVec3::ZERO).unwrap();
        }
        list.push(body(Kind::Brick, b.orientation()).at([x, 0.0, 0.0]).with_axes(1.1));
        let r = b.matrix();
        let corner = |i: u32| {
            let c = DVec3::new(
                if i & 1 == 0 { -0.25 } else { 0.25 },
                if i & 2 == 0 { -0.5 } else { 0.5 },
                if i & 4 == 0 { -0.75 } else { 0.75 },
            );
            (r * c).as_vec3().to_array()
        };
        for (a, c) in [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)] {
            let (mut p, mut q) = (corner(a), corner(c));
            p[0] += x;
            q[0] += x;
            lines.push((vec![p, q], [0.95, 0.75, 0.1]));
        }
    }
    let camera = OrbitCamera { distance: 7.0, ..OrbitCamera::default() };
    render("element-rigid-bricks", &bodies(&list), &polylines(&lines), Some(camera), true);
}

/// A cloth from anim-core's mass–spring system 0.6 s into its fall from two pinned corners (Verlet),
/// drawn as the renderer's surface: lit by its per-vertex normals, its underside in shade.
#[test]
fn element_cloth_surface() {
    use anim_core::elastic::{Integrator, Material, SpringSystem};
    let mut cloth = SpringSystem::cloth(16, 1.5, 0.5, 1.0, Material::default(), Integrator::Verlet).unwrap();
    for _ in 0..600 {
        assert_eq!(cloth.step(1e-3).unwrap(), anim_core::elastic::Stepped::Ok);
    }
    let mut surface = Vec::new();
    cloth.grid_surface_f32(16, [0.75, 0.3, 0.2], &mut surface);
    let gpu = gpu();
    let mut r = new_renderer(&gpu, W, H);
    r.set_surface(&surface).unwrap();
    r.set_camera(OrbitCamera { distance: 6.0, elevation: 0.35, ..OrbitCamera::default() });
    let px = render_rgba(&gpu, &mut r, W, H);
    assert!(non_background_fraction(&px) > 0.05, "the cloth is missing");
    assert_matches_reference(&gpu, "element-cloth", &px, W, H, TOL);
    // A surface that is not whole triangles is refused and the last one kept.
    assert!(r.set_surface(&surface[..surface.len() - 1]).is_err());
    let again = render_rgba(&gpu, &mut r, W, H);
    assert_eq!(px, again);
}

/// Particles from anim-core: the smoke preset 3 s in (soft discs blended over the scene) beside the
/// fountain preset 1.5 s in (its sparks over the ground), and the fluid's dam break 0.5 s in as lit
/// solid drops (a second frame: one style a frame).
#[test]
fn element_particles() {
    use anim_core::particles::{self, Fluid, FluidParams, INSTANCE_FLOATS, ParticleSystem};
    use anim_render::ParticleStyle;
    let mut all = Vec::new();
    for (i, (e, f, g)) in [particles::smoke(1500.0), particles::fountain(1500.0)].into_iter().enumerate() {
        let e =
            anim_core::particles::Emitter { origin: e.origin + glam::Vec3::new(-1.2 + 2.4 * i as f32, 0.0, 0.0), ..e };
        let mut s = ParticleSystem::new(20_000, 1.0 / 120.0, 4, e, f, g).unwrap();
        for _ in 0..[360, 180][i] {
            s.step();
        }
        let mut out = vec![0.0; s.len() * INSTANCE_FLOATS];
        s.write_instances(&mut out).unwrap();
        all.extend(out);
    }
    let gpu = gpu();
    let mut r = new_renderer(&gpu, W, H);
    r.set_particles(&all, ParticleStyle::Soft).unwrap();
    r.set_camera(OrbitCamera {
        target: glam::Vec3::new(0.0, 1.0, 0.0),
        distance: 6.0,
        elevation: 0.2,
        ..OrbitCamera::default()
    });
    let px = render_rgba(&gpu, &mut r, W, H);
    assert!(non_background_fraction(&px) > 0.03, "the particles are missing");
    assert_matches_reference(&gpu, "element-particles", &px, W, H, TOL);
    // Not whole particles, or a NaN: refused, the last ones kept.
    assert!(r.set_particles(&all[..all.len() - 1], ParticleStyle::Soft).is_err());
    let mut bad = all.clone();
    bad[5] = f32::NAN;
    assert!(r.set_particles(&bad, ParticleStyle::Soft).is_err());
    assert_eq!(px, render_rgba(&gpu, &mut r, W, H));

    let mut fluid = Fluid::dam_break(20, 30, 0.03, FluidParams::default(), 1.0 / 120.0, 1).unwrap();
    for _ in 0..60 {
        fluid.step();
    }
    let mut drops = vec![0.0; fluid.len() * INSTANCE_FLOATS];
    fluid.write_instances(&mut drops).unwrap();
    r.set_particles(&drops, ParticleStyle::Solid).unwrap();
    r.set_camera(OrbitCamera {
        target: glam::Vec3::new(0.0, 0.5, 0.0),
        azimuth: 0.0,
        elevation: 0.1,
        distance: 3.2,
        ..OrbitCamera::default()
    });
    let px = render_rgba(&gpu, &mut r, W, H);
    assert!(non_background_fraction(&px) > 0.05, "the fluid is missing");
    assert_matches_reference(&gpu, "element-fluid", &px, W, H, TOL);
}

/// Onion skin: ghost copies at sampled times along a slerp, and the trail of the nose.
#[test]
fn element_ghosts_and_trail() {
    let (q0, q1) = (ypr(-60.0, 0.0, 0.0), ypr(80.0, -40.0, 70.0));
    let mut list = Vec::new();
    for i in 0..=4 {
        let q = interp::slerp_shortest(q0, q1, i as f64 / 4.0);
        list.push(body(Kind::Airplane, q).with_opacity(if i == 4 { 1.0 } else { 0.25 }).with_axes(if i == 4 {
            1.6
        } else {
            0.0
        }));
    }
    let nose: Vec<[f32; 3]> = (0..=64)
        .map(|i| {
            let q = interp::slerp_shortest(q0, q1, i as f64 / 64.0);
            quat::rotate(q, DVec3::new(0.0, 0.0, 1.25)).unwrap().as_vec3().to_array()
        })
        .collect();
    render("element-ghosts-trail", &bodies(&list), &polylines(&[(nose, [0.95, 0.75, 0.1])]), None, true);
}

/// A composed scene: a camera following an airplane along a path, with both paths drawn.
#[test]
fn composed_follow_scene() {
    let path: Vec<[f32; 3]> = (0..=80)
        .map(|i| {
            let a = i as f32 / 80.0 * std::f32::consts::TAU;
            [2.2 * a.cos(), 0.3 * (2.0 * a).sin(), 2.2 * a.sin()]
        })
        .collect();
    let cam_path: Vec<[f32; 3]> = path.iter().map(|p| [p[0] * 0.8, p[1] + 0.8, p[2] * 0.8]).collect();
    let lines = polylines(&[(path, [0.95, 0.5, 0.05]), (cam_path, [0.3, 0.6, 1.0])]);
    let data = bodies(&[
        body(Kind::Airplane, ypr(180.0, 0.0, -20.0)).at([2.2, 0.0, 0.0]).scaled(0.45).with_axes(1.6),
        body(Kind::Camera, ypr(150.0, 15.0, 0.0)).at([1.6, 0.8, -0.9]).scaled(0.5).with_up(1.2),
    ]);
    let camera = OrbitCamera { distance: 8.0, elevation: 0.7, ..OrbitCamera::default() };
    render("composed-follow", &data, &lines, Some(camera), true);
}

#[test]
fn zero_bodies_draw_the_empty_scene() {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, 64, 64);
    r.set_bodies(&[]).unwrap();
    let px = render_rgba(&gpu, &mut r, 64, 64);
    assert!(non_background_fraction(&px) > 0.01, "the grid should still show");
}

#[test]
fn ten_thousand_bodies() {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, 256, 256);
    let mut list = Vec::with_capacity(10_000);
    for i in 0..10_000 {
        let (x, z) = ((i % 100) as f32 * 0.12 - 6.0, (i / 100) as f32 * 0.12 - 6.0);
        list.push(body(Kind::Airplane, ypr(i as f64 * 7.0, 0.0, 0.0)).at([x, 0.0, z]).scaled(0.05).with_axes(1.5));
    }
    let data = bodies(&list);
    r.set_bodies(&data).unwrap();
    let a = render_rgba(&gpu, &mut r, 256, 256);
    // Setting the same bodies again reuses the buffers and draws the same picture.
    r.set_bodies(&data).unwrap();
    let b = render_rgba(&gpu, &mut r, 256, 256);
    assert!(non_background_fraction(&a) > 0.2);
    assert_eq!(a, b);
}

#[test]
fn orbiting_the_camera_changes_the_picture() {
    let gpu = gpu();
    let mut r = new_renderer(&gpu, 128, 96);
    r.set_show_grid(false);
    r.set_bodies(&bodies(&[body(Kind::Airplane, DQuat::IDENTITY).with_axes(1.7)])).unwrap();
    let a = render_rgba(&gpu, &mut r, 128, 96);
    let mut c = r.camera();
    c.orbit(0.8, 0.2);
    r.set_camera(c);
    let b = render_rgba(&gpu, &mut r, 128, 96);
    let changed = a.chunks_exact(4).zip(b.chunks_exact(4)).filter(|(p, q)| p != q).count();
    assert!(changed > 500, "only {changed} pixels changed");
    c.zoom(2.0);
    r.set_camera(c);
    let z = render_rgba(&gpu, &mut r, 128, 96);
    assert!(non_background_fraction(&z) < non_background_fraction(&b), "zooming out should make the body smaller");
}

/// The sky demo's frame at a quarter past seven: anim-core's day light (the low, warm sun) over its cloud
/// layer and the ground under the clouds' shadows, a few bricks lit by that light, the sky as the
/// background. The background pixel is the sky's colour, sRGB-encoded; a bad lighting record is refused
/// and the last one kept.
#[test]
fn element_sky_lit_by_the_animated_light() {
    use anim_core::sky::{CloudParams, Clouds, DayLight, SkyScene, lighting};
    use anim_core::track::PositionInterp;
    use anim_render::{Lighting, ParticleStyle};
    let mut scene = SkyScene::new(
        DayLight::summer_day(PositionInterp::CatmullRom),
        Clouds::new(CloudParams::default()).unwrap(),
        6.0,
        40,
    )
    .unwrap();
    let frame = scene.frame(7.25, 10.0);
    let light = lighting(&frame.light);
    let record = [light.direction, light.key, light.ambient, light.background].concat();
    let bricks: Vec<Body> = [(-1.0, 0.2), (0.6, -0.4), (0.2, 1.1)]
        .into_iter()
        .map(|(x, z)| Body::new(Kind::Brick).at([x, 0.25, z]).scaled(1.6))
        .collect();
    let gpu = gpu();
    let mut r = new_renderer(&gpu, W, H);
    r.set_lighting(&record).unwrap();
    r.set_bodies(&bodies(&bricks)).unwrap();
    r.set_surface(scene.surface()).unwrap();
    r.set_particles(scene.particles(), ParticleStyle::Soft).unwrap();
    r.set_show_grid(false);
    r.set_camera(OrbitCamera {
        target: glam::Vec3::new(0.0, 1.2, 0.0),
        azimuth: -0.4,
        elevation: 0.25,
        distance: 9.0,
        ..OrbitCamera::default()
    });
    let px = render_rgba(&gpu, &mut r, W, H);
    let sky = light.background.map(|c| (255.0 * srgb_encode(c.clamp(0.0, 1.0))).round() as i32);
    for k in 0..3 {
        assert!((i32::from(px[k]) - sky[k]).abs() <= 2, "background {:?}, sky {sky:?}", &px[..3]);
    }
    assert!(non_background_fraction(&px) > 0.3, "the ground and the clouds are missing");
    assert_matches_reference(&gpu, "element-sky", &px, W, H, TOL);
    let mut bad = record.clone();
    bad[..3].fill(0.0);
    assert!(r.set_lighting(&bad).is_err());
    assert!(r.set_lighting(&record[..11]).is_err());
    assert_eq!(r.lighting(), Lighting { ..r.lighting() });
    assert_eq!(px, render_rgba(&gpu, &mut r, W, H));
}

fn srgb_encode(c: f32) -> f32 {
    if c <= 0.003_130_8 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
}
