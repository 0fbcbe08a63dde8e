//! Finger gaits (`synthesis::plan_gait`) against a brute-force breadth-first search on the
//! grid graph, and every returned gait against the exact test: each held grasp, 1,000
//! points along the slides, 1,000 placements within the tolerance boxes.

use forceclosure::synthesis::{
    box_is_force_closure, is_force_closure_on_edges, plan_gait, FingerAt, Gait, GaitError,
    GaitOptions, GaitStep, Polygon,
};
use forceclosure::{EdgeContact, Friction};
use rand::{Rng, SeedableRng};
use std::collections::{HashMap, HashSet, VecDeque};

fn square() -> Polygon {
    Polygon::new(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]).unwrap()
}

fn hexagon() -> Polygon {
    let v: Vec<[f64; 2]> = (0..6)
        .map(|k| {
            let a = k as f64 * std::f64::consts::PI / 3.0;
            [a.cos(), a.sin()]
        })
        .collect();
    Polygon::new(&v).unwrap()
}

fn triangle() -> Polygon {
    Polygon::new(&[[0.0, 0.0], [4.0, 0.0], [0.0, 3.0]]).unwrap()
}

/// The same triangle listed clockwise: its edges are flipped inside the library.
fn triangle_clockwise() -> Polygon {
    Polygon::new(&[[0.0, 0.0], [0.0, 3.0], [4.0, 0.0]]).unwrap()
}

/// The brute force: grasps as sorted `(edge, m)` lists, every move tried directly with
/// the public box certificate (memoised), no monotonicity used.
struct Brute<'a> {
    polygon: &'a Polygon,
    friction: Friction,
    bits: u32,
    r: u64,
    spare: bool,
    hold: usize,
    memo: HashMap<Vec<(usize, u64, u64)>, bool>,
}

type Grasp = Vec<(usize, u64)>;

