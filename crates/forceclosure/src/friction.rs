//! The friction a grasp needs: the infimum `mu*` of the coefficients that make it force
//! closure, certified by two exact tests.
//!
//! Friction cones only grow with `mu`, so force closure is monotone in `mu`, and the set of
//! coefficients that give force closure is an open interval `(mu*, inf)` (force closure is
//! an open condition), or `[0, inf)`, or empty. The answer is a bracket of two *adjacent*
//! `f64` values (positive `f64` values are ordered as their bit patterns), each checked by
//! the exact test: the grasp is not force closure at the lower one and is at the upper one.
//! Monotonicity makes that pair unique, so every method that certifies it gives the same
//! answer, bit for bit.
//!
//! **Where to look.** Each primitive wrench is affine in `mu` (the edges `n +- mu perp(n)`),
//! so each determinant of three of them is a cubic in `mu`, and the verdict, a function of
//! the determinants' signs (the oriented matroid of the wrenches), can only change at a
//! real root of one of them. [`min_friction`] computes those roots in floating point, finds
//! the one where force closure starts by exact tests between them (far from every root,
//! so the floating-point filter decides them), and finishes with an exact search in the
//! bits of `f64` around it: a few exact tests near the boundary instead of the 64 of a
//! bisection ([`min_friction_by_bisection`], kept as the reference). An estimate that is
//! off only costs more steps of that search, never a wrong answer. With three contacts
//! the verdict is a function of the twenty determinants' signs alone (the sign-split
//! test), so the place is found in floating point without solving a cubic: a bisection
//! on the verdict of the rounded signs until one determinant alone changes sign, then on
//! that one; the exact tests then certify the bracket as before. The first of them
//! evaluates that determinant in double-double, and one Newton step from its value says
//! which two adjacent values to test next (the rounded coefficients put the estimate an
//! ulp or more off in about six grasps of ten).
//!
//! **Friction per contact.** [`min_friction_scale`] answers the question for contacts with
//! their own coefficients `mu_i`: the smallest scale `lambda*` with force closure at the
//! coefficients `lambda mu_i` (each product rounded to `f64`, as a caller scaling them
//! would pass them), certified the same way.

use crate::analysis::is_force_closure_cones;
use crate::contact::{Contact, Friction, FrictionCone, Point};
use crate::three_fingers::SignMask;

/// Why no finite friction coefficient makes a grasp force closure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum NoFrictionSuffices {
    /// Even friction cones opened to closed half-planes (the limit of every `mu`) leave some
    /// external wrench unresisted: for example fewer than two contacts, or every contact on
    /// one line of action with parallel normals.
    HalfPlanesInsufficient,
    /// Force closure would need a coefficient beyond the largest `f64`.
    BeyondF64,
    /// With coefficients per contact ([`min_friction_scale`]): force closure would need a
    /// scale `lambda` at which the product `lambda mu_i` of contact `contact` (0-based; the
    /// largest coefficient, the first product to overflow) exceeds the largest `f64`.
    ScaleBeyondF64 {
        /// The contact whose product overflows first.
        contact: usize,
    },
}

/// Which minimal-friction question a grasp's own coefficients ask: the one rule every
/// front follows ([`minimal_friction`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrictionQuestion {
    /// Every contact has the same coefficient (or there is at most one contact): the
    /// shared `mu*` of [`min_friction`], a coefficient whatever the given one is.
    SharedMu,
    /// The coefficients differ: the smallest common scale `lambda*` of
    /// [`min_friction_scale`].
    ScaleOfEachContactsMu,
}

impl FrictionQuestion {
    /// The question's name in the fronts' JSON: `shared_mu` or `scale_of_each_contacts_mu`.
    pub fn name(self) -> &'static str {
        match self {
            FrictionQuestion::SharedMu => "shared_mu",
            FrictionQuestion::ScaleOfEachContactsMu => "scale_of_each_contacts_mu",
        }
    }
}

