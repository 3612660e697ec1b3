//! Connectivity of a graph given by its edges (a structure's beams, a frame's members).

/// The first vertex (in index order) not connected to vertex 0 by `edges`, or `None` when
/// the graph on `0..n` is connected (also for `n <= 1`). Union-find with path halving;
/// an edge naming a vertex `>= n` is ignored (callers check names first).
pub fn first_unconnected(
    n: usize,
    edges: impl IntoIterator<Item = (usize, usize)>,
) -> Option<usize> {
    fn find(p: &mut [usize], mut i: usize) -> usize {
        while p[i] != i {
            p[i] = p[p[i]];
            i = p[i];
        }
        i
    }
    if n == 0 {
        return None;
    }
    let mut parent: Vec<usize> = (0..n).collect();
    for (a, b) in edges {
        if a < n && b < n {
            let (x, y) = (find(&mut parent, a), find(&mut parent, b));
            parent[x] = y;
        }
    }
    let root = find(&mut parent, 0);
    (1..n).find(|&i| find(&mut parent, i) != root)
}
