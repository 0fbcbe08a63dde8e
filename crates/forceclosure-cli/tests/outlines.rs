//! Polygons as GIS tools write them: GeoJSON (a geometry, a Feature, a collection of one)
//! and WKT, closed rings with straight runs, give the plan and the gait of the same
//! polygon in the project's JSON; what was removed is said on stderr; files that are no
//! polygon are refused with where and why.

mod common;

const L_SHAPE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/l-shape.json");

/// The L shape as shapely's `to_geojson` writes it: a closed ring, floats.
const L_GEOJSON: &str = r#"{"type":"Polygon","coordinates":[[[0.0,0.0],[4.0,0.0],[4.0,1.0],[1.0,1.0],[1.0,4.0],[0.0,4.0],[0.0,0.0]]]}"#;

/// The same as shapely's `wkt` writes it.
const L_WKT: &str = "POLYGON ((0 0, 4 0, 4 1, 1 1, 1 4, 0 4, 0 0))";

fn write(dir: &tempfile::TempDir, name: &str, text: &str) -> String {
    let path = dir.path().join(name);
    std::fs::write(&path, text).unwrap();
    path.to_string_lossy().into_owned()
}

fn plan(path: &str, extra: &[&str]) -> (Option<i32>, String, String) {
    common::run(
        "plan",
        &[&[path, "--mu", "0.5", "--fingers", "3"][..], extra].concat(),
    )
}

