//! The library behind the `forceclosure` command: readers, writers, the batch runner, the
//! explanation and the figure. The binary (`main.rs`) only parses arguments; keeping the
//! rest here lets the fuzz targets and benchmarks drive the same code.

pub mod bench;
pub mod check;
pub mod explain;
pub mod input;
pub mod plan;
pub mod plot;
pub mod sample;
