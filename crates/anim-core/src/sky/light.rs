//! A light animated by keyframes: the sun of one day, its place on a keyframed path, its colour, its
//! intensity and the sky's colour each a track of the same keys, interpolated by the curves of slides 4–5
//! (linear, Catmull–Rom, ease in/out; [`crate::track`]). Colours are linear RGB: interpolating in linear
//! light is what mixing two lights does (sRGB values are not proportional to light).

use crate::AnimError;
use crate::track::{PositionInterp, PositionKey, PositionTrack};
use glam::DVec3;

/// The sun's distance from the scene's centre on its path (m): far enough to be behind the scene of a few
/// metres, near enough to be seen in it.
pub const SUN_DISTANCE: f64 = 9.0;
/// The ambient light there is without any sky (moonlight and stars), added to the sky's colour, so that the
/// night scene is dark but not black.
pub const NIGHT_AMBIENT: f64 = 0.04;

/// One key of the day: at `hour` the sun is at `azimuth`, `elevation` (radians; azimuth from the east,
/// +x, through the south, +z) with `color` (linear RGB) and `intensity`, under a sky of colour `sky`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightKey {
    /// Hours, 0 to 24.
    pub hour: f64,
    /// Radians from the east (+x) through the south (+z).
    pub azimuth: f64,
    /// Radians above the horizon (negative: below it).
    pub elevation: f64,
    /// The light's colour, linear RGB.
    pub color: DVec3,
    /// The light's strength, 0 (none) to 1.
    pub intensity: f64,
    /// The sky's colour, linear RGB (the background and the ambient light).
    pub sky: DVec3,
}

/// The light at one moment.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightState {
    /// Where the sun is on its path (m).
    pub position: DVec3,
    /// The unit direction towards it.
    pub direction: DVec3,
    /// Its colour, linear RGB, each channel at least 0.
    pub color: DVec3,
    /// Its intensity, at least 0.
    pub intensity: f64,
    /// The intensity the track gives before it is kept at 0 or more: below 0 where a Catmull–Rom segment
    /// overshoots past a dark key.
    pub raw_intensity: f64,
    /// The sky's colour, linear RGB, each channel at least 0.
    pub sky: DVec3,
}

impl LightState {
    /// The light's colour times its intensity: what lights a surface facing it.
    #[must_use]
    pub fn key(&self) -> DVec3 {
        self.color * self.intensity
    }

    /// The sun's elevation above the horizon (radians; negative below it).
    #[must_use]
    pub fn elevation(&self) -> f64 {
        self.direction.y.clamp(-1.0, 1.0).asin()
    }

    /// The ambient light: the sky's colour and [`NIGHT_AMBIENT`].
    #[must_use]
    pub fn ambient(&self) -> DVec3 {
        self.sky + DVec3::splat(NIGHT_AMBIENT)
    }
}

/// A day's light: four tracks of the same keys.
#[derive(Clone, Debug, PartialEq)]
pub struct DayLight {
    keys: Vec<LightKey>,
    position: PositionTrack,
    color: PositionTrack,
    intensity: PositionTrack,
    sky: PositionTrack,
}

/// The unit direction of `azimuth`, `elevation` (radians; azimuth from +x through +z, y up).
#[must_use]
pub fn direction(azimuth: f64, elevation: f64) -> DVec3 {
    let (se, ce) = elevation.sin_cos();
    let (sa, ca) = azimuth.sin_cos();
    DVec3::new(ce * ca, se, ce * sa)
}

/// A colour from 8-bit sRGB to linear RGB (the sRGB transfer function, IEC 61966-2-1).
#[must_use]
pub fn srgb_to_linear(rgb: [u8; 3]) -> DVec3 {
    let f = |c: u8| {
        let c = f64::from(c) / 255.0;
        if c <= 0.04045 { c / 12.92 } else { ((c + 0.055) / 1.055).powf(2.4) }
    };
    DVec3::new(f(rgb[0]), f(rgb[1]), f(rgb[2]))
}

