//! Scratch (not committed).
use forceclosure::spatial::quality::*;
fn main() {
    let n: usize = std::env::args().nth(1).map_or(20, |s| s.parse().unwrap());
    let d: usize = std::env::args().nth(2).map_or(4, |s| s.parse().unwrap());
    let k: usize = std::env::args().nth(3).map_or(8, |s| s.parse().unwrap());
    let grasps = forceclosure::sampling::random_spatial_grasps(n, d, k, 1);
    let frame = SpatialQualityFrame::default();
    let t = std::time::Instant::now();
    let linf: Vec<f64> = grasps.iter().map(|g| epsilon_linf(g, &frame)).collect();
    println!(
        "epsilon_linf {:.1} us a grasp",
        t.elapsed().as_secs_f64() * 1e6 / n as f64
    );
    let l1: Vec<f64> = grasps.iter().map(|g| epsilon_l1(g, &frame)).collect();
    let mut worst = 0.0f64;
    for (i, g) in grasps.iter().enumerate() {
        assert!(
            linf[i] >= l1[i] * (1.0 - 1e-12),
            "grasp {i}: linf {} l1 {}",
            linf[i],
            l1[i]
        );
        if std::env::args().nth(4).is_none() {
            continue;
        }
        // brute: explicit Minkowski sum points -> reference brute force / library hull
        let (w, s) = quality_wrenches(g, &frame);
        let per = w.len() / g.len();
        let mut sums: Vec<[f64; 6]> = vec![[0.0; 6]];
        for c in 0..g.len() {
            let mut next = Vec::new();
            for p in &sums {
                next.push(*p);
                for j in 0..per {
                    let q = w[c * per + j];
                    next.push(std::array::from_fn(|t| p[t] + q[t]));
                }
            }
            sums = next;
        }
        let e = forceclosure_reference::spatial_quality::epsilon_l1(&sums) * 2f64.powi(-s);
        let rel = (e - linf[i]).abs() / e.max(1e-300);
        worst = worst.max(if e == linf[i] { 0.0 } else { rel });
        println!("grasp {i}: ours {:e} brute {:e} rel {rel:e}", linf[i], e);
    }
    println!(
        "worst {worst:e}; positive {}",
        linf.iter().filter(|&&x| x > 0.0).count()
    );
}
