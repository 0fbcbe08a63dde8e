//! [`Records`]: one record at a time from a stream of either format, for callers that
//! want a single grasp (`explain --id`) or a reader without threads.

use super::csv::{counted, csv_error_text, csv_header, CsvLayout, LineCounter, Lines, Scratch};
use super::jsonl::json_record;
use super::{Format, Record};
use anyhow::{Context, Result};
use std::io::{BufRead, Read};

/// A stream of records from a reader.
pub struct Records<R: Read> {
    source: Source<R>,
    scratch: Scratch,
}

enum Source<R: Read> {
    Csv {
        reader: csv::Reader<LineCounter<R>>,
        layout: Box<CsvLayout>,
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
                        layout: Box::new(layout),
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
    pub(super) fn csv_continuation(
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
                layout: Box::new(layout),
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
                        Ok(Some(Record::planar(
                            smol_str::format_smolstr!("line-{line}"),
                            Err(format!("line {line}: {}", csv_error_text(&e))),
                        )))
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
                    return Ok(Some(Record::planar(
                        smol_str::format_smolstr!("line-{line}"),
                        Err(format!("line {line}: not valid UTF-8")),
                    )));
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
