//! The three-finger test on grasp families like the data set's classes, against the
//! exact reference.
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use forceclosure::{
    is_force_closure, is_force_closure_cones, sampling, Contact, Friction, FrictionCone, Grasp,
};
use forceclosure_reference as reference;
use rand::{Rng, SeedableRng};
use std::hint::black_box;

/// The `random` class moved, scaled or made degenerate: the families the filter finds
/// easy or hard.
fn families() -> Vec<(&'static str, Vec<Grasp>)> {
    let random = sampling::random_grasps(4096, 11);
    let remap = |f: &dyn Fn([f64; 4]) -> [f64; 4], mu: &dyn Fn(f64) -> f64| -> Vec<Grasp> {
        random
            .iter()
            .filter_map(|g| {
                let c = g.cones().map(|k| {
                    let (p, n) = (k.contact().point(), k.contact().normal());
                    f([p.x, p.y, n.x, n.y])
                });
                Grasp::from_values(mu(g.mu()), c).ok()
            })
            .collect()
    };
    let far = remap(&|[x, y, nx, ny]| [x + 40.0, y - 30.0, nx, ny], &|m| m);
    let scaled = remap(&|[x, y, nx, ny]| [x * 1e150, y * 1e150, nx, ny], &|m| m);
    let grid = remap(
        &|[x, y, nx, ny]| [x.round(), y.round(), nx.round() + 1.0, ny.round()],
        &|m| (m * 4.0).round() / 4.0,
    );
    vec![
        ("random", random),
        ("origin_outside_cones", far),
        ("scale_1e150", scaled),
        ("integer_grid", grid),
    ]
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("is_force_closure");
    for (name, set) in families() {
        g.throughput(Throughput::Elements(set.len() as u64));
        g.bench_function(name, |b| {
            b.iter(|| {
                set.iter()
                    .filter(|x| is_force_closure(black_box(x)))
                    .count()
            })
        });
    }
    g.finish();
    let set = &families()[0].1[..512];
    let mut g = c.benchmark_group("salisbury_roth_reference");
    g.throughput(Throughput::Elements(set.len() as u64));
    g.sample_size(10);
    g.bench_function("random", |b| {
        b.iter(|| {
            set.iter()
                .filter(|x| reference::salisbury_roth(black_box(x).cones()))
                .count()
        })
    });
    g.finish();
}

/// `d` contacts at random places on the unit circle, normals pointing inwards with a
/// random tilt, `mu` in `[0.1, 0.6]`: mostly force closure, so the calipers run in full.
fn circle_grasps(d: usize, count: usize) -> Vec<Vec<FrictionCone>> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(d as u64);
    (0..count)
        .map(|_| {
            let mu = rng.random_range(0.1..0.6);
            (0..d)
                .map(|_| {
                    let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                    let tilt: f64 = rng.random_range(-0.5..0.5);
                    let c =
                        Contact::new([a.cos(), a.sin()], [-(a + tilt).cos(), -(a + tilt).sin()]);
                    FrictionCone::new(
                        c.expect("finite, nonzero normal"),
                        Friction::new(mu).expect("mu >= 0"),
                    )
                })
                .collect()
        })
        .collect()
}

/// The d-finger test as `d` grows: `O(d log d)` (hulls and calipers), against the
/// reference's `O(d^3)` pairs for the smaller `d`.
fn fingers(c: &mut Criterion) {
    let mut g = c.benchmark_group("d_fingers");
    for d in [3, 6, 12, 24, 48, 96, 192, 384] {
        let set = circle_grasps(d, 64);
        g.throughput(Throughput::Elements(set.len() as u64));
        g.bench_function(format!("dual_plane/{d}"), |b| {
            b.iter(|| {
                set.iter()
                    .filter(|k| is_force_closure_cones(black_box(k)))
                    .count()
            })
        });
        if d <= 24 {
            g.bench_function(format!("salisbury_roth/{d}"), |b| {
                b.iter(|| {
                    set.iter()
                        .filter(|k| reference::salisbury_roth(black_box(k)))
                        .count()
                })
            });
        }
    }
    g.finish();
}

criterion_group!(benches, bench, fingers);
criterion_main!(benches);
