//! A Barnes-Hut tree code for the velocity that many vortex segments induce at many points:
//! what makes the free wake `O(N log N)` per step instead of `O(N²)`.
//!
//! ## The far field of a cluster
//!
//! A straight segment `a → b` of circulation `Γ`, seen from far away, is a vortex element of
//! vector strength `α = Γ (b − a)` at its midpoint `x`: Biot-Savart,
//! `u(p) = (1/4π) ∫ Γ dl × (p − x)/|p − x|³`, gives
//! `u(p) = (1/4π) α × f(p − x)`, `f(y) = y/|y|³`, with an error of second order in
//! `|b − a|/|p − x|` (the segment's own first moment about its midpoint is zero).
//!
//! For a cluster of elements `(α_i, x_i)` about a centre `c`, with `d = p − c`, `r = |d|`
//! and `δ_i = x_i − c`, Taylor's expansion `f(d − δ) = f(d) − J δ + ½ H:δδ + O(δ³)`,
//! `J_mk = ∂_k f_m = δ_mk/r³ − 3 d_m d_k/r⁵`, gives the monopole and dipole terms
//!
//! `u₁(p) = (1/4π) [ A × d/r³ − m/r³ + 3 (M d) × d / r⁵ ]`,
//!
//! `A = Σ α_i` (3 numbers), `M = Σ α_i δ_iᵀ` (`M_jk = Σ α_ij δ_ik`, 9 numbers) and `m` the
//! axial vector of `M`'s antisymmetric part, `m = (M₂₃ − M₃₂, M₃₁ − M₁₃, M₁₂ − M₂₁)`
//! (from `Σ α_i × (J δ_i)`, whose component `l` is `ε_ljm (M J)_jm`). With
//! `½ H:δδ = [−3 δ (d·δ) − 1.5 d |δ|² + 7.5 d (d·δ)²/r²]/r⁵` the quadrupole term is
//!
//! `u₂(p) = (1/4π) [ −3 w − 1.5 S × d + 7.5 (T × d)/r² ] / r⁵`,
//!
//! from `Q_jkn = Σ α_ij δ_ik δ_in` (18 numbers): `W_jm = Q_jmn d_n` and `w` its axial
//! vector, `S_j = Q_jkk`, `T_j = Q_jkn d_k d_n`. A segment is a line of elements, not a
//! point: its second moment about its midpoint, `l lᵀ/12` (`l = b − a`), is added to
//! `δ δᵀ`. The first term left out is of order `(ρ/r)³` of the cluster's field, `ρ` the
//! cluster's radius (a test shows the eighth per doubling of `r`). The quadrupole is what
//! a vortex-ring lattice needs: its rings close, so a cluster's monopole nearly cancels
//! and its field is the dipole's, which the monopole-dipole expansion gets only to first
//! order (on the `bo105-hover` helix, 5.5e-3 RMS error at θ = 0.3 without it, 1.2e-3
//! with it).
//!
//! ## The tree and the opening rule
//!
//! The segments are split in two at the median of their midpoints along the longest side of
//! the midpoints' box, recursively, down to leaves of at most `leaf_size` segments. Every
//! node holds its centre (the midpoints' box centre), the radius `ρ` of the ball about it
//! that holds every end point, `A`, `M`, and its largest core radius. A point `p` takes a
//! node's expansion when `ρ < θ r` (`θ` the opening angle: smaller is more accurate) and
//! the node's nearest filament is at least `5 r_c` away (`r − ρ ≥ 5 r_c`, where every
//! core model here is within 1e-3 of the singular kernel: Vatistas `1 − r_c⁴/(2h⁴)`);
//! otherwise it opens the node, down to the leaves, whose segments it sums with the exact
//! regularized kernel of [`super::biot_savart`]. The near field is therefore exactly the
//! direct sum's; only distant clusters are approximated.
//!
//! Every point's sum is sequential and in a fixed order (the build's median selection and
//! the depth-first walk are deterministic), so native and wasm builds give the same bits;
//! natively the points are shared among threads ([`threads`]), and in the browser's threaded
//! engine over a pool of Web Workers, which changes no bit.

use super::biot_savart::{induced_velocity_range, CoreModel, Segments};
use glam::DVec3;
use std::f64::consts::PI;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The tree code's accuracy and granularity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreeSettings {
    /// Opening angle `θ`: a cluster of radius `ρ` at distance `r` is expanded when
    /// `ρ < θ r`. 0 opens every node (the direct sum, in tree order).
    pub theta: f64,
    /// Most segments in a leaf.
    pub leaf_size: usize,
}

