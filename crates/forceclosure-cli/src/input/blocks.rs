//! What the block readers of both formats share: reading whole lines a block at a time,
//! and parsing a block in pieces on all threads, in order.

use super::Record;
use anyhow::{Context, Result};
use rayon::prelude::*;
use std::io::Read;

/// Bytes past which a block without a line end is read sequentially instead.
pub(super) const LONGEST_LINE: usize = 4 * BLOCK;

/// Records returned at a time once reading is sequential.
pub(super) const CHUNK_RECORDS: usize = 1 << 14;

/// Bytes read from the input at a time by [`CsvBlocks`].
pub(super) const BLOCK: usize = 1 << 22;

/// Bytes a task parses, decides and formats at a time: about 2,000 rows, enough to amortise
/// a task (128 KiB pieces measured no different on two threads).
pub(super) const PIECE: usize = 1 << 19;

pub(super) fn fill<R: Read>(raw: &mut Option<R>, buf: &mut Vec<u8>, want: usize) -> Result<()> {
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

/// Records per task once records come one at a time (sequential CSV): enough to amortise
/// a task, few enough to spread a chunk over threads.
pub(super) const ROWS_PER_TASK: usize = 1024;

/// `work` on runs of [`ROWS_PER_TASK`] records, on all threads, in order.
pub(super) fn in_tasks<T: Send>(
    records: Vec<Record>,
    work: &(impl Fn(Vec<Record>) -> T + Sync),
) -> Vec<T> {
    records
        .into_par_iter()
        .chunks(ROWS_PER_TASK)
        .map(work)
        .collect()
}

/// The records of consecutive parts, in order.
pub(super) fn flatten(parts: Vec<Vec<Record>>) -> Vec<Record> {
    parts.into_iter().flatten().collect()
}

/// The first `cut` bytes of `carry`, leaving the rest (the unfinished line after the cut) in
/// `carry`: the block itself is not copied (collecting a drain copied it byte by byte).
pub(super) fn take_block(carry: &mut Vec<u8>, cut: usize) -> Vec<u8> {
    let rest = carry.split_off(cut);
    std::mem::replace(carry, rest)
}

/// The records of a block of whole lines starting at line `first_line`, parsed on all
/// threads in pieces of about [`PIECE`] bytes cut after a `\n`; and the number of the line
/// after the block.
pub(super) fn parse_in_pieces<T: Send>(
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

/// A reader of records in blocks, parsed on all threads: [`super::CsvBlocks`] and
/// [`super::JsonlBlocks`].
pub trait RecordBlocks {
    /// Bytes consumed so far, for progress.
    fn position(&self) -> u64;

    /// `work` applied to the records of the next block part by part, on all threads, in
    /// order; `None` at the end. A part is the records of one piece of the block, so that
    /// a piece is parsed and worked on in one task, while its records are in cache, and no
    /// record moves between threads.
    fn next_parts<T: Send>(
        &mut self,
        work: impl Fn(Vec<Record>) -> T + Sync,
    ) -> Result<Option<Vec<T>>>;

    /// The records of the next block, in order; `None` at the end.
    fn next_block(&mut self) -> Result<Option<Vec<Record>>> {
        Ok(self.next_parts(|records| records)?.map(flatten))
    }
}
