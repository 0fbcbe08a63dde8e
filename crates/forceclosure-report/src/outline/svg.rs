//! An outline drawn in SVG: one `polygon`, closed `polyline`, straight-segment `path` or
//! `rect` in the file, in the root's user coordinates (every `transform` of the shape and
//! of its groups applied, innermost first; the root's `viewBox` only frames the drawing
//! and is not applied). The numbers are read as `f64` (roxmltree for the XML, svgtypes for
//! the path data, points and transforms: the layers under usvg, which rounds to `f32`),
//! so without a transform the planner sees the file's numbers exactly; a transform is
//! applied in `f64` arithmetic, rounded. SVG's `y` axis points down: a ring that looks
//! counter-clockwise on screen is clockwise here, which the outline accepts either way.
//!
//! Refused, with the element's line and what to do: a curve or an arc in a path unless
//! `flatten` is given (then flattened within it, by kurbo), a path of several subpaths (holes
//! or several outlines), an open path or polyline, no shape or more than one, a shape
//! inside `use`, a nested `svg` or a `clipPath`/`mask`/`defs` (where it is not drawn as
//! itself).

use anyhow::{anyhow, bail, Result};
use svgtypes::{NumberListParser, PathParser, PathSegment, Transform};

/// The shapes an outline can come from.
const SHAPES: [&str; 4] = ["polygon", "polyline", "path", "rect"];

