//! CSV in the data-set layout: the header's layout, the records it describes, and
//! [`CsvBlocks`], which reads a stream in blocks parsed on all threads.

use super::blocks::{
    fill, in_tasks, parse_in_pieces, take_block, RecordBlocks, BLOCK, CHUNK_RECORDS, LONGEST_LINE,
};
use super::{number_message, parse_number, parse_number_prefix};
use super::{validate, Cones, Format, Id, Record, Records};
use anyhow::{bail, Result};
use forceclosure::spatial::SpatialContact;
use forceclosure::Field;
use std::io::Read;

/// A contact's columns in the order of a record's numbers: `p{i}x, p{i}y, n{i}x, n{i}y`.
/// The names are the library's ([`Field::column`]), so that a message names the column
/// the file has.
pub(crate) const CONTACT_FIELDS: [Field; 4] =
    [Field::PointX, Field::PointY, Field::NormalX, Field::NormalY];

/// A spatial contact's columns: `p{i}x, p{i}y, p{i}z, n{i}x, n{i}y, n{i}z`.
fn spatial_columns(i: usize) -> [String; 6] {
    ["px", "py", "pz", "nx", "ny", "nz"].map(|n| format!("{}{i}{}", &n[..1], &n[1..]))
}

/// The largest number of sides a pyramid may have, as in the JSON Lines reader.
const MOST_SIDES: f64 = 65536.0;

/// Where the numbers of a grasp sit in a CSV record.
///
/// A planar header has `p{i}x, p{i}y, n{i}x, n{i}y` for each contact; a spatial one (it
/// has a `p1z` column) `p{i}x .. p{i}z, n{i}x .. n{i}z`, and may add `sides` (the pyramids'
/// sides, 8 without it) and `torsion` (every contact's soft-finger torsion).
#[derive(Clone, Debug)]
pub(super) struct CsvLayout {
    id: Option<usize>,
    mu: Option<usize>,
    /// Numbers a contact has: 4 planar, 6 spatial.
    per: usize,
    /// Per contact: its `per` columns (the first `per` of six), and an optional own mu.
    contacts: Vec<([usize; 6], Option<usize>)>,
    /// Spatial only: the `sides` and `torsion` columns.
    sides: Option<usize>,
    torsion: Option<usize>,
    width: usize,
    /// Per column, where its number goes in [`Scratch::slots`] (`None`: not a number):
    /// contact `i`'s numbers at `per i ..`, its own mu at `per d + i`, the shared mu at
    /// `(per + 1) d`, then `sides` and `torsion`.
    slots: Vec<Option<usize>>,
}

