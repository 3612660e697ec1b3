//! The finite-element method where mass and stiffness are unevenly distributed (light
//! members under heavy lumps, locked servos) and where partial supports leave rigid
//! motions free: against a closed form, the exact method and an equivalent model.

use gyrobeam_exact::ExactStructure;
use gyrobeam_structure::{campbell, FeOptions, SpinSelection, StructureAnalysis, StructureModel};
use proptest::prelude::*;

/// A clamped 0.4 m shaft (EI 2e4 N m^2, GJ 1.5e4 N m^2) with an overhung disk (10 kg,
/// I_T 0.12, I_S 0.2 kg m^2) on its axis at the free end.
fn shaft(elements: usize, mass_per_length: f64, polar: f64, ea: f64) -> String {
    format!(
        r#"{{"nodes": [{{"name": "root", "position_m": [0.0, 0.0, 0.0]}},
                      {{"name": "tip", "position_m": [0.0, 0.0, 0.4]}}],
        "beams": [{{"name": "shaft", "from": "root", "to": "tip",
          "mass_per_length_kg_m": {mass_per_length:e}, "ea_n": {ea:e}, "section_y": [1.0, 0.0, 0.0],
          "ei_y_n_m2": 2.0e4, "ei_z_n_m2": 2.0e4, "gj_n_m2": 1.5e4,
          "polar_inertia_per_length_kg_m": {polar:e}, "elements": {elements}}}],
        "rotors": [{{"name": "disk", "node": "tip", "axis": [0.0, 0.0, 1.0], "mass_kg": 10.0,
          "spin_inertia_kg_m2": 0.2, "transverse_inertia_kg_m2": 0.12, "spin_rad_s": 0.0}}],
        "supports": [{{"node": "root", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}}]}}"#
    )
}

fn model(text: &str) -> StructureModel {
    StructureModel::from_json_str(text).unwrap()
}

/// The finite-element Campbell table [Hz] of all parts driven at `spins`.
fn fe_hz(text: &str, spins: &[f64], modes: usize, keep: Option<usize>) -> Vec<Vec<f64>> {
    let m = model(text);
    let mut options = FeOptions::default();
    if let Some(k) = keep {
        options = options.keep(k);
    }
    let a = StructureAnalysis::new(&m, modes, &options).unwrap();
    let sel = SpinSelection::new(&a, &[]).unwrap();
    campbell(&a, &sel, spins, modes).unwrap().frequency_hz
}

/// The exact method's table [Hz] (the reference: dynamic stiffness of the uniform members).
fn exact_hz(text: &str, spins: &[f64], modes: usize) -> Vec<Vec<f64>> {
    let ex = ExactStructure::new(&model(text)).unwrap();
    let sel = ex.selection(&[]).unwrap();
    ex.campbell(&sel, spins, modes).unwrap().frequency_hz
}

/// Largest relative difference of two tables (entries that are both 0 Hz agree).
fn worst(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(ra, rb)| {
            assert_eq!(ra.len(), rb.len());
            ra.iter().zip(rb).map(|(x, y)| {
                if *x == 0.0 && *y == 0.0 {
                    0.0
                } else {
                    (x - y).abs() / x.abs().max(y.abs())
                }
            })
        })
        .fold(0.0, f64::max)
}

