//! Adapter: the thesis beam's consistent Hermite model (`gyrobeam_fe::consistent_model`)
//! as a [`LinearGyroscopicSystem`].
//!
//! Degrees of freedom, node by node $z_i = iL/N$ (nodes `root`, `n1` ... `tip`): bending
//! $u_1(z_i)$ as `ux` (along the rotor axis $\hat b_1 = \hat x$), $u_1'(z_i)$ as `ry` (the small
//! rotation $\theta_2$ about $\hat b_2$: $u_1 = \theta_2z$), then torsion $\psi(z_i)$ as `rz` and
//! $\psi'(z_i)$ as `dpsi` (no load or output direction). Rigid motions from geometry:
//! translation along $x$, rotation about $y$ through the centre of mass
//! ($u_1 = z - z_c$, slope 1), rigid twist. The rotor (`wheel`, axis $+\hat x$, at `tip`)
//! has $G = I_S(e_\theta e_\psi^T - e_\psi e_\theta^T)$, i.e. $-I_S\[a\]_\times$ on
//! $(r_x, r_y, r_z)$ ([`gyrobeam_fe::spinning`]). Out-of-plane bending and axial motion are
//! not in this model, so radial forces of the wheel (in the $y$-$z$ plane) find no
//! degree of freedom and are dropped; radial torques and the axial force act.

use nalgebra::DMatrix;

use crate::system::{DofLabel, LinearGyroscopicSystem, RotorPort};
use crate::ResponseError;

/// Name of the node at $z = 0$, at $z = L$, and in between.
fn node_name(i: usize, n: usize) -> String {
    if i == 0 {
        "root".into()
    } else if i == n {
        "tip".into()
    } else {
        format!("n{i}")
    }
}

/// The largest rotor momentum the beam model's response commands take, as a multiple of the
/// beam's own momentum scale: $I_S|\Omega| \le$ this $\times \min(L\sqrt{EI\,m},
/// \sqrt{GJ\,I_P})$ ([`beam_spin_limit_rad_s`]).
///
/// The response commands on the beam work on a modal model of its finite-element mesh, and
/// the rounding error of that model grows in proportion to the spin: on the thesis beam
/// (momentum scale $\sqrt{GJ\,I_P} = 250$ kg m^2/s, $I_S = 0.2909$ kg m^2) the transfer
/// function `wheel.radial_torque` to `tip.ry` at 1 Hz, against its gyroscopic asymptote
/// $1/(\omega I_S\Omega)$ and the direct solve, was off by $2.4\cdot10^{-6}$ at
/// $10^6$ rad/s and $2.4\cdot10^{-3}$ at $10^9$ rad/s with 80 elements (the finest mesh the
/// commands take), $2\cdot10^{-6}$ at $10^9$ rad/s with 20. At this ratio (a limit of
/// $8.6\cdot10^6$ rad/s there) the finest mesh stays within about $2\cdot10^{-5}$.
pub const MAX_BEAM_GYROSCOPIC_RATIO: f64 = 1e4;

/// The largest |spin| \[rad/s\] the response commands (`frf`, `jitter`, `statespace`,
/// `complex-modes`, `critical-speeds --fe`) take on the beam model `model`:
/// [`MAX_BEAM_GYROSCOPIC_RATIO`] $\times \min(L\sqrt{EI_{min}\,m}, \sqrt{GJ\,I_P})/I_S$,
/// with $EI_{min}$ the smaller of the two bending stiffnesses; infinite without spin
/// inertia. Formed in logarithms, so that no field's magnitude overflows it.
pub fn beam_spin_limit_rad_s(model: &gyrobeam_pde::Model) -> f64 {
    let b = model.beam();
    let is = model.rotor().spin_inertia_kg_m2;
    if is <= 0.0 {
        return f64::INFINITY;
    }
    let ei = b.ei_in_plane_n_m2.min(b.ei_out_of_plane_n_m2);
    let bending = b.length_m.log2() + 0.5 * (ei.log2() + b.mass_per_length_kg_m.log2());
    let torsion = 0.5 * (b.gj_n_m2.log2() + b.polar_inertia_per_length_kg_m.log2());
    (MAX_BEAM_GYROSCOPIC_RATIO.log2() + bending.min(torsion) - is.log2()).exp2()
}

