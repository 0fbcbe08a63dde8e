//! The three-finger kernel on two grasps at once, for the batch API.
//!
//! [`three_finger_det_signs`] on one grasp pairs its own lanes in vector registers,
//! and pays for it in shuffles and broadcasts: the lanes hold different edges, so the
//! scalar parts of the computation (each contact's edges and magnitudes, the bounds) have
//! to be spread across them. Two grasps side by side need none of that: every value of
//! the kernel becomes a [`Pair`], one lane per grasp, and every operation works on both
//! lanes alike.
//!
//! Each lane performs exactly the operations of the one-grasp kernel on its own grasp, so
//! it rounds identically and the two kernels give the same signs, bit for bit (a test
//! holds them to it, and both to the exact predicate). Like the one-grasp kernel, it
//! takes the moments of contact `e`'s edges about contact `d`'s point as exact negations
//! computed from `d - e` (the difference the moments of `d`'s edges about `e` already
//! take): rounding is symmetric, so each is exactly minus the moment itself.

use super::kernel::{kernel_inputs, three_finger_det_signs};
use super::mask::SignMask;
use crate::contact::FrictionCone;
use crate::predicates::filter;
use crate::predicates::polynomials::MOMENT_ABOUT_ROUNDINGS;
use std::ops::{Add, Mul, Sub};
use wide::f64x2;

/// One `f64` of each of two grasps; each operation is the scalar one in both lanes.
#[derive(Clone, Copy, Debug, Default)]
struct Pair(f64x2);

impl Pair {
    #[inline(always)]
    fn new(first: f64, second: f64) -> Pair {
        Pair(f64x2::new([first, second]))
    }

    #[inline(always)]
    fn splat(x: f64) -> Pair {
        Pair(f64x2::splat(x))
    }

    #[inline(always)]
    fn abs(self) -> Pair {
        Pair(self.0.abs())
    }

    /// The smaller of the two in each lane, as [`Pair::max`] the larger.
    #[inline(always)]
    fn min(self, o: Pair) -> Pair {
        Pair(self.0.fast_min(o.0))
    }

    /// The larger of the two in each lane, without `f64::max`'s NaN handling (every value
    /// compared here is finite): the value the one-grasp kernel's comparison picks.
    #[inline(always)]
    fn max(self, o: Pair) -> Pair {
        Pair(self.0.fast_max(o.0))
    }

    /// Each lane's sign bit, as bit 0 (first grasp) and bit 1 (second).
    #[inline(always)]
    fn sign_bits(self) -> u32 {
        self.0.to_bitmask()
    }

    /// Each lane's `self > o`, as bit 0 (first grasp) and bit 1 (second).
    #[inline(always)]
    fn greater(self, o: Pair) -> u32 {
        self.0.simd_gt(o.0).to_bitmask()
    }
}

impl Add for Pair {
    type Output = Pair;
    #[inline(always)]
    fn add(self, o: Pair) -> Pair {
        Pair(self.0 + o.0)
    }
}

impl Sub for Pair {
    type Output = Pair;
    #[inline(always)]
    fn sub(self, o: Pair) -> Pair {
        Pair(self.0 - o.0)
    }
}

impl Mul for Pair {
    type Output = Pair;
    #[inline(always)]
    fn mul(self, o: Pair) -> Pair {
        Pair(self.0 * o.0)
    }
}

