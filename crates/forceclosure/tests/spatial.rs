//! The spatial engine against the independent reference (`forceclosure_reference::spatial`:
//! its own big numbers, the brute force of five-wrench cross products): the same wrenches,
//! the same verdicts, and every certificate checked by the reference's exact checkers; and
//! the hand-derived cases of "Grasps in space".

use forceclosure::sampling::spatial_families::axis_tangents;
use forceclosure::spatial::{
    explain, is_force_closure, primitive_wrenches, SpatialCertificate, SpatialContact,
    SpatialField, SpatialInputError,
};
use forceclosure_reference::spatial as reference;
use forceclosure_reference::Exact;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// Holds the library to the reference on one grasp; returns the verdict.
fn check(contacts: &[SpatialContact]) -> bool {
    let e = explain(contacts);
    let ours: Vec<reference::Wrench> = e
        .wrenches
        .iter()
        .map(|w| w.wrench.each_ref().map(Exact::from_dyadic))
        .collect();
    let theirs = reference::contact_wrenches(contacts);
    assert_eq!(ours.len(), theirs.len());
    for (a, b) in ours.iter().zip(&theirs) {
        for (x, y) in a.iter().zip(b) {
            assert_eq!((x - y).signum(), 0, "a wrench differs from the reference's");
        }
    }
    let verdict = matches!(
        reference::positively_span(&theirs),
        reference::Spanning::Spans
    );
    assert_eq!(e.force_closure, verdict, "{contacts:?}");
    assert_eq!(is_force_closure(contacts), verdict);
    match &e.certificate {
        SpatialCertificate::Weights(w) => {
            let w: Vec<Exact> = w.iter().map(Exact::from_dyadic).collect();
            assert!(e.force_closure);
            assert!(
                reference::is_positive_dependence(&theirs, &w),
                "weights fail the checker"
            );
        }
        SpatialCertificate::Twist(c) => {
            assert!(!e.force_closure);
            assert!(
                reference::is_separating_twist(&theirs, &c.each_ref().map(Exact::from_dyadic)),
                "twist fails the checker"
            );
        }
        _ => unreachable!(),
    }
    verdict
}

#[test]
fn two_hard_contacts_are_never_force_closure() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..30 {
        let mut v = || std::array::from_fn(|_| rng.random_range(-2.0..2.0));
        let contacts = [
            SpatialContact::with_sides(v(), v(), 1.5, 6).unwrap(),
            SpatialContact::with_sides(v(), v(), 1.5, 6).unwrap(),
        ];
        assert!(!check(&contacts));
    }
}

#[test]
fn two_antipodal_soft_fingers_are_force_closure() {
    for (mu, g) in [(0.5, 0.1), (1e-3, 1e-3), (2.0, 5.0)] {
        let finger = |z: f64, nz: f64| {
            SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], mu, 8)
                .unwrap()
                .with_torsion(g)
                .unwrap()
        };
        assert!(
            check(&[finger(0.0, 1.0), finger(2.0, -1.0)]),
            "mu {mu}, g {g}"
        );
        // Without torsion, or without friction, not.
        let hard = |z: f64, nz: f64| {
            SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], mu, 8).unwrap()
        };
        assert!(!check(&[hard(0.0, 1.0), hard(2.0, -1.0)]));
        let slippery = |z: f64, nz: f64| {
            SpatialContact::with_sides([0.0, 0.0, z], [0.0, 0.0, nz], 0.0, 8)
                .unwrap()
                .with_torsion(g)
                .unwrap()
        };
        assert!(!check(&[slippery(0.0, 1.0), slippery(2.0, -1.0)]));
    }
}

#[test]
fn three_coplanar_frictionless_fingers_with_concurrent_normals_are_not() {
    // In the plane z = 0, normals through the origin: nothing resists a push along z.
    let at =
        |x: f64, y: f64| SpatialContact::with_sides([x, y, 0.0], [-x, -y, 0.0], 0.0, 4).unwrap();
    assert!(!check(&[at(1.0, 0.0), at(-0.5, 0.75), at(-0.5, -0.75)]));
}

