//! A run of one model on one case, step by step: what the command line, the web worker and
//! the tests drive. It owns the model's engine (through [`Stepper`], whichever engine it
//! is) and the histories, and turns them into the result file's model entry (`results.rs`;
//! the analysis window, means and harmonics in `revolutions.rs`).

mod results;
mod revolutions;

use super::continuation::Continuation;
use super::engine::{self, Start};
use super::setup;
use super::stepper::{Stepper, System};
use crate::case::result::{ModelResult, RotorModelResult, VortexPass};
use crate::case::{Case, Model, RotorCase, WakeKind, WingCase, DEFAULT_CONVERGENCE_TOLERANCE};
use crate::rotor::Rotor;
use crate::solver::{Influence, SolverError};
use crate::wake::lattice::trailed_strength;
use crate::wake::model::peak_section;
use crate::wake::tree::TreeSettings;
use glam::DVec3;
use revolutions::Revolutions;
use std::f64::consts::PI;

pub use revolutions::MAX_WINDOW_REVOLUTIONS;

/// Histories recorded every step.
#[derive(Clone, Debug, Default)]
struct History {
    time_s: Vec<f64>,
    /// Rotor: thrust (N); wing: lift (N).
    force: Vec<f64>,
    /// Rotor: torque (N m).
    torque: Vec<f64>,
}

/// The most azimuths per revolution at which a result keeps its spanwise loads.
pub const SPAN_SAMPLES_PER_REV: usize = 36;

/// The revolutions a run with a convergence tolerance must have run before a wake whose
/// iteration did not settle stops it at the cap (`Simulation::unsettled_at_cap`): a
/// semi-empirical shape's laid `C_T` substitutes twice, then takes secant steps and
/// bisects its bracket; every run of `tests/hover_wake_grid.rs` that settles does so in 3
/// to 17 revolutions, and a run cut shorter than 10 (a test's, a quick look) ends
/// unconverged as asked, with no verdict.
pub const VERDICT_REVOLUTIONS: usize = 10;

/// One model's run.
pub struct Simulation {
    engine: Box<dyn Stepper>,
    model: Model,
    total_steps: usize,
    /// Rotor: excitation frequencies (/rev) whose thrust harmonics the result reports.
    excitation_per_rev: Vec<f64>,
    /// Rotor: stop when a revolution changes the window's mean thrust by less than this.
    convergence_tolerance: Option<f64>,
    /// Rotor: the analysis window's means, their changes and the spanwise averages.
    revolutions: Revolutions,
    history: History,
    error: Option<SolverError>,
    /// Rotor: the blade pitch at 0.75 R without harmonics (deg), for the coefficients.
    collective_075r_deg: f64,
    /// Rotor: the layings a solved steady start took (`driver::steady`), if it started so.
    solved_start_layings: Option<u32>,
    /// Rotor: the section whose circulation the wake's tip vortex carries
    /// (`setup::tip_vortex_split`), where the wake has one.
    tip_vortex_split: Option<(usize, f64)>,
    /// Rotor: the solved steady start's last secant slope (`SteadyStart::slope`), handed on
    /// to a continued run's first laying.
    solved_start_slope: Option<f64>,
}

impl Simulation {
    /// Sets up `model` on a (validated) case. A rotor starts from a developed wake (see
    /// `Solver::start_steady`), a wing impulsively.
    pub fn new(case: &Case, model: Model) -> Result<Self, String> {
        match case {
            Case::Rotor(c) => Self::rotor(c, model, Start::Developed),
            Case::Wing(c) => Self::wing(c, model),
        }
    }

    /// [`Self::new`], but a rotor too starts impulsively, its wake built from nothing (the
    /// seed's start; for comparing with a free wake, which always starts so).
    pub fn new_impulsive(case: &Case, model: Model) -> Result<Self, String> {
        match case {
            Case::Rotor(c) => Self::rotor(c, model, Start::Impulsive),
            Case::Wing(c) => Self::wing(c, model),
        }
    }