/// The minimal friction these cones ask about: with one coefficient shared by every
/// contact, the shared `mu*` ([`min_friction`]); with coefficients that differ, the
/// smallest scale `lambda*` of all of them at once ([`min_friction_scale`]). The rule the
/// command, Python and the page all follow, so that equal coefficients get the same
/// answer however they are passed.
///
/// ```
/// use forceclosure::friction::{minimal_friction, min_friction, FrictionQuestion};
/// use forceclosure::{Contact, Friction, FrictionCone};
/// let contacts = [Contact::new([-1.0, 0.0], [1.0, 1.0])?, Contact::new([1.0, 0.0], [-1.0, -1.0])?];
/// let with = |mu: [f64; 2]| -> Vec<FrictionCone> {
///     contacts.iter().zip(mu).map(|(c, m)| FrictionCone::new(*c, Friction::new(m).unwrap())).collect()
/// };
/// let (question, answer) = minimal_friction(&with([0.3, 0.3]));
/// assert_eq!((question, answer), (FrictionQuestion::SharedMu, min_friction(&contacts)));
/// let (question, _) = minimal_friction(&with([0.3, 0.6]));
/// assert_eq!(question, FrictionQuestion::ScaleOfEachContactsMu);
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn minimal_friction(cones: &[FrictionCone]) -> (FrictionQuestion, MinFriction) {
    if cones.windows(2).all(|w| w[0].mu() == w[1].mu()) {
        if let [a, b, c] = cones {
            // The common case without an allocation.
            let contacts = [*a.contact(), *b.contact(), *c.contact()];
            return (FrictionQuestion::SharedMu, min_friction(&contacts));
        }
        let contacts: Vec<Contact> = cones.iter().map(|k| *k.contact()).collect();
        (FrictionQuestion::SharedMu, min_friction(&contacts))
    } else {
        (
            FrictionQuestion::ScaleOfEachContactsMu,
            min_friction_scale(cones),
        )
    }
}

/// The minimal friction coefficient of a set of contacts.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum MinFriction {
    /// Force closure already without friction (`mu* = 0`; possible from four contacts on).
    Frictionless,
    /// `mu*` lies in `(lower, upper]`: not force closure at `lower`, force closure at
    /// `upper`, and no `f64` lies between them.
    Bracket {
        /// The largest `f64` at which the grasp is not force closure.
        lower: f64,
        /// The smallest `f64` at which it is.
        upper: f64,
    },
    /// No finite coefficient suffices.
    Never(NoFrictionSuffices),
}

fn closure_at(contacts: &[Contact], mu: f64) -> bool {
    // Only non-negative finite values are passed here.
    let friction = Friction::from_valid(mu);
    let cones: Vec<FrictionCone> = contacts
        .iter()
        .map(|&c| FrictionCone::new(c, friction))
        .collect();
    is_force_closure_cones(&cones)
}

/// Contacts whose coefficients are `lambda w_i` (rounded) at scale `lambda`.
struct Scaled<'a> {
    contacts: &'a [Contact],
    weights: &'a [f64],
    /// The largest scale at which every `lambda w_i` is finite.
    top: f64,
}

