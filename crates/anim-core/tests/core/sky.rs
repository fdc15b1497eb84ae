//! The sky (the outline's "inne: oświetlenie, chmury"): Perlin's noise against his reference
//! implementation's published value and a plain-Python transcription of it (tests/vectors), the
//! properties that define gradient noise, the clouds' advection by the wind, their shadow, and the day's
//! light meeting its keys on each of slides 4–5's curves.

use crate::common::*;
use anim_core::sky::clouds::{MAX_TIME, SHADOW_DARKNESS, SOFTNESS};
use anim_core::sky::light::{SUN_DISTANCE, direction, srgb_to_linear};
use anim_core::sky::{CloudParams, Clouds, DayLight, Noise, Octaves, SkyScene, lighting};
use anim_core::track::PositionInterp;
use anim_core::{AnimError, DVec3};
use glam::DVec2;
use serde_json::Value;

fn vectors() -> Value {
    serde_json::from_str(include_str!("../../../../tests/vectors/vectors.json")).expect("vectors.json parses")
}

fn point(v: &Value) -> DVec3 {
    let a: Vec<f64> = v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
    DVec3::new(a[0], a[1], a[2])
}

const INTERPS: [PositionInterp; 4] =
    [PositionInterp::Linear, PositionInterp::CatmullRom, PositionInterp::EaseInOut, PositionInterp::Hermite];

/// Points spread over many cells, negative ones included.
fn spread(n: usize) -> impl Iterator<Item = DVec3> {
    (0..n).map(|i| {
        let f = i as f64;
        DVec3::new((f * 0.618_034).fract() * 600.0 - 300.0, (f * 0.414_214).fract() * 80.0 - 40.0, f * 0.013 - 7.0)
    })
}

