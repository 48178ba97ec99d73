//! [`Solver`]: the state of a run (section states, bound circulation, the wake lattice and
//! its model) and the time step of seed Fig. 1 as named phases (see the module docs of
//! [`crate::solver`]). The phases' arithmetic is in free functions: the sampling at the
//! probes (`influence.rs`), the kernels (`kernels.rs`), the circulation (`circulation.rs`),
//! the sectional force and the developed start (`loads.rs`), the free wake's field
//! (`field.rs`); what the model samples of the wake is its [`WakeSampling`], fixed here.

use super::circulation::{solve_circulation, Circulation, Iteration, StepSamples, StepSections};
use super::field::{blade_segments, SystemField};
use super::influence::{
    less_planar_shed, new_row_influence, probe_points, sample_known, unit_trailed_kernel, with_near_panel, Laying,
    LineProbes,
};
use super::kernels::Kernels;
use super::loads::{developed_layout, kernel_phases, lay_developed_wake, section_force, SectionFlow};
use super::near_vortex::SurfaceFilter;
use super::sampling::WakeSampling;
use super::{BladePose, Influence, LiftingSystem, Numerics, SectionModel, SolverError, StepLoads};
use crate::section::chord::ChordProbes;
use crate::section::time_domain::{SectionFits, SectionState};
use crate::wake::biot_savart::Segments;
use crate::wake::lattice::{Cores, Merging, ShedLine, WakeLattice};
use crate::wake::model::{Release, WakeModel};
use crate::wake::tree::TreeSettings;
use glam::{DMat3, DVec3};

mod steady;
pub use steady::SteadyState;

/// The time-marching solver for one sectional model on one lifting system.
pub struct Solver<S: LiftingSystem> {
    /// The wing or rotor.
    pub system: S,
    model: SectionModel,
    /// What the model samples of the wake ([`SectionModel::sampling`]).
    sampling: WakeSampling,
    num: Numerics,
    /// Every section's rational fits ([`section_fits`]).
    fits: Vec<SectionFits>,
    /// Probe positions/weights actually used (LL: the 3/4-chord point).
    probes: ChordProbes,
    states: Vec<SectionState>,
    gamma: Vec<f64>,
    i_ind_prev: Option<Vec<f64>>,
    /// The effective angle `α_E` of every section at the end of the last step (rad), for
    /// the polar's frozen-ratio fallback (see `circulation.rs`).
    alpha_e: Vec<f64>,
    /// The wake of blade 0.
    pub wake: WakeLattice,
    wake_model: Box<dyn WakeModel>,
    /// Influence kernels of the rigid wake, when the kernel path is on: one per phase of a
    /// wake blended from rigid ones ([`WakeModel::rigid_phases`]), with the weights of the
    /// next step.
    kernels: Vec<(f64, Kernels)>,
    step: usize,
    /// True unless the run started from a developed wake ([`Self::start_steady`]): its 2D
    /// planar wake then has a starting vortex `step` steps old.
    started_at_rest: bool,
    pose: BladePose,
    /// The lifting-surface filter of the other blades' field (`near_vortex.rs`), where the
    /// sampling asks for it and there are other blades.
    filter: Option<SurfaceFilter>,
    /// Loads of the last converged step.
    pub last: StepLoads,
    rho: f64,
}

/// The lifting-surface filter of `system`'s blade posed at `pose`, where `sampling` asks
/// for it and there are other blades to filter.
fn surface_filter<S: LiftingSystem>(system: &S, sampling: WakeSampling, pose: &BladePose) -> Option<SurfaceFilter> {
    let sec = system.sections();
    (sampling.surface_response && system.images().len() > 1 && !sec.is_empty())
        .then(|| SurfaceFilter::new(pose, &sec.semichord, &sec.lift_factor))
}

/// Blade 0 at the end of a step: its pose, probe points and lifting-line points.
struct Posed {
    pose: BladePose,
    pts: Vec<DVec3>,
    line: Vec<DVec3>,
}

