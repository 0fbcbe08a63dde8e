//! Regions on random polygons: every reported region is force closure at its corners and
//! at random grid points inside (by the exact test on edges and, on a subset, by the
//! reference's exact wrenches), maximal face by face; "impossible" has no force-closure
//! grasp on a sampled grid; "possible" returns one.

use forceclosure::synthesis::{
    box_is_force_closure, feasibility, greedy_icr, is_force_closure_on_edges, optimal_icr,
    Feasibility, Polygon,
};
use forceclosure::{EdgeContact, Friction};
mod common;

use common::reference_verdict as reference;
use rand::{Rng, SeedableRng};

/// A random star-shaped polygon (often not convex), integer or arbitrary vertices, either
/// orientation.
fn polygon(rng: &mut impl Rng) -> Polygon {
    loop {
        let n = rng.random_range(3..=9);
        let mut angles: Vec<f64> = (0..n)
            .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
            .collect();
        angles.sort_by(f64::total_cmp);
        let integer = rng.random_bool(0.5);
        let mut v: Vec<[f64; 2]> = angles
            .iter()
            .map(|a| {
                let r = rng.random_range(2.0..8.0);
                let p = [r * a.cos(), r * a.sin()];
                if integer {
                    p.map(f64::round)
                } else {
                    p
                }
            })
            .collect();
        if rng.random_bool(0.5) {
            v.reverse();
        }
        if let Ok(p) = Polygon::new(&v) {
            return p;
        }
    }
}

fn on(p: &Polygon, edges: &[usize], mu: f64) -> Vec<EdgeContact> {
    let f = Friction::new(mu).unwrap();
    edges
        .iter()
        .map(|&e| p.edge_contact(e, 0.5, f).unwrap())
        .collect()
}

fn at(edges: &[EdgeContact], s: &[f64]) -> Vec<EdgeContact> {
    edges
        .iter()
        .zip(s)
        .map(|(c, &s)| {
            EdgeContact::new(c.start(), c.end(), s, Friction::new(c.mu()).unwrap()).unwrap()
        })
        .collect()
}

/// Every grid point's verdict, by the exact test on edges, for `d <= 3` and `bits <= 5`.
fn grid_points(e: &[EdgeContact], bits: u32) -> Vec<(Vec<f64>, bool)> {
    let steps = (1u32 << bits) - 1;
    let d = e.len() as u32;
    (0..steps.pow(d))
        .map(|mut index| {
            let s: Vec<f64> = (0..d)
                .map(|_| {
                    let m = index % steps + 1;
                    index /= steps;
                    f64::from(m) / f64::from(1u32 << bits)
                })
                .collect();
            let holds = is_force_closure_on_edges(&at(e, &s));
            (s, holds)
        })
        .collect()
}

