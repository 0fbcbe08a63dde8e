//! The three-finger decision in floating point: the straight-line [`kernel`] (one grasp)
//! and its two-grasp form ([`pair`]) give the twenty wrench-determinant signs as a
//! [`SignMask`] and read the verdict off it; when they decline, the per-grasp filter of
//! [`filtered`] tries Proposition 3 on the dual segments. Whatever none of them can
//! certify goes to the exact d-finger path of [`crate::closure`].

mod filtered;
mod kernel;
mod mask;
mod pair;

use crate::contact::FrictionCone;
use crate::contact::Side;
use crate::predicates::wrench_orientation_of_a_small_determinant;
use crate::predicates::{wrench_orientation, ConeEdge, Sign};
use filtered::{proposition_3_filtered, segment_signs, FilteredWrenches};
pub(crate) use kernel::three_finger_det_signs;
use kernel::three_finger_det_signs_each;
pub(crate) use mask::SignMask;
use pair::three_finger_det_signs_pair;

/// The three-finger decision in floating point alone, when every sign it needs is
/// certified by the filter; `None` sends the grasp to the exact path.
///
/// Almost every grasp is decided by the straight-line kernel: the signs of the twenty
/// wrench determinants under static bounds ([`three_finger_det_signs`]), read
/// by the sign-split test on the fifteen lines ([`SignMask::is_force_closure`]). The rest
/// (a frictionless contact, an input out of the filter's range, a determinant small next
/// to the grasp's scale) go on to [`three_fingers_beyond_the_kernel`]: the twenty signs
/// under bounds of their own, then Proposition 3 on the dual segments, with Section V's
/// moved origin when a cone holds the coordinate origin.
///
/// Any zero or uncertain sign (degenerate or near-degenerate input) returns `None`: the
/// general exact path then decides.
#[inline(always)]
pub(crate) fn three_fingers_filtered(cones: &[FrictionCone; 3]) -> Option<bool> {
    if let Some(mask) = three_finger_det_signs(cones) {
        return Some(mask.is_force_closure());
    }
    three_fingers_beyond_the_kernel(cones)
}

/// The verdict of a grasp at a change of verdict (as minimal friction asks about), where
/// one or two of the twenty determinants are small: the kernel's certified signs in its one
/// pass, and each sign it could not certify exactly ([`wrench_orientation`], its filter
/// first), then the sign-split test, whose verdict is exact once every sign is. `None`
/// when the kernel cannot run (inputs out of its range, a frictionless contact) or a
/// determinant is zero.
///
/// When exactly one sign was uncertain and the double-double stage decided it, that
/// determinant's bit in [`SignMask`] order and its estimated value come with the verdict
/// ([`NearAChange::small`]): how far the grasp is from the change, for the search's next
/// step.
pub(crate) fn three_fingers_near_a_change(cones: &[FrictionCone; 3]) -> Option<NearAChange> {
    let (mask, certain) = three_finger_det_signs_each(cones)?;
    let mut positive = mask.positive_bits();
    let mut uncertain = !certain & ((1 << 20) - 1);
    let alone = uncertain.count_ones() == 1;
    let mut small = None;
    while uncertain != 0 {
        let bit = uncertain.trailing_zeros();
        uncertain &= uncertain - 1;
        let edge = |e: usize| ConeEdge {
            cone: &cones[e / 2],
            side: Side::BOTH[e % 2],
        };
        let [i, j, k] = SignMask::TRIPLES[bit as usize];
        let (sign, value) = wrench_orientation_of_a_small_determinant(edge(i), edge(j), edge(k));
        match sign {
            Sign::Positive => positive |= 1 << bit,
            Sign::Negative => positive &= !(1 << bit),
            Sign::Zero => return None,
        }
        if alone {
            small = value.map(|v| (bit as usize, v));
        }
    }
    Some(NearAChange {
        force_closure: SignMask::from_positive_bits(positive).is_force_closure(),
        small,
    })
}

/// [`three_fingers_near_a_change`]'s answer.
pub(crate) struct NearAChange {
    /// The verdict, exact.
    pub(crate) force_closure: bool,
    /// The one determinant the kernel could not certify, by its bit, and its
    /// double-double estimate (not certified; `None` when another stage decided it or
    /// more than one was uncertain).
    pub(crate) small: Option<(usize, f64)>,
}

/// [`three_fingers_filtered`] of two grasps at once, for the batch API: the same verdicts,
/// with the kernel's signs of both from one pass ([`pair`]).
#[inline]
pub(crate) fn three_fingers_filtered_pair(
    first: &[FrictionCone; 3],
    second: &[FrictionCone; 3],
) -> [Option<bool>; 2] {
    let [a, b] = three_finger_det_signs_pair(first, second);
    let verdict = |cones, signs: Option<SignMask>| match signs {
        Some(mask) => Some(mask.is_force_closure()),
        None => three_fingers_filtered_alone(cones),
    };
    [verdict(first, a), verdict(second, b)]
}

