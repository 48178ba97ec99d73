//! Wake models: how the lattice's rows move, and what feeds back into that motion. The
//! solver releases nothing and moves nothing itself: at the end of every step it hands the
//! model the new trailing-edge row and asks it to bring the lattice to the next instant
//! ([`WakeModel::advance`]), then reports the step's force along the wake axis
//! ([`WakeModel::after_step`]).
//!
//! One file per model, each behind [`WakeModel`]:
//!
//! * `helix.rs`, [`PrescribedWake`]: every node moves with `u∞ − v â` (`â` the axis along
//!   which the system pushes the air back, i.e. the thrust or lift direction; `v` the
//!   descent inflow). For a rotor this is the helical surface of momentum theory, `v`
//!   updated at the end of every revolution from its mean thrust; for a wing `v = 0` and
//!   the wake is a flat sheet carried by the freestream. The rows are laid by age
//!   ([`RigidWake`]), so the solver can use precomputed influence kernels.
//! * `semi_empirical.rs`: a rotor's prescribed wake may instead take a semi-empirical
//!   hover shape ([`SemiEmpiricalShape`]), Landgrebe's or Kocurek & Tangler's
//!   ([`SemiEmpirical`] chooses the formulas), re-laid every revolution from its own `C_T`.
//! * `free.rs`, [`FreeWake`]: every node moves with the freestream plus the velocity that
//!   all filaments induce there (second-order Adams-Bashforth, Euler for a row's first move).
//! * `momentum.rs`: the momentum-theory inflow ([`momentum_inflow`], [`MomentumInflow`]), the
//!   rotor's descent rate that the helix moves with and the free wake reports.
//!
//! What every model does is [`WakeModel`]'s four methods; what only a rotor's wake tracks
//! (its momentum inflow, the thrust coefficients a shape was laid with) is reported apart,
//! by [`WakeModel::rotor`] ([`RotorWake`]), `None` for a wing's wake.
//!
//! A rotor's prescribed wake takes one of the shapes of [`ROTOR_WAKE_SHAPES`]: its name
//! (the case file's `solver.prescribed_wake`), a label, and the constructor that builds the
//! model from [`RotorWakeInputs`]. The case accepts exactly these names
//! ([`rotor_wake_shape_names`]), the run driver builds the one named
//! ([`rotor_wake_shape`]); neither lists them.
//!
//! **A new wake model is** one new file here implementing [`WakeModel`] (`advance`, which
//! must release the trailing edge and move the lattice, `after_step`, and `rigid` where its
//! rows sit by age alone, for the solver's kernels) with its constructor
//! `fn(RotorWakeInputs) -> Box<dyn WakeModel>`, plus, in this file, its `mod` line and its
//! row of [`ROTOR_WAKE_SHAPES`]; and a test. The solvers need no change (they ask only the
//! trait), nor the case or the driver (they read the table): the new name is a rotor's
//! `solver.prescribed_wake`. (A model that is not a rotor's prescribed wake, as the free
//! wake or a wing's sheet, is chosen by `solver.wake` and built in `driver/setup.rs`.)
//!
//! A wake model uses only this layer ([`super::lattice`], [`super::biot_savart`]) and
//! `glam`; what it needs of the lifting system comes through [`Release`] and
//! [`InducedField`].

mod free;
mod helix;
mod momentum;
mod relaxed;
mod semi_empirical;

pub use free::{FreeWake, RollUp};
pub use helix::{PrescribedWake, RigidWake, WakeShape, WakeTable, HELD};
pub use momentum::{momentum_inflow, MomentumInflow};
pub use relaxed::{
    bands, near_wake_rows, period_steps, phase_count, phase_weights, FreeLayout, RelaxedWake, FINE_MARGIN_DEG,
    FREE_AGE_STEP_DEG, INNER_ITERATIONS, NODE_TOLERANCE, PHASES, RELAXATION, ROOT_BANDS,
};
pub use semi_empirical::{
    bracket, fixed_point_distance, fixed_point_residual, next_laid_ct, peak_position, peak_section, roll_up,
    KocurekTangler, LandgrebeRotor, SemiEmpirical, SemiEmpiricalShape, BRACKET_LAYINGS, ROLL_UP_AGE, SECANT_BASE,
    SECANT_SLOPE,
};

