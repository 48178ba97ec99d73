//! How a lifting line samples filaments at its chord probes (module docs of `solver`, *What
//! induces what*): the known wake's sum ([`sample_known`]), the same filament by filament
//! for the influence kernels ([`sample_each`]) and the new row's influence matrix
//! ([`new_row_influence`]). Free functions of a [`LineProbes`], a small struct of plain
//! arrays (the pose, the probe points, the sections' speeds and semichords, the images and
//! the model's [`WakeSampling`]); no solver state.
//!
//! Sampled as the model's [`WakeSampling`] says: the shed filaments of blade 0 and of the
//! other blades each only where their field is set, the same rule in all three functions
//! so that the kernel path and the direct path sum the same filaments.

use super::field::{on_images, OWN_CORE};
use super::near_vortex::SurfaceFilter;
use super::sampling::WakeSampling;
use super::{BladePose, BladeRing, FAR_FIELD_CHORDS};
use crate::wake::biot_savart::{self, CoreModel, Segments};
use crate::wake::lattice::{Cores, ShedLine};
use glam::{DMat3, DVec3};

/// Blade 0 as a lifting line samples the wake at one instant.
#[derive(Clone, Copy)]
pub(super) struct LineProbes<'a> {
    pub pose: &'a BladePose,
    /// The probe points of every section, section-major ([`probe_points`]).
    pub pts: &'a [DVec3],
    /// The lifting-line point of every section ([`BladePose::line_points`]).
    pub line: &'a [DVec3],
    /// The probes' chord positions `ξ`.
    pub xi: &'a [f64],
    /// Semichord `b` (m) and undisturbed speed `V` (m/s) per section.
    pub semichord: &'a [f64],
    pub speed: &'a [f64],
    /// The blades' rotations (the identity first).
    pub images: &'a [DMat3],
    /// The core model of the other blades' filaments.
    pub core_model: CoreModel,
    pub sampling: WakeSampling,
    /// The lifting-surface filter of the other blades' field, where the sampling asks for
    /// it and there are other blades ([`WakeSampling::surface_response`]).
    pub filter: Option<&'a SurfaceFilter>,
}

/// The probe points of every section in `pose` (semichords `semichord`, probes at `xi`),
/// section-major.
pub(super) fn probe_points(pose: &BladePose, semichord: &[f64], xi: &[f64]) -> Vec<DVec3> {
    let mut pts = Vec::with_capacity(semichord.len() * xi.len());
    for (j, &b) in semichord.iter().enumerate() {
        for &x in xi {
            pts.push(pose.mid[j] + pose.t_hat[j] * (x * b));
        }
    }
    pts
}

impl LineProbes<'_> {
    fn sections(&self) -> usize {
        self.semichord.len()
    }

    /// The distance (m) beyond which a filament's velocity along a chord is taken linear
    /// ([`FAR_FIELD_CHORDS`] of the largest chord); with one or two probes the linear
    /// path saves nothing (it evaluates two points), so every filament is near.
    fn far_field(&self) -> f64 {
        if self.xi.len() <= 2 {
            return f64::INFINITY;
        }
        FAR_FIELD_CHORDS * 2.0 * self.semichord.iter().fold(0.0f64, |a, &b| a.max(b))
    }

    /// The core models a shed filament is seen with by blade 0 and by the other blades,
    /// `None` where the model does not sample that class.
    fn shed_cores(&self) -> (Option<CoreModel>, Option<CoreModel>) {
        (self.sampling.own_shed.then_some(OWN_CORE), self.sampling.other_shed.then_some(self.core_model))
    }
}

