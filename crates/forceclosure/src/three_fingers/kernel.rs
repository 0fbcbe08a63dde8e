//! The straight-line kernel: the signs of all twenty wrench determinants of a
//! three-finger grasp in one pass of `f64` vector arithmetic under static error bounds,
//! or `None` when one of them is not certified.

use super::mask::SignMask;
use crate::contact::{extent, FrictionCone};
use crate::predicates::filter;
use crate::predicates::polynomials::MOMENT_ABOUT_ROUNDINGS;
use ::wide::f64x2;

/// The inputs of a three-finger grasp as `[x, y, nx, ny, mu]` per contact, as given when
/// every value is in the filter's range, else with the points scaled by one power of two
/// and each normal by its own so that the largest coordinate lies in `[1, 2)`; `None` when
/// a value is out of range even so (see [`FilteredWrenches::new`]).
#[inline(always)]
pub(super) fn scaled_inputs(cones: &[FrictionCone; 3]) -> Option<[[f64; 5]; 3]> {
    let raw = kernel_inputs(cones);
    if all_in_range(&raw) {
        Some(raw)
    } else {
        rescaled_inputs(cones, raw)
    }
}

/// Whether the inputs of [`three_finger_det_signs`] can be used as given: every value in
/// the filter's range and every contact with friction (a frictionless contact's two
/// edges coincide, and four determinants vanish). The friction coefficients are tested
/// without zero, so that frictionless contacts share the out-of-range branch instead of
/// taking one of their own.
#[inline(always)]
fn usable_as_given(raw: &[[f64; 5]; 3]) -> bool {
    let mut usable = true;
    for c in raw {
        for &v in &c[..4] {
            usable &= filter::in_range(v);
        }
        usable &= filter::nonzero_in_range(c[4]);
    }
    usable
}

/// The inputs `[x, y, nx, ny, mu]` of a three-finger grasp's contacts, as given.
#[inline(always)]
pub(super) fn kernel_inputs(cones: &[FrictionCone; 3]) -> [[f64; 5]; 3] {
    cones.each_ref().map(|k| {
        let (c, n) = (k.contact().point(), k.contact().normal());
        [c.x, c.y, n.x, n.y, k.mu()]
    })
}

/// [`scaled_inputs`] for inputs out of the filter's range: rare, kept out of line.
#[cold]
#[inline(never)]
fn rescaled_inputs(cones: &[FrictionCone; 3], raw: [[f64; 5]; 3]) -> Option<[[f64; 5]; 3]> {
    let point_scale = filter::inverse_power_of_two(extent(cones))?;
    let mut out = raw;
    for c in &mut out {
        let normal_scale = filter::inverse_power_of_two(c[2].abs().max(c[3].abs()))?;
        c[0] *= point_scale;
        c[1] *= point_scale;
        c[2] *= normal_scale;
        c[3] *= normal_scale;
    }
    all_in_range(&out).then_some(out)
}

/// Whether every value is in the filter's range; all checked, without short-circuit (a
/// branch per value costs more than the check).
#[inline]
fn all_in_range(values: &[[f64; 5]; 3]) -> bool {
    let mut in_range = true;
    for c in values {
        for &v in c {
            in_range &= filter::in_range(v);
        }
    }
    in_range
}

