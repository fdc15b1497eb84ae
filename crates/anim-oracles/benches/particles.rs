//! Criterion benchmark of the particle update natively: one fixed step of 100,000 smoke particles (the
//! emitter's births and deaths off, so every step updates the same population). `npm run bench -- particles`
//! compares it with the same step in wasm (`bench/particles`), where it runs four lanes wide in `simd128`.

use anim_core::particles::{self, Emitter, ParticleSystem};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

const N: usize = 100_000;
const DT: f32 = 1.0 / 120.0;

/// The bench page's system: the smoke preset, all 100,000 born in the first step and living 1,000 s.
fn filled() -> ParticleSystem {
    let (e, f, g) = particles::smoke(0.0);
    let e = Emitter { rate: N as f32 / DT, lifetime: [1000.0, 1000.0], radius: 1.0, ..e };
    let mut s = ParticleSystem::new(N, DT, 1, e, f, g).unwrap();
    s.step();
    assert_eq!(s.len(), N);
    s.set_emitter(Emitter { rate: 0.0, ..e }).unwrap();
    s
}

fn benches(c: &mut Criterion) {
    let mut s = filled();
    let mut g = c.benchmark_group("particles");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function("smoke step 100k", |b| b.iter(|| s.step()));
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
