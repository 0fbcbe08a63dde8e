//! Reading grasps: CSV in the data-set layout, JSON Lines, and contacts given as flags.
//!
//! Every record read becomes either validated friction cones or an error message naming
//! the line and the field; nothing is dropped.

use anyhow::{bail, Context, Result};
use forceclosure::{Contact, Friction, FrictionCone, InputError};
use std::io::{BufRead, Read};

/// Input formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// Comma-separated values with a header (the public data set's layout).
    Csv,
    /// One JSON object per line.
    Jsonl,
}

impl Format {
    /// The format a file name implies, if any.
    pub fn from_path(path: &str) -> Option<Format> {
        let lower = path.to_ascii_lowercase();
        if lower.ends_with(".csv") {
            Some(Format::Csv)
        } else if lower.ends_with(".jsonl") || lower.ends_with(".ndjson") {
            Some(Format::Jsonl)
        } else {
            None
        }
    }
}

/// One grasp as read: its id, and the cones or what is wrong (naming the line).
#[derive(Debug)]
pub struct Record {
    /// The `id` column or field, or `line-N` when there is none.
    pub id: String,
    /// The validated cones, or what is wrong, naming the line and the field.
    pub cones: Result<Vec<FrictionCone>, String>,
}

/// Why a field is not a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NumberError {
    /// Nothing but white space.
    Empty,
    /// Not a decimal floating-point number (hex, locale commas, words, invalid UTF-8).
    Invalid,
    /// A finite decimal whose value overflows `f64` (such as `1e400`).
    OutOfRange,
}

/// Parses one number exactly as Rust's correctly rounded `f64` parser does, accepting the
/// data set's spellings `nan`, `inf` and `-inf` (which validation then rejects by name).
/// A finite spelling that overflows to infinity is an error of its own, so that `1e400`
/// is not reported as if the file said `inf`.
pub fn parse_number(text: &[u8]) -> Result<f64, NumberError> {
    let t = std::str::from_utf8(text)
        .map_err(|_| NumberError::Invalid)?
        .trim();
    if t.is_empty() {
        return Err(NumberError::Empty);
    }
    let v: f64 = t.parse().map_err(|_| NumberError::Invalid)?;
    if v.is_infinite() && !t.to_ascii_lowercase().contains("inf") {
        return Err(NumberError::OutOfRange);
    }
    Ok(v)
}

/// A field's text for a message: lossy UTF-8, cut to a readable length.
pub fn quote_field(text: &[u8]) -> String {
    const MAX: usize = 40;
    let s = String::from_utf8_lossy(text);
    if s.chars().count() <= MAX {
        format!("{s:?}")
    } else {
        let head: String = s.chars().take(MAX).collect();
        format!("{head:?}... ({} bytes)", text.len())
    }
}

/// The message for a field that is not a number.
pub fn number_message(line: u64, field: &str, text: &[u8], e: NumberError) -> String {
    match e {
        NumberError::Empty => format!("line {line}, field {field}: empty"),
        NumberError::Invalid => format!(
            "line {line}, field {field}: not a number: {}",
            quote_field(text)
        ),
        NumberError::OutOfRange => format!(
            "line {line}, field {field}: {} is out of the range of f64",
            quote_field(text)
        ),
    }
}

/// Validates contacts given as `[x, y, nx, ny]` with their friction coefficients; `mus`
/// holds one shared value or one per contact.
pub fn validate(contacts: &[[f64; 4]], mus: &[f64]) -> Result<Vec<FrictionCone>, InputError> {
    let shared = mus.len() == 1;
    let shared_friction = if shared {
        Some(Friction::new(mus[0]))
    } else {
        None
    };
    let mut cones = Vec::with_capacity(contacts.len());
    for (i, &[x, y, nx, ny]) in contacts.iter().enumerate() {
        let contact = Contact::new([x, y], [nx, ny]).map_err(|e| e.for_contact(i + 1))?;
        let friction = match &shared_friction {
            Some(f) => f.clone()?,
            None => Friction::new(mus[i]).map_err(|e| e.for_contact(i + 1))?,
        };
        cones.push(FrictionCone::new(contact, friction));
    }
    Ok(cones)
}

/// Where the numbers of a grasp sit in a CSV record.
pub struct CsvLayout {
    id: Option<usize>,
    mu: Option<usize>,
    /// Per contact: p x, p y, n x, n y, and an optional own mu.
    contacts: Vec<([usize; 4], Option<usize>)>,
    width: usize,
}

