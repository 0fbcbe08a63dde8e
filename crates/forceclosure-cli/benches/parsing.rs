//! The command's input layer: numbers, the parallel CSV block reader against the
//! sequential reader, JSON Lines, and `check` end to end into a sink.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use forceclosure_cli::check::{self, Extras};
use forceclosure_cli::input::{
    parse_number, CsvBlocks, Format, JsonlBlocks, RecordBlocks, Records,
};
use std::hint::black_box;

const ROWS: usize = 50_000;

fn csv_text() -> Vec<u8> {
    let mut out = Vec::new();
    forceclosure_cli::sample::sample(ROWS, 3, &mut out).expect("in memory");
    out
}

/// The same grasps as JSON Lines, from the CSV rows.
fn jsonl_text(csv_text: &[u8]) -> Vec<u8> {
    let mut rd = csv::Reader::from_reader(csv_text);
    let mut out = Vec::new();
    for r in rd.records() {
        let r = r.expect("generated rows are valid");
        let num = |i: usize| r[i].parse::<f64>().expect("generated numbers");
        let contacts: Vec<serde_json::Value> = (0..3)
            .map(|c| serde_json::json!({"p": [num(2 + 4 * c), num(3 + 4 * c)], "n": [num(4 + 4 * c), num(5 + 4 * c)]}))
            .collect();
        let line = serde_json::json!({"id": &r[0], "mu": num(1), "contacts": contacts});
        out.extend_from_slice(line.to_string().as_bytes());
        out.push(b'\n');
    }
    out
}

fn bench(c: &mut Criterion) {
    let csv_bytes = csv_text();
    let jsonl_bytes = jsonl_text(&csv_bytes);
    let fields: Vec<&[u8]> = csv_bytes
        .split(|&b| b == b'\n')
        .skip(1)
        .flat_map(|l| l.split(|&b| b == b',').skip(1))
        .filter(|f| !f.is_empty())
        .collect();

    let mut g = c.benchmark_group("parse_number");
    g.throughput(Throughput::Elements(fields.len() as u64));
    g.bench_function("generated_fields", |b| {
        b.iter(|| {
            fields
                .iter()
                .map(|f| parse_number(black_box(f)).unwrap_or(0.0))
                .sum::<f64>()
        })
    });
    g.bench_function("std_from_utf8_parse", |b| {
        b.iter(|| {
            fields
                .iter()
                .map(|f| {
                    std::str::from_utf8(black_box(f))
                        .ok()
                        .and_then(|s| s.trim().parse::<f64>().ok())
                        .unwrap_or(0.0)
                })
                .sum::<f64>()
        })
    });
    g.finish();

    let mut g = c.benchmark_group("read_records");
    g.throughput(Throughput::Elements(ROWS as u64));
    g.sample_size(20);
    g.bench_function("csv_blocks_parallel", |b| {
        b.iter(|| {
            let mut blocks = CsvBlocks::new(black_box(&csv_bytes[..])).expect("header");
            let mut n = 0;
            while let Some(block) = blocks.next_block().expect("in memory") {
                n += block.len();
            }
            n
        })
    });
    g.bench_function("jsonl_blocks_parallel", |b| {
        b.iter(|| {
            let mut blocks = JsonlBlocks::new(black_box(&jsonl_bytes[..]));
            let mut n = 0;
            while let Some(block) = blocks.next_block().expect("in memory") {
                n += block.len();
            }
            n
        })
    });
    for (name, bytes, format) in [
        ("csv_sequential", &csv_bytes, Format::Csv),
        ("jsonl_sequential", &jsonl_bytes, Format::Jsonl),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| {
                let mut rd = Records::new(black_box(&bytes[..]), format).expect("header");
                let mut n = 0;
                while rd.next_record().expect("in memory").is_some() {
                    n += 1;
                }
                n
            })
        });
    }
    g.bench_function("check_end_to_end_csv", |b| {
        b.iter(|| {
            check::run(
                &csv_bytes[..],
                None,
                Format::Csv,
                std::io::sink(),
                Format::Csv,
                Extras::default(),
            )
            .expect("in memory")
            .force_closure
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
