//! `check`'s CSV rows are byte for byte what the csv crate writes for the same fields,
//! whichever path formats them (rows that need no quoting skip the crate).

use forceclosure_cli::check::{write_csv_record, Verdict, VerdictWriter};
use forceclosure_cli::input::Format;
use proptest::prelude::*;

fn text() -> impl Strategy<Value = String> {
    proptest::collection::vec(
        prop_oneof![
            4 => proptest::char::range('a', 'z'),
            1 => Just(','),
            1 => Just('"'),
            1 => Just('\r'),
            1 => Just('\n'),
            1 => Just(' '),
            1 => Just('é'),
            1 => Just('#'),
        ],
        0..12,
    )
    .prop_map(|c| c.into_iter().collect())
}

fn outcome() -> impl Strategy<Value = (Result<Option<bool>, String>, Option<String>)> {
    prop_oneof![
        Just((Ok(Some(true)), None)),
        Just((Ok(Some(false)), None)),
        text().prop_map(|note| (Ok(None), Some(note))),
        text().prop_map(|m| (Err(m), None)),
    ]
}

proptest! {
    #[test]
    fn csv_rows_are_what_the_csv_crate_writes(
        rows in proptest::collection::vec((text(), outcome()), 0..20),
        header in any::<bool>(),
    ) {
        let mut expected = csv::Writer::from_writer(Vec::new());
        if header {
            expected.write_record(["id", "force_closure", "message"]).unwrap();
        }
        let mut ours = if header {
            VerdictWriter::new(Vec::new(), Format::Csv).unwrap()
        } else {
            VerdictWriter::rows_only(Vec::new(), Format::Csv, Default::default()).unwrap()
        };
        for (id, (outcome, note)) in rows {
            let (fc, msg) = match (&outcome, &note) {
                (Ok(Some(true)), _) => ("true", ""),
                (Ok(Some(false)), _) => ("false", ""),
                (Ok(None), n) => ("undecided", n.as_deref().unwrap_or("")),
                (Err(m), _) => ("error", m.as_str()),
            };
            expected.write_record([id.as_str(), fc, msg]).unwrap();
            ours.write(&Verdict {
                id: id.as_str().into(),
                outcome,
                note,
                min_mu: None,
                quality: None,
            })
            .unwrap();
        }
        let expected = expected.into_inner().unwrap();
        let got = ours.into_inner().unwrap();
        prop_assert_eq!(String::from_utf8_lossy(&got), String::from_utf8_lossy(&expected));
    }

    /// Any record of any width: the short path and the crate give the same bytes.
    #[test]
    fn any_record_is_what_the_csv_crate_writes(
        rows in proptest::collection::vec(proptest::collection::vec(text(), 0..11), 0..12),
    ) {
        let mut expected = csv::WriterBuilder::new().flexible(true).from_writer(Vec::new());
        let mut ours = Vec::new();
        for row in &rows {
            let fields: Vec<&str> = row.iter().map(String::as_str).collect();
            if fields.is_empty() {
                continue; // the crate refuses nothing, but `check` never writes an empty row
            }
            expected.write_record(&fields).unwrap();
            write_csv_record(&mut ours, &fields).unwrap();
        }
        let expected = expected.into_inner().unwrap();
        prop_assert_eq!(String::from_utf8_lossy(&ours), String::from_utf8_lossy(&expected));
    }
}

#[test]
fn empty_and_spaced_fields_are_written_as_the_crate_writes_them() {
    for fields in [
        &["", ""][..],
        &["a", ""],
        &["", "", ""],
        &[" ", "#"],
        &["", "x", "", "", ""],
        &[""],
        &["a"],
    ] {
        let mut expected = csv::Writer::from_writer(Vec::new());
        expected.write_record(fields).unwrap();
        let mut ours = Vec::new();
        write_csv_record(&mut ours, fields).unwrap();
        assert_eq!(ours, expected.into_inner().unwrap(), "{fields:?}");
    }
}