impl Brute<'_> {
    fn scale(&self) -> u64 {
        1 << self.bits
    }

    fn points(&self) -> Vec<(usize, u64)> {
        let (lo, hi) = (1 + self.r, self.scale() - 1 - self.r);
        (0..self.polygon.len())
            .flat_map(|e| (lo..=hi).map(move |m| (e, m)))
            .collect()
    }

    /// Every grasp of the box `[lo, hi] / 2^bits` per finger is force closure.
    fn box_holds(&mut self, boxes: &[(usize, u64, u64)]) -> bool {
        let mut key = boxes.to_vec();
        key.sort_unstable();
        if let Some(&v) = self.memo.get(&key) {
            return v;
        }
        let scale = self.scale() as f64;
        let ccw = self.polygon.is_counter_clockwise();
        let contacts: Vec<EdgeContact> = key
            .iter()
            .map(|&(e, _, _)| self.polygon.edge_contact(e, 0.5, self.friction).unwrap())
            .collect();
        // The library's parameters run from a clockwise polygon's edge end: 1 - s.
        let (lower, upper): (Vec<f64>, Vec<f64>) = key
            .iter()
            .map(|&(_, lo, hi)| {
                let (l, u) = (lo as f64 / scale, hi as f64 / scale);
                if ccw {
                    (l, u)
                } else {
                    (1.0 - u, 1.0 - l)
                }
            })
            .unzip();
        let v = box_is_force_closure(&contacts, &lower, &upper).unwrap();
        self.memo.insert(key, v);
        v
    }

    fn grasp_holds(&mut self, g: &Grasp) -> bool {
        let r = self.r;
        let boxes: Vec<_> = g.iter().map(|&(e, m)| (e, m - r, m + r)).collect();
        self.box_holds(&boxes)
    }

    fn neighbours(&mut self, g: &Grasp) -> Vec<Grasp> {
        let mut out = Vec::new();
        let r = self.r;
        if g.len() == self.hold {
            // Slides: any other point of the edge, nobody at or between.
            for i in 0..g.len() {
                let (e, m) = g[i];
                for (e2, t) in self.points() {
                    if e2 != e || t == m {
                        continue;
                    }
                    let (a, b) = (m.min(t), m.max(t));
                    let blocked = g
                        .iter()
                        .enumerate()
                        .any(|(j, &(ej, mj))| j != i && ej == e && a <= mj && mj <= b);
                    if blocked {
                        continue;
                    }
                    let boxes: Vec<_> = g
                        .iter()
                        .enumerate()
                        .map(|(j, &(ej, mj))| {
                            if j == i {
                                (e, a - r, b + r)
                            } else {
                                (ej, mj - r, mj + r)
                            }
                        })
                        .collect();
                    if self.box_holds(&boxes) {
                        let mut next = g.clone();
                        next[i] = (e, t);
                        next.sort_unstable();
                        out.push(next);
                    }
                }
            }
            if self.spare {
                for p in self.points() {
                    if g.contains(&p) {
                        continue;
                    }
                    let mut next = g.clone();
                    next.push(p);
                    next.sort_unstable();
                    if self.grasp_holds(&next) {
                        out.push(next);
                    }
                }
            }
        } else {
            for i in 0..g.len() {
                let mut next = g.clone();
                next.remove(i);
                if self.grasp_holds(&next) {
                    out.push(next);
                }
            }
        }
        out
    }

    /// Steps from `start` to every grasp reachable from it.
    fn distances(&mut self, start: &Grasp) -> HashMap<Grasp, usize> {
        let mut dist = HashMap::from([(start.clone(), 0)]);
        let mut queue = VecDeque::from([start.clone()]);
        while let Some(g) = queue.pop_front() {
            let d = dist[&g];
            for n in self.neighbours(&g) {
                if !dist.contains_key(&n) {
                    dist.insert(n.clone(), d + 1);
                    queue.push_back(n);
                }
            }
        }
        dist
    }

    /// Every certified grasp of `hold` fingers at distinct points.
    fn held_grasps(&mut self) -> Vec<Grasp> {
        let points = self.points();
        let mut out = Vec::new();
        let mut pick = vec![0usize; self.hold];
        fn rec(
            b: &mut Brute<'_>,
            points: &[(usize, u64)],
            pick: &mut Vec<usize>,
            depth: usize,
            from: usize,
            out: &mut Vec<Grasp>,
        ) {
            if depth == pick.len() {
                let g: Grasp = pick.iter().map(|&i| points[i]).collect();
                if b.grasp_holds(&g) {
                    out.push(g);
                }
                return;
            }
            for i in from..points.len() {
                pick[depth] = i;
                rec(b, points, pick, depth + 1, i + 1, out);
            }
        }
        rec(self, &points, &mut pick, 0, 0, &mut out);
        out
    }
}

fn fingers(g: &Grasp, bits: u32) -> Vec<FingerAt> {
    g.iter()
        .map(|&(edge, m)| FingerAt {
            edge,
            s: m as f64 / (1u64 << bits) as f64,
        })
        .collect()
}

fn exact_holds(polygon: &Polygon, friction: Friction, held: &[FingerAt]) -> bool {
    let contacts: Vec<EdgeContact> = held
        .iter()
        .map(|f| polygon.edge_contact(f.edge, f.s, friction).unwrap())
        .collect();
    is_force_closure_on_edges(&contacts)
}

