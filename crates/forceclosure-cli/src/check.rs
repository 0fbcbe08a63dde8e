//! `forceclosure check FILE`: one verdict per grasp, streamed in bounded memory.

use crate::input::{Format, Record, Records};
use anyhow::{Context, Result};
use rayon::prelude::*;
use std::io::{IsTerminal, Read, Write};
use std::time::Instant;

/// Records evaluated together: bounds memory whatever the file size.
const CHUNK: usize = 1 << 14;

/// Set by the SIGINT handler; the run stops between chunks.
pub static INTERRUPTED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// The error a run stopped by SIGINT returns, after writing every row it decided.
#[derive(Debug)]
pub struct Interrupted {
    /// Rows written before stopping.
    pub rows: u64,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "interrupted after {} grasps (their verdicts were written)",
            self.rows
        )
    }
}

impl std::error::Error for Interrupted {}

/// One output row.
pub struct Verdict {
    /// The grasp's id.
    pub id: String,
    /// Force closure, or the error message of a bad row.
    pub outcome: Result<bool, String>,
}

/// The verdict for one record.
pub fn evaluate(record: Record) -> Verdict {
    Verdict {
        id: record.id,
        outcome: record
            .cones
            .map(|cones| forceclosure::is_force_closure_cones(&cones)),
    }
}

/// Writes verdicts as CSV (`id,force_closure,message`) or JSON Lines.
pub struct VerdictWriter<W: Write> {
    format: Format,
    csv: Option<csv::Writer<W>>,
    raw: Option<W>,
}

impl<W: Write> VerdictWriter<W> {
    /// A writer that has written the CSV header (if any).
    pub fn new(out: W, format: Format) -> Result<Self> {
        Ok(match format {
            Format::Csv => {
                let mut w = csv::Writer::from_writer(out);
                w.write_record(["id", "force_closure", "message"])?;
                VerdictWriter {
                    format,
                    csv: Some(w),
                    raw: None,
                }
            }
            Format::Jsonl => VerdictWriter {
                format,
                csv: None,
                raw: Some(out),
            },
        })
    }

    /// Writes one row.
    pub fn write(&mut self, v: &Verdict) -> Result<()> {
        match (self.format, &mut self.csv, &mut self.raw) {
            (Format::Csv, Some(w), _) => {
                let (fc, msg) = match &v.outcome {
                    Ok(true) => ("true", ""),
                    Ok(false) => ("false", ""),
                    Err(m) => ("error", m.as_str()),
                };
                w.write_record([v.id.as_str(), fc, msg])?;
            }
            (_, _, Some(w)) => {
                let obj = match &v.outcome {
                    Ok(fc) => serde_json::json!({"id": v.id, "force_closure": fc}),
                    Err(m) => serde_json::json!({"id": v.id, "force_closure": null, "error": m}),
                };
                serde_json::to_writer(&mut *w, &obj)?;
                w.write_all(b"\n")?;
            }
            _ => unreachable!("writer built for its format"),
        }
        Ok(())
    }

    /// Flushes everything.
    pub fn finish(self) -> Result<()> {
        if let Some(mut w) = self.csv {
            w.flush()?;
        }
        if let Some(mut w) = self.raw {
            w.flush()?;
        }
        Ok(())
    }
}

/// Counts for the summary line.
#[derive(Default)]
pub struct Summary {
    /// Rows that are force closure.
    pub force_closure: u64,
    /// Rows that are not.
    pub not_force_closure: u64,
    /// Rows that could not be read or validated.
    pub errors: u64,
}

/// Streams `input` to `output`: reads a chunk, decides it on all threads, writes it in
/// input order.
pub fn run<R: Read, W: Write>(
    input: R,
    size: Option<u64>,
    in_format: Format,
    output: W,
    out_format: Format,
) -> Result<Summary> {
    let mut records = Records::new(input, in_format)?;
    let mut writer = VerdictWriter::new(output, out_format)?;
    let progress = (std::io::stderr().is_terminal() && size.is_some()).then(|| {
        let bar = indicatif::ProgressBar::new(size.unwrap_or(0));
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {bytes}/{total_bytes} {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let mut summary = Summary::default();
    let started = Instant::now();
    let mut chunk = Vec::with_capacity(CHUNK);
    loop {
        chunk.clear();
        while chunk.len() < CHUNK {
            match records.next_record()? {
                Some(r) => chunk.push(r),
                None => break,
            }
        }
        if chunk.is_empty() {
            break;
        }
        let verdicts: Vec<Verdict> = chunk.par_drain(..).map(evaluate).collect();
        for v in &verdicts {
            match v.outcome {
                Ok(true) => summary.force_closure += 1,
                Ok(false) => summary.not_force_closure += 1,
                Err(_) => summary.errors += 1,
            }
            writer.write(v).context("cannot write the output")?;
        }
        if let Some(bar) = &progress {
            bar.set_position(records.position());
        }
        if INTERRUPTED.load(std::sync::atomic::Ordering::Relaxed) {
            writer.finish().context("cannot write the output")?;
            let rows = summary.force_closure + summary.not_force_closure + summary.errors;
            return Err(Interrupted { rows }.into());
        }
    }
    writer.finish().context("cannot write the output")?;
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    let secs = started.elapsed().as_secs_f64();
    let total = summary.force_closure + summary.not_force_closure + summary.errors;
    // A closed stderr must not turn a finished run into a failure (eprintln! would panic).
    let _ = writeln!(
        std::io::stderr(),
        "forceclosure: {total} grasps: {} force closure, {} not, {} errors; {secs:.2} s",
        summary.force_closure,
        summary.not_force_closure,
        summary.errors
    );
    Ok(summary)
}
