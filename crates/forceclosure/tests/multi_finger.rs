//! Any number of fingers: agreement with the exact reference for d = 2..12 (each contact
//! with its own friction coefficient), and Nguyen's two-finger condition.
//! The count is `FORCECLOSURE_MULTI_GRASPS` (default 20,000).

mod common;

use forceclosure::sampling::stress;
use forceclosure::{is_force_closure_cones, Contact, Friction, FrictionCone};
use forceclosure_reference as reference;
use rand::{Rng, SeedableRng};
use rayon::prelude::*;

fn cones(mu: &[f64], cs: &[[f64; 4]]) -> Option<Vec<FrictionCone>> {
    cs.iter()
        .zip(mu)
        .map(|(c, &m)| {
            Some(FrictionCone::new(
                Contact::new([c[0], c[1]], [c[2], c[3]]).ok()?,
                Friction::new(m).ok()?,
            ))
        })
        .collect()
}

#[test]
fn d_fingers_match_the_reference() {
    let n: usize = std::env::var("FORCECLOSURE_MULTI_GRASPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let chunk = 2_000;
    let tallies: Vec<[[usize; 2]; 13]> = (0..n.div_ceil(chunk))
        .into_par_iter()
        .map(|c| {
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0x0df1_6e55 + c as u64);
            let mut t = [[0usize; 2]; 13];
            for _ in 0..chunk.min(n - c * chunk) {
                let d = rng.random_range(2..=12);
                let (family, (mu, cs)) = stress::any_grasp(&mut rng, d);
                // Own friction per contact half of the time.
                let mus: Vec<f64> = (0..d)
                    .map(|_| {
                        if rng.random_bool(0.5) {
                            mu
                        } else {
                            mu * f64::from(rng.random_range(0..=8)) / 4.0
                        }
                    })
                    .collect();
                let Some(k) = cones(&mus, &cs) else { continue };
                let v = is_force_closure_cones(&k);
                assert_eq!(
                    v,
                    reference::salisbury_roth(&k),
                    "{family}, d = {d}: {mus:?} {cs:?}"
                );
                t[d][usize::from(v)] += 1;
            }
            t
        })
        .collect();
    let mut total = [[0usize; 2]; 13];
    for t in tallies {
        for d in 0..13 {
            total[d][0] += t[d][0];
            total[d][1] += t[d][1];
        }
    }
    println!(" d   not fc      fc");
    for (d, [f, t]) in total.iter().enumerate().skip(2) {
        println!("{d:>2} {f:>8} {t:>7}");
        assert!(*f > 0 && *t > 0, "d = {d} produced only one verdict");
    }
}

/// Nguyen (1988): two frictional fingers are force closure iff the line between the
/// contacts lies strictly inside both friction cones, pointing from each contact to the
/// other (a squeeze) or from the other to each (an expanding grasp, as from inside a ring).
/// Checked here in exact integer arithmetic on small grids, independently of the library.
#[test]
fn two_fingers_reduce_to_nguyen() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
    let (mut fc, mut total) = (0, 0);
    for _ in 0..50_000 {
        let int = |rng: &mut rand_chacha::ChaCha8Rng, r: i64| rng.random_range(-r..=r);
        let c1 = [int(&mut rng, 3), int(&mut rng, 3)];
        let c2 = [int(&mut rng, 3), int(&mut rng, 3)];
        let n1 = [int(&mut rng, 3), int(&mut rng, 3)];
        let n2 = [int(&mut rng, 3), int(&mut rng, 3)];
        if n1 == [0, 0] || n2 == [0, 0] {
            continue;
        }
        // mu = k / 4 keeps every quantity an integer after scaling by 4.
        let k = rng.random_range(0..=8i64);
        let mu = k as f64 / 4.0;
        let f = |v: [i64; 2]| [v[0] as f64, v[1] as f64];
        let cone = |c: [i64; 2], n: [i64; 2]| {
            FrictionCone::new(
                Contact::new(f(c), f(n)).unwrap(),
                Friction::new(mu).unwrap(),
            )
        };
        let got = is_force_closure_cones(&[cone(c1, n1), cone(c2, n2)]);
        // Strictly inside the cone at c with normal n (edges 4n +- k perp(n), scaled by 4):
        // v = c_other - c has e- x v > 0 and v x e+ > 0.
        let inside = |n: [i64; 2], v: [i64; 2]| {
            let perp = [-n[1], n[0]];
            let ep = [4 * n[0] + k * perp[0], 4 * n[1] + k * perp[1]];
            let em = [4 * n[0] - k * perp[0], 4 * n[1] - k * perp[1]];
            let cross = |a: [i64; 2], b: [i64; 2]| a[0] * b[1] - a[1] * b[0];
            if k == 0 {
                return false; // a degenerate cone has no interior
            }
            cross(em, v) > 0 && cross(v, ep) > 0
        };
        let v12 = [c2[0] - c1[0], c2[1] - c1[1]];
        let v21 = [-v12[0], -v12[1]];
        let squeeze = inside(n1, v12) && inside(n2, v21);
        let expand = inside(n1, v21) && inside(n2, v12);
        let nguyen = v12 != [0, 0] && (squeeze || expand);
        assert_eq!(
            got, nguyen,
            "c1 {c1:?} n1 {n1:?} c2 {c2:?} n2 {n2:?} mu {mu}"
        );
        total += 1;
        fc += usize::from(got);
    }
    println!("{total} two-finger grasps, {fc} force closure, all as Nguyen says");
    assert!(fc > 100);
}

