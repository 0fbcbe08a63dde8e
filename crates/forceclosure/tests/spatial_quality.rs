//! The spatial L1 epsilon and volume: a hand-derived polytope, the reference's brute force
//! on the degenerate families of "Grasps in space", and the invariances the definition
//! has (scale by a power of two, order of the contacts).

use forceclosure::sampling::spatial_families::spatial_family_grasp;
use forceclosure::spatial::quality::{
    epsilon_l1, epsilon_linf, quality, quality_wrenches, SpatialQualityFrame,
};
use forceclosure::spatial::{is_force_closure, SpatialContact};
use forceclosure_reference::spatial_quality as reference;

/// Moments about the origin, torques over a length of 1: the frames of the hand-derived
/// polytopes.
fn about_origin_unit_length() -> SpatialQualityFrame {
    SpatialQualityFrame::default()
        .about([0.0; 3])
        .unwrap()
        .with_length(1.0)
        .unwrap()
}

/// Forces `+-e_x, +-e_y, +-e_z` at the origin and three soft fingers there whose normals
/// are the axes, torsion 1: the wrenches (moments about the origin, length 1) are `+-e_k`
/// of `R^6`, the cross-polytope: its facets are `sum +-x_k = 1`, at `1 / sqrt(6)` from
/// the origin, and its volume is `2^6 / 6!`.
#[test]
fn the_cross_polytope_by_hand() {
    let o = [0.0; 3];
    let e =
        |k: usize, s: f64| -> [f64; 3] { std::array::from_fn(|i| if i == k { s } else { 0.0 }) };
    let all: Vec<[f64; 3]> = (0..6)
        .map(|i| e(i / 2, 1.0 - 2.0 * (i % 2) as f64))
        .collect();
    let grasp = [
        SpatialContact::with_forces(o, all)
            .unwrap()
            .with_torsion(1.0)
            .unwrap(),
        SpatialContact::with_forces(o, vec![e(1, 1.0)])
            .unwrap()
            .with_torsion(1.0)
            .unwrap(),
        SpatialContact::with_forces(o, vec![e(2, 1.0)])
            .unwrap()
            .with_torsion(1.0)
            .unwrap(),
    ];
    let frame = about_origin_unit_length();
    assert!(is_force_closure(&grasp));
    let q = quality(&grasp, &frame);
    let expected = 1.0 / 6f64.sqrt();
    assert!(
        (q.epsilon_l1 - expected).abs() <= 2.0 * f64::EPSILON * expected,
        "{q:?}"
    );
    let volume = 64.0 / 720.0;
    assert!((q.l1_volume - volume).abs() <= 1e-14 * volume, "{q:?}");
    // A length of 2 halves the torques: the polytope's torque axes shrink to 1/2.
    let q2 = quality(&grasp, &frame.with_length(2.0).unwrap());
    // Facets sum |x_k| (over forces) + 2 sum |x_k| (over torques) = 1: distance 1/sqrt(15).
    assert!((q2.epsilon_l1 - 1.0 / 15f64.sqrt()).abs() < 1e-15, "{q2:?}");
    assert!((q2.l1_volume - volume / 8.0).abs() < 1e-15, "{q2:?}");
}

#[test]
fn frames_are_validated() {
    let f = SpatialQualityFrame::default();
    assert!(f.with_length(0.0).is_err());
    assert!(f.with_length(-1.0).is_err());
    assert!(f.with_length(f64::NAN).is_err());
    let e = f.about([0.0, f64::INFINITY, 0.0]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "reference point[1]: inf is not a finite number"
    );
}