/// Everything a returned gait promises, by the exact test on points: each held grasp,
/// consecutive grasps one finger apart, 1,000 points along the slides and 1,000 placements
/// within the boxes.
fn check_gait(
    polygon: &Polygon,
    friction: Friction,
    options: GaitOptions,
    gait: &Gait,
    rng: &mut impl Rng,
) {
    let held = |g: &[Option<FingerAt>]| -> Vec<FingerAt> { g.iter().flatten().copied().collect() };
    assert_eq!(gait.grasps.len(), gait.steps.len() + 1);
    for (i, g) in gait.grasps.iter().enumerate() {
        let h = held(g);
        assert!(
            h.len() == options.hold || h.len() == options.hold + 1,
            "grasp {i}: {} fingers",
            h.len()
        );
        assert!(
            exact_holds(polygon, friction, &h),
            "grasp {i} is not force closure: {h:?}"
        );
    }
    for (i, (step, pair)) in gait.steps.iter().zip(gait.grasps.windows(2)).enumerate() {
        let changed: Vec<usize> = (0..pair[0].len())
            .filter(|&f| pair[0][f] != pair[1][f])
            .collect();
        assert_eq!(changed.len(), 1, "step {i} changes one finger: {step:?}");
        let f = changed[0];
        match *step {
            GaitStep::Place { finger, edge, s } => {
                assert_eq!(
                    (finger, pair[0][f], pair[1][f]),
                    (f, None, Some(FingerAt { edge, s }))
                );
                assert_eq!(held(&pair[1]).len(), options.hold + 1);
            }
            GaitStep::Lift { finger } => {
                assert_eq!(finger, f);
                assert!(pair[0][f].is_some() && pair[1][f].is_none());
                assert_eq!(held(&pair[1]).len(), options.hold);
            }
            GaitStep::Slide {
                finger,
                edge,
                from,
                to,
            } => {
                assert_eq!(finger, f);
                assert_eq!(pair[0][f], Some(FingerAt { edge, s: from }));
                assert_eq!(pair[1][f], Some(FingerAt { edge, s: to }));
                let (a, b) = (from.min(to), from.max(to));
                for _ in 0..1000 {
                    let mut g = pair[0].clone();
                    g[f] = Some(FingerAt {
                        edge,
                        s: rng.random_range(a..=b),
                    });
                    assert!(
                        exact_holds(polygon, friction, &held(&g)),
                        "step {i}: a point of the slide does not hold"
                    );
                }
            }
            _ => unreachable!("no other steps"),
        }
    }
    let half = options.tolerance as f64 / (1u64 << options.bits) as f64;
    if half > 0.0 {
        for _ in 0..1000 {
            let g = &gait.grasps[rng.random_range(0..gait.grasps.len())];
            let moved: Vec<FingerAt> = held(g)
                .iter()
                .map(|f| FingerAt {
                    edge: f.edge,
                    s: rng.random_range(f.s - half..=f.s + half),
                })
                .collect();
            assert!(
                exact_holds(polygon, friction, &moved),
                "a placement within the tolerance does not hold: {moved:?}"
            );
        }
    }
}

/// For every start in `starts` and every certified goal: the gait's length is the brute
/// force's distance, or the goal is unreachable for both.
fn agree(name: &str, polygon: &Polygon, mu: f64, options: GaitOptions, starts: usize, seed: u64) {
    let friction = Friction::new(mu).unwrap();
    let mut brute = Brute {
        polygon,
        friction,
        bits: options.bits,
        r: options.tolerance.into(),
        spare: options.spare_finger,
        hold: options.hold,
        memo: HashMap::new(),
    };
    let all = brute.held_grasps();
    assert!(!all.is_empty(), "{name}: some grasp holds");
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let (mut reached, mut unreachable, mut compared) = (0, 0, 0);
    let mut seen = HashSet::new();
    for _ in 0..starts {
        let start = all[rng.random_range(0..all.len())].clone();
        if !seen.insert(start.clone()) {
            continue;
        }
        let dist = brute.distances(&start);
        // Every goal for small spaces; a sample beyond.
        let goals: Vec<&Grasp> = if all.len() <= 60 {
            all.iter().collect()
        } else {
            (0..60)
                .map(|_| &all[rng.random_range(0..all.len())])
                .collect()
        };
        for goal in goals {
            let got = plan_gait(
                polygon,
                friction,
                options,
                &fingers(&start, options.bits),
                &fingers(goal, options.bits),
            );
            compared += 1;
            match (dist.get(goal), got) {
                (Some(&d), Ok(gait)) => {
                    assert_eq!(gait.steps.len(), d, "{name}: {start:?} to {goal:?}");
                    check_gait(polygon, friction, options, &gait, &mut rng);
                    reached += 1;
                }
                (None, Err(GaitError::NotConnected { .. })) => unreachable += 1,
                (d, got) => {
                    panic!("{name}: {start:?} to {goal:?}: brute force {d:?}, plan_gait {got:?}")
                }
            }
        }
    }
    println!("{name}: {} certified grasps, {compared} start-goal pairs: {reached} gaits equal to the brute force's length, {unreachable} unreachable for both", all.len());
    assert!(reached > 0, "{name}: some goal is reachable");
}