impl Scaled<'_> {
    fn holds(&self, lambda: f64) -> bool {
        self.holds_near(lambda).0
    }

    /// [`Scaled::holds`], and with three contacts near the change of verdict the one small
    /// determinant's bit and estimated value when the test computed them
    /// ([`crate::three_fingers::NearAChange`]).
    fn holds_near(&self, lambda: f64) -> (bool, Option<(usize, f64)>) {
        if let ([a, b, c], [wa, wb, wc], true) = (self.contacts, self.weights, lambda > 0.0) {
            // Three contacts: near the change of verdict one determinant is small, and
            // only it needs the exact stages.
            let cone =
                |k: &Contact, w: f64| FrictionCone::new(*k, Friction::from_valid(lambda * w));
            let cones = [cone(a, *wa), cone(b, *wb), cone(c, *wc)];
            return match crate::three_fingers::three_fingers_near_a_change(&cones) {
                Some(near) => (near.force_closure, near.small),
                None => (is_force_closure_cones(&cones), None),
            };
        }
        let cones: Vec<FrictionCone> = self
            .contacts
            .iter()
            .zip(self.weights)
            .map(|(&c, &w)| FrictionCone::new(c, Friction::from_valid(lambda * w)))
            .collect();
        (is_force_closure_cones(&cones), None)
    }

    /// The real positive roots, below `top`, of the determinants of every three wrenches
    /// as cubics in `lambda` (wrench `(e, c x e)` with `e = n +- lambda w perp(n)`),
    /// sorted; floating point, as an estimate.
    fn breakpoints(&self) -> Vec<f64> {
        let (base, slope): (Vec<[f64; 3]>, Vec<[f64; 3]>) = self
            .contacts
            .iter()
            .zip(self.weights)
            .flat_map(|(c, &w)| edge_lines(c, w))
            .unzip();
        let n = base.len();
        let mut roots = Vec::new();
        let mut keep = |r: f64| {
            if r > 0.0 && r < self.top && r.is_finite() {
                roots.push(r);
            }
        };
        // Both edges of one contact with an edge of another: the determinant is `-2 lambda
        // w |n|^2` times the moment of the third edge about the contact's point (the pair's
        // forces act at that point), affine in `lambda`: one root, by a division.
        for c in 0..self.contacts.len() {
            let p = self.contacts[c].point();
            for k in (0..n).filter(|&k| k / 2 != c) {
                let q = self.contacts[k / 2].point();
                let (rx, ry) = (q.x - p.x, q.y - p.y);
                let moment = |v: &[f64; 3]| rx * v[1] - ry * v[0];
                keep(-moment(&base[k]) / moment(&slope[k]));
            }
        }
        for i in 0..n {
            for j in i + 1..n {
                for k in j + 1..n {
                    if i / 2 == j / 2 || j / 2 == k / 2 {
                        continue;
                    }
                    let (a, b, c) = (
                        (&base[i], &slope[i]),
                        (&base[j], &slope[j]),
                        (&base[k], &slope[k]),
                    );
                    let [q0, q1, q2, q3] = cubic(a, b, c);
                    let scale = q0.abs().max(q1.abs()).max(q2.abs()).max(q3.abs());
                    if !(scale.is_finite() && scale > 0.0) {
                        continue;
                    }
                    let q = [q3 / scale, q2 / scale, q1 / scale, q0 / scale];
                    // Descartes' rule of signs: no change of sign among the coefficients,
                    // no positive root (and nothing to solve).
                    let signs = q
                        .iter()
                        .filter(|&&c| c != 0.0)
                        .map(|c| c.is_sign_positive());
                    let changes = signs
                        .clone()
                        .zip(signs.skip(1))
                        .filter(|(a, b)| a != b)
                        .count();
                    if changes == 0 {
                        continue;
                    }
                    let found = roots::find_roots_cubic(q[0], q[1], q[2], q[3]);
                    for &r in found.as_ref() {
                        keep(r);
                    }
                }
            }
        }
        roots.sort_by(f64::total_cmp);
        roots.dedup();
        roots
    }

    /// The breakpoint where force closure starts and a scale known to hold, by exact
    /// tests at points between breakpoints (a binary search: the verdict is monotone);
    /// `None` when no point between them holds.
    fn estimate(&self) -> Option<(f64, f64)> {
        let roots = self.breakpoints();
        // Between roots k and k + 1 (past the last for k = last).
        let between = |k: usize| match roots.get(k + 1) {
            Some(&next) => roots[k] + (next - roots[k]) / 2.0,
            None => (roots[k] * 2.0).min(self.top),
        };
        let (mut lo, mut hi) = (0usize, roots.len());
        let mut holding = None;
        while lo < hi {
            let mid = lo + (hi - lo) / 2;
            if self.holds(between(mid)) {
                hi = mid;
                holding = Some(between(mid));
            } else {
                lo = mid + 1;
            }
        }
        // Something held, so the search ended on a root below it.
        let holding = holding?;
        Some((roots[lo], holding))
    }

    /// For three contacts of positive weight, where the verdict changes, in floating
    /// point: a scale at or just above the change and one above it where the grasp
    /// probably holds (`None` when none does up to `2^60`, or the signs do not say).
    ///
    /// The verdict is the sign-split test read off the twenty determinants' signs
    /// ([`SignMask`]), and each determinant is a polynomial in `lambda` of degree at most 3
    /// (module docs): their coefficients once, then a bisection in the bits of `f64` on
    /// the verdict of the rounded signs until one determinant alone changes sign between
    /// the ends, then on that determinant alone (a few multiplications a step). Nothing
    /// here is certified: [`Scaled::bracket`] certifies what it finds, and a wrong guess
    /// costs only more exact tests.
    fn locate_three(&self, polys: &ThreeFingerSigns) -> Option<(f64, f64)> {
        let verdict = |mask: u32| SignMask::from_positive_bits(mask).is_force_closure();
        let top = 2f64.powi(60).min(self.top);
        // Most grasps need a scale near 1: the bisection starts from the powers of four
        // around it rather than from the whole range. Each end keeps its signs once
        // computed (`None`: not yet).
        let one = 1.0f64.min(top);
        let at_one = polys.mask(one);
        let (mut lo_at, mut hi_at) = ((0.0, None), (top, None));
        if verdict(at_one) {
            hi_at = (one, Some(at_one));
            for _ in 0..8 {
                let p = hi_at.0 * 0.25;
                let m = polys.mask(p);
                if !verdict(m) {
                    lo_at = (p, Some(m));
                    break;
                }
                hi_at = (p, Some(m));
            }
        } else {
            lo_at = (one, Some(at_one));
            for _ in 0..8 {
                let p = (lo_at.0 * 4.0).min(top);
                if p >= top {
                    break;
                }
                let m = polys.mask(p);
                if verdict(m) {
                    hi_at = (p, Some(m));
                    break;
                }
                lo_at = (p, Some(m));
            }
        }
        let signs = |(x, m): (f64, Option<u32>)| m.unwrap_or_else(|| polys.mask(x));
        let (mut lo, mut hi) = (f64::to_bits(lo_at.0), f64::to_bits(hi_at.0));
        let (mut at_lo, mut at_hi) = (signs(lo_at), signs(hi_at));
        if !verdict(at_hi) || verdict(at_lo) {
            return None;
        }
        while hi - lo > 1 && (at_lo ^ at_hi).count_ones() > 1 {
            let mid = lo + (hi - lo) / 2;
            let m = polys.mask(f64::from_bits(mid));
            if verdict(m) {
                (hi, at_hi) = (mid, m);
            } else {
                (lo, at_lo) = (mid, m);
            }
        }
        let holds = f64::from_bits(hi);
        if (at_lo ^ at_hi).count_ones() == 1 {
            let bit = (at_lo ^ at_hi).trailing_zeros() as usize;
            let positive_at_hi = at_hi & (1 << bit) != 0;
            // Newton's method from the end nearer the root, kept inside the bracket, then
            // bisection for the last steps (or all of them, when it strays).
            let (a, b) = (f64::from_bits(lo), f64::from_bits(hi));
            let mut x = a + (b - a) / 2.0;
            for _ in 0..6 {
                let (v, slope) = polys.value_and_slope(bit, x);
                let next = x - v / slope;
                if !(next > a && next < b) {
                    break;
                }
                x = next;
            }
            let side = |x: f64| (polys.value(bit, x) > 0.0) == positive_at_hi;
            // Two ulps either side of Newton's estimate, when they bracket the change.
            let (near_lo, near_hi) = (
                x.to_bits().saturating_sub(2).max(lo),
                (x.to_bits() + 2).min(hi),
            );
            if !side(f64::from_bits(near_lo)) && side(f64::from_bits(near_hi)) {
                (lo, hi) = (near_lo, near_hi);
            }
            hi = bisect(lo, hi, side).1;
        }
        Some((f64::from_bits(hi), holds))
    }

    /// [`Scaled::bracket`] from an estimate alone, given no force closure at 0: the first
    /// test that holds certifies the upper end, so no test is spent beforehand on a scale
    /// known to hold; the gallop upwards stops at `hint` (where the grasp probably holds),
    /// and `None` says it does not hold there either.
    ///
    /// The first exact test, at `start`, usually computes the one small determinant in
    /// double-double (about 106 bits), where the floating-point estimate had the rounded
    /// cubic's few ulps of error: one Newton step from that value says which two adjacent
    /// values the answer is ([`ThreeFingerSigns::upper_after`]), and they are tested
    /// next. Only the exact tests decide; a wrong prediction costs the gallop's tests.
    fn bracket_from(&self, start: f64, hint: f64, polys: &ThreeFingerSigns) -> Option<MinFriction> {
        if !(start > 0.0 && start <= hint) {
            return None;
        }
        let s = start.to_bits();
        let (holds, small) = self.holds_near(start);
        // What is known: a scale that does not hold (0 does not) and one that does.
        let (mut lo, mut hi) = if holds { (0, Some(s)) } else { (s, None) };
        if let Some(p) = small.and_then(|(bit, value)| polys.upper_after(bit, value, start)) {
            for probe in [p - 1, p] {
                let inside = probe > lo && hi.is_none_or(|h| probe < h);
                if inside {
                    if self.holds(f64::from_bits(probe)) {
                        hi = Some(probe);
                    } else {
                        lo = probe;
                    }
                }
            }
        }
        let (lo, hi) = match hi {
            Some(h) if h - lo == 1 => (lo, h),
            Some(h) => self.gallop_down(lo, h),
            None => self.gallop_up(lo, hint.to_bits(), false)?,
        };
        Some(halve(lo, hi, |x| self.holds(x)))
    }

    /// The certified bracket, given no force closure at 0 and force closure at `holds`:
    /// an exact search in the bits of `f64`, galloping out from `start` and then halving.
    fn bracket(&self, start: Option<f64>, holds: f64) -> MinFriction {
        let (mut lo, mut hi) = (0u64, holds.to_bits());
        if let Some(start) = start.filter(|&s| s > 0.0 && s < holds) {
            let s = start.to_bits().clamp(lo + 1, hi - 1);
            (lo, hi) = if self.holds(f64::from_bits(s)) {
                self.gallop_down(lo, s)
            } else {
                // `hi` holds: the gallop ends there at the latest.
                self.gallop_up(s, hi, true).unwrap_or((s, hi))
            };
        }
        halve(lo, hi, |x| self.holds(x))
    }

    /// Steps of 1, 1, 2, 4, ... ulps: an estimate is most often within two ulps of the
    /// answer, where a second step of one saves a test.
    fn step(k: u32) -> u64 {
        1u64 << k.saturating_sub(1).min(62)
    }

    /// From `hi`, which holds, down towards `lo`, which does not: the first probe that
    /// does not hold, and the last that did.
    fn gallop_down(&self, mut lo: u64, mut hi: u64) -> (u64, u64) {
        let mut k = 0;
        while hi - lo > 1 {
            let probe = hi.saturating_sub(Self::step(k)).max(lo + 1);
            if self.holds(f64::from_bits(probe)) {
                hi = probe;
                k += 1;
            } else {
                lo = probe;
                break;
            }
        }
        (lo, hi)
    }

    /// From `lo`, which does not hold, up towards `cap`: the last probe that did not hold
    /// and the first that did. `cap` is tested only when it is not known to hold
    /// (`cap_holds`); `None` when it was and did not.
    fn gallop_up(&self, mut lo: u64, cap: u64, cap_holds: bool) -> Option<(u64, u64)> {
        let mut k = 0;
        while cap - lo > 1 || !cap_holds {
            let probe = lo.saturating_add(Self::step(k)).min(cap);
            if probe == cap && cap_holds {
                return Some((lo, cap));
            }
            if self.holds(f64::from_bits(probe)) {
                return Some((lo, probe));
            }
            if probe == cap {
                return None;
            }
            lo = probe;
            k += 1;
        }
        Some((lo, cap))
    }
}

