//! `forceclosure plan POLYGON.json`: for tuples of edges of a polygon, whether a
//! force-closure grasp exists on them (exact, with the proof when none does), and an
//! independent contact region grown greedily around one that does. Every decision is the
//! library's (`forceclosure::synthesis`); this module reads the polygon and writes rows.

use anyhow::{bail, Context, Result};
use forceclosure::quality::{quality, QualityFrame};
use forceclosure::synthesis::{feasibility, optimal_icr, Feasibility, Impossibility, Polygon};
use forceclosure::{Contact, EdgeContact, Friction, FrictionCone, Point};
use rayon::prelude::*;
use serde_json::{json, Value};
use std::io::Write;

/// Reads `{"vertices": [[x, y], ...]}`; errors name the file and the vertex.
pub fn read_polygon(text: &str, path: &str) -> Result<Polygon> {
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
    Polygon::new(&vertices).map_err(|e| anyhow::anyhow!("{path}: {e}"))
}

/// The tuples of `d` edges out of `n`, repetition allowed, in lexicographic order
/// (nondecreasing edge numbers): `C(n + d - 1, d)` of them.
pub fn tuples(n: usize, d: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut t = vec![0usize; d];
    if n == 0 || d == 0 {
        return out;
    }
    loop {
        out.push(t.clone());
        // The rightmost entry that can still grow; everything after it restarts there.
        let Some(k) = (0..d).rev().find(|&k| t[k] + 1 < n) else {
            return out;
        };
        let v = t[k] + 1;
        for x in &mut t[k..] {
            *x = v;
        }
    }
}

/// What `plan` computes for one tuple of edges.
pub struct Plan {
    /// The edges, 0-based, as given.
    pub edges: Vec<usize>,
    /// Whether a force-closure grasp exists on them (`None`: none found on the grid and no
    /// proof that none exists).
    pub feasibility: Feasibility,
    /// The region, in the parameters of the edges as given (edge `i` from vertex `i` to
    /// vertex `i + 1`): lower and upper corners, the smallest width.
    pub region: Option<(Vec<f64>, Vec<f64>, f64)>,
    /// The Ferrari-Canny epsilon (L1) of the region's centre grasp, contact points rounded.
    pub quality: Option<f64>,
}

/// Plans one tuple of edges.
pub fn plan_tuple(
    polygon: &Polygon,
    edges: &[usize],
    friction: Friction,
    bits: u32,
) -> Result<Plan> {
    let contacts: Vec<EdgeContact> = edges
        .iter()
        .map(|&e| polygon.edge_contact(e, 0.5, friction))
        .collect::<Result<_, _>>()?;
    let feasibility = feasibility(&contacts);
    let (mut region, mut measure) = (None, None);
    let icr = match feasibility {
        Feasibility::Impossible(_) => None,
        _ => optimal_icr(&contacts, bits),
    };
    if let Some(icr) = icr {
        // The library's contacts run from an edge's end on a clockwise polygon.
        let given = |s: f64| {
            if polygon.is_counter_clockwise() {
                s
            } else {
                1.0 - s
            }
        };
        let (mut lower, mut upper): (Vec<f64>, Vec<f64>) = icr
            .lower
            .iter()
            .zip(&icr.upper)
            .map(|(&l, &u)| (given(l), given(u)))
            .unzip();
        for (l, u) in lower.iter_mut().zip(upper.iter_mut()) {
            if l > u {
                std::mem::swap(l, u);
            }
        }
        let centre: Vec<FrictionCone> = contacts
            .iter()
            .zip(icr.lower.iter().zip(&icr.upper))
            .map(|(c, (&l, &u))| {
                let s = (l + u) / 2.0;
                let (a, b) = (c.start(), c.end());
                let t = [b.x - a.x, b.y - a.y];
                let p = Point::new(a.x + s * t[0], a.y + s * t[1]);
                Contact::new(p, [-t[1], t[0]]).map(|k| FrictionCone::new(k, friction))
            })
            .collect::<Result<_, _>>()?;
        measure = Some(quality(&centre, QualityFrame::default()).epsilon_l1);
        region = Some((lower, upper, icr.width));
    }
    Ok(Plan {
        edges: edges.to_vec(),
        feasibility,
        region,
        quality: measure,
    })
}

fn proof_name(why: &Impossibility) -> &'static str {
    match why {
        Impossibility::ForcesDoNotSpan => "forces_do_not_span",
        Impossibility::EveryGraspTurnsOneWay => "every_grasp_turns_one_way",
        Impossibility::EveryGraspTurnsTheOtherWay => "every_grasp_turns_the_other_way",
        Impossibility::EveryGraspTurnsOneWayOrTheOther => "every_grasp_turns_one_way_or_the_other",
        _ => "other",
    }
}

