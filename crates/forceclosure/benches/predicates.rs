//! The predicates alone: filter-decided and exact-fallback cases.
use criterion::{criterion_group, criterion_main, Criterion};
use forceclosure::predicates::{moment_sign, wrench_orientation, ConeEdge};
use forceclosure::{Contact, Friction, FrictionCone, Point, Side};
use std::hint::black_box;

fn cone(x: f64, y: f64, nx: f64, ny: f64, mu: f64) -> FrictionCone {
    FrictionCone::new(
        Contact::new([x, y], [nx, ny]).unwrap(),
        Friction::new(mu).unwrap(),
    )
}

fn e(cone: &FrictionCone, side: Side) -> ConeEdge<'_> {
    ConeEdge { cone, side }
}

fn bench(c: &mut Criterion) {
    let general = [
        cone(0.3, -0.9, 0.1, 1.2, 0.4),
        cone(1.1, 0.7, -0.8, -0.5, 0.4),
        cone(-0.9, 0.8, 0.7, -0.6, 0.4),
    ];
    // Exactly concurrent edges on a grid: determinants exactly zero, decided exactly.
    let degenerate = [
        cone(0.0, 0.0, 1.0, 0.0, 0.0),
        cone(2.0, 0.0, 1.0, 0.0, 0.0),
        cone(4.0, 0.0, -1.0, 0.0, 0.0),
    ];
    // Subnormal coordinates: outside the filter's range.
    let tiny = [
        cone(5e-324, 1e-320, 0.0, 1.0, 0.5),
        cone(1e-321, 3e-322, 1.0, 1.0, 0.5),
        cone(-2e-322, 7e-323, -1.0, 0.5, 0.5),
    ];
    let mut g = c.benchmark_group("predicates");
    g.bench_function("moment_sign/filter", |b| {
        b.iter(|| moment_sign(black_box(e(&general[0], Side::Plus)), Point::ORIGIN))
    });
    g.bench_function("wrench_orientation/filter", |b| {
        b.iter(|| {
            wrench_orientation(
                black_box(e(&general[0], Side::Plus)),
                e(&general[1], Side::Minus),
                e(&general[2], Side::Plus),
            )
        })
    });
    g.bench_function("wrench_orientation/exact_zero", |b| {
        b.iter(|| {
            wrench_orientation(
                black_box(e(&degenerate[0], Side::Plus)),
                e(&degenerate[1], Side::Minus),
                e(&degenerate[2], Side::Plus),
            )
        })
    });
    g.bench_function("wrench_orientation/exact_subnormal", |b| {
        b.iter(|| {
            wrench_orientation(
                black_box(e(&tiny[0], Side::Plus)),
                e(&tiny[1], Side::Minus),
                e(&tiny[2], Side::Plus),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