impl CsvLayout {
    pub(super) fn from_header(header: &csv::StringRecord) -> Result<CsvLayout> {
        // Column names match in any letter case (`P1X` is `p1x`), so a name may appear at
        // most once.
        let find = |name: &str| -> Result<Option<usize>> {
            let mut at = (0..header.len()).filter(|&i| {
                header
                    .get(i)
                    .is_some_and(|h| h.trim().eq_ignore_ascii_case(name))
            });
            let first = at.next();
            if let (Some(a), Some(b)) = (first, at.next()) {
                bail!(
                    "the header has the column {name} twice (fields {} and {}; names match in any letter case)",
                    a + 1,
                    b + 1
                );
            }
            Ok(first)
        };
        let spatial = find("p1z")?.is_some();
        let per = if spatial { 6 } else { 4 };
        let mut contacts = Vec::new();
        for i in 1.. {
            let names: Vec<String> = if spatial {
                spatial_columns(i).to_vec()
            } else {
                CONTACT_FIELDS.map(|f| f.column(Some(i))).to_vec()
            };
            let cols = names.iter().map(|n| find(n)).collect::<Result<Vec<_>>>()?;
            if cols.iter().all(Option::is_none) {
                break;
            }
            if let Some(k) = cols.iter().position(Option::is_none) {
                bail!(
                    "the header has columns for contact {i} but not {}",
                    names[k]
                );
            }
            let mut c = [0usize; 6];
            for (slot, col) in c.iter_mut().zip(&cols) {
                *slot = col.unwrap_or(0);
            }
            contacts.push((c, find(&Field::Mu.column(Some(i)))?));
        }
        if contacts.is_empty() {
            bail!(
                "no recognisable header: expected columns mu,p1x,p1y,n1x,n1y,p2x,... \
                 (or mu,p1x,p1y,p1z,n1x,n1y,n1z,... for spatial grasps; found {:?})",
                header.iter().take(8).collect::<Vec<_>>()
            );
        }
        let (sides, torsion) = (find("sides")?, find("torsion")?);
        if !spatial {
            if let Some(name) = [(sides, "sides"), (torsion, "torsion")]
                .iter()
                .find_map(|&(c, name)| c.map(|_| name))
            {
                bail!(
                    "the header has a {name} column, which only spatial grasps have (their \
                     points have a z column: p1z, ...)"
                );
            }
        }
        let mu = find(&Field::Mu.column(None))?;
        let own: Vec<String> = (1..=contacts.len())
            .filter(|&i| contacts[i - 1].1.is_some())
            .map(|i| Field::Mu.column(Some(i)))
            .collect();
        if mu.is_some() && !own.is_empty() {
            bail!(
                "the header has both a shared mu column and per-contact {} columns: keep \
                 one (mu for all contacts, or mu1 ... mu{} for each)",
                own.join(", "),
                contacts.len()
            );
        }
        if mu.is_none() {
            if let Some(i) = contacts.iter().position(|(_, m)| m.is_none()) {
                bail!("the header has no mu column and no mu{} column", i + 1);
            }
        }
        let d = contacts.len();
        let mut slots = vec![None; header.len()];
        for (i, (cols, own)) in contacts.iter().enumerate() {
            for (k, &c) in cols.iter().take(per).enumerate() {
                slots[c] = Some(per * i + k);
            }
            if let Some(m) = own {
                slots[*m] = Some(per * d + i);
            }
        }
        if let Some(m) = mu {
            slots[m] = Some((per + 1) * d);
        }
        if let Some(c) = sides {
            slots[c] = Some((per + 1) * d + 1);
        }
        if let Some(c) = torsion {
            slots[c] = Some((per + 1) * d + 2);
        }
        Ok(CsvLayout {
            id: find("id")?,
            mu,
            per,
            contacts,
            sides,
            torsion,
            width: header.len(),
            slots,
        })
    }

    /// How many numbers [`Scratch::slots`] holds for this layout.
    #[inline]
    fn slot_count(&self) -> usize {
        (self.per + 1) * self.contacts.len() + 3
    }

    /// A record's id: the id column's bytes, or `line-N` without one.
    #[inline]
    fn id_of(&self, bytes: Option<&[u8]>, line: u64) -> Id {
        bytes
            .map(|b| Id::new(String::from_utf8_lossy(b)))
            .unwrap_or_else(|| smol_str::format_smolstr!("line-{line}"))
    }

    /// The cones of the numbers in `scratch.slots` (by [`CsvLayout::slots`]): each
    /// contact's own mu, or the shared one for all when some contact has none. Inlined into
    /// both readers: called, the cones it returns were copied once more on the way into
    /// the record (about 80 instructions a row, measured).
    #[inline(always)]
    fn validated(&self, scratch: &mut Scratch, line: u64) -> Result<Cones, String> {
        let d = self.contacts.len();
        debug_assert_eq!(self.per, 4);
        let Scratch {
            contacts,
            mus,
            slots,
        } = scratch;
        contacts.clear();
        mus.clear();
        for (i, (_, own)) in self.contacts.iter().enumerate() {
            contacts.push([
                slots[4 * i],
                slots[4 * i + 1],
                slots[4 * i + 2],
                slots[4 * i + 3],
            ]);
            if own.is_some() {
                mus.push(slots[4 * d + i]);
            }
        }
        if mus.len() != contacts.len() {
            mus.clear();
            mus.push(slots[5 * d]);
        }
        validate(contacts, mus).map_err(|e| format!("line {line}: {e}"))
    }

