//! Seeded Gaussian noise, so that an example or a test with noise gives the same numbers
//! on every machine and every run.

use rand::rngs::Xoshiro256PlusPlus;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

use crate::error::{finite, Error, Result};

/// A seeded source of Gaussian noise: Xoshiro256++ (a named generator, whose output for
/// a seed does not change between releases) seeded from a `u64`, and rand_distr's
/// standard normal distribution.
///
/// ```
/// # extern crate resonance_core as resonance;
/// use resonance::measured::Noise;
/// let a = Noise::seeded(42).gaussian(1000, 0.1)?;
/// assert_eq!(a, Noise::seeded(42).gaussian(1000, 0.1)?); // the same seed, the same noise
/// let mean = a.iter().sum::<f64>() / 1000.0;
/// let sd = (a.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / 999.0).sqrt();
/// assert!(mean.abs() < 0.01 && (sd - 0.1).abs() < 0.01);
/// # Ok::<(), resonance::Error>(())
/// ```
#[derive(Clone, Debug)]
pub struct Noise {
    rng: Xoshiro256PlusPlus,
}

impl Noise {
    /// The noise of seed `seed`.
    pub fn seeded(seed: u64) -> Self {
        Self {
            rng: Xoshiro256PlusPlus::seed_from_u64(seed),
        }
    }

    /// `n` independent values of mean 0 and standard deviation `std_dev` (zero or
    /// positive, in the unit of the signal it is added to).
    pub fn gaussian(&mut self, n: usize, std_dev: f64) -> Result<Vec<f64>> {
        check(std_dev)?;
        Ok((0..n).map(|_| self.sample(std_dev)).collect())
    }

    /// Adds independent noise of standard deviation `std_dev` to each of `values`.
    pub fn add_gaussian(&mut self, values: &mut [f64], std_dev: f64) -> Result<()> {
        check(std_dev)?;
        for v in values {
            *v += self.sample(std_dev);
        }
        Ok(())
    }

    fn sample(&mut self, std_dev: f64) -> f64 {
        let z: f64 = StandardNormal.sample(&mut self.rng);
        std_dev * z
    }
}

fn check(std_dev: f64) -> Result<()> {
    finite(|| "the noise's standard deviation".to_string(), std_dev)?;
    if std_dev < 0.0 {
        return Err(Error::NegativeArgument {
            argument: "std_dev",
            value: std_dev,
            meaning: "a standard deviation, in the signal's unit",
        });
    }
    Ok(())
}
