//! The repository's own labelled corpus, `tests/fixtures/grasps.csv`: about three
//! thousand grasps across the public data set's classes, labelled by the independent
//! reference when they were written (`examples/fixtures.rs`). Every clone runs this; the
//! public data set itself is checked only where it exists (`public_data.rs`).

mod common;

use common::{check_witness, read_dataset_rows};
use forceclosure::{analyze, is_force_closure, Grasp};
use std::collections::BTreeMap;

const FIXTURES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/grasps.csv");

#[test]
fn every_fixture_gets_its_label_and_an_exact_witness() {
    let rows = read_dataset_rows(FIXTURES).expect("the fixture corpus is part of the repository");
    assert!(rows.len() >= 3000, "{} rows", rows.len());
    let mut per_class: BTreeMap<&str, [usize; 3]> = BTreeMap::new();
    let mut wrong = Vec::new();
    for row in &rows {
        let verdict = match Grasp::from_values(row.mu, row.contacts) {
            Err(_) => "error",
            Ok(g) => {
                let fc = is_force_closure(&g);
                let a = analyze(&g);
                assert_eq!(a.force_closure, fc, "{}: analyze disagrees", row.id);
                check_witness(g.cones(), &a).unwrap_or_else(|e| panic!("{}: {e}", row.id));
                if fc {
                    "true"
                } else {
                    "false"
                }
            }
        };
        let slot = ["true", "false", "error"]
            .iter()
            .position(|&v| v == verdict)
            .unwrap_or(2);
        per_class.entry(&row.class).or_default()[slot] += 1;
        if verdict != row.expected {
            wrong.push(format!(
                "{} ({}): got {verdict}, labelled {}",
                row.id, row.class, row.expected
            ));
        }
    }
    println!("class            true  false  error");
    for (class, [t, f, e]) in &per_class {
        println!("{class:<15} {t:>5} {f:>6} {e:>6}");
    }
    assert!(
        wrong.is_empty(),
        "{} rows disagree:\n{}",
        wrong.len(),
        wrong.join("\n")
    );
    // The corpus covers the classes, and both verdicts where a class has both.
    assert!(per_class.len() >= 10, "{per_class:?}");
    for class in [
        "random",
        "degenerate",
        "near_boundary",
        "scale",
        "origin_in_cone",
        "polygon",
    ] {
        let [t, f, _] = per_class[class];
        assert!(t > 50 && f > 50, "{class}: {t} true, {f} false");
    }
}
