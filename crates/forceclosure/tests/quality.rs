//! The epsilon measures against a brute-force hull: every triple of points whose plane has
//! all points on one side is a facet, and the distance to the nearest facet plane is the
//! measure. For L-infinity the points are all 3^d sums of one of {0, w+, w-} per contact.

mod common;

use forceclosure::quality::{quality, QualityFrame};
use forceclosure::sampling::stress;
use forceclosure::{is_force_closure_cones, Contact, Friction, FrictionCone, Point};
use rand::SeedableRng;

type W = [f64; 3];

fn brute_force_epsilon(points: &[W]) -> f64 {
    let sub = |a: &W, b: &W| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let dot = |a: &W, b: &W| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let mut best = f64::INFINITY;
    let scale = points
        .iter()
        .map(|p| p.iter().map(|x| x.abs()).fold(0.0, f64::max))
        .fold(0.0, f64::max);
    for i in 0..points.len() {
        for j in i + 1..points.len() {
            for k in j + 1..points.len() {
                let (a, b) = (sub(&points[j], &points[i]), sub(&points[k], &points[i]));
                let v = [
                    a[1] * b[2] - a[2] * b[1],
                    a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0],
                ];
                let len = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                if len < 1e-12 * scale * scale {
                    continue;
                }
                let off = dot(&v, &points[i]);
                let tol = 1e-9 * len * scale;
                let above = points.iter().all(|p| dot(&v, p) <= off + tol);
                let below = points.iter().all(|p| dot(&v, p) >= off - tol);
                if above {
                    best = best.min(off / len);
                } else if below {
                    best = best.min(-off / len);
                }
            }
        }
    }
    best
}

fn wrenches(cones: &[FrictionCone]) -> Vec<[W; 2]> {
    let n = cones.len() as f64;
    let r = cones.iter().fold(Point::ORIGIN, |a, k| {
        let c = k.contact().point();
        Point::new(a.x + c.x / n, a.y + c.y / n)
    });
    let l = cones
        .iter()
        .map(|k| (k.contact().point().x - r.x).hypot(k.contact().point().y - r.y))
        .fold(0.0, f64::max);
    cones
        .iter()
        .map(|k| {
            let (c, m, mu) = (k.contact().point(), k.contact().normal(), k.mu());
            let len = m.x.hypot(m.y);
            let (ux, uy) = (m.x / len, m.y / len);
            [1.0, -1.0].map(|s| {
                let (fx, fy) = (ux - s * mu * uy, uy + s * mu * ux);
                [fx, fy, ((c.x - r.x) * fy - (c.y - r.y) * fx) / l]
            })
        })
        .collect()
}

#[test]
fn epsilon_measures_match_a_brute_force_hull() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
    let mut checked = 0;
    while checked < 300 {
        let d = 3 + checked % 2;
        let (mu, cs) = stress::grasp(&mut rng, "general", d);
        let cones: Vec<FrictionCone> = cs
            .iter()
            .map(|c| {
                FrictionCone::new(
                    Contact::new([c[0], c[1]], [c[2], c[3]]).unwrap(),
                    Friction::new(mu).unwrap(),
                )
            })
            .collect();
        if !is_force_closure_cones(&cones) {
            assert_eq!(quality(&cones, QualityFrame::default()).epsilon_l1, 0.0);
            continue;
        }
        let q = quality(&cones, QualityFrame::default());
        let w = wrenches(&cones);
        let points: Vec<W> = w.iter().flatten().copied().collect();
        let l1 = brute_force_epsilon(&points);
        let mut sums = vec![[0.0; 3]];
        for [p, m] in &w {
            sums = sums
                .iter()
                .flat_map(|s| {
                    [
                        *s,
                        [s[0] + p[0], s[1] + p[1], s[2] + p[2]],
                        [s[0] + m[0], s[1] + m[1], s[2] + m[2]],
                    ]
                })
                .collect();
        }
        let linf = brute_force_epsilon(&sums);
        assert!(
            (q.epsilon_l1 - l1).abs() <= 1e-9 * l1.max(1e-300),
            "L1 {} vs {l1}",
            q.epsilon_l1
        );
        assert!(
            (q.epsilon_linf - linf).abs() <= 1e-9 * linf.max(1e-300),
            "Linf {} vs {linf}",
            q.epsilon_linf
        );
        assert!(q.epsilon_l1 > 0.0 && q.epsilon_linf >= q.epsilon_l1 * (1.0 - 1e-12));
        checked += 1;
    }
}

#[test]
fn a_given_frame_changes_the_torque_scale_only() {
    let cones: Vec<FrictionCone> = [
        [10.0, 2.0, 0.0, 1.0],
        [11.0, 4.0, -1.0, -1.0],
        [9.0, 4.0, 1.0, -1.0],
    ]
    .iter()
    .map(|c| {
        FrictionCone::new(
            Contact::new([c[0], c[1]], [c[2], c[3]]).unwrap(),
            Friction::new(0.3).unwrap(),
        )
    })
    .collect();
    let default = quality(&cones, QualityFrame::default());
    let centroid = Point::new(10.0, 10.0 / 3.0);
    let same = quality(
        &cones,
        QualityFrame {
            reference: Some(centroid),
            length: None,
        },
    );
    assert!((default.epsilon_l1 - same.epsilon_l1).abs() < 1e-12);
    // A longer L scales the torque axis by s < 1: the hull flattens, so the measure drops,
    // but the image of the inscribed ball still holds a ball s times as large.
    let default_length = 4.0 / 3.0; // from the centroid (10, 10/3) to the farthest contact (10, 2)
    let long = quality(
        &cones,
        QualityFrame {
            reference: None,
            length: Some(1e6),
        },
    );
    let s = default_length / 1e6;
    assert!(long.epsilon_l1 < default.epsilon_l1);
    assert!(long.epsilon_l1 >= s * default.epsilon_l1 * (1.0 - 1e-9));
}
