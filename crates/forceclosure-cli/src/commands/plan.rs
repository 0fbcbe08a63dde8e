//! `forceclosure plan`: the flags checked, the heatmap drawn, the tuples planned.

use crate::args::PlanArgs;
use crate::plan;
use anyhow::{anyhow, bail, Context, Result};
use forceclosure_report::plot;
use std::fs::File;
use std::io::{self, BufWriter, Write};

/// Runs `plan`.
pub fn command(a: PlanArgs) -> Result<()> {
    let text = std::fs::read_to_string(&a.polygon)
        .with_context(|| format!("cannot read {}", a.polygon))?;
    let polygon = crate::input::outline_for_planning(
        &text,
        &a.polygon,
        &crate::input::OutlineOptions {
            format: a.polygon_format,
            flatten: a.flatten,
            simplify: a.simplify,
        },
    )?;
    let friction: Vec<forceclosure::Friction> =
        a.mu.split(',')
            .map(|m| {
                let value =
                    forceclosure_report::number::parse_value(m, "--mu").map_err(|e| anyhow!(e))?;
                forceclosure::Friction::new(value).map_err(|e| anyhow!("--mu: {e}"))
            })
            .collect::<Result<_>>()?;
    let mus: Vec<f64> = friction.iter().map(|f| f.mu()).collect();
    let only = match a.edges.as_deref() {
        None => None,
        Some(list) => {
            let edges: Vec<usize> = list
                .split(',')
                .map(|e| {
                    e.trim()
                        .parse::<usize>()
                        .ok()
                        .filter(|&e| e < polygon.len())
                        .ok_or_else(|| {
                            anyhow!(
                                "--edges: {e:?} is not an edge number (0 to {})",
                                polygon.len() - 1
                            )
                        })
                })
                .collect::<Result<_>>()?;
            if edges.len() < 2 {
                bail!(
                    "--edges: a grasp needs at least 2 fingers, got {}",
                    edges.len()
                );
            }
            Some(edges)
        }
    };
    if only.is_none() && a.fingers < 2 {
        bail!(
            "--fingers: a grasp needs at least 2 fingers, got {}",
            a.fingers
        );
    }
    let fingers = only.as_ref().map_or(a.fingers, Vec::len);
    forceclosure::synthesis::friction_count(friction.len(), fingers)
        .map_err(|e| anyhow!("--mu: {e}"))?;
    if let Some(path) = &a.heatmap {
        let Some([i, j]) = only.as_deref().and_then(|e| <[usize; 2]>::try_from(e).ok()) else {
            bail!("--heatmap draws two fingers: give --edges I,J");
        };
        // In the parameters as given, on a clockwise polygon too.
        let cells = forceclosure::synthesis::pave_edges(&polygon, &[i, j], &friction, a.depth)?;
        let doc = plot::heatmap_figure([i, j], &mus, &cells);
        svg::save(path, &doc).with_context(|| format!("cannot write {path}"))?;
    }
    let started = std::time::Instant::now();
    let out: Box<dyn Write> = match a.output.as_deref() {
        None | Some("-") => Box::new(io::stdout().lock()),
        Some(path) => {
            Box::new(File::create(path).with_context(|| format!("cannot create {path}"))?)
        }
    };
    let order = match (a.top, a.rank) {
        (Some(k), _) => plan::Order::Top(k),
        (None, true) => plan::Order::Widest,
        (None, false) => plan::Order::Tuples,
    };
    let plan::Outcome {
        counts,
        widest,
        planned,
    } = plan::run(
        &polygon,
        &friction,
        fingers,
        a.bits,
        only,
        a.format,
        order,
        BufWriter::new(out),
    )?;
    if let (Some(path), Some(widest)) = (&a.svg, &widest) {
        let doc = plot::plan_figure(&polygon, widest, &mus);
        svg::save(path, &doc).with_context(|| format!("cannot write {path}"))?;
    }
    if let Some(k) = a.top {
        let _ = writeln!(
            io::stderr(),
            "forceclosure: the {} widest of {} edge tuples ({} planned): {} with a region, {} impossible (proved), {} possible off the grid; {:.2} s",
            k.min(counts.iter().sum::<u64>() as usize),
            tuple_count(polygon.len(), fingers),
            planned,
            counts[0],
            counts[1],
            counts[2],
            started.elapsed().as_secs_f64()
        );
        return Ok(());
    }
    let _ = writeln!(
        io::stderr(),
        "forceclosure: {} edge tuples: {} with a region, {} impossible (proved), {} possible off the grid; {:.2} s",
        counts.iter().sum::<u64>(),
        counts[0],
        counts[1],
        counts[2],
        started.elapsed().as_secs_f64()
    );
    Ok(())
}

/// `C(n + d - 1, d)`, the number of tuples of `d` of `n` edges with repetition (saturated).
fn tuple_count(n: usize, d: usize) -> u128 {
    (0..d as u128).fold(1u128, |c, i| c.saturating_mul(n as u128 + i) / (i + 1))
}
