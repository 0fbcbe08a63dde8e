//! The predicates against the generic polynomials in exact arithmetic, the stages of the
//! evaluation on inputs made to reach each one, and the hand-written filters' rounding
//! counts against the polynomials' own.

use super::filter::Bounded;
use super::polynomials::*;
use super::polynomials::{det3, wrench};
use super::*;
use crate::contact::{FrictionCone, Point, Side};
use crate::test_support::cone;

#[test]
fn moment_is_exact_where_float_cancels() {
    // c = (1e-30 + 1, 1), n = (1, 1), mu = 0: tau = cx - cy = 1e-30-ish, but
    // 1 + 1e-30 rounds to 1 in f64: the f64 input is exactly (1, 1), tau exactly 0.
    let k = cone(1.0 + 1e-30, 1.0, 1.0, 1.0, 0.0);
    let e = ConeEdge {
        cone: &k,
        side: Side::Plus,
    };
    assert_eq!(moment_sign(e, Point::ORIGIN), Sign::Zero);
    // The next float above 1 gives a positive moment of 2^-52, certified.
    let k = cone(1.0 + f64::EPSILON, 1.0, 1.0, 1.0, 0.0);
    let e = ConeEdge {
        cone: &k,
        side: Side::Plus,
    };
    assert_eq!(moment_sign(e, Point::ORIGIN), Sign::Positive);
}

#[test]
fn subnormal_and_huge_inputs_take_the_wide_filter_or_big_integers() {
    let moment_of = |k: &FrictionCone| {
        let before = exact_evaluations();
        let e = ConeEdge {
            cone: k,
            side: Side::Plus,
        };
        let s = moment_sign(e, Point::ORIGIN);
        assert_eq!(s, moment::<Dyadic>(e, Point::ORIGIN).sign());
        (s, exact_evaluations() - before)
    };
    // The largest subnormal (52 significant bits) times 1e300: out of the plain
    // filter's range and rounded, but one well-scaled product for the wide filter.
    let k = cone(f64::from_bits(0x000f_ffff_ffff_ffff), 0.0, 0.0, 1e300, 0.0);
    assert_eq!(moment_of(&k), (Sign::Positive, 0));
    // 5e-324 * 1e300 does not round at all.
    assert_eq!(
        moment_of(&cone(5e-324, 0.0, 0.0, 1e300, 0.0)),
        (Sign::Positive, 0)
    );
    // (1 + 2^-52)(1 - 2^-52) 2^-600 - 2^-600 = -2^-704: the wide filter's one
    // coefficient cancels and rounds, so only big integers can say.
    let (a, b) = (1.0 + f64::EPSILON, 1.0 - f64::EPSILON);
    let k = cone(a * 2f64.powi(-600), 2f64.powi(-600), 1.0, b, 0.0);
    assert_eq!(moment_of(&k), (Sign::Negative, 1));
}

#[test]
fn hand_written_filters_use_the_generic_polynomials_rounding_counts() {
    let k = cone(1.5, -2.0, 0.3, 1.0, 0.7);
    let e = |side| ConeEdge { cone: &k, side };
    let (p, m) = (e(Side::Plus), e(Side::Minus));
    assert_eq!(wrench::<Bounded>(p)[2].roundings(), MOMENT_ROUNDINGS);
    let o = Point::new(0.25, 3.0);
    assert_eq!(moment::<Bounded>(p, o).roundings(), MOMENT_ABOUT_ROUNDINGS);
    assert_eq!(wrench_det::<Bounded>(p, m, p).roundings(), DET_ROUNDINGS);
    assert_eq!(
        dual_turn_numerator::<Bounded>([p, m, p, m], o).roundings(),
        ABOUT_TURN_ROUNDINGS
    );
    assert_eq!(
        det3(
            &wrench_about::<Bounded>(p, o),
            &wrench_about(m, o),
            &wrench_about(p, o)
        )
        .roundings(),
        ABOUT_DET_ROUNDINGS
    );
    assert_eq!(
        dual_coordinate_difference::<Bounded>(p, m, o, Axis::X).roundings(),
        9
    );
}

/// `wrench_orientation` factors paired determinants and moves the origin to a contact;
/// the cofactor expansion about the coordinate origin, in big integers, is the
/// reference.
#[test]
fn orientation_agrees_with_the_cofactor_determinant() {
    use rand::{Rng, SeedableRng};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
    let mut signs = [0usize; 3];
    for round in 0..3000 {
        // Integer grids make edges pass through contacts often; far-off coincident
        // contacts (the data set's `scale` class) make whole determinants vanish.
        let grid = round % 3 == 0;
        let mut r = |s: f64| {
            let x: f64 = rng.random_range(-3.0..3.0);
            if grid {
                x.round() * s
            } else {
                x * s
            }
        };
        let mu = [0.0, 0.5, 2f64.powi(-1070), 1.25][round % 4];
        let far = if round % 3 == 1 { 1e158 } else { 1.0 };
        let (x, y) = (r(far), r(far));
        let cones = [
            cone(x, y, r(1.0) + 7.0, r(1.0), mu),
            cone(r(1.0), r(1.0), r(1.0), r(1.0) + 7.0, mu),
            cone(x, y, r(1e-150), r(1e-150) - 4e-150, 0.25),
        ];
        let edges = [0, 1, 2].map(|k| {
            Side::BOTH.map(|side| ConeEdge {
                cone: &cones[k],
                side,
            })
        });
        let e = |i: usize| edges[i / 2][i % 2];
        for order in [
            [0, 1, 2],
            [1, 0, 3],
            [2, 0, 1],
            [0, 3, 1],
            [1, 1, 2],
            [0, 0, 0],
            [0, 2, 4],
            [5, 1, 3],
            [4, 0, 5],
        ] {
            let [a, b, c] = order.map(e);
            let exact = wrench_det::<Dyadic>(a, b, c).sign();
            assert_eq!(wrench_orientation(a, b, c), exact, "{cones:?} {order:?}");
            signs[exact as usize] += 1;
        }
    }
    assert!(signs.iter().all(|&n| n > 2000), "{signs:?}");
}

#[test]
fn cancelled_zeros_on_integer_grids_need_no_big_integers() {
    // Two edges through (1, 2) and (2, 4) along (1, 2): both lines pass through the
    // origin, a zero the error bound cannot certify (1 * 2 - 2 * 1 cancels).
    let k = cone(1.0, 2.0, 1.0, 2.0, 0.0);
    let e = ConeEdge {
        cone: &k,
        side: Side::Plus,
    };
    let before = exact_evaluations();
    assert_eq!(moment_sign(e, Point::ORIGIN), Sign::Zero);
    assert_eq!(exact_evaluations(), before);
}
