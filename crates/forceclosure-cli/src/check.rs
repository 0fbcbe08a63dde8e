//! `forceclosure check FILE`: one verdict per grasp, streamed in bounded memory.

use crate::input::{Cones, CsvBlocks, Format, JsonlBlocks, Record, RecordBlocks};
use anyhow::{Context, Result};
use forceclosure::friction::MinFriction;
pub use forceclosure::friction::{minimal_friction, FrictionQuestion};
use forceclosure::quality::{Quality, QualityFrame};
use forceclosure::spatial::coulomb::{self, CoulombAnswer, CoulombContact, CoulombFriction};
use forceclosure::spatial::quality::{SpatialQuality, SpatialQualityFrame};
use forceclosure::spatial::{ContactForces, SpatialContact};
pub use forceclosure_report::friction::min_mu_parts;
use forceclosure_report::number::FloatText;
use std::io::{IsTerminal, Read, Write};
use std::time::Instant;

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

/// What `check` computes besides the verdict.
#[derive(Clone, Copy, Debug)]
pub struct Extras {
    /// The minimal friction coefficient (`--min-mu`).
    pub min_mu: bool,
    /// The epsilon quality measures (`--quality`), when asked for.
    pub quality: Option<QualityMeasures>,
    /// Spatial rows on true circular cones (`--circular`).
    pub circular: bool,
    /// The width `2^-mu_bits` of the minimal friction's interval on circular cones.
    pub mu_bits: u32,
}

/// Which quality measures `--quality` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum QualityMeasures {
    /// The L1 and L-infinity epsilons and the L1 hull's volume.
    All,
    /// The L1 epsilon alone (a data set's quality label): on spatial rows the hull grown
    /// towards the origin only, about 20 times cheaper than the three.
    EpsilonL1,
}

impl QualityMeasures {
    /// The columns, in order.
    pub fn columns(self) -> &'static [&'static str] {
        match self {
            QualityMeasures::All => &["epsilon_l1", "epsilon_linf", "l1_volume"],
            QualityMeasures::EpsilonL1 => &["epsilon_l1"],
        }
    }
}

/// `--mu-bits` when not given.
pub const DEFAULT_MU_BITS: u32 = 20;

impl Default for Extras {
    fn default() -> Self {
        Extras {
            min_mu: false,
            quality: None,
            circular: false,
            mu_bits: DEFAULT_MU_BITS,
        }
    }
}

/// A row's minimal-friction cells: the question the row asks (which columns), the ends
/// of the interval (empty where there is none) and a note.
#[derive(Clone, Debug, PartialEq)]
pub struct MinMuCells {
    /// The shared `mu*`, or the scale `lambda*` of the contacts' own coefficients.
    pub question: FrictionQuestion,
    /// Where the grasp is certified not force closure.
    pub lower: Option<f64>,
    /// Where it is certified force closure.
    pub upper: Option<f64>,
    /// Why an end is missing, in the fronts' words (empty otherwise).
    pub note: String,
}

impl MinMuCells {
    /// The cells of a pyramid grasp's minimal friction (adjacent `f64` values).
    fn of_pyramids((question, m): (FrictionQuestion, MinFriction)) -> MinMuCells {
        let (lower, upper, note) = min_mu_parts(&m);
        MinMuCells {
            question,
            lower,
            upper,
            note,
        }
    }