use super::lattice::{Merging, WakeLattice};
use glam::DVec3;

/// What a rotor's prescribed wake shape is built from: the rotor as the wake sees it.
#[derive(Clone, Debug)]
pub struct RotorWakeInputs {
    /// Freestream (m/s), inertial frame.
    pub freestream: DVec3,
    /// Unit thrust vector `â` (the wake descends along `−â`).
    pub axis: DVec3,
    /// Rotor speed about `+z` (rad/s).
    pub omega: f64,
    /// The momentum inflow at its start estimate, one revolution its window.
    pub momentum: MomentumInflow,
    /// What the semi-empirical formulas need of the rotor besides its thrust.
    pub rotor: LandgrebeRotor,
}

/// One shape a rotor's prescribed wake may take: a row of [`ROTOR_WAKE_SHAPES`].
#[derive(Clone, Copy, Debug)]
pub struct RotorWakeShape {
    /// The name a case file gives it (`solver.prescribed_wake`).
    pub name: &'static str,
    /// A short label (for a list to choose from).
    pub label: &'static str,
    /// What the shape is, in one line.
    pub description: &'static str,
    /// Builds the wake model.
    pub build: fn(RotorWakeInputs) -> Box<dyn WakeModel>,
    /// The shape rolls the trailed vorticity outboard of the split
    /// ([`LandgrebeRotor::peak_section`]) into one tip vortex carrying the circulation
    /// there (the result reports the split and that circulation).
    pub tip_split: bool,
}

/// The shape of a rotor's prescribed wake where the case names none.
pub const DEFAULT_ROTOR_WAKE_SHAPE: &str = "helix";

/// Every shape a rotor's prescribed wake may take, by the name a case gives it.
pub const ROTOR_WAKE_SHAPES: &[RotorWakeShape] = &[
    RotorWakeShape {
        name: "helix",
        label: "helix (momentum inflow)",
        description: "every node descends at the momentum inflow of the rotor's thrust, updated every revolution",
        build: helix::helix_shape,
        tip_split: false,
    },
    RotorWakeShape {
        name: "landgrebe",
        label: "Landgrebe (semi-empirical)",
        description:
            "Landgrebe's (1972) contracting tip vortex and inboard sheet, re-laid every revolution from the rotor's C_T",
        build: semi_empirical::landgrebe_shape,
        tip_split: true,
    },
    RotorWakeShape {
        name: "kocurek-tangler",
        label: "Kocurek-Tangler (semi-empirical)",
        description:
            "Kocurek & Tangler's (1977) tip vortex over Landgrebe's sheet, iterated with the rotor's C_T as Landgrebe's",
        build: semi_empirical::kocurek_tangler_shape,
        tip_split: true,
    },
];

/// The row of [`ROTOR_WAKE_SHAPES`] named `name`.
pub fn rotor_wake_shape(name: &str) -> Option<&'static RotorWakeShape> {
    ROTOR_WAKE_SHAPES.iter().find(|s| s.name == name)
}

/// The names of [`ROTOR_WAKE_SHAPES`], in the table's order: what a case may name.
pub fn rotor_wake_shape_names() -> impl Iterator<Item = &'static str> {
    ROTOR_WAKE_SHAPES.iter().map(|s| s.name)
}

/// Each row of [`ROTOR_WAKE_SHAPES`] as text, `(name, label, description)`, in the table's
/// order: what the case files' catalog (and so the page) lists.
pub fn rotor_wake_shape_texts() -> impl Iterator<Item = (&'static str, &'static str, &'static str)> {
    ROTOR_WAKE_SHAPES.iter().map(|s| (s.name, s.label, s.description))
}

