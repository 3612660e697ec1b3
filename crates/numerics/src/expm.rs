//! The matrix exponential by scaling and squaring with a diagonal Padé approximant.
//!
//! $e^A = (e^{A/2^s})^{2^s}$ with $s$ chosen so that $\|A/2^s\|_\infty \le 1/2$, and
//! $e^{X} \approx D_q(X)^{-1}N_q(X)$, the $(q, q)$ Padé approximant with $q = 8$,
//! $N_q(X) = \sum_k c_kX^k$, $D_q(X) = \sum_k c_k(-X)^k$,
//! $c_k = \frac{(2q-k)!\,q!}{(2q)!\,k!\,(q-k)!}$, whose truncation error for $\|X\| \le 1/2$
//! is of order $\frac{(q!)^2}{(2q)!(2q+1)!}\|X\|^{2q+1} < 10^{-23}$ (Moler & Van Loan,
//! "Nineteen dubious ways to compute the exponential of a matrix", method 3). Used as the
//! exact propagator of
//! linear time-invariant systems, the independent reference for the integrators.

use nalgebra::DMatrix;

/// $e^A$ of a square matrix.
pub fn expm(a: &DMatrix<f64>) -> DMatrix<f64> {
    const Q: usize = 8;
    let n = a.nrows();
    let norm = (0..n)
        .map(|i| a.row(i).iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let s = if norm > 0.5 {
        (norm / 0.5).log2().ceil() as i32
    } else {
        0
    };
    let x = a / 2f64.powi(s);
    let id = DMatrix::<f64>::identity(n, n);
    let mut c = 1.0;
    let mut num = id.clone();
    let mut den = id.clone();
    let mut power = id.clone();
    for k in 1..=Q {
        c *= (Q + 1 - k) as f64 / (k * (2 * Q + 1 - k)) as f64;
        power = &power * &x;
        num += &power * c;
        if k % 2 == 0 {
            den += &power * c;
        } else {
            den -= &power * c;
        }
    }
    let mut e = den
        .lu()
        .solve(&num)
        .expect("the Pade denominator is nonsingular for |X| <= 1/2");
    for _ in 0..s {
        e = &e * &e;
    }
    e
}
