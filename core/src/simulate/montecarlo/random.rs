//! The random numbers of a Monte Carlo run: SplitMix64 streams (Steele, Lea
//! & Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014;
//! the constants of Vigna's reference `splitmix64.c`), one stream per run
//! and dispersion, so every sampled value depends only on the seed, the run
//! index and the dispersion's field path: not on the thread count, the
//! batch a run lands in, or which other dispersions the file declares.
//!
//! Uniform values take the top 53 bits (`[0, 1)`); Gaussian ones the
//! Box–Muller transform of two uniforms (the cosine branch).

use core::f64::consts::TAU;

/// A SplitMix64 generator.
#[derive(Clone, Debug)]
pub struct SplitMix64(u64);

/// SplitMix64's output function: a bijective mix of 64 bits.
const fn mix(value: u64) -> u64 {
    let mut z = value;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// FNV-1a of `text`: a fixed 64-bit key for a field path.
fn fnv1a(text: &str) -> u64 {
    text.bytes().fold(0xCBF2_9CE4_8422_2325, |hash, byte| {
        (hash ^ u64::from(byte)).wrapping_mul(0x0000_0100_0000_01B3)
    })
}

impl SplitMix64 {
    /// The generator with state `seed`.
    pub fn new(seed: u64) -> Self {
        SplitMix64(seed)
    }

    /// The stream of run `run`'s dispersion at `path` (e.g.
    /// `parameters.mass`) under `seed`.
    pub fn stream(seed: u64, run: u64, path: &str) -> Self {
        SplitMix64(mix(mix(mix(seed) ^ run) ^ fnv1a(path)))
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.0)
    }

    /// Uniform on `[0, 1)`, a multiple of 2⁻⁵³.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1_u64 << 53) as f64)
    }

    /// Standard normal, by Box–Muller.
    pub fn normal(&mut self) -> f64 {
        // 1 − u is in (0, 1], so the logarithm is finite.
        let radius = (-2.0 * (1.0 - self.unit()).ln()).sqrt();
        radius * (TAU * self.unit()).cos()
    }
}

/// How one dispersed quantity is distributed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Distribution {
    /// Normal with this mean and standard deviation (σ ≥ 0; σ = 0 gives
    /// the mean exactly).
    Gaussian {
        /// Mean.
        mean: f64,
        /// Standard deviation.
        sigma: f64,
    },
    /// Uniform on `[min, max]` (min = max gives that value exactly).
    Uniform {
        /// Lowest value.
        min: f64,
        /// Highest value.
        max: f64,
    },
}

impl Distribution {
    /// One value drawn from `rng`.
    pub fn sample(&self, rng: &mut SplitMix64) -> f64 {
        match *self {
            Distribution::Gaussian { mean, sigma } => {
                if sigma == 0.0 {
                    mean
                } else {
                    mean + sigma * rng.normal()
                }
            }
            Distribution::Uniform { min, max } => {
                if min == max {
                    min
                } else {
                    min + (max - min) * rng.unit()
                }
            }
        }
    }

    /// The distribution's mean.
    pub fn mean(&self) -> f64 {
        match *self {
            Distribution::Gaussian { mean, .. } => mean,
            Distribution::Uniform { min, max } => 0.5 * (min + max),
        }
    }

    /// The distribution's standard deviation.
    pub fn std_dev(&self) -> f64 {
        match *self {
            Distribution::Gaussian { sigma, .. } => sigma,
            Distribution::Uniform { min, max } => (max - min) / 12.0_f64.sqrt(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_sequence() {
        // First outputs of Vigna's splitmix64.c from state 1234567.
        let mut rng = SplitMix64::new(1234567);
        let expected: [u64; 3] = [
            6457827717110365317,
            3203168211198807973,
            9817491932198370423,
        ];
        for value in expected {
            assert_eq!(rng.next_u64(), value);
        }
    }

    #[test]
    fn streams_differ_by_run_and_path() {
        let a = SplitMix64::stream(7, 0, "parameters.mass").next_u64();
        let b = SplitMix64::stream(7, 1, "parameters.mass").next_u64();
        let c = SplitMix64::stream(7, 0, "parameters.ix").next_u64();
        let d = SplitMix64::stream(8, 0, "parameters.mass").next_u64();
        assert!(a != b && a != c && a != d && b != c);
        assert_eq!(a, SplitMix64::stream(7, 0, "parameters.mass").next_u64());
    }
}
