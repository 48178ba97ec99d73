//! The prescribed wake ([`PrescribedWake`]): a rotor's momentum-theory helix, a wing's flat
//! sheet, or a rotor's semi-empirical hover shape, every row laid by its age alone
//! ([`RigidWake`]), so that the solvers may build influence kernels once per epoch.

use super::momentum::MomentumInflow;
use super::semi_empirical::{
    fixed_point_distance, fixed_point_residual, next_laid_ct, LandgrebeRotor, SemiEmpirical, SemiEmpiricalShape,
};
use super::{InducedField, Release, RotorWake, RotorWakeInputs, WakeModel};
use crate::wake::lattice::WakeLattice;
use glam::DVec3;
use std::sync::Arc;

/// A wake whose rows, seen from the blade, sit where their age alone puts them: every node
/// left the trailing edge and has moved since with one uniform `velocity` while the system
/// turned at `spin` about `+z` (0 for a wing), and (a semi-empirical `shape`) has moved
/// further as the shape's formulas of its wake age say. Influence kernels built on it hold
/// until its `epoch` changes.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidWake {
    /// The velocity every node has moved with (m/s), inertial frame: the helix's
    /// `u∞ − v â`, or the freestream alone under a semi-empirical shape.
    pub velocity: DVec3,
    /// The system's rotation rate about `+z` (rad/s).
    pub spin: f64,
    /// Counts the re-layings of the wake: equal epochs, equal geometry.
    pub epoch: u64,
    /// Contraction and descent on top of `velocity` (none for the helix).
    pub shape: WakeShape,
}

/// The wake's shape on top of the uniform motion of [`RigidWake::velocity`].
#[derive(Clone, Debug, PartialEq)]
pub enum WakeShape {
    /// Nothing more: the momentum-theory helix (rotor) or the flat sheet (wing).
    Uniform,
    /// A semi-empirical hover wake of Landgrebe's generalized form ([`SemiEmpiricalShape`]):
    /// a contracting tip vortex with a two-rate descent and an inboard sheet, with
    /// Landgrebe's coefficients or Kocurek & Tangler's.
    SemiEmpirical(SemiEmpiricalShape),
    /// Every node's place by its age, tabulated ([`WakeTable`]): the relaxed free wake's
    /// geometry ([`super::RelaxedWake`]). The table holds the whole motion, the freestream's
    /// included ([`RigidWake::velocity`] is zero under it).
    Table(Arc<WakeTable>),
}

/// A wake's geometry in the blade's frame as a table: where each node of a row sits when
/// the row is `a` time steps old, in the frame the blade had when it released the row,
/// turned so that the trailing edge's tip lies on `+x` (`+z` the spin axis:
/// [`blade_frame`]). Laid behind a trailing edge `te` for a row turned back by `(s, c)`, a
/// node is the table's point turned about `z` by the trailing edge's angle and `(s, c)`
/// ([`RigidWake::lay_row_turned`]).
#[derive(Clone, Debug, PartialEq)]
pub struct WakeTable {
    /// `rows[a][k]`: node `k` at age `a` steps (m); `rows[0]` the trailing edge.
    pub rows: Vec<Vec<DVec3>>,
    /// Each node's move per step beyond the last row (m): rows older than the table drift
    /// on with it.
    pub drift: Vec<DVec3>,
}

/// `p` turned about `z` by the angle whose `(sin, cos)` is `(s, c)`.
pub fn turned(p: DVec3, (s, c): (f64, f64)) -> DVec3 {
    DVec3::new(c * p.x - s * p.y, s * p.x + c * p.y, p.z)
}

/// `(sin, cos)` of the sum of two angles given by theirs.
pub fn compose((s, c): (f64, f64), (sf, cf): (f64, f64)) -> (f64, f64) {
    (s * cf + c * sf, c * cf - s * sf)
}

