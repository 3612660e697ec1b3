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

#[cfg(test)]
mod tests {
    use super::first_unconnected;

    #[test]
    fn finds_the_first_piece_apart() {
        assert_eq!(first_unconnected(0, []), None);
        assert_eq!(first_unconnected(1, []), None);
        assert_eq!(first_unconnected(2, []), Some(1));
        // A chain 0-1-2 in any edge order and direction.
        assert_eq!(first_unconnected(3, [(2, 1), (0, 1)]), None);
        // 0-1 and 2-3: vertex 2 is the first apart.
        assert_eq!(first_unconnected(4, [(0, 1), (3, 2)]), Some(2));
        // A long reversed chain (path halving keeps this linear).
        let n = 100_000;
        assert_eq!(first_unconnected(n, (1..n).rev().map(|i| (i, i - 1))), None);
        assert_eq!(
            first_unconnected(n + 1, (1..n).map(|i| (i, i - 1))),
            Some(n)
        );
    }
}