/// [`three_finger_det_signs`] of two grasps: the same signs, in the same bits, with
/// the same `None`s. Those are the signs of the twenty wrench determinants that
/// Proposition 3's orientations are read from (degree 7 in the inputs for the eight mixed
/// ones, under a static bound; degree 3, the moments about a contact point, for the twelve
/// paired ones); the one-grasp kernel's documentation derives the bounds.
///
/// When either grasp is outside the straight-line fast case (an input outside the
/// filter's range, a frictionless contact) both go through the one-grasp kernel.
#[inline(never)]
pub(crate) fn three_finger_det_signs_pair(
    first: &[FrictionCone; 3],
    second: &[FrictionCone; 3],
) -> [Option<SignMask>; 2] {
    let (a, b) = (kernel_inputs(first), kernel_inputs(second));
    let mut scaled = [[Pair::default(); 5]; 3];
    for c in 0..3 {
        for v in 0..5 {
            scaled[c][v] = Pair::new(a[c][v], b[c][v]);
        }
    }
    // The one-grasp kernel's fast case in both lanes at once: every input in the filter's
    // range and no frictionless contact. (Here the vector range test is cheaper than the
    // integer one; in the one-grasp kernel it measured slower.)
    let mut usable = f64x2::splat(f64::from_bits(u64::MAX));
    for c in &scaled {
        for &Pair(v) in &c[..4] {
            usable &= filter::in_range_lanes(v);
        }
        usable &= filter::nonzero_in_range_lanes(c[4].0);
    }
    if usable.to_bitmask() != 0b11 {
        return [
            three_finger_det_signs(first),
            three_finger_det_signs(second),
        ];
    }

    // From here on, line by line the one-grasp kernel's operations (`[side 0, side 1]`
    // arrays where it has the two lanes of a vector).
    let mut ex = [[Pair::default(); 2]; 3];
    let mut ey = [[Pair::default(); 2]; 3];
    let mut et = [[Pair::default(); 2]; 3];
    let mut magnitude = [[Pair::default(); 3]; 3];
    for (i, &[x, y, nx, ny, mu]) in scaled.iter().enumerate() {
        let (t1, t2) = (mu * ny, mu * nx);
        ex[i] = [nx - t1, nx + t1];
        ey[i] = [ny + t2, ny - t2];
        et[i] = [x * ey[i][0] - y * ex[i][0], x * ey[i][1] - y * ex[i][1]];
        let (mx, my) = (nx.abs() + t1.abs(), ny.abs() + t2.abs());
        magnitude[i] = [mx, my, x.abs() * my + y.abs() * mx];
    }
    let largest = |k: usize| magnitude[0][k].max(magnitude[1][k]).max(magnitude[2][k]);
    let static_bound =
        Pair::splat(80.0 * filter::threshold(0)) * largest(0) * largest(1) * largest(2);
    let spread = |k: usize| {
        let (p, q, r) = (scaled[0][k], scaled[1][k], scaled[2][k]);
        p.max(q).max(r) - p.min(q).min(r)
    };
    let paired_bound = Pair::splat(filter::threshold(MOMENT_ABOUT_ROUNDINGS))
        * (spread(0) * largest(1) + spread(1) * largest(0));
    // Bit 2t of `sign_bits` is the sign bit of the first grasp's triple t, bit 2t + 1 the
    // second's. Each group of determinants is certified by its smallest magnitude (every
    // value is finite: the range test rules out overflow, so no NaN can hide in a
    // minimum).
    let mut sign_bits = 0u64;
    let (mut smallest_mixed, mut smallest_paired) = (Pair::splat(f64::MAX), Pair::splat(f64::MAX));

    for b in 0..2 {
        for c in 0..2 {
            let m0 = ey[1][b] * et[2][c] - et[1][b] * ey[2][c];
            let m1 = et[1][b] * ex[2][c] - ex[1][b] * et[2][c];
            let m2 = ex[1][b] * ey[2][c] - ey[1][b] * ex[2][c];
            for a in 0..2 {
                let det = ex[0][a] * m0 + ey[0][a] * m1 + et[0][a] * m2;
                sign_bits |= u64::from(det.sign_bits()) << (2 * (4 * a + 2 * b + c));
                smallest_mixed = smallest_mixed.min(det.abs());
            }
        }
    }

    // Positive bits: sign bits flipped, except for the negated moments.
    let mut negated_bits = 0u64;
    for (d, e) in [(0, 1), (1, 2), (2, 0)] {
        let (rx, ry) = (scaled[d][0] - scaled[e][0], scaled[d][1] - scaled[e][1]);
        for side in 0..2 {
            let v = ry * ex[d][side] - rx * ey[d][side];
            sign_bits |= u64::from(v.sign_bits()) << (2 * (8 + 4 * d + side));
            smallest_paired = smallest_paired.min(v.abs());
            let u = ry * ex[e][side] - rx * ey[e][side];
            let bit = 2 * (8 + 4 * e + 2 + side);
            sign_bits |= u64::from(u.sign_bits()) << bit;
            negated_bits |= 0b11 << bit;
            smallest_paired = smallest_paired.min(u.abs());
        }
    }
    let certain = smallest_mixed.greater(static_bound) & smallest_paired.greater(paired_bound);
    let positive = sign_bits ^ ((1 << 40) - 1) ^ negated_bits;
    [
        (certain & 1 != 0).then(|| SignMask::from_positive_bits(even_bits(positive))),
        (certain & 2 != 0).then(|| SignMask::from_positive_bits(even_bits(positive >> 1))),
    ]
}

