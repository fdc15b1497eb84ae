//! Gradient noise: Ken Perlin's improved noise (SIGGRAPH 2002) in three dimensions, and fractional Brownian
//! motion (fBm) as a sum of its octaves. The noise of seed 0 is Perlin's own (his reference table): the
//! tests compare it with values of his published reference implementation, and the vectors of
//! `tests/vectors/vectors.json`, computed by a plain-Python transcription of it.
//!
//! Properties the tests hold it to: zero at every lattice point; there, its gradient is the lattice
//! point's gradient vector (the quintic fade has zero first and second derivatives at 0 and 1, so the
//! other corners contribute nothing); periodic with period 256 along each axis; within [−1, 1].

use crate::AnimError;
use crate::particles::Rng;
use glam::DVec3;

/// Ken Perlin's permutation of 0..=255 (the table of his reference implementation).
const PERLIN_TABLE: [u8; 256] = [
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99, 37, 240,
    21, 10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32, 57, 177, 33, 88,
    237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83,
    111, 229, 122, 60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25, 63, 161, 1, 216,
    80, 73, 209, 76, 132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186,
    3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206, 59, 227, 47, 16, 58, 17,
    182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9, 129,
    22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104, 218, 246, 97, 228, 251, 34, 242, 193, 238,
    210, 144, 12, 191, 179, 162, 241, 81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157, 184,
    84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93, 222, 114, 67, 29, 24, 72, 243, 141, 128, 195,
    78, 66, 215, 61, 156, 180,
];

/// Where octave `i` of [`Noise::fbm`] is sampled: `lacunarityⁱ·p + i·OCTAVE_SHIFT`. The shift keeps the
/// octaves' lattices apart: without it every octave is zero at the integer points of the first (with
/// lacunarity 2 they are lattice points of all), and the fBm would have a regular grid of zeros.
pub const OCTAVE_SHIFT: DVec3 = DVec3::new(19.19, 7.31, 3.73);

/// A gradient-noise function: Perlin's improved noise with one permutation table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Noise {
    /// The permutation twice over, so that `perm[perm[x] + y]` needs no wrap.
    perm: [u8; 512],
}

/// The octaves of an fBm: how many, the frequency ratio between neighbours (lacunarity) and the amplitude
/// ratio (gain, or persistence).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Octaves {
    /// How many octaves, 1 to [`MAX_OCTAVES`].
    pub count: usize,
    /// Each octave's frequency over the previous one's (2: each octave twice as fine).
    pub lacunarity: f64,
    /// Each octave's amplitude over the previous one's (0.5: each half as strong).
    pub gain: f64,
}

crate::bounds::count_bound!(
    /// The most octaves an fBm sums (the tenth is 2⁹ = 512 times finer than the first with lacunarity 2:
    /// finer than any picture's pixels).
    MAX_OCTAVES,
    OCTAVES_RANGE = 10
);
crate::bounds::interval!(
    /// The lacunarities [`Octaves::check`] accepts.
    MIN_LACUNARITY,
    MAX_LACUNARITY,
    LACUNARITY_RANGE = [1.0, 4.0]: f64
);
crate::bounds::interval!(
    /// The gains [`Octaves::check`] accepts.
    MIN_GAIN,
    MAX_GAIN,
    GAIN_RANGE = [0.0, 1.0]: f64
);

impl Default for Octaves {
    /// Five octaves, lacunarity 2, gain ½: the classic fBm.
    fn default() -> Self {
        Self { count: 5, lacunarity: 2.0, gain: 0.5 }
    }
}

impl Octaves {
    /// `Ok` when the count, lacunarity and gain are within [`OCTAVES_RANGE`], [`LACUNARITY_RANGE`] and
    /// [`GAIN_RANGE`].
    ///
    /// # Errors
    /// [`AnimError::OutOfRange`] naming `octaves`, `lacunarity` or `gain`.
    pub fn check(&self) -> Result<(), AnimError> {
        use crate::bounds::out_of_range;
        if !(1..=MAX_OCTAVES).contains(&self.count) {
            return Err(out_of_range("octaves", self.count as f64, OCTAVES_RANGE));
        }
        if !(MIN_LACUNARITY..=MAX_LACUNARITY).contains(&self.lacunarity) {
            return Err(out_of_range("lacunarity", self.lacunarity, LACUNARITY_RANGE));
        }
        if !(MIN_GAIN..=MAX_GAIN).contains(&self.gain) {
            return Err(out_of_range("gain", self.gain, GAIN_RANGE));
        }
        Ok(())
    }

    /// The sum of the octaves' amplitudes, `1 + gain + … + gain^(count−1)`: what [`Noise::fbm`] divides by,
    /// so that it stays within the noise's own [−1, 1].
    #[must_use]
    pub fn amplitude_sum(&self) -> f64 {
        (0..self.count).map(|i| self.gain.powi(i as i32)).sum()
    }
}