/// Refuses `|spin_rad_s|` above [`beam_spin_limit_rad_s`] (or not finite), naming `option`
/// (`--spin` on the command line, `spin` in Python): the one check of the beam's response
/// commands, in [`thesis_beam_system`] for its own speed and before a sweep for its top
/// speed.
pub fn check_beam_spin(
    model: &gyrobeam_pde::Model,
    option: impl Into<crate::Param>,
    spin_rad_s: f64,
) -> Result<(), ResponseError> {
    let limit = beam_spin_limit_rad_s(model);
    if spin_rad_s.abs() <= limit {
        return Ok(());
    }
    Err(ResponseError::SpinAboveLimit {
        option: option.into(),
        spin_rad_s,
        limit_rad_s: limit,
        ratio: MAX_BEAM_GYROSCOPIC_RATIO,
    })
}

/// The consistent model of `model` with `elements` elements, rotor at `spin_rad_s`
/// (refused, naming `spin`, above [`beam_spin_limit_rad_s`]).
pub fn thesis_beam_system(
    model: &gyrobeam_pde::Model,
    elements: usize,
    spin_rad_s: f64,
) -> Result<LinearGyroscopicSystem, ResponseError> {
    check_beam_spin(model, "spin", spin_rad_s)?;
    let s = gyrobeam_fe::consistent_model(model, elements)?;
    let nb = s.bending_dofs();
    let nt = s.torsion_dofs();
    let n = nb + nt;
    let mut mass = DMatrix::zeros(n, n);
    let mut stiffness = DMatrix::zeros(n, n);
    mass.view_mut((0, 0), (nb, nb)).copy_from(&s.bending.mass);
    mass.view_mut((nb, nb), (nt, nt)).copy_from(&s.torsion.mass);
    stiffness
        .view_mut((0, 0), (nb, nb))
        .copy_from(&s.bending.stiffness);
    stiffness
        .view_mut((nb, nb), (nt, nt))
        .copy_from(&s.torsion.stiffness);
    let mut dofs = Vec::with_capacity(n);
    for i in 0..=elements {
        for kind in ["ux", "ry"] {
            dofs.push(DofLabel {
                node: node_name(i, elements),
                kind: kind.into(),
            });
        }
    }
    for i in 0..=elements {
        for kind in ["rz", "dpsi"] {
            dofs.push(DofLabel {
                node: node_name(i, elements),
                kind: kind.into(),
            });
        }
    }
    let zc = s.centre_of_mass_m();
    let mut rigid = DMatrix::zeros(n, 3);
    for i in 0..nb {
        rigid[(i, 0)] = s.rigid_translation[i];
        rigid[(i, 1)] = s.rigid_rotation[i] - zc * s.rigid_translation[i];
    }
    for i in 0..nt {
        rigid[(nb + i, 2)] = s.rigid_twist[i];
    }
    let th = s.tip_slope_dof;
    let ps = nb + s.tip_twist_dof;
    let is = model.rotor().spin_inertia_kg_m2;
    let mut g = DMatrix::zeros(n, n);
    g[(th, ps)] = is;
    g[(ps, th)] = -is;
    let rotor = RotorPort {
        name: "wheel".into(),
        node: "tip".into(),
        axis: [1.0, 0.0, 0.0],
        spin_inertia_kg_m2: is,
        spin_rad_s,
        gyroscopic_per_unit_speed: g.into(),
    };
    LinearGyroscopicSystem::new(
        mass,
        stiffness,
        rigid,
        vec![
            "translation_x".into(),
            "rotation_y".into(),
            "rotation_z".into(),
        ],
        dofs,
        vec![rotor],
    )
}
