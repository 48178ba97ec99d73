//! [`Uvlm`]: an unsteady vortex-lattice **lifting surface** (Katz & Plotkin, *Low-Speed
//! Aerodynamics*, 2nd ed., §12.3 and §13.12), the three-dimensional reference beside the two
//! lifting lines. It runs on the same wake lattice ([`crate::wake::lattice`]) and wake
//! models ([`crate::wake::model`]) as USLL and LL; only the blade is different: a sheet of
//! vortex rings over the chord instead of one bound vortex.
//!
//! ## The surface
//!
//! The mean surface of a section is the plane of its chord: at span node `k` the leading
//! edge is `LE_k = qc_k − (te_k − qc_k)/3` and the chord vector `C_k = (te_k − qc_k)/0.75`
//! (the pose gives the quarter-chord and trailing-edge points). Each section carries `M`
//! chordwise panels of equal chord `c/M`; the chordwise fraction `f` runs from 0 (leading
//! edge) to 1 (trailing edge) and `P_k(f) = LE_k + f C_k`.
//!
//! * **Ring `(i, j)`** (chordwise panel `i` of section `j`, unknown strength `Γ_ij`) has its
//!   leading segment a quarter panel behind the panel's leading edge, `f = (i + ¼)/M`, and
//!   its trailing segment on the next ring's leading segment; the last ring's trailing
//!   segment is the shed line (below). Corners `A = P_j((i+¼)/M)`, `B = P_{j+1}((i+¼)/M)`,
//!   `C`, `D` the same at the trailing segment, in the sense `A → B → C → D → A`: the
//!   lattice's ring sense ([`crate::solver::BladeRing`]); with the span along `+y`, the flow
//!   along `+x` and the normal `+z`, the leading segment runs along `+y` and a positive `Γ`
//!   lifts (`ρ U x̂ × Γ ŷ = ρ U Γ ẑ`).
//! * **Collocation point** of ring `(i, j)`: the three-quarter point of the panel,
//!   `f_c = (i + ¾)/M`, mid-way between the two span nodes; `ξ = 2 f_c − 1`. With the
//!   ¼-¾ rule one panel reproduces the flat plate's `2π α` exactly in 2D (Pistolesi), and
//!   any `M` does for a steady flat plate.
//! * **Tangency** at every collocation point: the normal component of the relative flow
//!   vanishes. The kinematics give the section's downwash angle on the chord as
//!   `Q_kin(ξ) = q_kin + (ξ − ½) ∂Q_kin/∂ξ` ([`BladePose::dq_kin_dxi`]: heave rate and angle
//!   of attack are uniform over the chord, the pitch rate adds `(ξ − a) b θ̇/V`), and the
//!   flow is tangent when the vorticity induces `u·n̂ = −V Q_kin(ξ)`. So, with `a_pq` the
//!   normal velocity at collocation point `p` of ring `q` at unit strength,
//!
//!   `Σ_q a_pq Γ_q = −V_p Q_kin(ξ_p) − w_p`,
//!
//!   `w_p` the normal velocity of every wake filament whose strength is known. The surface
//!   stays on its mean plane (the motion enters through `Q_kin` only, as for the lifting
//!   lines: small-amplitude, planar), so `a_pq` is computed once and factored once
//!   ([`super::LuFactors`]); a step costs one `O((NM)²)` solve.
//! * **Cores**: a blade sees its own rings and its own wake as singular line vortices
//!   (`field.rs`'s `OWN_CORE`, the lifting lines' rule for their own lattice, see the
//!   `solver` docs, *The tip*). No collocation point lies on a filament: they sit half a
//!   panel from the ring lines and half a section from the node lines.
//!
//! ## Kutta condition and the wake
//!
//! The last ring's trailing segment is the **shed line** `S_k`, a quarter of the step's
//! travel behind the trailing edge, `te_k + ¼ V Δt t̂`: the vorticity shed during a step
//! spreads over the newest wake panel (length `V Δt`) and the lumped-vortex rule that puts
//! each bound vortex at its panel's quarter point puts it at that panel's quarter point
//! (Katz & Plotkin §13.12 place the latest wake vortex at 0.2–0.3 `V Δt`; `surface.rs`'s
//! `SHED_OFFSET`).
//! With the shed line at `te + ¼ Δx` instead (the steady lattice's place), the lift in
//! harmonic plunge depended on `VΔt/Δx` (+11% against Theodorsen at 0.44, −16% at 3.5);
//! here it converges with the panels at any step (`uvlm_two_dimensional`). `S` is the
//! trailing edge `W_0` the lattice releases: at the end of step `n` the wake model
//! releases `S` with the ring strength `Γ_{M−1,j}(t_n)` of the trailing-edge row (the
//! lattice stores one ring strength per section) and moves the lattice, so at step `n` the
//! newest wake ring, between `S` and row 1, carries `Γ_TE(t_{n−1})`: K&P's Kutta condition
//! `Γ_W(t) = Γ_TE(t − Δt)`. The net vortex on `S` is then `Γ_TE(t_{n−1}) − Γ_TE(t_n)`, the
//! vorticity shed during the step (Kelvin: the wake's total circulation is minus the
//! surface's). The oldest row's closing filament is the starting vortex (lattice docs).
//!
//! * Prescribed wake: the rows are laid by age ([`crate::wake::model::RigidWake`]), so
//!   wake ring `i` sits at the same place every step and its influence on the collocation
//!   points, a `NM × N` matrix per ring row, is built once, row by row as the wake grows
//!   ([`Influence::Kernels`]); the known wake's normal velocity is `Σ_i K_i G_i`. A wake
//!   that has dropped rows lacks its oldest ring's closing filament, which is then taken
//!   out directly. [`Influence::Direct`] sums every lattice filament at every collocation
//!   point each step, the reference (test `uvlm_kernels_equal_direct`).
//! * Free wake: the rows move with the freestream plus the velocity that every filament
//!   (the surface's rings, the wake) induces at their nodes, by the same field
//!   ([`crate::wake::model::InducedField`], `field.rs`) and tree code as the lifting lines;
//!   the surface sees the wake by direct sums.
//!
//! ## Loads
//!
//! The pressure jump on the linearized sheet is the unsteady Bernoulli equation (K&P
//! Eq. 13.150 with the tangential velocity `V` along the chord),
//! `Δp(x) = ρ [V γ(x) + ∂/∂t ∫_LE^x γ dx']`, whose chord integral is
//! `l = ρ V Γ + ρ d/dt ∫ γ(x') (x_TE − x') dx'`. On the lattice the bound vortices
//! `γ_ij = Γ_ij − Γ_{i−1,j}` sit at `x_i = (i + ¼) Δx_j` (`Δx_j = c_j/M`), so
//!
//! `l_j = ρ V Γ_{M−1,j} + ρ d/dt Σ_i γ_ij (x_TE − x_i) = ρ V Γ_{M−1,j} + ρ Δx_j d/dt (Σ_i Γ_ij − ¼ Γ_{M−1,j})`,
//!
//! (K&P's panel form `Σ_i Δx ∂Γ_ij/∂t` takes each vortex's lever arm to `te + ¼Δx`, a
//! quarter panel too long; the difference is first order in `Δx` and was 1.7% of the
//! plunge lift at 4 panels, k = 0.3): the steady Kutta-Joukowski lift of the section's whole bound circulation plus the
//! unsteady term, which holds the apparent mass and the chordwise redistribution of `Γ`.
//! `∂Γ/∂t` is the backward difference over the step (an impulsive start shows its
//! apparent-mass spike at the first step, `ρ c Γ/Δt`-sized, as it must). The section's
//! circulation (results, the wake view) is `Γ_{M−1,j}`; its induced angle is the mean over
//! the chord of the wake's normal velocity over `V` (the surface's own rings excluded).
//!
//! **Force direction and drag** (the lifting lines' rule, `solver` docs, *Sectional
//! forces*): the Kutta-Joukowski force on each bound vortex is `ρ (U + u_ind) × Γ`; its
//! part normal to the sheet is the lift above, its part along the chord is `−ρ u_ind·n̂ γ`,
//! the induced drag. Summed over a section it tilts the lift by the section's induced angle
//! `ε`: `l̂ = (n̂ − ε t̂)/√(1+ε²)`, profile drag `½ρV²c c_d(Q − Q_camber)` along
//! `d̂ = (t̂ + ε n̂)/√(1+ε²)`. `ε` is the mean over the section's collocation points of the
//! normal velocity over `V` of everything **but blade 0's bound (spanwise) ring sides**:
//! the wake, the rings' chordwise sides (the surface's own trailed vorticity), the
//! trailing-edge ring's side on the shed line (with the wake's newest filament there it is
//! the vorticity shed during the step; left out, the wake's `+Γ_TE` a quarter step behind
//! the trailing edge read as an upwash of −5° at a rotor's root), and the other blades'
//! rings — the lifting line's `ε` (everything but its own bound vortex). Its ring part is
//! a constant `N × NM` matrix. A wing's flat plates have no profile drag (`c_d = 0`).
//!
//! ## Rotors
//!
//! A rotor's blades move alike (`LiftingSystem::images`: blade `b` is blade 0 turned by
//! `R_b` about `+z`), so blade 0 is solved and every filament of blade 0 (rings, wake) acts
//! on blade 0's collocation points from every blade: `u(x) = Σ_b R_b u_0(R_bᵀ x)`. Blade 0
//! sees its own rings and wake singular, the other blades' with the run's core and the
//! lattice's radii ([`crate::wake::lattice::Cores`]: a ring side on a span node the node's,
//! a spanwise side its section's; a wake filament its age's), as the lifting lines do.
//!
//! * **The pose turns rigidly** (`rigid_spin` = Ω: the pose at `t` is the pose at 0 turned
//!   by `Ω t`), so the surface is built once in the blade's own frame (the pose at
//!   `t = 0`) and the influence matrix — every blade's rings at blade 0's points — is a
//!   constant, factored once. Each step turns the surface by `Ω t` for the inertial sums
//!   (direct path, the wake's release, the free wake's field).
//! * **Prescribed helix**: the rows are laid by age, turned back by their age from the
//!   newest shed line ([`crate::wake::model::RigidWake::lay_row`]), so in the blade's frame
//!   row `i` sits at the same place every step: the per-row kernels are built from the rows
//!   turned back by `Ω t` into that frame, and every blade's image of the wake ring is in
//!   the column. When the wake is laid again (the momentum inflow's update once per
//!   revolution, or Landgrebe's shape) its epoch changes and the kernels are rebuilt,
//!   row by row as before (the lifting lines' rule, `solver/kernels.rs`). The direct sums
//!   stay the reference (`uvlm_rotor_kernels`: 5.9e-15 over three revolutions).
//! * **Developed start** ([`Uvlm::start_steady`]): the whole wake kept is laid already
//!   shed with the blade-element circulation (the lifting lines' start), and the rings are
//!   solved once on it, so the first step has no start transient; the periodic state
//!   follows in a few revolutions as for USLL and LL.
//! * **Camber**: where the airfoil has a mean line ([`LiftingSystem::camber_downwash`]:
//!   the rotor's `mean_line`, e.g. BO-105's NACA 23012) the tangency takes its slope at
//!   every collocation point, `Q(ξ_p) = q_kin − Q_camber + (−dz_c/dx)(ξ_p) + …`, in place
//!   of the uniform `Q_camber = −α_L0` that the pose folds into `q_kin` (the lifting lines'
//!   one-point camber). The 23012's steep front (its cubic ends at 20% chord) needs 8
//!   panels or more: at 2 and 4 panels the collocation points miss it and the camber's lift
//!   is 13% too large on `bo105-hover` (`uvlm_rotor_hover`).
//! * **Compressibility**, as the lifting lines apply it: Prandtl-Glauert on the section's
//!   own circulatory lift, `a₀β` for `2π`, and none on the 3D induced field. In the
//!   tangency rows of section `j` the bound (spanwise) ring sides of blade 0 are divided by
//!   `κ_j = a₀β_j/(2π)` (the case's lift slope and `β = 1/√(1 − M_j²)` at the section's
//!   Mach number), everything else (trailed sides, the other blades, the wake) is not: a 2D
//!   strip then gives `Γ = κ_j · 2πVbQ = a₀β V b Q` and a 3D one `a₀βVb(Q + ε)`, LL's
//!   law. (Scaling the whole right-hand side instead scaled the trailed field down by `κ`
//!   as well: +10% thrust on `bo105-hover` against LL; scaling the shed-line side left a
//!   spurious `(1/κ − 1)Γ_TE` there.) Unsteady loads take the ring strengths so obtained.
//!   A wing's `a₀β = 2π` gives `κ = 1`.
//! * **Loads → totals**: each section's force and its point go into [`StepLoads`] exactly
//!   as the lifting lines' (`force`, `at` = quarter chord), so `Rotor::totals` gives thrust
//!   and torque and the driver the same results, coefficients, harmonics and convergence.
//!
//! ## Scope
//!
//! A system whose pose turns rigidly (a wing, `rigid_spin` 0; a rotor, Ω); the surface is
//! linear, so an airfoil polar (`LiftingSystem::static_lift`) is refused ([`Uvlm::new`]),
//! as is a system without chordwise kinematics.

