//! `check` on spatial JSON Lines in the schema of "Grasps in space": the verdicts are the
//! library's (`forceclosure::spatial`, itself held to the reference), bad rows are
//! reported with the line, the contact and the field, and the run goes on past them.

mod common;

use forceclosure::spatial::{is_force_closure, SpatialContact};

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> String {
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

/// Two soft fingers at `(0, 0, 0)` and `(r, 0, 1)`, normals `+z` and `-z`, tangents along
/// the axes: force closure exactly for `mu > r`.
fn soft_pair(id: &str, r: f64, mu: f64) -> String {
    let t = "[[1.0,0.0,0.0],[-1.0,0.0,0.0],[0.0,1.0,0.0],[0.0,-1.0,0.0]]";
    format!(
        r#"{{"id":"{id}","mu":{mu:?},"contacts":[{{"p":[0.0,0.0,0.0],"n":[0.0,0.0,1.0],"tangents":{t},"torsion":0.25}},{{"p":[{r:?},0.0,1.0],"n":[0.0,0.0,-1.0],"tangents":{t},"torsion":0.25}}]}}"#
    )
}

fn rows(out: &str) -> Vec<serde_json::Value> {
    out.lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

#[test]
fn spatial_rows_get_the_librarys_verdicts() {
    let dir = tempfile::tempdir().unwrap();
    let r = 0.3;
    let lines = [
        soft_pair("marginal", r, r),
        soft_pair("above", r, r.next_up()),
        soft_pair("below", r, r.next_down()),
        // Sides instead of tangents (8 by default), a contact's own mu, explicit edges.
        r#"{"id":"sides","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":6,"torsion":0.1},{"p":[0,0,1],"n":[0,0,-1],"mu":0.7,"torsion":0.1}]}"#.to_string(),
        r#"{"id":"edges","contacts":[{"p":[0,0,0],"edges":[[0,0,1],[1,0,1]]},{"p":[0,0,1],"n":[0,0,-1],"mu":0.5}]}"#.to_string(),
    ];
    let path = write(&dir, "s.jsonl", &(lines.join("\n") + "\n"));
    let (code, out, err) = common::run("check", &[&path]);
    assert_eq!(code, Some(0), "{err}");
    let got = rows(&out);
    let verdict = |i: usize| got[i]["force_closure"].as_bool().unwrap();
    assert_eq!(
        [verdict(0), verdict(1), verdict(2)],
        [false, true, false],
        "mu* = r: marginal at r"
    );
    let z = |c: SpatialContact, g: f64| c.with_torsion(g).unwrap();
    let sides = [
        z(
            SpatialContact::with_sides([0.0; 3], [0.0, 0.0, 1.0], 0.5, 6).unwrap(),
            0.1,
        ),
        z(
            SpatialContact::with_sides([0.0, 0.0, 1.0], [0.0, 0.0, -1.0], 0.7, 8).unwrap(),
            0.1,
        ),
    ];
    assert_eq!(verdict(3), is_force_closure(&sides));
    assert!(verdict(3));
    let edges = [
        SpatialContact::with_forces([0.0; 3], vec![[0.0, 0.0, 1.0], [1.0, 0.0, 1.0]]).unwrap(),
        SpatialContact::with_sides([0.0, 0.0, 1.0], [0.0, 0.0, -1.0], 0.5, 8).unwrap(),
    ];
    assert_eq!(verdict(4), is_force_closure(&edges));
    assert_eq!(got[0]["id"], "marginal");
    let holding = (0..5).filter(|&i| verdict(i)).count();
    let summary = format!(
        "5 grasps: {holding} force closure, {} not, 0 errors",
        5 - holding
    );
    assert!(err.contains(&summary), "{err}");
}

#[test]
fn bad_spatial_rows_name_the_line_contact_and_field() {
    let dir = tempfile::tempdir().unwrap();
    let good = soft_pair("good", 0.3, 0.5);
    let lines = [
        good.as_str(),
        r#"{"id":"zero","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,0],"sides":4}]}"#,
        r#"{"id":"nan","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1]},{"p":[0,"nan",1],"n":[0,0,-1]}]}"#,
        r#"{"id":"few","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":2}]}"#,
        r#"{"id":"both","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4,"tangents":[[1,0,0]]}]}"#,
        r#"{"id":"nomu","contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4}]}"#,
        r#"{"id":"neg","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"torsion":-1}]}"#,
        r#"{"id":"short","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,1],"sides":4}]}"#,
        good.as_str(),
    ];
    let path = write(&dir, "bad.jsonl", &(lines.join("\n") + "\n"));
    let (code, out, err) = common::run("check", &[&path]);
    assert_eq!(code, Some(0), "{err}");
    let got = rows(&out);
    assert_eq!(got.len(), 9, "every row is reported");
    let error = |i: usize| got[i]["error"].as_str().unwrap_or("").to_string();
    for (i, want) in [
        (1, "line 2: contact 1, n is the zero vector"),
        (2, "line 3: contact 2, p[1]: NaN is not a finite number"),
        (
            3,
            "line 4: contact 1, sides: a pyramid needs at least 3 sides",
        ),
        (
            4,
            "line 5, contact 1: give \"tangents\" or \"sides\", not both",
        ),
        (5, "line 6, contact 1: no mu and no shared \"mu\""),
        (6, "line 7: contact 1, torsion: -1 is negative"),
        (7, "line 8, contact 1: \"n\" must be [x, y, z]"),
    ] {
        assert!(
            error(i).contains(want),
            "row {i}: {:?} lacks {want:?}",
            error(i)
        );
        assert!(got[i]["force_closure"].is_null());
    }
    assert_eq!(got[0]["force_closure"], true);
    assert_eq!(got[8]["force_closure"], true);
    // With --quality the bad rows keep their errors (and empty quality cells) and the
    // good ones get the library's measures.
    let (code, out, _) = common::run("check", &[&path, "--quality", "--format", "csv"]);
    assert_eq!(code, Some(0), "{out}");
    let lines: Vec<&str> = out.lines().collect();
    assert!(lines[1].starts_with("good,true,,"), "{out}");
    let cells: Vec<f64> = lines[1]
        .split(',')
        .skip(3)
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(cells.len(), 3, "{out}");
    let (epsilon, linf) = (cells[0], cells[1]);
    assert!(epsilon > 0.0 && linf >= epsilon, "{out}");
    assert!(
        lines[2].starts_with("zero,error,") && lines[2].ends_with(",,,"),
        "{out}"
    );
}

/// `--min-mu` on spatial rows: the library's bracket (`spatial::minimal_friction`): the
/// soft pair's `mu* = r` exactly, the scale question for coefficients that differ, and no
/// finite coefficient for two hard fingers.
#[test]
fn min_mu_on_spatial_rows_is_the_librarys() {
    let dir = tempfile::tempdir().unwrap();
    let r = 0.3;
    let lines = [
        soft_pair("pair", r, 0.9),
        r#"{"id":"own","contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4,"mu":0.2,"torsion":0.1},{"p":[0.3,0,1],"n":[0,0,-1],"sides":4,"mu":0.4,"torsion":0.1}]}"#.to_string(),
        r#"{"id":"hard","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4},{"p":[0,0,1],"n":[0,0,-1],"sides":4}]}"#.to_string(),
    ];
    let path = write(&dir, "m.jsonl", &(lines.join("\n") + "\n"));
    let (code, out, err) = common::run("check", &[&path, "--min-mu", "--format", "jsonl"]);
    assert_eq!(code, Some(0), "{err}");
    let got = rows(&out);
    assert_eq!(got[0]["mu_star_lower"], r);
    assert_eq!(got[0]["mu_star_upper"], r.next_up());
    let own = |mu: f64| {
        SpatialContact::with_sides([0.0; 3], [0.0, 0.0, 1.0], mu, 4)
            .unwrap()
            .with_torsion(0.1)
            .unwrap()
    };
    let other = |mu: f64| {
        SpatialContact::with_sides([0.3, 0.0, 1.0], [0.0, 0.0, -1.0], mu, 4)
            .unwrap()
            .with_torsion(0.1)
            .unwrap()
    };
    let (lo, hi) = (
        got[1]["mu_scale_lower"].as_f64().unwrap(),
        got[1]["mu_scale_upper"].as_f64().unwrap(),
    );
    assert_eq!(lo.next_up(), hi);
    assert!(!is_force_closure(&[own(lo * 0.2), other(lo * 0.4)]));
    assert!(is_force_closure(&[own(hi * 0.2), other(hi * 0.4)]));
    assert!(
        got[2]["mu_star_lower"].is_null() && got[2]["note"].is_string(),
        "{out}"
    );
}

/// Spatial CSV (a `p1z` column): the library's verdicts on the same contacts (pyramids of
/// `sides` sides, 8 without the column; every contact's `torsion`; per-contact `mu{i}`),
/// quoted lines as unquoted ones, and the JSON Lines of the same grasps the same output.
#[test]
fn spatial_csv_gets_the_librarys_verdicts_and_matches_json_lines() {
    let dir = tempfile::tempdir().unwrap();
    let sampled = common::run("sample", &["--spatial", "--grasps", "300", "--seed", "5"]);
    assert_eq!(sampled.0, Some(0), "{}", sampled.2);
    let csv = write(&dir, "s.csv", &sampled.1);
    let (code, out, err) = common::run("check", &[&csv, "--format", "csv"]);
    assert_eq!(code, Some(0), "{err}");
    // The same grasps as the library draws them, decided by the library.
    let grasps = forceclosure::sampling::random_spatial_grasps(300, 4, 8, 5);
    let verdicts: Vec<String> = out.lines().skip(1).map(|l| l.to_string()).collect();
    assert_eq!(verdicts.len(), 300);
    let mut holding = 0;
    for (i, (line, g)) in verdicts.iter().zip(&grasps).enumerate() {
        let fc = is_force_closure(g);
        holding += usize::from(fc);
        assert_eq!(line, &format!("s{i},{fc},"), "row {i}");
    }
    assert!(holding > 30 && holding < 290, "{holding} of 300");
    // The JSON Lines of the same rows (sides 8 by default) give the same output.
    let jsonl: String = sampled
        .1
        .lines()
        .skip(1)
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let contacts: Vec<String> = (0..4)
                .map(|c| {
                    let v = &f[2 + 6 * c..8 + 6 * c];
                    format!(
                        r#"{{"p":[{},{},{}],"n":[{},{},{}]}}"#,
                        v[0], v[1], v[2], v[3], v[4], v[5]
                    )
                })
                .collect();
            format!(
                r#"{{"id":"{}","mu":{},"contacts":[{}]}}"#,
                f[0],
                f[1],
                contacts.join(",")
            ) + "\n"
        })
        .collect();
    let json_path = write(&dir, "s.jsonl", &jsonl);
    let (code, json_out, err) = common::run("check", &[&json_path, "--format", "csv"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(json_out, out);

    // Sides, torsion, own mu, quotes: the library's verdicts.
    let text = "id,p1x,p1y,p1z,n1x,n1y,n1z,mu1,p2x,p2y,p2z,n2x,n2y,n2z,mu2,sides,torsion\n\
                soft,0,0,0,0,0,1,0.5,0,0,1,0,0,-1,0.5,4,0.1\n\
                hard,0,0,0,0,0,1,0.5,0,0,1,0,0,-1,0.5,4,0\n\
                \"quoted\",0,0,0,0,0,1,0.5,0,0,1,0,0,-1,\"0.5\",6,0.1\n";
    let path = write(&dir, "own.csv", text);
    let (code, out, err) = common::run("check", &[&path, "--format", "csv"]);
    assert_eq!(code, Some(0), "{err}");
    let pair = |sides: usize, g: f64| {
        let c = |p: [f64; 3], n: [f64; 3]| {
            SpatialContact::with_sides(p, n, 0.5, sides)
                .unwrap()
                .with_torsion(g)
                .unwrap()
        };
        is_force_closure(&[
            c([0.0; 3], [0.0, 0.0, 1.0]),
            c([0.0, 0.0, 1.0], [0.0, 0.0, -1.0]),
        ])
    };
    assert!(pair(4, 0.1) && !pair(4, 0.0));
    assert_eq!(
        out,
        format!(
            "id,force_closure,message\nsoft,{},\nhard,{},\nquoted,{},\n",
            pair(4, 0.1),
            pair(4, 0.0),
            pair(6, 0.1)
        )
    );
}

/// Bad spatial CSV rows are reported with the line, the contact or the column, and the
/// run goes on; a header that mixes planar and spatial columns is refused.
#[test]
fn bad_spatial_csv_rows_name_the_line_and_the_field() {
    let dir = tempfile::tempdir().unwrap();
    let text = "id,mu,p1x,p1y,p1z,n1x,n1y,n1z,p2x,p2y,p2z,n2x,n2y,n2z,sides\n\
                zero,0.5,0,0,0,0,0,0,0,0,1,0,0,-1,4\n\
                half,0.5,0,0,0,0,0,1,0,0,1,0,0,-1,4.5\n\
                few,0.5,0,0,0,0,0,1,0,0,1,0,0,-1,2\n\
                word,0.5,0,0,0,0,0,1,0,0,1,0,x,-1,4\n\
                short,0.5,0,0,0,0,0,1\n\
                fine,0.5,0,0,0,0,0,1,0,0,1,0,0,-1,4\n";
    let path = write(&dir, "bad.csv", text);
    let (code, out, err) = common::run("check", &[&path, "--format", "csv"]);
    assert_eq!(code, Some(0), "{err}");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), 7, "{out}");
    assert!(
        lines[1].starts_with("zero,error,")
            && lines[1].contains("line 2")
            && lines[1].contains("contact 1"),
        "{out}"
    );
    assert!(
        lines[2].contains("line 3, field sides") && lines[2].contains("4.5"),
        "{out}"
    );
    assert!(
        lines[3].starts_with("few,error,")
            && lines[3].contains("line 4")
            && lines[3].contains("sides"),
        "{out}"
    );
    assert!(lines[4].contains("line 5, field n2y"), "{out}");
    assert!(
        lines[5].contains("line 6") && lines[5].contains("expected 15 fields"),
        "{out}"
    );
    assert!(lines[6].starts_with("fine,false,") || lines[6].starts_with("fine,true,"));
    assert!(err.contains("5 errors"), "{err}");

    for (header, says) in [
        ("id,mu,p1x,p1y,p1z,n1x,n1y\n", "n1z"),
        ("id,mu,p1x,p1y,n1x,n1y,sides\n", "only spatial grasps"),
        ("id,p1x,p1y,p1z,n1x,n1y,n1z\n", "no mu column"),
    ] {
        let path = write(&dir, "h.csv", &format!("{header}1,2,3,4,5,6,7\n"));
        let (code, _, err) = common::run("check", &[&path]);
        assert_ne!(code, Some(0));
        assert!(err.contains(says), "{header}: {err}");
    }
}

