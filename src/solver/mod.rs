//! The time-marching solver of seed Fig. 1, shared by fixed wings and rotors, with the two
//! sectional models behind one interface ([`Model`]).
//!
//! ## One time step (from `t_{n−1}` to `t_n`)
//!
//! 1. Pose the blade at `t_n` ([`LiftingSystem::pose`]); the wake rows were convected to
//!    `t_n` at the end of the previous step.
//! 2. **Old wake** — every filament whose strength is already known — induces a velocity
//!    at the chord probes (see below for what is sampled where). It is computed once per
//!    step (the costly part).
//! 3. **New row**: the filaments that carry this step's unknown bound circulation `Γ_n`
//!    (the blade ring's chordwise sides, the newest shed vortex on the trailing edge, the
//!    other blades' bound vortices) induce `A Γ_n`, linear in `Γ_n`.
//! 4. Sectional loads and the bound circulation from the model, restarting the section
//!    states from the step's beginning at every iteration; repeat 3–4 until the normalized
//!    change of `Γ_n` is below the tolerance.
//! 5. Release the trailing edge as a new wake row with ring strength `Γ_n`, convect the
//!    wake to `t_{n+1}`, advance time.
//!
//! Step 4 is a fixed point `Γ = F(Γ)` in which `F` is affine (the section update is affine
//! in its end-of-step input, and the new row enters linearly). The plain fixed-point
//! iteration diverges for LL — the newest shed vortex sits a quarter chord behind the
//! 3/4-chord point, a loop gain of about −2 — so each iteration takes a Newton correction
//! with the exact Jacobian `K g₁ B`. It converges in one correction; the loop still checks
//! the change and errors when `max_iterations` is reached.
//!
//! ## What induces what
//!
//! * **USLL** (seed "Three-Dimensional Formulation"): at `N_C` chord probes per section,
//!   the trailed filaments of all blades plus the other blades' bound vortices. The blade's
//!   own shed wake is already in `C(k)`; following the seed, the other blades' shed
//!   filaments are left out too.
//! * **LL**: at the 3/4-chord point, the whole wake (trailed and shed) of every blade plus
//!   the other blades' bound vortices; everything except its own bound vortex.
//! * In both, a blade's **own trailed filaments** (its ring's chordwise sides and its
//!   trailed wake) are sampled on its lifting line — the middle of each section's bound
//!   segment — and their velocity is taken uniform over the chord. The chordwise variation
//!   of a blade's own near wake is a lifting-surface effect of the same order as the
//!   bound vortex's own 3D correction, which a lifting line does not carry; sampling the
//!   one without the other loses 8.7% of the elliptic wing's lift at AR 6.4 (1% at AR 25),
//!   while sampling on the line reproduces Prandtl, Sclavounos and OLAF (tests
//!   `wing_steady_elliptic`, `wing_heave_sclavounos`). Other blades' wakes, whose
//!   chordwise variation is the physics the probes are for (a wake passing under the next
//!   blade), are sampled at the probes; filaments farther than [`FAR_FIELD_CHORDS`] chords
//!   from a section are taken linear along its chord.
//!
//! ## Sectional forces
//!
//! Lift per unit span `L = L_c + L_nc` acts normal to the effective inflow, which is the
//! undisturbed flow `t̂` turned by the induced angle `ε` (the induced part of `Q`):
//! `l̂ = (n̂ − ε t̂)/√(1+ε²)`. Profile drag `D = ½ ρ V² c c_d(α)` acts along
//! `d̂ = (t̂ + ε n̂)/√(1+ε²)`, with `α = Q` less the camber's share.

pub mod ll;
pub mod simulation;
pub mod usll;

use crate::case::Model;
use crate::section::chord::ChordProbes;
use crate::section::time_domain::{SectionFits, SectionState};
use crate::wake::biot_savart::{self, CoreModel, Segments};
use crate::wake::lattice::WakeLattice;
use glam::{DMat3, DVec3};

/// Beyond this distance (in chords) a filament's velocity along a chord is taken linear
/// (see `biot_savart::induced_on_chord`).
pub const FAR_FIELD_CHORDS: f64 = 3.0;