#[test]
fn two_soft_fingers_need_exactly_mu_r() {
    // At (0, 0, 0) and (r, 0, 1), normals +z and -z, tangents +-x, +-y, torsion: the line
    // between them leans by atan(r) from both normals, so mu* = r: marginal at mu = r.
    for r in [0.5, 0.3, 1.0 / 3.0, 2.0] {
        let grasp = |mu: f64| {
            [
                SpatialContact::pyramid([0.0; 3], [0.0, 0.0, 1.0], mu, axis_tangents())
                    .unwrap()
                    .with_torsion(0.25)
                    .unwrap(),
                SpatialContact::pyramid([r, 0.0, 1.0], [0.0, 0.0, -1.0], mu, axis_tangents())
                    .unwrap()
                    .with_torsion(0.25)
                    .unwrap(),
            ]
        };
        assert!(!check(&grasp(r)), "marginal at mu = r = {r}");
        assert!(
            check(&grasp(r.next_up())),
            "force closure just above r = {r}"
        );
        assert!(!check(&grasp(r.next_down())));
    }
}

/// Contacts on a sphere of radius 1 about `centre`, normals towards it (scaled), with
/// pyramids of 3 to 5 sides, sometimes soft.
fn random_grasp(rng: &mut ChaCha8Rng, contacts: usize) -> Vec<SpatialContact> {
    (0..contacts)
        .map(|_| {
            let v: [f64; 3] = loop {
                let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
                let n2: f64 = v.iter().map(|x| x * x).sum();
                if n2 > 0.01 && n2 <= 1.0 {
                    break v.map(|x| x / n2.sqrt());
                }
            };
            let scale = rng.random_range(0.5..3.0);
            let normal = v.map(|x| -x * scale);
            let mu = rng.random_range(0.0..1.2);
            let sides = rng.random_range(3..=4);
            let c = SpatialContact::with_sides(v, normal, mu, sides).unwrap();
            if rng.random_bool(0.3) {
                c.with_torsion(rng.random_range(0.0..0.5)).unwrap()
            } else {
                c
            }
        })
        .collect()
}

#[test]
fn random_grasps_agree_with_the_reference_and_their_certificates_check() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut counts = [0usize; 2];
    for k in 0..160 {
        let contacts = 2 + k % 2;
        let grasp = random_grasp(&mut rng, contacts);
        counts[usize::from(check(&grasp))] += 1;
    }
    // Both verdicts are exercised.
    eprintln!("{counts:?}");
    assert!(counts[0] > 20 && counts[1] > 20, "{counts:?}");
}

#[test]
fn degenerate_grasps_agree_with_the_reference() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for k in 0..90 {
        // Integer grids (exact zeros: coplanar and concurrent configurations), repeated
        // contacts, given forces, frictionless pyramids, huge and tiny scales.
        let g = |rng: &mut ChaCha8Rng| [0, 1, 2].map(|_| f64::from(rng.random_range(-2i32..=2)));
        let scale = [1.0, 1e-150, 1e150][k % 3];
        let grasp: Vec<SpatialContact> = (0..3)
            .map(|i| {
                let p = g(&mut rng).map(|x| x * scale);
                let mut n = g(&mut rng);
                if n == [0.0; 3] {
                    n = [0.0, 0.0, 1.0];
                }
                let mu = [0.0, 0.5, 1.0, 5e-324][rng.random_range(0..4)];
                let c = if i % 3 == 2 {
                    SpatialContact::with_forces(p, vec![n, [1.0, 0.0, 0.0], [-1.0, 1.0, 0.0]])
                        .unwrap()
                } else {
                    SpatialContact::pyramid(p, n, mu, axis_tangents()).unwrap()
                };
                if rng.random_bool(0.3) {
                    c.with_torsion(0.5).unwrap()
                } else {
                    c
                }
            })
            .collect();
        check(&grasp);
    }
}

#[test]
fn the_computed_tangents_are_reported_and_about_orthogonal() {
    let n = [0.3, -1.7, 2.5];
    let c = SpatialContact::with_sides([0.0; 3], n, 0.5, 8).unwrap();
    let len = |v: &[f64; 3]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    for t in c.tangents() {
        let dot: f64 = t.iter().zip(&n).map(|(a, b)| a * b).sum();
        assert!(dot.abs() < 1e-14 * len(&n) * len(t), "{dot}");
        assert!((len(t) - len(&n)).abs() < 1e-14 * len(&n));
    }
    assert_eq!(primitive_wrenches(&[c]).len(), 8);
}