/// The metamorphic checks of the three-finger test, for 2 to 12 fingers with their own
/// friction: quarter turns, mirror images, random permutations, power-of-two scalings of
/// the points or of one normal, and exact dyadic translations never change a verdict.
#[test]
fn d_finger_verdicts_survive_exact_transforms() {
    use rand::seq::SliceRandom;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(77);
    let scaled = |v: f64, k: i32| {
        let s = v * f64::powi(2.0, k);
        (s.is_finite() && s * f64::powi(2.0, -k) == v).then_some(s)
    };
    let exact_sum = |a: f64, b: f64| {
        let s = a + b;
        let bb = s - a;
        (s.is_finite() && (a - (s - bb)) + (b - bb) == 0.0).then_some(s)
    };
    let mut checked = 0;
    for _ in 0..10_000 {
        let d = rng.random_range(2..=12);
        let (_, (mu, cs)) = stress::any_grasp(&mut rng, d);
        let mus: Vec<f64> = (0..d)
            .map(|_| mu * f64::from(rng.random_range(1..=4)) / 2.0)
            .collect();
        let verdict =
            |cs: &[[f64; 4]], mus: &[f64]| cones(mus, cs).map(|k| is_force_closure_cones(&k));
        let Some(v) = verdict(&cs, &mus) else {
            continue;
        };
        checked += 1;
        let turned: Vec<[f64; 4]> = cs.iter().map(|&[x, y, nx, ny]| [-y, x, -ny, nx]).collect();
        assert_eq!(verdict(&turned, &mus), Some(v), "turn {cs:?} {mus:?}");
        let mirrored: Vec<[f64; 4]> = cs.iter().map(|&[x, y, nx, ny]| [x, -y, nx, -ny]).collect();
        assert_eq!(verdict(&mirrored, &mus), Some(v), "mirror {cs:?} {mus:?}");
        let mut order: Vec<usize> = (0..d).collect();
        order.shuffle(&mut rng);
        let (pc, pm): (Vec<[f64; 4]>, Vec<f64>) = order.iter().map(|&i| (cs[i], mus[i])).unzip();
        assert_eq!(
            verdict(&pc, &pm),
            Some(v),
            "permutation {order:?} of {cs:?}"
        );
        let k = rng.random_range(-300..300);
        let pts: Option<Vec<[f64; 4]>> = cs
            .iter()
            .map(|&[x, y, nx, ny]| Some([scaled(x, k)?, scaled(y, k)?, nx, ny]))
            .collect();
        if let Some(p) = pts {
            assert_eq!(verdict(&p, &mus), Some(v), "points * 2^{k} of {cs:?}");
        }
        let i = rng.random_range(0..d);
        if let (Some(a), Some(b)) = (scaled(cs[i][2], k), scaled(cs[i][3], k)) {
            let mut s = cs.clone();
            s[i][2] = a;
            s[i][3] = b;
            assert_eq!(verdict(&s, &mus), Some(v), "normal {i} * 2^{k} of {cs:?}");
        }
        let t = [
            f64::from(rng.random_range(-16..16)) * 0.5,
            f64::from(rng.random_range(-16..16)) * 0.25,
        ];
        let moved: Option<Vec<[f64; 4]>> = cs
            .iter()
            .map(|&[x, y, nx, ny]| Some([exact_sum(x, t[0])?, exact_sum(y, t[1])?, nx, ny]))
            .collect();
        if let Some(m) = moved {
            assert_eq!(verdict(&m, &mus), Some(v), "translation {t:?} of {cs:?}");
        }
    }
    assert!(checked > 7_500);
}
