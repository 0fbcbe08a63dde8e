//! Every public predicate against its polynomial written out here in big-integer dyadics,
//! on inputs built to reach every stage: raw bit patterns, small integers (cancelled
//! zeros, coincident contacts) and small integers times powers of two from 2^-1074 to
//! 2^1000 (the wide filter, underflow, overflow of intermediate products).
#![no_main]

use forceclosure::predicates::{self, Axis, ConeEdge, Dyadic, Sign};
use forceclosure::{Contact, Friction, FrictionCone, Point, Side};
use libfuzzer_sys::fuzz_target;

const EXPONENTS: [i32; 12] = [0, 0, 0, -1, -60, -200, -600, -1000, -1070, -1074, 64, 1000];

/// `m 2^e`, exactly, for `e` down to -1074 (two in-range scalings).
fn scaled(m: f64, e: i32) -> f64 {
    let half = e / 2;
    m * 2f64.powi(half) * 2f64.powi(e - half)
}

/// The next value from the input: a raw `f64`, or a small integer times a power of two.
fn value(data: &mut &[u8]) -> f64 {
    let mut take = |n: usize| {
        let mut b = [0u8; 8];
        for (i, byte) in b.iter_mut().enumerate().take(n) {
            *byte = data.get(i).copied().unwrap_or(0);
        }
        *data = data.get(n..).unwrap_or(&[]);
        b
    };
    let tag = take(1)[0];
    if tag & 0x80 != 0 {
        f64::from_le_bytes(take(8))
    } else {
        let m = f64::from(i32::from(tag & 0x0f) - 8);
        scaled(m, EXPONENTS[usize::from(tag >> 4) % EXPONENTS.len()])
    }
}

fn d(x: f64) -> Dyadic {
    Dyadic::from_f64(x).expect("finite")
}

fn exact_edge(e: ConeEdge<'_>) -> [Dyadic; 2] {
    let n = e.cone.contact().normal();
    let (nx, ny, mu) = (d(n.x), d(n.y), d(e.cone.mu()));
    match e.side {
        Side::Plus => [&nx - &(&mu * &ny), &ny + &(&mu * &nx)],
        Side::Minus => [&nx + &(&mu * &ny), &ny - &(&mu * &nx)],
    }
}

fn cross(a: &[Dyadic; 2], b: &[Dyadic; 2]) -> Dyadic {
    &(&a[0] * &b[1]) - &(&a[1] * &b[0])
}

fn exact_moment(e: ConeEdge<'_>, o: Point) -> Dyadic {
    let c = e.cone.contact().point();
    cross(&[&d(c.x) - &d(o.x), &d(c.y) - &d(o.y)], &exact_edge(e))
}

/// The wrench about the coordinate origin.
fn exact_wrench(e: ConeEdge<'_>) -> [Dyadic; 3] {
    let [ex, ey] = exact_edge(e);
    let tau = exact_moment(e, Point::ORIGIN);
    [ex, ey, tau]
}

fn det3(a: &[Dyadic; 3], b: &[Dyadic; 3], c: &[Dyadic; 3]) -> Dyadic {
    let m0 = &(&b[1] * &c[2]) - &(&b[2] * &c[1]);
    let m1 = &(&b[0] * &c[2]) - &(&b[2] * &c[0]);
    let m2 = &(&b[0] * &c[1]) - &(&b[1] * &c[0]);
    &(&(&a[0] * &m0) - &(&a[1] * &m1)) + &(&a[2] * &m2)
}

fuzz_target!(|data: &[u8]| {
    let mut data = data;
    let mut cones = Vec::new();
    for _ in 0..4 {
        let [x, y, nx, ny, mu] = [(); 5].map(|_| value(&mut data));
        let (Ok(contact), Ok(friction)) = (Contact::new([x, y], [nx, ny]), Friction::new(mu.abs()))
        else {
            return;
        };
        cones.push(FrictionCone::new(contact, friction));
    }
    let [ox, oy, vx, vy] = [(); 4].map(|_| value(&mut data));
    if ![ox, oy, vx, vy].iter().all(|v| v.is_finite()) {
        return;
    }
    let (o, v) = (Point::new(ox, oy), Point::new(vx, vy));
    // Repeating cones makes paired determinants and coincident contacts.
    let pick = data.first().copied().unwrap_or(0);
    let k = |i: usize| &cones[(usize::from(pick) >> (2 * i)) % 4];
    let e = [0, 1, 2, 3].map(|i| ConeEdge {
        cone: k(i),
        side: Side::BOTH[(usize::from(pick) >> i) % 2],
    });

    assert_eq!(
        predicates::moment_sign(e[0], o),
        exact_moment(e[0], o).sign()
    );
    assert_eq!(
        predicates::edge_cross_sign(e[0], e[1]),
        cross(&exact_edge(e[0]), &exact_edge(e[1])).sign()
    );
    assert_eq!(
        predicates::direction_side(e[2], v),
        cross(&exact_edge(e[2]), &[d(v.x), d(v.y)]).sign()
    );
    let w = e.map(exact_wrench);
    let det = det3(&w[0], &w[1], &w[2]);
    assert_eq!(
        predicates::wrench_orientation(e[0], e[1], e[2]),
        det.sign(),
        "{e:?}"
    );
    let (ta, tb) = (exact_moment(e[0], o), exact_moment(e[1], o));
    let (ea, eb) = (exact_edge(e[0]), exact_edge(e[1]));
    let x_order = &(&ea[1] * &tb) - &(&eb[1] * &ta);
    let y_order = &(&eb[0] * &ta) - &(&ea[0] * &tb);
    assert_eq!(
        predicates::dual_coordinate_order(e[0], e[1], o, Axis::X),
        x_order.sign()
    );
    assert_eq!(
        predicates::dual_coordinate_order(e[0], e[1], o, Axis::Y),
        y_order.sign()
    );
    let turn =
        &(&det3(&w[0], &w[1], &w[3]) * &exact_moment(e[2], o)) - &(&det * &exact_moment(e[3], o));
    let s = predicates::dual_turn(e, o);
    assert_eq!(s, turn.sign(), "{e:?} {o:?}");
    let _: Sign = s;
});
