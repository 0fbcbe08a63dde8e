//! Agreement with the independent Salisbury-Roth reference on generated grasps that stress
//! the boundary. The count is `FORCECLOSURE_STRESS_GRASPS` (default 100,000; `.ci/run`
//! asks for 1,000,000 in release mode).

mod common;

use forceclosure::sampling::stress;
use forceclosure::{analyze, batch, is_force_closure, Grasp};
use forceclosure_reference as reference;
use rand::SeedableRng;
use rayon::prelude::*;
use std::collections::BTreeMap;

fn count() -> usize {
    std::env::var("FORCECLOSURE_STRESS_GRASPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_000)
}

#[test]
fn three_finger_verdicts_match_the_reference() {
    let n = count();
    let chunk = 10_000;
    let results: Vec<BTreeMap<&'static str, [usize; 4]>> = (0..n.div_ceil(chunk))
        .into_par_iter()
        .map(|c| {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x5eed_0000 + c as u64);
            let mut tally: BTreeMap<&'static str, [usize; 4]> = BTreeMap::new();
            // Every valid grasp with its reference verdict, for the batch API below.
            let mut checked = Vec::new();
            for i in 0..chunk.min(n - c * chunk) {
                let (family, (mu, cs)) = stress::any_grasp(&mut rng, 3);
                let t = tally.entry(family).or_default();
                let contacts = [cs[0], cs[1], cs[2]];
                let Ok(g) = Grasp::from_values(mu, contacts) else {
                    // Only scaling can overflow a generated value: the rejection must be real.
                    assert!(
                        contacts.iter().flatten().any(|v| !v.is_finite()),
                        "valid numbers rejected: {mu:?} {contacts:?}"
                    );
                    t[3] += 1;
                    continue;
                };
                let fast = is_force_closure(&g);
                let exact = reference::salisbury_roth(g.cones());
                assert_eq!(
                    fast, exact,
                    "chunk {c} grasp {i} ({family}): mu = {mu:?}, contacts = {contacts:?}"
                );
                // The explained verdict and its witness, on a sample.
                if i % 16 == 0 {
                    let a = analyze(&g);
                    assert_eq!(a.force_closure, exact, "analyze: {mu:?} {contacts:?}");
                    common::check_witness(g.cones(), &a)
                        .unwrap_or_else(|e| panic!("witness: {e}: {mu:?} {contacts:?}"));
                }
                t[usize::from(!exact)] += 1;
                t[2] += 1;
                checked.push((g, exact));
            }
            // The batch API decides grasps two at a time, in a kernel of its own: each
            // verdict must be the reference's too, whichever grasp it is paired with.
            for offset in [0, 1] {
                let grasps: Vec<Grasp> = checked[offset..].iter().map(|&(g, _)| g).collect();
                let batch = batch::is_force_closure_all(&grasps);
                for (k, (&v, &(g, exact))) in batch.iter().zip(&checked[offset..]).enumerate() {
                    assert_eq!(
                        v, exact,
                        "chunk {c}, batch index {k} (offset {offset}): {g:?}"
                    );
                }
            }
            tally
        })
        .collect();
    let mut total: BTreeMap<&'static str, [usize; 4]> = BTreeMap::new();
    for r in results {
        for (k, v) in r {
            let t = total.entry(k).or_default();
            for i in 0..4 {
                t[i] += v[i];
            }
        }
    }
    println!("family           checked     true    false  overflowed");
    let mut checked = 0;
    for (k, [t, f, all, bad]) in &total {
        println!("{k:<15} {all:>8} {t:>8} {f:>8} {bad:>8}");
        checked += all;
        // Each family must produce both verdicts, or it is not stressing anything.
        assert!(*t > 0 && *f > 0, "family {k} produced only one verdict");
    }
    println!("{checked} grasps agree with the reference");
    assert!(checked as f64 >= 0.95 * n as f64);
}