use super::dense::LuFactors;
use super::field::{on_images, SystemField, OWN_CORE};
use super::loads::{developed_layout, kernel_wake, lay_developed_wake, section_force, SectionFlow};
use super::surface::{rotation_z, BodyFrame, Surface, WakeKernels};
use super::{BladePose, Influence, LiftingSystem, Numerics, SolverError, StepLoads};
use crate::wake::biot_savart::{self, Segments};
use crate::wake::lattice::{Merging, WakeLattice};
use crate::wake::model::{Release, WakeModel};
use crate::wake::tree::TreeSettings;
use glam::{DMat3, DVec3};

/// The default number of chordwise panels: the convergence test (`uvlm_convergence`) shows
/// the unsteady lift changing by 1.6% from 8 to 16 panels (first order in the panel chord;
/// about 3% above the extrapolated limit at 8), the steady lift by under 0.05%.
pub const DEFAULT_CHORDWISE_PANELS: usize = 8;

/// The lifting-surface time-marching solver on one lifting system.
pub struct Uvlm<S: LiftingSystem> {
    /// The wing or rotor.
    pub system: S,
    num: Numerics,
    rho: f64,
    /// The surface of the pose at `t = 0` (the blade's own frame).
    body: Surface,
    /// The surface now (`body` turned by `Ω t`).
    surface: Surface,
    /// The system's rotation rate about `+z` (rad/s): 0 for a wing.
    spin: f64,
    lu: LuFactors,
    /// The camber's downwash angle `−dz_c/dx` at every collocation point, with the uniform
    /// camber share that the pose folds into `q_kin` taken out again (rad).
    camber: Vec<f64>,
    /// `eps[j · NM + q]`: the mean over section `j`'s collocation points of the normal
    /// velocity of ring `q` at unit strength without blade 0's spanwise (bound) sides.
    eps: Vec<f64>,
    /// Ring strengths now, `j·M + i` (m²/s).
    rings: Vec<f64>,
    /// The wake of blade 0.
    pub wake: WakeLattice,
    wake_model: Box<dyn WakeModel>,
    kernels: Option<WakeKernels>,
    step: usize,
    pose: BladePose,
    /// Loads of the last converged step (`gamma`: the section's whole bound circulation).
    pub last: StepLoads,
}