/// `explain` on a spatial row: the library's verdict and certificate kind, the tangents
/// the verdict used (the library's, reusable as input), every primitive wrench, the exact
/// certificate as the library gives it; text and JSON.
#[test]
fn explain_shows_the_rays_and_the_exact_certificate() {
    let dir = tempfile::tempdir().unwrap();
    let lines = [
        r#"{"id":"soft","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":4,"torsion":0.1},{"p":[0,0,1],"n":[0,0,-1],"sides":4,"torsion":0.1}]}"#,
        r#"{"id":"hard","mu":0.5,"contacts":[{"p":[0,0,0],"n":[0,0,1],"sides":5},{"p":[0,0,1],"n":[0,0,-1],"sides":5}]}"#,
    ];
    let path = write(&dir, "e.jsonl", &(lines.join("\n") + "\n"));
    for (id, holds, kind, wrenches) in [("soft", true, "weights", 12), ("hard", false, "twist", 10)]
    {
        let (code, out, err) = common::run("explain", &[&path, "--id", id, "--json"]);
        assert_eq!(code, Some(0), "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["kind"], "spatial");
        assert_eq!(v["force_closure"], holds, "{id}");
        assert_eq!(v["certificate"]["kind"], kind);
        assert_eq!(v["wrenches"].as_array().unwrap().len(), wrenches);
        let sides = if id == "soft" { 4 } else { 5 };
        let library = SpatialContact::with_sides([0.0; 3], [0.0, 0.0, 1.0], 0.5, sides).unwrap();
        let shown: Vec<[f64; 3]> =
            serde_json::from_value(v["contacts"][0]["tangents"].clone()).unwrap();
        assert_eq!(shown, library.tangents());
        // The exact certificate is the library's.
        let contacts = {
            let c = |z: f64, nz: f64| {
                let c =
                    SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], 0.5, sides).unwrap();
                if holds {
                    c.with_torsion(0.1).unwrap()
                } else {
                    c
                }
            };
            vec![c(0.0, 1.0), c(1.0, -1.0)]
        };
        let e = forceclosure::spatial::explain(&contacts);
        let exact: Vec<String> = match &e.certificate {
            forceclosure::spatial::SpatialCertificate::Weights(w) => {
                w.iter().map(|x| x.to_string()).collect()
            }
            forceclosure::spatial::SpatialCertificate::Twist(c) => {
                c.iter().map(|x| x.to_string()).collect()
            }
            _ => unreachable!(),
        };
        let key = if holds {
            "exact_weights"
        } else {
            "exact_twist"
        };
        let shown: Vec<String> = serde_json::from_value(v["certificate"][key].clone()).unwrap();
        assert_eq!(shown, exact);
        let (code, text, _) = common::run("explain", &[&path, "--id", id]);
        assert_eq!(code, Some(0));
        assert!(
            text.starts_with(if holds {
                "FORCE CLOSURE"
            } else {
                "NOT FORCE CLOSURE"
            }),
            "{text}"
        );
        assert!(text.contains("t1 = "), "{text}");
    }
    // plot draws planar grasps only, and says so.
    let (code, _, err) = common::run("plot", &[&path, "--id", "soft", "-o", "/dev/null"]);
    assert_ne!(code, Some(0));
    assert!(err.contains("spatial"), "{err}");
}

