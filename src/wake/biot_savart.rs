//! Regularized Biot-Savart law for straight vortex segments.
//!
//! A segment from `a` to `b` with circulation `Γ` (positive by the right-hand rule about
//! `a → b`) induces at `p` (Katz & Plotkin, *Low-Speed Aerodynamics*, 2nd ed., Eq. 10.115)
//!
//! `u = Γ/(4π) · (r1 × r2)/|r1 × r2|² · r0 · (r1/|r1| − r2/|r2|)`,
//! `r0 = b − a`, `r1 = p − a`, `r2 = p − b`.
//!
//! Its magnitude falls off like `1/h` with the distance `h = |r1 × r2|/|r0|` from the
//! segment's line. A core model multiplies it by `K(h)`, a closed set ([`CoreModel`]):
//!
//! * Rankine: `K = h²/r_c²` inside the core, 1 outside (solid-body rotation);
//! * Vatistas n = 2: `K = h²/√(h⁴ + r_c⁴)` (Vatistas, Kozel & Mih 1991; the usual rotor
//!   choice, and OpenFAST OLAF's default);
//! * Lamb-Oseen: `K = 1 − exp(−α h²/r_c²)`, `α = 1.25643` so that the peak velocity is at
//!   `h = r_c`.
//!
//! Points on a segment's line or at its ends get a finite velocity (zero on the axis, with
//! a core); with `r_c = 0` points closer than [`SINGULAR_CUTOFF`] to the line get zero.
//! Nothing here returns NaN or infinity for finite input.
//!
//! Kernels are free functions of plain structure-of-arrays buffers, independent of the wake
//! data structures, so that the batched kernel can be checked against the single one.

use glam::DVec3;
use std::f64::consts::PI;

/// Below this distance from a segment's line (m, relative to its length) a core-less
/// segment induces nothing.
pub const SINGULAR_CUTOFF: f64 = 1e-12;

/// Lamb-Oseen's constant: the peak of `(1 − e^{−α x²})/x` is at `x = 1`.
pub const LAMB_OSEEN_ALPHA: f64 = 1.256_43;

/// The vortex core model (a closed set).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CoreModel {
    /// Singular line vortex with a small cut-off (for tests against closed forms).
    None,
    /// Rankine: solid-body core.
    Rankine,
    /// Vatistas n = 2.
    Vatistas,
    /// Lamb-Oseen.
    LambOseen,
}

/// Per-segment constants of the kernel, computed once per segment (and by
/// [`segment_velocity`] with the very same operations, so both paths give the same bits).
#[derive(Clone, Copy, Debug)]
struct SegmentTerms {
    /// `1/|r0|²` (0 for a degenerate segment).
    inv_l2: f64,
    /// `Γ/(4π)`.
    g: f64,
    /// `r_c²`.
    rc2: f64,
}

#[inline(always)]
fn segment_terms(r0: DVec3, gamma: f64, rc: f64) -> SegmentTerms {
    let l2 = r0.dot(r0);
    SegmentTerms { inv_l2: if l2 > 0.0 { 1.0 / l2 } else { 0.0 }, g: gamma * (0.25 / PI), rc2: rc * rc }
}