/// The twenty wrench determinants of three contacts as polynomials in the scale `lambda`
/// (coefficients of `1, lambda, lambda^2, lambda^3`, rounded), in [`SignMask`]'s bit
/// order: the eight of three contacts are cubics, the twelve of a contact's two edges and
/// a third edge are `-2 lambda w_c |n_c|^2` times the third edge's moment about the
/// contact, whose sign (for `lambda w_c > 0`) is that of the affine `-moment`.
struct ThreeFingerSigns {
    /// `coefficients[k][b]`: of `lambda^k` in determinant `b` (by power, so that the
    /// twenty evaluate side by side in vector lanes).
    coefficients: [[f64; 20]; 4],
}

/// The edges' sides `(s, t, u)` (`+1` for the `+` edge) of contacts A, B, C in the
/// determinant of [`SignMask`] bit `4 s' + 2 t' + u'` (`s' = 0` for the `+` edge).
const SIDES: [[f64; 3]; 8] = {
    const fn side(b: usize) -> f64 {
        if b == 0 {
            1.0
        } else {
            -1.0
        }
    }
    let mut sides = [[0.0; 3]; 8];
    let mut bit = 0;
    while bit < 8 {
        sides[bit] = [side(bit >> 2 & 1), side(bit >> 1 & 1), side(bit & 1)];
        bit += 1;
    }
    sides
};

