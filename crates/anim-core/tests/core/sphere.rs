//! The unit 3-sphere drawn by stereographic projection: the closed forms of σ and σ⁻¹ (round trip, the
//! antipode at the origin, the pole at infinity), slerp's points on the image of their great circle (a
//! circle, or a line through the pole), and the slices' images (the pure quaternions on the unit sphere,
//! the slices through 1 on planes, and, from any pole, the sphere the formula names). Edge tests are named
//! after their edge.

use crate::common::*;
use anim_core::interp::{lerp, nlerp, slerp};
use anim_core::sphere::{
    MINUS_ONE, POLE_DISTANCE, Projected, great_circle, project, project_point, project_segments, slice, unproject,
};
use anim_core::{DQuat, DVec3, DVec4};

/// A random unit quaternion at least 0.1 (in ℝ⁴) away from `pole`.
fn away_from(rng: &mut Rng, pole: DQuat) -> DQuat {
    loop {
        let q = rng.unit_quat();
        if (q - pole).length() > 0.1 {
            return q;
        }
    }
}

/// The circle through three points of ℝ³: its centre, radius and unit normal.
fn circle(a: DVec3, b: DVec3, c: DVec3) -> (DVec3, f64, DVec3) {
    let (u, v) = (b - a, c - a);
    let n = u.cross(v);
    let center = a + (v.length_squared() * n.cross(u) + u.length_squared() * v.cross(n)) / (2.0 * n.length_squared());
    (center, (a - center).length(), n.normalize())
}

