//! `forceclosure bench`: times the exact test against the reference and the cost floor.

use crate::input::contacts_of;
use anyhow::{bail, Result};
use forceclosure::{batch, predicates, reference, Grasp};
use std::fmt::Write as _;
use std::hint::black_box;
use std::io::Write as _;
use std::time::Instant;

/// The reference is about a hundred times slower; it is timed on this many grasps at most.
const REFERENCE_SUBSET: usize = 20_000;

/// Median of `rounds` timings of `f`, in nanoseconds per item.
fn median_ns(rounds: usize, items: usize, mut f: impl FnMut() -> u64) -> (f64, u64) {
    let mut times = Vec::with_capacity(rounds);
    let mut check = 0;
    for _ in 0..rounds {
        let t = Instant::now();
        check = black_box(f());
        times.push(t.elapsed().as_nanos() as f64 / items as f64);
    }
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], check)
}

/// The floor: the six primitive wrenches and the eight determinants that take one edge
/// of each contact, in plain f64, no filter and no decision.
fn float_floor(g: &Grasp) -> f64 {
    let mut w = [[0.0f64; 3]; 6];
    for (i, k) in g.cones().iter().enumerate() {
        let (c, n, mu) = (k.contact().point(), k.contact().normal(), k.mu());
        for (s, sign) in [1.0, -1.0].into_iter().enumerate() {
            let (ex, ey) = (n.x - sign * mu * n.y, n.y + sign * mu * n.x);
            w[2 * i + s] = [ex, ey, c.x * ey - c.y * ex];
        }
    }
    let det = |a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]| {
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0])
    };
    let mut acc = 0.0;
    for i in 0..2 {
        for j in 2..4 {
            for k in 4..6 {
                acc += det(&w[i], &w[j], &w[k]);
            }
        }
    }
    acc
}

/// The fastest of `reps` timings of one call, in microseconds.
fn best_us(g: &Grasp, reps: usize) -> f64 {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            black_box(forceclosure::is_force_closure(black_box(g)));
            t.elapsed().as_secs_f64() * 1e6
        })
        .fold(f64::INFINITY, f64::min)
}

fn checksum(v: impl Iterator<Item = bool>) -> u64 {
    v.enumerate().fold(0xcbf2_9ce4_8422_2325u64, |h, (i, b)| {
        (h ^ (i as u64 * 2 + u64::from(b))).wrapping_mul(0x100_0000_01b3)
    })
}

