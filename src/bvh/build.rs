//! Building a [`Bvh`](super::Bvh) into caller buffers: binned SAH, no allocation, no recursion.
//!
//! # Method
//!
//! Top-down, on the primitives' box centres, with the surface area heuristic (J. D. MacDonald and
//! K. S. Booth, "Heuristics for Ray Tracing Using Space Subdivision", *The Visual Computer* 6,
//! 1990) evaluated at the borders of 12 bins along the widest centroid axis (I. Wald, "On fast
//! Construction of SAH-based Bounding Volume Hierarchies", *IEEE Symposium on Interactive Ray
//! Tracing*, 2007). Below [`SAH_DEPTH`] levels, and for centroids that all coincide, a range is
//! split into halves as it stands, so that no input, however degenerate, goes deeper than
//! [`MAX_DEPTH`]. The heuristic's sums
//! are in `f64` (exactness is not needed to choose a split; the boxes stored are exact).
//!
//! Nodes go into the buffer in the order they are made, both children of a node next to each
//! other, so children always follow their parent; bounds are then filled bottom-up.

use super::{MAX_DEPTH, Node};
use crate::aabb::Aabb;
use crate::scalar::Scalar;

/// Levels split by the heuristic; below them, every range is halved, so
/// `SAH_DEPTH + 32` levels hold any `u32` count of triangles.
pub const SAH_DEPTH: usize = MAX_DEPTH - 32;

/// Triangles a leaf may hold before it is split.
pub const LEAF_SIZE: usize = 4;

const BINS: usize = 12;

/// A primitive's box in `f64`, for the heuristic.
fn bounds_f64<S: Scalar>(bounds: &impl Fn(u32) -> Aabb<S>, index: u32) -> ([f64; 3], [f64; 3]) {
    let b = bounds(index);
    let lo = [b.min.x, b.min.y, b.min.z].map(|x| x.to_f64());
    let hi = [b.max.x, b.max.y, b.max.z].map(|x| x.to_f64());
    (lo, hi)
}

fn centroid<S: Scalar>(bounds: &impl Fn(u32) -> Aabb<S>, index: u32, axis: usize) -> f64 {
    let (lo, hi) = bounds_f64(bounds, index);
    // `min`: in range where the compiler can see it.
    let axis = axis.min(2);
    0.5 * lo[axis] + 0.5 * hi[axis]
}

/// Half the surface area of the box `lo..hi` (zero for an empty one).
fn half_area(lo: [f64; 3], hi: [f64; 3]) -> f64 {
    let [x, y, z] = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]].map(|d| d.max(0.0));
    x * y + y * z + z * x
}

#[derive(Clone, Copy)]
struct Bin {
    count: usize,
    lo: [f64; 3],
    hi: [f64; 3],
}

impl Bin {
    const EMPTY: Bin = Bin {
        count: 0,
        lo: [f64::INFINITY; 3],
        hi: [f64::NEG_INFINITY; 3],
    };

    fn add(&mut self, (lo, hi): ([f64; 3], [f64; 3]), count: usize) {
        self.count += count;
        for i in 0..3 {
            self.lo[i] = self.lo[i].min(lo[i]);
            self.hi[i] = self.hi[i].max(hi[i]);
        }
    }
}

