//! The library behind the `forceclosure` command: readers, writers and the batch runner
//! (the explanation, the figures and the plans' JSON are `forceclosure_report`'s). The
//! binary (`main.rs`) only parses arguments; keeping the rest here lets the fuzz targets
//! and benchmarks drive the same code.

pub mod bench;
pub mod check;
pub mod input;
pub mod plan;
pub mod sample;
