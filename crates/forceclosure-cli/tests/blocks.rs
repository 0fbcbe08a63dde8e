//! The parallel block reader gives exactly what one sequential pass gives: same ids, same
//! verdicts, same messages with the same line numbers, across blocks, pieces, blank and
//! CRLF lines, bad rows, and a switch to sequential reading when a quote appears.

use forceclosure_cli::input::{CsvBlocks, Format, Record, RecordBlocks, Records};
use rand::{Rng, SeedableRng};

const HEADER: &str = "id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y\n";

fn file(rows: usize, quote_at: Option<usize>, seed: u64) -> Vec<u8> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut s = String::from(HEADER);
    for i in 0..rows {
        let v: Vec<String> = (0..13)
            .map(|_| format!("{}", rng.random_range(-3.0..3.0f64)))
            .collect();
        let mut line = format!("r{i},{}", v.join(","));
        let mut end = '\n';
        match rng.random_range(0..40) {
            0 => line = format!("r{i},0.5,1,2"),        // too few fields
            1 => line = line.replacen(',', ",abc,", 1), // too many fields
            2 => line = format!("r{i},nan{}", &line[line.find(',').unwrap_or(0)..]),
            3 => s.push('\n'),    // a blank line
            4 => line.push('\r'), // CRLF
            5 => end = '\r',      // a lone CR ends the record, not the line
            6 => line.push_str("\r\r"),
            7 => line = "   ".into(),                // one field of spaces
            8 => line.push(','),                     // a trailing comma
            9 => line = line.replacen(',', ",,", 2), // an empty field
            10 => line = format!(" {line} "),        // spaces around the first and last fields
            _ => {}
        }
        if Some(i) == quote_at {
            line = format!("\"r{i}\nwith a line break\",{}", v.join(","));
        }
        s.push_str(&line);
        s.push(end);
    }
    s.into_bytes()
}

fn key(r: &Record) -> (String, Result<String, String>) {
    (
        r.id.to_string(),
        r.cones
            .as_ref()
            .map(|c| format!("{c:?}"))
            .map_err(Clone::clone),
    )
}

fn compare(data: &[u8]) -> usize {
    let mut seq = Records::new(data, Format::Csv).unwrap();
    let mut expected = Vec::new();
    while let Some(r) = seq.next_record().unwrap() {
        expected.push(key(&r));
    }
    let mut blocks = CsvBlocks::new(data).unwrap();
    let mut got = Vec::new();
    while let Some(b) = blocks.next_block().unwrap() {
        got.extend(b.iter().map(key));
    }
    assert_eq!(got.len(), expected.len());
    for (g, e) in got.iter().zip(&expected) {
        assert_eq!(g, e);
    }
    got.len()
}

#[test]
fn many_blocks_and_pieces_match_one_pass() {
    let data = file(60_000, None, 1);
    assert!(data.len() > 4 << 20, "spans several 2 MiB blocks");
    assert!(compare(&data) >= 60_000 - 1);
}

/// Columns in another order, with text columns among them and a friction coefficient per
/// contact, and numbers in every spelling a file may hold: the one-pass reading of plain
/// lines gives exactly what the fields split and read one at a time give.
#[test]
fn any_column_order_and_any_spelling_match_one_pass() {
    let header =
        "class,mu2,p2x,p2y,n2x,n2y,id,p1x,p1y,n1x,n1y,mu1,note,p3x,p3y,n3x,n3y,mu3,expected\n";
    let spellings = [
        "1e-3", "+2", " 3", "4 ", "-0", "inf", "-inf", "nan", "007", ".5", "5.", "1E5", "0x1",
        "1,5", "", "1e400", "1e-400", "4.9e-324", "\u{a0}1", "1_0", "--1", "+", "e3",
    ];
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    for round in 0..4 {
        let mut s = String::from(header);
        for i in 0..20_000 {
            let mut cells: Vec<String> = header
                .trim_end()
                .split(',')
                .map(|name| match name {
                    "id" => format!("g{i}"),
                    "class" => "random".into(),
                    "note" => String::new(),
                    "expected" => "true".into(),
                    _ if rng.random_range(0..200) == 0 => {
                        spellings[rng.random_range(0..spellings.len())].into()
                    }
                    n if n.starts_with("mu") => format!("{}", rng.random_range(0.0..1.5f64)),
                    _ => format!("{}", rng.random_range(-3.0..3.0f64)),
                })
                .collect();
            if round == 1 && i % 97 == 0 {
                cells.pop(); // a field short
            }
            if round == 2 && i % 89 == 0 {
                cells.push("extra".into());
            }
            s.push_str(&cells.join(","));
            s.push(if round == 3 && i % 5 == 0 { '\r' } else { '\n' });
        }
        assert!(compare(s.as_bytes()) >= 20_000);
    }
}