/// `(sin, cos)` of the angle about `z` of the trailing edge `te`'s tip node (the last):
/// the turn from a [`WakeTable`]'s frame to the blade's now. Taken from the point itself,
/// not from a trigonometric function of the azimuth, so that laying a table costs a square
/// root per row.
pub fn blade_frame(te: &[DVec3]) -> (f64, f64) {
    match te.last() {
        Some(p) if p.x != 0.0 || p.y != 0.0 => {
            let r = libm::hypot(p.x, p.y);
            (p.y / r, p.x / r)
        }
        _ => (0.0, 1.0),
    }
}

impl WakeTable {
    /// Node `k` at age `age` steps: the table's row, or beyond it the last row carried on
    /// by the drift.
    pub fn at(&self, age: usize, k: usize) -> DVec3 {
        let last = self.rows.len() - 1;
        if age <= last {
            self.rows[age][k]
        } else {
            self.rows[last][k] + self.drift[k] * (age - last) as f64
        }
    }
}

impl RigidWake {
    /// Lays a row: the trailing-edge points `te` turned back by `turn_steps` steps of the
    /// system's rotation, then carried for `age_steps` steps (time step `dt`). A row
    /// released `i` steps before the trailing edge `te` was posed, seen one step later
    /// (as the solver sees it), is `(turn_steps, age_steps) = (i, i + 1)`.
    pub fn lay_row(&self, te: &[DVec3], turn_steps: usize, age_steps: usize, dt: f64, out: &mut [DVec3]) {
        self.lay_row_turned(te, self.turn(turn_steps, dt), age_steps, dt, out);
    }

    /// The wake's second laying and the share of the strengths it carries, where it is
    /// laid twice ([`SemiEmpiricalShape::alternate`]; the lattice's
    /// [`crate::wake::lattice::WakeLattice::share`]): the same wake on another shape.
    pub fn alternate(&self) -> Option<(f64, RigidWake)> {
        match &self.shape {
            WakeShape::SemiEmpirical(l) => l
                .alternate()
                .map(|(share, l)| (share, RigidWake { shape: WakeShape::SemiEmpirical(l), ..self.clone() })),
            _ => None,
        }
    }

    /// Lays every row of `lattice` for the trailing edge `te`: row `i` turned back by
    /// `turns(i)` ([`Self::turn`]) and `i + 1` steps old, on both layings where there are
    /// two ([`Self::alternate`]: the rows' `alt` and the lattice's share set; cleared
    /// where there is one).
    pub fn lay_lattice(&self, lattice: &mut WakeLattice, te: &[DVec3], dt: f64, turns: impl Fn(usize) -> (f64, f64)) {
        let alt = self.alternate();
        lattice.share = alt.as_ref().map_or(0.0, |a| a.0);
        for (i, row) in lattice.rows.iter_mut().enumerate() {
            self.lay_row_turned(te, turns(i), i + 1, dt, &mut row.pos);
            match &alt {
                Some((_, other)) => {
                    let out = row.alt.get_or_insert_with(|| vec![DVec3::ZERO; te.len()]);
                    other.lay_row_turned(te, turns(i), i + 1, dt, out);
                }
                None => row.alt = None,
            }
        }
    }

    /// `(sin, cos)` of the turn back by `turn_steps` steps.
    pub fn turn(&self, turn_steps: usize, dt: f64) -> (f64, f64) {
        let angle = -self.spin * (turn_steps as f64 * dt);
        (libm::sin(angle), libm::cos(angle))
    }

    /// [`Self::lay_row`] with the turn `(s, c)` = [`Self::turn`] given.
    ///
    /// Under [`WakeShape::SemiEmpirical`] the row's wake age is `ψ_w = |spin| age_steps dt`
    /// and the shape lays it ([`SemiEmpiricalShape::lay`]) on top of the freestream's shift.
    pub fn lay_row_turned(&self, te: &[DVec3], (s, c): (f64, f64), age_steps: usize, dt: f64, out: &mut [DVec3]) {
        let age = age_steps as f64 * dt;
        let shift = self.velocity * age;
        match &self.shape {
            WakeShape::Uniform => {
                for (o, p) in out.iter_mut().zip(te) {
                    *o = turned(*p, (s, c)) + shift;
                }
            }
            WakeShape::SemiEmpirical(l) => l.lay(te, (s, c), self.spin.abs() * age, shift, out),
            WakeShape::Table(t) => {
                let turn = compose((s, c), blade_frame(te));
                for (k, o) in out.iter_mut().enumerate() {
                    *o = turned(t.at(age_steps, k), turn) + shift;
                }
            }
        }
    }
}

