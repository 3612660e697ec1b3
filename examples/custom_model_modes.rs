//! A user-defined model: a stiffer, shorter beam with a heavier wheel, read from JSON, and
//! its first four modes at 3000 rad/s with whirl and tip-ellipse semi-axes.
//!
//! ```text
//! cargo run --release --example custom_model_modes
//! ```
use gyrobeam::campbell::natural_frequencies;
use gyrobeam::pde::{ModeShape, Model};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let model = Model::from_json_str(
        r#"{"beam": {"length_m": 4.0, "mass_per_length_kg_m": 8.0,
                     "ei_in_plane_n_m2": 2.0e4, "ei_out_of_plane_n_m2": 2.0e4,
                     "gj_n_m2": 1.5e4, "polar_inertia_per_length_kg_m": 0.4},
            "rotor": {"mass_kg": 12.0, "spin_inertia_kg_m2": 0.9,
                      "transverse_inertia_kg_m2": 0.5}}"#,
    )?;
    let spin = 3000.0;
    println!("mode  frequency [Hz]  whirl     tip slope f'(L) [rad]  tip twist g(L) [rad]");
    for f in natural_frequencies(&model, spin, 4)? {
        let shape = ModeShape::new(&model, spin, f.omega_rad_s)?;
        println!(
            "{:>4}  {:>14.6}  {:<8}  {:>21.6e}  {:>20.6e}",
            f.index,
            f.frequency_hz,
            f.whirl,
            shape.tip_slope(),
            shape.tip_twist()
        );
    }
    Ok(())
}
