//! Complex modes of a structure model by the exact method, in the JSON contract of the
//! finite-element report ([`gyrobeam_structure::StructureModes`]) plus the motion inside
//! every member from its exact solution.
//!
//! Scaling as the finite-element report states it, with the continuous mass: the kinetic
//! integral $x^HMx = \sum_m\int_0^L (m|u|^2 + I_P|\theta_x|^2)\,dx + \sum_j \hat q_j^H
//! M_j\hat q_j$ (members by the composite 8-point Gauss rule with a panel per half wave,
//! joint bodies, rotors and CMGs from their mass blocks) is 1, and the largest joint
//! coordinate is real and positive. The kinetic-energy shares are those parts of the
//! integral. A 0 Hz entry (the nutation branch at zero total angular momentum) has no
//! shape: its amplitudes and shares are zero.

use std::collections::BTreeMap;

use gyrobeam_pde::Whirl;
use gyrobeam_structure::{EnergyShares, NodeMotion, StructureMode, StructureModes, NORMALISATION};
use num_complex::Complex64 as C64;
use serde::Serialize;

use crate::dynamic::{cmg_block, rigid_body_block, rotor_block, ExactModel};
use crate::error::ExactError;
use crate::modes::ExactMode;
use crate::structure::ExactStructure;
use gyrobeam_structure::SpinSelection;

/// Motion sampled along one member.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MemberShape {
    /// Fractions of the length from the member's first node.
    pub s: Vec<f64>,
    /// Complex displacement (x, y, z) at each fraction, global axes \[m\].
    pub displacement_m: Vec<[C64; 3]>,
    /// Complex rotation (x, y, z) at each fraction, global axes \[rad\].
    pub rotation_rad: Vec<[C64; 3]>,
}

/// Exact modes: the finite-element report's keys, the method and the member interiors.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ExactStructureModes {
    /// The report in the contract of [`gyrobeam_structure::modes`].
    #[serde(flatten)]
    pub report: StructureModes,
    /// The solver: `"exact"`.
    pub method: &'static str,
    /// `member_points[k][member]`: mode `k + 1` sampled inside each member (same scaling).
    pub member_points: Vec<BTreeMap<String, MemberShape>>,
    /// `certificate[k]`: the counts $(N(a), N(b))$ at the ends of mode `k + 1`'s
    /// isolating bracket.
    pub certificate: Vec<(usize, usize)>,
}

fn quad6(x: &[C64; 6], m: &[[f64; 6]; 6]) -> f64 {
    let mut s = 0.0;
    for r in 0..6 {
        for c in 0..6 {
            s += (x[r].conj() * x[c]).re * m[r][c];
        }
    }
    s
}

/// Kinetic integrals of one mode: by member, rigid body, spinning part.
fn energies(model: &ExactModel, mode: &ExactMode) -> Result<[Vec<f64>; 3], ExactError> {
    let frame = model.frame();
    let mut members = Vec::with_capacity(frame.members.len());
    for i in 0..frame.members.len() {
        let (axes, l) = frame.member_axes(i)?;
        let sec = frame.members[i].section;
        let rule = model.member_rule(i, mode.omega_rad_s);
        let s: Vec<f64> = rule.iter().map(|p| p.0).collect();
        let pts = model.member_points(mode, i, &s)?;
        let mut e = 0.0;
        for ((_, w), p) in rule.iter().zip(&pts) {
            let u2: f64 = p[..3].iter().map(|v| v.norm_sqr()).sum();
            let tx: C64 = (0..3).map(|k| p[3 + k] * axes[0][k]).sum();
            e += w
                * l
                * (sec.mass_per_length_kg_m * u2
                    + sec.polar_inertia_per_length_kg_m * tx.norm_sqr());
        }
        members.push(e);
    }
    let bodies = frame
        .rigid_bodies
        .iter()
        .map(|b| quad6(&mode.joints[b.joint], &rigid_body_block(b)))
        .collect();
    let mut parts: Vec<f64> = frame
        .rotors
        .iter()
        .map(|r| quad6(&mode.joints[r.joint], &rotor_block(r)))
        .collect();
    for (ci, c) in frame.cmgs.iter().enumerate() {
        let (blk, coupling, g) = cmg_block(c);
        let th = &mode.joints[c.joint];
        let d = mode.gimbals[ci];
        let cross: C64 = (0..3).map(|k| th[3 + k].conj() * d * g[k]).sum();
        parts.push(quad6(th, &blk) + coupling * (2.0 * cross.re + d.norm_sqr()));
    }
    Ok([members, bodies, parts])
}