    /// The cells of the minimal friction on circular cones
    /// ([`coulomb::minimal_friction`]): an interval of width at most `2^-bits`, each end
    /// certified. It is the friction shared by every contact; a row whose contacts give
    /// different coefficients gets a note instead.
    fn of_circles(contacts: &[CoulombContact], bits: u32) -> MinMuCells {
        let cells = |lower, upper, note: &str| MinMuCells {
            question: FrictionQuestion::SharedMu,
            lower,
            upper,
            note: note.to_string(),
        };
        let first = contacts.first().map(CoulombContact::mu);
        if contacts.iter().any(|c| Some(c.mu()) != first) {
            return cells(
                None,
                None,
                "the minimal friction on circular cones is of a mu shared by every contact, \
                 and this row gives contacts their own",
            );
        }
        match coulomb::minimal_friction(contacts, bits) {
            CoulombFriction::Interval { lower, upper, .. } => cells(Some(lower), Some(upper), ""),
            CoulombFriction::Frictionless(_) => {
                cells(None, Some(0.0), "force closure without friction")
            }
            CoulombFriction::NoFrictionSuffices(_) => cells(
                None,
                None,
                "no finite mu suffices: a wrench is unresisted whatever the friction (certified)",
            ),
            _ => cells(
                None,
                None,
                "not certified: not force closure up to mu = 2^64, or an end of the interval \
                 could not be certified",
            ),
        }
    }
}

/// Writes one CSV record exactly as the csv crate writes it. A record of two fields or
/// more with no comma, quote or line end in any field needs no quoting, and the crate
/// then writes the fields joined by commas and a `\n` (a test holds the two to the same
/// bytes on any fields): written so here, without the crate's per-field state machine
/// and a writer per row (about 2,500 instructions a row of minimal friction, measured).
/// Any other record goes through the crate, with a writer of its own, so that the rows
/// written without it stay in order.
pub fn write_csv_record(out: &mut impl Write, row: &[&str]) -> Result<()> {
    let plain = |f: &&str| !f.bytes().any(|b| matches!(b, b',' | b'"' | b'\r' | b'\n'));
    if row.len() >= 2 && row.iter().all(plain) {
        for (i, field) in row.iter().enumerate() {
            if i > 0 {
                out.write_all(b",")?;
            }
            out.write_all(field.as_bytes())?;
        }
        out.write_all(b"\n")?;
        return Ok(());
    }
    let mut w = csv::WriterBuilder::new()
        .buffer_capacity(256)
        .from_writer(out);
    w.write_record(row)?;
    w.flush()?;
    Ok(())
}

/// One output row.
pub struct Verdict {
    /// The grasp's id.
    pub id: crate::input::Id,
    /// Force closure (`None`: undecided, circular cones only), or the error message of a
    /// bad row.
    pub outcome: Result<Option<bool>, String>,
    /// What the row's verdict comes with: for an undecided one, how close it is.
    pub note: Option<String>,
    /// The minimal friction, when asked for and the row is valid, with the question the
    /// library says the row asks (the shared `mu*`, or the scale `lambda*`).
    pub min_mu: Option<MinMuCells>,
    /// The epsilon measures, when asked for and the row is valid.
    pub quality: Option<QualityColumns>,
}

/// The quality columns of a row, planar or spatial: the L1 epsilon, and the other two
/// measures when all three were asked for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QualityColumns {
    /// The L1 epsilon.
    pub epsilon_l1: f64,
    /// The L-infinity epsilon.
    pub epsilon_linf: Option<f64>,
    /// The L1 hull's volume.
    pub l1_volume: Option<f64>,
}

impl QualityColumns {
    /// The L1 epsilon alone (`--quality=epsilon-l1`).
    pub fn epsilon_alone(epsilon_l1: f64) -> Self {
        QualityColumns {
            epsilon_l1,
            epsilon_linf: None,
            l1_volume: None,
        }
    }
}

impl From<Quality> for QualityColumns {
    fn from(q: Quality) -> Self {
        QualityColumns {
            epsilon_l1: q.epsilon_l1,
            epsilon_linf: Some(q.epsilon_linf),
            l1_volume: Some(q.l1_volume),
        }
    }
}

impl From<SpatialQuality> for QualityColumns {
    fn from(q: SpatialQuality) -> Self {
        QualityColumns {
            epsilon_l1: q.epsilon_l1,
            epsilon_linf: Some(q.epsilon_linf),
            l1_volume: Some(q.l1_volume),
        }
    }
}