#[test]
fn regions_on_random_polygons_are_sound_and_maximal() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let bits = 5;
    let scale = f64::from(1u32 << bits);
    let (mut with_region, mut off_grid, mut impossible, mut hard) = (0, 0, 0, 0);
    for round in 0..240 {
        let p = polygon(&mut rng);
        let d = 2 + round % 4;
        let edges: Vec<usize> = (0..d).map(|_| rng.random_range(0..p.len())).collect();
        let mu = [0.0, 0.2, 0.5, 1.0, 2.0, rng.random_range(0.0..2.0)][round % 6];
        let e = on(&p, &edges, mu);
        match feasibility(&e) {
            Feasibility::Possible(witness) => {
                assert!(witness.iter().all(|&s| 0.0 < s && s < 1.0), "{witness:?}");
                assert!(
                    is_force_closure_on_edges(&at(&e, &witness)) && reference(&at(&e, &witness))
                );
                // Neither the centre nor a vertex of the box holds: the witness came from
                // the order of two zeros along an edge of the box.
                let vertex_holds = (0..1usize << d).any(|v| {
                    let s: Vec<f64> = (0..d).map(|i| (v >> i & 1) as f64).collect();
                    is_force_closure_on_edges(&at(&e, &s))
                });
                if !vertex_holds && !is_force_closure_on_edges(&at(&e, &vec![0.5; d])) {
                    hard += 1;
                }
                let Some(icr) = optimal_icr(&e, bits) else {
                    off_grid += 1;
                    if d <= 3 {
                        assert!(
                            grid_points(&e, bits).iter().all(|(_, h)| !h),
                            "{p:?} {edges:?}"
                        );
                    }
                    continue;
                };
                with_region += 1;
                assert_eq!(box_is_force_closure(&e, &icr.lower, &icr.upper), Ok(true));
                for _ in 0..10_000 {
                    let s: Vec<f64> = icr
                        .lower
                        .iter()
                        .zip(&icr.upper)
                        .map(|(&l, &u)| {
                            f64::from(rng.random_range((l * scale) as u32..=(u * scale) as u32))
                                / scale
                        })
                        .collect();
                    assert!(
                        is_force_closure_on_edges(&at(&e, &s)),
                        "{p:?} {edges:?} {s:?}"
                    );
                }
                for _ in 0..10 {
                    let s: Vec<f64> = icr
                        .lower
                        .iter()
                        .zip(&icr.upper)
                        .map(|(&l, &u)| rng.random_range(l..=u))
                        .collect();
                    assert!(reference(&at(&e, &s)), "{p:?} {edges:?} {s:?}");
                }
                // The widest box and a greedy one from its lower corner are maximal: each
                // face one step further loses the certificate.
                let greedy = greedy_icr(&e, &icr.lower, bits).unwrap();
                assert!(greedy.width <= icr.width);
                for r in [&icr, &greedy] {
                    assert_eq!(box_is_force_closure(&e, &r.lower, &r.upper), Ok(true));
                    for i in 0..d {
                        let step = 1.0 / scale;
                        if r.lower[i] - step > 0.0 {
                            let mut l = r.lower.clone();
                            l[i] -= step;
                            assert_eq!(box_is_force_closure(&e, &l, &r.upper), Ok(false));
                        }
                        if r.upper[i] + step < 1.0 {
                            let mut u = r.upper.clone();
                            u[i] += step;
                            assert_eq!(box_is_force_closure(&e, &r.lower, &u), Ok(false));
                        }
                    }
                }
            }
            Feasibility::Impossible(why) => {
                impossible += 1;
                assert_eq!(optimal_icr(&e, bits), None);
                for _ in 0..300 {
                    let s: Vec<f64> = (0..d).map(|_| rng.random_range(0.0..=1.0)).collect();
                    assert!(!is_force_closure_on_edges(&at(&e, &s)), "{why:?}: {s:?}");
                }
                for _ in 0..20 {
                    let s: Vec<f64> = (0..d).map(|_| rng.random_range(0.0..=1.0)).collect();
                    assert!(!reference(&at(&e, &s)), "{why:?}: {s:?}");
                }
                if d <= 3 {
                    assert!(grid_points(&e, bits).iter().all(|(_, h)| !h), "{why:?}");
                }
            }
            other => panic!("{other:?} on {p:?} {edges:?}"),
        }
    }
    println!("with a region {with_region}, possible off the grid {off_grid}, impossible {impossible}, witness from a box edge {hard}");
    assert!(
        with_region > 40 && impossible > 40,
        "{with_region} {impossible} {off_grid}"
    );
}

/// The widest region equals a brute-force search over every box of the grid (all pairs of
/// force-closure grid points, by the library's dual-plane test on the exact points of
/// integer polygons, a different path from the circuits on edges), widths compared
/// exactly as integers: `m^2 |t|^2`.
#[test]
fn the_widest_region_is_the_brute_force_optimum() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    let (mut compared, mut empty) = (0, 0);
    for round in 0..90 {
        let d = 2 + round % 2;
        let bits: u32 = if d == 2 {
            3 + round as u32 % 3
        } else {
            3 + round as u32 % 2
        };
        let mu = [0.25, 0.5, 1.0, 0.125, 2.0][round % 5];
        match widest_against_brute_force(&mut rng, d, bits, mu) {
            true => compared += 1,
            false => empty += 1,
        }
    }
    println!("compared {compared}, no grid point {empty}");
    assert!(compared > 40, "{compared} {empty}");
}

/// The same for four frictionless fingers, the fewest that can hold a polygon without
/// friction: each finger's two cone edges are then one force, whose circuits the tuple
/// keeps once.
#[test]
fn the_widest_frictionless_region_is_the_brute_force_optimum() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
    let (mut compared, mut empty) = (0, 0);
    for round in 0..60 {
        match widest_against_brute_force(&mut rng, 4, 2 + round % 2, 0.0) {
            true => compared += 1,
            false => empty += 1,
        }
    }
    println!("compared {compared}, no grid point {empty}");
    assert!(compared >= 10 && empty >= 10, "{compared} {empty}");
}