/// Bits `0, 2, 4, ..., 38` of `x`, packed into bits `0..20`.
#[inline(always)]
fn even_bits(x: u64) -> u32 {
    let mut x = x & 0x5555_5555_5555_5555;
    x = (x | x >> 1) & 0x3333_3333_3333_3333;
    x = (x | x >> 2) & 0x0f0f_0f0f_0f0f_0f0f;
    x = (x | x >> 4) & 0x00ff_00ff_00ff_00ff;
    x = (x | x >> 8) & 0x0000_ffff_0000_ffff;
    x = (x | x >> 16) & 0x0000_0000_ffff_ffff;
    x as u32
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_support::{assert_signs_are_exact, cone};
    use rand::{Rng, SeedableRng};

    /// Grasps of several kinds: ordinary, on small integer grids (exact zeros), with a
    /// frictionless contact, and with values outside the filter's range.
    fn some_grasp(rng: &mut impl Rng) -> [FrictionCone; 3] {
        let kind = rng.random_range(0..5);
        [(); 3].map(|_| {
            let mut r = |span: f64| match kind {
                1 => rng.random_range(-2..=2) as f64,
                _ => rng.random_range(-span..span),
            };
            let (x, y, mut nx, ny, mut mu) = (r(3.0), r(3.0), r(3.0), r(3.0), r(2.0).abs());
            if nx == 0.0 && ny == 0.0 {
                nx = 1.0;
            }
            match kind {
                2 if mu < 0.5 => mu = 0.0,
                3 => return cone(x * 1e30, y, nx, ny, mu),
                4 => mu *= 1e-25,
                _ => {}
            }
            cone(x, y, nx, ny, mu)
        })
    }

    #[test]
    fn the_pair_kernel_gives_the_one_grasp_kernels_exact_signs_bit_for_bit() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(21);
        let (mut paired, mut fallback) = (0, 0);
        for _ in 0..20_000 {
            let (a, b) = (some_grasp(&mut rng), some_grasp(&mut rng));
            let single = [three_finger_det_signs(&a), three_finger_det_signs(&b)];
            for (cones, mask) in [(&a, single[0]), (&b, single[1])] {
                if let Some(mask) = mask {
                    assert_signs_are_exact(cones, mask);
                }
            }
            assert_eq!(three_finger_det_signs_pair(&a, &b), single, "{a:?} {b:?}");
            assert_eq!(
                three_finger_det_signs_pair(&b, &a),
                [single[1], single[0]],
                "{b:?} {a:?}"
            );
            if kernel_fast_case(&a) && kernel_fast_case(&b) {
                paired += 1;
            } else {
                fallback += 1;
            }
        }
        // Both paths of the pair kernel must have been taken often.
        assert!(paired > 2_000 && fallback > 2_000, "{paired} {fallback}");
    }

    /// The pair kernel's own test of the fast case, restated on one grasp.
    fn kernel_fast_case(cones: &[FrictionCone; 3]) -> bool {
        kernel_inputs(cones)
            .iter()
            .all(|c| c.iter().all(|&v| filter::in_range(v)) && c[4] != 0.0)
    }

    #[test]
    fn all_forty_signs_of_a_pair_agree_with_the_exact_predicate() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(22);
        let mut certified = 0;
        for _ in 0..2000 {
            let mut r = || rng.random_range(-3.0..3.0);
            let grasps = [(); 2].map(|_| [(); 3].map(|_| cone(r(), r(), r(), r(), r().abs())));
            let masks = three_finger_det_signs_pair(&grasps[0], &grasps[1]);
            for (cones, mask) in grasps.iter().zip(masks) {
                if let Some(mask) = mask {
                    certified += 1;
                    assert_signs_are_exact(cones, mask);
                }
            }
        }
        assert!(certified > 3600, "{certified}");
    }

    #[test]
    fn even_bits_takes_every_other_bit() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(23);
        for _ in 0..1000 {
            let x: u64 = rng.random::<u64>() & ((1 << 40) - 1);
            let expected = (0..20).fold(0u32, |m, t| m | (((x >> (2 * t)) & 1) as u32) << t);
            assert_eq!(even_bits(x), expected, "{x:#x}");
        }
    }
}
