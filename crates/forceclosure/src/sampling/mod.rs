//! Seeded random grasps for benchmarks and tests (feature `sampling`): every grasp
//! generator of the project lives here.
//!
//! * [`random_grasps`], [`random_grasp`], [`random_contacts`]: the public data set's
//!   `random` class: points uniform in `[-1, 1]^2` or `[-10, 10]^2` (half each), normals in
//!   uniformly random directions with random lengths in `[0.1, 3]`, and `mu` log-uniform
//!   in `[0.05, 2]`, shared by the contacts.
//! * [`hard_cases`]: variants of given grasps that the floating-point filter cannot decide.
//! * [`stress`]: families that stress the boundary, for the agreement tests.
//! * [`random_spatial_grasps`]: spatial grasps, contacts on the unit sphere with inward
//!   normals, for the spatial benchmarks.

pub mod spatial_families;
pub mod stress;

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
    let (mu, contacts) = random_contacts(rng, 3);
    Grasp::from_values(mu, [contacts[0], contacts[1], contacts[2]])
}

/// `mu` and `fingers` contacts `[x, y, nx, ny]` of the distribution above (the stress
/// families' `general`).
pub fn random_contacts<R: Rng>(rng: &mut R, fingers: usize) -> (f64, Vec<[f64; 4]>) {
    let span = if rng.random_bool(0.5) { 1.0 } else { 10.0 };
    let mu = rng.random_range(0.05f64.ln()..2.0f64.ln()).exp();
    let contacts = (0..fingers)
        .map(|_| {
            let angle: f64 = rng.random_range(0.0..std::f64::consts::TAU);
            let len = rng.random_range(0.1..3.0);
            [
                rng.random_range(-span..span),
                rng.random_range(-span..span),
                len * angle.cos(),
                len * angle.sin(),
            ]
        })
        .collect();
    (mu, contacts)
}

/// Grasps where the filter cannot decide, two from each of `grasps`: rounded to an
/// integer grid with `mu` in quarters (exact degeneracies), and with `mu` scaled by
/// `2^-1070` (edges that round in `f64`, signs spanning every exponent). A rounded
/// variant whose normal rounds to zero is left out.
///
/// ```
/// let hard = forceclosure::sampling::hard_cases(&forceclosure::sampling::random_grasps(10, 3));
/// assert!((10..=20).contains(&hard.len()));
/// ```
pub fn hard_cases(grasps: &[Grasp]) -> Vec<Grasp> {
    let remap = |g: &Grasp, f: &dyn Fn([f64; 4]) -> [f64; 4], mu: f64| {
        let c = g.cones().map(|k| {
            let (p, n) = (k.contact().point(), k.contact().normal());
            f([p.x, p.y, n.x, n.y])
        });
        Grasp::from_values(mu, c).ok()
    };
    let grid = |[x, y, nx, ny]: [f64; 4]| [x.round(), y.round(), nx.round() + 1.0, ny.round()];
    grasps
        .iter()
        .flat_map(|g| {
            [
                remap(g, &grid, (g.mu() * 4.0).round() / 4.0),
                remap(g, &|c| c, g.mu() * 2f64.powi(-1070)),
            ]
        })
        .flatten()
        .collect()
}

/// The regular `n`-gon of radius 10 about the origin, counter-clockwise from `(10, 0)`, its
/// vertices the rounded `10 cos`, `10 sin` (the planner's benchmark shapes).
///
/// ```
/// let hexagon = forceclosure::sampling::regular_polygon(6);
/// assert!(hexagon.is_counter_clockwise() && hexagon.len() == 6);
/// ```
///
/// # Panics
/// When `n < 3`.
pub fn regular_polygon(n: usize) -> crate::synthesis::Polygon {
    let vertices: Vec<[f64; 2]> = (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            [10.0 * a.cos(), 10.0 * a.sin()]
        })
        .collect();
    crate::synthesis::Polygon::new(&vertices).expect("a regular polygon is simple")
}

/// `count` tuples of `fingers` edges of an `n`-gon, drawn uniformly with repetition from
/// seed `seed`, each sorted (as [`crate::synthesis::edge_tuples`] lists them).
///
/// ```
/// let t = forceclosure::sampling::random_edge_tuples(16, 3, 5, 1);
/// assert!(t.iter().all(|e| e.len() == 3 && e.windows(2).all(|w| w[0] <= w[1]) && e[2] < 16));
/// ```
pub fn random_edge_tuples(n: usize, fingers: usize, count: usize, seed: u64) -> Vec<Vec<usize>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| {
            let mut t: Vec<usize> = (0..fingers).map(|_| rng.random_range(0..n)).collect();
            t.sort_unstable();
            t
        })
        .collect()
}