impl<S: LiftingSystem> Uvlm<S> {
    /// A lifting surface of `panels` chordwise panels per section at rest at `t = 0`, its
    /// wake moved by `wake_model`; `rho` the air density (kg/m³). The system must turn
    /// rigidly ([`LiftingSystem::rigid_spin`]: a wing, or a rotor whose blades are images
    /// of blade 0) and give chordwise kinematics; a system with an airfoil polar (a static
    /// nonlinearity the planar sheet does not carry) and a singular influence matrix are
    /// refused.
    pub fn new(
        system: S,
        panels: usize,
        num: Numerics,
        rho: f64,
        wake_model: Box<dyn WakeModel>,
    ) -> Result<Self, String> {
        let Some(spin) = system.rigid_spin() else {
            return Err("the lifting surface (uvlm) needs a system whose pose turns rigidly (a wing or a rotor)".into());
        };
        if system.static_lift().is_some() {
            return Err("the lifting surface (uvlm) is linear: an airfoil polar (airfoil.polar) is not supported, \
                        use the lift slope and a mean line"
                .into());
        }
        if panels == 0 {
            return Err("the lifting surface needs at least one chordwise panel".into());
        }
        let mut pose = BladePose::default();
        system.pose(0.0, &mut pose);
        let n = system.sections().len();
        if pose.dq_kin_dxi.len() != n {
            return Err("the system gives no chordwise kinematics (BladePose::dq_kin_dxi)".into());
        }
        let sec = system.sections();
        let body = Surface::new(&pose, &sec.semichord, &sec.speed, num.dt, panels);
        let kappa: Vec<f64> = sec.lift_factor.iter().map(|f| f / (2.0 * std::f64::consts::PI)).collect();
        let (a, eps) = body.influence(system.images(), num.core_model, &num.cores, &kappa);
        let np = n * panels;
        let lu = LuFactors::new(a, np).ok_or("the lifting surface's influence matrix is singular")?;
        // One camber for every section: a linear airfoil (polars, whose sections may differ,
        // are refused above).
        let camber =
            body.xi.iter().map(|&xi| system.camber_downwash(xi).map_or(0.0, |w| w - system.camber_q(0))).collect();
        Ok(Self {
            system,
            num,
            rho,
            surface: body.clone(),
            body,
            spin,
            lu,
            camber,
            eps,
            rings: vec![0.0; np],
            wake: WakeLattice::default(),
            wake_model,
            kernels: None,
            step: 0,
            pose,
            last: StepLoads::default(),
        })
    }