/// Perlin's quintic fade `6t⁵ − 15t⁴ + 10t³`: 0 and 1 at the ends with zero first and second derivatives
/// there, so the noise is C² across cells.
fn fade(t: f64) -> f64 {
    t * t * t * (t * (t * 6.0 - 15.0) + 10.0)
}

fn lerp(t: f64, a: f64, b: f64) -> f64 {
    a + t * (b - a)
}

/// The dot product of `(x, y, z)` with one of the twelve edge directions of a cube `(±1, ±1, 0)`, … that
/// `hash` picks (Perlin's reference `grad`, whose sixteen cases repeat four of the twelve).
fn grad(hash: u8, x: f64, y: f64, z: f64) -> f64 {
    let h = hash & 15;
    let u = if h < 8 { x } else { y };
    let v = if h < 4 {
        y
    } else if h == 12 || h == 14 {
        x
    } else {
        z
    };
    (if h & 1 == 0 { u } else { -u }) + (if h & 2 == 0 { v } else { -v })
}

impl Noise {
    /// Perlin's own noise (his reference permutation).
    #[must_use]
    pub fn reference() -> Self {
        Self::from_table(PERLIN_TABLE)
    }

    /// The noise of `seed`: seed 0 is [`Noise::reference`]; any other shuffles Perlin's table by
    /// Fisher–Yates with PCG32 of that seed, so the same seed is the same noise on every platform.
    #[must_use]
    pub fn seeded(seed: u64) -> Self {
        let mut table = PERLIN_TABLE;
        if seed != 0 {
            let mut rng = Rng::new(seed);
            for i in (1..table.len()).rev() {
                let j = (rng.next_u32() as usize) % (i + 1);
                table.swap(i, j);
            }
        }
        Self::from_table(table)
    }

    fn from_table(table: [u8; 256]) -> Self {
        let mut perm = [0; 512];
        for (i, p) in perm.iter_mut().enumerate() {
            *p = table[i % 256];
        }
        Self { perm }
    }

    /// The noise at `p`, within [−1, 1]; zero at every point with integer coordinates. Periodic with period
    /// 256 along each axis; coordinates beyond ±2⁵² have no fractional part left and give 0.
    #[must_use]
    pub fn sample(&self, p: DVec3) -> f64 {
        let (fx, fy, fz) = (p.x.floor(), p.y.floor(), p.z.floor());
        // The cell, modulo 256 (two's complement keeps negative cells periodic too).
        let cell = |f: f64| (f as i64 & 255) as usize;
        let (xi, yi, zi) = (cell(fx), cell(fy), cell(fz));
        let (x, y, z) = (p.x - fx, p.y - fy, p.z - fz);
        let (u, v, w) = (fade(x), fade(y), fade(z));
        let pm = |i: usize| self.perm[i] as usize;
        let a = pm(xi) + yi;
        let (aa, ab) = (pm(a) + zi, pm(a + 1) + zi);
        let b = pm(xi + 1) + yi;
        let (ba, bb) = (pm(b) + zi, pm(b + 1) + zi);
        let g = |i: usize, x: f64, y: f64, z: f64| grad(self.perm[i], x, y, z);
        lerp(
            w,
            lerp(
                v,
                lerp(u, g(aa, x, y, z), g(ba, x - 1.0, y, z)),
                lerp(u, g(ab, x, y - 1.0, z), g(bb, x - 1.0, y - 1.0, z)),
            ),
            lerp(
                v,
                lerp(u, g(aa + 1, x, y, z - 1.0), g(ba + 1, x - 1.0, y, z - 1.0)),
                lerp(u, g(ab + 1, x, y - 1.0, z - 1.0), g(bb + 1, x - 1.0, y - 1.0, z - 1.0)),
            ),
        )
    }

    /// Fractional Brownian motion: `Σᵢ gainⁱ · noise(lacunarityⁱ · p + i·OCTAVE_SHIFT) / Σᵢ gainⁱ` over
    /// `octaves.count` octaves, within [−1, 1]. One octave is the noise itself. `octaves` must pass
    /// [`Octaves::check`] (outside it the sum is still defined, only not bounded as said).
    #[must_use]
    pub fn fbm(&self, p: DVec3, octaves: Octaves) -> f64 {
        let (mut sum, mut amplitude, mut frequency) = (0.0, 1.0, 1.0);
        for i in 0..octaves.count {
            sum += amplitude * self.sample(p * frequency + OCTAVE_SHIFT * i as f64);
            amplitude *= octaves.gain;
            frequency *= octaves.lacunarity;
        }
        sum / octaves.amplitude_sum()
    }
}
