//! The force-free wake ([`FreeWake`]): every node moves with the local flow that the whole
//! system induces ([`InducedField`]), up to an age.

use super::momentum::MomentumInflow;
use super::{InducedField, Release, RigidWake, RotorWake, WakeModel};
use crate::wake::lattice::WakeLattice;
use glam::DVec3;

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
        }
    }

    /// Evaluates the induced velocity at every free node and sets each free row's rate
    /// (the type's docs) and the frozen rows' velocity.
    fn evaluate(&mut self, lattice: &mut WakeLattice, field: &dyn InducedField) {
        let u_inf = self.freestream;
        let free = self.free_rows.min(lattice.rows.len());
        let points: Vec<DVec3> = lattice.rows.range(..free).flat_map(|row| row.pos.iter().copied()).collect();
        let induced = field.velocities(lattice, &points);
        self.frozen_velocity = u_inf;
        let mut at = 0;
        for (i, row) in lattice.rows.iter_mut().enumerate() {
            if i >= free {
                row.vel_prev = None;
                row.rate = None;
                continue;
            }
            let v_ind = &induced[at..at + row.pos.len()];
            at += row.pos.len();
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
            self.evaluate(lattice, field);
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
