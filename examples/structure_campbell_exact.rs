//! A structure model file on the exact path: the `tripod` example's frame of uniform
//! members solved by dynamic stiffness, every natural frequency certified by the
//! Wittrick-Williams count, at three speeds of all its wheels; then the same frequencies
//! from a finite-element mesh of 4 elements per member, against the exact ones. The
//! command line's `gyrobeam campbell --config tripod.json --spin 0:200:3 --modes 4` and
//! `gyrobeam validate --config tripod.json --elements 4 --modes 4 --spin 0:200:2`.
//!
//! ```text
//! cargo run --release --example structure_campbell_exact
//! ```
use gyrobeam::exact::{validate_mesh, ExactStructure};
use gyrobeam::structure::{examples, FeOptions, SpinSelection, StructureModel};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let text = examples::example("tripod").ok_or("no tripod example")?;
    let model = StructureModel::from_json_str(text)?;
    let exact = ExactStructure::new(&model)?;
    let all = SpinSelection {
        driven: (0..model.spinner_names().len()).collect(),
    };
    let diagram = exact.campbell(&all, &[0.0, 100.0, 200.0], 4)?;
    println!("method {}: {:?} driven", diagram.method, diagram.driven);
    for (spin, f) in diagram.spin_rad_s.iter().zip(&diagram.frequency_hz) {
        let row: Vec<String> = f.iter().map(|f| format!("{f:.9}")).collect();
        println!("{spin:5.0} rad/s: {} Hz", row.join(" "));
    }
    let check = validate_mesh(&model, 4, &[0.0, 200.0], 4, &FeOptions::default(), None)?;
    println!(
        "4 elements per member against the exact method: max relative error {:.3e}",
        check.max_rel_error
    );
    Ok(())
}