/// The kernel proper. `u = c · g · along · K(h)/|c|²` with `c = r1 × r2`, written so that it
/// takes one division and three square roots:
/// `along = ((r0·r1) |r2| − (r0·r2) |r1|)/(|r1| |r2|)` and, with `h² = |c|²/|r0|²`,
/// `K/|c|² = (1/|r0|²) · K/h²`.
#[inline(always)]
fn kernel(p: DVec3, a: DVec3, r0: DVec3, t: SegmentTerms, model: CoreModel) -> DVec3 {
    let r1 = p - a;
    let r2 = r1 - r0;
    let c = r1.cross(r2);
    let c2 = c.dot(c);
    let n1 = r1.dot(r1).sqrt();
    let n2 = r2.dot(r2).sqrt();
    if t.inv_l2 == 0.0 || n1 == 0.0 || n2 == 0.0 || c2 == 0.0 {
        return DVec3::ZERO;
    }
    let h2 = c2 * t.inv_l2;
    // K(h)/h², finite as h → 0 for every regularized core.
    let k_over_h2 = match model {
        CoreModel::None => {
            if c2 <= SINGULAR_CUTOFF * SINGULAR_CUTOFF / (t.inv_l2 * t.inv_l2) {
                return DVec3::ZERO;
            }
            1.0 / h2
        }
        CoreModel::Rankine => {
            if t.rc2 == 0.0 && c2 <= SINGULAR_CUTOFF * SINGULAR_CUTOFF / (t.inv_l2 * t.inv_l2) {
                return DVec3::ZERO;
            }
            if h2 < t.rc2 {
                1.0 / t.rc2
            } else {
                1.0 / h2
            }
        }
        CoreModel::Vatistas => {
            if t.rc2 == 0.0 && c2 <= SINGULAR_CUTOFF * SINGULAR_CUTOFF / (t.inv_l2 * t.inv_l2) {
                return DVec3::ZERO;
            }
            1.0 / (h2 * h2 + t.rc2 * t.rc2).sqrt()
        }
        CoreModel::LambOseen => {
            if t.rc2 == 0.0 {
                if c2 <= SINGULAR_CUTOFF * SINGULAR_CUTOFF / (t.inv_l2 * t.inv_l2) {
                    return DVec3::ZERO;
                }
                1.0 / h2
            } else {
                -libm::expm1(-LAMB_OSEEN_ALPHA * h2 / t.rc2) / h2
            }
        }
    };
    let along = r0.dot(r1) * n2 - r0.dot(r2) * n1;
    c * (t.g * along * t.inv_l2 * k_over_h2 / (n1 * n2))
}

/// [`kernel`] at two points `p` at once, lane by lane the very same operations (glam's
/// `dot`, `cross` and products written out in its order), the early returns as selects:
/// straight-line code over two lanes that LLVM turns into two-lane SIMD (SSE2 natively,
/// `simd128` in wasm) without reordering anything, so every lane's bits are [`kernel`]'s
/// (the test `kernel_pair_is_kernel`).
#[inline(always)]
fn kernel_pair(p: [DVec3; 2], a: DVec3, r0: DVec3, t: SegmentTerms, model: CoreModel) -> [DVec3; 2] {
    kernel_lanes(p, [a; 2], [r0; 2], [t; 2], model)
}

/// [`kernel`] of two segments (`a`, `r0`, `t` per lane) at two points, lane by lane (see
/// [`kernel_pair`]); a core other than Vatistas' or none runs lane by lane as [`kernel`].
#[inline(always)]
fn kernel_lanes(p: [DVec3; 2], a: [DVec3; 2], r0: [DVec3; 2], t: [SegmentTerms; 2], model: CoreModel) -> [DVec3; 2] {
    match model {
        CoreModel::Vatistas => kernel_lanes_with(p, a, r0, t, |h2, rc2| 1.0 / (h2 * h2 + rc2 * rc2).sqrt(), true),
        CoreModel::None => kernel_lanes_with(p, a, r0, t, |h2, _| 1.0 / h2, false),
        _ => [kernel(p[0], a[0], r0[0], t[0], model), kernel(p[1], a[1], r0[1], t[1], model)],
    }
}

