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

use forceclosure::sampling::spatial_families::{
    spatial_family_grasp as grasp, SPATIAL_FAMILIES as FAMILIES,
};
use forceclosure::spatial::{explain, is_force_closure, SpatialCertificate, SpatialContact};
use forceclosure_reference::spatial as reference;
use forceclosure_reference::Exact;
use rayon::prelude::*;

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