tests! {
    /// ImprovedNoise.java's `noise(3.14, 42, 7)` is 0.136919958784 (the value its users quote to check a
    /// port): an independent check of the table, the hash and the gradients at once.
    #[allow(clippy::approx_constant)] // 3.14 is the reference point, not π
    fn perlin_noise_is_the_reference_implementations_at_its_quoted_point() {
        close(Noise::reference().sample(DVec3::new(3.14, 42.0, 7.0)), 0.136_919_958_784_000_12, 1e-15);
    }

    fn perlin_noise_and_fbm_match_the_python_transcription() {
        let v = vectors();
        let noise = Noise::reference();
        for s in v["perlin"]["samples"].as_array().unwrap() {
            close(noise.sample(point(&s["p"])), s["noise"].as_f64().unwrap(), 1e-13);
        }
        for s in v["perlin"]["fbm"].as_array().unwrap() {
            let octaves = Octaves {
                count: s["octaves"].as_u64().unwrap() as usize,
                lacunarity: s["lacunarity"].as_f64().unwrap(),
                gain: s["gain"].as_f64().unwrap(),
            };
            // The finest octave is sampled at |p|·lacunarity^(count−1), up to 10⁷ here: a rounding of the
            // coordinate there (one ulp, 2⁻⁵² of it) moves the noise by about that much (its slope is a few).
            let finest = point(&s["p"]).length() * octaves.lacunarity.powi(octaves.count as i32 - 1);
            close(noise.fbm(point(&s["p"]), octaves), s["fbm"].as_f64().unwrap(), 1e-13 + 8.0 * finest * f64::EPSILON);
        }
    }

    fn seed_zero_is_perlins_noise_and_each_seed_its_own() {
        assert_eq!(Noise::seeded(0), Noise::reference());
        assert_eq!(Noise::seeded(7), Noise::seeded(7));
        assert_ne!(Noise::seeded(7), Noise::seeded(8));
        let p = DVec3::new(1.3, 2.7, 0.4);
        assert_ne!(Noise::seeded(7).sample(p), Noise::seeded(8).sample(p));
    }

    fn noise_is_zero_at_every_lattice_point() {
        for seed in [0, 1, 99] {
            let noise = Noise::seeded(seed);
            for x in -3..4 {
                for y in -3..4 {
                    for z in [-300, -1, 0, 1, 255, 256, 1000] {
                        assert_eq!(noise.sample(DVec3::new(x as f64, y as f64, z as f64)), 0.0);
                    }
                }
            }
        }
    }

    /// At a lattice point the fade's zero derivatives leave only that corner's gradient: one of the twelve
    /// edge directions (±1, ±1, 0), … — two components ±1, one 0 — found by central differences.
    fn noise_gradient_at_a_lattice_point_is_a_cube_edge_direction() {
        let noise = Noise::seeded(3);
        let h = 1e-5;
        let mut seen = std::collections::HashSet::new();
        for x in -4..4 {
            for z in -4..4 {
                let p = DVec3::new(x as f64, 2.0, z as f64);
                let d = |e: DVec3| (noise.sample(p + e * h) - noise.sample(p - e * h)) / (2.0 * h);
                let g = DVec3::new(d(DVec3::X), d(DVec3::Y), d(DVec3::Z));
                let rounded = g.round();
                assert!((g - rounded).length() < 1e-6, "gradient {g} at {p} is not a lattice vector");
                assert_eq!(rounded.abs().element_sum(), 2.0, "gradient {g} at {p} is not a cube edge");
                seen.insert([rounded.x as i32, rounded.y as i32, rounded.z as i32]);
            }
        }
        assert!(seen.len() >= 8, "64 corners use only {} of the twelve directions", seen.len());
    }

    fn noise_is_periodic_with_period_256_along_each_axis() {
        let noise = Noise::seeded(5);
        for p in spread(500) {
            let n = noise.sample(p);
            for e in [DVec3::X, DVec3::Y, DVec3::Z] {
                close(noise.sample(p + e * 256.0), n, 1e-9);
            }
        }
    }

    fn noise_stays_within_minus_one_and_one_and_averages_zero() {
        let noise = Noise::seeded(11);
        let (mut lo, mut hi, mut sum) = (0.0_f64, 0.0_f64, 0.0);
        let n = 100_000;
        for p in spread(n) {
            let v = noise.sample(p * 0.37);
            lo = lo.min(v);
            hi = hi.max(v);
            sum += v;
        }
        assert!(lo >= -1.0 && hi <= 1.0, "range [{lo}, {hi}]");
        assert!(lo < -0.6 && hi > 0.6, "range [{lo}, {hi}] is too narrow for gradient noise");
        assert!((sum / n as f64).abs() < 0.01, "mean {}", sum / n as f64);
    }

    fn one_octave_of_fbm_is_the_noise_itself() {
        let noise = Noise::seeded(2);
        let one = Octaves { count: 1, ..Octaves::default() };
        for p in spread(200) {
            assert_eq!(noise.fbm(p, one), noise.sample(p));
        }
    }

    fn fbm_is_the_normalised_sum_of_its_shifted_octaves() {
        let noise = Noise::seeded(4);
        let o = Octaves { count: 3, lacunarity: 2.5, gain: 0.4 };
        let s = anim_core::sky::noise::OCTAVE_SHIFT;
        for p in spread(100) {
            let by_hand = noise.sample(p) + 0.4 * noise.sample(p * 2.5 + s) + 0.16 * noise.sample(p * 6.25 + s * 2.0);
            close(noise.fbm(p, o), by_hand / 1.56, 1e-12);
        }
    }

    fn octaves_outside_their_ranges_are_refused_by_name() {
        let bad = [
            (Octaves { count: 0, ..Octaves::default() }, "octaves"),
            (Octaves { count: 11, ..Octaves::default() }, "octaves"),
            (Octaves { lacunarity: 0.5, ..Octaves::default() }, "lacunarity"),
            (Octaves { gain: f64::NAN, ..Octaves::default() }, "gain"),
        ];
        for (o, name) in bad {
            assert!(matches!(o.check(), Err(AnimError::OutOfRange { name: n, .. }) if n == name), "{o:?}");
        }
        assert!(Octaves::default().check().is_ok());
    }

    /// With no evolution the clouds only drift: the field solves ∂f/∂t + w·∇f = 0 (central differences),
    /// and after t seconds the pattern is where the wind carried it. With evolution it does not.
    fn clouds_drift_with_the_wind_solving_the_advection_equation() {
        let params = CloudParams { wind: DVec2::new(0.7, -0.3), evolution: 0.0, ..CloudParams::default() };
        let clouds = Clouds::new(params).unwrap();
        let h = 1e-4;
        let residual = |c: &Clouds, x: f64, z: f64, t: f64| {
            let dt = (c.field(x, z, t + h) - c.field(x, z, t - h)) / (2.0 * h);
            let dx = (c.field(x + h, z, t) - c.field(x - h, z, t)) / (2.0 * h);
            let dz = (c.field(x, z + h, t) - c.field(x, z - h, t)) / (2.0 * h);
            dt + 0.7 * dx - 0.3 * dz
        };
        for (x, z, t) in [(0.3, 0.1, 0.0), (-2.0, 4.5, 3.0), (5.5, -1.2, 40.0)] {
            assert!(residual(&clouds, x, z, t).abs() < 1e-6, "residual {}", residual(&clouds, x, z, t));
            close(clouds.field(x + 0.7 * t, z - 0.3 * t, t), clouds.field(x, z, 0.0), 1e-12);
        }
        let evolving = Clouds::new(CloudParams { evolution: 0.2, ..params }).unwrap();
        let worst = [(0.3, 0.1), (-2.0, 4.5), (5.5, -1.2), (1.1, 1.7)]
            .iter()
            .map(|&(x, z)| residual(&evolving, x, z, 2.0).abs())
            .fold(0.0, f64::max);
        assert!(worst > 1e-3, "an evolving field should not be a pure drift (residual {worst})");
    }

    /// Row k of the profile is the field with k octaves; the last row is the layer's own field.
    fn the_octave_profile_adds_one_octave_a_row() {
        let clouds = Clouds::new(CloudParams::default()).unwrap();
        let count = clouds.params().octaves.count;
        let rows = clouds.octave_profile(-6.0, 6.0, 0.5, 3.0, 13);
        assert_eq!(rows.len(), count * 13);
        for i in 0..13 {
            let x = -6.0 + i as f64;
            assert_eq!(rows[(count - 1) * 13 + i], clouds.field(x, 0.5, 3.0));
            let one = Clouds::new(CloudParams { octaves: Octaves { count: 1, ..Octaves::default() }, ..CloudParams::default() }).unwrap();
            assert_eq!(rows[i], one.field(x, 0.5, 3.0));
        }
        assert_ne!(rows[..13], rows[13..26]);
    }

    fn cloud_density_is_zero_below_the_threshold_and_one_a_softness_above() {
        let clouds = Clouds::new(CloudParams::default()).unwrap();
        let threshold = clouds.params().threshold;
        let (mut zeros, mut ones) = (0, 0);
        for i in 0..2000 {
            let (x, z) = ((i % 50) as f64 * 0.37, (i / 50) as f64 * 0.41);
            let (f, d) = (clouds.field(x, z, 1.0), clouds.density(x, z, 1.0));
            close(d, ((f - threshold) / SOFTNESS).clamp(0.0, 1.0), 0.0);
            zeros += usize::from(d == 0.0);
            ones += usize::from(d == 1.0);
        }
        assert!(zeros > 0 && zeros < 2000, "{zeros} clear points of 2000");
        assert!(ones > 0, "no full cloud among 2000 points");
    }

    /// The ground under the sun sees the layer where the ray towards the sun meets it; with the sun down or
    /// the point above the layer there is no shadow.
    fn a_cloud_shadow_falls_along_the_light() {
        let clouds = Clouds::new(CloudParams::default()).unwrap();
        let h = clouds.params().height;
        let towards = direction(0.4, 0.6);
        for (x, z) in [(0.0, 0.0), (1.5, -2.0), (-3.0, 2.2)] {
            let ground = DVec3::new(x, 0.0, z);
            let hit = ground + towards * (h / towards.y);
            close(clouds.transmittance(ground, towards, 5.0), 1.0 - SHADOW_DARKNESS * clouds.density(hit.x, hit.z, 5.0), 1e-15);
            close(clouds.transmittance(ground, DVec3::Y, 5.0), 1.0 - SHADOW_DARKNESS * clouds.density(x, z, 5.0), 1e-15);
            assert_eq!(clouds.transmittance(ground, direction(0.4, -0.1), 5.0), 1.0);
            assert_eq!(clouds.transmittance(DVec3::new(x, h + 1.0, z), towards, 5.0), 1.0);
        }
    }

    fn cloud_parameters_out_of_range_are_refused_and_the_old_kept() {
        let mut clouds = Clouds::new(CloudParams::default()).unwrap();
        let bad = [
            (CloudParams { scale: 0.0, ..CloudParams::default() }, "scale"),
            (CloudParams { threshold: 1.5, ..CloudParams::default() }, "threshold"),
            (CloudParams { wind: DVec2::new(f64::INFINITY, 0.0), ..CloudParams::default() }, "wind"),
            (CloudParams { evolution: f64::NAN, ..CloudParams::default() }, "evolution"),
            (CloudParams { octaves: Octaves { count: 0, ..Octaves::default() }, ..CloudParams::default() }, "octaves"),
        ];
        for (p, name) in bad {
            assert!(matches!(clouds.set_params(p), Err(AnimError::OutOfRange { name: n, .. }) if n == name));
            assert_eq!(clouds.params(), CloudParams::default());
        }
        // Times beyond the bound are held at it rather than losing the noise's fractional digits.
        assert_eq!(clouds.field(0.5, 0.5, 1e9), clouds.field(0.5, 0.5, MAX_TIME));
    }

    fn srgb_to_linear_is_the_standards_transfer_function() {
        assert_eq!(srgb_to_linear([0, 0, 255]), DVec3::new(0.0, 0.0, 1.0));
        // 128/255 = 0.50196 → ((0.50196 + 0.055)/1.055)^2.4 = 0.21586; 10/255 is on the linear part.
        close(srgb_to_linear([128, 0, 0]).x, 0.215_860_500_113_899_26, 1e-12);
        close(srgb_to_linear([10, 0, 0]).x, 10.0 / 255.0 / 12.92, 1e-15);
    }

    fn linear_to_srgb_undoes_srgb_to_linear_for_every_8_bit_value() {
        use anim_core::sky::light::linear_to_srgb;
        for c in 0..=255u8 {
            let back = linear_to_srgb(srgb_to_linear([c, 0, 255]));
            close(back.x * 255.0, f64::from(c), 1e-9);
            close(back.z, 1.0, 1e-12);
        }
        // Out of range is kept to [0, 1] first (1.055 − 0.055 is 1 less an ulp in binary).
        close((linear_to_srgb(DVec3::new(-1.0, 2.0, 0.0)) - DVec3::new(0.0, 1.0, 0.0)).length(), 0.0, 1e-15);
    }

    fn the_wind_blows_towards_its_direction() {
        use anim_core::sky::clouds::wind_towards;
        let w = wind_towards(2.0, std::f64::consts::FRAC_PI_2);
        close(w.x, 0.0, 1e-15);
        close(w.y, 2.0, 1e-15);
        close(wind_towards(0.5, 0.0).x, 0.5, 0.0);
    }

    fn the_elevation_is_the_keys_on_every_key() {
        let day = DayLight::summer_day(PositionInterp::CatmullRom);
        for k in day.keys() {
            close(day.at(k.hour).elevation(), k.elevation, 1e-12);
        }
    }

    /// Every curve passes through every key: the sun where the key puts it, with the key's colour,
    /// intensity and sky.
    fn the_days_light_meets_every_key_on_every_curve() {
        for interp in INTERPS {
            let day = DayLight::summer_day(interp);
            for k in day.keys() {
                let l = day.at(k.hour);
                close((l.position - direction(k.azimuth, k.elevation) * SUN_DISTANCE).length(), 0.0, 1e-12);
                close((l.color - k.color).length(), 0.0, 1e-12);
                close(l.intensity, k.intensity, 1e-12);
                close((l.sky - k.sky).length(), 0.0, 1e-12);
            }
            let (a, b) = (day.at(0.0), day.at(24.0));
            // −90° and 270° are one azimuth up to the rounding of their sines and cosines.
            close((a.position - b.position).length(), 0.0, 1e-14);
            assert_eq!((a.color, a.intensity, a.sky), (b.color, b.intensity, b.sky), "{interp:?}: midnight is one light");
        }
    }

    /// Linearly, halfway between two keys the colour is the mean of their linear colours (light mixes
    /// linearly); the sun moves on the chord, closer to the centre than its keys.
    fn linear_light_halfway_is_the_mean_of_the_keys() {
        let day = DayLight::summer_day(PositionInterp::Linear);
        let (a, b) = (day.keys()[3], day.keys()[4]);
        let mid = day.at((a.hour + b.hour) / 2.0);
        close((mid.color - (a.color + b.color) / 2.0).length(), 0.0, 1e-12);
        close(mid.intensity, (a.intensity + b.intensity) / 2.0, 1e-12);
        assert!(mid.position.length() < SUN_DISTANCE - 0.1, "the chord's middle is inside the circle");
    }

    /// Catmull–Rom's tangent at the last dark key before dawn points up, so the segment before it dips
    /// below zero: the light keeps 0, and says what the track gave. Linear and ease in/out never leave the
    /// range of their keys.
    fn catmull_rom_overshoots_below_a_dark_key_and_the_light_is_kept_at_zero() {
        let hours = (0..=2400).map(|i| f64::from(i) / 100.0);
        let catmull = DayLight::summer_day(PositionInterp::CatmullRom);
        let lowest = hours.clone().map(|h| catmull.at(h).raw_intensity).fold(f64::INFINITY, f64::min);
        assert!(lowest < -0.01, "lowest {lowest}");
        assert!(hours.clone().all(|h| catmull.at(h).intensity >= 0.0));
        for interp in [PositionInterp::Linear, PositionInterp::EaseInOut] {
            let day = DayLight::summer_day(interp);
            for h in hours.clone() {
                let r = day.at(h).raw_intensity;
                assert!((0.0..=1.0).contains(&r), "{interp:?} at {h}: {r}");
            }
        }
    }

    /// Ease in/out stops at every key (zero tangents): the sun moves O(ε²) in ε around a key, linearly
    /// O(ε).
    fn ease_in_out_stops_the_sun_at_every_key() {
        let eps = 1e-3;
        let ease = DayLight::summer_day(PositionInterp::EaseInOut);
        let linear = DayLight::summer_day(PositionInterp::Linear);
        for k in &ease.keys()[1..ease.keys().len() - 1] {
            let moved = |d: &DayLight| (d.at(k.hour + eps).position - d.at(k.hour).position).length();
            assert!(moved(&ease) < 1e-4, "{}: {}", k.hour, moved(&ease));
            assert!(moved(&linear) > 1e-3, "{}: {}", k.hour, moved(&linear));
        }
    }

    /// One frame: the sun first, one sprite per cloudy grid point, two triangles a ground cell; a clear
    /// sky lets all the light through, an overcast one holds back most of it.
    fn a_sky_frame_has_the_sun_the_clouds_and_the_ground() {
        let day = DayLight::summer_day(PositionInterp::CatmullRom);
        let mut scene = SkyScene::new(day, Clouds::new(CloudParams::default()).unwrap(), 6.0, 20).unwrap();
        let f = scene.frame(13.0, 2.0);
        let particles = scene.particles();
        assert_eq!(&particles[..3], f.light.position.as_vec3().to_array().as_slice());
        let sprites = particles.len() / 8 - 1;
        close(f.cover, sprites as f64 / 441.0, 1e-15);
        assert!(f.cover > 0.05 && f.cover < 0.95, "cover {}", f.cover);
        assert_eq!(scene.surface().len(), 20 * 20 * 6 * 9);
        assert!(f.sunshine < 1.0 && f.sunshine > 0.4, "sunshine {}", f.sunshine);
        let rec = lighting(&f.light);
        assert_eq!(rec.key, (f.light.color * f.light.intensity).as_vec3().to_array());
        for (threshold, clear) in [(1.0, true), (-1.0, false)] {
            scene.clouds.set_params(CloudParams { threshold, ..CloudParams::default() }).unwrap();
            let f = scene.frame(13.0, 2.0);
            if clear {
                assert_eq!((f.cover, f.sunshine, scene.particles().len()), (0.0, 1.0, 8));
            } else {
                assert!(f.cover > 0.99 && f.sunshine < 0.5, "overcast: cover {} sunshine {}", f.cover, f.sunshine);
            }
        }
    }

    fn a_sky_scene_outside_its_ranges_is_refused() {
        let make = |extent: f64, grid: usize| {
            SkyScene::new(DayLight::summer_day(PositionInterp::Linear), Clouds::new(CloudParams::default()).unwrap(), extent, grid)
        };
        assert!(matches!(make(0.1, 20), Err(AnimError::OutOfRange { name: "extent", .. })));
        assert!(matches!(make(6.0, 1), Err(AnimError::OutOfRange { name: "grid", .. })));
        assert!(matches!(make(6.0, 201), Err(AnimError::OutOfRange { name: "grid", .. })));
    }
}