impl ThreeFingerSigns {
    #[inline]
    fn new(contacts: &[Contact], weights: &[f64]) -> Option<ThreeFingerSigns> {
        let ([ka, kb, kc], [wa, wb, wc]) = (contacts, weights) else {
            return None;
        };
        if [wa, wb, wc].iter().any(|&&w| w <= 0.0) {
            return None;
        }
        // Contact `X`'s edges are the rows `N_X + s lambda T_X` (`s = +1, -1`): the normal
        // and `w perp(n)`, each with its moment about the coordinate origin.
        let row = |v: [f64; 2], p: Point| [v[0], v[1], p.x * v[1] - p.y * v[0]];
        let rows = |k: &Contact, w: f64| {
            let (p, n) = (k.point(), k.normal());
            (row([n.x, n.y], p), row([-w * n.y, w * n.x], p))
        };
        let ((na, ta), (nb, tb), (nc, tc)) = (rows(ka, *wa), rows(kb, *wb), rows(kc, *wc));
        // The eight determinants of one edge of each contact are multilinear in the rows:
        // `det(N_A + s T_A, N_B + t T_B, N_C + u T_C)` (lambda in the T's) from the eight
        // determinants of N's and T's, four cross products and eight dot products.
        let (nn, tn, nt, tt) = (
            cross(&nb, &nc),
            cross(&tb, &nc),
            cross(&nb, &tc),
            cross(&tb, &tc),
        );
        let d0 = dot(&na, &nn);
        let d1 = [dot(&ta, &nn), dot(&na, &tn), dot(&na, &nt)];
        let d2 = [dot(&ta, &tn), dot(&ta, &nt), dot(&na, &tt)];
        let d3 = dot(&ta, &tt);
        let mut coefficients = [[0.0; 20]; 4];
        for (bit, &[s, t, u]) in SIDES.iter().enumerate() {
            coefficients[0][bit] = d0;
            coefficients[1][bit] = s * d1[0] + t * d1[1] + u * d1[2];
            coefficients[2][bit] = s * t * d2[0] + s * u * d2[1] + t * u * d2[2];
            coefficients[3][bit] = s * t * u * d3;
        }
        // A contact `c`'s pair with an edge of contact `d`: `-moment` of that edge about
        // `c`'s point, affine in lambda; `SignMask::bit` numbers it `8 + 4 d + 2 [c is the
        // second contact after d] + side`.
        let points = [ka.point(), kb.point(), kc.point()];
        let normals = [ka.normal(), kb.normal(), kc.normal()];
        let w = [*wa, *wb, *wc];
        for d in 0..3 {
            let n = normals[d];
            for second in 0..2 {
                let c = (d + 1 + second) % 3;
                let (rx, ry) = (points[d].x - points[c].x, points[d].y - points[c].y);
                let moment = |v: [f64; 2]| rx * v[1] - ry * v[0];
                let base = -moment([n.x, n.y]);
                for (side, sign) in [1.0, -1.0].into_iter().enumerate() {
                    let bit = 8 + 4 * d + 2 * second + side;
                    let slope = -moment([sign * w[d] * -n.y, sign * w[d] * n.x]);
                    coefficients[0][bit] = base;
                    coefficients[1][bit] = slope;
                }
            }
        }
        coefficients
            .iter()
            .flatten()
            .all(|x| x.is_finite())
            .then_some(ThreeFingerSigns { coefficients })
    }

