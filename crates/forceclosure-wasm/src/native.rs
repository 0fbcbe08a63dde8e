//! The bindings as plain Rust: each returns the JSON (or value) the page receives, or the
//! error message it shows, naming the contact, finger or field at fault.
//!
//! ```
//! use forceclosure_wasm::native;
//! // Three fingers around the unit circle, pushing inward, mu = 0.3.
//! let contacts = [1.0, 0.0, -1.0, 0.0, -0.5, 0.9, 0.5, -0.9, -0.5, -0.9, 0.5, 0.9];
//! assert_eq!(native::is_force_closure(&contacts, &[0.3]), Ok(true));
//! let json: serde_json::Value = serde_json::from_str(&native::analyze(&contacts, &[0.3])?).unwrap();
//! assert_eq!(json["force_closure"], true);
//! assert_eq!(native::is_force_closure(&contacts[..5], &[0.3]).unwrap_err(),
//!            "expected 4 numbers per contact (x, y, nx, ny), got 5");
//! # Ok::<(), String>(())
//! ```

use forceclosure::analysis::analyze_cones;
use forceclosure::synthesis::{self, is_force_closure_on_edges, plan_tuple, Polygon};
use forceclosure::{cones_from_values, EdgeContact, Friction, FrictionCone};
use forceclosure_report::plan::{plan_json, row_summary};
use serde_json::{json, Value};

/// The page's polygons have few edges; planning every tuple of more would keep the tab
/// busy for seconds, so the page plans at most this many tuples at once.
pub const MAX_TUPLES: usize = 20_000;

/// The largest grid the page plans on (`m / 2^bits`).
pub const MAX_BITS: u32 = 16;

fn cones(contacts: &[f64], mu: &[f64]) -> Result<Vec<FrictionCone>, String> {
    if !contacts.len().is_multiple_of(4) {
        return Err(format!(
            "expected 4 numbers per contact (x, y, nx, ny), got {}",
            contacts.len()
        ));
    }
    let values: Vec<[f64; 4]> = contacts
        .chunks_exact(4)
        .map(|c| [c[0], c[1], c[2], c[3]])
        .collect();
    cones_from_values(&values, mu).map_err(|e| e.to_string())
}

/// `forceclosure explain --json` for the grasp.
pub fn analyze(contacts: &[f64], mu: &[f64]) -> Result<String, String> {
    let cones = cones(contacts, mu)?;
    let a = analyze_cones(&cones);
    Ok(forceclosure_report::explain::json(None, &cones, &a).to_string())
}

/// The exact verdict.
pub fn is_force_closure(contacts: &[f64], mu: &[f64]) -> Result<bool, String> {
    Ok(forceclosure::is_force_closure_cones(&cones(contacts, mu)?))
}

/// Minimal friction, as `explain --json`'s `min_mu` object: `{"lower", "upper", "note",
/// "question"}` (`shared_mu` when every contact has the same coefficient, otherwise
/// `scale_of_each_contacts_mu`).
///
/// ```
/// use forceclosure_wasm::native::min_friction;
/// // Two opposed fingers 2 apart, offset by 0.8: the slope is the f64 0.4 itself (0.8 / 2
/// // is exact), and force closure needs mu strictly above it.
/// let m: serde_json::Value = serde_json::from_str(&min_friction(&[-1.0, 0.0, 1.0, 0.0, 1.0, 0.8, -1.0, 0.0], &[0.5])?).unwrap();
/// assert_eq!(m["question"], "shared_mu");
/// assert_eq!((m["lower"].as_f64(), m["upper"].as_f64()), (Some(0.4), Some(0.4000000000000001)));
/// # Ok::<(), String>(())
/// ```
pub fn min_friction(contacts: &[f64], mu: &[f64]) -> Result<String, String> {
    Ok(forceclosure_report::explain::min_mu_json(&cones(contacts, mu)?).to_string())
}

/// The Ferrari-Canny measures, as `explain --json`'s `quality` object (reference point the
/// contacts' centroid, length the farthest contact).
pub fn quality(contacts: &[f64], mu: &[f64]) -> Result<String, String> {
    Ok(forceclosure_report::explain::quality_json(&cones(contacts, mu)?).to_string())
}

