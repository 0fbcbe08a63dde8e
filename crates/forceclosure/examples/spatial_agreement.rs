//! The spatial engine against the independent reference on many generated grasps, across
//! the families that break float tests ("Grasps in space"): for every grasp the fast
//! verdict (`spatial::is_force_closure`) equals the exact simplex's (`spatial::explain`),
//! the wrenches equal the reference's (computed its own way), and the certificate passes
//! the reference's exact checker; on every eighth grasp of at most 14 wrenches the
//! reference's brute force (seconds for a grasp of 32) decides too. Prints the counts per
//! family; exits non-zero on any disagreement. The last family (12 to 48 contacts) gets a
//! fiftieth of the others' count; a second argument picks families (`0,9`).
//!
//! ```text
//! cargo run --release -p forceclosure --features sampling --example spatial_agreement -- 1000000
//! ```
//!
//! `.ci/run` runs it on a smaller number.

use forceclosure::sampling::random_unit_vector;
use forceclosure::spatial::{explain, is_force_closure, SpatialCertificate, SpatialContact};
use forceclosure_reference::spatial as reference;
use forceclosure_reference::Exact;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

const FAMILIES: [&str; 10] = [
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

fn axis_tangents() -> Vec<[f64; 3]> {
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

/// Grasp `i` of family `f`, from its own seed.
fn grasp(f: usize, i: u64) -> Vec<SpatialContact> {
    let mut rng = ChaCha8Rng::seed_from_u64(i.wrapping_mul(0x9e37_79b9) ^ f as u64);
    let rng = &mut rng;
    let grid = |rng: &mut ChaCha8Rng| [0; 3].map(|_| f64::from(rng.random_range(-2i32..=2)));
    match f {
        0 => loop {
            if let Some(g) = forceclosure::sampling::random_spatial_grasp(rng, 4, 8) {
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

/// `Ok((verdict, brute force ran))`, or what disagreed; the brute force when `brute` and
/// the grasp has at most 14 wrenches.
fn agree(contacts: &[SpatialContact], brute: bool) -> Result<(bool, bool), String> {
    let fast = is_force_closure(contacts);
    let e = explain(contacts);
    if fast != e.force_closure {
        return Err(format!("fast {fast} != exact simplex {}", e.force_closure));
    }
    let theirs = reference::contact_wrenches(contacts);
    let ours: Vec<reference::Wrench> = e
        .wrenches
        .iter()
        .map(|w| w.wrench.each_ref().map(Exact::from_dyadic))
        .collect();
    if ours.len() != theirs.len()
        || ours
            .iter()
            .zip(&theirs)
            .any(|(a, b)| a.iter().zip(b).any(|(x, y)| (x - y).signum() != 0))
    {
        return Err("a wrench differs from the reference's".into());
    }
    let certified = match &e.certificate {
        SpatialCertificate::Weights(w) => {
            e.force_closure
                && reference::is_positive_dependence(
                    &theirs,
                    &w.iter().map(Exact::from_dyadic).collect::<Vec<_>>(),
                )
        }
        SpatialCertificate::Twist(c) => {
            !e.force_closure
                && reference::is_separating_twist(&theirs, &c.each_ref().map(Exact::from_dyadic))
        }
        _ => false,
    };
    if !certified {
        return Err("the certificate fails the reference's checker".into());
    }
    let brute = brute && theirs.len() <= 14;
    if brute {
        let spans = matches!(
            reference::positively_span(&theirs),
            reference::Spanning::Spans
        );
        if spans != e.force_closure {
            return Err(format!("brute force says {spans}"));
        }
    }
    Ok((e.force_closure, brute))
}

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10_000);
    let start = std::time::Instant::now();
    // The second argument: the families to run (their numbers, comma-separated; all by
    // default).
    let only: Option<Vec<usize>> = std::env::args()
        .nth(2)
        .map(|a| a.split(',').filter_map(|x| x.parse().ok()).collect());
    let per_family = n.div_ceil(FAMILIES.len() as u64 - 1);
    let mut failed = false;
    let mut total = 0;
    println!("family                              grasps   force closure   brute force   disagreements   seconds");
    for (f, name) in FAMILIES.iter().enumerate() {
        if only.as_ref().is_some_and(|o| !o.contains(&f)) {
            continue;
        }
        let per = if f == 9 { per_family / 50 } else { per_family };
        let t = std::time::Instant::now();
        let results: Vec<Result<(bool, bool), String>> = (0..per)
            .into_par_iter()
            .map(|i| agree(&grasp(f, i), i % 8 == 0))
            .collect();
        let holding = results
            .iter()
            .filter(|r| matches!(r, Ok((true, _))))
            .count();
        let brute = results
            .iter()
            .filter(|r| matches!(r, Ok((_, true))))
            .count();
        let bad: Vec<(usize, &String)> = results
            .iter()
            .enumerate()
            .filter_map(|(i, r)| r.as_ref().err().map(|e| (i, e)))
            .collect();
        println!(
            "{name:34} {per:>8} {holding:>15} {brute:>13} {:>15} {:>9.1}",
            bad.len(),
            t.elapsed().as_secs_f64()
        );
        for (i, e) in bad.iter().take(5) {
            println!("  grasp {i}: {e}: {:?}", grasp(f, *i as u64));
        }
        failed |= !bad.is_empty();
        total += per;
    }
    println!(
        "{total} grasps in {:.1} s; {}",
        start.elapsed().as_secs_f64(),
        if failed {
            "DISAGREEMENTS"
        } else {
            "every verdict agrees and every certificate checks"
        }
    );
    if failed {
        std::process::exit(1);
    }
}
