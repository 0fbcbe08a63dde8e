//! The CSV and JSON Lines readers on arbitrary bytes: no panic, no hang, and every record
//! accounted for as exactly one verdict or error row.
#![no_main]

use forceclosure_cli::check::{self, VerdictWriter};
use forceclosure_cli::input::{CsvBlocks, Format, JsonlBlocks, RecordBlocks, Records};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&selector, body)) = data.split_first() else {
        return;
    };
    let format = if selector & 1 == 0 {
        Format::Csv
    } else {
        Format::Jsonl
    };
    let Ok(mut records) = Records::new(body, format) else {
        // Only a header can be rejected, and only for CSV; the block reader agrees.
        assert_eq!(format, Format::Csv);
        assert!(
            CsvBlocks::new(body).is_err(),
            "the block reader accepts a header the sequential one rejects"
        );
        return;
    };
    // The parallel block readers (what `check` uses) give exactly the sequential reader's
    // records: same ids, same validated grasps or messages, same line numbers.
    let key = |r: &forceclosure_cli::input::Record| {
        (
            r.id.clone(),
            r.cones
                .as_ref()
                .map(|c| format!("{c:?}"))
                .map_err(Clone::clone),
        )
    };
    let mut seq = Records::new(body, format).unwrap();
    let mut expected = Vec::new();
    while let Some(r) = seq.next_record().unwrap() {
        expected.push(key(&r));
    }
    let mut got = Vec::new();
    if format == Format::Csv {
        let mut blocks = CsvBlocks::new(body)
            .expect("the block reader rejects a header the sequential one accepts");
        while let Some(b) = blocks.next_block().unwrap() {
            got.extend(b.iter().map(key));
        }
    } else {
        let mut blocks = JsonlBlocks::new(body);
        while let Some(b) = blocks.next_block().unwrap() {
            got.extend(b.iter().map(key));
        }
    }
    assert_eq!(got, expected);
    let mut out = Vec::new();
    let mut writer = VerdictWriter::new(&mut out, Format::Jsonl).unwrap();
    let mut rows = 0usize;
    while let Some(r) = records.next_record().expect("in-memory reads do not fail") {
        writer.write(&check::evaluate(r)).unwrap();
        rows += 1;
        assert!(
            rows <= body.len() + 1,
            "more rows than bytes: a reader loops"
        );
    }
    writer.finish().unwrap();
    // One output line per record read.
    assert_eq!(out.iter().filter(|&&b| b == b'\n').count(), rows);
    if format == Format::Jsonl {
        // Every line that is not blank is a row (a line that is not UTF-8 is an error row).
        let expected = body
            .split(|&b| b == b'\n')
            .filter(|l| std::str::from_utf8(l).map_or(true, |s| !s.trim().is_empty()))
            .count();
        assert_eq!(rows, expected);
    }
});
