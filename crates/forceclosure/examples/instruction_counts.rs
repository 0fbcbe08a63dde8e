//! Workloads for counting instructions with callgrind, which is repeatable where wall
//! clocks on a shared machine are not (`bench/README.md` quotes these counts).
//!
//! ```text
//! cargo build --release -p forceclosure --features sampling --example instruction_counts
//! valgrind --tool=callgrind target/release/examples/instruction_counts generate
//! valgrind --tool=callgrind target/release/examples/instruction_counts random
//! valgrind --tool=callgrind target/release/examples/instruction_counts tiny-mu
//! ```
//!
//! `random` minus `generate`, over 100,000, is the cost of `is_force_closure` a random
//! grasp; `tiny-mu` calls it 200 times on the public data set's slowest exact fallback
//! (`pub-006436`: integer contacts, `mu = 1.5e-323`).

use forceclosure::{is_force_closure, Grasp};
use std::hint::black_box;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    match std::env::args().nth(1).as_deref() {
        Some(mode @ ("generate" | "random")) => {
            let grasps = forceclosure::sampling::random_grasps(100_000, 1);
            if mode == "random" {
                let n = grasps
                    .iter()
                    .filter(|g| is_force_closure(black_box(g)))
                    .count();
                println!("{n} of {} force closure", grasps.len());
            }
        }
        Some("tiny-mu") => {
            let g = Grasp::from_values(
                1.5e-323,
                [
                    [-2.0, 3.0, 4.0, 4.0],
                    [4.0, 4.0, -4.0, -4.0],
                    [2.0, 2.0, 2.0, 2.0],
                ],
            )?;
            let n = (0..200).filter(|_| is_force_closure(black_box(&g))).count();
            println!("force closure in {n} of 200 calls");
        }
        _ => return Err("give generate, random or tiny-mu".into()),
    }
    Ok(())
}