#[test]
fn two_finger_gaits_have_the_brute_force_length() {
    let two = |bits| GaitOptions::new(2, bits);
    agree("square, 2 fingers, mu 1.2", &square(), 1.2, two(3), 3, 1);
    agree("hexagon, 2 fingers, mu 0.6", &hexagon(), 0.6, two(3), 3, 2);
    agree(
        "3-4-5 triangle, 2 fingers, mu 1.5",
        &triangle(),
        1.5,
        two(3),
        3,
        3,
    );
    agree(
        "clockwise triangle, 2 fingers, mu 1.5",
        &triangle_clockwise(),
        1.5,
        two(3),
        3,
        3,
    );
    agree(
        "square, 2 fingers, mu 1.2, tolerance 1",
        &square(),
        1.2,
        GaitOptions {
            tolerance: 1,
            ..two(3)
        },
        3,
        4,
    );
    agree(
        "hexagon, 2 fingers, sliding only",
        &hexagon(),
        0.6,
        GaitOptions {
            spare_finger: false,
            ..two(3)
        },
        4,
        5,
    );
}

#[test]
fn three_finger_gaits_have_the_brute_force_length() {
    let three = |bits| GaitOptions::new(3, bits);
    agree("square, 3 fingers, mu 0.3", &square(), 0.3, three(2), 6, 6);
    agree(
        "hexagon, 3 fingers, mu 0.3",
        &hexagon(),
        0.3,
        three(2),
        6,
        7,
    );
    agree(
        "3-4-5 triangle, 3 fingers, mu 0.3",
        &triangle(),
        0.3,
        three(3),
        6,
        8,
    );
    agree(
        "clockwise triangle, 3 fingers, mu 0.6, tolerance 1",
        &triangle_clockwise(),
        0.6,
        GaitOptions {
            tolerance: 1,
            ..three(3)
        },
        6,
        9,
    );
}

#[test]
fn a_goal_that_does_not_hold_is_reported_before_any_search() {
    let f = Friction::new(0.5).unwrap();
    let at = |edge, s| FingerAt { edge, s };
    let pinch = [at(0, 0.5), at(2, 0.5)];
    // Adjacent sides of a square never pinch at mu 0.5.
    let adjacent = [at(0, 0.5), at(1, 0.5)];
    let options = GaitOptions::new(2, 3);
    assert_eq!(
        plan_gait(&square(), f, options, &pinch, &adjacent),
        Err(GaitError::GoalNotForceClosure)
    );
    assert_eq!(
        plan_gait(&square(), f, options, &adjacent, &pinch),
        Err(GaitError::StartNotForceClosure)
    );
    // Force closure at the point (the fingers 0.25 apart across a side of 1, mu 0.3) but
    // not within 3/16 either way (up to 0.625 apart).
    let g = Friction::new(0.3).unwrap();
    let off = [at(0, 0.375), at(2, 0.375)];
    let wide = GaitOptions {
        tolerance: 3,
        ..GaitOptions::new(2, 4)
    };
    assert!(exact_holds(&square(), g, &off));
    assert_eq!(
        plan_gait(&square(), g, wide, &off, &pinch),
        Err(GaitError::StartNotCertified)
    );
}