/// The first six natural frequencies [Hz] of the disk on a massless shaft at spin
/// `spin` (closed form, derived here). The clamped-free shaft's tip stiffness on
/// (deflection, tilt) in one plane is $EI/L^3\,[[12, -6L], [-6L, 4L^2]]$; with the whirl
/// $x + iy$ of sense $s = \pm 1$ the disk gives
/// $(k_{11} - m w^2)(k_{22} - I_T w^2 + s I_S\Omega w) - k_{12}^2 = 0$, two roots per sense,
/// found here by a scan and bisection to the last bit. Torsion: $w^2 = GJ/(L I_S)$ (the
/// disk's spin inertia turns with its node); axial: $w^2 = EA/(L m)$.
fn massless_shaft_hz(spin: f64, ea: f64) -> Vec<f64> {
    let (ei, l, m, it, is) = (2.0e4, 0.4, 10.0, 0.12, 0.2);
    let (k11, k12, k22) = (12.0 * ei / (l * l * l), -6.0 * ei / (l * l), 4.0 * ei / l);
    let mut out = Vec::new();
    for s in [1.0, -1.0] {
        let f = |w: f64| (k11 - m * w * w) * (k22 - it * w * w + s * is * spin * w) - k12 * k12;
        let mut a = 1.0;
        while a < 4000.0 {
            let b = a + 0.5;
            if f(a) * f(b) < 0.0 {
                let (mut lo, mut hi) = (a, b);
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if f(lo) * f(mid) <= 0.0 {
                        hi = mid;
                    } else {
                        lo = mid;
                    }
                }
                out.push(0.5 * (lo + hi));
            }
            a = b;
        }
    }
    out.push((1.5e4 / (l * is)).sqrt());
    out.push((ea / (l * m)).sqrt());
    out.sort_by(f64::total_cmp);
    out.truncate(6);
    out.iter()
        .map(|w| w / (2.0 * std::f64::consts::PI))
        .collect()
}

const SPINS: [f64; 3] = [0.0, 100.0, 200.0];

#[test]
fn a_shaft_of_negligible_mass_gives_the_massless_closed_form_at_1_to_64_elements() {
    // Shaft 1e-12 kg/m and 1e-12 kg m: its kinetic energy is at most 4e-13 kg x (twice
    // the largest deflection squared) against the disk's 10 kg, a relative 1e-12 or less
    // on the frequencies. The assembled K rounds each summed entry to eps of 12 EI/h^3;
    // condensing to the tip amplifies that by (L/h)^3, 64^3 eps = 6e-11 of the tip
    // stiffness, half of it in frequency. Before the energy form: 0.9 at 2 elements, and
    // refused as a mechanism at 8 and 64.
    let ea = 1.0e7;
    let exact: Vec<Vec<f64>> = SPINS.iter().map(|&s| massless_shaft_hz(s, ea)).collect();
    for elements in [1, 2, 4, 8, 16, 32, 64] {
        for keep in [None, Some(40)] {
            let fe = fe_hz(&shaft(elements, 1e-12, 1e-12, ea), &SPINS, 6, keep);
            let e = worst(&fe, &exact);
            assert!(e < 1e-10, "{elements} elements, keep {keep:?}: {e:e}");
            // The axisymmetric model's degenerate pairs stay degenerate.
            for k in [0, 3] {
                let split = (fe[0][k + 1] - fe[0][k]).abs() / fe[0][k];
                assert!(
                    split < 1e-9,
                    "{elements} elements: pair {k} split {split:e}"
                );
            }
        }
    }
}

#[test]
fn the_light_shaft_of_the_issue_matches_the_exact_method() {
    // 1e-6 kg/m and 1e-6 kg m (the exact method resolves that mass; the closed form above
    // would be 4e-9 off). Before: 1.7e-5 at 2 elements, 1.9e-3 at 8 (3.7e-3 with keep 40)
    // with the pair split by 1.9e-3, 3.7e-6 at 64; 9e-7 at 100 (the Lanczos path).
    let spins = [0.0, 150.0, 300.0];
    for elements in [2, 8, 64, 100] {
        let text = shaft(elements, 1e-6, 1e-6, 1e9);
        let exact = exact_hz(&text, &spins, 6);
        for keep in [None, Some(40)] {
            let fe = fe_hz(&text, &spins, 6, keep);
            let e = worst(&fe, &exact);
            assert!(e < 1e-10, "{elements} elements, keep {keep:?}: {e:e}");
            let split = (fe[0][1] - fe[0][0]).abs() / fe[0][0];
            assert!(split < 1e-9, "{elements} elements: split {split:e}");
        }
    }
}

