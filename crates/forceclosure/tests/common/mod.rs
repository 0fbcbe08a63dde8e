//! Helpers shared by the integration tests: data-set reading and exact witness checks in
//! the reference's rational arithmetic (never the predicates' own).
#![allow(dead_code)]

use forceclosure::analysis::Analysis;
use forceclosure::predicates::Dyadic;
use forceclosure::FrictionCone;
use forceclosure_reference::{self as reference, Exact};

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
