//! One tuple of edges, prepared once: whether its forces span the plane and its circuits
//! (module docs of [`super`]), neither of which depends on where the contacts sit, so
//! every grasp on the tuple is then decided by the signs of the circuits' values alone.

use crate::edge_contact::EdgeContact;
use crate::predicates::on_edges::{force_cross_sign, force_dot_sign, Circuit, EdgeForce};
use crate::predicates::{EdgeId, Sign};
use std::borrow::Cow;
use std::cell::Cell;

/// Where a grasp on edges stands (module docs of [`super`]): the forces do not span the
/// plane, or the parameters lie in `D`, or in `U` (both possible at once), or the grasp is
/// force closure.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Standing {
    NotSpanning,
    /// `in_d`: no circuit has `A > 0`; `in_u`: none has `A < 0`.
    Stuck {
        in_d: bool,
        in_u: bool,
    },
    ForceClosure,
}

/// The edges of a tuple with their circuits.
pub(crate) struct EdgeTuple<'a> {
    edges: Cow<'a, [EdgeContact]>,
    spans: bool,
    circuits: Vec<Circuit>,
    /// The circuit that answered last for each sign (grasps asked about one after the
    /// other tend to be near each other, so it is tried first).
    last: [Cell<usize>; 2],
}

impl<'a> EdgeTuple<'a> {
    /// Prepares `edges` (their parameters are ignored): the `C(2d, 2)` signs of the force
    /// crosses, whether the forces positively span the plane, and the circuits.
    pub(crate) fn new(edges: &'a [EdgeContact]) -> EdgeTuple<'a> {
        EdgeTuple::prepare(Cow::Borrowed(edges))
    }

    /// [`EdgeTuple::new`] keeping its own copy of the edges (for caches of tuples).
    pub(crate) fn owned(edges: Vec<EdgeContact>) -> EdgeTuple<'static> {
        EdgeTuple::prepare(Cow::Owned(edges))
    }

    fn prepare(owned: Cow<'a, [EdgeContact]>) -> EdgeTuple<'a> {
        let edges: &[EdgeContact] = &owned;
        let n = 2 * edges.len();
        let force = |i: usize| {
            let e = EdgeId::from_index(i);
            EdgeForce {
                contact: &edges[e.contact()],
                side: e.side(),
            }
        };
        let mut cross = vec![Sign::Zero; n * n];
        for i in 0..n {
            for j in i + 1..n {
                let s = force_cross_sign(force(i), force(j));
                cross[i * n + j] = s;
                cross[j * n + i] = s.flip();
            }
        }
        let c = |i: usize, j: usize| cross[i * n + j];
        // The forces positively span the plane iff no closed half-plane holds them all:
        // the line along each force has forces strictly on both sides.
        let spans = (0..n).all(|i| {
            let side = |s| (0..n).any(|j| c(i, j) == s);
            side(Sign::Positive) && side(Sign::Negative)
        });
        // A frictionless finger's two cone edges are one force (`n + 0 t = n - 0 t`, the
        // same vector at the same point): every circuit through its second edge is, as a
        // function of the parameters, the circuit through its first (the crosses with every
        // other force agree, so the orientation does too). Keeping one of each spares the
        // search below its duplicates, whose crossing orders are exact zeros that only the
        // last exact stage can decide (a frictionless 4-finger tuple had 56 candidate
        // triples for 4 distinct ones).
        let twin = |i: usize| i % 2 == 1 && edges[i / 2].mu() == 0.0;
        let kept: Vec<usize> = (0..n).filter(|&i| !twin(i)).collect();
        let mut circuits = Vec::new();
        if spans {
            for (a, &i) in kept.iter().enumerate() {
                for &j in &kept[a + 1..] {
                    if c(i, j) == Sign::Zero && force_dot_sign(force(i), force(j)) == Sign::Negative
                    {
                        circuits.push(Circuit::Pair(i, j));
                    }
                }
            }
            for (a, &i) in kept.iter().enumerate() {
                for (b, &j) in kept.iter().enumerate().skip(a + 1) {
                    for &k in &kept[b + 1..] {
                        let signs = [c(j, k), c(k, i), c(i, j)];
                        for o in [Sign::Positive, Sign::Negative] {
                            if signs == [o; 3] {
                                circuits.push(Circuit::Triple(i, j, k, o));
                            }
                        }
                    }
                }
            }
        }
        EdgeTuple {
            edges: owned,
            spans,
            circuits,
            last: [Cell::new(0), Cell::new(0)],
        }
    }

    pub(crate) fn edges(&self) -> &[EdgeContact] {
        &self.edges
    }

    pub(crate) fn len(&self) -> usize {
        self.edges.len()
    }

    pub(crate) fn spans(&self) -> bool {
        self.spans
    }

    pub(crate) fn circuits(&self) -> &[Circuit] {
        &self.circuits
    }

    /// The grasp at parameters `s` (each in `[0, 1]`).
    pub(crate) fn at(&self, s: &[f64]) -> Vec<EdgeContact> {
        self.edges.iter().zip(s).map(|(c, &s)| c.at(s)).collect()
    }

    /// Whether some circuit has the sign `want` (`Positive`: the grasp `contacts` is
    /// outside `D`; `Negative`: outside `U`).
    pub(crate) fn escapes(&self, contacts: &[EdgeContact], want: Sign) -> bool {
        let slot = &self.last[usize::from(want == Sign::Negative)];
        let n = self.circuits.len();
        let start = slot.get().min(n);
        let found = (start..n)
            .chain(0..start)
            .find(|&i| self.circuits[i].sign_at(contacts) == want);
        if let Some(i) = found {
            slot.set(i);
        }
        found.is_some()
    }

    /// The [`Standing`] of the grasp `contacts` on these edges.
    pub(crate) fn standing_of(&self, contacts: &[EdgeContact]) -> Standing {
        if !self.spans {
            return Standing::NotSpanning;
        }
        let (above, below) = (
            self.escapes(contacts, Sign::Positive),
            self.escapes(contacts, Sign::Negative),
        );
        if above && below {
            Standing::ForceClosure
        } else {
            Standing::Stuck {
                in_d: !above,
                in_u: !below,
            }
        }
    }

    /// The [`Standing`] at parameters `s`.
    pub(crate) fn standing(&self, s: &[f64]) -> Standing {
        self.standing_of(&self.at(s))
    }

    /// Whether the grasp at `s` is force closure.
    pub(crate) fn holds(&self, s: &[f64]) -> bool {
        self.standing(s) == Standing::ForceClosure
    }
}