/// Per-section constants of a lifting line.
#[derive(Clone, Debug, Default)]
pub struct SectionConstants {
    /// Semichord `b` (m).
    pub semichord: Vec<f64>,
    /// Spanwise width of the section (m).
    pub width: Vec<f64>,
    /// Undisturbed relative speed `V` (m/s).
    pub speed: Vec<f64>,
    /// Lift-slope factor `a0 β` (1/rad): lift slope times Prandtl-Glauert factor.
    pub lift_factor: Vec<f64>,
    /// Pitch axis position `a` (semichords aft of mid-chord).
    pub pitch_axis: Vec<f64>,
}

impl SectionConstants {
    /// Number of sections.
    pub fn len(&self) -> usize {
        self.semichord.len()
    }
    /// True for a line without sections.
    pub fn is_empty(&self) -> bool {
        self.semichord.is_empty()
    }
}

/// Blade 0's geometry and kinematics at one instant (inertial frame).
#[derive(Clone, Debug, Default)]
pub struct BladePose {
    /// Quarter-chord points at the span nodes (`sections + 1`).
    pub qc: Vec<DVec3>,
    /// Trailing-edge points at the span nodes.
    pub te: Vec<DVec3>,
    /// Mid-chord point of each section.
    pub mid: Vec<DVec3>,
    /// Chordwise unit vector (leading to trailing edge, along the undisturbed flow).
    pub t_hat: Vec<DVec3>,
    /// Normal unit vector (suction side).
    pub n_hat: Vec<DVec3>,
    /// Kinematic part of `Q` (rad): angle of attack to the undisturbed flow, heave and pitch
    /// rate, camber.
    pub q_kin: Vec<f64>,
    /// Time derivative of the kinematic apparent-mass integral `I` (1/s).
    pub di_kin_dt: Vec<f64>,
}

/// What a wing or a rotor provides to the solver.
pub trait LiftingSystem {
    /// Per-section constants.
    fn sections(&self) -> &SectionConstants;
    /// Rotations that carry blade 0 onto every blade (the identity first).
    fn images(&self) -> &[DMat3];
    /// Blade 0 at time `t` (s).
    fn pose(&self, t: f64, pose: &mut BladePose);
    /// Velocity (m/s) that convects a prescribed wake node at `p`.
    fn prescribed_wake_velocity(&self, p: DVec3) -> DVec3;
    /// Air velocity far from the system (m/s), in the inertial frame.
    fn freestream(&self) -> DVec3;
    /// Profile drag coefficient at section angle of attack `alpha` (rad).
    fn drag_coefficient(&self, alpha: f64) -> f64;
    /// `Q` contributed by camber (rad), removed before looking up drag.
    fn camber_q(&self) -> f64;
    /// Called after every converged step with the step's loads.
    fn after_step(&mut self, loads: &StepLoads);
}

/// Numerical settings of a run.
#[derive(Clone, Debug)]
pub struct Numerics {
    /// Time step (s).
    pub dt: f64,
    /// Normalized change of `Γ` that ends a step's iteration.
    pub tolerance: f64,
    /// Iteration limit per step.
    pub max_iterations: u32,
    /// Vortex core model.
    pub core_model: CoreModel,
    /// Vortex core radius (m).
    pub core_radius: f64,
    /// Free wake (true) or prescribed.
    pub free_wake: bool,
    /// Wake rows kept.
    pub max_rows: usize,
    /// Rows at full resolution for the induced velocity on the blades; older rows are
    /// merged in growing groups (`usize::MAX`: never; see `wake::lattice`).
    pub fine_rows: usize,
    /// Chord probes (USLL).
    pub probes: ChordProbes,
}

/// A run that cannot go on.
#[derive(Clone, Debug, PartialEq)]
pub struct SolverError {
    /// Step (1-based) at which it happened.
    pub step: usize,
    /// Section index (0-based, from the root or the left tip).
    pub section: usize,
    /// What happened.
    pub message: String,
}

impl std::fmt::Display for SolverError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "step {}, section {}: {}", self.step, self.section, self.message)
    }
}

/// Loads of one converged step.
#[derive(Clone, Debug, Default)]
pub struct StepLoads {
    /// Time at the end of the step (s).
    pub t: f64,
    /// Bound circulation per section (m²/s).
    pub gamma: Vec<f64>,
    /// Lift per unit span (N/m).
    pub lift: Vec<f64>,
    /// Force per unit span, vector (N/m).
    pub force: Vec<DVec3>,
    /// Point where it acts (quarter chord).
    pub at: Vec<DVec3>,
    /// Induced angle `ε` (rad, positive = upwash).
    pub induced_angle: Vec<f64>,
    /// Iterations the step took.
    pub iterations: u32,
}

