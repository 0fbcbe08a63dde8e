//! The signs of a three-finger grasp's twenty wrench determinants as one `u32`
//! ([`SignMask`]), and the sign-split test read off them.

use wide::u32x4;

/// The signs of the twenty determinants `det[w_i; w_j; w_k]`, `i < j < k`, of the six
/// edge wrenches of a three-finger grasp (edges numbered as [`crate::predicates::EdgeId`]),
/// every one nonzero: bit [`SignMask::bit`]`(i, j, k)` is set when that determinant is
/// positive. The kernels write it; [`SignMask::is_force_closure`] reads it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(transparent)]
pub(crate) struct SignMask(u32);

impl SignMask {
    /// The mask whose positive triples are the set bits of `positive` (bits `0..20`).
    #[inline(always)]
    pub(crate) const fn from_positive_bits(positive: u32) -> SignMask {
        SignMask(positive)
    }

    /// The bit of triple `i < j < k` of six edges (`2c`, `2c + 1` of contact `c`): the
    /// kernels' lane order, so that the two lanes of each of
    /// its vectors fill two consecutive bits. Bits `0..8` are the mixed triples,
    /// `4 (i mod 2) + 2 (j mod 2) + (k mod 2)`; bits `8..20` the paired ones, `{2c, 2c + 1, e}`
    /// with `e` an edge of contact `d`, at `8 + 4 d + 2 [c = d + 2 mod 3] + (e mod 2)`.
    pub(crate) const fn bit(i: usize, j: usize, k: usize) -> u32 {
        let (ci, cj, ck) = (i / 2, j / 2, k / 2);
        if ci != cj && cj != ck {
            return (4 * (i % 2) + 2 * (j % 2) + k % 2) as u32;
        }
        let (c, e) = if ci == cj { (ci, k) } else { (cj, i) };
        let d = e / 2;
        (8 + 4 * d + 2 * (c == (d + 2) % 3) as usize + e % 2) as u32
    }

    /// The positive triples' bits.
    #[inline(always)]
    pub(crate) const fn positive_bits(self) -> u32 {
        self.0
    }

    /// The triple `i < j < k` of each bit: [`SignMask::bit`] inverted.
    pub(crate) const TRIPLES: [[usize; 3]; 20] = {
        let mut triples = [[0; 3]; 20];
        let mut i = 0;
        while i < 6 {
            let mut j = i + 1;
            while j < 6 {
                let mut k = j + 1;
                while k < 6 {
                    triples[SignMask::bit(i, j, k) as usize] = [i, j, k];
                    k += 1;
                }
                j += 1;
            }
            i += 1;
        }
        triples
    };

    /// Whether `det[w_i; w_j; w_k]` is positive, for `i < j < k`.
    #[cfg(test)]
    pub(crate) fn is_positive(self, i: usize, j: usize, k: usize) -> bool {
        self.0 & (1 << SignMask::bit(i, j, k)) != 0
    }

    /// The verdict: force closure exactly when every one of the fifteen lines through two
    /// dual points has points on both sides (see [`every_line_has_both_sides`]).
    #[inline]
    pub(crate) fn is_force_closure(self) -> bool {
        every_line_has_both_sides(self.0)
    }
}

/// For each pair `i < j` of the six edges: the bits of the four triples holding both, and
/// of those among them whose sorted order `(i, k, j)` is an odd permutation of
/// `(i, j, k)` (the determinant's sign flips there).
const LINES: [(u32, u32); 15] = {
    let mut lines = [(0, 0); 15];
    let (mut i, mut n) = (0, 0);
    while i < 6 {
        let mut j = i + 1;
        while j < 6 {
            let (mut support, mut odd) = (0u32, 0u32);
            let mut k = 0;
            while k < 6 {
                if k != i && k != j {
                    let bit = if k < i {
                        1 << SignMask::bit(k, i, j)
                    } else if k < j {
                        1 << SignMask::bit(i, k, j)
                    } else {
                        1 << SignMask::bit(i, j, k)
                    };
                    support |= bit;
                    if i < k && k < j {
                        odd |= bit;
                    }
                }
                k += 1;
            }
            lines[n] = (support, odd);
            n += 1;
            j += 1;
        }
        i += 1;
    }
    lines
};

