//! Sparse Hermitian $LDL^H$ by blocks of coordinates (a node's freedoms, a gimbal angle),
//! with Bunch-Kaufman pivoting inside each block, for dynamic matrices too large for the
//! dense factorisation ([`crate::ldlh`]).
//!
//! # The factorisation
//!
//! The coordinates are split into *groups* and a trailing *border* (the rigid coordinates,
//! coupled to everything). Groups are eliminated in a minimum-degree order
//! ([`gyrobeam_structure::minimum_degree`]) and the border last: with $A_{kk}$ the current
//! block of group $k$ and $B$ its current rows below,
//! $$A = \begin{pmatrix} A_{kk} & B^H \\ B & C \end{pmatrix}
//!     = \begin{pmatrix} I & 0 \\ BA_{kk}^{-1} & I \end{pmatrix}
//!       \begin{pmatrix} A_{kk} & 0 \\ 0 & C - BA_{kk}^{-1}B^H \end{pmatrix}
//!       \begin{pmatrix} I & A_{kk}^{-1}B^H \\ 0 & I \end{pmatrix},$$
//! so by Sylvester's law the inertia of $A$ is the sum of the inertias of the pivot blocks
//! (each from its own Bunch-Kaufman $LDL^H$) and of the last Schur complement, and
//! $\ln|\det A|$ the sum of theirs.
//!
//! # Accuracy
//!
//! Pivoting stays inside a block (Bunch-Parlett, with Bunch-Kaufman's $\alpha$): this is
//! substructuring in the Wittrick-Williams sense (each block's inertia counted, its Schur
//! complement passed on). A block close to singular (a spoke's tip at the spoke's
//! clamped-free frequency, a gimbal at its own frequency) is eliminated with growth
//! $\sim 1/\delta$, $\delta$ its smallest eigenvalue relative to its scale, and when several
//! such blocks feed one later block (the hub of a star of identical spokes) the part of
//! that block's complement that decides the count is the small difference of terms
//! $\sim 1/\delta$. In double precision the count of a star of 12 identical spokes was
//! wrong at $\delta = 10^{-9}$ and its $\ln|\det|$ off by $10^{-3}$ at $10^{-6}$ (measured
//! against the dense factorisation, right at $10^{-12}$). The blocks, their Schur updates
//! and the pivot solves are therefore carried in double-double arithmetic (`dd.rs`,
//! about 106 bits) from the double entries of the matrix: the growth $1/\delta$ then costs
//! digits of a 32-digit result, and the count agrees with the dense factorisation's at
//! every $\delta \ge 10^{-14}$ tested (`tests/structure_stars.rs`). The solve, used only
//! for inverse iteration, runs in double on the rounded factors.

use num_complex::Complex64 as C64;

use crate::dd::{Cdd, Dd};
use crate::ldlh::Inertia;
use crate::pivoted::Pivoted;

/// Marks a coordinate of the border.
const BORDER: usize = usize::MAX;

/// The elimination structure of the groups (computed once per model): the order and each
/// group's filled set of later groups.
#[derive(Debug, Clone)]
pub(crate) struct BlockStructure {
    /// Groups in elimination order.
    order: Vec<usize>,
    /// Position of each group in `order`.
    pos: Vec<usize>,
    /// The later groups each group's column couples to after fill, in elimination order.
    upper: Vec<Vec<usize>>,
}

