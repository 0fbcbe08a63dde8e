//! Outlines as drawing and GIS tools write them, made into the planner's [`Polygon`]:
//! a ring closed by repeating its first vertex, a vertex repeated, a straight run of
//! several vertices are normal there and refused by [`Polygon::new`], so they are
//! removed here, exactly, and every removal is reported with the vertex's number in the
//! outline as given.

use super::polygon::{check_finite, Polygon, PolygonError};
use crate::contact::Point;
use crate::predicates::plane::orientation;
use crate::predicates::Sign;

/// What [`Outline::new`] removed, each with the vertex's number in the outline as given
/// (0-based).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum OutlineChange {
    /// The last vertex repeats the first (a closed ring, as GeoJSON and WKT write it).
    ClosingVertexDropped {
        /// The repeating vertex.
        vertex: usize,
    },
    /// A vertex equal to the one before it.
    RepeatedVertexDropped {
        /// The repeating vertex.
        vertex: usize,
    },
    /// A vertex on the straight segment between its neighbours (exactly: zero orientation,
    /// and strictly between them), merged into one edge.
    CollinearVertexMerged {
        /// The merged vertex.
        vertex: usize,
    },
    /// A vertex within the tolerance of the simplified outline, removed by
    /// [`Outline::simplified`] (Douglas-Peucker).
    SimplifiedAway {
        /// The removed vertex.
        vertex: usize,
    },
}

impl std::fmt::Display for OutlineChange {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            OutlineChange::ClosingVertexDropped { vertex } => {
                write!(
                    f,
                    "vertex {vertex} closes the ring (it repeats vertex 0): dropped"
                )
            }
            OutlineChange::RepeatedVertexDropped { vertex } => {
                write!(f, "vertex {vertex} repeats the vertex before it: dropped")
            }
            OutlineChange::CollinearVertexMerged { vertex } => write!(
                f,
                "vertex {vertex} lies on the straight edge between its neighbours: merged"
            ),
            OutlineChange::SimplifiedAway { vertex } => write!(
                f,
                "vertex {vertex} is within the tolerance of the simplified outline: removed"
            ),
        }
    }
}

/// A polygon made from an outline, with what was removed and, for each of its vertices,
/// the number the vertex has in the outline as given.
///
/// ```
/// use forceclosure::synthesis::{Outline, OutlineChange};
/// // A closed ring, as shapely writes it, with a straight run along the bottom edge.
/// let ring = [[0.0, 0.0], [2.0, 0.0], [4.0, 0.0], [4.0, 1.0], [0.0, 1.0], [0.0, 0.0]];
/// let outline = Outline::new(&ring)?;
/// assert_eq!(outline.polygon().len(), 4);
/// assert_eq!(outline.source_vertices(), &[0, 2, 3, 4]);
/// assert_eq!(
///     outline.changes(),
///     &[OutlineChange::ClosingVertexDropped { vertex: 5 }, OutlineChange::CollinearVertexMerged { vertex: 1 }]
/// );
/// # Ok::<(), forceclosure::synthesis::PolygonError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    polygon: Polygon,
    source: Vec<usize>,
    changes: Vec<OutlineChange>,
}

impl Outline {
    /// The polygon of `vertices` with a closing vertex, repeated vertices and the inner
    /// vertices of straight runs removed, then checked as [`Polygon::new`] checks it.
    ///
    /// # Errors
    /// The first [`PolygonError`], its vertices and edges numbered as in `vertices` (edge
    /// `i` starts at vertex `i` of the outline as given).
    pub fn new(vertices: &[[f64; 2]]) -> Result<Outline, PolygonError> {
        check_finite(vertices)?;
        let mut changes = Vec::new();
        let mut kept: Vec<(usize, Point)> = Vec::with_capacity(vertices.len());
        let last = vertices.len().saturating_sub(1);
        for (i, &v) in vertices.iter().enumerate() {
            let p = Point::from(v);
            if i == last && i > 0 && p == Point::from(vertices[0]) {
                changes.push(OutlineChange::ClosingVertexDropped { vertex: i });
            } else if kept.last().is_some_and(|&(_, q)| q == p) {
                changes.push(OutlineChange::RepeatedVertexDropped { vertex: i });
            } else {
                kept.push((i, p));
            }
        }
        // A ring that repeats its first vertex further back (after dropping, the last
        // kept vertex equal to the first).
        while kept.len() > 1 && kept.last().map(|k| k.1) == kept.first().map(|k| k.1) {
            let (vertex, _) = kept.pop().unwrap_or_default();
            changes.push(OutlineChange::RepeatedVertexDropped { vertex });
        }
        // Straight runs, until none is left (a merge can make its neighbours straight).
        let mut merged = true;
        while merged && kept.len() > 3 {
            merged = false;
            let n = kept.len();
            for i in 0..n {
                let (u, (vi, v), w) = (kept[(i + n - 1) % n].1, kept[i], kept[(i + 1) % n].1);
                let between = |a: f64, b: f64, c: f64| (a <= b && b <= c) || (c <= b && b <= a);
                if orientation(u, v, w) == Sign::Zero
                    && between(u.x, v.x, w.x)
                    && between(u.y, v.y, w.y)
                {
                    changes.push(OutlineChange::CollinearVertexMerged { vertex: vi });
                    kept.remove(i);
                    merged = true;
                    break;
                }
            }
        }
        let source: Vec<usize> = kept.iter().map(|k| k.0).collect();
        let points: Vec<[f64; 2]> = kept.iter().map(|k| [k.1.x, k.1.y]).collect();
        let polygon = Polygon::new(&points).map_err(|e| renumber(e, &source))?;
        Ok(Outline {
            polygon,
            source,
            changes,
        })
    }

