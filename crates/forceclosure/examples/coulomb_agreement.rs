//! True Coulomb cones (`spatial::coulomb`) on many generated grasps: every certificate
//! held to the independent reference's exact checkers, the near-critical soft pairs held
//! to their closed form (force closure iff `tan(alpha) < mu`), how many grasps got each of
//! the three answers per family, and the pyramids' verdicts converging to the circles' as
//! the sides grow, with where a 1,024-face pyramid is still wrong. Exits non-zero on any
//! rejected certificate or wrong closed-form verdict.
//!
//! ```text
//! cargo run --release -p forceclosure --example coulomb_agreement -- 100000 2000
//! ```
//!
//! The first number is split over the families (the many-contact family gets a tenth of
//! a share); the second, if given, is the near-critical soft pairs' own count: they take
//! about half a second a grasp (the median; up to about 15 s at the 99th percentile, the
//! pairs within `2^-37` of `mu*` that end undecided after every probe of their closeness),
//! where the others take milliseconds.
//!
//! `.ci/run` runs it on a smaller number.

use forceclosure::sampling::{random_coulomb_grasp, random_unit_vector};
use forceclosure::spatial::coulomb::{decide, CoulombAnswer, CoulombContact};
use forceclosure::spatial::{
    is_force_closure as pyramid_closure, pyramid_tangents, SpatialContact,
};
use forceclosure_reference::spatial as reference;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use std::time::Instant;

const FAMILIES: [&str; 5] = [
    "random, 2 to 5 contacts",
    "soft pair, mu = tan(alpha)(1 +- 2^-k)",
    "coplanar contacts",
    "integer grid",
    "many contacts, 8 to 20",
];

fn contact(p: [f64; 3], n: [f64; 3], mu: f64, torsion: f64) -> CoulombContact {
    CoulombContact::new(p, n, mu)
        .and_then(|c| c.with_torsion(torsion))
        .expect("generated contacts are valid")
}

/// A soft pair squeezing along a random axis `a` with the second finger offset by
/// `r` in a random direction orthogonal to it; with its closed-form verdict.
fn soft_pair(rng: &mut ChaCha8Rng) -> (Vec<CoulombContact>, bool) {
    let a = random_unit_vector(rng);
    let b = loop {
        let u = random_unit_vector(rng);
        let along: f64 = (0..3).map(|i| u[i] * a[i]).sum();
        let b: [f64; 3] = std::array::from_fn(|i| u[i] - along * a[i]);
        let norm = b.iter().map(|x| x * x).sum::<f64>().sqrt();
        if norm > 0.1 {
            break b.map(|x| x / norm);
        }
    };
    let r = rng.random_range(0.1..2.0);
    let k = rng.random_range(8..=40);
    let above = rng.random_bool(0.5);
    let scale = if above {
        1.0 + 0.5f64.powi(k)
    } else {
        1.0 - 0.5f64.powi(k)
    };
    // The rounding of the offset point moves tan(alpha) by a few ulps of r, far below
    // 2^-40 of it: the closed form decides.
    let q: [f64; 3] = std::array::from_fn(|i| a[i] + r * b[i]);
    let torsion = rng.random_range(0.01..0.5);
    let pair = vec![
        contact([0.0; 3], a, r * scale, torsion),
        contact(q, a.map(|x| -x), r * scale, torsion),
    ];
    (pair, above)
}

