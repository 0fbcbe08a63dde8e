//! The polygon file of `plan` and `gait`: read by `forceclosure_report::outline` (JSON,
//! GeoJSON, WKT, SVG; the same reader as the page's), simplified when asked, and what was
//! removed said on stderr.

use anyhow::{anyhow, Result};
use forceclosure::synthesis::Polygon;
pub use forceclosure_report::outline::{read_outline, PolygonFormat};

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

/// The polygon `plan` and `gait` plan on, with what the reader and the outline say
/// written to stderr: what was removed, and which of the file's vertices the polygon's
/// are (its edges, which the output numbers, start at them).
pub fn outline_for_planning(text: &str, path: &str, options: &OutlineOptions) -> Result<Polygon> {
    let read = read_outline(text, path, options.format, options.flatten)?;
    let mut outline = read.outline;
    if let Some(tolerance) = options.simplify {
        outline = outline
            .simplified(tolerance)
            .map_err(|e| anyhow!("{path}: --simplify {tolerance}: {e}"))?;
    }
    let note: String = read
        .notes
        .iter()
        .chain(&forceclosure_report::outline::notes(&outline))
        .map(|n| format!("forceclosure: {path}: {n}\n"))
        .collect();
    // A closed stderr must not stop the run.
    let _ = std::io::Write::write_all(&mut std::io::stderr(), note.as_bytes());
    Ok(outline.into_polygon())
}
