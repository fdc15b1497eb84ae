//! The outline's last row, "inne (oświetlenie, chmury)": modelled animation beyond bodies. A light
//! animated by keyframes ([`light`]: the sun of one day, its path, colour and intensity interpolated by
//! the curves of slides 4–5) and clouds as procedural noise ([`noise`]: Perlin's gradient noise and its
//! fBm; [`clouds`]: a layer carried by the wind, changing in time, shadowing the ground).
//!
//! [`SkyScene`] puts them into one frame for the GPU: the lighting record, the sun and the clouds as soft
//! particles, the ground as a surface darkened under the clouds' shadows ([`crate::layout`]'s records).

pub mod clouds;
pub mod light;
pub mod noise;

pub use clouds::{CloudParams, Clouds};
pub use light::{DayLight, LightKey, LightState};
pub use noise::{Noise, Octaves};

use crate::AnimError;
use crate::layout::{Lighting, ParticleInstance, Record, SurfaceVertex};
use glam::DVec3;

/// The ground's colour in full light, linear RGB (a meadow).
pub const GROUND_COLOR: DVec3 = DVec3::new(0.16, 0.30, 0.07);
/// The sun's drawn diameter (m) on its path.
pub const SUN_DIAMETER: f64 = 1.1;
/// A cloud sprite's diameter over the grid's spacing: neighbours overlap, so the layer has no gaps.
pub const SPRITE_OVERLAP: f64 = 2.4;
crate::bounds::interval!(
    /// The grid sides [`SkyScene::new`] accepts (cells a side of the clouds' and the ground's grids).
    MIN_GRID,
    MAX_GRID,
    GRID_RANGE = [2, 200]: usize
);
crate::bounds::interval!(
    /// The half-widths [`SkyScene::new`] accepts (m).
    MIN_EXTENT,
    MAX_EXTENT,
    EXTENT_RANGE = [0.5, 100.0]: f64
);

/// The lighting record of `light`.
#[must_use]
pub fn lighting(light: &LightState) -> Lighting {
    let f = |v: DVec3| v.as_vec3().to_array();
    Lighting {
        direction: f(light.direction),
        key: f(light.key()),
        ambient: f(light.ambient()),
        background: f(light.sky),
    }
}

/// What one frame of the sky shows, beside its records.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SkyFrame {
    /// The light.
    pub light: LightState,
    /// The share of the cloud grid's points with some cloud (density above 0), 0 to 1.
    pub cover: f64,
    /// The mean share of direct light that reaches the ground grid's points through the clouds, 0 to 1.
    pub sunshine: f64,
}

/// A day's light over a cloud layer and a square of ground, made into one frame's records at a time.
#[derive(Clone, Debug)]
pub struct SkyScene {
    /// The light's tracks.
    pub light: DayLight,
    /// The cloud layer.
    pub clouds: Clouds,
    extent: f64,
    grid: usize,
    particles: Vec<f32>,
    surface: Vec<f32>,
    shadow: Vec<f64>,
}

impl SkyScene {
    /// The scene over the square `[−extent, extent]²` of ground, the clouds and the ground sampled on a
    /// grid of `grid × grid` cells.
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] naming `extent` or `grid` outside [`EXTENT_RANGE`] or [`GRID_RANGE`].
    pub fn new(light: DayLight, clouds: Clouds, extent: f64, grid: usize) -> Result<Self, AnimError> {
        use crate::bounds::out_of_range;
        if !(MIN_EXTENT..=MAX_EXTENT).contains(&extent) {
            return Err(out_of_range("extent", extent, EXTENT_RANGE));
        }
        if !(MIN_GRID..=MAX_GRID).contains(&grid) {
            return Err(out_of_range("grid", grid as f64, GRID_RANGE));
        }
        Ok(Self { light, clouds, extent, grid, particles: Vec::new(), surface: Vec::new(), shadow: Vec::new() })
    }

    /// The grid's points along one side: `−extent + 2·extent·i/grid` for `i` in `0..=grid`.
    fn coordinate(&self, i: usize) -> f64 {
        -self.extent + 2.0 * self.extent * i as f64 / self.grid as f64
    }

    /// Makes the frame at `hour` of the day and `t` seconds of the clouds' time: the particles (the sun
    /// first, then one sprite per cloud-grid point with some cloud, [`ParticleInstance`]s) and the ground
    /// (two triangles a cell, [`SurfaceVertex`]s, its colour times the clouds' transmittance along the
    /// light), read by [`particles`](Self::particles) and [`surface`](Self::surface).
    pub fn frame(&mut self, hour: f64, t: f64) -> SkyFrame {
        let light = self.light.at(hour);
        let n = self.grid + 1;
        let spacing = 2.0 * self.extent / self.grid as f64;
        let height = self.clouds.params().height;
        self.particles.clear();
        let brightest = light.color.max_element().max(f64::MIN_POSITIVE);
        let sun = ParticleInstance {
            position: light.position.as_vec3().to_array(),
            diameter: SUN_DIAMETER as f32,
            color: (light.color / brightest).extend(1.0).as_vec4().to_array(),
        };
        push(&mut self.particles, &sun);
        let mut covered = 0;
        for i in 0..n {
            for j in 0..n {
                let (x, z) = (self.coordinate(i), self.coordinate(j));
                let d = self.clouds.density(x, z, t);
                if d <= 0.0 {
                    continue;
                }
                covered += 1;
                let sprite = ParticleInstance {
                    position: [x as f32, height as f32, z as f32],
                    diameter: (SPRITE_OVERLAP * spacing) as f32,
                    color: Clouds::shade(&light, d).extend(clouds::CLOUD_OPACITY * d).as_vec4().to_array(),
                };
                push(&mut self.particles, &sprite);
            }
        }
        self.shadow.clear();
        for i in 0..n {
            for j in 0..n {
                let p = DVec3::new(self.coordinate(i), 0.0, self.coordinate(j));
                self.shadow.push(self.clouds.transmittance(p, light.direction, t));
            }
        }
        self.surface.clear();
        for i in 0..self.grid {
            for j in 0..self.grid {
                // Two triangles, counter-clockwise seen from above.
                for (di, dj) in [(0, 0), (0, 1), (1, 1), (0, 0), (1, 1), (1, 0)] {
                    let (a, b) = (i + di, j + dj);
                    let v = SurfaceVertex {
                        position: [self.coordinate(a) as f32, 0.0, self.coordinate(b) as f32],
                        normal: [0.0, 1.0, 0.0],
                        color: (GROUND_COLOR * self.shadow[a * n + b]).as_vec3().to_array(),
                    };
                    push(&mut self.surface, &v);
                }
            }
        }
        let sunshine = self.shadow.iter().sum::<f64>() / self.shadow.len() as f64;
        SkyFrame { light, cover: covered as f64 / (n * n) as f64, sunshine }
    }

    /// The last frame's particles: [`ParticleInstance`]s, the sun first.
    #[must_use]
    pub fn particles(&self) -> &[f32] {
        &self.particles
    }

    /// The last frame's ground: [`SurfaceVertex`]s, three a triangle.
    #[must_use]
    pub fn surface(&self) -> &[f32] {
        &self.surface
    }
}

fn push<R: Record>(out: &mut Vec<f32>, r: &R) {
    let at = out.len();
    out.resize(at + R::FLOATS, 0.0);
    r.write(&mut out[at..]);
}