/// [`kernel_lanes`] for a core whose `K/h²` is `k_over_h2(h², r_c²)`, cut off where the
/// kernel cuts it off (`cored`: only where `r_c = 0`, as Vatistas'; else always, the
/// singular line's).
#[inline(always)]
fn kernel_lanes_with(
    p: [DVec3; 2],
    a: [DVec3; 2],
    r0: [DVec3; 2],
    t: [SegmentTerms; 2],
    k_over_h2: impl Fn(f64, f64) -> f64,
    cored: bool,
) -> [DVec3; 2] {
    let r1x = [p[0].x - a[0].x, p[1].x - a[1].x];
    let r1y = [p[0].y - a[0].y, p[1].y - a[1].y];
    let r1z = [p[0].z - a[0].z, p[1].z - a[1].z];
    let r2x = [r1x[0] - r0[0].x, r1x[1] - r0[1].x];
    let r2y = [r1y[0] - r0[0].y, r1y[1] - r0[1].y];
    let r2z = [r1z[0] - r0[0].z, r1z[1] - r0[1].z];
    let cx = [r1y[0] * r2z[0] - r2y[0] * r1z[0], r1y[1] * r2z[1] - r2y[1] * r1z[1]];
    let cy = [r1z[0] * r2x[0] - r2z[0] * r1x[0], r1z[1] * r2x[1] - r2z[1] * r1x[1]];
    let cz = [r1x[0] * r2y[0] - r2x[0] * r1y[0], r1x[1] * r2y[1] - r2x[1] * r1y[1]];
    let c2 = [(cx[0] * cx[0]) + (cy[0] * cy[0]) + (cz[0] * cz[0]), (cx[1] * cx[1]) + (cy[1] * cy[1]) + (cz[1] * cz[1])];
    let n1 = [
        ((r1x[0] * r1x[0]) + (r1y[0] * r1y[0]) + (r1z[0] * r1z[0])).sqrt(),
        ((r1x[1] * r1x[1]) + (r1y[1] * r1y[1]) + (r1z[1] * r1z[1])).sqrt(),
    ];
    let n2 = [
        ((r2x[0] * r2x[0]) + (r2y[0] * r2y[0]) + (r2z[0] * r2z[0])).sqrt(),
        ((r2x[1] * r2x[1]) + (r2y[1] * r2y[1]) + (r2z[1] * r2z[1])).sqrt(),
    ];
    let h2 = [c2[0] * t[0].inv_l2, c2[1] * t[1].inv_l2];
    let k = [k_over_h2(h2[0], t[0].rc2), k_over_h2(h2[1], t[1].rc2)];
    let d1 = [
        (r0[0].x * r1x[0]) + (r0[0].y * r1y[0]) + (r0[0].z * r1z[0]),
        (r0[1].x * r1x[1]) + (r0[1].y * r1y[1]) + (r0[1].z * r1z[1]),
    ];
    let d2 = [
        (r0[0].x * r2x[0]) + (r0[0].y * r2y[0]) + (r0[0].z * r2z[0]),
        (r0[1].x * r2x[1]) + (r0[1].y * r2y[1]) + (r0[1].z * r2z[1]),
    ];
    let along = [d1[0] * n2[0] - d2[0] * n1[0], d1[1] * n2[1] - d2[1] * n1[1]];
    let scale = [
        t[0].g * along[0] * t[0].inv_l2 * k[0] / (n1[0] * n2[0]),
        t[1].g * along[1] * t[1].inv_l2 * k[1] / (n1[1] * n2[1]),
    ];
    let lane = |l: usize| {
        let cut =
            (!cored || t[l].rc2 == 0.0) && c2[l] <= SINGULAR_CUTOFF * SINGULAR_CUTOFF / (t[l].inv_l2 * t[l].inv_l2);
        if t[l].inv_l2 == 0.0 || n1[l] == 0.0 || n2[l] == 0.0 || c2[l] == 0.0 || cut {
            DVec3::ZERO
        } else {
            DVec3::new(cx[l] * scale[l], cy[l] * scale[l], cz[l] * scale[l])
        }
    };
    [lane(0), lane(1)]
}