/// A wake carried by a prescribed, uniform velocity `u∞ − v â`, laid rigidly: every row
/// sits on the helix (rotor) or the flat sheet (wing) of the velocity in force now. When a
/// rotor's momentum inflow changes (once per revolution) the whole wake is laid again on
/// the new helix, so the wake never remembers the start transient's descent rates.
#[derive(Clone, Debug)]
pub struct PrescribedWake {
    /// Freestream (m/s), inertial frame.
    pub freestream: DVec3,
    /// Unit vector of the thrust (the wake descends along `−axis`).
    pub axis: DVec3,
    /// The system's rotation rate about `+z` (rad/s): the rotor speed, 0 for a wing.
    pub spin: f64,
    /// Where the descent `v` comes from: a rotor's momentum inflow, or none (`v = 0`).
    pub momentum: Option<MomentumInflow>,
    /// A rotor laid on a semi-empirical shape instead of the helix: the shape's formulas
    /// and what they need of the rotor; `None`: the helix.
    pub semi_empirical: Option<(SemiEmpirical, LandgrebeRotor)>,
    /// The `C_T` of every semi-empirical laying so far (the start estimate, then one per
    /// revolution, [`next_laid_ct`]); empty for the helix.
    ct_laid: Vec<f64>,
    /// The mean `C_T` of every revolution the rotor ran on a semi-empirical laying (one
    /// fewer than [`Self::ct_laid`]); empty for the helix.
    ct_returned: Vec<f64>,
    epoch: u64,
    /// `(sin, cos)` of the turn back by `i` steps, for the row of index `i` (the same
    /// every step: laying the wake costs no transcendental after the first).
    turns: Vec<(f64, f64)>,
    /// Rows the blade has shed so far; older rows were laid by a developed start.
    shed: usize,
    /// Set when a revolution closed: the next release also renews the start rows.
    renew: bool,
}

impl PrescribedWake {
    /// A rotor's helical wake, turning at `spin`: descends at the momentum inflow of its
    /// own thrust.
    pub fn helix(freestream: DVec3, axis: DVec3, spin: f64, momentum: MomentumInflow) -> Self {
        Self::rigid_at(freestream, axis, spin, Some(momentum))
    }

    /// A wake turning at `spin` about `axis`, carried by `freestream` and the momentum
    /// inflow (if any), on the helix, nothing shed yet.
    fn rigid_at(freestream: DVec3, axis: DVec3, spin: f64, momentum: Option<MomentumInflow>) -> Self {
        Self {
            freestream,
            axis,
            spin,
            momentum,
            semi_empirical: None,
            ct_laid: Vec::new(),
            ct_returned: Vec::new(),
            epoch: 0,
            turns: Vec::new(),
            shed: 0,
            renew: false,
        }
    }

    /// A rotor's wake on a semi-empirical hover shape of Landgrebe's form
    /// ([`SemiEmpiricalShape`]) with the coefficients of `formulas` (Landgrebe's or Kocurek & Tangler's) plus the
    /// freestream's `u∞ t`, laid again at the end of every revolution (with the helix's
    /// inflow update) at the `C_T` that [`next_laid_ct`] takes from the revolutions' mean
    /// thrust coefficients so far: iterated with the rotor's own `C_T` to the fixed point
    /// where the two agree. The split between tip vortex and sheet is held where the
    /// rotor's BEMT loading puts the peak circulation ([`LandgrebeRotor::peak_section`]).
    pub fn semi_empirical(
        freestream: DVec3,
        axis: DVec3,
        spin: f64,
        momentum: MomentumInflow,
        rotor: LandgrebeRotor,
        formulas: SemiEmpirical,
    ) -> Self {
        let mut w = Self::helix(freestream, axis, spin, momentum);
        w.semi_empirical = Some((formulas, rotor));
        w.ct_laid.push(w.thrust_coefficient().unwrap_or(0.0));
        w
    }