    /// Starts from a developed wake instead of an impulsive start (a rotor, as
    /// [`super::Solver::start_steady`]): `max_rows` rows already shed with the
    /// circulation `gamma` (m²/s per section, the blade-element value) laid where the wake
    /// model starts (the prescribed helix), then the rings solved on that wake, so the
    /// first step sees no start. Returns false (and changes nothing) where the wake has no
    /// start layout or keeps every row.
    pub fn start_steady(&mut self, gamma: &[f64]) -> bool {
        if !self.lay_developed(gamma) {
            return false;
        }
        // The start layout is the wake as the next step sees it (one step behind the pose
        // at t = 0): summed directly, so the kernels are built from step 1's geometry.
        let w = self.direct_wake_influence();
        self.rings = self.solve_rings(&self.pose.clone(), &w);
        true
    }

    /// Lays the developed wake of [`Self::start_steady`] (every row `gamma`), the rings
    /// left as they are; false where there is no developed start.
    fn lay_developed(&mut self, gamma: &[f64]) -> bool {
        let Some(rigid) = developed_layout(self.wake_model.as_ref(), self.step, self.num.max_rows) else {
            return false;
        };
        if gamma.len() != self.surface.n {
            return false;
        }
        let shed = self.surface.shed_line();
        lay_developed_wake(&mut self.wake, &shed, gamma, &rigid, self.num.max_rows, self.num.dt);
        true
    }

