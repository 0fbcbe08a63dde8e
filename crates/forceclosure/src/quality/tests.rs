//! The measures against known solids and against the brute-force oracle.

use super::linf::{epsilon_by_enumeration, epsilon_by_sweep, support_of_sum};
use super::*;
use rand::{Rng, SeedableRng};

/// The hull volume by the new hull and by the brute-force oracle, held to each other.
fn volume_both_ways(points: &[W]) -> f64 {
    let (fast, slow) = (l1_measures(points, false).1, brute::hull_volume(points));
    assert!(
        (fast - slow).abs() <= 1e-12 * slow.abs().max(1e-300),
        "hull {fast} against brute force {slow}"
    );
    fast
}

fn cube() -> Vec<W> {
    (0..8)
        .map(|b| [(b & 1) as f64, ((b >> 1) & 1) as f64, ((b >> 2) & 1) as f64])
        .collect()
}

#[test]
fn volumes_of_known_solids() {
    assert_eq!(volume_both_ways(&cube()), 1.0);
    let tetra = [
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
    ];
    assert!((volume_both_ways(&tetra) - 1.0 / 6.0).abs() < 1e-15);
    let octa: Vec<W> = (0..3)
        .flat_map(|k| {
            [1.0, -1.0].map(|s| {
                let mut p = [0.0; 3];
                p[k] = s;
                p
            })
        })
        .collect();
    assert!((volume_both_ways(&octa) - 4.0 / 3.0).abs() < 1e-15);
    // Flat sets span no volume.
    let square: Vec<W> = cube().into_iter().filter(|p| p[2] == 0.0).collect();
    assert_eq!(volume_both_ways(&square), 0.0);
    assert_eq!(volume_both_ways(&tetra[..3]), 0.0);
}

#[test]
fn repeated_coplanar_and_interior_points_change_nothing() {
    let mut pts = cube();
    // Repeats, points in the middle of faces and edges, and interior points: every
    // face then holds many coplanar points, each face must still count once.
    pts.extend(cube());
    pts.extend([
        [0.5, 0.5, 0.0],
        [0.5, 0.0, 0.5],
        [1.0, 0.5, 0.5],
        [0.5, 0.5, 0.5],
    ]);
    pts.extend([[0.25, 0.0, 0.0], [1.0, 1.0, 0.75], [0.3, 0.6, 0.2]]);
    assert!(
        (volume_both_ways(&pts) - 1.0).abs() < 1e-15,
        "{}",
        volume_both_ways(&pts)
    );
}

#[test]
fn random_hulls_ignore_convex_combinations_and_order() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    for _ in 0..200 {
        let n = rng.random_range(4..12);
        let mut pts: Vec<W> = (0..n)
            .map(|_| [0, 1, 2].map(|_| rng.random_range(-1.0..1.0)))
            .collect();
        let v = volume_both_ways(&pts);
        assert!(v > 0.0);
        // Midpoints lie inside; a permutation is the same set.
        let extra: Vec<W> = (0..5)
            .map(|_| {
                let (a, b) = (rng.random_range(0..n), rng.random_range(0..n));
                [0, 1, 2].map(|k| (pts[a][k] + pts[b][k]) / 2.0)
            })
            .collect();
        pts.extend(extra);
        pts.reverse();
        let w = volume_both_ways(&pts);
        assert!((v - w).abs() <= 1e-12 * v, "{v} vs {w}");
        // Halving every coordinate divides the volume by 8, exactly in the facets.
        let half: Vec<W> = pts.iter().map(|p| p.map(|x| x / 2.0)).collect();
        assert!((volume_both_ways(&half) * 8.0 - w).abs() <= 1e-12 * w);
    }
}

/// Random grasps of 2 to 9 contacts from the stress families: all three measures equal
/// the brute-force oracle's within 1e-12 relative (the same formulas on the same
/// candidate directions and facets, so only rounding may differ). Several seeds: with one
/// seed of 1,500 grasps this passed while three bugs of degenerate grasps (several
/// contacts at one point) hid behind it, found when the rounding of `hypot` changed: the
/// sweep read a summand's maximiser in an arc an ulp wide, the L1 epsilon trusted a
/// sliver triangle's rounded normal, and the oracle's volume flattened facets.
#[test]
fn the_fast_measures_equal_the_brute_force_ones_on_small_grasps() {
    for seed in [17, 18, 19, 23] {
        the_fast_measures_agree_on(seed);
    }
}