    /// Determinant `bit` at `lambda`, rounded.
    #[inline]
    fn value(&self, bit: usize, lambda: f64) -> f64 {
        let q = &self.coefficients;
        ((q[3][bit] * lambda + q[2][bit]) * lambda + q[1][bit]) * lambda + q[0][bit]
    }

    /// Determinant `bit` and its derivative at `lambda`, rounded.
    #[inline]
    fn value_and_slope(&self, bit: usize, lambda: f64) -> (f64, f64) {
        let q = &self.coefficients;
        let value = self.value(bit, lambda);
        let slope = (3.0 * q[3][bit] * lambda + 2.0 * q[2][bit]) * lambda + q[1][bit];
        (value, slope)
    }

    /// Where determinant `bit` changes sign near `x`, from its `value` at `x` (estimated
    /// in double-double by the exact test) and its rounded slope: one Newton step, as the
    /// bits of the smallest `f64` above the root (where the grasp holds, if this is the
    /// determinant whose sign makes the change). `None` when the step is not a few ulps
    /// (a flat or ill-conditioned determinant: the gallop's tests find the answer).
    fn upper_after(&self, bit: usize, value: f64, x: f64) -> Option<u64> {
        let (_, slope) = self.value_and_slope(bit, x);
        let ulp = x.next_up() - x;
        // The root is `x - t` ulps; the floats above it are `x - j` ulps for `j < t`.
        let t = value / slope / ulp;
        if t.is_nan() || t.abs() >= 1024.0 {
            return None;
        }
        let j = t.ceil() as i64 - 1;
        let p = x.to_bits().checked_add_signed(-j)?;
        (p > 1).then_some(p)
    }

    /// The rounded signs at `lambda`: bit `b` set where determinant `b` is positive.
    #[inline]
    fn mask(&self, lambda: f64) -> u32 {
        let mut value = [0.0; 20];
        for (b, v) in value.iter_mut().enumerate() {
            *v = self.value(b, lambda);
        }
        value
            .iter()
            .enumerate()
            .fold(0, |m, (b, &v)| m | (u32::from(v > 0.0) << b))
    }
}

/// Whether the contacts are force closure with every friction cone of positive weight
/// opened to the closed half-plane `{f : f . n >= 0}` (the others frictionless), exactly.
///
/// That half-plane is the cone generated by `n`, `perp(n)` and `-perp(n)`, three
/// frictionless contacts at the same point (`perp(n)` is exact: a swap and a negation),
/// so the question is the library's own force-closure test on `3d` frictionless cones.
fn closure_with_half_planes(contacts: &[Contact], weights: &[f64]) -> bool {
    let frictionless = Friction::from_valid(0.0);
    let cones: Vec<FrictionCone> = contacts
        .iter()
        .zip(weights)
        .flat_map(|(&c, &w)| {
            let n = c.normal();
            let directions = if w > 0.0 {
                vec![n, Point::new(-n.y, n.x), Point::new(n.y, -n.x)]
            } else {
                // A contact without friction at every scale keeps its normal force only.
                vec![n]
            };
            directions
                .into_iter()
                .map(move |direction| FrictionCone::new(c.with_normal(direction), frictionless))
        })
        .collect();
    is_force_closure_cones(&cones)
}

