//! Peaks located, not sampled (`gyrobeam_response::peaks`): the Kronrod rule, Brent's
//! maximum, a single-mode wheel whose peak and band integral have closed forms, and the
//! l-frame example's jitter summary, which must not depend on the user's speed grid.

use gyrobeam_response::peaks::{integrate, locate_peaks, maximise, Resonance};
use gyrobeam_response::*;
use gyrobeam_structure::StructureModel;
use nalgebra::DMatrix;
use num_complex::Complex64;

use super::names;

fn linspace(a: f64, b: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|k| a + (b - a) * k as f64 / (n - 1) as f64)
        .collect()
}

#[test]
fn kronrod_rule_integrates_its_polynomials_exactly() {
    // The 7-point Gauss rule is exact to degree 13, so |K15 - G7| vanishes and one panel is
    // accepted: int_0^1 x^13 = 1/14. The Kronrod rule is exact to degree 22: int_0^2 x^22
    // = 2^23/23 (the Gauss estimate is not, so it may refine; the value must be exact).
    let r = integrate(
        |xs| vec![xs.iter().map(|x| x.powi(13)).collect()],
        1,
        0.0,
        1.0,
        &[],
    );
    assert_eq!(r.panels, 1);
    assert!((r.value[0] - 1.0 / 14.0).abs() < 2e-16, "{:e}", r.value[0]);
    let r = integrate(
        |xs| vec![xs.iter().map(|x| x.powi(22)).collect()],
        1,
        0.0,
        2.0,
        &[],
    );
    let exact = 2f64.powi(23) / 23.0;
    assert!(
        (r.value[0] - exact).abs() < 1e-14 * exact,
        "{:e}",
        r.value[0]
    );
}

#[test]
fn a_resonance_between_grid_points_is_found_from_its_pole() {
    // f = 1/((x - c)^2 + g^2): maximum 1/g^2 at c. The grid 1, 2, ..., 10 has its largest
    // sample at 3, 0.3 away (300 half-widths): f(3)/f(c) = 1.1e-5.
    let (c, g) = (3.3, 1e-3);
    let f = |x: f64| 1.0 / ((x - c).powi(2) + g * g);
    let grid: Vec<(f64, f64)> = (1..=10).map(|k| (k as f64, f(k as f64))).collect();
    let pole = [Resonance {
        centre: c * (1.0 + 3e-4),
        half_width: g,
    }];
    let peaks = locate_peaks(f, (1.0, 10.0), &pole, &grid);
    assert_eq!(peaks.len(), 1, "{peaks:?}");
    assert!((peaks[0].value * g * g - 1.0).abs() < 1e-9, "{peaks:?}");
    assert!((peaks[0].x - c).abs() < 1e-9 * c, "{peaks:?}");
    // Brent alone on a bracket of a smooth maximum: cos has its maximum 1 at 2 pi.
    let p = maximise(|x: f64| x.cos(), 5.0, 7.0, 5.5, 1e-10);
    assert!((p.x - std::f64::consts::TAU).abs() < 1e-8, "{p:?}");
    assert!((p.value - 1.0).abs() < 1e-15, "{p:?}");
}

/// Mass `m` on a spring `k` along x at node `a`, modal damping `zeta`, and a massless wheel
/// `w` at `a` spinning about z: its rotating radial load has unit x component, so a static
/// imbalance U gives the amplitude $U\Omega^2/|k - m\Omega^2 + ic\Omega|$, $c = 2\zeta m\omega_n$.
fn single_mode(m: f64, k: f64, zeta: f64) -> ModalModel {
    let mut sys = LinearGyroscopicSystem::new(
        DMatrix::from_element(1, 1, m),
        DMatrix::from_element(1, 1, k),
        DMatrix::zeros(1, 0),
        vec![],
        vec![DofLabel {
            node: "a".into(),
            kind: "ux".into(),
        }],
        vec![RotorPort {
            name: "w".into(),
            node: "a".into(),
            axis: [0.0, 0.0, 1.0],
            spin_inertia_kg_m2: 0.0,
            spin_rad_s: 0.0,
            gyroscopic_per_unit_speed: DMatrix::zeros(1, 1).into(),
        }],
    )
    .unwrap();
    sys.damping = Damping::modal(zeta);
    ModalModel::new(&sys, None).unwrap()
}

