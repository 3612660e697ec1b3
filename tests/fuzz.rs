//! Property and fuzz tests of the input domain: random models with every field anywhere in
//! $[10^{-300}, 10^{300}]$ and random spins either give finite ascending frequencies with a
//! bounded search or a clean error; the model-file and spin-spec parsers never panic on any
//! text. Fixed case counts and a fixed seed, so CI runs the same cases every time.

use gyrobeam::campbell::{SearchStats, Spectrum, SpinSpec};
use gyrobeam::pde::{Beam, Model, Rotor};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngSeed};

fn config(cases: u32) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(0x6779_726f_6265_616d),
        failure_persistence: None,
        ..Config::default()
    }
}

/// A positive value log-uniform in $[10^{-300}, 10^{300}]$.
fn wide() -> impl Strategy<Value = f64> {
    (-300.0f64..300.0).prop_map(|e| 10f64.powf(e))
}

/// As [`wide`], or exactly zero (the rotor's fields may vanish).
fn wide_or_zero() -> impl Strategy<Value = f64> {
    prop_oneof![4 => wide(), 1 => Just(0.0)]
}

/// A spin of either sign, log-uniform in $[10^{-320}, 10^{308}]$ (subnormals included), or 0.
fn spin() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => (-320.0f64..308.0, any::<bool>())
            .prop_map(|(e, neg)| if neg { -10f64.powf(e) } else { 10f64.powf(e) }),
        1 => Just(0.0),
        1 => Just(f64::MAX),
    ]
}

fn model() -> impl Strategy<Value = Model> {
    (
        [wide(), wide(), wide(), wide(), wide(), wide()],
        [wide_or_zero(), wide_or_zero(), wide_or_zero()],
    )
        .prop_map(|([l, m, ei, eo, gj, ip], [mr, is, it])| {
            Model::new(
                Beam {
                    length_m: l,
                    mass_per_length_kg_m: m,
                    ei_in_plane_n_m2: ei,
                    ei_out_of_plane_n_m2: eo,
                    gj_n_m2: gj,
                    polar_inertia_per_length_kg_m: ip,
                },
                Rotor {
                    mass_kg: mr,
                    spin_inertia_kg_m2: is,
                    transverse_inertia_kg_m2: it,
                },
            )
            .expect("positive finite fields are valid")
        })
}

/// The first `n` frequencies with the search statistics, or the clean error.
fn search(
    m: &Model,
    spin: f64,
    n: usize,
) -> Result<(Vec<f64>, SearchStats), gyrobeam::campbell::CampbellError> {
    let s = Spectrum::new(m, spin)?;
    let mut stats = SearchStats::default();
    let f = s.first_with_stats(n, &mut stats)?;
    Ok((f.iter().map(|f| f.omega_rad_s).collect(), stats))
}

proptest! {
    #![proptest_config(config(300))]

    /// The promise of the closed form: finite, non-negative, ascending frequencies found with
    /// a bounded number of evaluations (no hang), or an error; never a panic.
    #[test]
    fn any_model_any_spin_finite_ascending_or_refused(m in model(), w in spin(), n in 1usize..6) {
        // (About 40% of these models are inside the domain and computed; measured.)
        if let Ok((f, stats)) = search(&m, w, n) {
            prop_assert_eq!(f.len(), n);
            prop_assert!(f.iter().all(|x| x.is_finite() && *x >= 0.0), "{:?}", f);
            prop_assert!(f.windows(2).all(|p| p[0] <= p[1]), "{:?}", f);
            // Per root: ~11 geometric bisection levels across 600 decades, ~52 arithmetic
            // ones to rounding width and at most 200 polishing steps; once: at most ~2000
            // bracket doublings and ~200 floor steps across the searched range. A runaway
            // loop would blow far past this.
            prop_assert!(stats.evaluations <= 300 * n + 2500, "{} evaluations", stats.evaluations);
        }
    }
}

/// `m` with lengths scaled by `s` and masses by `c`, the other fields by the powers that leave
/// every term of the characteristic equation in the same ratio (dimensional analysis: $x$,
/// $y$, $M_R/mL$, $I_T/mL^3$, $I_PL/I_T$ and $(I_S\Omega)^2/(m I_P L^4\omega^2)$ unchanged at
/// the same $\omega$), so the natural frequencies are the same.
fn similar(m: &Model, s: f64, c: f64) -> Model {
    let (b, r) = (m.beam(), m.rotor());
    Model::new(
        Beam {
            length_m: b.length_m * s,
            mass_per_length_kg_m: b.mass_per_length_kg_m * c,
            ei_in_plane_n_m2: b.ei_in_plane_n_m2 * c * s.powi(4),
            ei_out_of_plane_n_m2: b.ei_out_of_plane_n_m2 * c * s.powi(4),
            gj_n_m2: b.gj_n_m2 * c * s.powi(4),
            polar_inertia_per_length_kg_m: b.polar_inertia_per_length_kg_m * c * s * s,
        },
        Rotor {
            mass_kg: r.mass_kg * c * s,
            spin_inertia_kg_m2: r.spin_inertia_kg_m2 * c * s.powi(3),
            transverse_inertia_kg_m2: r.transverse_inertia_kg_m2 * c * s.powi(3),
        },
    )
    .unwrap()
}

