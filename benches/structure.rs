//! Structure Campbell diagram: an L-frame of 2 x 250 elements (3,006 dof) with 2 wheels
//! (the `l-frame` example without its CMG), 1001 spins 0..3000 rad/s of both wheels,
//! 20 modes. Setup (assembly, rigid modes, shift-invert Lanczos) is timed separately from
//! the sweep (skew eigen-solve, root-count certification and shape tracking per spin),
//! and the sweep's parts (one spectrum, one count) on their own.
//! Growth: setup and a 101-spin sweep against the mesh (1,506 to 30,006 dof), the sweep
//! against the number of spins and of modes.
//! Baselines on the exported matrices: benches/structure_baseline_naive.py and
//! benches/structure_baseline_careful.py.
#![allow(missing_docs)] // criterion's macros generate undocumented items
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use gyrobeam_structure::{
    campbell, examples, FeOptions, SpinSelection, StructureAnalysis, StructureModel,
};

fn model(elements: usize) -> StructureModel {
    let mut v: serde_json::Value = serde_json::from_str(examples::l_frame()).unwrap();
    v.as_object_mut().unwrap().remove("cmgs");
    for b in v["beams"].as_array_mut().unwrap() {
        b["elements"] = elements.into();
    }
    StructureModel::from_json_str(&v.to_string()).unwrap()
}

fn spins(count: usize) -> Vec<f64> {
    (0..count)
        .map(|i| 3000.0 * i as f64 / (count - 1) as f64)
        .collect()
}

fn lframe_3006(c: &mut Criterion) {
    let m = model(250);
    let sweep = spins(1001);
    let mut g = c.benchmark_group("structure_lframe_3006dof");
    g.sample_size(10);
    g.bench_function("setup", |b| {
        b.iter(|| {
            StructureAnalysis::new(&m, 20, &FeOptions::default())
                .unwrap()
                .frozen
                .count()
        })
    });
    let a = StructureAnalysis::new(&m, 20, &FeOptions::default()).unwrap();
    let sel = SpinSelection::new(&a, &[]).unwrap();
    g.bench_function("campbell_1001_spins_20_modes", |b| {
        b.iter(|| campbell(&a, &sel, &sweep, 20).unwrap().frequency_hz[1000][19])
    });
    let serial = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    g.bench_function("campbell_1001_spins_20_modes_serial", |b| {
        b.iter(|| serial.install(|| campbell(&a, &sel, &sweep, 20).unwrap().frequency_hz[1000][19]))
    });
    let at = sel.spins(&a, 1500.0);
    g.bench_function("one_spectrum_21_modes", |b| {
        b.iter(|| a.reduced.spectrum_first(&at, 21).omega_rad_s[20])
    });
    let top = a.reduced.spectrum_first(&at, 21).omega_rad_s[20];
    g.bench_function("one_root_count", |b| {
        b.iter(|| a.reduced.count_below(&at, top * 1.001))
    });
    g.finish();
}

fn growth(c: &mut Criterion) {
    let mut g = c.benchmark_group("structure_growth");
    g.sample_size(10);
    // Degrees of freedom: 12 elements' worth per element pair plus the rigid bodies.
    for elements in [125usize, 250, 500, 1250, 2500] {
        let m = model(elements);
        let dof = StructureAnalysis::new(&m, 20, &FeOptions::default())
            .unwrap()
            .system
            .dim();
        g.bench_with_input(BenchmarkId::new("setup_dof", dof), &m, |b, m| {
            b.iter(|| {
                StructureAnalysis::new(m, 20, &FeOptions::default())
                    .unwrap()
                    .frozen
                    .count()
            })
        });
        if elements == 2500 {
            // The 30,006-dof acceptance case: frozen modes and a 101-spin sweep together.
            let sweep = spins(101);
            g.bench_with_input(
                BenchmarkId::new("setup_and_101_spins_dof", dof),
                &m,
                |b, m| {
                    b.iter(|| {
                        let a = StructureAnalysis::new(m, 20, &FeOptions::default()).unwrap();
                        let sel = SpinSelection::new(&a, &[]).unwrap();
                        campbell(&a, &sel, &sweep, 20).unwrap().frequency_hz[100][19]
                    })
                },
            );
        }
    }
    let m = model(250);
    for modes in [10usize, 20, 40] {
        let a = StructureAnalysis::new(&m, modes, &FeOptions::default()).unwrap();
        let sel = SpinSelection::new(&a, &[]).unwrap();
        for count in [101usize, 1001] {
            let sweep = spins(count);
            g.bench_with_input(
                BenchmarkId::new(format!("campbell_{modes}_modes_spins"), count),
                &sweep,
                |b, sweep| b.iter(|| campbell(&a, &sel, sweep, modes).unwrap().frequency_hz.len()),
            );
        }
    }
    g.finish();
}

criterion_group!(group, lframe_3006, growth);
criterion_main!(group);
