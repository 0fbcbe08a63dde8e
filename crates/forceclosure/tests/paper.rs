//! Named tests for each part of the paper and each degenerate case. Every verdict is also
//! checked against the independent reference, and every witness exactly.

mod common;

use forceclosure::analysis::{Condition, Method, Witness};
use forceclosure::dual::{double_cone_contains, DualPoint, DualSegment};
use forceclosure::origin::{outside_all_cones, section_v, SectionV};
use forceclosure::predicates::Sign;
use forceclosure::{
    analyze, is_force_closure, Contact, Field, Friction, FrictionCone, Grasp, InputError, Point,
    Side,
};
use forceclosure_reference::{self as reference, Exact};

fn grasp(mu: f64, c: [[f64; 4]; 3]) -> Grasp {
    Grasp::from_values(mu, c).expect("valid grasp")
}

/// The verdict, after checking it against the reference, `analyze`, and the witness.
fn verdict(g: &Grasp) -> bool {
    let v = is_force_closure(g);
    assert_eq!(
        v,
        reference::salisbury_roth(g.cones()),
        "reference disagrees on {g:?}"
    );
    let a = analyze(g);
    assert_eq!(a.force_closure, v, "analyze disagrees on {g:?}");
    common::check_witness(g.cones(), &a).unwrap();
    v
}

const TRIANGLE: [[f64; 4]; 3] = [
    [0.0, -1.0, 0.0, 1.0],
    [1.0, 1.0, -1.0, -1.0],
    [-1.0, 1.0, 1.0, -1.0],
];
/// The triangle moved so no cone contains the coordinate origin.
const TRIANGLE_AWAY: [[f64; 4]; 3] = [
    [10.0, 2.0, 0.0, 1.0],
    [11.0, 4.0, -1.0, -1.0],
    [9.0, 4.0, 1.0, -1.0],
];

fn cone(x: f64, y: f64, nx: f64, ny: f64, mu: f64) -> FrictionCone {
    FrictionCone::new(
        Contact::new([x, y], [nx, ny]).unwrap(),
        Friction::new(mu).unwrap(),
    )
}

#[test]
fn definition_4_dual_point_of_a_line() {
    // The line y = 3 carrying a force along +x: a x + b y = 1 with (a, b) = (0, 1/3); it
    // turns clockwise about the origin.
    let k = cone(2.0, 3.0, 1.0, 0.0, 0.0);
    let d = DualPoint::of_edge(&k, 0, Side::Plus, Point::ORIGIN);
    assert_eq!(d.sign, Sign::Negative);
    assert_eq!(d.coordinates, Some(Point::new(0.0, 1.0 / 3.0)));
    // A line through the origin has no dual point.
    let k = cone(2.0, 2.0, 1.0, 1.0, 0.0);
    let d = DualPoint::of_edge(&k, 0, Side::Plus, Point::ORIGIN);
    assert_eq!((d.sign, d.coordinates), (Sign::Zero, None));
}

#[test]
fn lemma_2_cone_becomes_a_segment_of_one_sign() {
    let k = cone(2.0, 0.0, 0.0, 1.0, 0.5);
    let s = DualSegment::of_cone(&k, 0, Point::ORIGIN).expect("origin outside the cone");
    assert_eq!(s.sign, Sign::Positive);
    assert_eq!(s.ends[0].coordinates, Some(Point::new(0.5, 0.25)));
    assert_eq!(s.ends[1].coordinates, Some(Point::new(0.5, -0.25)));
    // The normal force lies inside the cone: its dual point (0.5, 0) is on the segment.
    // A cone whose axis passes through the origin contains it: no segment.
    let k = cone(0.0, -1.0, 0.0, 1.0, 0.1);
    assert!(double_cone_contains(&k, Point::ORIGIN));
    assert!(DualSegment::of_cone(&k, 0, Point::ORIGIN).is_none());
    // An edge line through the origin: the closed cone contains it, Lemma 2 does not apply.
    let k = cone(1.0, 2.0, 1.0, 2.0, 0.0);
    assert!(double_cone_contains(&k, Point::ORIGIN));
    assert!(DualSegment::of_cone(&k, 0, Point::ORIGIN).is_none());
    assert!(!double_cone_contains(&k, Point::new(10.0, 0.0)));
}