/// One round of the brute-force comparison on a random integer polygon and `d` random
/// edges: `true` when a region was compared, `false` when neither side found a
/// force-closure grid point.
fn widest_against_brute_force(
    rng: &mut rand_chacha::ChaCha8Rng,
    d: usize,
    bits: u32,
    mu: f64,
) -> bool {
    use forceclosure::{is_force_closure_cones, Contact, FrictionCone};
    let p = loop {
        let p = polygon(rng);
        if p.vertices()
            .iter()
            .all(|q| q.x.fract() == 0.0 && q.y.fract() == 0.0)
        {
            break p;
        }
    };
    let edges: Vec<usize> = (0..d).map(|_| rng.random_range(0..p.len())).collect();
    let e = on(&p, &edges, mu);
    let scale = f64::from(1u32 << bits);
    // The points a + s (b - a) are exact: small integers over 2^bits.
    let holds = |s: &[f64]| {
        let cones: Vec<FrictionCone> = e
            .iter()
            .zip(s)
            .map(|(c, &s)| {
                let (a, b) = (c.start(), c.end());
                let t = [b.x - a.x, b.y - a.y];
                let k = Contact::new([a.x + s * t[0], a.y + s * t[1]], [-t[1], t[0]]).unwrap();
                FrictionCone::new(k, Friction::new(mu).unwrap())
            })
            .collect();
        is_force_closure_cones(&cones)
    };
    let lengths: Vec<u128> = e
        .iter()
        .map(|c| {
            let (a, b) = (c.start(), c.end());
            ((b.x - a.x).powi(2) + (b.y - a.y).powi(2)) as u128
        })
        .collect();
    let points: Vec<Vec<u32>> = grid_points(&e, bits)
        .into_iter()
        .map(|(s, _)| s.iter().map(|&x| (x * scale) as u32).collect())
        .filter(|m: &Vec<u32>| holds(&m.iter().map(|&m| f64::from(m) / scale).collect::<Vec<_>>()))
        .collect();
    // The smallest width of [x, y] as (steps, edge); compare m |t_i| by m^2 |t_i|^2.
    let square = |(m, i): (u32, usize)| u128::from(m).pow(2) * lengths[i];
    let narrowest = |x: &[u32], y: &[u32]| {
        (0..d)
            .map(|i| (y[i] - x[i], i))
            .min_by_key(|&w| square(w))
            .unwrap()
    };
    let mut best: Option<u128> = None;
    for x in &points {
        for y in &points {
            if x.iter().zip(y).all(|(a, b)| a <= b) {
                let w = square(narrowest(x, y));
                best = Some(best.map_or(w, |b| b.max(w)));
            }
        }
    }
    match (optimal_icr(&e, bits), best) {
        (None, None) => false,
        (Some(icr), Some(best)) => {
            let m = |v: &[f64]| -> Vec<u32> { v.iter().map(|&x| (x * scale) as u32).collect() };
            let (x, y) = (m(&icr.lower), m(&icr.upper));
            assert!(
                points.contains(&x) && points.contains(&y),
                "{p:?} {edges:?}"
            );
            assert_eq!(
                square(narrowest(&x, &y)),
                best,
                "{p:?} {edges:?} mu {mu} bits {bits}"
            );
            true
        }
        (found, best) => panic!("{found:?} against {best:?} on {p:?} {edges:?}"),
    }
}