/// The signs of all twenty determinants `det[w_i; w_j; w_k]`, `i < j < k`, of the six edge
/// wrenches of a three-finger grasp, in one straight-line pass: bit `t` of the result is
/// set when triple number `t` (see [`SignMask::bit`]) is positive. `None` unless every one of
/// them is certified nonzero (or an input is outside the filter's range).
///
/// Twelve of the twenty hold both edges of one contact `c`, and for those the wrench
/// geometry gives a shorter polynomial: the wrenches of forces through `c` are the plane
/// `(y_c, -x_c, 1) . w = 0`, so `w_c+ x w_c- = (e_c+ x e_c-) (y_c, -x_c, 1)` and
///
/// ```text
/// det[w_c+; w_c-; w_k] = (e_c+ x e_c-) ((c_k - c) x e_k) = -2 mu_c |n_c|^2 m_k(c),
/// ```
///
/// `m_k(c)` being the moment of edge `k` about the contact point `c` (degree 3, the
/// filter of [`moment_sign`] about `c`, [`MOMENT_ABOUT_ROUNDINGS`]): its sign, flipped, is
/// the determinant's, when `mu_c > 0`. The twelve share one bound: the per-moment bound
/// of [`super::filtered::FilteredWrenches::moment_sign_about`], `gamma (|x - ox| M_y + |y - oy| M_x)`, with
/// each factor replaced by its largest over the grasp (the spread `max x - min x` of the
/// contacts' coordinates, and the largest computed edge magnitudes `X`, `Y`). Rounding to
/// nearest is monotone, so each computed operation on larger operands gives a result at
/// least as large, and the shared bound is at least every moment's own: a moment above it
/// is above its own bound. (`max x - min x` is one of the differences the moments take,
/// so it stays in the filter's range.) Per-moment bounds would cost more instructions
/// than the rest of the mixed determinants' test (`bench/README.md`).
///
/// The other eight take one edge of each contact and are full determinants, under one
/// bound (a *static* filter in Shewchuk's sense): with `X`, `Y`, `T` the largest computed
/// magnitudes of the three wrench components, the exact magnitude of such a determinant
/// is at most `6 X Y T / (1 - u)^8` (six products of one entry from each column; the
/// entries' magnitudes carry 2, 2 and 4 roundings), and its error at most `gamma_13` times
/// that ([`crate::predicates::polynomials::DET_ROUNDINGS`]), below `78.1 u X Y T`. `80 u X Y T`, rounded in three products,
/// stays above it.
/// Determinants that are small next to the grasp's scale fail this test and are left to
/// the per-determinant bound of [`super::filtered::FilteredWrenches::det_sign`].
///
/// Layout: each contact's two edges are the two lanes of an `f64x2`, so every vector the
/// kernel computes holds two determinants of one kind and its sign bits (`movmskpd`)
/// are two consecutive bits of the result. The kernel is inlined into both branches of
/// the range test rather than run once on their merged inputs: the merged inputs went
/// through memory, and the whole call measured slower (`bench/README.md`).
#[inline(never)]
pub(crate) fn three_finger_det_signs(cones: &[FrictionCone; 3]) -> Option<SignMask> {
    let (mask, certain) = signs_in_range::<false>(cones)?;
    (certain == ALL_TWENTY).then_some(mask)
}

/// The kernel on a grasp's inputs, rescaled into the filter's range when they are not in
/// it (`None` when they cannot be, or for a frictionless contact out of range).
#[inline(always)]
fn signs_in_range<const EACH: bool>(cones: &[FrictionCone; 3]) -> Option<(SignMask, u32)> {
    let raw = kernel_inputs(cones);
    if all_nonzero_in_range(&raw) || usable_as_given(&raw) {
        Some(kernel_signs::<EACH>(&raw))
    } else {
        signs_of_rescaled::<EACH>(cones)
    }
}

/// Whether every input's magnitude is in `[LEAF_MIN, LEAF_BOUND)`, zero excluded: the
/// common case of [`usable_as_given`] (which also admits zero coordinates), by the
/// smallest and largest magnitudes, two vector operations a pair of values.
#[inline(always)]
fn all_nonzero_in_range(raw: &[[f64; 5]; 3]) -> bool {
    let pairs = [
        [raw[0][0], raw[0][1]],
        [raw[0][2], raw[0][3]],
        [raw[1][0], raw[1][1]],
        [raw[1][2], raw[1][3]],
        [raw[2][0], raw[2][1]],
        [raw[2][2], raw[2][3]],
        [raw[0][4], raw[1][4]],
        [raw[2][4], raw[2][4]],
    ];
    let (mut smallest, mut largest) = (f64x2::splat(f64::MAX), f64x2::ZERO);
    for p in pairs {
        let m = f64x2::new(p).abs();
        smallest = smallest.fast_min(m);
        largest = largest.fast_max(m);
    }
    (smallest.simd_ge(f64x2::splat(filter::LEAF_MIN))
        & largest.simd_lt(f64x2::splat(filter::LEAF_BOUND)))
    .to_bitmask()
        == 0b11
}

