//! `Sky`: a day's light over a cloud layer (anim-core's `sky`).

use crate::args::{self, NumberArray};
use anim_core::AnimError;
use anim_core::layout::{LIGHTING_FLOATS, Record};
use anim_core::sky::{self, CloudParams, Clouds, DayLight, LightState, Octaves, SkyScene};
use anim_core::track::PositionInterp;
use glam::DVec2;
use wasm_bindgen::prelude::*;

const INTERPOLATIONS: [&str; 3] = ["linear", "catmull-rom", "ease-in-out"];
/// Numbers per light of `light()`: position 3, direction 3, colour 3, intensity, raw intensity, sky 3,
/// elevation.
const LIGHT_NUMBERS: usize = 15;
/// The most hours `lightAt` takes at once.
const MAX_HOURS: usize = 100_000;
/// Numbers per key of `keys()`: hour, azimuth, elevation, colour 3, intensity, sky 3.
const KEY_NUMBERS: usize = 10;
/// The most samples `octaveProfile` takes.
const MAX_SAMPLES: f64 = 4096.0;

fn interpolation(v: &JsValue) -> Result<PositionInterp, JsValue> {
    Ok(match args::choice("interpolation", v, &INTERPOLATIONS)? {
        "linear" => PositionInterp::Linear,
        "catmull-rom" => PositionInterp::CatmullRom,
        _ => PositionInterp::EaseInOut,
    })
}

/// The cloud options over `base`, each field named `options.<field>` in an error.
fn cloud_params(options: &JsValue, base: CloudParams) -> Result<CloudParams, JsValue> {
    let o = args::Options::new("options", options)?;
    let mut p = base;
    if let Some(seed) = o.number("seed")? {
        p.seed = args::whole(&o.field("seed"), seed, 0.0, crate::math::MAX_SEED)? as u64;
    }
    if let Some(count) = o.number("octaves")? {
        p.octaves.count = args::whole(&o.field("octaves"), count, 1.0, sky::noise::MAX_OCTAVES as f64)?;
    }
    args::set(&mut p.octaves.lacunarity, o.number("lacunarity")?);
    args::set(&mut p.octaves.gain, o.number("gain")?);
    args::set(&mut p.scale, o.number("scale")?);
    args::set(&mut p.threshold, o.number("threshold")?);
    args::set(&mut p.evolution, o.number("evolution")?);
    args::set(&mut p.height, o.number("height")?);
    if let Some(w) = o.list("wind")? {
        if w.len() != 2 {
            return Err(args::wrong_length(&o.field("wind"), 2, w.len(), "numbers"));
        }
        p.wind = DVec2::new(w[0], w[1]);
    }
    match (o.number("windSpeed")?, o.number("windDirection")?) {
        (Some(speed), Some(direction)) => p.wind = sky::clouds::wind_towards(speed, direction),
        (None, None) => {}
        (Some(_), None) => return Err(missing(&o.field("windDirection"), "windSpeed")),
        (None, Some(_)) => return Err(missing(&o.field("windSpeed"), "windDirection")),
    }
    Ok(p)
}

/// The error for `name` left out where `with` was given (the two come together).
fn missing(name: &str, with: &'static str) -> JsValue {
    args::fail(
        name,
        "missing-pair",
        format!("{name} is needed with {with}"),
        &[("with", anim_core::ErrorParam::Text(with))],
    )
}

fn err(e: AnimError) -> JsValue {
    args::core_error_in("options", &["extent", "grid"], "options", e)
}

fn light_numbers(l: &LightState) -> Vec<f64> {
    let mut out = Vec::with_capacity(LIGHT_NUMBERS);
    out.extend(l.position.to_array());
    out.extend(l.direction.to_array());
    out.extend(l.color.to_array());
    out.extend([l.intensity, l.raw_intensity]);
    out.extend(l.sky.to_array());
    out.push(l.elevation());
    out
}

/// The outline's "other" row (lighting, clouds): the sun of one summer day on a keyframed path, its
/// colour, intensity and the sky's colour interpolated by `"linear"`, `"catmull-rom"` or `"ease-in-out"`
/// (slides 4–5), over a square of ground `[−extent, extent]²` and a cloud layer: Perlin's gradient noise
/// (seed 0 is his own), its fBm carried by a uniform wind and changing in time, casting shadows along the
/// light. Metres, seconds, hours of the day; colours linear RGB; y up, the sun rising towards +x.
#[wasm_bindgen]
pub struct Sky {
    inner: SkyScene,
}