impl BlockStructure {
    /// The structure of groups coupled as `adjacency` (symmetric, without self loops),
    /// eliminated in `order` (every group once).
    pub(crate) fn new(adjacency: &[Vec<usize>], order: Vec<usize>) -> Self {
        let n = adjacency.len();
        let mut pos = vec![0; n];
        for (p, &g) in order.iter().enumerate() {
            pos[g] = p;
        }
        let mut upper: Vec<Vec<usize>> = vec![Vec::new(); n];
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); n];
        for &k in &order {
            let mut set: Vec<usize> = adjacency[k]
                .iter()
                .copied()
                .filter(|&h| pos[h] > pos[k])
                .collect();
            for &c in &children[k] {
                set.extend(upper[c].iter().copied().filter(|&h| h != k));
            }
            set.sort_unstable_by_key(|&h| pos[h]);
            set.dedup();
            if let Some(&parent) = set.first() {
                children[parent].push(k);
            }
            upper[k] = set;
        }
        BlockStructure { order, pos, upper }
    }

    /// Number of groups.
    pub(crate) fn groups(&self) -> usize {
        self.order.len()
    }

    /// Stored entries and multiply-adds of one factorisation with groups of `size`
    /// coordinates and a border of `border`.
    pub(crate) fn cost(&self, size: &[usize], border: usize) -> (f64, f64) {
        let (mut entries, mut work) = (0.0, (border as f64).powi(3) / 3.0);
        for &k in &self.order {
            let s = size[k] as f64;
            let r = (self.upper[k].iter().map(|&h| size[h]).sum::<usize>() + border) as f64;
            entries += s * (s + r);
            work += s * s * s / 3.0 + s * s * r + s * r * r;
        }
        entries += (border * border) as f64;
        (entries, work)
    }
}

/// A matrix laid out in the blocks of a [`BlockStructure`], filled entry by entry and then
/// factorised.
#[derive(Debug, Clone)]
pub(crate) struct BlockMatrix<'s> {
    structure: &'s BlockStructure,
    n: usize,
    /// Group of each coordinate ([`BORDER`] for the border).
    group_of: Vec<usize>,
    /// Index of each coordinate within its group (or the border).
    local: Vec<usize>,
    /// Coordinates of each group, ascending.
    cols: Vec<Vec<usize>>,
    /// Coordinates of the border, ascending.
    border: Vec<usize>,
    /// Each group's column block, (own + later rows) x own columns, column-major; the
    /// diagonal block in full.
    blocks: Vec<Vec<Cdd>>,
    /// Offset of each later group's rows below a group's own (the border's rows last).
    offsets: Vec<Vec<usize>>,
    /// The border block, full, column-major.
    border_block: Vec<Cdd>,
}

impl<'s> BlockMatrix<'s> {
    /// The zero matrix of order `group_of.len()`, coordinate `i` in group `group_of[i]`
    /// (`None`: the border).
    pub(crate) fn zeros(structure: &'s BlockStructure, group_of: &[Option<usize>]) -> Self {
        let n = group_of.len();
        let g = structure.groups();
        let mut cols: Vec<Vec<usize>> = vec![Vec::new(); g];
        let mut border = Vec::new();
        let mut local = vec![0; n];
        let mut groups = vec![BORDER; n];
        for (i, gi) in group_of.iter().enumerate() {
            match gi {
                Some(k) => {
                    local[i] = cols[*k].len();
                    cols[*k].push(i);
                    groups[i] = *k;
                }
                None => {
                    local[i] = border.len();
                    border.push(i);
                }
            }
        }
        let nb = border.len();
        let mut offsets = Vec::with_capacity(g);
        let mut blocks = Vec::with_capacity(g);
        for k in 0..g {
            let mut off = Vec::with_capacity(structure.upper[k].len() + 1);
            let mut acc = 0;
            for &h in &structure.upper[k] {
                off.push(acc);
                acc += cols[h].len();
            }
            off.push(acc);
            let s = cols[k].len();
            blocks.push(vec![Cdd::default(); (s + acc + nb) * s]);
            offsets.push(off);
        }
        BlockMatrix {
            structure,
            n,
            group_of: groups,
            local,
            cols,
            border,
            blocks,
            offsets,
            border_block: vec![Cdd::default(); nb * nb],
        }
    }

    fn position(&self, g: usize) -> usize {
        if g == BORDER {
            usize::MAX
        } else {
            self.structure.pos[g]
        }
    }

    /// Row offset of group `h` (or the border) below the own rows of group `k`.
    fn offset(&self, k: usize, h: usize) -> usize {
        let up = &self.structure.upper[k];
        let i = if h == BORDER {
            up.len()
        } else {
            let p = self.structure.pos[h];
            up.binary_search_by_key(&p, |&u| self.structure.pos[u])
                .expect("a group coupled to an earlier one is in its filled set")
        };
        self.cols[k].len() + self.offsets[k][i]
    }

