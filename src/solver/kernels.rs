//! Influence kernels of a rigid wake: phases 2 and 3 of the step as small matrix-vector
//! products instead of Biot-Savart sums over the lattice.
//!
//! ## Why it is exact
//!
//! With a prescribed wake laid by age ([`RigidWake`]) on a system whose pose turns rigidly
//! at the same rate (a rotor; a wing, at rate 0), every wake row of a given age sits at
//! the same place relative to the blade, and pitch or flap never move the lattice (it
//! stays on the undisturbed-flow surface). The known wake's normal velocity at the probes
//! is then linear in the rows' ring strengths with coefficients that depend on age only:
//!
//! `w_old = Σ_b T_b G_b  (+ Σ_b S_b (G_{b+1} − G_b) + S_te G_0 for LL)`
//!
//! with `G_b` the ring strengths of row group `b` (the far-wake groups of
//! [`crate::wake::lattice::groups`], single rows in the near wake) and
//!
//! * `T_b[(j,k), m]`: the normal velocity at probe `(j,k)` of the two trailed filaments of
//!   group `b`'s panel `m` at unit ring strength (`+1` at node `m+1`, `−1` at node `m`:
//!   [`crate::wake::lattice::trailed_strength`]);
//! * `S_b[(j,k), m]`: the normal velocity of a unit shed filament on the last row of group
//!   `b` at section `m` (`S_te` on the trailing edge), on the blades whose shed filaments
//!   the model samples ([`super::WakeSampling`]: every blade for LL and USLL); while the wake is
//!   whole the oldest group's also carries the starting vortex, `−G` of that group.
//!
//! Each kernel column is what one filament adds in [`super::influence::sample_each`], which samples exactly
//! as [`super::influence::sample_known`] (the direct path's sum over the whole lattice)
//! does, filament by filament, so the two paths differ only in summation order (the test
//! `solver_kernels_equal_direct`). The kernels depend on the
//! wake's epoch only: they are rebuilt when the wake is laid again (a rotor's inflow update,
//! once per revolution), group by group as the wake grows into them. A group that is cut
//! short (the oldest, while the wake grows or when the rows kept do not fill it) is summed
//! directly: a few dozen filaments.
//!
//! The new-row influence `a` depends on the pose alone and is kept with the kernels.
//!
//! The kernels are free functions of [`LineProbes`] (plain arrays of the pose and the
//! sections) and the lattice; they hold no solver state.
//!
//! Stored and applied regrouped by the strength they multiply: `C_b = T_b + S_{b−1} − S_b`
//! carries every filament of `G_b` ([`Kernels::influence`]), one product per group.
//!
//! Cost per step: `Σ_b (n N_C) × n` multiply-adds (USLL `bo105-hover`: 279 groups × 120 ×
//! 30 ≈ 1.0e6) against about 1.4e6 kernel evaluations of ~40 flops for the direct sums.
//! On a rolled-up wake (the relaxed free wake's bands) the far groups' columns are zero
//! but for a few rows ([`Kernel`]'s support) and their filaments coincide band by band
//! (built once per distinct filament, [`super::influence::sample_each`]): both exact, and
//! `bo105-hover`'s relaxed run takes about 0.6 of the time it took.

use super::influence::{
    less_planar_shed, new_row_influence, sample_known, unit_shed_kernel, unit_trailed_kernel, with_near_panel, Laying,
    LineProbes,
};
use super::Numerics;
use crate::wake::biot_savart::Segments;
use crate::wake::lattice::{group_size, Cores, ShedLine, WakeLattice};
use crate::wake::model::RigidWake;
use glam::DVec3;
use std::collections::VecDeque;
use std::ops::Range;

