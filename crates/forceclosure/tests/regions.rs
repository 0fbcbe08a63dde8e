//! Regions on random polygons: every reported region is force closure at its corners and
//! at random grid points inside (by the exact test on edges and, on a subset, by the
//! reference's exact wrenches), maximal face by face; "impossible" has no force-closure
//! grasp on a sampled grid; "possible" returns one.

use forceclosure::synthesis::{
    box_is_force_closure, feasibility, greedy_icr, is_force_closure_on_edges, Feasibility, Polygon,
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

#[test]
fn regions_on_random_polygons_are_sound_and_maximal() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
    let bits = 5;
    let scale = f64::from(1u32 << bits);
    let (mut possible, mut impossible, mut not_found) = (0, 0, 0);
    for round in 0..240 {
        let p = polygon(&mut rng);
        let d = 2 + round % 3;
        let edges: Vec<usize> = (0..d).map(|_| rng.random_range(0..p.len())).collect();
        let mu = [0.0, 0.2, 0.5, 1.0, 2.0, rng.random_range(0.0..2.0)][round % 6];
        let e = on(&p, &edges, mu);
        match feasibility(&e, bits) {
            Feasibility::Possible(seed) => {
                possible += 1;
                assert!(is_force_closure_on_edges(&at(&e, &seed)) && reference(&at(&e, &seed)));
                // Seeds are on coarser grids; any of them is on the finest.
                let icr = greedy_icr(&e, &seed, bits).unwrap();
                assert_eq!(box_is_force_closure(&e, &icr.lower, &icr.upper), Ok(true));
                for _ in 0..200 {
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
                // Maximal: each face one step further loses the certificate.
                for i in 0..d {
                    let step = 1.0 / scale;
                    if icr.lower[i] - step > 0.0 {
                        let mut l = icr.lower.clone();
                        l[i] -= step;
                        assert_eq!(box_is_force_closure(&e, &l, &icr.upper), Ok(false));
                    }
                    if icr.upper[i] + step < 1.0 {
                        let mut u = icr.upper.clone();
                        u[i] += step;
                        assert_eq!(box_is_force_closure(&e, &icr.lower, &u), Ok(false));
                    }
                }
            }
            Feasibility::Impossible(why) => {
                impossible += 1;
                for _ in 0..300 {
                    let s: Vec<f64> = (0..d).map(|_| rng.random_range(0.0..=1.0)).collect();
                    assert!(!is_force_closure_on_edges(&at(&e, &s)), "{why:?}: {s:?}");
                }
                for _ in 0..20 {
                    let s: Vec<f64> = (0..d).map(|_| rng.random_range(0.0..=1.0)).collect();
                    assert!(!reference(&at(&e, &s)), "{why:?}: {s:?}");
                }
            }
            _ => not_found += 1,
        }
    }
    println!("possible {possible}, impossible {impossible}, not found {not_found}");
    assert!(
        possible > 40 && impossible > 40,
        "{possible} {impossible} {not_found}"
    );
}

/// Translating by a dyadic vector, quarter turns, scaling by 2 and relabelling the
/// vertices change no sign of any predicate (the transforms are exact), so feasibility and
/// the greedy regions come out identical; mirroring reverses the orientation, and the
/// verdict on each tuple stays.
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
            let f = feasibility(&e, bits);
            let region = match &f {
                Feasibility::Possible(seed) => Some(greedy_icr(&e, seed, bits).unwrap()),
                _ => None,
            };
            (f, region)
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
        let kind = |f: &Feasibility| match f {
            Feasibility::Possible(_) => 0,
            Feasibility::Impossible(_) => 1,
            _ => 2,
        };
        let (fm, _) = outcome(&mirrored, &edges);
        if kind(&base.0) != 2 && kind(&fm) != 2 {
            assert_eq!(kind(&fm), kind(&base.0), "{v:?} {edges:?}");
        }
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