/// The time-marching solver for one model on one lifting system.
pub struct Solver<S: LiftingSystem> {
    /// The wing or rotor.
    pub system: S,
    model: Model,
    num: Numerics,
    fits: SectionFits,
    /// Probe positions/weights actually used (LL: the 3/4-chord point).
    probes: ChordProbes,
    states: Vec<SectionState>,
    gamma: Vec<f64>,
    i_ind_prev: Option<Vec<f64>>,
    /// The wake of blade 0.
    pub wake: WakeLattice,
    step: usize,
    pose: BladePose,
    /// Loads of the last converged step.
    pub last: StepLoads,
    rho: f64,
}

impl<S: LiftingSystem> Solver<S> {
    /// A solver at rest at `t = 0`.
    pub fn new(system: S, model: Model, num: Numerics, rho: f64) -> Self {
        let n = system.sections().len();
        let probes = match model {
            Model::Usll => num.probes.clone(),
            Model::Ll => ll::probes(),
        };
        let mut pose = BladePose::default();
        system.pose(0.0, &mut pose);
        Self {
            system,
            model,
            num,
            fits: SectionFits::default(),
            probes,
            states: vec![SectionState::default(); n],
            gamma: vec![0.0; n],
            i_ind_prev: None,
            wake: WakeLattice::default(),
            step: 0,
            pose,
            last: StepLoads::default(),
            rho,
        }
    }

    /// Steps taken so far.
    pub fn steps_done(&self) -> usize {
        self.step
    }

    /// Time now (s).
    pub fn time(&self) -> f64 {
        self.step as f64 * self.num.dt
    }

    /// The pose of blade 0 now.
    pub fn pose(&self) -> &BladePose {
        &self.pose
    }

    /// The symmetry images of the system.
    pub fn system_images(&self) -> Vec<DMat3> {
        self.system.images().to_vec()
    }

    /// The bound circulation now (m²/s).
    pub fn gamma(&self) -> &[f64] {
        &self.gamma
    }

    /// The probe points of every section of blade 0 in `pose`, section-major.
    fn probe_points(&self, pose: &BladePose) -> Vec<DVec3> {
        let sec = self.system.sections();
        let mut pts = Vec::with_capacity(sec.len() * self.probes.len());
        for j in 0..sec.len() {
            for &xi in &self.probes.xi {
                pts.push(pose.mid[j] + pose.t_hat[j] * (xi * sec.semichord[j]));
            }
        }
        pts
    }

    /// Velocity induced at `p` by `segs` on every image.
    fn induced_all_images(&self, p: DVec3, segs: &Segments) -> DVec3 {
        let mut u = DVec3::ZERO;
        for r in self.system.images() {
            let local = r.transpose() * p;
            u += *r * biot_savart::induced_velocity(local, segs, self.num.core_model);
        }
        u
    }