/// $\int_a^b \Omega^4/D\,d\Omega$, $D = (\omega_n^2 - \Omega^2)^2 + (2\zeta\omega_n\Omega)^2$.
/// $D = (\Omega^2 - s)(\Omega^2 - \bar s)$ with $s = \omega_n^2e^{2i\theta}$, $\sin\theta = \zeta$
/// ($s + \bar s = 2\omega_n^2(1 - 2\zeta^2)$, $s\bar s = \omega_n^4$); $\Omega^4/D = 1 +
/// [(s + \bar s)\Omega^2 - s\bar s]/D = 1 + 2\,\mathrm{Re}[A/(\Omega^2 - s)]$ with $A = s^2/(s -
/// \bar s)$; and with $r = \omega_n e^{i\theta}$, $\int d\Omega/(\Omega^2 - r^2) = [\ln(\Omega - r) -
/// \ln(\Omega + r)]/2r$, principal logarithms continuous on the real line ($\mathrm{Im}(\Omega
/// \mp r)$ keeps its sign).
fn single_mode_integral(wn: f64, zeta: f64, a: f64, b: f64) -> f64 {
    let theta = zeta.asin();
    let r = Complex64::from_polar(wn, theta);
    let s = r * r;
    let amp = s * s / (s - s.conj());
    let big_f = |x: f64| ((x - r).ln() - (x + r).ln()) / (2.0 * r);
    (b - a) + 2.0 * (amp * (big_f(b) - big_f(a))).re
}

#[test]
fn single_mode_jitter_peak_and_band_integral_have_closed_forms() {
    // Rotating imbalance on one mode: A = (U/m) r^2 / sqrt((1 - r^2)^2 + (2 zeta r)^2),
    // r = Omega/wn, is largest at r^2 = 1/(1 - 2 zeta^2) with A = (U/m)/(2 zeta sqrt(1 -
    // zeta^2)); the RMS of one harmonic is A/sqrt(2); the RMS over the band is
    // sqrt((U/m)^2 I / (2 (b - a))), I from `single_mode_integral`.
    let (m, k, zeta, u): (f64, f64, f64, f64) = (2.0, 800.0, 0.005, 1e-4);
    let wn = (k / m).sqrt();
    let modal = single_mode(m, k, zeta);
    let dist = WheelDisturbance::imbalance(u, 0.0);
    let (a, b) = (1.0, 100.0);
    let worst = u / m / (2.0 * zeta * (1.0 - zeta * zeta).sqrt()) / 2f64.sqrt();
    let speed = wn / (1.0 - 2.0 * zeta * zeta).sqrt();
    let mean = (u / m).powi(2) * single_mode_integral(wn, zeta, a, b) / (2.0 * (b - a));
    let out = names(&["a.ux"]);
    let mut seen = Vec::new();
    // 12 speeds: 19 and 28 rad/s on either side of the resonance at 20 rad/s, whose half
    // width is 0.1 rad/s; then the 101, 1001 and 20001.
    for n in [12, 101, 1001, 20001] {
        let sweep = jitter_sweep(&modal, 0, &dist, &out, &linspace(a, b, n)).unwrap();
        let s = &sweep.summary(None)[0];
        assert!(
            (s.worst_rms - worst).abs() < 1e-9 * worst,
            "{n}: {:e} vs {worst:e}",
            s.worst_rms
        );
        assert!(
            (s.worst_speed_rad_s - speed).abs() < 1e-9 * speed,
            "{n}: {} vs {speed}",
            s.worst_speed_rad_s
        );
        let got = s.rms_over_speeds;
        assert!(
            (got - mean.sqrt()).abs() < 1e-6 * mean.sqrt(),
            "{n}: {got:e} vs {:e}",
            mean.sqrt()
        );
        // The grid's own numbers stay: its largest sample is below the true peak.
        assert!(s.grid_worst_rms < s.worst_rms, "{n}");
        seen.push((s.worst_rms, s.worst_speed_rad_s, got));
        // The peaks list the RMS's maximum and the harmonic's (the same curve here).
        let rms_peaks: Vec<_> = sweep.peaks[0]
            .iter()
            .filter(|p| p.order.is_none())
            .collect();
        assert_eq!(rms_peaks.len(), 1, "{:?}", sweep.peaks);
    }
    // Grid independence: the located values are those of the poles, whatever the grid.
    for w in seen.windows(2) {
        assert!((w[0].0 - w[1].0).abs() <= 1e-9 * w[0].0, "{seen:?}");
        assert!((w[0].1 - w[1].1).abs() <= 1e-9 * w[0].1, "{seen:?}");
        assert!((w[0].2 - w[1].2).abs() <= 1e-6 * w[0].2, "{seen:?}");
    }
}