/// The sign-split test of the notes (section 5) when all twenty wrench determinants are
/// nonzero, read off their signs (`positive`, see [`SignMask::bit`]) without a
/// branch.
///
/// A line through two dual points `d_i`, `d_j` separates `P` from `N` when every other
/// dual point of `P` is on one side and every one of `N` on the other. Point `k`'s side,
/// with `N` counted reversed, is `orient(i, j, k) * s_k = det[w_i; w_j; w_k] * s_i * s_j`
/// (notes, section 3): the signs of moment leave only the common factor `s_i s_j`, which
/// cannot make one-sided points two-sided. So no origin is needed, Section V included, and
/// the grasp is force closure exactly when, for each of the fifteen lines, the four
/// determinants `det[w_i; w_j; w_k]` take both signs. (With every determinant nonzero the
/// dual points are in general position, so testing lines through points of different
/// signs as well as the same sign changes nothing, and no line holds every point.)
///
/// The fifteen lines are tested four at a time in the lanes of a vector (a test holds the
/// result to the lines one by one on all 2^20 sign patterns).
#[inline]
fn every_line_has_both_sides(positive: u32) -> bool {
    let p = u32x4::splat(positive);
    let mut one_sided = u32x4::ZERO;
    for (support, odd) in LINE_LANES.0.iter().zip(&LINE_LANES.1) {
        let support = u32x4::new(*support);
        let side = (p ^ u32x4::new(*odd)) & support;
        one_sided |= side.simd_eq(u32x4::ZERO) | side.simd_eq(support);
    }
    one_sided.to_bitmask() == 0
}

/// [`LINES`] in four vectors of four lanes. The sixteenth lane is a line no sign pattern
/// makes one-sided: its support is bits 30 and 31, never set in `positive`, with bit 30
/// reversed, so its side is always bit 30 alone.
const LINE_LANES: ([[u32; 4]; 4], [[u32; 4]; 4]) = {
    let (mut support, mut odd) = ([[0; 4]; 4], [[0; 4]; 4]);
    support[3][3] = 3 << 30;
    odd[3][3] = 1 << 30;
    let mut n = 0;
    while n < 15 {
        support[n / 4][n % 4] = LINES[n].0;
        odd[n / 4][n % 4] = LINES[n].1;
        n += 1;
    }
    (support, odd)
};

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triple_bits_number_the_twenty_triples_once() {
        let mut seen = 0u32;
        for i in 0..6 {
            for j in i + 1..6 {
                for k in j + 1..6 {
                    let b = SignMask::bit(i, j, k);
                    assert!(b < 20 && seen & (1 << b) == 0);
                    seen |= 1 << b;
                }
            }
        }
        assert_eq!(seen, (1 << 20) - 1);
        assert_eq!((SignMask::bit(0, 2, 4), SignMask::bit(1, 3, 5)), (0, 7));
    }

    /// The notes' test as written: each of the fifteen lines in turn.
    fn every_line_one_by_one(positive: u32) -> bool {
        LINES.iter().all(|&(support, odd)| {
            let side = (positive ^ odd) & support;
            side != 0 && side != support
        })
    }

    #[test]
    fn the_lines_in_vector_lanes_decide_every_sign_pattern_as_one_by_one() {
        let mut verdicts = [0u32; 2];
        for positive in 0..1u32 << 20 {
            let v = every_line_has_both_sides(positive);
            assert_eq!(v, every_line_one_by_one(positive), "{positive:#07x}");
            verdicts[usize::from(v)] += 1;
        }
        assert!(verdicts[0] > 0 && verdicts[1] > 0, "{verdicts:?}");
    }
}