#[test]
fn an_unreachable_goal_gets_the_reason() {
    // Two fingers at mu 0.5 hold a square only pinching opposite sides, and a third
    // finger placed then one lifted leaves two on adjacent sides: bottom-top never
    // becomes left-right.
    let f = Friction::new(0.5).unwrap();
    let at = |edge, s| FingerAt { edge, s };
    let got = plan_gait(
        &square(),
        f,
        GaitOptions::new(2, 3),
        &[at(0, 0.5), at(2, 0.5)],
        &[at(1, 0.5), at(3, 0.5)],
    );
    assert!(
        matches!(got, Err(GaitError::NotConnected { explored }) if explored > 1),
        "{got:?}"
    );
    // At mu 1.2 adjacent sides hold near a corner, and the same goal is four steps away
    // or more (two places, two lifts).
    let f = Friction::new(1.2).unwrap();
    let gait = plan_gait(
        &square(),
        f,
        GaitOptions::new(2, 3),
        &[at(0, 0.5), at(2, 0.5)],
        &[at(1, 0.5), at(3, 0.5)],
    )
    .unwrap();
    assert!(gait.steps.len() >= 4);
    // The search limit is a reason of its own.
    let tight = GaitOptions {
        max_explored: 1,
        ..GaitOptions::new(2, 3)
    };
    assert_eq!(
        plan_gait(
            &square(),
            f,
            tight,
            &[at(0, 0.5), at(2, 0.5)],
            &[at(1, 0.5), at(3, 0.5)]
        ),
        Err(GaitError::SearchLimit { explored: 1 })
    );
}

#[test]
fn bad_input_is_named() {
    let f = Friction::new(0.5).unwrap();
    let at = |edge, s| FingerAt { edge, s };
    let pinch = [at(0, 0.5), at(2, 0.5)];
    let o = GaitOptions::new(2, 3);
    let msg = |r: Result<Gait, GaitError>| r.unwrap_err().to_string();
    assert_eq!(
        msg(plan_gait(&square(), f, o, &pinch[..1], &pinch)),
        "start grasp: expected 2 fingers, got 1"
    );
    assert_eq!(
        msg(plan_gait(
            &square(),
            f,
            o,
            &pinch,
            &[at(0, 0.5), at(4, 0.5)]
        )),
        "goal grasp, finger 2: no edge 4 (the polygon has 4, 0 to 3)"
    );
    assert_eq!(
        msg(plan_gait(
            &square(),
            f,
            o,
            &[at(0, 0.3), at(2, 0.5)],
            &pinch
        )),
        "start grasp, finger 1: s = 0.3 is not a point m / 2^3 with 1 <= m <= 7"
    );
    assert_eq!(
        msg(plan_gait(
            &square(),
            f,
            o,
            &[at(0, 0.0), at(2, 0.5)],
            &pinch
        )),
        "start grasp, finger 1: s = 0.0 is not a point m / 2^3 with 1 <= m <= 7"
    );
    assert_eq!(
        msg(plan_gait(
            &square(),
            f,
            o,
            &[at(0, 0.5), at(0, 0.5)],
            &pinch
        )),
        "start grasp: fingers 1 and 2 are at the same point"
    );
    assert!(matches!(
        plan_gait(&square(), f, GaitOptions::new(1, 3), &pinch, &pinch),
        Err(GaitError::Hold { hold: 1 })
    ));
    assert!(matches!(
        plan_gait(&square(), f, GaitOptions::new(2, 0), &pinch, &pinch),
        Err(GaitError::Bits { bits: 0 })
    ));
    assert!(matches!(
        plan_gait(&square(), f, GaitOptions::new(2, 21), &pinch, &pinch),
        Err(GaitError::Bits { bits: 21 })
    ));
    let wide = GaitOptions { tolerance: 4, ..o };
    assert!(matches!(
        plan_gait(&square(), f, wide, &pinch, &pinch),
        Err(GaitError::Tolerance { .. })
    ));
    // Start and goal equal: no steps.
    let same = plan_gait(&square(), f, o, &pinch, &pinch).unwrap();
    assert!(same.steps.is_empty() && same.grasps.len() == 1);
}