fn the_fast_measures_agree_on(seed: u64) {
    use crate::sampling::stress;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut closure, mut compared) = (0, 0);
    for round in 0..3000 {
        let d = 2 + round % 8;
        let (_, (mu, cs)) = stress::any_grasp(&mut rng, d);
        let Ok(cones) = crate::contact::cones_from_values::<Vec<_>>(&cs, &[mu]) else {
            continue;
        };
        let (w, _) = unit_wrenches(&cones, QualityFrame::default());
        let points: Vec<W> = w.iter().flat_map(|pair| pair.iter().copied()).collect();
        if !points.iter().flatten().all(|x| x.is_finite()) {
            continue;
        }
        let fc = is_force_closure_cones(&cones);
        let (l1, volume) = l1_measures(&points, fc);
        // Within 1e-12 relative, or within the rounding of a facet plane's offset (the
        // points have components below 2 here): a grasp barely force closure has an
        // epsilon of order 1e-17 that is rounding noise in either method.
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * a.abs().max(b.abs()) + 1e-14;
        let volume_slow = brute::hull_volume(&points);
        assert!(
            close(volume, volume_slow),
            "volume {volume} against {volume_slow}: {cones:?}"
        );
        if fc {
            closure += 1;
            let (l1_slow, linf, linf_slow) = (
                brute::epsilon_of_points(&points),
                epsilon_by_sweep(&w),
                epsilon_by_enumeration(&w),
            );
            assert!(close(l1, l1_slow), "L1 {l1} against {l1_slow}: {cones:?}");
            assert!(
                close(linf, linf_slow),
                "Linf {linf} against {linf_slow}: {cones:?}"
            );
        }
        compared += 1;
    }
    assert!(
        compared > 2400 && closure > 600,
        "seed {seed}: {compared} {closure}"
    );
}

/// Contacts near `f64::MAX` are scaled first: finite measures, consistent with each
/// other (a positive epsilon beside a positive volume), and equal to those of the same
/// grasp at unit scale.
#[test]
fn huge_coordinates_give_the_measures_of_the_same_grasp_at_unit_scale() {
    let cone = |x: f64, y: f64, nx: f64, ny: f64| {
        FrictionCone::new(
            crate::Contact::new([x, y], [nx, ny]).unwrap(),
            crate::Friction::new(0.3).unwrap(),
        )
    };
    let unit = [
        cone(0.0, -1.0, 0.0, 1.0),
        cone(1.0, 1.0, -1.0, -1.0),
        cone(-1.0, 1.0, 1.0, -1.0),
    ];
    let big = 2f64.powi(1020);
    let huge = unit.map(|k| {
        let (c, n) = (k.contact().point(), k.contact().normal());
        cone(c.x * big, c.y * big, n.x, n.y)
    });
    let (a, b) = (
        quality(&unit, QualityFrame::default()),
        quality(&huge, QualityFrame::default()),
    );
    assert!(a.epsilon_l1 > 0.0 && a.l1_volume > 0.0);
    assert_eq!(a, b);
}

/// 400 contacts on a circle: the hull has every wrench as a vertex, and the measures
/// stay what the sampled definition gives (no direction has a smaller support).
#[test]
fn many_contacts_are_measured_by_the_hulls() {
    let d = 400;
    let cones: Vec<FrictionCone> = (0..d)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / d as f64 + 0.1;
            FrictionCone::new(
                crate::Contact::new([t.cos(), t.sin()], [-t.cos(), -t.sin() + 0.2]).unwrap(),
                crate::Friction::new(0.4).unwrap(),
            )
        })
        .collect();
    let q = quality(&cones, QualityFrame::default());
    assert!(q.epsilon_l1 > 0.0 && q.epsilon_linf > q.epsilon_l1 && q.l1_volume > 0.0);
    // Random unit directions never see less than the measure (it is a minimum).
    let (w, _) = unit_wrenches(&cones, QualityFrame::default());
    let points: Vec<W> = w.iter().flat_map(|pair| pair.iter().copied()).collect();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    for _ in 0..2000 {
        let v: W = [0, 1, 2].map(|_| rng.random_range(-1.0..1.0));
        let l = norm(&v);
        let h1 = points
            .iter()
            .map(|p| dot(&v, p))
            .fold(f64::NEG_INFINITY, f64::max)
            / l;
        assert!(
            h1 >= q.epsilon_l1 * (1.0 - 1e-12),
            "{h1} < {}",
            q.epsilon_l1
        );
        assert!(support_of_sum(&w, &v) / l >= q.epsilon_linf * (1.0 - 1e-12));
    }
}

/// Friction far beyond 1: the wrenches grow with `mu`, so the epsilons grow in
/// proportion, and a volume past the largest `f64` is infinite, never 0 beside a
/// finite epsilon.
#[test]
fn huge_friction_scales_the_measures_and_overflows_only_the_volume() {
    let at = |mu: f64| {
        let cone = |x: f64, y: f64, nx: f64, ny: f64| {
            FrictionCone::new(
                crate::Contact::new([x, y], [nx, ny]).unwrap(),
                crate::Friction::new(mu).unwrap(),
            )
        };
        let g = [
            cone(0.0, -1.0, 0.0, 1.0),
            cone(1.0, 1.0, -1.0, -1.0),
            cone(-1.0, 1.0, 1.0, -1.0),
        ];
        quality(&g, QualityFrame::default())
    };
    let (a, b) = (at(1e100), at(1e300));
    assert!(a.l1_volume.is_finite() && a.l1_volume > 0.0);
    assert_eq!(b.l1_volume, f64::INFINITY);
    for (x, y) in [
        (a.epsilon_l1, b.epsilon_l1),
        (a.epsilon_linf, b.epsilon_linf),
    ] {
        assert!(
            y.is_finite() && (y / x / 1e200 - 1.0).abs() < 1e-12,
            "{x} {y}"
        );
    }
}
