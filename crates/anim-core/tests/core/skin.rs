//! Skinning: dual quaternions against nalgebra's isometries and dual quaternions (an independent
//! implementation), the two skinning methods against the rigid transform and each other, the candy wrapper
//! (a cylinder twisted 180° collapses under the linear blend and keeps its radius under dual quaternions),
//! the `f32` batches against the `f64` reference, and the procedural skin: closed, outward, its weights a
//! smooth hand-over. Edge tests are named after their edge.

use crate::common::{self, *};
use anim_core::skin::procedural::{self, Options};
use anim_core::skin::{self, DualQuat, Influence, Skin, batch};
use anim_core::{AnimError, DMat4, DQuat, DVec3};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitDualQuaternion, UnitQuaternion};
use std::f64::consts::PI;

fn iso(r: DQuat, t: DVec3) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(t.x, t.y, t.z),
        UnitQuaternion::from_quaternion(Quaternion::new(r.w, r.x, r.y, r.z)),
    )
}

fn close_v(a: DVec3, b: DVec3, tol: f64) {
    assert!(a.distance(b) <= tol, "{a:?} vs {b:?}");
}

fn random_transform(rng: &mut Rng) -> (DQuat, DVec3) {
    (rng.unit_quat(), DVec3::new(rng.range(-5.0, 5.0), rng.range(-5.0, 5.0), rng.range(-5.0, 5.0)))
}

/// A cylinder along +x from 0 to 2, radius 0.25, as rings of 16; joint 0 moves x < 1, joint 1 x > 1, with a
/// linear hand-over between x = 0.5 and 1.5 (half and half at the joint, x = 1).
fn cylinder() -> (Skin, Vec<usize>) {
    let (mut ps, mut ns, mut infs) = (Vec::new(), Vec::new(), Vec::new());
    let mut ring_at_joint = Vec::new();
    for r in 0..=20 {
        let x = r as f64 / 10.0;
        let w1 = ((x - 0.5) / 1.0).clamp(0.0, 1.0);
        for k in 0..16 {
            let phi = k as f64 / 16.0 * 2.0 * PI;
            let radial = DVec3::new(0.0, phi.cos(), phi.sin());
            if r == 10 {
                ring_at_joint.push(ps.len());
            }
            ps.push(DVec3::new(x, 0.0, 0.0) + radial * 0.25);
            ns.push(radial);
            infs.push(Influence { joints: [0, 1, 0, 0], weights: [1.0 - w1, w1, 0.0, 0.0] });
        }
    }
    (Skin::new(ps, ns, infs, Vec::new()).unwrap(), ring_at_joint)
}

/// The skinning transforms of the cylinder with joint 1 (at x = 1) twisted by `angle` about the x axis.
fn twisted(angle: f64) -> (Vec<DMat4>, Vec<DualQuat>) {
    let rotations = [DQuat::IDENTITY, DQuat::from_rotation_x(angle)];
    let positions = [DVec3::ZERO, DVec3::X];
    let bind = [DQuat::IDENTITY; 2];
    (
        skin::skinning_matrices(&rotations, &positions, &bind, &positions).unwrap(),
        skin::skinning_duals(&rotations, &positions, &bind, &positions).unwrap(),
    )
}

fn radius_of(out: &[(DVec3, DVec3)], ring: &[usize]) -> f64 {
    let centre = ring.iter().map(|&i| out[i].0).sum::<DVec3>() / ring.len() as f64;
    ring.iter().map(|&i| out[i].0.distance(centre)).sum::<f64>() / ring.len() as f64
}