/// Translating by a dyadic vector, quarter turns, scaling by 2 and relabelling the
/// vertices change no sign of any predicate (the transforms are exact), so feasibility and
/// the widest regions come out identical; mirroring reverses the orientation, and the
/// verdict and the widest width on each tuple stay.
#[test]
fn exact_symmetries_give_the_same_regions() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(8);
    let bits = 5;
    let mut compared = 0;
    for round in 0..120 {
        let p = polygon(&mut rng);
        let v: Vec<[f64; 2]> = p.vertices().iter().map(|q| [q.x, q.y]).collect();
        let n = v.len();
        let d = 2 + round % 3;
        let edges: Vec<usize> = (0..d).map(|_| rng.random_range(0..n)).collect();
        let mu = [0.2, 0.5, 1.0][round % 3];
        let outcome = |vertices: &[[f64; 2]], edges: &[usize]| {
            let p = Polygon::new(vertices).unwrap();
            let e = on(&p, edges, mu);
            (feasibility(&e), optimal_icr(&e, bits))
        };
        let base = outcome(&v, &edges);
        let map = |t: &dyn Fn([f64; 2]) -> [f64; 2]| v.iter().map(|&q| t(q)).collect::<Vec<_>>();
        // Widths are lengths: scaling by 2 doubles them.
        let scaled_width = |(f, r): (Feasibility, Option<forceclosure::synthesis::Icr>), k: f64| {
            (
                f,
                r.map(|mut r| {
                    r.width *= k;
                    r
                }),
            )
        };
        assert_eq!(
            outcome(&map(&|[x, y]| [-y, x]), &edges),
            base,
            "{v:?} {edges:?}"
        );
        assert_eq!(
            scaled_width(outcome(&map(&|[x, y]| [2.0 * x, 2.0 * y]), &edges), 0.5),
            base
        );
        // A dyadic translation is exact on integer vertices (on others it rounds).
        if v.iter().flatten().all(|x| x.fract() == 0.0) {
            assert_eq!(outcome(&map(&|[x, y]| [x + 0.5, y - 2.25]), &edges), base);
        }
        // Relabelling: vertex i becomes vertex i + 1, so edge e becomes edge e + 1.
        let mut shifted = v.clone();
        shifted.rotate_right(1);
        let relabelled: Vec<usize> = edges.iter().map(|&e| (e + 1) % n).collect();
        assert_eq!(outcome(&shifted, &relabelled), base);
        // Mirroring: the same tuple holds or not.
        let mirrored = map(&|[x, y]| [-x, y]);
        let kind = |f: &Feasibility| matches!(f, Feasibility::Impossible(_));
        let (fm, rm) = outcome(&mirrored, &edges);
        assert_eq!(kind(&fm), kind(&base.0), "{v:?} {edges:?}");
        // The widest width does not depend on which way the edges run.
        assert_eq!(
            rm.map(|r| r.width),
            base.1.as_ref().map(|r| r.width),
            "{v:?} {edges:?}"
        );
        compared += 1;
    }
    assert_eq!(compared, 120);
}

/// The paving of two fingers on random polygons: the cells cover the square, cells said to
/// hold have force-closure corners and insides, cells said not to hold have no
/// force-closure grasp among samples, and mixed cells' witnesses are what they claim.
#[test]
fn pavings_are_exact_cell_by_cell() {
    use forceclosure::synthesis::{pave, BoxClass};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let mut seen = [0usize; 3];
    for round in 0..40 {
        let p = polygon(&mut rng);
        let edges = [rng.random_range(0..p.len()), rng.random_range(0..p.len())];
        let e = on(&p, &edges, [0.3, 0.8, 1.5][round % 3]);
        let cells = pave(&e, 4);
        let area: f64 = cells
            .iter()
            .map(|(l, u, _)| (u[0] - l[0]) * (u[1] - l[1]))
            .sum();
        assert_eq!(area, 1.0);
        for (l, u, class) in &cells {
            let inside = |rng: &mut rand_chacha::ChaCha8Rng| -> Vec<f64> {
                (0..2).map(|i| rng.random_range(l[i]..=u[i])).collect()
            };
            match class {
                BoxClass::AllForceClosure => {
                    seen[0] += 1;
                    for _ in 0..5 {
                        let s = inside(&mut rng);
                        assert!(is_force_closure_on_edges(&at(&e, &s)), "{l:?} {u:?} {s:?}");
                    }
                }
                BoxClass::NoForceClosure(_) => {
                    seen[1] += 1;
                    for _ in 0..5 {
                        let s = inside(&mut rng);
                        assert!(!is_force_closure_on_edges(&at(&e, &s)), "{l:?} {u:?} {s:?}");
                    }
                }
                BoxClass::Mixed { holds, fails } => {
                    seen[2] += 1;
                    assert!(is_force_closure_on_edges(&at(&e, holds)));
                    assert!(!is_force_closure_on_edges(&at(&e, fails)));
                }
                _ => {}
            }
        }
    }
    assert!(seen.iter().all(|&n| n > 20), "{seen:?}");
}

