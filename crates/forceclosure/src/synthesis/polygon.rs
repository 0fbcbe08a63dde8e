//! The object: a simple polygon, convex or not, without holes, validated exactly.

use crate::contact::{Contact, Friction, Point};
use crate::edge_contact::EdgeContact;
use crate::error::InputError;
use crate::predicates::plane::{doubled_area_sign, orientation};
use crate::predicates::Sign;

/// Why a list of vertices is not a simple polygon. Vertices and edges are 0-based; edge
/// `i` runs from vertex `i` to vertex `i + 1` (cyclically), as given.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PolygonError {
    /// Fewer than three vertices.
    #[error("a polygon needs at least 3 vertices, got {count}")]
    TooFewVertices {
        /// How many were given.
        count: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error(
        "vertex {vertex}: coordinate {coordinate} is {value} (every coordinate must be finite)"
    )]
    NonFinite {
        /// The vertex.
        vertex: usize,
        /// `"x"` or `"y"`.
        coordinate: &'static str,
        /// The value.
        value: f64,
    },
    /// A vertex equals the next one, so an edge has no length.
    #[error("vertex {vertex} repeats the vertex before it: edge {edge} has zero length")]
    RepeatedVertex {
        /// The repeating vertex.
        vertex: usize,
        /// The edge of zero length.
        edge: usize,
    },
    /// The vertices enclose no area (all on one line, say).
    #[error("the polygon has zero area")]
    ZeroArea,
    /// A simplification tolerance that is negative or not finite.
    #[error("the simplification tolerance must be finite and at least 0, got {value}")]
    Tolerance {
        /// The tolerance given.
        value: f64,
    },
    /// Two edges meet other than at the vertex they share, or an edge folds back over the
    /// previous one.
    #[error("edges {} and {} intersect: the polygon is not simple", .edges[0], .edges[1])]
    SelfIntersecting {
        /// The two edges.
        edges: [usize; 2],
    },
}

/// The first coordinate that is NaN or infinite, as [`PolygonError::NonFinite`].
pub(super) fn check_finite(vertices: &[[f64; 2]]) -> Result<(), PolygonError> {
    for (vertex, v) in vertices.iter().enumerate() {
        for (coordinate, &value) in ["x", "y"].into_iter().zip(v) {
            if !value.is_finite() {
                return Err(PolygonError::NonFinite {
                    vertex,
                    coordinate,
                    value,
                });
            }
        }
    }
    Ok(())
}

/// A simple polygon, its edges numbered as given: edge `i` runs from vertex `i` to vertex
/// `i + 1`. Either orientation is accepted; the exact sign of the area says which, and
/// the inward normal of each edge follows from it.
///
/// ```
/// use forceclosure::synthesis::{Polygon, PolygonError};
/// // An L shape, clockwise.
/// let l = Polygon::new(&[[0.0, 0.0], [0.0, 2.0], [1.0, 2.0], [1.0, 1.0], [2.0, 1.0], [2.0, 0.0]])?;
/// assert!(!l.is_counter_clockwise());
/// let bowtie = Polygon::new(&[[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]);
/// assert_eq!(bowtie.unwrap_err(), PolygonError::SelfIntersecting { edges: [0, 2] });
/// # Ok::<(), PolygonError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    vertices: Vec<Point>,
    counter_clockwise: bool,
}

impl Polygon {
    /// The polygon of `vertices`, checked exactly: at least three, finite, no vertex equal
    /// to the next, no two edges meeting except consecutive ones at their shared vertex (an
    /// edge folding back over the previous one counts as meeting), nonzero area.
    ///
    /// # Errors
    /// The first [`PolygonError`], naming the vertex or the edges.
    pub fn new(vertices: &[[f64; 2]]) -> Result<Polygon, PolygonError> {
        let n = vertices.len();
        if n < 3 {
            return Err(PolygonError::TooFewVertices { count: n });
        }
        check_finite(vertices)?;
        let points: Vec<Point> = vertices.iter().map(|&v| Point::from(v)).collect();
        for i in 0..n {
            let next = (i + 1) % n;
            if points[next] == points[i] {
                return Err(PolygonError::RepeatedVertex {
                    vertex: next,
                    edge: i,
                });
            }
        }
        // All on one line: zero area, however the edges fold over each other.
        if (2..n).all(|k| orientation(points[0], points[1], points[k]) == Sign::Zero) {
            return Err(PolygonError::ZeroArea);
        }
        // Crossings before the area: a bowtie's signed area can be zero.
        if let Some(edges) = crossing_edges(&points) {
            return Err(PolygonError::SelfIntersecting { edges });
        }
        let area = doubled_area_sign(&points);
        if area == Sign::Zero {
            return Err(PolygonError::ZeroArea);
        }
        Ok(Polygon {
            vertices: points,
            counter_clockwise: area == Sign::Positive,
        })
    }

