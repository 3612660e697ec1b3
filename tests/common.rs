//! Shared helpers for the integration tests: independent reference computations.

use gyrobeam::pde::{Beam, Model, Rotor};

/// Bisection to full precision on a sign change of `f` in `[a, b]` (reference solver,
/// deliberately the simplest possible).
pub fn bisect(f: impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let mut fa = f(a);
    assert!(fa * f(b) <= 0.0, "no sign change in [{a}, {b}]");
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if (fm > 0.0) == (fa > 0.0) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// All sign changes of `f` on a uniform grid of `n` cells in `[a, b]`, each refined by
/// bisection. Only valid when no two roots share a cell.
pub fn scan_roots(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let mut x0 = a;
    let mut f0 = f(a);
    for i in 1..=n {
        let x1 = a + (b - a) * i as f64 / n as f64;
        let f1 = f(x1);
        if (f0 > 0.0) != (f1 > 0.0) {
            out.push(bisect(&f, x0, x1));
        }
        x0 = x1;
        f0 = f1;
    }
    out
}

/// The thesis' beam with no rotor.
pub fn bare_beam() -> Model {
    Model::new(*Model::thesis().beam(), Rotor::none()).unwrap()
}

/// The thesis model with every parameter scaled by the given factors, in the order
/// L, m, EI, GJ, I_P, M_R, I_S, I_T (for randomised tests).
pub fn scaled([l, m, ei, gj, ip, mr, is, it]: [f64; 8]) -> Model {
    let t = Model::thesis();
    Model::new(
        Beam {
            length_m: t.beam().length_m * l,
            mass_per_length_kg_m: t.beam().mass_per_length_kg_m * m,
            ei_in_plane_n_m2: t.beam().ei_in_plane_n_m2 * ei,
            ei_out_of_plane_n_m2: t.beam().ei_out_of_plane_n_m2 * ei,
            gj_n_m2: t.beam().gj_n_m2 * gj,
            polar_inertia_per_length_kg_m: t.beam().polar_inertia_per_length_kg_m * ip,
        },
        Rotor {
            mass_kg: t.rotor().mass_kg * mr,
            spin_inertia_kg_m2: t.rotor().spin_inertia_kg_m2 * is,
            transverse_inertia_kg_m2: t.rotor().transverse_inertia_kg_m2 * it,
        },
    )
    .unwrap()
}

/// Composite 8-point Gauss-Legendre quadrature of `f` on `[0, l]` with `panels` panels.
pub fn integrate(f: impl Fn(f64) -> f64, l: f64, panels: usize) -> f64 {
    const X: [f64; 4] = [
        0.183_434_642_495_649_8,
        0.525_532_409_916_329,
        0.796_666_477_413_626_7,
        0.960_289_856_497_536_3,
    ];
    const W: [f64; 4] = [
        0.362_683_783_378_362,
        0.313_706_645_877_887_3,
        0.222_381_034_453_374_5,
        0.101_228_536_290_376_3,
    ];
    let h = l / panels as f64;
    let mut s = 0.0;
    for p in 0..panels {
        let mid = (p as f64 + 0.5) * h;
        for (x, w) in X.iter().zip(W) {
            s += 0.5 * h * w * (f(mid - 0.5 * h * x) + f(mid + 0.5 * h * x));
        }
    }
    s
}

/// Relative difference.
pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
}

/// Runs the `gyrobeam` binary with `args`: its exit status (-1 if killed), standard output
/// and standard error.
pub fn run_cli(args: &[&str]) -> (i32, String, String) {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_gyrobeam"))
        .args(args)
        .output()
        .unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}