/// The outline's vertices, from the one shape of the SVG document `text`.
pub fn svg_ring(
    text: &str,
    path: &str,
    flatten: Option<f64>,
    notes: &mut Vec<String>,
) -> Result<Vec<[f64; 2]>> {
    let doc =
        roxmltree::Document::parse(text).map_err(|e| anyhow!("{path}: not valid SVG: {e}"))?;
    let root = doc.root_element();
    if root.tag_name().name() != "svg" {
        bail!(
            "{path}: not an SVG document: the root element is <{}>",
            root.tag_name().name()
        );
    }
    let line = |node: roxmltree::Node| doc.text_pos_at(node.range().start).row;
    let shapes: Vec<roxmltree::Node> = root
        .descendants()
        .filter(|n| n.is_element() && SHAPES.contains(&n.tag_name().name()))
        .collect();
    let shape = match shapes.as_slice() {
        [] => bail!("{path}: no outline: expected one <polygon>, <polyline>, <path> or <rect>"),
        [one] => *one,
        many => {
            let at: Vec<String> = many
                .iter()
                .map(|n| format!("<{}> at line {}", n.tag_name().name(), line(*n)))
                .collect();
            bail!(
                "{path}: {} shapes ({}): give the outline alone",
                many.len(),
                at.join(", ")
            )
        }
    };
    let name = shape.tag_name().name();
    let here = format!("{path}: line {}: <{name}>", line(shape));
    // The transforms from the shape out to the root; and no container that draws it as
    // something else.
    let mut transforms = Vec::new();
    for node in shape.ancestors().filter(|n| n.is_element()) {
        let tag = node.tag_name().name();
        if node != root
            && matches!(
                tag,
                "svg" | "use" | "symbol" | "defs" | "clipPath" | "mask" | "pattern" | "marker"
            )
        {
            bail!("{here}: inside <{tag}> (line {}), which does not draw it as itself: give the outline at the top level or in groups", line(node));
        }
        if let Some(t) = node.attribute("transform") {
            let parsed: Transform = t
                .parse()
                .map_err(|e| anyhow!("{path}: line {}: transform {t:?}: {e}", line(node)))?;
            transforms.push(parsed);
        }
    }
    let number = |attr: &str| -> Result<f64> {
        let text = shape.attribute(attr).unwrap_or("0");
        let value: svgtypes::Length = text
            .parse()
            .map_err(|e| anyhow!("{here}: {attr} {text:?}: {e}"))?;
        if value.unit != svgtypes::LengthUnit::None && value.unit != svgtypes::LengthUnit::Px {
            bail!("{here}: {attr} {text:?}: give it in user units");
        }
        Ok(value.number)
    };
    let mut flattened = None;
    let points = match name {
        "polygon" | "polyline" => {
            let text = shape
                .attribute("points")
                .ok_or_else(|| anyhow!("{here}: no points attribute"))?;
            let mut numbers = Vec::new();
            for (k, n) in NumberListParser::from(text).enumerate() {
                numbers.push(n.map_err(|e| anyhow!("{here}: points, number {}: {e}", k + 1))?);
            }
            if numbers.len() % 2 == 1 {
                bail!(
                    "{here}: points: an odd count of numbers ({}): each point is x y",
                    numbers.len()
                );
            }
            let points: Vec<[f64; 2]> = numbers.chunks(2).map(|p| [p[0], p[1]]).collect();
            if name == "polyline" && points.first() != points.last() {
                let (first, last) = (points.first(), points.last());
                bail!(
                    "{here}: an open polyline (its last point {:?} is not its first {:?}): close it, or draw a <polygon>",
                    last.unwrap_or(&[0.0; 2]),
                    first.unwrap_or(&[0.0; 2])
                );
            }
            points
        }
        "rect" => {
            if shape.attribute("rx").is_some() || shape.attribute("ry").is_some() {
                bail!(
                    "{here}: rounded corners (rx, ry) are curves: give a square-cornered rectangle"
                );
            }
            let (x, y, w, h) = (
                number("x")?,
                number("y")?,
                number("width")?,
                number("height")?,
            );
            vec![[x, y], [x + w, y], [x + w, y + h], [x, y + h]]
        }
        _ => match flatten {
            None => path_points(shape.attribute("d").unwrap_or(""), &here)?,
            Some(tolerance) => {
                let (points, counts) =
                    flattened_path(shape.attribute("d").unwrap_or(""), &here, tolerance)?;
                flattened = Some((tolerance, counts));
                points
            }
        },
    };
    let points: Vec<[f64; 2]> = points
        .into_iter()
        .map(|p| {
            transforms.iter().fold(p, |[x, y], t| {
                [t.a * x + t.c * y + t.e, t.b * x + t.d * y + t.f]
            })
        })
        .collect();
    if let Some((tolerance, [curves, added])) = flattened.filter(|f| f.1[0] > 0) {
        // The polygon planned on, as a file a user can keep: the vertex numbers of the
        // notes after this one count its vertices.
        notes.push(format!(
            "line {}: <{name}>: {curves} Bezier pieces (an arc is one to four) flattened within {tolerance} into {added} straight segments; the vertex numbers below count this flattened outline: {}",
            line(shape),
            serde_json::json!({ "vertices": points })
        ));
    }
    Ok(points)
}

/// The vertices of a path of straight segments, one closed subpath.
fn path_points(d: &str, here: &str) -> Result<Vec<[f64; 2]>> {
    let mut points: Vec<[f64; 2]> = Vec::new();
    let mut closed = false;
    let mut current = [0.0, 0.0];
    for (k, segment) in PathParser::from(d).enumerate() {
        let segment = segment.map_err(|e| anyhow!("{here}: path data, segment {}: {e}", k + 1))?;
        if closed && !matches!(segment, PathSegment::ClosePath { .. }) {
            bail!("{here}: the path has more than one subpath (segment {} starts another): give one outline, without holes", k + 1);
        }
        let to = |abs: bool, x: f64, y: f64| {
            if abs {
                [x, y]
            } else {
                [current[0] + x, current[1] + y]
            }
        };
        let next = match segment {
            PathSegment::MoveTo { abs, x, y } => {
                if !points.is_empty() {
                    bail!("{here}: the path has more than one subpath (segment {} moves to a new one): give one outline, without holes", k + 1);
                }
                to(abs, x, y)
            }
            PathSegment::LineTo { abs, x, y } => to(abs, x, y),
            PathSegment::HorizontalLineTo { abs, x } => {
                [if abs { x } else { current[0] + x }, current[1]]
            }
            PathSegment::VerticalLineTo { abs, y } => {
                [current[0], if abs { y } else { current[1] + y }]
            }
            PathSegment::ClosePath { .. } => {
                closed = true;
                continue;
            }
            curve => {
                let kind = match curve {
                    PathSegment::EllipticalArc { .. } => "an elliptical arc (A)",
                    PathSegment::Quadratic { .. } | PathSegment::SmoothQuadratic { .. } => {
                        "a quadratic curve (Q, T)"
                    }
                    _ => "a cubic curve (C, S)",
                };
                bail!("{here}: path segment {} is {kind}: only straight segments (M, L, H, V, Z) make a polygon; flatten it with --flatten TOL, or in the drawing tool", k + 1);
            }
        };
        current = next;
        points.push(next);
    }
    if points.is_empty() {
        bail!("{here}: the path has no points");
    }
    if !closed && points.first() != points.last() {
        bail!("{here}: an open path (no Z, and its last point is not its first): close it with Z");
    }
    Ok(points)
}

