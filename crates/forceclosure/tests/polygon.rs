//! The polygon's validation, exact: each error names the vertex or the edges, at any
//! scale; either orientation gives inward normals.

use forceclosure::synthesis::{is_force_closure_on_edges, Polygon, PolygonError};
use forceclosure::Friction;

fn scaled(v: &[[f64; 2]], k: f64) -> Vec<[f64; 2]> {
    v.iter().map(|p| [p[0] * k, p[1] * k]).collect()
}

#[test]
fn bad_vertex_lists_are_refused_by_name() {
    use PolygonError::*;
    let cases: &[(&[[f64; 2]], PolygonError)] = &[
        (&[[0.0, 0.0], [1.0, 0.0]], TooFewVertices { count: 2 }),
        (
            &[[0.0, 0.0], [1.0, f64::NAN], [0.0, 1.0]],
            NonFinite {
                vertex: 1,
                coordinate: "y",
                value: f64::NAN,
            },
        ),
        (
            &[[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 1.0]],
            RepeatedVertex { vertex: 2, edge: 1 },
        ),
        (
            &[[0.0, 0.0], [1.0, 0.0], [0.0, 1.0], [0.0, 0.0]],
            RepeatedVertex { vertex: 0, edge: 3 },
        ),
        (&[[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]], ZeroArea),
        // A bowtie, a vertex touching a non-adjacent edge, an edge folding back.
        (
            &[[0.0, 0.0], [2.0, 2.0], [2.0, 0.0], [0.0, 2.0]],
            SelfIntersecting { edges: [0, 2] },
        ),
        (
            &[[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [2.0, 0.0], [0.0, 4.0]],
            SelfIntersecting { edges: [0, 2] },
        ),
        (
            &[[0.0, 0.0], [4.0, 0.0], [2.0, 0.0], [2.0, 3.0]],
            SelfIntersecting { edges: [0, 1] },
        ),
    ];
    for (vertices, expected) in cases {
        let got = Polygon::new(vertices).unwrap_err();
        // NaN != NaN: compare the message instead.
        assert_eq!(got.to_string(), expected.to_string(), "{vertices:?}");
        for k in [1e-300, 1e300, 2f64.powi(-1060)] {
            if matches!(expected, SelfIntersecting { .. } | ZeroArea) {
                assert_eq!(
                    Polygon::new(&scaled(vertices, k)).unwrap_err(),
                    *expected,
                    "{k}"
                );
            }
        }
    }
}

#[test]
fn simple_polygons_of_either_orientation_give_inward_normals() {
    // An L shape and a square, each both ways round, at three scales.
    let shapes: [&[[f64; 2]]; 2] = [
        &[
            [0.0, 0.0],
            [2.0, 0.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 2.0],
            [0.0, 2.0],
        ],
        &[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
    ];
    let f = Friction::new(0.4).unwrap();
    for shape in shapes {
        for k in [1.0, 1e-300, 1e200] {
            let ccw = scaled(shape, k);
            let mut cw = ccw.clone();
            cw.reverse();
            let (p, q) = (Polygon::new(&ccw).unwrap(), Polygon::new(&cw).unwrap());
            assert!(p.is_counter_clockwise() && !q.is_counter_clockwise());
            // Square sides 0 and 2 (bottom and top) with a finger each, plus a third on a
            // side, hold in both orientations: the normals point inward either way.
            let n = shape.len();
            let grasp = |poly: &Polygon, edges: [usize; 3]| {
                let c: Vec<_> = edges
                    .iter()
                    .map(|&e| poly.edge_contact(e, 0.5, f).unwrap())
                    .collect();
                is_force_closure_on_edges(&c)
            };
            if n == 4 {
                assert!(grasp(&p, [0, 1, 2]) && grasp(&p, [0, 1, 3]), "{k}");
                // Reversed, edge i of cw is edge n - 2 - i of ccw (mod n).
                let back = |e: usize| (2 * n - 2 - e) % n;
                assert!(grasp(&q, [back(0), back(1), back(2)]), "{k}");
            }
            for e in 0..n {
                let c = q.edge_contact(e, 0.25, f).unwrap();
                // The contact point lies on the edge as given, a quarter of the way along.
                let (a, b) = q.edge(e);
                let pt = c.approximate_point();
                let expect = [a.x + 0.25 * (b.x - a.x), a.y + 0.25 * (b.y - a.y)];
                assert!(
                    (pt.x - expect[0]).abs() <= 1e-15 * k && (pt.y - expect[1]).abs() <= 1e-15 * k
                );
            }
        }
    }
}