#[test]
fn a_quote_late_in_the_file_switches_to_one_pass() {
    let data = file(40_000, Some(30_000), 2);
    assert!(compare(&data) >= 40_000 - 1);
}

#[test]
fn a_quote_in_the_first_block_and_a_missing_final_newline() {
    let mut data = file(500, Some(7), 3);
    data.pop();
    compare(&data);
}

/// Found by the `readers` fuzz target: a lone `\r` inside the header line ends the header
/// record for the csv crate; the block reader used to parse the whole first line as the
/// header and lost the record after the `\r`.
#[test]
fn regression_lone_carriage_return_in_the_header() {
    let data = b"id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y\r\0,p3x,p3y,n3x,n3y,note\na,0.3,10,2,0,1,11,4,-1,-1\n";
    assert_eq!(compare(data), 2);
}

/// Found by the `readers` fuzz target: the csv crate skips blank lines before the header;
/// the block reader took the blank first line as the header and rejected the file.
#[test]
fn regression_blank_lines_before_the_header() {
    let data = b"\n\r\nid,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y\na,0.3,10,2,0,1,11,4,-1,-1,9,4,1,-1\n";
    assert_eq!(compare(data), 1);
}

/// JSON Lines with every kind of line the sequential reader meets: grasps, blank and
/// CR-ended lines, bad JSON, non-UTF-8 bytes, missing fields, and a line longer than a
/// block.
#[test]
fn regression_a_byte_order_mark_where_the_one_pass_takes_over() {
    // Found by the readers fuzz target: a quote in the block sends the rest to one csv
    // pass, which used to drop the BOM opening its first line (the sequential reader keeps
    // it in the id), and the lines after it must keep their numbers.
    let data = "id,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y\n\
                \u{feff}bom,0.3,10,2,0,1,11,4,-1,-1,9,4,1,-1\n\
                \"quoted\",0.3,10,2,0,1,11,4,-1,-1,9,4,1,-1\n\
                short,1,2\n";
    assert_eq!(compare(data.as_bytes()), 3);
    let mut blocks = CsvBlocks::new(data.as_bytes()).unwrap();
    let rows = blocks.next_block().unwrap().unwrap();
    assert_eq!(rows[0].id, "\u{feff}bom");
    assert!(
        rows[2].cones.as_ref().unwrap_err().starts_with("line 4:"),
        "{:?}",
        rows[2].cones
    );
}

fn jsonl_file(rows: usize, seed: u64) -> Vec<u8> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::new();
    for i in 0..rows {
        let v: Vec<f64> = (0..12).map(|_| rng.random_range(-3.0..3.0f64)).collect();
        let contacts: Vec<String> = (0..3)
            .map(|c| {
                format!(
                    r#"{{"p": [{}, {}], "n": [{}, {}]}}"#,
                    v[4 * c],
                    v[4 * c + 1],
                    v[4 * c + 2],
                    v[4 * c + 3]
                )
            })
            .collect();
        let mut line = format!(
            r#"{{"id": "j{i}", "mu": 0.4, "contacts": [{}]}}"#,
            contacts.join(", ")
        )
        .into_bytes();
        match rng.random_range(0..60) {
            0 => line.clear(),                         // blank
            1 => line.push(b'\r'),                     // CRLF
            2 => line = b"{not json".to_vec(),         // bad JSON
            3 => line.extend_from_slice(b" \xff\xfe"), // not UTF-8
            4 => line = format!(r#"{{"id": "j{i}", "contacts": []}}"#).into_bytes(),
            5 => line = b"   \t ".to_vec(), // spaces only
            _ => {}
        }
        if i == rows / 2 {
            // Longer than a block: read whole, as the sequential reader does.
            line = format!(
                r#"{{"id": "long", "pad": "{}", "mu": 1}}"#,
                "x".repeat(5 << 20)
            )
            .into_bytes();
        }
        out.extend_from_slice(&line);
        out.push(b'\n');
    }
    out
}

