//! The relaxed free wake ([`RelaxedWake`]): a rotor's force-free wake in hover or axial
//! flight found as the fixed point of its geometry in the blade's frame, by relaxation, not
//! by marching it from rest; with the trailed vorticity rolled up into a tip vortex and a
//! root vortex beyond a short near wake.
//!
//! ## What is solved
//!
//! In steady hover or axial flight the wake is steady in the blade's frame (under harmonic
//! pitch or flap, periodic: below, *Under harmonic pitch or flap*): the node that
//! left span node `k` `a` steps ago sits, in the frame the blade had when it released it,
//! at `x_k(a)`, the same for every row. Its inertial velocity is the freestream plus what
//! every filament induces there, `V(x)`, so the geometry obeys `dx_k/dζ = V(x_k)/Ω` along
//! the wake age `ζ = Ω t` from the trailing edge, `x_k(0)`. (The frame of release is
//! inertial for that node: it is the blade's frame frozen at one instant.) This is the
//! hover case of the free-vortex methods' wake equation
//! `∂r/∂ψ + ∂r/∂ζ = V(r)/Ω`, whose `∂/∂ψ` vanishes in a steady state; Bagai & Leishman's
//! pseudo-implicit relaxation (PIR; "Rotor free-wake modeling using a pseudo-implicit
//! relaxation algorithm", J. Aircraft 32(6), 1995) solves it as a fixed point in the blade's
//! frame. Here, every relaxation:
//!
//! 1. the velocity is evaluated at every distinct node of the wake as it stands
//!    (`V_old`, the tree code of the system's field: all blades, bound vortices and
//!    rings, every row);
//! 2. the new geometry is integrated from the trailing edge with it, trapezoidally in age,
//!    `y(a+1) = y(a) + Δt (V_old(a) + V_old(a+1))/2` (the PIR's steady form; the first
//!    step takes `V_old(1)` at both ends);
//! 3. it is rolled up (below), and the table moves toward it by the relaxation factor
//!    `ω`: `x ← x + ω (x_new − x)` ([`RELAXATION`]);
//! 4. the convergence is the RMS of the nodes' moves over the free nodes, over `R`
//!    ([`RelaxedWake::changes`]).
//!
//! Every revolution the geometry is relaxed [`INNER_ITERATIONS`] times with the loads held;
//! between two such updates the blades run a revolution on the wake as it stands, a rigid wake laid by age from the table ([`WakeShape::Table`]), so
//! the lifting lines use their influence kernels, rebuilt once per relaxation.
//!
//! Rows older than the free length (`free_rows`) are not relaxed: each node drifts on with
//! the axial part of the velocity of the oldest free one (as the time-marched free wake's
//! frozen far wake), so the far wake stays a source at little cost.
//!
//! ## The near wake and the rolled-up far wake
//!
//! Up to the near-wake age ([`super::ROLL_UP_AGE`], 20°: the University of Maryland
//! Free-Wake code's trailed near wake, M. Bhagwat 1998, `blade.f`, `dpn`) every trailed
//! filament is a node of its own; over that age the outboard trailed vorticity (the nodes
//! outboard of the split, [`super::LandgrebeRotor::peak_section`]) rolls up into the tip
//! vortex and the inboard into the root vortex: at age `a` each side's nodes sit at
//! `c + (1 − a/a_nw)(y − c)`, `c` the side's centroid of trailed vorticity (the nodes'
//! integrated places weighted by their trailed circulation of the side's sign: Betz's
//! roll-up centroid), so at `a_nw` a side is one point, and beyond it moves with the
//! velocity at that point. A far-wake row is then a one-panel ladder: the tip vortex of
//! strength `Γ` at the split section, the root vortex of `−Γ`, and the shed vorticity of
//! the split section as the rung between them (the other sections' shed filaments have
//! no length): Helmholtz's laws hold, and a far-wake row costs three filaments
//! (`Segments::compacted`), not `2n + 1`. The same lattice, every node kept, carries it,
//! so the blades' kernels, the wake view and the results read it as any other wake.
//! (The inboard trailed vorticity rolls into [`ROOT_BANDS`] band vortices, not one root
//! vortex: the constant's docs.)
//!
//! ## The inboard sheet
//!
//! Only the tip vortex is free. The inboard bands' vortices lie on Landgrebe's inboard
//! sheet ([`super::SemiEmpiricalShape`]) at the rotor's present `C_T` (the last
//! revolution's mean thrust), each from where its near wake ends, as the Maryland Free-Wake
//! code prescribes its inboard sheet and frees its tip vortices (`farwake.f`, the loop
//! over `w = 1, nw − pw`, "initial prescribed inboard sheet"). Left free, the innermost
//! band of `bo105-hover` converged too, to the same thrust (2645.2 N against 2646.7 N) in
//! 12 revolutions against 10, but it rose along the rotor's axis to 0.8 `R` above the disk
//! (a vortex of the root's sign at 0.08 `R`, whose self-induction drives it up against the
//! weak inflow inside the root cutout); and the tip vortex alone is a fifth of the nodes to
//! evaluate (README, *The relaxed free wake*).
//!
//! ## Under harmonic pitch or flap: the periodic wake
//!
//! With pitch or flap harmonics at whole multiples of the rotor speed, the same on every
//! blade at once (the seed's collective motions), the wake is periodic in the blade's
//! frame: its geometry at the instant `t` repeats with the motion's period `P`
//! ([`period_steps`], in steps: 72 for `bo105-pitch-2p`'s 2/rev at 2.5°), the PIR's
//! periodic boundary condition in azimuth. It is kept as one table per phase at `M`
//! instants of the period ([`phase_count`]: [`PHASES`] = 4 where they divide it into whole
//! steps), table `m` the wake at the instants `m P/M` into it (effective instant `shed + 1`,
//! the solver's next pose); between them every node is blended trigonometrically
//! ([`phase_weights`]: exact for the period's mean, its first harmonic and its second's
//! cosine). Every relaxation:
//!
//! 1. at each phase, the velocity at its free nodes from the wake of that instant: the
//!    rows carrying the circulation they had then (the lattice's rows `back` steps older,
//!    the rows past the lattice's end the last revolution's), the bound vortex its
//!    circulation then ([`InducedField::with_bound`]);
//! 2. every release phase's tip vortex integrated along its wake age as the steady one,
//!    each step with the velocity of the instant it is at (the phases' blended), from the
//!    roll-up of the row it was shed with; each table takes the nodes of its instant;
//! 3. every table relaxed by [`RELAXATION`], the convergence the RMS move over every
//!    phase's free nodes.
//!
//! The phases' velocities are evaluated on their mean geometry, each with its own
//! circulation: a phase's departure from the mean moves with the loads of its instant, not
//! with its own induction. Evaluated each on its own table, the departures grew by 1.4–1.7
//! times a relaxation with the loads held (`bo105-pitch-2p` at 1e-9° of pitch, four
//! phases; two alike): the hover helix's own instability, which the steady relaxation's
//! symmetry keeps out and a time march from rest shows as chaos (README, *The periodic
//! relaxed wake*).
//!
//! The blades see the phases' fields blended with the same weights
//! ([`WakeModel::rigid_phases`]): each phase's table is rigid in the blade's frame, so each
//! keeps its influence kernels, and a step costs a product per phase. The direct path sums
//! each phase's wake alone and blends the sums alike (the reference, `solver/step.rs`).
//! The lattice the wake view and the results read is the blended geometry.
//!
//! ## Where it starts
//!
//! From Landgrebe's shape ([`super::SemiEmpiricalShape::landgrebe`]) at the start
//! estimate's `C_T`, rolled up as above; the first relaxation comes after one revolution on
//! it (so every row carries circulation the blade has shed, [`super::helix`]'s renewal).

