//! `forceclosure check`: one grasp from flags, or a file through the batch runner.

use super::grasp::{flag_grasp, input_format, open_input};
use crate::args::CheckArgs;
use crate::check;
use anyhow::{anyhow, bail, Context, Result};
use std::fs::File;
use std::io::{self, BufWriter, Write};

/// Runs `check`.
pub fn command(a: CheckArgs) -> Result<()> {
    if let Some(n) = a.threads {
        if n == 0 {
            bail!("--threads must be at least 1");
        }
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(|e| anyhow!("cannot start {n} threads: {e}"))?;
    }
    if !a.grasp.contacts.is_empty() || a.grasp.mu.is_some() {
        if a.file.is_some() {
            bail!("give either a FILE or --mu with --contact flags, not both");
        }
        let cones = flag_grasp(&a.grasp)?;
        let fc = forceclosure::is_force_closure_cones(&cones);
        let mut out = io::stdout().lock();
        if fc {
            writeln!(
                out,
                "force closure: the {} contacts can resist every external wrench",
                cones.len()
            )?;
        } else {
            writeln!(
                out,
                "not force closure: some external wrench cannot be resisted (see `forceclosure explain`)"
            )?;
        }
        return Ok(());
    }
    let file = a.file.as_deref();
    let in_format = input_format(file, a.input_format, a.format);
    let out_format = a.format.unwrap_or(in_format);
    let (reader, size) = open_input(file)?;
    let what = file.unwrap_or("stdin");
    let extras = check::Extras {
        min_mu: a.min_mu,
        quality: a.quality,
        circular: a.circular,
        mu_bits: a.mu_bits,
    };
    match a.output.as_deref() {
        None | Some("-") => {
            let out = BufWriter::with_capacity(1 << 16, io::stdout().lock());
            check::run(reader, size, in_format, out, out_format, extras)
                .with_context(|| format!("while checking {what}"))?;
        }
        Some(path) => {
            let f = File::create(path).with_context(|| format!("cannot create {path}"))?;
            check::run(
                reader,
                size,
                in_format,
                BufWriter::with_capacity(1 << 16, f),
                out_format,
                extras,
            )
            .with_context(|| format!("while checking {what}"))?;
        }
    }
    Ok(())
}