/// The infimum of the friction coefficients (shared by all contacts) that make the
/// contacts force closure, certified: two adjacent `f64` values, exact tests at both (module
/// docs: the roots of the wrench determinants as cubics in `mu` say where to look). The
/// same answer as [`min_friction_by_bisection`], bit for bit, in a few exact tests near the
/// boundary instead of 64.
///
/// ```
/// use forceclosure::{friction::{min_friction, MinFriction}, Contact};
/// // Two fingers squeezing along a line at 45 degrees to both normals need mu > 1.
/// let contacts = [Contact::new([-1.0, 0.0], [1.0, 1.0])?, Contact::new([1.0, 0.0], [-1.0, -1.0])?];
/// let MinFriction::Bracket { lower, upper } = min_friction(&contacts) else { unreachable!() };
/// assert_eq!((lower, upper), (1.0, 1.0f64.next_up()));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn min_friction(contacts: &[Contact]) -> MinFriction {
    const ONES: [f64; 8] = [1.0; 8];
    if let Some(weights) = ONES.get(..contacts.len()) {
        return search(contacts, weights);
    }
    let weights = vec![1.0; contacts.len()];
    search(contacts, &weights)
}

/// For contacts with their own friction coefficients (`cones`), the smallest scale
/// `lambda*` of all of them at once that gives force closure: a bracket of adjacent `f64`
/// scales, not force closure at the coefficients `lambda mu_i` (each product rounded to
/// `f64`) for the lower one, force closure for the upper one, both exact. Contacts with
/// `mu_i = 0` stay frictionless at every scale. With all `mu_i` equal to 1 it is
/// [`min_friction`].
///
/// ```
/// use forceclosure::{friction::{min_friction_scale, MinFriction}, Contact, Friction, FrictionCone};
/// // The 45-degree squeeze with coefficients 2 and 4: the pair holds once both exceed 1.
/// let cones = [
///     FrictionCone::new(Contact::new([-1.0, 0.0], [1.0, 1.0])?, Friction::new(2.0)?),
///     FrictionCone::new(Contact::new([1.0, 0.0], [-1.0, -1.0])?, Friction::new(4.0)?),
/// ];
/// let MinFriction::Bracket { lower, upper } = min_friction_scale(&cones) else { unreachable!() };
/// assert_eq!((lower, upper), (0.5, 0.5f64.next_up()));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn min_friction_scale(cones: &[FrictionCone]) -> MinFriction {
    let contacts: Vec<Contact> = cones.iter().map(|k| *k.contact()).collect();
    let weights: Vec<f64> = cones.iter().map(FrictionCone::mu).collect();
    match search(&contacts, &weights) {
        // Beyond f64 here is a product lambda mu_i overflowing, the largest coefficient's
        // first; with every mu_i = 1 it is the coefficient itself, as in `min_friction`.
        MinFriction::Never(NoFrictionSuffices::BeyondF64) if weights.iter().any(|&w| w != 1.0) => {
            let heaviest = weights.iter().copied().fold(0.0f64, f64::max);
            match weights.iter().position(|&w| w == heaviest && w > 0.0) {
                Some(contact) => MinFriction::Never(NoFrictionSuffices::ScaleBeyondF64 { contact }),
                None => MinFriction::Never(NoFrictionSuffices::BeyondF64),
            }
        }
        answer => answer,
    }
}

fn search(contacts: &[Contact], weights: &[f64]) -> MinFriction {
    // The largest scale whose products all stay finite.
    let heaviest = weights.iter().copied().fold(0.0f64, f64::max);
    let mut top = if heaviest > 1.0 {
        f64::MAX / heaviest
    } else {
        f64::MAX
    };
    while weights.iter().any(|&w| !(top * w).is_finite()) {
        top = top.next_down();
    }
    let scaled = Scaled {
        contacts,
        weights,
        top,
    };
    // Without friction each contact gives one wrench, and fewer than four vectors never
    // positively span R^3: the test is needed from four contacts on.
    if contacts.len() >= 4 && scaled.holds(0.0) {
        return MinFriction::Frictionless;
    }
    // Three contacts: where the rounded signs say the verdict changes, certified by the
    // exact tests of the bracket's search (and the search below when they do not hold).
    if let Some(polys) = ThreeFingerSigns::new(contacts, weights) {
        if let Some((start, hint)) = scaled.locate_three(&polys) {
            if let Some(answer) = scaled.bracket_from(start, hint, &polys) {
                return answer;
            }
        }
    }
    // A large scale still in the fast filter's range: grasps that do not hold there (most
    // of those no friction saves) skip the estimate, whose tests would all fail.
    let large = 2f64.powi(60).min(top);
    if heaviest > 0.0 && scaled.holds(large) {
        return match scaled.estimate() {
            Some((start, holds)) => scaled.bracket(Some(start), holds.min(large)),
            None => scaled.bracket(None, large),
        };
    }
    // Nothing holds up to `large`. Cones opened to half-planes contain every cone, so if
    // even they leave a wrench unresisted no scale helps; otherwise the exact test at the
    // largest scale says whether any does (a test on huge coefficients, the slow stage of
    // the filter, so only here).
    if !closure_with_half_planes(contacts, weights) {
        return MinFriction::Never(NoFrictionSuffices::HalfPlanesInsufficient);
    }
    if heaviest == 0.0 || !scaled.holds(top) {
        return MinFriction::Never(NoFrictionSuffices::BeyondF64);
    }
    halve(large.to_bits(), top.to_bits(), |x| scaled.holds(x))
}

