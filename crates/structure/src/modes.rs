//! Complex modes of a structure at one set of spins: node motions, shaft-tip ellipses and
//! where the kinetic energy sits.

use std::collections::BTreeMap;

use gyrobeam_pde::Whirl;
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;
use serde::Serialize;

use crate::analysis::{ShaftEllipse, StructureAnalysis};
use crate::assembly::{element_global, rigid_body_mass, spinner_mass};
use crate::campbell::SpinSelection;
use crate::StructureError;

/// The key of the imported structure's share in [`EnergyShares::by_member`].
pub const IMPORTED_MEMBER: &str = "imported";

/// Moduli within this relative distance of the largest tie for the phase of a shape
/// ([`NORMALISATION`]): the first in coordinate order is made real and positive.
pub const TIE_RTOL: f64 = 1e-6;

/// Statement of the shape scaling in [`StructureModes`].
pub const NORMALISATION: &str = "x^H M x = 1 (kg, kg m^2 units); the largest coordinate (the first within 1e-6 of the largest modulus) real and positive; motion Re(x e^{iwt}); complex values as [re, im]";

/// The motion of one model node in a mode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct NodeMotion {
    /// Node name.
    pub node: String,
    /// Complex displacement amplitude (x, y, z) \[m\].
    pub displacement_m: [Complex64; 3],
    /// Complex rotation amplitude (x, y, z) \[rad\].
    pub rotation_rad: [Complex64; 3],
}

/// Kinetic-energy shares of a mode (fractions of $x^H M x$, summing to 1).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EnergyShares {
    /// By beam member (and [`IMPORTED_MEMBER`] for imported matrices).
    pub by_member: BTreeMap<String, f64>,
    /// By rigid body.
    pub by_rigid_body: BTreeMap<String, f64>,
    /// By rotor or CMG (with its gimbal).
    pub by_rotor: BTreeMap<String, f64>,
}

/// One mode in the JSON contract of `gyrobeam modes` for a structure.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StructureMode {
    /// Mode number (ascending frequency).
    pub index: usize,
    /// Frequency \[Hz\].
    pub frequency_hz: f64,
    /// Circular frequency [rad/s].
    pub omega_rad_s: f64,
    /// Period \[s\] (null for a 0 Hz entry).
    #[serde(serialize_with = "gyrobeam_numerics::infinite_as_none")]
    pub period_s: f64,
    /// Whirl about the first driven part's axis.
    pub whirl: Whirl,
    /// Whirl about each part's own axis.
    pub whirl_by_rotor: BTreeMap<String, Whirl>,
    /// Shaft-tip ellipse of each rotor / CMG.
    pub ellipses: BTreeMap<String, ShaftEllipse>,
    /// Gimbal angle amplitude of each CMG \[rad\].
    pub gimbal_rad: BTreeMap<String, Complex64>,
    /// Motion of every model node.
    pub nodes: Vec<NodeMotion>,
    /// Where the kinetic energy is.
    pub kinetic_energy_share: EnergyShares,
}

/// The modes of one set of spins.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StructureModes {
    /// Which kind of model file was read: `"structure"`.
    pub model_kind: &'static str,
    /// The spin of the driven parts [rad/s].
    pub spin_rad_s: f64,
    /// The spin of every part [rad/s].
    pub spins_rad_s: BTreeMap<String, f64>,
    /// How shapes are scaled.
    pub normalisation: &'static str,
    /// The modes.
    pub modes: Vec<StructureMode>,
}

fn quad(x: &[Complex64], m: &DMatrix<f64>) -> f64 {
    let n = x.len();
    let mut s = 0.0;
    for r in 0..n {
        for c in 0..n {
            s += (x[r].conj() * x[c]).re * m[(r, c)];
        }
    }
    s
}

