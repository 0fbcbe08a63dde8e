//! Each subcommand, from its parsed arguments to its output: reading the files, calling
//! the library, and writing what the report crate words and draws.

mod check;
mod gait;
mod grasp;
mod plan;

use crate::args::{Cli, Command};
use crate::{bench, sample};
use anyhow::{Context, Result};
use forceclosure_report::{explain, plot};
use std::fs::File;
use std::io::{self, BufWriter, Write};

/// Runs the subcommand `cli` names.
pub fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Check(a) => check::command(a),
        Command::Bench(a) if a.plan => bench::run_plan(a.seed, a.json),
        Command::Bench(a) => bench::run(a.grasps, a.seed, a.json, a.data.as_deref()),
        Command::Sample(a) => {
            let out: Box<dyn io::Write> = match a.output.as_deref() {
                None | Some("-") => Box::new(BufWriter::new(io::stdout().lock())),
                Some(path) => Box::new(BufWriter::new(
                    File::create(path).with_context(|| format!("cannot create {path}"))?,
                )),
            };
            if a.spatial {
                sample::sample_spatial(a.grasps, a.seed, out)
            } else {
                sample::sample(a.grasps, a.seed, out)
            }
        }
        Command::Plan(a) => plan::command(a),
        Command::Gait(a) => gait::command(a),
        Command::Explain(a) => {
            let (id, grasp) = grasp::one_record(a.file.as_deref(), &a.grasp, a.input_format)?;
            let mut out = io::stdout().lock();
            let cones = match grasp {
                grasp::OneGrasp::Planar(cones) => cones,
                grasp::OneGrasp::Spatial(contacts) => {
                    let e = forceclosure::spatial::explain(&contacts);
                    if a.json {
                        let v = forceclosure_report::spatial::json(id.as_deref(), &contacts, &e);
                        serde_json::to_writer_pretty(&mut out, &v)?;
                        writeln!(out)?;
                    } else {
                        write!(out, "{}", forceclosure_report::spatial::text(&contacts, &e))?;
                    }
                    return Ok(());
                }
            };
            let analysis = forceclosure::analyze_cones(&cones);
            if a.json {
                serde_json::to_writer_pretty(
                    &mut out,
                    &explain::json(id.as_deref(), &cones, &analysis),
                )?;
                writeln!(out)?;
            } else {
                write!(out, "{}", explain::text(&cones, &analysis))?;
            }
            Ok(())
        }
        Command::Plot(a) => {
            let (_, cones) = grasp::one_grasp(a.file.as_deref(), &a.grasp, a.input_format)?;
            let analysis = forceclosure::analyze_cones(&cones);
            let doc = plot::figure(&cones, &analysis);
            svg::save(&a.output, &doc).with_context(|| format!("cannot write {}", a.output))?;
            let _ = writeln!(
                io::stderr(),
                "forceclosure: wrote {} ({})",
                a.output,
                if analysis.force_closure {
                    "force closure"
                } else {
                    "not force closure"
                }
            );
            Ok(())
        }
    }
}