impl TreeSettings {
    /// Leaf size: small enough that a leaf's exact sum is short, large enough that the
    /// tree's nodes cost little (a study in `ullt bench`'s tree lines).
    pub const LEAF_SIZE: usize = 8;
}

/// Fewest points a thread of [`SegmentTree::velocity_many`] takes (below, one thread: a
/// thread's start costs about as much as a few dozen walks of a small tree). The relaxed
/// wake's 137 tip-vortex nodes of `bo105-hover` on two threads: 8.5 s against 9.9 s on one
/// for the run (the same bits: every point's sum is the one-thread sum).
const MIN_POINTS_PER_THREAD: usize = 64;

/// Threads for [`SegmentTree::velocity_many`]: 0 (the default) is the machine's available
/// parallelism, at most [`MAX_THREADS`]; set by [`set_threads`].
static THREADS: AtomicUsize = AtomicUsize::new(0);

/// The most threads the default takes.
pub const MAX_THREADS: usize = 8;

/// Sets the threads of the tree code's many-point velocity (0: the machine's available
/// parallelism, at most [`MAX_THREADS`]). On wasm32 the browser's threaded engine (feature
/// `wasm-threads`) sets it to the size of the Web Worker pool it started (0 there is one
/// thread: a browser has no available parallelism to ask); the plain wasm32 build always
/// runs one.
pub fn set_threads(n: usize) {
    THREADS.store(n, Ordering::Relaxed);
}

/// Threads the tree code's many-point velocity runs on now.
pub fn threads() -> usize {
    if cfg!(target_arch = "wasm32") {
        return if cfg!(feature = "wasm-threads") { THREADS.load(Ordering::Relaxed).max(1) } else { 1 };
    }
    match THREADS.load(Ordering::Relaxed) {
        0 => std::thread::available_parallelism().map_or(1, |n| n.get()).min(MAX_THREADS),
        n => n,
    }
}

/// Nearest filament at least this many core radii away for a cluster to be expanded.
const CORE_CLEARANCE: f64 = 5.0;

/// What the walk reads of a node at every visit (one cache line): where it is, how big,
/// and where its segments and children are. Its moments are in [`Moments`], read only
/// when the node is expanded.
#[derive(Clone, Copy, Debug)]
#[repr(align(64))]
struct Node {
    center: DVec3,
    /// Every end point of the node's segments lies within this distance of `center`.
    radius: f64,
    /// The largest core radius of the node's segments.
    rc_max: f64,
    /// Segments `start..end` (in tree order).
    start: u32,
    end: u32,
    /// Children (node indices), or 0 for a leaf (the root is node 0, never a child).
    left: u32,
    right: u32,
}

/// A node's moments about its centre, for its expansion.
#[derive(Clone, Copy, Debug)]
struct Moments {
    /// `A = Σ Γ (b − a)`.
    alpha: DVec3,
    /// `M = Σ α δᵀ` as its rows `(α_x δ, α_y δ, α_z δ)`.
    m: [DVec3; 3],
    /// `Q_jkn = Σ α_j (δ_k δ_n + l_k l_n/12)` per `j`, as `(xx, yy, zz, xy, xz, yz)`.
    q: [[f64; 6]; 3],
}

/// The segments reordered into a tree of clusters.
#[derive(Clone, Debug)]
pub struct SegmentTree {
    nodes: Vec<Node>,
    /// Every node's moments, by node index.
    moments: Vec<Moments>,
    /// The segments in tree order: every node's segments are contiguous.
    segs: Segments,
}

impl SegmentTree {
    /// Builds the tree over `segs` with leaves of at most `leaf_size` segments.
    pub fn build(segs: &Segments, leaf_size: usize) -> Self {
        let n = segs.len();
        let mid: Vec<DVec3> = (0..n)
            .map(|i| {
                let (a, b, _, _) = segs.get(i);
                (a + b) * 0.5
            })
            .collect();
        let mut order: Vec<u32> = (0..n as u32).collect();
        let mut nodes = Vec::with_capacity(2 * n / leaf_size.max(1) + 1);
        if n > 0 {
            split(&mut nodes, &mut order, 0, &mid, leaf_size.max(1));
        }
        let mut sorted = Segments::with_capacity(n);
        for &i in &order {
            let (a, b, g, rc) = segs.get(i as usize);
            sorted.push(a, b, g, rc);
        }
        let zero = Moments { alpha: DVec3::ZERO, m: [DVec3::ZERO; 3], q: [[0.0; 6]; 3] };
        let mut tree = Self { moments: vec![zero; nodes.len()], nodes, segs: sorted };
        for k in 0..tree.nodes.len() {
            tree.moments(k);
        }
        tree
    }

