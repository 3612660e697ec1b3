//! FE Campbell diagram, 200 consistent elements, 101 spins (10..3000 rad/s), 6 modes:
//! the full model (banded physical-coordinate count, [`BandedGyroscopicModel`]) against
//! the modal reduction over all frozen modes (eigen-solve once, rank-2 count per spin;
//! what `gyrobeam fe campbell` uses). Setup (assembly, frozen eigen-solve) is included.
#![allow(missing_docs)] // criterion's macros generate undocumented items
use criterion::{criterion_group, criterion_main, Criterion};
use gyrobeam::pde::Model;
use gyrobeam_fe::{
    consistent_model, BandedGyroscopicModel, FrozenModes, GyroscopicModalModel, Keep,
};

fn spins() -> Vec<f64> {
    (0..101).map(|i| 10.0 + 2990.0 * i as f64 / 100.0).collect()
}

fn benches(c: &mut Criterion) {
    let model = Model::thesis();
    let mut g = c.benchmark_group("fe_campbell_200el_101spins");
    g.sample_size(10);
    g.bench_function("full_banded", |b| {
        b.iter(|| {
            let m = BandedGyroscopicModel::new(&model, 200).unwrap();
            spins()
                .iter()
                .map(|&s| m.frequencies_rad_s(s, 6).unwrap()[5])
                .sum::<f64>()
        })
    });
    g.bench_function("modal_reduction", |b| {
        b.iter(|| {
            let s = consistent_model(&model, 200).unwrap();
            let fm = FrozenModes::new(&s).unwrap();
            let gm = GyroscopicModalModel::new(&fm, model.rotor().spin_inertia_kg_m2, Keep::ALL);
            spins()
                .iter()
                .map(|&s| gm.modes(s, 6).unwrap()[5].omega_rad_s)
                .sum::<f64>()
        })
    });
    g.bench_function("modal_per_spin_only", |b| {
        let s = consistent_model(&model, 200).unwrap();
        let fm = FrozenModes::new(&s).unwrap();
        let gm = GyroscopicModalModel::new(&fm, model.rotor().spin_inertia_kg_m2, Keep::ALL);
        b.iter(|| {
            spins()
                .iter()
                .map(|&s| gm.modes(s, 6).unwrap()[5].omega_rad_s)
                .sum::<f64>()
        })
    });
    g.finish();
}

criterion_group!(fe_benches, benches);
criterion_main!(fe_benches);
