//! Extrapolated continuation against the cold search.

use gyrobeam_exact::{extrapolate_roots, ExactModel, NaturalFrequency};
use gyrobeam_structure::{examples, StructureModel};

#[test]
fn extrapolated_continuation_gives_the_cold_search_result() {
    let model = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let frame = gyrobeam_exact::Frame::from_structure(&model).unwrap();
    let mut ex = ExactModel::new(&frame).unwrap();
    let speeds: Vec<f64> = (0..40).map(|i| 75.0 * i as f64).collect();
    let mut out: Vec<Vec<NaturalFrequency>> = Vec::new();
    let (mut near_evals, mut cold_evals) = (0, 0);
    for (j, &w) in speeds.iter().enumerate() {
        for i in 0..ex.frame().rotors.len() {
            ex.set_spin(i, w).unwrap();
        }
        ex.set_cmg_spin(0, w).unwrap();
        let start = j.saturating_sub(3);
        let history: Vec<(f64, &[NaturalFrequency])> =
            (start..j).map(|i| (speeds[i], out[i].as_slice())).collect();
        let (cold, cs) = ex.natural_frequencies_with_stats(20).unwrap();
        let roots = match extrapolate_roots(&history, w, 20) {
            Some(g) => {
                let (r, s) = ex.natural_frequencies_near(20, &g).unwrap();
                near_evals += s.evaluations;
                cold_evals += cs.evaluations;
                r
            }
            None => cold.clone(),
        };
        for (a, b) in roots.iter().zip(&cold) {
            assert_eq!(a.index, b.index);
            assert_eq!(a.counts, b.counts, "{w} rad/s: {a:?} vs {b:?}");
            let err = if b.omega_rad_s == 0.0 {
                a.omega_rad_s
            } else {
                ((a.omega_rad_s - b.omega_rad_s) / b.omega_rad_s).abs()
            };
            // Two cold searches from different brackets differ by up to 5e-12 here (300 rad/s,
            // root 2, dense factorisation both times): the accuracy floor of a polished root
            // set by the axial/bending stiffness ratio (spectrum module docs).
            assert!(err < 2e-11, "{w} rad/s: {a:?} vs {b:?}");
        }
        assert_eq!(roots.len(), 20);
        out.push(roots);
    }
    // Continuation is meant to save work: fewer evaluations than the cold searches.
    assert!(near_evals < cold_evals, "{near_evals} vs {cold_evals}");
}

#[test]
fn a_chunked_sweep_gives_the_sequential_result() {
    let model = StructureModel::from_json_str(examples::l_frame()).unwrap();
    let frame = gyrobeam_exact::Frame::from_structure(&model).unwrap();
    let ex = ExactModel::new(&frame).unwrap();
    let speeds: Vec<f64> = (0..12).map(|i| 250.0 * i as f64).collect();
    let (one, _) = ex.campbell_sweep(&speeds, 10, speeds.len()).unwrap();
    let (four, _) = ex.campbell_sweep(&speeds, 10, 3).unwrap();
    assert_eq!(one.len(), speeds.len());
    for (j, (a, b)) in one.iter().zip(&four).enumerate() {
        let mut m = ex.clone();
        m.set_all_spins(speeds[j]).unwrap();
        let cold = m.natural_frequencies(10).unwrap();
        for ((x, y), c) in a.iter().zip(b).zip(&cold) {
            assert_eq!((x.index, x.counts), (c.index, c.counts));
            assert_eq!((y.index, y.counts), (c.index, c.counts));
            for r in [x, y] {
                let err = if c.omega_rad_s == 0.0 {
                    r.omega_rad_s
                } else {
                    ((r.omega_rad_s - c.omega_rad_s) / c.omega_rad_s).abs()
                };
                // Polishing floor of the l-frame (see the continuation test above).
                assert!(err < 2e-11, "{} rad/s: {r:?} vs {c:?}", speeds[j]);
            }
        }
    }
}