/// A 1 m cantilever with a 2 kg body at its tip carrying either a CMG (gimbal about x,
/// spin about y) held by a servo of `servo` N m/rad, or the equivalent rotor with the
/// gimbal inertia added to the body.
fn cmg_or_rotor(servo: Option<f64>) -> String {
    let body_ixx = if servo.is_some() { 1.0 } else { 1.02 };
    let part = match servo {
        Some(k) => format!(
            r#""cmgs": [{{"name": "cmg", "node": "tip", "gimbal_axis": [1.0, 0.0, 0.0],
              "spin_axis": [0.0, 1.0, 0.0], "mass_kg": 5.0, "spin_inertia_kg_m2": 0.1,
              "transverse_inertia_kg_m2": 0.06, "gimbal_inertia_kg_m2": 0.02,
              "gimbal_stiffness_n_m_rad": {k:e}, "gimbal_damping_n_m_s_rad": 0.0,
              "spin_rad_s": 600.0}}]"#
        ),
        None => r#""rotors": [{"name": "cmg", "node": "tip", "axis": [0.0, 1.0, 0.0],
              "mass_kg": 5.0, "spin_inertia_kg_m2": 0.1, "transverse_inertia_kg_m2": 0.06,
              "spin_rad_s": 600.0}]"#
            .to_string(),
    };
    format!(
        r#"{{"nodes": [{{"name": "root", "position_m": [0.0, 0.0, 0.0]}},
                      {{"name": "tip", "position_m": [0.0, 0.0, 1.0]}}],
        "beams": [{{"name": "mast", "from": "root", "to": "tip", "mass_per_length_kg_m": 2.0,
          "ea_n": 1.0e8, "section_y": [1.0, 0.0, 0.0], "ei_y_n_m2": 2.0e4, "ei_z_n_m2": 3.0e4,
          "gj_n_m2": 1.5e4, "polar_inertia_per_length_kg_m": 0.01, "elements": 10}}],
        "rigid_bodies": [{{"name": "body", "node": "tip", "mass_kg": 2.0,
          "inertia_kg_m2": [[{body_ixx}, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
          "offset_m": [0.0, 0.0, 0.0]}}],
        {part},
        "supports": [{{"node": "root", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}}]}}"#
    )
}

#[test]
fn a_cmg_locked_by_a_stiff_servo_differs_from_its_rotor_as_the_exact_method_says() {
    // The servo's finite stiffness moves the frequencies by a physical 1.3e-9 (the exact
    // method, which sees the same models); the same mesh in both FE models, so the FE
    // difference must be that one. Before the energy form the FE difference was 2.0e-8.
    let spins = [0.0, 300.0, 600.0];
    let (cmg, rotor) = (cmg_or_rotor(Some(1e12)), cmg_or_rotor(None));
    let (fc, fr) = (fe_hz(&cmg, &spins, 8, None), fe_hz(&rotor, &spins, 8, None));
    let (ec, er) = (exact_hz(&cmg, &spins, 8), exact_hz(&rotor, &spins, 8));
    for j in 0..spins.len() {
        for k in 0..8 {
            let fe_shift = (fc[j][k] - fr[j][k]) / fr[j][k];
            let exact_shift = (ec[j][k] - er[j][k]) / er[j][k];
            assert!(
                (fe_shift - exact_shift).abs() < 1e-11,
                "spin {} mode {}: FE {fe_shift:e} exact {exact_shift:e}",
                spins[j],
                k + 1
            );
        }
    }
}

/// The tripod example with `supports` (JSON list).
fn tripod_with(supports: &str) -> String {
    let t = gyrobeam_structure::examples::tripod();
    let end = t.rfind('}').unwrap();
    format!("{},\n  \"supports\": {supports}\n}}", &t[..end].trim_end())
}