#[test]
fn lemma_3_witness_forces_are_concurrent_and_positively_span() {
    let g = grasp(0.3, TRIANGLE_AWAY);
    assert!(verdict(&g));
    let a = analyze(&g);
    let Witness::Equilibrium(eq) = &a.witness else {
        panic!("no equilibrium")
    };
    // Per-contact wrenches from the exact weights, in the reference's arithmetic.
    let ws = reference::wrenches(g.cones());
    let lam: Vec<Exact> = eq.exact_weights().iter().map(common::exact).collect();
    let per_contact: Vec<[Exact; 3]> = (0..3)
        .map(|i| {
            [0, 1, 2]
                .map(|k| &(&lam[2 * i] * &ws[2 * i][k]) + &(&lam[2 * i + 1] * &ws[2 * i + 1][k]))
        })
        .collect();
    // They balance (so their lines are concurrent or parallel) ...
    for k in 0..3 {
        let s = per_contact
            .iter()
            .fold(Exact::from_f64(0.0), |acc, w| &acc + &w[k]);
        assert_eq!(s.signum(), 0);
    }
    // ... none passes through the origin, and not all turn the same way (Lemma 3 (Pb)).
    let torques: Vec<i32> = per_contact.iter().map(|w| w[2].signum()).collect();
    assert!(torques.iter().all(|&t| t != 0));
    assert!(torques.contains(&1) && torques.contains(&-1));
    // The displayed meeting point lies on each force line, up to display rounding.
    let p = eq.meeting_point.expect("three concurrent lines");
    for (k, f) in g.cones().iter().zip(&eq.forces) {
        let c = k.contact().point();
        let cross = (p.x - c.x) * f.y - (p.y - c.y) * f.x;
        assert!(
            cross.abs() < 1e-9 * (1.0 + p.x.abs() + p.y.abs()),
            "{cross}"
        );
    }
}

#[test]
fn proposition_3_holds_for_the_triangle() {
    let g = grasp(0.3, TRIANGLE_AWAY);
    let a = analyze(&g);
    assert_eq!(a.section_v, SectionV::NotNeeded);
    assert_eq!(a.method, Method::Proposition3);
    assert_eq!(a.condition, Condition::Holds);
    assert_eq!(a.segments.as_ref().map(Vec::len), Some(3));
    let signs: Vec<Sign> = a.segments.unwrap().iter().map(|s| s.sign).collect();
    assert!(signs.contains(&Sign::Positive) && signs.contains(&Sign::Negative));
    assert!(verdict(&g));
}

#[test]
fn proposition_3_condition_a_fails_when_all_signs_agree() {
    // Three tangential pushes, all counter-clockwise about the origin.
    let g = grasp(
        0.1,
        [
            [1.0, 0.0, 0.0, 1.0],
            [-1.0, 0.0, 0.0, -1.0],
            [0.0, 1.0, -1.0, 0.0],
        ],
    );
    let a = analyze(&g);
    assert_eq!(a.method, Method::Proposition3);
    assert_eq!(a.condition, Condition::AllSameSign(Sign::Positive));
    assert!(!verdict(&g));
}

#[test]
fn proposition_3_condition_b_fails_when_a_line_separates() {
    // Three fingers all pushing up: nothing resists an upward pull.
    let g = grasp(
        0.1,
        [
            [2.0, -1.0, 0.0, 1.0],
            [-2.0, -1.0, 0.0, 1.0],
            [0.5, -1.0, 0.0, 1.0],
        ],
    );
    let a = analyze(&g);
    assert_eq!(a.method, Method::Proposition3);
    assert!(
        matches!(a.condition, Condition::Separated { .. }),
        "{:?}",
        a.condition
    );
    assert!(!verdict(&g));
}

