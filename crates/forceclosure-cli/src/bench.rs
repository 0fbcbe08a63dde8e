//! `forceclosure bench`: times the exact test against the reference and the cost floor.

use crate::input::contacts_of;
use anyhow::{bail, Result};
use forceclosure::{batch, predicates, FrictionCone, Grasp};
use forceclosure_reference as reference;
use std::fmt::Write as _;
use std::hint::black_box;
use std::io::Write as _;
use std::time::Instant;

/// The reference is about a hundred times slower; it is timed on this many grasps at most.
const REFERENCE_SUBSET: usize = 20_000;

/// The median of some figures.
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Median of `rounds` timings of `f`, in nanoseconds per item.
fn median_ns(rounds: usize, items: usize, mut f: impl FnMut() -> u64) -> (f64, u64) {
    let mut times = Vec::with_capacity(rounds);
    let mut check = 0;
    for _ in 0..rounds {
        let t = Instant::now();
        check = black_box(f());
        times.push(t.elapsed().as_nanos() as f64 / items as f64);
    }
    (median(times), check)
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
fn best_us(cones: &[FrictionCone], reps: usize) -> f64 {
    (0..reps)
        .map(|_| {
            let t = Instant::now();
            black_box(forceclosure::is_force_closure_cones(black_box(cones)));
            t.elapsed().as_secs_f64() * 1e6
        })
        .fold(f64::INFINITY, f64::min)
}

/// Timings of the grasps that miss the `f64` filter, one call at a time.
struct FallbackTimes {
    grasps: usize,
    /// Microseconds, sorted, of the grasps that missed the filter.
    times: Vec<f64>,
    /// Which grasp (index into the measured sequence) was slowest.
    slowest: Option<usize>,
    /// Big-integer evaluations in one call of each grasp, summed.
    big: u64,
}

impl FallbackTimes {
    fn measure<'a>(grasps: impl Iterator<Item = &'a [FrictionCone]>) -> FallbackTimes {
        let (mut n, mut big) = (0, 0);
        let mut timed: Vec<(f64, usize, &[FrictionCone])> = Vec::new();
        for (i, cones) in grasps.enumerate() {
            n += 1;
            let (misses, bigs) = (predicates::filter_misses(), predicates::exact_evaluations());
            forceclosure::is_force_closure_cones(cones);
            big += predicates::exact_evaluations() - bigs;
            if predicates::filter_misses() > misses {
                timed.push((best_us(cones, 3), i, cones));
            }
        }
        // A single slow timing is as likely an interrupt as a slow grasp: time the slowest
        // percent again, best of twenty.
        timed.sort_by(|a, b| a.0.total_cmp(&b.0));
        let again = (timed.len() / 100).max(20).min(timed.len());
        let start = timed.len() - again;
        for (t, _, cones) in &mut timed[start..] {
            *t = best_us(cones, 20);
        }
        timed.sort_by(|a, b| a.0.total_cmp(&b.0));
        FallbackTimes {
            grasps: n,
            times: timed.iter().map(|t| t.0).collect(),
            slowest: timed.last().map(|t| t.1),
            big,
        }
    }

    fn quantile(&self, q: f64) -> f64 {
        let at = ((self.times.len() as f64 - 1.0) * q).round() as usize;
        self.times.get(at).copied().unwrap_or(0.0)
    }

    /// One line of figures; `name` says which grasp was slowest.
    fn summary(&self, name: impl Fn(usize) -> String) -> String {
        format!(
            "{} miss the f64 filter: median {:.1} us, p99 {:.1} us, slowest {:.1} us{}; {} big-integer evaluations",
            self.times.len(),
            self.quantile(0.5),
            self.quantile(0.99),
            self.quantile(1.0),
            self.slowest.map_or(String::new(), |i| format!(" ({})", name(i))),
            self.big
        )
    }
}

/// `check` on a whole file against the library's batch on its valid grasps, both on one
/// thread in the same run: what reading, validating and writing cost beside the verdicts.
struct CheckTimes {
    rows: u64,
    /// `check` on one thread, file to a sink, ns a row (median of three).
    check_ns: f64,
    /// `batch::is_force_closure_all` on the valid grasps, ns a grasp (median of three).
    batch_ns: f64,
}