    /// Sets entry $(i, j)$ to `v` and $(j, i)$ to its conjugate (the diagonal to its real
    /// part), as [`crate::HermitianMatrix::set`].
    pub(crate) fn set(&mut self, i: usize, j: usize, v: C64) {
        let (gi, gj) = (self.group_of[i], self.group_of[j]);
        let (li, lj) = (self.local[i], self.local[j]);
        let v = Cdd::new(v);
        if gi == gj {
            let (data, ld) = if gi == BORDER {
                (&mut self.border_block, self.border.len())
            } else {
                let ld = self.blocks[gi].len() / self.cols[gi].len();
                (&mut self.blocks[gi], ld)
            };
            if li == lj {
                data[li + li * ld] = Cdd {
                    re: v.re,
                    im: Dd::default(),
                };
            } else {
                data[li + lj * ld] = v;
                data[lj + li * ld] = v.conj();
            }
        } else if self.position(gj) < self.position(gi) {
            let row = self.offset(gj, gi) + li;
            let ld = self.blocks[gj].len() / self.cols[gj].len();
            self.blocks[gj][row + lj * ld] = v;
        } else {
            let row = self.offset(gi, gj) + lj;
            let ld = self.blocks[gi].len() / self.cols[gi].len();
            self.blocks[gi][row + li * ld] = v.conj();
        }
    }

    /// Factorises the matrix (consumed). Never fails: exactly singular pivots are recorded
    /// as zero eigenvalues (and skipped).
    pub(crate) fn factor(mut self) -> BlockLdl {
        let mut inertia = Inertia::default();
        let mut ln_abs_det = 0.0;
        let mut factors = Vec::with_capacity(self.structure.groups());
        let nb = self.border.len();
        for &k in &self.structure.order {
            let s = self.cols[k].len();
            if s == 0 {
                continue;
            }
            let blk = std::mem::take(&mut self.blocks[k]);
            let ld = blk.len() / s;
            let r = ld - s;
            // Solve P [W | P^{-1}] = [B^H | I].
            let mut sys = Pivoted::new(s, r + s, |i, j| blk[i + j * ld]);
            for row in 0..r {
                for c in 0..s {
                    *sys.rhs(c, row) = blk[s + row + c * ld].conj();
                }
            }
            for c in 0..s {
                *sys.rhs(c, r + c) = Cdd::new(C64::new(1.0, 0.0));
            }
            let (pi, ln) = sys.solve();
            add_inertia(&mut inertia, pi);
            ln_abs_det += ln;
            self.update(k, &blk, ld, &sys, r, nb);
            let below: Vec<C64> = (0..s)
                .flat_map(|c| blk[s + c * ld..(c + 1) * ld].iter().map(|v| v.to_c64()))
                .collect();
            let inverse: Vec<C64> = (0..s)
                .flat_map(|j| (0..s).map(move |i| (i, j)))
                .map(|(i, j)| sys.rhs_value(i, r + j).to_c64())
                .collect();
            let mut rows = Vec::with_capacity(r);
            for &h in &self.structure.upper[k] {
                rows.extend_from_slice(&self.cols[h]);
            }
            rows.extend_from_slice(&self.border);
            factors.push(GroupFactor {
                cols: std::mem::take(&mut self.cols[k]),
                rows,
                inverse,
                below,
            });
        }
        let mut border_inverse = Vec::new();
        if nb > 0 {
            let bb = &self.border_block;
            let mut sys = Pivoted::new(nb, nb, |i, j| bb[i + j * nb]);
            for c in 0..nb {
                *sys.rhs(c, c) = Cdd::new(C64::new(1.0, 0.0));
            }
            let (bi, ln) = sys.solve();
            add_inertia(&mut inertia, bi);
            ln_abs_det += ln;
            border_inverse = (0..nb)
                .flat_map(|j| (0..nb).map(move |i| (i, j)))
                .map(|(i, j)| sys.rhs_value(i, j).to_c64())
                .collect();
        }
        BlockLdl {
            n: self.n,
            factors,
            border: self.border,
            border_inverse,
            inertia,
            ln_abs_det,
        }
    }

