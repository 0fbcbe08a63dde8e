//! `forceclosure plot`: the paper's Figure 6 for any grasp, as SVG.
//!
//! Left, the primal plane: contacts, friction cones, their double-sided cones, the origin
//! (and Section V's new one), and the witness: the concurrent lines of action, or the
//! external force the grasp cannot resist. Right, the dual plane: the dual points and
//! segments coloured by sign of moment, the hulls of each sign, and where they meet or the
//! line that separates them. Coordinates in the figure are rounded; the verdict is exact.

use forceclosure::analysis::{Analysis, Condition, Witness};
use forceclosure::origin::SectionV;
use forceclosure::predicates::Sign;
use forceclosure::{FrictionCone, Point, Side};
use svg::node::element::{Circle, ClipPath, Definitions, Group, Line, Polygon, Rectangle, Text};
use svg::Document;

const WIDTH: f64 = 1120.0;
const HEIGHT: f64 = 650.0;
const PANEL: f64 = 480.0;
const TOP: f64 = 70.0;
const LEFT_X: f64 = 40.0;
const RIGHT_X: f64 = 600.0;
const POSITIVE: &str = "#1f77b4";
const NEGATIVE: &str = "#e6550d";
const CONE: &str = "#6a9f58";
const WITNESS: &str = "#2ca02c";
const SEPARATOR: &str = "#d62728";

/// A square viewport mapping a data box onto a panel, y up.
struct View {
    x0: f64,
    y0: f64,
    scale: f64,
    left: f64,
    cx: f64,
    cy: f64,
}

