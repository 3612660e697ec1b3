//! A structure model file on the finite-element path: the `l-frame` example (two arms,
//! two wheels, a CMG), reduced to frozen modes once, then its first six natural frequencies
//! at three speeds of the tip wheel, with whirl about the wheel's axis. The command line's
//! `gyrobeam campbell --config l-frame.json --method fe --rotor wheel_tip --spin 0:400:3`.
//!
//! ```text
//! cargo run --release --example structure_campbell_fe
//! ```
use gyrobeam::structure::{
    campbell, examples, FeOptions, SpinSelection, StructureAnalysis, StructureModel,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = examples::example("l-frame").ok_or("no l-frame example")?;
    let model = StructureModel::from_json_str(text)?;
    let modes = 6;
    let analysis = StructureAnalysis::new(&model, modes, &FeOptions::default())?;
    let wheel = SpinSelection::new(&analysis, &["wheel_tip".to_string()])?;
    let diagram = campbell(&analysis, &wheel, &[0.0, 200.0, 400.0], modes)?;
    println!(
        "{} coordinates, {} frozen modes; whirl about wheel_tip's axis",
        analysis.system.dim(),
        diagram.frozen_modes
    );
    for ((spin, f), w) in diagram
        .spin_rad_s
        .iter()
        .zip(&diagram.frequency_hz)
        .zip(&diagram.whirl_by_rotor["wheel_tip"])
    {
        let row: Vec<String> = f
            .iter()
            .zip(w)
            .map(|(f, w)| format!("{f:.6} {w}"))
            .collect();
        println!("{spin:5.0} rad/s: {}", row.join(", "));
    }
    Ok(())
}
