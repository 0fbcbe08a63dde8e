//! Seeded random grasps for benchmarks (feature `sampling`).
//!
//! The distribution is the public data set's `random` class: points uniform in `[-1, 1]^2`
//! or `[-10, 10]^2` (half each), normals in uniformly random directions with random
//! lengths in `[0.1, 3]`, and `mu` log-uniform in `[0.05, 2]`, shared by the three contacts.

use crate::contact::Grasp;
use rand::{Rng, SeedableRng};

/// `n` grasps from the seed `seed`; the same seed always gives the same grasps.
///
/// ```
/// let a = forceclosure::sampling::random_grasps(100, 7);
/// assert_eq!(a, forceclosure::sampling::random_grasps(100, 7));
/// ```
pub fn random_grasps(n: usize, seed: u64) -> Vec<Grasp> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        if let Ok(g) = random_grasp(&mut rng) {
            out.push(g);
        }
    }
    out
}

/// One grasp of the distribution above.
///
/// # Errors
/// Never for this distribution (every value is finite and every normal nonzero); the
/// `Result` is [`Grasp::from_values`]'s.
pub fn random_grasp<R: Rng>(rng: &mut R) -> Result<Grasp, crate::InputError> {
    let span = if rng.random_bool(0.5) { 1.0 } else { 10.0 };
    let mu = rng.random_range(0.05f64.ln()..2.0f64.ln()).exp();
    let mut contacts = [[0.0; 4]; 3];
    for c in &mut contacts {
        let angle: f64 = rng.random_range(0.0..std::f64::consts::TAU);
        let len = rng.random_range(0.1..3.0);
        *c = [
            rng.random_range(-span..span),
            rng.random_range(-span..span),
            len * angle.cos(),
            len * angle.sin(),
        ];
    }
    Grasp::from_values(mu, contacts)
}