/// A linear RGB colour in sRGB, each channel in [0, 1] (kept there first): the inverse of
/// [`srgb_to_linear`], for a page's CSS colours.
#[must_use]
pub fn linear_to_srgb(rgb: DVec3) -> DVec3 {
    let f = |c: f64| {
        let c = c.clamp(0.0, 1.0);
        if c <= 0.003_130_8 { 12.92 * c } else { 1.055 * c.powf(1.0 / 2.4) - 0.055 }
    };
    DVec3::new(f(rgb.x), f(rgb.y), f(rgb.z))
}

impl DayLight {
    /// The tracks of `keys` (hours strictly increasing), each interpolated by `interp`
    /// ([`PositionInterp::Hermite`] takes zero tangents: the same as ease in/out).
    ///
    /// # Errors
    /// [`AnimError::BadKeys`] for no keys or hours not finite and strictly increasing.
    pub fn new(keys: Vec<LightKey>, interp: PositionInterp) -> Result<Self, AnimError> {
        let track = |value: &dyn Fn(&LightKey) -> DVec3| {
            let keys = keys.iter().map(|k| PositionKey { time: k.hour, value: value(k), tangent: DVec3::ZERO });
            PositionTrack::new(keys.collect(), interp)
        };
        Ok(Self {
            position: track(&|k| direction(k.azimuth, k.elevation) * SUN_DISTANCE)?,
            color: track(&|k| k.color)?,
            intensity: track(&|k| DVec3::new(k.intensity, 0.0, 0.0))?,
            sky: track(&|k| k.sky)?,
            keys,
        })
    }

    /// A summer day at Warsaw's latitude, roughly: the sun rises east-north-east at half past six, red,
    /// stands 58° high in the south at one, white, and sets west-north-west at half past seven; the sky goes from night
    /// through dawn's pink to day's blue and back. The keys at 0 and 24 are one midnight (the day repeats).
    #[must_use]
    pub fn summer_day(interp: PositionInterp) -> Self {
        let deg = std::f64::consts::PI / 180.0;
        let key = |hour: f64, az: f64, el: f64, color: [u8; 3], intensity: f64, sky: [u8; 3]| LightKey {
            hour,
            azimuth: az * deg,
            elevation: el * deg,
            color: srgb_to_linear(color),
            intensity,
            sky: srgb_to_linear(sky),
        };
        let keys = vec![
            key(0.0, -90.0, -35.0, [70, 80, 140], 0.0, [6, 8, 20]),
            key(5.0, -48.0, -8.0, [200, 110, 100], 0.0, [30, 30, 60]),
            key(6.5, -30.0, 2.0, [255, 150, 80], 0.55, [180, 130, 125]),
            key(9.0, 30.0, 32.0, [255, 235, 205], 0.9, [130, 175, 225]),
            key(13.0, 90.0, 58.0, [255, 250, 240], 1.0, [120, 170, 240]),
            key(17.0, 150.0, 30.0, [255, 228, 190], 0.9, [128, 170, 220]),
            key(19.5, 210.0, 2.0, [255, 130, 70], 0.5, [190, 120, 95]),
            key(21.0, 228.0, -10.0, [180, 90, 110], 0.0, [40, 30, 65]),
            key(24.0, 270.0, -35.0, [70, 80, 140], 0.0, [6, 8, 20]),
        ];
        Self::new(keys, interp).expect("the summer day's hours increase")
    }

    /// The keys.
    #[must_use]
    pub fn keys(&self) -> &[LightKey] {
        &self.keys
    }

    /// The light at `hour` (before the first key the first's, after the last the last's). A Catmull–Rom
    /// track can overshoot a key (below a dark key's 0): the colour, intensity and sky are kept at 0 or
    /// more, and the intensity before that is [`LightState::raw_intensity`].
    #[must_use]
    pub fn at(&self, hour: f64) -> LightState {
        let position = self.position.sample(hour);
        // The path's keys are all SUN_DISTANCE away; an interpolated point between two of them is never at
        // the centre unless two keys are opposite, which a day's path does not have.
        let direction = position.normalize_or(DVec3::Y);
        let raw_intensity = self.intensity.sample(hour).x;
        LightState {
            position,
            direction,
            color: self.color.sample(hour).max(DVec3::ZERO),
            intensity: raw_intensity.max(0.0),
            raw_intensity,
            sky: self.sky.sample(hour).max(DVec3::ZERO),
        }
    }
}