/// The row a step releases, and the step it moves over.
pub struct Release<'a> {
    /// The trailing edge at the end of the step (the new row's nodes).
    pub te: &'a [DVec3],
    /// Ring strength of the new row: the step's bound circulation (m²/s).
    pub gamma: &'a [f64],
    /// Rows kept; older ones are dropped.
    pub max_rows: usize,
    /// Time step (s).
    pub dt: f64,
}

/// The velocity that every filament of the system (bound vortices, blade rings, all
/// wakes, every blade) induces, as the solver sees it at the end of a step.
pub trait InducedField {
    /// A function giving the induced velocity (m/s) at a point when the system's wake is
    /// `wake`. Building it costs a pass over the filaments; a model that does not need
    /// the induced velocity never calls it.
    fn sampler<'a>(&'a self, wake: &'a WakeLattice) -> Box<dyn Fn(DVec3) -> DVec3 + 'a>;

    /// The induced velocity (m/s) at every point of `points` when the system's wake is
    /// `wake`: [`Self::sampler`] at each point unless the field has a faster way (the
    /// solver's tree code, `super::tree`).
    fn velocities(&self, wake: &WakeLattice, points: &[DVec3]) -> Vec<DVec3> {
        sampled_velocities(self, wake, points)
    }

    /// [`Self::velocities`] with the wake's rows merged in the groups of `merging` (as the
    /// blades see the far wake: [`crate::wake::lattice::WakeLattice::trailed`]), for a model
    /// whose points lie in the rows kept single: the relaxed wake's far wake costs a
    /// fraction of its filaments. The default ignores `merging` (the exact sums).
    fn velocities_merged(&self, wake: &WakeLattice, points: &[DVec3], merging: Merging) -> Vec<DVec3> {
        let _ = merging;
        self.velocities(wake, points)
    }

    /// The same field with blade 0's bound circulation `gamma` (m²/s, a section each)
    /// instead of its own, the blade where it is: the field of another instant of a
    /// periodic state seen from the blade's frame (the periodic relaxed wake,
    /// [`RelaxedWake`]). `None` where the field cannot (a lifting surface's): the caller
    /// then takes the field as it is.
    fn with_bound(&self, gamma: &[f64]) -> Option<Box<dyn InducedField + '_>> {
        let _ = gamma;
        None
    }
}

/// [`InducedField::sampler`] at every point of `points`: the direct way to
/// [`InducedField::velocities`].
pub fn sampled_velocities<F: InducedField + ?Sized>(field: &F, wake: &WakeLattice, points: &[DVec3]) -> Vec<DVec3> {
    let induced = field.sampler(wake);
    points.iter().map(|&p| induced(p)).collect()
}