/// The verdict for one record, with no extras.
pub fn evaluate(record: Record) -> Verdict {
    let force_closure = match &record.spatial {
        Some(contacts) => forceclosure::spatial::is_force_closure(contacts),
        None => record
            .cones
            .as_ref()
            .is_ok_and(|cones| forceclosure::is_force_closure_cones(cones)),
    };
    evaluate_with(record, force_closure, Extras::default())
}

/// The spatial contacts as circular cones: each contact's point, normal, `mu` and
/// torsion (its tangents only made its pyramid); a contact that gives its forces
/// instead has no cone to make round.
pub fn circular_contacts(contacts: &[SpatialContact]) -> Result<Vec<CoulombContact>, String> {
    contacts
        .iter()
        .enumerate()
        .map(|(k, c)| {
            let ContactForces::Pyramid { mu, .. } = c.forces() else {
                return Err(format!(
                    "contact {}: gives its forces (\"edges\"), and --circular needs a normal \
                     and mu to make its cone round",
                    k + 1
                ));
            };
            CoulombContact::new(c.point(), c.normal(), *mu)
                .and_then(|cc| cc.with_torsion(c.torsion()))
                .map_err(|e| format!("contact {}: {e}", k + 1))
        })
        .collect()
}

/// The verdict of a spatial grasp on circular cones: certified, or undecided with how
/// close it is.
fn circular_verdict(record: Record, extras: Extras) -> Verdict {
    let contacts = record
        .cones
        .as_ref()
        .map_err(Clone::clone)
        .and_then(|_| {
            record.spatial.as_deref().ok_or_else(|| {
                "--circular applies to spatial grasps (three coordinates a point)".to_string()
            })
        })
        .and_then(circular_contacts);
    let min_mu = match (&contacts, extras.min_mu) {
        (Ok(c), true) => Some(MinMuCells::of_circles(c, extras.mu_bits)),
        _ => None,
    };
    let answer = contacts.map(|contacts| coulomb::decide(&contacts));
    let (outcome, note) = match answer {
        Err(e) => (Err(e), None),
        Ok(CoulombAnswer::Undecided(c)) => (
            Ok(None),
            Some(match c.within {
                Some(w) => format!(
                    "within a factor 1 +- {w:e} of its critical friction: force closure at \
                     mu (1 + {w:e}), not at mu (1 - {w:e}), both certified"
                ),
                None => format!(
                    "no certificate either way with {} directions a contact",
                    c.rays
                ),
            }),
        ),
        Ok(a) => (Ok(a.verdict()), None),
    };
    Verdict {
        id: record.id,
        outcome,
        note,
        min_mu,
        quality: None,
    }
}

/// The verdict for one record whose force-closure verdict is already known, with the
/// extras asked for.
fn evaluate_with(record: Record, force_closure: bool, extras: Extras) -> Verdict {
    if let Some(contacts) = &record.spatial {
        return Verdict {
            id: record.id,
            outcome: Ok(Some(force_closure)),
            note: None,
            min_mu: extras.min_mu.then(|| {
                MinMuCells::of_pyramids(forceclosure::spatial::minimal_friction(contacts))
            }),
            quality: extras.quality.map(|measures| {
                let frame = SpatialQualityFrame::default();
                match measures {
                    QualityMeasures::All => {
                        forceclosure::spatial::quality::quality(contacts, &frame).into()
                    }
                    QualityMeasures::EpsilonL1 => QualityColumns::epsilon_alone(
                        forceclosure::spatial::quality::epsilon_l1(contacts, &frame),
                    ),
                }
            }),
        };
    }
    let min_mu = match (&record.cones, extras.min_mu) {
        (Ok(cones), true) => Some(MinMuCells::of_pyramids(minimal_friction(cones))),
        _ => None,
    };
    // Planar measures cost microseconds together: the epsilon alone is the same call.
    let quality = match (&record.cones, extras.quality) {
        (Ok(cones), Some(measures)) => {
            let q = forceclosure::quality::quality(cones, QualityFrame::default());
            Some(match measures {
                QualityMeasures::All => q.into(),
                QualityMeasures::EpsilonL1 => QualityColumns::epsilon_alone(q.epsilon_l1),
            })
        }
        _ => None,
    };
    Verdict {
        id: record.id,
        outcome: record.cones.map(|_| Some(force_closure)),
        note: None,
        min_mu,
        quality,
    }
}

