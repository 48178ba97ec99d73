//! The force-free wake ([`FreeWake`]): every node moves with the local flow that the whole
//! system induces ([`InducedField`]), up to an age.

use super::momentum::MomentumInflow;
use super::relaxed::{bands, roll_up_point, FreeLayout};
use super::semi_empirical::ROLL_UP_AGE;
use super::{InducedField, Release, RigidWake, RotorWake, WakeModel};
use crate::wake::lattice::{Merging, WakeLattice, WakeRow};
use glam::DVec3;
use std::ops::Range;

/// A force-free wake: every node moves with the local flow, up to an age; older rows (the
/// frozen far wake) move with the freestream plus the mean axial velocity of the oldest
/// free row, so that they keep their place below the rotor at no cost but stay sources.
///
/// ## Time integration, and the velocity update interval
///
/// The induced velocity at the free nodes is evaluated every `update_steps` steps
/// (`k`; 1: every step), at the instants `t_m`, from the whole system as it stands then.
/// Between two evaluations each node moves at the rate of the second-order
/// Adams-Bashforth step of length `k Δt`, `ẋ = 1.5 v(t_m) − 0.5 v(t_{m−k})` (`v` the
/// freestream plus the induced velocity at the node; Euler, `ẋ = v(t_m)`, for a node
/// evaluated for the first time), so that over the interval the node advances by
/// `k Δt (1.5 v_m − 0.5 v_{m−k})`, AB2 with the step `k Δt`. With `k = 1` this is the
/// one-step AB2 of every step. A row released after the last evaluation has no velocity
/// of its own yet: it moves with the freestream for its first step (as at `k = 1`), then
/// with the rate of the newest evaluated row at the same span node — the flow just behind
/// the blade, which is where it was released — until the next evaluation.
///
/// This is the free-vortex codes' separate wake time step (OpenFAST OLAF's `DTfvw`, the
/// "time interval for wake propagation", a multiple of the aerodynamic step): the blade
/// solve keeps its step, the wake's self-induced motion, which varies on the scale of a
/// blade passage, is re-evaluated `k` times less often. The tree of every filament is
/// built only at the evaluations, so both the tree work and the build shrink by `k`.
///
/// ## The rolled-up far wake
///
/// A rotor's wake may roll up ([`RollUp`]): the full lattice for the near-wake age
/// ([`ROLL_UP_AGE`], 20°: the University of Maryland Free-Wake code's trailed near wake,
/// M. Bhagwat 1998, `blade.f`, `dpn`), then, as the row reaches that age, each band of
/// span nodes ([`bands`]: the tip vortex outboard of the split section, the inboard
/// trailed vorticity in [`super::ROOT_BANDS`] bands) is rolled into one point, the band's
/// centroid of trailed vorticity ([`roll_up_point`]; the nodes' last velocities and rates
/// with the same weights, so the band's nodes move as one from there on). A far-wake row is
/// then a one-panel ladder per band pair: the band vortices carry the net trailed
/// circulation of their bands, the shed vorticity between two bands lies on their rung
/// (the shed filaments inside a band have no length), so Helmholtz's laws hold. The tree
/// sums one filament where a band's nodes coincide ([`super::InducedField`]'s sources are
/// compacted) and the velocity is evaluated once per distinct node. The same lattice, every
/// node kept, carries it, so the blades, the wake view and the results read it as any
/// other wake.
#[derive(Clone, Debug)]
pub struct FreeWake {
    /// Freestream (m/s), inertial frame.
    pub freestream: DVec3,
    /// Unit vector of the thrust: a frozen row moves along it.
    pub axis: DVec3,
    /// The system's rotation rate about `+z` (rad/s), for the start layout.
    pub spin: f64,
    /// A rotor's momentum inflow, tracked for the result and the start layout only.
    pub momentum: Option<MomentumInflow>,
    /// Rows (newest first) that move with the local flow; older ones are frozen.
    pub free_rows: usize,
    /// Steps between two evaluations of the induced velocity (at least 1).
    pub update_steps: usize,
    /// Steps since the last evaluation (0: this step evaluates).
    phase: usize,
    /// The frozen rows' velocity (m/s), from the last evaluation.
    frozen_velocity: DVec3,
    /// The roll-up beyond the near wake (`None`: the full lattice, the reference).
    pub roll_up: Option<RollUp>,
}

/// How a time-marched rotor wake rolls up ([`FreeWake`]'s docs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RollUp {
    /// The section whose circulation the tip vortex carries: the peak of the rotor's BEMT
    /// loading ([`super::LandgrebeRotor::peak_section`], held for the run).
    pub peak_section: usize,
    /// The inboard bands.
    pub root_bands: usize,
    /// The rotor's blades (the first blade passage, [`FreeLayout`]).
    pub blades: u32,
}