tests! {
    fn projection_from_minus_one_is_the_closed_form_v_over_one_plus_w() {
        let mut rng = Rng::new(3);
        for _ in 0..1000 {
            let q = away_from(&mut rng, MINUS_ONE);
            let x = project(q, MINUS_ONE).unwrap();
            let want = DVec3::new(q.x, q.y, q.z) / (1.0 + q.w);
            assert!((x - want).length() < 1e-12 * (1.0 + want.length()), "{x} vs {want}");
        }
        // The slide's units: 1 at the origin, i, j, k on the unit sphere's axes.
        assert_eq!(project(DQuat::IDENTITY, MINUS_ONE).unwrap(), DVec3::ZERO);
        assert!((project(DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), MINUS_ONE).unwrap() - DVec3::X).length() < 1e-15);
        assert!((project(DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0), MINUS_ONE).unwrap() - DVec3::Z).length() < 1e-15);
    }

    fn projection_and_its_inverse_round_trip_to_1e_12_away_from_any_pole() {
        let mut rng = Rng::new(5);
        for _ in 0..200 {
            let pole = rng.unit_quat();
            for _ in 0..20 {
                let q = away_from(&mut rng, pole);
                let back = unproject(project(q, pole).unwrap(), pole);
                assert!((back - q).length() < 1e-12, "{q} → {back} (pole {pole})");
            }
            // The pole's antipode lands at the origin, and the origin comes back to it.
            assert!(project(-pole, pole).unwrap().length() < 1e-12);
            assert!((unproject(DVec3::ZERO, pole) + pole).length() < 1e-15);
        }
    }

    fn projection_at_the_pole_has_no_image_and_beside_it_one_far_away() {
        assert_eq!(project(MINUS_ONE, MINUS_ONE), None);
        let near = DQuat::from_xyzw(5e-7, 0.0, 0.0, -1.0).normalize();
        assert_eq!(project(near, MINUS_ONE), None, "within POLE_DISTANCE = {POLE_DISTANCE}");
        let beside = DQuat::from_xyzw(1e-5, 0.0, 0.0, -1.0).normalize();
        // x / (1 + w) with 1 + w ≈ x²/2: about 2/x = 2e5, computed without losing w's digits.
        let x = project(beside, MINUS_ONE).unwrap();
        assert!((x.x - 2e5).abs() < 1e-4 * 2e5, "{x}");
        assert_eq!(project(DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0), MINUS_ONE), None);
        // And back: a point beyond 1e100 (or not finite) is the pole itself.
        assert_eq!(unproject(DVec3::splat(1e200), MINUS_ONE), MINUS_ONE);
        assert_eq!(unproject(DVec3::new(f64::INFINITY, 0.0, 0.0), DQuat::IDENTITY), DQuat::IDENTITY);
    }

    fn slerp_points_lie_on_the_image_of_their_great_circle() {
        let mut rng = Rng::new(11);
        for _ in 0..300 {
            let pole = rng.unit_quat();
            let (a, b) = (away_from(&mut rng, pole), away_from(&mut rng, pole));
            let circle_points: Vec<DVec3> = great_circle(a, b, 64).unwrap().into_iter().filter_map(|q| project(q, pole)).collect();
            let (p0, p1, p2) = (project(a, pole).unwrap(), project(slerp(a, b, 0.5), pole).unwrap(), project(b, pole).unwrap());
            let (center, radius, normal) = circle(p0, p1, p2);
            // A circle of radius beyond 1e4 is a line within round-off here: skip the rare near-pole ones.
            if radius > 1e4 {
                continue;
            }
            for t in [0.1, 0.25, 1.0 / 3.0, 0.7, 0.9] {
                let p = project(slerp(a, b, t), pole).unwrap();
                assert!(((p - center).length() - radius).abs() < 1e-9 * (1.0 + radius), "slerp({t}) off the circle");
                assert!((p - center).dot(normal).abs() < 1e-9 * (1.0 + radius), "slerp({t}) off the circle's plane");
            }
            for p in circle_points.iter().filter(|p| p.length() < 1e6) {
                assert!(((*p - center).length() - radius).abs() < 1e-7 * (1.0 + radius + p.length()));
            }
        }
    }

    fn great_circle_through_the_pole_becomes_a_line() {
        // From −1, the circle through 1 and i (slide 18's) is the x axis.
        let points = great_circle(DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 32).unwrap();
        for p in points.iter().filter_map(|&q| project(q, MINUS_ONE)) {
            assert!(p.y.abs() < 1e-15 && p.z.abs() < 1e-15, "{p}");
        }
        // And slide 18's α = 1/3 point, slerp(1, i, 1/3) = cos 30° + i sin 30°, at tan 15° on it.
        let third = project(slerp(DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 1.0 / 3.0), MINUS_ONE).unwrap();
        close(third.x, (15f64).to_radians().tan(), 1e-15);
    }

    fn great_circle_of_a_quaternion_and_its_antipode_is_not_one_circle() {
        let q = DQuat::from_xyzw(0.1, 0.2, 0.3, 0.9).normalize();
        assert_eq!(great_circle(q, -q, 8), None);
        assert_eq!(great_circle(q, q, 8), None);
    }

    fn slices_from_minus_one_are_the_unit_sphere_and_planes_through_the_origin() {
        // i, j, k (n = 1) on the unit sphere; 1, i, j (n = k) on the plane z = 0.
        match slice(DQuat::IDENTITY, MINUS_ONE).unwrap() {
            Projected::Sphere { center, radius } => {
                assert!(center.length() < 1e-15);
                close(radius, 1.0, 1e-15);
            }
            other => panic!("{other:?}"),
        }
        match slice(DQuat::from_xyzw(0.0, 0.0, 1.0, 0.0), MINUS_ONE).unwrap() {
            Projected::Plane { normal } => assert!((normal.abs() - DVec3::Z).length() < 1e-15, "{normal}"),
            other => panic!("{other:?}"),
        }
    }

    fn slices_from_any_pole_are_the_sphere_the_formula_names() {
        let mut rng = Rng::new(17);
        for _ in 0..200 {
            let (pole, n) = (rng.unit_quat(), rng.unit_quat());
            let image = slice(n, pole).unwrap();
            // Points of the 2-sphere orthogonal to n: a random quaternion with its n part taken out.
            for _ in 0..20 {
                let r = rng.unit_quat();
                let q = (r - n * anim_core::quat::dot(r, n)).normalize();
                let Some(p) = project(q, pole) else { continue };
                if p.length() > 1e6 {
                    continue;
                }
                match image {
                    Projected::Sphere { center, radius } => {
                        assert!(((p - center).length() - radius).abs() < 1e-8 * (1.0 + radius + p.length()), "{p} off {center}, {radius}");
                    }
                    Projected::Plane { normal } => assert!(p.dot(normal).abs() < 1e-8 * (1.0 + p.length())),
                }
            }
        }
    }

    fn central_projection_on_the_sphere_is_the_stereographic_one() {
        let mut rng = Rng::new(11);
        for _ in 0..200 {
            let pole = rng.unit_quat();
            for _ in 0..10 {
                let q = away_from(&mut rng, pole);
                let (a, b) = (project_point(q.into(), pole).unwrap(), project(q, pole).unwrap());
                assert!((a - b).length() < 1e-12 * (1.0 + b.length()), "{a} vs {b}");
            }
        }
        // Not normalised: from −1, (w, v) ↦ v / (1 + w) for any point, the origin of ℝ⁴ to the origin.
        let x = DVec4::new(0.2, -0.4, 0.6, 0.5);
        assert!((project_point(x, MINUS_ONE).unwrap() - DVec3::new(0.2, -0.4, 0.6) / 1.5).length() < 1e-15);
        assert_eq!(project_point(DVec4::ZERO, MINUS_ONE).unwrap(), DVec3::ZERO);
    }

    fn lerp_chord_becomes_a_straight_segment_and_nlerp_stays_on_the_circle() {
        let mut rng = Rng::new(13);
        for _ in 0..200 {
            let pole = rng.unit_quat();
            let (a, b) = (away_from(&mut rng, pole), away_from(&mut rng, pole));
            // The chord's ends must see the pole from one side: a chord through the pole's far half-space
            // would cross the 3-space at infinity.
            if (a + b).dot(pole) > 0.0 || a.dot(b) < -0.9 {
                continue;
            }
            let (pa, pb) = (project(a, pole).unwrap(), project(b, pole).unwrap());
            let dir = (pb - pa).normalize();
            let (p0, p1, p2) = (pa, project(slerp(a, b, 0.5), pole).unwrap(), pb);
            let (center, radius, _) = circle(p0, p1, p2);
            for k in 1..10 {
                let t = f64::from(k) / 10.0;
                let p = project_point(lerp(a, b, t).into(), pole).unwrap();
                let off = (p - pa) - dir * (p - pa).dot(dir);
                assert!(off.length() < 1e-9 * (1.0 + pa.length() + pb.length()), "lerp({t}) off the chord's line");
                let n = project(nlerp(a, b, t), pole).unwrap();
                assert!(((n - center).length() - radius).abs() < 1e-9 * (1.0 + radius), "nlerp({t}) off the circle");
            }
        }
        // Slide 18's chord from 1 to i, from −1: lerp(1/3) = (2/3, 1/3) lands at (1/3)/(5/3) = 1/5 on the x axis,
        // and nlerp(1/3) = (2, 1)/√5 at 1/(√5 + 2) = √5 − 2.
        let (one, i) = (DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0));
        let l = project_point(lerp(one, i, 1.0 / 3.0).into(), MINUS_ONE).unwrap();
        assert!((l - DVec3::new(0.2, 0.0, 0.0)).length() < 1e-15, "{l}");
        let n = project(nlerp(one, i, 1.0 / 3.0), MINUS_ONE).unwrap();
        assert!((n.x - (5f64.sqrt() - 2.0)).abs() < 1e-15 && n.y == 0.0 && n.z == 0.0, "{n}");
    }

    fn central_projection_has_no_image_at_the_pole_or_past_it() {
        assert!(project_point(DVec4::new(0.0, 0.0, 0.0, -1.0), MINUS_ONE).is_none());
        assert!(project_point(DVec4::new(0.3, 0.0, 0.0, -1.5), MINUS_ONE).is_none());
        assert!(project_point(DVec4::new(f64::NAN, 0.0, 0.0, 0.0), MINUS_ONE).is_none());
        assert!(project_point(DVec4::ZERO, DQuat::from_xyzw(0.0, 0.0, 0.0, 0.0)).is_none());
        // Far out: finite where the image is (a huge point seen from −1 is at v / (1 + w)), none past the doubles.
        let far = project_point(DVec4::new(-1e308, 0.0, 0.0, 0.0), MINUS_ONE).unwrap();
        assert_eq!(far, DVec3::new(-1e308, 0.0, 0.0));
        assert!(project_point(DVec4::new(-1e308, 0.0, 0.0, -1.0 + 1e-11), MINUS_ONE).is_none());
        // The full-count fuzz's case: [w, x, y, z] = [−9.35e-128, −1e308, −1.07e-244, 6.95e-231] from the pole
        // [0, −5.59e-128, 7.06e-294, 1] (about −k… turned): no NaN.
        let huge = DVec4::new(-1e308, -1.07e-244, 6.95e-231, -9.35e-128);
        let tilted = DQuat::from_xyzw(-5.59e-128, 7.06e-294, 1.0, 0.0);
        assert!(project_point(huge, tilted).is_none_or(|v| v.is_finite()));
    }

    fn segments_of_a_great_circle_through_the_pole_are_its_line_cut_at_the_radius() {
        // The circle of 1 and i passes through −1: its image is the x axis, cut at ±3.
        let circle = great_circle(DQuat::IDENTITY, DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), 720).unwrap();
        let path: Vec<DVec4> = circle.iter().chain(circle.first()).map(|&q| q.into()).collect();
        let segments = project_segments(&path, MINUS_ONE, 3.0);
        // Kept: the samples within 2·atan 3 of 1 (tan(θ/2) ≤ 3 there), joined in one run.
        let kept = 720.0 * 4.0 * 3f64.atan() / core::f64::consts::TAU;
        assert!((segments.len() as f64 - (kept - 1.0)).abs() < 2.0, "{} segments, {kept} points", segments.len());
        let far = segments.iter().flatten().map(|p| p.x.abs()).fold(0.0, f64::max);
        assert!(far <= 3.0 && far > 2.9, "reaches {far}");
        for p in segments.iter().flatten() {
            assert!(p.y.abs() < 1e-15 && p.z.abs() < 1e-15, "{p} off the x axis");
        }
        // Far from the pole every sample is kept: the circle of i and j (the unit circle of the xy plane).
        let circle = great_circle(DQuat::from_xyzw(1.0, 0.0, 0.0, 0.0), DQuat::from_xyzw(0.0, 1.0, 0.0, 0.0), 90).unwrap();
        let path: Vec<DVec4> = circle.iter().chain(circle.first()).map(|&q| q.into()).collect();
        let segments = project_segments(&path, MINUS_ONE, 3.0);
        assert_eq!(segments.len(), 90);
        assert!(segments.iter().flatten().all(|p| (p.length() - 1.0).abs() < 1e-15));
    }
}
