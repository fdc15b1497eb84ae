//! A seedable random generator: PCG32 (O'Neill 2014, `XSH RR` output on a 64-bit LCG). The same seed gives
//! the same stream on every platform, so a run of a particle system is reproducible and testable.

/// PCG32: 64 bits of state, one 32-bit output a call.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rng {
    state: u64,
    increment: u64,
}

/// The LCG's multiplier (Knuth's MMIX constant, as in the PCG reference code).
const MULTIPLIER: u64 = 6_364_136_223_846_793_005;
/// The LCG's increment of the reference code's default stream (`PCG_DEFAULT_INCREMENT_64`).
const INCREMENT: u64 = 1_442_695_040_888_963_407;

impl Rng {
    /// The default stream from `seed`.
    #[must_use]
    pub fn new(seed: u64) -> Self {
        Self::seeded(seed, INCREMENT)
    }

    /// Stream `stream` from `seed`, exactly as the reference `pcg32_srandom_r(seed, stream)`.
    #[must_use]
    pub fn with_stream(seed: u64, stream: u64) -> Self {
        Self::seeded(seed, (stream << 1) | 1)
    }

    fn seeded(seed: u64, increment: u64) -> Self {
        let mut r = Self { state: 0, increment };
        r.next_u32();
        r.state = r.state.wrapping_add(seed);
        r.next_u32();
        r
    }

    /// The next 32 random bits.
    pub fn next_u32(&mut self) -> u32 {
        let old = self.state;
        self.state = old.wrapping_mul(MULTIPLIER).wrapping_add(self.increment);
        let xorshifted = (((old >> 18) ^ old) >> 27) as u32;
        xorshifted.rotate_right((old >> 59) as u32)
    }

    /// Uniform in `[0, 1)`, 24 random bits (every value an exact `f32`).
    pub fn unit(&mut self) -> f32 {
        (self.next_u32() >> 8) as f32 * (1.0 / 16_777_216.0)
    }

    /// Uniform in `[lo, hi)` (`lo` when they are equal).
    pub fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
}