/// Core factor `K(h)` from `h²` and `r_c²` (documentation and tests; the kernel uses
/// `K/h²` directly).
pub fn core_factor(model: CoreModel, h2: f64, rc2: f64) -> f64 {
    match model {
        CoreModel::None => 1.0,
        CoreModel::Rankine => {
            if h2 < rc2 {
                h2 / rc2
            } else {
                1.0
            }
        }
        CoreModel::Vatistas => {
            if rc2 == 0.0 {
                1.0
            } else {
                h2 / (h2 * h2 + rc2 * rc2).sqrt()
            }
        }
        CoreModel::LambOseen => {
            if rc2 == 0.0 {
                1.0
            } else {
                -libm::expm1(-LAMB_OSEEN_ALPHA * h2 / rc2)
            }
        }
    }
}

/// Velocity (m/s) induced at `p` by the segment `a → b` of circulation `gamma` (m²/s)
/// with core radius `rc` (m).
#[inline(always)]
pub fn segment_velocity(p: DVec3, a: DVec3, b: DVec3, gamma: f64, model: CoreModel, rc: f64) -> DVec3 {
    let r0 = b - a;
    kernel(p, a, r0, segment_terms(r0, gamma, rc), model)
}

/// Velocity (m/s) induced at `p` by the infinite straight line vortex through `c` along
/// the unit vector `e`, of circulation `gamma` (m²/s), without a core: `Γ/(2π) e × h/|h|²`,
/// `h` the perpendicular from the line to `p`. It is [`segment_velocity`] (no core) of a
/// segment along `e` whose ends recede to infinity: a 2D point vortex in the plane normal
/// to `e`. Zero on the line.
pub fn line_velocity(p: DVec3, c: DVec3, e: DVec3, gamma: f64) -> DVec3 {
    let r = p - c;
    let h = r - e * r.dot(e);
    let h2 = h.dot(h);
    if h2 == 0.0 {
        return DVec3::ZERO;
    }
    e.cross(h) * (gamma * (0.5 / PI) / h2)
}

/// A set of straight vortex segments as structure-of-arrays buffers.
#[derive(Clone, Debug, Default)]
pub struct Segments {
    /// Start points, x, y, z (m).
    pub ax: Vec<f64>,
    pub ay: Vec<f64>,
    pub az: Vec<f64>,
    /// End points, x, y, z (m).
    pub bx: Vec<f64>,
    pub by: Vec<f64>,
    pub bz: Vec<f64>,
    /// Circulation (m²/s).
    pub gamma: Vec<f64>,
    /// Core radius (m).
    pub rc: Vec<f64>,
    /// Kernel constants, kept in step with the fields above by [`Segments::push`].
    terms: Vec<SegmentTerms>,
}

impl Segments {
    /// An empty set with room for `n` segments.
    pub fn with_capacity(n: usize) -> Self {
        let v = || Vec::with_capacity(n);
        Self { ax: v(), ay: v(), az: v(), bx: v(), by: v(), bz: v(), gamma: v(), rc: v(), terms: Vec::with_capacity(n) }
    }

    /// Number of segments.
    pub fn len(&self) -> usize {
        self.gamma.len()
    }

    /// True when there are no segments.
    pub fn is_empty(&self) -> bool {
        self.gamma.is_empty()
    }

    /// Removes every segment, keeping the allocations.
    pub fn clear(&mut self) {
        for v in [
            &mut self.ax,
            &mut self.ay,
            &mut self.az,
            &mut self.bx,
            &mut self.by,
            &mut self.bz,
            &mut self.gamma,
            &mut self.rc,
        ] {
            v.clear();
        }
        self.terms.clear();
    }

    /// Appends the segment `a → b`.
    pub fn push(&mut self, a: DVec3, b: DVec3, gamma: f64, rc: f64) {
        self.ax.push(a.x);
        self.ay.push(a.y);
        self.az.push(a.z);
        self.bx.push(b.x);
        self.by.push(b.y);
        self.bz.push(b.z);
        self.gamma.push(gamma);
        self.rc.push(rc);
        self.terms.push(segment_terms(b - a, gamma, rc));
    }