    /// Advances one time step.
    pub fn step(&mut self) -> Result<(), SolverError> {
        let n = self.system.sections().len();
        let nc = self.probes.len();
        let dt = self.num.dt;
        let t_new = (self.step + 1) as f64 * dt;
        let step_no = self.step + 1;
        let rc = self.num.core_radius;
        // Work on a copy: a step that fails leaves the solver at its last good state.
        let mut pose = self.pose.clone();
        self.system.pose(t_new, &mut pose);

        // 2. The old wake, once per step. The blade's own trailed wake is sampled on its
        //    lifting line (see the module docs); everything else at the chord probes.
        let mut trailed = Segments::with_capacity(self.wake.segment_count() + n);
        self.wake.trailed(&pose.te, rc, self.num.fine_rows, &mut trailed);
        let mut shed = Segments::with_capacity(self.wake.segment_count() + n);
        if self.model == Model::Ll {
            self.wake.shed(&pose.te, rc, self.num.fine_rows, &mut shed);
        }
        let pts = self.probe_points(&pose);
        let line = self.line_points(&pose);
        let images = self.system.images();
        let cm = self.num.core_model;
        let mut w_old = vec![0.0; n * nc];
        let far = FAR_FIELD_CHORDS * 2.0 * self.system.sections().semichord.iter().fold(0.0f64, |a, &b| a.max(b));
        let mut on_chord = vec![DVec3::ZERO; nc];
        for j in 0..n {
            let v = self.system.sections().speed[j];
            let own = biot_savart::induced_velocity(line[j], &trailed, cm);
            let half = pose.t_hat[j] * self.system.sections().semichord[j];
            for k in 0..nc {
                let mut u = own;
                if !shed.is_empty() {
                    u += self.induced_all_images(pts[j * nc + k], &shed);
                }
                w_old[j * nc + k] = u.dot(pose.n_hat[j]) / v;
            }
            for r in &images[1..] {
                on_chord.iter_mut().for_each(|u| *u = DVec3::ZERO);
                let rt = r.transpose();
                biot_savart::induced_on_chord(
                    rt * pose.mid[j],
                    rt * half,
                    &self.probes.xi,
                    &trailed,
                    cm,
                    far,
                    &mut on_chord,
                );
                for k in 0..nc {
                    w_old[j * nc + k] += (*r * on_chord[k]).dot(pose.n_hat[j]) / v;
                }
            }
        }

        // 3. Influence of the new row: a[(j,k), m] is the W at probe (j,k) per unit Γ_m.
        let a = self.new_row_influence(&pose, &pts, &line);

        // 4. Iterate to convergence (Newton on the affine fixed point).
        let sec = self.system.sections();
        let mut qa = vec![0.0; n];
        let mut b = vec![0.0; n * n];
        for j in 0..n {
            let mut s = pose.q_kin[j];
            for k in 0..nc {
                s += self.probes.w_q[k] * w_old[j * nc + k];
                for m in 0..n {
                    b[j * n + m] += self.probes.w_q[k] * a[(j * nc + k) * n + m];
                }
            }
            qa[j] = s;
        }
        // Γ_j = K_j (g0_j + g1_j Q_j)
        let mut kf = vec![0.0; n];
        let mut g0 = vec![0.0; n];
        let mut g1 = vec![0.0; n];
        for j in 0..n {
            kf[j] = sec.lift_factor[j] * sec.speed[j] * sec.semichord[j];
            let dtau = sec.speed[j] * dt / sec.semichord[j];
            let (c0, c1) = match self.model {
                Model::Usll => usll::affine_circulation(&self.fits, &self.states[j], dtau),
                Model::Ll => ll::affine_circulation(),
            };
            g0[j] = c0;
            g1[j] = c1;
        }
        let mut gamma = self.gamma.clone();
        let mut iterations = 0;
        loop {
            iterations += 1;
            // Residual r = F(Γ) − Γ and Jacobian J = diag(K g1) B.
            let mut jac = vec![0.0; n * n];
            let mut r = vec![0.0; n];
            for j in 0..n {
                let q: f64 = qa[j] + (0..n).map(|m| b[j * n + m] * gamma[m]).sum::<f64>();
                r[j] = kf[j] * (g0[j] + g1[j] * q) - gamma[j];
                for m in 0..n {
                    jac[j * n + m] = -kf[j] * g1[j] * b[j * n + m];
                }
                jac[j * n + j] += 1.0;
            }
            let delta = solve_dense(&mut jac, &mut r, n).ok_or_else(|| SolverError {
                step: step_no,
                section: 0,
                message: "singular iteration matrix".into(),
            })?;
            let mut change: f64 = 0.0;
            let mut scale: f64 = 0.0;
            for j in 0..n {
                gamma[j] += delta[j];
                change = change.max(delta[j].abs());
                scale = scale.max(gamma[j].abs());
            }
            if let Some(j) = gamma.iter().position(|g| !g.is_finite()) {
                return Err(SolverError {
                    step: step_no,
                    section: j,
                    message: "bound circulation is not finite".into(),
                });
            }
            let norm = if scale > 0.0 { change / scale } else { change };
            if norm < self.num.tolerance {
                break;
            }
            if iterations >= self.num.max_iterations {
                let j = (0..n).max_by(|&x, &y| delta[x].abs().total_cmp(&delta[y].abs())).unwrap_or(0);
                return Err(SolverError {
                    step: step_no,
                    section: j,
                    message: format!("no convergence in {iterations} iterations (change {norm:.3e})"),
                });
            }
        }

        // Loads with the converged Γ_n.
        let mut w_ind = w_old;
        for p in 0..n * nc {
            for m in 0..n {
                w_ind[p] += a[p * n + m] * gamma[m];
            }
        }
        let mut loads = StepLoads { t: t_new, iterations, ..StepLoads::default() };
        let mut i_ind = vec![0.0; n];
        for j in 0..n {
            let (v, bb) = (sec.speed[j], sec.semichord[j]);
            let wj = &w_ind[j * nc..(j + 1) * nc];
            let eps = self.probes.q(wj);
            let q = pose.q_kin[j] + eps;
            i_ind[j] = self.probes.apparent_mass(wj);
            let di_ind = match (&self.i_ind_prev, self.model) {
                (Some(prev), Model::Usll) => (i_ind[j] - prev[j]) / dt,
                _ => 0.0,
            };
            let lift_c = match self.model {
                Model::Usll => {
                    let dtau = v * dt / bb;
                    self.states[j] = self.states[j].advance(&self.fits, dtau, q);
                    kf[j] * self.rho * v * self.states[j].cq
                }
                Model::Ll => self.rho * v * gamma[j],
            };
            let lift_nc = 2.0 * self.rho * v * bb * bb * (pose.di_kin_dt[j] + di_ind);
            let lift = lift_c + lift_nc;
            let norm = libm::sqrt(1.0 + eps * eps);
            let l_hat = (pose.n_hat[j] - pose.t_hat[j] * eps) / norm;
            let d_hat = (pose.t_hat[j] + pose.n_hat[j] * eps) / norm;
            let cd = self.system.drag_coefficient(q - self.system.camber_q());
            let drag = 0.5 * self.rho * v * v * 2.0 * bb * cd;
            let force = l_hat * lift + d_hat * drag;
            if !(lift.is_finite() && force.is_finite()) {
                return Err(SolverError { step: step_no, section: j, message: "sectional load is not finite".into() });
            }
            loads.lift.push(lift);
            loads.force.push(force);
            loads.at.push(pose.mid[j] + pose.t_hat[j] * (-0.5 * bb));
            loads.induced_angle.push(eps);
        }
        loads.gamma = gamma.clone();
        self.i_ind_prev = Some(i_ind);
        self.gamma = gamma;

        // 5. Release the new row, convect, advance time.
        if self.num.free_wake {
            self.convect_free(&pose);
        }
        self.wake.release(&pose.te, t_new, &self.gamma, self.num.max_rows);
        if !self.num.free_wake {
            // Explicit midpoint rule on the prescribed velocity field.
            for row in self.wake.rows.iter_mut() {
                for p in row.pos.iter_mut() {
                    let half = *p + self.system.prescribed_wake_velocity(*p) * (0.5 * dt);
                    *p += self.system.prescribed_wake_velocity(half) * dt;
                }
            }
        } else if let Some(row) = self.wake.rows.front_mut() {
            // The newest row leaves with the freestream for its first step; its own velocity
            // is known from the next step on.
            let u = self.system.freestream();
            for p in row.pos.iter_mut() {
                *p += u * dt;
            }
        }
        self.pose = pose;
        self.step += 1;
        self.system.after_step(&loads);
        self.last = loads;
        Ok(())
    }

