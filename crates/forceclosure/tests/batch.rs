//! The batch API against one `is_force_closure` call a grasp, on grasps of every stress
//! family: in order, whatever the length, the pairing and the thread count. (The stress
//! test holds the batch verdicts to the Salisbury-Roth reference as well.)

mod common;

use forceclosure::sampling::stress;
use forceclosure::{batch, is_force_closure, Grasp};
use rand::SeedableRng;

fn grasps(n: usize, seed: u64) -> Vec<Grasp> {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let (_, (mu, cs)) = stress::any_grasp(&mut rng, 3);
        if let Ok(g) = Grasp::from_values(mu, [cs[0], cs[1], cs[2]]) {
            out.push(g);
        }
    }
    out
}

#[test]
fn every_batch_form_gives_each_grasps_own_verdict_in_order() {
    let all = grasps(20_001, 41);
    let one_by_one: Vec<bool> = all.iter().map(is_force_closure).collect();
    let closure = one_by_one.iter().filter(|&&v| v).count();
    assert!(closure > 1000 && closure < all.len() - 1000, "{closure}");
    assert_eq!(batch::is_force_closure_all(&all), one_by_one);
    assert_eq!(batch::par_is_force_closure_all(&all), one_by_one);
    assert_eq!(batch::verdicts(&all).collect::<Vec<_>>(), one_by_one);
    // Every short length and start, so each grasp meets other partners and the odd one
    // out at the end.
    for start in 0..4 {
        for len in 0..9 {
            let part = &all[start..start + len];
            let expected = &one_by_one[start..start + len];
            assert_eq!(batch::is_force_closure_all(part), expected);
            assert_eq!(batch::par_is_force_closure_all(part), expected);
            assert_eq!(batch::verdicts(part).collect::<Vec<_>>(), expected);
        }
    }
}

#[test]
fn the_stream_reads_at_most_one_grasp_ahead() {
    let all = grasps(5, 42);
    let taken = std::cell::Cell::new(0);
    let counted = all.iter().inspect(|_| taken.set(taken.get() + 1));
    let mut verdicts = batch::verdicts(counted);
    assert_eq!(verdicts.next(), Some(is_force_closure(&all[0])));
    assert_eq!(taken.get(), 2);
    assert_eq!(verdicts.next(), Some(is_force_closure(&all[1])));
    assert_eq!(taken.get(), 2);
    assert_eq!(verdicts.next(), Some(is_force_closure(&all[2])));
    assert_eq!(taken.get(), 4);
}

/// Grasps of 2 to 6 fingers, as vectors of cones, interleaved with three-finger ones so
/// that pairs of every kind meet: each gets `is_force_closure_cones`'s verdict.
#[test]
fn batches_of_mixed_finger_counts_give_each_grasps_own_verdict() {
    use forceclosure::{is_force_closure_cones, Contact, Friction, FrictionCone};
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(43);
    let mut all: Vec<Vec<FrictionCone>> = Vec::new();
    while all.len() < 3000 {
        let fingers = [2, 3, 3, 4, 5, 6][all.len() % 6];
        let (_, (mu, cs)) = stress::any_grasp(&mut rng, fingers);
        let cones: Result<Vec<FrictionCone>, _> = cs
            .iter()
            .map(|&[x, y, nx, ny]| {
                Ok::<_, forceclosure::InputError>(FrictionCone::new(
                    Contact::new([x, y], [nx, ny])?,
                    Friction::new(mu)?,
                ))
            })
            .collect();
        if let Ok(cones) = cones {
            all.push(cones);
        }
    }
    let one_by_one: Vec<bool> = all.iter().map(|k| is_force_closure_cones(k)).collect();
    let closure = one_by_one.iter().filter(|&&v| v).count();
    assert!(closure > 300 && closure < all.len() - 300, "{closure}");
    assert_eq!(batch::is_force_closure_all(&all), one_by_one);
    assert_eq!(batch::par_is_force_closure_all(&all), one_by_one);
    assert_eq!(batch::verdicts(&all).collect::<Vec<_>>(), one_by_one);
}