    /// The surface's steady state on its wake as the wake model lays it, solved at once:
    /// the lifting lines' [`super::Solver::steady_state`] for the lifting surface. A steady
    /// rotor on a rigid wake (no pitch or flap harmonics) settles where every kept wake row
    /// carries the trailing-edge rings' strengths `g = E Γ` (`E` picks ring `M − 1` of each
    /// section) and the rings `Γ` solve the step's tangency on that wake:
    ///
    /// `A Γ = r − W g`, `r_p = −V_p Q_kin(ξ_p)`, `W = Σ_i K_i + C`,
    ///
    /// with `K_i` the ring row kernels (the march's, built here for its first step and
    /// kept) and `C` the oldest ring's closing filament taken out, as the developed wake
    /// lacks it (`Self::wake_influence`). With `A`'s factors that is `n` unknowns,
    /// `(I + E A⁻¹ W) g = E A⁻¹ r`, then `Γ = A⁻¹ (r − W g)`. The rings, the rows and
    /// the loads are left at the solution (the loads' `∂Γ/∂t` is 0 there), so a march
    /// from it stays there to rounding. Returns the axial force (N) of that state;
    /// `None` where the wake has no developed start, the kernel path is off, or the
    /// equation is singular.
    pub fn steady_state(&mut self, gamma_start: &[f64]) -> Option<f64> {
        let rigid = kernel_wake(self.num.influence, self.wake_model.as_ref(), self.system.rigid_spin())?;
        if !self.lay_developed(gamma_start) {
            return None;
        }
        let (n, m) = (self.surface.n, self.surface.m);
        let np = n * m;
        // The first step's pose and kernels, as `step` builds them.
        let mut pose = self.pose.clone();
        self.system.pose(self.num.dt, &mut pose);
        if let Some(r) = self.turn(1) {
            self.surface = self.body.rotated(r);
        }
        let mut k = WakeKernels::new(rigid.epoch);
        k.extend(&self.body_frame(1), &self.wake);
        // W's columns: every row at unit strength on section s, the closing filament out.
        let mut cols: Vec<Vec<f64>> = (0..n).map(|s| k.column_sum(s, np)).collect();
        if !self.wake.has_starting_vortex() {
            for (s, col) in cols.iter_mut().enumerate() {
                self.remove_closing_filament_of(s, col);
            }
        }
        let r = self.solve_rings(&pose, &vec![0.0; np]);
        let a_inv_w: Vec<Vec<f64>> = cols.iter().map(|c| self.lu.solve(c)).collect();
        let mut sys = vec![0.0; n * n];
        for j in 0..n {
            for s in 0..n {
                sys[j * n + s] = f64::from(j == s) + a_inv_w[s][j * m + m - 1];
            }
        }
        let rhs: Vec<f64> = (0..n).map(|j| r[j * m + m - 1]).collect();
        let g = LuFactors::new(sys, n).map_or_else(|| vec![f64::NAN; n], |lu| lu.solve(&rhs));
        if g.iter().any(|x| !x.is_finite()) {
            self.restore_surface();
            return None;
        }
        let rings: Vec<f64> = (0..np).map(|p| r[p] - (0..n).map(|s| g[s] * a_inv_w[s][p]).sum::<f64>()).collect();
        for row in &mut self.wake.rows {
            row.gamma.copy_from_slice(&g);
        }
        self.rings = rings.clone();
        let w: Vec<f64> = (0..np).map(|p| (0..n).map(|s| cols[s][p] * g[s]).sum()).collect();
        let loads = self.loads(&pose, &w, &rings, 1).ok();
        self.restore_surface();
        self.kernels = Some(k);
        let loads = loads?;
        let axial = self.system.axial_force(&loads);
        axial.is_finite().then_some(axial)
    }

