//! Criterion benchmarks of the batch paths against glam's own per-element calls on the same data.
//! `cargo bench -p anim-oracles` prints ns per element; the bench command of the playground compares these
//! with the same work in wasm.

use anim_core::batch;
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use glam::Quat;
use std::hint::black_box;

const N: usize = 100_000;

fn data(seed: u32) -> Vec<f32> {
    // A cheap deterministic generator: unit quaternions from a xorshift stream.
    let mut s = seed.wrapping_mul(2_654_435_761) | 1;
    let mut next = || {
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        (s as f32 / u32::MAX as f32) * 2.0 - 1.0
    };
    let mut v = Vec::with_capacity(4 * N);
    for _ in 0..N {
        let q = Quat::from_xyzw(next(), next(), next(), next()).normalize();
        v.extend_from_slice(&[q.w, q.x, q.y, q.z]);
    }
    v
}

fn quats(v: &[f32]) -> Vec<Quat> {
    v.chunks_exact(4).map(|c| Quat::from_xyzw(c[1], c[2], c[3], c[0])).collect()
}

fn benches(c: &mut Criterion) {
    let (a, b) = (data(1), data(2));
    let (qa, qb) = (quats(&a), quats(&b));
    let mut out = vec![0.0f32; 4 * N];
    let mut out9 = vec![0.0f32; 9 * N];
    let mut qout = vec![Quat::IDENTITY; N];
    let mut g = c.benchmark_group("batch");
    g.throughput(Throughput::Elements(N as u64));
    g.bench_function(BenchmarkId::new("slerp", "anim-core batch"), |bch| {
        bch.iter(|| batch::slerp(black_box(&a), black_box(&b), 0.3, &mut out).unwrap())
    });
    g.bench_function(BenchmarkId::new("slerp", "glam Quat::slerp"), |bch| {
        bch.iter(|| qout.iter_mut().zip(&qa).zip(&qb).for_each(|((o, a), b)| *o = black_box(*a).slerp(*b, 0.3)))
    });
    g.bench_function(BenchmarkId::new("nlerp", "anim-core batch"), |bch| {
        bch.iter(|| batch::nlerp(black_box(&a), black_box(&b), 0.3, &mut out).unwrap())
    });
    g.bench_function(BenchmarkId::new("nlerp", "glam Quat::lerp"), |bch| {
        bch.iter(|| qout.iter_mut().zip(&qa).zip(&qb).for_each(|((o, a), b)| *o = black_box(*a).lerp(*b, 0.3)))
    });
    g.bench_function(BenchmarkId::new("mul", "anim-core batch"), |bch| {
        bch.iter(|| batch::mul(black_box(&a), black_box(&b), &mut out).unwrap())
    });
    g.bench_function(BenchmarkId::new("mul", "glam Quat * Quat"), |bch| {
        bch.iter(|| qout.iter_mut().zip(&qa).zip(&qb).for_each(|((o, a), b)| *o = black_box(*a) * *b))
    });
    g.bench_function(BenchmarkId::new("to_mat3", "anim-core batch"), |bch| {
        bch.iter(|| batch::quat_to_mat3(black_box(&a), &mut out9).unwrap())
    });
    g.bench_function(BenchmarkId::new("to_mat3", "glam Mat3::from_quat"), |bch| {
        bch.iter(|| {
            out9.chunks_exact_mut(9)
                .zip(&qa)
                .for_each(|(o, q)| o.copy_from_slice(&glam::Mat3::from_quat(black_box(*q)).transpose().to_cols_array()))
        })
    });
    g.finish();
}

criterion_group!(batch_benches, benches);
criterion_main!(batch_benches);