    /// [`Self::new`], but a steady rotor's lifting lines too start from the blade-element
    /// estimate, their fixed point not solved first (`driver::steady`): the march alone,
    /// the reference the steady start is checked against.
    pub fn new_estimated(case: &Case, model: Model) -> Result<Self, String> {
        match case {
            Case::Rotor(c) => Self::rotor(c, model, Start::Estimated),
            Case::Wing(c) => Self::wing(c, model),
        }
    }

    /// [`Self::new`] for a rotor on a prescribed wake, its developed start shifted by what
    /// a neighbouring converged run hands on (`driver::continuation`); any other case (a
    /// free wake, a wing) starts as in [`Self::new`].
    pub fn continued(case: &Case, model: Model, from: &Continuation) -> Result<Self, String> {
        match case {
            Case::Rotor(c) if c.solver.wake == WakeKind::Prescribed => {
                Self::rotor(c, model, Start::Continued(from.clone()))
            }
            _ => Self::new(case, model),
        }
    }

    fn rotor(case: &RotorCase, model: Model, start: Start) -> Result<Self, String> {
        let engine::RotorEngine { engine, stepping: st, steady } = engine::rotor(case, model, start)?;
        let tip_vortex_split = match engine.system() {
            System::Rotor(rotor) if model != Model::Bemt => setup::tip_vortex_split(case, rotor),
            _ => None,
        };
        let excitation_per_rev = setup::excitation_per_rev(case);
        let mut revolutions = Revolutions::new(st.steps_per_rev, &excitation_per_rev);
        if let Some(s) = &steady {
            // The solved state is a steady state: its thrust is the mean the first
            // revolution's change is measured against.
            revolutions.seed(s.state.axial_force);
        }
        Ok(Self {
            engine,
            model,
            total_steps: st.total_steps,
            revolutions,
            excitation_per_rev,
            convergence_tolerance: case.solver.convergence_tolerance,
            history: History::default(),
            error: None,
            collective_075r_deg: setup::collective_075r_deg(case),
            solved_start_layings: steady.as_ref().map(|s| s.layings as u32),
            solved_start_slope: steady.and_then(|s| s.slope),
            tip_vortex_split,
        })
    }

    fn wing(case: &WingCase, model: Model) -> Result<Self, String> {
        let dt = case.solver.time_step_s.ok_or("solver.time_step_s is required for a wing")?;
        let total = case.solver.steps.ok_or("solver.steps is required for a wing")? as usize;
        let rows = case.solver.wake_rows.map(|r| r as usize).unwrap_or(total);
        Ok(Self {
            engine: engine::wing(case, model, dt, rows)?,
            model,
            total_steps: total,
            excitation_per_rev: Vec::new(),
            convergence_tolerance: None,
            revolutions: Revolutions::default(),
            history: History::default(),
            error: None,
            collective_075r_deg: f64::NAN,
            solved_start_layings: None,
            solved_start_slope: None,
            tip_vortex_split: None,
        })
    }

    /// Chooses kernels or direct sums for the known wake's influence (kernels by default;
    /// see `solver::Influence`).
    pub fn set_influence(&mut self, influence: Influence) {
        self.engine.set_influence(influence)
    }

    /// The known wake's influence at the next step by `influence` (see
    /// `Solver::known_wake_influence`).
    pub fn known_wake_influence(&mut self, influence: Influence) -> Vec<f64> {
        self.engine.known_wake_influence(influence)
    }

    /// The model this run uses.
    pub fn model(&self) -> Model {
        self.model
    }

    /// Steps the run will take.
    pub fn total_steps(&self) -> usize {
        self.total_steps
    }

    /// Rotor: steps per revolution (0 for a wing).
    pub fn steps_per_rev(&self) -> usize {
        self.revolutions.steps_per_rev
    }

    /// Rotor: revolutions in the analysis window of means, harmonics and convergence: the
    /// period of the motion (see `revolutions.rs`); 0 for a wing.
    pub fn window_revolutions(&self) -> usize {
        self.revolutions.window.map_or(0, |w| w.revolutions)
    }

