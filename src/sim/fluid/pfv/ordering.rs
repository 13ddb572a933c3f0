//! A fill-reducing ordering of the pressure unknowns by geometric nested dissection (George
//! 1973; the pore graph is a 3-D mesh whose pores have positions): split the pores at the
//! median of the longest axis of their bounding box, take as separator the pores of the lower
//! half with a neighbour in the upper half, order the two halves recursively and the separator
//! last. The Cholesky factor then fills like O(n^4/3) instead of AMD's larger fill on 3-D
//! meshes (measured on the 1900-grain packing of `examples/pfv_permeability.rs`). The
//! separator is then made the smallest that cuts the same edges (`smallest_cover`). Meshing
//! time only (it allocates).

use crate::sim::base::vec3::V3;

/// Parts this small are not split further (their own order is kept): below this the
/// separators would be as large as the parts.
pub const LEAF_SIZE: usize = 48;

/// The permutation (new position → unknown) of the `pos.len()` unknowns of the graph
/// `adj_start`/`adj` (CSR, symmetric).
pub fn nested_dissection(pos: &[V3], adj_start: &[usize], adj: &[u32]) -> Vec<usize> {
    let n = pos.len();
    let mut out = Vec::with_capacity(n);
    // Which part each unknown is in, by a number unique to each split (no clearing needed).
    let mut label = vec![0u32; n];
    let mut next = 1u32;
    let mut stack: Vec<Task> = vec![Task::Split((0..n as u32).collect())];
    let mut scratch = CoverScratch::new(n);
    while let Some(task) = stack.pop() {
        let mut ids = match task {
            Task::Emit(ids) => {
                out.extend(ids.iter().map(|&i| i as usize));
                continue;
            }
            Task::Split(ids) => ids,
        };
        if ids.len() <= LEAF_SIZE {
            out.extend(ids.iter().map(|&i| i as usize));
            continue;
        }
        let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
        for &i in &ids {
            for a in 0..3 {
                lo[a] = lo[a].min(pos[i as usize][a]);
                hi[a] = hi[a].max(pos[i as usize][a]);
            }
        }
        // (Cutting along all three axes and keeping the smallest separator gained 1 % of fill
        // for three times the work.)
        let axis = (0..3)
            .max_by(|&a, &b| (hi[a] - lo[a]).total_cmp(&(hi[b] - lo[b])))
            .unwrap_or(0);
        let Split { lower, upper, sep } = split_along(
            &mut ids,
            axis,
            pos,
            adj_start,
            adj,
            &mut label,
            &mut next,
            &mut scratch,
        );
        // Emitted in this order: lower half, upper half, separator.
        stack.push(Task::Emit(sep));
        stack.push(Task::Split(upper));
        stack.push(Task::Split(lower));
    }
    out
}

enum Task {
    Split(Vec<u32>),
    Emit(Vec<u32>),
}

/// One median cut: the two parts and the separator between them.
struct Split {
    lower: Vec<u32>,
    upper: Vec<u32>,
    sep: Vec<u32>,
}

/// The median cut of `ids` along `axis` with its smallest separator (`smallest_cover`);
/// `ids` is reordered, `label` and `next` advanced (each cut labels its halves afresh).
#[allow(clippy::too_many_arguments)]
fn split_along(
    ids: &mut [u32],
    axis: usize,
    pos: &[V3],
    adj_start: &[usize],
    adj: &[u32],
    label: &mut [u32],
    next: &mut u32,
    scratch: &mut CoverScratch,
) -> Split {
    let m = ids.len() / 2;
    ids.select_nth_unstable_by(m, |&a, &b| {
        pos[a as usize][axis].total_cmp(&pos[b as usize][axis])
    });
    let (l_lo, l_hi) = (*next, *next + 1);
    *next += 2;
    ids[..m].iter().for_each(|&i| label[i as usize] = l_lo);
    ids[m..].iter().for_each(|&i| label[i as usize] = l_hi);
    let (boundary, mut lower): (Vec<u32>, Vec<u32>) = ids[..m].iter().partition(|&&i| {
        adj[adj_start[i as usize]..adj_start[i as usize + 1]]
            .iter()
            .any(|&j| label[j as usize] == l_hi)
    });
    let (sep, kept_lower, taken_upper) =
        smallest_cover(&boundary, l_hi, adj_start, adj, label, scratch);
    lower.extend(kept_lower);
    // The upper unknowns the separator took are relabelled out of the upper half.
    taken_upper
        .iter()
        .for_each(|&j| label[j as usize] = SEPARATED);
    let upper = ids[m..]
        .iter()
        .copied()
        .filter(|&j| label[j as usize] != SEPARATED)
        .collect();
    Split { lower, upper, sep }
}