common::tests! {
    fn dual_quaternions_transform_compose_and_invert_as_nalgebras_isometries() {
        let mut rng = Rng::new(28);
        for _ in 0..2000 {
            let (r1, t1) = random_transform(&mut rng);
            let (r2, t2) = random_transform(&mut rng);
            let (a, b) = (DualQuat::from_rotation_translation(r1, t1), DualQuat::from_rotation_translation(r2, t2));
            let (ia, ib) = (iso(r1, t1), iso(r2, t2));
            let p = DVec3::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
            let na = |i: &Isometry3<f64>| { let q = i * Point3::new(p.x, p.y, p.z); DVec3::new(q.x, q.y, q.z) };
            close_v(a.transform_point(p), na(&ia), 1e-12);
            close_v(a.mul(&b).transform_point(p), na(&(ia * ib)), 1e-11);
            close_v(a.inverse().transform_point(p), na(&ia.inverse()), 1e-11);
            close_v(a.translation(), t1, 1e-12);
            close_v(a.to_mat4().transform_point3(p), na(&ia), 1e-12);
            // nalgebra's own unit dual quaternion of the isometry: the same eight numbers, up to q̂ ≡ −q̂.
            let nd = UnitDualQuaternion::from_isometry(&ia);
            let (re, du) = (nd.as_ref().real, nd.as_ref().dual);
            let s = if re.w * a.real.w + re.i * a.real.x + re.j * a.real.y + re.k * a.real.z < 0.0 { -1.0 } else { 1.0 };
            close_q(a.real * s, DQuat::from_xyzw(re.i, re.j, re.k, re.w), 1e-12);
            close_q(a.dual * s, DQuat::from_xyzw(du.i, du.j, du.k, du.w), 1e-12);
            // A product is still unit: ‖r‖ = 1 and r · d = 0.
            let ab = a.mul(&b);
            close(ab.real.length(), 1.0, 1e-12);
            close(ab.real.dot(ab.dual), 0.0, 1e-11);
        }
    }

    fn normalising_a_scaled_or_skewed_dual_quaternion_gives_back_the_unit_one() {
        let mut rng = Rng::new(3);
        for _ in 0..500 {
            let (r, t) = random_transform(&mut rng);
            let q = DualQuat::from_rotation_translation(r, t);
            let w = rng.range(0.1, 10.0);
            // Scaled, and with a part of the dual along the real (what a blend leaves).
            let skewed = DualQuat { real: q.real * w, dual: q.dual * w + q.real * rng.range(-1.0, 1.0) };
            let n = skewed.normalize().unwrap();
            close_q(n.real, q.real, 1e-12);
            close_v(n.translation(), t, 1e-10);
            close(n.real.dot(n.dual), 0.0, 1e-12);
        }
        assert_eq!(DualQuat { real: DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), dual: DQuat::IDENTITY }.normalize(), None);
    }

    fn the_screw_parameters_rebuild_the_transform() {
        let mut rng = Rng::new(7);
        for _ in 0..1000 {
            let (r, t) = random_transform(&mut rng);
            let q = DualQuat::from_rotation_translation(r, t);
            let s = q.screw();
            close(s.axis.length(), 1.0, 1e-9);
            close(s.moment.dot(s.axis), 0.0, 1e-8);
            // Turn by the angle about the line through l × m (its point nearest the origin), slide by the pitch.
            let on_line = s.axis.cross(s.moment);
            let turn = DQuat::from_axis_angle(s.axis, s.angle);
            let p = DVec3::new(rng.range(-2.0, 2.0), rng.range(-2.0, 2.0), rng.range(-2.0, 2.0));
            let rebuilt = on_line + turn * (p - on_line) + s.axis * s.pitch;
            close_v(rebuilt, q.transform_point(p), 1e-8);
            assert!((0.0..=PI + 1e-12).contains(&s.angle));
        }
        // The lecture's kind of turn: 90° about z through (1, 0, 0): axis z, moment p × l = (0, −1, 0), no slide.
        let r = DQuat::from_rotation_z(PI / 2.0);
        let q = DualQuat::from_rotation_translation(r, DVec3::X - r * DVec3::X);
        let s = q.screw();
        close(s.angle, PI / 2.0, 1e-12);
        close_v(s.axis, DVec3::Z, 1e-12);
        close_v(s.moment, DVec3::new(0.0, -1.0, 0.0), 1e-12);
        close(s.pitch, 0.0, 1e-12);
    }

    fn a_pure_translation_is_a_screw_of_no_turn_along_it_and_the_identity_has_no_axis() {
        let s = DualQuat::from_rotation_translation(DQuat::IDENTITY, DVec3::new(0.0, 3.0, 4.0)).screw();
        assert_eq!(s.angle, 0.0);
        close(s.pitch, 5.0, 1e-12);
        close_v(s.axis, DVec3::new(0.0, 0.6, 0.8), 1e-12);
        let id = DualQuat::IDENTITY.screw();
        assert_eq!((id.angle, id.pitch, id.axis), (0.0, 0.0, DVec3::ZERO));
    }

    fn dual_quaternion_skinning_of_a_single_bone_is_its_rigid_transform_and_agrees_with_the_linear_blend() {
        let (skin_mesh, _) = cylinder();
        let mut rng = Rng::new(11);
        // Every vertex on joint 0 alone.
        let one: Vec<Influence> = skin_mesh.influences().iter().map(|_| Influence { joints: [0, 0, 0, 0], weights: [1.0, 0.0, 0.0, 0.0] }).collect();
        let single = Skin::new(skin_mesh.positions().to_vec(), skin_mesh.normals().to_vec(), one, Vec::new()).unwrap();
        for _ in 0..50 {
            let (r, t) = random_transform(&mut rng);
            let dq = DualQuat::from_rotation_translation(r, t);
            let m = DMat4::from_rotation_translation(r, t);
            let mut lbs = vec![(DVec3::ZERO, DVec3::ZERO); single.positions().len()];
            let mut dqs = lbs.clone();
            single.skin_linear(&[m], &mut lbs).unwrap();
            single.skin_dual(&[dq], &mut dqs).unwrap();
            for (i, p) in single.positions().iter().enumerate() {
                let want = r * *p + t;
                close_v(dqs[i].0, want, 1e-12);
                close_v(lbs[i].0, want, 1e-12);
                close_v(dqs[i].1, r * single.normals()[i], 1e-12);
                close_v(lbs[i].1, dqs[i].1, 1e-12);
            }
        }
    }

    fn twisted_180_degrees_the_linear_blend_collapses_the_joint_and_dual_quaternions_keep_its_radius() {
        let (c, ring) = cylinder();
        let mut out = vec![(DVec3::ZERO, DVec3::ZERO); c.positions().len()];
        let (m, d) = twisted(PI);
        c.skin_linear(&m, &mut out).unwrap();
        let lbs = radius_of(&out, &ring) / 0.25;
        c.skin_dual(&d, &mut out).unwrap();
        let dqs = radius_of(&out, &ring) / 0.25;
        assert!(lbs < 0.1, "the linear blend kept {lbs} of the radius");
        assert!((dqs - 1.0).abs() < 0.01, "dual quaternions kept {dqs} of the radius");
        // At 90°: the linear blend's half-and-half ring is cos 45° of its radius; dual quaternions all of it.
        let (m, d) = twisted(PI / 2.0);
        c.skin_linear(&m, &mut out).unwrap();
        close(radius_of(&out, &ring) / 0.25, std::f64::consts::FRAC_1_SQRT_2, 1e-12);
        c.skin_dual(&d, &mut out).unwrap();
        close(radius_of(&out, &ring) / 0.25, 1.0, 1e-12);
    }

    fn joints_in_opposite_hemispheres_are_blended_as_the_same_rotations() {
        // Joint 1's dual quaternion negated: the same transform, so the same skin (the antipodality fix).
        let (c, _) = cylinder();
        let (_, d) = twisted(PI / 3.0);
        let flipped = [d[0], d[1].scale(-1.0)];
        let mut a = vec![(DVec3::ZERO, DVec3::ZERO); c.positions().len()];
        let mut b = a.clone();
        c.skin_dual(&d, &mut a).unwrap();
        c.skin_dual(&flipped, &mut b).unwrap();
        for (x, y) in a.iter().zip(&b) {
            close_v(x.0, y.0, 1e-12);
        }
    }

    fn the_f32_batches_equal_the_f64_paths() {
        let mut rng = Rng::new(5);
        let built = procedural::around(&[None, Some(0), Some(1), Some(2), Some(1)], &[DVec3::ZERO, DVec3::Y, DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.0, 3.0, 0.5), DVec3::new(1.0, 1.5, 0.0)], &Options::default()).unwrap();
        let s = &built.skin;
        let f = |v: &[DVec3]| v.iter().flat_map(|p| p.as_vec3().to_array()).collect::<Vec<f32>>();
        let (ps, ns) = (f(s.positions()), f(s.normals()));
        let joints: Vec<u32> = s.influences().iter().flat_map(|i| i.joints).collect();
        let weights: Vec<f32> = s.influences().iter().flat_map(|i| i.weights.map(|w| w as f32)).collect();
        for _ in 0..10 {
            let rotations: Vec<DQuat> = (0..5).map(|_| rng.unit_quat()).collect();
            let positions: Vec<DVec3> = (0..5).map(|_| DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))).collect();
            let bind_p: Vec<DVec3> = [DVec3::ZERO, DVec3::Y, DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.0, 3.0, 0.5), DVec3::new(1.0, 1.5, 0.0)].to_vec();
            let bind_r = vec![DQuat::IDENTITY; 5];
            let mats = skin::skinning_matrices(&rotations, &positions, &bind_r, &bind_p).unwrap();
            let duals = skin::skinning_duals(&rotations, &positions, &bind_r, &bind_p).unwrap();
            let mut want = vec![(DVec3::ZERO, DVec3::ZERO); s.positions().len()];
            let (mut op, mut on) = (vec![0.0f32; ps.len()], vec![0.0f32; ps.len()]);
            let mf: Vec<f32> = mats.iter().flat_map(|m| m.as_mat4().to_cols_array()).collect();
            s.skin_linear(&mats, &mut want).unwrap();
            batch::skin_linear_f32(&ps, &ns, &joints, &weights, &mf, &mut op, &mut on).unwrap();
            let worst = |op: &[f32], on: &[f32], want: &[(DVec3, DVec3)]| want.iter().enumerate().map(|(i, (p, n))| {
                let (gp, gn) = (DVec3::new(op[3 * i].into(), op[3 * i + 1].into(), op[3 * i + 2].into()), DVec3::new(on[3 * i].into(), on[3 * i + 1].into(), on[3 * i + 2].into()));
                gp.distance(*p).max(gn.distance(*n))
            }).fold(0.0, f64::max);
            assert!(worst(&op, &on, &want) < 2e-5, "linear: {}", worst(&op, &on, &want));
            let df: Vec<f32> = duals.iter().flat_map(|d| [d.real.w, d.real.x, d.real.y, d.real.z, d.dual.w, d.dual.x, d.dual.y, d.dual.z].map(|v| v as f32)).collect();
            s.skin_dual(&duals, &mut want).unwrap();
            batch::skin_dual_f32(&ps, &ns, &joints, &weights, &df, &mut op, &mut on).unwrap();
            assert!(worst(&op, &on, &want) < 2e-5, "dual: {}", worst(&op, &on, &want));
        }
    }

    fn a_batch_with_a_joint_past_its_transforms_or_slices_of_other_lengths_is_named() {
        let ps = [0.0f32; 3];
        let mut out = ([0.0f32; 3], [0.0f32; 3]);
        let err = batch::skin_linear_f32(&ps, &ps, &[1, 0, 0, 0], &[1.0, 0.0, 0.0, 0.0], &[0.0; 16], &mut out.0, &mut out.1).unwrap_err();
        assert!(matches!(err, AnimError::OutOfRange { name: "joints", .. }), "{err:?}");
        let err = batch::skin_dual_f32(&ps, &ps, &[0, 0, 0], &[1.0, 0.0, 0.0, 0.0], &[0.0; 8], &mut out.0, &mut out.1).unwrap_err();
        assert!(matches!(err, AnimError::LengthMismatch { name: "joints", .. }), "{err:?}");
        let err = batch::skin_dual_f32(&ps, &ps, &[0; 4], &[1.0, 0.0, 0.0, 0.0], &[0.0; 9], &mut out.0, &mut out.1).unwrap_err();
        assert!(matches!(err, AnimError::LengthMismatch { name: "transforms", .. }), "{err:?}");
    }

    fn a_skin_with_bad_weights_or_corners_is_named_and_a_pose_short_of_joints_too() {
        let one = |w: [f64; 4]| vec![Influence { joints: [0, 1, 0, 0], weights: w }];
        let make = |w| Skin::new(vec![DVec3::ZERO], vec![DVec3::X], one(w), Vec::new());
        assert!(matches!(make([0.0; 4]), Err(AnimError::OutOfRange { name: "weights", .. })));
        assert!(matches!(make([-1.0, 2.0, 0.0, 0.0]), Err(AnimError::OutOfRange { name: "weights", .. })));
        assert!(matches!(make([f64::NAN, 1.0, 0.0, 0.0]), Err(AnimError::OutOfRange { name: "weights", .. })));
        assert!(matches!(Skin::new(vec![DVec3::ZERO], vec![DVec3::X], one([1.0; 4]), vec![[0, 0, 1]]), Err(AnimError::OutOfRange { name: "triangles", .. })));
        assert!(matches!(Skin::new(vec![DVec3::ZERO], vec![], one([1.0; 4]), vec![]), Err(AnimError::LengthMismatch { name: "normals", .. })));
        // Weights normalised: 2 and 2 are a half each; the pose needs both joints.
        let s = make([2.0, 2.0, 0.0, 0.0]).unwrap();
        assert_eq!(s.influences()[0].weights, [0.5, 0.5, 0.0, 0.0]);
        assert_eq!(s.joints_needed(), 2);
        let mut out = [(DVec3::ZERO, DVec3::ZERO)];
        assert!(matches!(s.skin_dual(&[DualQuat::IDENTITY], &mut out), Err(AnimError::LengthMismatch { name: "transforms", .. })));
    }

    fn the_procedural_skin_is_closed_outward_and_hands_its_weights_over_at_the_joints() {
        // One bone of length 2 along +y with a child bone: a capsule of radius min(0.18·2, 0.04·size).
        let positions = [DVec3::ZERO, DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.0, 4.0, 0.0)];
        let o = Options { rings: 16, sides: 48, cap_rings: 24, thickness: 0.1, max_radius: 1.0, blend: 0.3 };
        let built = procedural::around(&[None, Some(0), Some(1)], &positions, &o).unwrap();
        let s = &built.skin;
        let r = 0.2;
        // Two capsules: 2·(π r² L + 4/3 π r³), within the polygon's shortfall (48 sides: 0.3 %).
        let want = 2.0 * (PI * r * r * 2.0 + 4.0 / 3.0 * PI * r * r * r);
        let got = skin::volume(s.positions(), s.triangles());
        assert!(got > 0.0, "the triangles face inward: {got}");
        assert!((got / want - 1.0).abs() < 0.01, "{got} vs {want}");
        // Every weight sums to 1; at joint 1 the rings of both bones are half and half.
        for inf in s.influences() {
            close(inf.weights.iter().sum(), 1.0, 1e-12);
        }
        let at = |joint: usize, at: f64| built.rings.iter().find(|g| g.joint == joint && (g.at - at).abs() < 1e-12).unwrap();
        let w = |g: &procedural::Ring| s.influences()[g.first as usize];
        assert_eq!(w(at(0, 1.0)).weights[..2], [0.5, 0.5]);
        assert_eq!(w(at(1, 0.0)).weights[..2], [0.5, 0.5]);
        // The middle of a bone: its joint alone; the root's start and the last bone's end: no neighbour.
        assert_eq!(w(at(0, 0.0)).weights[0], 1.0);
        assert_eq!(w(at(1, 1.0)).weights[0], 1.0);
        // Every ring's radius in the bind pose is its own.
        for g in &built.rings {
            close(procedural::ring_radius(g, s.positions()), r, 1e-12);
        }
    }

    fn a_twisted_elbow_of_the_procedural_skin_narrows_under_the_linear_blend_only() {
        let parents = [None, Some(0), Some(1)];
        let bind = [DVec3::ZERO, DVec3::X, DVec3::new(2.0, 0.0, 0.0)];
        let built = procedural::around(&parents, &bind, &Options::default()).unwrap();
        let (mut rot, mut pos) = (vec![DQuat::IDENTITY; 3], bind.to_vec());
        procedural::twist(&parents, &mut rot, &mut pos, 1, 2, PI * 0.95).unwrap();
        close_v(pos[2], bind[2], 1e-12);
        let bind_r = [DQuat::IDENTITY; 3];
        let mut out = vec![(DVec3::ZERO, DVec3::ZERO); built.skin.positions().len()];
        let ps = |o: &[(DVec3, DVec3)]| o.iter().map(|x| x.0).collect::<Vec<_>>();
        built.skin.skin_linear(&skin::skinning_matrices(&rot, &pos, &bind_r, &bind).unwrap(), &mut out).unwrap();
        let lbs = procedural::narrowest(&built.rings, 1, &ps(&out)).unwrap();
        built.skin.skin_dual(&skin::skinning_duals(&rot, &pos, &bind_r, &bind).unwrap(), &mut out).unwrap();
        let dqs = procedural::narrowest(&built.rings, 1, &ps(&out)).unwrap();
        assert!(lbs < 0.15, "linear: {lbs}");
        assert!(dqs > 0.99, "dual quaternions: {dqs}");
        assert_eq!(procedural::narrowest(&built.rings, 7, &ps(&out)), None);
    }

    fn a_twist_turns_the_joints_subtree_only_and_refuses_a_joint_that_is_not_the_childs_parent() {
        let parents = [None, Some(0), Some(1), Some(0)];
        let mut rot = vec![DQuat::IDENTITY; 4];
        let mut pos = vec![DVec3::ZERO, DVec3::Y, DVec3::new(0.0, 2.0, 0.0), DVec3::X];
        procedural::twist(&parents, &mut rot, &mut pos, 1, 2, PI / 2.0).unwrap();
        assert_eq!(rot[0], DQuat::IDENTITY);
        assert_eq!(rot[3], DQuat::IDENTITY);
        same_rotation(rot[1], DQuat::from_rotation_y(PI / 2.0), 1e-12);
        same_rotation(rot[2], DQuat::from_rotation_y(PI / 2.0), 1e-12);
        close_v(pos[2], DVec3::new(0.0, 2.0, 0.0), 1e-12);
        assert!(matches!(procedural::twist(&parents, &mut rot, &mut pos, 0, 2, 1.0), Err(AnimError::OutOfRange { name: "child", .. })));
        assert!(matches!(procedural::twist(&parents, &mut rot, &mut pos, 9, 2, 1.0), Err(AnimError::OutOfRange { name: "joint", .. })));
        assert!(matches!(procedural::twist(&parents, &mut rot, &mut pos, 1, 2, f64::NAN), Err(AnimError::OutOfRange { name: "angle", .. })));
    }

    fn a_skeleton_without_a_bone_or_with_bad_options_is_named() {
        assert!(matches!(procedural::around(&[None], &[DVec3::ZERO], &Options::default()), Err(AnimError::OutOfRange { name: "positions", .. })));
        let two = ([None, Some(0)], [DVec3::ZERO, DVec3::Y]);
        for (o, name) in [(Options { rings: 1, ..Options::default() }, "rings"), (Options { sides: 2, ..Options::default() }, "sides"), (Options { blend: 0.6, ..Options::default() }, "blend"), (Options { thickness: 0.0, ..Options::default() }, "thickness")] {
            let err = procedural::around(&two.0, &two.1, &o).unwrap_err();
            assert!(matches!(err, AnimError::OutOfRange { name: n, .. } if n == name), "{name}: {err:?}");
        }
        assert!(matches!(procedural::around(&[Some(0)], &[DVec3::ZERO], &Options::default()), Err(AnimError::OutOfRange { name: "parents", .. })));
    }
}