    /// The thrust coefficient `T/(ρπR²(ΩR)²)` of the momentum inflow's last mean thrust
    /// (the start estimate's, before a revolution closed), for a semi-empirical wake.
    fn thrust_coefficient(&self) -> Option<f64> {
        let ((_, l), m) = (self.semi_empirical.as_ref()?, self.momentum.as_ref()?);
        Some(m.thrust / (m.rho * m.area * l.tip_speed * l.tip_speed))
    }

    /// A wake that the freestream carries away (fixed wings).
    pub fn carried(freestream: DVec3) -> Self {
        Self::rigid_at(freestream, DVec3::Z, 0.0, None)
    }

    /// The thrust coefficients the semi-empirical shape was laid with, oldest first (the
    /// start estimate, then one per revolution); empty for the helix.
    pub fn shape_thrust_coefficients(&self) -> &[f64] {
        &self.ct_laid
    }

    /// The inflow (m/s) the wake descends with: the momentum inflow, 0 without one.
    fn inflow(&self) -> f64 {
        self.momentum.as_ref().map_or(0.0, |m| m.inflow)
    }

    /// The velocity (m/s) of every node.
    ///
    /// A helical vortex sheet moves at the mean of the velocities on its two sides: `v`
    /// between the disk's `v` … the far wake's `2v` inside and 0 outside (Joukowsky's
    /// cylinder; with its vortex density `N_b Γ/pitch` it induces exactly `v` at the disk).
    pub fn velocity(&self) -> DVec3 {
        self.freestream - self.axis * self.inflow()
    }
}

/// The relative change of a prescribed wake's inflow (or laid `C_T`) at a revolution's end
/// below which the wake is not laid again ([`PrescribedWake`]'s `after_step`): 1e-6, a
/// thousandth of the presets' convergence tolerance (a case asking for a tolerance under
/// it gets its wake's fixed point to this fraction, not to its tolerance).
pub const HELD: f64 = 1e-6;

/// Gives every row of `lattice` older than the `shed` rows the blade has shed (rows laid by
/// a developed start, carrying its guessed circulation) the circulation of the newest shed
/// row at the same phase of the `period` (steps; a revolution), once a whole period has been
/// shed: the wake of a periodic state, so that the far wake forgets the start's guess.
pub(super) fn renew_start_rows(lattice: &mut WakeLattice, shed: usize, period: usize) {
    let shed = shed.min(lattice.rows.len());
    if period > 0 && shed >= period {
        for i in shed..lattice.rows.len() {
            // The newest shed row at the same phase: i − period·k < shed.
            let src = i - period * ((i - shed) / period + 1);
            let g = lattice.rows[src].gamma.clone();
            lattice.rows[i].gamma = g;
        }
    }
}

/// The `"helix"` row of [`super::ROTOR_WAKE_SHAPES`]: [`PrescribedWake::helix`].
pub(super) fn helix_shape(i: RotorWakeInputs) -> Box<dyn WakeModel> {
    Box::new(PrescribedWake::helix(i.freestream, i.axis, i.omega, i.momentum))
}

