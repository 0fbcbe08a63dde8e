//! The minimal friction coefficient: every bracket checked by the independent reference.

mod common;

use forceclosure::friction::{min_friction, MinFriction, NoFrictionSuffices};
use forceclosure::sampling::stress;
use forceclosure::{Contact, Friction, FrictionCone};
use forceclosure_reference as reference;
use rand::SeedableRng;

fn reference_at(contacts: &[Contact], mu: f64) -> bool {
    let f = Friction::new(mu).unwrap();
    let cones: Vec<FrictionCone> = contacts.iter().map(|&c| FrictionCone::new(c, f)).collect();
    reference::salisbury_roth(&cones)
}

#[test]
fn brackets_are_adjacent_and_certified_by_the_reference() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
    let mut seen = [0usize; 3];
    let started = std::time::Instant::now();
    let mut calls = 0;
    for i in 0..3000 {
        let d = 2 + i % 4;
        let (_, (_, cs)) = stress::any_grasp(&mut rng, d);
        let Ok(contacts) = cs
            .iter()
            .map(|c| Contact::new([c[0], c[1]], [c[2], c[3]]))
            .collect::<Result<Vec<_>, _>>()
        else {
            continue;
        };
        calls += 1;
        match min_friction(&contacts) {
            MinFriction::Bracket { lower, upper } => {
                assert_eq!(lower.next_up(), upper, "{contacts:?}");
                assert!(
                    !reference_at(&contacts, lower),
                    "force closure at the lower end: {contacts:?}"
                );
                assert!(
                    reference_at(&contacts, upper),
                    "not force closure at the upper end: {contacts:?}"
                );
                seen[0] += 1;
            }
            MinFriction::Frictionless => {
                assert!(reference_at(&contacts, 0.0));
                seen[1] += 1;
            }
            MinFriction::Never(_) => {
                assert!(!reference_at(&contacts, f64::MAX));
                seen[2] += 1;
            }
            other => panic!("{other:?}"),
        }
    }
    println!(
        "brackets {}, frictionless {}, never {}; {:.1} us per call",
        seen[0],
        seen[1],
        seen[2],
        started.elapsed().as_secs_f64() * 1e6 / calls as f64
    );
    assert!(seen[0] > 500 && seen[1] > 0 && seen[2] > 0, "{seen:?}");
}

#[test]
fn one_point_never_holds_whatever_the_friction() {
    let c = [
        Contact::new([1.0, 1.0], [1.0, 0.0]).unwrap(),
        Contact::new([1.0, 1.0], [-1.0, 0.0]).unwrap(),
    ];
    assert_eq!(
        min_friction(&c),
        MinFriction::Never(NoFrictionSuffices::HalfPlanesInsufficient)
    );
    assert_eq!(
        min_friction(&c[..1]),
        MinFriction::Never(NoFrictionSuffices::HalfPlanesInsufficient)
    );
}

#[test]
fn squeeze_at_45_degrees_needs_mu_above_one() {
    let c = [
        Contact::new([-1.0, 0.0], [1.0, 1.0]).unwrap(),
        Contact::new([1.0, 0.0], [-1.0, -1.0]).unwrap(),
    ];
    assert_eq!(
        min_friction(&c),
        MinFriction::Bracket {
            lower: 1.0,
            upper: 1.0f64.next_up()
        }
    );
}

#[test]
fn a_squeeze_almost_along_the_surface_needs_more_than_f64_holds() {
    // Two fingers pressing (0, 1) and (0, -1) at points 2^-1074 apart in y and 1 apart in
    // x: the segment between them leaves the normals at an angle whose tangent is 2^1074,
    // so force closure needs mu > 2^1074 > f64::MAX, while closed half-planes do hold it.
    let tiny = f64::from_bits(1);
    let contacts = [
        Contact::new([0.0, 0.0], [0.0, 1.0]).unwrap(),
        Contact::new([1.0, tiny], [0.0, -1.0]).unwrap(),
    ];
    assert!(!reference_at(&contacts, f64::MAX));
    assert_eq!(
        min_friction(&contacts),
        MinFriction::Never(NoFrictionSuffices::BeyondF64)
    );
    // 2^-1000 apart in y, a finite coefficient suffices again: mu* = 2^1000 exactly, where
    // the cone edges run along the segment (marginal, so not force closure).
    let near = [
        Contact::new([0.0, 0.0], [0.0, 1.0]).unwrap(),
        Contact::new([1.0, 2f64.powi(-1000)], [0.0, -1.0]).unwrap(),
    ];
    let MinFriction::Bracket { lower, upper } = min_friction(&near) else {
        panic!("a finite coefficient suffices");
    };
    assert_eq!(lower, 2f64.powi(1000));
    assert!(!reference_at(&near, lower) && reference_at(&near, upper));
}