/// The kernels of one wake epoch, for the groups the wake has filled so far.
pub struct Kernels {
    /// The epoch of the wake they were built for.
    pub epoch: u64,
    /// The full row groups built (lattice indices), oldest last.
    groups: Vec<Range<usize>>,
    /// Per group, `T_b`, `n` columns of `n N_C` (column `m`: unit ring strength at section
    /// `m`), for a model that samples no shed filament (the others keep `combined`).
    trailed: Vec<Kernel>,
    /// `[S_te, S_0, S_1, …]` (`S_b` on the last row of group `b`), stored like `T_b`, for a
    /// model that samples shed filaments; empty otherwise.
    shed: Vec<Kernel>,
    /// For a model that samples shed filaments, per built group `b` the combined kernel
    /// `C_b = T_b + S_{b−1} − S_b` (`S_{−1}` = `S_te`; without `T_0` where the near panel
    /// is implicit): every filament that carries `G_b`, so that a step costs one product
    /// per group, not two (see [`Self::influence`]).
    combined: Vec<Kernel>,
    /// The new-row influence `a` (see [`new_row_influence`]).
    pub new_row: Vec<f64>,
    /// For a model with an implicit near wake ([`super::WakeSampling::implicit_near_wake`]): `a`
    /// plus the near panel's trailed kernel `T_0`, once group 0 is built.
    pub near: Option<Vec<f64>>,
    /// `T_b` of the next groups to build, computed already ([`steady_known`]), oldest last;
    /// [`Self::extend`] takes them instead of evaluating them again.
    pending: VecDeque<Vec<f64>>,
}

/// A kernel stored column by column (`n` columns of `n N_C`), with the rows of each column
/// outside which it is exactly zero.
///
/// A rolled-up wake's far rows (the relaxed wake's band vortices, every node of a band on
/// one line) carry most of their columns as zeros: the unit ring strength at a section
/// inside a band is two coincident trailed filaments of opposite sign and a shed filament
/// of no length, so its column is zero but for its own section's probes (the planar
/// image, [`unit_shed_kernel`]). The product skips the zeros.
struct Kernel {
    values: Vec<f64>,
    support: Vec<Range<usize>>,
}

impl Kernel {
    /// The kernel of `values` (columns of `rows` values), each column's support found.
    fn new(values: Vec<f64>, rows: usize) -> Self {
        let support = values
            .chunks_exact(rows.max(1))
            .map(|column| match column.iter().position(|&k| k != 0.0) {
                Some(lo) => lo..rows - column.iter().rev().position(|&k| k != 0.0).unwrap_or(0),
                None => 0..0,
            })
            .collect();
        Kernel { values, support }
    }
}

/// `w += K g` (`g.len()` columns of `w.len()`): the inner loop runs down a column into
/// independent sums, which vectorizes without reordering any sum, so every target adds in
/// the same order. The zeros outside a column's support are skipped: `w` starts at `+0`
/// and never holds `−0` (a sum of finite values is `−0` only when both are), so adding
/// `k g = ±0` leaves it unchanged, and the skip is exact.
fn add_product(kernel: &Kernel, g: &[f64], w: &mut [f64]) {
    let columns = kernel.values.chunks_exact(w.len()).zip(&kernel.support);
    for ((column, support), &gm) in columns.zip(g) {
        for (wp, k) in w[support.clone()].iter_mut().zip(&column[support.clone()]) {
            *wp += k * gm;
        }
    }
}

/// A rigid wake's second laying ([`RigidWake::alternate`]) with its rows ahead and last,
/// laid as the kernels lay the first one's.
struct AltRows {
    share: f64,
    rigid: RigidWake,
    ahead: Vec<DVec3>,
    last: Vec<DVec3>,
}

impl AltRows {
    /// `rigid`'s second laying, if it has one, its rows ahead laid at age `start` (the
    /// trailing edge `te` at 0).
    fn of(rigid: &RigidWake, te: &[DVec3], start: usize, dt: f64) -> Option<Self> {
        let (share, rigid) = rigid.alternate()?;
        let mut ahead = te.to_vec();
        if start > 0 {
            rigid.lay_row(te, start, start, dt, &mut ahead);
        }
        Some(AltRows { share, rigid, ahead, last: vec![DVec3::ZERO; te.len()] })
    }

