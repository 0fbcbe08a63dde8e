//! Exact transformations that must never change a verdict: 90-degree turns, mirror images,
//! permutations of the contacts, power-of-two scalings of the points or of one normal,
//! dyadic translations where the sums are exact, and moving the reference origin.

mod common;

use forceclosure::sampling::stress;
use forceclosure::{is_force_closure, is_force_closure_about, Grasp, Point};
use rand::{Rng, SeedableRng};

type Raw = (f64, [[f64; 4]; 3]);

fn verdict(r: &Raw) -> Option<bool> {
    Grasp::from_values(r.0, r.1)
        .ok()
        .map(|g| is_force_closure(&g))
}

/// `a + b` if it is exact (the TwoSum error term is zero).
fn exact_sum(a: f64, b: f64) -> Option<f64> {
    let s = a + b;
    let bb = s - a;
    let err = (a - (s - bb)) + (b - bb);
    (s.is_finite() && err == 0.0).then_some(s)
}

/// `v * 2^k` if it is exact (scaling back recovers `v`).
fn exact_scale(v: f64, k: i32) -> Option<f64> {
    let s = v * f64::powi(2.0, k);
    (s.is_finite() && s * f64::powi(2.0, -k) == v).then_some(s)
}

fn samples(seed: u64, n: usize) -> Vec<(&'static str, Raw)> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let (f, (mu, cs)) = stress::any_grasp(&mut rng, 3);
        let r = (mu, [cs[0], cs[1], cs[2]]);
        if verdict(&r).is_some() {
            out.push((f, r));
        }
    }
    out
}

const N: usize = 20_000;

#[test]
fn quarter_turns_do_not_change_the_verdict() {
    for (f, r) in samples(1, N) {
        let turned = (r.0, r.1.map(|[x, y, nx, ny]| [-y, x, -ny, nx]));
        assert_eq!(verdict(&r), verdict(&turned), "{f}: {r:?}");
        let half = (r.0, r.1.map(|[x, y, nx, ny]| [-x, -y, -nx, -ny]));
        assert_eq!(verdict(&r), verdict(&half), "{f}: {r:?}");
    }
}

#[test]
fn mirror_images_do_not_change_the_verdict() {
    for (f, r) in samples(2, N) {
        let m = (r.0, r.1.map(|[x, y, nx, ny]| [x, -y, nx, -ny]));
        assert_eq!(verdict(&r), verdict(&m), "{f}: {r:?}");
        let swap = (r.0, r.1.map(|[x, y, nx, ny]| [y, x, ny, nx]));
        assert_eq!(verdict(&r), verdict(&swap), "{f}: {r:?}");
    }
}

#[test]
fn permuting_contacts_does_not_change_the_verdict() {
    for (f, r) in samples(3, N) {
        let [a, b, c] = r.1;
        for p in [[a, c, b], [b, a, c], [b, c, a], [c, a, b], [c, b, a]] {
            assert_eq!(verdict(&r), verdict(&(r.0, p)), "{f}: {r:?}");
        }
    }
}

#[test]
fn power_of_two_scalings_do_not_change_the_verdict() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
    let mut tried = 0;
    for (f, r) in samples(4, N) {
        let k = rng.random_range(-600..600);
        // All points together.
        let pts: Option<Vec<[f64; 4]>> =
            r.1.iter()
                .map(|&[x, y, nx, ny]| Some([exact_scale(x, k)?, exact_scale(y, k)?, nx, ny]))
                .collect();
        if let Some(p) = pts {
            tried += 1;
            assert_eq!(
                verdict(&r),
                verdict(&(r.0, [p[0], p[1], p[2]])),
                "{f} points*2^{k}: {r:?}"
            );
        }
        // One normal.
        let i = rng.random_range(0..3);
        let mut s = r;
        if let (Some(a), Some(b)) = (exact_scale(r.1[i][2], k), exact_scale(r.1[i][3], k)) {
            s.1[i][2] = a;
            s.1[i][3] = b;
            assert_eq!(verdict(&r), verdict(&s), "{f} normal {i}*2^{k}: {r:?}");
        }
    }
    assert!(tried > N / 2);
}

#[test]
fn exact_dyadic_translations_do_not_change_the_verdict() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let mut tried = 0;
    for (f, r) in samples(5, N) {
        let t = [
            f64::from(rng.random_range(-64..64)) * 0.25,
            f64::from(rng.random_range(-64..64)) * 0.125,
        ];
        let moved: Option<Vec<[f64; 4]>> =
            r.1.iter()
                .map(|&[x, y, nx, ny]| Some([exact_sum(x, t[0])?, exact_sum(y, t[1])?, nx, ny]))
                .collect();
        if let Some(m) = moved {
            tried += 1;
            assert_eq!(
                verdict(&r),
                verdict(&(r.0, [m[0], m[1], m[2]])),
                "{f} +{t:?}: {r:?}"
            );
        }
    }
    assert!(tried > N / 4, "only {tried} exact translations");
}

#[test]
fn moving_the_reference_origin_does_not_change_the_verdict() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
    for (f, r) in samples(6, N / 4) {
        let g = Grasp::from_values(r.0, r.1).unwrap();
        let v = is_force_closure(&g);
        for _ in 0..4 {
            // Grid points hit edge lines often in the degenerate families: those return None.
            let o = Point::new(small(&mut rng), small(&mut rng));
            if let Some(w) = is_force_closure_about(g.cones(), o) {
                assert_eq!(v, w, "{f} about {o:?}: {r:?}");
            }
        }
    }
}

fn small<R: Rng>(rng: &mut R) -> f64 {
    if rng.random_bool(0.5) {
        f64::from(rng.random_range(-8..=8)) * 0.5
    } else {
        rng.random_range(-20.0..20.0)
    }
}
