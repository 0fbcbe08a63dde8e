//! Reading one grasp, from flags or by id from a file, and opening a grasp file.

use crate::args::GraspArgs;
use crate::input::{self, Format};
use anyhow::{anyhow, bail, Context, Result};
use std::fs::File;
use std::io::{self, Read};

/// The input and its size, when it is a file.
pub fn open_input(file: Option<&str>) -> Result<(Box<dyn Read + Send>, Option<u64>)> {
    match file {
        None | Some("-") => Ok((Box::new(io::stdin()), None)),
        Some(path) => {
            let f = File::open(path).with_context(|| format!("cannot open {path}"))?;
            let meta = f
                .metadata()
                .with_context(|| format!("cannot read {path}"))?;
            if meta.is_dir() {
                bail!("{path} is a directory, not a grasp file");
            }
            Ok((
                Box::new(io::BufReader::with_capacity(1 << 16, f)),
                Some(meta.len()),
            ))
        }
    }
}

pub fn input_format(
    file: Option<&str>,
    explicit: Option<Format>,
    fallback: Option<Format>,
) -> Format {
    explicit
        .or_else(|| file.and_then(Format::from_path))
        .or(fallback)
        .unwrap_or(Format::Csv)
}

/// The grasp given by `--mu` and `--contact` flags.
pub fn flag_grasp(g: &GraspArgs) -> Result<input::Cones> {
    let mu =
        g.mu.ok_or_else(|| anyhow!("--mu is required with --contact"))?;
    if g.contacts.is_empty() {
        bail!("give the contacts with --contact x,y,nx,ny (once per finger)");
    }
    let contacts: Vec<[f64; 4]> = g
        .contacts
        .iter()
        .enumerate()
        .map(|(i, c)| input::parse_contact_flag(c).map_err(|e| anyhow!("--contact {}: {e}", i + 1)))
        .collect::<Result<_>>()?;
    input::validate(&contacts, &[mu]).map_err(|e| anyhow!("{e}"))
}

/// The grasp named by flags, or by `--id` in a file.
pub fn one_grasp(
    file: Option<&str>,
    g: &GraspArgs,
    fmt: Option<Format>,
) -> Result<(Option<String>, input::Cones)> {
    match one_record(file, g, fmt)? {
        (id, OneGrasp::Planar(cones)) => Ok((id, cones)),
        (id, OneGrasp::Spatial(_)) => bail!(
            "grasp {}: a spatial grasp; this command draws planar grasps (explain takes both)",
            id.unwrap_or_default()
        ),
    }
}

/// One grasp, planar or spatial.
pub enum OneGrasp {
    /// Validated planar cones.
    Planar(input::Cones),
    /// Validated spatial contacts.
    Spatial(Vec<forceclosure::spatial::SpatialContact>),
}

/// The grasp `--id` names in the file (planar or spatial), or the flags' planar grasp.
pub fn one_record(
    file: Option<&str>,
    g: &GraspArgs,
    fmt: Option<Format>,
) -> Result<(Option<String>, OneGrasp)> {
    if let Some(id) = &g.id {
        let (reader, _) = open_input(file)?;
        let mut records = input::Records::new(reader, input_format(file, fmt, None))?;
        while let Some(r) = records.next_record()? {
            if r.id == id {
                let cones = r.cones.map_err(|e| anyhow!("grasp {id}: {e}"))?;
                let grasp = match r.spatial {
                    Some(contacts) => OneGrasp::Spatial(contacts),
                    None => OneGrasp::Planar(cones),
                };
                return Ok((Some(id.clone()), grasp));
            }
        }
        bail!("no grasp with id {id:?} in {}", file.unwrap_or("stdin"));
    }
    if file.is_some() {
        bail!("give --id to pick a grasp from the file");
    }
    Ok((None, OneGrasp::Planar(flag_grasp(g)?)))
}
