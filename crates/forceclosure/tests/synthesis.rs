//! Contacts on edges: the exact test against the library's own test on exactly
//! representable points, against the reference's exact wrenches elsewhere, against
//! Nguyen's two-finger condition; and the two-corner certificate of boxes.

use forceclosure::synthesis::{box_is_force_closure, is_force_closure_on_edges, BoxError};
use forceclosure::{is_force_closure_cones, Contact, EdgeContact, Friction, FrictionCone};
mod common;

use common::{exact_forces, reference_verdict};
use forceclosure_reference::Exact;
use rand::{Rng, SeedableRng};

const DYADIC_MU: [f64; 6] = [0.0, 0.25, 0.5, 1.0, 2.0, 0.125];

/// Random edges with small integer ends: `a + s (b - a)` is exact in `f64` for `s` on a
/// grid of sixteenths.
fn integer_edges(rng: &mut impl Rng, d: usize) -> Vec<EdgeContact> {
    let mu = if rng.random_bool(0.5) {
        DYADIC_MU[rng.random_range(0..DYADIC_MU.len())]
    } else {
        rng.random_range(0.05..2.0)
    };
    (0..d)
        .map(|_| loop {
            let mut r = || f64::from(rng.random_range(-4i8..=4));
            let (a, b) = ([r(), r()], [r(), r()]);
            let s = f64::from(rng.random_range(0..=16)) / 16.0;
            if let Ok(c) = EdgeContact::new(a, b, s, Friction::new(mu).unwrap()) {
                break c;
            }
        })
        .collect()
}

/// The same grasp as ordinary friction cones, on the (exact) contact points.
fn as_cones(contacts: &[EdgeContact]) -> Vec<FrictionCone> {
    contacts
        .iter()
        .map(|c| {
            let (a, b) = (c.start(), c.end());
            let p = c.approximate_point();
            let t = [b.x - a.x, b.y - a.y];
            FrictionCone::new(
                Contact::new(p, [-t[1], t[0]]).unwrap(),
                Friction::new(c.mu()).unwrap(),
            )
        })
        .collect()
}

#[test]
fn on_exact_points_the_test_agrees_with_the_librarys() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let mut seen = [0usize; 2];
    for round in 0..6000 {
        let d = 2 + round % 4;
        let contacts = integer_edges(&mut rng, d);
        let expected = is_force_closure_cones(&as_cones(&contacts));
        assert_eq!(
            is_force_closure_on_edges(&contacts),
            expected,
            "{contacts:?}"
        );
        seen[usize::from(expected)] += 1;
    }
    assert!(seen[0] > 1000 && seen[1] > 1000, "{seen:?}");
}

#[test]
fn on_any_points_the_test_agrees_with_the_reference() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
    let mut seen = [0usize; 2];
    for round in 0..3000 {
        let d = 2 + round % 4;
        let mu = [0.3, 1.1, 2f64.powi(-60), 0.0][round % 4];
        let contacts: Vec<EdgeContact> = (0..d)
            .map(|_| loop {
                let mut r = || rng.random_range(-3.0..3.0);
                let (a, b) = ([r(), r()], [r(), r()]);
                let s = rng.random_range(0.0..=1.0);
                if let Ok(c) = EdgeContact::new(a, b, s, Friction::new(mu).unwrap()) {
                    break c;
                }
            })
            .collect();
        let expected = reference_verdict(&contacts);
        assert_eq!(
            is_force_closure_on_edges(&contacts),
            expected,
            "{contacts:?}"
        );
        seen[usize::from(expected)] += 1;
    }
    assert!(seen[0] > 300 && seen[1] > 300, "{seen:?}");
}

/// Nguyen (1988): two contacts are force closure iff the line through them lies strictly
/// inside both friction cones, the two forces along it opposed: squeezing (each cone holds
/// the direction toward the other contact) or spreading (each holds the direction away),
/// decided here in the reference's arithmetic.
#[test]
fn two_fingers_follow_nguyens_condition() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
    let mut seen = [0usize; 2];
    let q = Exact::from_f64;
    for _ in 0..4000 {
        let contacts = integer_edges(&mut rng, 2);
        let cross = |u: &[Exact; 2], v: &[Exact; 2]| (&(&u[0] * &v[1]) - &(&u[1] * &v[0])).signum();
        let inside = |c: &EdgeContact, toward: &EdgeContact, sense: f64| {
            let [plus, minus] = exact_forces(c);
            let (p, r) = (c.approximate_point(), toward.approximate_point());
            let d = [q(sense * (r.x - p.x)), q(sense * (r.y - p.y))];
            // Strictly between e- (clockwise side) and e+ (counter-clockwise side).
            cross(&minus, &d) > 0 && cross(&d, &plus) > 0
        };
        let squeeze =
            inside(&contacts[0], &contacts[1], 1.0) && inside(&contacts[1], &contacts[0], 1.0);
        let spread =
            inside(&contacts[0], &contacts[1], -1.0) && inside(&contacts[1], &contacts[0], -1.0);
        let expected = squeeze || spread;
        assert_eq!(
            is_force_closure_on_edges(&contacts),
            expected,
            "{contacts:?}"
        );
        seen[usize::from(expected)] += 1;
    }
    assert!(seen[0] > 500 && seen[1] > 100, "{seen:?}");
}