/// Grasp `i` of family `f`, from its own seed; the closed-form verdict where known.
fn grasp(f: usize, i: u64) -> (Vec<CoulombContact>, Option<bool>) {
    let mut rng = ChaCha8Rng::seed_from_u64(i.wrapping_mul(0x9e37_79b9) ^ (f as u64) << 56);
    let rng = &mut rng;
    match f {
        0 => {
            let d = rng.random_range(2..=5);
            (random_coulomb_grasp(rng, d), None)
        }
        1 => {
            let (g, v) = soft_pair(rng);
            (g, Some(v))
        }
        2 => {
            let mu = rng.random_range(0.0..1.0);
            let torsion = if rng.random_bool(0.3) { 0.1 } else { 0.0 };
            let d = rng.random_range(3..=5);
            let g = (0..d)
                .map(|_| {
                    let t = rng.random_range(0.0..std::f64::consts::TAU);
                    let p = [t.cos(), t.sin(), 0.0];
                    let s = rng.random_range(-0.4..0.4);
                    let n = [-p[0] - s * p[1], -p[1] + s * p[0], 0.0];
                    contact(p, n, mu, torsion)
                })
                .collect();
            (g, None)
        }
        3 => {
            let grid =
                |rng: &mut ChaCha8Rng| [0; 3].map(|_| f64::from(rng.random_range(-2i32..=2)));
            let mu = [0.0, 0.25, 0.5, 1.0][rng.random_range(0..4)];
            let torsion = [0.0, 0.5][rng.random_range(0..2)];
            let d = rng.random_range(2..=4);
            let g = (0..d)
                .map(|_| {
                    let p = grid(rng);
                    let n = loop {
                        let n = grid(rng);
                        if n != [0.0; 3] {
                            break n;
                        }
                    };
                    contact(p, n, mu, torsion)
                })
                .collect();
            (g, None)
        }
        _ => {
            let d = rng.random_range(8..=20);
            (random_coulomb_grasp(rng, d), None)
        }
    }
}

/// A grasp's certified verdict (or what went wrong), its closed form, its seconds.
type Outcome = (Result<Option<bool>, String>, Option<bool>, f64);

/// The certified verdict (`None`: undecided), every certificate checked by the reference.
fn certified(contacts: &[CoulombContact]) -> Result<Option<bool>, String> {
    match decide(contacts) {
        CoulombAnswer::ForceClosure(f) => {
            if reference::is_coulomb_force_closure_certificate(contacts, &f) {
                Ok(Some(true))
            } else {
                Err("forces the reference rejects".into())
            }
        }
        CoulombAnswer::NotForceClosure(c) => {
            if reference::is_coulomb_separating_twist(contacts, &c) {
                Ok(Some(false))
            } else {
                Err("a twist the reference rejects".into())
            }
        }
        CoulombAnswer::Undecided(_) => Ok(None),
        _ => Err("an answer this program does not know".into()),
    }
}

/// The contacts as pyramids of `sides` rays `n + mu t_j` (the library's tangents).
fn as_pyramids(contacts: &[CoulombContact], sides: usize) -> Vec<SpatialContact> {
    contacts
        .iter()
        .map(|c| {
            let t = pyramid_tangents(c.normal(), sides);
            SpatialContact::pyramid(c.point(), c.normal(), c.mu(), t)
                .and_then(|p| p.with_torsion(c.torsion()))
                .expect("a valid circle gives a valid pyramid")
        })
        .collect()
}