/// The planner on whole polygons: each witness holds on the edges as given (by
/// `Polygon::edge_contact`, which flips clockwise edges), each region is certified there,
/// a clockwise copy gives the same regions mirrored, friction per finger equal to the
/// shared one changes nothing, the ranking is by width, and bad requests are errors.
#[test]
fn the_planner_speaks_in_the_edges_as_given() {
    use forceclosure::synthesis::{plan_polygon, plan_tuple, PlanError};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
    let mut checked = 0;
    for round in 0..30 {
        let p = polygon(&mut rng);
        let v: Vec<[f64; 2]> = p.vertices().iter().map(|q| [q.x, q.y]).collect();
        let n = v.len();
        let mu = [0.3, 0.7, 1.2][round % 3];
        let f = Friction::new(mu).unwrap();
        let d = 2 + round % 2;
        let plans = plan_polygon(&p, d, &[f], 4).unwrap();
        let widths: Vec<f64> = plans
            .iter()
            .map(|q| q.icr.as_ref().map_or(-1.0, |r| r.width))
            .collect();
        assert!(widths.windows(2).all(|w| w[0] >= w[1]), "{widths:?}");
        // The reversed vertex list: edge e of the copy is edge n - 2 - e of the original,
        // run backwards (vertex i of the copy is vertex n - 1 - i).
        let mut reversed = v.clone();
        reversed.reverse();
        let q = Polygon::new(&reversed).unwrap();
        for plan in plans.iter().take(12) {
            let given = |poly: &Polygon, edges: &[usize], s: &[f64]| -> Vec<EdgeContact> {
                edges
                    .iter()
                    .zip(s)
                    .map(|(&e, &s)| poly.edge_contact(e, s, f).unwrap())
                    .collect()
            };
            if let Feasibility::Possible(w) = &plan.feasibility {
                assert!(is_force_closure_on_edges(&given(&p, &plan.edges, w)));
            }
            let same = plan_tuple(&p, &plan.edges, &vec![f; d], 4).unwrap();
            assert_eq!(&same, plan);
            let edges: Vec<usize> = plan.edges.iter().map(|&e| (2 * n - 2 - e) % n).collect();
            let mirrored = plan_tuple(&q, &edges, &[f], 4).unwrap();
            assert_eq!(
                matches!(mirrored.feasibility, Feasibility::Impossible(_)),
                matches!(plan.feasibility, Feasibility::Impossible(_))
            );
            match (&plan.icr, &mirrored.icr) {
                (Some(a), Some(b)) => {
                    assert_eq!(a.width, b.width);
                    for (poly, edges, r) in [(&p, &plan.edges, a), (&q, &edges, b)] {
                        assert!(is_force_closure_on_edges(&given(poly, edges, &r.lower)));
                        assert!(is_force_closure_on_edges(&given(poly, edges, &r.upper)));
                    }
                    checked += 1;
                }
                (None, None) => {}
                other => panic!("{other:?}"),
            }
        }
        assert_eq!(
            plan_tuple(&p, &[0, n], &[f], 4),
            Err(PlanError::NoSuchEdge {
                finger: 2,
                edge: n,
                edges: n
            })
        );
        assert_eq!(
            plan_tuple(&p, &[0, 1, 2], &[f, f], 4),
            Err(PlanError::FrictionCount { fingers: 3, got: 2 })
        );
        assert_eq!(plan_tuple(&p, &[], &[f], 4), Err(PlanError::NoFingers));
    }
    assert!(checked > 30, "{checked}");
    // Found by the planner fuzz target: on this clockwise sliver the witness sat at a
    // parameter of 1e-323, whose flip 1 - s rounds to the vertex, which does not hold.
    // Now every witness is checked in the parameters as given.
    let sliver = Polygon::new(&[[0.0, 1e-323], [0.0, 1.3125], [1e-323, 0.0]]).unwrap();
    let f = Friction::new(0.328125).unwrap();
    let plan = plan_tuple(&sliver, &[1, 0], &[f], 1).unwrap();
    match &plan.feasibility {
        Feasibility::Possible(w) => {
            let grasp: Vec<EdgeContact> = [1, 0]
                .iter()
                .zip(w)
                .map(|(&e, &s)| sliver.edge_contact(e, s, f).unwrap())
                .collect();
            assert!(is_force_closure_on_edges(&grasp), "{w:?}");
        }
        Feasibility::PossibleBetweenFloats => {}
        other => panic!("{other:?}"),
    }
}

