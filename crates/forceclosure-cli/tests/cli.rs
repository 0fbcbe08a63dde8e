//! The `forceclosure` binary end to end: files, flags, formats, bad input, exit codes.

use assert_cmd::Command;
use forceclosure::Grasp;
use forceclosure_reference as reference;
use std::io::Write;

fn bin() -> Command {
    Command::cargo_bin("forceclosure").expect("binary built")
}

const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/grasps.csv");
const EXAMPLES_JSONL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/grasps.jsonl");
const FIXTURES: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../forceclosure/tests/fixtures/grasps.csv"
);
const DATASET: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../../../shared/data/grasps-public.csv"
);

const HEADER: &str = "id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y";
const TRIANGLE: &str = "0.3,10,2,0,1,11,4,-1,-1,9,4,1,-1";

fn stdout_of(cmd: &mut Command) -> String {
    let out = cmd.output().expect("runs");
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}

/// (id, force_closure, message) rows of CSV output.
fn rows(csv_text: &str) -> Vec<(String, String, String)> {
    let mut rd = csv::Reader::from_reader(csv_text.as_bytes());
    assert_eq!(
        rd.headers().unwrap().iter().collect::<Vec<_>>(),
        ["id", "force_closure", "message"]
    );
    rd.records()
        .map(|r| {
            let r = r.unwrap();
            (r[0].to_string(), r[1].to_string(), r[2].to_string())
        })
        .collect()
}

fn check_text(input: &str) -> Vec<(String, String, String)> {
    rows(&stdout_of(
        bin().args(["check", "-"]).write_stdin(input.to_string()),
    ))
}

#[test]
fn bundled_examples_match_the_independent_reference() {
    let out = rows(&stdout_of(bin().args(["check", EXAMPLES])));
    let mut rd = csv::Reader::from_path(EXAMPLES).unwrap();
    let mut n = 0;
    for (rec, (id, fc, msg)) in rd.records().zip(&out) {
        let rec = rec.unwrap();
        assert_eq!(&rec[0], id);
        let v: Vec<f64> = (1..14).map(|i| rec[i].parse().unwrap()).collect();
        let expected = match Grasp::from_values(
            v[0],
            [
                [v[1], v[2], v[3], v[4]],
                [v[5], v[6], v[7], v[8]],
                [v[9], v[10], v[11], v[12]],
            ],
        ) {
            Ok(g) => reference::salisbury_roth(g.cones()).to_string(),
            Err(_) => "error".to_string(),
        };
        assert_eq!(fc, &expected, "{id}");
        assert_eq!(msg.is_empty(), expected != "error", "{id}: {msg}");
        n += 1;
    }
    assert_eq!(n, out.len());
    assert!(n >= 10);
}

/// The library's labelled fixture corpus through the command: every row's verdict is
/// its label (written by the independent reference), and the extra columns of the
/// corpus (`class`, `expected`) are ignored.
#[test]
fn the_fixture_corpus_gets_its_labels_through_the_command() {
    let out = rows(&stdout_of(bin().args(["check", FIXTURES])));
    let mut rd = csv::Reader::from_path(FIXTURES).unwrap();
    let labels: Vec<(String, String)> = rd
        .records()
        .map(|r| {
            let r = r.unwrap();
            (r[0].to_string(), r[15].to_string())
        })
        .collect();
    assert!(labels.len() >= 3000);
    assert_eq!(out.len(), labels.len());
    for ((id, fc, msg), (label_id, label)) in out.iter().zip(&labels) {
        assert_eq!(id, label_id);
        assert_eq!(fc, label, "{id}: {msg}");
    }
}

#[test]
fn jsonl_input_gives_the_same_verdicts_as_csv() {
    let from_csv = rows(&stdout_of(bin().args(["check", EXAMPLES])));
    let from_jsonl = rows(&stdout_of(bin().args([
        "check",
        EXAMPLES_JSONL,
        "--format",
        "csv",
    ])));
    let strip = |v: Vec<(String, String, String)>| {
        v.into_iter().map(|(a, b, _)| (a, b)).collect::<Vec<_>>()
    };
    assert_eq!(strip(from_csv), strip(from_jsonl));
    // And JSON Lines out: one object per line with a boolean or null verdict.
    let text = stdout_of(bin().args(["check", EXAMPLES_JSONL]));
    for line in text.lines() {
        let v: serde_json::Value = serde_json::from_str(line).unwrap();
        assert!(
            v["force_closure"].is_boolean()
                || (v["force_closure"].is_null() && v["error"].is_string()),
            "{line}"
        );
    }
}