/// Raw values in every friction layout, with invalid values planted at random (NaN,
/// infinities, zero normals, negative and `-0.0` coefficients): each run of verdicts is
/// each grasp's own, and the error is the lowest invalid grasp's, as `cones_from_values`
/// words it.
#[test]
fn value_batches_give_each_grasps_verdict_or_the_first_invalid_one() {
    use forceclosure::batch::{FrictionLayout, ValueBatch};
    use forceclosure::{cones_from_values, is_force_closure_cones, FrictionCone};
    use rand::Rng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(77);
    let poison = [
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        0.0,
        -0.0,
        -1.0,
        -0.0,
    ];
    let mut checked = (0usize, 0usize);
    for round in 0..400 {
        let d = [3, 3, 3, 1, 2, 4, 5][round % 7];
        let n = rng.random_range(0..700);
        let layout = FrictionLayout {
            per_grasp: rng.random_bool(0.5),
            per_contact: rng.random_bool(0.5),
        };
        let mut contacts = Vec::with_capacity(4 * d * n);
        for _ in 0..n {
            let (_, (_, cs)) = stress::any_grasp(&mut rng, d);
            for c in cs.iter().take(d) {
                contacts.extend_from_slice(c);
            }
        }
        contacts.resize(4 * d * n, 1.0);
        let rows = if layout.per_grasp { n } else { 1 };
        let cols = if layout.per_contact { d } else { 1 };
        let mut mu: Vec<f64> = (0..rows * cols)
            .map(|_| rng.random_range(0.0..1.2))
            .collect();
        // Invalid values planted in a third of the rounds (a zero in a normal zeroes the
        // whole normal).
        if round % 3 == 0 && n > 0 {
            for _ in 0..rng.random_range(1..4) {
                let v = poison[rng.random_range(0..poison.len())];
                if rng.random_bool(0.7) && !contacts.is_empty() {
                    let at = rng.random_range(0..contacts.len());
                    contacts[at] = v;
                    if v == 0.0 && at % 4 >= 2 {
                        let other = at - at % 4 + (5 - at % 4);
                        contacts[other] = 0.0; // a zero normal
                    }
                } else if !mu.is_empty() {
                    let at = rng.random_range(0..mu.len());
                    mu[at] = v;
                }
            }
        }
        let batch = ValueBatch::new(&contacts, d, &mu, layout).unwrap();
        assert_eq!(batch.len(), n);
        let expected: Vec<Result<bool, String>> = (0..n)
            .map(|i| {
                let values: Vec<[f64; 4]> = contacts[4 * d * i..4 * d * (i + 1)]
                    .chunks_exact(4)
                    .map(|c| [c[0], c[1], c[2], c[3]])
                    .collect();
                let row = if layout.per_grasp { i } else { 0 };
                cones_from_values::<Vec<FrictionCone>>(&values, &mu[row * cols..(row + 1) * cols])
                    .map(|c| is_force_closure_cones(&c))
                    .map_err(|e| e.to_string())
            })
            .collect();
        // The whole batch, and a window of it.
        for (first, len) in [(0, n), (n / 3, n / 2)] {
            let mut out = vec![false; len];
            let window = &expected[first..first + len];
            match window.iter().position(Result::is_err) {
                None => {
                    batch.is_force_closure_into(first, &mut out).unwrap();
                    let want: Vec<bool> = window.iter().map(|r| *r.as_ref().unwrap()).collect();
                    assert_eq!(out, want, "round {round}");
                    checked.0 += len;
                }
                Some(bad) => {
                    let e = batch.is_force_closure_into(first, &mut out).unwrap_err();
                    assert_eq!(e.index, first + bad, "round {round}");
                    assert_eq!(Err(e.error.to_string()), window[bad].clone().map(|_| ()));
                    checked.1 += 1;
                }
            }
        }
    }
    assert!(checked.0 > 50_000 && checked.1 > 100, "{checked:?}");
}

#[test]
fn value_batches_refuse_numbers_that_are_not_whole_grasps() {
    use forceclosure::batch::{FrictionLayout, ValueBatch};
    let shared = FrictionLayout {
        per_grasp: false,
        per_contact: false,
    };
    let e = ValueBatch::new(&[0.0; 10], 3, &[0.5], shared).unwrap_err();
    assert_eq!(
        e.to_string(),
        "10 contact values are not whole grasps of 3 contacts of 4 values"
    );
    assert!(ValueBatch::new(&[0.0; 12], 0, &[0.5], shared).is_err());
    let per = FrictionLayout {
        per_grasp: true,
        per_contact: true,
    };
    let e = ValueBatch::new(&[0.0; 24], 3, &[0.5; 5], per).unwrap_err();
    assert_eq!(
        e.to_string(),
        "expected 6 friction coefficients (2 row(s) of 3) for 2 grasps of 3 contacts, got 5"
    );
}