/// A force-closure region thinner than the spacing of `f64` on every edge of the box:
/// two fingers pinching across a trapezoid, bottom edge of length 1, top of length 3, hold
/// exactly when `|s0 + 3 s2 - 2.1| < mu` (the segment between them inside both cones). With
/// `mu = 1e-20` that band crosses the box's edges at `s2 = 2.1 / 3` and `(2.1 - 1) / 3`,
/// a third of a grid step away from the nearest `f64`, and no corner or the centre holds:
/// feasibility knows a region is there and that no `f64` parameters reach it. With a
/// wider band the same search returns a grasp that holds.
#[test]
fn a_region_between_floats_on_every_edge_is_possible_between_floats() {
    let trapezoid = Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [2.1, 1.0], [-0.9, 1.0]]).unwrap();
    let on = |mu: f64, s: [f64; 2]| -> Vec<EdgeContact> {
        let f = Friction::new(mu).unwrap();
        [0, 2]
            .iter()
            .zip(s)
            .map(|(&e, s)| trapezoid.edge_contact(e, s, f).unwrap())
            .collect()
    };
    assert_eq!(
        feasibility(&on(1e-20, [0.5, 0.5])),
        Feasibility::PossibleBetweenFloats
    );
    // And so does the planner, in the parameters as given.
    let f = Friction::new(1e-20).unwrap();
    let plan = forceclosure::synthesis::plan_tuple(&trapezoid, &[0, 2], &[f], 4).unwrap();
    assert_eq!(plan.feasibility, Feasibility::PossibleBetweenFloats);
    assert!(plan.icr.is_none(), "no grid point holds: {:?}", plan.icr);
    // The same band at the nearest floats either side of the crossing on the edge s0 = 0:
    // neither holds, as the exact test says.
    let crossing = 2.1f64 / 3.0;
    for s2 in [crossing.next_down(), crossing, crossing.next_up()] {
        assert!(!is_force_closure_on_edges(&on(1e-20, [0.0, s2])), "{s2}");
    }
    match feasibility(&on(1e-3, [0.5, 0.5])) {
        Feasibility::Possible(s) => {
            assert!(is_force_closure_on_edges(&on(1e-3, [s[0], s[1]])), "{s:?}")
        }
        other => panic!("a band of width 1e-3 holds floats: {other:?}"),
    }
}

/// A polygon whose edges come in equal lengths (ties in the ranking): a regular polygon
/// of 3 to 8 sides, a rectangle, or an axis-aligned staircase of unit steps.
fn tied_polygon(rng: &mut impl Rng) -> Polygon {
    let v: Vec<[f64; 2]> = match rng.random_range(0..3) {
        0 => {
            let n = rng.random_range(3..=8);
            (0..n)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / n as f64;
                    [4.0 * a.cos(), 4.0 * a.sin()]
                })
                .collect()
        }
        1 => {
            let (w, h) = (rng.random_range(1..5) as f64, rng.random_range(1..5) as f64);
            vec![[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]]
        }
        _ => vec![
            [0.0, 0.0],
            [3.0, 0.0],
            [3.0, 1.0],
            [2.0, 1.0],
            [2.0, 2.0],
            [1.0, 2.0],
            [1.0, 3.0],
            [0.0, 3.0],
        ],
    };
    Polygon::new(&v).unwrap()
}

/// `plan_top` gives the first `k` rows of the exhaustive ranking, row for row, on 200
/// polygons (random, integer, and shapes of equal edges whose widths tie), 3 and 4
/// fingers, `k` from 1 to past the number of tuples with a region.
#[test]
fn the_top_k_are_the_first_rows_of_the_ranking() {
    use forceclosure::synthesis::{plan_polygon, plan_top};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(29);
    let (mut stopped_early, mut ties) = (0, 0);
    for round in 0..200 {
        let p = if round % 3 == 0 {
            tied_polygon(&mut rng)
        } else {
            polygon(&mut rng)
        };
        let d = 3 + round % 2;
        let f = [Friction::new([0.2, 0.5, 1.0][round % 3]).unwrap()];
        let bits = 3 + (round % 3) as u32;
        let ranked = plan_polygon(&p, d, &f, bits).unwrap();
        let held = ranked.iter().filter(|r| r.icr.is_some()).count();
        let width = |i: usize| ranked[i].icr.as_ref().map(|r| r.width);
        ties += (1..held).filter(|&i| width(i) == width(i - 1)).count();
        for k in [1, 2, 5, held, held + 3] {
            let mut planned = 0;
            let top =
                forceclosure::synthesis::plan_top_reporting(&p, d, &f, bits, k, |n| planned = n)
                    .unwrap();
            let want = &ranked[..k.min(ranked.len())];
            assert_eq!(top, want, "round {round}, k {k}, {:?}", p.vertices());
            if (planned as usize) < ranked.len() {
                stopped_early += 1;
            }
            if k <= 2 {
                assert_eq!(plan_top(&p, d, &f, bits, k).unwrap(), top);
            }
        }
    }
    // The bound did cut the search, and widths did tie.
    assert!(stopped_early > 300, "{stopped_early}");
    assert!(ties > 1000, "{ties}");
}
