//! The pivot blocks of the node-block factorisation ([`crate::block_ldlh`]): a small
//! Hermitian system solved in double-double by Gauss-Jordan elimination with symmetric
//! Bunch-Parlett pivoting, its pivots giving the block's inertia and $\ln|\det|$.

use crate::dd::{Cdd, Dd};
use crate::ldlh::Inertia;

/// $(1 + \sqrt{17})/8$: Bunch and Kaufman's growth-optimal threshold for a $1\times1$
/// pivot, here in the complete (Bunch-Parlett) search.
const ALPHA: f64 = 0.640_388_203_202_208;

/// A small Hermitian system $PX = Y$ solved by Gauss-Jordan elimination with symmetric
/// Bunch-Parlett pivoting ($1\times1$ or $2\times2$ pivots, the largest diagonal against
/// the largest off-diagonal entry of the active part), in double-double; the pivots give
/// the inertia and $\ln|\det P|$ (Sylvester).
pub(crate) struct Pivoted {
    s: usize,
    width: usize,
    /// Row-major, `s` rows of `s + m` entries.
    a: Vec<Cdd>,
}

impl Pivoted {
    pub(crate) fn new(s: usize, m: usize, p: impl Fn(usize, usize) -> Cdd) -> Self {
        let width = s + m;
        let mut a = vec![Cdd::default(); s * width];
        for i in 0..s {
            for j in 0..s {
                a[i * width + j] = p(i, j);
            }
        }
        Pivoted { s, width, a }
    }

    pub(crate) fn rhs(&mut self, i: usize, c: usize) -> &mut Cdd {
        &mut self.a[i * self.width + self.s + c]
    }

    pub(crate) fn rhs_value(&self, i: usize, c: usize) -> Cdd {
        self.a[i * self.width + self.s + c]
    }

    /// Eliminates; the right-hand sides become $P^{-1}Y$ (rows of exactly zero pivots are
    /// left as they are).
    pub(crate) fn solve(&mut self) -> (Inertia, f64) {
        let (s, w) = (self.s, self.width);
        let mut active = vec![true; s];
        let mut inertia = Inertia::default();
        let mut ln = 0.0;
        let mut left = s;
        while left > 0 {
            let (mut di, mut dmax) = (usize::MAX, -1.0);
            let (mut op, mut oq, mut omax) = (0, 0, 0.0);
            for i in (0..s).filter(|&i| active[i]) {
                let d = self.a[i * w + i].re.hi.abs();
                if d > dmax {
                    (di, dmax) = (i, d);
                }
                for j in (0..i).filter(|&j| active[j]) {
                    let v = self.a[i * w + j].size();
                    if v > omax {
                        (op, oq, omax) = (i, j, v);
                    }
                }
            }
            let exactly_zero = dmax == 0.0 && omax == 0.0;
            if exactly_zero || dmax >= ALPHA * omax {
                let mut d = self.a[di * w + di].re;
                if exactly_zero {
                    // An exactly singular block (an extra coordinate at its member's pole,
                    // a block whose order put it first): counted as a zero eigenvalue and
                    // eliminated on a pivot of a rounding's size of its row, a backward
                    // perturbation of the double entries, which keeps the inertia of a
                    // nonsingular matrix.
                    let row = self.a[di * w..(di + 1) * w]
                        .iter()
                        .map(|v| v.size())
                        .fold(0.0, f64::max);
                    d = Dd::new(f64::EPSILON * if row > 0.0 { row } else { 1.0 });
                    inertia.zero += 1;
                    ln = f64::NEG_INFINITY;
                } else if d.hi < 0.0 {
                    inertia.negative += 1;
                    ln += d.hi.abs().ln() + (d.lo / d.hi).ln_1p();
                } else {
                    inertia.positive += 1;
                    ln += d.hi.abs().ln() + (d.lo / d.hi).ln_1p();
                }
                let inv = d.recip();
                self.pivot_one(di, inv);
                active[di] = false;
                left -= 1;
            } else {
                let (p, q) = (op, oq);
                let app = self.a[p * w + p].re;
                let aqq = self.a[q * w + q].re;
                let apq = self.a[p * w + q];
                let det = app * aqq - apq.norm_sqr();
                // det < 0: one of each sign; det > 0: both of the sign of the trace.
                if det.hi < 0.0 {
                    inertia.negative += 1;
                    inertia.positive += 1;
                } else if (app + aqq).hi < 0.0 {
                    inertia.negative += 2;
                } else {
                    inertia.positive += 2;
                }
                ln += det.hi.abs().ln() + (det.lo / det.hi).ln_1p();
                let inv = det.recip();
                self.pivot_pair(p, q, app, aqq, apq, inv);
                active[p] = false;
                active[q] = false;
                left -= 2;
            }
        }
        (inertia, ln)
    }

    /// A $1\times1$ pivot at row `k` with $1/d$ = `ik`.
    fn pivot_one(&mut self, k: usize, ik: Dd) {
        let (s, w) = (self.s, self.width);
        for j in 0..w {
            self.a[k * w + j] = self.a[k * w + j].scale(ik);
        }
        for i in (0..s).filter(|&i| i != k) {
            let f = self.a[i * w + k];
            if f == Cdd::default() {
                continue;
            }
            for j in 0..w {
                let v = f * self.a[k * w + j];
                self.a[i * w + j] -= v;
            }
        }
    }

    /// A $2\times2$ pivot on rows `p`, `q`: $E = \begin{pmatrix}a_{pp} & a_{pq}\\ \bar a_{pq}
    /// & a_{qq}\end{pmatrix}$, $E^{-1} = \frac{1}{\det E}\begin{pmatrix}a_{qq} & -a_{pq}\\
    /// -\bar a_{pq} & a_{pp}\end{pmatrix}$ (`inv` $= 1/\det E$). Here $a_{pq}$ is the entry
    /// in row `p`, column `q`.
    fn pivot_pair(&mut self, p: usize, q: usize, app: Dd, aqq: Dd, apq: Cdd, inv: Dd) {
        let (s, w) = (self.s, self.width);
        let zero = Dd::default();
        let e = |x: Dd| Cdd { re: x, im: zero };
        // E^{-1} entries.
        let (m_pp, m_pq, m_qp, m_qq) = (
            e(aqq * inv),
            Cdd {
                re: -(apq.re * inv),
                im: -(apq.im * inv),
            },
            Cdd {
                re: -(apq.re * inv),
                im: apq.im * inv,
            },
            e(app * inv),
        );
        // Rows p and q <- E^{-1} [row p; row q].
        for j in 0..w {
            let (rp, rq) = (self.a[p * w + j], self.a[q * w + j]);
            self.a[p * w + j] = m_pp * rp + m_pq * rq;
            self.a[q * w + j] = m_qp * rp + m_qq * rq;
        }
        for i in (0..s).filter(|&i| i != p && i != q) {
            let (fp, fq) = (self.a[i * w + p], self.a[i * w + q]);
            if fp == Cdd::default() && fq == Cdd::default() {
                continue;
            }
            for j in 0..w {
                let v = fp * self.a[p * w + j] + fq * self.a[q * w + j];
                self.a[i * w + j] -= v;
            }
        }
    }
}
