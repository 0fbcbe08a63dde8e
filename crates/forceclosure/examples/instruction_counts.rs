//! Workloads for counting instructions with callgrind, which is repeatable where wall
//! clocks on a shared machine are not (`bench/README.md` quotes these counts).
//!
//! ```text
//! cargo build --release -p forceclosure --features sampling --example instruction_counts
//! valgrind --tool=callgrind target/release/examples/instruction_counts generate
//! valgrind --tool=callgrind target/release/examples/instruction_counts random
//! valgrind --tool=callgrind target/release/examples/instruction_counts batch
//! valgrind --tool=callgrind target/release/examples/instruction_counts tiny-mu
//! valgrind --tool=callgrind target/release/examples/instruction_counts hard-case
//! valgrind --tool=callgrind target/release/examples/instruction_counts spatial-generate
//! valgrind --tool=callgrind target/release/examples/instruction_counts spatial
//! ```
//!
//! `random` minus `generate`, over 100,000, is the cost of `is_force_closure` a random
//! grasp, `batch` minus `generate` that of `batch::is_force_closure_all`; `tiny-mu` calls it 200 times on the public data set's slowest exact fallback
//! (`pub-006436`: integer contacts, `mu = 1.5e-323`), `hard-case` on one of `forceclosure
//! bench`'s slowest hard cases (a random grasp's contacts, `mu = 3.5e-323`); `spatial` minus
//! `spatial-generate`, over 2,000, is the cost of `spatial::is_force_closure` a random grasp
//! of four contacts of eight rays.

use forceclosure::{is_force_closure, Grasp};
use std::hint::black_box;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    match std::env::args().nth(1).as_deref() {
        Some(mode @ ("generate" | "random" | "batch")) => {
            let grasps = forceclosure::sampling::random_grasps(100_000, 1);
            if mode == "batch" {
                let verdicts = forceclosure::batch::is_force_closure_all(black_box(&grasps));
                let n = verdicts.iter().filter(|&&v| v).count();
                println!("{n} of {} force closure", grasps.len());
            }
            if mode == "random" {
                let n = grasps
                    .iter()
                    .filter(|g| is_force_closure(black_box(g)))
                    .count();
                println!("{n} of {} force closure", grasps.len());
            }
        }
        Some(mode @ ("spatial-generate" | "spatial")) => {
            let grasps = forceclosure::sampling::random_spatial_grasps(2_000, 4, 8, 1);
            if mode == "spatial" {
                let n = grasps
                    .iter()
                    .filter(|g| forceclosure::spatial::is_force_closure(black_box(g)))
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
        Some("hard-case") => {
            let g = Grasp::from_values(
                3.5e-323,
                [
                    [
                        -8.66958533236498,
                        -4.055447377268027,
                        -0.45047843333683574,
                        0.24469155900498818,
                    ],
                    [
                        9.890948986195749,
                        3.8328479513535285,
                        0.5074796959230549,
                        -1.7080264274323878,
                    ],
                    [
                        9.111413564801424,
                        9.183179062244061,
                        -2.7751192044542456,
                        0.24678043497561244,
                    ],
                ],
            )?;
            let n = (0..200).filter(|_| is_force_closure(black_box(&g))).count();
            println!("force closure in {n} of 200 calls");
        }
        _ => return Err("give generate, random, batch, tiny-mu or hard-case".into()),
    }
    Ok(())
}
