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
