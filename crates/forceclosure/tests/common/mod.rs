//! Helpers shared by the integration tests: data-set reading and exact witness checks in
//! the reference's rational arithmetic (never the predicates' own).
#![allow(dead_code)]

pub mod gen;

use forceclosure::analysis::{Analysis, Witness};
use forceclosure::predicates::Dyadic;
use forceclosure::reference::{self, Exact};
use forceclosure::FrictionCone;
use num_bigint::BigInt;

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
    Exact {
        mantissa: d.mantissa().to_string().parse::<BigInt>().expect("integer"),
        exponent: d.exponent(),
    }
}

/// Checks the witness of an analysis exactly, in the reference's arithmetic, against the
/// reference's own wrenches.
pub fn check_witness(cones: &[FrictionCone], a: &Analysis) -> Result<(), String> {
    let ws = reference::wrenches(cones);
    match &a.witness {
        Witness::Equilibrium(eq) => {
            if !a.force_closure {
                return Err("equilibrium witness for a grasp that is not force closure".into());
            }
            let l: Vec<Exact> = eq.exact_weights().iter().map(exact).collect();
            if l.len() != ws.len() {
                return Err(format!("{} weights for {} wrenches", l.len(), ws.len()));
            }
            if let Some(i) = l.iter().position(|x| x.signum() <= 0) {
                return Err(format!("weight {i} is not strictly positive"));
            }
            for axis in 0..3 {
                let s = l
                    .iter()
                    .zip(&ws)
                    .fold(Exact::from_f64(0.0), |acc, (x, w)| &acc + &(x * &w[axis]));
                if s.signum() != 0 {
                    return Err(format!("weighted wrench sum has nonzero component {axis}"));
                }
            }
            Ok(())
        }
        Witness::Unresisted(u) => {
            if a.force_closure {
                return Err("unresisted wrench for a force-closure grasp".into());
            }
            let c: [Exact; 3] = [0, 1, 2].map(|i| exact(&u.exact()[i]));
            if c.iter().all(|v| v.signum() == 0) {
                return Err("zero unresisted wrench".into());
            }
            for (k, w) in ws.iter().enumerate() {
                if reference::dot(&c, w).signum() < 0 {
                    return Err(format!("c . w_{k} < 0"));
                }
            }
            Ok(())
        }
        _ => Err("unknown witness".into()),
    }
}
