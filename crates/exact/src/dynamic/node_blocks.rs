//! The node blocks of the sparse factorisation: a group per joint (its freedoms other
//! than the rigid coordinates), per CMG gimbal and per member pole coordinate, their
//! minimum-degree order and the cost estimate.

use super::ExactModel;
use crate::block_ldlh::BlockStructure;
use crate::error::ExactError;
use gyrobeam_structure::limits::{MAX_FACTOR_ENTRIES, MAX_FACTOR_WORK};
use gyrobeam_structure::{minimum_degree, CsrMatrix};

/// The node blocks of the sparse factorisation.
#[derive(Debug, Clone)]
pub(super) struct Blocks {
    pub(super) structure: BlockStructure,
    /// Group of each coordinate other than the rigid ones (in the order of `others`).
    pub(super) group_of_other: Vec<usize>,
    /// The first of the extra-coordinate groups: member `m`'s `k`-th extra coordinate is
    /// group `extra_base + MAX_EXTRA * m + k`.
    pub(super) extra_base: usize,
}

/// Double-precision complex multiply-adds one double-double complex multiply-add is worth
/// ([`ExactModel::evaluation_work`]).
const DD_COST: f64 = 14.0;

/// Extra coordinates a member can have: one per block of its four families (axial,
/// torsion, two bending planes, two blocks each).
const MAX_EXTRA: usize = 8;

impl ExactModel {
    /// The node blocks: a group per joint (its freedoms other than the rigid coordinates)
    /// and per CMG gimbal, ordered by minimum degree on the pattern; refused where the
    /// factor would exceed the factor limits.
    pub(super) fn node_blocks(&self) -> Result<Blocks, ExactError> {
        let nj = self.frame.joints.len();
        let mut owner = vec![0; self.n_free];
        for (slot, d) in self.dof.iter().enumerate() {
            if let Some(i) = d {
                owner[*i] = if slot < 6 * nj {
                    slot / 6
                } else {
                    nj + slot - 6 * nj
                };
            }
        }
        let others = &self.rigid.others;
        let mut id = vec![None; nj + self.frame.cmgs.len()];
        let mut groups = 0;
        let group_of_other: Vec<usize> = others
            .iter()
            .map(|&i| {
                *id[owner[i]].get_or_insert_with(|| {
                    groups += 1;
                    groups - 1
                })
            })
            .collect();
        let no = others.len();
        let mut triplets = Vec::new();
        let mut adjacency = vec![Vec::new(); groups];
        for (jj, &j) in others.iter().enumerate() {
            for &i in self.pattern.column(j).0 {
                if let Some(ii) = self.other_index[i] {
                    triplets.push((ii, jj, 1.0));
                    let (a, b) = (group_of_other[ii], group_of_other[jj]);
                    if a != b {
                        adjacency[a].push(b);
                    }
                }
            }
        }
        // Each member's extra coordinates, a group each, eliminated first: each couples to
        // the member's two end blocks only, already coupled to each other, so they add no
        // fill (and no node block collects a hub's worth of them).
        let joint_group: Vec<Option<usize>> = id[..nj].to_vec();
        let extra_base = groups;
        let mut order: Vec<usize> =
            (extra_base..extra_base + MAX_EXTRA * self.members.len()).collect();
        adjacency.resize(extra_base + order.len(), Vec::new());
        for (mi, m) in self.frame.members.iter().enumerate() {
            for end in [joint_group[m.from], joint_group[m.to]]
                .into_iter()
                .flatten()
            {
                for k in 0..MAX_EXTRA {
                    let g = extra_base + MAX_EXTRA * mi + k;
                    adjacency[g].push(end);
                    adjacency[end].push(g);
                }
            }
        }
        for list in &mut adjacency {
            list.sort_unstable();
            list.dedup();
        }
        let mut placed = vec![false; groups];
        for c in minimum_degree(&CsrMatrix::from_triplets(no, triplets)) {
            let g = group_of_other[c];
            if !placed[g] {
                placed[g] = true;
                order.push(g);
            }
        }
        let blocks = Blocks {
            structure: BlockStructure::new(&adjacency, order),
            group_of_other,
            extra_base,
        };
        let (entries, work) = self.block_cost(&blocks);
        if entries > MAX_FACTOR_ENTRIES as f64 || work > MAX_FACTOR_WORK {
            return Err(ExactError::Unsupported {
                field: "beams".into(),
                reason: format!(
                    "the members couple the nodes so densely that the factor of the dynamic matrix would hold {entries:.3e} entries and take {work:.3e} multiply-adds (limits {MAX_FACTOR_ENTRIES:.0e}, {MAX_FACTOR_WORK:.0e})"
                ),
            });
        }
        Ok(blocks)
    }

    /// Entries and multiply-adds of one node-block factorisation, with one extra coordinate
    /// a member (near its clamped frequencies a member's pole blocks add up to eight).
    fn block_cost(&self, b: &Blocks) -> (f64, f64) {
        let mut size = vec![0; b.structure.groups()];
        for &g in &b.group_of_other {
            size[g] += 1;
        }
        for mi in 0..self.members.len() {
            size[b.extra_base + MAX_EXTRA * mi] = 1;
        }
        b.structure.cost(&size, self.rigid.n_r)
    }

    /// The work of one evaluation's factorisation in the units of the structure crate's
    /// exact-work limit (`MAX_EXACT_WORK`): $n^3$ for the dense factor, $n$ its order with one
    /// pole coordinate a member, and for the node blocks $3 \times 14\times$ their
    /// multiply-adds (a dense factor takes $n^3/3$ of them; a double-double complex
    /// multiply-add is about 112 floating-point operations against a double one's 8).
    pub fn evaluation_work(&self) -> f64 {
        match &self.blocks {
            None => ((self.n_free + self.members.len()) as f64).powi(3),
            Some(b) => 3.0 * DD_COST * self.block_cost(b).1,
        }
    }

    /// The group of each coordinate of the transformed matrix: the other coordinates their
    /// node's (or gimbal's), the rigid ones the border, and each extra coordinate its own.
    pub(super) fn coordinate_groups(
        &self,
        b: &Blocks,
        extra_members: &[usize],
    ) -> Vec<Option<usize>> {
        let nr = self.rigid.n_r;
        let mut group_of: Vec<Option<usize>> = b.group_of_other.iter().map(|&g| Some(g)).collect();
        group_of.extend(std::iter::repeat_n(None, nr));
        let mut last = (usize::MAX, 0);
        for &member in extra_members {
            let k = if last.0 == member { last.1 + 1 } else { 0 };
            last = (member, k);
            group_of.push(Some(b.extra_base + MAX_EXTRA * member + k));
        }
        group_of
    }
}