impl View {
    fn fit(points: &[Point], left: f64) -> View {
        let finite: Vec<Point> = points
            .iter()
            .copied()
            .filter(|p| p.x.is_finite() && p.y.is_finite())
            .collect();
        let (mut lo, mut hi) = (
            Point::new(f64::MAX, f64::MAX),
            Point::new(f64::MIN, f64::MIN),
        );
        for p in &finite {
            lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        if finite.is_empty() {
            lo = Point::new(-1.0, -1.0);
            hi = Point::new(1.0, 1.0);
        }
        let span = (hi.x - lo.x).max(hi.y - lo.y);
        let span = if span > 0.0 && span.is_finite() {
            span * 1.3
        } else {
            2.0
        };
        let (cx, cy) = ((lo.x + hi.x) / 2.0, (lo.y + hi.y) / 2.0);
        View {
            x0: cx - span / 2.0,
            y0: cy - span / 2.0,
            scale: PANEL / span,
            left,
            cx,
            cy,
        }
    }

    fn span(&self) -> f64 {
        PANEL / self.scale
    }

    fn map(&self, p: Point) -> (f64, f64) {
        let x = self.left + (p.x - self.x0) * self.scale;
        let y = TOP + PANEL - (p.y - self.y0) * self.scale;
        // Keep wild points drawable: clamp far outside the panel.
        (x.clamp(-1e5, 1e5), y.clamp(-1e5, 1e5))
    }

    fn contains(&self, p: Point) -> bool {
        p.x >= self.x0
            && p.x <= self.x0 + self.span()
            && p.y >= self.y0
            && p.y <= self.y0 + self.span()
    }
}

fn line(v: &View, a: Point, b: Point, color: &str, width: f64, dash: Option<&str>) -> Line {
    let (x1, y1) = v.map(a);
    let (x2, y2) = v.map(b);
    let mut l = Line::new()
        .set("x1", x1)
        .set("y1", y1)
        .set("x2", x2)
        .set("y2", y2)
        .set("stroke", color)
        .set("stroke-width", width);
    if let Some(d) = dash {
        l = l.set("stroke-dasharray", d);
    }
    l
}

/// The line through `p` with direction `d`, long enough to cross the whole panel.
fn through(v: &View, p: Point, d: Point, color: &str, width: f64, dash: &str) -> Line {
    let d = unit(d);
    let far = 3.0 * v.span();
    line(
        v,
        Point::new(p.x - far * d.x, p.y - far * d.y),
        Point::new(p.x + far * d.x, p.y + far * d.y),
        color,
        width,
        Some(dash),
    )
}

fn text(x: f64, y: f64, s: &str, size: f64, anchor: &str) -> Text {
    Text::new(s)
        .set("x", x)
        .set("y", y)
        .set("font-family", "DejaVu Sans, Arial, sans-serif")
        .set("font-size", size)
        .set("text-anchor", anchor)
}

fn dot(v: &View, p: Point, r: f64, color: &str) -> Circle {
    let (x, y) = v.map(p);
    Circle::new()
        .set("cx", x)
        .set("cy", y)
        .set("r", r)
        .set("fill", color)
}

fn cross_mark(v: &View, p: Point, color: &str, name: &str) -> Group {
    let (x, y) = v.map(p);
    Group::new()
        .add(
            Line::new()
                .set("x1", x - 6.0)
                .set("y1", y - 6.0)
                .set("x2", x + 6.0)
                .set("y2", y + 6.0)
                .set("stroke", color)
                .set("stroke-width", 2),
        )
        .add(
            Line::new()
                .set("x1", x - 6.0)
                .set("y1", y + 6.0)
                .set("x2", x + 6.0)
                .set("y2", y - 6.0)
                .set("stroke", color)
                .set("stroke-width", 2),
        )
        .add(text(x + 8.0, y - 8.0, name, 13.0, "start").set("fill", color))
}

fn polygon(v: &View, pts: &[Point], fill: &str, opacity: f64) -> Polygon {
    let coords: Vec<String> = pts
        .iter()
        .map(|&p| {
            let (x, y) = v.map(p);
            format!("{x:.2},{y:.2}")
        })
        .collect();
    Polygon::new()
        .set("points", coords.join(" "))
        .set("fill", fill)
        .set("fill-opacity", opacity)
        .set("stroke", fill)
        .set("stroke-width", 1)
}

/// Convex hull for display (monotone chain in f64; the decision never uses it).
fn hull(mut pts: Vec<Point>) -> Vec<Point> {
    pts.retain(|p| p.x.is_finite() && p.y.is_finite());
    pts.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross =
        |o: Point, a: Point, b: Point| (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
    let mut lower: Vec<Point> = Vec::new();
    for &p in &pts {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0.0 {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<Point> = Vec::new();
    for &p in pts.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0.0 {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

fn frame(v: &View, title: &str, xname: &str, yname: &str) -> Group {
    let mut g = Group::new().add(
        Rectangle::new()
            .set("x", v.left)
            .set("y", TOP)
            .set("width", PANEL)
            .set("height", PANEL)
            .set("fill", "white")
            .set("stroke", "#444")
            .set("stroke-width", 1),
    );
    g = g.add(
        text(v.left + PANEL / 2.0, TOP - 12.0, title, 16.0, "middle").set("font-weight", "bold"),
    );
    // Axes through the origin when it is in view, with the extent as tick labels.
    let span = v.span();
    if v.x0 <= 0.0 && 0.0 <= v.x0 + span {
        g = g.add(line(
            v,
            Point::new(0.0, v.y0),
            Point::new(0.0, v.y0 + span),
            "#bbb",
            1.0,
            None,
        ));
    }
    if v.y0 <= 0.0 && 0.0 <= v.y0 + span {
        g = g.add(line(
            v,
            Point::new(v.x0, 0.0),
            Point::new(v.x0 + span, 0.0),
            "#bbb",
            1.0,
            None,
        ));
    }
    let fmt = |x: f64| format!("{:.3}", x);
    g = g
        .add(text(v.left, TOP + PANEL + 16.0, &fmt(v.x0), 11.0, "start"))
        .add(text(
            v.left + PANEL,
            TOP + PANEL + 16.0,
            &fmt(v.x0 + span),
            11.0,
            "end",
        ))
        .add(text(
            v.left + PANEL / 2.0,
            TOP + PANEL + 16.0,
            xname,
            12.0,
            "middle",
        ))
        .add(
            text(v.left - 4.0, TOP + PANEL, &fmt(v.y0), 11.0, "end").set(
                "transform",
                format!("rotate(-90 {} {})", v.left - 4.0, TOP + PANEL),
            ),
        )
        .add(
            text(v.left - 4.0, TOP + 40.0, &fmt(v.y0 + span), 11.0, "end").set(
                "transform",
                format!("rotate(-90 {} {})", v.left - 4.0, TOP + 40.0),
            ),
        )
        .add(
            text(v.left - 6.0, TOP + PANEL / 2.0, yname, 12.0, "middle").set(
                "transform",
                format!("rotate(-90 {} {})", v.left - 6.0, TOP + PANEL / 2.0),
            ),
        );
    g
}

fn unit(p: Point) -> Point {
    let n = p.x.hypot(p.y);
    if n > 0.0 && n.is_finite() {
        Point::new(p.x / n, p.y / n)
    } else {
        let s = p.x.abs().max(p.y.abs());
        Point::new(p.x / s, p.y / s)
    }
}

fn primal(cones: &[FrictionCone], a: &Analysis) -> Group {
    let mut pts: Vec<Point> = cones.iter().map(|k| k.contact().point()).collect();
    pts.push(Point::ORIGIN);
    if a.origin != Point::ORIGIN {
        pts.push(a.origin);
    }
    let meeting = match &a.witness {
        Witness::Equilibrium(eq) => eq.meeting_point,
        _ => None,
    };
    let v0 = View::fit(&pts, LEFT_X);
    // Include the meeting point only when it is not far off.
    if let Some(m) = meeting {
        if (m.x - v0.cx).abs() < 3.0 * v0.span() && (m.y - v0.cy).abs() < 3.0 * v0.span() {
            pts.push(m);
        }
    }
    let v = View::fit(&pts, LEFT_X);
    let len = v.span() * 0.35;
    let g = frame(&v, "Primal plane: contacts and friction cones", "x", "y");
    let mut g_clip = Group::new().set("clip-path", "url(#clip-primal)");
    for (i, k) in cones.iter().enumerate() {
        let c = k.contact().point();
        let (ep, em) = (
            unit(k.approximate_edge(Side::Plus)),
            unit(k.approximate_edge(Side::Minus)),
        );
        let tip = |e: Point, s: f64| Point::new(c.x + s * len * e.x, c.y + s * len * e.y);
        // The double-sided cone, light, both ways; the friction cone, stronger, inward.
        g_clip = g_clip.add(polygon(&v, &[c, tip(ep, -1.6), tip(em, -1.6)], CONE, 0.08));
        g_clip = g_clip.add(polygon(&v, &[c, tip(ep, 1.6), tip(em, 1.6)], CONE, 0.08));
        g_clip = g_clip.add(polygon(&v, &[c, tip(ep, 1.0), tip(em, 1.0)], CONE, 0.35));
        let n = unit(k.contact().normal());
        g_clip = g_clip.add(line(
            &v,
            c,
            Point::new(c.x + 0.5 * len * n.x, c.y + 0.5 * len * n.y),
            "#333",
            1.5,
            None,
        ));
        g_clip = g_clip.add(dot(&v, c, 4.5, "#111"));
        let (x, y) = v.map(c);
        g_clip = g_clip.add(
            text(x - 8.0, y + 16.0, &format!("{}", i + 1), 14.0, "end").set("font-weight", "bold"),
        );
    }
    g_clip = g_clip.add(cross_mark(&v, Point::ORIGIN, "#000", "O"));
    if let SectionV::Moved { origin, .. } = &a.section_v {
        g_clip = g_clip.add(cross_mark(&v, *origin, SEPARATOR, "O' (Section V)"));
    } else if a.origin != Point::ORIGIN {
        g_clip = g_clip.add(cross_mark(&v, a.origin, SEPARATOR, "O' (reference)"));
    }
    match &a.witness {
        Witness::Equilibrium(eq) => {
            for (k, f) in cones.iter().zip(&eq.forces) {
                g_clip = g_clip.add(through(&v, k.contact().point(), *f, WITNESS, 1.2, "6,4"));
            }
            if let Some(m) = meeting.filter(|m| v.contains(*m)) {
                g_clip = g_clip.add(dot(&v, m, 5.0, WITNESS));
            }
        }
        Witness::Unresisted(u) => {
            let [fx, fy, t] = u.wrench;
            let f = Point::new(fx, fy);
            if fx != 0.0 || fy != 0.0 {
                // The line of action p x f = t, drawn through its point nearest the origin.
                let n2 = fx * fx + fy * fy;
                let p = Point::new(-t * fy / n2, t * fx / n2);
                g_clip = g_clip.add(through(&v, p, f, SEPARATOR, 1.5, "8,4"));
            }
        }
        _ => {}
    }
    g.add(g_clip)
}

fn dual(a: &Analysis) -> Group {
    let pts: Vec<Point> = a.dual_points.iter().filter_map(|d| d.coordinates).collect();
    let mut all = pts.clone();
    all.push(Point::ORIGIN);
    let v = View::fit(&all, RIGHT_X);
    let g = frame(
        &v,
        &format!("Dual plane about ({:.3}, {:.3})", a.origin.x, a.origin.y),
        "a",
        "b",
    );
    let mut g_clip = Group::new().set("clip-path", "url(#clip-dual)");
    let of_sign = |s: Sign| -> Vec<Point> {
        a.dual_points
            .iter()
            .filter(|d| d.sign == s)
            .filter_map(|d| d.coordinates)
            .collect()
    };
    for (s, color) in [(Sign::Positive, POSITIVE), (Sign::Negative, NEGATIVE)] {
        let h = hull(of_sign(s));
        if h.len() >= 3 {
            g_clip = g_clip.add(polygon(&v, &h, color, 0.15));
        }
    }
    // Segments (Lemma 2) where both ends share a sign; otherwise the two points alone.
    for pair in a.dual_points.chunks(2) {
        if let [p, q] = pair {
            if let (Some(pp), Some(qq)) = (p.coordinates, q.coordinates) {
                if p.sign == q.sign {
                    let color = if p.sign == Sign::Positive {
                        POSITIVE
                    } else {
                        NEGATIVE
                    };
                    g_clip = g_clip.add(line(&v, pp, qq, color, 3.0, None));
                } else {
                    g_clip = g_clip.add(line(&v, pp, qq, "#999", 1.0, Some("2,3")));
                }
            }
        }
    }
    for d in &a.dual_points {
        if let Some(p) = d.coordinates {
            let color = if d.sign == Sign::Positive {
                POSITIVE
            } else {
                NEGATIVE
            };
            g_clip = g_clip.add(dot(&v, p, 4.0, color));
            let (x, y) = v.map(p);
            g_clip = g_clip.add(
                text(
                    x + 6.0,
                    y - 6.0,
                    &format!("{}{}", d.contact + 1, d.side.symbol()),
                    12.0,
                    "start",
                )
                .set("fill", color),
            );
        }
    }
    match (&a.condition, &a.witness) {
        (Condition::Separated { through: ends }, _) => {
            let find = |(c, s): (usize, Side)| {
                a.dual_points
                    .iter()
                    .find(|d| d.contact == c && d.side == s)
                    .and_then(|d| d.coordinates)
            };
            if let (Some(p), Some(q)) = (find(ends[0]), find(ends[1])) {
                let d = Point::new(q.x - p.x, q.y - p.y);
                g_clip = g_clip.add(through(&v, p, d, SEPARATOR, 1.5, "8,4"));
            }
        }
        (_, Witness::Equilibrium(eq)) => {
            if let Some(z) = eq.dual_point.filter(|z| v.contains(*z)) {
                g_clip = g_clip.add(
                    dot(&v, z, 6.0, WITNESS)
                        .set("stroke", "#000")
                        .set("stroke-width", 1),
                );
            }
        }
        _ => {}
    }
    g.add(g_clip)
}

fn legend(a: &Analysis) -> Group {
    let item = |x: f64, y: f64, color: &str, width: f64, dashed: bool, label: &str| {
        let mut l = Line::new()
            .set("x1", x)
            .set("y1", y)
            .set("x2", x + 28.0)
            .set("y2", y)
            .set("stroke", color)
            .set("stroke-width", width);
        if dashed {
            l = l.set("stroke-dasharray", "6,4");
        }
        Group::new()
            .add(l)
            .add(text(x + 34.0, y + 4.0, label, 12.0, "start"))
    };
    let (y1, y2) = (TOP + PANEL + 40.0, TOP + PANEL + 62.0);
    let (witness_label, color) = if a.force_closure {
        (
            "witness: concurrent lines of action; dot: where the hulls meet",
            WITNESS,
        )
    } else {
        (
            "witness: external force it cannot resist; separating dual line",
            SEPARATOR,
        )
    };
    Group::new()
        .add(item(
            LEFT_X,
            y1,
            CONE,
            8.0,
            false,
            "friction cone (pale: double-sided cone)",
        ))
        .add(item(
            LEFT_X + 330.0,
            y1,
            POSITIVE,
            3.0,
            false,
            "dual segment, moment + (hull shaded)",
        ))
        .add(item(
            LEFT_X + 660.0,
            y1,
            NEGATIVE,
            3.0,
            false,
            "dual segment, moment - (hull shaded)",
        ))
        .add(item(LEFT_X, y2, color, 2.0, true, witness_label))
        .add(text(
            LEFT_X + 660.0,
            y2 + 4.0,
            "O: origin; O': reference origin used",
            12.0,
            "start",
        ))
}

/// The figure as an SVG document.
pub fn figure(cones: &[FrictionCone], a: &Analysis) -> Document {
    let verdict = if a.force_closure {
        "force closure"
    } else {
        "not force closure"
    };
    let title = format!(
        "{} contacts, mu = {}: {verdict}",
        cones.len(),
        cones.first().map_or(0.0, |k| k.mu())
    );
    let clip = |id: &str, left: f64| {
        ClipPath::new().set("id", id).add(
            Rectangle::new()
                .set("x", left)
                .set("y", TOP)
                .set("width", PANEL)
                .set("height", PANEL),
        )
    };
    Document::new()
        .set("viewBox", (0, 0, WIDTH, HEIGHT))
        .add(
            Definitions::new()
                .add(clip("clip-primal", LEFT_X))
                .add(clip("clip-dual", RIGHT_X)),
        )
        .set("width", WIDTH)
        .set("height", HEIGHT)
        .add(
            Rectangle::new()
                .set("width", WIDTH)
                .set("height", HEIGHT)
                .set("fill", "#fafafa"),
        )
        .add(
            text(WIDTH / 2.0, 32.0, &title, 20.0, "middle")
                .set("font-weight", "bold")
                .set("fill", if a.force_closure { WITNESS } else { SEPARATOR }),
        )
        .add(primal(cones, a))
        .add(dual(a))
        .add(legend(a))
}