#[test]
fn public_data_set_round_trips_through_the_cli() {
    if !std::path::Path::new(DATASET).exists() {
        eprintln!("SKIPPED: {DATASET} is not present");
        return;
    }
    let out = rows(&stdout_of(bin().args(["check", DATASET, "--threads", "2"])));
    let mut rd = csv::Reader::from_path(DATASET).unwrap();
    let mut n = 0;
    for (rec, (id, fc, _)) in rd.records().zip(&out) {
        let rec = rec.unwrap();
        assert_eq!((&rec[0], &rec[15]), (id.as_str(), fc.as_str()));
        n += 1;
    }
    assert_eq!(n, 20_000);
    assert_eq!(out.len(), 20_000);
}

#[test]
fn columns_in_any_order_and_extra_columns_are_accepted() {
    let text = "note,n3y,n3x,p3y,p3x,n2y,n2x,p2y,p2x,n1y,n1x,p1y,p1x,mu,id\nx,-1,1,4,9,-1,-1,4,11,1,0,2,10,0.3,t\n";
    assert_eq!(
        check_text(text),
        vec![("t".into(), "true".into(), String::new())]
    );
}

#[test]
fn bad_rows_become_error_rows_and_the_run_goes_on() {
    let text = format!(
        "{HEADER}\na,{TRIANGLE}\nb,0.3,10,2,0,1,11,4,-1\nc,0.3,10,2,zero,1,11,4,-1,-1,9,4,1,-1\nd,,10,2,0,1,11,4,-1,-1,9,4,1,-1\ne,nan,10,2,0,1,11,4,-1,-1,9,4,1,-1\nf,{TRIANGLE}\n"
    );
    let r = check_text(&text);
    let ids: Vec<&str> = r.iter().map(|x| x.0.as_str()).collect();
    assert_eq!(ids, ["a", "b", "c", "d", "e", "f"]);
    assert_eq!(r[0].1, "true");
    assert_eq!(
        (r[1].1.as_str(), r[1].2.as_str()),
        (
            "error",
            "line 3: expected 14 fields as in the header, found 9"
        )
    );
    assert_eq!(
        (r[2].1.as_str(), r[2].2.as_str()),
        ("error", "line 4, field n1x: not a number: \"zero\"")
    );
    assert_eq!(
        (r[3].1.as_str(), r[3].2.as_str()),
        ("error", "line 5, field mu: empty")
    );
    assert_eq!(
        (r[4].1.as_str(), r[4].2.as_str()),
        ("error", "line 6: friction coefficient mu (mu): is NaN")
    );
    assert_eq!(r[5].1, "true");
}

#[test]
fn truncated_last_line_is_an_error_row() {
    let text = format!("{HEADER}\na,{TRIANGLE}\nb,0.3,10,2");
    let r = check_text(&text);
    assert_eq!(r.len(), 2);
    assert_eq!(r[1].1, "error");
    assert!(r[1].2.starts_with("line 3:"), "{}", r[1].2);
}

#[test]
fn header_only_gives_no_rows_and_success() {
    assert!(check_text(&format!("{HEADER}\n")).is_empty());
}