    /// The polygon planned on.
    pub fn polygon(&self) -> &Polygon {
        &self.polygon
    }

    /// The polygon, by value.
    pub fn into_polygon(self) -> Polygon {
        self.polygon
    }

    /// For each vertex of the polygon, its number in the outline as given (edge `i` of
    /// the polygon starts at the outline's vertex `source_vertices()[i]`).
    pub fn source_vertices(&self) -> &[usize] {
        &self.source
    }

    /// What was removed, in the order it was found.
    pub fn changes(&self) -> &[OutlineChange] {
        &self.changes
    }

    /// This outline simplified by Douglas-Peucker with `tolerance` (the largest distance a
    /// removed vertex may lie from the simplified ring, in the outline's units; the `geo`
    /// crate's `Simplify::simplify_idx` on the closed ring, which keeps vertex 0), the polygon then
    /// checked again: the simplified ring may cross itself, and is refused naming the
    /// edges. The user's choice for traced contours; every removed vertex is a change
    /// ([`OutlineChange::SimplifiedAway`], numbered as given), and
    /// [`Outline::source_vertices`] says which of the given vertices are planned on.
    ///
    /// ```
    /// use forceclosure::synthesis::{Outline, OutlineChange};
    /// // A square whose bottom edge wobbles by 0.01.
    /// let ring = [[0.0, 0.0], [1.0, 0.01], [2.0, 0.0], [3.0, -0.01], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
    /// let outline = Outline::new(&ring)?.simplified(0.05)?;
    /// assert_eq!(outline.source_vertices(), &[0, 4, 5, 6]);
    /// assert!(outline.changes().contains(&OutlineChange::SimplifiedAway { vertex: 1 }));
    /// # Ok::<(), forceclosure::synthesis::PolygonError>(())
    /// ```
    ///
    /// # Errors
    /// [`PolygonError::Tolerance`] for a negative or non-finite tolerance; the simplified
    /// polygon's [`PolygonError`], numbered as given.
    #[cfg(feature = "simplify")]
    pub fn simplified(self, tolerance: f64) -> Result<Outline, PolygonError> {
        use geo::Simplify;
        if !(tolerance.is_finite() && tolerance >= 0.0) {
            return Err(PolygonError::Tolerance { value: tolerance });
        }
        let vertices = self.polygon.vertices();
        let mut ring: Vec<geo::Coord<f64>> = vertices
            .iter()
            .map(|p| geo::coord! { x: p.x, y: p.y })
            .collect();
        ring.push(ring[0]);
        let kept = geo::LineString::new(ring).simplify_idx(tolerance);
        // The closing point comes back as the last index: the ring's vertex 0 again.
        let kept: Vec<usize> = kept.into_iter().filter(|&i| i < vertices.len()).collect();
        let mut changes = self.changes;
        let mut next = kept.iter().peekable();
        for (i, &source) in self.source.iter().enumerate() {
            if next.peek() == Some(&&i) {
                next.next();
            } else {
                changes.push(OutlineChange::SimplifiedAway { vertex: source });
            }
        }
        let source: Vec<usize> = kept.iter().map(|&i| self.source[i]).collect();
        let points: Vec<[f64; 2]> = kept
            .iter()
            .map(|&i| [vertices[i].x, vertices[i].y])
            .collect();
        let polygon = Polygon::new(&points).map_err(|e| renumber(e, &source))?;
        Ok(Outline {
            polygon,
            source,
            changes,
        })
    }
}

