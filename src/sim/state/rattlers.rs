//! The coordination number of the force-bearing network, rattlers excluded.
//!
//! A rattler is a particle that cannot carry load. For frictional spheres the usual rule is
//! fewer than 2 contacts: a grain with one contact cannot be in equilibrium under a nonzero
//! contact force, and removing it can leave a neighbour with one contact, so the removal is
//! repeated until every remaining particle has at least 2 contacts among the remaining ones.
//! Z* = 2 C*/N* over the remaining N* particles and their C* contacts; the rattler fraction is
//! 1 − N*/N. This is the backbone coordination z* of Agnolin & Roux (2007, Phys. Rev. E 76,
//! 061302, sec. II) for frictional packings; Thornton (2000, Géotechnique 50, 43) removes the
//! particles with 0 or 1 contacts in a single pass (his "mechanical coordination number").

/// Fewer contacts than this make a particle a rattler (frictional spheres).
pub const MIN_BACKBONE_CONTACTS: u32 = 2;

/// Coordination of the network without its rattlers.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Backbone {
    /// Z* = 2 C*/N* (0 when every particle is a rattler).
    pub coordination: f64,
    /// Fraction of the N particles that are rattlers.
    pub rattler_fraction: f64,
}

/// The backbone of `n` particles joined by the contacts `pairs` (each listed once).
pub fn backbone(n: usize, pairs: &[(u32, u32)]) -> Backbone {
    if n == 0 {
        return Backbone::default();
    }
    // Adjacency in CSR form.
    let mut degree = vec![0u32; n];
    for &(i, j) in pairs {
        degree[i as usize] += 1;
        degree[j as usize] += 1;
    }
    let mut start = vec![0usize; n + 1];
    for i in 0..n {
        start[i + 1] = start[i] + degree[i] as usize;
    }
    let mut fill = start[..n].to_vec();
    let mut adj = vec![0u32; start[n]];
    for &(i, j) in pairs {
        adj[fill[i as usize]] = j;
        fill[i as usize] += 1;
        adj[fill[j as usize]] = i;
        fill[j as usize] += 1;
    }
    // Peel: remove particles below the threshold until none is left below it.
    let mut removed = vec![false; n];
    let mut queue: Vec<usize> = (0..n)
        .filter(|&i| degree[i] < MIN_BACKBONE_CONTACTS)
        .collect();
    let mut queued = removed.clone();
    for &i in &queue {
        queued[i] = true;
    }
    while let Some(i) = queue.pop() {
        removed[i] = true;
        for &k in &adj[start[i]..start[i + 1]] {
            let k = k as usize;
            if removed[k] {
                continue;
            }
            degree[k] -= 1;
            if degree[k] < MIN_BACKBONE_CONTACTS && !queued[k] {
                queued[k] = true;
                queue.push(k);
            }
        }
    }
    let kept = removed.iter().filter(|&&r| !r).count();
    let contacts = pairs
        .iter()
        .filter(|&&(i, j)| !removed[i as usize] && !removed[j as usize])
        .count();
    Backbone {
        coordination: if kept > 0 {
            2.0 * contacts as f64 / kept as f64
        } else {
            0.0
        },
        rattler_fraction: 1.0 - kept as f64 / n as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_ring_with_a_dangling_chain_and_a_loose_grain_keeps_only_the_ring() {
        // 0-1-2-3-0 is a ring (every member 2 contacts); 4-5-6 hangs off 0 (6 has one contact,
        // then 5, then 4 in turn); 7 touches nothing. Plain Z = 2·7/8 = 1.75; the backbone is
        // the ring: Z* = 2·4/4 = 2, rattlers 4 of 8.
        let pairs = [(0, 1), (1, 2), (2, 3), (0, 3), (0, 4), (4, 5), (5, 6)];
        let b = backbone(8, &pairs);
        assert_eq!(b.coordination, 2.0);
        assert_eq!(b.rattler_fraction, 0.5);
    }

    #[test]
    fn a_tetrahedron_plus_one_single_contact_grain() {
        // Four mutual contacts (K4: 6 contacts, 3 each) and a fifth grain touching one of them:
        // the fifth is a rattler, Z* = 2·6/4 = 3, rattler fraction 1/5.
        let pairs = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3), (3, 4)];
        let b = backbone(5, &pairs);
        assert_eq!(b.coordination, 3.0);
        assert!((b.rattler_fraction - 0.2).abs() < 1e-15);
    }

    #[test]
    fn a_chain_peels_away_entirely() {
        let b = backbone(4, &[(0, 1), (1, 2), (2, 3)]);
        assert_eq!(b.coordination, 0.0);
        assert_eq!(b.rattler_fraction, 1.0);
    }
}
