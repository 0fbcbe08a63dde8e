//! The witness check against certificates that must fail it.

use forceclosure::{analyze_cones, Contact, Friction, FrictionCone};
use forceclosure_reference::{check_equilibrium, salisbury_roth, wrenches, Exact};

fn frictionless(p: [f64; 2], n: [f64; 2]) -> FrictionCone {
    FrictionCone::new(Contact::new(p, n).unwrap(), Friction::new(0.0).unwrap())
}

/// Two opposed frictionless fingers: every weight 1 balances their four edge wrenches,
/// yet the grasp only resists forces along one line. A check of the weights alone would
/// accept it as proof of force closure.
#[test]
fn a_balanced_combination_of_rank_one_is_no_certificate() {
    let pinch = [
        frictionless([-1.0, 0.0], [1.0, 0.0]),
        frictionless([1.0, 0.0], [-1.0, 0.0]),
    ];
    let ws = wrenches(&pinch);
    let ones: Vec<Exact> = (0..ws.len()).map(|_| Exact::from_f64(1.0)).collect();
    for spanning in [[0, 1, 2], [0, 2, 3], [1, 2, 3]] {
        let e = check_equilibrium(&ws, &ones, spanning).unwrap_err();
        assert!(e.contains("linearly dependent"), "{e}");
    }
    assert!(!salisbury_roth(&pinch));
    assert!(!analyze_cones(&pinch).force_closure);
}

/// A force-closure grasp's own certificate passes, and fails once its spanning triple is
/// replaced by a dependent one or one of its weights is made zero.
#[test]
fn a_real_certificate_passes_and_its_damaged_copies_fail() {
    let cones = [
        FrictionCone::new(
            Contact::new([0.0, -1.0], [0.0, 1.0]).unwrap(),
            Friction::new(0.3).unwrap(),
        ),
        FrictionCone::new(
            Contact::new([1.0, 1.0], [-1.0, -1.0]).unwrap(),
            Friction::new(0.3).unwrap(),
        ),
        FrictionCone::new(
            Contact::new([-1.0, 1.0], [1.0, -1.0]).unwrap(),
            Friction::new(0.3).unwrap(),
        ),
    ];
    let a = analyze_cones(&cones);
    let forceclosure::analysis::Witness::Equilibrium(eq) = &a.witness else {
        panic!("force closure expected");
    };
    let ws = wrenches(&cones);
    let weights: Vec<Exact> = eq.exact_weights().iter().map(Exact::from).collect();
    let spanning = eq.spanning_edges().map(|e| e.index());
    assert_eq!(check_equilibrium(&ws, &weights, spanning), Ok(()));
    assert!(check_equilibrium(&ws, &weights, [spanning[0], spanning[0], spanning[1]]).is_err());
    let mut zeroed = weights.clone();
    zeroed[3] = Exact::from_f64(0.0);
    assert!(check_equilibrium(&ws, &zeroed, spanning).is_err());
}