    /// Number of segments.
    pub fn len(&self) -> usize {
        self.segs.len()
    }

    /// True when the tree holds no segment.
    pub fn is_empty(&self) -> bool {
        self.segs.is_empty()
    }

    /// Centre, radius, `A` and `M` of node `k` from its segments.
    fn moments(&mut self, k: usize) {
        let (start, end) = (self.nodes[k].start as usize, self.nodes[k].end as usize);
        let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
        for i in start..end {
            let (a, b, _, _) = self.segs.get(i);
            let x = (a + b) * 0.5;
            lo = lo.min(x);
            hi = hi.max(x);
        }
        let c = (lo + hi) * 0.5;
        let (mut radius, mut rc_max, mut alpha, mut m) = (0.0f64, 0.0f64, DVec3::ZERO, [DVec3::ZERO; 3]);
        let mut q = [[0.0f64; 6]; 3];
        for i in start..end {
            let (a, b, g, rc) = self.segs.get(i);
            radius = radius.max((a - c).length()).max((b - c).length());
            rc_max = rc_max.max(rc);
            let al = (b - a) * g;
            let d = (a + b) * 0.5 - c;
            alpha += al;
            m[0] += d * al.x;
            m[1] += d * al.y;
            m[2] += d * al.z;
            let l = b - a;
            let second = [
                d.x * d.x + l.x * l.x / 12.0,
                d.y * d.y + l.y * l.y / 12.0,
                d.z * d.z + l.z * l.z / 12.0,
                d.x * d.y + l.x * l.y / 12.0,
                d.x * d.z + l.x * l.z / 12.0,
                d.y * d.z + l.y * l.z / 12.0,
            ];
            for (qj, aj) in q.iter_mut().zip([al.x, al.y, al.z]) {
                for (qjk, s) in qj.iter_mut().zip(second) {
                    *qjk += aj * s;
                }
            }
        }
        let node = &mut self.nodes[k];
        node.center = c;
        node.radius = radius;
        node.rc_max = rc_max;
        self.moments[k] = Moments { alpha, m, q };
    }

    /// Velocity (m/s) induced at `p` by every segment, far clusters by their expansion
    /// (see the module docs); `theta` the opening angle.
    pub fn velocity(&self, p: DVec3, model: CoreModel, theta: f64) -> DVec3 {
        if self.nodes.is_empty() {
            return DVec3::ZERO;
        }
        let theta2 = theta * theta;
        let mut u = DVec3::ZERO;
        let mut far = DVec3::ZERO;
        // The tree is balanced (median splits): its depth is log2(n/leaf) + 1 < 64, and the
        // walk holds at most one pending sibling per level.
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let k = stack[top] as usize;
            let node = &self.nodes[k];
            let d = p - node.center;
            let r2 = d.dot(d);
            if let Some(r) = node.expanded_at(r2, theta2) {
                far += expansion(&self.moments[k], d, r2, r);
                continue;
            }
            if node.left == 0 {
                u += induced_velocity_range(p, &self.segs, node.start as usize..node.end as usize, model);
            } else {
                stack[top] = node.right;
                stack[top + 1] = node.left;
                top += 2;
            }
        }
        u + far * (0.25 / PI)
    }

    /// [`Self::velocity`] at every point of `points` (adds into `out`), on [`threads`]
    /// threads in contiguous chunks of points: every point's sum is the one-thread sum, so
    /// the result is the same to the bit for any number of threads.
    pub fn velocity_many(&self, points: &[DVec3], model: CoreModel, theta: f64, out: &mut [DVec3]) {
        assert_eq!(points.len(), out.len());
        let serial = |points: &[DVec3], out: &mut [DVec3]| {
            for (p, o) in points.iter().zip(out.iter_mut()) {
                *o += self.velocity(*p, model, theta);
            }
        };
        let n = threads().min(points.len() / MIN_POINTS_PER_THREAD).max(1);
        if n == 1 {
            serial(points, out);
            return;
        }
        let chunk = points.len().div_ceil(n);
        // The browser's threaded engine: the same chunks on the Rayon pool of Web Workers
        // that wasm-bindgen-rayon started (a browser cannot spawn a thread per call).
        #[cfg(all(target_arch = "wasm32", feature = "wasm-threads"))]
        rayon::scope(|scope| {
            for (p, o) in points.chunks(chunk).zip(out.chunks_mut(chunk)) {
                scope.spawn(move |_| serial(p, o));
            }
        });
        #[cfg(not(all(target_arch = "wasm32", feature = "wasm-threads")))]
        std::thread::scope(|scope| {
            for (p, o) in points.chunks(chunk).zip(out.chunks_mut(chunk)) {
                scope.spawn(move || serial(p, o));
            }
        });
    }

    /// `(expanded clusters, segments summed exactly)` for the point `p`: the work of one
    /// [`Self::velocity`] (how the constants of the cost model's tree work were measured).
    pub fn work(&self, p: DVec3, theta: f64) -> (usize, usize) {
        let (mut clusters, mut exact) = (0, 0);
        let mut stack = vec![0u32];
        let theta2 = theta * theta;
        while let Some(k) = stack.pop() {
            if self.nodes.is_empty() {
                break;
            }
            let node = &self.nodes[k as usize];
            let d = p - node.center;
            if node.expanded_at(d.dot(d), theta2).is_some() {
                clusters += 1;
            } else if node.left == 0 {
                exact += (node.end - node.start) as usize;
            } else {
                stack.push(node.right);
                stack.push(node.left);
            }
        }
        (clusters, exact)
    }
}

