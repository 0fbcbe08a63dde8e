//! The `forceclosure` command.
fn main() {}