use super::helix::{blade_frame, compose, renew_start_rows, turned, WakeTable};
use super::momentum::MomentumInflow;
use super::semi_empirical::{LandgrebeRotor, SemiEmpirical, ROLL_UP_AGE};
use super::{InducedField, Release, RigidWake, RotorWake, WakeModel, WakeShape};
use crate::wake::lattice::{trailed_strength, Merging, WakeLattice};
use glam::DVec3;
use std::ops::Range;
use std::sync::Arc;

/// The relaxation factor `ω` of every relaxation: the table moves half way to the geometry
/// integrated in the wake as it stood. Bagai & Leishman (1995) relax their PIR iterations
/// with factors of about 0.5; smaller ones converge more slowly, larger ones let the
/// far wake's long-wave modes grow.
pub const RELAXATION: f64 = 0.5;

/// The inboard trailed vorticity's bands ([`bands`]), each rolled into one free vortex.
/// One band (a single root vortex of `−Γ`, the one-panel ladder) ran away on
/// `bo105-hover` after its geometry-only iterations had converged: the loads' first update
/// sent the RMS node move from 1e-2 to 0.2–0.5 `R` (the tip vortex pushed up into the next
/// blade); with four bands and [`INNER_ITERATIONS`] it settled (README, *The relaxed free
/// wake*). Eight bands converged too, more slowly.
pub const ROOT_BANDS: usize = 4;

/// Relaxations of the geometry per update of the loads (each with the velocities of the
/// wake as the last one left it, the loads held): the geometry-only iteration contracts by
/// about half per relaxation, so the loads meet a wake near its fixed point for them. With
/// one per update the coupled iteration ran away on `bo105-hover`; with four it settled to
/// 7e-3 `R` in six revolutions, with eight to 3e-4 `R`.
pub const INNER_ITERATIONS: usize = 8;

/// The free vortices' wake-age step (deg): their nodes and filaments in the relaxation,
/// whatever the blades' azimuth step (the blades see the table at every row, its
/// rows between two nodes integrated with the velocity linear in age). Bagai & Leishman
/// (1995) generalized their relaxation to unequal azimuth and wake-age steps, "to maximize
/// the fidelity of the results but minimize computational requirements"; the University
/// of Maryland Free-Wake code reads the two apart (`dp`, `dz`, interpolated by
/// `zif = dz/dp`). The README's study (*The relaxed free wake*) has 2.5°, 5° and 10° on
/// `bo105-hover`.
pub const FREE_AGE_STEP_DEG: f64 = 10.0;

/// How far past the first blade passage the free vortices keep the blades' step.
pub const FINE_MARGIN_DEG: f64 = 30.0;

/// The RMS move of the free nodes per relaxation, over `R`, below which the relaxed wake
/// counts as converged: `1e-4`, the free-wake issue's criterion (Bagai & Leishman's
/// convergence is the RMS change of the nodes between iterations).
pub const NODE_TOLERANCE: f64 = 1e-4;

/// Rows (of a wake stepped `steps_per_rev` times a revolution) in `deg` of wake age,
/// rounded, at least one.
fn rows_in(deg: f64, steps_per_rev: f64) -> usize {
    ((deg / 360.0 * steps_per_rev).round() as usize).max(1)
}