#[test]
fn partial_supports_leave_the_rigid_motions_the_exact_method_finds() {
    // One pinned foot (three rotations free), a hinge (one), two pinned feet (a hinge
    // line). Before: the pinned tripod had 2 rigid motions instead of 3 and listed the
    // free rotation about the angular momentum as a 3.3e-6 Hz mode 1.
    let cases = [
        (r#"[{"node": "foot_a", "dofs": ["ux", "uy", "uz"]}]"#, 3),
        (
            r#"[{"node": "foot_a", "dofs": ["ux", "uy", "uz", "rx", "ry"]}]"#,
            1,
        ),
        (
            r#"[{"node": "foot_a", "dofs": ["ux", "uy", "uz"]}, {"node": "foot_b", "dofs": ["ux", "uy", "uz"]}]"#,
            1,
        ),
        (r#"[{"node": "foot_a", "dofs": ["uz", "rx", "ry"]}]"#, 3),
    ];
    let spins = [0.0, 100.0];
    for (supports, rigid) in cases {
        let text = tripod_with(supports);
        let m = model(&text);
        let a = StructureAnalysis::new(&m, 5, &FeOptions::default()).unwrap();
        let ex = ExactStructure::new(&m).unwrap();
        let rule = ex.exact().zero_frequency_rule();
        assert_eq!(a.rigid.count(), rigid, "{supports}");
        assert_eq!(rule.rigid_motions, rigid, "{supports}");
        let fe = fe_hz(&text, &spins, 5, None);
        let exact = exact_hz(&text, &spins, 5);
        // 16 elements per leg: the FE frequencies are within 2e-7 of the exact ones
        // (measured 1.5e-8 to 1.5e-7), the nutation root (6.07e-3 Hz pinned) included; a
        // spurious near-zero root would shift the whole list.
        let e = worst(&fe, &exact);
        assert!(e < 1e-6, "{supports}: {e:e}");
    }
}

/// A random chain (or loop) of 3-4 lumps joined by light members: lumps of 1e-2..1e2 kg,
/// members 1e-8..1e-5 of the lightest lump per metre, bending stiffnesses over four
/// decades, a rotor, half the time a CMG with a servo of 1e2..1e12 N m/rad, free,
/// clamped or partially supported (pin, hinge, two pins, a roller fixing uz, rx, ry).
fn arb_lumped() -> impl Strategy<Value = String> {
    (
        3usize..5,
        prop::collection::vec(-1.0f64..1.0, 80),
        0usize..6,
        any::<bool>(),
    )
        .prop_map(|(nn, u, support, with_cmg)| {
            let mut k = 0;
            let mut next = || {
                k += 1;
                u[k - 1]
            };
            let lump: Vec<f64> = (0..nn).map(|_| 10f64.powf(2.0 * next())).collect();
            let lightest = lump.iter().copied().fold(f64::INFINITY, f64::min);
            let nodes: Vec<String> = (0..nn)
                .map(|i| {
                    format!(
                        r#"{{"name": "n{i}", "position_m": [{}, {}, {}]}}"#,
                        2.0 * next(),
                        2.0 * next(),
                        2.0 * next() + 3.0 * i as f64
                    )
                })
                .collect();
            let mut pairs: Vec<(usize, usize)> = (1..nn).map(|i| (i - 1, i)).collect();
            if nn == 4 {
                pairs.push((3, 0));
            }
            let beams: Vec<String> = pairs
                .iter()
                .enumerate()
                .map(|(i, &(a, b))| {
                    let ei = 1e4 * 10f64.powf(2.0 * next());
                    let light = lightest * 10f64.powf(-6.5 + 1.5 * next());
                    format!(
                        r#"{{"name": "b{i}", "from": "n{a}", "to": "n{b}", "mass_per_length_kg_m": {light:e},
                        "ea_n": {:e}, "section_y": [{}, 1.0, {}], "ei_y_n_m2": {:e}, "ei_z_n_m2": {:e},
                        "gj_n_m2": {:e}, "polar_inertia_per_length_kg_m": {light:e}, "elements": 4}}"#,
                        1e3 * ei * (1.25 + 0.75 * next()),
                        next(),
                        next(),
                        ei * (1.25 + 0.75 * next()),
                        ei * (1.25 + 0.75 * next()),
                        ei * (1.25 + 0.75 * next()),
                    )
                })
                .collect();
            let bodies: Vec<String> = (0..nn)
                .map(|i| {
                    let m = lump[i];
                    format!(
                        r#"{{"name": "body{i}", "node": "n{i}", "mass_kg": {m:e},
                        "inertia_kg_m2": [[{:e}, {:e}, 0.0], [{:e}, {:e}, 0.0], [0.0, 0.0, {:e}]],
                        "offset_m": [{}, {}, 0.1]}}"#,
                        0.3 * m,
                        0.01 * m,
                        0.01 * m,
                        0.25 * m,
                        0.35 * m,
                        0.2 * next(),
                        0.2 * next()
                    )
                })
                .collect();
            let rotor = format!(
                r#"{{"name": "r0", "node": "n1", "axis": [{}, {}, {}], "mass_kg": 3.0,
                "spin_inertia_kg_m2": 0.2, "transverse_inertia_kg_m2": 0.1, "spin_rad_s": {}}}"#,
                next() + 1.05,
                next(),
                next(),
                300.0 * next()
            );
            let last = nn - 1;
            let supports = [
                String::new(),
                r#"{"node": "n0", "dofs": ["ux", "uy", "uz", "rx", "ry", "rz"]}"#.to_string(),
                r#"{"node": "n0", "dofs": ["ux", "uy", "uz"]}"#.to_string(),
                r#"{"node": "n0", "dofs": ["ux", "uy", "uz", "rx", "ry"]}"#.to_string(),
                format!(
                    r#"{{"node": "n0", "dofs": ["ux", "uy", "uz"]}}, {{"node": "n{last}", "dofs": ["ux", "uy", "uz"]}}"#
                ),
                r#"{"node": "n0", "dofs": ["uz", "rx", "ry"]}"#.to_string(),
            ][support]
                .clone();
            let cmg = if with_cmg {
                format!(
                    r#", "cmgs": [{{"name": "cmg", "node": "n{}", "gimbal_axis": [0.0, 0.0, 1.0],
                    "spin_axis": [1.0, 0.0, 0.0], "mass_kg": 2.0, "spin_inertia_kg_m2": 0.08,
                    "transverse_inertia_kg_m2": 0.05, "gimbal_inertia_kg_m2": 0.02,
                    "gimbal_stiffness_n_m_rad": {:e}, "gimbal_damping_n_m_s_rad": 0.0,
                    "spin_rad_s": {}}}]"#,
                    if support == 0 { 0 } else { last },
                    10f64.powf(7.0 + 5.0 * next()),
                    400.0 * next()
                )
            } else {
                String::new()
            };
            format!(
                r#"{{"nodes": [{}], "beams": [{}], "rigid_bodies": [{}], "rotors": [{rotor}],
                "supports": [{supports}]{cmg}}}"#,
                nodes.join(","),
                beams.join(","),
                bodies.join(","),
            )
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]
    #[test]
    fn light_members_stiff_servos_and_partial_supports_match_the_exact_method(text in arb_lumped()) {
        // The members carry at most 1e-5 of the lightest lump per metre, so the FE
        // discretisation of their own inertia moves the frequencies by less than that
        // times the 4-element error of a member mode; the first eight frequencies agree
        // with the exact method to 1e-8 (measured: 3e-10 at worst over 40 such models;
        // before the energy form and the geometric supports, errors of 1e-3 to 1 and
        // refusals as mechanisms).
        let spins = [0.0, 200.0];
        let fe = fe_hz(&text, &spins, 8, None);
        let exact = exact_hz(&text, &spins, 8);
        let e = worst(&fe, &exact);
        prop_assert!(e < 1e-8, "{e:e}\n{text}");
    }
}