/// `check --circular`: the verdicts are the library's on circular cones
/// (`spatial::coulomb::decide`, its certificates held to the reference in the library's
/// tests), the marginal pair is written `undecided` with how close it is, and rows the
/// circles cannot take (planar, explicit edges) are errors naming why, the run going on.
#[test]
fn circular_rows_get_the_librarys_circular_verdicts() {
    use forceclosure::spatial::coulomb::{decide, CoulombAnswer, CoulombContact};
    let dir = tempfile::tempdir().unwrap();
    let r = 0.3;
    // The pyramids' tangents are ignored: the circle of mu decides.
    let lines = [
        soft_pair("below", r, r * (1.0 - 1e-6)),
        soft_pair("above", r, r * (1.0 + 1e-6)),
        soft_pair("marginal", r, r),
        r#"{"id":"edges","contacts":[{"p":[0,0,0],"edges":[[0,0,1],[1,0,1]]},{"p":[0,0,1],"n":[0,0,-1],"mu":0.5}]}"#.to_string(),
        r#"{"id":"planar","mu":0.5,"contacts":[{"p":[0,0],"n":[1,0]},{"p":[1,0],"n":[-1,0]}]}"#.to_string(),
        r#"{"id":"bad","mu":-1,"contacts":[{"p":[0,0,0],"n":[0,0,1]}]}"#.to_string(),
    ];
    let path = write(&dir, "c.jsonl", &(lines.join("\n") + "\n"));
    let (code, out, err) = common::run("check", &[&path, "--circular"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("1 undecided"), "{err}");
    let got = rows(&out);
    assert_eq!(got.len(), lines.len(), "{out}");
    for (i, &mu) in [r * (1.0 - 1e-6), r * (1.0 + 1e-6), r].iter().enumerate() {
        let pair = [([0.0, 0.0, 0.0], 1.0), ([r, 0.0, 1.0], -1.0)].map(|(p, z)| {
            CoulombContact::new(p, [0.0, 0.0, z], mu)
                .and_then(|c| c.with_torsion(0.25))
                .unwrap()
        });
        match decide(&pair) {
            CoulombAnswer::Undecided(_) => {
                assert!(got[i]["force_closure"].is_null(), "{}", got[i]);
                assert!(got[i]["undecided"]
                    .as_str()
                    .unwrap()
                    .contains("critical friction"));
            }
            answer => assert_eq!(
                got[i]["force_closure"].as_bool(),
                answer.verdict(),
                "{}",
                got[i]
            ),
        }
    }
    assert_eq!(got[0]["force_closure"], false);
    assert_eq!(got[1]["force_closure"], true);
    let error = |i: usize| got[i]["error"].as_str().unwrap().to_string();
    assert!(
        error(3).contains("contact 1") && error(3).contains("edges"),
        "{}",
        error(3)
    );
    assert!(error(4).contains("spatial"), "{}", error(4));
    assert!(
        error(5).contains("line 6") && error(5).contains("mu"),
        "{}",
        error(5)
    );
    // The same rows as CSV: the marginal one is `undecided`, its note in the message.
    let (code, csv, err) = common::run("check", &[&path, "--circular", "--format", "csv"]);
    assert_eq!(code, Some(0), "{err}");
    let marginal = csv.lines().nth(3).unwrap();
    assert!(marginal.starts_with("marginal,undecided,"), "{csv}");
    // Not with the pyramids' hull.
    let (code, _, err) = common::run("check", &[&path, "--circular", "--quality"]);
    assert_ne!(code, Some(0));
    assert!(err.contains("--quality"), "{err}");
    // The minimal friction on circles: the library's interval, whose ends hold the closed
    // form mu* = tan(alpha) = r between them, as wide as --mu-bits asks; the bad rows
    // stay errors, with no friction columns.
    use forceclosure::spatial::coulomb::{minimal_friction, CoulombFriction};
    let pair = [([0.0, 0.0, 0.0], 1.0), ([r, 0.0, 1.0], -1.0)].map(|(p, z)| {
        CoulombContact::new(p, [0.0, 0.0, z], 1.0)
            .and_then(|c| c.with_torsion(0.25))
            .unwrap()
    });
    for bits in [20u32, 33] {
        let bits_text = bits.to_string();
        let mut args = vec![path.as_str(), "--circular", "--min-mu"];
        if bits != 20 {
            args.extend(["--mu-bits", &bits_text]);
        }
        let (code, out, err) = common::run("check", &args);
        assert_eq!(code, Some(0), "{err}");
        let got = rows(&out);
        let CoulombFriction::Interval { lower, upper, .. } = minimal_friction(&pair, bits) else {
            panic!("the soft pair has an interval");
        };
        assert!(lower < r && r <= upper && upper - lower <= 2f64.powi(-(bits as i32)));
        for row in &got[..3] {
            assert_eq!(row["mu_star_lower"].as_f64(), Some(lower), "{row}");
            assert_eq!(row["mu_star_upper"].as_f64(), Some(upper), "{row}");
        }
        for row in &got[3..] {
            assert!(
                row["error"].is_string() && row.get("mu_star_lower").is_none(),
                "{row}"
            );
        }
    }
    let (code, _, err) = common::run(
        "check",
        &[&path, "--circular", "--min-mu", "--mu-bits", "41"],
    );
    assert_ne!(code, Some(0));
    assert!(err.contains("--mu-bits"), "{err}");
}

/// `--quality` on spatial rows: the library's L1 and L-infinity epsilons and the volume,
/// bit for bit (CSV and JSON Lines), and `--min-mu` beside them.
#[test]
fn quality_on_spatial_rows_is_the_librarys() {
    use forceclosure::spatial::quality::{quality, SpatialQualityFrame};
    let dir = tempfile::tempdir().unwrap();
    let sampled = common::run("sample", &["--spatial", "--grasps", "40", "--seed", "9"]);
    assert_eq!(sampled.0, Some(0), "{}", sampled.2);
    let csv = write(&dir, "q.csv", &sampled.1);
    let (code, out, err) = common::run("check", &[&csv, "--quality", "--format", "csv"]);
    assert_eq!(code, Some(0), "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("id,force_closure,message,epsilon_l1,epsilon_linf,l1_volume")
    );
    let grasps = forceclosure::sampling::random_spatial_grasps(40, 4, 8, 9);
    let mut positive = 0;
    for (i, (line, g)) in lines.zip(&grasps).enumerate() {
        let q = quality(g, &SpatialQualityFrame::default());
        let fc = is_force_closure(g);
        assert_eq!(q.epsilon_l1 > 0.0, fc, "row {i}");
        positive += usize::from(fc);
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f[1], fc.to_string(), "row {i}");
        assert_eq!(f[3].parse::<f64>().unwrap(), q.epsilon_l1, "row {i}");
        assert_eq!(f[4].parse::<f64>().unwrap(), q.epsilon_linf, "row {i}");
        assert_eq!(q.epsilon_linf > 0.0, fc, "row {i}");
        assert_eq!(f[5].parse::<f64>().unwrap(), q.l1_volume, "row {i}");
    }
    assert!(positive > 3, "{positive} of 40 force closure");
    let (code, out, err) = common::run(
        "check",
        &[&csv, "--quality", "--min-mu", "--format", "jsonl"],
    );
    assert_eq!(code, Some(0), "{err}");
    for (i, (row, g)) in rows(&out).iter().zip(&grasps).enumerate() {
        let q = quality(g, &SpatialQualityFrame::default());
        assert_eq!(row["epsilon_l1"].as_f64(), Some(q.epsilon_l1), "row {i}");
        assert_eq!(
            row["epsilon_linf"].as_f64(),
            Some(q.epsilon_linf),
            "row {i}"
        );
        assert_eq!(row["l1_volume"].as_f64(), Some(q.l1_volume), "row {i}");
        assert!(row["mu_star_upper"].is_number(), "row {i}: {row}");
    }
}