#[test]
fn section_v_moves_the_origin_out_of_the_cones() {
    let g = grasp(0.3, TRIANGLE);
    match section_v(g.cones()) {
        SectionV::Moved {
            containing,
            origin,
            direction,
            apex,
        } => {
            assert!(containing.contains(&0));
            assert!(outside_all_cones(g.cones(), origin));
            assert!(forceclosure::origin::is_free_direction(
                g.cones(),
                direction
            ));
            assert!(apex < 3);
        }
        other => panic!("{other:?}"),
    }
    let a = analyze(&g);
    assert_eq!(a.method, Method::Proposition3);
    assert!(verdict(&g));
}

#[test]
fn section_v_limit_when_orientation_intervals_cover_every_direction() {
    // Half-angle atan(2) ~ 63 degrees, normals at 90, 30 and 150 degrees: the intervals
    // cover the whole circle of orientations, and the first cone contains the origin.
    let s = 3f64.sqrt();
    let g = grasp(
        2.0,
        [[0.0, -1.0, 0.0, 1.0], [-s, 1.0, s, 1.0], [s, 1.0, -s, 1.0]],
    );
    assert!(matches!(
        section_v(g.cones()),
        SectionV::OrientationsCoverAllDirections { .. }
    ));
    let a = analyze(&g);
    assert_eq!(a.method, Method::SignSplit);
    assert!(verdict(&g));
}

#[test]
fn frictionless_three_fingers_are_never_force_closure() {
    for mu in [0.0, -0.0] {
        assert!(!verdict(&grasp(mu, TRIANGLE)));
        assert!(!verdict(&grasp(mu, TRIANGLE_AWAY)));
    }
}

#[test]
fn equilibrium_only_on_cone_edges_is_not_force_closure() {
    // Two fingers facing each other along the x axis. At mu = 0 they balance along their
    // normals, which are the cone edges: equilibrium, but marginal. Any friction makes
    // the pinch (with the third finger) force closure.
    let c = [
        [-1.0, 0.0, 1.0, 0.0],
        [1.0, 0.0, -1.0, 0.0],
        [0.0, 1.0, 0.0, -1.0],
    ];
    assert!(!verdict(&grasp(0.0, c)));
    assert!(verdict(&grasp(0.25, c)));
    // The segment between the contacts exactly along a cone edge of each (mu = 1, normals
    // at 45 degrees): Nguyen's condition fails strictly, and a third finger at the first
    // contact adds nothing.
    let edge = [
        [-1.0, 0.0, 1.0, 1.0],
        [1.0, 0.0, -1.0, -1.0],
        [-1.0, 0.0, 1.0, 1.0],
    ];
    assert!(!verdict(&grasp(1.0, edge)));
    assert!(verdict(&grasp(1.25, edge)));
}

#[test]
fn coincident_contacts() {
    let c = [[1.0, 2.0, 0.0, -1.0]; 3];
    assert!(!verdict(&grasp(0.5, c)));
    let a = analyze(&grasp(0.5, c));
    assert!(matches!(
        a.condition,
        Condition::Separated { .. } | Condition::Collinear | Condition::AllSameSign(_)
    ));
}

#[test]
fn collinear_contacts_with_parallel_normals() {
    let g = grasp(
        0.5,
        [
            [0.0, 0.0, 0.0, 1.0],
            [1.0, 0.0, 0.0, 1.0],
            [2.0, 0.0, 0.0, 1.0],
        ],
    );
    assert!(!verdict(&g));
}

#[test]
fn parallel_opposed_normals_pinch() {
    // Normals parallel, two opposed: with friction the pinch holds.
    let g = grasp(
        0.5,
        [
            [0.0, -1.0, 0.0, 1.0],
            [0.0, 1.0, 0.0, -1.0],
            [3.0, 1.0, 0.0, -1.0],
        ],
    );
    assert!(verdict(&g));
}

