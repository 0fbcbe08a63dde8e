//! Circular friction cones (`spatial::coulomb`): every certificate checked by the
//! independent reference (`forceclosure_reference::spatial`, its own big numbers and its
//! own cone inequalities), the hand-derived cases of "The labels grasp datasets need",
//! and the pyramids' verdicts bracketing the circles' (a pyramid inside the circles that
//! is force closure makes them force closure; one around them that is not, not).

use forceclosure::sampling::random_coulomb_grasp;
use forceclosure::spatial::coulomb::{
    decide, minimal_friction, CoulombAnswer, CoulombContact, CoulombFriction,
};
use forceclosure::spatial::{
    is_force_closure as pyramid_closure, pyramid_tangents, SpatialContact,
};
use forceclosure_reference::spatial as reference;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// Decides and holds the certificate to the reference; the certified verdict.
fn checked(contacts: &[CoulombContact]) -> Option<bool> {
    match decide(contacts) {
        CoulombAnswer::ForceClosure(f) => {
            assert!(
                reference::is_coulomb_force_closure_certificate(contacts, &f),
                "a force-closure certificate the reference rejects: {contacts:?}"
            );
            Some(true)
        }
        CoulombAnswer::NotForceClosure(c) => {
            assert!(
                reference::is_coulomb_separating_twist(contacts, &c),
                "a twist the reference rejects: {contacts:?}"
            );
            Some(false)
        }
        CoulombAnswer::Undecided(closeness) => {
            assert!(closeness.rays >= 8);
            None
        }
        _ => unreachable!("an answer this test does not know"),
    }
}

/// Two soft fingers at `(0, 0, 0)` and `(r, 0, 1)` squeezing along z: the connecting line
/// makes the angle `alpha` with both normals, `tan(alpha) = r`.
fn offset_pair(r: f64, mu: f64, torsion: f64) -> Vec<CoulombContact> {
    vec![
        CoulombContact::new([0.0, 0.0, 0.0], [0.0, 0.0, 1.0], mu)
            .and_then(|c| c.with_torsion(torsion))
            .unwrap(),
        CoulombContact::new([r, 0.0, 1.0], [0.0, 0.0, -1.0], mu)
            .and_then(|c| c.with_torsion(torsion))
            .unwrap(),
    ]
}

#[test]
fn two_soft_fingers_hold_iff_tan_alpha_is_below_mu() {
    for &r in &[0.0, 0.05, 0.3, 0.5, 1.0, 2.5] {
        for &mu in &[0.1, 0.4, 1.0, 3.0] {
            if r == mu {
                continue;
            }
            let expected = r < mu;
            assert_eq!(
                checked(&offset_pair(r, mu, 0.2)),
                Some(expected),
                "r {r}, mu {mu}"
            );
        }
        if r > 0.0 {
            // Just either side of the critical friction.
            assert_eq!(
                checked(&offset_pair(r, r * (1.0 + 1e-6), 0.2)),
                Some(true),
                "r {r}"
            );
            assert_eq!(
                checked(&offset_pair(r, r * (1.0 - 1e-6), 0.2)),
                Some(false),
                "r {r}"
            );
            // At it exactly the grasp is marginal: never force closure; undecided, and
            // then certified on both sides close by.
            let marginal = offset_pair(r, r, 0.2);
            match decide(&marginal) {
                CoulombAnswer::NotForceClosure(c) => {
                    assert!(reference::is_coulomb_separating_twist(&marginal, &c));
                }
                CoulombAnswer::Undecided(closeness) => {
                    let d = closeness
                        .within
                        .expect("a certified bracket near the critical mu");
                    assert!(d <= 2f64.powi(-20), "r {r}: within {d}");
                    assert_eq!(checked(&offset_pair(r, r * (1.0 + d), 0.2)), Some(true));
                    assert_eq!(checked(&offset_pair(r, r * (1.0 - d), 0.2)), Some(false));
                }
                other => panic!("r {r}: a marginal grasp called {other:?}"),
            }
        }
    }
}

#[test]
fn without_torsion_two_fingers_never_hold() {
    for &(r, mu) in &[(0.0, 1.0), (0.3, 1.0), (0.0, 100.0)] {
        assert_eq!(
            checked(&offset_pair(r, mu, 0.0)),
            Some(false),
            "r {r}, mu {mu}"
        );
    }
}

