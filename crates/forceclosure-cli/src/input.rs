//! Reading grasps: CSV in the data-set layout, JSON Lines, and contacts given as flags.
//!
//! Every record read becomes either validated friction cones or an error message naming
//! the line and the field; nothing is dropped.

use anyhow::{bail, Context, Result};
use forceclosure::{Contact, Friction, FrictionCone, InputError};
use rayon::prelude::*;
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

/// A grasp's cones: three (the common case) without a heap allocation.
pub type Cones = smallvec::SmallVec<[FrictionCone; 3]>;

/// A grasp's id: short ids (up to 23 bytes) without a heap allocation.
pub type Id = smol_str::SmolStr;

/// One grasp as read: its id, and the cones or what is wrong (naming the line).
#[derive(Debug)]
pub struct Record {
    /// The `id` column or field, or `line-N` when there is none.
    pub id: Id,
    /// The validated cones, or what is wrong, naming the line and the field.
    pub cones: Result<Cones, String>,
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
    // The common case: a plain number in ASCII, parsed with the same algorithm as std's
    // and the same answer (a differential test holds them to it); an infinity from it
    // needs the spelling check below.
    if let Ok(v) = fast_float2::parse::<f64, _>(text.trim_ascii()) {
        if v.is_finite() {
            return Ok(v);
        }
    }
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
pub fn validate(contacts: &[[f64; 4]], mus: &[f64]) -> Result<Cones, InputError> {
    let shared = mus.len() == 1;
    let shared_friction = if shared {
        Some(Friction::new(mus[0]))
    } else {
        None
    };
    let mut cones = Cones::with_capacity(contacts.len());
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
#[derive(Clone, Debug)]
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

    fn record(
        &self,
        rec: &impl Fields,
        names: &csv::StringRecord,
        line: u64,
        scratch: &mut Scratch,
    ) -> Record {
        let id = self
            .id
            .and_then(|i| rec.get(i))
            .map(|b| Id::new(String::from_utf8_lossy(b)))
            .unwrap_or_else(|| smol_str::format_smolstr!("line-{line}"));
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
            let Scratch { contacts, mus } = scratch;
            contacts.clear();
            mus.clear();
            for (cols, own_mu) in &self.contacts {
                contacts.push([num(cols[0])?, num(cols[1])?, num(cols[2])?, num(cols[3])?]);
                if let Some(m) = own_mu {
                    mus.push(num(*m)?);
                }
            }
            if mus.len() != contacts.len() {
                // Some contacts lack their own mu: the shared one applies to all.
                let shared = num(self.mu.unwrap_or(0))?;
                mus.clear();
                mus.push(shared);
            }
            validate(contacts, mus).map_err(|e| format!("line {line}: {e}"))
        })();
        Record { id, cones }
    }
}

/// Buffers a record's numbers are gathered in, reused from record to record.
#[derive(Default)]
struct Scratch {
    contacts: Vec<[f64; 4]>,
    mus: Vec<f64>,
}

/// The fields of one CSV record, however it was split.
trait Fields {
    fn len(&self) -> usize;
    fn get(&self, i: usize) -> Option<&[u8]>;
}

impl Fields for csv::ByteRecord {
    fn len(&self) -> usize {
        csv::ByteRecord::len(self)
    }
    fn get(&self, i: usize) -> Option<&[u8]> {
        csv::ByteRecord::get(self, i)
    }
}

impl Fields for Vec<&[u8]> {
    fn len(&self) -> usize {
        <[&[u8]]>::len(self)
    }
    fn get(&self, i: usize) -> Option<&[u8]> {
        <[&[u8]]>::get(self, i).copied()
    }
}

/// Physical line numbers of records in a stream read once, in order.
///
/// The `csv` crate's own line counter skips blank lines and counts records, and a record's
/// position is where the reader stood, before any blank lines it then skipped; messages
/// would name the wrong line. So the reader below keeps the bytes it passed on since the
/// last record asked about, and the line of a record is found by skipping the line ends
/// at its position and counting the `\n` before its first byte.
#[derive(Clone)]
struct Lines {
    passed: std::rc::Rc<std::cell::RefCell<Passed>>,
    line: u64,
}

