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

/// Writes `n` seeded random spatial grasps (`sampling::random_spatial_grasp`: 4 contacts,
/// pyramids of 8 sides, the distribution of `forceclosure bench`'s spatial line, the same
/// grasps for the same seed) as spatial CSV: `id,mu,p1x,p1y,p1z,n1x,n1y,n1z,...`.
pub fn sample_spatial(n: usize, seed: u64, mut out: impl std::io::Write) -> Result<()> {
    use forceclosure::spatial::ContactForces;
    use rand::SeedableRng;
    let mut header = String::from("id,mu");
    for i in 1..=4 {
        for name in ["px", "py", "pz", "nx", "ny", "nz"] {
            write!(header, ",{}{i}{}", &name[..1], &name[1..])?;
        }
    }
    writeln!(out, "{header}")?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let mut line = String::new();
    let mut i = 0;
    while i < n {
        let Some(g) = forceclosure::sampling::random_spatial_grasp(&mut rng, 4, 8) else {
            continue;
        };
        let ContactForces::Pyramid { mu, .. } = g[0].forces() else {
            unreachable!("random spatial grasps have pyramids");
        };
        line.clear();
        write!(line, "s{i},{mu:?}")?;
        for c in &g {
            let (p, m) = (c.point(), c.normal());
            write!(
                line,
                ",{:?},{:?},{:?},{:?},{:?},{:?}",
                p[0], p[1], p[2], m[0], m[1], m[2]
            )?;
        }
        writeln!(out, "{line}")?;
        i += 1;
    }
    out.flush()?;
    Ok(())
}