    /// Lays the row of age `end` into `last`.
    fn lay_last(&mut self, te: &[DVec3], end: usize, dt: f64) {
        self.rigid.lay_row(te, end, end, dt, &mut self.last);
    }

    fn laying(&self) -> Laying<'_> {
        Laying { ahead: &self.ahead, last: &self.last, share: self.share }
    }

    /// The row laid last becomes the one ahead.
    fn advance(&mut self) {
        std::mem::swap(&mut self.ahead, &mut self.last);
    }
}

/// The known wake's samples per unit ring strength when every row of a developed wake
/// (no starting vortex) of `rows` rows carries the same strengths: `n` columns of
/// `n N_C`, column `m` at unit strength on section `m` on every row. What
/// [`Kernels::influence`] sums over the groups at equal `G_b = G` telescopes: each group's
/// `C_b = T_b + S_{b−1} − S_b`, plus the oldest group's `S_b` where there is no starting
/// vortex, sum to `Σ_b T_b + S_te` (with an implicit near panel `T_0` moves into the new
/// row's `a`: here it is kept in the sum, to be added to the plain new-row influence). So
/// the steady state needs the trailed kernels of every group (the oldest one cut short
/// where the rows do not fill it) and the trailing edge's shed kernel, not the groups'
/// shed kernels: about half a build's evaluations for USLL and LL. Equal to the kernels'
/// sum to rounding (`steady_start` tests the fixed point it gives against the march).
///
/// `kernels` are fresh ([`Kernels::new`] for the same blade, wake and epoch): their `S_te`
/// starts the sum, and they keep the full groups' `T_b` for their own [`Kernels::extend`]
/// (the march that follows a steady start builds only the groups' shed kernels; the
/// same `T_b`, so the same bits as building them there).
pub(super) fn steady_known(
    kernels: &mut Kernels,
    at: &LineProbes,
    num: &Numerics,
    rigid: &RigidWake,
    rows: usize,
) -> Vec<f64> {
    let pose = at.pose;
    let np = at.semichord.len() * at.xi.len();
    let dt = num.dt;
    let mut sum = match kernels.shed.first() {
        Some(s_te) => s_te.values.clone(),
        None => vec![0.0; np * at.semichord.len()],
    };
    let keep = kernels.groups.is_empty() && kernels.pending.is_empty();
    let mut ahead = pose.te.clone();
    let mut last = vec![DVec3::ZERO; pose.te.len()];
    let mut alt = AltRows::of(rigid, &pose.te, 0, dt);
    for range in crate::wake::lattice::groups(rows.min(num.max_rows), num.merging) {
        rigid.lay_row(&pose.te, range.end, range.end, dt, &mut last);
        if let Some(a) = alt.as_mut() {
            a.lay_last(&pose.te, range.end, dt);
        }
        let age = 0.5 * (range.start + range.end) as f64;
        let t = unit_trailed_kernel(at, &num.cores, &ahead, &last, age, alt.as_ref().map(AltRows::laying));
        sum.iter_mut().zip(&t).for_each(|(s, t)| *s += t);
        if keep && range.len() == group_size(range.start, num.merging) {
            kernels.pending.push_back(t);
        }
        std::mem::swap(&mut ahead, &mut last);
        alt.as_mut().map(AltRows::advance);
    }
    sum
}

impl Kernels {
    /// Empty kernels of `rigid` for the blade sampled at `at`: the new-row influence and,
    /// for a model that samples shed filaments, the trailing edge's shed kernel.
    pub(super) fn new(at: &LineProbes, cores: &Cores, rigid: &RigidWake, dt: f64) -> Self {
        let shed = if at.sampling.samples_shed() {
            let np = at.semichord.len() * at.xi.len();
            vec![Kernel::new(unit_shed_kernel(at, cores, &at.pose.te, 0.0, dt, None), np)]
        } else {
            vec![]
        };
        Kernels {
            epoch: rigid.epoch,
            groups: Vec::new(),
            trailed: Vec::new(),
            shed,
            combined: Vec::new(),
            new_row: new_row_influence(at, cores),
            near: None,
            pending: VecDeque::new(),
        }
    }

