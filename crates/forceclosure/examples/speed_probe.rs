use forceclosure::{is_force_closure, reference, Grasp};
use rand::{Rng, SeedableRng};
fn main() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let gs: Vec<Grasp> = (0..20000)
        .map(|_| {
            let mut c = [[0.0; 4]; 3];
            for k in &mut c {
                for v in k.iter_mut() {
                    *v = rng.random_range(-1.0..1.0);
                }
            }
            Grasp::from_values(rng.random_range(0.05..2.0), c).unwrap()
        })
        .collect();
    let t = std::time::Instant::now();
    let a: usize = gs.iter().filter(|g| is_force_closure(g)).count();
    let t1 = t.elapsed();
    let t = std::time::Instant::now();
    let b: usize = gs
        .iter()
        .filter(|g| reference::salisbury_roth(g.cones()))
        .count();
    let t2 = t.elapsed();
    println!(
        "{a} {b} fast {:?}/grasp ref {:?}/grasp",
        t1 / 20000,
        t2 / 20000
    );
}