impl Node {
    /// `Some(r)` when a point at squared distance `r2` from the centre takes this node's
    /// expansion (the opening rule of the module docs), `r` its distance.
    #[inline(always)]
    fn expanded_at(&self, r2: f64, theta2: f64) -> Option<f64> {
        if self.radius * self.radius >= theta2 * r2 {
            return None;
        }
        let r = r2.sqrt();
        (r - self.radius >= CORE_CLEARANCE * self.rc_max).then_some(r)
    }
}

/// The cluster's expansion at `d = p − c` (without the `1/4π`): monopole, dipole and
/// quadrupole terms (module docs).
#[inline(always)]
fn expansion(node: &Moments, d: DVec3, r2: f64, r: f64) -> DVec3 {
    let inv_r3 = 1.0 / (r2 * r);
    let inv_r5 = inv_r3 / r2;
    let [mx, my, mz] = node.m;
    // Rows of M are α_j δᵀ: (M d)_j = (α_j δ)·d, and m = (M₂₃ − M₃₂, M₃₁ − M₁₃, M₁₂ − M₂₁).
    let md = DVec3::new(mx.dot(d), my.dot(d), mz.dot(d));
    let m = DVec3::new(my.z - mz.y, mz.x - mx.z, mx.y - my.x);
    let dipole = node.alpha.cross(d) * inv_r3 - m * inv_r3 + md.cross(d) * (3.0 * inv_r5);
    // W_jm = Σ_n Q_jmn d_n, S_j = Q_jkk, T_j = Q_jkn d_k d_n.
    let w = node.q.map(|qj| {
        DVec3::new(
            qj[0] * d.x + qj[3] * d.y + qj[4] * d.z,
            qj[3] * d.x + qj[1] * d.y + qj[5] * d.z,
            qj[4] * d.x + qj[5] * d.y + qj[2] * d.z,
        )
    });
    let axial_w = DVec3::new(w[1].z - w[2].y, w[2].x - w[0].z, w[0].y - w[1].x);
    let s = DVec3::new(
        node.q[0][0] + node.q[0][1] + node.q[0][2],
        node.q[1][0] + node.q[1][1] + node.q[1][2],
        node.q[2][0] + node.q[2][1] + node.q[2][2],
    );
    let t = DVec3::new(w[0].dot(d), w[1].dot(d), w[2].dot(d));
    let quadrupole = (axial_w * -3.0 - s.cross(d) * 1.5 + t.cross(d) * (7.5 / r2)) * inv_r5;
    dipole + quadrupole
}

