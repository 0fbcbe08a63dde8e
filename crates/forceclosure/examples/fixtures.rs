//! Writes the repository's labelled fixture corpus, `tests/fixtures/grasps.csv`: grasps of
//! each of the public data set's classes, drawn from the library's generators
//! (`forceclosure::sampling`) and labelled by the independent Salisbury-Roth reference
//! (`forceclosure-reference`), never by the code under test.
//!
//! ```text
//! cargo run --release -p forceclosure --example fixtures > crates/forceclosure/tests/fixtures/grasps.csv
//! ```

use forceclosure::sampling::stress;
use forceclosure::Grasp;
use rand::{Rng, SeedableRng};

/// Rows per class, with the stress family (or special case) each is drawn from.
const CLASSES: &[(&str, usize)] = &[
    ("random", 400),
    ("degenerate", 450),
    ("near_boundary", 450),
    ("scale", 300),
    ("origin_in_cone", 300),
    ("wide_cone", 300),
    ("frictionless", 200),
    ("polygon", 450),
    ("tiny_mu", 150),
    ("invalid", 100),
];

/// One grasp of `class` (raw values: the invalid class is invalid on purpose).
fn draw(rng: &mut impl Rng, class: &str) -> (f64, Vec<[f64; 4]>) {
    match class {
        "random" => stress::grasp(rng, "general", 3),
        "degenerate" => {
            let family = ["grid", "concurrent"][rng.random_range(0..2)];
            stress::grasp(rng, family, 3)
        }
        "near_boundary" => stress::grasp(rng, "ulp_nudge", 3),
        "scale" => stress::grasp(rng, "scaled", 3),
        "origin_in_cone" => stress::grasp(rng, "origin_in_cone", 3),
        "wide_cone" => stress::grasp(rng, "wide", 3),
        "frictionless" => {
            let family = ["general", "grid"][rng.random_range(0..2)];
            let (_, cs) = stress::grasp(rng, family, 3);
            (0.0, cs)
        }
        "polygon" => stress::polygon_grasp(rng, 3),
        "tiny_mu" => stress::grasp(rng, "tiny_mu", 3),
        "invalid" => {
            let (mut mu, mut cs) = stress::grasp(rng, "general", 3);
            match rng.random_range(0..5) {
                0 => cs[rng.random_range(0..3)][rng.random_range(0..4)] = f64::NAN,
                1 => cs[rng.random_range(0..3)][rng.random_range(0..2)] = f64::INFINITY,
                2 => {
                    let c = rng.random_range(0..3);
                    cs[c][2] = 0.0;
                    cs[c][3] = -0.0;
                }
                3 => mu = -mu,
                _ => mu = f64::NEG_INFINITY,
            }
            (mu, cs)
        }
        other => unreachable!("no class {other}"),
    }
}

fn main() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2026);
    println!("id,class,mu,p1x,p1y,n1x,n1y,p2x,p2y,n2x,n2y,p3x,p3y,n3x,n3y,expected");
    let mut id = 0;
    for &(class, rows) in CLASSES {
        for _ in 0..rows {
            let (mu, cs) = draw(&mut rng, class);
            let label = match Grasp::from_values(mu, [cs[0], cs[1], cs[2]]) {
                Err(_) => "error",
                Ok(g) if forceclosure_reference::salisbury_roth(g.cones()) => "true",
                Ok(_) => "false",
            };
            let mut line = format!("fix-{id:05},{class},{mu:?}");
            for v in cs.iter().flatten() {
                line += &format!(",{v:?}");
            }
            println!("{line},{label}");
            id += 1;
        }
    }
}
