//! Skeletons, forward kinematics and the inverse-kinematics solvers: FK against nalgebra's isometries on
//! random trees and against the two-link arm's closed form; IK properties (a reachable target reached,
//! limits kept, bone lengths unchanged) for every solver, and the edges: an unreachable target, a target
//! at the root, a zero-length bone, a straight (singular) chain.

use crate::common::*;
use anim_core::ik::{self, IkGoal, IkMethod, IkOptions, JointLimit};
use anim_core::skeleton::Skeleton;
use anim_core::{AnimError, DQuat, DVec3};
use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use std::f64::consts::{FRAC_PI_2, PI};

fn random_tree(rng: &mut Rng, n: usize) -> Skeleton {
    let parents: Vec<Option<usize>> =
        (0..n).map(|i| if i == 0 { None } else { Some((rng.next() * i as f64) as usize) }).collect();
    let offsets: Vec<DVec3> =
        (0..n).map(|_| DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0))).collect();
    let mut s = Skeleton::new(&parents, &offsets).unwrap();
    for i in 0..n {
        s.set_local_rotation(i, rng.unit_quat()).unwrap();
        s.set_translation(i, DVec3::new(rng.range(-0.1, 0.1), 0.0, rng.range(-0.1, 0.1))).unwrap();
    }
    s
}

/// An 8-joint arm along +y, bones of length 1 (7 bones, reach 7).
fn arm(joints: usize) -> Skeleton {
    let mut offsets = vec![DVec3::Y; joints];
    offsets[0] = DVec3::ZERO;
    Skeleton::chain(&offsets).unwrap()
}

fn bone_lengths(s: &Skeleton) -> Vec<f64> {
    let pose = s.forward();
    (0..s.joint_count()).filter_map(|i| s.parents()[i].map(|p| pose.positions[i].distance(pose.positions[p]))).collect()
}

fn solve(s: &mut Skeleton, m: IkMethod, effector: usize, target: DVec3, iterations: usize) -> ik::IkReport {
    let options = IkOptions { max_iterations: iterations, tolerance: 1e-6, damping: 0.05 };
    ik::solve(s, m, &[IkGoal { effector, target }], &options).unwrap()
}

/// Two points of the plane within `tol` of each other, coordinate by coordinate.
fn close2(a: [f64; 2], b: [f64; 2], tol: f64) {
    close(a[0], b[0], tol);
    close(a[1], b[1], tol);
}

fn all_finite(s: &Skeleton) -> bool {
    let pose = s.forward();
    pose.positions.iter().all(|p| p.is_finite()) && s.local_rotations().iter().all(|q| q.is_finite())
}

