//! The explanation of a spatial verdict (`forceclosure::spatial::explain`), as text and as
//! JSON: the contacts with the rays they were decided on (the tangents, given or computed,
//! so that a user can reuse them), every primitive wrench, and the exact certificate.
//!
//! ```
//! use forceclosure::spatial::{explain, SpatialContact};
//! let finger = |z: f64, nz: f64| {
//!     SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], 0.5, 4)?.with_torsion(0.1)
//! };
//! let contacts = [finger(0.0, 1.0)?, finger(1.0, -1.0)?];
//! let e = explain(&contacts);
//! let json = forceclosure_report::spatial::json(Some("pair"), &contacts, &e);
//! assert_eq!(json["force_closure"], true);
//! assert_eq!(json["certificate"]["kind"], "weights");
//! assert!(forceclosure_report::spatial::text(&contacts, &e).contains("FORCE CLOSURE"));
//! # Ok::<(), forceclosure::spatial::SpatialInputError>(())
//! ```

use forceclosure::spatial::{
    ContactForces, SpatialCertificate, SpatialContact, SpatialExplanation, WrenchSource,
};
use forceclosure::Dyadic;
use serde_json::{json, Value};
use std::fmt::Write as _;

/// The exact values scaled by one power of two so that the largest is about one, as
/// `f64`: the certificate's shape, readable at any size (its exact values are given too).
fn normalized(values: &[Dyadic]) -> Vec<f64> {
    let top = values.iter().filter_map(Dyadic::binary_exponent).max();
    values
        .iter()
        .map(|v| top.map_or(0.0, |t| v.times_power_of_two(-t).to_f64()))
        .collect()
}

fn source(s: WrenchSource) -> String {
    match s {
        WrenchSource::Ray(j) => format!("ray {}", j + 1),
        WrenchSource::Force(j) => format!("force {}", j + 1),
        WrenchSource::TorsionPositive => "torsion +".to_string(),
        WrenchSource::TorsionNegative => "torsion -".to_string(),
        _ => "other".to_string(),
    }
}

/// The verdict in one sentence.
pub fn verdict_text(e: &SpatialExplanation) -> String {
    if e.force_closure {
        format!(
            "force closure: the {} primitive wrenches positively span R^6 (strictly positive \
             weights sum them to zero, and they span R^6)",
            e.wrenches.len()
        )
    } else {
        format!(
            "not force closure: a twist c has c . w >= 0 for all {} primitive wrenches, so \
             no grasp force resists the external wrench -c",
            e.wrenches.len()
        )
    }
}

/// How the verdict was decided.
pub const METHOD: &str = "exact phase 1 of the simplex method, fraction-free in integers \
    (forceclosure::spatial::explain); its certificate is checked by the reference";

fn contact_json(k: usize, c: &SpatialContact) -> Value {
    let mut v = json!({"contact": k + 1, "p": c.point(), "torsion": c.torsion()});
    match c.forces() {
        ContactForces::Pyramid { mu, tangents } => {
            v["n"] = json!(c.normal());
            v["mu"] = json!(mu);
            v["tangents"] = json!(tangents);
        }
        ContactForces::Given(forces) => {
            v["edges"] = json!(forces);
        }
        _ => {}
    }
    v
}

