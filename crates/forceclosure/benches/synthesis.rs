//! The planner: edge tuples per second (exact feasibility, the widest region on the grid
//! of 2^-10, the centre's quality) for 3 and 4 fingers on regular 16-, 64- and 100-gons,
//! on random tuples, one thread; and the greedy region alone beside it.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use forceclosure::sampling::{random_edge_tuples, regular_polygon};
use forceclosure::synthesis::{feasibility, greedy_icr, optimal_icr, plan_tuple};
use forceclosure::{EdgeContact, Friction};
use std::hint::black_box;

fn plan(c: &mut Criterion) {
    let f = Friction::new(0.3).unwrap();
    let mut group = c.benchmark_group("plan_tuple");
    group.sample_size(10);
    for n in [16, 64, 100] {
        let polygon = regular_polygon(n);
        for fingers in [3, 4] {
            let tuples = random_edge_tuples(n, fingers, 200, 5);
            group.throughput(Throughput::Elements(tuples.len() as u64));
            group.bench_function(format!("{n}-gon/{fingers} fingers/widest"), |b| {
                b.iter(|| {
                    for t in &tuples {
                        black_box(plan_tuple(&polygon, t, &[f], 10).unwrap());
                    }
                })
            });
            // The greedy region from the lower corner of the widest: what the widest
            // costs over a plain greedy box.
            let seeded: Vec<(Vec<EdgeContact>, Vec<f64>)> = tuples
                .iter()
                .filter_map(|t| {
                    let e: Vec<EdgeContact> = t
                        .iter()
                        .map(|&i| polygon.edge_contact(i, 0.5, f).unwrap())
                        .collect();
                    let _ = feasibility(&e);
                    optimal_icr(&e, 10).map(|r| (e, r.lower))
                })
                .collect();
            group.throughput(Throughput::Elements(seeded.len() as u64));
            group.bench_function(format!("{n}-gon/{fingers} fingers/greedy"), |b| {
                b.iter(|| {
                    for (e, seed) in &seeded {
                        black_box(greedy_icr(e, seed, 10).unwrap());
                    }
                })
            });
        }
    }
    group.finish();
}

criterion_group!(benches, plan);
criterion_main!(benches);