impl RollUp {
    /// The rows of the near wake at an azimuth step of `step` (rad): [`ROLL_UP_AGE`] in
    /// steps, at least one.
    pub fn near_rows(step: f64) -> usize {
        ((ROLL_UP_AGE / step).round() as usize).max(1)
    }

    /// The row index (newest first, after the release) that rolls up this step: the row
    /// [`ROLL_UP_AGE`] old at a step of `dt` and a rotation rate `spin`.
    fn row(spin: f64, dt: f64) -> usize {
        Self::near_rows(spin.abs() * dt) - 1
    }

    /// The free vortices' layout of a wake of `rows` rows, its first `free` free, stepped
    /// by `dt` at `spin` ([`FreeLayout`]); `None` while the wake is too short for one (the
    /// near wake and a node beyond it).
    fn layout(&self, spin: f64, dt: f64, free: usize, rows: usize) -> Option<FreeLayout> {
        let steps_per_rev = std::f64::consts::TAU / (spin.abs() * dt);
        let layout = FreeLayout::new(steps_per_rev, self.blades, free, rows);
        (layout.free <= free).then_some(layout)
    }

    /// Rolls `row`'s nodes into their bands' points (the type's docs).
    pub fn apply(&self, row: &mut WakeRow) {
        let n = row.pos.len();
        for band in bands(n, self.peak_section, self.root_bands) {
            let g = &row.gamma;
            let roll = |v: &mut [DVec3], band: &Range<usize>| {
                let c = roll_up_point(g, band, |k| v[k]);
                v[band.clone()].iter_mut().for_each(|p| *p = c);
            };
            roll(&mut row.pos, &band);
            if let Some(v) = row.vel_prev.as_mut() {
                roll(v, &band);
            }
            if let Some(v) = row.rate.as_mut() {
                roll(v, &band);
            }
        }
    }
}

/// The velocities at `points` (of the filaments grouped by `merging`) with each run of
/// equal consecutive points evaluated once (a rolled-up row's band nodes coincide): the
/// same numbers as every point evaluated.
fn velocities_once(field: &dyn InducedField, lattice: &WakeLattice, points: &[DVec3], merging: Merging) -> Vec<DVec3> {
    let mut distinct: Vec<DVec3> = Vec::with_capacity(points.len());
    let mut of = Vec::with_capacity(points.len());
    for (i, p) in points.iter().enumerate() {
        if i == 0 || points[i - 1] != *p {
            distinct.push(*p);
        }
        of.push(distinct.len() - 1);
    }
    if distinct.len() == points.len() {
        return field.velocities_merged(lattice, points, merging);
    }
    let v = field.velocities_merged(lattice, &distinct, merging);
    of.into_iter().map(|d| v[d]).collect()
}

impl FreeWake {
    /// A free wake whose first `free_rows` rows move with the flow, its velocities
    /// evaluated every `update_steps` steps.
    pub fn new(
        freestream: DVec3,
        axis: DVec3,
        spin: f64,
        momentum: Option<MomentumInflow>,
        free_rows: usize,
        update_steps: usize,
    ) -> Self {
        Self {
            freestream,
            axis,
            spin,
            momentum,
            free_rows: free_rows.max(1),
            update_steps: update_steps.max(1),
            phase: 0,
            frozen_velocity: freestream,
            roll_up: None,
        }
    }

    /// The same wake, rolled up beyond the near wake as `roll_up` says.
    pub fn with_roll_up(mut self, roll_up: Option<RollUp>) -> Self {
        self.roll_up = roll_up;
        self
    }

    /// Evaluates the induced velocity at every free node and sets each free row's rate
    /// (the type's docs) and the frozen rows' velocity.
    fn evaluate(&mut self, lattice: &mut WakeLattice, field: &dyn InducedField, dt: f64) {
        let u_inf = self.freestream;
        let free = self.free_rows.min(lattice.rows.len());
        let induced = self.induced(lattice, field, free, dt);
        self.frozen_velocity = u_inf;
        for (i, row) in lattice.rows.iter_mut().enumerate() {
            if i >= free {
                row.vel_prev = None;
                row.rate = None;
                continue;
            }
            let v_ind = &induced[i][..];
            let vel: Vec<DVec3> = v_ind.iter().map(|&v| u_inf + v).collect();
            let rate = match &row.vel_prev {
                Some(prev) => vel.iter().zip(prev).map(|(v, vp)| *v * 1.5 - *vp * 0.5).collect(),
                None => vel.clone(),
            };
            row.rate = Some(rate);
            row.vel_prev = Some(vel);
            if i + 1 == free && !v_ind.is_empty() {
                let mean = v_ind.iter().fold(DVec3::ZERO, |a, &v| a + v) / v_ind.len() as f64;
                self.frozen_velocity = u_inf + self.axis * self.axis.dot(mean);
            }
        }
    }

