//! Benchmarks of the exact dynamic-stiffness method.
//!
//! * `exact/l_frame_campbell_1001x20`: the `l-frame` example, every rotor and the CMG at
//!   the same speed, 0..3000 rad/s in 1001 speeds, 20 modes each, by continuation
//!   from roots extrapolated from the previous (up to four) speeds (each speed certified by the count).
//! * `exact/l_frame_campbell_1001x20_parallel`: the same in one chunk of speeds per core
//!   (each chunk a cold search then continuation).
//! * `exact/chain20_200_modes`: 200 modes of a free-free 20-member frame (a bent chain
//!   with rotors) at one speed, every root certified.
//!
//! Evaluations per root (factorisations of $D(\omega)$) are printed once per benchmark.
#![allow(missing_docs)] // criterion's macros generate undocumented items
use criterion::{black_box, criterion_main, Criterion};
use gyrobeam_exact::{
    extrapolate_roots, ExactModel, Frame, Joint, Member, NaturalFrequency, Rotor, Section,
};
use gyrobeam_structure::{examples, StructureModel};

fn campbell(
    model: &mut ExactModel,
    speeds: &[f64],
    n: usize,
) -> (Vec<Vec<NaturalFrequency>>, usize) {
    let mut out: Vec<Vec<NaturalFrequency>> = Vec::with_capacity(speeds.len());
    let mut evaluations = 0;
    for &w in speeds {
        model.set_all_spins(w).unwrap();
        let start = out.len().saturating_sub(4);
        let history: Vec<(f64, &[NaturalFrequency])> = (start..out.len())
            .map(|i| (speeds[i], out[i].as_slice()))
            .collect();
        let (roots, stats) = match extrapolate_roots(&history, w, n) {
            Some(guesses) => model.natural_frequencies_near(n, &guesses).unwrap(),
            None => model.natural_frequencies_with_stats(n).unwrap(),
        };
        evaluations += stats.evaluations;
        out.push(roots);
    }
    (out, evaluations)
}

fn chain20() -> Frame {
    let nj = 21;
    let joints = (0..nj)
        .map(|j| {
            let t = j as f64;
            Joint {
                position_m: [2.0 * t, 0.8 * (0.7 * t).sin(), 0.5 * (0.3 * t).cos()],
            }
        })
        .collect();
    let members = (1..nj)
        .map(|j| Member {
            from: j - 1,
            to: j,
            section_y: [0.0, 0.3, 1.0],
            section: Section {
                ea_n: 5e7,
                ei_y_n_m2: 2e4 * (1.0 + 0.1 * j as f64),
                ei_z_n_m2: 1.5e4,
                gj_n_m2: 1e4,
                mass_per_length_kg_m: 5.0,
                polar_inertia_per_length_kg_m: 0.02,
            },
        })
        .collect();
    let rotors = [5usize, 12, 20]
        .iter()
        .enumerate()
        .map(|(k, &j)| Rotor {
            joint: j,
            axis: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]][k],
            mass_kg: 4.0,
            spin_inertia_kg_m2: 0.1,
            transverse_inertia_kg_m2: 0.06,
            spin_rad_s: 500.0,
        })
        .collect();
    Frame {
        joints,
        members,
        rotors,
        ..Frame::default()
    }
}

fn benches(c: &mut Criterion) {
    let model = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let frame = Frame::from_structure(&model).unwrap();
    let mut lframe = ExactModel::new(&frame).unwrap();
    let speeds: Vec<f64> = (0..1001).map(|i| 3.0 * i as f64).collect();
    let (_, evals) = campbell(&mut lframe, &speeds, 20);
    eprintln!(
        "l-frame 1001 x 20: {:.2} evaluations per root",
        evals as f64 / (1001.0 * 20.0)
    );
    let mut group = c.benchmark_group("exact");
    group.sample_size(10);
    group.bench_function("l_frame_campbell_1001x20", |b| {
        b.iter(|| campbell(&mut lframe, black_box(&speeds), 20))
    });
    let threads = rayon_threads();
    let chunk = speeds.len().div_ceil(threads);
    group.bench_function("l_frame_campbell_1001x20_parallel", |b| {
        b.iter(|| {
            lframe
                .campbell_sweep(black_box(&speeds), 20, chunk)
                .unwrap()
        })
    });
    let chain = ExactModel::new(&chain20()).unwrap();
    let (roots, stats) = chain.natural_frequencies_with_stats(200).unwrap();
    eprintln!(
        "chain of 20 members, 200 modes: {:.2} evaluations per root, top {:.1} rad/s",
        stats.evaluations as f64 / 200.0,
        roots[199].omega_rad_s
    );
    group.bench_function("chain20_200_modes", |b| {
        b.iter(|| black_box(&chain).natural_frequencies(200).unwrap())
    });
    group.finish();
}

fn rayon_threads() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

fn all() {
    let mut c = Criterion::default().configure_from_args();
    benches(&mut c);
}

criterion_main!(all);