impl CheckTimes {
    fn measure(path: &str, items: &[NamedCones]) -> Result<CheckTimes> {
        use anyhow::Context as _;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(1)
            .build()
            .context("cannot start a thread")?;
        let format = crate::input::Format::from_path(path).unwrap_or(crate::input::Format::Csv);
        let (mut check, mut rows) = (Vec::new(), 0);
        for _ in 0..3 {
            let file = std::fs::File::open(path).with_context(|| format!("cannot open {path}"))?;
            let t = Instant::now();
            let s = pool.install(|| {
                crate::check::run(
                    file,
                    None,
                    format,
                    std::io::sink(),
                    format,
                    Default::default(),
                )
            })?;
            check.push(t.elapsed().as_secs_f64());
            rows = s.rows();
        }
        let cones: Vec<&crate::input::Cones> = items.iter().map(|(_, c)| c).collect();
        let (batch_ns, _) = median_ns(3, cones.len().max(1), || {
            checksum(batch::is_force_closure_all(black_box(&cones)).into_iter())
        });
        Ok(CheckTimes {
            rows,
            check_ns: median(check) * 1e9 / rows.max(1) as f64,
            batch_ns,
        })
    }
}

/// A grasp read from a file, with its id.
type NamedCones = (crate::input::Id, crate::input::Cones);

/// The valid grasps of a file `check` can read, and how many rows were not valid grasps.
fn read_cones(path: &str) -> Result<(Vec<NamedCones>, usize)> {
    use anyhow::Context as _;
    let format = crate::input::Format::from_path(path).unwrap_or(crate::input::Format::Csv);
    let file = std::fs::File::open(path).with_context(|| format!("cannot open {path}"))?;
    let mut records = crate::input::Records::new(file, format)?;
    let (mut items, mut skipped) = (Vec::new(), 0);
    while let Some(r) = records.next_record()? {
        match r.cones {
            Ok(cones) => items.push((r.id, cones)),
            Err(_) => skipped += 1,
        }
    }
    Ok((items, skipped))
}

fn checksum(v: impl Iterator<Item = bool>) -> u64 {
    v.enumerate().fold(0xcbf2_9ce4_8422_2325u64, |h, (i, b)| {
        (h ^ (i as u64 * 2 + u64::from(b))).wrapping_mul(0x100_0000_01b3)
    })
}