#[derive(Default)]
struct Passed {
    bytes: std::collections::VecDeque<u8>,
    base: u64,
}

/// The first byte at or after `i` that is not a line end.
fn skip_line_ends(at: impl Fn(usize) -> Option<u8>, mut i: usize) -> usize {
    while matches!(at(i), Some(b'\n' | b'\r')) {
        i += 1;
    }
    i
}

impl Lines {
    /// The line of the record the reader stood at `offset` for.
    fn line_of(&mut self, offset: u64) -> u64 {
        let mut p = self.passed.borrow_mut();
        let rel = offset.saturating_sub(p.base) as usize;
        let start = skip_line_ends(|i| p.bytes.get(i).copied(), rel).min(p.bytes.len());
        self.line += p.bytes.range(..start).filter(|&&b| b == b'\n').count() as u64;
        p.bytes.drain(..start);
        p.base += start as u64;
        self.line
    }
}

/// A reader that keeps what it passes on, for [`Lines`].
struct LineCounter<R> {
    inner: R,
    passed: std::rc::Rc<std::cell::RefCell<Passed>>,
}

impl<R: Read> Read for LineCounter<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.passed.borrow_mut().bytes.extend(&buf[..n]);
        Ok(n)
    }
}

fn counted<R: Read>(input: R, first_line: u64) -> (LineCounter<R>, Lines) {
    let passed = std::rc::Rc::new(std::cell::RefCell::new(Passed::default()));
    let reader = LineCounter {
        inner: input,
        passed: passed.clone(),
    };
    (
        reader,
        Lines {
            passed,
            line: first_line,
        },
    )
}

/// A stream of records from a reader.
pub struct Records<R: Read> {
    source: Source<R>,
    scratch: Scratch,
}

enum Source<R: Read> {
    Csv {
        reader: csv::Reader<LineCounter<R>>,
        layout: CsvLayout,
        header: csv::StringRecord,
        record: csv::ByteRecord,
        lines: Lines,
    },
    Jsonl {
        reader: std::io::BufReader<R>,
        line: u64,
    },
}

impl<R: Read> Records<R> {
    /// Opens a stream; a CSV stream reads and checks its header now.
    pub fn new(input: R, format: Format) -> Result<Records<R>> {
        match format {
            Format::Csv => {
                let (input, lines) = counted(input, 1);
                let mut reader = csv::ReaderBuilder::new()
                    .flexible(true)
                    .has_headers(true)
                    .from_reader(input);
                let (layout, header) = csv_header(&mut reader)?;
                Ok(Records {
                    source: Source::Csv {
                        reader,
                        layout,
                        header,
                        record: csv::ByteRecord::new(),
                        lines,
                    },
                    scratch: Scratch::default(),
                })
            }
            Format::Jsonl => Ok(Records {
                source: Source::Jsonl {
                    reader: std::io::BufReader::new(input),
                    line: 0,
                },
                scratch: Scratch::default(),
            }),
        }
    }

    /// A CSV stream whose header was read elsewhere: records from line `first_line` on.
    fn csv_continuation(
        input: R,
        layout: CsvLayout,
        header: csv::StringRecord,
        first_line: u64,
    ) -> Self {
        let (input, lines) = counted(input, first_line);
        Records {
            source: Source::Csv {
                reader: csv::ReaderBuilder::new()
                    .flexible(true)
                    .has_headers(false)
                    .from_reader(input),
                layout,
                header,
                record: csv::ByteRecord::new(),
                lines,
            },
            scratch: Scratch::default(),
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
                lines,
            } => {
                let at = reader.position().byte();
                match reader.read_byte_record(record) {
                    Ok(false) => Ok(None),
                    Ok(true) => {
                        let line = lines.line_of(record.position().map_or(at, |p| p.byte()));
                        Ok(Some(layout.record(record, header, line, &mut self.scratch)))
                    }
                    Err(e) => {
                        if let csv::ErrorKind::Io(_) = e.kind() {
                            return Err(anyhow::Error::new(e).context("cannot read the input"));
                        }
                        // A malformed record (such as invalid UTF-8): an error row, and on.
                        let line = lines.line_of(e.position().map_or(at, |p| p.byte()));
                        Ok(Some(Record {
                            id: smol_str::format_smolstr!("line-{line}"),
                            cones: Err(format!("line {line}: {}", csv_error_text(&e))),
                        }))
                    }
                }
            }
            Source::Jsonl { reader, line } => loop {
                let mut bytes = Vec::new();
                let n = reader
                    .read_until(b'\n', &mut bytes)
                    .context("cannot read the input")?;
                if n == 0 {
                    return Ok(None);
                }
                *line += 1;
                let Ok(text) = String::from_utf8(bytes) else {
                    return Ok(Some(Record {
                        id: smol_str::format_smolstr!("line-{line}"),
                        cones: Err(format!("line {line}: not valid UTF-8")),
                    }));
                };
                let text = text.trim();
                if text.is_empty() {
                    continue;
                }
                return Ok(Some(json_record(text, *line)));
            },
        }
    }
}