/// Where the relaxation puts its free nodes, in rows of the lattice (row `a − 1` is `a`
/// steps old): the near wake's rows (single) to `near`, then the free vortices at the
/// blades' step to `fine` (the first blade passage and [`FINE_MARGIN_DEG`] beyond, where
/// the tip vortex passes the next blade), then at [`FREE_AGE_STEP_DEG`] (`stride` rows) to
/// `free`; the filaments between two nodes merged to one, and the rows past the free
/// length in chords of at most 20° (the blades' far wake: README, the merged polygon's
/// study).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FreeLayout {
    pub near: usize,
    pub fine: usize,
    pub free: usize,
    pub stride: usize,
    /// Rows in one chord of the far wake.
    pub far_chord: usize,
    /// The ages (steps) of the free nodes: `near..fine` one by one, then every `stride`, and
    /// `free`.
    pub ages: Vec<usize>,
}

impl FreeLayout {
    /// The layout of a wake of `rows` rows stepped `steps_per_rev` times a revolution behind
    /// each of `blades` blades, its first `free_rows` free.
    pub fn new(steps_per_rev: f64, blades: u32, free_rows: usize, rows: usize) -> Self {
        let near = rows_in(ROLL_UP_AGE.to_degrees(), steps_per_rev).min(rows.saturating_sub(1)).max(1);
        let free = free_rows.clamp(near + 1, rows.max(near + 1));
        let passage = 360.0 / blades.max(1) as f64;
        let fine = rows_in(passage + FINE_MARGIN_DEG, steps_per_rev).clamp(near, free);
        let stride = rows_in(FREE_AGE_STEP_DEG, steps_per_rev);
        let ages = (near..fine).chain((fine..free).step_by(stride)).chain(std::iter::once(free)).collect();
        Self { near, fine, free, stride, far_chord: rows_in(20.0, steps_per_rev), ages }
    }

    /// The rows' groups for the velocities at the free nodes: a filament between two nodes.
    pub fn merging(&self) -> Merging {
        Merging { fine: self.fine, max: self.far_chord, uniform: Some((self.free, self.stride)) }
    }

    /// The nodes about age `a` (`near..=free`) and the weight of the second: `(j, j + 1, f)`
    /// with `ages[j] ≤ a < ages[j + 1]`, `f = (a − ages[j])/(ages[j + 1] − ages[j])`; at a
    /// node or past the last one `(j, j, 0)`. A velocity between two nodes is linear in age.
    pub fn between(&self, a: usize) -> (usize, usize, f64) {
        let j = self.node_at_or_before(a);
        if self.ages[j] == a || j + 1 == self.ages.len() {
            return (j, j, 0.0);
        }
        (j, j + 1, (a - self.ages[j]) as f64 / (self.ages[j + 1] - self.ages[j]) as f64)
    }

    /// The index in [`Self::ages`] of the last node at or before age `a` (`near..=free`).
    pub fn node_at_or_before(&self, a: usize) -> usize {
        let j = if a < self.fine { a - self.near } else { self.fine - self.near + (a - self.fine) / self.stride };
        j.min(self.ages.len() - 1)
    }
}

/// A rotor's free wake in hover or axial flight, relaxed to its fixed point in the blade's
/// frame (the module docs).
#[derive(Clone, Debug)]
pub struct RelaxedWake {
    /// Freestream (m/s), inertial frame (along the spin axis: axial flight).
    pub freestream: DVec3,
    /// Unit thrust vector.
    pub axis: DVec3,
    /// Rotor speed about `+z` (rad/s).
    pub spin: f64,
    /// The momentum inflow of the rotor's thrust: for the start shape and the results.
    pub momentum: MomentumInflow,
    /// The rotor as the start shape and the roll-up see it (the split at its peak section).
    pub rotor: LandgrebeRotor,
    /// Rows (youngest first) whose nodes are relaxed; older ones drift.
    pub free_rows: usize,
    /// The inboard bands of trailed vorticity, each rolled into one vortex ([`bands`]).
    pub root_bands: usize,
    /// The steps of the blades' motion's period ([`period_steps`]): 1 in steady flight.
    period: usize,
    /// The geometry, once the first step laid it (before, the start shape): one table per
    /// phase of the period ([`phase_count`]), phase `m` the wake at the instants `m
    /// period/phases` steps into it; one in steady flight.
    tables: Vec<Arc<WakeTable>>,
    /// The `C_T` the start shape was laid with.
    start_ct: f64,
    epoch: u64,
    turns: Vec<(f64, f64)>,
    /// Rows shed so far.
    shed: usize,
    /// Steps since the last relaxation (or the start).
    since: usize,
    /// Set when a revolution closed: the next release renews the rows older than the run.
    renew: bool,
    /// The RMS move of the free nodes over `R`, one per relaxation.
    changes: Vec<f64>,
}

impl RelaxedWake {
    /// A relaxed wake for `rotor`, its first `free_rows` rows relaxed, starting from
    /// Landgrebe's shape at the start estimate of `momentum`.
    pub fn new(
        freestream: DVec3,
        axis: DVec3,
        spin: f64,
        momentum: MomentumInflow,
        rotor: LandgrebeRotor,
        free_rows: usize,
    ) -> Self {
        let start_ct = thrust_coefficient(&momentum, &rotor);
        Self {
            freestream,
            axis,
            spin,
            momentum,
            rotor,
            free_rows: free_rows.max(1),
            root_bands: ROOT_BANDS,
            period: 1,
            tables: Vec::new(),
            start_ct,
            epoch: 0,
            turns: Vec::new(),
            shed: 0,
            since: 0,
            renew: false,
            changes: Vec::new(),
        }
    }