#[test]
fn jsonl_blocks_match_one_pass() {
    use forceclosure_cli::input::JsonlBlocks;
    for (rows, seed, trailing_newline) in [(30_000, 1, true), (2_000, 2, false), (0, 3, true)] {
        let mut data = jsonl_file(rows, seed);
        if !trailing_newline {
            data.pop();
        }
        let mut seq = Records::new(&data[..], Format::Jsonl).unwrap();
        let mut expected = Vec::new();
        while let Some(r) = seq.next_record().unwrap() {
            expected.push(key(&r));
        }
        let mut blocks = JsonlBlocks::new(&data[..]);
        let mut got = Vec::new();
        let mut count = 0;
        while let Some(b) = blocks.next_block().unwrap() {
            got.extend(b.iter().map(key));
            count += 1;
        }
        assert_eq!(got, expected, "{rows} rows");
        assert!(rows < 20_000 || count >= 3, "{count} blocks");
        assert!(expected.iter().any(|(_, r)| r.is_err()) || rows == 0);
    }
}

/// Reads `data`, then fails.
struct FailsAfter<'a>(&'a [u8]);

impl std::io::Read for FailsAfter<'_> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        if self.0.is_empty() {
            return Err(std::io::Error::other("the disk went away"));
        }
        let n = buf.len().min(self.0.len());
        buf[..n].copy_from_slice(&self.0[..n]);
        self.0 = &self.0[n..];
        Ok(n)
    }
}

#[test]
fn a_read_error_comes_after_the_rows_read_before_it() {
    // More than one 4 MiB block, so that the error meets the read of the second block.
    let data = file(30_000, None, 11);
    assert!(data.len() > 5 << 20, "{}", data.len());
    let mut seq = Records::new(data.as_slice(), Format::Csv).unwrap();
    let mut all = Vec::new();
    while let Some(r) = seq.next_record().unwrap() {
        all.push(key(&r));
    }
    let mut blocks = CsvBlocks::new(FailsAfter(&data)).unwrap();
    let mut got = Vec::new();
    let error = loop {
        match blocks.next_block() {
            Ok(Some(b)) => got.extend(b.iter().map(key)),
            Ok(None) => panic!("the input cannot end without its error"),
            Err(e) => break e,
        }
    };
    assert!(
        format!("{error:#}").contains("the disk went away"),
        "{error:#}"
    );
    // Every row of the first block came out, in order, before the error.
    assert!(got.len() > 10_000, "{}", got.len());
    assert_eq!(got, all[..got.len()]);
}

/// Byte-order marks before the header (found by the readers fuzz target): the csv crate
/// drops one at the start of what it reads, so a second one stays in the first column's
/// name in one pass, and must in the block reader too; one mark alone is dropped by both.
#[test]
fn byte_order_marks_before_the_header_read_the_same_both_ways() {
    let row = "a,0.3,10,2,0,1,11,4,-1,-1,9,4,1,-1\n";
    let bom = "\u{feff}";
    // One mark: both readers accept the header and agree on the rows.
    assert_eq!(compare(format!("{bom}{HEADER}{row}").as_bytes()), 1);
    // Two marks before "id": the first column is "\u{feff}id", so the ids fall back to
    // line numbers, in both.
    assert_eq!(compare(format!("{bom}{bom}{HEADER}{row}").as_bytes()), 1);
    // Two marks before "mu" (no id column): the header has no mu column, for both.
    let no_id = &HEADER[3..];
    let data = format!("{bom}{bom}{no_id}{}", &row[2..]);
    assert!(Records::new(data.as_bytes(), Format::Csv).is_err());
    assert!(CsvBlocks::new(data.as_bytes()).is_err());
}
