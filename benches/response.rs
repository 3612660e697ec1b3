//! Forced response of the thesis beam's consistent FE model (100 elements, 404 degrees of
//! freedom, 100 elastic modes kept): FRF at 2000 log-spaced frequencies (one input, one
//! output, static correction) and a jitter sweep of 301 wheel speeds x 5 harmonics x 3
//! outputs. Setup (frozen modes) is outside the timed loop. Baseline for the FRF:
//! `benches/response_baseline_numpy.py` (a numpy direct solve per frequency on the
//! exported matrices).
#![allow(missing_docs)] // criterion's macros generate undocumented items
use criterion::{criterion_group, criterion_main, Criterion};
use gyrobeam::pde::Model;
use gyrobeam_response::frf::log_grid;
use gyrobeam_response::{
    frequency_response, jitter_sweep, thesis_beam_system, Damping, FrfMethod, ModalModel,
    WheelDisturbance, WheelHarmonic,
};

fn benches(c: &mut Criterion) {
    let mut sys = thesis_beam_system(&Model::thesis(), 100, 1000.0).unwrap();
    sys.damping = Damping::modal(0.005);
    let modal = ModalModel::new(&sys, Some(100)).unwrap();
    let f = log_grid("freq", "0.01:100:2000").unwrap();
    let mut g = c.benchmark_group("response_404dof_100modes");
    g.sample_size(10);
    g.bench_function("frf_2000_frequencies", |b| {
        b.iter(|| {
            frequency_response(
                &modal,
                &[1000.0],
                &["wheel.radial_torque".to_string()],
                &["tip.rz".to_string()],
                &f,
                FrfMethod::Modal,
            )
            .unwrap()
        })
    });
    let dist = WheelDisturbance {
        harmonics: [1.0, 2.0, 2.7, 3.0, 4.2]
            .iter()
            .map(|&h| WheelHarmonic {
                order: h,
                radial_force_n_s2: 1e-6,
                radial_torque_n_m_s2: 1e-7,
                axial_force_n_s2: 5e-7,
            })
            .collect(),
        static_imbalance_kg_m: 0.0,
        dynamic_imbalance_kg_m2: 0.0,
    };
    let speeds: Vec<f64> = (0..301).map(|k| 1.0 + 20.0 * k as f64).collect();
    let outputs: Vec<String> = ["tip.rz", "tip.ry", "tip.ux"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    g.bench_function("jitter_301speeds_5harmonics_3outputs", |b| {
        b.iter(|| jitter_sweep(&modal, 0, &dist, &outputs, &speeds).unwrap())
    });
    g.finish();
}

criterion_group!(response, benches);
criterion_main!(response);