/// Makes the node for `order[start..start + len]` (and its subtree) and returns its index.
fn split(nodes: &mut Vec<Node>, order: &mut [u32], start: usize, mid: &[DVec3], leaf: usize) -> u32 {
    let k = nodes.len();
    let len = order.len();
    nodes.push(Node {
        center: DVec3::ZERO,
        radius: 0.0,
        rc_max: 0.0,
        start: start as u32,
        end: (start + len) as u32,
        left: 0,
        right: 0,
    });
    if len <= leaf {
        return k as u32;
    }
    let (mut lo, mut hi) = (DVec3::splat(f64::INFINITY), DVec3::splat(f64::NEG_INFINITY));
    for &i in order.iter() {
        lo = lo.min(mid[i as usize]);
        hi = hi.max(mid[i as usize]);
    }
    let ext = hi - lo;
    let axis = if ext.x >= ext.y && ext.x >= ext.z {
        0
    } else if ext.y >= ext.z {
        1
    } else {
        2
    };
    let half = len / 2;
    order
        .select_nth_unstable_by(half, |&i, &j| mid[i as usize][axis].total_cmp(&mid[j as usize][axis]).then(i.cmp(&j)));
    let (l, r) = order.split_at_mut(half);
    let left = split(nodes, l, start, mid, leaf);
    let right = split(nodes, r, start + half, mid, leaf);
    nodes[k].left = left;
    nodes[k].right = right;
    k as u32
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wake::biot_savart::induced_velocity;

    /// A helix of segments, like one tip vortex.
    fn helix(n: usize) -> Segments {
        let mut s = Segments::with_capacity(n);
        let pt = |i: usize| {
            let t = i as f64 * 0.1;
            DVec3::new(libm::cos(t), libm::sin(t), -0.02 * t)
        };
        for i in 0..n {
            s.push(pt(i), pt(i + 1), 1.0 + 0.001 * i as f64, 0.01);
        }
        s
    }

    #[test]
    fn theta_zero_is_the_direct_sum() {
        let s = helix(500);
        let tree = SegmentTree::build(&s, 8);
        let p = DVec3::new(0.3, 0.2, -0.5);
        let a = tree.velocity(p, CoreModel::Vatistas, 0.0);
        let b = induced_velocity(p, &s, CoreModel::Vatistas);
        assert!((a - b).length() <= 1e-13 * b.length(), "{a} vs {b}");
    }

    /// Many points on several threads give every point's one-thread sum, to the bit.
    #[test]
    fn threads_change_no_bit() {
        let s = helix(3000);
        let tree = SegmentTree::build(&s, 8);
        let pts: Vec<DVec3> =
            (0..2000).map(|i| DVec3::new(libm::cos(0.01 * i as f64), 0.3, -0.001 * i as f64)).collect();
        set_threads(3);
        let mut many = vec![DVec3::ZERO; pts.len()];
        tree.velocity_many(&pts, CoreModel::Vatistas, 0.3, &mut many);
        set_threads(0);
        for (p, m) in pts.iter().zip(&many) {
            let one = tree.velocity(*p, CoreModel::Vatistas, 0.3);
            assert_eq!(one.to_array().map(f64::to_bits), m.to_array().map(f64::to_bits));
        }
    }

    /// The expansion's terms up to the quadrupole: halving θ cuts the error more than
    /// fourfold (first order would halve it).
    #[test]
    fn error_falls_like_theta_squared() {
        let s = helix(2000);
        let tree = SegmentTree::build(&s, 8);
        let pts: Vec<DVec3> = (0..50).map(|i| DVec3::new(0.5 * libm::cos(i as f64), 0.1, -0.08 * i as f64)).collect();
        let err = |theta: f64| {
            let (mut e2, mut u2) = (0.0, 0.0);
            for &p in &pts {
                let exact = induced_velocity(p, &s, CoreModel::Vatistas);
                e2 += (tree.velocity(p, CoreModel::Vatistas, theta) - exact).length_squared();
                u2 += exact.length_squared();
            }
            (e2 / u2).sqrt()
        };
        let (e1, e2) = (err(0.6), err(0.3));
        assert!(e2 < e1 / 4.0, "θ 0.6: {e1:e}, θ 0.3: {e2:e}");
    }

    /// One cluster seen from ever farther: with the dipole and quadrupole terms the
    /// expansion's error falls like `(ρ/r)³` relative to the field (an eighth per doubling
    /// of `r`; the monopole alone would halve it). Measured: 5.6e-3, 6.8e-4, 8.4e-5.
    #[test]
    fn one_cluster_error_is_third_order() {
        let mut s = Segments::with_capacity(10);
        for i in 0..10 {
            let f = i as f64;
            let a = DVec3::new(libm::sin(f), libm::cos(3.0 * f), libm::sin(7.0 * f)) * 0.1;
            let b = a + DVec3::new(libm::cos(5.0 * f), libm::sin(2.0 * f), 0.3) * 0.05;
            s.push(a, b, 1.0 + f, 0.0);
        }
        let tree = SegmentTree::build(&s, 100);
        let err = |r: f64| {
            let p = DVec3::new(0.3, 0.5, 0.8).normalize() * r;
            let exact = induced_velocity(p, &s, CoreModel::None);
            (tree.velocity(p, CoreModel::None, 0.99) - exact).length() / exact.length()
        };
        let (e1, e2, e4) = (err(1.0), err(2.0), err(4.0));
        for (a, b) in [(e1, e2), (e2, e4)] {
            assert!((7.0..9.0).contains(&(a / b)), "errors {e1:e}, {e2:e}, {e4:e}");
        }
    }
}