/// The brute force of the reference crate (its own wrenches and its own big numbers) on
/// the families of small grasps; within `1e-12` relative or `1e-14` absolute.
#[test]
fn the_families_agree_with_the_brute_force() {
    let mut positive = 0;
    for f in 1..=8usize {
        for i in 0..25u64 {
            let g = spatial_family_grasp(f, i);
            let frame = SpatialQualityFrame::default();
            let (w, s) = quality_wrenches(&g, &frame);
            if w.len() > 14 {
                continue;
            }
            let ours = quality(&g, &frame).epsilon_l1;
            let theirs = reference::epsilon_l1(&reference::quality_wrenches(&g, None, None));
            let alone = epsilon_l1(&g, &frame);
            for (how, ours) in [("whole hull", ours), ("alone", alone)] {
                let diff = (ours - theirs).abs();
                assert!(
                    diff <= 1e-12 * ours.max(theirs) || diff <= 1e-14 * 2f64.powi(-s),
                    "family {f} grasp {i}, {how}: {ours:e} against {theirs:e}"
                );
            }
            assert!(ours >= 0.0);
            if !is_force_closure(&g) {
                assert_eq!(ours, 0.0, "family {f} grasp {i}");
            }
            positive += usize::from(ours > 0.0);
        }
    }
    assert!(positive > 10, "{positive} force-closure grasps compared");
}

/// Scaling every point by a power of two changes no wrench (torques are over the length,
/// which scales alike), so the measures are the same bits; reordering the contacts changes
/// only the hull's order of insertion, so they agree to rounding; zero on every grasp
/// that is not force closure, positive on every one that is (random 4 x 8).
#[test]
fn invariances_and_the_verdict() {
    let grasps = forceclosure::sampling::random_spatial_grasps(20, 4, 8, 11);
    let frame = SpatialQualityFrame::default();
    for (i, g) in grasps.iter().enumerate() {
        let q = quality(g, &frame);
        assert_eq!(q.epsilon_l1 > 0.0, is_force_closure(g), "grasp {i}");
        assert!(q.l1_volume > 0.0, "grasp {i}");
        for k in [-600, -40, 40, 600] {
            let scaled: Vec<SpatialContact> = g
                .iter()
                .map(|c| {
                    let p = c.point().map(|x| x * 2f64.powi(k));
                    SpatialContact::pyramid(p, c.normal(), 0.5, c.tangents().to_vec()).unwrap()
                })
                .collect();
            let unscaled: Vec<SpatialContact> = g
                .iter()
                .map(|c| {
                    SpatialContact::pyramid(c.point(), c.normal(), 0.5, c.tangents().to_vec())
                        .unwrap()
                })
                .collect();
            assert_eq!(
                quality(&scaled, &frame),
                quality(&unscaled, &frame),
                "grasp {i}, 2^{k}"
            );
        }
        let mut reversed = g.clone();
        reversed.reverse();
        let r = quality(&reversed, &frame);
        assert!(
            (r.epsilon_l1 - q.epsilon_l1).abs() <= 1e-13 * q.epsilon_l1.max(1e-300),
            "grasp {i}"
        );
        assert!(
            (r.l1_volume - q.l1_volume).abs() <= 1e-12 * q.l1_volume,
            "grasp {i}"
        );
    }
}

/// The epsilon alone (a hull grown towards the origin only) against the whole hull's, on
/// random grasps of 4, 12 and 30 contacts (where it leaves most of the hull unbuilt) and
/// on every family of "Grasps in space" that is small enough: the same value to a few
/// rounding errors, zero exactly where the whole hull's is.
#[test]
fn the_epsilon_alone_is_the_whole_hulls() {
    let frame = SpatialQualityFrame::default();
    let mut positive = 0;
    let mut check = |g: &[SpatialContact], what: &str| {
        let (alone, whole) = (epsilon_l1(g, &frame), quality(g, &frame).epsilon_l1);
        // Relative, or absolute at the wrenches' rounding level (the origin on the
        // rounded hull's boundary, where the two hulls' slivers differ).
        let unit = 2f64.powi(-quality_wrenches(g, &frame).1);
        let apart = (alone - whole).abs();
        assert!(
            apart <= 1e-14 * whole.max(alone) || apart <= 1e-14 * unit,
            "{what}: {alone:e} alone, {whole:e} from the whole hull"
        );
        positive += usize::from(whole > 0.0);
    };
    for (contacts, n) in [(4, 20), (12, 3), (30, 1)] {
        for (i, g) in forceclosure::sampling::random_spatial_grasps(n, contacts, 8, 5)
            .iter()
            .enumerate()
        {
            check(g, &format!("random {contacts} x 8, grasp {i}"));
        }
    }
    for f in 0..forceclosure::sampling::spatial_families::SPATIAL_FAMILIES.len() {
        for i in 0..6u64 {
            let g = spatial_family_grasp(f, i);
            if quality_wrenches(&g, &frame).0.len() <= 40 {
                check(&g, &format!("family {f} grasp {i}"));
            }
        }
    }
    assert!(positive > 15, "{positive} force-closure grasps compared");
}

