//! `forceclosure plan POLYGON.json`: for tuples of edges of a polygon, whether a
//! force-closure grasp exists on them (exact, with the proof when none does), and the
//! widest independent contact region on the grid. Every decision is the library's
//! (`forceclosure::synthesis::plan_tuple`); this module plans the tuples and writes rows
//! (their JSON is `forceclosure_report::plan`'s).

use anyhow::Result;
use forceclosure::synthesis::{edge_tuples, plan_tuple, Feasibility, Polygon, TuplePlan};
use forceclosure::Friction;
pub use forceclosure_report::plan::{plan_json, proof_name};
use rayon::prelude::*;
use std::io::Write;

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
    pub widest: Option<TuplePlan>,
    /// Tuples planned (all of them, but with [`Order::Top`]).
    pub planned: u64,
}

/// How `run` orders its rows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Order {
    /// Tuples in lexicographic order, written as they are decided.
    Tuples,
    /// Widest region first (all tuples decided before the first row).
    Widest,
    /// The first this many rows of `Widest`, by the library's branch and bound
    /// (`forceclosure::synthesis::plan_top`).
    Top(usize),
}

fn csv_row(plan: &TuplePlan) -> String {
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
    let (lower, upper, width) = match &plan.icr {
        Some(r) => (list(&r.lower), list(&r.upper), format!("{:?}", r.width)),
        None => Default::default(),
    };
    let quality = plan.quality.map(|q| format!("{q:?}")).unwrap_or_default();
    format!("{edges},{possible},{proof},{lower},{upper},{width},{quality}")
}

/// Plans every tuple of `fingers` edges (or the given one) and writes the rows, tuples
/// decided on all threads a chunk at a time.
#[allow(clippy::too_many_arguments)]
pub fn run(
    polygon: &Polygon,
    friction: &[Friction],
    fingers: usize,
    bits: u32,
    only: Option<Vec<usize>>,
    format: PlanFormat,
    order: Order,
    mut out: impl Write,
) -> Result<Outcome> {
    if let Order::Top(k) = order {
        return run_top(polygon, friction, fingers, bits, k, format, out);
    }
    let all: Vec<Vec<usize>> = match only {
        Some(edges) => vec![edges],
        None => edge_tuples(polygon.len(), fingers).collect(),
    };
    let progress = (all.len() > 2000 && std::io::IsTerminal::is_terminal(&std::io::stderr()))
        .then(|| indicatif::ProgressBar::new(all.len() as u64));
    if format == PlanFormat::Csv {
        writeln!(out, "edges,possible,proof,lower,upper,width,quality")?;
    }
    let mut counts = [0u64; 3];
    let mut widest: Option<TuplePlan> = None;
    let mut held: Vec<TuplePlan> = Vec::new();
    let width = |p: &TuplePlan| p.icr.as_ref().map_or(-1.0, |r| r.width);
    let write = |plan: &TuplePlan, out: &mut dyn Write| -> Result<()> {
        match format {
            PlanFormat::Jsonl => writeln!(out, "{}", plan_json(polygon, plan))?,
            PlanFormat::Csv => writeln!(out, "{}", csv_row(plan))?,
        }
        Ok(())
    };
    for chunk in all.chunks(1024) {
        let plans: Vec<TuplePlan> = chunk
            .par_iter()
            .map(|edges| plan_tuple(polygon, edges, friction, bits))
            .collect::<Result<_, _>>()?;
        for plan in plans {
            counts[match (&plan.feasibility, &plan.icr) {
                (Feasibility::Impossible(_), _) => 1,
                (_, Some(_)) => 0,
                (_, None) => 2,
            }] += 1;
            if order == Order::Tuples {
                write(&plan, &mut out)?;
            }
            if widest.as_ref().is_none_or(|w| width(&plan) > width(w)) {
                widest = Some(plan.clone());
            }
            if order == Order::Widest {
                held.push(plan);
            }
        }
        if let Some(bar) = &progress {
            bar.inc(chunk.len() as u64);
        }
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    // A stable sort: equals stay in tuple order.
    held.sort_by(|a, b| width(b).total_cmp(&width(a)));
    for plan in &held {
        write(plan, &mut out)?;
    }
    out.flush()?;
    let planned = counts.iter().sum();
    Ok(Outcome {
        counts,
        widest,
        planned,
    })
}

/// [`run`] with [`Order::Top`]: the library's first `k` rows, a spinner counting the
/// tuples planned while it searches.
fn run_top(
    polygon: &Polygon,
    friction: &[Friction],
    fingers: usize,
    bits: u32,
    k: usize,
    format: PlanFormat,
    mut out: impl Write,
) -> Result<Outcome> {
    let progress = std::io::IsTerminal::is_terminal(&std::io::stderr()).then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_message("edge tuples planned");
        bar
    });
    let mut planned = 0;
    let rows =
        forceclosure::synthesis::plan_top_reporting(polygon, fingers, friction, bits, k, |n| {
            planned = n;
            if let Some(bar) = &progress {
                bar.set_position(n);
            }
        })?;
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    if format == PlanFormat::Csv {
        writeln!(out, "edges,possible,proof,lower,upper,width,quality")?;
    }
    let mut counts = [0u64; 3];
    for plan in &rows {
        counts[match (&plan.feasibility, &plan.icr) {
            (Feasibility::Impossible(_), _) => 1,
            (_, Some(_)) => 0,
            (_, None) => 2,
        }] += 1;
        match format {
            PlanFormat::Jsonl => writeln!(out, "{}", plan_json(polygon, plan))?,
            PlanFormat::Csv => writeln!(out, "{}", csv_row(plan))?,
        }
    }
    out.flush()?;
    Ok(Outcome {
        counts,
        widest: rows.into_iter().next(),
        planned,
    })
}