/// `n` spatial grasps of `contacts` contacts from the seed `seed`: points uniform on the
/// unit sphere, inward normals (the point negated, times a length uniform in `[0.5, 2]`),
/// `mu` uniform in `[0.2, 1]` shared by the contacts, pyramids of `sides` computed
/// tangents. The distribution of `forceclosure bench`'s spatial line ("Grasps in space":
/// random 4 contacts x 8 tangents).
///
/// ```
/// let a = forceclosure::sampling::random_spatial_grasps(10, 4, 8, 1);
/// assert_eq!(a, forceclosure::sampling::random_spatial_grasps(10, 4, 8, 1));
/// assert!(a.iter().all(|g| g.len() == 4 && g[0].tangents().len() == 8));
/// ```
pub fn random_spatial_grasps(
    n: usize,
    contacts: usize,
    sides: usize,
    seed: u64,
) -> Vec<Vec<crate::spatial::SpatialContact>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        out.extend(random_spatial_grasp(&mut rng, contacts, sides));
    }
    out
}

/// One draw of [`random_spatial_grasps`]' distribution from `rng` (`None`, rarely, when a
/// contact the draw made is invalid: `random_spatial_grasps` then draws again), for a
/// writer that streams them.
///
/// ```
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// let first: Vec<_> = std::iter::from_fn(|| {
///     Some(forceclosure::sampling::random_spatial_grasp(&mut rng, 4, 8))
/// })
/// .flatten()
/// .take(3)
/// .collect();
/// assert_eq!(first, forceclosure::sampling::random_spatial_grasps(3, 4, 8, 1));
/// ```
pub fn random_spatial_grasp(
    rng: &mut impl Rng,
    contacts: usize,
    sides: usize,
) -> Option<Vec<crate::spatial::SpatialContact>> {
    let mu = rng.random_range(0.2..1.0);
    (0..contacts)
        .map(|_| {
            let v = random_unit_vector(rng);
            let length = rng.random_range(0.5..2.0);
            crate::spatial::SpatialContact::with_sides(v, v.map(|x| -x * length), mu, sides).ok()
        })
        .collect()
}

/// A point of the unit sphere, uniform: a point of the cube drawn until it falls in the
/// ball (and not within `1e-2` of the centre), then scaled onto the sphere.
///
/// ```
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// let v = forceclosure::sampling::random_unit_vector(&mut rng);
/// assert!((v.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-15);
/// ```
pub fn random_unit_vector(rng: &mut impl Rng) -> [f64; 3] {
    loop {
        let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let r2: f64 = v.iter().map(|x| x * x).sum();
        if r2 > 1e-4 && r2 <= 1.0 {
            return v.map(|x| x / r2.sqrt());
        }
    }
}

/// A grasp of `contacts` circular cones ([`crate::spatial::coulomb`]) on the unit
/// sphere, normals pointing inwards (lengths in `[0.5, 2)`), one `mu` in `[0.05, 1)` for
/// the grasp and, three times in ten, one torsion in `[0, 0.2)`.
///
/// ```
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// let g = forceclosure::sampling::random_coulomb_grasp(&mut rng, 3);
/// assert_eq!(g.len(), 3);
/// assert!(g.iter().all(|c| c.mu() == g[0].mu() && c.torsion() == g[0].torsion()));
/// ```
pub fn random_coulomb_grasp(
    rng: &mut impl Rng,
    contacts: usize,
) -> Vec<crate::spatial::coulomb::CoulombContact> {
    let mu = rng.random_range(0.05..1.0);
    let torsion = if rng.random_bool(0.3) {
        rng.random_range(0.0..0.2)
    } else {
        0.0
    };
    (0..contacts)
        .map(|_| {
            let v = random_unit_vector(rng);
            let length = rng.random_range(0.5..2.0);
            crate::spatial::coulomb::CoulombContact::new(v, v.map(|x| -x * length), mu)
                .and_then(|c| c.with_torsion(torsion))
                .expect("a unit point, a normal of length at least 0.5, mu and torsion finite")
        })
        .collect()
}