    /// The vertices, as given.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// The number of edges (and vertices).
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always `false`: a polygon has at least three edges.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// Whether the vertices were given counter-clockwise.
    pub fn is_counter_clockwise(&self) -> bool {
        self.counter_clockwise
    }

    /// The point at parameter `s` of edge `i`, `v_i + s (v_{i+1} - v_i)`, rounded to `f64`
    /// (finite for every polygon), for display and output; the predicates use the exact
    /// point.
    ///
    /// ```
    /// use forceclosure::synthesis::Polygon;
    /// let huge = Polygon::new(&[[-1.7e308, -1.7e308], [1.7e308, -1.7e308], [0.0, 1.7e308]])?;
    /// // b - a overflows on edge 1, the rounded point does not.
    /// assert!(huge.approximate_point(1, 0.5).x.is_finite());
    /// # Ok::<(), forceclosure::synthesis::PolygonError>(())
    /// ```
    ///
    /// # Panics
    /// When `i` is not an edge.
    pub fn approximate_point(&self, i: usize, s: f64) -> Point {
        let (a, b) = self.edge(i);
        crate::edge_contact::approximate_point(a, b, s)
    }

    /// The parameter the library's exact contact on an edge uses for the parameter `s` as
    /// given: `s` on a counter-clockwise polygon, `1 - s` on a clockwise one, whose edges
    /// [`edge_contact`](Polygon::edge_contact) takes from their end so that the normal
    /// points inward. The same map turns the library's parameters back (it is its own
    /// inverse wherever `1 - s` is exact: every grid `2^-k` and every `s` in `[0.5, 1]`;
    /// see [`turns_exactly`](Polygon::turns_exactly)). The one place the planner, the
    /// gaits and the fronts turn parameters.
    ///
    /// ```
    /// use forceclosure::synthesis::Polygon;
    /// let clockwise = Polygon::new(&[[0.0, 0.0], [0.0, 3.0], [4.0, 0.0]])?;
    /// assert_eq!(clockwise.turned(0.25), 0.75);
    /// let counter = Polygon::new(&[[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]])?;
    /// assert_eq!(counter.turned(0.25), 0.25);
    /// # Ok::<(), forceclosure::synthesis::PolygonError>(())
    /// ```
    pub fn turned(&self, s: f64) -> f64 {
        if self.counter_clockwise {
            s
        } else {
            1.0 - s
        }
    }

    /// Whether [`turned`](Polygon::turned) is exact at `s` (always on a counter-clockwise
    /// polygon; on a clockwise one for `s` in `[0.5, 1]` and on the grid `2^-53`).
    pub fn turns_exactly(&self, s: f64) -> bool {
        self.counter_clockwise || s >= 0.5 || (s * 2f64.powi(53)).fract() == 0.0
    }

    /// A box of parameters `[lower, upper]` turned by [`turned`](Polygon::turned), still
    /// `lower <= upper`: on a clockwise polygon the corners swap.
    pub fn turned_box(&self, lower: Vec<f64>, upper: Vec<f64>) -> (Vec<f64>, Vec<f64>) {
        if self.counter_clockwise {
            return (lower, upper);
        }
        let turn = |v: Vec<f64>| v.into_iter().map(|s| self.turned(s)).collect();
        (turn(upper), turn(lower))
    }

