//! Structure Campbell diagram: an L-frame of 2 x 250 elements (3,006 dof) with 2 wheels
//! (the `l-frame` example without its CMG), 1001 spins 0..3000 rad/s of both wheels,
//! 20 modes. Setup (assembly, rigid modes, shift-invert Lanczos) is timed separately from
//! the sweep (skew eigen-solve, root-count certification and shape tracking per spin).
//! Baselines on the exported matrices: benches/structure_baseline_naive.py and
//! benches/structure_baseline_careful.py.
#![allow(missing_docs)] // criterion's macros generate undocumented items
use criterion::{criterion_group, criterion_main, Criterion};
use gyrobeam_structure::{
    campbell, examples, FeOptions, SpinSelection, StructureAnalysis, StructureModel,
};

fn model() -> StructureModel {
    let mut v: serde_json::Value = serde_json::from_str(examples::l_frame()).unwrap();
    v.as_object_mut().unwrap().remove("cmgs");
    let text = v.to_string().replace("\"elements\":20", "\"elements\":250");
    StructureModel::from_json_str(&text).unwrap()
}

fn benches(c: &mut Criterion) {
    let m = model();
    let spins: Vec<f64> = (0..1001).map(|i| 3.0 * i as f64).collect();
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
        b.iter(|| campbell(&a, &sel, &spins, 20).unwrap().frequency_hz[1000][19])
    });
    g.finish();
}

criterion_group!(group, benches);
criterion_main!(group);