/// How a wake moves.
pub trait WakeModel: Send {
    /// Releases `release.te` as the newest row and moves the lattice from `t_n` to
    /// `t_{n+1}`. Only models that need the induced velocity sample `field`.
    fn advance(&mut self, lattice: &mut WakeLattice, release: &Release, field: &dyn InducedField);
    /// Feedback after every converged step: the total force along the wake axis (N),
    /// rotor thrust or wing lift. An error stops the run: a semi-empirical wake whose
    /// iteration with the rotor's thrust left the range where its formulas lay a wake
    /// ([`PrescribedWake::semi_empirical`]).
    fn after_step(&mut self, axial_force: f64) -> Result<(), String>;
    /// The wake's geometry when it is rigid in the blade frame (rows placed by age alone),
    /// so that its influence on the blade can be built once per epoch; `None` (the free
    /// wake) when the rows move with the flow.
    fn rigid(&self) -> Option<RigidWake> {
        None
    }
    /// The wake the blade sees at the next step as a blend of rigid wakes: `(weight,
    /// wake)`, the weights summing to 1. A wake rigid in the blade's frame is one with
    /// weight 1 ([`Self::rigid`]); the periodic relaxed wake ([`RelaxedWake`]) is rigid at
    /// each of a few phases of its period and blended between them by the phase of the
    /// step, so the solver keeps the influence kernels of each phase and blends their
    /// sums. `None` where the rows move with the flow.
    fn rigid_phases(&self) -> Option<Vec<(f64, RigidWake)>> {
        self.rigid().map(|r| vec![(1.0, r)])
    }
    /// Where a run that starts from a developed wake lays its rows: the rigid geometry
    /// (a free wake starts from the prescribed helix of its start inflow).
    fn initial_layout(&self) -> Option<RigidWake> {
        self.rigid()
    }
    /// What the model tracks of a rotor beside the lattice (its momentum inflow, a shape's
    /// thrust coefficients); `None` for a wake that tracks nothing of a rotor (a wing's).
    fn rotor(&self) -> Option<RotorWake<'_>> {
        None
    }
    /// Whether a wake iterated to a fixed point is there within `tolerance` (the run's
    /// relative thrust tolerance): a semi-empirical shape's laid `C_T`
    /// ([`fixed_point_distance`] and [`fixed_point_residual`] below `tolerance`), the
    /// relaxed wake's nodes ([`NODE_TOLERANCE`]); true for a wake that iterates nothing.
    fn settled(&self, tolerance: f64) -> bool {
        let _ = tolerance;
        true
    }
    /// Why a run that reached its revolution cap with a convergence tolerance must stop
    /// rather than report its last revolution: a semi-empirical shape whose laid `C_T` did
    /// not settle (the rotor then ran on a wake laid at another `C_T` than its own:
    /// [`SemiEmpirical::no_fixed_point`]); `None` for every other wake (an unconverged
    /// run of theirs reports itself so, `convergence.converged: false`).
    fn unsettled(&self, tolerance: f64) -> Option<String> {
        let _ = tolerance;
        None
    }
}

/// What a rotor's wake model tracks beside the lattice, for the results.
#[derive(Clone, Copy, Debug)]
pub struct RotorWake<'a> {
    /// The momentum-theory inflow: the prescribed rotor wake descends with it, the free
    /// wake only reports it.
    pub momentum: &'a MomentumInflow,
    /// The thrust coefficients a semi-empirical wake shape was laid with, oldest first
    /// (the start estimate, then one per revolution); empty where the shape does not
    /// depend on the thrust.
    pub shape_thrust_coefficients: &'a [f64],
    /// The relaxed wake's RMS node move per relaxation over `R`, oldest first; empty for
    /// every other wake.
    pub relaxation_changes: &'a [f64],
}

impl dyn WakeModel + '_ {
    /// The momentum-theory inflow (m/s) the model holds now (0 where there is none).
    pub fn inflow(&self) -> f64 {
        self.rotor().map_or(0.0, |r| r.momentum.inflow)
    }

    /// [`RotorWake::shape_thrust_coefficients`]; empty for a wake without a shape.
    pub fn shape_thrust_coefficients(&self) -> &[f64] {
        self.rotor().map_or(&[], |r| r.shape_thrust_coefficients)
    }

    /// [`RotorWake::relaxation_changes`]; empty for a wake that is not relaxed.
    pub fn relaxation_changes(&self) -> &[f64] {
        self.rotor().map_or(&[], |r| r.relaxation_changes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_shape_is_a_row_and_every_name_is_one_row() {
        assert!(rotor_wake_shape(DEFAULT_ROTOR_WAKE_SHAPE).is_some());
        for (i, s) in ROTOR_WAKE_SHAPES.iter().enumerate() {
            assert!(!ROTOR_WAKE_SHAPES[..i].iter().any(|t| t.name == s.name), "{} twice", s.name);
        }
        assert!(rotor_wake_shape("kocurek").is_none());
    }
}
