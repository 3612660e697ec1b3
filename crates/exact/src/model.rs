//! A structure model file (the `gyrobeam-structure` model) as an exact-method [`Frame`].
//!
//! Node, beam, rigid-body, rotor, CMG and support indices are kept, so results map back to
//! the model's names one to one. The exact method needs what the member dynamic stiffness
//! and a Hermitian $D(\omega)$ can express; a model with imported matrices (no member
//! equations) or a damped CMG servo ($D(\omega)$ non-Hermitian) is refused with the field
//! that carries it.

use gyrobeam_structure::StructureModel;

use crate::error::ExactError;
use crate::frame::{Cmg, Frame, Joint, Member, RigidBody, Rotor, Support};
use crate::member::Section;

fn unsupported(field: String, reason: &str) -> ExactError {
    ExactError::Unsupported {
        field,
        reason: reason.to_string(),
    }
}

impl Frame {
    /// Converts a validated structure model.
    ///
    /// ```
    /// use gyrobeam_exact::{ExactModel, Frame};
    /// use gyrobeam_structure::{examples, StructureModel};
    /// let model = StructureModel::from_json_str(examples::thesis_beam()).unwrap();
    /// let frame = Frame::from_structure(&model).unwrap();
    /// let exact = ExactModel::new(&frame).unwrap();
    /// // Zero file spin: mode 1 (the nutation branch) is listed at 0 Hz.
    /// assert_eq!(exact.natural_frequencies(1).unwrap()[0].omega_rad_s, 0.0);
    /// ```
    pub fn from_structure(model: &StructureModel) -> Result<Frame, ExactError> {
        if model.spec().imported.is_some() {
            return Err(unsupported(
                "imported".into(),
                "imported matrices have no member equations",
            ));
        }
        let joints = model
            .nodes()
            .iter()
            .map(|n| Joint {
                position_m: n.position_m,
            })
            .collect();
        let members = model
            .beams()
            .iter()
            .map(|b| Member {
                from: b.from,
                to: b.to,
                section_y: b.axes[1],
                section: Section {
                    ea_n: b.ea_n,
                    ei_y_n_m2: b.ei_y_n_m2,
                    ei_z_n_m2: b.ei_z_n_m2,
                    gj_n_m2: b.gj_n_m2,
                    mass_per_length_kg_m: b.mass_per_length_kg_m,
                    polar_inertia_per_length_kg_m: b.polar_inertia_per_length_kg_m,
                },
            })
            .collect();
        let rigid_bodies = model
            .rigid_bodies()
            .iter()
            .map(|b| RigidBody {
                joint: b.node,
                mass_kg: b.mass_kg,
                inertia_kg_m2: b.inertia_kg_m2,
                offset_m: b.offset_m,
            })
            .collect();
        let rotors = model
            .rotors()
            .iter()
            .map(|r| Rotor {
                joint: r.node,
                axis: r.axis,
                mass_kg: r.mass_kg,
                spin_inertia_kg_m2: r.spin_inertia_kg_m2,
                transverse_inertia_kg_m2: r.transverse_inertia_kg_m2,
                spin_rad_s: r.spin_rad_s,
            })
            .collect();
        let mut cmgs = Vec::new();
        for (i, c) in model.cmgs().iter().enumerate() {
            if c.gimbal_damping_n_m_s_rad != 0.0 {
                return Err(unsupported(
                    format!("cmgs[{i}].gimbal_damping_n_m_s_rad"),
                    "servo damping makes the dynamic matrix non-Hermitian",
                ));
            }
            if c.gimbal_stiffness_n_m_rad <= 0.0 {
                return Err(unsupported(
                    format!("cmgs[{i}].gimbal_stiffness_n_m_rad"),
                    "a free gimbal (no servo stiffness) is not supported",
                ));
            }
            cmgs.push(Cmg {
                joint: c.node,
                gimbal_axis: c.gimbal_axis,
                spin_axis: c.spin_axis,
                mass_kg: c.mass_kg,
                spin_inertia_kg_m2: c.spin_inertia_kg_m2,
                transverse_inertia_kg_m2: c.transverse_inertia_kg_m2,
                gimbal_inertia_kg_m2: c.gimbal_inertia_kg_m2,
                gimbal_stiffness_n_m_rad: c.gimbal_stiffness_n_m_rad,
                spin_rad_s: c.spin_rad_s,
            });
        }
        let supports = model
            .supports()
            .iter()
            .map(|s| Support {
                joint: s.node,
                fixed: s.fixed,
            })
            .collect();
        let frame = Frame {
            joints,
            members,
            rigid_bodies,
            rotors,
            cmgs,
            supports,
        };
        frame.validate()?;
        Ok(frame)
    }
}
