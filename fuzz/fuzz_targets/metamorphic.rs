//! Exact transforms never change a verdict: quarter turns, mirror images, power-of-two
//! scalings where exact, and permutations of the contacts.
#![no_main]

use forceclosure::{is_force_closure, Grasp};
use libfuzzer_sys::fuzz_target;

/// Small integers and dyadic fractions most of the time (exact degeneracies), raw bit
/// patterns otherwise.
fn value(data: &[u8], i: &mut usize) -> f64 {
    let take = |i: &mut usize| {
        let b = data.get(*i).copied().unwrap_or(0);
        *i += 1;
        b
    };
    let tag = take(i);
    if tag < 200 {
        f64::from(take(i) as i8) / f64::from(1u8 << (tag % 4))
    } else {
        let mut b = [0u8; 8];
        for byte in &mut b {
            *byte = take(i);
        }
        f64::from_le_bytes(b)
    }
}

fn verdict(mu: f64, c: [[f64; 4]; 3]) -> Option<bool> {
    Grasp::from_values(mu, c).ok().map(|g| is_force_closure(&g))
}

fn scaled(v: f64, k: i32) -> Option<f64> {
    let s = v * f64::powi(2.0, k);
    (s.is_finite() && s * f64::powi(2.0, -k) == v).then_some(s)
}

fuzz_target!(|data: &[u8]| {
    let mut i = 0;
    let mu = value(data, &mut i).abs();
    let mut c = [[0.0; 4]; 3];
    for contact in &mut c {
        for x in contact.iter_mut() {
            *x = value(data, &mut i);
        }
    }
    let Some(v) = verdict(mu, c) else { return };
    let turned = c.map(|[x, y, nx, ny]| [-y, x, -ny, nx]);
    assert_eq!(verdict(mu, turned), Some(v), "quarter turn of {c:?}");
    let mirrored = c.map(|[x, y, nx, ny]| [x, -y, nx, -ny]);
    assert_eq!(verdict(mu, mirrored), Some(v), "mirror of {c:?}");
    assert_eq!(
        verdict(mu, [c[2], c[0], c[1]]),
        Some(v),
        "rotation of {c:?}"
    );
    assert_eq!(verdict(mu, [c[1], c[0], c[2]]), Some(v), "swap of {c:?}");
    let k = i32::from(data.get(i).copied().unwrap_or(3) as i8);
    let points: Option<Vec<[f64; 4]>> = c
        .iter()
        .map(|&[x, y, nx, ny]| Some([scaled(x, k)?, scaled(y, k)?, nx, ny]))
        .collect();
    if let Some(p) = points {
        assert_eq!(
            verdict(mu, [p[0], p[1], p[2]]),
            Some(v),
            "points * 2^{k} of {c:?}"
        );
    }
    if let (Some(a), Some(b)) = (scaled(c[1][2], k), scaled(c[1][3], k)) {
        let mut s = c;
        s[1][2] = a;
        s[1][3] = b;
        assert_eq!(verdict(mu, s), Some(v), "normal 2 * 2^{k} of {c:?}");
    }
});
