//! The three-finger filter computed once per grasp ([`FilteredWrenches`]), and the
//! decisions taken with it alone when the kernel declines a grasp: Proposition 3 on the
//! dual segments.

use super::kernel::scaled_inputs;
use crate::contact::FrictionCone;
use crate::predicates::filter;
use crate::predicates::polynomials::{DET_ROUNDINGS, MOMENT_ABOUT_ROUNDINGS, MOMENT_ROUNDINGS};
use crate::predicates::Sign;

/// The six primitive wrenches of a three-finger grasp about the coordinate origin, in `f64`
/// with the magnitudes of their expression trees: the filter's inputs, computed once per
/// grasp so that each determinant costs only its own cofactor expansion.
///
/// The trees are exactly those of [`crate::predicates::moment_sign`] and [`crate::predicates::wrench_orientation`] (shared
/// subexpressions evaluated once give the same rounded values), so the same error bounds
/// hold: [`MOMENT_ROUNDINGS`] for a moment, [`DET_ROUNDINGS`] for a determinant (rounding
/// counts, see the `filter` module docs; a test holds them to the generic polynomials'
/// own counts). `None` from a sign means "not
/// certified": ask the exact predicate.
pub(crate) struct FilteredWrenches {
    value: [[f64; 3]; 6],
    magnitude: [[f64; 3]; 6],
    /// The scaled contact points and normals, for moments about other origins.
    points: [[f64; 2]; 3],
    normals: [[f64; 2]; 3],
}

impl FilteredWrenches {
    /// The filtered wrenches, or `None` when an input lies outside the filter's range.
    ///
    /// Every sign here is invariant under scaling all contact points by one positive
    /// factor and each normal by its own (the moments and determinants scale by positive
    /// factors), so when an input is out of the filter's range the points and normals are
    /// scaled by powers of two to magnitude about 1. Such a scaling is exact whenever the
    /// result is a normal number, which the range check then guarantees; it lets grasps at
    /// `1e150` or `1e-20` use the filter.
    #[inline]
    pub(crate) fn new(cones: &[FrictionCone; 3]) -> Option<FilteredWrenches> {
        let scaled = scaled_inputs(cones)?;
        let mut value = [[0.0; 3]; 6];
        let mut magnitude = [[0.0; 3]; 6];
        for (i, c) in scaled.iter().enumerate() {
            let (edges, m) = filter::edge_wrenches(c);
            value[2 * i..2 * i + 2].copy_from_slice(&edges);
            magnitude[2 * i] = m;
            magnitude[2 * i + 1] = m;
        }
        Some(FilteredWrenches {
            value,
            magnitude,
            points: scaled.map(|c| [c[0], c[1]]),
            normals: scaled.map(|c| [c[2], c[3]]),
        })
    }

    /// Points beside each apex, along its tangent `+-perp(n)`, at a sixteenth of the
    /// grasp's spread: likely origins outside every cone (in the scaled coordinates).
    pub(crate) fn apex_side_points(&self) -> impl Iterator<Item = [f64; 2]> + '_ {
        let p = &self.points;
        let spread = (0..3)
            .flat_map(|i| (i + 1..3).map(move |j| (i, j)))
            .map(|(i, j)| (p[i][0] - p[j][0]).abs().max((p[i][1] - p[j][1]).abs()))
            .fold(0.0f64, f64::max);
        let step = spread / 16.0;
        (0..6).filter_map(move |k| {
            let (i, side) = (k / 2, if k % 2 == 0 { 1.0 } else { -1.0 });
            let [nx, ny] = self.normals[i];
            // The offset is `step |n|` long: a guess at a nearby origin, nothing more.
            let o = [p[i][0] - side * step * ny, p[i][1] + side * step * nx];
            (step > 0.0 && filter::in_range(o[0]) && filter::in_range(o[1])).then_some(o)
        })
    }

    /// Certified sign of the moment of edge `i` about the point `o` (scaled coordinates):
    /// `(c - o) x e`, with [`MOMENT_ABOUT_ROUNDINGS`] like [`crate::predicates::moment_sign`] about `o`. The
    /// magnitude takes `|x - ox|` for the difference: two inputs subtracted with one
    /// rounding are the exact difference times `(1 + d)`, a leaf carrying one rounding.
    #[inline]
    pub(crate) fn moment_sign_about(&self, i: usize, o: [f64; 2]) -> Option<Sign> {
        let [x, y] = self.points[i / 2];
        let (rx, ry) = (x - o[0], y - o[1]);
        let [ex, ey, _] = self.value[i];
        let [mx, my, _] = self.magnitude[i];
        filter::sign_if_certified(
            rx * ey - ry * ex,
            rx.abs() * my + ry.abs() * mx,
            filter::threshold(MOMENT_ABOUT_ROUNDINGS),
        )
    }

    /// Contact `c`'s point, in the scaled coordinates of [`Self::moment_sign_about`].
    #[inline]
    pub(crate) fn point(&self, c: usize) -> [f64; 2] {
        self.points[c]
    }

    /// Certified sign of the moment of edge `i` about the coordinate origin.
    #[inline]
    pub(crate) fn moment_sign(&self, i: usize) -> Option<Sign> {
        filter::sign_if_certified(
            self.value[i][2],
            self.magnitude[i][2],
            filter::threshold(MOMENT_ROUNDINGS),
        )
    }

    /// Certified sign of `det[w_i; w_j; w_k]`.
    #[inline]
    pub(crate) fn det_sign(&self, i: usize, j: usize, k: usize) -> Option<Sign> {
        let (v, m) = filter::det3_with_magnitude(
            [&self.value[i], &self.value[j], &self.value[k]],
            [&self.magnitude[i], &self.magnitude[j], &self.magnitude[k]],
        );
        filter::sign_if_certified(v, m, filter::threshold(DET_ROUNDINGS))
    }
}