#[wasm_bindgen]
impl Sky {
    /// `options`: `{ interpolation (default "catmull-rom"), extent (m, 0.5–100, default 6), grid (cells a
    /// side, 2–200, default 40) }` and the cloud options of `setClouds`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(
            unchecked_param_type = "{ interpolation?: 'linear' | 'catmull-rom' | 'ease-in-out'; extent?: number; grid?: number; seed?: number; octaves?: number; lacunarity?: number; gain?: number; scale?: number; threshold?: number; wind?: ArrayLike<number>; windSpeed?: number; windDirection?: number; evolution?: number; height?: number }"
        )]
        options: JsValue,
    ) -> Result<Sky, JsValue> {
        let o = args::Options::new("options", &options)?;
        let interp = o.get("interpolation");
        let interp = if interp.is_undefined() { PositionInterp::CatmullRom } else { interpolation(&interp)? };
        let extent = o.number("extent")?.unwrap_or(6.0);
        let grid = match o.number("grid")? {
            Some(g) => args::whole(&o.field("grid"), g, sky::MIN_GRID as f64, sky::MAX_GRID as f64)?,
            None => 40,
        };
        let clouds = Clouds::new(cloud_params(&options, CloudParams::default())?).map_err(err)?;
        let inner = SkyScene::new(DayLight::summer_day(interp), clouds, extent, grid).map_err(err)?;
        Ok(Sky { inner })
    }

    /// Changes the clouds: `{ seed (whole, 0 is Perlin's own noise), octaves (1–10), lacunarity (1–4),
    /// gain (0–1), scale (m, the first octave's cell, 0.1–100), threshold (−1 overcast to 1 clear),
    /// wind ([x, z] m/s; or windSpeed (m/s) with windDirection, radians from +x towards +z), evolution
    /// (noise cells a second), height (m) }`; what is left out stays.
    #[wasm_bindgen(js_name = setClouds)]
    pub fn set_clouds(
        &mut self,
        #[wasm_bindgen(
            unchecked_param_type = "{ seed?: number; octaves?: number; lacunarity?: number; gain?: number; scale?: number; threshold?: number; wind?: ArrayLike<number>; windSpeed?: number; windDirection?: number; evolution?: number; height?: number }"
        )]
        options: JsValue,
    ) -> Result<(), JsValue> {
        let p = cloud_params(&options, self.inner.clouds.params())?;
        self.inner.clouds.set_params(p).map_err(err)
    }

    /// How the light's tracks interpolate between their keys.
    #[wasm_bindgen(js_name = setInterpolation)]
    pub fn set_interpolation(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "'linear' | 'catmull-rom' | 'ease-in-out'")] name: JsValue,
    ) -> Result<(), JsValue> {
        self.inner.light = DayLight::summer_day(interpolation(&name)?);
        Ok(())
    }

    /// Makes the frame at `hour` (0–24) and `time` seconds of the clouds' clock (read by `lighting`,
    /// `particles` and `surface`): `{ cover, sunshine }`, the share of the cloud grid with some cloud and
    /// the mean share of direct light reaching the ground (0 to 1).
    #[wasm_bindgen(unchecked_return_type = "{ cover: number; sunshine: number }")]
    pub fn frame(&mut self, hour: f64, time: f64) -> Result<js_sys::Object, JsValue> {
        let hour = args::in_range("hour", hour, 0.0, 24.0)?;
        let time = args::in_range("time", time, -sky::clouds::MAX_TIME, sky::clouds::MAX_TIME)?;
        let f = self.inner.frame(hour, time);
        let o = js_sys::Object::new();
        // Setting a property on a fresh plain object cannot fail.
        args::set_field(&o, "cover", JsValue::from_f64(f.cover));
        args::set_field(&o, "sunshine", JsValue::from_f64(f.sunshine));
        Ok(o)
    }

    /// The light at `hour` (0–24): 15 numbers, position `x, y, z` (m), unit direction towards it, colour
    /// `r, g, b`, intensity, the intensity before it is kept at 0 or more (below 0 where Catmull–Rom
    /// overshoots a dark key), sky `r, g, b`, the sun's elevation (radians).
    pub fn light(&self, hour: f64) -> Result<Vec<f64>, JsValue> {
        let hour = args::in_range("hour", hour, 0.0, 24.0)?;
        Ok(light_numbers(&self.inner.light.at(hour)))
    }

    /// `light(h)` for each of `hours` (each 0–24, at most 100,000), one after another: the day's curves in
    /// one call.
    #[wasm_bindgen(js_name = lightAt)]
    pub fn light_at(&self, hours: NumberArray) -> Result<Vec<f64>, JsValue> {
        let hours = args::any_numbers("hours", &hours)?;
        if hours.len() > MAX_HOURS {
            return Err(args::fail(
                "hours",
                "too-many",
                format!("hours holds at most {MAX_HOURS}"),
                &[("max", anim_core::ErrorParam::Count(MAX_HOURS))],
            ));
        }
        let mut out = Vec::with_capacity(hours.len() * LIGHT_NUMBERS);
        for (i, &h) in hours.iter().enumerate() {
            let h = args::in_range(&format!("hours[{i}]"), h, 0.0, 24.0)?;
            out.extend(light_numbers(&self.inner.light.at(h)));
        }
        Ok(out)
    }

    /// The clouds' fixed constants, for a page that writes their formulas: `{ softness, shadowDarkness }` —
    /// the density's ramp `d = clamp((f − threshold)/softness, 0, 1)` and the ground's transmittance
    /// `1 − shadowDarkness · d` (anim-core's `sky::clouds::SOFTNESS`, `SHADOW_DARKNESS`).
    #[wasm_bindgen(unchecked_return_type = "{ softness: number; shadowDarkness: number }")]
    pub fn constants() -> JsValue {
        let o = js_sys::Object::new();
        args::set_field(&o, "softness", JsValue::from_f64(sky::clouds::SOFTNESS));
        args::set_field(&o, "shadowDarkness", JsValue::from_f64(sky::clouds::SHADOW_DARKNESS));
        o.into()
    }

    /// A linear RGB colour (`[r, g, b]`) in sRGB, each channel kept to [0, 1] first: for CSS.
    #[wasm_bindgen(js_name = linearToSrgb)]
    pub fn linear_to_srgb(rgb: NumberArray) -> Result<Vec<f64>, JsValue> {
        let c = args::vector("rgb", &rgb)?;
        Ok(args::out_vec3(sky::light::linear_to_srgb(c)))
    }

    /// The renderer's lighting record (`setLighting`) at `hour`: 12 floats.
    pub fn lighting(&self, hour: f64) -> Result<Vec<f32>, JsValue> {
        let hour = args::in_range("hour", hour, 0.0, 24.0)?;
        let mut out = vec![0.0; LIGHTING_FLOATS];
        sky::lighting(&self.inner.light.at(hour)).write(&mut out);
        Ok(out)
    }

    /// The light's keys: 10 numbers each, hour, azimuth, elevation (radians), colour `r, g, b`,
    /// intensity, sky `r, g, b`.
    pub fn keys(&self) -> Vec<f64> {
        let keys = self.inner.light.keys();
        let mut out = Vec::with_capacity(keys.len() * KEY_NUMBERS);
        for k in keys {
            out.extend([k.hour, k.azimuth, k.elevation]);
            out.extend(k.color.to_array());
            out.push(k.intensity);
            out.extend(k.sky.to_array());
        }
        out
    }

    /// The last frame's particles for the renderer's `setParticles` (soft): the sun first, then the
    /// clouds' sprites.
    pub fn particles(&self) -> Vec<f32> {
        self.inner.particles().to_vec()
    }

    /// The last frame's ground for the renderer's `setSurface`, darkened under the clouds' shadows.
    pub fn surface(&self) -> Vec<f32> {
        self.inner.surface().to_vec()
    }

    /// The layer's fBm at `(x, z)` at `time` (−1 to 1).
    pub fn field(&self, x: f64, z: f64, time: f64) -> Result<f64, JsValue> {
        let (x, z) = (args::number("x", x)?, args::number("z", z)?);
        Ok(self.inner.clouds.field(x, z, args::number("time", time)?))
    }

    /// The cloud density at `(x, z)` at `time` (0 clear to 1).
    pub fn density(&self, x: f64, z: f64, time: f64) -> Result<f64, JsValue> {
        let (x, z) = (args::number("x", x)?, args::number("z", z)?);
        Ok(self.inner.clouds.density(x, z, args::number("time", time)?))
    }

    /// The field along the line `z` from `x0` to `x1` at `time`, `samples` points (2–4096), once for each
    /// number of octaves from 1 to the layer's: `octaves × samples` numbers, row `k − 1` the fBm of the first
    /// `k` octaves.
    #[wasm_bindgen(js_name = octaveProfile)]
    pub fn octave_profile(&self, x0: f64, x1: f64, z: f64, time: f64, samples: f64) -> Result<Vec<f64>, JsValue> {
        let (x0, x1, z) = (args::number("x0", x0)?, args::number("x1", x1)?, args::number("z", z)?);
        let time = args::number("time", time)?;
        let samples = args::whole("samples", samples, 2.0, MAX_SAMPLES)?;
        Ok(self.inner.clouds.octave_profile(x0, x1, z, time, samples))
    }

    /// The clouds' octaves: `[count, lacunarity, gain]` and their amplitude sum (what the fBm divides by).
    pub fn octaves(&self) -> Vec<f64> {
        let o: Octaves = self.inner.clouds.params().octaves;
        vec![o.count as f64, o.lacunarity, o.gain, o.amplitude_sum()]
    }
}