    /// Steps taken.
    pub fn steps_done(&self) -> usize {
        self.history.time_s.len()
    }

    /// True when all steps ran, a rotor met its convergence tolerance, or the run stopped
    /// on an error.
    pub fn done(&self) -> bool {
        self.error.is_some() || self.steps_done() >= self.total_steps || self.converged()
    }

    /// The relative change of the window's mean thrust at the last revolution's end
    /// (rotor; `None` before two).
    pub fn last_relative_change(&self) -> Option<f64> {
        self.revolutions.last_relative_change()
    }

    /// True when the case asked to stop at convergence and the run got there.
    fn converged(&self) -> bool {
        self.convergence_tolerance.is_some_and(|t| self.converged_within(t))
    }

    /// Converged within the case's tolerance, or (none given) the presets' default.
    fn converged_or_default(&self) -> bool {
        self.converged_within(self.convergence_tolerance.unwrap_or(DEFAULT_CONVERGENCE_TOLERANCE))
    }

    /// The mean thrust changed by less than `tolerance` over the last two revolutions (a
    /// run started at its solved steady state: over its first, against the solution) and
    /// the wake, where it iterates to a fixed point, is there (`WakeModel::settled`: a
    /// semi-empirical wake's laid `C_T` estimated within `tolerance` of its fixed point, as
    /// a shape iterated at a slope near 1 moves the thrust little per revolution while
    /// still far from where it settles; the relaxed wake's nodes).
    fn converged_within(&self, tolerance: f64) -> bool {
        self.revolutions.converged_within(tolerance) && self.engine.wake_settled(tolerance)
    }

    /// The error that stopped the run, if any.
    pub fn error(&self) -> Option<&SolverError> {
        self.error.as_ref()
    }

    /// Runs up to `max_steps` more steps; returns the steps done so far. An error stops the
    /// run (and is returned again by [`Self::error`]); the histories keep what was computed.
    pub fn advance(&mut self, max_steps: usize) -> Result<usize, SolverError> {
        if let Some(e) = &self.error {
            return Err(e.clone());
        }
        let end = (self.steps_done() + max_steps).min(self.total_steps);
        while self.steps_done() < end && !self.converged() {
            let s = match self.engine.step() {
                Ok(s) => s,
                Err(e) => {
                    self.error = Some(e.clone());
                    return Err(e);
                }
            };
            if let Some(step) = self.engine.span() {
                let omega = self.rotor_system().map_or(0.0, |r| r.omega);
                self.revolutions.span.add((omega * s.t * 180.0 / PI).rem_euclid(360.0), s.t, step);
            }
            self.history.time_s.push(s.t);
            self.history.force.push(s.force);
            self.history.torque.push(s.torque);
            self.revolutions.after_step(&self.history.force);
        }
        if let Some(e) = self.unsettled_at_cap() {
            self.error = Some(e.clone());
            return Err(e);
        }
        Ok(self.steps_done())
    }

    /// A run with a convergence tolerance that reached its last step unconverged, after at
    /// least [`VERDICT_REVOLUTIONS`], while its wake's iteration did not settle
    /// (`WakeModel::unsettled`): stopped with the wake's reason. A run of fixed revolutions
    /// (no tolerance), or one shorter than that, ends as asked.
    fn unsettled_at_cap(&self) -> Option<SolverError> {
        let tolerance = self.convergence_tolerance?;
        let revolutions = self.steps_done() / self.steps_per_rev().max(1);
        if self.steps_done() < self.total_steps || self.converged() || revolutions < VERDICT_REVOLUTIONS {
            return None;
        }
        let message = self.engine.wake_unsettled(tolerance)?;
        Some(SolverError { step: self.steps_done(), section: None, message })
    }

    /// Runs to the end.
    pub fn run(&mut self) -> Result<(), SolverError> {
        self.advance(usize::MAX).map(|_| ())
    }