/// Adds to `w[j·nc + k]` the dimensionless normal velocity at probe `(j, k)` induced by
/// blade 0's wake filaments `trailed` and `shed` on every blade: its own trailed filaments
/// sampled on its lifting line, the other blades' along the chord (far ones linear), and
/// the shed filaments at the probes of the blades the sampling keeps; the other blades'
/// share through `at.filter` where there is one.
pub(super) fn sample_known(at: &LineProbes, trailed: &Segments, shed: &Segments, w: &mut [f64]) {
    let (pose, nc) = (at.pose, at.xi.len());
    let cm = at.core_model;
    let far = at.far_field();
    let (own_shed, other_shed) = at.shed_cores();
    let mut on_chord = vec![DVec3::ZERO; nc];
    // The other blades' share, where it is filtered, summed apart and filtered at the end.
    let mut others = at.filter.map(|_| vec![0.0; w.len()]);
    for j in 0..at.sections() {
        let v = at.speed[j];
        let own =
            if trailed.is_empty() { DVec3::ZERO } else { biot_savart::induced_velocity(at.line[j], trailed, OWN_CORE) };
        let half = pose.t_hat[j] * at.semichord[j];
        for k in 0..nc {
            let mut u = own;
            if !shed.is_empty() {
                let p = at.pts[j * nc + k];
                let induced = |y: DVec3, c| biot_savart::induced_velocity(y, shed, c);
                match others.as_mut() {
                    None => u += on_images(at.images, p, own_shed, other_shed, induced),
                    Some(o) => {
                        u += on_images(at.images, p, own_shed, None, induced);
                        o[j * nc + k] += on_images(at.images, p, None, other_shed, induced).dot(pose.n_hat[j]) / v;
                    }
                }
            }
            w[j * nc + k] += u.dot(pose.n_hat[j]) / v;
        }
        if trailed.is_empty() {
            continue;
        }
        let to = others.as_deref_mut().unwrap_or(&mut *w);
        for r in &at.images[1..] {
            on_chord.iter_mut().for_each(|u| *u = DVec3::ZERO);
            let rt = r.transpose();
            biot_savart::induced_on_chord(rt * pose.mid[j], rt * half, at.xi, trailed, cm, far, &mut on_chord);
            for k in 0..nc {
                to[j * nc + k] += (*r * on_chord[k]).dot(pose.n_hat[j]) / v;
            }
        }
    }
    if let (Some(f), Some(o)) = (at.filter, others) {
        f.add_filtered(nc, &o, w);
    }
}

/// The velocity at `p` of section `j`'s shed filament of strength `g` (along
/// `W_{·,j} → W_{·,j+1}`) laid on Theodorsen's planar wake `distance` metres behind the
/// trailing edge: the infinite line through the trailing edge's mid-point moved by
/// `distance` along the section's undisturbed flow `t̂`, along the trailing edge. It is
/// what `C(k)` holds of that filament (a 2D point vortex on the wake's plane), seen as the
/// own lattice is, without a core.
fn planar_image(pose: &BladePose, j: usize, g: f64, distance: f64, p: DVec3) -> DVec3 {
    let (a, b) = (pose.te[j], pose.te[j + 1]);
    let c = 0.5 * (a + b) + pose.t_hat[j] * distance;
    biot_savart::line_velocity(p, c, (b - a).normalize(), g)
}

/// Subtracts from `w[j·nc + k]` what blade 0's own shed `lines` (the lattice's
/// [`crate::wake::lattice::WakeLattice::shed_lines`], time step `dt`) induce at probe
/// `(j, k)` laid on section `j`'s planar wake ([`planar_image`]: section `j`'s filaments
/// only, each `V_j · age · dt` behind the trailing edge), where the sampling says so
/// ([`WakeSampling::less_planar`]). With [`sample_known`]'s sum of the lattice's own shed
/// filaments, the blade then sees the own shed wake less what `C(k)` already holds.
pub(super) fn less_planar_shed(at: &LineProbes, lines: &[ShedLine], dt: f64, w: &mut [f64]) {
    if !at.sampling.less_planar() {
        return;
    }
    let (pose, nc) = (at.pose, at.xi.len());
    for line in lines {
        for (j, &g) in line.strength.iter().enumerate() {
            if g == 0.0 {
                continue;
            }
            let distance = at.speed[j] * line.age as f64 * dt;
            for k in 0..nc {
                let u = planar_image(pose, j, g, distance, at.pts[j * nc + k]);
                w[j * nc + k] -= u.dot(pose.n_hat[j]) / at.speed[j];
            }
        }
    }
}

/// [`sample_known`] filament by filament: column `s` of the result (`n N_C` values,
/// `[s · n N_C + j · N_C + k]`) is what segment `s` of `segs` alone adds at probe `(j, k)`,
/// sampled as a trailed filament (`shed = false`) or a shed one. The influence kernels are
/// built from these columns.
pub(super) fn sample_each(at: &LineProbes, segs: &Segments, shed: bool) -> Vec<f64> {
    let Some((distinct, of)) = distinct_runs(segs) else {
        return sample_each_direct(at, segs, shed);
    };
    // A column depends on its own filament only, so equal filaments have equal columns.
    let np = at.sections() * at.xi.len();
    let cols = sample_each_direct(at, &distinct, shed);
    let mut out = Vec::with_capacity(segs.len() * np);
    for &d in &of {
        out.extend_from_slice(&cols[d * np..(d + 1) * np]);
    }
    out
}

