//! `forceclosure plan` end to end: every row's region holds by the library's exact
//! certificate, every "impossible" has no force-closure grasp among samples, the rows do
//! not depend on the polygon's orientation, and bad input names what is wrong.

mod common;
use forceclosure::synthesis::{box_is_force_closure, is_force_closure_on_edges, Polygon};
use forceclosure::Friction;
use rand::{Rng, SeedableRng};
use serde_json::Value;

const L_SHAPE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/l-shape.json");

fn plan(args: &[&str]) -> (Option<i32>, String, String) {
    common::run("plan", args)
}

fn rows(text: &str) -> Vec<Value> {
    text.lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

fn edges_of(v: &Value) -> Vec<usize> {
    v["edges"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect()
}

fn l_shape(reversed: bool) -> Vec<[f64; 2]> {
    let mut v = vec![
        [0.0, 0.0],
        [4.0, 0.0],
        [4.0, 1.0],
        [1.0, 1.0],
        [1.0, 4.0],
        [0.0, 4.0],
    ];
    if reversed {
        v.reverse();
    }
    v
}

#[test]
fn every_region_holds_and_every_impossible_tuple_has_no_grasp() {
    let (code, out, err) = plan(&[L_SHAPE, "--mu", "0.3", "--fingers", "3", "--bits", "6"]);
    assert_eq!(code, Some(0), "{err}");
    let rows = rows(&out);
    assert_eq!(rows.len(), 56, "C(6 + 3 - 1, 3) tuples");
    let polygon = Polygon::new(&l_shape(false)).unwrap();
    let f = Friction::new(0.3).unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let (mut possible, mut impossible) = (0, 0);
    for row in &rows {
        let edges = edges_of(row);
        let contacts: Vec<_> = edges
            .iter()
            .map(|&e| polygon.edge_contact(e, 0.5, f).unwrap())
            .collect();
        match row["possible"].as_bool() {
            Some(true) => {
                possible += 1;
                let (l, u) = (floats(&row["icr"]["lower"]), floats(&row["icr"]["upper"]));
                assert_eq!(box_is_force_closure(&contacts, &l, &u), Ok(true), "{row}");
                assert!(
                    row["width"].as_f64().unwrap() > 0.0 && row["quality"].as_f64().unwrap() >= 0.0
                );
            }
            Some(false) => {
                impossible += 1;
                assert!(row["proof"].is_string() && row["icr"].is_null(), "{row}");
                for _ in 0..200 {
                    let grasp: Vec<_> = edges
                        .iter()
                        .map(|&e| {
                            polygon
                                .edge_contact(e, rng.random_range(0.0..=1.0), f)
                                .unwrap()
                        })
                        .collect();
                    assert!(!is_force_closure_on_edges(&grasp), "{row}");
                }
            }
            None => assert!(row["note"].is_string()),
        }
    }
    assert!(possible > 5 && impossible > 5, "{possible} {impossible}");
    assert!(err.contains("56 edge tuples"), "{err}");
}

/// The clockwise L gives the same rows: its edge i is the counter-clockwise one's edge
/// `n - 2 - i`, run the other way.
#[test]
fn the_polygons_orientation_changes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cw.json");
    std::fs::write(
        &path,
        serde_json::json!({ "vertices": l_shape(true) }).to_string(),
    )
    .unwrap();
    let run = |p: &str| rows(&plan(&[p, "--mu", "0.3", "--fingers", "2", "--bits", "5"]).1);
    let (ccw, cw) = (run(L_SHAPE), run(path.to_str().unwrap()));
    let n = 6;
    let possible = |rows: &[Value], map: &dyn Fn(usize) -> usize| {
        let mut set: Vec<(Vec<usize>, Option<bool>)> = rows
            .iter()
            .map(|r| {
                let mut e: Vec<usize> = edges_of(r).into_iter().map(map).collect();
                e.sort();
                (e, r["possible"].as_bool())
            })
            .collect();
        set.sort();
        set
    };
    assert_eq!(
        possible(&ccw, &|e| e),
        possible(&cw, &|e| (2 * n - 2 - e) % n)
    );
}

#[test]
fn bad_polygons_and_flags_are_named() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.path().join(name);
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    let cases = [
        (
            write("bowtie.json", r#"{"vertices": [[0,0],[2,2],[2,0],[0,2]]}"#),
            "edges 0 and 2 intersect",
        ),
        (
            write("words.json", r#"{"vertices": [[0,0],[1,"a"],[0,1]]}"#),
            "vertex 1: expected [x, y]",
        ),
        (
            write("none.json", r#"{"points": []}"#),
            "\"vertices\" array",
        ),
        (
            write("two.json", r#"{"vertices": [[0,0],[1,0]]}"#),
            "at least 3 vertices",
        ),
        (write("bad.json", "not json"), "not valid JSON"),
    ];
    for (path, message) in &cases {
        let (code, out, err) = plan(&[path, "--mu", "0.3"]);
        assert_eq!(code, Some(1), "{err}");
        assert!(out.is_empty() && err.contains(message), "{path}: {err}");
    }
    let (code, _, err) = plan(&[L_SHAPE, "--mu", "0.3", "--edges", "0,9"]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("\"9\" is not an edge number (0 to 5)"),
        "{err}"
    );
    let (code, _, err) = plan(&[L_SHAPE, "--mu=-1"]);
    assert_eq!(code, Some(1));
    assert!(err.contains("--mu"), "{err}");
    let (code, _, err) = plan(&[L_SHAPE, "--mu", "0.3,0.4", "--fingers", "3"]);
    assert_eq!(code, Some(1));
    assert!(err.contains("one per finger (3), got 2"), "{err}");
    let (code, _, err) = plan(&[L_SHAPE, "--mu", "0.3,x,0.2"]);
    assert_eq!(code, Some(1));
    assert!(err.contains("--mu: not a number: \"x\""), "{err}");
}

/// `--top K` writes the first K rows of `--rank`, byte for byte, in both formats (the
/// L-shape's widths tie: its arms are as long as each other), with the count planned on
/// standard error; it refuses `--edges` and `--rank`.
#[test]
fn top_rows_are_the_first_ranked_rows() {
    for format in ["jsonl", "csv"] {
        let ranked = plan(&[
            L_SHAPE, "--mu", "0.5", "--bits", "6", "--rank", "--format", format,
        ])
        .1;
        let lines: Vec<&str> = ranked.lines().collect();
        let header = usize::from(format == "csv");
        for k in [1, 3, 10, 60] {
            let (code, out, err) = plan(&[
                L_SHAPE,
                "--mu",
                "0.5",
                "--bits",
                "6",
                "--top",
                &k.to_string(),
                "--format",
                format,
            ]);
            assert_eq!(code, Some(0), "{err}");
            let want = &lines[..(k + header).min(lines.len())];
            assert_eq!(out.lines().collect::<Vec<_>>(), want, "k {k}");
            assert!(err.contains("of 56 edge tuples ("), "{err}");
        }
    }
    for clash in [&["--edges", "0,2,4"][..], &["--rank"]] {
        let mut args = vec![L_SHAPE, "--mu", "0.5", "--top", "3"];
        args.extend(clash);
        let (code, _, err) = plan(&args);
        assert_eq!(code, Some(2), "{err}");
        assert!(err.contains("cannot be used with"), "{err}");
    }
}

/// `--rank` writes the same rows widest first; friction per finger equal to the shared
/// value gives the same rows, and a different one is the library's answer for it.
#[test]
fn ranked_rows_and_friction_per_finger() {
    let base = rows(&plan(&[L_SHAPE, "--mu", "0.3", "--bits", "5"]).1);
    let ranked = rows(&plan(&[L_SHAPE, "--mu", "0.3", "--bits", "5", "--rank"]).1);
    assert_eq!(ranked.len(), base.len());
    let width = |r: &Value| r["width"].as_f64().unwrap_or(-1.0);
    assert!(ranked.windows(2).all(|w| width(&w[0]) >= width(&w[1])));
    for r in &ranked {
        assert!(base.contains(r));
    }
    let same = rows(&plan(&[L_SHAPE, "--mu", "0.3,0.3,0.3", "--bits", "5"]).1);
    assert_eq!(same, base);
    let (code, out, err) = plan(&[
        L_SHAPE,
        "--mu",
        "0.1,0.3,0.8",
        "--edges",
        "0,2,4",
        "--bits",
        "5",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let row = &rows(&out)[0];
    let polygon = Polygon::new(&l_shape(false)).unwrap();
    let frictions = [0.1, 0.3, 0.8].map(|m| Friction::new(m).unwrap());
    let expected =
        forceclosure::synthesis::plan_tuple(&polygon, &[0, 2, 4], &frictions, 5).unwrap();
    assert_eq!(
        row["width"].as_f64(),
        expected.icr.as_ref().map(|r| r.width)
    );
    assert_eq!(floats(&row["icr"]["lower"]), expected.icr.unwrap().lower);
}

#[test]
fn one_tuple_as_csv() {
    let (code, out, err) = plan(&[
        L_SHAPE, "--mu", "0.3", "--edges", "0,2,4", "--format", "csv",
    ]);
    assert_eq!(code, Some(0), "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "edges,possible,proof,lower,upper,width,quality");
    assert_eq!(lines.len(), 2);
    assert!(lines[1].starts_with("0 2 4,true,,"), "{}", lines[1]);
}

/// The figure of one tuple: the polygon's edges labelled, one thick stretch and one cone
/// per finger.
#[test]
fn the_figure_draws_each_fingers_region() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("plan.svg");
    let (code, _, err) = plan(&[
        L_SHAPE,
        "--mu",
        "0.3",
        "--edges",
        "0,2,4",
        "--svg",
        path.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{err}");
    let svg = std::fs::read_to_string(&path).unwrap();
    assert!(svg.contains("Independent contact regions") && svg.contains("smallest width"));
    assert_eq!(
        svg.matches("stroke-width=\"7\"").count(),
        3,
        "three regions"
    );
    assert_eq!(
        (0..6)
            .filter(|i| svg.contains(&format!(">\ne{i}\n<")))
            .count(),
        6
    );
}

/// The heatmap of two fingers: written, with the three kinds of cell, and refused for a
/// tuple that is not a pair.
#[test]
fn the_heatmap_paves_a_pair() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("heat.svg");
    let p = path.to_str().unwrap();
    let (code, _, err) = plan(&[L_SHAPE, "--mu", "0.3", "--edges", "0,2", "--heatmap", p]);
    assert_eq!(code, Some(0), "{err}");
    let svg = std::fs::read_to_string(&path).unwrap();
    for color in ["#2ca02c", "#f2c4c4", "#555"] {
        assert!(svg.contains(&format!("fill=\"{color}\"")), "{color}");
    }
    let (code, _, err) = plan(&[L_SHAPE, "--mu", "0.3", "--edges", "0,2,4", "--heatmap", p]);
    assert_eq!(code, Some(1));
    assert!(err.contains("--heatmap draws two fingers"), "{err}");
}

/// A triangle whose edges are longer than `f64::MAX`: the same regions as its copy scaled
/// by 1e-308 (every sign is the same), finite widths, points and quality.
#[test]
fn huge_polygons_give_finite_rows() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, scale: f64| {
        let path = dir.path().join(name);
        let v = [[-1.7, -1.7], [1.7, -1.7], [0.0, 1.7]].map(|[x, y]| [x * scale, y * scale]);
        std::fs::write(&path, serde_json::json!({ "vertices": v }).to_string()).unwrap();
        path.to_str().unwrap().to_string()
    };
    let (huge, small) = (write("huge.json", 1e308), write("small.json", 1.0));
    let row =
        |p: &str| rows(&plan(&[p, "--mu", "0.5", "--edges", "0,1,2", "--bits", "6"]).1)[0].clone();
    let (h, s) = (row(&huge), row(&small));
    assert_eq!(h["icr"], s["icr"]);
    let ratio = h["width"].as_f64().unwrap() / s["width"].as_f64().unwrap() / 1e308;
    assert!((ratio - 1.0).abs() < 1e-12, "{h} {s}");
    assert!(h["points"].to_string().find("null").is_none(), "{h}");
    let (qh, qs) = (
        h["quality"].as_f64().unwrap(),
        s["quality"].as_f64().unwrap(),
    );
    assert!((qh - qs).abs() < 1e-9, "{qh} {qs}");
}