/// Generates `n` grasps from `seed`, times every method, prints text or one JSON object,
/// and fails if the exact methods disagree.
pub fn run(n: usize, seed: u64, json: bool) -> Result<()> {
    if n == 0 {
        bail!("--grasps must be at least 1");
    }
    let grasps = forceclosure::sampling::random_grasps(n, seed);
    let subset = &grasps[..n.min(REFERENCE_SUBSET)];

    let (dual_ns, dual_sum) = median_ns(5, n, || {
        checksum(
            grasps
                .iter()
                .map(|g| forceclosure::is_force_closure(black_box(g))),
        )
    });
    let (floor_ns, _) = median_ns(5, n, || {
        grasps
            .iter()
            .map(|g| float_floor(black_box(g)))
            .sum::<f64>()
            .to_bits()
    });
    let (par_ns, par_sum) = median_ns(5, n, || {
        checksum(batch::par_is_force_closure_all(&grasps).into_iter())
    });
    let (hull_ns, hull_sum) = median_ns(3, subset.len(), || {
        checksum(
            subset
                .iter()
                .map(|g| reference::salisbury_roth(black_box(g).cones())),
        )
    });
    let subset_dual = checksum(subset.iter().map(forceclosure::is_force_closure));
    let agree = hull_sum == subset_dual && par_sum == dual_sum;

    // The exact-fallback rate (grasps with a sign the f64 filter could not decide) and the
    // slowest fallback, in a pass of its own.
    let (mut fallbacks, mut slowest_ns, mut positives) = (0usize, 0f64, 0usize);
    for g in &grasps {
        let before = predicates::filter_misses();
        let t = Instant::now();
        let v = forceclosure::is_force_closure(g);
        let dt = t.elapsed().as_nanos() as f64;
        positives += usize::from(v);
        if predicates::filter_misses() > before {
            fallbacks += 1;
            slowest_ns = slowest_ns.max(dt);
        }
    }
    let fallback_rate = fallbacks as f64 / n as f64;
    let hard = hard_cases(subset);
    let hard_agree = hard
        .iter()
        .all(|g| forceclosure::is_force_closure(g) == reference::salisbury_roth(g.cones()));
    let agree = agree && hard_agree;
    let big_before = predicates::exact_evaluations();
    let mut hard_us: Vec<(f64, &Grasp)> = hard
        .iter()
        .filter_map(|g| {
            let before = predicates::filter_misses();
            let t = best_us(g, 3);
            (predicates::filter_misses() > before).then_some((t, g))
        })
        .collect();
    // Three timings a grasp: a third of the big-integer evaluations is one call each.
    let hard_big = (predicates::exact_evaluations() - big_before) / 3;
    // A single slow timing is as likely an interrupt as a slow grasp: time the slowest
    // percent again, best of twenty.
    hard_us.sort_by(|a, b| a.0.total_cmp(&b.0));
    let again = (hard_us.len() / 100).max(20).min(hard_us.len());
    let start = hard_us.len() - again;
    for (t, g) in &mut hard_us[start..] {
        *t = best_us(g, 20);
    }
    let mut hard_us: Vec<f64> = hard_us.into_iter().map(|(t, _)| t).collect();
    hard_us.sort_by(f64::total_cmp);
    let quantile = |q: f64| {
        hard_us
            .get(((hard_us.len() as f64 - 1.0) * q).round() as usize)
            .copied()
            .unwrap_or(0.0)
    };
    // The minimal friction coefficient and the quality measures, on a few grasps.
    let few = &grasps[..n.min(1000)];
    let t = Instant::now();
    for g in few {
        black_box(forceclosure::friction::min_friction(&contacts_of(
            g.cones(),
        )));
    }
    let min_mu_us = t.elapsed().as_secs_f64() * 1e6 / few.len() as f64;
    let t = Instant::now();
    for g in few {
        black_box(forceclosure::quality::quality(
            g.cones(),
            Default::default(),
        ));
    }
    let quality_us = t.elapsed().as_secs_f64() * 1e6 / few.len() as f64;
    let mut out = String::new();
    if json {
        writeln!(
            out,
            "{}",
            serde_json::json!({
                "dual_plane_ns": dual_ns,
                "wrench_hull_ns": hull_ns,
                "float_floor_ns": floor_ns,
                "batch_parallel_ns": par_ns,
                "dual_over_floor": dual_ns / floor_ns,
                "hull_over_dual": hull_ns / dual_ns,
                "fallback_rate": fallback_rate,
                "agree": agree,
                "grasps": n,
            })
        )?;
    } else {
        writeln!(
            out,"{n} random grasps (seed {seed}), {positives} force closure; single thread unless noted, median ns per grasp")?;
        writeln!(
            out,
            "  dual_plane      {dual_ns:>10.1}   is_force_closure (exact)"
        )?;
        writeln!(
            out,
            "  wrench_hull     {hull_ns:>10.1}   Salisbury-Roth exact reference (first {} grasps)",
            subset.len()
        )?;
        writeln!(
            out,"  float_floor     {floor_ns:>10.1}   6 wrenches + 8 determinants in plain f64, no decision")?;
        writeln!(
            out,
            "  batch_parallel  {par_ns:>10.1}   par_is_force_closure_all, {} threads",
            rayon::current_num_threads()
        )?;
        writeln!(out, "  dual / floor    {:>10.2}", dual_ns / floor_ns)?;
        writeln!(out, "  hull / dual     {:>10.1}", hull_ns / dual_ns)?;
        writeln!(
            out,"  exact fallback  {fallback_rate:>10.2e}   of grasps ({fallbacks}); slowest such call {:.1} us", slowest_ns / 1000.0)?;
        writeln!(
            out,
            "  hard cases      {:>10}   grasps (the reference's first grasps on integer grids, and with mu times 2^-1070); {} miss the f64 filter: median {:.1} us, p99 {:.1} us, slowest {:.1} us; {} big-integer evaluations",
            hard.len(),
            hard_us.len(),
            quantile(0.5),
            quantile(0.99),
            quantile(1.0),
            hard_big
        )?;
        writeln!(
            out,
            "  verdicts agree  {agree:>10}   (random and hard cases against the reference)"
        )?;
        writeln!(
            out,
            "  min_friction    {min_mu_us:>10.1}   us per grasp (first {} grasps)",
            few.len()
        )?;
        writeln!(
            out,
            "  quality         {quality_us:>10.1}   us per grasp (both epsilons, first {} grasps)",
            few.len()
        )?;
    }
    std::io::stdout().write_all(out.as_bytes())?;
    if !agree {
        bail!("the dual-plane test and the reference disagree");
    }
    Ok(())
}

/// Grasps where the filter cannot decide: each grasp rounded to an integer grid with
/// `mu` in quarters (exact degeneracies), and each with `mu` scaled by `2^-1070` (edges that
/// round in `f64`, signs spanning every exponent).
fn hard_cases(grasps: &[Grasp]) -> Vec<Grasp> {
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

/// Writes `n` seeded random grasps as CSV in the data-set layout, in chunks so that memory
/// stays bounded. `f64` values print in their shortest round-trip form.
pub fn sample(n: usize, seed: u64, mut out: impl std::io::Write) -> Result<()> {
    use rand::SeedableRng;
    writeln!(out, "id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y")?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut line = String::new();
    let mut i = 0;
    while i < n {
        let Ok(g) = forceclosure::sampling::random_grasp(&mut rng) else {
            continue;
        };
        line.clear();
        write!(line, "s{i},{:?}", g.mu())?;
        for k in g.cones() {
            let (p, m) = (k.contact().point(), k.contact().normal());
            write!(line, ",{:?},{:?},{:?},{:?}", p.x, p.y, m.x, m.y)?;
        }
        writeln!(out, "{line}")?;
        i += 1;
    }
    out.flush()?;
    Ok(())
}