/// Where to split `order`'s primitives: the number that go left, or `None` for a leaf.
/// `order` is partitioned (or ordered) accordingly.
fn split<S: Scalar>(
    bounds: &impl Fn(u32) -> Aabb<S>,
    order: &mut [u32],
    depth: usize,
) -> Option<usize> {
    let count = order.len();
    if count <= LEAF_SIZE || depth >= MAX_DEPTH {
        return None;
    }
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for &t in order.iter() {
        for (axis, (lo, hi)) in lo.iter_mut().zip(hi.iter_mut()).enumerate() {
            let c = centroid(bounds, t, axis);
            *lo = lo.min(c);
            *hi = hi.max(c);
        }
    }
    let [ex, ey, ez] = [hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]];
    // The widest axis, its extent and its lowest centroid, without an index the compiler
    // would have to check.
    let (axis, width, low) = if ex >= ey && ex >= ez {
        (0, ex, lo[0])
    } else if ey >= ez {
        (1, ey, lo[1])
    } else {
        (2, ez, lo[2])
    };
    // Equal centroids, or deep enough that only halving bounds the depth: the two halves
    // of the range as it stands (such ranges are small or degenerate; a sort would bring
    // bounds checks the no-panic proof cannot see through).
    if !(width > 0.0) || depth >= SAH_DEPTH {
        return Some(count / 2);
    }
    let bin_of = |t: u32| {
        let k = (centroid(bounds, t, axis) - low) / width * BINS as f64;
        (k as usize).min(BINS - 1)
    };
    let mut bins = [Bin::EMPTY; BINS];
    for &t in order.iter() {
        bins[bin_of(t)].add(bounds_f64(bounds, t), 1);
    }
    // The cost of each border: the area-weighted counts on either side.
    let mut right = [Bin::EMPTY; BINS];
    let mut acc = Bin::EMPTY;
    for k in (1..BINS).rev() {
        acc.add((bins[k].lo, bins[k].hi), bins[k].count);
        right[k] = acc;
    }
    let mut left = Bin::EMPTY;
    let mut best: Option<(f64, usize)> = None;
    for k in 1..BINS {
        left.add((bins[k - 1].lo, bins[k - 1].hi), bins[k - 1].count);
        let r = right[k];
        if left.count == 0 || r.count == 0 {
            continue;
        }
        let cost = half_area(left.lo, left.hi) * left.count as f64
            + half_area(r.lo, r.hi) * r.count as f64;
        if best.is_none_or(|(c, _)| cost < c) {
            best = Some((cost, k));
        }
    }
    let Some((_, border)) = best else {
        return Some(count / 2);
    };
    // Partition in place: bins below the border first.
    let mut first_right = 0;
    for i in 0..count {
        if order.get(i).is_some_and(|&t| bin_of(t) < border) && first_right < count {
            order.swap(i, first_right);
            first_right += 1;
        }
    }
    Some(first_right)
}

/// Builds the hierarchy of the `n` primitives that `order` lists (their indices, each with
/// its box `bounds(index)`) into `nodes` (at least
/// [`Bvh::nodes_needed`](super::Bvh::nodes_needed)`(n)`), reordering `order`; the number of
/// nodes used. Every access is checked, so no input panics: a buffer too short leaves
/// ranges unsplit (the caller checks the lengths first).
pub(super) fn build<S: Scalar>(
    n: usize,
    bounds: impl Fn(u32) -> Aabb<S>,
    nodes: &mut [Node<S>],
    order: &mut [u32],
) -> usize {
    let n = n.min(order.len());
    let Some(root) = nodes.first_mut().filter(|_| n > 0) else {
        return 0;
    };
    *root = Node::leaf(0, n as u32);
    let mut used = 1;
    // Depth first, by an explicit stack: at most one pending sibling per level, and the two
    // children just made.
    let mut stack = [(0usize, 0usize); MAX_DEPTH + 2];
    let mut top: usize = 1;
    while let Some(&(index, depth)) = top.checked_sub(1).and_then(|t| stack.get(t)) {
        top -= 1;
        let Some(&node) = nodes.get(index) else {
            continue;
        };
        let (first, count) = (node.first as usize, node.count as usize);
        let Some(range) = order.get_mut(first..first + count) else {
            continue;
        };
        let room = used + 2 <= nodes.len() && top + 2 <= stack.len();
        let Some(left) = split(&bounds, range, depth).filter(|_| room) else {
            continue;
        };
        let children = [
            Node::leaf(first as u32, left as u32),
            Node::leaf((first + left) as u32, (count - left) as u32),
        ];
        if let [a, b, ..] = nodes.get_mut(used..).unwrap_or(&mut []) {
            [*a, *b] = children;
        }
        if let Some(parent) = nodes.get_mut(index) {
            *parent = Node::inner(used as u32);
        }
        if let [a, b, ..] = stack.get_mut(top..).unwrap_or(&mut []) {
            (*a, *b) = ((used + 1, depth + 1), (used, depth + 1));
        }
        top += 2;
        used += 2;
    }
    // Children follow their parents: bottom-up in reverse order.
    for index in (0..used).rev() {
        let Some(&node) = nodes.get(index) else {
            continue;
        };
        let bounds = if node.count > 0 {
            let range = node.first as usize..(node.first + node.count) as usize;
            let primitives = order.get(range).unwrap_or(&[]);
            primitives
                .iter()
                .fold(Aabb::empty(), |b, &p| b.union(bounds(p)))
        } else {
            let child = node.first as usize;
            let bounds = |i: usize| nodes.get(i).map_or(Aabb::empty(), |n| n.bounds);
            bounds(child).union(bounds(child + 1))
        };
        if let Some(node) = nodes.get_mut(index) {
            node.bounds = bounds;
        }
    }
    used
}