#[test]
fn an_undamped_resonance_in_the_band_is_an_unbounded_worst() {
    let modal = single_mode(2.0, 800.0, 0.0);
    let dist = WheelDisturbance::imbalance(1e-4, 0.0);
    let sweep = jitter_sweep(
        &modal,
        0,
        &dist,
        &names(&["a.ux"]),
        &linspace(1.0, 100.0, 12),
    )
    .unwrap();
    let s = &sweep.summary(None)[0];
    assert!(
        s.worst_rms.is_infinite() && s.rms_over_speeds.is_infinite(),
        "{s:?}"
    );
    assert!((s.worst_speed_rad_s - 20.0).abs() < 1e-9 * 20.0, "{s:?}");
    // Below the resonance the band is bounded.
    let sweep = jitter_sweep(
        &modal,
        0,
        &dist,
        &names(&["a.ux"]),
        &linspace(1.0, 19.0, 12),
    )
    .unwrap();
    let s = &sweep.summary(None)[0];
    assert!(
        s.worst_rms.is_finite() && s.rms_over_speeds.is_finite(),
        "{s:?}"
    );
}

#[test]
fn single_mode_frf_peak_has_its_closed_form() {
    // |H| = 1/|k - m w^2 + i c w| of a unit force is largest at w^2 = wn^2 (1 - 2 zeta^2),
    // where it is 1/(2 k zeta sqrt(1 - zeta^2)).
    let (m, k, zeta): (f64, f64, f64) = (2.0, 800.0, 0.005);
    let modal = single_mode(m, k, zeta);
    let wn = (k / m).sqrt();
    let (i, o) = (names(&["a.fx"]), names(&["a.ux"]));
    let f: Vec<f64> = (0..7).map(|e| 0.1 * 10f64.powf(0.5 * e as f64)).collect();
    let grid = frequency_response(&modal, &[0.0], &i, &o, &f, FrfMethod::Modal).unwrap();
    let peaks = frf_peaks(&modal, &[0.0], &i, &o, (0.1, 100.0), true, Some(&grid)).unwrap();
    assert_eq!(peaks.len(), 1, "{peaks:?}");
    let fz = wn * (1.0 - 2.0 * zeta * zeta).sqrt() / std::f64::consts::TAU;
    let top = 1.0 / (2.0 * k * zeta * (1.0 - zeta * zeta).sqrt());
    assert!((peaks[0].magnitude - top).abs() < 1e-9 * top, "{peaks:?}");
    assert!((peaks[0].frequency_hz - fz).abs() < 1e-9 * fz, "{peaks:?}");
    // The located value is the FRF's at that frequency.
    let at = frequency_response(
        &modal,
        &[0.0],
        &i,
        &o,
        &[peaks[0].frequency_hz],
        FrfMethod::Modal,
    )
    .unwrap();
    assert!((at.values[0][0][0].norm() - peaks[0].magnitude).abs() < 1e-12 * top);
}

