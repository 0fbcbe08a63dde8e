//! The CSV and JSON Lines readers on arbitrary bytes: no panic, no hang, and every record
//! accounted for as exactly one verdict or error row.
#![no_main]

use forceclosure_cli::check::{self, VerdictWriter};
use forceclosure_cli::input::{Format, Records};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Some((&selector, body)) = data.split_first() else { return };
    let format = if selector & 1 == 0 { Format::Csv } else { Format::Jsonl };
    let Ok(mut records) = Records::new(body, format) else {
        // Only a header can be rejected, and only for CSV.
        assert_eq!(format, Format::Csv);
        return;
    };
    let mut out = Vec::new();
    let mut writer = VerdictWriter::new(&mut out, Format::Jsonl).unwrap();
    let mut rows = 0usize;
    while let Some(r) = records.next_record().expect("in-memory reads do not fail") {
        writer.write(&check::evaluate(r)).unwrap();
        rows += 1;
        assert!(rows <= body.len() + 1, "more rows than bytes: a reader loops");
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