/// `x` with Rust's shortest round-trip formatting, as the command prints numbers.
pub fn format_f64(x: f64) -> String {
    format!("{x:?}")
}

/// `text` as an `f64`, correctly rounded, as the command reads numbers (the one parser of
/// `forceclosure_report::number`: decimal or scientific notation; `inf` and `NaN` parse,
/// and the library then rejects them naming the contact and field; a finite spelling
/// beyond `f64` is out of range, as in the command).
///
/// ```
/// use forceclosure_wasm::native::parse_f64;
/// assert_eq!(parse_f64(" 0.1 "), Ok(0.1));
/// assert_eq!(parse_f64("1e-400"), Ok(0.0));
/// assert!(parse_f64("0x10").unwrap_err().contains("not a number"));
/// assert!(parse_f64("1e400").unwrap_err().contains("out of the range of f64"));
/// ```
pub fn parse_f64(text: &str) -> Result<f64, String> {
    use forceclosure_report::number::{describe, parse_number, quote_field, NumberError};
    // The page puts the field's label in front, so the words start at the value; a word
    // that is no number gets a hint of what one looks like.
    let value = text.trim().as_bytes();
    parse_number(text.as_bytes()).map_err(|e| match e {
        NumberError::Invalid => format!(
            "{} is not a number (write it as 0.25, -3 or 1e-7)",
            quote_field(value)
        ),
        _ => describe(value, e),
    })
}

/// The `forceclosure check` line for the grasp (validated first, so the line runs).
///
/// ```
/// use forceclosure_wasm::native::check_command;
/// let line = check_command(&[1.0, 0.0, -1.0, 0.0, -1.0, 0.1, 1.0, 0.0], 0.5)?;
/// assert_eq!(line, "forceclosure check --mu 0.5 --contact=1.0,0.0,-1.0,0.0 --contact=-1.0,0.1,1.0,0.0");
/// # Ok::<(), String>(())
/// ```
pub fn check_command(contacts: &[f64], mu: f64) -> Result<String, String> {
    cones(contacts, &[mu])?;
    let mut line = format!("forceclosure check --mu {}", format_f64(mu));
    for c in contacts.chunks_exact(4) {
        let values: Vec<String> = c.iter().map(|&v| format_f64(v)).collect();
        line.push_str(&format!(" --contact={}", values.join(",")));
    }
    Ok(line)
}

/// A dropped or pasted outline (`name`: the file's name, or `""` for pasted text; the
/// format by its extension, else by the text), read as the command reads a polygon
/// file: `{"vertices": [[x, y], ...], "source_vertices": [...], "notes": [...]}`, the
/// polygon planned on, the given number of each vertex, and what was removed.
///
/// ```
/// use forceclosure_wasm::native::read_outline;
/// let svg = r#"<svg xmlns="http://www.w3.org/2000/svg"><polygon points="0,0 2,0 4,0 4,3"/></svg>"#;
/// let read: serde_json::Value = serde_json::from_str(&read_outline(svg, "")?).unwrap();
/// assert_eq!(read["vertices"], serde_json::json!([[0.0, 0.0], [4.0, 0.0], [4.0, 3.0]]));
/// assert_eq!(read["source_vertices"], serde_json::json!([0, 2, 3]));
/// assert!(read["notes"][0].as_str().unwrap().contains("vertex 1 lies on the straight edge"));
/// assert!(read_outline("POLYGON ((0 0, 1 1, 1 0, 0 1))", "").unwrap_err().contains("intersect"));
/// # Ok::<(), String>(())
/// ```
pub fn read_outline(text: &str, name: &str) -> Result<String, String> {
    let shown = if name.is_empty() {
        "pasted outline"
    } else {
        name
    };
    let read = forceclosure_report::outline::read_outline(text, shown, None, None)
        .map_err(|e| e.to_string())?;
    let vertices: Vec<[f64; 2]> = read
        .outline
        .polygon()
        .vertices()
        .iter()
        .map(|p| [p.x, p.y])
        .collect();
    let notes: Vec<String> = read
        .notes
        .into_iter()
        .chain(forceclosure_report::outline::notes(&read.outline))
        .collect();
    Ok(serde_json::json!({
        "vertices": vertices,
        "source_vertices": read.outline.source_vertices(),
        "notes": notes,
    })
    .to_string())
}

