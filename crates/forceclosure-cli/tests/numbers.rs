//! `parse_number` takes a fast path (fast-float2 on the bytes) before std's parser; it must
//! give exactly what std gives, bit for bit and error for error, on any text.

use forceclosure_cli::input::{parse_number, parse_number_prefix, NumberError};
use proptest::prelude::*;

/// std alone: UTF-8, Unicode trim, `str::parse`, and a finite spelling that overflows is
/// out of range.
fn by_std(text: &[u8]) -> Result<f64, NumberError> {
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

fn same(text: &[u8]) -> Result<(), TestCaseError> {
    let (fast, slow) = (parse_number(text), by_std(text));
    match (fast, slow) {
        (Ok(a), Ok(b)) => prop_assert!(
            a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()),
            "{:?}: {a:?} vs {b:?}",
            String::from_utf8_lossy(text)
        ),
        (a, b) => prop_assert_eq!(a.is_ok(), b.is_ok(), "{:?}", String::from_utf8_lossy(text)),
    }
    if let (Err(a), Err(b)) = (parse_number(text), by_std(text)) {
        prop_assert_eq!(format!("{a:?}"), format!("{b:?}"));
    }
    Ok(())
}

/// The one-pass reader's prefix: where it answers, it spans a field that `parse_number`
/// reads as the same value, whatever follows it.
fn prefix_agrees(text: &[u8]) -> Result<(), TestCaseError> {
    if let Some((v, n)) = parse_number_prefix(text) {
        prop_assert!(n > 0 && n <= text.len());
        let whole = parse_number(&text[..n]);
        prop_assert_eq!(
            whole.map(f64::to_bits),
            Ok(v.to_bits()),
            "{:?}",
            String::from_utf8_lossy(text)
        );
        prop_assert!(v.is_finite());
    }
    // And a finite number alone in its field, in ASCII without white space, is always
    // found, so the one-pass reader misses nothing common.
    if let Ok(v) = parse_number(text) {
        let plain = text.iter().all(|b| b.is_ascii_graphic());
        if plain && v.is_finite() {
            let mut field = text.to_vec();
            field.push(b',');
            prop_assert_eq!(
                parse_number_prefix(&field).map(|(x, n)| (x.to_bits(), n)),
                Some((v.to_bits(), text.len())),
                "{:?}",
                String::from_utf8_lossy(text)
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    #[test]
    fn number_shaped_text(text in "[ \t]{0,2}[+-]{0,2}[0-9]{0,30}(\\.[0-9]{0,30})?([eE][+-]{0,2}[0-9]{0,5})?[ \t\r]{0,2}") {
        same(text.as_bytes())?;
        prefix_agrees(text.as_bytes())?;
    }

    #[test]
    fn text_near_numbers(text in "[0-9a-zA-Z.+\\-_, \u{a0}\u{2003}]{0,24}") {
        same(text.as_bytes())?;
        prefix_agrees(text.as_bytes())?;
    }

    #[test]
    fn any_bytes(bytes in proptest::collection::vec(any::<u8>(), 0..24)) {
        same(&bytes)?;
        prefix_agrees(&bytes)?;
    }

    #[test]
    fn every_f64_printed_both_ways(bits in any::<u64>()) {
        let x = f64::from_bits(bits);
        for text in [format!("{x:?}"), format!("{x:e}")] {
            same(text.as_bytes())?;
            prefix_agrees(text.as_bytes())?;
        }
    }
}

#[test]
fn spellings_std_accepts_or_rejects() {
    for s in [
        "nan",
        "NaN",
        "inf",
        "-inf",
        "+Infinity",
        "infinity",
        "1e400",
        "-1e309",
        "1e-400",
        "0x10",
        "1_000",
        "1,5",
        "+-1",
        ".",
        "e5",
        "1e",
        " 1 ",
        "\u{a0}1",
        "-0",
        "1E+5",
        "infinit",
        "nan(1)",
        "",
        " ",
        "4.9e-324",
        "2.4703282292062328e-324",
        "1.7976931348623158e308",
        "1.7976931348623159e308",
        "00000000000000000000000001.5",
    ] {
        same(s.as_bytes()).unwrap();
    }
}

mod common;

/// One parser behind every flag: `1e400` is out of range for `--mu` as for `--contact`
/// and a file's field (clap's `f64` read it as infinity, "is infinite (inf)"), and a
/// finger's `EDGE:S` reads the same numbers.
#[test]
fn every_flag_reads_numbers_as_a_file_does() {
    let contacts = ["--contact", "1,0,-1,0", "--contact", "-1,0,1,0"];
    for sub in ["check", "explain"] {
        let (code, _, err) = common::run(sub, &[&["--mu", "1e400"][..], &contacts].concat());
        assert_eq!(code, Some(2), "{err}");
        assert!(
            err.contains("\"1e400\" is out of the range of f64"),
            "{sub}: {err}"
        );
    }
    let (_, _, err) = common::run(
        "check",
        &[
            "--mu",
            "0.3",
            "--contact",
            "1e400,0,-1,0",
            "--contact",
            "-1,0,1,0",
        ],
    );
    assert!(
        err.contains("\"1e400\" is out of the range of f64"),
        "{err}"
    );
    let polygon = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/l-shape.json");
    let (_, _, err) = common::run("plan", &[polygon, "--mu", "0.5,1e400,0.5"]);
    assert!(
        err.contains("--mu: \"1e400\" is out of the range of f64"),
        "{err}"
    );
    let (_, _, err) = common::run(
        "gait",
        &[polygon, "--mu", "1e400", "--from", "0:0.5", "--to", "1:0.5"],
    );
    assert!(
        err.contains("\"1e400\" is out of the range of f64"),
        "{err}"
    );
    // `inf` is a number, and the library names it.
    let (_, _, err) = common::run("check", &[&["--mu", "inf"][..], &contacts].concat());
    assert!(
        err.contains("friction coefficient mu (mu): is infinite (inf)"),
        "{err}"
    );
    // EDGE:S takes the same spellings (`1e-1`, ` 0.5`) and refuses the same text.
    let g = forceclosure_cli::input::parse_grasp("0:1e-1, 2: 0.5").unwrap();
    assert_eq!((g[0].s, g[1].s), (0.1, 0.5));
}
