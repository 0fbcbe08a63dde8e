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
//! for `d` contacts (up to `1e-13` relative), and to the reference's own brute force
//! ([`reference::epsilon_linf`], the least support of the Minkowski sum over its candidate
//! facet normals) within the same tolerances on the grasps where that tries at most
//! 6,000 directions.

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
/// The most directions the L-infinity brute force may try on a grasp.
const MAX_LINF_DIRECTIONS: u64 = 6_000;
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

/// A grasp compared with the brute force: whether force closure, the L1 epsilon's
/// relative difference, the L-infinity one's when compared.
#[derive(Clone)]
struct Compared {
    force_closure: bool,
    l1: f64,
    linf: Option<f64>,
}

/// The relative difference of `ours` and `theirs` beyond the absolute tolerance `1e-14 *
/// unit`, or `Err` naming `what` when beyond both tolerances.
fn difference(ours: f64, theirs: f64, unit: f64, what: &str) -> Result<f64, String> {
    let diff = (ours - theirs).abs();
    let larger = ours.max(theirs);
    if diff > 1e-12 * larger && diff > 1e-14 * unit {
        return Err(format!("{what}: {ours:e} here, {theirs:e} by brute force"));
    }
    Ok(if diff > 1e-14 * unit {
        diff / larger
    } else {
        0.0
    })
}

/// `Some` when compared, `None` when too large, `Err` on a disagreement.
fn agree(f: usize, i: u64) -> Result<Option<Compared>, String> {
    let g = grasp(f, i);
    let frame = SpatialQualityFrame::default();
    let (w, s) = quality_wrenches(&g, &frame);
    if w.len() > MAX_WRENCHES {
        return Ok(None);
    }
    let both = quality(&g, &frame);
    let ours = both.epsilon_l1;
    let groups = reference::quality_wrench_groups(&g, None, None);
    let theirs = reference::epsilon_l1(&groups.concat());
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
    let l1 = difference(
        ours,
        theirs,
        unit,
        &format!("family {f} grasp {i}, epsilon"),
    )?;
    let linf = if reference::linf_directions(&groups) <= MAX_LINF_DIRECTIONS {
        let what = format!("family {f} grasp {i}, L-infinity epsilon");
        Some(difference(
            linf,
            reference::epsilon_linf(&groups),
            unit,
            &what,
        )?)
    } else {
        None
    };
    Ok(Some(Compared {
        force_closure: ours > 0.0,
        l1,
        linf,
    }))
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
    println!("family                              grasps  compared  epsilon > 0  largest relative diff*  L-inf compared  its largest diff*  seconds");
    for f in families {
        let t = std::time::Instant::now();
        let results: Vec<_> = (0..per).into_par_iter().map(|i| agree(f, i)).collect();
        let compared: Vec<Compared> = results
            .iter()
            .filter_map(|r| r.clone().ok().flatten())
            .collect();
        let positive = compared.iter().filter(|c| c.force_closure).count();
        let worst = compared.iter().map(|c| c.l1).fold(0.0f64, f64::max);
        let linf: Vec<f64> = compared.iter().filter_map(|c| c.linf).collect();
        let linf_worst = linf.iter().copied().fold(0.0f64, f64::max);
        for e in results.iter().filter_map(|r| r.as_ref().err()).take(5) {
            eprintln!("{e}");
            failed = true;
        }
        total += compared.len();
        println!(
            "{:34} {per:>8} {:>9} {positive:>12} {worst:>22.2e} {:>15} {linf_worst:>18.2e} {:>8.1}",
            name(f),
            compared.len(),
            linf.len(),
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