/// The sign of each contact's dual segment when Lemma 2 applies: both edge moments of one
/// strict sign for every contact.
pub(super) fn segment_signs(moments: &[Sign; 6]) -> Option<[Sign; 3]> {
    let sign = [moments[0], moments[2], moments[4]];
    let paired = moments[0] == moments[1] && moments[2] == moments[3] && moments[4] == moments[5];
    (paired && !sign.contains(&Sign::Zero)).then_some(sign)
}

/// Proposition 3 in floating point for segment signs `sign`; `None` when a sign is zero
/// or uncertain.
///
/// This is Proposition 3 specialised so that it touches as few determinants as possible.
/// With the same-sign segments `S_k`, `S_l` (points `A`) and the other segment
/// `S_m = [p, q]`:
///
/// 1. the sides of the four points of `A` relative to the line `pq` (4 orientations): all on
///    one side, and the line separates (condition (b) fails);
/// 2. otherwise `A` is two-dimensional, the line cuts it in a chord, and the chord is the
///    hull of the crossings of the segments `xy` with `x` left and `y` right of `pq`. The
///    crossing of `xy` lies beyond `p` iff `orient(x, y, p) < 0` and before `q` iff
///    `orient(x, y, q) > 0`; the open chord meets the open segment `(p, q)` iff some
///    crossing is beyond `p` and some crossing is before `q` (at most 8 more orientations,
///    usually two or three).
pub(super) fn proposition_3_filtered(w: &FilteredWrenches, sign: [Sign; 3]) -> Option<bool> {
    // Condition (a): the signs must differ. m is the contact with the lone sign.
    let m = if sign[0] == sign[1] {
        if sign[1] == sign[2] {
            return Some(false);
        }
        2
    } else if sign[0] == sign[2] {
        1
    } else {
        0
    };
    let sigma = sign[(m + 1) % 3];
    let (p, q) = (2 * m, 2 * m + 1);
    let a = [
        2 * ((m + 1) % 3),
        2 * ((m + 1) % 3) + 1,
        2 * ((m + 2) % 3),
        2 * ((m + 2) % 3) + 1,
    ];
    // Orientation of dual points = det * product of the three signs of moment.
    // (p, q, x): signs -sigma, -sigma, sigma -> det * sigma.
    let mut left = [false; 4];
    for (l, &x) in left.iter_mut().zip(&a) {
        match w.det_sign(p, q, x)?.times(sigma) {
            Sign::Zero => return None,
            s => *l = s == Sign::Positive,
        }
    }
    if left.iter().all(|&l| l) || left.iter().all(|&l| !l) {
        return Some(false);
    }
    // (x, y, p) with x, y in A: signs sigma, sigma, -sigma -> det * -sigma.
    let minus_sigma = sigma.flip();
    let (mut beyond_p, mut before_q) = (false, false);
    for (i, &x) in a.iter().enumerate() {
        if !left[i] {
            continue;
        }
        for (j, &y) in a.iter().enumerate() {
            if left[j] {
                continue;
            }
            if !beyond_p {
                match w.det_sign(x, y, p)?.times(minus_sigma) {
                    Sign::Zero => return None,
                    s => beyond_p = s == Sign::Negative,
                }
            }
            if !before_q {
                match w.det_sign(x, y, q)?.times(minus_sigma) {
                    Sign::Zero => return None,
                    s => before_q = s == Sign::Positive,
                }
            }
            if beyond_p && before_q {
                return Some(true);
            }
        }
    }
    Some(false)
}
