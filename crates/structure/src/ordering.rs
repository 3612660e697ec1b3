//! A fill-reducing ordering for the sparse $LDL^T$ factor ([`crate::SparseLdlt`]):
//! minimum degree on the graph of the matrix, with indistinguishable coordinates merged.
//!
//! The band factor this replaced orders a hub with many members as badly as any ordering
//! can: a node coupled to every spoke of a star makes the band as wide as the matrix, and
//! the factor costs $n^3$ (a 1,000-spoke star took minutes). Minimum degree eliminates the
//! spokes first, from their tips, and the hub last, so the factor of a star has no fill at
//! all, and of a tree of members almost none.
//!
//! # The algorithm
//!
//! Coordinates whose closed neighbourhoods are equal (the six freedoms of one node, as a
//! rule) form one *supervariable* of that weight; the elimination graph is kept explicitly
//! on the supervariables: eliminating $v$ joins its neighbours into a clique. The next
//! supervariable eliminated is the one of least external degree (the summed weight of its
//! neighbours), ties broken by the lowest coordinate index, so the ordering is
//! deterministic. This is the elimination of Tinney and Walker's scheme 2 without the
//! approximations of AMD (Amestoy, Davis and Duff 1996): exact degrees, computed at the
//! cost of the fill, which a frame's graph keeps small.

use std::cmp::Reverse;
use std::collections::{BinaryHeap, HashMap};

use crate::sparse::CsrMatrix;

/// Entries merged into the elimination graph after which the ordering stops (the rest in
/// index order): about a second of work; a frame's graph needs a small fraction of it (a
/// 5,000-spoke star about $10^6$).
const ORDERING_WORK: usize = 400_000_000;

/// The elimination order of the coordinates of the symmetric pattern of `a` (its values are
/// not read): `order[k]` is the coordinate eliminated `k`-th.
pub fn minimum_degree(a: &CsrMatrix) -> Vec<usize> {
    let n = a.dim();
    // Closed neighbourhoods, sorted (the pattern is symmetrised: both triangles are stored,
    // but a caller's triplets need not be symmetric in pattern).
    let mut closed: Vec<Vec<usize>> = (0..n).map(|i| vec![i]).collect();
    for (r, c, _) in a.triplets() {
        if r != c {
            closed[r].push(c);
            closed[c].push(r);
        }
    }
    for list in &mut closed {
        list.sort_unstable();
        list.dedup();
    }
    // Supervariables: coordinates with equal closed neighbourhoods.
    let mut group_of = vec![0usize; n];
    let mut members: Vec<Vec<usize>> = Vec::new();
    let mut seen: HashMap<&[usize], usize> = HashMap::new();
    for (i, list) in closed.iter().enumerate() {
        let g = *seen.entry(list.as_slice()).or_insert_with(|| {
            members.push(Vec::new());
            members.len() - 1
        });
        group_of[i] = g;
        members[g].push(i);
    }
    let groups = members.len();
    let weight: Vec<usize> = members.iter().map(Vec::len).collect();
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); groups];
    for (g, m) in members.iter().enumerate() {
        let mut list: Vec<usize> = closed[m[0]].iter().map(|&c| group_of[c]).collect();
        list.sort_unstable();
        list.dedup();
        list.retain(|&h| h != g);
        adj[g] = list;
    }
    drop(seen);
    let degree = |adj: &[Vec<usize>], g: usize| adj[g].iter().map(|&h| weight[h]).sum::<usize>();
    let first = |g: usize| members[g][0];
    let mut heap: BinaryHeap<Reverse<(usize, usize, usize)>> = (0..groups)
        .map(|g| Reverse((degree(&adj, g), first(g), g)))
        .collect();
    let mut current: Vec<usize> = (0..groups).map(|g| degree(&adj, g)).collect();
    let mut done = vec![false; groups];
    let mut order = Vec::with_capacity(n);
    let mut work = 0usize;
    while let Some(Reverse((d, _, v))) = heap.pop() {
        if done[v] || d != current[v] {
            continue;
        }
        if work > ORDERING_WORK {
            // A graph this dense fills its factor whatever the order: the rest in index
            // order (the assembly's own), for the factor-size check to refuse.
            for g in (0..groups).filter(|&g| !done[g]) {
                order.extend_from_slice(&members[g]);
            }
            break;
        }
        done[v] = true;
        order.extend_from_slice(&members[v]);
        let nbrs = std::mem::take(&mut adj[v]);
        for &u in &nbrs {
            // adj[u] <- (adj[u] | nbrs) \ {u, v}, a merge of two sorted lists.
            let old = std::mem::take(&mut adj[u]);
            let mut merged = Vec::with_capacity(old.len() + nbrs.len());
            let (mut i, mut j) = (0, 0);
            while i < old.len() || j < nbrs.len() {
                let x = match (old.get(i), nbrs.get(j)) {
                    (Some(&a), Some(&b)) if a < b => {
                        i += 1;
                        a
                    }
                    (Some(&a), Some(&b)) if a > b => {
                        j += 1;
                        b
                    }
                    (Some(&a), Some(_)) => {
                        i += 1;
                        j += 1;
                        a
                    }
                    (Some(&a), None) => {
                        i += 1;
                        a
                    }
                    (None, Some(&b)) => {
                        j += 1;
                        b
                    }
                    (None, None) => unreachable!("the loop condition"),
                };
                if x != u && x != v {
                    merged.push(x);
                }
            }
            work += merged.len();
            adj[u] = merged;
            let d = degree(&adj, u);
            current[u] = d;
            heap.push(Reverse((d, first(u), u)));
        }
    }
    order
}