/// The label of an upper-side unknown moved into the separator.
const SEPARATED: u32 = u32::MAX;
const NONE: u32 = u32::MAX;

/// Per-unknown scratch of `smallest_cover`, valid for the split that stamped it.
struct CoverScratch {
    stamp: Vec<u32>,
    local: Vec<u32>,
    split: u32,
}

impl CoverScratch {
    fn new(n: usize) -> Self {
        CoverScratch {
            stamp: vec![0; n],
            local: vec![0; n],
            split: 0,
        }
    }
}

/// The smallest vertex separator between the two halves of a split: a minimum vertex cover
/// of the bipartite graph of the cut's edges, between the lower half's `boundary` (the
/// unknowns with a neighbour labelled `upper_label`) and their upper neighbours — by König's
/// theorem from a maximum matching (augmenting paths): the unmatched lower ends and all
/// reached by alternating paths from them are Z, the cover is (boundary \ Z) ∪ (upper ∩ Z).
/// It is never larger than `boundary`, the one-sided separator. Returns the cover, the
/// boundary unknowns that go back to the lower half, and the upper unknowns the cover takes.
fn smallest_cover(
    boundary: &[u32],
    upper_label: u32,
    adj_start: &[usize],
    adj: &[u32],
    label: &[u32],
    s: &mut CoverScratch,
) -> (Vec<u32>, Vec<u32>, Vec<u32>) {
    s.split += 1;
    let split = s.split;
    // The cut's edges, lower boundary u → upper v, in local numbers.
    let mut uppers: Vec<u32> = Vec::new();
    let mut start = Vec::with_capacity(boundary.len() + 1);
    let mut to: Vec<u32> = Vec::new();
    start.push(0);
    for &i in boundary {
        for &j in &adj[adj_start[i as usize]..adj_start[i as usize + 1]] {
            if label[j as usize] != upper_label {
                continue;
            }
            if s.stamp[j as usize] != split {
                s.stamp[j as usize] = split;
                s.local[j as usize] = uppers.len() as u32;
                uppers.push(j);
            }
            to.push(s.local[j as usize]);
        }
        start.push(to.len());
    }
    let (nl, nr) = (boundary.len(), uppers.len());
    let mut match_l = vec![NONE; nl];
    let mut match_r = vec![NONE; nr];
    // Augmenting paths from each lower end (Kuhn), depth-first with an explicit stack.
    let mut seen = vec![0u32; nr];
    let mut stack: Vec<(u32, usize)> = Vec::new();
    let mut path_r: Vec<u32> = Vec::new();
    for root in 0..nl as u32 {
        let tag = root + 1;
        stack.clear();
        path_r.clear();
        stack.push((root, start[root as usize]));
        let mut found = false;
        while let Some(&mut (u, ref mut k)) = stack.last_mut() {
            if *k == start[u as usize + 1] {
                stack.pop();
                path_r.pop();
                continue;
            }
            let v = to[*k];
            *k += 1;
            if seen[v as usize] == tag {
                continue;
            }
            seen[v as usize] = tag;
            path_r.push(v);
            let w = match_r[v as usize];
            if w == NONE {
                found = true;
                break;
            }
            stack.push((w, start[w as usize]));
        }
        if found {
            // Flip the path: stack holds its lower ends, path_r the upper ones in step.
            for (&(u, _), &v) in stack.iter().zip(&path_r) {
                match_l[u as usize] = v;
                match_r[v as usize] = u;
            }
        }
    }
    // Z: reached from the unmatched lower ends by alternating paths.
    let mut in_zl = vec![false; nl];
    let mut in_zr = vec![false; nr];
    let mut queue: Vec<u32> = (0..nl as u32)
        .filter(|&u| match_l[u as usize] == NONE)
        .collect();
    queue.iter().for_each(|&u| in_zl[u as usize] = true);
    while let Some(u) = queue.pop() {
        for &v in &to[start[u as usize]..start[u as usize + 1]] {
            if in_zr[v as usize] {
                continue;
            }
            in_zr[v as usize] = true;
            let w = match_r[v as usize];
            if w != NONE && !in_zl[w as usize] {
                in_zl[w as usize] = true;
                queue.push(w);
            }
        }
    }
    let mut cover = Vec::new();
    let mut back = Vec::new();
    for (u, &i) in boundary.iter().enumerate() {
        if in_zl[u] {
            back.push(i);
        } else {
            cover.push(i);
        }
    }
    let taken: Vec<u32> = (0..nr).filter(|&v| in_zr[v]).map(|v| uppers[v]).collect();
    cover.extend(&taken);
    (cover, back, taken)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A cut whose one-sided separator is seven lower unknowns (a star of five on one upper
    /// unknown, and a path 5–11–6–12) has a smallest separator of three, the size of the
    /// maximum matching (König), and it cuts every edge of the cut.
    #[test]
    fn the_separator_is_the_smallest_that_cuts_the_edges() {
        let edges = [
            (0, 10),
            (1, 10),
            (2, 10),
            (3, 10),
            (4, 10),
            (5, 11),
            (6, 11),
            (6, 12),
        ];
        let n = 13;
        let mut lists = vec![Vec::new(); n];
        for &(a, b) in &edges {
            lists[a].push(b as u32);
            lists[b].push(a as u32);
        }
        let mut adj_start = vec![0usize];
        let mut adj = Vec::new();
        for l in &lists {
            adj.extend(l);
            adj_start.push(adj.len());
        }
        let mut label = vec![1u32; n];
        (10..13).for_each(|j| label[j] = 2);
        let boundary: Vec<u32> = (0..7).collect();
        let mut scratch = CoverScratch::new(n);
        let (cover, back, taken) =
            smallest_cover(&boundary, 2, &adj_start, &adj, &label, &mut scratch);
        assert_eq!(cover.len(), 3, "{cover:?}");
        for &(a, b) in &edges {
            assert!(
                cover.contains(&(a as u32)) || cover.contains(&(b as u32)),
                "edge {a}–{b} not cut by {cover:?}"
            );
        }
        let mut all: Vec<u32> = back
            .iter()
            .chain(cover.iter().filter(|&&c| c < 10))
            .copied()
            .collect();
        all.sort_unstable();
        assert_eq!(all, boundary);
        assert!(taken.iter().all(|&t| t >= 10 && cover.contains(&t)));
    }

    /// A k × k × k grid graph (6 neighbours): the ordering is a permutation of the vertices,
    /// and the k² vertices ordered last (the top separator) form one plane of the grid.
    #[test]
    fn a_grid_is_dissected_by_planes() {
        let k = 12usize;
        let id = |x: usize, y: usize, z: usize| (z * k + y) * k + x;
        let mut pos = vec![[0.0; 3]; k * k * k];
        let mut adj_start = vec![0usize];
        let mut adj = Vec::new();
        for z in 0..k {
            for y in 0..k {
                for x in 0..k {
                    pos[id(x, y, z)] = [x as f64, y as f64 + 0.01 * x as f64, z as f64];
                    for (dx, dy, dz) in [
                        (-1i64, 0, 0),
                        (1, 0, 0),
                        (0, -1, 0),
                        (0, 1, 0),
                        (0, 0, -1),
                        (0, 0, 1),
                    ] {
                        let (a, b, c) = (x as i64 + dx, y as i64 + dy, z as i64 + dz);
                        if (0..k as i64).contains(&a)
                            && (0..k as i64).contains(&b)
                            && (0..k as i64).contains(&c)
                        {
                            adj.push(id(a as usize, b as usize, c as usize) as u32);
                        }
                    }
                    adj_start.push(adj.len());
                }
            }
        }
        let p = nested_dissection(&pos, &adj_start, &adj);
        let mut seen = vec![false; p.len()];
        p.iter().for_each(|&i| seen[i] = true);
        assert_eq!(p.len(), k * k * k);
        assert!(seen.iter().all(|&s| s), "a permutation");
        // The top separator: one plane of k² vertices (the positions are shifted by less than
        // 0.2 off the grid planes, so the plane is at one grid coordinate ± 0.2).
        let top = &p[p.len() - k * k..];
        let axis = (0..3).find(|&a| {
            top.iter()
                .all(|&i| (pos[i][a] - pos[top[0]][a]).abs() < 0.2)
        });
        assert!(axis.is_some(), "the last k² vertices lie on one plane");
    }
}