    /// The Schur update of group `k`'s elimination: $S_{ab} \mathrel{-}= B_a W_b$ for every
    /// pair of its later groups (and the border) $a$ at or after $b$, $B$ the rows below
    /// of `blk` (leading dimension `ld`) and $W = P^{-1}B^H$ the first `r` right-hand sides
    /// of `sys`.
    fn update(&mut self, k: usize, blk: &[Cdd], ld: usize, sys: &Pivoted, r: usize, nb: usize) {
        let s = ld - r;
        let mut parts: Vec<(usize, usize, usize)> = Vec::new();
        for (idx, &h) in self.structure.upper[k].iter().enumerate() {
            parts.push((h, self.offsets[k][idx], self.cols[h].len()));
        }
        parts.push((BORDER, *self.offsets[k].last().expect("one offset"), nb));
        let mut wcol = vec![Cdd::default(); s];
        for (ib, &(b, ob, sb)) in parts.iter().enumerate() {
            if sb == 0 {
                continue;
            }
            for &(a, oa, sa) in &parts[ib..] {
                if sa == 0 {
                    continue;
                }
                let (target, tld, row0) = if b == BORDER {
                    (&mut self.border_block, nb, 0)
                } else {
                    let row0 = if a == b { 0 } else { self.offset(b, a) };
                    let tld = self.blocks[b].len() / self.cols[b].len();
                    (&mut self.blocks[b], tld, row0)
                };
                for jb in 0..sb {
                    for (c, wc) in wcol.iter_mut().enumerate() {
                        *wc = sys.rhs_value(c, ob + jb);
                    }
                    for ia in 0..sa {
                        let mut acc = Cdd::default();
                        for c in 0..s {
                            acc += blk[s + oa + ia + c * ld] * wcol[c];
                        }
                        target[row0 + ia + jb * tld] -= acc;
                    }
                }
            }
        }
    }
}

fn add_inertia(total: &mut Inertia, part: Inertia) {
    total.negative += part.negative;
    total.zero += part.zero;
    total.positive += part.positive;
}

#[derive(Debug, Clone)]
struct GroupFactor {
    cols: Vec<usize>,
    rows: Vec<usize>,
    /// $P^{-1}$ rounded, column-major.
    inverse: Vec<C64>,
    /// The rows below at elimination, rounded, rows x cols, column-major.
    below: Vec<C64>,
}

/// The factorisation of a node-block matrix: the inertia and $\ln|\det|$ from the
/// double-double elimination, and its pivot inverses and rows rounded to double for solves.
#[derive(Debug, Clone)]
pub struct BlockLdl {
    n: usize,
    factors: Vec<GroupFactor>,
    border: Vec<usize>,
    border_inverse: Vec<C64>,
    inertia: Inertia,
    ln_abs_det: f64,
}

fn mul_square(m: &[C64], x: &[C64]) -> Vec<C64> {
    let s = x.len();
    let mut y = vec![C64::new(0.0, 0.0); s];
    for (j, xj) in x.iter().enumerate() {
        for i in 0..s {
            y[i] += m[i + j * s] * xj;
        }
    }
    y
}

impl BlockLdl {
    /// Order of the factorised matrix.
    pub fn order(&self) -> usize {
        self.n
    }

    /// The inertia of the factorised matrix.
    pub fn inertia(&self) -> Inertia {
        self.inertia
    }

    /// $\ln|\det A|$ ($-\infty$ if a pivot is exactly zero).
    pub fn ln_abs_det(&self) -> f64 {
        self.ln_abs_det
    }