#[test]
fn bad_values_are_refused_naming_the_field() {
    let e = SpatialContact::with_sides([0.0, f64::NAN, 0.0], [0.0, 0.0, 1.0], 0.5, 8).unwrap_err();
    assert_eq!(e.field(), SpatialField::Point);
    assert_eq!(
        e.for_contact(2).to_string(),
        "contact 2, p[1]: NaN is not a finite number"
    );
    let e = SpatialContact::with_sides([0.0; 3], [0.0; 3], 0.5, 8).unwrap_err();
    assert!(matches!(
        e,
        SpatialInputError::ZeroVector {
            field: SpatialField::Normal,
            ..
        }
    ));
    let e = SpatialContact::with_sides([0.0; 3], [0.0, 0.0, 1.0], -0.5, 8).unwrap_err();
    assert_eq!(e.to_string(), "mu: -0.5 is negative");
    let e = SpatialContact::with_sides([0.0; 3], [0.0, 0.0, 1.0], 0.5, 2).unwrap_err();
    assert_eq!(e.field(), SpatialField::Sides);
    let e = SpatialContact::with_forces([0.0; 3], vec![[1.0, 0.0, 0.0], [0.0; 3]]).unwrap_err();
    assert_eq!(e.to_string(), "edges 1 is the zero vector");
    let e = SpatialContact::pyramid(
        [0.0; 3],
        [0.0, 0.0, 1.0],
        0.5,
        vec![[1.0, f64::INFINITY, 0.0]],
    )
    .unwrap_err();
    assert_eq!(e.to_string(), "tangents 0: inf is not a finite number");
    let c = SpatialContact::with_sides([0.0; 3], [0.0, 0.0, 1.0], 0.5, 8).unwrap();
    assert_eq!(
        c.with_torsion(-1.0).unwrap_err().field(),
        SpatialField::Torsion
    );
}