fn median_us(mut times: Vec<f64>) -> (f64, f64) {
    if times.is_empty() {
        return (0.0, 0.0);
    }
    times.sort_by(f64::total_cmp);
    let at = |q: f64| times[((times.len() - 1) as f64 * q) as usize] * 1e6;
    (at(0.5), at(0.99))
}

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10_000);
    let per_family = n.div_ceil(FAMILIES.len() as u64);
    // The near-critical pairs cost a second a grasp or more (module docs): their count
    // may be set apart.
    let pairs: u64 = std::env::args()
        .nth(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(per_family);
    let count_of = |f: usize| match f {
        1 => pairs,
        4 => per_family / 10,
        _ => per_family,
    };
    let start = Instant::now();
    let mut failed = false;
    let mut kept: Vec<Vec<(Vec<CoulombContact>, bool)>> = Vec::new();
    println!("family                                  grasps  force closure    not  undecided  median us   p99 us  errors");
    // The third argument: the families to run (their numbers, comma-separated).
    let only: Option<Vec<usize>> = std::env::args()
        .nth(3)
        .map(|a| a.split(',').filter_map(|x| x.parse().ok()).collect());
    for (f, name) in FAMILIES.iter().enumerate() {
        if only.as_ref().is_some_and(|o| !o.contains(&f)) {
            kept.push(Vec::new());
            continue;
        }
        let per = count_of(f);
        let results: Vec<Outcome> = (0..per)
            .into_par_iter()
            .map(|i| {
                let (g, expected) = grasp(f, i);
                let t = Instant::now();
                let verdict = certified(&g);
                let secs = t.elapsed().as_secs_f64();
                if secs > 10.0 {
                    eprintln!("family {f}, grasp {i}: {secs:.1} s: {g:?}");
                }
                (verdict, expected, secs)
            })
            .collect();
        let count = |v: Option<bool>| results.iter().filter(|r| r.0 == Ok(v)).count();
        let mut errors = Vec::new();
        for (i, (verdict, expected, _)) in results.iter().enumerate() {
            match (verdict, expected) {
                (Err(e), _) => errors.push(format!("grasp {i}: {e}")),
                (Ok(Some(v)), Some(x)) if v != x => {
                    errors.push(format!("grasp {i}: {v}, the closed form says {x}"))
                }
                _ => {}
            }
        }
        let (median, p99) = median_us(results.iter().map(|r| r.2).collect());
        println!(
            "{name:38} {per:>7} {:>14} {:>6} {:>10} {median:>10.0} {p99:>8.0} {:>7}",
            count(Some(true)),
            count(Some(false)),
            count(None),
            errors.len()
        );
        for e in errors.iter().take(5) {
            println!("  {e}");
        }
        failed |= !errors.is_empty();
        // The decided grasps of the first two families feed the convergence table.
        kept.push(
            results
                .iter()
                .enumerate()
                .take(if f == 0 {
                    400
                } else if f == 1 {
                    1000
                } else {
                    0
                })
                .filter_map(|(i, r)| match r.0 {
                    Ok(Some(v)) => Some((grasp(f, i as u64).0, v)),
                    _ => None,
                })
                .collect(),
        );
    }
    println!(
        "\npyramids of k rays n + mu t_j (the library's tangents, inscribed up to rounding) \
         against the circles, on the decided grasps: missed = the pyramid is not force \
         closure where the circle is, false = the other way"
    );
    println!(
        "   k   random: missed  false    of   soft pairs near mu*: missed  false    of  seconds"
    );
    for k in [3usize, 4, 8, 16, 32, 64, 128, 256, 1024] {
        let t = Instant::now();
        let wrong = |set: &Vec<(Vec<CoulombContact>, bool)>| {
            let pyramid: Vec<bool> = set
                .par_iter()
                .map(|(g, _)| pyramid_closure(&as_pyramids(g, k)))
                .collect();
            let missed = set
                .iter()
                .zip(&pyramid)
                .filter(|((_, v), p)| *v && !**p)
                .count();
            let false_ = set
                .iter()
                .zip(&pyramid)
                .filter(|((_, v), p)| !*v && **p)
                .count();
            (missed, false_)
        };
        // The exact simplex on 5 x 1,024 rays takes seconds a grasp: the random grasps
        // stop at 256 sides, where they agree already.
        let random = if k <= 256 {
            let (a, b) = wrong(&kept[0]);
            format!("{a:>15} {b:>6} {:>5}", kept[0].len())
        } else {
            format!("{:>15} {:>6} {:>5}", "-", "-", "-")
        };
        // And the soft pairs at 1,024 sides on the first 24 (seconds each too).
        let pairs: Vec<_> = kept[1]
            .iter()
            .take(if k > 256 { 24 } else { usize::MAX })
            .cloned()
            .collect();
        let (c, d) = wrong(&pairs);
        println!(
            "{k:>4} {random} {c:>28} {d:>6} {:>5} {:>8.1}",
            pairs.len(),
            t.elapsed().as_secs_f64()
        );
    }
    println!(
        "{} grasps in {:.1} s; {}",
        (0..FAMILIES.len()).map(count_of).sum::<u64>(),
        start.elapsed().as_secs_f64(),
        if failed {
            "ERRORS"
        } else {
            "every certificate checks and every closed form agrees"
        }
    );
    if failed {
        std::process::exit(1);
    }
}