    /// The same filaments with every run of consecutive segments that share both ends and
    /// the core radius merged into one of their summed circulation, and every segment of
    /// no length (`a == b`, which induces nothing) left out.
    ///
    /// A rolled-up wake lays the trailed filaments of one side of the blade on one line
    /// (the relaxed wake's tip and root vortices, `super::model::RelaxedWake`), and the
    /// shed filaments between coincident nodes have no length: merged, a far-wake row costs
    /// three filaments, not `2n + 1`. A set without coincident neighbours comes back
    /// unchanged, bit for bit; merged ones differ from the separate ones by the rounding of
    /// the summed circulation (the kernel is linear in it).
    pub fn compacted(&self) -> Segments {
        let mut out = Segments::with_capacity(self.len());
        let mut run: Option<(DVec3, DVec3, f64, f64)> = None;
        for i in 0..self.len() {
            let (a, b, g, rc) = self.get(i);
            if a == b {
                continue;
            }
            match &mut run {
                Some((ra, rb, rg, rrc)) if *ra == a && *rb == b && *rrc == rc => *rg += g,
                _ => {
                    if let Some((ra, rb, rg, rrc)) = run.take() {
                        out.push(ra, rb, rg, rrc);
                    }
                    run = Some((a, b, g, rc));
                }
            }
        }
        if let Some((ra, rb, rg, rrc)) = run {
            out.push(ra, rb, rg, rrc);
        }
        out
    }

    /// Velocity (m/s) segment `i` alone induces at `p`: [`segment_velocity`] of
    /// [`Self::get`]'s values, the same bits, without recomputing the segment's constants.
    #[inline(always)]
    pub fn velocity_of(&self, i: usize, p: DVec3, model: CoreModel) -> DVec3 {
        let a = DVec3::new(self.ax[i], self.ay[i], self.az[i]);
        let b = DVec3::new(self.bx[i], self.by[i], self.bz[i]);
        kernel(p, a, b - a, self.terms[i], model)
    }

    /// [`Self::velocity_of`] of segments `i[0]` and `i[1]` at `p[0]` and `p[1]`, two lanes
    /// at once (the same bits, see `kernel_pair`).
    #[inline(always)]
    pub fn velocity_pair(&self, i: [usize; 2], p: [DVec3; 2], model: CoreModel) -> [DVec3; 2] {
        let a = i.map(|i| DVec3::new(self.ax[i], self.ay[i], self.az[i]));
        let b = i.map(|i| DVec3::new(self.bx[i], self.by[i], self.bz[i]));
        kernel_lanes(p, a, [b[0] - a[0], b[1] - a[1]], i.map(|i| self.terms[i]), model)
    }

    /// Segment `i` as `(a, b, gamma, rc)`.
    pub fn get(&self, i: usize) -> (DVec3, DVec3, f64, f64) {
        (
            DVec3::new(self.ax[i], self.ay[i], self.az[i]),
            DVec3::new(self.bx[i], self.by[i], self.bz[i]),
            self.gamma[i],
            self.rc[i],
        )
    }
}

/// Velocity induced at `p` by all `segs` (the batched kernel: the same arithmetic as
/// [`segment_velocity`], summed in segment order).
pub fn induced_velocity(p: DVec3, segs: &Segments, model: CoreModel) -> DVec3 {
    let mut u = DVec3::ZERO;
    for i in 0..segs.terms.len() {
        let a = DVec3::new(segs.ax[i], segs.ay[i], segs.az[i]);
        let r0 = DVec3::new(segs.bx[i], segs.by[i], segs.bz[i]) - a;
        u += kernel(p, a, r0, segs.terms[i], model);
    }
    u
}

