//! The camera filters of slides 6–7 and keyframe tracks.

use crate::common::*;
use anim_core::follow::{self, Filter};
use anim_core::track::{
    OrientationInterp, OrientationKey, OrientationTrack, PositionInterp, PositionKey, PositionTrack,
};
use anim_core::{DQuat, DVec3, euler, quat};

tests! {
    fn follow_simple_filter_is_the_slide_formula() {
        let (c, t) = (DVec3::new(0.0, 0.0, 0.0), DVec3::new(10.0, -4.0, 2.0));
        assert_eq!(follow::step(c, t, 0.25), DVec3::new(2.5, -1.0, 0.5));
        assert_eq!(follow::step_predictive(DVec3::new(-1.0, 0.0, 0.0), c, t, 0.5), DVec3::new(5.5, -2.0, 1.0));
    }

    /// Behind a target at constant velocity v, the simple filter lags by v(1 − α)/α; the predictive one by 0.
    fn follow_constant_velocity_lag() {
        let (v, alpha) = (0.3, 0.2);
        let targets: Vec<f64> = (1..=400).map(|i| v * i as f64).collect();
        let simple = follow::simulate(0.0, &targets, alpha, Filter::Simple).unwrap();
        let predictive = follow::simulate(0.0, &targets, alpha, Filter::Predictive).unwrap();
        assert_eq!(simple.len(), 401);
        close(targets[399] - simple[400], v * (1.0 - alpha) / alpha, 1e-9);
        close(targets[399] - predictive[400], 0.0, 1e-9);
    }

    /// The predictive filter overshoots a target that stops; the simple one never does.
    fn follow_stop_and_go_overshoot() {
        let targets: Vec<f64> = (1..=300).map(|i| (i as f64).min(50.0)).collect();
        let simple = follow::simulate(0.0, &targets, 0.3, Filter::Simple).unwrap();
        let predictive = follow::simulate(0.0, &targets, 0.3, Filter::Predictive).unwrap();
        assert!(simple.iter().all(|&c| c <= 50.0));
        assert!(predictive.iter().any(|&c| c > 50.5));
        close(*predictive.last().unwrap(), 50.0, 1e-6);
        assert!(follow::simulate(0.0, &targets, 1.0, Filter::Simple).is_err());
        assert!(follow::simulate(0.0, &targets, 0.0, Filter::Simple).is_err());
    }

    /// α from a time constant: n steps of dt close the same gap as one step of n·dt.
    fn follow_frame_rate_independent_alpha() {
        let tau = 0.4;
        let a60 = follow::alpha_from_time_constant(tau, 1.0 / 60.0).unwrap();
        let a30 = follow::alpha_from_time_constant(tau, 1.0 / 30.0).unwrap();
        let (mut c60, mut c30) = (0.0, 0.0);
        for _ in 0..60 { c60 = follow::step(c60, 1.0, a60); }
        for _ in 0..30 { c30 = follow::step(c30, 1.0, a30); }
        close(c60, c30, 1e-12);
        close(c60, 1.0 - (-1.0f64 / tau).exp(), 1e-12);
        assert!(follow::alpha_from_time_constant(0.0, 0.1).is_err());
        assert!(follow::alpha_from_time_constant(0.1, f64::NAN).is_err());
    }

    fn position_track_passes_through_keys_and_clamps() {
        let keys: Vec<PositionKey> = [(0.0, [0.0, 0.0, 0.0]), (1.0, [1.0, 2.0, 0.0]), (3.0, [4.0, 0.0, 1.0]), (4.0, [4.0, 4.0, 4.0])]
            .iter()
            .map(|(t, p)| PositionKey { time: *t, value: DVec3::from_array(*p), tangent: DVec3::new(1.0, 0.0, 0.0) })
            .collect();
        for interp in [PositionInterp::Linear, PositionInterp::Hermite, PositionInterp::CatmullRom, PositionInterp::EaseInOut] {
            let track = PositionTrack::new(keys.clone(), interp).unwrap();
            for k in &keys {
                assert!((track.sample(k.time) - k.value).length() < 1e-14, "{interp:?} at {}", k.time);
            }
            assert_eq!(track.sample(-5.0), keys[0].value);
            assert_eq!(track.sample(50.0), keys[3].value);
        }
        // Catmull-Rom's velocity is continuous at an inner key; ease in/out stops there.
        let cr = PositionTrack::new(keys.clone(), PositionInterp::CatmullRom).unwrap();
        let e = 1e-6;
        let left = (cr.sample(1.0) - cr.sample(1.0 - e)) / e;
        let right = (cr.sample(1.0 + e) - cr.sample(1.0)) / e;
        assert!((left - right).length() < 1e-4, "{left:?} vs {right:?}");
        assert!((right - cr.key_velocity(1)).length() < 1e-4);
        let ease = PositionTrack::new(keys.clone(), PositionInterp::EaseInOut).unwrap();
        assert!(((ease.sample(1.0 + e) - ease.sample(1.0)) / e).length() < 1e-4);
        assert!(PositionTrack::new(vec![], PositionInterp::Linear).is_err());
        let mut bad = keys.clone();
        bad[2].time = 1.0;
        assert!(PositionTrack::new(bad, PositionInterp::Linear).is_err());
    }

    fn orientation_track_slerp_squad_euler() {
        let d = std::f64::consts::PI / 180.0;
        let keys = [
            OrientationKey { time: 0.0, rotation: DQuat::IDENTITY },
            OrientationKey { time: 1.0, rotation: -euler::ypr_to_quat(90.0 * d, 0.0, 0.0) },
            OrientationKey { time: 2.0, rotation: euler::ypr_to_quat(90.0 * d, -60.0 * d, 30.0 * d) },
            OrientationKey { time: 4.0, rotation: euler::ypr_to_quat(-45.0 * d, 10.0 * d, 0.0) },
        ];
        for interp in [OrientationInterp::Slerp, OrientationInterp::Squad, OrientationInterp::Euler] {
            let track = OrientationTrack::new(&keys, interp).unwrap();
            for k in &keys {
                same_rotation(track.sample(k.time), k.rotation, 1e-12);
            }
            for i in 0..=40 {
                close(track.sample(i as f64 / 10.0).length(), 1.0, 1e-12);
            }
        }
        // The key stored as −q is still reached the short way: 90° in the first second, not 270°.
        let slerp = OrientationTrack::new(&keys, OrientationInterp::Slerp).unwrap();
        close(quat::rotation_angle_between(slerp.sample(0.0), slerp.sample(0.5)), 45.0 * d, 1e-12);
        // Squad's angular velocity is continuous across the key at t = 2 (slerp's is not).
        let squad = OrientationTrack::new(&keys, OrientationInterp::Squad).unwrap();
        let e = 1e-5;
        let w = |tr: &OrientationTrack, t: f64| quat::rotation_angle_between(tr.sample(t), tr.sample(t + e)) / e;
        close(w(&squad, 2.0 - e), w(&squad, 2.0), 1e-3);
        assert!((w(&slerp, 2.0 - 2.0 * e) - w(&slerp, 2.0 + e)).abs() > 0.1);
    }
}