    /// Chordwise panels per section.
    pub fn panels(&self) -> usize {
        self.surface.m
    }

    /// Steps taken so far.
    pub fn steps_done(&self) -> usize {
        self.step
    }

    /// The pose of the system now.
    pub fn pose(&self) -> &BladePose {
        &self.pose
    }

    /// The ring strengths now, `j·M + i` (m²/s).
    pub fn ring_strengths(&self) -> &[f64] {
        &self.rings
    }

    /// Each section's whole bound circulation now, `Γ_{M−1,j}` (m²/s).
    pub fn gamma(&self) -> Vec<f64> {
        let m = self.surface.m;
        (0..self.surface.n).map(|j| self.rings[j * m + m - 1]).collect()
    }

    /// The wake model.
    pub fn wake_model(&self) -> &dyn WakeModel {
        self.wake_model.as_ref()
    }

    /// Chooses kernels or direct sums for the known wake's influence from the next step on.
    pub fn set_influence(&mut self, influence: Influence) {
        self.num.influence = influence;
    }

    /// The known wake's normal velocity over `V` at every collocation point (`j·M + i`) for
    /// the next step, by `influence` (kernels fall back to direct sums where they do not
    /// apply). For checking one path against the other.
    pub fn known_wake_influence(&mut self, influence: Influence) -> Vec<f64> {
        let saved = self.num.influence;
        self.num.influence = influence;
        let next = self.step + 1;
        if let Some(r) = self.turn(next) {
            self.surface = self.body.rotated(r);
        }
        let w = self.wake_influence(next);
        self.restore_surface();
        self.num.influence = saved;
        let m = self.surface.m;
        w.iter().enumerate().map(|(p, w)| w / self.system.sections().speed[p / m]).collect()
    }