    /// `a[(j,k)·n + m]`: dimensionless normal velocity at probe `(j,k)` per unit `Γ_m`, from
    /// the filaments that carry `Γ_m` this step: the blade ring's chordwise sides (own
    /// blade: sampled on the lifting line), the other blades' bound vortices and sides, and
    /// for LL the newest shed vortex on every blade's trailing edge.
    fn new_row_influence(&self, pose: &BladePose, pts: &[DVec3], line: &[DVec3]) -> Vec<f64> {
        let n = self.system.sections().len();
        let nc = self.probes.len();
        let rc = self.num.core_radius;
        let cm = self.num.core_model;
        let images = self.system.images();
        let sides = |p: DVec3, m: usize| {
            // Γ_m runs TE_m → qc_m on node m and qc_{m+1} → TE_{m+1}.
            biot_savart::segment_velocity(p, pose.te[m], pose.qc[m], 1.0, cm, rc)
                + biot_savart::segment_velocity(p, pose.qc[m + 1], pose.te[m + 1], 1.0, cm, rc)
        };
        let mut a = vec![0.0; n * nc * n];
        for j in 0..n {
            let nh = pose.n_hat[j];
            let v = self.system.sections().speed[j];
            for m in 0..n {
                let own = sides(line[j], m);
                for k in 0..nc {
                    let p = pts[j * nc + k];
                    let mut u = own;
                    for (b, r) in images.iter().enumerate() {
                        let lp = r.transpose() * p;
                        let mut ub = DVec3::ZERO;
                        if b > 0 {
                            ub += sides(lp, m);
                            ub += biot_savart::segment_velocity(lp, pose.qc[m], pose.qc[m + 1], 1.0, cm, rc);
                        }
                        if self.model == Model::Ll {
                            // Newest shed vortex: −Γ_m along W_0 (m → m+1).
                            ub += biot_savart::segment_velocity(lp, pose.te[m + 1], pose.te[m], 1.0, cm, rc);
                        }
                        u += *r * ub;
                    }
                    a[(j * nc + k) * n + m] = u.dot(nh) / v;
                }
            }
        }
        a
    }

