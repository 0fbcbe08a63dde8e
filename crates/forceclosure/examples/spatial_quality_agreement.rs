//! The spatial L1 epsilon against the reference's brute force on generated grasps of the
//! families of "Grasps in space" (`sampling::spatial_families`; those whose grasps have at
//! most 16 wrenches, the brute force being `O(m^7)`): equal within `1e-12` relative, or
//! `1e-14` absolute near zero (in units of the largest wrench component). Prints the
//! counts per family and the largest relative diff*erence; exits non-zero on any
//! disagreement, naming the grasp.
//!
//! ```text
//! cargo run --release -p forceclosure --features sampling --example spatial_quality_agreement -- 100000
//! ```
//!
//! A second argument picks families (`1,5`). `.ci/run` runs it on a smaller number. The
//! epsilon alone ([`epsilon_l1`], the hull grown towards the origin only) is held to
//! the whole hull's within `1e-14` relative (or `1e-14` absolute near zero) on every grasp,
//! and the L-infinity epsilon to its bounds by the L1 one: `eps_1 <= eps_inf <= d eps_1`
//! for `d` contacts (up to `1e-13` relative).

use forceclosure::sampling::random_spatial_grasp;
use forceclosure::sampling::spatial_families::{spatial_family_grasp, SPATIAL_FAMILIES};
use forceclosure::spatial::quality::{epsilon_l1, quality, quality_wrenches, SpatialQualityFrame};
use forceclosure::spatial::SpatialContact;
use forceclosure_reference::spatial_quality as reference;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// The families whose grasps are small enough for the brute force, and two of random
/// grasps that are force closure more often (numbered after them).
const SMALL: [usize; 10] = [1, 2, 3, 4, 5, 6, 7, 8, 10, 11];
const MAX_WRENCHES: usize = 16;
const EXTRA: [&str; 2] = ["random 3x4", "random 4x3"];

fn grasp(f: usize, i: u64) -> Vec<SpatialContact> {
    if f < SPATIAL_FAMILIES.len() {
        return spatial_family_grasp(f, i);
    }
    let mut rng = ChaCha8Rng::seed_from_u64(i ^ (f as u64) << 40);
    let (contacts, sides) = [(3, 4), (4, 3)][f - SPATIAL_FAMILIES.len()];
    loop {
        if let Some(g) = random_spatial_grasp(&mut rng, contacts, sides) {
            return g;
        }
    }
}

fn name(f: usize) -> &'static str {
    SPATIAL_FAMILIES
        .get(f)
        .copied()
        .unwrap_or_else(|| EXTRA[f - SPATIAL_FAMILIES.len()])
}

/// `Some((force closure, relative difference))` when compared, `None` when too large,
/// `Err` on a disagreement.
fn agree(f: usize, i: u64) -> Result<Option<(bool, f64)>, String> {
    let g = grasp(f, i);
    let frame = SpatialQualityFrame::default();
    let (w, s) = quality_wrenches(&g, &frame);
    if w.len() > MAX_WRENCHES {
        return Ok(None);
    }
    let both = quality(&g, &frame);
    let ours = both.epsilon_l1;
    let theirs = reference::epsilon_l1(&reference::quality_wrenches(&g, None, None));
    // The largest wrench component, for the absolute tolerance near zero.
    let unit = 2f64.powi(-s);
    // The epsilon alone, from the hull grown towards the origin only: the same value,
    // or both at the rounding level of the wrenches (a grasp whose rounded hull has the
    // origin on its boundary: the two hulls' slivers there differ).
    let alone = epsilon_l1(&g, &frame);
    let apart = (alone - ours).abs();
    if apart > 1e-14 * ours.max(alone) && apart > 1e-14 * unit {
        return Err(format!(
            "family {f} grasp {i}: epsilon {ours:e} from the whole hull, {alone:e} alone"
        ));
    }
    // The L-infinity epsilon between the L1 one (the L1 hull lies in the sum) and `d`
    // times it (the sum lies in `d` times the L1 hull), up to their rounding.
    let (linf, d) = (both.epsilon_linf, g.len() as f64);
    let slack = 1e-13 * ours + 1e-14 * unit;
    if linf < ours - slack || linf > d * ours + d * slack {
        return Err(format!(
            "family {f} grasp {i}: L-infinity epsilon {linf:e} outside [{ours:e}, {d} x {ours:e}]"
        ));
    }
    let diff = (ours - theirs).abs();
    let relative = if ours.max(theirs) > 0.0 {
        diff / ours.max(theirs)
    } else {
        0.0
    };
    if diff > 1e-12 * ours.max(theirs) && diff > 1e-14 * unit {
        return Err(format!(
            "family {f} grasp {i}: epsilon {ours:e} here, {theirs:e} by brute force"
        ));
    }
    // The relative difference where the absolute tolerance does not already cover it.
    Ok(Some((
        ours > 0.0,
        if diff > 1e-14 * unit { relative } else { 0.0 },
    )))
}

fn main() {
    let n: u64 = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(10_000);
    let only: Option<Vec<usize>> = std::env::args()
        .nth(2)
        .map(|a| a.split(',').filter_map(|x| x.parse().ok()).collect());
    let families: Vec<usize> = SMALL
        .into_iter()
        .filter(|f| only.as_ref().is_none_or(|o| o.contains(f)))
        .collect();
    let per = n.div_ceil(families.len().max(1) as u64);
    let start = std::time::Instant::now();
    let mut failed = false;
    let mut total = 0;
    println!("family                              grasps  compared  epsilon > 0  largest relative diff*  seconds");
    for f in families {
        let t = std::time::Instant::now();
        let results: Vec<_> = (0..per).into_par_iter().map(|i| agree(f, i)).collect();
        let compared: Vec<(bool, f64)> = results
            .iter()
            .filter_map(|r| r.clone().ok().flatten())
            .collect();
        let positive = compared.iter().filter(|c| c.0).count();
        let worst = compared.iter().map(|c| c.1).fold(0.0f64, f64::max);
        for e in results.iter().filter_map(|r| r.as_ref().err()).take(5) {
            eprintln!("{e}");
            failed = true;
        }
        total += compared.len();
        println!(
            "{:34} {per:>8} {:>9} {positive:>12} {worst:>22.2e} {:>8.1}",
            name(f),
            compared.len(),
            t.elapsed().as_secs_f64()
        );
    }
    println!("* beyond 1e-14 of the largest wrench component");
    println!(
        "{total} grasps compared with the brute force in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    if failed {
        std::process::exit(1);
    }
}