/// The polygon of flat vertices `x0, y0, x1, y1, ...`, validated by the library.
///
/// ```
/// use forceclosure_wasm::native::check_polygon;
/// assert_eq!(check_polygon(&[0.0, 0.0, 2.0, 0.0, 2.0, 2.0, 0.0, 2.0]), Ok(true));
/// assert_eq!(check_polygon(&[0.0, 0.0, 2.0, 0.0, 2.0]).unwrap_err(), "vertices: 5 numbers; give x, y for each vertex");
/// assert!(check_polygon(&[0.0, 0.0, 2.0, 0.0, 4.0, 0.0]).is_err());
/// ```
pub fn check_polygon(vertices: &[f64]) -> Result<bool, String> {
    polygon(vertices).map(|p| p.is_counter_clockwise())
}

fn polygon(vertices: &[f64]) -> Result<Polygon, String> {
    if !vertices.len().is_multiple_of(2) {
        return Err(format!(
            "vertices: {} numbers; give x, y for each vertex",
            vertices.len()
        ));
    }
    let pairs: Vec<[f64; 2]> = vertices.chunks_exact(2).map(|v| [v[0], v[1]]).collect();
    Polygon::new(&pairs).map_err(|e| format!("polygon: {e}"))
}

fn frictions(mu: &[f64]) -> Result<Vec<Friction>, String> {
    mu.iter()
        .enumerate()
        .map(|(i, &m)| Friction::new(m).map_err(|e| format!("mu {}: {e}", i + 1)))
        .collect()
}

fn edge_list(edges: &[u32]) -> Vec<usize> {
    edges.iter().map(|&e| e as usize).collect()
}

/// Fingers at `params[i]` along `edges[i]`: the rounded contacts and the exact verdict on
/// the edges.
pub fn edge_grasp(
    vertices: &[f64],
    edges: &[u32],
    params: &[f64],
    mu: &[f64],
) -> Result<String, String> {
    let shape = polygon(vertices)?;
    if edges.len() != params.len() {
        return Err(format!(
            "{} edges but {} parameters: one of each per finger",
            edges.len(),
            params.len()
        ));
    }
    synthesis::friction_count(mu.len(), edges.len()).map_err(|e| e.to_string())?;
    let friction = frictions(mu)?;
    let mut on_edges: Vec<EdgeContact> = Vec::with_capacity(edges.len());
    let mut rounded: Vec<[f64; 4]> = Vec::with_capacity(edges.len());
    for (finger, (&e, &s)) in edges.iter().zip(params).enumerate() {
        let f = forceclosure::synthesis::finger_friction(&friction, finger);
        let at = |err: forceclosure::InputError| format!("finger {}: {err}", finger + 1);
        let e = e as usize;
        if e >= shape.len() {
            // The planner's own words for it.
            return Err(synthesis::PlanError::NoSuchEdge {
                finger: finger + 1,
                edge: e,
                edges: shape.len(),
            }
            .to_string());
        }
        on_edges.push(shape.edge_contact(e, s, f).map_err(at)?);
        let c = shape.approximate_contact(e, s).map_err(at)?;
        rounded.push([c.point().x, c.point().y, c.normal().x, c.normal().y]);
    }
    let force_closure = is_force_closure_on_edges(&on_edges);
    Ok(json!({
        "contacts": rounded,
        "force_closure": force_closure,
        "verdict_text": forceclosure_report::explain::verdict_words(force_closure),
    })
    .to_string())
}