    /// The body's frame for the ring-row kernels at step `step` (the wake turned back by
    /// `Ω t_step` into it).
    fn body_frame(&self, step: usize) -> BodyFrame<'_> {
        BodyFrame {
            body: &self.body,
            back: self.turn(step).map(|r| r.transpose()),
            images: self.system.images(),
            core_model: self.num.core_model,
            cores: &self.num.cores,
        }
    }

    /// The turn of the pose at step `step` (`Ω t`) as a rotation; `None` for a wing.
    fn turn(&self, step: usize) -> Option<DMat3> {
        (self.spin != 0.0).then(|| rotation_z(self.spin * step as f64 * self.num.dt))
    }

    /// The known wake's normal velocity (m/s) at every collocation point of the surface
    /// posed for step `step` (`self.surface`, turned by `Ω t_step`): by the per-row kernels
    /// where the wake is rigid in the blade's frame, by direct sums otherwise.
    fn wake_influence(&mut self, step: usize) -> Vec<f64> {
        let np = self.surface.colloc.len();
        if self.wake.is_empty() {
            return vec![0.0; np];
        }
        let Some(rigid) = kernel_wake(self.num.influence, self.wake_model.as_ref(), self.system.rigid_spin()) else {
            return self.direct_wake_influence();
        };
        let mut k = match self.kernels.take() {
            Some(k) if k.epoch == rigid.epoch => k,
            _ => WakeKernels::new(rigid.epoch),
        };
        k.extend(&self.body_frame(step), &self.wake);
        let mut w = k.apply(&self.wake, np);
        if !self.wake.has_starting_vortex() {
            self.remove_closing_filament(&mut w);
        }
        self.kernels = Some(k);
        w
    }

    /// [`Self::remove_closing_filament`] of a last row of unit strength on section `s`
    /// alone (the others 0), added to `w`.
    fn remove_closing_filament_of(&self, s: usize, w: &mut [f64]) {
        let mut unit = vec![0.0; self.wake.rows.back().expect("not empty").gamma.len()];
        unit[s] = 1.0;
        self.add_closing_line(&unit, w);
    }

    /// Adds to `w` the oldest ring's closing filament taken out (−G along `j → j+1`): a wake
    /// that has dropped rows lacks it in the lattice, while its ring kernel holds it.
    fn remove_closing_filament(&self, w: &mut [f64]) {
        let last = self.wake.rows.back().expect("not empty");
        self.add_closing_line(&last.gamma, w);
    }

    /// Adds to `w` the normal velocity at the collocation points of shed filaments of
    /// strengths `strength` along the oldest row (on both layings where the lattice has
    /// two), on every blade.
    fn add_closing_line(&self, strength: &[f64], w: &mut [f64]) {
        let (rows, cm) = (self.wake.len(), self.num.core_model);
        let mut segs = Segments::default();
        self.wake.push_shed_line(&[], Some(rows - 1), strength, rows as f64, &self.num.cores, &mut segs);
        for (p, wp) in w.iter_mut().enumerate() {
            let x = self.surface.colloc[p];
            let u = on_images(self.system.images(), x, Some(OWN_CORE), Some(cm), |y, core| {
                biot_savart::induced_velocity(y, &segs, core)
            });
            *wp += u.dot(self.surface.normal[p]);
        }
    }

    /// The known wake's normal velocity (m/s) at every collocation point by direct sums
    /// over the lattice's filaments on every blade: the reference.
    fn direct_wake_influence(&self) -> Vec<f64> {
        let segs = self.wake_segments();
        let images = self.system.images();
        let cm = self.num.core_model;
        let induced = |y: DVec3, core| biot_savart::induced_velocity(y, &segs, core);
        let normal = self.surface.colloc.iter().zip(&self.surface.normal);
        normal.map(|(&x, &nh)| on_images(images, x, Some(OWN_CORE), Some(cm), induced).dot(nh)).collect()
    }

    /// The wake's filaments (trailed and shed) behind the shed line.
    fn wake_segments(&self) -> Segments {
        let shed = self.surface.shed_line();
        let mut segs = Segments::with_capacity(self.wake.segment_count() + shed.len());
        self.wake.trailed(&shed, &self.num.cores, Merging::NONE, &mut segs);
        self.wake.shed(&shed, &self.num.cores, Merging::NONE, &mut segs);
        segs
    }

    /// Tangency solved for the ring strengths in `pose` with the known wake's normal
    /// velocity `w` (m/s) at the collocation points.
    fn solve_rings(&self, pose: &BladePose, w: &[f64]) -> Vec<f64> {
        let (n, m) = (self.surface.n, self.surface.m);
        let sec = self.system.sections();
        let rhs: Vec<f64> = (0..n * m)
            .map(|p| {
                let j = p / m;
                let q = pose.q_kin[j] + self.camber[p] + (self.surface.xi[p] - 0.5) * pose.dq_kin_dxi[j];
                -(sec.speed[j] * q + w[p])
            })
            .collect();
        self.lu.solve(&rhs)
    }

    /// Advances one time step: pose, the known wake's normal velocity, tangency solved for
    /// the ring strengths, loads, then the wake model releases the shed line and moves the
    /// lattice. On error the solver stays at its last good state.
    pub fn step(&mut self) -> Result<(), SolverError> {
        let step_no = self.step + 1;
        let dt = self.num.dt;
        let mut pose = self.pose.clone();
        self.system.pose(step_no as f64 * dt, &mut pose);
        // The wake was moved to this step's time at the end of the last one; the surface
        // turns with the blade.
        if let Some(r) = self.turn(step_no) {
            self.surface = self.body.rotated(r);
        }
        let w = self.wake_influence(step_no);
        let rings = self.solve_rings(&pose, &w);
        if let Some(p) = rings.iter().position(|g| !g.is_finite()) {
            self.restore_surface();
            return Err(SolverError {
                step: step_no,
                section: Some(p / self.surface.m),
                message: "ring strength is not finite".into(),
            });
        }
        let loads = match self.loads(&pose, &w, &rings, step_no) {
            Ok(loads) => loads,
            Err(e) => {
                self.restore_surface();
                return Err(e);
            }
        };
        self.rings = rings;
        self.wake_model.after_step(self.system.axial_force(&loads)).map_err(|message| SolverError {
            step: step_no,
            section: None,
            message,
        })?;
        let shed = self.surface.shed_line();
        let release = Release { te: &shed, gamma: &loads.gamma, max_rows: self.num.max_rows, dt };
        let field = Self::field(&self.system, &self.num, (&self.surface, &self.rings), &shed, self.num.tree);
        self.wake_model.advance(&mut self.wake, &release, &field);
        self.pose = pose;
        self.step += 1;
        self.last = loads;
        Ok(())
    }

    /// The step's loads (module docs, *Loads*) with the new ring strengths `rings` and the
    /// known wake's normal velocity `w` at the collocation points.
    fn loads(&self, pose: &BladePose, w: &[f64], rings: &[f64], step_no: usize) -> Result<StepLoads, SolverError> {
        let (n, m) = (self.surface.n, self.surface.m);
        let np = n * m;
        let dt = self.num.dt;
        let sec = self.system.sections();
        let mut loads = StepLoads { t: step_no as f64 * dt, iterations: 1, ..StepLoads::default() };
        for j in 0..n {
            let v = sec.speed[j];
            let b = sec.semichord[j];
            let dx = self.surface.dx[j];
            let g_te = rings[j * m + m - 1];
            // Σ_k ∂γ_k/∂t (x_TE − x_k) with γ_k = Γ_k − Γ_{k−1} at x_k = (k + ¼) Δx.
            let moment = |g: &[f64]| (0..m).map(|i| g[j * m + i]).sum::<f64>() * dx - 0.25 * dx * g[j * m + m - 1];
            let rate = (moment(rings) - moment(&self.rings)) / dt;
            let lift = self.rho * (v * g_te + rate);
            // The induced angle: the wake, the rings' trailed sides and the other blades.
            let own: f64 = self.eps[j * np..(j + 1) * np].iter().zip(rings).map(|(e, g)| e * g).sum();
            let eps = ((0..m).map(|i| w[j * m + i]).sum::<f64>() / m as f64 + own) / v;
            let drag_coefficient = self.system.drag_coefficient(j, pose.q_kin[j] + eps - self.system.camber_q(j));
            let flow = SectionFlow { lift, eps, drag_coefficient, rho: self.rho, speed: v, semichord: b };
            section_force(&mut loads, pose, j, flow, step_no)?;
            loads.gamma.push(g_te);
        }
        Ok(loads)
    }

    /// The surface back at the last good step's turn (after a failed step).
    fn restore_surface(&mut self) {
        if let Some(r) = self.turn(self.step) {
            self.surface = self.body.rotated(r);
        }
    }

    /// The induced velocity of the surface and its wake (from the shed line `shed` on) on
    /// every blade, for a wake model that asks (the free wake), by the tree code `tree` or
    /// direct sums. Every filament keeps the run's core, as the lifting lines' field does
    /// for the wake's nodes.
    fn field<'a>(
        system: &'a S,
        num: &'a Numerics,
        (surface, rings): (&Surface, &[f64]),
        shed: &'a [DVec3],
        tree: Option<TreeSettings>,
    ) -> SystemField<'a> {
        let mut blade = Segments::with_capacity(4 * rings.len());
        surface.segments(rings, &num.cores, &mut blade);
        SystemField {
            blade,
            line: None,
            origin: shed,
            images: system.images(),
            core_model: num.core_model,
            cores: &num.cores,
            tree,
        }
    }

    /// Every filament of blade 0 with its current strength: the rings (each with its four
    /// sides) and the whole wake (the other blades are its images).
    pub fn all_segments(&self) -> Segments {
        let mut s = Segments::with_capacity(4 * self.rings.len() + self.wake.segment_count());
        self.surface.segments(&self.rings, &self.num.cores, &mut s);
        let w = self.wake_segments();
        for i in 0..w.len() {
            let (a, b, g, rc) = w.get(i);
            s.push(a, b, g, rc);
        }
        s
    }

    /// The velocity induced now at every node of the wake (newest row first) by every
    /// filament of every blade, by the tree code `tree` or the direct sums (`None`).
    pub fn wake_node_velocities(&self, tree: Option<TreeSettings>) -> Vec<DVec3> {
        let shed = self.surface.shed_line();
        Self::field(&self.system, &self.num, (&self.surface, &self.rings), &shed, tree).node_velocities(&self.wake)
    }
}
