//! Signs of plain plane geometry on `f64` points, exact for every finite input (the
//! `robust` crate's `orient2d` is not, once products underflow): what the polygon's
//! validation needs.
//!
//! | predicate | polynomial | degree |
//! |---|---|---|
//! | [`orientation`] | `(b - a) x (c - a)` | 2 |
//! | [`doubled_area_sign`] | `sum_i v_i x v_{i+1}` | 2 |

use super::signs::exact_sign;
use super::vocabulary::{Ring, Sign};
use crate::contact::Point;

fn orient<T: Ring>(a: Point, b: Point, c: Point) -> T {
    let (ax, ay) = (T::leaf(a.x), T::leaf(a.y));
    let (ux, uy) = (T::leaf(b.x).sub(&ax), T::leaf(b.y).sub(&ay));
    let (vx, vy) = (T::leaf(c.x).sub(&ax), T::leaf(c.y).sub(&ay));
    ux.mul(&vy).sub(&uy.mul(&vx))
}

fn doubled_area<T: Ring>(v: &[Point]) -> T {
    let n = v.len();
    (0..n).fold(T::leaf(0.0), |sum, i| {
        let (p, q) = (v[i], v[(i + 1) % n]);
        sum.add(
            &T::leaf(p.x)
                .mul(&T::leaf(q.y))
                .sub(&T::leaf(p.y).mul(&T::leaf(q.x))),
        )
    })
}

/// Sign of `(b - a) x (c - a)`: positive when `a`, `b`, `c` turn counter-clockwise
/// (degree 2).
///
/// ```
/// use forceclosure::{predicates::plane::orientation, Point, Sign};
/// let (a, b) = (Point::new(0.0, 0.0), Point::new(1.0, 0.0));
/// assert_eq!(orientation(a, b, Point::new(0.5, 1e-300)), Sign::Positive);
/// assert_eq!(orientation(a, b, Point::new(7.0, 0.0)), Sign::Zero);
/// ```
pub fn orientation(a: Point, b: Point, c: Point) -> Sign {
    exact_sign!(orient(a, b, c))
}

/// Sign of twice the signed area of the polygon `v` (the shoelace sum, degree 2): positive
/// for a counter-clockwise simple polygon.
pub fn doubled_area_sign(v: &[Point]) -> Sign {
    exact_sign!(doubled_area(v))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::Dyadic;

    #[test]
    fn the_plane_predicates_are_their_polynomials_signs() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(6);
        let mut seen = [0usize; 3];
        for round in 0..4000 {
            let scale = [1.0, 1e-300, 1e300, 2f64.powi(-1070)][round % 4];
            let mut r = || -> f64 {
                if round % 3 == 0 {
                    f64::from(rng.random_range(-2i8..=2)) * scale
                } else {
                    rng.random_range(-1.0..1.0) * scale
                }
            };
            let v: Vec<Point> = (0..5).map(|_| Point::new(r(), r())).collect();
            let exact = orient::<Dyadic>(v[0], v[1], v[2]).sign();
            assert_eq!(orientation(v[0], v[1], v[2]), exact, "{v:?}");
            assert_eq!(
                doubled_area_sign(&v),
                doubled_area::<Dyadic>(&v).sign(),
                "{v:?}"
            );
            seen[exact as usize] += 1;
        }
        assert!(seen.iter().all(|&n| n > 150), "{seen:?}");
    }
}