/// [`three_finger_det_signs`] for inputs out of the filter's range or with a
/// frictionless contact: rare, kept out of line.
#[cold]
#[inline(never)]
fn signs_of_rescaled<const EACH: bool>(cones: &[FrictionCone; 3]) -> Option<(SignMask, u32)> {
    // The inputs are read again rather than passed: kept alive across the kernel, they
    // would take registers from it.
    let raw = kernel_inputs(cones);
    if raw.iter().any(|c| c[4] == 0.0) {
        return None;
    }
    Some(kernel_signs::<EACH>(&rescaled_inputs(cones, raw)?))
}

/// Every bit of a [`SignMask`].
const ALL_TWENTY: u32 = (1 << 20) - 1;

/// The kernel's twenty signs with the bits of those it certified, for inputs in the
/// filter's range (`None` otherwise, or with a frictionless contact): what
/// [`three_finger_det_signs`] declines as a whole when one determinant is small (a grasp
/// at a change of verdict, as minimal friction asks about), sign by sign. A sign whose bit
/// is not certified is meaningless.
pub(crate) fn three_finger_det_signs_each(cones: &[FrictionCone; 3]) -> Option<(SignMask, u32)> {
    signs_in_range::<true>(cones)
}

/// The kernel proper: the twenty signs and, with `EACH`, the bit of every certified one;
/// without it, all twenty bits when every sign is certified and none otherwise (one
/// vector comparison a determinant, the hot path's cost).
#[inline(always)]
fn kernel_signs<const EACH: bool>(scaled: &[[f64; 5]; 3]) -> (SignMask, u32) {
    // Each contact's two edges side by side in the lanes of a vector: the operations
    // below are those of the expression trees above, so they round the same way. (Lane
    // 0 is the edge `n + mu n'`, lane 1 `n - mu n'`, with `n' = (-ny, nx)`; `x ^ -0.0`
    // negates exactly.)
    let (negate_first, negate_second) = (f64x2::new([-0.0, 0.0]), f64x2::new([0.0, -0.0]));
    let point = scaled.map(|[x, y, ..]| f64x2::new([x, y]));
    let (mut ex, mut ey, mut et) = ([f64x2::ZERO; 3], [f64x2::ZERO; 3], [f64x2::ZERO; 3]);
    let (mut m_xy, mut m_t) = ([f64x2::ZERO; 3], [0.0; 3]);
    for (i, &[x, y, nx, ny, mu]) in scaled.iter().enumerate() {
        let t = f64x2::splat(mu) * f64x2::new([ny, nx]);
        let [t1, t2] = t.to_array();
        ex[i] = f64x2::splat(nx) + (f64x2::splat(t1) ^ negate_first);
        ey[i] = f64x2::splat(ny) + (f64x2::splat(t2) ^ negate_second);
        et[i] = f64x2::splat(x) * ey[i] - f64x2::splat(y) * ex[i];
        m_xy[i] = f64x2::new([nx, ny]).abs() + t.abs();
        let [mx, my] = m_xy[i].to_array();
        m_t[i] = x.abs() * my + y.abs() * mx;
    }
    // Plain comparisons: every magnitude is finite here, so `f64::max`'s NaN handling
    // would only cost instructions.
    let max = |a: f64, b: f64| if a > b { a } else { b };
    let [largest_x, largest_y] = m_xy[0].fast_max(m_xy[1]).fast_max(m_xy[2]).to_array();
    let largest_t = max(max(m_t[0], m_t[1]), m_t[2]);
    let static_bound =
        f64x2::splat(80.0 * filter::threshold(0) * largest_x * largest_y * largest_t);
    let [spread_x, spread_y] = (point[0].fast_max(point[1]).fast_max(point[2])
        - point[0].fast_min(point[1]).fast_min(point[2]))
    .to_array();
    let paired_bound = f64x2::splat(
        filter::threshold(MOMENT_ABOUT_ROUNDINGS) * (spread_x * largest_y + spread_y * largest_x),
    );
    // Sign bits (`movmskpd`) of every vector at its lanes' bits (see [`SignMask::bit`]); a
    // certified value is nonzero, so its sign bit is clear exactly when it is positive.
    // `certain` is a comparison mask (all bits set in a lane: true).
    let (mut sign_bits, mut certain) = (0u32, f64x2::splat(f64::from_bits(u64::MAX)));
    let mut certain_bits = 0u32;
    let mut record = |v: f64x2, bit: usize, bound: f64x2| {
        sign_bits |= v.to_bitmask() << bit;
        if EACH {
            certain_bits |= v.abs().simd_gt(bound).to_bitmask() << bit;
        } else {
            certain &= v.abs().simd_gt(bound);
        }
    };

    // The eight mixed determinants a . (b x c): lanes are the two edges c of the third
    // contact, for each edge b of the second and a of the first.
    let lane = |v: f64x2, s: usize| f64x2::splat(v.to_array()[s]);
    for b in 0..2 {
        let (bx, by, bt) = (lane(ex[1], b), lane(ey[1], b), lane(et[1], b));
        let m0 = by * et[2] - bt * ey[2];
        let m1 = bt * ex[2] - bx * et[2];
        let m2 = bx * ey[2] - by * ex[2];
        for a in 0..2 {
            let det = lane(ex[0], a) * m0 + lane(ey[0], a) * m1 + lane(et[0], a) * m2;
            record(det, 4 * a + 2 * b, static_bound);
        }
    }

    // The twelve paired ones, as moments: for contacts d and e, `v` is minus the moment
    // of d's two edges about e's point, whose sign is the paired determinant's (see
    // above). The same expression for e's edges about d's point takes `e - d`; `u` takes
    // `d - e` instead, and since negation is exact and rounding symmetric, `u` is exactly
    // its negation: those determinants' positive bits are `u`'s sign bits.
    let mut negated_bits = 0u32;
    for (d, e) in [(0, 1), (1, 2), (2, 0)] {
        let [rx, ry] = (point[d] - point[e]).to_array();
        let (rx, ry) = (f64x2::splat(rx), f64x2::splat(ry));
        let v = ry * ex[d] - rx * ey[d];
        record(v, 8 + 4 * d, paired_bound);
        let u = ry * ex[e] - rx * ey[e];
        negated_bits |= 0b11 << (8 + 4 * e + 2);
        record(u, 8 + 4 * e + 2, paired_bound);
    }
    let mask = SignMask::from_positive_bits(sign_bits ^ ALL_TWENTY ^ negated_bits);
    if EACH {
        (mask, certain_bits)
    } else if certain.to_bitmask() == 0b11 {
        (mask, ALL_TWENTY)
    } else {
        (mask, 0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{assert_signs_are_exact, cone, grasp_near_an_edge_line};

    #[test]
    fn all_twenty_det_signs_agree_with_the_exact_predicate() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let mut certified = 0;
        for _ in 0..2000 {
            let mut r = || rng.random_range(-3.0..3.0);
            let cones = [(); 3].map(|_| cone(r(), r(), r(), r(), r().abs()));
            let Some(mask) = three_finger_det_signs(&cones) else {
                continue;
            };
            certified += 1;
            assert_signs_are_exact(&cones, mask);
        }
        assert!(certified > 1800, "{certified}");
    }

    /// Sign by sign: every sign the kernel certifies is exact, on grasps at their
    /// minimal friction's bracket (where one determinant is tiny and the whole-grasp
    /// kernel declines), and all twenty are certified wherever the whole-grasp kernel
    /// certifies them.
    #[test]
    fn each_certified_sign_is_exact_at_a_change_of_verdict() {
        use crate::friction::{min_friction, MinFriction};
        use crate::predicates::{wrench_orientation, EdgeId, Sign};
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(31);
        let (mut uncertain, mut grasps) = (0, 0);
        for _ in 0..300 {
            let mut r = || rng.random_range(-3.0..3.0);
            let base = [(); 3].map(|_| cone(r(), r(), r(), r(), 0.0));
            let contacts = base.map(|k| *k.contact());
            let MinFriction::Bracket { lower, upper } = min_friction(&contacts) else {
                continue;
            };
            for mu in [lower, upper, upper * 2.0] {
                let cones =
                    contacts.map(|c| FrictionCone::new(c, crate::Friction::new(mu).unwrap()));
                let Some((mask, certain)) = three_finger_det_signs_each(&cones) else {
                    continue;
                };
                grasps += 1;
                if let Some(whole) = three_finger_det_signs(&cones) {
                    assert_eq!((whole, certain), (mask, ALL_TWENTY));
                }
                uncertain += (!certain & ALL_TWENTY).count_ones();
                let e = |x: usize| EdgeId::from_index(x).of(&cones);
                for bit in 0..20 {
                    if certain & (1 << bit) == 0 {
                        continue;
                    }
                    let [i, j, k] = SignMask::TRIPLES[bit];
                    let sign = if mask.positive_bits() & (1 << bit) != 0 {
                        Sign::Positive
                    } else {
                        Sign::Negative
                    };
                    assert_eq!(wrench_orientation(e(i), e(j), e(k)), sign, "{cones:?}");
                }
            }
        }
        assert!(grasps > 500 && uncertain > 200, "{grasps} {uncertain}");
    }

    /// The kernel's quick range test is [`usable_as_given`] without zeros, on values at
    /// and beside the range's ends.
    #[test]
    fn the_quick_range_test_is_the_full_one_without_zeros() {
        use rand::{Rng, SeedableRng};
        let (lo, hi) = (filter::LEAF_MIN, filter::LEAF_BOUND);
        let values = [
            0.0,
            -0.0,
            lo,
            -lo,
            lo.next_down(),
            hi.next_down(),
            -hi.next_down(),
            hi,
            1.0,
            -3.5,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
        ];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let (mut quick, mut full_only) = (0, 0);
        for _ in 0..20_000 {
            let mut raw = [[1.0; 5]; 3];
            // Mostly ordinary values, so that every outcome occurs.
            for v in raw.iter_mut().flatten() {
                if rng.random_range(0..8) == 0 {
                    *v = values[rng.random_range(0..values.len())];
                }
            }
            let no_zero = raw.iter().flatten().all(|&v| v != 0.0);
            let full = usable_as_given(&raw);
            assert_eq!(all_nonzero_in_range(&raw), full && no_zero, "{raw:?}");
            quick += usize::from(full && no_zero);
            full_only += usize::from(full && !no_zero);
        }
        assert!(quick > 1000 && full_only > 1000, "{quick} {full_only}");
    }

    /// The kernel's shared bound for the twelve paired determinants, where it matters:
    /// a contact placed just off the line of another contact's edge, so that the moment
    /// of that edge about it is small, from far above the bound to far below it. Every
    /// sign the kernel certifies must be exact, and the offsets must reach both sides of
    /// the bound (signs certified and grasps declined).
    #[test]
    fn paired_signs_near_the_shared_bound_are_exact_or_declined() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(10);
        let (mut certified, mut declined) = (0, 0);
        for _ in 0..3000 {
            let cones = grasp_near_an_edge_line(&mut rng, 20..70);
            match three_finger_det_signs(&cones) {
                Some(mask) => {
                    certified += 1;
                    assert_signs_are_exact(&cones, mask);
                }
                None => declined += 1,
            }
        }
        assert!(certified > 300 && declined > 300, "{certified} {declined}");
    }
}