/// Writes verdicts as CSV (`id,force_closure,message`) or JSON Lines.
pub struct VerdictWriter<W: Write> {
    format: Format,
    extras: Extras,
    out: W,
}

impl<W: Write> VerdictWriter<W> {
    /// A writer that has written the CSV header (if any).
    pub fn new(out: W, format: Format) -> Result<Self> {
        Self::with_extras(out, format, Extras::default())
    }

    /// A writer with extra columns.
    pub fn with_extras(out: W, format: Format, extras: Extras) -> Result<Self> {
        Self::build(out, format, extras, true)
    }

    /// A writer of rows only, no CSV header: for formatting parts of the output apart.
    pub fn rows_only(out: W, format: Format, extras: Extras) -> Result<Self> {
        Self::build(out, format, extras, false)
    }

    fn build(out: W, format: Format, extras: Extras, header: bool) -> Result<Self> {
        let mut w = VerdictWriter {
            format,
            extras,
            out,
        };
        if format == Format::Csv && header {
            let mut names = vec!["id", "force_closure", "message"];
            if extras.min_mu {
                names.extend([
                    "mu_star_lower",
                    "mu_star_upper",
                    "mu_scale_lower",
                    "mu_scale_upper",
                ]);
            }
            if let Some(measures) = extras.quality {
                names.extend(measures.columns());
            }
            w.csv_row(&names)?;
        }
        Ok(w)
    }

    /// One row, as the csv crate writes it: [`write_csv_record`].
    fn csv_row(&mut self, row: &[&str]) -> Result<()> {
        write_csv_record(&mut self.out, row)
    }

    /// Writes one row.
    pub fn write(&mut self, v: &Verdict) -> Result<()> {
        if self.format == Format::Jsonl {
            return self.write_json(v);
        }
        let (fc, msg) = match &v.outcome {
            Ok(Some(true)) => ("true", ""),
            Ok(Some(false)) => ("false", ""),
            Ok(None) => ("undecided", v.note.as_deref().unwrap_or("")),
            Err(m) => ("error", m.as_str()),
        };
        let plain = |b: u8| !matches!(b, b',' | b'"' | b'\r' | b'\n');
        let extras = self.extras.min_mu || self.extras.quality.is_some();
        if !extras && msg.is_empty() && v.id.bytes().all(plain) {
            // Nothing to quote (the csv crate quotes a field only for a comma, a quote or
            // a line end in it, and writes `\n` after a record): the row as the crate
            // would write it, without its per-field state machine (~420 instructions a
            // row, measured; a test holds the two to the same bytes).
            for part in [v.id.as_bytes(), b",", fc.as_bytes(), b",\n"] {
                self.out.write_all(part)?;
            }
            return Ok(());
        }
        // At most ten columns, every number on the stack.
        let mut row = [""; 10];
        row[..3].copy_from_slice(&[v.id.as_str(), fc, msg]);
        let mut n = 3;
        // A number's cell, empty where there is none.
        let column = |x: Option<f64>| x.map(FloatText::new).unwrap_or_default();
        let (mut lo, mut hi) = (FloatText::default(), FloatText::default());
        if self.extras.min_mu {
            if let Some(m) = &v.min_mu {
                (lo, hi) = (column(m.lower), column(m.upper));
                if msg.is_empty() {
                    row[2] = m.note.as_str();
                }
            }
            // mu* for a shared coefficient, lambda* for coefficients per contact.
            let per_contact = v
                .min_mu
                .as_ref()
                .is_some_and(|m| m.question == FrictionQuestion::ScaleOfEachContactsMu);
            let at = if per_contact { n + 2 } else { n };
            row[at] = lo.as_str();
            row[at + 1] = hi.as_str();
            n += 4;
        }
        let quality = [
            column(v.quality.map(|q| q.epsilon_l1)),
            column(v.quality.and_then(|q| q.epsilon_linf)),
            column(v.quality.and_then(|q| q.l1_volume)),
        ];
        if let Some(measures) = self.extras.quality {
            let k = measures.columns().len();
            for (cell, text) in row[n..n + k].iter_mut().zip(&quality) {
                *cell = text.as_str();
            }
            n += k;
        }
        self.csv_row(&row[..n])
    }

