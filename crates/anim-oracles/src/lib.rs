//! No library: this package holds the tests that compare anim-core with rapier3d (`tests/`) and the
//! criterion benchmarks (`benches/`). They live apart from anim-core so that its `cargo test` (the default
//! tier, `npm test`) does not compile rapier3d and criterion; `npm run test:soak` runs the tests, and
//! `npm run bench` the benchmarks.