/// Three soft fingers at the origin, each pushing `+-e_k` with torsion 1 about `e_k`: each
/// contact's set is the diamond `|f_k| + |tau_k| <= 1` of its plane, the sum of the three
/// is their product, at `1 / sqrt(2)` from the origin in every such plane's diagonal;
/// the L1 hull of the twelve `+-e_k` is the cross-polytope, at `1 / sqrt(6)`.
#[test]
fn the_product_of_diamonds_by_hand() {
    let o = [0.0; 3];
    let e =
        |k: usize, s: f64| -> [f64; 3] { std::array::from_fn(|i| if i == k { s } else { 0.0 }) };
    let grasp: Vec<SpatialContact> = (0..3)
        .map(|k| {
            SpatialContact::with_forces(o, vec![e(k, 1.0), e(k, -1.0)])
                .and_then(|c| c.with_torsion(1.0))
                .unwrap()
        })
        .collect();
    let frame = about_origin_unit_length();
    assert!(is_force_closure(&grasp));
    let linf = epsilon_linf(&grasp, &frame);
    let expected = 1.0 / 2f64.sqrt();
    assert!((linf - expected).abs() <= 4.0 * f64::EPSILON, "{linf:e}");
    let l1 = epsilon_l1(&grasp, &frame);
    assert!(
        (l1 - 1.0 / 6f64.sqrt()).abs() <= 4.0 * f64::EPSILON,
        "{l1:e}"
    );
}

/// The reference crate's brute force for the L-infinity epsilon (the least support of the
/// Minkowski sum over the directions normal to five differences of one contact's points
/// each; its own wrenches, its own big numbers) on random grasps of three and four contacts
/// of three rays, two soft fingers, and the families' grasps small enough for it: within
/// `1e-12` relative or `1e-14` absolute.
#[test]
fn the_linf_epsilon_agrees_with_the_brute_force() {
    let frame = SpatialQualityFrame::default();
    let mut grasps: Vec<(String, Vec<SpatialContact>)> = Vec::new();
    for (contacts, n, seed) in [(3, 12, 1), (4, 6, 2)] {
        for (i, g) in forceclosure::sampling::random_spatial_grasps(n, contacts, 3, seed)
            .into_iter()
            .enumerate()
        {
            grasps.push((format!("random {contacts} x 3 (seed {seed}), grasp {i}"), g));
        }
    }
    // Two soft fingers of three rays, squeezing along a line tilted from their normals.
    for (i, tilt) in [0.1, 0.3].into_iter().enumerate() {
        let finger = |z: f64| {
            SpatialContact::with_sides([tilt * z, 0.0, z], [0.0, 0.0, -z], 0.5, 3)
                .and_then(|c| c.with_torsion(0.2))
                .unwrap()
        };
        grasps.push((format!("soft pair {i}"), vec![finger(-1.0), finger(1.0)]));
    }
    for f in 1..=8usize {
        for i in 0..6u64 {
            let g = spatial_family_grasp(f, i);
            if reference::linf_directions(&reference::quality_wrench_groups(&g, None, None))
                <= 10_000
            {
                grasps.push((format!("family {f} grasp {i}"), g));
            }
        }
    }
    let mut positive = 0;
    for (what, g) in &grasps {
        let ours = epsilon_linf(g, &frame);
        let theirs = reference::epsilon_linf(&reference::quality_wrench_groups(g, None, None));
        let s = quality_wrenches(g, &frame).1;
        let diff = (ours - theirs).abs();
        assert!(
            diff <= 1e-12 * ours.max(theirs) || diff <= 1e-14 * 2f64.powi(-s),
            "{what}: {ours:e} against {theirs:e}"
        );
        if !is_force_closure(g) {
            assert_eq!(ours, 0.0, "{what}");
        }
        positive += usize::from(ours > 0.0);
    }
    assert!(positive > 8, "{positive} force-closure grasps compared");
}

