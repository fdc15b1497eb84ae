//! Clouds as procedural noise: a layer whose density is an fBm of [`Noise`] carried by a uniform wind and
//! evolving in time, and the shadow it casts on the ground along the light.
//!
//! The layer's fBm at a point `(x, z)` at time `t` is sampled at `((x − w_x t)/s, (z − w_z t)/s, e t)`:
//! the first two coordinates make the pattern move with the wind `w` (it solves the advection equation
//! `∂f/∂t + w·∇f = 0` exactly), the third makes it change shape at the rate `e` (with `e = 0` the
//! clouds only drift). The density is `clamp((f − threshold)/SOFTNESS, 0, 1)`: no cloud where the fBm is
//! below the threshold, a thick one where it is well above.

use super::light::LightState;
use super::noise::{Noise, Octaves};
use crate::AnimError;
use crate::bounds::{finite_vector, interval, out_of_range};
use glam::{DVec2, DVec3};

/// How far above the threshold the fBm must be for a full cloud: the density rises from 0 to 1 over this.
pub const SOFTNESS: f64 = 0.3;
/// The opacity of a full cloud's sprite.
pub const CLOUD_OPACITY: f64 = 0.9;
/// How much of the direct light a full cloud holds back from the ground below it.
pub const SHADOW_DARKNESS: f64 = 0.6;
/// How much darker a thick cloud's underside is than a thin one's (a cloud shades itself).
pub const SELF_SHADOW: f64 = 0.45;

interval!(
    /// The thresholds [`CloudParams::check`] accepts (the fBm is within [−1, 1]).
    MIN_THRESHOLD,
    MAX_THRESHOLD,
    THRESHOLD_RANGE = [-1.0, 1.0]: f64
);
interval!(
    /// The scales [`CloudParams::check`] accepts (m): the first octave's cell.
    MIN_SCALE,
    MAX_SCALE,
    SCALE_RANGE = [0.1, 100.0]: f64
);
crate::bounds::symmetric_bound!(
    /// The largest wind speed component and evolution rate [`CloudParams::check`] accepts.
    MAX_RATE,
    RATE_RANGE = 100.0
);
crate::bounds::symmetric_bound!(
    /// The largest time [`Clouds::field`] takes (s): beyond it, `w·t` would leave too few digits for the
    /// fractional part the noise is made of.
    MAX_TIME,
    TIME_RANGE = 1e6
);

/// What the clouds are: their noise, its octaves and scale, how much of the sky they cover, their wind,
/// how fast they change and how high they are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CloudParams {
    /// The noise's seed ([`Noise::seeded`]).
    pub seed: u64,
    /// The fBm's octaves.
    pub octaves: Octaves,
    /// The first octave's cell (m): the size of the largest clouds.
    pub scale: f64,
    /// The fBm value below which there is no cloud, −1 (overcast) to 1 (clear).
    pub threshold: f64,
    /// The wind over the layer (m/s), along x and z.
    pub wind: DVec2,
    /// How fast the clouds change shape: noise cells a second along its third axis.
    pub evolution: f64,
    /// The layer's height (m).
    pub height: f64,
}

impl Default for CloudParams {
    /// Fair-weather clouds: five octaves, 3 m cells, a bit under half the sky, a 0.4 m/s breeze from the
    /// west, slowly changing, 3.2 m up.
    fn default() -> Self {
        Self {
            seed: 1,
            octaves: Octaves::default(),
            scale: 3.0,
            threshold: 0.05,
            wind: DVec2::new(0.4, 0.1),
            evolution: 0.05,
            height: 3.2,
        }
    }
}

/// The wind of `speed` (m/s) blowing towards `direction` (radians from +x towards +z).
#[must_use]
pub fn wind_towards(speed: f64, direction: f64) -> DVec2 {
    let (s, c) = direction.sin_cos();
    DVec2::new(speed * c, speed * s)
}