/// Boxes around force-closure grasps: when the two corners hold, every grid point inside
/// does (the library's exact test on the exact points); and both outcomes occur.
#[test]
fn a_box_whose_two_corners_hold_holds_everywhere() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
    let (mut certified, mut refused) = (0, 0);
    for round in 0..3000 {
        let d = 2 + round % 3;
        let contacts = integer_edges(&mut rng, d);
        if !is_force_closure_on_edges(&contacts) {
            continue;
        }
        let grid = |x: f64| (x * 64.0).round().clamp(0.0, 64.0) / 64.0;
        let (lower, upper): (Vec<f64>, Vec<f64>) = contacts
            .iter()
            .map(|c| {
                let w = f64::from(rng.random_range(1..=12)) / 64.0;
                (grid(c.parameter() - w), grid(c.parameter() + w))
            })
            .unzip();
        if !box_is_force_closure(&contacts, &lower, &upper).unwrap() {
            refused += 1;
            continue;
        }
        certified += 1;
        for _ in 0..40 {
            let inside: Vec<EdgeContact> = contacts
                .iter()
                .zip(lower.iter().zip(&upper))
                .map(|(c, (&l, &u))| {
                    let (lo, hi) = ((l * 64.0) as i32, (u * 64.0) as i32);
                    let s = f64::from(rng.random_range(lo..=hi)) / 64.0;
                    EdgeContact::new(c.start(), c.end(), s, Friction::new(c.mu()).unwrap()).unwrap()
                })
                .collect();
            assert!(
                is_force_closure_cones(&as_cones(&inside)),
                "{inside:?} in a certified box"
            );
        }
    }
    assert!(certified > 200 && refused > 50, "{certified} {refused}");
}

/// The other diagonal proves nothing: a two-finger box whose corners `(l1, u2)` and
/// `(u1, l2)` hold but which holds a grasp that does not.
#[test]
fn the_other_diagonal_is_not_a_certificate() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
    let at = |c: &EdgeContact, s: f64| {
        EdgeContact::new(c.start(), c.end(), s, Friction::new(c.mu()).unwrap()).unwrap()
    };
    let mut found = None;
    'search: for _ in 0..20000 {
        let c = integer_edges(&mut rng, 2);
        let l = [0, 1].map(|_| f64::from(rng.random_range(0..=8)) / 16.0);
        let u = [0, 1].map(|i| l[i] + f64::from(rng.random_range(1..=8)) / 16.0);
        let holds = |s: [f64; 2]| is_force_closure_on_edges(&[at(&c[0], s[0]), at(&c[1], s[1])]);
        if !(holds([l[0], u[1]]) && holds([u[0], l[1]])) {
            continue;
        }
        for i in 0..=16 {
            for j in 0..=16 {
                let s = [
                    l[0] + (u[0] - l[0]) * f64::from(i) / 16.0,
                    l[1] + (u[1] - l[1]) * f64::from(j) / 16.0,
                ];
                if !holds(s) {
                    found = Some((c, l, u, s));
                    break 'search;
                }
            }
        }
    }
    let (c, l, u, s) = found.expect("such a box exists on a small grid");
    assert_eq!(
        box_is_force_closure(&c, &l, &u),
        Ok(false),
        "{c:?} {l:?} {u:?} {s:?}"
    );
}

#[test]
fn boxes_that_are_not_boxes_are_errors() {
    let f = Friction::new(0.5).unwrap();
    let c = [
        EdgeContact::new([0.0, 0.0], [1.0, 0.0], 0.5, f).unwrap(),
        EdgeContact::new([1.0, 1.0], [0.0, 1.0], 0.5, f).unwrap(),
    ];
    assert_eq!(
        box_is_force_closure(&c, &[0.1], &[0.2, 0.3]),
        Err(BoxError::Dimensions {
            contacts: 2,
            lower: 1,
            upper: 2
        })
    );
    assert_eq!(
        box_is_force_closure(&c, &[0.1, 0.6], &[0.2, 0.5]),
        Err(BoxError::Bounds { contact: 2 })
    );
    assert_eq!(
        box_is_force_closure(&c, &[-0.1, 0.1], &[0.2, 0.5]),
        Err(BoxError::Bounds { contact: 1 })
    );
}