#[test]
fn contact_at_the_origin() {
    let g = grasp(
        0.4,
        [
            [0.0, 0.0, 0.0, 1.0],
            [1.0, 2.0, -1.0, -1.0],
            [-1.0, 2.0, 1.0, -1.0],
        ],
    );
    assert!(double_cone_contains(&g.cones()[0], Point::ORIGIN));
    verdict(&g);
}

#[test]
fn edge_line_through_the_origin() {
    // mu = 1, normal (1, 1) at (0, -1): e- = (2, 0)... choose the contact so that e+ = (0, 2)
    // points straight at the origin.
    let g = grasp(
        1.0,
        [
            [0.0, -1.0, 1.0, 1.0],
            [2.0, 2.0, -1.0, -1.0],
            [-2.0, 2.0, 1.0, -1.0],
        ],
    );
    let d = DualPoint::of_edge(&g.cones()[0], 0, Side::Plus, Point::ORIGIN);
    assert_eq!(d.sign, Sign::Zero);
    verdict(&g);
}

#[test]
fn zero_torques_all_contacts_at_the_origin() {
    let g = grasp(
        1.0,
        [
            [0.0, 0.0, 1.0, 0.0],
            [0.0, 0.0, -1.0, 0.0],
            [0.0, 0.0, 0.0, 1.0],
        ],
    );
    // Every force passes through one point: no torque can be resisted.
    assert!(!verdict(&g));
}

#[test]
fn antipodal_pair_with_friction_is_force_closure_whatever_the_third() {
    for third in [
        [5.0, 5.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-1.0, 0.0, 1.0, 0.0],
    ] {
        let g = grasp(0.5, [[-1.0, 0.0, 1.0, 0.0], [1.0, 0.0, -1.0, 0.0], third]);
        assert!(verdict(&g));
    }
}

#[test]
fn subnormal_and_huge_scales_keep_the_verdict() {
    for k in [-1070, -600, -64, 64, 600, 1000] {
        // 2^k in two halves: powi(2.0, -1070) alone underflows to zero.
        let s = f64::powi(2.0, k / 2) * f64::powi(2.0, k - k / 2);
        assert!(s > 0.0 && s.is_finite());
        let scaled = TRIANGLE_AWAY.map(|[x, y, nx, ny]| [x * s, y * s, nx, ny]);
        assert!(verdict(&grasp(0.3, scaled)), "scale 2^{k}");
        assert!(!verdict(&grasp(0.0, scaled)), "scale 2^{k}");
    }
}

#[test]
fn invalid_input_names_the_contact_and_field() {
    let mut c = TRIANGLE;
    c[1][3] = f64::NAN;
    let e = Grasp::from_values(0.5, c).unwrap_err();
    assert_eq!(
        e.location().map(|l| (l.contact, l.field)),
        Some((Some(2), Field::NormalY))
    );
    assert_eq!(e.to_string(), "contact 2, normal y (n2y): is NaN");
    let mut c = TRIANGLE;
    c[2][0] = f64::NEG_INFINITY;
    assert_eq!(
        Grasp::from_values(0.5, c).unwrap_err().to_string(),
        "contact 3, point x (p3x): is infinite (-inf)"
    );
    let mut c = TRIANGLE;
    c[0][2] = -0.0;
    c[0][3] = 0.0;
    assert!(matches!(
        Grasp::from_values(0.5, c),
        Err(InputError::ZeroNormal {
            contact: Some(1),
            ..
        })
    ));
    assert!(matches!(
        Grasp::from_values(-1e-300, TRIANGLE),
        Err(InputError::NegativeFriction { .. })
    ));
    assert!(matches!(
        Grasp::from_values(f64::NAN, TRIANGLE),
        Err(InputError::NotANumber { .. })
    ));
    assert!(matches!(
        Grasp::from_values(f64::INFINITY, TRIANGLE),
        Err(InputError::Infinite { .. })
    ));
    assert!(Grasp::from_values(-0.0, TRIANGLE).is_ok());
    assert!(Grasp::from_values(f64::MAX, TRIANGLE).is_ok());
}