    /// Solves $Ax = b$ in place (in double, on the rounded factors: for inverse iteration).
    pub fn solve(&self, x: &mut [C64]) {
        let mut kept: Vec<Vec<C64>> = Vec::with_capacity(self.factors.len());
        for f in &self.factors {
            let s = f.cols.len();
            let r = f.rows.len();
            let z0: Vec<C64> = f.cols.iter().map(|&c| x[c]).collect();
            let z = mul_square(&f.inverse, &z0);
            for (row, &coord) in f.rows.iter().enumerate() {
                let mut acc = C64::new(0.0, 0.0);
                for c in 0..s {
                    acc += f.below[row + c * r] * z[c];
                }
                x[coord] -= acc;
            }
            kept.push(z);
        }
        if !self.border.is_empty() {
            let z0: Vec<C64> = self.border.iter().map(|&c| x[c]).collect();
            let z = mul_square(&self.border_inverse, &z0);
            for (&c, v) in self.border.iter().zip(z) {
                x[c] = v;
            }
        }
        for (f, z) in self.factors.iter().zip(kept).rev() {
            let s = f.cols.len();
            let r = f.rows.len();
            let mut t = vec![C64::new(0.0, 0.0); s];
            for (c, tc) in t.iter_mut().enumerate() {
                for (row, &coord) in f.rows.iter().enumerate() {
                    *tc += f.below[row + c * r].conj() * x[coord];
                }
            }
            let t = mul_square(&f.inverse, &t);
            for c in 0..s {
                x[f.cols[c]] = z[c] - t[c];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ldlh::{HermitianLdl, HermitianMatrix};

    fn lcg(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((*seed >> 11) as f64) / ((1u64 << 53) as f64) - 0.5
    }

    /// Group of each coordinate, lower-triangle entries and the group adjacency.
    type Chain = (
        Vec<Option<usize>>,
        Vec<(usize, usize, C64)>,
        Vec<Vec<usize>>,
    );

    /// A chain of groups (each coupled to the next) with a border coupled to all, random
    /// indefinite Hermitian entries on that pattern.
    fn chain(groups: usize, size: usize, nb: usize, seed: &mut u64) -> Chain {
        let n = groups * size + nb;
        // Border coordinates interleaved in the middle, as the dynamic matrix has them.
        let mut group_of = Vec::with_capacity(n);
        for g in 0..groups {
            if g == groups / 2 {
                group_of.extend(std::iter::repeat_n(None, nb));
            }
            group_of.extend(std::iter::repeat_n(Some(g), size));
        }
        let mut adjacency = vec![Vec::new(); groups];
        for g in 0..groups.saturating_sub(1) {
            adjacency[g].push(g + 1);
            adjacency[g + 1].push(g);
        }
        let mut entries = Vec::new();
        for j in 0..n {
            for i in j..n {
                let coupled = match (group_of[i], group_of[j]) {
                    (Some(a), Some(b)) => a.abs_diff(b) <= 1,
                    _ => true,
                };
                if coupled {
                    let re = lcg(seed);
                    let im = if i == j { 0.0 } else { lcg(seed) };
                    entries.push((i, j, C64::new(re, im)));
                }
            }
        }
        (group_of, entries, adjacency)
    }

    /// Against the dense Bunch-Kaufman factorisation of the same matrix: the inertia, the
    /// determinant and a solve, in the structure's reverse order (fill) and a natural one.
    #[test]
    fn block_factor_agrees_with_the_dense_one() {
        let mut seed = 7;
        for (groups, size, nb) in [(1, 3, 0), (5, 6, 0), (8, 6, 6), (9, 2, 3), (4, 1, 1)] {
            let (group_of, entries, adjacency) = chain(groups, size, nb, &mut seed);
            let n = group_of.len();
            for order in [(0..groups).collect::<Vec<_>>(), (0..groups).rev().collect()] {
                let structure = BlockStructure::new(&adjacency, order);
                let mut a = BlockMatrix::zeros(&structure, &group_of);
                let mut d = HermitianMatrix::zeros(n);
                for &(i, j, v) in &entries {
                    a.set(i, j, v);
                    d.set(i, j, v);
                }
                let dense = HermitianLdl::factor(d.clone());
                let block = a.factor();
                assert_eq!(block.inertia(), dense.inertia());
                assert!(
                    (block.ln_abs_det() - dense.ln_abs_det()).abs()
                        < 1e-9 * (1.0 + dense.ln_abs_det().abs()),
                    "{} vs {}",
                    block.ln_abs_det(),
                    dense.ln_abs_det()
                );
                let x: Vec<C64> = (0..n)
                    .map(|i| C64::new(1.0 + i as f64, 0.5 - i as f64))
                    .collect();
                let mut b = d.mul_vec(&x);
                block.solve(&mut b);
                let err = b
                    .iter()
                    .zip(&x)
                    .map(|(u, v)| (u - v).norm())
                    .fold(0.0, f64::max);
                let scale = x.iter().map(|v| v.norm()).fold(0.0, f64::max);
                assert!(err < 1e-8 * scale, "solve error {err}");
            }
        }
    }
}