    /// The record of the numbers in `scratch.slots`: planar cones, or spatial contacts.
    #[inline(always)]
    fn finish(&self, id: Id, scratch: &mut Scratch, line: u64) -> Record {
        if self.per == 4 {
            let cones = self.validated(scratch, line);
            Record::planar(id, cones)
        } else {
            Record::spatial(id, self.spatial_contacts(&scratch.slots, line))
        }
    }

    /// The spatial contacts of the numbers in `slots`: pyramids of `sides` sides (8
    /// without the column) with each contact's own mu or the shared one, every contact
    /// given the `torsion` column's torsion. Errors name the line, the contact and the
    /// column.
    fn spatial_contacts(&self, slots: &[f64], line: u64) -> Result<Vec<SpatialContact>, String> {
        let d = self.contacts.len();
        let sides = match self.sides {
            None => 8,
            Some(_) => {
                let k = slots[7 * d + 1];
                if !(k.fract() == 0.0 && (0.0..=MOST_SIDES).contains(&k)) {
                    return Err(format!(
                        "line {line}, field sides: expected a whole number of sides (at most {MOST_SIDES}), found {k}"
                    ));
                }
                k as usize
            }
        };
        let torsion = self.torsion.map(|_| slots[7 * d + 2]);
        let mut out = Vec::with_capacity(d);
        for (i, (_, own)) in self.contacts.iter().enumerate() {
            let v = &slots[6 * i..6 * i + 6];
            let mu = if own.is_some() {
                slots[6 * d + i]
            } else {
                slots[7 * d]
            };
            let library = |e: forceclosure::spatial::SpatialInputError| {
                format!("line {line}: {}", e.for_contact(i + 1))
            };
            let contact =
                SpatialContact::with_sides([v[0], v[1], v[2]], [v[3], v[4], v[5]], mu, sides)
                    .map_err(library)?;
            out.push(match torsion {
                Some(g) => contact.with_torsion(g).map_err(library)?,
                None => contact,
            });
        }
        Ok(out)
    }

