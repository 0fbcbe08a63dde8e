//! The library in the browser: WebAssembly bindings (wasm-bindgen) for the interactive
//! page in `web/`. Every verdict, analysis, minimal friction, quality and plan the page
//! shows comes from here, so from the same exact code as `forceclosure check`; the page's
//! JavaScript only draws and handles input.
//!
//! Grasps cross the boundary as flat `Float64Array`s of `x, y, nx, ny` per contact (so the
//! page's `f64` values arrive bit for bit) and results come back as the JSON the command
//! prints (`forceclosure explain --json`, `forceclosure plan`), written with shortest
//! round-trip numbers, so `JSON.parse` restores every `f64` exactly.
//!
//! Each binding is a thin wrapper over a plain Rust function of the same name in
//! [`native`], which the crate's tests call without a browser.

use wasm_bindgen::prelude::*;

pub mod native;

fn js<T>(r: Result<T, String>) -> Result<T, JsError> {
    r.map_err(|e| JsError::new(&e))
}

/// The analysis of a grasp as `forceclosure explain --json` prints it: verdict, Section V
/// outcome, origin, dual points with signs, Lemma 2 segments, the deciding condition, the
/// witness, minimal friction and the epsilon quality. `contacts` holds `x, y, nx, ny` per
/// contact; `mu` one coefficient for all or one per contact.
#[wasm_bindgen]
pub fn analyze(contacts: &[f64], mu: &[f64]) -> Result<String, JsError> {
    js(native::analyze(contacts, mu))
}

/// The verdict alone (`forceclosure::is_force_closure_cones`).
#[wasm_bindgen(js_name = isForceClosure)]
pub fn is_force_closure(contacts: &[f64], mu: &[f64]) -> Result<bool, JsError> {
    js(native::is_force_closure(contacts, mu))
}

/// Minimal friction: `{"lower", "upper", "note", "question"}` as in `analyze`'s `min_mu`.
#[wasm_bindgen(js_name = minFriction)]
pub fn min_friction(contacts: &[f64], mu: &[f64]) -> Result<String, JsError> {
    js(native::min_friction(contacts, mu))
}

/// The Ferrari-Canny measures: `{"epsilon_l1", "epsilon_linf", "l1_volume"}`.
#[wasm_bindgen]
pub fn quality(contacts: &[f64], mu: &[f64]) -> Result<String, JsError> {
    js(native::quality(contacts, mu))
}

/// The command line that checks this grasp: `forceclosure check --mu MU --contact=...`.
#[wasm_bindgen(js_name = checkCommand)]
pub fn check_command(contacts: &[f64], mu: f64) -> Result<String, JsError> {
    js(native::check_command(contacts, mu))
}

/// `x` as Rust prints it: the shortest decimal that parses back to the same `f64`.
#[wasm_bindgen(js_name = formatF64)]
pub fn format_f64(x: f64) -> String {
    native::format_f64(x)
}

/// Whether the flat vertices make a simple polygon (the library's checks, the error naming
/// the vertex or the edges); `true` when counter-clockwise.
#[wasm_bindgen(js_name = checkPolygon)]
pub fn check_polygon(vertices: &[f64]) -> Result<bool, JsError> {
    js(native::check_polygon(vertices))
}

/// A dropped or pasted outline (JSON, GeoJSON, WKT, SVG; `name` the file's, or `""`), read
/// as `forceclosure plan` reads a polygon file: `{"vertices", "source_vertices", "notes"}`.
#[wasm_bindgen(js_name = readOutline)]
pub fn read_outline(text: &str, name: &str) -> Result<String, JsError> {
    js(native::read_outline(text, name))
}

/// `text` as an `f64`, correctly rounded by Rust's parser, as the command reads it.
#[wasm_bindgen(js_name = parseF64)]
pub fn parse_f64(text: &str) -> Result<f64, JsError> {
    js(native::parse_f64(text))
}

/// Contacts on a polygon's edges: `{"contacts": [[x, y, nx, ny], ...], "force_closure":
/// bool}` with the rounded contacts (for drawing and for `analyze`) and the exact verdict
/// on the edges (`synthesis::is_force_closure_on_edges`). `vertices` holds the polygon's
/// vertices flat (`x0, y0, x1, y1, ...`), as everywhere here; `edges[i]`, `params[i]` place
/// finger `i`.
#[wasm_bindgen(js_name = edgeGrasp)]
pub fn edge_grasp(
    vertices: &[f64],
    edges: &[u32],
    params: &[f64],
    mu: &[f64],
) -> Result<String, JsError> {
    js(native::edge_grasp(vertices, edges, params, mu))
}

/// A plan row (as [`plan`] returns it) in a sentence, from its `edges`, `proof` (`null`
/// when possible) and `width` (`null` without a region), on the grid `2^-bits`.
#[wasm_bindgen(js_name = planSummary)]
pub fn plan_summary(edges: &[u32], proof: Option<String>, width: Option<f64>, bits: u32) -> String {
    native::plan_summary(edges, proof.as_deref(), width, bits)
}

/// One tuple's plan, as the JSON object `forceclosure plan --edges` prints.
#[wasm_bindgen]
pub fn plan(vertices: &[f64], edges: &[u32], mu: &[f64], bits: u32) -> Result<String, JsError> {
    js(native::plan(vertices, edges, mu, bits))
}

/// Every tuple of `fingers` edges planned, widest region first, as a JSON array of
/// `forceclosure plan --rank`'s objects (the first `best` of them).
#[wasm_bindgen(js_name = planPolygon)]
pub fn plan_polygon(
    vertices: &[f64],
    fingers: usize,
    mu: &[f64],
    bits: u32,
    best: usize,
) -> Result<String, JsError> {
    js(native::plan_polygon(vertices, fingers, mu, bits, best))
}

/// A finger gait, as the JSON `forceclosure gait` prints (`found`, `steps`, `grasps`, or
/// `reason`); at most 200,000 grasps explored.
#[wasm_bindgen]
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
) -> Result<String, JsError> {
    js(native::gait(
        vertices,
        mu,
        hold,
        start_edges,
        start_s,
        goal_edges,
        goal_s,
        bits,
        tolerance,
        spare_finger,
    ))
}

/// The library's version.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}
