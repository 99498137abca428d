//! Time per solve for 1e3, 1e5 and 1e6 point pairs of geocentric-like
//! synthetic data (~6.4e6 m from the origin, 50 km spread, mm noise), k = 1,
//! estimated scale. Run with `cargo bench -p rototrans --bench solve`;
//! figures are recorded in BENCHMARKS.md. Not part of the test suite.

// `criterion_group!` defines an undocumented public function.
#![allow(missing_docs)]

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use rototrans::{solve, Options, PointPair, Transform};
use std::hint::black_box;
use std::time::Duration;

/// splitmix64: reproducible data without a dependency.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }

    fn range(&mut self, half: f64) -> f64 {
        (2.0 * self.uniform() - 1.0) * half
    }
}

fn geocentric_pairs(n: usize) -> Vec<PointPair> {
    let mut rng = Rng(42);
    let t = Transform::new(
        1.0 + 8.3e-6,
        [0.999_999_999_9, 2.9e-6, -1.5e-6, 5.8e-6],
        [598.1, 73.7, 418.2],
    );
    let centre = [4_157_000.0, 671_000.0, 4_775_000.0];
    (0..n)
        .map(|i| {
            let r = centre.map(|c| c + rng.range(25e3));
            let mut s = t.apply(r);
            for c in &mut s {
                *c += rng.range(1e-3);
            }
            PointPair::new(i.to_string(), r, s)
        })
        .collect()
}

fn bench_solve(c: &mut Criterion) {
    let options = Options::default();
    let mut group = c.benchmark_group("solve");
    for n in [1_000usize, 100_000, 1_000_000] {
        let pairs = geocentric_pairs(n);
        if n >= 100_000 {
            group.sample_size(10);
            group.measurement_time(Duration::from_secs(if n >= 1_000_000 { 20 } else { 8 }));
        }
        group.throughput(Throughput::Elements(n as u64));
        group.bench_with_input(BenchmarkId::from_parameter(n), &pairs, |b, pairs| {
            b.iter(|| solve(black_box(pairs), &options).map(|s| s.transform.scale))
        });
    }
    group.finish();
}

criterion_group!(benches, bench_solve);
criterion_main!(benches);
