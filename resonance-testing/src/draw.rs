//! Reproducible random numbers for seeded test cases: SplitMix64, tiny and deterministic,
//! so that a CI rerun draws the same records and states.

/// SplitMix64 uniform draws, seeded by the case.
pub struct Draw(pub u64);

impl Draw {
    /// Uniform in `[0, 1)`, with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[a, b)`.
    pub fn between(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.uniform()
    }

    /// Uniform in `[-a, a)`.
    pub fn within(&mut self, a: f64) -> f64 {
        a * (2.0 * self.uniform() - 1.0)
    }
}