impl CsvLayout {
    fn from_header(header: &csv::StringRecord) -> Result<CsvLayout> {
        let find = |name: &str| header.iter().position(|h| h.trim() == name);
        let mut contacts = Vec::new();
        for i in 1.. {
            let names = [
                format!("p{i}x"),
                format!("p{i}y"),
                format!("n{i}x"),
                format!("n{i}y"),
            ];
            let cols: Vec<Option<usize>> = names.iter().map(|n| find(n)).collect();
            if cols.iter().all(Option::is_none) {
                break;
            }
            if let Some(k) = cols.iter().position(Option::is_none) {
                bail!(
                    "the header has columns for contact {i} but not {}",
                    names[k]
                );
            }
            let c = [cols[0], cols[1], cols[2], cols[3]].map(|c| c.unwrap_or(0));
            contacts.push((c, find(&format!("mu{i}"))));
        }
        if contacts.is_empty() {
            bail!(
                "no recognisable header: expected columns mu,p1x,p1y,n1x,n1y,p2x,... \
                 (found {:?})",
                header.iter().take(8).collect::<Vec<_>>()
            );
        }
        let mu = find("mu");
        if mu.is_none() {
            if let Some(i) = contacts.iter().position(|(_, m)| m.is_none()) {
                bail!("the header has no mu column and no mu{} column", i + 1);
            }
        }
        Ok(CsvLayout {
            id: find("id"),
            mu,
            contacts,
            width: header.len(),
        })
    }

    fn record(&self, rec: &csv::ByteRecord, names: &csv::StringRecord, line: u64) -> Record {
        let id = self
            .id
            .and_then(|i| rec.get(i))
            .map(|b| String::from_utf8_lossy(b).into_owned())
            .unwrap_or_else(|| format!("line-{line}"));
        let cones = (|| {
            if rec.len() != self.width {
                return Err(format!(
                    "line {line}: expected {} fields as in the header, found {}",
                    self.width,
                    rec.len()
                ));
            }
            let num = |col: usize| -> Result<f64, String> {
                let text = rec.get(col).unwrap_or(b"");
                parse_number(text).map_err(|e| {
                    number_message(line, names.get(col).unwrap_or("?").trim(), text, e)
                })
            };
            let mut contacts = Vec::with_capacity(self.contacts.len());
            let mut mus = Vec::with_capacity(self.contacts.len());
            for (cols, own_mu) in &self.contacts {
                contacts.push([num(cols[0])?, num(cols[1])?, num(cols[2])?, num(cols[3])?]);
                if let Some(m) = own_mu {
                    mus.push(num(*m)?);
                }
            }
            if mus.len() != contacts.len() {
                // Some contacts lack their own mu: the shared one applies to all.
                let shared = num(self.mu.unwrap_or(0))?;
                mus = vec![shared];
            }
            validate(&contacts, &mus).map_err(|e| format!("line {line}: {e}"))
        })();
        Record { id, cones }
    }
}

/// A stream of records from a reader.
pub struct Records<R: Read> {
    source: Source<R>,
}

enum Source<R: Read> {
    Csv {
        reader: csv::Reader<R>,
        layout: CsvLayout,
        header: csv::StringRecord,
        record: csv::ByteRecord,
    },
    Jsonl {
        reader: std::io::BufReader<R>,
        line: u64,
        buf: String,
    },
}

impl<R: Read> Records<R> {
    /// Opens a stream; a CSV stream reads and checks its header now.
    pub fn new(input: R, format: Format) -> Result<Records<R>> {
        match format {
            Format::Csv => {
                let mut reader = csv::ReaderBuilder::new()
                    .flexible(true)
                    .has_headers(true)
                    .from_reader(input);
                let header = match reader.headers() {
                    Ok(h) => h.clone(),
                    Err(e) if matches!(e.kind(), csv::ErrorKind::Utf8 { .. }) => {
                        bail!("no recognisable header: the first line is not UTF-8 text")
                    }
                    Err(e) => {
                        return Err(anyhow::Error::new(e).context("cannot read the CSV header"))
                    }
                };
                if header.len() == 1
                    && header
                        .get(0)
                        .is_some_and(|h| h.contains(';') || h.contains('\t'))
                {
                    bail!("no recognisable header: the file does not look comma-separated (found {:?})", header.get(0).unwrap_or(""));
                }
                let layout = CsvLayout::from_header(&header)?;
                Ok(Records {
                    source: Source::Csv {
                        reader,
                        layout,
                        header,
                        record: csv::ByteRecord::new(),
                    },
                })
            }
            Format::Jsonl => Ok(Records {
                source: Source::Jsonl {
                    reader: std::io::BufReader::new(input),
                    line: 0,
                    buf: String::new(),
                },
            }),
        }
    }

    /// Bytes consumed so far, for progress.
    pub fn position(&self) -> u64 {
        match &self.source {
            Source::Csv { reader, .. } => reader.position().byte(),
            Source::Jsonl { .. } => 0,
        }
    }