/// The explanation as one JSON object: `id`, `kind` (`"spatial"`), `force_closure`,
/// `verdict_text`, `method_name`, `contacts` (each with its `tangents` or `edges`),
/// `wrenches` (contact, source, the wrench rounded and `exact`), and `certificate`:
/// `{"kind": "weights", "weights", "exact_weights"}` or `{"kind": "twist", "twist",
/// "exact_twist"}` (the rounded values scaled by one power of two to about one).
pub fn json(id: Option<&str>, contacts: &[SpatialContact], e: &SpatialExplanation) -> Value {
    let wrenches: Vec<Value> = e
        .wrenches
        .iter()
        .map(|w| {
            json!({"contact": w.contact + 1, "source": source(w.source),
                   "wrench": w.wrench.iter().map(Dyadic::to_f64).collect::<Vec<_>>(),
                   "exact": w.wrench.iter().map(|x| x.to_string()).collect::<Vec<_>>()})
        })
        .collect();
    let certificate = match &e.certificate {
        SpatialCertificate::Weights(w) => json!({"kind": "weights",
            "summary": "strictly positive weights, one per primitive wrench in order, whose weighted sum is exactly zero",
            "weights": normalized(w),
            "exact_weights": w.iter().map(|x| x.to_string()).collect::<Vec<_>>()}),
        SpatialCertificate::Twist(c) => json!({"kind": "twist",
            "summary": "a twist c (force part, then moment part) with c . w >= 0 for every primitive wrench; -c is an external wrench the grasp cannot resist",
            "twist": normalized(c),
            "exact_twist": c.iter().map(|x| x.to_string()).collect::<Vec<_>>()}),
        _ => json!({"kind": "other"}),
    };
    json!({
        "id": id,
        "kind": "spatial",
        "force_closure": e.force_closure,
        "verdict_text": verdict_text(e),
        "method_name": METHOD,
        "contacts": contacts.iter().enumerate().map(|(k, c)| contact_json(k, c)).collect::<Vec<_>>(),
        "wrenches": wrenches,
        "certificate": certificate,
    })
}

fn vector(v: &[f64]) -> String {
    let parts: Vec<String> = v.iter().map(|x| format!("{x:.6}")).collect();
    format!("({})", parts.join(", "))
}

/// The explanation as text for a terminal.
pub fn text(contacts: &[SpatialContact], e: &SpatialExplanation) -> String {
    let mut s = String::new();
    let verdict = if e.force_closure {
        "FORCE CLOSURE"
    } else {
        "NOT FORCE CLOSURE"
    };
    let _ = writeln!(s, "{verdict} (spatial grasp, {} contacts)", contacts.len());
    let _ = writeln!(s, "  {}", verdict_text(e));
    let _ = writeln!(s, "  decided by: {METHOD}");
    let _ = writeln!(s, "\ncontacts and the rays used:");
    for (k, c) in contacts.iter().enumerate() {
        let _ = write!(s, "  contact {}: p = {}", k + 1, vector(&c.point()));
        match c.forces() {
            ContactForces::Pyramid { mu, tangents } => {
                let _ = writeln!(
                    s,
                    ", n = {}, mu = {mu}, {} tangents",
                    vector(&c.normal()),
                    tangents.len()
                );
                for (j, t) in tangents.iter().enumerate() {
                    let _ = writeln!(s, "    t{} = {}", j + 1, vector(t));
                }
            }
            ContactForces::Given(forces) => {
                let _ = writeln!(s, ", {} given forces", forces.len());
                for (j, f) in forces.iter().enumerate() {
                    let _ = writeln!(s, "    f{} = {}", j + 1, vector(f));
                }
            }
            _ => {
                let _ = writeln!(s);
            }
        }
        if c.torsion() > 0.0 {
            let _ = writeln!(s, "    soft finger: torsion g = {}", c.torsion());
        }
    }
    let _ = writeln!(s, "\ncertificate (exact):");
    match &e.certificate {
        SpatialCertificate::Weights(w) => {
            let _ = writeln!(
                s,
                "  strictly positive weights on all {} wrenches sum them to zero; scaled:",
                w.len()
            );
            for (wrench, x) in e.wrenches.iter().zip(normalized(w)) {
                let _ = writeln!(
                    s,
                    "    contact {}, {}: {x:.6e}",
                    wrench.contact + 1,
                    source(wrench.source)
                );
            }
        }
        SpatialCertificate::Twist(c) => {
            let _ = writeln!(
                s,
                "  the twist c = {} (scaled; force part, then moment part) has c . w >= 0 for every wrench",
                vector(&normalized(c))
            );
            let _ = writeln!(
                s,
                "  exactly: [{}]",
                c.iter()
                    .map(|x| x.to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
        _ => {}
    }
    s
}