/// The points of a path whose curves are flattened (`--flatten TOL`): the path data made
/// absolute with smooth curves and arcs as Beziers (svgtypes' simplifying parser), each
/// curve replaced by kurbo's flattening, no farther than `tolerance` from the curve; the
/// same single closed subpath as [`path_points`] asks for, and how many curves became
/// how many segments.
fn flattened_path(d: &str, here: &str, tolerance: f64) -> Result<(Vec<[f64; 2]>, [usize; 2])> {
    use kurbo::{PathEl, Point};
    use svgtypes::{SimplePathSegment, SimplifyingPathParser};
    if !(tolerance.is_finite() && tolerance > 0.0) {
        bail!("--flatten {tolerance}: the tolerance must be a positive distance");
    }
    let mut points: Vec<[f64; 2]> = Vec::new();
    let mut closed = false;
    let (mut curves, mut added) = (0usize, 0usize);
    for (k, segment) in SimplifyingPathParser::from(d).enumerate() {
        let segment = segment.map_err(|e| anyhow!("{here}: path data, segment {}: {e}", k + 1))?;
        if closed && !matches!(segment, SimplePathSegment::ClosePath) {
            bail!("{here}: the path has more than one subpath (after segment {k}): give one outline, without holes");
        }
        let from = || {
            points
                .last()
                .map(|&[x, y]| Point::new(x, y))
                .ok_or_else(|| anyhow!("{here}: the path starts with a curve"))
        };
        let curve = match segment {
            SimplePathSegment::MoveTo { x, y } => {
                if !points.is_empty() {
                    bail!("{here}: the path has more than one subpath (segment {} moves to a new one): give one outline, without holes", k + 1);
                }
                points.push([x, y]);
                continue;
            }
            SimplePathSegment::LineTo { x, y } => {
                points.push([x, y]);
                continue;
            }
            SimplePathSegment::ClosePath => {
                closed = true;
                continue;
            }
            SimplePathSegment::CurveTo {
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => [
                PathEl::MoveTo(from()?),
                PathEl::CurveTo(Point::new(x1, y1), Point::new(x2, y2), Point::new(x, y)),
            ],
            SimplePathSegment::Quadratic { x1, y1, x, y } => [
                PathEl::MoveTo(from()?),
                PathEl::QuadTo(Point::new(x1, y1), Point::new(x, y)),
            ],
        };
        curves += 1;
        let before = points.len();
        kurbo::flatten(curve, tolerance, |el| {
            if let PathEl::LineTo(p) = el {
                points.push([p.x, p.y]);
            }
        });
        added += points.len() - before;
    }
    if points.is_empty() {
        bail!("{here}: the path has no points");
    }
    if !closed && points.first() != points.last() {
        bail!("{here}: an open path (no Z, and its last point is not its first): close it with Z");
    }
    Ok((points, [curves, added]))
}
