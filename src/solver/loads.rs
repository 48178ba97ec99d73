//! The sectional force that the lifting lines and the lifting surface share (module docs of
//! `solver`, *Sectional forces*), and what both do with a wake rigid in the blade frame: the
//! test for the kernel path and the developed start. Free functions of plain arrays and
//! small structs, independent of either solver's state.
//!
//! What a solver calls here rather than writing again: [`section_force`] for each
//! section's force, [`kernel_wake`] before building influence kernels,
//! [`developed_layout`] and [`lay_developed_wake`] for a start on a developed wake. A new
//! sectional model touches nothing here (it is `model.rs`'s [`super::SectionModel`] and
//! its [`super::WakeSampling`]); a new wake model neither: the solvers ask only the
//! [`WakeModel`] trait (`advance`, `after_step`, `rigid`, `initial_layout`), so a model
//! whose rows sit by age (`rigid`) gets the kernels, and one that samples the induced
//! velocity gets `field.rs`'s field of every filament.

use super::{BladePose, Influence, SolverError, StepLoads};
use crate::wake::lattice::WakeLattice;
use crate::wake::model::{RigidWake, WakeModel};

/// What a section's force needs besides its pose.
#[derive(Clone, Copy, Debug)]
pub(super) struct SectionFlow {
    /// Lift per unit span (N/m), normal to the effective inflow.
    pub lift: f64,
    /// Induced angle `ε` (rad, positive = upwash).
    pub eps: f64,
    /// Profile drag coefficient at the section's angle of attack.
    pub drag_coefficient: f64,
    /// Air density (kg/m³).
    pub rho: f64,
    /// Undisturbed relative speed `V` (m/s).
    pub speed: f64,
    /// Semichord `b` (m).
    pub semichord: f64,
}

/// Section `j`'s force per unit span in `pose` added to `loads` (lift, force, its point at
/// the quarter chord, the induced angle): the lift along `l̂ = (n̂ − ε t̂)/√(1+ε²)`, the
/// profile drag `½ρV²c c_d` along `d̂ = (t̂ + ε n̂)/√(1+ε²)`. A load that is not finite is
/// an error of step `step_no` at section `j`.
pub(super) fn section_force(
    loads: &mut StepLoads,
    pose: &BladePose,
    j: usize,
    flow: SectionFlow,
    step_no: usize,
) -> Result<(), SolverError> {
    let SectionFlow { lift, eps, drag_coefficient: cd, rho, speed: v, semichord: bb } = flow;
    let norm = libm::sqrt(1.0 + eps * eps);
    let l_hat = (pose.n_hat[j] - pose.t_hat[j] * eps) / norm;
    let d_hat = (pose.t_hat[j] + pose.n_hat[j] * eps) / norm;
    let drag = 0.5 * rho * v * v * 2.0 * bb * cd;
    let force = l_hat * lift + d_hat * drag;
    if !(lift.is_finite() && force.is_finite()) {
        return Err(SolverError { step: step_no, section: Some(j), message: "sectional load is not finite".into() });
    }
    loads.lift.push(lift);
    loads.force.push(force);
    loads.at.push(pose.mid[j] + pose.t_hat[j] * (-0.5 * bb));
    loads.induced_angle.push(eps);
    Ok(())
}

/// The wake's rigid geometry when the kernel path applies: kernels asked for
/// (`influence`), a rigid wake, and a system whose pose turns at the wake's rate (`spin`,
/// [`super::LiftingSystem::rigid_spin`]). Kernels built for an earlier
/// [`RigidWake::epoch`] are stale.
pub(super) fn kernel_wake(influence: Influence, wake_model: &dyn WakeModel, spin: Option<f64>) -> Option<RigidWake> {
    if influence != Influence::Kernels {
        return None;
    }
    let rigid = wake_model.rigid()?;
    (spin == Some(rigid.spin)).then_some(rigid)
}

/// The rigid wakes the kernel path blends for the next step ([`WakeModel::rigid_phases`]),
/// where `influence` asks for kernels and every one turns with the system (`spin`); `None`
/// otherwise (the direct sums).
pub(super) fn kernel_phases(
    influence: Influence,
    wake_model: &dyn WakeModel,
    spin: Option<f64>,
) -> Option<Vec<(f64, RigidWake)>> {
    if influence != Influence::Kernels {
        return None;
    }
    let phases = wake_model.rigid_phases()?;
    (!phases.is_empty() && phases.iter().all(|(_, r)| spin == Some(r.spin))).then_some(phases)
}

/// Where a start on a developed wake lays its rows: the wake model's start layout
/// ([`WakeModel::initial_layout`]), for a solver that has not stepped (`steps_done` 0) and
/// keeps a bounded wake (`max_rows`); `None`: no developed start.
pub(super) fn developed_layout(wake_model: &dyn WakeModel, steps_done: usize, max_rows: usize) -> Option<RigidWake> {
    let rigid = wake_model.initial_layout()?;
    (steps_done == 0 && max_rows != usize::MAX).then_some(rigid)
}

/// A developed wake: `max_rows` rows already shed from `te` with ring strengths `gamma`,
/// laid where `rigid` puts them by age, as the next step sees them (time step `dt`). A
/// developed wake has no starting vortex: its start is infinitely far behind.
pub(super) fn lay_developed_wake(
    wake: &mut WakeLattice,
    te: &[glam::DVec3],
    gamma: &[f64],
    rigid: &RigidWake,
    max_rows: usize,
    dt: f64,
) {
    for _ in 0..max_rows {
        wake.release(te, gamma, max_rows);
    }
    rigid.lay_lattice(wake, te, dt, |i| rigid.turn(i, dt));
    wake.truncated = true;
}