    /// The induced velocity at every node of the first `free` rows, row by row. The full
    /// lattice evaluates every node. A rolled-up wake evaluates the rows of its free
    /// vortices' layout ([`FreeLayout`]: the near wake and the first blade passage and
    /// [`super::FINE_MARGIN_DEG`] beyond row by row, then every [`super::FREE_AGE_STEP_DEG`]),
    /// from the filaments merged between two of those rows, and takes the rows between two
    /// linear in age, as the relaxed wake does; each distinct point once.
    fn induced(&self, lattice: &WakeLattice, field: &dyn InducedField, free: usize, dt: f64) -> Vec<Vec<DVec3>> {
        let layout = self.roll_up.as_ref().and_then(|r| r.layout(self.spin, dt, free, lattice.rows.len()));
        let Some(layout) = layout else {
            let points: Vec<DVec3> = lattice.rows.range(..free).flat_map(|row| row.pos.iter().copied()).collect();
            let v = velocities_once(field, lattice, &points, Merging::NONE);
            let mut at = 0;
            return lattice
                .rows
                .range(..free)
                .map(|row| {
                    at += row.pos.len();
                    v[at - row.pos.len()..at].to_vec()
                })
                .collect();
        };
        // Rows (index = age − 1) evaluated: the near wake's, then the layout's nodes.
        let rows: Vec<usize> = (0..layout.near - 1).chain(layout.ages.iter().map(|a| a - 1)).collect();
        let points: Vec<DVec3> = rows.iter().flat_map(|&i| lattice.rows[i].pos.iter().copied()).collect();
        let v = velocities_once(field, lattice, &points, layout.merging());
        let mut at_row = vec![None; free];
        let mut at = 0;
        for &i in &rows {
            let n = lattice.rows[i].pos.len();
            at_row[i] = Some(v[at..at + n].to_vec());
            at += n;
        }
        (0..free)
            .map(|i| match &at_row[i] {
                Some(v) => v.clone(),
                None => {
                    let (j, k, f) = layout.between(i + 1);
                    let node = |j: usize| at_row[layout.ages[j] - 1].as_ref().expect("a node");
                    node(j).iter().zip(node(k)).map(|(&x, &y)| x * (1.0 - f) + y * f).collect()
                }
            })
            .collect()
    }
}

impl WakeModel for FreeWake {
    /// Moves every existing row from `t_n` to `t_{n+1}` (the type's docs): a free row at
    /// its rate, evaluated now every `update_steps` steps, a frozen one with the frozen
    /// velocity. Then it releases the new row, which leaves with the freestream for its
    /// first step.
    fn advance(&mut self, lattice: &mut WakeLattice, release: &Release, field: &dyn InducedField) {
        let dt = release.dt;
        let u_inf = self.freestream;
        if self.phase == 0 {
            self.evaluate(lattice, field, dt);
        }
        self.phase = (self.phase + 1) % self.update_steps;
        let free = self.free_rows.min(lattice.rows.len());
        // The newest evaluated row's rate, for the rows released since the evaluation.
        let newest = lattice.rows.range(..free).position(|row| row.rate.is_some());
        let borrowed: Option<Vec<DVec3>> = newest.and_then(|k| lattice.rows[k].rate.clone());
        for (i, row) in lattice.rows.iter_mut().enumerate() {
            let rate = if i >= free { None } else { row.rate.as_ref().or(borrowed.as_ref()) };
            match rate {
                Some(rate) => {
                    for (p, r) in row.pos.iter_mut().zip(rate) {
                        *p += *r * dt;
                    }
                }
                None => {
                    let v = if i >= free { self.frozen_velocity } else { u_inf };
                    for p in row.pos.iter_mut() {
                        *p += v * dt;
                    }
                }
            }
        }
        lattice.release(release.te, release.gamma, release.max_rows);
        if let Some(row) = lattice.rows.front_mut() {
            for p in row.pos.iter_mut() {
                *p += u_inf * dt;
            }
        }
        if let Some(roll_up) = &self.roll_up {
            if let Some(row) = lattice.rows.get_mut(RollUp::row(self.spin, dt)) {
                roll_up.apply(row);
            }
        }
    }

    fn after_step(&mut self, axial_force: f64) -> Result<(), String> {
        if let Some(m) = &mut self.momentum {
            m.push(axial_force);
        }
        Ok(())
    }

    fn rotor(&self) -> Option<RotorWake<'_>> {
        let momentum = self.momentum.as_ref()?;
        Some(RotorWake { momentum, shape_thrust_coefficients: &[], relaxation_changes: &[] })
    }

    /// None: a free wake starts impulsively and builds its own wake. (Started from the
    /// prescribed helix, the bo105-pitch-2p test case loses 12% of its mean thrust in 5
    /// revolutions, against 6% impulsively: how a free wake should start is the free-wake
    /// issue's study.)
    fn initial_layout(&self) -> Option<RigidWake> {
        None
    }
}