#[test]
fn unreadable_inputs_fail_with_a_clear_message() {
    let cases: [(&[u8], &str); 4] = [
        (b"", "no recognisable header"),
        (
            b"id;mu;p1x;p1y;n1x;n1y\nx;1;2;3;4;5\n",
            "does not look comma-separated",
        ),
        (
            b"\x00\x01\x02garbage\xff\xfe\n\x13\x37",
            "no recognisable header",
        ),
        (b"id,mu,p1x,p1y,n1x\n", "contact 1 but not n1y"),
    ];
    for (input, message) in cases {
        let out = bin()
            .args(["check", "-"])
            .write_stdin(input.to_vec())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "{input:?}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(message), "{input:?}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
    let out = bin()
        .args(["check", "/nonexistent/grasps.csv"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot open /nonexistent/grasps.csv"));
    let dir = tempfile::tempdir().unwrap();
    let out = bin()
        .args(["check", dir.path().to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is a directory"));
}

#[test]
fn output_file_and_summary() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("out.csv");
    let out = bin()
        .args(["check", EXAMPLES, "-o", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(out.stdout.is_empty());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("12 grasps: 6 force closure, 5 not, 1 errors"),
        "{err}"
    );
    let written = std::fs::read_to_string(&path).unwrap();
    assert_eq!(rows(&written).len(), 12);
}

#[test]
fn single_grasp_from_flags() {
    let contacts = [
        "--contact",
        "10,2,0,1",
        "--contact",
        "11,4,-1,-1",
        "--contact",
        "9,4,1,-1",
    ];
    let text = stdout_of(bin().args(["check", "--mu", "0.3"]).args(contacts));
    assert!(text.starts_with("force closure"), "{text}");
    let text = stdout_of(bin().args(["check", "--mu", "0"]).args(contacts));
    assert!(text.starts_with("not force closure"), "{text}");
    // Negative numbers after --contact are values, not flags.
    let text = stdout_of(bin().args([
        "check",
        "--mu",
        "0.3",
        "--contact",
        "0,-1,0,1",
        "--contact",
        "1,1,-1,-1",
        "--contact",
        "-1,1,1,-1",
    ]));
    assert!(text.starts_with("force closure"), "{text}");
    let out = bin()
        .args(["check", "--mu", "0.3", "--contact", "1,2,3"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("expected x,y,nx,ny"));
    let out = bin()
        .args(["check", "--mu", "-1", "--contact", "1,2,3,4"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("is negative"));
}

#[test]
fn explain_in_words_and_json() {
    let text = stdout_of(bin().args(["explain", EXAMPLES, "--id", "all-push-up"]));
    assert!(text.contains("NOT force closure"), "{text}");
    assert!(text.contains("(b) fails"), "{text}");
    assert!(text.contains("cannot be resisted"), "{text}");
    let text = stdout_of(bin().args(["explain", EXAMPLES, "--id", "origin-in-cones"]));
    assert!(
        text.contains("FORCE CLOSURE") && text.contains("moves along it"),
        "{text}"
    );
    let json = stdout_of(bin().args(["explain", EXAMPLES, "--id", "wide-cones", "--json"]));
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["force_closure"], true);
    assert_eq!(
        v["section_v"]["outcome"],
        "orientations_cover_all_directions"
    );
    assert_eq!(v["witness"]["kind"], "equilibrium");
    let out = bin()
        .args(["explain", EXAMPLES, "--id", "nope"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no grasp with id \"nope\""));
}

#[test]
fn plot_writes_an_svg() {
    let dir = tempfile::tempdir().unwrap();
    for id in [
        "triangle",
        "origin-in-cones",
        "all-push-up",
        "wide-cones",
        "coincident",
    ] {
        let path = dir.path().join(format!("{id}.svg"));
        let out = bin()
            .args(["plot", EXAMPLES, "--id", id, "-o", path.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{id}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let svg = std::fs::read_to_string(&path).unwrap();
        assert!(
            svg.starts_with("<svg") && svg.contains("Dual plane") && svg.contains("Primal plane"),
            "{id}"
        );
        assert!(
            !svg.contains("NaN") && !svg.contains("inf"),
            "{id}: non-finite coordinates"
        );
    }
}

#[test]
fn stdin_with_explicit_jsonl_format() {
    let line = r#"{"id": "j", "mu": 0.3, "contacts": [{"p": [10, 2], "n": [0, 1]}, {"p": [11, 4], "n": [-1, -1]}, {"p": [9, 4], "n": [1, -1]}]}"#;
    let mut input = Vec::new();
    writeln!(input, "{line}").unwrap();
    writeln!(input, "not json").unwrap();
    writeln!(
        input,
        r#"{{"id": "k", "contacts": [{{"p": [0, 0], "n": [1, 0]}}]}}"#
    )
    .unwrap();
    let text = stdout_of(
        bin()
            .args(["check", "-", "--input-format", "jsonl", "--format", "csv"])
            .write_stdin(input),
    );
    let r = rows(&text);
    assert_eq!(r[0], ("j".into(), "true".into(), String::new()));
    assert_eq!(r[1].1, "error");
    assert!(r[1].2.starts_with("line 2: not valid JSON"), "{}", r[1].2);
    assert_eq!(r[2].1, "error");
    assert!(r[2].2.contains("no mu"), "{}", r[2].2);
}

/// The grasp of a row of the bundled examples, with friction `mu`.
fn example_grasp(rec: &csv::StringRecord, mu: f64) -> Result<Grasp, forceclosure::InputError> {
    let v: Vec<f64> = (2..14).map(|i| rec[i].parse().unwrap()).collect();
    Grasp::from_values(
        mu,
        [
            [v[0], v[1], v[2], v[3]],
            [v[4], v[5], v[6], v[7]],
            [v[8], v[9], v[10], v[11]],
        ],
    )
}

/// `check` on the bundled examples with `flag`, its header checked to be the three usual
/// columns followed by `extra`.
fn examples_with_columns(flag: &str, extra: &[&str]) -> csv::Reader<std::io::Cursor<Vec<u8>>> {
    let text = stdout_of(bin().args(["check", EXAMPLES, flag]));
    let mut out = csv::Reader::from_reader(std::io::Cursor::new(text.into_bytes()));
    let mut expected = vec!["id", "force_closure", "message"];
    expected.extend_from_slice(extra);
    assert_eq!(out.headers().unwrap().iter().collect::<Vec<_>>(), expected);
    out
}

#[test]
fn min_mu_columns_are_certified_by_the_reference() {
    let mut out = examples_with_columns(
        "--min-mu",
        &[
            "mu_star_lower",
            "mu_star_upper",
            "mu_scale_lower",
            "mu_scale_upper",
        ],
    );
    let mut rd = csv::Reader::from_path(EXAMPLES).unwrap();
    let mut brackets = 0;
    for (rec, row) in rd.records().zip(out.records()) {
        let (rec, row) = (rec.unwrap(), row.unwrap());
        let at = |mu: f64| example_grasp(&rec, mu).map(|g| reference::salisbury_roth(g.cones()));
        match (&row[3], &row[4]) {
            ("", "") => {
                if at(0.0).is_ok() {
                    assert!(row[2].starts_with("no finite mu suffices"), "{}", &row[2]);
                    assert!(!at(f64::MAX).unwrap());
                }
            }
            (lo, hi) => {
                let (lo, hi): (f64, f64) = (lo.parse().unwrap(), hi.parse().unwrap());
                assert_eq!(lo.next_up(), hi);
                assert!(!at(lo).unwrap() && at(hi).unwrap(), "{}", &row[0]);
                brackets += 1;
            }
        }
        // One mu a grasp: never the scale's columns.
        assert_eq!((&row[5], &row[6]), ("", ""));
    }
    assert!(brackets >= 5);
}

/// Contacts with their own, different coefficients: `--min-mu` answers the scale
/// `lambda*` of all of them (its own columns, and `explain` says so), certified by the
/// reference at the rounded products `lambda mu_i`; equal coefficients keep `mu*`.
#[test]
fn per_contact_friction_gets_the_scale_of_it() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("own.csv");
    std::fs::write(
        &path,
        "id,mu1,mu2,mu3,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y\n\
         differ,0.2,0.4,0.1,0,-1,0,1,1,1,-1,-1,-1,1,1,-1\n\
         equal,0.3,0.3,0.3,-1,0,1,1,1,0,-1,-1,0,5,0,-1\n",
    )
    .unwrap();
    let text = stdout_of(bin().args(["check", path.to_str().unwrap(), "--min-mu"]));
    let mut out = csv::Reader::from_reader(text.as_bytes());
    let rows: Vec<csv::StringRecord> = out.records().map(Result::unwrap).collect();
    let contacts = |row: usize| -> Vec<forceclosure::Contact> {
        let v = [
            [
                [0.0, -1.0, 0.0, 1.0],
                [1.0, 1.0, -1.0, -1.0],
                [-1.0, 1.0, 1.0, -1.0],
            ],
            [
                [-1.0, 0.0, 1.0, 1.0],
                [1.0, 0.0, -1.0, -1.0],
                [0.0, 5.0, 0.0, -1.0],
            ],
        ][row];
        v.iter()
            .map(|c| forceclosure::Contact::new([c[0], c[1]], [c[2], c[3]]).unwrap())
            .collect()
    };
    let scaled = |lambda: f64| -> bool {
        let cones: Vec<forceclosure::FrictionCone> = contacts(0)
            .into_iter()
            .zip([0.2, 0.4, 0.1])
            .map(|(c, m)| {
                forceclosure::FrictionCone::new(c, forceclosure::Friction::new(lambda * m).unwrap())
            })
            .collect();
        reference::salisbury_roth(&cones)
    };
    assert_eq!((&rows[0][3], &rows[0][4]), ("", ""));
    let (lo, hi): (f64, f64) = (rows[0][5].parse().unwrap(), rows[0][6].parse().unwrap());
    assert_eq!(lo.next_up(), hi);
    assert!(!scaled(lo) && scaled(hi), "{lo} {hi}");
    let (lo, hi): (f64, f64) = (rows[1][3].parse().unwrap(), rows[1][4].parse().unwrap());
    assert_eq!(lo.next_up(), hi, "{:?}", rows[1]);
    assert_eq!((&rows[1][5], &rows[1][6]), ("", ""));
    let said = stdout_of(bin().args(["explain", path.to_str().unwrap(), "--id", "differ"]));
    assert!(
        said.contains("lambda*") && said.contains("own coefficients"),
        "{said}"
    );
}

#[test]
fn quality_columns_are_zero_exactly_when_the_reference_says_not_force_closure() {
    let mut out = examples_with_columns("--quality", &["epsilon_l1", "epsilon_linf", "l1_volume"]);
    let mut rd = csv::Reader::from_path(EXAMPLES).unwrap();
    let (mut closed, mut open) = (0, 0);
    for (rec, row) in rd.records().zip(out.records()) {
        let (rec, row) = (rec.unwrap(), row.unwrap());
        let Ok(grasp) = example_grasp(&rec, rec[1].parse().unwrap()) else {
            assert_eq!((&row[1], &row[3], &row[4], &row[5]), ("error", "", "", ""));
            continue;
        };
        let q: Vec<f64> = (3..6).map(|i| row[i].parse().unwrap()).collect();
        assert!(q[2] >= 0.0, "{}: volume {}", &row[0], q[2]);
        if reference::salisbury_roth(grasp.cones()) {
            assert!(
                q[0] > 0.0 && q[1] >= q[0] && q[2] > 0.0,
                "{}: {q:?}",
                &row[0]
            );
            closed += 1;
        } else {
            assert_eq!((q[0], q[1]), (0.0, 0.0), "{}", &row[0]);
            open += 1;
        }
    }
    assert!(closed >= 5 && open >= 4, "{closed} closed, {open} open");
    // JSON Lines carries the same three numbers as keys.
    let text = stdout_of(bin().args(["check", EXAMPLES, "--quality", "--format", "jsonl"]));
    let first: serde_json::Value = serde_json::from_str(text.lines().next().unwrap()).unwrap();
    for key in ["epsilon_l1", "epsilon_linf", "l1_volume"] {
        assert!(first[key].as_f64().is_some(), "{key} in {first}");
    }
}

/// `--quality=epsilon-l1`: the one column, the same numbers as `--quality`'s first (bad
/// rows empty), and the flag without a value still before the file name.
#[test]
fn quality_epsilon_alone_is_the_first_of_the_three() {
    let mut alone = examples_with_columns("--quality=epsilon-l1", &["epsilon_l1"]);
    let mut all = examples_with_columns("--quality", &["epsilon_l1", "epsilon_linf", "l1_volume"]);
    let mut rows = 0;
    for (a, b) in alone.records().zip(all.records()) {
        let (a, b) = (a.unwrap(), b.unwrap());
        assert_eq!(a.len(), 4, "{a:?}");
        assert_eq!((&a[0], &a[1], &a[2], &a[3]), (&b[0], &b[1], &b[2], &b[3]));
        rows += 1;
    }
    assert!(rows > 10, "{rows} rows");
    let before = stdout_of(bin().args(["check", "--quality", EXAMPLES]));
    assert!(before.starts_with("id,force_closure,message,epsilon_l1,epsilon_linf,l1_volume\n"));
    let text = stdout_of(bin().args([
        "check",
        EXAMPLES,
        "--quality=epsilon-l1",
        "--format",
        "jsonl",
    ]));
    let first: serde_json::Value = serde_json::from_str(text.lines().next().unwrap()).unwrap();
    assert!(first["epsilon_l1"].is_number(), "{first}");
    assert!(
        first.get("epsilon_linf").is_none() && first.get("l1_volume").is_none(),
        "{first}"
    );
    let out = bin()
        .args(["check", EXAMPLES, "--quality=volume"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("epsilon-l1") && err.contains("--quality"),
        "{err}"
    );
}

#[test]
fn bench_prints_the_issue_keys_and_times_a_file() {
    let json: serde_json::Value = serde_json::from_str(&stdout_of(
        bin().args(["bench", "--grasps", "300", "--seed", "5", "--json"]),
    ))
    .expect("one JSON object");
    let mut keys: Vec<&str> = json
        .as_object()
        .unwrap()
        .keys()
        .map(String::as_str)
        .collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        [
            "agree",
            "batch_ns",
            "batch_parallel_ns",
            "dual_over_floor",
            "dual_plane_ns",
            "fallback_rate",
            "float_floor_ns",
            "grasps",
            "hull_over_dual",
            "spatial_epsilon_100x8_ms",
            "spatial_epsilon_linf_median_ms",
            "spatial_epsilon_median_ms",
            "spatial_exact_median_us",
            "spatial_fallback_rate",
            "spatial_median_us",
            "spatial_p99_us",
            "spatial_quality_median_ms",
            "wrench_hull_ns"
        ]
    );
    assert_eq!(json["agree"], true);
    assert!(json["spatial_median_us"].as_f64().unwrap() > 0.0);
    assert!(
        json["spatial_p99_us"].as_f64().unwrap() >= json["spatial_median_us"].as_f64().unwrap()
    );
    assert!((0.0..=1.0).contains(&json["spatial_fallback_rate"].as_f64().unwrap()));
    assert_eq!(json["grasps"], 300);
    assert!(json["spatial_epsilon_100x8_ms"].as_f64().unwrap() > 0.0);
    assert!(json["dual_plane_ns"].as_f64().unwrap() > 0.0);

    // With a file: one line on its grasps, the invalid rows counted, not dropped.
    let mut bad = std::fs::read_to_string(EXAMPLES).unwrap();
    bad.push_str("broken,0.5,1,2,3\n");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("with-bad-row.csv");
    std::fs::write(&path, bad).unwrap();
    let text = stdout_of(
        bin()
            .args(["bench", "--grasps", "200", "--data"])
            .arg(&path),
    );
    let line = text
        .lines()
        .find(|l| l.contains("with-bad-row.csv"))
        .expect("a line for the file");
    // The examples hold one invalid row (a zero normal) already.
    assert!(
        line.contains(": 11 grasps (2 rows skipped as invalid)"),
        "{line}"
    );
    assert!(line.contains("miss the f64 filter"), "{line}");
    // `check` on the file, all its 13 rows, against the batch on its valid grasps.
    let check = text
        .lines()
        .find(|l| l.trim_start().starts_with("check "))
        .expect("a line for check on the file");
    assert!(check.contains("13 rows, to a sink"), "{check}");
    assert!(check.contains("check / batch"), "{check}");
    assert!(text.contains("verdicts agree        true"), "{text}");
    // --data reports in text only: the JSON keys are fixed.
    bin()
        .args(["bench", "--json", "--data"])
        .arg(&path)
        .assert()
        .failure();
}
