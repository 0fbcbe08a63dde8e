//! The polygon file of `plan` and `gait`: the project's JSON `{"vertices": [[x, y], ...]}`,
//! a GeoJSON Polygon (a geometry, or a Feature holding one, as shapely's `to_geojson` and
//! GIS tools write it), WKT `POLYGON ((x y, ...))` or an SVG drawing of one shape
//! ([`super::svg`]); by extension (`.geojson`, `.wkt`, `.svg`; a `.json` file holding a
//! `"type"` is GeoJSON) or by `--polygon-format`. The outer ring
//! becomes the planner's polygon through [`Outline`], which removes a closing vertex,
//! repeated vertices and straight runs and says so.

use anyhow::{anyhow, bail, Context, Result};
use forceclosure::synthesis::{Outline, OutlineChange, Polygon};
use serde_json::Value;

/// The formats of a polygon file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PolygonFormat {
    /// `{"vertices": [[x, y], ...]}`.
    Json,
    /// A GeoJSON Polygon, or a Feature (or a collection of one) holding one.
    Geojson,
    /// Well-known text: `POLYGON ((x y, ...))`.
    Wkt,
    /// An SVG drawing of one polygon, closed polyline, straight-segment path or rect.
    Svg,
}

/// The format of a file: the flag, else its extension, else (for JSON) what it holds.
fn format_of(text: &str, path: &str, flag: Option<PolygonFormat>) -> PolygonFormat {
    if let Some(f) = flag {
        return f;
    }
    let lower = path.to_ascii_lowercase();
    let geojson_inside = || {
        serde_json::from_str::<Value>(text)
            .ok()
            .is_some_and(|v| v.get("type").is_some() && v.get("vertices").is_none())
    };
    if lower.ends_with(".wkt") {
        PolygonFormat::Wkt
    } else if lower.ends_with(".svg") {
        PolygonFormat::Svg
    } else if lower.ends_with(".geojson") || geojson_inside() {
        PolygonFormat::Geojson
    } else {
        PolygonFormat::Json
    }
}

/// Reads a polygon file in any of its formats; errors name the file and the vertex or
/// the part of the file that is wrong.
pub fn read_outline(
    text: &str,
    path: &str,
    flag: Option<PolygonFormat>,
    flatten: Option<f64>,
) -> Result<Outline> {
    if text.trim().is_empty() {
        bail!("{path}: the file is empty");
    }
    let format = format_of(text, path, flag);
    if flatten.is_some() && format != PolygonFormat::Svg {
        bail!("--flatten: {path} is not SVG: only an SVG path has curves to flatten");
    }
    let vertices = match format {
        PolygonFormat::Json => json_vertices(text, path)?,
        PolygonFormat::Geojson => geojson_ring(text, path)?,
        PolygonFormat::Wkt => wkt_ring(text, path)?,
        PolygonFormat::Svg => super::svg::svg_ring(text, path, flatten)?,
    };
    Outline::new(&vertices).map_err(|e| anyhow!("{path}: {e}"))
}

/// How `plan` and `gait` read their outline: the format (else by extension), the
/// tolerances of curve flattening (SVG) and of simplification.
pub struct OutlineOptions {
    /// `--polygon-format`.
    pub format: Option<PolygonFormat>,
    /// `--flatten TOL`.
    pub flatten: Option<f64>,
    /// `--simplify TOL`.
    pub simplify: Option<f64>,
}

/// [`read_outline`]'s polygon for `plan` and `gait`, with what was removed from the
/// outline written to stderr, and which of the file's vertices the polygon's are (its
/// edges, which the output numbers, start at them).
pub fn outline_for_planning(text: &str, path: &str, options: &OutlineOptions) -> Result<Polygon> {
    let mut outline = read_outline(text, path, options.format, options.flatten)?;
    if let Some(tolerance) = options.simplify {
        outline = outline
            .simplified(tolerance)
            .map_err(|e| anyhow!("{path}: --simplify {tolerance}: {e}"))?;
    }
    if !outline.changes().is_empty() {
        let mut note = String::new();
        // A traced contour merges hundreds of vertices: the first few, then a count.
        const SHOWN: usize = 5;
        let changes = outline.changes();
        for change in changes.iter().take(SHOWN) {
            note.push_str(&format!("forceclosure: {path}: {change}\n"));
        }
        if changes.len() > SHOWN {
            let merged = changes
                .iter()
                .filter(|c| matches!(c, OutlineChange::CollinearVertexMerged { .. }))
                .count();
            let simplified = changes
                .iter()
                .filter(|c| matches!(c, OutlineChange::SimplifiedAway { .. }))
                .count();
            note.push_str(&format!(
                "forceclosure: {path}: and {} more ({merged} on straight edges merged, {simplified} removed by --simplify, {} repeated or closing dropped)\n",
                changes.len() - SHOWN,
                changes.len() - merged - simplified
            ));
        }
        let kept = outline.source_vertices();
        note.push_str(&format!(
            "forceclosure: {path}: planning on {} vertices, the file's vertices {}; edge i starts at the i-th of them\n",
            kept.len(),
            ranges(kept)
        ));
        // A closed stderr must not stop the run.
        let _ = std::io::Write::write_all(&mut std::io::stderr(), note.as_bytes());
    }
    Ok(outline.into_polygon())
}