/// The example: the l-frame, wheel_tip swept over 1..100 rad/s at 0.5 % modal
/// damping with the imbalances 1e-5 kg m and 1e-6 kg m^2, outputs tip.ry and tip.rz.
fn l_frame_case() -> (ModalModel, usize) {
    let model = StructureModel::from_json_str(gyrobeam_structure::examples::l_frame()).unwrap();
    let mut modal = structure_modal_model(&model, 60).unwrap();
    let mut sys = modal.system.clone();
    sys.damping = Damping::modal(0.005);
    modal = modal.with_system(&sys).unwrap();
    let rotor = modal.system.rotor_index("rotor", "wheel_tip").unwrap();
    (modal, rotor)
}

#[test]
fn l_frame_jitter_summary_does_not_depend_on_the_grid() {
    let (modal, rotor) = l_frame_case();
    let dist = WheelDisturbance::imbalance(1e-5, 1e-6);
    let out = names(&["tip.ry", "tip.rz"]);
    let mut seen: Vec<Vec<JitterSummary>> = Vec::new();
    for n in [101, 1001, 20001] {
        let sweep = jitter_sweep(&modal, rotor, &dist, &out, &linspace(1.0, 100.0, n)).unwrap();
        let summary = sweep.summary(None);
        for (o, s) in summary.iter().enumerate() {
            // Every sample lies under the located maximum.
            let top = sweep.rms[o].iter().cloned().fold(0.0, f64::max);
            assert!(top <= s.worst_rms * (1.0 + 1e-12), "{n}: {s:?}");
        }
        seen.push(summary);
    }
    for o in 0..2 {
        for w in seen.windows(2) {
            let (p, q) = (&w[0][o], &w[1][o]);
            assert!(
                (p.worst_rms - q.worst_rms).abs() <= 1e-9 * p.worst_rms,
                "{p:?} {q:?}"
            );
            assert!(
                (p.worst_speed_rad_s - q.worst_speed_rad_s).abs() <= 1e-9 * p.worst_speed_rad_s,
                "{p:?} {q:?}"
            );
            assert!(
                (p.rms_over_speeds - q.rms_over_speeds).abs() <= 1e-6 * p.rms_over_speeds,
                "{p:?} {q:?}"
            );
        }
    }
    // Second method for the integral: composite 8-point Gauss-Legendre on 9900 equal panels
    // of 0.01 rad/s, a twentieth of the narrowest resonance's half-power band here (0.005
    // x 2 x 4.4 rad/s, the lowest order-1 critical speed), so its error is far below 1e-6.
    let model = JitterModel::new(&modal, rotor, &dist, &out, (1.0, 100.0)).unwrap();
    let (x8, w8) = gyrobeam_numerics::gauss_legendre(8);
    let panels = 9900;
    let h = 99.0 / panels as f64;
    let mut nodes = Vec::with_capacity(8 * panels);
    for p in 0..panels {
        let c = 1.0 + h * (p as f64 + 0.5);
        nodes.extend(x8.iter().map(|x| c + 0.5 * h * x));
    }
    let rms = model.evaluate(&nodes).1;
    for o in 0..2 {
        let ms: f64 = rms[o]
            .iter()
            .enumerate()
            .map(|(k, v)| 0.5 * h * w8[k % 8] * v * v)
            .sum::<f64>()
            / 99.0;
        let got = seen[2][o].rms_over_speeds;
        assert!(
            (got - ms.sqrt()).abs() < 1e-6 * ms.sqrt(),
            "{o}: {got:e} vs {:e}",
            ms.sqrt()
        );
    }
}
