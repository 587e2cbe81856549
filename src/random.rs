//! Uniformly distributed random rotations, deterministic for a seed.

use glam::DQuat;
use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;

use crate::rotation::Rotation;

/// A stream of rotations uniformly distributed over SO(3) (the Haar
/// measure), from the PCG-64 generator seeded with `seed`: the same seed
/// gives the same rotations on every platform. Shoemake's method (1992).
///
/// ```
/// use rotations::RandomRotations;
/// let a: Vec<_> = RandomRotations::new(7).take(3).collect();
/// let b: Vec<_> = RandomRotations::new(7).take(3).collect();
/// assert!(a.iter().zip(&b).all(|(x, y)| x.angle_to(y) == 0.0));
/// ```
#[derive(Clone, Debug)]
pub struct RandomRotations {
    rng: Pcg64,
}

impl RandomRotations {
    /// The stream for a seed.
    pub fn new(seed: u64) -> RandomRotations {
        RandomRotations {
            rng: Pcg64::seed_from_u64(seed),
        }
    }

    /// A uniform number in [0, 1) with 53 random bits.
    fn uniform(&mut self) -> f64 {
        (self.rng.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
}

impl Iterator for RandomRotations {
    type Item = Rotation;

    fn next(&mut self) -> Option<Rotation> {
        let (u1, u2, u3) = (self.uniform(), self.uniform(), self.uniform());
        let (s1, c1) = crate::fastmath::sin_cos(std::f64::consts::TAU * u2);
        let (s2, c2) = crate::fastmath::sin_cos(std::f64::consts::TAU * u3);
        let (r1, r2) = ((1.0 - u1).sqrt(), u1.sqrt());
        Some(Rotation::from_unit(crate::rotation::renormalize(
            DQuat::from_xyzw(r1 * s1, r1 * c1, r2 * s2, r2 * c2),
        )))
    }
}

impl Rotation {
    /// One rotation uniformly distributed over SO(3), the first of
    /// [`RandomRotations::new(seed)`](RandomRotations).
    ///
    /// ```
    /// use rotations::Rotation;
    /// assert!(Rotation::random(1).angle_to(&Rotation::random(1)) == 0.0);
    /// assert!(Rotation::random(1).angle_to(&Rotation::random(2)) > 0.0);
    /// ```
    pub fn random(seed: u64) -> Rotation {
        RandomRotations::new(seed)
            .next()
            .unwrap_or(Rotation::IDENTITY)
    }
}
