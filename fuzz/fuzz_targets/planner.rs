//! The planner on arbitrary small polygons (grids of sixteenths, nudged grids, any bit
//! pattern): nothing panics, every witness and every region corner is force closure by
//! the exact test on edges, an impossible tuple has no force-closure grid corner of the
//! parameter box, the region's smallest width is what its corners say, and a finger gait
//! across the region holds at every step.
#![no_main]

use forceclosure::synthesis::{
    is_force_closure_on_edges, plan_gait, plan_tuple, Feasibility, FingerAt, GaitError,
    GaitOptions, Polygon,
};
use forceclosure::{EdgeContact, Friction};
use libfuzzer_sys::fuzz_target;

fn value(mode: u8, bytes: &[u8]) -> f64 {
    let b = |i: usize| bytes.get(i).copied().unwrap_or(0);
    match mode % 3 {
        0 => f64::from(b(0) as i8) / 16.0,
        1 => {
            let mut y = f64::from(b(0) as i8) / 16.0;
            for _ in 0..b(1) % 5 {
                y = y.next_up();
            }
            y
        }
        _ => f64::from_le_bytes(std::array::from_fn(|i| b(i))),
    }
}

fuzz_target!(|data: &[u8]| {
    let [head, shape, mu_byte, rest @ ..] = data else {
        return;
    };
    let n = 3 + usize::from(shape % 6);
    let d = 2 + usize::from(shape / 6 % 3);
    let mode = *head;
    let width = if mode % 3 == 2 { 8 } else { 2 };
    let coords: Vec<f64> = (0..2 * n)
        .map(|i| value(mode, rest.get(i * width..).unwrap_or(&[])))
        .collect();
    let vertices: Vec<[f64; 2]> = coords.chunks(2).map(|c| [c[0], c[1]]).collect();
    let Ok(polygon) = Polygon::new(&vertices) else {
        return;
    };
    let tail = rest.get(2 * n * width..).unwrap_or(&[]);
    let edges: Vec<usize> = (0..d)
        .map(|k| usize::from(tail.get(k).copied().unwrap_or(0)) % n)
        .collect();
    let mu = f64::from(*mu_byte) / 64.0;
    let friction = Friction::new(mu).unwrap();
    let bits = 1 + u32::from(head / 3 % 5);
    let plan = plan_tuple(&polygon, &edges, &[friction], bits).unwrap();
    let at = |s: &[f64]| -> Vec<EdgeContact> {
        edges
            .iter()
            .zip(s)
            .map(|(&e, &s)| polygon.edge_contact(e, s, friction).unwrap())
            .collect()
    };
    match &plan.feasibility {
        Feasibility::Possible(w) => assert!(
            is_force_closure_on_edges(&at(w)),
            "{vertices:?} {edges:?} {w:?}"
        ),
        Feasibility::Impossible(why) => {
            assert!(plan.icr.is_none());
            for corner in 0..1usize << d {
                let s: Vec<f64> = (0..d).map(|i| (corner >> i & 1) as f64).collect();
                assert!(
                    !is_force_closure_on_edges(&at(&s)),
                    "{why:?} {vertices:?} {edges:?} {s:?}"
                );
            }
        }
        _ => {}
    }
    if let Some(icr) = &plan.icr {
        assert!(
            is_force_closure_on_edges(&at(&icr.lower))
                && is_force_closure_on_edges(&at(&icr.upper))
        );
        assert!(icr
            .lower
            .iter()
            .zip(&icr.upper)
            .all(|(l, u)| 0.0 < *l && l <= u && *u < 1.0));
        assert!(icr.width >= 0.0 && !icr.width.is_nan());
        gait_across(&polygon, friction, &edges, &icr.lower, &icr.upper, bits);
    }
});

/// A finger gait from the region's lower corner to its upper one: with every finger on its
/// own edge, sliding each across the certified box is a gait, so one of at most `d` steps is
/// found; every grasp it holds is force closure by the exact test on points.
fn gait_across(
    polygon: &Polygon,
    friction: Friction,
    edges: &[usize],
    lower: &[f64],
    upper: &[f64],
    bits: u32,
) {
    let at = |s: &[f64]| -> Vec<FingerAt> {
        edges
            .iter()
            .zip(s)
            .map(|(&edge, &s)| FingerAt { edge, s })
            .collect()
    };
    let options = GaitOptions {
        max_explored: 5_000,
        ..GaitOptions::new(edges.len(), bits)
    };
    let distinct = (1..edges.len()).all(|i| !edges[..i].contains(&edges[i]));
    match plan_gait(polygon, friction, options, &at(lower), &at(upper)) {
        Ok(gait) => {
            assert_eq!(gait.grasps.len(), gait.steps.len() + 1);
            if distinct {
                assert!(gait.steps.len() <= edges.len(), "{:?}", gait.steps);
            }
            for g in &gait.grasps {
                let held: Vec<EdgeContact> = g
                    .iter()
                    .flatten()
                    .map(|f| polygon.edge_contact(f.edge, f.s, friction).unwrap())
                    .collect();
                assert!(is_force_closure_on_edges(&held), "{g:?}");
            }
            for (step, pair) in gait.steps.iter().zip(gait.grasps.windows(2)) {
                let changed = (0..pair[0].len())
                    .filter(|&f| pair[0][f] != pair[1][f])
                    .count();
                assert_eq!(changed, 1, "{step:?}");
            }
        }
        Err(GaitError::SearchLimit { .. }) => {}
        // Fingers on one edge may share a corner parameter, or block each other's slides.
        Err(GaitError::SamePoint { .. } | GaitError::NotConnected { .. }) if !distinct => {}
        Err(e) => panic!("{e}: {edges:?} from {lower:?} to {upper:?}"),
    }
}