#[test]
fn coplanar_frictionless_fingers_with_concurrent_normals_do_not_hold() {
    let fingers: Vec<CoulombContact> = (0..3)
        .map(|k| {
            let a = 2.0 * std::f64::consts::PI * f64::from(k) / 3.0;
            let p = [a.cos(), a.sin(), 0.0];
            CoulombContact::new(p, [-p[0], -p[1], 0.0], 0.0).unwrap()
        })
        .collect();
    assert_eq!(checked(&fingers), Some(false));
    // With friction they still cannot hold a push along z... but a tilt of the cones
    // does: the same fingers with mu = 0.5 are not planar any more in their forces.
    assert_eq!(
        checked(
            &fingers
                .iter()
                .map(|c| c.clone().with_mu(0.5).unwrap())
                .collect::<Vec<_>>()
        ),
        Some(true)
    );
}

/// The contacts as pyramids of `sides` sides whose tangents are scaled by `factor`.
fn as_pyramids(contacts: &[CoulombContact], sides: usize, factor: f64) -> Vec<SpatialContact> {
    contacts
        .iter()
        .map(|c| {
            let t = pyramid_tangents(c.normal(), sides)
                .into_iter()
                .map(|t| t.map(|x| x * factor))
                .collect();
            SpatialContact::pyramid(c.point(), c.normal(), c.mu(), t)
                .and_then(|p| p.with_torsion(c.torsion()))
                .unwrap()
        })
        .collect()
}

#[test]
fn random_grasps_are_certified_and_bracketed_by_pyramids() {
    let mut rng = ChaCha8Rng::seed_from_u64(28);
    let (mut yes, mut no, mut undecided) = (0, 0, 0);
    for round in 0..300 {
        let d = 2 + round % 4;
        let g = random_coulomb_grasp(&mut rng, d);
        let verdict = checked(&g);
        match verdict {
            Some(true) => yes += 1,
            Some(false) => no += 1,
            None => {
                undecided += 1;
                println!("undecided: {:?}\n{g:?}", decide(&g));
            }
        }
        // An 8-sided pyramid well inside the circles, and one well around them.
        let inside = pyramid_closure(&as_pyramids(&g, 8, 0.999));
        let around = pyramid_closure(&as_pyramids(
            &g,
            8,
            1.01 / (std::f64::consts::PI / 8.0).cos(),
        ));
        if inside {
            assert_eq!(verdict, Some(true), "{g:?}");
        }
        if !around {
            assert_eq!(verdict, Some(false), "{g:?}");
        }
    }
    println!("{yes} force closure, {no} not, {undecided} undecided");
    assert!(
        yes > 30 && no > 30,
        "{yes} / {no}: both answers should be common"
    );
    assert_eq!(undecided, 0, "random grasps are not marginal");
}

#[test]
fn minimal_friction_brackets_tan_alpha() {
    for &r in &[0.05, 0.3, 1.0, 2.5] {
        let pair = offset_pair(r, 1.0, 0.2);
        for bits in [10, 24] {
            match minimal_friction(&pair, bits) {
                CoulombFriction::Interval {
                    lower,
                    upper,
                    not_at_lower,
                    at_upper,
                } => {
                    assert!(lower < r && r <= upper, "r {r}: ({lower}, {upper}]");
                    assert!(
                        upper - lower <= 2f64.powi(-(bits as i32)),
                        "r {r}, bits {bits}"
                    );
                    let at = |mu: f64| offset_pair(r, mu, 0.2);
                    assert!(reference::is_coulomb_separating_twist(
                        &at(lower),
                        &not_at_lower
                    ));
                    assert!(reference::is_coulomb_force_closure_certificate(
                        &at(upper),
                        &at_upper
                    ));
                }
                other => panic!("r {r}: {other:?}"),
            }
        }
    }
    // Antipodal soft fingers need no friction... no: without friction nothing resists a
    // sideways push; any mu > 0 does. Two hard fingers never hold.
    assert!(matches!(
        minimal_friction(&offset_pair(0.3, 1.0, 0.0), 10),
        CoulombFriction::NoFrictionSuffices(_)
    ));
}