/// Reads and checks a CSV header: the layout of the grasp columns.
fn csv_header<R: Read>(reader: &mut csv::Reader<R>) -> Result<(CsvLayout, csv::StringRecord)> {
    let header = match reader.headers() {
        Ok(h) => h.clone(),
        Err(e) if matches!(e.kind(), csv::ErrorKind::Utf8 { .. }) => {
            bail!("no recognisable header: the first line is not UTF-8 text")
        }
        Err(e) => return Err(anyhow::Error::new(e).context("cannot read the CSV header")),
    };
    if header.len() == 1
        && header
            .get(0)
            .is_some_and(|h| h.contains(';') || h.contains('\t'))
    {
        bail!(
            "no recognisable header: the file does not look comma-separated (found {:?})",
            header.get(0).unwrap_or("")
        );
    }
    let layout = CsvLayout::from_header(&header)?;
    Ok((layout, header))
}

/// Bytes past which a block without a line end is read sequentially instead.
const LONGEST_LINE: usize = 4 * BLOCK;
/// Records returned at a time once reading is sequential.
const CHUNK_RECORDS: usize = 1 << 14;
/// Bytes read from the input at a time by [`CsvBlocks`].
const BLOCK: usize = 1 << 22;
/// Bytes a task parses, decides and formats at a time: about 2,000 rows, enough to amortise
/// a task (128 KiB pieces measured no different on two threads).
const PIECE: usize = 1 << 19;

/// CSV records in blocks, split and parsed on all threads, in input order.
///
/// Without quotes a CSV record ends at a line end, so a block cut after its last `\n`
/// holds whole records, and so does any piece of it cut after a `\n`: each piece is parsed
/// by its own `csv` reader, with the line numbers it would have had in one pass. Once a
/// block holds a quote (a quoted field may span lines) the rest of the stream is read by
/// one sequential reader instead, so the output is the same either way.
pub struct CsvBlocks<R: Read> {
    raw: Option<R>,
    carry: Vec<u8>,
    line: u64,
    consumed: u64,
    layout: Option<(CsvLayout, csv::StringRecord)>,
    sequential: Option<Records<Resumed<R>>>,
}

/// The bytes already read, then the rest of the input.
type Resumed<R> = std::io::Chain<std::io::Cursor<Vec<u8>>, Rest<R>>;

/// What is left of the input after the bytes already read: nothing, once it ended.
pub struct Rest<R>(Option<R>);

impl<R: Read> Read for Rest<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        self.0.as_mut().map_or(Ok(0), |r| r.read(buf))
    }
}

fn fill<R: Read>(raw: &mut Option<R>, buf: &mut Vec<u8>, want: usize) -> Result<()> {
    let Some(r) = raw else { return Ok(()) };
    // Room for the whole read at once: growing by doubling would copy the block again.
    buf.reserve(want);
    let got = r
        .take(want as u64)
        .read_to_end(buf)
        .context("cannot read the input")?;
    if got < want {
        *raw = None;
    }
    Ok(())
}