/// [`three_fingers_filtered`] out of line, for the pair's rare grasps the kernel could not
/// certify (it is inlined into [`crate::is_force_closure_cones`], the common case).
#[cold]
#[inline(never)]
fn three_fingers_filtered_alone(cones: &[FrictionCone; 3]) -> Option<bool> {
    three_fingers_filtered(cones)
}

/// [`three_fingers_filtered`] once the straight-line kernel could not certify every sign:
/// rare, and kept out of line so that the kernel's caller stays small.
#[cold]
#[inline(never)]
fn three_fingers_beyond_the_kernel(cones: &[FrictionCone; 3]) -> Option<bool> {
    if cones.iter().all(|k| k.mu() == 0.0) {
        // Three frictionless contacts give three wrenches, and three vectors never
        // positively span R^3. (The kernel declines every frictionless contact.)
        return Some(false);
    }
    let w = FilteredWrenches::new(cones)?;
    if let Some(mask) = twenty_signs_one_by_one(&w, cones) {
        return Some(mask.is_force_closure());
    }
    let mut moments = [Sign::Zero; 6];
    for (i, s) in moments.iter_mut().enumerate() {
        *s = w.moment_sign(i)?;
    }
    if let Some(sign) = segment_signs(&moments) {
        return proposition_3_filtered(&w, sign);
    }
    // A cone contains the origin (or an edge line passes through it). Section V's idea,
    // cheaply: a point just beside an apex, along the contact's tangent, lies outside that
    // cone and, unless the apex is inside another cone, outside all of them. Any origin
    // is correct (the verdict does not depend on it); these are merely likely ones.
    for o in w.apex_side_points() {
        let mut about = [Sign::Zero; 6];
        let mut certified = true;
        for (i, s) in about.iter_mut().enumerate() {
            match w.moment_sign_about(i, o) {
                Some(v) => *s = v,
                None => {
                    certified = false;
                    break;
                }
            }
        }
        if let Some(sign) = certified.then(|| segment_signs(&about)).flatten() {
            return proposition_3_filtered(&w, sign);
        }
    }
    // An edge line through the origin, or a cone holding it with no nearby origin
    // certified: the exact path decides (its own filter first, about an origin off every
    // edge line).
    None
}

/// The twenty signs of [`three_finger_det_signs`] with a bound of its own for
/// each: the kernel bounds them by the grasp's largest magnitudes, which declines
/// determinants that are small only next to the grasp's scale. The paired determinants
/// are again the moments about the contact point (`det[w_c+; w_c-; w_k] = -2 mu_c |n_c|^2
/// m_k(c)`, so they need friction at `c`); `None` unless all twenty are certified nonzero.
fn twenty_signs_one_by_one(w: &FilteredWrenches, cones: &[FrictionCone; 3]) -> Option<SignMask> {
    if cones.iter().any(|k| k.mu() == 0.0) {
        return None;
    }
    let mut positive = 0;
    for i in 0..6 {
        for j in i + 1..6 {
            for k in j + 1..6 {
                let filtered = if i / 2 == j / 2 {
                    w.moment_sign_about(k, w.point(i / 2)).map(Sign::flip)
                } else if j / 2 == k / 2 {
                    w.moment_sign_about(i, w.point(j / 2)).map(Sign::flip)
                } else {
                    w.det_sign(i, j, k)
                };
                // A sign the filter cannot certify (a grasp near a change of verdict, as
                // minimal friction asks about): that one determinant exactly, the other
                // nineteen as they are, rather than the whole exact path.
                let sign = filtered.unwrap_or_else(|| {
                    let edge = |e: usize| ConeEdge {
                        cone: &cones[e / 2],
                        side: Side::BOTH[e % 2],
                    };
                    wrench_orientation(edge(i), edge(j), edge(k))
                });
                match sign {
                    Sign::Positive => positive |= 1 << SignMask::bit(i, j, k),
                    Sign::Negative => {}
                    Sign::Zero => return None,
                }
            }
        }
    }
    Some(SignMask::from_positive_bits(positive))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{assert_signs_are_exact, grasp_near_an_edge_line};

    /// Grasps with a contact just off another contact's edge line, where the kernel's
    /// shared bound is coarse: the signs certified one by one must be exact, and must
    /// include grasps the kernel declined.
    #[test]
    fn signs_one_by_one_are_exact_and_go_past_the_kernel() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let (mut past_the_kernel, mut certified) = (0, 0);
        for _ in 0..3000 {
            let cones = grasp_near_an_edge_line(&mut rng, 30..60);
            let w = FilteredWrenches::new(&cones).expect("in range");
            if let Some(mask) = twenty_signs_one_by_one(&w, &cones) {
                certified += 1;
                assert_signs_are_exact(&cones, mask);
                if three_finger_det_signs(&cones).is_none() {
                    past_the_kernel += 1;
                }
            }
        }
        assert!(
            certified > 1000 && past_the_kernel > 20,
            "{certified} {past_the_kernel}"
        );
    }
}