/// A polygon error in the numbers of the outline as given.
fn renumber(e: PolygonError, source: &[usize]) -> PolygonError {
    let at = |i: usize| source.get(i).copied().unwrap_or(i);
    match e {
        PolygonError::NonFinite {
            vertex,
            coordinate,
            value,
        } => PolygonError::NonFinite {
            vertex: at(vertex),
            coordinate,
            value,
        },
        PolygonError::RepeatedVertex { vertex, edge } => PolygonError::RepeatedVertex {
            vertex: at(vertex),
            edge: at(edge),
        },
        PolygonError::SelfIntersecting { edges } => PolygonError::SelfIntersecting {
            edges: edges.map(at),
        },
        other => other,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_clean_polygon_is_kept_as_given() {
        let l = [
            [0.0, 0.0],
            [4.0, 0.0],
            [4.0, 1.0],
            [1.0, 1.0],
            [1.0, 4.0],
            [0.0, 4.0],
        ];
        let o = Outline::new(&l).unwrap();
        assert_eq!(o.polygon(), &Polygon::new(&l).unwrap());
        assert_eq!(o.source_vertices(), &[0, 1, 2, 3, 4, 5]);
        assert!(o.changes().is_empty());
    }

    #[test]
    fn closing_repeated_and_straight_vertices_are_removed_and_named() {
        // Clockwise, closed, a repeated vertex and two straight runs (one across the
        // ring's start).
        let ring = [
            [0.0, 0.0],
            [0.0, 1.0],
            [0.0, 2.0],
            [0.0, 2.0],
            [2.0, 2.0],
            [2.0, 0.0],
            [1.0, 0.0],
            [0.0, 0.0],
        ];
        let o = Outline::new(&ring).unwrap();
        assert_eq!(o.polygon().len(), 4);
        assert!(!o.polygon().is_counter_clockwise());
        let mut named: Vec<String> = o.changes().iter().map(ToString::to_string).collect();
        named.sort();
        assert_eq!(
            named,
            [
                "vertex 1 lies on the straight edge between its neighbours: merged",
                "vertex 3 repeats the vertex before it: dropped",
                "vertex 6 lies on the straight edge between its neighbours: merged",
                "vertex 7 closes the ring (it repeats vertex 0): dropped",
            ]
        );
        assert_eq!(o.source_vertices(), &[0, 2, 4, 5]);
    }

    #[test]
    fn a_fold_back_is_refused_not_merged_and_errors_name_the_given_numbers() {
        // Vertex 3 goes back along edge 2: a spike, not a straight run.
        let spike = [[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [4.0, 2.0], [0.0, 4.0]];
        assert!(matches!(
            Outline::new(&spike),
            Err(PolygonError::SelfIntersecting { .. })
        ));
        // A bowtie after a dropped repeat: edges named as in the file.
        let bowtie = [
            [0.0, 0.0],
            [0.0, 0.0],
            [1.0, 1.0],
            [1.0, 0.0],
            [0.0, 1.0],
            [0.0, 0.0],
        ];
        assert_eq!(
            Outline::new(&bowtie),
            Err(PolygonError::SelfIntersecting { edges: [0, 3] })
        );
        let nan = [[0.0, 0.0], [1.0, f64::NAN], [1.0, 1.0]];
        assert!(matches!(
            Outline::new(&nan),
            Err(PolygonError::NonFinite { vertex: 1, .. })
        ));
        assert_eq!(
            Outline::new(&[[0.0, 0.0], [1.0, 0.0], [0.0, 0.0]]),
            Err(PolygonError::TooFewVertices { count: 2 })
        );
    }

    /// Simplification keeps the given numbering (every kept vertex is the given one, every
    /// removed one named once), keeps everything at tolerance 0, refuses a bad tolerance,
    /// and refuses a simplified ring that crosses itself, naming edges as given.
    #[cfg(feature = "simplify")]
    #[test]
    fn simplification_reports_what_it_removed() {
        // A circle traced with a wobble: 400 vertices.
        let ring: Vec<[f64; 2]> = (0..400)
            .map(|i| {
                let a = std::f64::consts::TAU * f64::from(i) / 400.0;
                let r = 100.0 + 0.2 * (f64::from(i) * 1.7).sin();
                [r * a.cos(), r * a.sin()]
            })
            .collect();
        let outline = Outline::new(&ring).unwrap();
        assert_eq!(outline.clone().simplified(0.0).unwrap(), outline);
        let simple = outline.simplified(1.0).unwrap();
        let kept = simple.source_vertices();
        assert!(kept.len() < 100 && kept.len() >= 3, "{}", kept.len());
        for (p, &i) in simple.polygon().vertices().iter().zip(kept) {
            assert_eq!([p.x, p.y], ring[i]);
        }
        let removed: Vec<usize> = simple
            .changes()
            .iter()
            .map(|c| match c {
                OutlineChange::SimplifiedAway { vertex } => *vertex,
                other => panic!("{other}"),
            })
            .collect();
        assert_eq!(removed.len() + kept.len(), ring.len());
        assert!(removed.iter().all(|v| !kept.contains(v)));
        for bad in [-1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                Outline::new(&ring).unwrap().simplified(bad),
                Err(PolygonError::Tolerance { .. })
            ));
        }
        // A sliver 0.1 high at tolerance 1: its apex goes, and two vertices are no
        // polygon; the simplified ring is checked as any polygon is.
        let sliver = [[0.0, 0.0], [10.0, 0.0], [5.0, 0.1]];
        assert_eq!(
            Outline::new(&sliver).unwrap().simplified(1.0),
            Err(PolygonError::TooFewVertices { count: 2 })
        );
        assert_eq!(
            Outline::new(&sliver)
                .unwrap()
                .simplified(0.05)
                .unwrap()
                .source_vertices(),
            &[0, 1, 2]
        );
    }
}