impl ExactStructure {
    /// The first `modes` complex modes with the driven parts at `spin_rad_s`, each member
    /// sampled at `points` equally spaced fractions (at least 2).
    pub fn modes(
        &self,
        selection: &SpinSelection,
        spin_rad_s: f64,
        modes: usize,
        points: usize,
    ) -> Result<ExactStructureModes, ExactError> {
        let model = self.at_spin(selection, spin_rad_s)?;
        let roots = model.natural_frequencies(modes)?;
        let st = self.structure();
        let names: Vec<String> = st.spinner_names().iter().map(|s| s.to_string()).collect();
        let main = selection.driven.first().copied().unwrap_or(0);
        let frame = model.frame();
        let spinning = frame.rotors.iter().any(|r| r.spin_rad_s != 0.0)
            || frame.cmgs.iter().any(|c| c.spin_rad_s != 0.0);
        let fractions: Vec<f64> = (0..points.max(2))
            .map(|j| j as f64 / (points.max(2) - 1) as f64)
            .collect();
        let zero = C64::new(0.0, 0.0);
        let mut out = Vec::with_capacity(roots.len());
        let mut interiors = Vec::with_capacity(roots.len());
        let mut k = 0;
        while k < roots.len() {
            let r = roots[k];
            let group: Vec<Option<ExactMode>> = if r.omega_rad_s == 0.0 {
                vec![None]
            } else {
                let m = r.multiplicity.clamp(1, roots.len() - k);
                model
                    .modes_at(r.omega_rad_s, m)?
                    .into_iter()
                    .map(Some)
                    .collect()
            };
            for mode in group {
                let r = roots[k];
                let (mode, shares) = match mode {
                    Some(mut mode) => {
                        let [em, eb, ep] = energies(&model, &mode)?;
                        let total: f64 = em.iter().chain(&eb).chain(&ep).sum();
                        let big = mode
                            .joints
                            .iter()
                            .flatten()
                            .chain(&mode.gimbals)
                            .fold(zero, |a, c| if c.norm() > a.norm() { *c } else { a });
                        let phase = if big.norm() > 0.0 {
                            big.conj() / big.norm()
                        } else {
                            C64::new(1.0, 0.0)
                        };
                        let f = if total > 0.0 {
                            phase / total.sqrt()
                        } else {
                            phase
                        };
                        mode.scale(f);
                        let t = if total > 0.0 { total } else { 1.0 };
                        (
                            Some(mode),
                            [em, eb, ep].map(|v| v.iter().map(|e| e / t).collect()),
                        )
                    }
                    None => (
                        None,
                        [
                            vec![0.0; frame.members.len()],
                            vec![0.0; frame.rigid_bodies.len()],
                            vec![0.0; names.len()],
                        ],
                    ),
                };
                let [sm, sb, sp]: [Vec<f64>; 3] = shares;
                let nodes = st
                    .nodes()
                    .iter()
                    .enumerate()
                    .map(|(i, n)| {
                        let q = mode.as_ref().map_or([zero; 6], |m| m.joints[i]);
                        NodeMotion {
                            node: n.name.clone(),
                            displacement_m: [q[0], q[1], q[2]],
                            rotation_rad: [q[3], q[4], q[5]],
                        }
                    })
                    .collect();
                let largest = match mode.as_ref() {
                    Some(m) => model.largest_rotation(m)?,
                    None => 0.0,
                };
                let mut whirl_by_rotor = BTreeMap::new();
                let mut ellipses = BTreeMap::new();
                let mut main_whirl = Whirl::None;
                for (p, name) in names.iter().enumerate() {
                    let e = mode.as_ref().map_or(
                        gyrobeam_structure::ShaftEllipse {
                            semi_major_rad: 0.0,
                            semi_minor_rad: 0.0,
                            whirl: Whirl::None,
                        },
                        |m| m.ellipses[p],
                    );
                    let e = e.classified(largest, spinning);
                    if p == main {
                        main_whirl = e.whirl;
                    }
                    whirl_by_rotor.insert(name.clone(), e.whirl);
                    ellipses.insert(name.clone(), e);
                }
                let gimbal_rad = st
                    .cmgs()
                    .iter()
                    .enumerate()
                    .map(|(ci, c)| {
                        (
                            c.name.clone(),
                            mode.as_ref().map_or(zero, |m| m.gimbals[ci]),
                        )
                    })
                    .collect();
                let kinetic_energy_share = EnergyShares {
                    by_member: st.beams().iter().map(|b| b.name.clone()).zip(sm).collect(),
                    by_rigid_body: st
                        .rigid_bodies()
                        .iter()
                        .map(|b| b.name.clone())
                        .zip(sb)
                        .collect(),
                    by_rotor: names.iter().cloned().zip(sp).collect(),
                };
                let mut interior = BTreeMap::new();
                if let Some(m) = &mode {
                    for (i, b) in st.beams().iter().enumerate() {
                        let pts = model.member_points(m, i, &fractions)?;
                        interior.insert(
                            b.name.clone(),
                            MemberShape {
                                s: fractions.clone(),
                                displacement_m: pts.iter().map(|p| [p[0], p[1], p[2]]).collect(),
                                rotation_rad: pts.iter().map(|p| [p[3], p[4], p[5]]).collect(),
                            },
                        );
                    }
                }
                interiors.push(interior);
                out.push(StructureMode {
                    index: k + 1,
                    frequency_hz: r.frequency_hz,
                    omega_rad_s: r.omega_rad_s,
                    period_s: 1.0 / r.frequency_hz,
                    whirl: main_whirl,
                    whirl_by_rotor,
                    ellipses,
                    gimbal_rad,
                    nodes,
                    kinetic_energy_share,
                });
                k += 1;
            }
        }
        let spins_rad_s = names
            .iter()
            .cloned()
            .zip(
                frame
                    .rotors
                    .iter()
                    .map(|r| r.spin_rad_s)
                    .chain(frame.cmgs.iter().map(|c| c.spin_rad_s)),
            )
            .collect();
        Ok(ExactStructureModes {
            report: StructureModes {
                model_kind: "structure",
                spin_rad_s,
                spins_rad_s,
                normalisation: NORMALISATION,
                modes: out,
            },
            method: "exact",
            member_points: interiors,
            certificate: roots.iter().map(|r| r.counts).collect(),
        })
    }
}
