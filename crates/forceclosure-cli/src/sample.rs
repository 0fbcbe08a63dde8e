//! `forceclosure sample`: seeded random grasps written as CSV in the data-set layout.

use crate::input::CONTACT_FIELDS;
use anyhow::Result;
use forceclosure::Field;
use std::fmt::Write as _;

/// Writes `n` seeded random grasps as CSV in the data-set layout, in chunks so that memory
/// stays bounded. `f64` values print in their shortest round-trip form.
pub fn sample(n: usize, seed: u64, mut out: impl std::io::Write) -> Result<()> {
    use rand::SeedableRng;
    let mut header = format!("id,{}", Field::Mu.column(None));
    for i in 1..=3 {
        for f in CONTACT_FIELDS {
            write!(header, ",{}", f.column(Some(i)))?;
        }
    }
    writeln!(out, "{header}")?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut line = String::new();
    let mut i = 0;
    while i < n {
        let Ok(g) = forceclosure::sampling::random_grasp(&mut rng) else {
            continue;
        };
        line.clear();
        write!(line, "s{i},{:?}", g.mu())?;
        for k in g.cones() {
            let (p, m) = (k.contact().point(), k.contact().normal());
            write!(line, ",{:?},{:?},{:?},{:?}", p.x, p.y, m.x, m.y)?;
        }
        writeln!(out, "{line}")?;
        i += 1;
    }
    out.flush()?;
    Ok(())
}