/// The kinetic energy of shape `x` in each part, from the parts' own mass matrices:
/// $x^H M_e x$ per member (the imported matrices as one member), rigid body, rotor and
/// CMG (its gimbal coordinate included).
fn energy_shares(analysis: &StructureAnalysis, x: &DVector<Complex64>) -> EnergyShares {
    let model = &analysis.model;
    let sys = &analysis.system;
    let zero = Complex64::new(0.0, 0.0);
    let get = |idx: Option<usize>| idx.map_or(zero, |i| x[i]);
    // Kinetic-energy shares from the parts' own mass matrices.
    let node_x = |p: usize| -> Vec<Complex64> { (0..6).map(|d| get(sys.index[p][d])).collect() };
    let mut by_member: BTreeMap<String, f64> = model
        .beams()
        .iter()
        .map(|b| (b.name.clone(), 0.0))
        .collect();
    for e in &sys.elements {
        let (_, me) = element_global(model, e);
        let mut v = node_x(e.points[0]);
        v.extend(node_x(e.points[1]));
        let me = DMatrix::from_fn(12, 12, |r, c| me[(r, c)]);
        *by_member
            .get_mut(&model.beams()[e.beam].name)
            .expect("member") += quad(&v, &me);
    }
    if let Some(mi) = &sys.imported_mass {
        let re: Vec<f64> = x.iter().map(|c| c.re).collect();
        let im: Vec<f64> = x.iter().map(|c| c.im).collect();
        let mut y = vec![0.0; re.len()];
        mi.mul_vec(&re, &mut y);
        let a: f64 = re.iter().zip(&y).map(|(p, q)| p * q).sum();
        mi.mul_vec(&im, &mut y);
        let b: f64 = im.iter().zip(&y).map(|(p, q)| p * q).sum();
        by_member.insert(IMPORTED_MEMBER.to_string(), a + b);
    }
    let by_rigid_body = model
        .rigid_bodies()
        .iter()
        .map(|b| {
            let m6 = rigid_body_mass(b);
            (
                b.name.clone(),
                quad(&node_x(b.node), &DMatrix::from_fn(6, 6, |r, c| m6[(r, c)])),
            )
        })
        .collect();
    let mut by_rotor = BTreeMap::new();
    for r in model.rotors() {
        let m6 = spinner_mass(
            r.axis,
            r.mass_kg,
            r.spin_inertia_kg_m2,
            r.transverse_inertia_kg_m2,
        );
        by_rotor.insert(
            r.name.clone(),
            quad(&node_x(r.node), &DMatrix::from_fn(6, 6, |a, b| m6[(a, b)])),
        );
    }
    for (ci, c) in model.cmgs().iter().enumerate() {
        let m6 = spinner_mass(
            c.spin_axis,
            c.mass_kg,
            c.spin_inertia_kg_m2,
            c.transverse_inertia_kg_m2,
        );
        let mut m7 = DMatrix::from_fn(7, 7, |a, b| if a < 6 && b < 6 { m6[(a, b)] } else { 0.0 });
        let coupling = c.transverse_inertia_kg_m2 + c.gimbal_inertia_kg_m2;
        for kk in 0..3 {
            for ll in 0..3 {
                m7[(3 + kk, 3 + ll)] +=
                    c.gimbal_inertia_kg_m2 * c.gimbal_axis[kk] * c.gimbal_axis[ll];
            }
            m7[(3 + kk, 6)] = coupling * c.gimbal_axis[kk];
            m7[(6, 3 + kk)] = coupling * c.gimbal_axis[kk];
        }
        m7[(6, 6)] = coupling;
        let mut v = node_x(c.node);
        v.push(x[sys.gimbal_index[ci]]);
        by_rotor.insert(c.name.clone(), quad(&v, &m7));
    }
    EnergyShares {
        by_member,
        by_rigid_body,
        by_rotor,
    }
}

