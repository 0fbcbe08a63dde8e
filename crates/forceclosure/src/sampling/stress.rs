//! Grasp generators that stress the boundary: exact degeneracies on small integer grids
//! with dyadic friction, exactly concurrent edges, one-ulp perturbations of those, huge and
//! tiny scales, cones around the origin, wide cones, and friction so small (down to
//! subnormal) that `n +- mu perp(n)` rounds to `n`. The tests hold the library to its
//! reference on these; they are raw values, since some are invalid on purpose (a normal
//! scaled to zero, say) and the tests check that validation says so.

use super::random_contacts;
use rand::Rng;

/// `mu` then `[x, y, nx, ny]` per contact, not validated.
pub type Raw = (f64, Vec<[f64; 4]>);

/// The families, by name.
pub const FAMILIES: &[&str] = &[
    "general",
    "grid",
    "concurrent",
    "ulp_nudge",
    "scaled",
    "origin_in_cone",
    "wide",
    "tiny_mu",
];

const DYADIC_MU: [f64; 6] = [0.0, 0.25, 0.5, 1.0, 2.0, 0.125];

fn small_int<R: Rng>(rng: &mut R, r: i32) -> f64 {
    f64::from(rng.random_range(-r..=r))
}

fn nonzero_normal<R: Rng>(rng: &mut R, r: i32) -> [f64; 2] {
    loop {
        let n = [small_int(rng, r), small_int(rng, r)];
        if n != [0.0, 0.0] {
            return n;
        }
    }
}

/// One grasp of `fingers` contacts from the family named `family`, one of [`FAMILIES`].
///
/// # Panics
/// On a name that is not in [`FAMILIES`].
///
/// ```
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
/// let (mu, contacts) = forceclosure::sampling::stress::grasp(&mut rng, "grid", 4);
/// assert_eq!(contacts.len(), 4);
/// assert!(mu >= 0.0 && contacts.iter().flatten().all(|v| v.fract() == 0.0));
/// ```
pub fn grasp<R: Rng>(rng: &mut R, family: &str, fingers: usize) -> Raw {
    match family {
        "general" => random_contacts(rng, fingers),
        "grid" => {
            let mu = DYADIC_MU[rng.random_range(0..DYADIC_MU.len())];
            let r = rng.random_range(1..=3);
            let mut cs: Vec<[f64; 4]> = Vec::new();
            for _ in 0..fingers {
                let n = nonzero_normal(rng, 2);
                // Reuse a previous point or normal now and then: coincident contacts,
                // parallel normals, collinear contacts.
                let p = if !cs.is_empty() && rng.random_bool(0.2) {
                    let q = cs[rng.random_range(0..cs.len())];
                    [q[0], q[1]]
                } else {
                    [small_int(rng, r), small_int(rng, r)]
                };
                let n = if !cs.is_empty() && rng.random_bool(0.2) {
                    let q = cs[rng.random_range(0..cs.len())];
                    let k = if rng.random_bool(0.5) { -1.0 } else { 2.0 };
                    [k * q[2], k * q[3]]
                } else {
                    n
                };
                cs.push([p[0], p[1], n[0], n[1]]);
            }
            (mu, cs)
        }
        "concurrent" => {
            // Cone edges (or normals) passing exactly through one grid point P: with
            // n = d - s mu perp(d), the edge n + s mu perp(n) is (1 + mu^2) d.
            let mu = DYADIC_MU[rng.random_range(1..DYADIC_MU.len())];
            let p = [small_int(rng, 2), small_int(rng, 2)];
            let cs = (0..fingers)
                .map(|_| {
                    let c = loop {
                        let c = [small_int(rng, 4), small_int(rng, 4)];
                        if c != p {
                            break c;
                        }
                    };
                    let d = [p[0] - c[0], p[1] - c[1]];
                    let sign = if rng.random_bool(0.5) { 1.0 } else { -1.0 };
                    let d = [sign * d[0], sign * d[1]];
                    let s = match rng.random_range(0..3) {
                        0 => 1.0,
                        1 => -1.0,
                        _ => 0.0,
                    };
                    let perp = [-d[1], d[0]];
                    [c[0], c[1], d[0] - s * mu * perp[0], d[1] - s * mu * perp[1]]
                })
                .collect();
            (mu, cs)
        }
        "ulp_nudge" => {
            let base = if rng.random_bool(0.5) {
                "concurrent"
            } else {
                "grid"
            };
            let (mut mu, mut cs) = grasp(rng, base, fingers);
            for _ in 0..rng.random_range(1..=2) {
                let up = rng.random_bool(0.5);
                let steps = rng.random_range(1..=3);
                let nudge = |mut v: f64| {
                    for _ in 0..steps {
                        v = if up { v.next_up() } else { v.next_down() };
                    }
                    v
                };
                let k = rng.random_range(0..=4 * fingers);
                if k == 4 * fingers {
                    mu = nudge(mu).max(0.0);
                } else {
                    let v = &mut cs[k / 4][k % 4];
                    *v = nudge(*v);
                }
            }
            (mu, cs)
        }
        "scaled" => {
            let base = ["general", "grid", "concurrent"][rng.random_range(0..3)];
            let (mu, mut cs) = grasp(rng, base, fingers);
            let pos_scale = match rng.random_range(0..4) {
                0 => f64::powi(2.0, rng.random_range(-1000..1000)),
                1 => [1e-150, 1e-20, 1e20, 1e150][rng.random_range(0..4)],
                2 => f64::powi(10.0, rng.random_range(-300..300)),
                _ => 1.0,
            };
            let normal_scale = match rng.random_range(0..3) {
                0 => 1.0,
                1 => pos_scale,
                _ => 1.0 / pos_scale,
            };
            let shift = if rng.random_bool(0.3) {
                [rng.random_range(-1e8..1e8), rng.random_range(-1e8..1e8)]
            } else {
                [0.0, 0.0]
            };
            for c in &mut cs {
                c[0] = c[0] * pos_scale + shift[0];
                c[1] = c[1] * pos_scale + shift[1];
                c[2] *= normal_scale;
                c[3] *= normal_scale;
                if c[2] == 0.0 && c[3] == 0.0 {
                    c[2] = f64::MIN_POSITIVE;
                }
            }
            (mu, cs)
        }
        "origin_in_cone" => {
            let mu = rng.random_range(0.1..1.5);
            let cs = (0..fingers)
                .map(|_| {
                    let a: f64 = rng.random_range(0.0..std::f64::consts::TAU);
                    let r = rng.random_range(0.2..3.0);
                    let (x, y) = (r * a.cos(), r * a.sin());
                    // Point the normal roughly at (or away from) the origin.
                    let tilt: f64 = rng.random_range(-0.6..0.6);
                    let dir = if rng.random_bool(0.8) { -1.0 } else { 1.0 };
                    let (c, s) = (tilt.cos(), tilt.sin());
                    let (ux, uy) = (dir * x / r, dir * y / r);
                    [x, y, c * ux - s * uy, s * ux + c * uy]
                })
                .collect();
            (mu, cs)
        }
        "wide" => {
            let (_, cs) = grasp(rng, "general", fingers);
            (rng.random_range(0.577..20.0), cs)
        }
        "tiny_mu" => {
            let base = ["general", "grid", "concurrent", "ulp_nudge"][rng.random_range(0..4)];
            let (mu, cs) = grasp(rng, base, fingers);
            let mu = if mu == 0.0 { 1.0 } else { mu };
            // 2^-k in two exact steps (2^-k alone is out of range below -1022).
            let k = [60, 200, 600, 1000, 1030, 1060, 1070, 1074][rng.random_range(0..8)];
            (
                mu * f64::powi(2.0, -k / 2) * f64::powi(2.0, -(k - k / 2)),
                cs,
            )
        }
        other => panic!("unknown family {other}"),
    }
}