    /// The lifting-line point of every section: the middle of its bound segment.
    fn line_points(&self, pose: &BladePose) -> Vec<DVec3> {
        pose.qc.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect()
    }

    /// Every filament with its current strength (blade 0): bound, blade-ring sides and
    /// trailing edge, and the whole wake.
    pub fn all_segments(&self) -> Segments {
        let pose = &self.pose;
        let rc = self.num.core_radius;
        let n = self.gamma.len();
        let mut s = Segments::with_capacity(2 * self.wake.segment_count() + 4 * n);
        for j in 0..n {
            s.push(pose.qc[j], pose.qc[j + 1], self.gamma[j], rc);
        }
        for k in 0..=n {
            let left = if k > 0 { self.gamma[k - 1] } else { 0.0 };
            let right = if k < n { self.gamma[k] } else { 0.0 };
            if left != right {
                s.push(pose.qc[k], pose.te[k], left - right, rc);
            }
        }
        for j in 0..n {
            s.push(pose.te[j + 1], pose.te[j], self.gamma[j], rc);
        }
        self.wake.trailed(&pose.te, rc, usize::MAX, &mut s);
        self.wake.shed(&pose.te, rc, usize::MAX, &mut s);
        s
    }

    /// Free wake: moves every existing row from `t_n` to `t_{n+1}` with the freestream plus
    /// the velocity induced by all filaments (second-order Adams-Bashforth; Euler for a
    /// row's first move).
    fn convect_free(&mut self, pose: &BladePose) {
        let saved = std::mem::replace(&mut self.pose, pose.clone());
        let segs = self.all_segments();
        self.pose = saved;
        let u_inf = self.system.freestream();
        let dt = self.num.dt;
        let vels: Vec<Vec<DVec3>> = self
            .wake
            .rows
            .iter()
            .map(|row| row.pos.iter().map(|&p| u_inf + self.induced_all_images(p, &segs)).collect())
            .collect();
        for (row, vel) in self.wake.rows.iter_mut().zip(vels) {
            match &row.vel_prev {
                Some(prev) => {
                    for ((p, v), vp) in row.pos.iter_mut().zip(&vel).zip(prev) {
                        *p += (*v * 1.5 - *vp * 0.5) * dt;
                    }
                }
                None => {
                    for (p, v) in row.pos.iter_mut().zip(&vel) {
                        *p += *v * dt;
                    }
                }
            }
            row.vel_prev = Some(vel);
        }
    }
}

/// Solves `A x = r` (row-major `n × n`) by Gaussian elimination with partial pivoting;
/// `None` when singular. Overwrites both.
pub fn solve_dense(a: &mut [f64], r: &mut [f64], n: usize) -> Option<Vec<f64>> {
    for c in 0..n {
        let p = (c..n).max_by(|&x, &y| a[x * n + c].abs().total_cmp(&a[y * n + c].abs()))?;
        if a[p * n + c] == 0.0 || !a[p * n + c].is_finite() {
            return None;
        }
        if p != c {
            for k in 0..n {
                a.swap(c * n + k, p * n + k);
            }
            r.swap(c, p);
        }
        let piv = a[c * n + c];
        for i in c + 1..n {
            let f = a[i * n + c] / piv;
            if f != 0.0 {
                for k in c..n {
                    a[i * n + k] -= f * a[c * n + k];
                }
                r[i] -= f * r[c];
            }
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        let s: f64 = (i + 1..n).map(|k| a[i * n + k] * x[k]).sum();
        x[i] = (r[i] - s) / a[i * n + i];
    }
    Some(x)
}