#[test]
fn geojson_and_wkt_give_the_plan_of_the_json_polygon() {
    let dir = tempfile::tempdir().unwrap();
    let (code, expected, _) = plan(L_SHAPE, &[]);
    assert_eq!(code, Some(0));
    assert!(expected.lines().count() > 10);
    let feature =
        format!(r#"{{"type":"Feature","properties":{{"name":"L"}},"geometry":{L_GEOJSON}}}"#);
    let collection = format!(r#"{{"type":"FeatureCollection","features":[{feature}]}}"#);
    // A straight run along the bottom edge, as a digitised outline has: merged.
    let with_run = "POLYGON ((0 0, 2 0, 4 0, 4 1, 1 1, 1 4, 0 4, 0 0))";
    for (name, text, flag) in [
        ("l.geojson", L_GEOJSON, None),
        ("l-feature.json", feature.as_str(), None),
        ("l-collection.geojson", collection.as_str(), None),
        ("l.wkt", L_WKT, None),
        ("l.txt", L_WKT, Some("wkt")),
        ("l-run.wkt", with_run, None),
    ] {
        let path = write(&dir, name, text);
        let flags: Vec<&str> = flag
            .map(|f| vec!["--polygon-format", f])
            .unwrap_or_default();
        let (code, got, err) = plan(&path, &flags);
        assert_eq!(code, Some(0), "{name}: {err}");
        assert_eq!(got, expected, "{name}");
        assert!(
            err.contains("vertex 6 closes the ring") || err.contains("vertex 7 closes the ring"),
            "{name}: {err}"
        );
        assert!(err.contains("planning on 6 vertices"), "{name}: {err}");
    }
    let (_, _, err) = plan(&write(&dir, "l-run2.wkt", with_run), &[]);
    assert!(
        err.contains("vertex 1 lies on the straight edge between its neighbours: merged"),
        "{err}"
    );
    assert!(err.contains("the file's vertices 0, 2-6"), "{err}");
    // The project's own JSON, clean: nothing said.
    let (_, _, err) = plan(L_SHAPE, &[]);
    assert!(!err.contains("planning on"), "{err}");
}

#[test]
fn a_gait_reads_geojson_as_json() {
    let dir = tempfile::tempdir().unwrap();
    let path = write(&dir, "l.geojson", L_GEOJSON);
    let args = |p: &str| {
        common::run(
            "gait",
            &[
                p,
                "--mu",
                "0.5",
                "--hold",
                "3",
                "--bits",
                "3",
                "--from",
                "0:0.5,2:0.5,4:0.5",
                "--to",
                "1:0.5,3:0.5,5:0.5",
            ],
        )
    };
    let (code, expected, err) = args(L_SHAPE);
    assert_eq!(code, Some(0), "{err}");
    assert!(expected.contains("\"found\":true"), "{expected}");
    let (code, got, err) = args(&path);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(got, expected);
}

#[test]
fn files_that_are_no_polygon_are_refused_with_where_and_why() {
    let dir = tempfile::tempdir().unwrap();
    for (name, text, why) in [
        ("empty.geojson", "  \n", "the file is empty"),
        (
            "hole.geojson",
            r#"{"type":"Polygon","coordinates":[[[0,0],[4,0],[4,4],[0,4],[0,0]],[[1,1],[2,1],[2,2],[1,1]]]}"#,
            "has 1 hole(s); holes are not supported",
        ),
        (
            "open.wkt",
            "LINESTRING (0 0, 4 0, 4 4, 0 4)",
            "a LINESTRING is not a polygon",
        ),
        (
            "bowtie.wkt",
            "POLYGON ((0 0, 1 1, 1 0, 0 1, 0 0))",
            "edges 0 and 2 intersect: the polygon is not simple",
        ),
        (
            "point.geojson",
            r#"{"type":"Point","coordinates":[1,2]}"#,
            "a GeoJSON Point is not a polygon",
        ),
        (
            "two.wkt",
            "MULTIPOLYGON (((0 0, 1 0, 0 1, 0 0)), ((5 5, 6 5, 5 6, 5 5)))",
            "a MULTIPOLYGON of 2 polygons: give one",
        ),
        (
            "none.geojson",
            r#"{"type":"FeatureCollection","features":[]}"#,
            "a FeatureCollection of 0 features",
        ),
        ("garbage.wkt", "POLYGON ((0 0, 1", "not valid WKT"),
        (
            "garbage.geojson",
            "{\"type\": \"Polygon\"",
            "not a GeoJSON object",
        ),
    ] {
        let path = write(&dir, name, text);
        let (code, _, err) = plan(&path, &[]);
        assert_eq!(code, Some(1), "{name}: {err}");
        assert!(err.contains(why), "{name}: {err}");
        assert!(err.contains(name), "{name} is not named: {err}");
    }
}

/// The L shape as a drawing tool writes it: an XML declaration, a namespace, a viewBox, a
/// group with a transform and a path of relative commands (Inkscape's style).
const L_SVG: &str = r#"<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Created with a drawing tool -->
<svg xmlns="http://www.w3.org/2000/svg" xmlns:svg="http://www.w3.org/2000/svg"
     width="40mm" height="40mm" viewBox="-1 -1 6 6" version="1.1">
  <defs id="defs1" />
  <g id="layer1" transform="translate(10 20) scale(2)">
    <path style="fill:none;stroke:#000000;stroke-width:0.1"
          d="m -5,-10 h 2 v 0.5 h -1.5 v 1.5 h -0.5 z" id="path1" />
  </g>
</svg>
"#;

#[test]
fn svg_drawings_give_the_plan_of_the_json_polygon() {
    let dir = tempfile::tempdir().unwrap();
    let (_, expected, _) = plan(L_SHAPE, &[]);
    let svg = |body: &str| format!(r#"<svg xmlns="http://www.w3.org/2000/svg">{body}</svg>"#);
    let polygon = svg(r#"<polygon points="0,0 4,0 4,1 1,1 1,4 0,4"/>"#);
    let closed_polyline = svg(r#"<polyline points="0 0 4 0 4 1 1 1 1 4 0 4 0 0"/>"#);
    let absolute = svg(r#"<path d="M0 0L4 0L4 1L1 1L1 4L0 4Z"/>"#);
    // A straight run in the path (the bottom edge drawn in two strokes): merged.
    let with_run = svg(r#"<path d="M0 0H2H4V1H1V4H0Z"/>"#);
    for (name, text, flag) in [
        ("l.svg", L_SVG, None),
        ("l-polygon.svg", polygon.as_str(), None),
        ("l-polyline.svg", closed_polyline.as_str(), None),
        ("l-absolute.svg", absolute.as_str(), None),
        ("l-run.svg", with_run.as_str(), None),
        ("l.xml", L_SVG, Some("svg")),
    ] {
        let path = write(&dir, name, text);
        let flags: Vec<&str> = flag
            .map(|f| vec!["--polygon-format", f])
            .unwrap_or_default();
        let (code, got, err) = plan(&path, &flags);
        assert_eq!(code, Some(0), "{name}: {err}");
        assert_eq!(got, expected, "{name}");
    }
    let (_, _, err) = plan(&write(&dir, "l-run2.svg", &with_run), &[]);
    assert!(
        err.contains("vertex 1 lies on the straight edge between its neighbours: merged"),
        "{err}"
    );
    let (_, _, err) = plan(&write(&dir, "l-polyline2.svg", &closed_polyline), &[]);
    assert!(err.contains("vertex 6 closes the ring"), "{err}");
    // A square as a rect, and as the polygon of its corners.
    let rect = svg(r#"<rect x="1" y="2" width="3" height="3"/>"#);
    let square = r#"{"vertices": [[1, 2], [4, 2], [4, 5], [1, 5]]}"#;
    let (code, from_rect, err) = plan(&write(&dir, "square.svg", &rect), &[]);
    assert_eq!(code, Some(0), "{err}");
    let (_, from_json, _) = plan(&write(&dir, "square.json", square), &[]);
    assert_eq!(from_rect, from_json);
}

#[test]
fn svg_files_that_are_no_polygon_are_refused_with_where_and_why() {
    let dir = tempfile::tempdir().unwrap();
    let svg = |body: &str| format!("<svg xmlns=\"http://www.w3.org/2000/svg\">\n{body}\n</svg>");
    let cases = [
        ("empty.svg", String::new(), "the file is empty"),
        (
            "curve.svg",
            svg(r#"<path d="M0 0 L4 0 C4 2 2 4 0 4 Z"/>"#),
            "line 2: <path>: path segment 3 is a cubic curve (C, S)",
        ),
        (
            "arc.svg",
            svg(r#"<path d="M0 0 h4 a2 2 0 0 1 -4 0 z"/>"#),
            "path segment 3 is an elliptical arc (A)",
        ),
        (
            "open-polyline.svg",
            svg(r#"<polyline points="0,0 4,0 4,4 0,4"/>"#),
            "an open polyline (its last point [0.0, 4.0] is not its first [0.0, 0.0])",
        ),
        (
            "open-path.svg",
            svg(r#"<path d="M0 0 L4 0 L4 4 L0 4"/>"#),
            "an open path",
        ),
        (
            "bowtie.svg",
            svg(r#"<polygon points="0,0 1,1 1,0 0,1"/>"#),
            "edges 0 and 2 intersect: the polygon is not simple",
        ),
        (
            "two.svg",
            svg("<polygon points=\"0,0 1,0 0,1\"/>\n<rect width=\"1\" height=\"1\"/>"),
            "2 shapes (<polygon> at line 2, <rect> at line 3)",
        ),
        (
            "hole.svg",
            svg(r#"<path d="M0 0 H4 V4 H0 Z M1 1 H2 V2 Z"/>"#),
            "more than one subpath",
        ),
        ("none.svg", svg("<circle r=\"1\"/>"), "no outline"),
        (
            "odd.svg",
            svg(r#"<polygon points="0,0 4,0 4"/>"#),
            "an odd count of numbers (5)",
        ),
        (
            "defs.svg",
            svg(r#"<defs><polygon points="0,0 1,0 0,1"/></defs>"#),
            "inside <defs>",
        ),
        ("garbage.svg", "<svg><polygon".to_string(), "not valid SVG"),
        (
            "html.svg",
            "<html><body/></html>".to_string(),
            "the root element is <html>",
        ),
    ];
    for (name, text, why) in &cases {
        let path = write(&dir, name, text);
        let (code, _, err) = plan(&path, &[]);
        assert_eq!(code, Some(1), "{name}: {err}");
        assert!(err.contains(why), "{name}: {err}");
        assert!(err.contains(name), "{name} is not named: {err}");
    }
}

/// `--simplify TOL` plans on the polygon it names: the vertices the stderr note lists, in
/// a file of their own, give the same rows; the note counts what it removed; a bad
/// tolerance is refused naming the flag.
#[test]
fn simplify_plans_on_the_polygon_it_reports() {
    let dir = tempfile::tempdir().unwrap();
    // A 6 x 4 rectangle traced with a wobble of 0.01 along every side: 200 vertices.
    let mut ring: Vec<[f64; 2]> = Vec::new();
    let corners = [[0.0, 0.0], [6.0, 0.0], [6.0, 4.0], [0.0, 4.0]];
    for side in 0..4 {
        let (a, b): ([f64; 2], [f64; 2]) = (corners[side], corners[(side + 1) % 4]);
        for k in 0..50 {
            let t = f64::from(k) / 50.0;
            let wobble = if k % 2 == 1 { 0.01 } else { 0.0 };
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let length = (dx * dx + dy * dy).sqrt();
            // Inward, off the straight side.
            let (nx, ny) = (-dy / length, dx / length);
            ring.push([a[0] + t * dx + wobble * nx, a[1] + t * dy + wobble * ny]);
        }
    }
    let traced = write(
        &dir,
        "traced.json",
        &serde_json::json!({ "vertices": ring }).to_string(),
    );
    let (code, rows, err) = plan(
        &traced,
        &["--simplify", "0.05", "--top", "4", "--bits", "6"],
    );
    assert_eq!(code, Some(0), "{err}");
    assert!(err.contains("removed by --simplify"), "{err}");
    let listed = err
        .lines()
        .find_map(|l| l.split("the file's vertices ").nth(1))
        .and_then(|rest| rest.split(';').next())
        .expect("the note lists the vertices planned on");
    let mut kept: Vec<usize> = Vec::new();
    for run in listed.split(", ") {
        match run.split_once('-') {
            Some((a, b)) => kept.extend(a.parse::<usize>().unwrap()..=b.parse().unwrap()),
            None => kept.push(run.parse().unwrap()),
        }
    }
    assert_eq!(kept, [0, 50, 100, 150], "the four corners");
    let corners_file = write(
        &dir,
        "corners.json",
        &serde_json::json!({ "vertices": kept.iter().map(|&i| ring[i]).collect::<Vec<_>>() })
            .to_string(),
    );
    let (code, expected, err) = plan(&corners_file, &["--top", "4", "--bits", "6"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(rows, expected);
    let (code, _, err) = plan(&traced, &["--simplify", "-0.5"]);
    assert_eq!(code, Some(1), "{err}");
    assert!(
        err.contains("--simplify -0.5: the simplification tolerance must be finite and at least 0"),
        "{err}"
    );
}

/// `--flatten TOL`: an SVG path of curves (a circle as two arcs, in a translated group)
/// becomes a polygon whose vertices lie on the circle and whose edges stay within the
/// tolerance of it; the note prints that polygon, and planning it as JSON gives the same
/// rows; without the flag the curve is refused pointing at it; bad uses are refused.
#[test]
fn flatten_turns_curves_into_the_polygon_it_prints() {
    let dir = tempfile::tempdir().unwrap();
    let svg = write(
        &dir,
        "circle.svg",
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">
  <g transform="translate(100 100)">
    <path d="M 50 0 A 50 50 0 0 1 -50 0 A 50 50 0 0 1 50 0 Z"/>
  </g>
</svg>"#,
    );
    let (code, _, err) = plan(&svg, &[]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("line 3: <path>: path segment 2 is an elliptical arc (A)")
            && err.contains("--flatten TOL"),
        "{err}"
    );
    let tolerance = 0.25;
    let (code, rows, err) = plan(&svg, &["--flatten", "0.25", "--top", "3", "--bits", "6"]);
    assert_eq!(code, Some(0), "{err}");
    let json = err
        .lines()
        .find_map(|l| l.split("count this flattened outline: ").nth(1))
        .expect("the note prints the flattened outline");
    let outline: serde_json::Value = serde_json::from_str(json).unwrap();
    let vertices: Vec<[f64; 2]> = serde_json::from_value(outline["vertices"].clone()).unwrap();
    assert!(vertices.len() > 20, "{}", vertices.len());
    let radius = |p: [f64; 2]| ((p[0] - 100.0).powi(2) + (p[1] - 100.0).powi(2)).sqrt();
    // Arcs are cubic Beziers first (svgtypes: here within about 4e-4 of the radius),
    // then flattened.
    for (k, &p) in vertices.iter().enumerate() {
        assert!((radius(p) - 50.0).abs() < 0.05, "vertex {k}: {}", radius(p));
        let q = vertices[(k + 1) % vertices.len()];
        let middle = [(p[0] + q[0]) / 2.0, (p[1] + q[1]) / 2.0];
        assert!(50.0 - radius(middle) < tolerance + 0.05, "edge {k}");
    }
    let copy = write(&dir, "flattened.json", json);
    let (code, expected, err) = plan(&copy, &["--top", "3", "--bits", "6"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(rows, expected);
    let (code, _, err) = plan(L_SHAPE, &["--flatten", "0.25"]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("--flatten: ") && err.contains("is not SVG"),
        "{err}"
    );
    let (code, _, err) = plan(&svg, &["--flatten", "0"]);
    assert_eq!(code, Some(1));
    assert!(
        err.contains("--flatten 0: the tolerance must be a positive distance"),
        "{err}"
    );
}