/// On random grasps and the families: zero exactly when not force closure; otherwise
/// between the L1 epsilon (the L1 hull lies in the sum) and `d` times it (the sum lies
/// in `d` times the L1 hull), and at most the support function of the sum over the
/// direction's length for every direction tried (the sum's support written out here,
/// contact by contact).
#[test]
fn the_linf_epsilon_is_bounded_as_the_sets_are() {
    let frame = SpatialQualityFrame::default();
    let mut grasps: Vec<Vec<SpatialContact>> =
        forceclosure::sampling::random_spatial_grasps(12, 4, 8, 3);
    // Grasp 24 of these had its L-infinity epsilon 0 (below its L1 one, 3.49e-3) until
    // the support searches took their directions from precise normals: a sliver face's
    // filter normal pointed away from the sum, so the face passed as checked with the
    // origin beyond it. (The whole written-out sum's hull: 7.0387e-3, the value now.)
    grasps.extend(
        forceclosure::sampling::random_spatial_grasps(30, 4, 8, 7)
            .into_iter()
            .skip(20),
    );
    for f in 0..forceclosure::sampling::spatial_families::SPATIAL_FAMILIES.len() {
        for i in 0..4u64 {
            let g = spatial_family_grasp(f, i);
            if quality_wrenches(&g, &frame).0.len() <= 40 {
                grasps.push(g);
            }
        }
    }
    let mut positive = 0;
    for (i, g) in grasps.iter().enumerate() {
        let linf = epsilon_linf(g, &frame);
        let l1 = epsilon_l1(g, &frame);
        if !is_force_closure(g) {
            assert_eq!((linf, l1), (0.0, 0.0), "grasp {i}");
            continue;
        }
        positive += 1;
        let d = g.len() as f64;
        assert!(
            linf >= l1 * (1.0 - 1e-13) && linf <= d * l1 * (1.0 + 1e-13),
            "grasp {i}: {linf:e}, l1 {l1:e}"
        );
        // The support of the sum, in the true units (the wrenches over 2^s).
        let (w, s) = quality_wrenches(g, &frame);
        let mut groups = Vec::new();
        let mut from = 0;
        for c in g {
            let k = c.tangents().len().max(match c.forces() {
                forceclosure::spatial::ContactForces::Given(f) => f.len(),
                _ => 0,
            }) + if c.torsion() > 0.0 { 2 } else { 0 };
            groups.push(&w[from..from + k]);
            from += k;
        }
        for t in 0..64u32 {
            let u: [f64; 6] = std::array::from_fn(|k| ((t * 7 + k as u32 * 13) % 17) as f64 - 8.0);
            let length = u.iter().map(|x| x * x).sum::<f64>().sqrt();
            let h: f64 = groups
                .iter()
                .map(|ws| {
                    ws.iter()
                        .map(|w| (0..6).map(|k| u[k] * w[k]).sum::<f64>())
                        .fold(0.0, f64::max)
                })
                .sum();
            let bound = h / length * 2f64.powi(-s);
            assert!(
                linf <= bound * (1.0 + 1e-12),
                "grasp {i}, direction {t}: {linf:e} > {bound:e}"
            );
        }
    }
    assert!(positive > 10, "{positive} force-closure grasps");
}