impl<S: LiftingSystem> Solver<S> {
    /// A solver at rest at `t = 0` whose wake moves by `wake_model`; `rho` is the air
    /// density (kg/m³).
    pub fn new(system: S, model: SectionModel, num: Numerics, rho: f64, wake_model: Box<dyn WakeModel>) -> Self {
        let n = system.sections().len();
        let sampling = model.sampling();
        let probes = sampling.chord_probes(&num.probes);
        let mut pose = BladePose::default();
        system.pose(0.0, &mut pose);
        let fits = section_fits(sampling, &system.sections().lift_factor);
        let filter = surface_filter(&system, sampling, &pose);
        Self {
            filter,
            system,
            model,
            sampling,
            num,
            fits,
            probes,
            states: vec![SectionState::default(); n],
            gamma: vec![0.0; n],
            i_ind_prev: None,
            alpha_e: vec![0.0; n],
            wake: WakeLattice::default(),
            wake_model,
            kernels: Vec::new(),
            step: 0,
            started_at_rest: true,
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

    /// The wake model.
    pub fn wake_model(&self) -> &dyn WakeModel {
        self.wake_model.as_ref()
    }

    /// What the sectional model samples of the wake in this run.
    pub fn sampling(&self) -> WakeSampling {
        self.sampling
    }

    /// The solver with the model's wake sampling replaced by `sampling` (a study of what a
    /// model should sample, e.g. which blades' shed filaments), before any step; the chord
    /// probes follow `sampling.probes`.
    pub fn with_sampling(mut self, sampling: WakeSampling) -> Self {
        self.sampling = sampling;
        self.probes = sampling.chord_probes(&self.num.probes);
        self.filter = surface_filter(&self.system, sampling, &self.pose);
        self
    }

    /// Starts from a steady state instead of an impulsive start: every section as if its
    /// `Q` had been `q[j]` (rad) forever, the bound circulation that goes with it, and a
    /// wake of `max_rows` rows already shed with that circulation, laid where the wake
    /// model starts ([`WakeModel::initial_layout`]: the prescribed helix). A rotor started
    /// so needs no revolutions to build its wake, only a few to correct the guess.
    /// Returns false (and changes nothing) where the wake has no start layout or keeps
    /// every row.
    pub fn start_steady(&mut self, q: &[f64]) -> bool {
        let Some(rigid) = developed_layout(self.wake_model.as_ref(), self.step, self.num.max_rows) else {
            return false;
        };
        if q.len() != self.gamma.len() {
            return false;
        }
        self.set_sections_steady(q);
        lay_developed_wake(&mut self.wake, &self.pose.te, &self.gamma, &rigid, self.num.max_rows, self.num.dt);
        self.started_at_rest = false;
        true
    }

    /// Every section as if its `Q` had been `q[j]` (rad) forever: its state, its bound
    /// circulation and its effective angle (the sections' part of [`Self::start_steady`]).
    fn set_sections_steady(&mut self, q: &[f64]) {
        let sec = self.system.sections();
        let static_lift = self.system.static_lift();
        for (j, &qj) in q.iter().enumerate() {
            let (state, g) = self.model.steady(&self.fits[j], qj);
            self.states[j] = state;
            self.gamma[j] = sec.lift_factor[j] * sec.speed[j] * sec.semichord[j] * g;
            self.alpha_e[j] = self.model.effective_angle(&state, qj);
            if let Some(sl) = static_lift {
                self.gamma[j] *= sl[j].ratio(g).0;
            }
        }
    }

    /// Chooses how the known wake's influence is computed from the next step on.
    pub fn set_influence(&mut self, influence: Influence) {
        self.num.influence = influence;
    }

    /// The known wake's normal-velocity samples `w_old[j·N_C + k]` (dimensionless) at the
    /// pose of the next step, computed by `influence` (kernels fall back to direct sums
    /// where they do not apply). For checking one path against the other.
    pub fn known_wake_influence(&mut self, influence: Influence) -> Vec<f64> {
        let posed = self.next_pose();
        let saved = self.num.influence;
        self.num.influence = influence;
        let w = match self.refresh_kernels(&posed) {
            true => self.kernel_influence(&self.probes_at(&posed)),
            false => self.old_wake_influence(&self.probes_at(&posed)),
        };
        self.num.influence = saved;
        w
    }

    /// Brings the kernels up to the wake as it is now, (re)building them for the blade
    /// `posed` when the wake's epoch changed; false when the kernel path does not apply.
    ///
    /// A blended wake keeps one set of kernels per phase, each (re)built when its epoch
    /// changed, with the weights of the next step.
    fn refresh_kernels(&mut self, posed: &Posed) -> bool {
        let Some(phases) = kernel_phases(self.num.influence, self.wake_model.as_ref(), self.system.rigid_spin()) else {
            self.kernels.clear();
            return false;
        };
        let mut held = std::mem::take(&mut self.kernels);
        let at = self.probes_at(posed);
        let mut kernels = Vec::with_capacity(phases.len());
        for (weight, rigid) in &phases {
            let mut k = match held.iter().position(|(_, k)| k.epoch == rigid.epoch) {
                Some(i) => held.swap_remove(i).1,
                None => Kernels::new(&at, &self.num.cores, rigid, self.num.dt),
            };
            k.extend(&at, &self.num, rigid, self.wake.len());
            kernels.push((*weight, k));
        }
        self.kernels = kernels;
        true
    }

    /// The known wake's samples from the kernels: one set's, or the blend of every phase's
    /// with the step's weights (a phase of weight 0 adds nothing and is skipped).
    fn kernel_influence(&self, at: &LineProbes) -> Vec<f64> {
        let since = self.since_rest();
        if let [(_, k)] = self.kernels.as_slice() {
            return k.influence(at, &self.num, &self.wake, since);
        }
        let mut w = vec![0.0; at.pts.len()];
        for (weight, k) in self.kernels.iter().filter(|(weight, _)| *weight != 0.0) {
            for (wp, v) in w.iter_mut().zip(k.influence(at, &self.num, &self.wake, since)) {
                *wp += weight * v;
            }
        }
        w
    }

    /// Advances one time step (phases 1–6 of the module docs). On error the solver stays
    /// at its last good state.
    pub fn step(&mut self) -> Result<(), SolverError> {
        let step_no = self.step + 1;
        // 1. Pose, on a copy.
        let posed = self.next_pose();
        // 2–3. What the known wake and the unknown new row induce: from kernels where the
        //      wake is rigid in the blade frame, by direct sums otherwise.
        let direct_a;
        let (w_old, a): (Vec<f64>, &[f64]) = if self.refresh_kernels(&posed) {
            // The new row's influence depends on the pose alone: every phase's is the same.
            let k = &self.kernels[0].1;
            let a = match (&k.near, self.near_panel_implicit()) {
                (Some(near), true) => near,
                _ => &k.new_row,
            };
            (self.kernel_influence(&self.probes_at(&posed)), a)
        } else {
            let at = self.probes_at(&posed);
            direct_a = self.new_row_influence_with_near(&at);
            (self.old_wake_influence(&at), &direct_a)
        };
        let pose = posed.pose;
        // 4. The bound circulation.
        let samples = StepSamples { q_kin: &pose.q_kin, w_old: &w_old, a, w_q: &self.probes.w_q };
        let it = Iteration {
            gamma: &self.gamma,
            alpha_e: &self.alpha_e,
            tolerance: self.num.tolerance,
            max_iterations: self.num.max_iterations,
            step_no,
        };
        let circ = solve_circulation(&samples, &self.step_sections(), &it)?;
        // 5. Loads and the sections' new states.
        let (mut loads, states, i_ind) = self.loads(&pose, w_old, a, &circ, step_no)?;
        loads.t = step_no as f64 * self.num.dt;
        for (j, state) in states.iter().enumerate() {
            self.alpha_e[j] = self.model.effective_angle(state, pose.q_kin[j] + loads.induced_angle[j]);
        }
        self.states = states;
        self.i_ind_prev = Some(i_ind);
        self.gamma = circ.gamma;
        // 6. The wake model hears the step's force (a rotor's inflow may change), then the
        //    wake moves on.
        self.wake_model.after_step(self.system.axial_force(&loads)).map_err(|message| SolverError {
            step: step_no,
            section: None,
            message,
        })?;
        if self.near_panel_implicit() {
            // The near panel keeps the circulation it was solved with.
            let g = self.gamma.clone();
            self.wake.rows[0].gamma = g;
        }
        self.release_and_convect(&pose);
        self.pose = pose;
        self.step += 1;
        self.last = loads;
        Ok(())
    }

    /// Blade 0 at the end of the next step (a copy: the solver's own pose moves only when
    /// the step succeeds), with its probe points and lifting-line points.
    fn next_pose(&self) -> Posed {
        let mut pose = self.pose.clone();
        self.system.pose((self.step + 1) as f64 * self.num.dt, &mut pose);
        let sec = self.system.sections();
        let pts = probe_points(&pose, &sec.semichord, &self.probes.xi);
        let line = pose.line_points();
        Posed { pose, pts, line }
    }

    /// The blade `posed` as the sampling functions see it (`influence.rs`).
    fn probes_at<'a>(&'a self, posed: &'a Posed) -> LineProbes<'a> {
        let sec = self.system.sections();
        LineProbes {
            pose: &posed.pose,
            pts: &posed.pts,
            line: &posed.line,
            xi: &self.probes.xi,
            semichord: &sec.semichord,
            speed: &sec.speed,
            images: self.system.images(),
            core_model: self.num.core_model,
            sampling: self.sampling,
            filter: self.filter.as_ref(),
        }
    }

    /// The sections as the circulation's equation sees them at the start of a step.
    fn step_sections(&self) -> StepSections<'_> {
        StepSections {
            constants: self.system.sections(),
            model: self.model,
            fits: &self.fits,
            states: &self.states,
            static_lift: self.system.static_lift(),
            dt: self.num.dt,
        }
    }

    /// Phase 2 by direct sums: `w_old[j·nc + k]`, the dimensionless normal velocity at
    /// probe `(j, k)` from every filament whose strength is known (see
    /// [`sample_known`]): the trailed filaments (less an implicit near panel's) and, where
    /// the model samples them, the shed ones (the own less their planar images,
    /// [`less_planar_shed`]).
    ///
    /// A wake blended from rigid ones ([`WakeModel::rigid_phases`]: the periodic relaxed
    /// wake) is summed as the kernels take it: each phase's wake laid alone (the lattice's
    /// circulation on that phase's geometry) and the sums blended with the step's weights.
    fn old_wake_influence(&self, at: &LineProbes) -> Vec<f64> {
        let phases = match self.wake_model.rigid_phases() {
            Some(phases) if phases.len() > 1 => phases,
            _ => return self.wake_influence_of(&self.wake, at),
        };
        let mut w = vec![0.0; at.pts.len()];
        for (weight, rigid) in phases.iter().filter(|(weight, _)| *weight != 0.0) {
            let mut wake = self.wake.clone();
            rigid.lay_lattice(&mut wake, &self.pose.te, self.num.dt, |i| rigid.turn(i, self.num.dt));
            for (wp, v) in w.iter_mut().zip(self.wake_influence_of(&wake, at)) {
                *wp += weight * v;
            }
        }
        w
    }

    /// [`Self::old_wake_influence`] of the lattice `wake` (the planar shed lines the
    /// solver's own).
    fn wake_influence_of(&self, wake: &WakeLattice, at: &LineProbes) -> Vec<f64> {
        let n = self.system.sections().len();
        let cores = &self.num.cores;
        let mut trailed = Segments::with_capacity(wake.segment_count() + n);
        let skip = usize::from(self.sampling.implicit_near_wake);
        wake.trailed_from(&at.pose.te, cores, self.num.merging, skip, &mut trailed);
        let mut shed = Segments::with_capacity(wake.segment_count() + n);
        if self.sampling.samples_shed() {
            wake.shed(&at.pose.te, cores, self.num.merging, &mut shed);
        }
        let mut w = vec![0.0; n * self.probes.len()];
        sample_known(at, &trailed, &shed, &mut w);
        less_planar_shed(at, &self.planar_lines(), self.num.dt, &mut w);
        w
    }

    /// The own shed lines as the sections' planar wakes hold them
    /// ([`WakeLattice::planar_lines`]), for [`less_planar_shed`]; empty where the model
    /// does not subtract them.
    fn planar_lines(&self) -> Vec<ShedLine> {
        if !self.sampling.less_planar() {
            return Vec::new();
        }
        self.wake.planar_lines(self.num.merging, self.since_rest())
    }

    /// Steps since the start from rest; `None` for a run laid developed.
    fn since_rest(&self) -> Option<usize> {
        self.started_at_rest.then_some(self.step)
    }

    /// True when this step's near panel (trailing edge → newest row) carries the unknown
    /// `Γ_n` ([`WakeSampling::implicit_near_wake`] and a wake to have one).
    fn near_panel_implicit(&self) -> bool {
        self.sampling.implicit_near_wake && !self.wake.is_empty()
    }

    /// The new-row influence ([`new_row_influence`]) plus, where the near panel is
    /// implicit, its trailed filaments at unit ring strength (direct path).
    fn new_row_influence_with_near(&self, at: &LineProbes) -> Vec<f64> {
        let a = new_row_influence(at, &self.num.cores);
        if !self.near_panel_implicit() {
            return a;
        }
        let n = self.system.sections().len();
        let row = &self.wake.rows[0];
        let other = row.alt.as_deref().map(|last| Laying { ahead: &at.pose.te, last, share: self.wake.share });
        let t = unit_trailed_kernel(at, &self.num.cores, &at.pose.te, &row.pos, 0.5, other);
        with_near_panel(&a, &t, n * self.probes.len(), n)
    }

    /// Phase 5: sectional loads with the converged circulation, the sections' states at the
    /// end of the step, and the induced apparent-mass integral (for the next step's rate).
    #[allow(clippy::type_complexity)]
    fn loads(
        &self,
        pose: &BladePose,
        w_old: Vec<f64>,
        a: &[f64],
        circ: &Circulation,
        step_no: usize,
    ) -> Result<(StepLoads, Vec<SectionState>, Vec<f64>), SolverError> {
        let sec = self.system.sections();
        let n = sec.len();
        let nc = self.probes.len();
        let dt = self.num.dt;
        let gamma = &circ.gamma;
        let mut w_ind = w_old;
        for p in 0..n * nc {
            for m in 0..n {
                w_ind[p] += a[p * n + m] * gamma[m];
            }
        }
        let mut loads = StepLoads { iterations: circ.iterations, ..StepLoads::default() };
        let mut states = Vec::with_capacity(n);
        let mut i_ind = vec![0.0; n];
        for j in 0..n {
            let (v, bb) = (sec.speed[j], sec.semichord[j]);
            let wj = &w_ind[j * nc..(j + 1) * nc];
            let eps = self.probes.q(wj);
            let q = pose.q_kin[j] + eps;
            i_ind[j] = self.probes.apparent_mass(wj);
            let di_ind = match &self.i_ind_prev {
                Some(prev) if self.sampling.induced_apparent_mass => (i_ind[j] - prev[j]) / dt,
                _ => 0.0,
            };
            let dtau = v * dt / bb;
            let (lift_c, state) = self.model.circulatory_lift(
                &self.fits[j],
                &self.states[j],
                dtau,
                q,
                gamma[j],
                circ.kf[j],
                self.rho,
                v,
                self.system.static_lift().map(|sl| &sl[j]),
            );
            states.push(state);
            let lift_nc = 2.0 * self.rho * v * bb * bb * (pose.di_kin_dt[j] + di_ind);
            let drag_coefficient = self.system.drag_coefficient(j, q - self.system.camber_q(j));
            let flow =
                SectionFlow { lift: lift_c + lift_nc, eps, drag_coefficient, rho: self.rho, speed: v, semichord: bb };
            section_force(&mut loads, pose, j, flow, step_no)?;
        }
        loads.gamma = gamma.clone();
        Ok((loads, states, i_ind))
    }

    /// The free wake's field ([`SystemField`]): the blade in `pose` with circulation
    /// `gamma` and its wake, on every blade, through the tree code `tree` or direct sums.
    fn field<'a>(
        system: &'a S,
        num: &'a Numerics,
        pose: &'a BladePose,
        gamma: &[f64],
        tree: Option<TreeSettings>,
    ) -> SystemField<'a> {
        SystemField {
            blade: blade_segments(pose, gamma, &num.cores),
            line: Some(pose),
            origin: &pose.te,
            images: system.images(),
            core_model: num.core_model,
            cores: &num.cores,
            tree,
        }
    }

    /// Phase 6: the wake model releases the trailing edge of `pose` with the step's
    /// circulation (already in `self.gamma`) and moves the lattice to the next instant.
    /// The field it may sample is every filament with its strength at the end of the step:
    /// the blade in `pose` and the lattice as it stands before the release.
    fn release_and_convect(&mut self, pose: &BladePose) {
        let release = Release { te: &pose.te, gamma: &self.gamma, max_rows: self.num.max_rows, dt: self.num.dt };
        let field = Self::field(&self.system, &self.num, pose, &self.gamma, self.num.tree);
        self.wake_model.advance(&mut self.wake, &release, &field);
    }

    /// The velocity induced now at every node of the wake (newest row first) by every
    /// filament of the system, by the tree code `tree` or the direct sums (`None`).
    pub fn wake_node_velocities(&self, tree: Option<TreeSettings>) -> Vec<DVec3> {
        Self::field(&self.system, &self.num, &self.pose, &self.gamma, tree).node_velocities(&self.wake)
    }

    /// Every filament with its current strength (blade 0): bound, blade-ring sides and
    /// trailing edge, and the whole wake.
    pub fn all_segments(&self) -> Segments {
        segments_of(&self.pose, &self.gamma, &self.wake, &self.num.cores, Merging::NONE)
    }

    /// [`Self::all_segments`] with the far wake merged as the blades see it (chords of at
    /// most the run's merged span): what the wake view and the exports draw, several
    /// times fewer filaments on a long wake.
    pub fn merged_segments(&self) -> Segments {
        segments_of(&self.pose, &self.gamma, &self.wake, &self.num.cores, self.num.merging)
    }
}

