//! The families of spatial grasps that break floating-point tests ("Grasps in space"),
//! each grasp from its own seed: the agreement runs of the force-closure test and of the
//! spatial quality draw from here, so that they are the same grasps.

use super::random_unit_vector;
use crate::spatial::SpatialContact;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The families' names, in the order of their numbers.
pub const SPATIAL_FAMILIES: [&str; 10] = [
    "random 4x8",
    "small random",
    "integer grid",
    "grid x 1e-150",
    "grid x 1e150",
    "coplanar",
    "normals through one line",
    "soft pair at mu* and one ulp off",
    "subnormal mu",
    "many contacts (1 in 50)",
];

/// The tangents `+-x` and `+-y`: with a normal along `z`, the pyramid of the hand-derived
/// soft pairs (`mu* = r`) and of the integer grids.
///
/// ```
/// let t = forceclosure::sampling::spatial_families::axis_tangents();
/// assert_eq!(t, [[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]);
/// ```
pub fn axis_tangents() -> Vec<[f64; 3]> {
    vec![
        [1.0, 0.0, 0.0],
        [-1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0],
    ]
}

fn soft(c: SpatialContact, rng: &mut ChaCha8Rng, p: f64, g: f64) -> SpatialContact {
    if rng.random_bool(p) {
        c.clone().with_torsion(g).unwrap_or(c)
    } else {
        c
    }
}

/// Grasp `i` of family `f` ([`SPATIAL_FAMILIES`]), from its own seed: the same grasp
/// for the same `(f, i)` on every machine.
///
/// ```
/// use forceclosure::sampling::spatial_families::{spatial_family_grasp, SPATIAL_FAMILIES};
/// assert_eq!(SPATIAL_FAMILIES[7], "soft pair at mu* and one ulp off");
/// assert_eq!(spatial_family_grasp(7, 3).len(), 2);
/// assert_eq!(spatial_family_grasp(7, 3), spatial_family_grasp(7, 3));
/// ```
pub fn spatial_family_grasp(f: usize, i: u64) -> Vec<SpatialContact> {
    let mut rng = ChaCha8Rng::seed_from_u64(i.wrapping_mul(0x9e37_79b9) ^ f as u64);
    let rng = &mut rng;
    let grid = |rng: &mut ChaCha8Rng| [0; 3].map(|_| f64::from(rng.random_range(-2i32..=2)));
    match f {
        0 => loop {
            if let Some(g) = super::random_spatial_grasp(rng, 4, 8) {
                return g;
            }
        },
        1 => (0..rng.random_range(2..=3))
            .map(|_| {
                let v = random_unit_vector(rng);
                let n = v.map(|x| -x * rng.random_range(0.5..2.0));
                let mu = rng.random_range(0.0..1.2);
                let c = SpatialContact::with_sides(v, n, mu, rng.random_range(3..=4)).unwrap();
                let g = rng.random_range(0.0..0.5);
                soft(c, rng, 0.3, g)
            })
            .collect(),
        2..=4 => {
            let scale = [1.0, 1e-150, 1e150][f - 2];
            (0..3)
                .map(|k| {
                    let p = grid(rng).map(|x| x * scale);
                    let mut n = grid(rng);
                    if n == [0.0; 3] {
                        n = [0.0, 0.0, 1.0];
                    }
                    let mu = [0.0, 0.5, 1.0, 5e-324][rng.random_range(0..4)];
                    let c = if k == 2 && rng.random_bool(0.5) {
                        SpatialContact::with_forces(p, vec![n, [1.0, 0.0, 0.0], [-1.0, 1.0, 0.0]])
                            .unwrap()
                    } else {
                        SpatialContact::pyramid(p, n, mu, axis_tangents()).unwrap()
                    };
                    soft(c, rng, 0.3, 0.5)
                })
                .collect()
        }
        5 => (0..rng.random_range(3..=4))
            .map(|_| {
                // Points and normals in the plane z = 0.
                let a = rng.random_range(0.0..std::f64::consts::TAU);
                let p = [a.cos(), a.sin(), 0.0];
                let n = [-p[0] + rng.random_range(-0.3..0.3), -p[1], 0.0];
                let c = SpatialContact::with_sides(p, n, rng.random_range(0.0..1.0), 4).unwrap();
                soft(c, rng, 0.5, 0.2)
            })
            .collect(),
        6 => (0..rng.random_range(2..=4))
            .map(|_| {
                // On a cylinder about the z axis, every normal meeting the axis; some
                // points nudged by one ulp.
                let a = rng.random_range(0.0..std::f64::consts::TAU);
                let mut p = [a.cos(), a.sin(), rng.random_range(-1.0..1.0)];
                if rng.random_bool(0.3) {
                    p[0] = p[0].next_up();
                }
                let n = [-p[0], -p[1], 0.0];
                let mu = [0.0, rng.random_range(0.0..1.0)][rng.random_range(0..2)];
                let c = SpatialContact::with_sides(p, n, mu, 4).unwrap();
                soft(c, rng, 0.3, 0.1)
            })
            .collect(),
        7 => {
            // Soft fingers at (0, 0, 0) and (r, 0, 1) along z: mu* = r; at r and one ulp
            // either side.
            let r: f64 = rng.random_range(0.05..2.0);
            let mu = [r, r.next_up(), r.next_down()][rng.random_range(0..3)];
            let finger = |p: [f64; 3], nz: f64| {
                SpatialContact::pyramid(p, [0.0, 0.0, nz], mu, axis_tangents())
                    .unwrap()
                    .with_torsion(0.25)
                    .unwrap()
            };
            vec![finger([0.0; 3], 1.0), finger([r, 0.0, 1.0], -1.0)]
        }
        9 => {
            // Many contacts, some of them on a few shared points and normals; in half the
            // grasps all on the upper half (z >= 0) and nearly frictionless, where they
            // cannot hold the object from below.
            let upper = rng.random_bool(0.5);
            (0..rng.random_range(12..=48))
                .map(|_| {
                    let mut v = if rng.random_bool(0.3) {
                        [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]][rng.random_range(0..3)]
                    } else {
                        random_unit_vector(rng)
                    };
                    if upper {
                        v[2] = v[2].abs();
                    }
                    let mu = if upper {
                        rng.random_range(0.0..0.05)
                    } else {
                        rng.random_range(0.0..0.6)
                    };
                    let c = SpatialContact::with_sides(v, v.map(|x| -x), mu, 3).unwrap();
                    soft(c, rng, 0.1, 0.05)
                })
                .collect()
        }
        _ => (0..rng.random_range(3..=4))
            .map(|_| {
                let v = random_unit_vector(rng);
                let mu = [5e-324, 1e-310, 1e-300, 0.0][rng.random_range(0..4)];
                let c = SpatialContact::with_sides(v, v.map(|x| -x), mu, 4).unwrap();
                soft(c, rng, 0.5, 0.3)
            })
            .collect(),
    }
}