/// A grasp from a family chosen uniformly.
pub fn any_grasp<R: Rng>(rng: &mut R, fingers: usize) -> (&'static str, Raw) {
    let f = FAMILIES[rng.random_range(0..FAMILIES.len())];
    (f, grasp(rng, f, fingers))
}

/// `fingers` contacts on the edges of a random convex polygon (vertices on a small
/// integer grid, in counter-clockwise order), each at a random dyadic point of its edge
/// with the edge's inward normal `perp(b - a)` (exact: a difference of inputs), and `mu`
/// from the dyadic set or random.
///
/// ```
/// use rand::SeedableRng;
/// let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
/// let (_, contacts) = forceclosure::sampling::stress::polygon_grasp(&mut rng, 3);
/// assert!(contacts.iter().all(|c| c[2] != 0.0 || c[3] != 0.0));
/// ```
pub fn polygon_grasp<R: Rng>(rng: &mut R, fingers: usize) -> Raw {
    // Vertices at increasing angles on a circle of radius 8, rounded to the grid: convex
    // once repeated and reflex vertices are dropped by the hull below.
    let n = rng.random_range(3..=8);
    let mut angles: Vec<f64> = (0..n)
        .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
        .collect();
    angles.sort_by(f64::total_cmp);
    let points: Vec<[f64; 2]> = angles
        .iter()
        .map(|a| [(8.0 * a.cos()).round(), (8.0 * a.sin()).round()])
        .collect();
    let hull = convex_hull(&points);
    let hull = if hull.len() >= 3 {
        hull
    } else {
        vec![[0.0, 0.0], [4.0, 0.0], [0.0, 4.0]]
    };
    let mu = if rng.random_bool(0.5) {
        DYADIC_MU[rng.random_range(0..DYADIC_MU.len())]
    } else {
        rng.random_range(0.05..1.5)
    };
    let contacts = (0..fingers)
        .map(|_| {
            let i = rng.random_range(0..hull.len());
            let (a, b) = (hull[i], hull[(i + 1) % hull.len()]);
            let t = [b[0] - a[0], b[1] - a[1]];
            let s = f64::from(rng.random_range(0..=16)) / 16.0;
            [a[0] + s * t[0], a[1] + s * t[1], -t[1], t[0]]
        })
        .collect();
    (mu, contacts)
}

/// The vertices of the convex hull of integer points, counter-clockwise: the library's
/// monotone chain, with turns exact on small integers.
fn convex_hull(points: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut p = points.to_vec();
    p.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    p.dedup();
    let turns_left = |a: usize, b: usize, c: usize| {
        let (o, a, b) = (p[a], p[b], p[c]);
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]) > 0.0
    };
    let sorted: Vec<usize> = (0..p.len()).collect();
    crate::closure::hulls::monotone_chain(&sorted, turns_left)
        .into_iter()
        .map(|i| p[i])
        .collect()
}