    fn write_json(&mut self, v: &Verdict) -> Result<()> {
        let mut obj = match &v.outcome {
            Ok(Some(fc)) => serde_json::json!({"id": v.id, "force_closure": fc}),
            Ok(None) => serde_json::json!({
                "id": v.id,
                "force_closure": null,
                "undecided": v.note.as_deref().unwrap_or("undecided"),
            }),
            Err(m) => serde_json::json!({"id": v.id, "force_closure": null, "error": m}),
        };
        if let Some(q) = &v.quality {
            obj["epsilon_l1"] = serde_json::json!(q.epsilon_l1);
            if let Some(x) = q.epsilon_linf {
                obj["epsilon_linf"] = serde_json::json!(x);
            }
            if let Some(x) = q.l1_volume {
                obj["l1_volume"] = serde_json::json!(x);
            }
        }
        if let Some(m) = &v.min_mu {
            let (lower, upper) = match m.question {
                FrictionQuestion::SharedMu => ("mu_star_lower", "mu_star_upper"),
                _ => ("mu_scale_lower", "mu_scale_upper"),
            };
            obj[lower] = serde_json::json!(m.lower);
            obj[upper] = serde_json::json!(m.upper);
            if !m.note.is_empty() {
                obj["note"] = serde_json::json!(m.note);
            }
        }
        serde_json::to_writer(&mut self.out, &obj)?;
        self.out.write_all(b"\n")?;
        Ok(())
    }

    /// Flushes everything.
    pub fn finish(self) -> Result<()> {
        self.into_inner()?.flush()?;
        Ok(())
    }

    /// The output, with everything written so far handed to it.
    pub fn into_inner(self) -> Result<W> {
        Ok(self.out)
    }
}

/// Decides a run of records and formats their rows, on one thread: the parallel part of
/// `check`, so that the thread that writes only copies bytes.
fn decide_and_format(
    records: Vec<Record>,
    format: Format,
    extras: Extras,
) -> Result<(Vec<u8>, Summary)> {
    let mut w = VerdictWriter::rows_only(Vec::new(), format, extras)?;
    let mut summary = Summary::default();
    let spatial_extras =
        (extras.min_mu || extras.quality.is_some()) && records.iter().any(|r| r.spatial.is_some());
    let rows: Vec<Verdict> = if extras.circular || spatial_extras {
        // Milliseconds a row (circular cones, a spatial grasp's minimal friction or hull):
        // the rows of a piece (about 2,000 of them, one task) spread over the threads too.
        use rayon::prelude::*;
        records
            .into_par_iter()
            .with_max_len(1)
            .map(|r| {
                row_verdict(r, extras, |cones| {
                    forceclosure::batch::is_force_closure_all(&[cones])[0]
                })
            })
            .collect()
    } else {
        // The valid planar rows' verdicts in one batch call (two grasps a kernel pass),
        // then the rows.
        let valid: Vec<&Cones> = records
            .iter()
            .filter(|r| r.spatial.is_none())
            .filter_map(|r| r.cones.as_ref().ok())
            .collect();
        let mut verdicts = forceclosure::batch::is_force_closure_all(&valid).into_iter();
        records
            .into_iter()
            .map(|r| row_verdict(r, extras, |_| verdicts.next().unwrap_or(false)))
            .collect()
    };
    for v in rows {
        match v.outcome {
            Ok(Some(true)) => summary.force_closure += 1,
            Ok(Some(false)) => summary.not_force_closure += 1,
            Ok(None) => summary.undecided += 1,
            Err(_) => summary.errors += 1,
        }
        w.write(&v)?;
    }
    Ok((w.into_inner()?, summary))
}