tests! {
    fn two_link_closed_form_gives_the_law_of_cosines_worked_example() {
        // l₁ = l₂ = 1, target (1, 1): d² = 2, cos θ₂ = 0, θ₂ = ∓90°; elbow up θ₁ = 90° (elbow at (0, 1)),
        // elbow down θ₁ = 0 (elbow at (1, 0)).
        let r = ik::two_link(1.0, 1.0, [1.0, 1.0]).unwrap();
        assert!(r.reachable);
        close(r.elbow_up.angles[0], FRAC_PI_2, 1e-15);
        close(r.elbow_up.angles[1], -FRAC_PI_2, 1e-15);
        close(r.elbow_down.angles[0], 0.0, 1e-15);
        close(r.elbow_down.angles[1], FRAC_PI_2, 1e-15);
        close2(r.elbow_up.elbow, [0.0, 1.0], 1e-15);
        close2(r.elbow_down.elbow, [1.0, 0.0], 1e-15);
        let (up, d) = r.nearest([0.1, 0.9]);
        assert!(up);
        close(d, 0.1f64.hypot(0.1), 1e-15);
        assert!(!r.nearest([0.9, -0.1]).0);
    }

    fn two_link_closed_form_reaches_every_reachable_target_with_both_elbows() {
        let mut rng = Rng::new(31);
        for _ in 0..2000 {
            let (l1, l2) = (rng.range(0.1, 3.0), rng.range(0.1, 3.0));
            let d = rng.range((l1 - l2).abs(), l1 + l2);
            let a = rng.range(-PI, PI);
            let target = [d * a.cos(), d * a.sin()];
            let r = ik::two_link(l1, l2, target).unwrap();
            assert!(r.reachable);
            for p in [r.elbow_up, r.elbow_down] {
                // Forward kinematics written out here, not the function's own tip.
                let [t1, t2] = p.angles;
                let tip = [l1 * t1.cos() + l2 * (t1 + t2).cos(), l1 * t1.sin() + l2 * (t1 + t2).sin()];
                close2(tip, target, 1e-9 * (l1 + l2));
                close(p.elbow[0].hypot(p.elbow[1]), l1, 1e-12 * l1);
            }
            assert!(r.elbow_up.angles[1] <= 0.0 && r.elbow_down.angles[1] >= 0.0);
        }
    }

    fn two_link_closed_form_of_a_target_beyond_reach_stretches_and_of_one_inside_folds() {
        let far = ik::two_link(1.0, 0.5, [3.0, 0.0]).unwrap();
        assert!(!far.reachable);
        close2(far.elbow_up.tip, [1.5, 0.0], 1e-15);
        assert_eq!(far.elbow_up, far.elbow_down);
        // d = 0.2 < l₁ − l₂ = 0.5: folded, the tip on the target's side at 0.5.
        let near = ik::two_link(1.0, 0.5, [0.0, 0.2]).unwrap();
        assert!(!near.reachable);
        close2(near.elbow_down.tip, [0.0, 0.5], 1e-12);
        // At the base: any direction, still finite.
        let base = ik::two_link(1.0, 1.0, [0.0, 0.0]).unwrap();
        assert!(base.reachable && base.elbow_up.tip.iter().all(|c| c.abs() < 1e-12));
        assert!(matches!(ik::two_link(0.0, 1.0, [1.0, 0.0]), Err(AnimError::OutOfRange { name: "l1", .. })));
        assert!(matches!(ik::two_link(1.0, f64::NAN, [1.0, 0.0]), Err(AnimError::OutOfRange { name: "l2", .. })));
        assert!(matches!(ik::two_link(1.0, 1.0, [f64::INFINITY, 0.0]), Err(AnimError::OutOfRange { name: "target", .. })));
    }

    fn every_iterative_solver_ends_at_one_of_the_two_closed_form_elbows() {
        // A planar two-bone chain (base, elbow, tip along +y; lengths 2 and 1.6) reaching (2.2, 2.4).
        let target = DVec3::new(2.2, 2.4, 0.0);
        let r = ik::two_link(2.0, 1.6, [target.x, target.y]).unwrap();
        for m in IkMethod::ALL {
            let mut s = Skeleton::chain(&[DVec3::ZERO, DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.0, 1.6, 0.0)]).unwrap();
            s.set_local_rotation(0, DQuat::from_rotation_z(-0.2)).unwrap();
            s.set_local_rotation(1, DQuat::from_rotation_z(0.2)).unwrap();
            let report = solve(&mut s, m, 2, target, 500);
            assert!(report.reached, "{m:?}: {}", report.error);
            let elbow = s.forward().positions[1];
            let nearest = [r.elbow_up.elbow, r.elbow_down.elbow]
                .iter()
                .map(|e| (elbow - DVec3::new(e[0], e[1], 0.0)).length())
                .fold(f64::INFINITY, f64::min);
            assert!(nearest < 1e-4, "{m:?}: the elbow is {nearest} from both closed-form elbows");
            close(r.nearest([elbow.x, elbow.y]).1, nearest, 1e-15);
        }
    }

    fn forward_matches_nalgebra_isometries_on_random_trees() {
        let mut rng = Rng::new(11);
        for _ in 0..200 {
            let n = 1 + (rng.next() * 40.0) as usize;
            let s = random_tree(&mut rng, n);
            let pose = s.forward();
            // world_i = world_p ∘ (offset_i + translation_i, local_i), from nalgebra's isometries.
            let mut world: Vec<Isometry3<f64>> = Vec::with_capacity(n);
            for i in 0..n {
                let off = s.offsets()[i] + s.translations()[i];
                let q = s.local_rotations()[i];
                let local = Isometry3::from_parts(
                    Translation3::new(off.x, off.y, off.z),
                    UnitQuaternion::from_quaternion(Quaternion::new(q.w, q.x, q.y, q.z)),
                );
                world.push(match s.parents()[i] { Some(p) => world[p] * local, None => local });
            }
            for (i, w) in world.iter().enumerate() {
                let t = w.translation.vector;
                assert!(pose.positions[i].distance(DVec3::new(t.x, t.y, t.z)) < 1e-12 * (1.0 + n as f64));
                let r = w.rotation;
                same_rotation(pose.rotations[i], DQuat::from_xyzw(r.i, r.j, r.k, r.w), 1e-12 * (1.0 + n as f64));
            }
        }
    }

    fn translation_adds_to_the_offset_in_the_parent_frame() {
        let mut s = Skeleton::chain(&[DVec3::new(1.0, 2.0, 3.0), DVec3::X]).unwrap();
        s.set_translation(0, DVec3::new(10.0, 0.0, 0.0)).unwrap();
        s.set_translation(1, DVec3::new(0.0, 0.0, 1.0)).unwrap();
        s.set_local_rotation(0, DQuat::from_rotation_y(FRAC_PI_2)).unwrap();
        let pose = s.forward();
        assert_eq!(pose.positions[0], DVec3::new(11.0, 2.0, 3.0));
        // (1, 0, 1) turned 90° about y is (1, 0, −1).
        assert!(pose.positions[1].distance(DVec3::new(12.0, 2.0, 2.0)) < 1e-15);
    }

    fn two_link_arm_matches_its_closed_form() {
        // Bones of 2 and 1 along x, turning about z: the end is (2cos a + cos(a+b), 2sin a + sin(a+b)).
        let mut s = Skeleton::chain(&[DVec3::ZERO, DVec3::new(2.0, 0.0, 0.0), DVec3::X]).unwrap();
        for (a, b) in [(0.3, 0.4), (-1.2, 2.5), (PI, -PI / 3.0)] {
            s.set_local_rotation(0, DQuat::from_rotation_z(a)).unwrap();
            s.set_local_rotation(1, DQuat::from_rotation_z(b)).unwrap();
            let e = s.forward().positions[2];
            let want = DVec3::new(2.0 * a.cos() + (a + b).cos(), 2.0 * a.sin() + (a + b).sin(), 0.0);
            assert!(e.distance(want) < 1e-15 * 8.0, "{e:?} vs {want:?}");
        }
    }

    fn skeleton_refuses_a_parent_after_its_child_and_bad_sizes() {
        assert!(matches!(Skeleton::new(&[None, Some(2), Some(0)], &[DVec3::X; 3]), Err(AnimError::BadSkeleton { joint: 1, .. })));
        assert!(matches!(Skeleton::new(&[Some(0)], &[DVec3::X]), Err(AnimError::BadSkeleton { joint: 0, .. })));
        assert!(matches!(Skeleton::new(&[], &[]), Err(AnimError::BadSkeleton { .. })));
        assert!(matches!(Skeleton::new(&[None], &[DVec3::X, DVec3::X]), Err(AnimError::LengthMismatch { .. })));
        assert!(matches!(Skeleton::new(&[None], &[DVec3::new(f64::NAN, 0.0, 0.0)]), Err(AnimError::BadSkeleton { .. })));
        assert!(matches!(Skeleton::new(&[None], &[DVec3::new(2e12, 0.0, 0.0)]), Err(AnimError::BadSkeleton { .. })));
        let mut s = arm(3);
        assert!(s.set_translation(1, DVec3::new(0.0, -1e13, 0.0)).is_err());
        assert!(s.set_local_rotation(3, DQuat::IDENTITY).is_err());
        assert!(s.set_local_rotation(0, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).is_err());
        assert!(s.set_local_rotation(0, DQuat::from_xyzw(f64::NAN, 0.0, 0.0, 1.0)).is_err());
    }

    fn swing_twist_recomposes_and_separates_the_axis() {
        let mut rng = Rng::new(13);
        for _ in 0..1000 {
            let q = rng.unit_quat();
            let axis = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
            let (swing, twist) = ik::swing_twist(q, axis);
            same_rotation(swing * twist, q, 1e-12);
            // The twist turns about the axis; the swing about an axis ⟂ it.
            assert!(DVec3::new(twist.x, twist.y, twist.z).cross(axis).length() < 1e-12);
            assert!(DVec3::new(swing.x, swing.y, swing.z).dot(axis).abs() < 1e-12);
        }
        // The half turn about an axis ⟂ the twist axis: the twist is undefined and taken as the identity.
        let (s, t) = ik::swing_twist(DQuat::from_rotation_x(PI), DVec3::Y);
        assert_eq!(t, DQuat::IDENTITY);
        same_rotation(s, DQuat::from_rotation_x(PI), 1e-15);
    }

    fn hinge_limit_clamps_to_its_range_and_drops_other_axes() {
        let hinge = JointLimit::Hinge { axis: DVec3::Z, min: -0.5, max: 1.0 }.validate().unwrap();
        same_rotation(hinge.apply(DQuat::from_rotation_z(2.0)), DQuat::from_rotation_z(1.0), 1e-15);
        same_rotation(hinge.apply(DQuat::from_rotation_z(-2.0)), DQuat::from_rotation_z(-0.5), 1e-15);
        same_rotation(hinge.apply(DQuat::from_rotation_z(0.3)), DQuat::from_rotation_z(0.3), 1e-15);
        // A turn about x alone has no part about z.
        same_rotation(hinge.apply(DQuat::from_rotation_x(0.7)), DQuat::IDENTITY, 1e-15);
        assert!(JointLimit::Hinge { axis: DVec3::ZERO, min: 0.0, max: 1.0 }.validate().is_err());
        assert!(JointLimit::Hinge { axis: DVec3::X, min: 1.0, max: 0.0 }.validate().is_err());
        assert!(JointLimit::Hinge { axis: DVec3::X, min: -4.0, max: 0.0 }.validate().is_err());
    }

    fn ball_limit_keeps_the_bone_in_its_cone_and_the_twist_in_range() {
        let ball = JointLimit::Ball { axis: DVec3::Y, cone: 0.6, twist_min: -0.2, twist_max: 0.3 };
        let mut rng = Rng::new(14);
        for _ in 0..1000 {
            let q = ball.apply(rng.unit_quat());
            assert!(ik::swing_angle(q, DVec3::Y) <= 0.6 + 1e-12);
            let t = ik::twist_angle(q, DVec3::Y);
            assert!((-0.2 - 1e-12..=0.3 + 1e-12).contains(&t), "twist {t}");
            assert!(ball.contains(q, 1e-12));
        }
        // Inside the cone, unchanged.
        let inside = DQuat::from_rotation_x(0.5) * DQuat::from_rotation_y(0.1);
        same_rotation(ball.apply(inside), inside, 1e-14);
    }

    fn every_solver_reaches_reachable_targets_and_keeps_bone_lengths() {
        let mut rng = Rng::new(15);
        for method in IkMethod::ALL {
            let iterations = if method == IkMethod::JacobianTranspose { 5000 } else { 500 };
            let mut reached = 0;
            for _ in 0..40 {
                let mut s = arm(8);
                // Start bent, so no solver begins at the straight (singular) pose.
                for i in 0..7 {
                    s.set_local_rotation(i, DQuat::from_rotation_z(0.2) * DQuat::from_rotation_x(0.1)).unwrap();
                }
                let lengths = bone_lengths(&s);
                let dir = DVec3::new(rng.range(-1.0, 1.0), rng.range(-1.0, 1.0), rng.range(-1.0, 1.0)).normalize();
                let target = dir * rng.range(1.0, 6.0);
                let report = solve(&mut s, method, 7, target, iterations);
                assert!(report.reachable);
                assert_eq!(report.history.len(), report.iterations + 1);
                let end = s.forward().positions[7];
                close(end.distance(target), report.error, 1e-12);
                if report.reached {
                    reached += 1;
                }
                for (a, b) in bone_lengths(&s).iter().zip(&lengths) {
                    close(*a, *b, 1e-12);
                }
            }
            // Every target is reachable; the solvers may stall on a rare one (the transpose is slow).
            assert!(reached >= 38, "{}: reached {reached} of 40", method.name());
        }
    }

    fn solvers_keep_joint_limits() {
        let mut rng = Rng::new(16);
        for method in IkMethod::ALL {
            for _ in 0..20 {
                let mut s = arm(6);
                for i in 0..5 {
                    let limit = if i % 2 == 0 {
                        JointLimit::Hinge { axis: DVec3::Z, min: -1.0, max: 1.0 }
                    } else {
                        JointLimit::Ball { axis: DVec3::Y, cone: 0.8, twist_min: -0.3, twist_max: 0.3 }
                    };
                    s.set_limit(i, limit).unwrap();
                }
                let target = DVec3::new(rng.range(-4.0, 4.0), rng.range(-1.0, 5.0), rng.range(-4.0, 4.0));
                let report = solve(&mut s, method, 5, target, 300);
                assert!(report.error.is_finite());
                for i in 0..5 {
                    assert!(s.limits()[i].contains(s.local_rotations()[i], 1e-9), "{} joint {i}", method.name());
                }
            }
        }
    }

    fn unreachable_target_stretches_the_chain_toward_it() {
        for method in IkMethod::ALL {
            let mut s = arm(5);
            for i in 0..4 {
                s.set_local_rotation(i, DQuat::from_rotation_z(0.3)).unwrap();
            }
            let target = DVec3::new(6.0, 3.0, -2.0);
            let report = solve(&mut s, method, 4, target, 3000);
            assert!(!report.reachable && !report.reached, "{}", method.name());
            // Reach 4: the nearest the effector can come is ‖target‖ − 4, with every joint on the line.
            let best = target.length() - 4.0;
            assert!(report.error - best < 2e-3 * best, "{}: error {} vs {best}", method.name(), report.error);
            let pose = s.forward();
            for p in &pose.positions {
                assert!(p.cross(target.normalize()).length() < 0.05, "{}: {p:?} off the line", method.name());
            }
        }
    }

    fn target_at_the_root_gives_no_nan() {
        for method in IkMethod::ALL {
            let mut s = arm(4);
            s.set_local_rotation(1, DQuat::from_rotation_z(0.4)).unwrap();
            let report = solve(&mut s, method, 3, DVec3::ZERO, 200);
            assert!(report.error.is_finite() && all_finite(&s), "{}", method.name());
        }
    }

    fn zero_length_bone_gives_no_nan() {
        for method in IkMethod::ALL {
            let mut s = Skeleton::chain(&[DVec3::ZERO, DVec3::Y, DVec3::ZERO, DVec3::Y]).unwrap();
            let report = solve(&mut s, method, 3, DVec3::new(1.0, 1.0, 0.5), 300);
            assert!(all_finite(&s), "{}", method.name());
            assert!(report.reached, "{}: error {}", method.name(), report.error);
        }
    }

    fn straight_chain_gives_no_nan() {
        // The singular pose: every column of J is ⟂ the chain. Pulled along itself, beyond reach and inside it.
        for method in IkMethod::ALL {
            for target in [DVec3::new(0.0, 9.0, 0.0), DVec3::new(0.0, 2.0, 0.0), DVec3::new(1e-9, 3.0, 0.0)] {
                let mut s = arm(5);
                let report = solve(&mut s, method, 4, target, 100);
                assert!(report.error.is_finite() && all_finite(&s), "{} {target:?}", method.name());
            }
        }
    }

    fn every_solver_reaches_two_effectors_on_one_tree() {
        // A torso (0 → 1) with two arms of three bones from joint 1.
        let parents = [None, Some(0), Some(1), Some(2), Some(3), Some(1), Some(5), Some(6)];
        let offsets = [
            DVec3::ZERO, DVec3::Y, DVec3::X, DVec3::X, DVec3::X, -DVec3::X, -DVec3::X, -DVec3::X,
        ];
        // CCD and FABRIK take the two chains in turn within each iteration; both targets are within reach
        // of the torso's one pose, so every method gets both hands there.
        for method in IkMethod::ALL {
            let mut s = Skeleton::new(&parents, &offsets).unwrap();
            let goals = [
                IkGoal { effector: 4, target: DVec3::new(2.0, 2.5, 0.5) },
                IkGoal { effector: 7, target: DVec3::new(-1.5, 0.5, 1.0) },
            ];
            let options = IkOptions { max_iterations: 5000, tolerance: 1e-5, damping: 0.05 };
            let report = ik::solve(&mut s, method, &goals, &options).unwrap();
            assert!(report.reached, "{}: error {} after {}", method.name(), report.error, report.iterations);
            let pose = s.forward();
            assert!(pose.positions[4].distance(goals[0].target) <= 1e-5);
            assert!(pose.positions[7].distance(goals[1].target) <= 1e-5);
        }
    }

    fn solve_refuses_bad_goals_and_options() {
        let mut s = arm(4);
        let g = IkGoal { effector: 3, target: DVec3::X };
        let o = IkOptions::default();
        assert!(ik::solve(&mut s, IkMethod::Fabrik, &[], &o).is_err());
        assert!(ik::solve(&mut s, IkMethod::DampedLeastSquares, &[g; 5], &o).is_err());
        assert!(ik::solve(&mut s, IkMethod::Ccd, &[IkGoal { effector: 0, ..g }], &o).is_err());
        assert!(ik::solve(&mut s, IkMethod::Ccd, &[IkGoal { effector: 4, ..g }], &o).is_err());
        assert!(ik::solve(&mut s, IkMethod::Ccd, &[IkGoal { target: DVec3::NAN, ..g }], &o).is_err());
        // A target whose distance would overflow f64 (the fuzz found 1e308 with zero-length bones).
        assert!(ik::solve(&mut s, IkMethod::Ccd, &[IkGoal { target: DVec3::new(0.0, 1e308, 0.0), ..g }], &o).is_err());
        assert!(ik::solve(&mut s, IkMethod::Ccd, &[g], &IkOptions { tolerance: -1.0, ..o }).is_err());
        assert!(ik::solve(&mut s, IkMethod::Ccd, &[g], &IkOptions { damping: f64::INFINITY, ..o }).is_err());
        assert!(ik::solve(&mut s, IkMethod::Ccd, &[g], &IkOptions { max_iterations: 10_001, ..o }).is_err());
        // Nothing changed.
        assert_eq!(s.local_rotations(), arm(4).local_rotations());
        for m in IkMethod::ALL {
            assert_eq!(IkMethod::from_name(m.name()), Some(m));
        }
    }

    fn a_ccd_turn_is_the_world_arc_taken_into_the_parents_frame() {
        // The page prints q_j ← W_{p(j)}⁻¹ · Rot(s − P_j, t − P_j) · W_j: check it on a chain whose root is
        // turned, so that the parent's frame matters. The joint nearest the effector turns first, and the
        // later turns of its ancestors leave its local rotation as it is.
        let mut s = arm(4);
        s.set_local_rotation(0, DQuat::from_rotation_z(0.7) * DQuat::from_rotation_x(0.3)).unwrap();
        s.set_local_rotation(1, DQuat::from_rotation_x(-0.4)).unwrap();
        let pose = s.forward();
        let (j, effector, target) = (2, 3, DVec3::new(1.0, 1.5, 0.5));
        let rot = anim_core::quat::from_rotation_arc(pose.positions[effector] - pose.positions[j], target - pose.positions[j]).unwrap();
        let want = (pose.rotations[1].conjugate() * rot * pose.rotations[j]).normalize();
        let options = IkOptions { max_iterations: 1, tolerance: 0.0, damping: 0.0 };
        ik::solve(&mut s, IkMethod::Ccd, &[IkGoal { effector, target }], &options).unwrap();
        same_rotation(s.local_rotations()[j], want, 1e-12);
    }

    fn pole_target_flips_the_elbow_to_its_side_and_keeps_the_hand() {
        // The planar arm of the demo reaching (2.2, 2.4): both closed-form elbows, and a pole beyond each.
        let target = DVec3::new(2.2, 2.4, 0.0);
        let r = ik::two_link(2.0, 1.6, [target.x, target.y]).unwrap();
        let elbows = [r.elbow_up.elbow, r.elbow_down.elbow].map(|e| DVec3::new(e[0], e[1], 0.0));
        for m in IkMethod::ALL {
            for (side, want) in elbows.iter().enumerate() {
                let mut s = Skeleton::chain(&[DVec3::ZERO, DVec3::new(0.0, 2.0, 0.0), DVec3::new(0.0, 1.6, 0.0)]).unwrap();
                s.set_local_rotation(0, DQuat::from_rotation_z(-0.2)).unwrap();
                s.set_local_rotation(1, DQuat::from_rotation_z(0.2)).unwrap();
                assert!(solve(&mut s, m, 2, target, 500).reached);
                // The pole: twice as far out as that elbow, from the shoulder–hand line's middle.
                let pole = target / 2.0 + (*want - target / 2.0) * 2.0;
                ik::apply_pole(&mut s, 0, 2, pole).unwrap();
                let pose = s.forward();
                assert!((pose.positions[1] - *want).length() < 2e-4, "{m:?} side {side}: elbow {} not {want}", pose.positions[1]);
                assert!((pose.positions[2] - target).length() < 2e-4, "{m:?}: the hand moved to {}", pose.positions[2]);
                // Bone lengths as they were.
                close(pose.positions[1].length(), 2.0, 1e-12);
                close((pose.positions[2] - pose.positions[1]).length(), 1.6, 1e-12);
            }
        }
    }

    fn pole_target_turns_a_3d_arm_about_its_shoulder_hand_line_only() {
        let mut rng = Rng::new(31);
        for _ in 0..200 {
            let mut s = Skeleton::chain(&[DVec3::ZERO, DVec3::new(0.0, 1.0, 0.0), DVec3::new(0.0, 0.9, 0.0), DVec3::new(0.0, 0.6, 0.0)]).unwrap();
            for j in 0..3 {
                s.set_local_rotation(j, rng.unit_quat()).unwrap();
            }
            let before = s.forward();
            let pole = DVec3::new(rng.range(-3.0, 3.0), rng.range(-3.0, 3.0), rng.range(-3.0, 3.0));
            let angle = ik::apply_pole(&mut s, 0, 3, pole).unwrap();
            let after = s.forward();
            // The hand exactly where it was; the chain as one rigid piece (distances between joints kept).
            assert!((after.positions[3] - before.positions[3]).length() < 1e-12);
            for (a, b) in [(0, 2), (1, 3), (0, 3)] {
                close(after.positions[a].distance(after.positions[b]), before.positions[a].distance(before.positions[b]), 1e-12);
            }
            // The bend now faces the pole: its offset from the line points the pole's way (a second turn is 0).
            assert!(angle.abs() <= PI);
            close(ik::apply_pole(&mut s, 0, 3, pole).unwrap(), 0.0, 1e-9);
        }
    }

    fn pole_target_on_the_line_or_of_a_straight_chain_turns_nothing() {
        let mut s = Skeleton::chain(&[DVec3::ZERO, DVec3::new(0.0, 1.0, 0.0), DVec3::new(0.0, 1.0, 0.0)]).unwrap();
        assert_eq!(ik::apply_pole(&mut s, 0, 2, DVec3::new(1.0, 0.0, 0.0)).unwrap(), 0.0);
        s.set_local_rotation(1, DQuat::from_rotation_z(0.5)).unwrap();
        let on_line = s.forward().positions[2] * 3.0;
        assert_eq!(ik::apply_pole(&mut s, 0, 2, on_line).unwrap(), 0.0);
        assert!(matches!(ik::apply_pole(&mut s, 2, 0, DVec3::X), Err(AnimError::OutOfRange { name: "root", .. })));
        assert!(matches!(ik::apply_pole(&mut s, 0, 9, DVec3::X), Err(AnimError::OutOfRange { name: "effector", .. })));
        assert!(matches!(ik::apply_pole(&mut s, 0, 2, DVec3::NAN), Err(AnimError::OutOfRange { name: "pole", .. })));
    }
}
