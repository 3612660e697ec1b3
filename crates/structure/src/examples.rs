//! Ready model files (JSON text), printed by `gyrobeam model --example NAME`.
//!
//! * `thesis-beam`: the thesis' section 5.4 beam (L = 10 m, EI = 11820 N m^2 in both
//!   planes, GJ = 25000 N m^2, I_P = 2.5 kg m, 15 kg/m) with its rotor (5.236 kg,
//!   I_S = 0.2909, I_T = 0.5818 kg m^2) at the tip, spin axis x normal to the beam (z).
//!   The thesis' beam is inextensible; here `ea_n` = 1.5e6 N puts the first axial modes
//!   (about 15.7 Hz) among the first twenty so that they are exercised and checked.
//! * `l-frame`: a bus (rigid body, offset centre of mass) with two perpendicular arms,
//!   a wheel at the elbow, a wheel at the tip and a CMG on the bus.
//! * `tripod`: three legs from an apex payload to three feet, a wheel at two feet on
//!   different axes and a CMG at the apex.
//! * `cantilever-rotor`: a clamped cantilever with an overhung wheel on the beam axis at
//!   the tip and a second wheel across the beam at mid-span.

/// The names accepted by [`example`].
pub const NAMES: [&str; 4] = ["thesis-beam", "l-frame", "tripod", "cantilever-rotor"];

/// The example of that name, or `None`.
pub fn example(name: &str) -> Option<&'static str> {
    match name {
        "thesis-beam" => Some(thesis_beam()),
        "l-frame" => Some(l_frame()),
        "tripod" => Some(tripod()),
        "cantilever-rotor" => Some(cantilever_rotor()),
        _ => None,
    }
}

/// The thesis' section 5.4 beam with its tip rotor (see the module docs).
pub fn thesis_beam() -> &'static str {
    r#"{
  "nodes": [
    {"name": "free_end", "position_m": [0.0, 0.0, 0.0]},
    {"name": "tip", "position_m": [0.0, 0.0, 10.0]}
  ],
  "beams": [
    {"name": "beam", "from": "free_end", "to": "tip",
     "mass_per_length_kg_m": 15.0, "ea_n": 1.5e6, "section_y": [1.0, 0.0, 0.0],
     "ei_y_n_m2": 11820.0, "ei_z_n_m2": 11820.0, "gj_n_m2": 25000.0,
     "polar_inertia_per_length_kg_m": 2.5, "elements": 200}
  ],
  "rotors": [
    {"name": "rotor", "node": "tip", "axis": [1.0, 0.0, 0.0],
     "mass_kg": 5.236, "spin_inertia_kg_m2": 0.2909, "transverse_inertia_kg_m2": 0.5818,
     "spin_rad_s": 0.0}
  ]
}
"#
}

/// A bus with two perpendicular arms, two wheels on the arms and a CMG on the bus.
pub fn l_frame() -> &'static str {
    r#"{
  "nodes": [
    {"name": "bus", "position_m": [0.0, 0.0, 0.0]},
    {"name": "elbow", "position_m": [5.0, 0.0, 0.0]},
    {"name": "tip", "position_m": [5.0, 4.0, 0.0]}
  ],
  "beams": [
    {"name": "arm1", "from": "bus", "to": "elbow",
     "mass_per_length_kg_m": 6.0, "ea_n": 7.0e7, "section_y": [0.0, 1.0, 0.0],
     "ei_y_n_m2": 3.0e4, "ei_z_n_m2": 2.0e4, "gj_n_m2": 1.5e4,
     "polar_inertia_per_length_kg_m": 0.02, "elements": 20},
    {"name": "arm2", "from": "elbow", "to": "tip",
     "mass_per_length_kg_m": 4.0, "ea_n": 5.0e7, "section_y": [-1.0, 0.0, 0.0],
     "ei_y_n_m2": 1.5e4, "ei_z_n_m2": 1.0e4, "gj_n_m2": 8.0e3,
     "polar_inertia_per_length_kg_m": 0.01, "elements": 20}
  ],
  "rigid_bodies": [
    {"name": "bus", "node": "bus", "mass_kg": 200.0,
     "inertia_kg_m2": [[80.0, 2.0, 0.0], [2.0, 60.0, 0.0], [0.0, 0.0, 70.0]],
     "offset_m": [-0.6, 0.1, 0.0]}
  ],
  "rotors": [
    {"name": "wheel_elbow", "node": "elbow", "axis": [0.0, 0.0, 1.0],
     "mass_kg": 6.0, "spin_inertia_kg_m2": 0.12, "transverse_inertia_kg_m2": 0.07,
     "spin_rad_s": 300.0},
    {"name": "wheel_tip", "node": "tip", "axis": [1.0, 0.0, 0.0],
     "mass_kg": 4.0, "spin_inertia_kg_m2": 0.08, "transverse_inertia_kg_m2": 0.05,
     "spin_rad_s": 400.0}
  ],
  "cmgs": [
    {"name": "cmg_bus", "node": "bus", "gimbal_axis": [0.0, 0.0, 1.0], "spin_axis": [1.0, 0.0, 0.0],
     "mass_kg": 8.0, "spin_inertia_kg_m2": 0.1, "transverse_inertia_kg_m2": 0.06,
     "gimbal_inertia_kg_m2": 0.02, "gimbal_stiffness_n_m_rad": 500.0,
     "gimbal_damping_n_m_s_rad": 0.0, "spin_rad_s": 600.0}
  ]
}
"#
}