/// The filaments of `segs` with every run of consecutive equal ones (both ends, the
/// circulation and the core radius) kept once, and for each filament the index of its
/// run; `None` when no two neighbours are equal. A rolled-up wake's far rows lay every
/// trailed filament of a band on one line and the shed filaments inside a band at one
/// point (the relaxed wake's bands, `crate::wake::model::RelaxedWake`): a row of `2n + 1`
/// filaments has about ten distinct ones.
fn distinct_runs(segs: &Segments) -> Option<(Segments, Vec<usize>)> {
    let same_as_before = |s: usize| s > 0 && segs.get(s) == segs.get(s - 1);
    if !(1..segs.len()).any(same_as_before) {
        return None;
    }
    let mut distinct = Segments::with_capacity(segs.len());
    let mut of = Vec::with_capacity(segs.len());
    for s in 0..segs.len() {
        if !same_as_before(s) {
            let (a, b, g, rc) = segs.get(s);
            distinct.push(a, b, g, rc);
        }
        of.push(distinct.len() - 1);
    }
    Some((distinct, of))
}

/// [`sample_each`] filament by filament, every one evaluated.
fn sample_each_direct(at: &LineProbes, segs: &Segments, shed: bool) -> Vec<f64> {
    let (pose, nc) = (at.pose, at.xi.len());
    let np = at.sections() * nc;
    let far = at.far_field();
    let (own_shed, other_shed) = at.shed_cores();
    let mut out = vec![0.0; segs.len() * np];
    // The other blades' share of every column, where it is filtered, apart, probe-major
    // (`[(j·nc + k)·S + s]`, S filaments) for the filter's column-wise product.
    let ns = segs.len();
    let mut apart = at.filter.map(|_| vec![0.0; ns * np]);
    let mut buf = vec![DVec3::ZERO; segs.len() * nc];
    // A shed filament's probes as every other blade sees them (`R_bᵀ x`, the points
    // `on_images` turns), turned once for all the filaments.
    let others = &at.images[1..];
    let mut turned = vec![DVec3::ZERO; if shed && other_shed.is_some() { nc * others.len() } else { 0 }];
    for j in 0..at.sections() {
        let v = at.speed[j];
        let nh = pose.n_hat[j];
        if !turned.is_empty() {
            for k in 0..nc {
                for (t, r) in turned[k * others.len()..(k + 1) * others.len()].iter_mut().zip(others) {
                    *t = r.transpose() * at.pts[j * nc + k];
                }
            }
        }
        if shed {
            // `on_images` of each filament alone, in its order (blade 0, then the others),
            // two probes at a time: the own share and the others' (summed into the own
            // unless they are filtered).
            let no = others.len();
            let split = apart.is_some();
            let on_images_pair = |s: usize, k: [usize; 2]| -> ([DVec3; 2], [DVec3; 2]) {
                let p = k.map(|k| at.pts[j * nc + k]);
                let own = own_shed.map_or([DVec3::ZERO; 2], |c| segs.velocity_pair([s, s], p, c));
                let mut u = if split { [DVec3::ZERO; 2] } else { own };
                if let Some(c) = other_shed {
                    for (b, r) in others.iter().enumerate() {
                        let w = segs.velocity_pair([s, s], k.map(|k| turned[k * no + b]), c);
                        u[0] += *r * w[0];
                        u[1] += *r * w[1];
                    }
                }
                if split {
                    (own, u)
                } else {
                    (u, [DVec3::ZERO; 2])
                }
            };
            for s in 0..segs.len() {
                for k in (0..nc).step_by(2) {
                    let (u, o) = on_images_pair(s, [k, (k + 1).min(nc - 1)]);
                    let col = &mut out[s * np + j * nc..s * np + (j + 1) * nc];
                    col[k] += u[0].dot(nh) / v;
                    if k + 1 < nc {
                        col[k + 1] += u[1].dot(nh) / v;
                    }
                    if let Some(a) = apart.as_mut() {
                        a[(j * nc + k) * ns + s] += o[0].dot(nh) / v;
                        if k + 1 < nc {
                            a[(j * nc + k + 1) * ns + s] += o[1].dot(nh) / v;
                        }
                    }
                }
            }
            continue;
        }
        // Blade 0's own trailed filaments on its lifting line, two filaments at a time.
        for s in (0..segs.len()).step_by(2) {
            let pair = [s, (s + 1).min(segs.len() - 1)];
            let u = segs.velocity_pair(pair, [at.line[j]; 2], OWN_CORE);
            for (l, &s) in pair.iter().enumerate().take(if s + 1 < segs.len() { 2 } else { 1 }) {
                let own = u[l].dot(nh) / v;
                out[s * np + j * nc..s * np + (j + 1) * nc].iter_mut().for_each(|o| *o += own);
            }
        }
        let half = pose.t_hat[j] * at.semichord[j];
        for r in &at.images[1..] {
            let rt = r.transpose();
            biot_savart::induced_on_chord_each(rt * pose.mid[j], rt * half, at.xi, segs, at.core_model, far, &mut buf);
            for s in 0..ns {
                for k in 0..nc {
                    let u = (*r * buf[s * nc + k]).dot(nh) / v;
                    match apart.as_mut() {
                        None => out[s * np + j * nc + k] += u,
                        Some(a) => a[(j * nc + k) * ns + s] += u,
                    }
                }
            }
        }
    }
    if let (Some(f), Some(a)) = (at.filter, apart) {
        f.add_filtered_columns(nc, ns, &a, &mut out);
    }
    out
}