/// The same bracket by plain bisection on the bits of `f64`, about 64 exact tests: the
/// reference [`min_friction`] is held to (by the tests, bit for bit).
///
/// ```
/// use forceclosure::{friction::{min_friction, min_friction_by_bisection}, Contact};
/// let contacts = [Contact::new([-1.0, 0.0], [1.0, 1.0])?, Contact::new([1.0, 0.0], [-1.0, -1.0])?];
/// assert_eq!(min_friction_by_bisection(&contacts), min_friction(&contacts));
/// # Ok::<(), forceclosure::InputError>(())
/// ```
pub fn min_friction_by_bisection(contacts: &[Contact]) -> MinFriction {
    if closure_at(contacts, 0.0) {
        return MinFriction::Frictionless;
    }
    if !closure_at(contacts, f64::MAX) {
        let ones = vec![1.0; contacts.len()];
        return MinFriction::Never(if closure_with_half_planes(contacts, &ones) {
            NoFrictionSuffices::BeyondF64
        } else {
            NoFrictionSuffices::HalfPlanesInsufficient
        });
    }
    halve(0, f64::MAX.to_bits(), |mu| closure_at(contacts, mu))
}

/// Bisection on the bits of non-negative `f64` values between `lo`, where `holds` is
/// false, and `hi`, where it is true, down to adjacent values.
fn bisect(mut lo: u64, mut hi: u64, holds: impl Fn(f64) -> bool) -> (u64, u64) {
    while hi - lo > 1 {
        let mid = lo + (hi - lo) / 2;
        if holds(f64::from_bits(mid)) {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    (lo, hi)
}

/// The two edges `n + s w perp(n)` (`s = +1`, then `-1`) of a contact with weight `w` as
/// lines in the scale `lambda`: `base + lambda slope`, each with its moment about the
/// coordinate origin as a third coordinate (rounded).
fn edge_lines(c: &Contact, w: f64) -> [([f64; 3], [f64; 3]); 2] {
    let (p, n) = (c.point(), c.normal());
    let t = [-n.y, n.x];
    let moment = |v: [f64; 2]| p.x * v[1] - p.y * v[0];
    [1.0, -1.0].map(|side| {
        let d = [side * w * t[0], side * w * t[1]];
        ([n.x, n.y, moment([n.x, n.y])], [d[0], d[1], moment(d)])
    })
}

/// `b x c`, rounded.
fn cross(b: &[f64; 3], c: &[f64; 3]) -> [f64; 3] {
    [
        b[1] * c[2] - b[2] * c[1],
        b[2] * c[0] - b[0] * c[2],
        b[0] * c[1] - b[1] * c[0],
    ]
}

/// `a . v`, rounded.
fn dot(a: &[f64; 3], v: &[f64; 3]) -> f64 {
    a[0] * v[0] + a[1] * v[1] + a[2] * v[2]
}

/// `det(a, b, c)` of three affine rows `base + lambda slope` as a cubic in `lambda`
/// (coefficients of `1, lambda, lambda^2, lambda^3`, rounded): `a . (b x c)`, with the
/// four cross products of `b`'s and `c`'s parts once.
fn cubic(
    a: (&[f64; 3], &[f64; 3]),
    b: (&[f64; 3], &[f64; 3]),
    c: (&[f64; 3], &[f64; 3]),
) -> [f64; 4] {
    let (b0c0, b0c1, b1c0, b1c1) = (
        cross(b.0, c.0),
        cross(b.0, c.1),
        cross(b.1, c.0),
        cross(b.1, c.1),
    );
    let mixed = [b0c1[0] + b1c0[0], b0c1[1] + b1c0[1], b0c1[2] + b1c0[2]];
    [
        dot(a.0, &b0c0),
        dot(a.1, &b0c0) + dot(a.0, &mixed),
        dot(a.1, &mixed) + dot(a.0, &b1c1),
        dot(a.1, &b1c1),
    ]
}

/// [`bisect`] on the bits of non-negative `f64` values (ordered as their bit patterns),
/// the adjacent pair as the bracket.
fn halve(lo: u64, hi: u64, holds: impl Fn(f64) -> bool) -> MinFriction {
    let (lo, hi) = bisect(lo, hi, holds);
    MinFriction::Bracket {
        lower: f64::from_bits(lo),
        upper: f64::from_bits(hi),
    }
}
