//! A structure's forced response: the `l-frame` example with 0.5 % modal damping, reduced
//! to 20 frozen modes (with the attachment vectors and the static correction of the
//! truncated ones), and the transfer function from the tip wheel's rotating radial torque
//! to the tip's rotation about z at the file's wheel speeds; then its resonance peaks in
//! 0.5..3 Hz, each located to 1e-9 in magnitude. The command line's
//! `gyrobeam frf --config l-frame.json --damping 0.005 --modes 20 --input
//! wheel_tip.radial_torque --output tip.rz --freq 0.5:3:6`.
//!
//! ```text
//! cargo run --release --example structure_frf
//! ```
use gyrobeam::response::{frequency_response, frf_peaks, structure_modal_model, FrfMethod};
use gyrobeam::structure::{examples, parse_spec, DampingSpec, StructureModel};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut spec = parse_spec(examples::example("l-frame").ok_or("no l-frame example")?)?;
    spec.damping = Some(DampingSpec {
        modal_ratio: Some(0.005),
        ..DampingSpec::default()
    });
    let model = StructureModel::new(spec)?;
    let modal = structure_modal_model(&model, 20)?;
    let spins = modal.system.spins_with(None, 0.0);
    let (inputs, outputs) = (
        vec!["wheel_tip.radial_torque".to_string()],
        vec!["tip.rz".to_string()],
    );
    let grid: Vec<f64> = (0..6).map(|k| 0.5 + 0.5 * k as f64).collect();
    let h = frequency_response(&modal, &spins, &inputs, &outputs, &grid, FrfMethod::Modal)?;
    println!("frequency [Hz]  |H| [rad/(N m)]  phase [deg]");
    for (k, f) in grid.iter().enumerate() {
        let z = h.values[0][0][k];
        println!(
            "{f:14.3}  {:15.6e}  {:11.3}",
            z.norm(),
            z.arg().to_degrees()
        );
    }
    for p in frf_peaks(
        &modal,
        &spins,
        &inputs,
        &outputs,
        (0.5, 3.0),
        true,
        Some(&h),
    )? {
        println!(
            "peak at {:.6} Hz: |H| = {:.6e}",
            p.frequency_hz, p.magnitude
        );
    }
    Ok(())
}