/// `T[(j,k), m]` of the panel between rows `ahead` and `last` whose trailed filaments are
/// `age` steps old (radii from `cores`): a unit trailed filament at every node, then
/// `T[., m] = t[m + 1] − t[m]`.
pub(super) fn unit_trailed_kernel(
    at: &LineProbes,
    cores: &Cores,
    ahead: &[DVec3],
    last: &[DVec3],
    age: f64,
    other: Option<Laying<'_>>,
) -> Vec<f64> {
    let n = at.sections();
    let np = n * at.xi.len();
    let mut nodes = Segments::with_capacity(n + 1);
    for (k, (&a, &b)) in ahead.iter().zip(last).enumerate() {
        nodes.push(a, b, 1.0, cores.trailed(k, age));
    }
    let moved = other.map(|o| o.moved(&mut nodes, n + 1, |k| (o.ahead[k], o.last[k]), |k| cores.trailed(k, age)));
    let mut cols = sample_each(at, &nodes, false);
    if let (Some(o), Some(moved)) = (other, moved) {
        o.blend(&mut cols, &moved, np);
    }
    let mut t = Vec::with_capacity(np * n);
    for m in 0..n {
        t.extend(cols[(m + 1) * np..(m + 2) * np].iter().zip(&cols[m * np..(m + 1) * np]).map(|(a, b)| a - b));
    }
    t
}

/// A wake row's second laying, for the kernels of a lattice laid twice
/// ([`crate::wake::lattice::WakeLattice::share`]): the panel's rows on it (`ahead`,
/// `last`; a shed line reads `last`) and the share of the strength carried there.
#[derive(Clone, Copy)]
pub(super) struct Laying<'a> {
    pub ahead: &'a [DVec3],
    pub last: &'a [DVec3],
    pub share: f64,
}

impl Laying<'_> {
    /// Appends to `segs` (the first `count` of them unit filaments, filament `i` laid here
    /// at `ends(i)`, core `core(i)`) the filaments this laying puts elsewhere; returns
    /// `(i, index appended)` for each.
    fn moved(
        &self,
        segs: &mut Segments,
        count: usize,
        ends: impl Fn(usize) -> (DVec3, DVec3),
        core: impl Fn(usize) -> f64,
    ) -> Vec<(usize, usize)> {
        let mut moved = Vec::new();
        for i in 0..count {
            let (a, b, _, _) = segs.get(i);
            let (a2, b2) = ends(i);
            if (a2, b2) != (a, b) {
                moved.push((i, segs.len()));
                segs.push(a2, b2, 1.0, core(i));
            }
        }
        moved
    }

    /// Column `i` of `cols` (`np` values each) becomes `(1 − s)` of itself plus `s` of the
    /// column of its filament on this laying, for each `(i, j)` of `moved`; the appended
    /// columns are dropped.
    fn blend(&self, cols: &mut Vec<f64>, moved: &[(usize, usize)], np: usize) {
        let s = self.share;
        for &(i, j) in moved {
            for p in 0..np {
                cols[i * np + p] = (1.0 - s) * cols[i * np + p] + s * cols[j * np + p];
            }
        }
        if let Some(&(_, first)) = moved.first() {
            cols.truncate(first * np);
        }
    }
}