impl WakeModel for PrescribedWake {
    /// Releases the new row, then lays every row where its age puts it
    /// ([`RigidWake::lay_row`]) for the time the solver will pose the blade next.
    ///
    /// A rotor's rows older than the run (laid by a developed start, carrying its guessed
    /// circulation) are renewed at the end of every revolution with the circulation the
    /// blade shed at the same phase of the latest revolutions: the wake of a periodic
    /// state, so the far wake forgets the start's guess as the near wake does.
    fn advance(&mut self, lattice: &mut WakeLattice, release: &Release, _field: &dyn InducedField) {
        lattice.release(release.te, release.gamma, release.max_rows);
        self.shed += 1;
        if std::mem::take(&mut self.renew) {
            renew_start_rows(lattice, self.shed, self.momentum.as_ref().map_or(0, |m| m.window));
        }
        let rigid = self.rigid().expect("a prescribed wake is rigid");
        while self.turns.len() < lattice.rows.len() {
            self.turns.push(rigid.turn(self.turns.len(), release.dt));
        }
        rigid.lay_lattice(lattice, release.te, release.dt, |i| self.turns[i]);
    }

    /// At a revolution's end the wake is laid again: the helix at the momentum inflow of
    /// the revolution's mean thrust, a semi-empirical shape at the next `C_T` of its
    /// iteration. Where that moves the inflow or the `C_T` by no more than [`HELD`] of
    /// itself (a run at its fixed point, as one started at its solved steady state is), the
    /// wake stays as laid, its epoch and so the solver's kernels kept: the same geometry
    /// to that fraction, without rebuilding the kernels every revolution.
    fn after_step(&mut self, axial_force: f64) -> Result<(), String> {
        let Some(m) = &mut self.momentum else { return Ok(()) };
        let held_inflow = m.inflow;
        if !m.push(axial_force) {
            return Ok(());
        }
        self.renew = true;
        let moved = |new: f64, old: f64| (new - old).abs() > HELD * old.abs();
        match (self.thrust_coefficient(), &self.semi_empirical) {
            (Some(ct), Some((formulas, l))) => {
                self.ct_returned.push(ct);
                let laid = self.ct_laid.last().copied().unwrap_or(ct);
                formulas.check(ct, laid, l, self.ct_returned.len())?;
                let next = next_laid_ct(&self.ct_laid, &self.ct_returned);
                if moved(next, laid) {
                    self.ct_laid.push(next);
                    self.epoch += 1;
                } else {
                    self.ct_laid.push(laid);
                }
            }
            _ => {
                let m = self.momentum.as_mut().expect("checked above");
                if moved(m.inflow, held_inflow) {
                    self.epoch += 1;
                } else {
                    m.inflow = held_inflow;
                }
            }
        }
        Ok(())
    }

    fn unsettled(&self, tolerance: f64) -> Option<String> {
        let (formulas, rotor) = self.semi_empirical.as_ref()?;
        (!self.settled(tolerance)).then(|| formulas.no_fixed_point(&self.ct_laid, &self.ct_returned, rotor))
    }

    fn rotor(&self) -> Option<RotorWake<'_>> {
        let momentum = self.momentum.as_ref()?;
        Some(RotorWake { momentum, shape_thrust_coefficients: &self.ct_laid, relaxation_changes: &[] })
    }

    /// A semi-empirical shape's laid `C_T` is settled when its last step
    /// ([`fixed_point_distance`]) and the last revolution's residual at its laying
    /// ([`fixed_point_residual`]) are both under `tolerance`; the helix always is (its
    /// inflow update is the plain one: the run's change of the mean thrust is its residual).
    fn settled(&self, tolerance: f64) -> bool {
        fixed_point_distance(&self.ct_laid).is_none_or(|d| d < tolerance)
            && fixed_point_residual(&self.ct_laid, &self.ct_returned).is_none_or(|r| r < tolerance)
    }

    fn rigid(&self) -> Option<RigidWake> {
        let (velocity, shape) = match (&self.semi_empirical, self.ct_laid.last()) {
            (Some((formulas, l)), Some(&ct)) => {
                (self.freestream, WakeShape::SemiEmpirical(formulas.shape(ct, l, self.axis)))
            }
            _ => (self.velocity(), WakeShape::Uniform),
        };
        Some(RigidWake { velocity, spin: self.spin, epoch: self.epoch, shape })
    }
}