    /// The same wake for blades whose motion repeats every `period` steps (pitch or flap
    /// harmonics at whole multiples of the rotor speed, [`period_steps`]): its geometry
    /// kept at [`phase_count`] phases of the period and relaxed at each (the module docs,
    /// *Under harmonic pitch or flap*). A period of 1 step is the steady wake.
    pub fn with_period(mut self, period: usize) -> Self {
        self.period = period.max(1);
        self
    }

    /// The phases of the period the geometry is kept at ([`phase_count`]).
    fn phases(&self) -> usize {
        phase_count(self.period)
    }

    /// Phase `m`'s geometry as a rigid wake, its epoch its own.
    fn laying(&self, m: usize) -> RigidWake {
        RigidWake {
            velocity: DVec3::ZERO,
            spin: self.spin,
            epoch: self.epoch * self.phases() as u64 + m as u64,
            shape: WakeShape::Table(self.tables[m].clone()),
        }
    }

    /// The phases' weights at the instant the solver poses the blade next (`shed + 1`
    /// steps), with their geometry.
    fn blend(&self) -> Vec<(f64, RigidWake)> {
        let w = phase_weights((self.shed + 1) % self.period, self.period, self.phases());
        w.into_iter().enumerate().map(|(m, w)| (w, self.laying(m))).collect()
    }

    /// The RMS move of the free nodes over `R` of every relaxation so far.
    pub fn changes(&self) -> &[f64] {
        &self.changes
    }

    /// Steps between two updates of the geometry: one revolution (one blade passage, the
    /// period of a hovering rotor's loads, let the loads' transients after each update
    /// feed the next: on `bo105-hover` the split section's circulation reached 25 m²/s,
    /// against 3.5, within five updates).
    fn interval(&self) -> usize {
        self.momentum.window.max(1)
    }

    /// Rows of the near wake, over which a side rolls up: [`ROLL_UP_AGE`] in steps of `dt`.
    fn near_rows(&self, dt: f64) -> usize {
        super::RollUp::near_rows(self.spin.abs() * dt)
    }

    /// The bands of span nodes that each roll up into one vortex ([`bands`]).
    fn bands(&self, nodes: usize) -> Vec<Range<usize>> {
        bands(nodes, self.rotor.peak_section, self.root_bands)
    }

    /// The start geometry as a table of `ages + 1` rows: the near wake
    /// ([`near_wake_rows`]), then each band's vortex on Landgrebe's shape at the start
    /// `C_T` (the tip vortex for the tip band, the sheet's filament from the band's node
    /// nearest its centroid for the others), moved to start where the near wake ends.
    fn start_table(&self, te: &[DVec3], ages: usize, dt: f64, gammas: &[&[f64]]) -> WakeTable {
        let (sf, cf) = blade_frame(te);
        let te: Vec<DVec3> = te.iter().map(|&p| turned(p, (-sf, cf))).collect();
        let te = te.as_slice();
        let n = te.len();
        let bands = self.bands(n);
        let near = self.near_rows(dt).min(ages);
        let (mut rows, ends) = near_wake_rows(te, gammas, &bands, near, self.near_velocity() * dt);
        for points in self.laid_bands(te, &bands, &ends, near, ages, dt, self.start_ct) {
            rows.push(band_row(n, &bands, &points));
        }
        let drift = self.freestream * dt;
        WakeTable { rows, drift: vec![drift; n] }
    }

    /// Each band's vortex on Landgrebe's shape at `ct` for the ages `near + 1..=ages` (the
    /// tip vortex for the tip band, the sheet's filament from the band's node nearest its
    /// centroid for the others), moved to start at the band's near-wake end `ends`; `te` in
    /// the table's frame.
    #[allow(clippy::too_many_arguments)]
    fn laid_bands(
        &self,
        te: &[DVec3],
        bands: &[Range<usize>],
        ends: &[DVec3],
        near: usize,
        ages: usize,
        dt: f64,
        ct: f64,
    ) -> Vec<Vec<DVec3>> {
        let n = te.len();
        let shape = SemiEmpirical::Landgrebe.shape_at_peak_section(ct, &self.rotor, self.axis);
        let mut laid = vec![DVec3::ZERO; n];
        let lay = |a: usize, out: &mut [DVec3]| {
            let age = a as f64 * dt;
            shape.lay(te, (0.0, 1.0), self.spin.abs() * age, self.freestream * age, out);
        };
        // Each band follows the node of its band nearest its centroid (the tip band the tip).
        let nodes: Vec<usize> = bands
            .iter()
            .zip(ends)
            .enumerate()
            .map(|(b, (band, end))| {
                if b + 1 == bands.len() {
                    n - 1
                } else {
                    let r = libm::hypot(end.x, end.y);
                    band.clone()
                        .min_by(|&x, &y| {
                            (libm::hypot(te[x].x, te[x].y) - r)
                                .abs()
                                .total_cmp(&(libm::hypot(te[y].x, te[y].y) - r).abs())
                        })
                        .unwrap_or(band.start)
                }
            })
            .collect();
        lay(near, &mut laid);
        let offset: Vec<DVec3> = nodes.iter().zip(ends).map(|(&k, e)| *e - laid[k]).collect();
        (near + 1..=ages)
            .map(|a| {
                lay(a, &mut laid);
                nodes.iter().zip(&offset).map(|(&k, o)| laid[k] + *o).collect()
            })
            .collect()
    }