/// `S[(j,k), m]`: the normal velocity of a unit shed filament `row_m → row_{m+1}`, `age`
/// steps old (time step `dt`), less, where the sampling says so, its planar image at
/// section `m`'s own probes (`m = j`): [`less_planar_shed`] of a unit line of that age,
/// folded into the kernel, so that the kernel path subtracts the images of the built
/// groups at no cost per step. With `other`, the row laid twice: the line on both
/// layings, shared ([`Laying`]; its `last` is the row).
pub(super) fn unit_shed_kernel(
    at: &LineProbes,
    cores: &Cores,
    row: &[DVec3],
    age: f64,
    dt: f64,
    other: Option<Laying<'_>>,
) -> Vec<f64> {
    let mut segs = Segments::with_capacity(row.len() - 1);
    for (j, w) in row.windows(2).enumerate() {
        segs.push(w[0], w[1], 1.0, cores.shed(j, age));
    }
    let n = row.len() - 1;
    let moved = other.map(|o| o.moved(&mut segs, n, |j| (o.last[j], o.last[j + 1]), |j| cores.shed(j, age)));
    let mut s = sample_each(at, &segs, true);
    if let (Some(o), Some(moved)) = (other, moved) {
        o.blend(&mut s, &moved, at.sections() * at.xi.len());
    }
    if at.sampling.less_planar() {
        let (pose, nc) = (at.pose, at.xi.len());
        let np = at.sections() * nc;
        for j in 0..at.sections() {
            let distance = at.speed[j] * age * dt;
            for k in 0..nc {
                let u = planar_image(pose, j, 1.0, distance, at.pts[j * nc + k]);
                s[j * np + j * nc + k] -= u.dot(pose.n_hat[j]) / at.speed[j];
            }
        }
    }
    s
}

/// `a` (laid out `[p·n + m]`) plus a trailed kernel `t` (laid out `[m·np + p]`).
pub(super) fn with_near_panel(a: &[f64], t: &[f64], np: usize, n: usize) -> Vec<f64> {
    let mut out = a.to_vec();
    for m in 0..n {
        for p in 0..np {
            out[p * n + m] += t[m * np + p];
        }
    }
    out
}

/// Phase 3: `a[(j,k)·n + m]`, the dimensionless normal velocity at probe `(j,k)` per unit
/// `Γ_m`, from the filaments that carry `Γ_m` this step: the blade ring's chordwise sides
/// (own blade: sampled on the lifting line), the other blades' bound vortices and sides,
/// and the newest shed vortex on the trailing edge of every blade whose shed filaments the
/// sampling keeps. It depends on the pose alone (kept with the kernels when the pose turns
/// rigidly). Ring filaments take `r₀` of their node (sides) or section (bound, edge).
pub(super) fn new_row_influence(at: &LineProbes, cores: &Cores) -> Vec<f64> {
    let (pose, n, nc) = (at.pose, at.sections(), at.xi.len());
    let cm = at.core_model;
    let unit = |p: DVec3, (a, b): (DVec3, DVec3), rc: f64| biot_savart::segment_velocity(p, a, b, 1.0, cm, rc);
    let sides_with = |p: DVec3, m: usize, core: CoreModel| {
        let [left, right] = BladeRing::sides(pose, m);
        let unit = |(a, b): (DVec3, DVec3), rc: f64| biot_savart::segment_velocity(p, a, b, 1.0, core, rc);
        unit(left, cores.node[m]) + unit(right, cores.node[m + 1])
    };
    let mut a = vec![0.0; n * nc * n];
    for j in 0..n {
        let nh = pose.n_hat[j];
        let v = at.speed[j];
        for m in 0..n {
            let own = sides_with(at.line[j], m, OWN_CORE);
            for k in 0..nc {
                let p = at.pts[j * nc + k];
                let mut u = own;
                for (b, r) in at.images.iter().enumerate() {
                    let lp = r.transpose() * p;
                    let mut ub = DVec3::ZERO;
                    if b > 0 {
                        ub += sides_with(lp, m, cm);
                        ub += unit(lp, BladeRing::bound(pose, m), cores.section[m]);
                    }
                    if at.sampling.shed_on(b) {
                        // Newest shed vortex: −Γ_m along W_0 (m → m+1); the own blade's
                        // singular, less its planar image where the sampling says so.
                        let (ta, tb) = BladeRing::trailing_edge(pose, m);
                        let core = if b == 0 { OWN_CORE } else { cm };
                        ub += biot_savart::segment_velocity(lp, ta, tb, 1.0, core, cores.section[m]);
                        if b == 0 && m == j && at.sampling.less_planar() {
                            ub -= planar_image(pose, m, -1.0, 0.0, lp);
                        }
                    }
                    u += *r * ub;
                }
                a[(j * nc + k) * n + m] = u.dot(nh) / v;
            }
        }
    }
    a
}
