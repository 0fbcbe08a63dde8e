//! The polygon files every front reads: the project's JSON `{"vertices": [[x, y], ...]}`,
//! a GeoJSON Polygon (a geometry, or a Feature holding one, as shapely's `to_geojson` and
//! GIS tools write it), WKT `POLYGON ((x y, ...))` or an SVG drawing of one shape
//! ([`svg`]); by the caller's choice, else the name's extension (`.geojson`, `.wkt`,
//! `.svg`), else the text (an SVG starts with `<`, WKT with `POLYGON`, a JSON object with
//! `"type"` is GeoJSON). The outer ring becomes the planner's polygon through
//! [`Outline`], which removes a closing vertex, repeated vertices and straight runs and
//! says so; [`notes`] words that for a person. The command reads files with it, the page
//! what is dropped or pasted on it.
//!
//! ```
//! use forceclosure_report::outline::read_outline;
//! let wkt = "POLYGON ((0 0, 4 0, 4 1, 1 1, 1 4, 0 4, 0 0))";
//! let read = read_outline(wkt, "pasted", None, None)?;
//! assert_eq!(read.outline.polygon().len(), 6);
//! assert_eq!(read.outline.changes().len(), 1, "the closing vertex");
//! # Ok::<(), anyhow::Error>(())
//! ```

pub mod svg;

use anyhow::{anyhow, bail, Context, Result};
use forceclosure::synthesis::{Outline, OutlineChange};
use serde_json::Value;

/// The formats of a polygon file.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "clap", derive(clap::ValueEnum))]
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
    let start = text.trim_start();
    let starts_with = |word: &str| {
        start
            .get(..word.len())
            .is_some_and(|s| s.eq_ignore_ascii_case(word))
    };
    if lower.ends_with(".wkt") {
        PolygonFormat::Wkt
    } else if lower.ends_with(".svg") {
        PolygonFormat::Svg
    } else if lower.ends_with(".json") || lower.ends_with(".geojson") {
        if lower.ends_with(".geojson") || geojson_inside() {
            PolygonFormat::Geojson
        } else {
            PolygonFormat::Json
        }
    } else if start.starts_with('<') {
        PolygonFormat::Svg
    } else if starts_with("POLYGON") || starts_with("MULTIPOLYGON") {
        PolygonFormat::Wkt
    } else if lower.ends_with(".geojson") || geojson_inside() {
        PolygonFormat::Geojson
    } else {
        PolygonFormat::Json
    }
}

/// An outline read from a file, and what the reading itself has to say (a flattened
/// curve, with the polygon it became).
pub struct ReadOutline {
    /// The outline, cleaned as [`Outline::new`] cleans it.
    pub outline: Outline,
    /// Sentences for a person, each without the file's name.
    pub notes: Vec<String>,
}

/// Reads a polygon file in any of its formats (`format`, else as the module docs say);
/// `flatten` turns an SVG path's curves into straight segments within that distance
/// ([`svg::svg_ring`]). Errors name the file (`path`, any name) and the vertex or the part
/// of the file that is wrong.
///
/// # Errors
/// An empty or unreadable file, a shape that is no simple polygon, `flatten` on a file
/// that is not SVG.
pub fn read_outline(
    text: &str,
    path: &str,
    format: Option<PolygonFormat>,
    flatten: Option<f64>,
) -> Result<ReadOutline> {
    if text.trim().is_empty() {
        bail!("{path}: the file is empty");
    }
    let format = format_of(text, path, format);
    if flatten.is_some() && format != PolygonFormat::Svg {
        bail!("--flatten: {path} is not SVG: only an SVG path has curves to flatten");
    }
    let mut notes = Vec::new();
    let vertices = match format {
        PolygonFormat::Json => json_vertices(text, path)?,
        PolygonFormat::Geojson => geojson_ring(text, path)?,
        PolygonFormat::Wkt => wkt_ring(text, path)?,
        PolygonFormat::Svg => svg::svg_ring(text, path, flatten, &mut notes)?,
    };
    let outline = Outline::new(&vertices).map_err(|e| anyhow!("{path}: {e}"))?;
    Ok(ReadOutline { outline, notes })
}

/// What [`Outline`] removed and which given vertices it kept, for a person: the first
/// few changes, then a count by kind (a traced contour merges hundreds of vertices), and
/// the kept vertices as runs (`0, 2-6`); empty when nothing changed.
pub fn notes(outline: &Outline) -> Vec<String> {
    const SHOWN: usize = 5;
    let changes = outline.changes();
    if changes.is_empty() {
        return Vec::new();
    }
    let mut out: Vec<String> = changes
        .iter()
        .take(SHOWN)
        .map(ToString::to_string)
        .collect();
    if changes.len() > SHOWN {
        let merged = changes
            .iter()
            .filter(|c| matches!(c, OutlineChange::CollinearVertexMerged { .. }))
            .count();
        let simplified = changes
            .iter()
            .filter(|c| matches!(c, OutlineChange::SimplifiedAway { .. }))
            .count();
        out.push(format!(
            "and {} more ({merged} on straight edges merged, {simplified} removed by --simplify, {} repeated or closing dropped)",
            changes.len() - SHOWN,
            changes.len() - merged - simplified
        ));
    }
    let kept = outline.source_vertices();
    out.push(format!(
        "planning on {} vertices, the file's vertices {}; edge i starts at the i-th of them",
        kept.len(),
        ranges(kept)
    ));
    out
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