    /// Wake filaments now, all blades, the far wake merged as the blades see it (see
    /// `Solver::merged_segments`): `(endpoints [ax,ay,az,bx,by,bz]*, Γ per filament)`.
    pub fn wake_segments(&self) -> (Vec<f32>, Vec<f32>) {
        let Some((segs, images)) = self.engine.drawn_segments() else { return (Vec::new(), Vec::new()) };
        let mut xyz = Vec::with_capacity(segs.len() * 6 * images.len());
        let mut g = Vec::with_capacity(segs.len() * images.len());
        for r in &images {
            for i in 0..segs.len() {
                let (a, b, gamma, _) = segs.get(i);
                for p in [*r * a, *r * b] {
                    xyz.extend([p.x as f32, p.y as f32, p.z as f32]);
                }
                g.push(gamma as f32);
            }
        }
        (xyz, g)
    }

    /// Blade 0's tip vortex now, row by row (newest first), as `[wake age ψ_w (rad), r/R,
    /// z/R]`: per row, the radius and the height (over the blade's tip trailing-edge node)
    /// of its tip-vortex point ([`tip_vortex_point`]). `None` for BEMT and wings.
    pub fn tip_vortex(&self) -> Option<Vec<[f64; 3]>> {
        let rotor = self.rotor_system()?;
        let (wake, pose) = self.engine.lattice()?;
        let z0 = pose.te.last()?.z;
        let dt = 2.0 * PI / (rotor.omega * self.steps_per_rev() as f64);
        let rows = wake.rows.iter().enumerate();
        let out = rows
            .map(|(i, row)| {
                let p = tip_vortex_point(row);
                [rotor.omega * (i + 1) as f64 * dt, libm::hypot(p.x, p.y) / rotor.radius, (p.z - z0) / rotor.radius]
            })
            .collect();
        Some(out)
    }

    /// The closest pass of another blade's tip vortex to blade 0's lifting line now: over
    /// every other blade's wake (blade 0's rows turned by the blade images), the least
    /// distance from a section's lifting-line point to the tip vortex polyline of
    /// [`Self::tip_vortex`]'s points. A lifting line holds where the vortices it meets
    /// pass at more than about a chord (its sections see the downwash at one point, or at
    /// the chord's probes; a vortex nearer than the chord varies across the span faster
    /// than the line resolves); the result reports the pass so that a user sees where it
    /// does not. `None` for BEMT, wings and single-bladed rotors.
    pub fn closest_vortex_pass(&self) -> Option<VortexPass> {
        let rotor = self.rotor_system()?;
        let (wake, _) = self.engine.lattice()?;
        let (pose, images) = self.engine.blade_pose();
        let points: Vec<DVec3> = wake.rows.iter().map(tip_vortex_point).collect();
        let line = pose.line_points();
        let dt = 2.0 * PI / (rotor.omega * self.steps_per_rev() as f64);
        let mut best: Option<VortexPass> = None;
        for (blade, image) in images.iter().enumerate().skip(1) {
            for (i, w) in points.windows(2).enumerate() {
                let (a, b) = (*image * w[0], *image * w[1]);
                for (j, &p) in line.iter().enumerate() {
                    let d = point_segment_distance(p, a, b);
                    if best.as_ref().is_none_or(|v| d < v.distance_m) {
                        best = Some(VortexPass {
                            distance_m: d,
                            distance_chords: d / rotor.chord[j],
                            r_m: rotor.r[j],
                            blade: blade as u32,
                            wake_age_deg: rotor.omega * (i + 1) as f64 * dt * 180.0 / PI,
                        });
                    }
                }
            }
        }
        best
    }