    /// The near wake's velocity in the frame of release: the freestream and the momentum
    /// inflow's descent.
    fn near_velocity(&self) -> DVec3 {
        self.freestream - self.axis * self.momentum.inflow
    }

    /// One relaxation of the geometry (the module docs) with the system's `field`, the
    /// lattice's rows carrying their circulation, the blade at the trailing edge `te`.
    ///
    /// A periodic wake relaxes every phase's table at once (the module docs, *Under
    /// harmonic pitch or flap*): each phase's velocities at its free nodes from the wake of
    /// that instant, then every release phase's tip vortex integrated along its wake age
    /// with the velocity of the instant it reaches each age, each table taking the nodes
    /// that are at its phase. With one phase it is the steady relaxation.
    fn relax(&mut self, lattice: &WakeLattice, te: &[DVec3], dt: f64, field: &dyn InducedField) {
        let rows = lattice.rows.len();
        let n = te.len();
        if self.tables.is_empty() || rows < 2 || n < 2 {
            return;
        }
        let old = self.tables.clone();
        self.cache_turns(rows + 1, dt);
        // The table's frame: the trailing edge's tip on +x.
        let (sf, cf) = blade_frame(te);
        let te_table: Vec<DVec3> = te.iter().map(|&p| turned(p, (-sf, cf))).collect();
        let layout =
            FreeLayout::new(std::f64::consts::TAU / (self.spin.abs() * dt), self.rotor.blades, self.free_rows, rows);
        let FreeLayout { near, free, .. } = layout;
        let ages = &layout.ages;
        let bands = self.bands(n);
        let nb = bands.len();
        // The free vortices at their own age step (Bagai & Leishman's unequal azimuth and
        // wake-age steps, [`FreeLayout`]): each band's vortex once per node.
        // Only the tip vortex is free; the inboard bands lie on Landgrebe's sheet at the
        // rotor's present `C_T` (the module docs, *The inboard sheet*).
        let tip = nb - 1;
        let tip_node = bands[tip].start;
        let merging = layout.merging();
        let (period, phases) = (self.period, self.tables.len());
        let spacing = period / phases;
        let window = self.momentum.window.max(1);
        // The lattice's row that carries what row `i` carried `back` steps ago: older rows
        // than the lattice keeps wrap by a revolution (they carry the last revolution's
        // circulation: [`renew_start_rows`]).
        let shifted = |i: usize| {
            let mut j = i;
            while j >= rows && j >= window {
                j -= window;
            }
            j.min(rows - 1)
        };
        let ct = thrust_coefficient(&self.momentum, &self.rotor);
        // Every phase's velocities on the phases' mean geometry (the module docs, *Under
        // harmonic pitch or flap*); the steady wake's on its one table.
        let mean = match phases {
            1 => old[0].clone(),
            _ => Arc::new(WakeTable {
                rows: (0..old[0].rows.len())
                    .map(|a| {
                        (0..n)
                            .map(|k| old.iter().fold(DVec3::ZERO, |acc, t| acc + t.rows[a][k]) / phases as f64)
                            .collect()
                    })
                    .collect(),
                drift: (0..n)
                    .map(|k| old.iter().fold(DVec3::ZERO, |acc, t| acc + t.drift[k]) / phases as f64)
                    .collect(),
            }),
        };
        // Per phase: the velocity at its free nodes in the frame of their release, and its
        // table's near wake and inboard sheet.
        let mut at_nodes: Vec<Vec<DVec3>> = Vec::with_capacity(phases);
        let mut laid: Vec<(Rows, Rows)> = Vec::with_capacity(phases);
        for m in 0..phases {
            // The phase's last instant, `back` steps before the lattice's (`shed + 1`: the
            // instant the solver poses the blade next).
            let back = (self.shed + 1 + period - (m * spacing) % period) % period;
            // The wake as the blade at `te` sees it: row i is i + 1 steps old and turned
            // back as many steps, with the circulation it had `back` steps ago.
            let mut now = lattice.clone();
            for (i, row) in now.rows.iter_mut().enumerate() {
                let to_now = compose(self.turns[i + 1], (sf, cf));
                for (k, p) in row.pos.iter_mut().enumerate() {
                    *p = turned(mean.at(i + 1, k), to_now);
                }
                if back > 0 {
                    row.gamma.clone_from(&lattice.rows[shifted(i + back)].gamma);
                }
            }
            let bound = match back {
                0 => None,
                _ => field.with_bound(&lattice.rows[shifted(back)].gamma),
            };
            let field_then: &dyn InducedField = bound.as_deref().unwrap_or(field);
            let points: Vec<DVec3> = ages.iter().map(|&a| now.rows[a - 1].pos[tip_node]).collect();
            let induced = field_then.velocities_merged(&now, &points, merging);
            // Each free node's velocity back in the frame of its release.
            at_nodes.push(
                induced
                    .iter()
                    .zip(ages)
                    .map(|(&v, &a)| {
                        let (s, c) = compose(self.turns[a], (sf, cf));
                        turned(v, (-s, c)) + self.freestream
                    })
                    .collect(),
            );
            let gammas: Vec<&[f64]> = now.rows.iter().map(|r| r.gamma.as_slice()).collect();
            let (y, x) = near_wake_rows(&te_table, &gammas, &bands, near, self.near_velocity() * dt);
            let sheet = self.laid_bands(&te_table, &bands, &x, near, rows, dt, ct);
            laid.push((y, sheet));
        }
        // The velocity at every free node at each instant of the period (the phases'
        // blended, [`phase_weights`]).
        let blended: Vec<Vec<DVec3>> = match phases {
            1 => vec![at_nodes[0].clone()],
            _ => (0..period)
                .map(|t| {
                    let w = phase_weights(t, period, phases);
                    (0..ages.len())
                        .map(|j| (0..phases).fold(DVec3::ZERO, |acc, m| acc + at_nodes[m][j] * w[m]))
                        .collect()
                })
                .collect(),
        };
        // At the instant `t` (steps, any), at age `a`: between two nodes, linear in age.
        let velocity = |t: usize, a: usize| {
            let at = &blended[t % blended.len()];
            match layout.between(a) {
                (j, _, 0.0) => at[j],
                (j, k, f) => at[j] * (1.0 - f) + at[k] * f,
            }
        };
        // Past the table's last row the tip vortex drifts on with the axial part of its
        // oldest free node's velocity, its mean over the period.
        let oldest = ages.len() - 1;
        let mean_oldest = at_nodes.iter().fold(DVec3::ZERO, |acc, v| acc + v[oldest]) / phases as f64;
        let tip_drift = self.axis * self.axis.dot(mean_oldest) * dt;
        // Every release phase's tip vortex along its age, from its near wake's end (the
        // roll-up of the row it was shed with: the youngest released at that phase and at
        // least the near wake's age old, as each table's near wake takes it); each node
        // goes to the table of the instant it is at.
        let mut tips: Vec<Vec<DVec3>> = vec![vec![DVec3::ZERO; rows + 1]; phases];
        let carried_to_end: Vec<DVec3> =
            te_table.iter().map(|&p| p + self.near_velocity() * dt * near as f64).collect();
        for r in 0..period {
            let from = near - 1 + (self.shed + 2 * period - (near - 1) % period - r) % period;
            let g = lattice.rows[shifted(from)].gamma.as_slice();
            let mut x = roll_up_point(g, &bands[tip], |k| carried_to_end[k]);
            for a in near..rows {
                x = if a < free {
                    x + (velocity(r + a, a) + velocity(r + a + 1, a + 1)) * (0.5 * dt)
                } else {
                    x + tip_drift
                };
                if (r + a + 1) % spacing == 0 {
                    tips[((r + a + 1) % period) / spacing][a + 1] = x;
                }
            }
        }
        // Relax, and measure the move of the free nodes (the tip vortex's, once per age).
        let free_node = |a: usize, k: usize| (near..=free).contains(&a) && k == tip_node;
        let (mut sum, mut count) = (0.0, 0usize);
        let mut tables = Vec::with_capacity(phases);
        for (m, (mut y, sheet)) in laid.into_iter().enumerate() {
            let mut x = vec![DVec3::ZERO; nb];
            for a in near..rows {
                for (b, xb) in x.iter_mut().enumerate() {
                    *xb = if b != tip { sheet[a - near][b] } else { tips[m][a + 1] };
                }
                y.push(band_row(n, &bands, &x));
            }
            for (a, row) in y.iter_mut().enumerate().skip(1) {
                for (k, p) in row.iter_mut().enumerate() {
                    let o = old[m].at(a, k);
                    let moved = (*p - o) * RELAXATION;
                    *p = o + moved;
                    if free_node(a, k) {
                        sum += moved.length_squared();
                        count += 1;
                    }
                }
            }
            // Past the table's last row the sheet drifts on as its last step.
            let drift: Vec<DVec3> = (0..n)
                .map(|k| match (band_of(&bands, k), &sheet[..]) {
                    (b, _) if b == tip => tip_drift,
                    (b, [.., before, last]) => last[b] - before[b],
                    _ => self.near_velocity() * dt,
                })
                .collect();
            tables.push(Arc::new(WakeTable { rows: y, drift }));
        }
        self.changes.push(libm::sqrt(sum / count.max(1) as f64) / self.rotor.radius);
        self.tables = tables;
        self.epoch += 1;
    }