    /// Builds the kernels of the full groups up to lattice row `rows` (exclusive) that
    /// are not built yet, for the blade sampled at `at` (lattice settings `num`).
    pub(super) fn extend(&mut self, at: &LineProbes, num: &Numerics, rigid: &RigidWake, rows: usize) {
        let pose = at.pose;
        let n = at.semichord.len();
        let np = n * at.xi.len();
        let dt = num.dt;
        // The panel's two rows as the wake model lays them (lattice row i: age i + 1); a
        // group's last row is the next group's first.
        let start = self.groups.last().map_or(0, |g| g.end);
        let mut ahead = pose.te.clone();
        if start > 0 {
            rigid.lay_row(&pose.te, start, start, dt, &mut ahead);
        }
        let mut last = vec![DVec3::ZERO; pose.te.len()];
        let mut alt = AltRows::of(rigid, &pose.te, start, dt);
        loop {
            let start = self.groups.last().map_or(0, |g| g.end);
            let end = start + group_size(start, num.merging);
            if end > rows.min(num.max_rows) {
                break;
            }
            rigid.lay_row(&pose.te, end, end, dt, &mut last);
            if let Some(a) = alt.as_mut() {
                a.lay_last(&pose.te, end, dt);
            }
            let laying = alt.as_ref().map(AltRows::laying);
            let t = match self.pending.pop_front() {
                Some(t) => t,
                None => unit_trailed_kernel(at, &num.cores, &ahead, &last, 0.5 * (start + end) as f64, laying),
            };
            if start == 0 && at.sampling.implicit_near_wake {
                self.near = Some(with_near_panel(&self.new_row, &t, np, n));
            }
            if at.sampling.samples_shed() {
                // T_b lives on in C_b only.
                let s_end = unit_shed_kernel(at, &num.cores, &last, end as f64, dt, laying);
                let s_start = &self.shed.last().expect("S_te is built first").values;
                let with_t = !(start == 0 && at.sampling.implicit_near_wake);
                let c = (0..t.len()).map(|i| if with_t { t[i] } else { 0.0 } + s_start[i] - s_end[i]).collect();
                self.combined.push(Kernel::new(c, np));
                self.shed.push(Kernel::new(s_end, np));
            } else {
                self.trailed.push(Kernel::new(t, np));
            }
            self.groups.push(start..end);
            std::mem::swap(&mut ahead, &mut last);
            alt.as_mut().map(AltRows::advance);
        }
    }

    /// Phase 2 by kernels: the known wake's `w_old` (as [`sample_known`] would sum it over
    /// `wake`) from the groups' ring strengths now; the filaments of groups not built yet
    /// are summed directly; blade 0's own shed lines are subtracted as laid on the planar
    /// wake ([`less_planar_shed`], as on the direct path), a run from rest `since_rest`
    /// steps ago with its dropped start's too ([`WakeLattice::dropped_start`]).
    pub(super) fn influence(
        &self,
        at: &LineProbes,
        num: &Numerics,
        wake: &WakeLattice,
        since_rest: Option<usize>,
    ) -> Vec<f64> {
        let np = at.semichord.len() * at.xi.len();
        let mut w = vec![0.0; np];
        let coarse = wake.coarse_rows(num.merging);
        let mut direct_trailed = Segments::default();
        let mut direct_shed = Segments::default();
        let mut direct_lines = Vec::new();
        if at.sampling.samples_shed() && !coarse.is_empty() {
            self.add_combined(
                at,
                &num.cores,
                wake,
                &coarse,
                &mut w,
                &mut direct_trailed,
                &mut direct_shed,
                &mut direct_lines,
            );
        } else {
            self.add_trailed(at, &num.cores, wake, &coarse, &mut w, &mut direct_trailed);
        }
        if !(direct_trailed.is_empty() && direct_shed.is_empty()) {
            sample_known(at, &direct_trailed, &direct_shed, &mut w);
        }
        // The built kernels hold their lines' planar images (`unit_shed_kernel`); the
        // parts summed directly, and a dropped start's image, are subtracted here.
        if at.sampling.less_planar() {
            direct_lines.extend(wake.dropped_start(&coarse, since_rest));
        }
        less_planar_shed(at, &direct_lines, num.dt, &mut w);
        w
    }