#[test]
fn normals_of_any_length_get_finite_tangents() {
    for n in [
        [1e-320, 0.0, 0.0],
        [0.0, 5e-324, -5e-324],
        [1e300, 1e300, -1e300],
        [f64::MAX, 0.0, 1.0],
        [1e-200, 3e-200, 2e-200],
    ] {
        let c = SpatialContact::with_sides([0.0; 3], n, 0.5, 8)
            .unwrap_or_else(|e| panic!("{n:?}: {e}"));
        assert!(
            c.tangents().iter().flatten().all(|x| x.is_finite()),
            "{n:?}"
        );
        assert!(
            c.tangents().iter().any(|t| t.iter().any(|&x| x != 0.0)),
            "{n:?}"
        );
    }
    // The same grasp at two scales of its normals: the pyramids are the same rays scaled
    // (powers of two), so the verdicts agree.
    let grasp = |s: f64| -> Vec<SpatialContact> {
        [
            ([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
            ([-1.0, 0.0, 0.0], [1.0, 0.0, 0.0]),
            ([0.0, 1.0, 0.0], [0.0, -1.0, 0.0]),
        ]
        .iter()
        .map(|&(p, n)| {
            SpatialContact::with_sides(p, n.map(|x: f64| x * s), 0.5, 6)
                .unwrap()
                .with_torsion(0.1)
                .unwrap()
        })
        .collect()
    };
    let base = check(&grasp(1.0));
    assert_eq!(base, check(&grasp(2f64.powi(-1060))));
    assert_eq!(base, check(&grasp(2f64.powi(1000))));
}

/// The grasp with every pyramid's coefficient `lambda w_i`, as the reference's wrenches.
fn reference_at(contacts: &[SpatialContact], weights: &[f64], lambda: f64) -> reference::Spanning {
    let scaled: Vec<SpatialContact> = contacts
        .iter()
        .zip(weights)
        .map(|(c, &w)| {
            let p =
                SpatialContact::pyramid(c.point(), c.normal(), lambda * w, c.tangents().to_vec())
                    .unwrap();
            if c.torsion() > 0.0 {
                p.with_torsion(c.torsion()).unwrap()
            } else {
                p
            }
        })
        .collect();
    reference::positively_span(&reference::contact_wrenches(&scaled))
}

/// Minimal friction: the hand-derived `mu* = r` of two soft fingers, and on random grasps
/// (shared and per-contact coefficients) brackets the reference confirms: not force
/// closure at `lower`, force closure at `upper`, adjacent `f64` values.
#[test]
fn minimal_friction_brackets_are_confirmed_by_the_reference() {
    use forceclosure::friction::{FrictionQuestion, MinFriction};
    for r in [0.5, 0.3, 1.0 / 3.0, 2.0] {
        let finger = |p: [f64; 3], nz: f64| {
            SpatialContact::pyramid(p, [0.0, 0.0, nz], 0.7, axis_tangents())
                .unwrap()
                .with_torsion(0.25)
                .unwrap()
        };
        let pair = [finger([0.0; 3], 1.0), finger([r, 0.0, 1.0], -1.0)];
        assert_eq!(
            forceclosure::spatial::minimal_friction(&pair),
            (
                FrictionQuestion::SharedMu,
                MinFriction::Bracket {
                    lower: r,
                    upper: r.next_up()
                }
            )
        );
    }
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    let (mut brackets, mut scales) = (0, 0);
    for k in 0..18 {
        let mut g = random_grasp(&mut rng, 3);
        if k % 3 == 0 {
            // Coefficients of their own: the scale question.
            g = g
                .iter()
                .map(|c| {
                    let mu = rng.random_range(0.1..1.0);
                    let p =
                        SpatialContact::pyramid(c.point(), c.normal(), mu, c.tangents().to_vec())
                            .unwrap();
                    if c.torsion() > 0.0 {
                        p.with_torsion(c.torsion()).unwrap()
                    } else {
                        p
                    }
                })
                .collect();
        }
        let (question, answer) = forceclosure::spatial::minimal_friction(&g);
        let weights: Vec<f64> = match question {
            FrictionQuestion::SharedMu => vec![1.0; g.len()],
            _ => g
                .iter()
                .map(|c| match c.forces() {
                    forceclosure::spatial::ContactForces::Pyramid { mu, .. } => *mu,
                    _ => 1.0,
                })
                .collect(),
        };
        if let MinFriction::Bracket { lower, upper } = answer {
            assert_eq!(lower.next_up(), upper);
            assert_ne!(
                reference_at(&g, &weights, lower),
                reference::Spanning::Spans,
                "{g:?}"
            );
            assert_eq!(
                reference_at(&g, &weights, upper),
                reference::Spanning::Spans,
                "{g:?}"
            );
            brackets += 1;
            scales += usize::from(question == FrictionQuestion::ScaleOfEachContactsMu);
        }
    }
    assert!(
        brackets >= 5 && scales >= 2,
        "{brackets} brackets, {scales} scales"
    );
}

/// Minimal friction where the floating-point stage certifies neither side: four contacts
/// whose normals all pass through the centre of the sphere they sit on, `mu*` at the
/// rounding of `p x n` (about `1e-17`), where the search bisects on an estimate from
/// wrenches with accurate moments and the exact simplex confirms it. Both ends' exact
/// certificates hold on the reference's wrenches, checked by the reference (its brute
/// force takes a minute a grasp here).
#[test]
fn minimal_friction_at_the_rounding_level_is_confirmed_by_the_reference() {
    use forceclosure::friction::MinFriction;
    use forceclosure::spatial::{explain, SpatialCertificate};
    let grasps = forceclosure::sampling::random_spatial_grasps(169, 4, 8, 5);
    for k in [15, 23, 168] {
        let g = &grasps[k];
        let (_, answer) = forceclosure::spatial::minimal_friction(g);
        let MinFriction::Bracket { lower, upper } = answer else {
            panic!("grasp {k}: {answer:?}");
        };
        assert!(
            upper < 1e-16 && lower.next_up() == upper,
            "grasp {k}: {answer:?}"
        );
        for (mu, holds) in [(lower, false), (upper, true)] {
            let at: Vec<SpatialContact> = g
                .iter()
                .map(|c| {
                    SpatialContact::pyramid(c.point(), c.normal(), mu, c.tangents().to_vec())
                        .unwrap()
                })
                .collect();
            let wrenches = reference::contact_wrenches(&at);
            let e = explain(&at);
            assert_eq!(e.force_closure, holds, "grasp {k} at {mu:e}");
            let checked = match &e.certificate {
                SpatialCertificate::Weights(w) => reference::is_positive_dependence(
                    &wrenches,
                    &w.iter().map(Exact::from_dyadic).collect::<Vec<_>>(),
                ),
                SpatialCertificate::Twist(c) => {
                    reference::is_separating_twist(&wrenches, &c.each_ref().map(Exact::from_dyadic))
                }
                _ => false,
            };
            assert!(
                checked,
                "grasp {k} at {mu:e}: the certificate fails the checker"
            );
        }
    }
}