/// The first `modes` complex modes with the driven parts at `spin_rad_s`.
pub fn modes(
    analysis: &StructureAnalysis,
    selection: &SpinSelection,
    spin_rad_s: f64,
    modes: usize,
) -> Result<StructureModes, StructureError> {
    let model = &analysis.model;
    selection.check_speeds(model, crate::Param::Spin, &[spin_rad_s])?;
    let sys = &analysis.system;
    let spins = selection.spins(analysis, spin_rad_s);
    let s = analysis.reduced.spectrum_first(&spins, modes);
    if s.omega_rad_s.len() < modes {
        return Err(StructureError::Request {
            param: crate::Param::Modes,
            reason: format!(
                "the reduced model has {} natural frequencies",
                s.omega_rad_s.len()
            ),
        });
    }
    let names: Vec<String> = model
        .spinner_names()
        .iter()
        .map(|n| n.to_string())
        .collect();
    let main = selection.driven.first().copied().unwrap_or(0);
    let zero = Complex64::new(0.0, 0.0);
    let mut out = Vec::new();
    for k in 0..modes {
        let w = s.omega_rad_s[k];
        let mut x = analysis.full_shape(&s.shapes[k]);
        // Scale: unit x^H M x, largest coordinate real positive ([`NORMALISATION`]).
        let mut mx = vec![0.0; x.len()];
        let total = {
            let re: Vec<f64> = x.iter().map(|c| c.re).collect();
            let im: Vec<f64> = x.iter().map(|c| c.im).collect();
            sys.mass.mul_vec(&re, &mut mx);
            let a: f64 = re.iter().zip(&mx).map(|(p, q)| p * q).sum();
            sys.mass.mul_vec(&im, &mut mx);
            let b: f64 = im.iter().zip(&mx).map(|(p, q)| p * q).sum();
            a + b
        };
        // The first coordinate within TIE_RTOL of the largest modulus: a symmetric shape
        // has ties that rounding alone would break, flipping the sign from run to run.
        let top = x.iter().fold(0.0f64, |acc, c| acc.max(c.norm()));
        let big = x
            .iter()
            .copied()
            .find(|c| c.norm() >= (1.0 - TIE_RTOL) * top)
            .unwrap_or(zero);
        let phase = if big.norm() > 0.0 {
            big.conj() / big.norm()
        } else {
            Complex64::new(1.0, 0.0)
        };
        x *= phase / total.sqrt();
        let x: DVector<Complex64> = x;
        let nodes = model
            .nodes()
            .iter()
            .enumerate()
            .map(|(i, n)| NodeMotion {
                node: n.name.clone(),
                displacement_m: analysis.point_displacement(&x, i),
                rotation_rad: analysis.node_rotation(&x, i),
            })
            .collect();
        let ellipses_v = analysis.ellipses(&x, spins.iter().any(|&w| w != 0.0));
        let mut whirl_by_rotor = BTreeMap::new();
        let mut ellipses = BTreeMap::new();
        for (i, e) in ellipses_v.iter().enumerate() {
            let e = if k < s.zero_listed {
                ShaftEllipse {
                    whirl: Whirl::None,
                    ..*e
                }
            } else {
                *e
            };
            whirl_by_rotor.insert(names[i].clone(), e.whirl);
            ellipses.insert(names[i].clone(), e);
        }
        let gimbal_rad = model
            .cmgs()
            .iter()
            .enumerate()
            .map(|(ci, c)| (c.name.clone(), x[sys.gimbal_index[ci]]))
            .collect();
        let kinetic_energy_share = energy_shares(analysis, &x);
        out.push(StructureMode {
            index: k + 1,
            frequency_hz: w / (2.0 * std::f64::consts::PI),
            omega_rad_s: w,
            period_s: if w > 0.0 {
                2.0 * std::f64::consts::PI / w
            } else {
                f64::INFINITY
            },
            whirl: names
                .get(main)
                .and_then(|n| whirl_by_rotor.get(n).copied())
                .unwrap_or(Whirl::None),
            whirl_by_rotor,
            ellipses,
            gimbal_rad,
            nodes,
            kinetic_energy_share,
        });
    }
    Ok(StructureModes {
        model_kind: "structure",
        spin_rad_s,
        spins_rad_s: names.into_iter().zip(spins).collect(),
        normalisation: NORMALISATION,
        modes: out,
    })
}