fn json_vertices(text: &str, path: &str) -> Result<Vec<[f64; 2]>> {
    let value: Value =
        serde_json::from_str(text).with_context(|| format!("{path}: not valid JSON"))?;
    let Some(list) = value.get("vertices").and_then(Value::as_array) else {
        bail!("{path}: expected an object with a \"vertices\" array of [x, y] pairs");
    };
    let mut vertices = Vec::with_capacity(list.len());
    for (i, v) in list.iter().enumerate() {
        let pair = v.as_array().filter(|a| a.len() == 2);
        let xy = pair.and_then(|a| Some([a[0].as_f64()?, a[1].as_f64()?]));
        let Some(xy) = xy else {
            bail!("{path}: vertex {i}: expected [x, y] with two numbers, found {v}");
        };
        vertices.push(xy);
    }
    Ok(vertices)
}

/// The outer ring of a polygon given as rings of positions: holes are refused (the
/// planner grasps one boundary).
fn outer_ring(rings: &[Vec<[f64; 2]>], path: &str, what: &str) -> Result<Vec<[f64; 2]>> {
    match rings {
        [] => bail!("{path}: the {what} has no ring"),
        [outer] => Ok(outer.clone()),
        [_, holes @ ..] => bail!(
            "{path}: the {what} has {} hole(s); holes are not supported: give the outer ring alone",
            holes.len()
        ),
    }
}

fn geojson_ring(text: &str, path: &str) -> Result<Vec<[f64; 2]>> {
    use geojson::{GeoJson, GeometryValue};
    let parsed: GeoJson = text
        .parse()
        .map_err(|e| anyhow!("{path}: not a GeoJSON object: {e}"))?;
    let geometry = match parsed {
        GeoJson::Geometry(g) => g,
        GeoJson::Feature(f) => f
            .geometry
            .ok_or_else(|| anyhow!("{path}: the Feature has no geometry"))?,
        GeoJson::FeatureCollection(c) => {
            let count = c.features.len();
            let mut features = c.features.into_iter();
            match (features.next(), count) {
                (Some(f), 1) => f
                    .geometry
                    .ok_or_else(|| anyhow!("{path}: the Feature has no geometry"))?,
                _ => bail!("{path}: a FeatureCollection of {count} features: give one polygon"),
            }
        }
    };
    let positions = |rings: &[Vec<geojson::Position>]| -> Result<Vec<Vec<[f64; 2]>>> {
        rings
            .iter()
            .enumerate()
            .map(|(r, ring)| {
                ring.iter()
                    .enumerate()
                    .map(|(i, p)| match p.as_slice() {
                        [x, y, ..] => Ok([*x, *y]),
                        _ => Err(anyhow!("{path}: ring {r}, position {i}: expected [x, y]")),
                    })
                    .collect()
            })
            .collect()
    };
    match &geometry.value {
        GeometryValue::Polygon { coordinates } => {
            outer_ring(&positions(coordinates)?, path, "Polygon")
        }
        GeometryValue::MultiPolygon { coordinates } if coordinates.len() == 1 => {
            outer_ring(&positions(&coordinates[0])?, path, "MultiPolygon's polygon")
        }
        GeometryValue::MultiPolygon { coordinates } => bail!(
            "{path}: a MultiPolygon of {} polygons: give one",
            coordinates.len()
        ),
        other => {
            let kind = serde_json::to_value(other)
                .ok()
                .and_then(|v| v.get("type").and_then(Value::as_str).map(str::to_string))
                .unwrap_or_else(|| "geometry".into());
            bail!("{path}: a GeoJSON {kind} is not a polygon")
        }
    }
}

fn wkt_ring(text: &str, path: &str) -> Result<Vec<[f64; 2]>> {
    use std::str::FromStr;
    let parsed = wkt::Wkt::<f64>::from_str(text.trim())
        .map_err(|e| anyhow!("{path}: not valid WKT: {e}"))?;
    let rings = |p: &wkt::types::Polygon<f64>| -> Vec<Vec<[f64; 2]>> {
        p.rings()
            .iter()
            .map(|r| r.coords().iter().map(|c| [c.x, c.y]).collect())
            .collect()
    };
    match &parsed {
        wkt::Wkt::Polygon(p) => outer_ring(&rings(p), path, "POLYGON"),
        wkt::Wkt::MultiPolygon(m) if m.polygons().len() == 1 => {
            outer_ring(&rings(&m.polygons()[0]), path, "MULTIPOLYGON's polygon")
        }
        wkt::Wkt::MultiPolygon(m) => bail!(
            "{path}: a MULTIPOLYGON of {} polygons: give one",
            m.polygons().len()
        ),
        wkt::Wkt::LineString(_) => {
            bail!("{path}: a LINESTRING is not a polygon (an open outline: close it as a POLYGON)")
        }
        _ => bail!("{path}: not a POLYGON"),
    }
}

/// Ascending numbers as runs: `0, 2-5, 9`.
fn ranges(v: &[usize]) -> String {
    let mut out: Vec<String> = Vec::new();
    let mut i = 0;
    while i < v.len() {
        let mut j = i;
        while j + 1 < v.len() && v[j + 1] == v[j] + 1 {
            j += 1;
        }
        out.push(if j == i {
            v[i].to_string()
        } else {
            format!("{}-{}", v[i], v[j])
        });
        i = j + 1;
    }
    out.join(", ")
}