/// The JSON object of one plan.
pub fn plan_json(polygon: &Polygon, p: &Plan) -> Value {
    let possible = !matches!(p.feasibility, Feasibility::Impossible(_));
    let mut row = json!({ "edges": p.edges, "possible": possible });
    match &p.feasibility {
        Feasibility::Impossible(why) => row["proof"] = json!(proof_name(why)),
        Feasibility::PossibleBetweenFloats => {
            row["note"] =
                json!("force-closure grasps exist, but only between adjacent f64 parameters")
        }
        _ => {}
    }
    match &p.region {
        Some((lower, upper, width)) => {
            let point = |e: usize, s: f64| {
                let (a, b) = polygon.edge(e);
                [a.x + s * (b.x - a.x), a.y + s * (b.y - a.y)]
            };
            let points: Vec<[[f64; 2]; 2]> = p
                .edges
                .iter()
                .zip(lower.iter().zip(upper))
                .map(|(&e, (&l, &u))| [point(e, l), point(e, u)])
                .collect();
            row["method"] = json!("widest");
            row["icr"] = json!({ "lower": lower, "upper": upper });
            row["width"] = json!(width);
            row["points"] = json!(points);
            row["quality"] = json!(p.quality);
        }
        None => {
            for key in ["icr", "width", "points", "quality"] {
                row[key] = Value::Null;
            }
        }
    }
    row
}

/// Output formats of `plan`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum PlanFormat {
    /// One JSON object a line.
    Jsonl,
    /// `edges,possible,proof,lower,upper,width,quality`, lists space-separated.
    Csv,
}

/// What [`run`] counted, and the plan it would draw.
pub struct Outcome {
    /// Tuples with a region on the grid, impossible (proved), and possible with no
    /// force-closure grasp on the grid.
    pub counts: [u64; 3],
    /// The plan whose region is widest (the first of equals), or the first tuple's when
    /// none holds.
    pub widest: Option<Plan>,
}

/// Plans every tuple (or the given one) and writes the rows in order, tuples decided on all
/// threads a chunk at a time.
pub fn run(
    polygon: &Polygon,
    friction: Friction,
    fingers: usize,
    bits: u32,
    only: Option<Vec<usize>>,
    format: PlanFormat,
    mut out: impl Write,
) -> Result<Outcome> {
    let all = match only {
        Some(edges) => vec![edges],
        None => tuples(polygon.len(), fingers),
    };
    let progress = (all.len() > 2000 && std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .then(|| indicatif::ProgressBar::new(all.len() as u64));
    if format == PlanFormat::Csv {
        writeln!(out, "edges,possible,proof,lower,upper,width,quality")?;
    }
    let mut counts = [0u64; 3];
    let mut widest: Option<Plan> = None;
    let width = |p: &Plan| p.region.as_ref().map_or(-1.0, |r| r.2);
    for chunk in all.chunks(1024) {
        let plans: Vec<Result<Plan>> = chunk
            .par_iter()
            .map(|edges| plan_tuple(polygon, edges, friction, bits))
            .collect();
        for plan in plans {
            let plan = plan?;
            counts[match (&plan.feasibility, &plan.region) {
                (Feasibility::Impossible(_), _) => 1,
                (_, Some(_)) => 0,
                (_, None) => 2,
            }] += 1;
            match format {
                PlanFormat::Jsonl => writeln!(out, "{}", plan_json(polygon, &plan))?,
                PlanFormat::Csv => {
                    let list = |v: &[f64]| {
                        v.iter()
                            .map(|x| format!("{x:?}"))
                            .collect::<Vec<_>>()
                            .join(" ")
                    };
                    let edges = plan
                        .edges
                        .iter()
                        .map(usize::to_string)
                        .collect::<Vec<_>>()
                        .join(" ");
                    let (possible, proof) = match &plan.feasibility {
                        Feasibility::Impossible(why) => ("false", proof_name(why)),
                        _ => ("true", ""),
                    };
                    let (lower, upper, width) = match &plan.region {
                        Some((l, u, w)) => (list(l), list(u), format!("{w:?}")),
                        None => Default::default(),
                    };
                    let quality = plan.quality.map(|q| format!("{q:?}")).unwrap_or_default();
                    writeln!(
                        out,
                        "{edges},{possible},{proof},{lower},{upper},{width},{quality}"
                    )?;
                }
            }
            if widest.as_ref().is_none_or(|w| width(&plan) > width(w)) {
                widest = Some(plan);
            }
        }
        if let Some(bar) = &progress {
            bar.inc(chunk.len() as u64);
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    out.flush()?;
    Ok(Outcome { counts, widest })
}