    /// `(sin, cos)` of the turn back by `i` steps for `i < count`.
    fn cache_turns(&mut self, count: usize, dt: f64) {
        while self.turns.len() < count {
            let angle = -self.spin * (self.turns.len() as f64 * dt);
            self.turns.push((libm::sin(angle), libm::cos(angle)));
        }
    }
}

/// The rotor's thrust coefficient `T/(ρ A (ΩR)²)` of the momentum inflow's thrust (the
/// start estimate, then the last revolution's mean).
fn thrust_coefficient(m: &MomentumInflow, rotor: &LandgrebeRotor) -> f64 {
    m.thrust / (m.rho * m.area * rotor.tip_speed * rotor.tip_speed)
}

/// A table's rows of nodes (`rows[a][k]`, m).
type Rows = Vec<Vec<DVec3>>;

/// The bands of span nodes (`0..nodes`) that each roll up into one vortex: the tip band,
/// the nodes outboard of the section `peak` (whose trailed vorticity Landgrebe's tip vortex
/// carries), last; before it the nodes `0..=peak` in `root_bands` bands of as equal counts
/// as may be (at least one node each), root first.
pub fn bands(nodes: usize, peak: usize, root_bands: usize) -> Vec<Range<usize>> {
    let split = peak.min(nodes.saturating_sub(2));
    let inboard = split + 1;
    let count = root_bands.clamp(1, inboard);
    let mut out: Vec<Range<usize>> = (0..count).map(|b| b * inboard / count..(b + 1) * inboard / count).collect();
    out.push(inboard..nodes);
    out
}