impl<R: Read> CsvBlocks<R> {
    /// Reads and checks the header.
    pub fn new(input: R) -> Result<Self> {
        let mut raw = Some(input);
        let mut carry = Vec::new();
        fill(&mut raw, &mut carry, BLOCK)?;
        while raw.is_some() && !carry.contains(&b'\n') && carry.len() <= LONGEST_LINE {
            fill(&mut raw, &mut carry, BLOCK)?;
        }
        let body = carry
            .strip_prefix(b"\xef\xbb\xbf".as_slice())
            .unwrap_or(&carry);
        let end = body
            .iter()
            .position(|&b| b == b'\n')
            .map_or(body.len(), |i| i + 1);
        let (head, rest) = body.split_at(end);
        let lone_cr = head
            .iter()
            .enumerate()
            .any(|(i, &b)| b == b'\r' && head.get(i + 1) != Some(&b'\n'));
        let unended = raw.is_some() && !head.ends_with(b"\n");
        // The csv crate skips blank lines before the header; leave that to it.
        let blank = head.iter().all(|&b| b == b'\r' || b == b'\n');
        if head.contains(&b'"') || lone_cr || unended || blank {
            // A quoted header (which might span lines), or one ended by a lone `\r` (the
            // csv crate ends records there too): one sequential pass.
            let all = std::io::Cursor::new(carry).chain(Rest(raw));
            return Ok(CsvBlocks {
                raw: None,
                carry: Vec::new(),
                line: 1,
                consumed: 0,
                layout: None,
                sequential: Some(Records::new(all, Format::Csv)?),
            });
        }
        let mut reader = csv::ReaderBuilder::new()
            .flexible(true)
            .has_headers(true)
            .from_reader(head);
        let layout = csv_header(&mut reader)?;
        let (rest, consumed) = (rest.to_vec(), (carry.len() - rest.len()) as u64);
        Ok(CsvBlocks {
            raw,
            carry: rest,
            line: 2,
            consumed,
            layout: Some(layout),
            sequential: None,
        })
    }

    /// Bytes consumed so far, for progress.
    pub fn position(&self) -> u64 {
        match &self.sequential {
            Some(s) => self.consumed + s.position(),
            None => self.consumed,
        }
    }

    /// The records of the next block, in order; `None` at the end.
    pub fn next_block(&mut self) -> Result<Option<Vec<Record>>> {
        Ok(self.next_parts(|records| records)?.map(flatten))
    }

    /// `work` applied to the records of the next block part by part, on all threads, in
    /// order; `None` at the end. A part is the records of one piece of the block (or a run
    /// of 1,024 rows once reading is sequential), so that a piece is parsed and
    /// worked on in one task, while its records are in cache, and no record moves between
    /// threads.
    pub fn next_parts<T: Send>(
        &mut self,
        work: impl Fn(Vec<Record>) -> T + Sync,
    ) -> Result<Option<Vec<T>>> {
        if let Some(seq) = &mut self.sequential {
            let mut out = Vec::new();
            while out.len() < CHUNK_RECORDS {
                match seq.next_record()? {
                    Some(r) => out.push(r),
                    None => break,
                }
            }
            return Ok((!out.is_empty()).then(|| in_tasks(out, &work)));
        }
        let Some((layout, header)) = &self.layout else {
            return Ok(None);
        };
        if self.carry.len() < BLOCK {
            let want = BLOCK - self.carry.len();
            fill(&mut self.raw, &mut self.carry, want)?;
        }
        while self.raw.is_some()
            && memchr::memchr(b'\n', &self.carry).is_none()
            && self.carry.len() <= LONGEST_LINE
        {
            fill(&mut self.raw, &mut self.carry, BLOCK)?;
        }
        if self.carry.is_empty() {
            return Ok(None);
        }
        // A quote, or no line end in sight (a huge line, or `\r`-only line ends): one
        // sequential pass, whose memory does not grow with the file.
        // Every block is scanned for a quote: the SIMD search of the memchr crate, not the
        // slice's own (measured: about 260 instructions a row less).
        let unended = self.raw.is_some() && memchr::memchr(b'\n', &self.carry).is_none();
        if memchr::memchr(b'"', &self.carry).is_some() || unended {
            // A quoted field may span lines: from here on, one sequential pass. The csv
            // crate drops a byte-order mark at the start of what it reads, as at a file's
            // start; here that is data (the sequential reader keeps it), so the stream
            // starts with a line end, an empty line the csv crate skips, counted in the
            // first line number.
            let mut carry = std::mem::take(&mut self.carry);
            carry.insert(0, b'\n');
            let rest = std::io::Cursor::new(carry).chain(Rest(self.raw.take()));
            self.sequential = Some(Records::csv_continuation(
                rest,
                layout.clone(),
                header.clone(),
                self.line - 1,
            ));
            return self.next_parts(work);
        }
        let cut = if self.raw.is_none() {
            self.carry.len()
        } else {
            self.carry
                .iter()
                .rposition(|&b| b == b'\n')
                .map_or(self.carry.len(), |i| i + 1)
        };
        let block = take_block(&mut self.carry, cut);
        self.consumed += cut as u64;
        let (parts, next_line) = parse_in_pieces(&block, self.line, |piece, first| {
            work(parse_piece(piece, first, layout, header))
        });
        self.line = next_line;
        Ok(Some(parts))
    }
}

