//! The batch API, sequential and on all cores, beside one `is_force_closure` call a grasp
//! (the batch decides two grasps a kernel pass).
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use forceclosure::{batch, sampling};

fn bench(c: &mut Criterion) {
    let grasps = sampling::random_grasps(1 << 16, 5);
    let mut g = c.benchmark_group("batch");
    g.throughput(Throughput::Elements(grasps.len() as u64));
    g.bench_function("one_call_a_grasp", |b| {
        b.iter(|| {
            grasps
                .iter()
                .map(forceclosure::is_force_closure)
                .collect::<Vec<_>>()
        })
    });
    g.bench_function("sequential", |b| {
        b.iter(|| batch::is_force_closure_all(&grasps))
    });
    g.bench_function("parallel", |b| {
        b.iter(|| batch::par_is_force_closure_all(&grasps))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