/// Where the nodes of `band` roll up to: the centroid of `at(k)` weighted by the trailed
/// circulation of the band's sign (rings of strengths `g`; Betz's roll-up centroid), the
/// band's middle node where it trails none.
pub fn roll_up_point(g: &[f64], band: &Range<usize>, at: impl Fn(usize) -> DVec3) -> DVec3 {
    let total: f64 = band.clone().map(|k| trailed_strength(g, k)).sum();
    let sign = if total < 0.0 { -1.0 } else { 1.0 };
    let (mut c, mut w) = (DVec3::ZERO, 0.0);
    for k in band.clone() {
        let wk = (sign * trailed_strength(g, k)).max(0.0);
        c += at(k) * wk;
        w += wk;
    }
    if w > 0.0 {
        c / w
    } else {
        at((band.start + band.end) / 2)
    }
}

/// The band of node `k`.
fn band_of(bands: &[Range<usize>], k: usize) -> usize {
    bands.iter().position(|b| b.contains(&k)).unwrap_or(bands.len() - 1)
}

/// A far-wake row: every node of band `b` at `points[b]`.
fn band_row(n: usize, bands: &[Range<usize>], points: &[DVec3]) -> Vec<DVec3> {
    (0..n).map(|k| points[band_of(bands, k)]).collect()
}

/// The near wake: rows of ages `0..=near` (row 0 the trailing edge `te`), each node carried
/// from the trailing edge by `step` per age step and rolled up into its band's centroid of
/// trailed vorticity, linearly in age, so that at `near` each band is one point; returns
/// the rows and the bands' points at `near`.
///
/// A band's centroid is that of its nodes carried `near` steps, weighted by the trailed
/// circulation of the row of age `near` (`gammas[near − 1]`, ring strengths) of the band's
/// sign — the tip band's that of its summed trailed circulation's, likewise each inboard
/// band's — (Betz's centroid of the trailed vorticity; a band with no weight takes its
/// middle node). The near wake is laid, not free: left free, the trailed filaments of the
/// blade's spanwise spikes (a lifting line's answer to another blade's tip vortex passing
/// within a chord) induced 50–130 m/s on their neighbours a few degrees behind the blade,
/// and the relaxation ran away within five iterations on `bo105-hover`.
pub fn near_wake_rows(
    te: &[DVec3],
    gammas: &[&[f64]],
    bands: &[Range<usize>],
    near: usize,
    step: DVec3,
) -> (Vec<Vec<DVec3>>, Vec<DVec3>) {
    let n = te.len();
    let carried = |k: usize, a: usize| te[k] + step * a as f64;
    let g = gammas[near.saturating_sub(1).min(gammas.len() - 1)];
    let ends: Vec<DVec3> = bands.iter().map(|band| roll_up_point(g, band, |k| carried(k, near))).collect();
    let mut rows = vec![te.to_vec()];
    for a in 1..=near {
        let f = a as f64 / near.max(1) as f64;
        rows.push(
            (0..n)
                .map(|k| {
                    let c = ends[band_of(bands, k)];
                    if a == near {
                        c
                    } else {
                        carried(k, a) + (c - carried(k, near)) * f
                    }
                })
                .collect(),
        );
    }
    (rows, ends)
}

impl WakeModel for RelaxedWake {
    /// Releases the new row; renews the rows older than the run once a revolution closed;
    /// relaxes the geometry every [`RELAXATION_PASSAGES`] blade passages from the second
    /// revolution on; lays every row from the table for the time the solver will pose the
    /// blade next.
    fn advance(&mut self, lattice: &mut WakeLattice, release: &Release, field: &dyn InducedField) {
        lattice.release(release.te, release.gamma, release.max_rows);
        self.shed += 1;
        self.since += 1;
        if std::mem::take(&mut self.renew) {
            // Every row older than a revolution carries the last revolution's circulation:
            // the wake of the periodic state this solver looks for, not the history of its
            // iterations (which a relaxed wake is not: kept, it held the coupled residual
            // at 7.5e-4 R on `bo105-hover`).
            renew_start_rows(lattice, self.shed.min(self.momentum.window), self.momentum.window);
        }
        if self.tables.is_empty() {
            let gammas: Vec<&[f64]> = lattice.rows.iter().map(|r| r.gamma.as_slice()).collect();
            let start = Arc::new(self.start_table(release.te, lattice.rows.len(), release.dt, &gammas));
            self.tables = vec![start; self.phases()];
            self.epoch += 1;
        }
        if self.shed >= self.momentum.window && self.since >= self.interval() {
            for _ in 0..INNER_ITERATIONS {
                self.relax(lattice, release.te, release.dt, field);
            }
            self.since = 0;
        }
        self.cache_turns(lattice.rows.len(), release.dt);
        if self.phases() == 1 {
            let rigid = self.rigid().expect("a steady relaxed wake is rigid between relaxations");
            rigid.lay_lattice(lattice, release.te, release.dt, |i| self.turns[i]);
            return;
        }
        // The phases' geometry blended for the instant the solver poses the blade next.
        let blend: Vec<(f64, RigidWake)> = self.blend().into_iter().filter(|(w, _)| *w != 0.0).collect();
        let mut laid = vec![DVec3::ZERO; release.te.len()];
        lattice.share = 0.0;
        for (i, row) in lattice.rows.iter_mut().enumerate() {
            row.alt = None;
            row.pos.fill(DVec3::ZERO);
            for (w, rigid) in &blend {
                rigid.lay_row_turned(release.te, self.turns[i], i + 1, release.dt, &mut laid);
                for (p, l) in row.pos.iter_mut().zip(&laid) {
                    *p += *l * *w;
                }
            }
        }
    }