/// Velocity induced at `p` by the segments `range` of `segs` (the batched kernel on a
/// slice; the tree code's leaves).
#[inline]
pub fn induced_velocity_range(p: DVec3, segs: &Segments, range: std::ops::Range<usize>, model: CoreModel) -> DVec3 {
    let mut u = DVec3::ZERO;
    for i in range {
        let a = DVec3::new(segs.ax[i], segs.ay[i], segs.az[i]);
        let r0 = DVec3::new(segs.bx[i], segs.by[i], segs.bz[i]) - a;
        u += kernel(p, a, r0, segs.terms[i], model);
    }
    u
}

/// Velocities induced at many points (adds into `out`, which must be as long as `points`).
pub fn induced_velocity_many(points: &[DVec3], segs: &Segments, model: CoreModel, out: &mut [DVec3]) {
    assert_eq!(points.len(), out.len());
    for (p, o) in points.iter().zip(out.iter_mut()) {
        *o += induced_velocity(*p, segs, model);
    }
}

/// Segment `i` of `segs` as the chord kernels use it: start, `b − a`, its constants, and
/// whether it is far from the mid-chord point `mid`: every point of it beyond `√far2`
/// (the distance to its nearest point, so a long merged far-wake filament deep below the
/// blade counts as far).
#[inline(always)]
fn chord_segment(segs: &Segments, i: usize, mid: DVec3, far2: f64) -> (DVec3, DVec3, SegmentTerms, bool) {
    let a = DVec3::new(segs.ax[i], segs.ay[i], segs.az[i]);
    let b = DVec3::new(segs.bx[i], segs.by[i], segs.bz[i]);
    let t = segs.terms[i];
    let r0 = b - a;
    let s = ((mid - a).dot(r0) * t.inv_l2).clamp(0.0, 1.0);
    let is_far = (mid - (a + r0 * s)).length_squared() > far2;
    (a, r0, t, is_far)
}

/// [`induced_on_chord`] segment by segment: `out[s · xi.len() + k]` is set to the velocity
/// that segment `s` alone induces at probe `k` (far segments: linear between `ξ = ±1/2`,
/// as there). Summed over `s` it is `induced_on_chord`'s result up to rounding; the
/// solver's influence kernels are built from it.
pub fn induced_on_chord_each(
    mid: DVec3,
    half_chord: DVec3,
    xi: &[f64],
    segs: &Segments,
    model: CoreModel,
    far: f64,
    out: &mut [DVec3],
) {
    let nc = xi.len();
    assert_eq!(out.len(), segs.len() * nc);
    let far2 = far * far;
    let p_lo = mid - half_chord * 0.5;
    let p_hi = mid + half_chord * 0.5;
    for (i, o) in out.chunks_exact_mut(nc).enumerate() {
        let (a, r0, t, is_far) = chord_segment(segs, i, mid, far2);
        if is_far {
            let [u_lo, u_hi] = kernel_pair([p_lo, p_hi], a, r0, t, model);
            for (ok, &x) in o.iter_mut().zip(xi) {
                *ok = u_lo * (0.5 - x) + u_hi * (0.5 + x);
            }
        } else {
            let mut pairs = o.chunks_exact_mut(2).zip(xi.chunks_exact(2));
            for (ok, x) in &mut pairs {
                let u = kernel_pair([mid + half_chord * x[0], mid + half_chord * x[1]], a, r0, t, model);
                ok.copy_from_slice(&u);
            }
            if nc % 2 == 1 {
                out_last(o, xi, |x| kernel(mid + half_chord * x, a, r0, t, model));
            }
        }
    }
}

/// Sets the last of `o` to `f` of the last of `xi` (an odd probe count's unpaired probe).
fn out_last(o: &mut [DVec3], xi: &[f64], f: impl Fn(f64) -> DVec3) {
    if let (Some(ok), Some(&x)) = (o.last_mut(), xi.last()) {
        *ok = f(x);
    }
}

