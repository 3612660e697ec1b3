//! Benchmarks behind the performance figures of the README and docs/performance.md.
//!
//! * `sweep_1001x10`: the thesis' Campbell sweep, 0..1000 rad/s, 1001 spins x 10 modes.
//! * `single_root_cold`: mode 2 at 1000 rad/s from scratch (bisection on the count, then
//!   Brent).
//! * `root_polish/*`: polishing one certified bracket of mode 2 with our `zeroin` and with
//!   the `roots` crate's Brent behind [`RelativeConvergency`].
#![allow(missing_docs)] // criterion's macros generate undocumented items
use criterion::{black_box, criterion_main, Criterion};
use gyrobeam::campbell::{
    natural_frequencies, sweep, zeroin, RelativeConvergency, SpinSpec, SweepOptions,
};
use gyrobeam::pde::{Characteristic, Model};

fn benches(c: &mut Criterion) {
    let model = Model::thesis();
    let spins = SpinSpec::linspace(0.0, 1000.0, 1001);
    c.bench_function("sweep_1001x10", |b| {
        b.iter(|| {
            sweep(
                &model,
                black_box(spins.values()),
                10,
                SweepOptions::default(),
            )
            .unwrap()
        })
    });
    c.bench_function("sweep_1001x10_serial", |b| {
        let serial = SweepOptions::default().parallel_threshold(usize::MAX);
        b.iter(|| sweep(&model, black_box(spins.values()), 10, serial).unwrap())
    });
    c.bench_function("single_root_cold", |b| {
        b.iter(|| natural_frequencies(&model, black_box(1000.0), 2).unwrap()[1])
    });
    let ch = Characteristic::new(&model, 1000.0).unwrap();
    let root = natural_frequencies(&model, 1000.0, 2).unwrap()[1].omega_rad_s;
    let (a, b) = (root * (1.0 - 1e-3), root * (1.0 + 1e-3));
    let (fa, fb) = (ch.value(a), ch.value(b));
    let mut group = c.benchmark_group("root_polish");
    group.bench_function("zeroin", |bch| {
        bch.iter(|| zeroin(|w| ch.value(w), black_box(a), fa, b, fb, 1e-15, 200).unwrap())
    });
    group.bench_function("roots_brent", |bch| {
        bch.iter(|| {
            let mut conv = RelativeConvergency {
                rtol: 1e-15,
                max_iterations: 200,
            };
            roots::find_root_brent(black_box(a), b, |w| ch.value(w), &mut conv).unwrap()
        })
    });
    group.finish();
}

criterion::criterion_group!(campbell, benches);
criterion_main!(campbell);
