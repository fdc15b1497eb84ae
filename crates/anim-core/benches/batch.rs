//! Criterion benchmarks of the batch paths (see issue 3).
fn main() {}