/// Velocities induced by `segs` at chord probes `probes[k] = mid + xi[k] · half_chord`
/// (`half_chord` = b t̂), adding into `out[k]`. Segments farther than `far` (m) from the
/// mid-chord point (their nearest point) vary slowly along the chord: they
/// are evaluated at `ξ = ±1/2` only and interpolated linearly, which errs by
/// `O((b/d)²)` of their contribution (< 1% at `d = 3c`); nearer ones are evaluated at every
/// probe. Sums run in segment order, so the result is deterministic.
pub fn induced_on_chord(
    mid: DVec3,
    half_chord: DVec3,
    xi: &[f64],
    segs: &Segments,
    model: CoreModel,
    far: f64,
    out: &mut [DVec3],
) {
    let far2 = far * far;
    let p_lo = mid - half_chord * 0.5;
    let p_hi = mid + half_chord * 0.5;
    let mut u_lo = DVec3::ZERO;
    let mut u_hi = DVec3::ZERO;
    for i in 0..segs.terms.len() {
        let (a, r0, t, is_far) = chord_segment(segs, i, mid, far2);
        if is_far {
            u_lo += kernel(p_lo, a, r0, t, model);
            u_hi += kernel(p_hi, a, r0, t, model);
        } else {
            for (k, &x) in xi.iter().enumerate() {
                out[k] += kernel(mid + half_chord * x, a, r0, t, model);
            }
        }
    }
    for (k, &x) in xi.iter().enumerate() {
        out[k] += u_lo * (0.5 - x) + u_hi * (0.5 + x);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (xorshift64*), uniform in [-1, 1).
    struct Lcg(u64);
    impl Lcg {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(2_685_821_657_736_338_717) >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        }
        fn vec(&mut self) -> DVec3 {
            DVec3::new(self.next(), self.next(), self.next())
        }
    }

    /// The two-lane kernel gives every lane the scalar kernel's bits, for every core model,
    /// at points anywhere, on the segment's line, at its ends, for segments of no length
    /// and cores of no radius (the singular cut-off). Expected: bit-equal (to_bits).
    #[test]
    fn kernel_pair_is_kernel() {
        let mut rng = Lcg(0x9e37_79b9_7f4a_7c15);
        let models = [CoreModel::None, CoreModel::Rankine, CoreModel::Vatistas, CoreModel::LambOseen];
        let mut checked = 0;
        for case in 0..4000 {
            let a = [rng.vec(), rng.vec()];
            let mut b = [rng.vec(), rng.vec()];
            if case % 17 == 0 {
                b[1] = a[1];
            }
            let mut p = [rng.vec() * 2.0, rng.vec() * 2.0];
            match case % 7 {
                0 => p[0] = a[0] + (b[0] - a[0]) * rng.next(),
                1 => p[1] = a[1],
                2 => p[0] = b[0],
                3 => p[1] = a[1] + (b[1] - a[1]) * (2.0 + rng.next()),
                _ => {}
            }
            let rc = if case % 5 == 0 { 0.0 } else { 0.1 * (1.0 + rng.next()) };
            let g = rng.next() * 10.0;
            let r0 = [b[0] - a[0], b[1] - a[1]];
            let t = [segment_terms(r0[0], g, rc), segment_terms(r0[1], -g, 2.0 * rc)];
            for model in models {
                let pair = kernel_lanes(p, a, r0, t, model);
                let same = kernel_pair(p, a[0], r0[0], t[0], model);
                for l in 0..2 {
                    let want = kernel(p[l], a[l], r0[l], t[l], model);
                    assert_eq!(
                        pair[l].to_array().map(f64::to_bits),
                        want.to_array().map(f64::to_bits),
                        "{case} {model:?} lane {l}"
                    );
                    let want0 = kernel(p[l], a[0], r0[0], t[0], model);
                    assert_eq!(
                        same[l].to_array().map(f64::to_bits),
                        want0.to_array().map(f64::to_bits),
                        "{case} {model:?}"
                    );
                    checked += 1;
                }
            }
        }
        assert_eq!(checked, 4000 * 4 * 2);
    }
}
