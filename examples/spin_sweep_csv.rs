//! The thesis' Campbell sweep, 0..1000 rad/s, written as CSV (`spin_rad_s,mode,frequency_hz,whirl`).
//!
//! ```text
//! cargo run --release --example spin_sweep_csv > campbell.csv
//! ```
use gyrobeam::campbell::{sweep, SpinSpec, SweepOptions};
use gyrobeam::pde::Model;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = Model::thesis();
    let spins = SpinSpec::parse("0:1000:101")?;
    let diagram = sweep(&model, spins.values(), 6, SweepOptions::default())?;
    println!("spin_rad_s,mode,frequency_hz,whirl");
    for (spin, row) in diagram.spin_rad_s.iter().zip(&diagram.frequencies) {
        for f in row {
            println!("{spin},{},{:.12e},{}", f.index, f.frequency_hz, f.whirl);
        }
    }
    for e in &diagram.events {
        eprintln!(
            "{:?} of modes {} and {} near {} rad/s",
            e.kind,
            e.lower,
            e.lower + 1,
            e.spin_rad_s
        );
    }
    Ok(())
}
