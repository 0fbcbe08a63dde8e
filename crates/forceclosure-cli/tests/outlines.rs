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
    assert!(
        err.contains("the file's vertices 0, 2, 3, 4, 5, 6"),
        "{err}"
    );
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