/// `--quality=epsilon-l1` on spatial rows: the library's `epsilon_l1` (the hull grown
/// towards the origin) bit for bit, which is also `quality`'s (the whole hull): two
/// computations of the library held to one number.
#[test]
fn the_epsilon_alone_on_spatial_rows_is_the_whole_hulls() {
    use forceclosure::spatial::quality::{epsilon_l1, quality, SpatialQualityFrame};
    let dir = tempfile::tempdir().unwrap();
    let sampled = common::run("sample", &["--spatial", "--grasps", "40", "--seed", "12"]);
    assert_eq!(sampled.0, Some(0), "{}", sampled.2);
    let csv = write(&dir, "e.csv", &sampled.1);
    let (code, out, err) = common::run("check", &[&csv, "--quality=epsilon-l1", "--min-mu"]);
    assert_eq!(code, Some(0), "{err}");
    let mut lines = out.lines();
    assert_eq!(
        lines.next(),
        Some("id,force_closure,message,mu_star_lower,mu_star_upper,mu_scale_lower,mu_scale_upper,epsilon_l1")
    );
    let frame = SpatialQualityFrame::default();
    let grasps = forceclosure::sampling::random_spatial_grasps(40, 4, 8, 12);
    let mut positive = 0;
    for (i, (line, g)) in lines.zip(&grasps).enumerate() {
        let f: Vec<&str> = line.split(',').collect();
        assert_eq!(f.len(), 8, "row {i}: {line}");
        let e: f64 = f[7].parse().unwrap();
        assert_eq!(e, epsilon_l1(g, &frame), "row {i}");
        assert_eq!(e, quality(g, &frame).epsilon_l1, "row {i}");
        assert_eq!(e > 0.0, is_force_closure(g), "row {i}");
        positive += usize::from(e > 0.0);
    }
    assert!(positive > 3, "{positive} of 40 force closure");
}