    /// Blade outlines (leading edge, trailing edge, root and tip chords), all blades, as
    /// line segments `[ax,ay,az,bx,by,bz]*`.
    pub fn blade_outline(&self) -> Vec<f32> {
        let (pose, images) = self.engine.blade_pose();
        // Leading edge = quarter chord moved forward by a third of (TE − qc).
        let le: Vec<_> = pose.qc.iter().zip(&pose.te).map(|(q, t)| *q - (*t - *q) / 3.0).collect();
        let mut out = Vec::new();
        for r in &images {
            let mut line = |a: DVec3, b: DVec3| {
                for p in [*r * a, *r * b] {
                    out.extend([p.x as f32, p.y as f32, p.z as f32]);
                }
            };
            for k in 0..le.len() - 1 {
                line(le[k], le[k + 1]);
                line(pose.te[k], pose.te[k + 1]);
            }
            line(le[0], pose.te[0]);
            line(le[le.len() - 1], pose.te[le.len() - 1]);
        }
        out
    }

    /// The histories so far as a JSON object (small: for progress plots).
    pub fn history_json(&self) -> serde_json::Value {
        results::history_json(self)
    }

    /// This model's entry of the result file.
    pub fn result(&self) -> ModelResult {
        match self.engine.system() {
            System::Rotor(rotor) => ModelResult::Rotor(results::rotor(self, rotor)),
            System::Wing(wing) => ModelResult::Wing(results::wing(self, wing)),
        }
    }

    /// Wake lattice nodes held now (blade 0's lattice; the other blades are its images):
    /// what the cost model's `peak_lattice_nodes` counts.
    pub fn lattice_nodes(&self) -> usize {
        self.engine.lattice().map_or(0, |(wake, _)| wake.rows.iter().map(|r| r.pos.len()).sum())
    }

    /// The velocity (m/s) that the whole system induces now at every node of blade 0's
    /// wake, newest row first, by the tree code `tree` or (`None`) the direct sums: what
    /// a free wake moves with (tests and the benchmark compare the two).
    pub fn wake_node_velocities(&self, tree: Option<TreeSettings>) -> Vec<DVec3> {
        self.engine.wake_node_velocities(tree)
    }

    /// The rotor of a rotor run (`None` for a wing).
    pub fn rotor_system(&self) -> Option<&Rotor> {
        match self.engine.system() {
            System::Rotor(r) => Some(r),
            System::Wing(_) => None,
        }
    }

    /// What this run, finished with `result`, hands to a neighbouring run
    /// ([`Continuation::of`], with the solved start's slope); `None` for a wing or a run
    /// that did not converge.
    pub fn continuation(&self, result: &RotorModelResult) -> Option<Continuation> {
        let rotor = self.rotor_system()?;
        Continuation::of(rotor, result).map(|c| Continuation { inflow_slope: self.solved_start_slope, ..c })
    }

    /// Wake filaments now (per model, all blades).
    pub fn wake_segment_count(&self) -> usize {
        self.engine.segment_count()
    }
}

/// A row's tip-vortex point: the mean position of the nodes outboard of the row's section
/// of peak |Γ|, weighted by the strength of the filament each trails (the vorticity that
/// rolls up into the tip vortex; Landgrebe's shape lays exactly these nodes on his tip
/// vortex). A row whose tip side trails nothing takes its outermost node.
fn tip_vortex_point(row: &crate::wake::lattice::WakeRow) -> DVec3 {
    let (mut w, mut sum) = (0.0, DVec3::ZERO);
    for (k, p) in row.pos.iter().enumerate().skip(peak_section(&row.gamma) + 1) {
        let g = trailed_strength(&row.gamma, k).abs();
        w += g;
        sum += g * *p;
    }
    if w == 0.0 {
        return row.pos.last().copied().unwrap_or_default();
    }
    sum / w
}

/// The distance (m) from `p` to the segment `a → b`.
fn point_segment_distance(p: DVec3, a: DVec3, b: DVec3) -> f64 {
    let ab = b - a;
    let l2 = ab.length_squared();
    let t = if l2 > 0.0 { ((p - a).dot(ab) / l2).clamp(0.0, 1.0) } else { 0.0 };
    (p - (a + ab * t)).length()
}
