//! The Rust side of the Python speed comparison (`benches/bench_campbell.py`): the library
//! call `gyrobeam.Model.campbell` makes, timed on the same inputs.
//!
//! `cargo run --release --example sweep_timing` (from `python/`). Prints, in ms: the
//! 1001-spin x 10-mode sweep (min and median of 200 runs after 20 warm-up runs), and
//! 10,000 single-spin calls with 10 modes and with 1 mode (best of 5 totals).

use std::time::Instant;

use gyrobeam::campbell::SpinSpec;
use gyrobeam::pde::Model;

fn main() {
    let model = Model::thesis();
    let spins = SpinSpec::linspace(0.0, 1000.0, 1001);
    let spins = spins.values();
    let mut times = Vec::new();
    for i in 0..220 {
        let t = Instant::now();
        let r = gyrobeam::campbell_report(&model, spins, 10).expect("thesis model sweeps");
        let dt = t.elapsed().as_secs_f64() * 1e3;
        std::hint::black_box(r);
        if i >= 20 {
            times.push(dt);
        }
    }
    times.sort_by(f64::total_cmp);
    println!(
        "sweep 1001 x 10: min {:.3} ms, median {:.3} ms ({} runs)",
        times[0],
        times[times.len() / 2],
        times.len()
    );
    let single = SpinSpec::linspace(0.0, 1000.0, 10_000);
    for modes in [10, 1] {
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let t = Instant::now();
            for &s in single.values() {
                let r = gyrobeam::campbell_report(&model, &[s], modes).expect("thesis solves");
                std::hint::black_box(r);
            }
            best = best.min(t.elapsed().as_secs_f64() * 1e3);
        }
        println!(
            "10,000 single-spin calls x {modes} modes: {best:.1} ms (best of 5), {:.2} us per call",
            best / 10.0
        );
    }
}