/// Three legs from an apex payload to three feet, wheels at two feet, a CMG at the apex.
pub fn tripod() -> &'static str {
    r#"{
  "nodes": [
    {"name": "apex", "position_m": [0.0, 0.0, 3.0]},
    {"name": "foot_a", "position_m": [2.0, 0.0, 0.0]},
    {"name": "foot_b", "position_m": [-1.0, 1.7320508075688772, 0.0]},
    {"name": "foot_c", "position_m": [-1.0, -1.7320508075688772, 0.0]}
  ],
  "beams": [
    {"name": "leg_a", "from": "apex", "to": "foot_a",
     "mass_per_length_kg_m": 3.0, "ea_n": 4.0e7, "section_y": [0.0, 0.0, 1.0],
     "ei_y_n_m2": 1.2e4, "ei_z_n_m2": 1.2e4, "gj_n_m2": 9.0e3,
     "polar_inertia_per_length_kg_m": 0.006, "elements": 16},
    {"name": "leg_b", "from": "apex", "to": "foot_b",
     "mass_per_length_kg_m": 3.0, "ea_n": 4.0e7, "section_y": [0.0, 0.0, 1.0],
     "ei_y_n_m2": 1.2e4, "ei_z_n_m2": 1.2e4, "gj_n_m2": 9.0e3,
     "polar_inertia_per_length_kg_m": 0.006, "elements": 16},
    {"name": "leg_c", "from": "apex", "to": "foot_c",
     "mass_per_length_kg_m": 3.0, "ea_n": 4.0e7, "section_y": [0.0, 0.0, 1.0],
     "ei_y_n_m2": 1.2e4, "ei_z_n_m2": 1.2e4, "gj_n_m2": 9.0e3,
     "polar_inertia_per_length_kg_m": 0.006, "elements": 16}
  ],
  "rigid_bodies": [
    {"name": "payload", "node": "apex", "mass_kg": 50.0,
     "inertia_kg_m2": [[6.0, 0.0, 0.0], [0.0, 6.0, 0.0], [0.0, 0.0, 9.0]],
     "offset_m": [0.0, 0.0, 0.4]}
  ],
  "rotors": [
    {"name": "wheel_a", "node": "foot_a", "axis": [0.0, 0.0, 1.0],
     "mass_kg": 3.0, "spin_inertia_kg_m2": 0.05, "transverse_inertia_kg_m2": 0.03,
     "spin_rad_s": 500.0},
    {"name": "wheel_b", "node": "foot_b", "axis": [1.0, 1.0, 0.0],
     "mass_kg": 3.0, "spin_inertia_kg_m2": 0.05, "transverse_inertia_kg_m2": 0.03,
     "spin_rad_s": -350.0}
  ],
  "cmgs": [
    {"name": "cmg_apex", "node": "apex", "gimbal_axis": [1.0, 0.0, 0.0], "spin_axis": [0.0, 1.0, 0.0],
     "mass_kg": 6.0, "spin_inertia_kg_m2": 0.08, "transverse_inertia_kg_m2": 0.05,
     "gimbal_inertia_kg_m2": 0.01, "gimbal_stiffness_n_m_rad": 300.0,
     "gimbal_damping_n_m_s_rad": 0.0, "spin_rad_s": 800.0}
  ]
}
"#
}

/// A clamped cantilever with an overhung wheel at the tip and a cross wheel at mid-span.
pub fn cantilever_rotor() -> &'static str {
    r#"{
  "nodes": [
    {"name": "root", "position_m": [0.0, 0.0, 0.0]},
    {"name": "mid", "position_m": [1.0, 0.0, 0.0]},
    {"name": "tip", "position_m": [2.0, 0.0, 0.0]}
  ],
  "beams": [
    {"name": "inner", "from": "root", "to": "mid",
     "mass_per_length_kg_m": 8.0, "ea_n": 2.0e8, "section_y": [0.0, 1.0, 0.0],
     "ei_y_n_m2": 5.0e4, "ei_z_n_m2": 5.0e4, "gj_n_m2": 4.0e4,
     "polar_inertia_per_length_kg_m": 0.004, "elements": 12},
    {"name": "outer", "from": "mid", "to": "tip",
     "mass_per_length_kg_m": 8.0, "ea_n": 2.0e8, "section_y": [0.0, 1.0, 0.0],
     "ei_y_n_m2": 5.0e4, "ei_z_n_m2": 5.0e4, "gj_n_m2": 4.0e4,
     "polar_inertia_per_length_kg_m": 0.004, "elements": 12}
  ],
  "rotors": [
    {"name": "overhung", "node": "tip", "axis": [1.0, 0.0, 0.0],
     "mass_kg": 10.0, "spin_inertia_kg_m2": 0.4, "transverse_inertia_kg_m2": 0.25,
     "spin_rad_s": 800.0},
    {"name": "cross", "node": "mid", "axis": [0.0, 0.0, 1.0],
     "mass_kg": 5.0, "spin_inertia_kg_m2": 0.1, "transverse_inertia_kg_m2": 0.06,
     "spin_rad_s": 500.0}
  ],
  "supports": [
    {"node": "root", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}
  ]
}
"#
}