    fn after_step(&mut self, axial_force: f64) -> Result<(), String> {
        if self.momentum.push(axial_force) {
            self.renew = true;
        }
        Ok(())
    }

    fn rotor(&self) -> Option<RotorWake<'_>> {
        Some(RotorWake { momentum: &self.momentum, shape_thrust_coefficients: &[], relaxation_changes: &self.changes })
    }

    /// Every relaxation of the last update moved the free nodes by less than
    /// [`NODE_TOLERANCE`] `R` (RMS): the first of them, the wake's answer to the loads'
    /// update, is the coupled problem's residual (the later ones, with the loads held, fall
    /// by about half each and say only that the geometry has found the loads it was given).
    fn settled(&self, _tolerance: f64) -> bool {
        self.changes.len() >= INNER_ITERATIONS
            && self.changes[self.changes.len() - INNER_ITERATIONS..].iter().all(|&c| c < NODE_TOLERANCE)
    }

    /// The table; before the first step (for the developed start's layout) Landgrebe's
    /// start shape, which the first step lays again as the rolled-up start table. A
    /// periodic wake, once laid, is rigid at each phase, not between them: `None`
    /// ([`Self::rigid_phases`]).
    fn rigid(&self) -> Option<RigidWake> {
        match self.tables.len() {
            0 => Some(RigidWake {
                velocity: self.freestream,
                spin: self.spin,
                epoch: self.epoch,
                shape: WakeShape::SemiEmpirical(SemiEmpirical::Landgrebe.shape_at_peak_section(
                    self.start_ct,
                    &self.rotor,
                    self.axis,
                )),
            }),
            1 => Some(self.laying(0)),
            _ => None,
        }
    }

    /// Every phase's table with its weight at the next step ([`phase_weights`]); the
    /// steady wake's one table, or the start shape, with weight 1.
    fn rigid_phases(&self) -> Option<Vec<(f64, RigidWake)>> {
        match self.tables.len() {
            0 | 1 => self.rigid().map(|r| vec![(1.0, r)]),
            _ => Some(self.blend()),
        }
    }
}

/// The most phases a periodic relaxed wake keeps its geometry at: four, so that the
/// blend ([`phase_weights`]) holds the period's mean, its first harmonic (a 2/rev pitch's
/// own frequency over a period of half a revolution) and the cosine of its second exactly.
pub const PHASES: usize = 4;

/// The phases a wake of `period` steps is kept at: the most, up to [`PHASES`], that divide
/// the period into whole steps (one for a steady wake).
pub fn phase_count(period: usize) -> usize {
    (1..=PHASES.min(period.max(1))).rev().find(|&m| period.is_multiple_of(m)).unwrap_or(1)
}

/// The weights of the `phases` phases (equally spaced over a period of `period` steps,
/// phase `m` at step `m period/phases`) at step `t` of the period: trigonometric
/// interpolation, `c_m(θ) = (1/M)(1 + 2 Σ_{k=1}^{⌈M/2⌉−1} cos k(θ − θ_m) + [M even] cos (M/2)(θ − θ_m))`
/// with `θ = 2π t/period`, `θ_m = 2π m/M`, `M = phases`: a value given at the phases is
/// blended exactly where it is a trigonometric polynomial of those orders in the phase
/// (the weights sum to 1; at a phase's own instant they are 1 there and exactly 0
/// elsewhere).
pub fn phase_weights(t: usize, period: usize, phases: usize) -> Vec<f64> {
    let phases = phases.max(1);
    let spacing = (period / phases).max(1);
    if t.is_multiple_of(spacing) {
        let mut w = vec![0.0; phases];
        w[(t / spacing) % phases] = 1.0;
        return w;
    }
    let theta = std::f64::consts::TAU * t as f64 / period as f64;
    let orders = phases.div_ceil(2) - 1;
    (0..phases)
        .map(|m| {
            let d = theta - std::f64::consts::TAU * m as f64 / phases as f64;
            let mut sum = 1.0;
            for k in 1..=orders {
                sum += 2.0 * libm::cos(k as f64 * d);
            }
            if phases.is_multiple_of(2) {
                sum += libm::cos((phases / 2) as f64 * d);
            }
            sum / phases as f64
        })
        .collect()
}

/// The steps in which harmonics of `per_rev` times the rotor speed (pitch and flap, each
/// with a non-zero amplitude) repeat, on a rotor stepped `steps_per_rev` times a
/// revolution: the least divisor `P` of `steps_per_rev` with `h P/steps_per_rev` whole for
/// every `h` (to 1e-9); 1 with none; `None` where one does not repeat within a revolution
/// (a harmonic at a fraction of the rotor speed: 1.5/rev repeats every two), which a
/// periodic relaxed free wake cannot take.
pub fn period_steps(per_rev: &[f64], steps_per_rev: usize) -> Option<usize> {
    let whole = |x: f64| (x - libm::round(x)).abs() < 1e-9;
    (1..=steps_per_rev.max(1))
        .filter(|&p| steps_per_rev.is_multiple_of(p))
        .find(|&p| per_rev.iter().all(|&h| whole(h * p as f64 / steps_per_rev as f64)))
}
