//! Every row of the public labelled data set (`shared/data/grasps-public.csv`), when it is
//! present beside the repository. `.ci/run` says whether it ran.

mod common;

use common::{check_witness, read_dataset_rows, DATASET};
use forceclosure::origin::SectionV;
use forceclosure::{analyze, is_force_closure, predicates, Grasp};
use forceclosure_reference as reference;
use std::collections::BTreeMap;

#[derive(Default, Debug)]
struct ClassCount {
    rows: usize,
    true_: usize,
    false_: usize,
    error: usize,
    missed_filter: usize,
    needed_exact: usize,
}

#[test]
fn public_data_set_agrees_row_by_row() {
    let Some(rows) = read_dataset_rows(DATASET) else {
        eprintln!("SKIPPED: {DATASET} is not present (it exists only beside the project's CI)");
        return;
    };
    assert_eq!(rows.len(), 20_000, "the public data set has 20,000 rows");
    let mut per_class: BTreeMap<String, ClassCount> = BTreeMap::new();
    let mut mismatches = Vec::new();
    let mut section_v: BTreeMap<&'static str, usize> = BTreeMap::new();
    for row in &rows {
        let count = per_class.entry(row.class.clone()).or_default();
        count.rows += 1;
        let verdict = match Grasp::from_values(row.mu, row.contacts) {
            Err(_) => "error",
            Ok(g) => {
                let (misses, before) =
                    (predicates::filter_misses(), predicates::exact_evaluations());
                let fc = is_force_closure(&g);
                if predicates::filter_misses() > misses {
                    count.missed_filter += 1;
                }
                if predicates::exact_evaluations() > before {
                    count.needed_exact += 1;
                }
                let a = analyze(&g);
                let outcome = match a.section_v {
                    SectionV::NotNeeded => "not needed",
                    SectionV::Moved { .. } => "moved the origin",
                    SectionV::OrientationsCoverAllDirections { .. } => {
                        "limit: orientations cover all directions"
                    }
                    SectionV::Unrepresentable { .. } => "free gap thinner than f64",
                    _ => "other",
                };
                *section_v.entry(outcome).or_default() += 1;
                assert_eq!(
                    a.force_closure, fc,
                    "{}: analyze disagrees with is_force_closure",
                    row.id
                );
                check_witness(g.cones(), &a).unwrap_or_else(|e| panic!("{}: {e}", row.id));
                if fc {
                    "true"
                } else {
                    "false"
                }
            }
        };
        match verdict {
            "true" => count.true_ += 1,
            "false" => count.false_ += 1,
            _ => count.error += 1,
        }
        if verdict != row.expected {
            mismatches.push(format!(
                "{} ({}): got {verdict}, expected {}",
                row.id, row.class, row.expected
            ));
        }
    }
    // missed-filter: a sign the f64 filter could not decide (any exact stage then did);
    // big-integers: one of them needed the last stage.
    println!("class            rows   true  false  error  missed-filter  big-integers");
    for (class, c) in &per_class {
        println!(
            "{class:<15} {:>5} {:>6} {:>6} {:>6}  {:>5} ({:.4})  {:>5} ({:.4})",
            c.rows,
            c.true_,
            c.false_,
            c.error,
            c.missed_filter,
            c.missed_filter as f64 / c.rows as f64,
            c.needed_exact,
            c.needed_exact as f64 / c.rows as f64
        );
    }
    println!("Section V: {section_v:?}");
    assert!(
        mismatches.is_empty(),
        "{} mismatches:\n{}",
        mismatches.len(),
        mismatches.join("\n")
    );
}

#[test]
fn public_data_set_agrees_with_the_reference() {
    let Some(rows) = read_dataset_rows(DATASET) else {
        eprintln!("SKIPPED: {DATASET} is not present");
        return;
    };
    for row in &rows {
        if let Ok(g) = Grasp::from_values(row.mu, row.contacts) {
            assert_eq!(
                reference::salisbury_roth(g.cones()),
                row.expected == "true",
                "{}: the reference disagrees with the label",
                row.id
            );
        }
    }
}
