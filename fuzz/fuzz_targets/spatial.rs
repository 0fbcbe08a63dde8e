//! Spatial grasps from arbitrary f64 bit patterns: a constructor rejects a contact only
//! for a field that is bad, naming it; every valid grasp gets one verdict from the
//! floating-point stage and the exact simplex, with the library's wrenches
//! equal to the reference's and its certificate passing the reference's checker (the
//! reference's brute force too on small grasps); the L1 epsilon is a number, never
//! negative, and `0` when not force closure. Hostile magnitudes (subnormal normals beside
//! `1e184` points) make exact simplices of thousand-bit integers: seconds a run in the
//! instrumented build, so `.ci/run` gives this target a longer `-timeout`.
#![no_main]

use forceclosure::spatial::quality::{epsilon_l1, SpatialQualityFrame};
use forceclosure::spatial::{
    decide_in_floating_point, explain, is_force_closure, SpatialCertificate, SpatialContact,
    SpatialField, SpatialInputError,
};
use forceclosure_reference::spatial as reference;
use forceclosure_reference::Exact;
use libfuzzer_sys::fuzz_target;

/// The input as a stream of control bytes and f64s (zeros past its end).
struct Stream<'a> {
    data: &'a [u8],
    at: usize,
}

impl Stream<'_> {
    fn byte(&mut self) -> u8 {
        let b = self.data.get(self.at).copied().unwrap_or(0);
        self.at += 1;
        b
    }

    fn number(&mut self) -> f64 {
        f64::from_le_bytes(std::array::from_fn(|_| self.byte()))
    }

    fn vector(&mut self) -> [f64; 3] {
        std::array::from_fn(|_| self.number())
    }
}

fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// A contact from the stream, or the constructor's error with whether the input the error
/// names is bad.
fn contact(s: &mut Stream) -> Result<SpatialContact, (SpatialInputError, bool)> {
    let control = s.byte();
    let p = s.vector();
    let n = s.vector();
    let mu = s.number();
    let made = match control & 3 {
        0 | 3 => {
            SpatialContact::with_sides(p, n, mu, 3 + usize::from(control >> 2) % 4).map_err(|e| {
                let bad = match e.field() {
                    SpatialField::Point => !finite(&p),
                    SpatialField::Normal => !finite(&n) || n == [0.0; 3],
                    SpatialField::Mu => !(mu.is_finite() && mu >= 0.0),
                    _ => false, // the tangents are the library's own
                };
                (e, bad)
            })
        }
        1 => {
            let tangents = vec![s.vector(), s.vector(), s.vector()];
            SpatialContact::pyramid(p, n, mu, tangents.clone()).map_err(|e| {
                let bad = match e.field() {
                    SpatialField::Point => !finite(&p),
                    SpatialField::Normal => !finite(&n) || n == [0.0; 3],
                    SpatialField::Mu => !(mu.is_finite() && mu >= 0.0),
                    SpatialField::Tangent => tangents.iter().any(|t| !finite(t)),
                    _ => false,
                };
                (e, bad)
            })
        }
        _ => {
            let forces = vec![n, s.vector()];
            SpatialContact::with_forces(p, forces.clone()).map_err(|e| {
                let bad = match e.field() {
                    SpatialField::Point => !finite(&p),
                    SpatialField::Edge => forces.iter().any(|f| !finite(f) || *f == [0.0; 3]),
                    _ => false,
                };
                (e, bad)
            })
        }
    }?;
    if control & 0x40 == 0 {
        return Ok(made);
    }
    let g = s.number();
    made.with_torsion(g)
        .map_err(|e| (e, !(g.is_finite() && g >= 0.0)))
}

fuzz_target!(|data: &[u8]| {
    let mut s = Stream { data, at: 0 };
    let count = 1 + usize::from(s.byte() % 4);
    let mut grasp = Vec::new();
    for _ in 0..count {
        match contact(&mut s) {
            Ok(c) => grasp.push(c),
            Err((e, bad)) => {
                assert!(bad, "rejected for a field that is not bad: {e}");
                return;
            }
        }
    }
    let verdict = is_force_closure(&grasp);
    let e = explain(&grasp);
    assert_eq!(verdict, e.force_closure, "{grasp:?}");
    if let Some(v) = decide_in_floating_point(&grasp) {
        assert_eq!(v, verdict, "the floating-point stage: {grasp:?}");
    }
    let theirs = reference::contact_wrenches(&grasp);
    let ours: Vec<reference::Wrench> = e
        .wrenches
        .iter()
        .map(|w| w.wrench.each_ref().map(Exact::from_dyadic))
        .collect();
    assert_eq!(ours.len(), theirs.len());
    for (a, b) in ours.iter().zip(&theirs) {
        assert!(
            a.iter().zip(b).all(|(x, y)| (x - y).signum() == 0),
            "a wrench differs from the reference's: {grasp:?}"
        );
    }
    let certified = match &e.certificate {
        SpatialCertificate::Weights(w) => {
            verdict
                && reference::is_positive_dependence(
                    &theirs,
                    &w.iter().map(Exact::from_dyadic).collect::<Vec<_>>(),
                )
        }
        SpatialCertificate::Twist(c) => {
            !verdict
                && reference::is_separating_twist(&theirs, &c.each_ref().map(Exact::from_dyadic))
        }
        _ => false,
    };
    assert!(
        certified,
        "the certificate fails the reference's checker: {grasp:?}"
    );
    if theirs.len() <= 9 {
        let spans = matches!(
            reference::positively_span(&theirs),
            reference::Spanning::Spans
        );
        assert_eq!(spans, verdict, "the reference's brute force: {grasp:?}");
    }
    let eps = epsilon_l1(&grasp, &SpatialQualityFrame::default());
    assert!(eps >= 0.0, "epsilon {eps}: {grasp:?}");
    if !verdict {
        assert_eq!(eps, 0.0, "{grasp:?}");
    }
});