impl CloudParams {
    /// `Ok` when every field is within its range.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] naming the first field that is not (`octaves`, `lacunarity`, `gain`,
    /// `scale`, `threshold`, `wind`, `evolution`, `height`).
    pub fn check(&self) -> Result<(), AnimError> {
        self.octaves.check()?;
        if !(MIN_SCALE..=MAX_SCALE).contains(&self.scale) {
            return Err(out_of_range("scale", self.scale, SCALE_RANGE));
        }
        if !(MIN_THRESHOLD..=MAX_THRESHOLD).contains(&self.threshold) {
            return Err(out_of_range("threshold", self.threshold, THRESHOLD_RANGE));
        }
        finite_vector("wind", self.wind.to_array(), MAX_RATE, RATE_RANGE)?;
        finite_vector("evolution", [self.evolution], MAX_RATE, RATE_RANGE)?;
        finite_vector("height", [self.height], MAX_RATE, RATE_RANGE)?;
        Ok(())
    }
}

/// A cloud layer.
#[derive(Clone, Debug, PartialEq)]
pub struct Clouds {
    params: CloudParams,
    noise: Noise,
}

impl Clouds {
    /// # Errors
    /// As [`CloudParams::check`].
    pub fn new(params: CloudParams) -> Result<Self, AnimError> {
        params.check()?;
        Ok(Self { params, noise: Noise::seeded(params.seed) })
    }

    /// The parameters.
    #[must_use]
    pub fn params(&self) -> CloudParams {
        self.params
    }

    /// Replaces the parameters (a new seed makes a new noise).
    ///
    /// # Errors
    /// As [`CloudParams::check`]; the parameters stay as they were then.
    pub fn set_params(&mut self, params: CloudParams) -> Result<(), AnimError> {
        params.check()?;
        if params.seed != self.params.seed {
            self.noise = Noise::seeded(params.seed);
        }
        self.params = params;
        Ok(())
    }

    /// The layer's fBm at `(x, z)` at time `t` (s): the module's sampling, within [−1, 1]. `t` is kept
    /// within ±[`MAX_TIME`].
    #[must_use]
    pub fn field(&self, x: f64, z: f64, t: f64) -> f64 {
        let p = self.params;
        let t = t.clamp(-MAX_TIME, MAX_TIME);
        let at = (DVec2::new(x, z) - p.wind * t) / p.scale;
        self.noise.fbm(DVec3::new(at.x, at.y, p.evolution * t), p.octaves)
    }

    /// The field along the line `z` from `x0` to `x1` at time `t`, `samples` points (at least 2), once for
    /// each number of octaves from 1 to the layer's: row `k − 1` (of `samples` values) is the fBm of the first
    /// `k` octaves, each row normalised by its own amplitudes. How each octave adds finer detail to the last.
    #[must_use]
    pub fn octave_profile(&self, x0: f64, x1: f64, z: f64, t: f64, samples: usize) -> Vec<f64> {
        let samples = samples.max(2);
        let mut out = Vec::with_capacity(self.params.octaves.count * samples);
        for count in 1..=self.params.octaves.count {
            let octaves = Octaves { count, ..self.params.octaves };
            let layer = Clouds { params: CloudParams { octaves, ..self.params }, noise: self.noise.clone() };
            out.extend((0..samples).map(|i| {
                let x = x0 + (x1 - x0) * i as f64 / (samples - 1) as f64;
                layer.field(x, z, t)
            }));
        }
        out
    }

    /// The density at `(x, z)` at time `t`, 0 (clear) to 1 (a full cloud).
    #[must_use]
    pub fn density(&self, x: f64, z: f64, t: f64) -> f64 {
        ((self.field(x, z, t) - self.params.threshold) / SOFTNESS).clamp(0.0, 1.0)
    }

    /// The share of the direct light that reaches `ground` from the light along `towards` (a unit
    /// vector): `1 − SHADOW_DARKNESS · density` where the ray meets the layer, 1 when it does not (the
    /// light at or below the layer's horizon, or the point above the layer).
    #[must_use]
    pub fn transmittance(&self, ground: DVec3, towards: DVec3, t: f64) -> f64 {
        let rise = self.params.height - ground.y;
        // A ray level with the layer or going down never meets it: the clouds cast no shadow then.
        if towards.y <= 0.0 || rise <= 0.0 {
            return 1.0;
        }
        let hit = ground + towards * (rise / towards.y);
        1.0 - SHADOW_DARKNESS * self.density(hit.x, hit.z, t)
    }

    /// A cloud's colour lit by `light`: the sky's ambient light plus the key light, less under a thick
    /// cloud (linear RGB).
    #[must_use]
    pub fn shade(light: &LightState, density: f64) -> DVec3 {
        light.ambient() + light.key() * (1.0 - SELF_SHADOW * density)
    }
}