proptest! {
    #![proptest_config(config(40))]

    /// Reference: the thesis model itself (ordinary magnitudes); the similar model puts
    /// fields up to 1e300 apart. Same frequencies to the root tolerance.
    #[test]
    fn similar_models_at_extreme_magnitudes_have_the_same_frequencies(
        ls in -60.0f64..60.0, fc in -1.0f64..1.0, spin in prop_oneof![Just(0.0), 1.0f64..3000.0],
    ) {
        let m = Model::thesis();
        // Every field within 1e+-290: |log c| + 4 |log s| <= 285.
        let lc = fc * (285.0 - 4.0 * ls.abs());
        let (s, c) = (10f64.powf(ls), 10f64.powf(lc));
        let reference = search(&m, spin, 6).unwrap().0;
        let scaled = search(&similar(&m, s, c), spin, 6).unwrap().0;
        for (a, b) in reference.iter().zip(&scaled) {
            prop_assert!((a - b).abs() <= 1e-12 * a.abs(), "{a} vs {b} (s {s:e}, c {c:e})");
        }
    }
}

/// Tokens a hostile model file might contain in place of a number.
const LITERALS: &[&str] = &[
    "1e309",
    "-1e309",
    "NaN",
    "Infinity",
    "-Infinity",
    "nan",
    "inf",
    "1e-400",
    "-0",
    "0",
    "\"10\"",
    "null",
    "true",
    "[]",
    "{}",
    "1e",
    "--1",
    "0x10",
    "1_000",
    "99999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999e9",
    "[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[",
];

fn thesis_json() -> String {
    serde_json::to_string(&Model::thesis()).unwrap()
}

proptest! {
    #![proptest_config(config(2000))]

    /// Any text: an error or a valid model, never a panic.
    #[test]
    fn model_parser_survives_arbitrary_text(text in "\\PC{0,200}") {
        if let Ok(m) = Model::from_json_str(&text) {
            prop_assert!(Model::new(*m.beam(), *m.rotor()).is_ok());
        }
    }

    /// The thesis' file with bytes cut, repeated or replaced, or a number swapped for a
    /// hostile literal: an error naming a field or a position, or a valid model.
    #[test]
    fn model_parser_survives_mutated_files(
        cut in 0usize..400, len in 0usize..40, lit in 0usize..LITERALS.len(),
        mode in 0u8..3, field in 0usize..9,
    ) {
        let base = thesis_json();
        let text = match mode {
            0 => {
                let a = cut.min(base.len());
                let b = (a + len).min(base.len());
                format!("{}{}", &base[..a], &base[b..])
            }
            1 => {
                let a = cut.min(base.len());
                format!("{}{}{}", &base[..a], LITERALS[lit], &base[a..])
            }
            _ => {
                // Replace the field-th number.
                let mut out = String::new();
                let mut k = 0;
                let mut rest = base.as_str();
                while let Some(i) = rest.find(':') {
                    out.push_str(&rest[..=i]);
                    rest = &rest[i + 1..];
                    if rest.starts_with(|c: char| c.is_ascii_digit()) {
                        let end = rest.find([',', '}']).unwrap_or(rest.len());
                        out.push_str(if k == field { LITERALS[lit] } else { &rest[..end] });
                        rest = &rest[end..];
                        k += 1;
                    }
                }
                out.push_str(rest);
                out
            }
        };
        match Model::from_json_str(&text) {
            Ok(m) => prop_assert!(Model::new(*m.beam(), *m.rotor()).is_ok()),
            Err(e) => prop_assert!(!e.to_string().is_empty()),
        }
    }

    /// Any spin specification: finite values, at most the documented count, or an error.
    #[test]
    fn spin_spec_parser_survives_arbitrary_text(text in "[-+0-9.:eEinfaIN ]{0,40}") {
        if let Ok(s) = SpinSpec::parse(&text) {
            prop_assert!(!s.values().is_empty());
            prop_assert!(s.values().len() <= gyrobeam::campbell::sweep::MAX_SPIN_COUNT);
            prop_assert!(s.values().iter().all(|v| v.is_finite()), "{text:?}: {:?}", s.values());
        }
    }
}

/// Hostile structure, imported-matrix, profile and response inputs (issue 21): fixed-seed
/// random mutations of the l-frame example run through the library entry points. Each
/// case is either refused with a one-line error or answered with finite numbers; a panic
/// fails the test with the case's input. The counts are printed (`--nocapture`).
mod structure_inputs;