    /// The trailed part of [`Self::influence`]: every group but an implicit near panel,
    /// the built ones into `w`, the others' filaments into `direct` (only the oldest group
    /// can be unbuilt).
    fn add_trailed(
        &self,
        at: &LineProbes,
        cores: &Cores,
        wake: &WakeLattice,
        coarse: &[(Range<usize>, Vec<f64>)],
        w: &mut [f64],
        direct: &mut Segments,
    ) {
        let skip = usize::from(at.sampling.implicit_near_wake);
        for (b, (range, g)) in coarse.iter().enumerate().skip(skip) {
            if self.groups.get(b) == Some(range) {
                add_product(&self.trailed[b], g, w);
            } else {
                wake.push_trailed_group(&at.pose.te, range, g, cores, direct);
            }
        }
    }

    /// [`Self::influence`] for a model that samples shed filaments, group by group: group
    /// `b`'s strengths `G_b` (the coarse rows) are carried by its trailed panel, by `+G_b` on
    /// the line before it (the trailing edge, or group `b − 1`'s last row) and by `−G_b` on
    /// its own last row. These are the trailed filaments and the shed jumps
    /// `G_{b+1} − G_b` of [`WakeLattice::shed_lines`], regrouped: a built group adds
    /// `C_b G_b`; the oldest group's `−G` on its last row is the starting vortex, so where
    /// the wake has none that part is added back (`+S_b G_b`). A group not built (only the
    /// oldest can be: one cut short while the wake grows) has its filaments summed
    /// directly, and its shed parts' planar images go to `lines` (a built kernel holds its
    /// own).
    #[allow(clippy::too_many_arguments)]
    fn add_combined(
        &self,
        at: &LineProbes,
        cores: &Cores,
        wake: &WakeLattice,
        coarse: &[(Range<usize>, Vec<f64>)],
        w: &mut [f64],
        trailed: &mut Segments,
        shed: &mut Segments,
        lines: &mut Vec<ShedLine>,
    ) {
        let skip = usize::from(at.sampling.implicit_near_wake);
        let last = coarse.len() - 1;
        let starting_vortex = wake.has_starting_vortex();
        for (b, (range, g)) in coarse.iter().enumerate() {
            if self.groups.get(b) == Some(range) {
                add_product(&self.combined[b], g, w);
                if b == last && !starting_vortex {
                    add_product(&self.shed[b + 1], g, w);
                }
                continue;
            }
            if b >= skip {
                wake.push_trailed_group(&at.pose.te, range, g, cores, trailed);
            }
            // +G_b on the line before the group: its kernel is built when that line is
            // the trailing edge or the last row of a built group.
            if b == 0 || self.groups.get(b - 1) == Some(&coarse[b - 1].0) {
                add_product(&self.shed[b], g, w);
            } else {
                let end = coarse[b - 1].0.end;
                wake.push_shed_line(&at.pose.te, Some(end - 1), g, end as f64, cores, shed);
                lines.push(ShedLine { row: Some(end - 1), age: end, strength: g.clone() });
            }
            if b < last || starting_vortex {
                let minus: Vec<f64> = g.iter().map(|x| -x).collect();
                wake.push_shed_line(&at.pose.te, Some(range.end - 1), &minus, range.end as f64, cores, shed);
                lines.push(ShedLine { row: Some(range.end - 1), age: range.end, strength: minus });
            }
        }
    }
}