    /// The contact at parameter `s` of edge `i` rounded to `f64`: the point of
    /// [`approximate_point`](Polygon::approximate_point) with the edge's inward normal
    /// (`perp` of the edge's direction, turned by the orientation), for the ordinary tests
    /// and for drawing. The exact contact on the edge is
    /// [`edge_contact`](Polygon::edge_contact)'s; near a region's boundary the two can
    /// disagree, and the planner's certificates are about the exact one.
    ///
    /// ```
    /// use forceclosure::synthesis::Polygon;
    /// let square = Polygon::new(&[[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]])?;
    /// let c = square.approximate_contact(0, 0.25)?;
    /// assert_eq!((c.point().x, c.point().y), (0.5, 0.0));
    /// assert!(c.normal().y > 0.0 && c.normal().x == 0.0, "into the square");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// `i` out of range or `s` outside `[0, 1]`, as an [`InputError`].
    pub fn approximate_contact(&self, i: usize, s: f64) -> Result<Contact, InputError> {
        // Validates the edge and the parameter.
        self.edge_contact(i, s, Friction::new(0.0)?)?;
        let (a, b) = self.edge(i);
        let [dx, dy] = crate::edge_contact::approximate_direction(a, b);
        let normal = if self.counter_clockwise {
            [-dy, dx]
        } else {
            [dy, -dx]
        };
        Contact::new(self.approximate_point(i, s), normal)
    }

    /// Edge `i`, from vertex `i` to vertex `i + 1`.
    pub fn edge(&self, i: usize) -> (Point, Point) {
        (self.vertices[i], self.vertices[(i + 1) % self.len()])
    }

    /// A contact at parameter `s` of edge `i` (the point `v_i + s (v_{i+1} - v_i)`), with
    /// the edge's inward normal, exact: for a clockwise polygon the edge is taken from its
    /// end, at parameter `1 - s`, so that `perp(end - start)` points inward. (`1 - s` is
    /// exact for the parameters a grid of `2^-k` gives, and for every `s` in `[0.5, 1]`;
    /// otherwise it is the nearest `f64`.)
    ///
    /// # Errors
    /// `i` out of range or `s` outside `[0, 1]`, as an [`InputError`].
    pub fn edge_contact(
        &self,
        i: usize,
        s: f64,
        friction: Friction,
    ) -> Result<EdgeContact, InputError> {
        if i >= self.len() {
            return Err(InputError::ContactCount {
                expected: "an edge of the polygon",
                got: i,
            });
        }
        let (a, b) = self.edge(i);
        if self.counter_clockwise {
            EdgeContact::new(a, b, s, friction)
        } else {
            EdgeContact::new(b, a, self.turned(s), friction)
        }
    }
}

/// The first pair of edges that meet where they should not, by exact orientations: `O(n^2)`
/// pairs.
fn crossing_edges(v: &[Point]) -> Option<[usize; 2]> {
    let n = v.len();
    let edge = |i: usize| (v[i], v[(i + 1) % n]);
    for i in 0..n {
        // Consecutive edges share a vertex; they overlap beyond it when they fold back:
        // collinear, with the shared vertex not between the other two ends.
        let (a, b) = edge(i);
        let c = v[(i + 2) % n];
        if orientation(a, b, c) == Sign::Zero && !between(a, b, c) {
            return Some(sorted([i, (i + 1) % n]));
        }
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue; // consecutive through vertex 0
            }
            let (p, q) = edge(j);
            if segments_meet(a, b, p, q) {
                return Some([i, j]);
            }
        }
    }
    None
}

fn sorted([a, b]: [usize; 2]) -> [usize; 2] {
    [a.min(b), a.max(b)]
}

/// Whether `q` lies on the closed segment from `p` to `r`, given that the three are
/// collinear: by coordinates, exactly.
fn between(p: Point, q: Point, r: Point) -> bool {
    let within = |a: f64, b: f64, c: f64| a.min(c) <= b && b <= a.max(c);
    within(p.x, q.x, r.x) && within(p.y, q.y, r.y)
}

/// Whether the closed segments `ab` and `pq` have a point in common.
fn segments_meet(a: Point, b: Point, p: Point, q: Point) -> bool {
    let (o1, o2) = (orientation(a, b, p), orientation(a, b, q));
    let (o3, o4) = (orientation(p, q, a), orientation(p, q, b));
    if o1 != Sign::Zero && o1 == o2 || o3 != Sign::Zero && o3 == o4 {
        return false;
    }
    if [o1, o2, o3, o4] != [Sign::Zero; 4] {
        // The signs differ across both lines (or one end touches the other segment's line
        // between its ends).
        return (o1 != Sign::Zero || between(a, p, b))
            && (o2 != Sign::Zero || between(a, q, b))
            && (o3 != Sign::Zero || between(p, a, q))
            && (o4 != Sign::Zero || between(p, b, q));
    }
    // All four on one line: they meet when one holds an end of the other.
    between(a, p, b) || between(a, q, b) || between(p, a, q) || between(p, b, q)
}