/// Records per task once records come one at a time (sequential CSV): enough to amortise
/// a task, few enough to spread a chunk over threads.
const ROWS_PER_TASK: usize = 1024;

/// `work` on runs of [`ROWS_PER_TASK`] records, on all threads, in order.
fn in_tasks<T: Send>(records: Vec<Record>, work: &(impl Fn(Vec<Record>) -> T + Sync)) -> Vec<T> {
    records
        .into_par_iter()
        .chunks(ROWS_PER_TASK)
        .map(work)
        .collect()
}

/// The records of consecutive parts, in order.
fn flatten(parts: Vec<Vec<Record>>) -> Vec<Record> {
    parts.into_iter().flatten().collect()
}

/// The first `cut` bytes of `carry`, leaving the rest (the unfinished line after the cut) in
/// `carry`: the block itself is not copied (collecting a drain copied it byte by byte).
fn take_block(carry: &mut Vec<u8>, cut: usize) -> Vec<u8> {
    let rest = carry.split_off(cut);
    std::mem::replace(carry, rest)
}

/// The records of a block of whole lines starting at line `first_line`, parsed on all
/// threads in pieces of about [`PIECE`] bytes cut after a `\n`; and the number of the line
/// after the block.
fn parse_in_pieces<T: Send>(
    block: &[u8],
    first_line: u64,
    parse: impl Fn(&[u8], u64) -> T + Sync,
) -> (Vec<T>, u64) {
    let mut pieces = Vec::new();
    let (mut start, mut line) = (0usize, first_line);
    while start < block.len() {
        let end = if block.len() - start <= PIECE {
            block.len()
        } else {
            memchr::memchr(b'\n', &block[start + PIECE..])
                .map_or(block.len(), |i| start + PIECE + i + 1)
        };
        pieces.push((&block[start..end], line));
        line += memchr::memchr_iter(b'\n', &block[start..end]).count() as u64;
        start = end;
    }
    let parsed = pieces
        .par_iter()
        .map(|&(piece, first)| parse(piece, first))
        .collect();
    (parsed, line)
}

/// JSON Lines read in blocks of whole lines, each block's lines parsed on all threads:
/// lines are independent (a JSON string cannot hold a raw line break), so the records,
/// messages and line numbers are those of the sequential reader.
pub struct JsonlBlocks<R: Read> {
    raw: Option<R>,
    carry: Vec<u8>,
    line: u64,
    consumed: u64,
}

impl<R: Read> JsonlBlocks<R> {
    /// A reader of `input`.
    pub fn new(input: R) -> Self {
        JsonlBlocks {
            raw: Some(input),
            carry: Vec::new(),
            line: 1,
            consumed: 0,
        }
    }

    /// Bytes consumed so far, for progress.
    pub fn position(&self) -> u64 {
        self.consumed
    }

    /// The records of the next block, in order; `None` at the end.
    pub fn next_block(&mut self) -> Result<Option<Vec<Record>>> {
        Ok(self.next_parts(|records| records)?.map(flatten))
    }