/// Generates `n` grasps from `seed`, times every method, prints text or one JSON object,
/// and fails if the exact methods disagree.
pub fn run(n: usize, seed: u64, json: bool, data: Option<&str>) -> Result<()> {
    if n == 0 {
        bail!("--grasps must be at least 1");
    }
    let grasps = forceclosure::sampling::random_grasps(n, seed);
    let subset = &grasps[..n.min(REFERENCE_SUBSET)];

    // The test, its floor and the one-thread batch API in alternating rounds, so that a
    // busy spell of the machine weighs on all three; the ratios are the medians of the
    // rounds' own ratios.
    let (mut dual, mut floor, mut ratios) = (Vec::new(), Vec::new(), Vec::new());
    let (mut one_thread, mut batch_ratios) = (Vec::new(), Vec::new());
    let (mut dual_sum, mut batch_sum) = (0, 0);
    for _ in 0..7 {
        let (d, sum) = median_ns(1, n, || {
            checksum(
                grasps
                    .iter()
                    .map(|g| forceclosure::is_force_closure(black_box(g))),
            )
        });
        let (f, _) = median_ns(1, n, || {
            grasps
                .iter()
                .map(|g| float_floor(black_box(g)))
                .sum::<f64>()
                .to_bits()
        });
        let (b, sum_b) = median_ns(1, n, || {
            checksum(batch::is_force_closure_all(black_box(&grasps)).into_iter())
        });
        (dual_sum, batch_sum) = (sum, sum_b);
        ratios.push(d / f);
        batch_ratios.push(b / f);
        dual.push(d);
        floor.push(f);
        one_thread.push(b);
    }
    let (dual_ns, floor_ns, dual_over_floor) = (median(dual), median(floor), median(ratios));
    let (batch_ns, batch_over_floor) = (median(one_thread), median(batch_ratios));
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
    let agree = hull_sum == subset_dual && par_sum == dual_sum && batch_sum == dual_sum;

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
    let hard = forceclosure::sampling::hard_cases(subset);
    let hard_agree = hard
        .iter()
        .all(|g| forceclosure::is_force_closure(g) == reference::salisbury_roth(g.cones()));
    let agree = agree && hard_agree;
    let hard = FallbackTimes::measure(hard.iter().map(|g| g.cones().as_slice()));
    let data = data
        .map(|path| {
            let (items, skipped) = read_cones(path)?;
            let times = FallbackTimes::measure(items.iter().map(|(_, c)| c.as_slice()));
            let check = CheckTimes::measure(path, &items)?;
            anyhow::Ok((path, items, skipped, times, check))
        })
        .transpose()?;
    // The minimal friction coefficient and the quality measures, on a few grasps.
    let few = &grasps[..n.min(1000)];
    let min_mu = MinMuTimes::measure(few.iter().map(|g| contacts_of(g.cones())));
    let hard_contacts = forceclosure::sampling::hard_cases(few);
    let min_mu_hard = MinMuTimes::measure(hard_contacts.iter().map(|g| contacts_of(g.cones())));
    let t = Instant::now();
    for g in few {
        black_box(forceclosure::quality::quality(
            g.cones(),
            Default::default(),
        ));
    }
    let quality_us = t.elapsed().as_secs_f64() * 1e6 / few.len() as f64;
    let spatial = SpatialTimes::measure(n.min(20_000), seed);
    // The spatial L1 quality (a 6D hull a grasp), on the first few spatial grasps.
    let spatial_few = forceclosure::sampling::random_spatial_grasps(n.clamp(1, 100), 4, 8, seed);
    use forceclosure::spatial::{quality as sq, SpatialContact};
    // Milliseconds of one call of `f` on a grasp, and their median over `spatial_few`.
    fn ms<T>(g: &[SpatialContact], f: impl Fn(&[SpatialContact]) -> T) -> f64 {
        let t = Instant::now();
        black_box(f(black_box(g)));
        t.elapsed().as_secs_f64() * 1e3
    }
    let median_ms = |f: &dyn Fn(&[SpatialContact]) -> f64| {
        let mut times: Vec<f64> = spatial_few.iter().map(|g| ms(g, f)).collect();
        times.sort_by(f64::total_cmp);
        median(times)
    };
    let spatial_quality_ms = median_ms(&|g| sq::quality(g, &Default::default()).epsilon_l1);
    // The epsilons alone (hulls grown towards the origin only): on the same grasps, and
    // the L1 one on a grasp of 100 contacts x 8 rays, where it leaves most of the hull
    // unbuilt.
    let spatial_epsilon_ms = median_ms(&|g| sq::epsilon_l1(g, &Default::default()));
    let spatial_linf_ms = median_ms(&|g| sq::epsilon_linf(g, &Default::default()));
    let many = forceclosure::sampling::random_spatial_grasps(1, 100, 8, seed);
    let epsilon_100_ms = many.first().map_or(f64::NAN, |g| {
        ms(g, |g| sq::epsilon_l1(g, &Default::default()))
    });
    let mut out = String::new();
    if json {
        writeln!(
            out,
            "{}",
            serde_json::json!({
                "dual_plane_ns": dual_ns,
                "wrench_hull_ns": hull_ns,
                "float_floor_ns": floor_ns,
                "batch_ns": batch_ns,
                "batch_parallel_ns": par_ns,
                "dual_over_floor": dual_over_floor,
                "hull_over_dual": hull_ns / dual_ns,
                "fallback_rate": fallback_rate,
                "agree": agree && spatial.agree,
                "grasps": n,
                "spatial_median_us": spatial.median_us,
                "spatial_p99_us": spatial.p99_us,
                "spatial_fallback_rate": spatial.fallback_rate,
                "spatial_exact_median_us": spatial.exact_median_us,
                "spatial_quality_median_ms": spatial_quality_ms,
                "spatial_epsilon_median_ms": spatial_epsilon_ms,
                "spatial_epsilon_100x8_ms": epsilon_100_ms,
                "spatial_epsilon_linf_median_ms": spatial_linf_ms,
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
            "  batch           {batch_ns:>10.1}   is_force_closure_all (two grasps a kernel pass)"
        )?;
        writeln!(
            out,
            "  batch_parallel  {par_ns:>10.1}   par_is_force_closure_all, {} threads",
            rayon::current_num_threads()
        )?;
        writeln!(
            out,
            "  dual / floor    {dual_over_floor:>10.2}   median of seven rounds' ratios (the three alternate)"
        )?;
        writeln!(
            out,
            "  batch / floor   {batch_over_floor:>10.2}   the same for the one-thread batch"
        )?;
        writeln!(out, "  hull / dual     {:>10.1}", hull_ns / dual_ns)?;
        writeln!(
            out,"  exact fallback  {fallback_rate:>10.2e}   of grasps ({fallbacks}); slowest such call {:.1} us", slowest_ns / 1000.0)?;
        writeln!(
            out,
            "  hard cases      {:>10}   grasps (the reference's first grasps on integer grids, and with mu times 2^-1070); {}",
            hard.grasps,
            hard.summary(|i| format!("hard case {i}"))
        )?;
        if let Some((path, items, skipped, times, check)) = &data {
            writeln!(
                out,
                "  {path}: {} grasps ({skipped} rows skipped as invalid); {}",
                times.grasps,
                times.summary(|i| items[i].0.to_string())
            )?;
            writeln!(
                out,
                "  check           {:>10.1}   ns a row, one thread ({:.2} million rows a second; {} rows, to a sink); the batch on its valid grasps {:.1} ns a grasp; check / batch {:.1}",
                check.check_ns,
                1e3 / check.check_ns,
                check.rows,
                check.batch_ns,
                check.check_ns / check.batch_ns
            )?;
        }
        writeln!(
            out,
            "  verdicts agree  {agree:>10}   (random and hard cases against the reference)"
        )?;
        for (name, m) in [("random", &min_mu), ("hard cases", &min_mu_hard)] {
            writeln!(
                out,
                "  min_friction    {:>10.2}   us median, p99 {:.2}, {name} ({} grasps); bisection {:.2} / {:.2}; {:.0}x / {:.0}x one verdict ({:.0} ns); slower than the bisection on {}",
                m.median[0], m.p99[0], m.grasps, m.median[1], m.p99[1],
                m.median[0] * 1e3 / dual_ns, m.p99[0] * 1e3 / dual_ns, dual_ns, m.slower
            )?;
        }
        writeln!(
            out,
            "  quality         {quality_us:>10.1}   us per grasp (both epsilons, first {} grasps)",
            few.len()
        )?;
        writeln!(
            out,
            "  spatial         {:>10.2}   us median, p99 {:.2}: spatial::is_force_closure, {} random grasps of 4 contacts x 8 tangents ({} force closure); the floating-point stage declines {:.2e} of them; the exact simplex alone {:.0} us median (first {}), agreeing: {}",
            spatial.median_us,
            spatial.p99_us,
            spatial.grasps,
            spatial.positives,
            spatial.fallback_rate,
            spatial.exact_median_us,
            spatial.exact_grasps,
            spatial.agree
        )?;
        writeln!(
            out,
            "  spatial quality {spatial_quality_ms:>10.2}   ms median: spatial::quality::quality (L1 and L-infinity epsilons and the L1 volume), first {} of those grasps",
            spatial_few.len()
        )?;
        writeln!(
            out,
            "  spatial epsilon {spatial_epsilon_ms:>10.2}   ms median: spatial::quality::epsilon_l1 alone (the hull grown towards the origin), the same grasps; {epsilon_100_ms:.0} ms for one grasp of 100 contacts x 8",
        )?;
        writeln!(
            out,
            "  spatial linf    {spatial_linf_ms:>10.2}   ms median: spatial::quality::epsilon_linf alone (the Minkowski sum grown from support points), the same grasps",
        )?;
    }
    std::io::stdout().write_all(out.as_bytes())?;
    if !agree {
        bail!("the dual-plane test and the reference disagree");
    }
    if !spatial.agree {
        bail!("the spatial test and its exact simplex disagree");
    }
    Ok(())
}

/// Minimal friction timed grasp by grasp, the structural search (`[0]`) against the
/// bisection it replaced (`[1]`), alternating, in microseconds; they must agree.
struct MinMuTimes {
    grasps: usize,
    median: [f64; 2],
    p99: [f64; 2],
    /// Grasps where the search took longer than the bisection.
    slower: usize,
}

impl MinMuTimes {
    fn measure(grasps: impl Iterator<Item = Vec<forceclosure::Contact>>) -> MinMuTimes {
        use forceclosure::friction::{min_friction, min_friction_by_bisection};
        let (mut fast, mut slow, mut slower) = (Vec::new(), Vec::new(), 0);
        for c in grasps {
            let t = Instant::now();
            let a = black_box(min_friction(&c));
            let f = t.elapsed().as_secs_f64() * 1e6;
            let t = Instant::now();
            let b = black_box(min_friction_by_bisection(&c));
            let s = t.elapsed().as_secs_f64() * 1e6;
            assert_eq!(
                a, b,
                "minimal friction: the search and the bisection disagree on {c:?}"
            );
            slower += usize::from(f > s);
            fast.push(f);
            slow.push(s);
        }
        let q = |v: &mut Vec<f64>, p: f64| {
            v.sort_by(f64::total_cmp);
            v.get(((v.len().max(1) - 1) as f64 * p).round() as usize)
                .copied()
                .unwrap_or(0.0)
        };
        MinMuTimes {
            grasps: fast.len(),
            median: [q(&mut fast, 0.5), q(&mut slow, 0.5)],
            p99: [q(&mut fast, 0.99), q(&mut slow, 0.99)],
            slower,
        }
    }
}

/// `forceclosure bench --plan`: the planner's rate (exact feasibility, the widest region on
/// the grid of 2^-10, the centre's quality) on random tuples of regular polygons, one
/// thread, beside a greedy region from the same lower corner (the search the widest
/// replaced, timed in the same run), and every triple of the 100-gon in one pass.
pub fn run_plan(seed: u64, json: bool) -> Result<()> {
    use forceclosure::sampling::{random_edge_tuples, regular_polygon};
    use forceclosure::synthesis::{edge_tuples, greedy_icr, plan_tuple, Feasibility};
    let f = forceclosure::Friction::new(0.3)?;
    let bits = 10;
    let mut rows = Vec::new();
    let mut out = String::new();
    for n in [16, 64, 100] {
        let polygon = regular_polygon(n);
        for fingers in [3, 4] {
            let tuples = random_edge_tuples(n, fingers, 2000, seed);
            let t = Instant::now();
            let plans: Vec<_> = tuples
                .iter()
                .map(|e| plan_tuple(&polygon, e, &[f], bits))
                .collect::<Result<_, _>>()?;
            let widest_s = t.elapsed().as_secs_f64();
            let seeded: Vec<(Vec<forceclosure::EdgeContact>, Vec<f64>)> = plans
                .iter()
                .filter_map(|p| {
                    let icr = p.icr.as_ref()?;
                    let e = p
                        .edges
                        .iter()
                        .map(|&i| polygon.edge_contact(i, 0.5, f))
                        .collect::<Result<Vec<_>, _>>()
                        .ok()?;
                    Some((e, icr.lower.clone()))
                })
                .collect();
            let t = Instant::now();
            for (e, seed) in &seeded {
                black_box(greedy_icr(e, seed, bits)?);
            }
            let greedy_s = t.elapsed().as_secs_f64();
            let held = plans.iter().filter(|p| p.icr.is_some()).count();
            let impossible = plans
                .iter()
                .filter(|p| matches!(p.feasibility, Feasibility::Impossible(_)))
                .count();
            let rate = tuples.len() as f64 / widest_s;
            let greedy_us = greedy_s / seeded.len().max(1) as f64 * 1e6;
            writeln!(
                out,
                "{n:>3}-gon {fingers} fingers  {rate:>9.0} tuples/s  ({:.1} us/tuple; {held} with a region, {impossible} impossible of {}; greedy box alone {greedy_us:.1} us)",
                widest_s / tuples.len() as f64 * 1e6,
                tuples.len()
            )?;
            rows.push(serde_json::json!({
                "polygon": n, "fingers": fingers, "tuples": tuples.len(),
                "tuples_per_s": rate, "with_region": held, "impossible": impossible,
                "greedy_us": greedy_us,
            }));
        }
    }
    let polygon = regular_polygon(100);
    let t = Instant::now();
    let mut ranked = Vec::new();
    for e in edge_tuples(100, 3) {
        ranked.push(plan_tuple(&polygon, &e, &[f], bits)?);
    }
    let all_s = t.elapsed().as_secs_f64();
    let count = ranked.len();
    let held = ranked.iter().filter(|p| p.icr.is_some()).count();
    writeln!(
        out,
        "every triple of the 100-gon: {count} tuples in {all_s:.1} s on one thread ({held} with a region)"
    )?;
    // `plan --top 10` against that exhaustive pass (the same rows, checked), and on
    // outlines too big to plan whole: regular and wavy 200- and 1,000-gons.
    let width = |p: &forceclosure::synthesis::TuplePlan| p.icr.as_ref().map_or(-1.0, |r| r.width);
    ranked.sort_by(|a, b| width(b).total_cmp(&width(a)));
    let one_thread = rayon::ThreadPoolBuilder::new().num_threads(1).build()?;
    let mut tops = Vec::new();
    let wavy = |n: usize| {
        let vertices: Vec<[f64; 2]> = (0..n)
            .map(|i| {
                let a = std::f64::consts::TAU * i as f64 / n as f64;
                let r = 100.0 + 3.0 * (7.0 * a).sin() + 0.5 * (31.0 * a).cos();
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        forceclosure::synthesis::Polygon::new(&vertices)
    };
    let cases = [
        ("regular 100-gon", regular_polygon(100), 3),
        ("regular 200-gon", regular_polygon(200), 4),
        ("wavy 200-gon", wavy(200)?, 4),
        ("regular 1000-gon", regular_polygon(1000), 3),
        ("wavy 1000-gon", wavy(1000)?, 3),
    ];
    for (name, polygon, fingers) in &cases {
        let mut planned = 0;
        let t = Instant::now();
        let top = one_thread.install(|| {
            forceclosure::synthesis::plan_top_reporting(polygon, *fingers, &[f], bits, 10, |n| {
                planned = n
            })
        })?;
        let top_s = t.elapsed().as_secs_f64();
        let total =
            (0..*fingers as u128).fold(1u128, |c, i| c * (polygon.len() as u128 + i) / (i + 1));
        let same = (polygon.len() == 100).then(|| top == ranked[..10]);
        if same == Some(false) {
            bail!("plan_top and the exhaustive ranking disagree on the 100-gon");
        }
        let versus = match same {
            Some(_) => format!(
                ", the exhaustive ranking's first 10 rows ({:.0}x faster than planning every tuple)",
                all_s / top_s
            ),
            None => String::new(),
        };
        writeln!(
            out,
            "--top 10 of the {name}, {fingers} fingers: {:.3} s on one thread, {planned} of {total} tuples planned{versus}",
            top_s
        )?;
        tops.push(serde_json::json!({
            "polygon": name, "fingers": fingers, "seconds": top_s, "planned": planned,
            "tuples": total as f64, "equals_ranking": same,
        }));
    }
    let mut stdout = std::io::stdout().lock();
    if json {
        let all = serde_json::json!({"tuples": count, "seconds": all_s, "with_region": held});
        writeln!(
            stdout,
            "{}",
            serde_json::json!({"plan": rows, "all_triples_100_gon": all, "top_10": tops})
        )?;
    } else {
        write!(stdout, "{out}")?;
    }
    Ok(())
}

/// `spatial::is_force_closure` timed grasp by grasp on random grasps of four contacts of
/// eight tangents ("Grasps in space"), how often its floating-point stage declines, and
/// the exact simplex alone on the first few, which must agree.
struct SpatialTimes {
    grasps: usize,
    positives: usize,
    median_us: f64,
    p99_us: f64,
    fallback_rate: f64,
    exact_grasps: usize,
    exact_median_us: f64,
    agree: bool,
}

impl SpatialTimes {
    fn measure(n: usize, seed: u64) -> SpatialTimes {
        use forceclosure::spatial::{decide_in_floating_point, explain, is_force_closure};
        let grasps = forceclosure::sampling::random_spatial_grasps(n.max(1), 4, 8, seed);
        let mut times = Vec::with_capacity(grasps.len());
        let mut verdicts = Vec::with_capacity(grasps.len());
        for g in &grasps {
            let t = Instant::now();
            verdicts.push(is_force_closure(black_box(g)));
            times.push(t.elapsed().as_secs_f64() * 1e6);
        }
        let declined = grasps
            .iter()
            .filter(|g| decide_in_floating_point(g).is_none())
            .count();
        let exact_grasps = grasps.len().min(200);
        let mut exact_times = Vec::with_capacity(exact_grasps);
        let mut agree = true;
        for (g, &v) in grasps.iter().zip(&verdicts).take(exact_grasps) {
            let t = Instant::now();
            let e = explain(black_box(g));
            exact_times.push(t.elapsed().as_secs_f64() * 1e6);
            agree &= e.force_closure == v;
        }
        times.sort_by(f64::total_cmp);
        let p99 = times[(times.len() * 99 / 100).min(times.len() - 1)];
        SpatialTimes {
            grasps: grasps.len(),
            positives: verdicts.iter().filter(|&&v| v).count(),
            median_us: median(times),
            p99_us: p99,
            fallback_rate: declined as f64 / grasps.len() as f64,
            exact_grasps,
            exact_median_us: median(exact_times),
            agree,
        }
    }
}
