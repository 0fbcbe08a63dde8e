//! Helpers shared by the integration tests: data-set reading and exact witness checks in
//! the reference's rational arithmetic (never the predicates' own).
#![allow(dead_code)]

use forceclosure::analysis::Analysis;
use forceclosure::predicates::Dyadic;
use forceclosure::{EdgeContact, FrictionCone};
use forceclosure_reference::{self as reference, positively_span, Exact};

pub const DATASET: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../../shared/data/grasps-public.csv"
);

pub struct Row {
    pub id: String,
    pub class: String,
    pub mu: f64,
    pub contacts: [[f64; 4]; 3],
    pub expected: String,
}

fn parse(s: &str) -> f64 {
    match s {
        "nan" => f64::NAN,
        "inf" => f64::INFINITY,
        "-inf" => f64::NEG_INFINITY,
        _ => s.parse().unwrap_or_else(|_| panic!("bad number {s:?}")),
    }
}

pub fn read_dataset_rows(path: &str) -> Option<Vec<Row>> {
    let mut rd = csv::Reader::from_path(path).ok()?;
    let mut out = Vec::new();
    for rec in rd.records() {
        let r = rec.expect("readable row");
        let v = |i: usize| parse(&r[i]);
        out.push(Row {
            id: r[0].to_string(),
            class: r[1].to_string(),
            mu: v(2),
            contacts: [
                [v(3), v(4), v(5), v(6)],
                [v(7), v(8), v(9), v(10)],
                [v(11), v(12), v(13), v(14)],
            ],
            expected: r[15].to_string(),
        });
    }
    Some(out)
}

/// The predicates' exact value in the reference's own number type.
pub fn exact(d: &Dyadic) -> Exact {
    Exact::from(d)
}

/// The witness checked exactly by the reference (see `reference::check_witness`).
pub fn check_witness(cones: &[FrictionCone], a: &Analysis) -> Result<(), String> {
    reference::check_witness(cones, a)
}

/// The cone edges `[e+, e-]` of an edge contact, `perp(t) -+ mu t` with `t = b - a`, in
/// the reference's arithmetic.
pub fn exact_forces(c: &EdgeContact) -> [[Exact; 2]; 2] {
    let q = Exact::from_f64;
    let (a, b) = (c.start(), c.end());
    let (tx, ty) = (&q(b.x) - &q(a.x), &q(b.y) - &q(a.y));
    let mu = q(c.mu());
    let (mtx, mty) = (&mu * &tx, &mu * &ty);
    [[&(-&ty) - &mtx, &tx - &mty], [&mtx - &ty, &tx + &mty]]
}

/// The reference's verdict on the exact wrenches of edge contacts: the cone edges of
/// [`exact_forces`] at the point `a + s t`, all in its own arithmetic.
pub fn reference_verdict(contacts: &[EdgeContact]) -> bool {
    let q = Exact::from_f64;
    let mut ws = Vec::new();
    for c in contacts {
        let (a, b, s) = (c.start(), c.end(), q(c.parameter()));
        let px = &q(a.x) + &(&s * &(&q(b.x) - &q(a.x)));
        let py = &q(a.y) + &(&s * &(&q(b.y) - &q(a.y)));
        for [ex, ey] in exact_forces(c) {
            let tau = &(&px * &ey) - &(&py * &ex);
            ws.push([ex, ey, tau]);
        }
    }
    positively_span(&ws)
}