    /// `work` applied to the records of the next block that holds any, piece by piece on
    /// all threads, in order (as [`CsvBlocks::next_parts`]); `None` at the end.
    pub fn next_parts<T: Send>(
        &mut self,
        work: impl Fn(Vec<Record>) -> T + Sync,
    ) -> Result<Option<Vec<T>>> {
        loop {
            if self.carry.len() < BLOCK {
                let want = BLOCK - self.carry.len();
                fill(&mut self.raw, &mut self.carry, want)?;
            }
            if self.carry.is_empty() {
                return Ok(None);
            }
            // A block ends after its last line end; a line longer than a block is read
            // whole, as the sequential reader would.
            let cut = match (&self.raw, memchr::memrchr(b'\n', &self.carry)) {
                (None, _) => self.carry.len(),
                (Some(_), Some(i)) => i + 1,
                (Some(_), None) => {
                    fill(&mut self.raw, &mut self.carry, BLOCK)?;
                    continue;
                }
            };
            let block = take_block(&mut self.carry, cut);
            self.consumed += cut as u64;
            let (parts, next_line) = parse_in_pieces(&block, self.line, |piece, first| {
                let records = parse_jsonl_piece(piece, first);
                (records.len(), work(records))
            });
            self.line = next_line;
            if parts.iter().any(|&(n, _)| n > 0) {
                return Ok(Some(parts.into_iter().map(|(_, part)| part).collect()));
            }
        }
    }
}

/// The records of the JSON Lines in `piece`, whose first line is number `first`.
fn parse_jsonl_piece(piece: &[u8], first: u64) -> Vec<Record> {
    let mut out = Vec::new();
    for (line, bytes) in (first..).zip(piece.split(|&b| b == b'\n')) {
        match std::str::from_utf8(bytes) {
            Err(_) => out.push(Record {
                id: smol_str::format_smolstr!("line-{line}"),
                cones: Err(format!("line {line}: not valid UTF-8")),
            }),
            Ok(text) if !text.trim().is_empty() => out.push(json_record(text.trim(), line)),
            Ok(_) => {}
        }
    }
    out
}

/// The records of a piece of CSV without quotes that starts at line `first`.
///
/// Without a quote the `csv` crate's grammar is small enough to split by hand, as it
/// would (the block and the sequential readers are held to the same output by a test
/// and a fuzz target): a record ends at `\n`, `\r\n` or a lone `\r`, empty records are
/// skipped, and fields are the bytes between commas. Line numbers count the `\n` before
/// a record's first byte.
fn parse_piece(
    piece: &[u8],
    first: u64,
    layout: &CsvLayout,
    header: &csv::StringRecord,
) -> Vec<Record> {
    let mut out = Vec::new();
    let mut scratch = Scratch::default();
    let mut fields: Vec<&[u8]> = Vec::with_capacity(layout.width);
    let (mut at, mut line) = (0usize, first);
    while at < piece.len() {
        let end = memchr::memchr2(b'\n', b'\r', &piece[at..]).map_or(piece.len(), |i| at + i);
        if end > at {
            let text = &piece[at..end];
            fields.clear();
            let mut from = 0;
            for comma in memchr::memchr_iter(b',', text) {
                fields.push(&text[from..comma]);
                from = comma + 1;
            }
            fields.push(&text[from..]);
            out.push(layout.record(&fields, header, line, &mut scratch));
        }
        at = end + 1;
        if piece.get(end) == Some(&b'\r') && piece.get(at) == Some(&b'\n') {
            at += 1;
        }
        if at > end + 1 || piece.get(end) == Some(&b'\n') {
            line += 1;
        }
    }
    out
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
    let fallback_id = || smol_str::format_smolstr!("line-{line}");
    let value = match value {
        Ok(v) => v,
        Err(e) => {
            return Record {
                id: fallback_id(),
                cones: Err(format!("line {line}: not valid JSON: {e}")),
            }
        }
    };
    let id = match value.get("id") {
        Some(serde_json::Value::String(s)) => Id::new(s),
        Some(serde_json::Value::Number(n)) => smol_str::format_smolstr!("{n}"),
        _ => fallback_id(),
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

/// The contacts of validated cones, without their friction (for `min_friction`).
pub fn contacts_of(cones: &[FrictionCone]) -> Vec<Contact> {
    cones.iter().map(|k| *k.contact()).collect()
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