    /// The record of one line of a file without quotes, read in one pass when every
    /// number in it is plain (no spaces, finite: [`parse_number_prefix`]) and it has the
    /// header's number of fields, the common case: each number is parsed where it starts
    /// and must end at a comma or the line's end, so the line is never split first.
    /// Anything else goes to [`CsvLayout::record`] on the split fields, which decides it
    /// as before: on the lines both read, the same parser on the same bytes gives the same
    /// numbers, and validation is the same call, so the two agree (a test holds them to
    /// it on every line of the fixtures and of generated files).
    fn plain_record<'a>(
        &self,
        text: &'a [u8],
        fields: &mut Vec<&'a [u8]>,
        header: &csv::StringRecord,
        line: u64,
        scratch: &mut Scratch,
    ) -> Record {
        if let Some(record) = self.one_pass(text, line, scratch) {
            return record;
        }
        fields.clear();
        let mut from = 0;
        for comma in memchr::memchr_iter(b',', text) {
            fields.push(&text[from..comma]);
            from = comma + 1;
        }
        fields.push(&text[from..]);
        self.record(fields, header, line, scratch)
    }

    /// [`CsvLayout::plain_record`]'s single pass, or `None` when the line needs the
    /// general reader.
    fn one_pass(&self, text: &[u8], line: u64, scratch: &mut Scratch) -> Option<Record> {
        scratch.slots.resize(self.slot_count(), 0.0);
        let mut id: &[u8] = b"";
        let mut at = 0usize;
        for (column, slot) in self.slots.iter().enumerate() {
            if column > 0 {
                if text.get(at) != Some(&b',') {
                    return None;
                }
                at += 1;
            }
            let rest = &text[at..];
            match slot {
                Some(s) => {
                    let (v, n) = parse_number_prefix(rest)?;
                    scratch.slots[*s] = v;
                    at += n;
                }
                None => {
                    let n = rest.iter().position(|&b| b == b',').unwrap_or(rest.len());
                    if Some(column) == self.id {
                        id = &rest[..n];
                    }
                    at += n;
                }
            }
        }
        if at != text.len() {
            return None;
        }
        let id = self.id_of(self.id.map(|_| id), line);
        Some(self.finish(id, scratch, line))
    }

    pub(super) fn record(
        &self,
        rec: &impl Fields,
        names: &csv::StringRecord,
        line: u64,
        scratch: &mut Scratch,
    ) -> Record {
        let id = self.id_of(self.id.and_then(|i| rec.get(i)), line);
        let numbers = (|| {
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
            // The numbers in the order their errors are reported: each contact's point and
            // normal, then its own mu; the shared mu last, when some contact has none;
            // then sides and torsion.
            let (d, per) = (self.contacts.len(), self.per);
            scratch.slots.resize(self.slot_count(), 0.0);
            let mut own = 0;
            for (i, (cols, own_mu)) in self.contacts.iter().enumerate() {
                for (k, &col) in cols.iter().take(per).enumerate() {
                    scratch.slots[per * i + k] = num(col)?;
                }
                if let Some(m) = own_mu {
                    scratch.slots[per * d + i] = num(*m)?;
                    own += 1;
                }
            }
            if own != d {
                scratch.slots[(per + 1) * d] = num(self.mu.unwrap_or(0))?;
            }
            for (k, col) in [self.sides, self.torsion].into_iter().enumerate() {
                if let Some(col) = col {
                    scratch.slots[(per + 1) * d + 1 + k] = num(col)?;
                }
            }
            Ok(())
        })();
        match numbers {
            Ok(()) => self.finish(id, scratch, line),
            Err(e) => Record::planar(id, Err(e)),
        }
    }
}

/// Buffers a record's numbers are gathered in, reused from record to record.
#[derive(Default)]
pub(super) struct Scratch {
    contacts: Vec<[f64; 4]>,
    mus: Vec<f64>,
    /// The numbers of a line read in one pass, by [`CsvLayout::slots`].
    slots: Vec<f64>,
}

/// The fields of one CSV record, however it was split.
pub(super) trait Fields {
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
pub(super) struct Lines {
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
    pub(super) fn line_of(&mut self, offset: u64) -> u64 {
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
pub(super) struct LineCounter<R> {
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

pub(super) fn counted<R: Read>(input: R, first_line: u64) -> (LineCounter<R>, Lines) {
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

/// Reads and checks a CSV header: the layout of the grasp columns.
pub(super) fn csv_header<R: Read>(
    reader: &mut csv::Reader<R>,
) -> Result<(CsvLayout, csv::StringRecord)> {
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
        // The header's line as the sequential reader sees it, byte-order mark included:
        // the csv crate drops one mark at the start of what it reads, so a second one stays
        // in the first field there, and must here too.
        let marked = &carry[..carry.len() - rest.len()];
        let mut reader = csv::ReaderBuilder::new()
            .flexible(true)
            .has_headers(true)
            .from_reader(marked);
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
}

impl<R: Read> RecordBlocks for CsvBlocks<R> {
    fn position(&self) -> u64 {
        match &self.sequential {
            Some(s) => self.consumed + s.position(),
            None => self.consumed,
        }
    }

    fn next_parts<T: Send>(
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
            out.push(layout.plain_record(text, &mut fields, header, line, &mut scratch));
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

pub(super) fn csv_error_text(e: &csv::Error) -> String {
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
