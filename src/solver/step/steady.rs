//! A lifting line's steady state on a rigid wake, solved at once instead of marched to.
//!
//! ## What the time march converges to
//!
//! A rotor in steady hover or axial flight (no pitch or flap harmonics) on a rigid wake
//! ([`crate::wake::model::RigidWake`]: the helix, a semi-empirical shape) sees the same
//! flow at every step once it has settled: every section's state is the steady state of
//! its `Q_j`, and every row of the kept wake carries the same ring strengths, the bound
//! circulation `Γ`. A step from that state, by the phases of [`Solver::step`], solves
//!
//! `Γ_j = kf_j G_j(Q_j)` (with a polar times the secant ratio `s(G_j)`),
//! `Q_j = Q_kin,j + Σ_k w_k (w_old(Γ) + A Γ)_{j,k}`,
//!
//! with `w_old(Γ)` the known wake's samples when every row carries `Γ` and `A` the new
//! row's (and an implicit near panel's) influence, and gives back the same `Γ`. Both are
//! linear in `Γ`, so `Q = Q_kin + B Γ` with
//!
//! `B[j, m] = Σ_k w_k (w_old(e_m) + A e_m)_{j,k}`,
//!
//! the known wake at unit ring strength `e_m` on every row. On equal rows the step's
//! kernel sum telescopes (`kernels::steady_known`): the shed kernels of the groups cancel
//! pairwise and `w_old(e_m)` is every group's trailed kernel plus the trailing edge's shed
//! kernel, about half of a kernel build's evaluations. The solver keeps those kernels
//! (the same wake, epoch and pose as its first step's): the run's first step builds only
//! the groups' shed kernels, and keeps them all while the wake is held. `G_j` is the section's steady
//! response, `G_j = g1_j Q_j` ([`SectionModel::steady`]: USLL the steady gains of its
//! rational fits, LL `G = Q`), and the equation is the step's affine equation with the
//! steady gains in place of one step's and `B` in place of `A`: solved by the same Newton
//! starts ([`solve_steady_circulation`]).
//!
//! The time march reaches this fixed point only through its memory: a row keeps the
//! circulation it was shed with for the whole kept wake, so near zero thrust, where the
//! far turns of the wake matter, a run from the blade-element start drifts for tens of
//! revolutions, and renewing every row at once (the Jacobi iteration of the same
//! equation) diverges there (its loop gain exceeds one). The direct solve has neither.
//!
//! What the wake's laying needs (the helix's inflow, a semi-empirical shape's `C_T`) is an
//! outer fixed point in one variable, iterated by the driver (`driver::steady`) on fresh
//! solvers; here the wake stays as laid.
//!
//! ## Why it equals the march
//!
//! Nothing is new: the samples are the step's kernels summed (to rounding), the section responses
//! ([`SectionState::steady`](crate::section::time_domain::SectionState::steady)) are the
//! fixed points of the step's recursions, and the loads are the step's loads of that
//! state. A march started from the solution ([`Solver::start_steady`] at its `Q`) stays
//! there to rounding (the test `steady_start`).

use super::Solver;
use crate::solver::circulation::{solve_steady_circulation, Circulation, Iteration};
use crate::solver::kernels::{steady_known, Kernels};
use crate::solver::loads::kernel_wake;
use crate::solver::{LiftingSystem, SolverError};

/// A lifting line's steady state on its wake as laid ([`Solver::steady_state`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyState {
    /// Every section's `Q` (rad): the angle [`Solver::start_steady`] takes to start there.
    pub q: Vec<f64>,
    /// The bound circulation (m²/s).
    pub gamma: Vec<f64>,
    /// The force along the wake's axis (N): a rotor's thrust, every step of the state.
    pub axial_force: f64,
    /// Newton iterations of the steady equation.
    pub iterations: u32,
}

impl<S: LiftingSystem> Solver<S> {
    /// The steady state of this solver's sections on its wake as the wake model lays it
    /// (see the module docs), Newton started from the sections' `q_start` (rad). The
    /// solver is left started at it (as by [`Self::start_steady`] at its `Q`).
    ///
    /// `Ok(None)` where there is no developed start (a solver that has stepped, a wake
    /// without a start layout or keeping every row) or `q_start` has another length; an
    /// error where the steady equation has no solution Newton finds.
    pub fn steady_state(&mut self, q_start: &[f64]) -> Result<Option<SteadyState>, SolverError> {
        if !self.start_steady(q_start) {
            return Ok(None);
        }
        let Some(rigid) = self.wake_model.rigid() else { return Ok(None) };
        let n = self.gamma.len();
        let nc = self.probes.len();
        let np = n * nc;
        let posed = self.next_pose();
        let at = self.probes_at(&posed);
        let mut kernels = Kernels::new(&at, &self.num.cores, &rigid, self.num.dt);
        let known = steady_known(&mut kernels, &at, &self.num, &rigid, self.wake.len());
        let a = kernels.new_row.clone();
        let mut b = vec![0.0; n * n];
        for j in 0..n {
            for m in 0..n {
                b[j * n + m] = (0..nc)
                    .map(|k| {
                        let p = j * nc + k;
                        self.probes.w_q[k] * (known[m * np + p] + a[p * n + m])
                    })
                    .sum();
            }
        }
        let q_kin = posed.pose.q_kin.clone();
        let steady: Vec<(f64, f64)> = self
            .fits
            .iter()
            .map(|f| {
                let g0 = self.model.steady(f, 0.0).1;
                (g0, self.model.steady(f, 1.0).1 - g0)
            })
            .collect();
        let start = self.gamma.clone();
        let it = Iteration {
            gamma: &start,
            alpha_e: &self.alpha_e,
            tolerance: self.num.tolerance,
            max_iterations: self.num.max_iterations,
            step_no: 0,
        };
        let circ = solve_steady_circulation(&q_kin, b.clone(), &steady, &self.step_sections(), &it)?;
        let q: Vec<f64> =
            (0..n).map(|j| q_kin[j] + (0..n).map(|m| b[j * n + m] * circ.gamma[m]).sum::<f64>()).collect();
        self.set_sections_steady(&q);
        let gamma = self.gamma.clone();
        self.set_wake_gamma(&gamma);
        let w_old: Vec<f64> = (0..np).map(|p| (0..n).map(|m| known[m * np + p] * gamma[m]).sum()).collect();
        let held = Circulation { gamma: gamma.clone(), kf: circ.kf, iterations: circ.iterations };
        let (loads, _, _) = self.loads(&posed.pose, w_old, &a, &held, 1)?;
        let axial_force = self.system.axial_force(&loads);
        // The march's first step finds its trailed kernels built (the same wake, epoch and
        // pose), where it takes the kernel path.
        if kernel_wake(self.num.influence, self.wake_model.as_ref(), self.system.rigid_spin()).is_some() {
            self.kernels = vec![(1.0, kernels)];
        }
        Ok(Some(SteadyState { q, gamma, axial_force, iterations: circ.iterations }))
    }

    /// Every row of the wake carries the ring strengths `gamma`.
    fn set_wake_gamma(&mut self, gamma: &[f64]) {
        for row in &mut self.wake.rows {
            row.gamma.copy_from_slice(gamma);
        }
    }
}
