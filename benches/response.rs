//! Forced response of a 3,000-degree-of-freedom structure: the l-frame example with 250
//! elements per member (3,007 coordinates), 100 frozen modes kept (plus the rotor-node
//! attachment vectors and the 6 rigid motions), 0.5 % modal damping.
//!
//! * `modal_reduction`: the model build of `frf` and `jitter` (assembly, rigid motions,
//!   Lanczos frozen modes with the attachment vectors, reduced gyroscopic matrices and the
//!   inertia-relief factor of the static correction).
//! * `frf_2000_frequencies`: one input (the tip wheel's radial torque), one output (the
//!   tip's `rz`), 2000 log-spaced frequencies, static correction, at 400 rad/s: the Schur
//!   form of the modal state matrix and the sweep, from the built modal model.
//! * `jitter_3001speeds_5harmonics_3outputs`: the tip wheel swept over 3001 speeds, five
//!   harmonics with all three components, three outputs, from the built modal model: the
//!   five Schur forms and the sweep, on the default thread pool (one thread per core);
//!   `..._serial` the same on one thread.
//!
//! Baseline: `benches/response_baseline_numpy.py` (a numpy direct solve per frequency on
//! the exported state-space matrices of the same model).
#![allow(missing_docs)] // criterion's macros generate undocumented items
use criterion::{criterion_group, criterion_main, Criterion};
use gyrobeam_response::frf::log_grid;
use gyrobeam_response::{
    frequency_response, jitter_sweep_on_grid, structure_modal_model, FrfMethod, WheelDisturbance,
    WheelHarmonic,
};
use gyrobeam_structure::StructureModel;

/// The l-frame with `elements` per member and 0.5 % modal damping.
fn l_frame(elements: usize) -> StructureModel {
    let mut v: serde_json::Value =
        serde_json::from_str(gyrobeam_structure::examples::l_frame()).unwrap();
    for b in v["beams"].as_array_mut().unwrap() {
        b["elements"] = elements.into();
    }
    v["damping"] = serde_json::json!({"modal_ratio": 0.005});
    StructureModel::from_json_str(&v.to_string()).unwrap()
}

fn benches(c: &mut Criterion) {
    let model = l_frame(250);
    let mut g = c.benchmark_group("response_lframe_3007dof_100modes");
    g.sample_size(10);
    g.bench_function("modal_reduction", |b| {
        b.iter(|| structure_modal_model(&model, 100).unwrap())
    });
    let modal = structure_modal_model(&model, 100).unwrap();
    let spins = modal.system.spins_with(Some(1), 400.0);
    let f = log_grid("freq", "0.01:100:2000").unwrap();
    g.bench_function("frf_2000_frequencies", |b| {
        b.iter(|| {
            frequency_response(
                &modal,
                &spins,
                &["wheel_tip.radial_torque".to_string()],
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
    let speeds: Vec<f64> = (0..3001).map(|k| 1.0 + 0.2 * k as f64).collect();
    let outputs: Vec<String> = ["tip.rz", "tip.ry", "tip.ux"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    g.bench_function("jitter_3001speeds_5harmonics_3outputs", |b| {
        b.iter(|| jitter_sweep_on_grid(&modal, 1, &dist, &outputs, &speeds).unwrap())
    });
    let serial = rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build()
        .unwrap();
    g.bench_function("jitter_3001speeds_5harmonics_3outputs_serial", |b| {
        b.iter(|| {
            serial.install(|| jitter_sweep_on_grid(&modal, 1, &dist, &outputs, &speeds).unwrap())
        })
    });
    g.finish();
}

criterion_group!(response, benches);
criterion_main!(response);
