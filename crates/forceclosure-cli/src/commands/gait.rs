//! `forceclosure gait`: a finger gait's JSON and storyboard.

use crate::args::GaitArgs;
use crate::input::parse_grasp;
use anyhow::{anyhow, bail, Context, Result};
use forceclosure_report::plot;
use std::io::{self, Write};

/// Prints the gait's JSON, or the JSON of why there is none (`"found": false`); bad input
/// is an error.
pub fn command(a: GaitArgs) -> Result<()> {
    use forceclosure::synthesis::{plan_gait_reporting, GaitOptions};
    use forceclosure_report::gait::{gait_json, reason_name};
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
    let friction = forceclosure::Friction::new(a.mu).map_err(|e| anyhow!("--mu: {e}"))?;
    let from = parse_grasp(&a.from).map_err(|e| anyhow!("--from: {e}"))?;
    let to = parse_grasp(&a.to).map_err(|e| anyhow!("--to: {e}"))?;
    let options = GaitOptions {
        tolerance: a.tolerance,
        spare_finger: !a.no_spare,
        max_explored: a.max_explored,
        ..GaitOptions::new(a.hold, a.bits)
    };
    let started = std::time::Instant::now();
    // A spinner with the count on a terminal: a fine grid can take a while.
    let spinner = std::io::IsTerminal::is_terminal(&io::stderr()).then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_message("searching for a gait");
        bar
    });
    let gait = plan_gait_reporting(&polygon, friction, options, &from, &to, |n| {
        if let Some(bar) = &spinner {
            bar.set_message(format!("searching for a gait: {n} grasps explored"));
            bar.tick();
        }
    });
    if let Some(bar) = spinner {
        bar.finish_and_clear();
    }
    if let Err(e) = &gait {
        if reason_name(e).is_none() {
            bail!("{e}");
        }
    }
    let json = gait_json(&polygon, &gait);
    match a.output.as_deref() {
        None | Some("-") => println!("{json}"),
        Some(path) => std::fs::write(path, format!("{json}\n"))
            .with_context(|| format!("cannot write {path}"))?,
    }
    if let (Some(path), Ok(g)) = (&a.svg, &gait) {
        let doc = plot::gait_figure(&polygon, g, a.mu);
        svg::save(path, &doc).with_context(|| format!("cannot write {path}"))?;
    }
    let _ = match &gait {
        Ok(g) => writeln!(
            io::stderr(),
            "forceclosure: a gait of {} steps ({} grasps explored); {:.2} s",
            g.steps.len(),
            g.explored,
            started.elapsed().as_secs_f64()
        ),
        Err(e) => writeln!(io::stderr(), "forceclosure: no gait: {e}"),
    };
    Ok(())
}