    /// The next record, `None` at the end; an `Err` only for an unreadable stream.
    pub fn next_record(&mut self) -> Result<Option<Record>> {
        match &mut self.source {
            Source::Csv {
                reader,
                layout,
                header,
                record,
            } => {
                let line = reader.position().line();
                match reader.read_byte_record(record) {
                    Ok(false) => Ok(None),
                    Ok(true) => {
                        let line = record.position().map_or(line, |p| p.line());
                        Ok(Some(layout.record(record, header, line)))
                    }
                    Err(e) => {
                        if let csv::ErrorKind::Io(_) = e.kind() {
                            return Err(anyhow::Error::new(e).context("cannot read the input"));
                        }
                        // A malformed record (such as invalid UTF-8): an error row, and on.
                        let line = e.position().map_or(line, |p| p.line());
                        Ok(Some(Record {
                            id: format!("line-{line}"),
                            cones: Err(format!("line {line}: {}", csv_error_text(&e))),
                        }))
                    }
                }
            }
            Source::Jsonl { reader, line, buf } => loop {
                buf.clear();
                let mut bytes = Vec::new();
                let n = reader
                    .read_until(b'\n', &mut bytes)
                    .context("cannot read the input")?;
                if n == 0 {
                    return Ok(None);
                }
                *line += 1;
                match String::from_utf8(bytes) {
                    Ok(s) => *buf = s,
                    Err(_) => {
                        return Ok(Some(Record {
                            id: format!("line-{line}"),
                            cones: Err(format!("line {line}: not valid UTF-8")),
                        }))
                    }
                }
                let text = buf.trim();
                if text.is_empty() {
                    continue;
                }
                return Ok(Some(json_record(text, *line)));
            },
        }
    }
}

fn csv_error_text(e: &csv::Error) -> String {
    match e.kind() {
        csv::ErrorKind::Utf8 { err, .. } => format!("field {} is not valid UTF-8", err.field() + 1),
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => {
            format!("expected {expected_len} fields, found {len}")
        }
        _ => e.to_string(),
    }
}

fn json_number(v: &serde_json::Value, what: &str, line: u64) -> Result<f64, String> {
    match v {
        serde_json::Value::Number(n) => n
            .as_f64()
            .ok_or_else(|| format!("line {line}, field {what}: number out of range")),
        serde_json::Value::String(s) => {
            parse_number(s.as_bytes()).map_err(|e| number_message(line, what, s.as_bytes(), e))
        }
        serde_json::Value::Null => Err(format!("line {line}, field {what}: missing")),
        other => Err(format!("line {line}, field {what}: not a number: {other}")),
    }
}

fn json_record(text: &str, line: u64) -> Record {
    let value: Result<serde_json::Value, _> = serde_json::from_str(text);
    let fallback_id = format!("line-{line}");
    let value = match value {
        Ok(v) => v,
        Err(e) => {
            return Record {
                id: fallback_id,
                cones: Err(format!("line {line}: not valid JSON: {e}")),
            }
        }
    };
    let id = match value.get("id") {
        Some(serde_json::Value::String(s)) => s.clone(),
        Some(serde_json::Value::Number(n)) => n.to_string(),
        _ => fallback_id,
    };
    let cones = (|| {
        let contacts = value
            .get("contacts")
            .and_then(|c| c.as_array())
            .ok_or_else(|| format!("line {line}: missing \"contacts\" array"))?;
        let shared = value.get("mu");
        let mut raw = Vec::with_capacity(contacts.len());
        let mut mus = Vec::with_capacity(contacts.len());
        for (i, c) in contacts.iter().enumerate() {
            let k = i + 1;
            let pair = |key: &str| -> Result<[f64; 2], String> {
                let a = c
                    .get(key)
                    .and_then(|v| v.as_array())
                    .filter(|a| a.len() == 2)
                    .ok_or_else(|| format!("line {line}, contact {k}: \"{key}\" must be [x, y]"))?;
                Ok([
                    json_number(&a[0], &format!("contacts[{i}].{key}[0]"), line)?,
                    json_number(&a[1], &format!("contacts[{i}].{key}[1]"), line)?,
                ])
            };
            let [x, y] = pair("p")?;
            let [nx, ny] = pair("n")?;
            raw.push([x, y, nx, ny]);
            let mu = match (c.get("mu"), shared) {
                (Some(m), _) => json_number(m, &format!("contacts[{i}].mu"), line)?,
                (None, Some(m)) => json_number(m, "mu", line)?,
                (None, None) => {
                    return Err(format!(
                        "line {line}, contact {k}: no mu and no shared \"mu\""
                    ))
                }
            };
            mus.push(mu);
        }
        validate(&raw, &mus).map_err(|e| format!("line {line}: {e}"))
    })();
    Record { id, cones }
}

/// Parses `x,y,nx,ny` from the command line.
pub fn parse_contact_flag(text: &str) -> Result<[f64; 4], String> {
    let parts: Vec<&str> = text.split(',').collect();
    if parts.len() != 4 {
        return Err(format!("expected x,y,nx,ny (four numbers), got {text:?}"));
    }
    let mut out = [0.0; 4];
    for (o, p) in out.iter_mut().zip(&parts) {
        *o = parse_number(p.as_bytes()).map_err(|_| format!("not a number: {p:?} in {text:?}"))?;
    }
    Ok(out)
}