/// Every filament of blade 0 in `pose` with bound circulation `gamma` and wake `wake`:
/// [`blade_segments`], then the wake (far rows merged by `merging`).
fn segments_of(pose: &BladePose, gamma: &[f64], wake: &WakeLattice, cores: &Cores, merging: Merging) -> Segments {
    let mut s = blade_segments(pose, gamma, cores);
    wake.trailed(&pose.te, cores, merging, &mut s);
    wake.shed(&pose.te, cores, merging, &mut s);
    s
}

/// Every section's rational fits: the defaults (Jones' `C(k)`, the crate's `H(k)`), with,
/// where the sampling subtracts the planar images of the own shed wake
/// ([`WakeSampling::less_planar`]: USLL), the lift deficiency of a section whose shed wake
/// carries the lattice's circulation, `κ = a0 β / 2π` times thin-airfoil theory's
/// ([`crate::section::time_domain::RationalFit::with_wake_feedback`]; `lift_factor` is
/// `a0 β` per section). The subtracted images carry the lattice's strengths, so the
/// section's own 2D problem must too: with plain `C(k)`, whose shed vortices are
/// thin-airfoil theory's, the images would take away `κ` times what `C(k)` holds (see the
/// module docs, *USLL and the returning wake*). `κ = 1` (a thin airfoil without
/// compressibility) keeps the defaults bit for bit.
fn section_fits(sampling: WakeSampling, lift_factor: &[f64]) -> Vec<SectionFits> {
    let base = SectionFits::default();
    lift_factor
        .iter()
        .map(|&f| {
            if !sampling.less_planar() {
                return base;
            }
            let kappa = f / (2.0 * std::f64::consts::PI);
            SectionFits { lift_deficiency: base.lift_deficiency.with_wake_feedback(kappa), ..base }
        })
        .collect()
}