/// One row's verdict with the extras asked for; `planar` gives a valid planar row's
/// force-closure verdict (from the batch call, or computed alone).
fn row_verdict(r: Record, extras: Extras, planar: impl FnOnce(&Cones) -> bool) -> Verdict {
    if extras.circular {
        return circular_verdict(r, extras);
    }
    let force_closure = match (&r.spatial, &r.cones) {
        (Some(contacts), _) => forceclosure::spatial::is_force_closure(contacts),
        (None, Ok(cones)) => planar(cones),
        (None, Err(_)) => false,
    };
    evaluate_with(r, force_closure, extras)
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
    /// Rows on circular cones with no certificate found (`--circular`).
    pub undecided: u64,
}

impl Summary {
    /// Every row counted.
    pub fn rows(&self) -> u64 {
        self.force_closure + self.not_force_closure + self.errors + self.undecided
    }

    /// Adds another part's counts.
    fn add(&mut self, other: &Summary) {
        self.force_closure += other.force_closure;
        self.not_force_closure += other.not_force_closure;
        self.errors += other.errors;
        self.undecided += other.undecided;
    }
}

/// Streams `input` to `output`: reads a chunk, decides it on all threads, writes it in
/// input order.
pub fn run<R: Read, W: Write>(
    input: R,
    size: Option<u64>,
    in_format: Format,
    output: W,
    out_format: Format,
    extras: Extras,
) -> Result<Summary> {
    match in_format {
        Format::Csv => stream(CsvBlocks::new(input)?, size, output, out_format, extras),
        Format::Jsonl => stream(JsonlBlocks::new(input), size, output, out_format, extras),
    }
}

/// [`run`] on a block reader of either format.
fn stream<W: Write>(
    mut source: impl RecordBlocks,
    size: Option<u64>,
    output: W,
    out_format: Format,
    extras: Extras,
) -> Result<Summary> {
    let mut out = VerdictWriter::with_extras(output, out_format, extras)?
        .into_inner()
        .context("cannot write the output")?;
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
    // Each part is parsed, decided and formatted in one task: the thread that writes only
    // copies bytes.
    while let Some(parts) =
        source.next_parts(|records| decide_and_format(records, out_format, extras))?
    {
        for part in parts {
            let (bytes, counts) = part?;
            out.write_all(&bytes).context("cannot write the output")?;
            summary.add(&counts);
        }
        if let Some(bar) = &progress {
            bar.set_position(source.position());
        }
        if INTERRUPTED.load(std::sync::atomic::Ordering::Relaxed) {
            out.flush().context("cannot write the output")?;
            return Err(Interrupted {
                rows: summary.rows(),
            }
            .into());
        }
    }
    out.flush().context("cannot write the output")?;
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    let secs = started.elapsed().as_secs_f64();
    let total = summary.rows();
    let undecided = if extras.circular {
        format!(", {} undecided", summary.undecided)
    } else {
        String::new()
    };
    // A closed stderr must not turn a finished run into a failure (eprintln! would panic).
    let _ = writeln!(
        std::io::stderr(),
        "forceclosure: {total} grasps: {} force closure, {} not{undecided}, {} errors; {secs:.2} s",
        summary.force_closure,
        summary.not_force_closure,
        summary.errors
    );
    Ok(summary)
}
