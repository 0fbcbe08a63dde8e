//! What the unit tests of several modules share: grasp builders and the check of a
//! kernel's sign mask against the exact predicate. Compiled for tests only.

use crate::contact::{Contact, Friction, FrictionCone};
use crate::predicates::{wrench_orientation, EdgeId, Sign};
use crate::three_fingers::SignMask;

/// A friction cone from raw values that are known to be valid.
pub(crate) fn cone(x: f64, y: f64, nx: f64, ny: f64, mu: f64) -> FrictionCone {
    FrictionCone::new(
        Contact::new([x, y], [nx, ny]).unwrap(),
        Friction::new(mu).unwrap(),
    )
}

/// A random grasp whose second contact lies `2^-k` (`k` drawn from `exponents`) off
/// the line of the first contact's edge `n + mu n'`, so that the moment of that edge
/// about it is small.
pub(crate) fn grasp_near_an_edge_line(
    rng: &mut impl rand::Rng,
    exponents: std::ops::Range<i32>,
) -> [FrictionCone; 3] {
    let offset = 2f64.powi(-rng.random_range(exponents));
    let mut r = || -> f64 { rng.random_range(-3.0..3.0) };
    let (x, y, nx, ny, mu) = (r(), r(), r(), r(), r().abs() + 0.01);
    let (ex, ey) = (nx - mu * ny, ny + mu * nx);
    let t = r();
    let near = cone(
        x + t * ex - offset * ey,
        y + t * ey + offset * ex,
        r(),
        r(),
        0.5,
    );
    [cone(x, y, nx, ny, mu), near, cone(r(), r(), r(), r(), 0.5)]
}

/// Each of the twenty bits of a kernel's `mask` (see [`SignMask`]) against the exact
/// predicate: set exactly when the determinant is positive, and none of them zero.
pub(crate) fn assert_signs_are_exact(cones: &[FrictionCone; 3], mask: SignMask) {
    let e = |x: usize| EdgeId::from_index(x).of(cones);
    for i in 0..6 {
        for j in i + 1..6 {
            for k in j + 1..6 {
                let exact = wrench_orientation(e(i), e(j), e(k));
                let sign = if mask.is_positive(i, j, k) {
                    Sign::Positive
                } else {
                    Sign::Negative
                };
                assert_eq!(exact, sign, "triple {i} {j} {k}: {cones:?}");
            }
        }
    }
}