/// A finger gait as `forceclosure gait` prints it: `hold` fingers from the start grasp
/// (`start_edges[i]`, `start_s[i]` for finger `i`) to the goal, on the grid `m / 2^bits`,
/// each contact certified within `tolerance` grid steps, with a spare finger or sliding
/// only. A gait that does not exist is JSON with its reason; bad input is an error.
///
/// ```
/// use forceclosure_wasm::native::gait;
/// let square = [0.0, 0.0, 2.0, 0.0, 2.0, 2.0, 0.0, 2.0];
/// let g: serde_json::Value = serde_json::from_str(
///     &gait(&square, 1.2, 2, &[0, 2], &[0.5, 0.5], &[1, 3], &[0.5, 0.5], 3, 0, true)?,
/// ).unwrap();
/// assert_eq!((g["found"].as_bool(), g["steps"].as_array().map(Vec::len)), (Some(true), Some(4)));
/// # Ok::<(), String>(())
/// ```
#[allow(clippy::too_many_arguments)]
pub fn gait(
    vertices: &[f64],
    mu: f64,
    hold: usize,
    start_edges: &[u32],
    start_s: &[f64],
    goal_edges: &[u32],
    goal_s: &[f64],
    bits: u32,
    tolerance: u32,
    spare_finger: bool,
) -> Result<String, String> {
    use forceclosure::synthesis::{plan_gait, FingerAt, GaitOptions};
    use forceclosure_report::gait::{gait_json, reason_name};
    let shape = polygon(vertices)?;
    let friction = Friction::new(mu).map_err(|e| format!("mu: {e}"))?;
    let fingers = |which: &str, edges: &[u32], s: &[f64]| -> Result<Vec<FingerAt>, String> {
        if edges.len() != s.len() {
            return Err(format!(
                "{which} grasp: {} edges but {} parameters",
                edges.len(),
                s.len()
            ));
        }
        Ok(edges
            .iter()
            .zip(s)
            .map(|(&e, &s)| FingerAt {
                edge: e as usize,
                s,
            })
            .collect())
    };
    let (start, goal) = (
        fingers("start", start_edges, start_s)?,
        fingers("goal", goal_edges, goal_s)?,
    );
    let options = GaitOptions {
        tolerance,
        spare_finger,
        // The page waits for the answer: a search this long takes seconds.
        max_explored: 200_000,
        ..GaitOptions::new(hold, bits)
    };
    let result = plan_gait(&shape, friction, options, &start, &goal);
    if let Err(e) = &result {
        if reason_name(e).is_none() {
            return Err(e.to_string());
        }
    }
    Ok(gait_json(&shape, &result).to_string())
}

/// A plan row (the JSON [`plan`] returns) in a sentence, from its `edges`, `proof` and
/// `width`, on the grid `2^-bits` (no JSON parsing here: it would add a deserialiser to
/// the module).
///
/// ```
/// use forceclosure_wasm::native::plan_summary;
/// assert!(plan_summary(&[0, 0], Some("forces_do_not_span"), None, 6).starts_with("No force-closure grasp on edges 0, 0: proved"));
/// ```
pub fn plan_summary(edges: &[u32], proof: Option<&str>, width: Option<f64>, bits: u32) -> String {
    row_summary(&edge_list(edges), proof, width, bits)
}

/// One tuple's plan (`forceclosure plan --edges`).
pub fn plan(vertices: &[f64], edges: &[u32], mu: &[f64], bits: u32) -> Result<String, String> {
    let shape = polygon(vertices)?;
    if bits > MAX_BITS {
        return Err(format!("bits: at most {MAX_BITS} on the page, got {bits}"));
    }
    let p =
        plan_tuple(&shape, &edge_list(edges), &frictions(mu)?, bits).map_err(|e| e.to_string())?;
    Ok(plan_json(&shape, &p).to_string())
}

/// Every tuple of `fingers` edges, widest region first (`forceclosure plan --rank`), the
/// first `best` of them.
pub fn plan_polygon(
    vertices: &[f64],
    fingers: usize,
    mu: &[f64],
    bits: u32,
    best: usize,
) -> Result<String, String> {
    let shape = polygon(vertices)?;
    if bits > MAX_BITS {
        return Err(format!("bits: at most {MAX_BITS} on the page, got {bits}"));
    }
    let tuples = synthesis::edge_tuples(shape.len(), fingers).count();
    if tuples > MAX_TUPLES {
        return Err(format!(
            "{tuples} tuples of {fingers} edges: the page plans at most {MAX_TUPLES} (use `forceclosure plan`)"
        ));
    }
    let plans = synthesis::plan_polygon(&shape, fingers, &frictions(mu)?, bits)
        .map_err(|e| e.to_string())?;
    let rows: Vec<Value> = plans
        .iter()
        .take(best)
        .map(|p| plan_json(&shape, p))
        .collect();
    Ok(Value::Array(rows).to_string())
}
