//! What the figure draws, read back from its SVG: the torque arrow of a pure-torque
//! witness and a legend that says only what is drawn, readable axis ticks at any scale,
//! and labels of clustered points kept apart.

use assert_cmd::Command;

const EXAMPLES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../examples/grasps.csv");

fn svg_of(args: &[&str]) -> String {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("fig.svg");
    let out = Command::cargo_bin("forceclosure")
        .unwrap()
        .arg("plot")
        .args(args)
        .args(["-o", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read_to_string(path).unwrap()
}

/// A text element: its attributes and its content.
struct Label {
    x: f64,
    y: f64,
    size: f64,
    anchor: String,
    fill: String,
    text: String,
}

fn labels(svg: &str) -> Vec<Label> {
    svg.split("<text ")
        .skip(1)
        .map(|chunk| {
            let (attrs, rest) = chunk.split_once('>').unwrap();
            let attr = |name: &str| {
                let key = format!("{name}=\"");
                attrs
                    .split(' ')
                    .find_map(|a| a.strip_prefix(&key))
                    .and_then(|v| v.split('"').next())
                    .unwrap_or("")
                    .to_string()
            };
            Label {
                x: attr("x").parse().unwrap(),
                y: attr("y").parse().unwrap(),
                size: attr("font-size").parse().unwrap(),
                anchor: attr("text-anchor"),
                fill: attr("fill"),
                text: rest.split("</text>").next().unwrap().trim().to_string(),
            }
        })
        .collect()
}

/// `same-sign`'s witness is the pure torque (0, 0, 1): an arrow is drawn and labelled with
/// its sense, and the legend promises no line of action and no separating dual line.
#[test]
fn a_pure_torque_is_drawn_as_an_arrow_with_its_sense() {
    let svg = svg_of(&[EXAMPLES, "--id", "same-sign"]);
    let texts: Vec<String> = labels(&svg).into_iter().map(|l| l.text).collect();
    assert!(svg.contains("<polyline"), "no arrow");
    assert!(texts.iter().any(|t| t == "torque +"), "{texts:?}");
    let legend = texts.iter().find(|t| t.starts_with("witness:")).unwrap();
    assert!(
        legend.contains("torque") && !legend.contains("line"),
        "{legend}"
    );
    // A grasp whose hulls are separated by a line says so, and draws no arrow.
    let svg = svg_of(&[EXAMPLES, "--id", "all-push-up"]);
    let texts: Vec<String> = labels(&svg).into_iter().map(|l| l.text).collect();
    let legend = texts.iter().find(|t| t.starts_with("witness:")).unwrap();
    assert!(
        legend.contains("separating line") && legend.contains("force"),
        "{legend}"
    );
    assert!(!svg.contains("<polyline"));
}

/// Axis labels are round values, few and short, at unit scale and at `1e-300`.
#[test]
fn axes_carry_a_few_short_round_ticks_at_any_scale() {
    for id in ["triangle", "tiny-scale", "wide-cones"] {
        let svg = svg_of(&[EXAMPLES, "--id", id]);
        let ticks: Vec<Label> = labels(&svg)
            .into_iter()
            .filter(|l| l.size == 11.0)
            .collect();
        // Two panels, two axes each, three to seven ticks an axis.
        assert!(
            (12..=28).contains(&ticks.len()),
            "{id}: {} ticks",
            ticks.len()
        );
        for t in &ticks {
            assert!(t.text.len() <= 8, "{id}: tick label {:?}", t.text);
            let v: f64 = t
                .text
                .parse()
                .unwrap_or_else(|_| panic!("{id}: {:?}", t.text));
            assert!(v.is_finite());
        }
    }
}

/// Six dual points within a few pixels of each other: their labels' boxes do not overlap.
#[test]
fn labels_of_clustered_dual_points_stay_apart() {
    let svg = svg_of(&[
        "--mu",
        "0.05",
        "--contact",
        "10,0,-1,0",
        "--contact",
        "10.001,0.5,-1,0.01",
        "--contact",
        "-10,0.2,1,0",
    ]);
    let dual: Vec<Label> = labels(&svg)
        .into_iter()
        .filter(|l| l.size == 12.0 && l.x > 600.0 && (l.fill == "#1f77b4" || l.fill == "#e6550d"))
        .filter(|l| l.text.ends_with('+') || l.text.ends_with('-'))
        .collect();
    assert_eq!(dual.len(), 6);
    let boxed = |l: &Label| {
        let w = 0.62 * l.size * l.text.chars().count() as f64;
        let left = match l.anchor.as_str() {
            "start" => l.x,
            "end" => l.x - w,
            _ => l.x - w / 2.0,
        };
        [left, l.y - l.size, left + w, l.y + 2.0]
    };
    for (i, a) in dual.iter().enumerate() {
        for b in &dual[i + 1..] {
            let (p, q) = (boxed(a), boxed(b));
            let apart = p[2] <= q[0] || q[2] <= p[0] || p[3] <= q[1] || q[3] <= p[1];
            assert!(apart, "{} and {} overlap", a.text, b.text);
        }
    }
}
