//! The case file: what a user writes (JSON), field for field. Units are in the names;
//! degrees, rpm and knots appear here and are converted to SI/radians once, by the run
//! driver (`driver::setup`). Nothing here uses an engine type: where the engine has an
//! enum (the core model, the sectional model) the case names its own and the driver maps.
//!
//! Unknown fields are rejected (`deny_unknown_fields`); optional fields have the default
//! written next to them. Range checks live in [`super::validate`]. The rotor's airfoil is
//! an enum of its valid choices, read from and written as its flat file object
//! ([`AirfoilFile`], `schema/airfoil.rs`): a contradictory combination is refused as the
//! file is read.

use serde::{Deserialize, Serialize};

mod airfoil;
pub use airfoil::{Airfoil, AirfoilConflicts, AirfoilFile, Camber, Drag, PolarSource, ReynoldsPolar};

/// The schema version this engine reads and writes.
pub const SCHEMA_VERSION: u32 = 1;

/// ISA sea-level dynamic viscosity of air (Pa s): Sutherland's law at 288.15 K (ICAO Doc 7488,
/// μ = 1.7894 × 10⁻⁵ Pa s), the default of `operation.dynamic_viscosity_pa_s`.
pub const ISA_SEA_LEVEL_VISCOSITY_PA_S: f64 = 1.7894e-5;

/// The relative change of the mean thrust per revolution below which a rotor result calls
/// itself converged when the case set no `convergence_tolerance` (the presets' value).
pub const DEFAULT_CONVERGENCE_TOLERANCE: f64 = 1e-3;

/// A case: a rotor or a fixed wing, told apart by `"kind"`. (A rotor case is larger than a
/// wing case; a case is built once per run and boxing it would change every match on it.)
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase")]
pub enum Case {
    Rotor(RotorCase),
    Wing(WingCase),
}

impl Case {
    /// The case's name.
    pub fn name(&self) -> &str {
        match self {
            Case::Rotor(c) => &c.name,
            Case::Wing(c) => &c.name,
        }
    }
    /// The case's solver settings.
    pub fn solver(&self) -> &SolverSettings {
        match self {
            Case::Rotor(c) => &c.solver,
            Case::Wing(c) => &c.solver,
        }
    }
}

/// Which sectional model runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The seed's unsteady lifting line: Küssner-Schwarz + unsteady Kutta-Joukowski.
    Usll,
    /// The classic lifting line: quasi-steady Kutta-Joukowski with added mass.
    Ll,
    /// Blade-element momentum theory (rotors only): annulus momentum with Prandtl tip and
    /// root losses and swirl, quasi-steady in the motion (`rotor::bemt`).
    Bemt,
    /// The unsteady vortex-lattice lifting surface (wings and rotors; linear, no airfoil polar): vortex rings over
    /// the chord and the span, Kutta condition at the trailing edge, on the same wake
    /// (`solver::Uvlm`).
    Uvlm,
}

impl Model {
    /// Every model, in the order the page and the command line list them.
    pub const ALL: [Model; 4] = [Model::Usll, Model::Ll, Model::Bemt, Model::Uvlm];

    /// The model whose key ([`Self::key`]) is `key`.
    pub fn from_key(key: &str) -> Option<Model> {
        Self::ALL.into_iter().find(|m| m.key() == key)
    }

    /// The key under `models` in a result file.
    pub fn key(self) -> &'static str {
        match self {
            Model::Usll => "usll",
            Model::Ll => "ll",
            Model::Bemt => "bemt",
            Model::Uvlm => "uvlm",
        }
    }

    /// The model's short name as the page and tables show it.
    pub fn label(self) -> &'static str {
        match self {
            Model::Usll => "USLL",
            Model::Ll => "LL",
            Model::Bemt => "BEMT",
            Model::Uvlm => "UVLM",
        }
    }

    /// What the model is, in one line.
    pub fn description(self) -> &'static str {
        match self {
            Model::Usll => "the seed's unsteady lifting line (Küssner-Schwarz, unsteady Kutta-Joukowski)",
            Model::Ll => "the classic lifting line (quasi-steady, added mass)",
            Model::Bemt => "blade-element momentum theory (tip/root loss, swirl), instant",
            Model::Uvlm => {
                "vortex-lattice lifting surface (rings over chord and span), the 3D reference; linear (no airfoil polar), several times USLL's cost"
            }
        }
    }

    /// True when the model runs on a wing (every model runs on a rotor).
    pub fn runs_on_wings(self) -> bool {
        self != Model::Bemt
    }

    /// True when the model's run leaves a wake lattice (to draw, to export).
    pub fn leaves_wake(self) -> bool {
        self != Model::Bemt
    }
}

/// How the wake moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum WakeKind {
    /// Prescribed: freestream plus (rotor) momentum-theory inflow, a helical surface.
    Prescribed,
    /// Free: freestream plus the wake's own induced velocity.
    Free,
}

impl WakeKind {
    /// Every kind, with its label, in the order the page offers them.
    pub const CHOICES: [(WakeKind, &'static str); 2] = [(WakeKind::Prescribed, "prescribed"), (WakeKind::Free, "free")];
}

/// How a rotor's free wake is solved (`solver.free_wake_method`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FreeWakeMethod {
    /// The wake's geometry in the blade's frame relaxed to its fixed point, with a rolled-up
    /// far wake (`wake::model::RelaxedWake`): a rotor in hover or axial flight, steady or
    /// under pitch and flap harmonics at whole multiples of the rotor speed (the periodic
    /// wake, kept at four phases of the motion's period). Opt-in: it converges on
    /// `bo105-hover` in 11 revolutions and on `bo105-pitch-2p` in 9 (README, *The relaxed
    /// free wake*), not yet on every rotor.
    Relaxation,
    /// Every node marched in time with the local flow from rest (`wake::model::FreeWake`):
    /// the default; transients, harmonic motions and wings.
    TimeMarching,
}

impl FreeWakeMethod {
    /// Every method, with its label, in the order the page offers them.
    pub const CHOICES: [(FreeWakeMethod, &'static str); 2] = [
        (FreeWakeMethod::TimeMarching, "time-marching (from rest)"),
        (FreeWakeMethod::Relaxation, "relaxation (hover or axial flight, steady or periodic)"),
    ];
}

/// The shape of a rotor's prescribed wake, by its name: one of the wake layer's shapes
/// (`wake::model::ROTOR_WAKE_SHAPES`: `"helix"`, the default, the momentum-theory helix the
/// README's validated numbers use; `"landgrebe"`, Landgrebe's semi-empirical hover wake;
/// `"kocurek-tangler"`, Kocurek & Tangler's), which validation accepts exactly (an unknown
/// name is refused with the list of the known ones) and the run driver builds.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(transparent)]
pub struct PrescribedShape(String);

impl PrescribedShape {
    /// The shape named `name` (checked by validation, not here).
    pub fn new(name: impl Into<String>) -> Self {
        Self(name.into())
    }

    /// The name as the case file spells it.
    pub fn name(&self) -> &str {
        &self.0
    }
}

/// The vortex core model of every wake filament (the engine's `wake::biot_savart::CoreModel`,
/// named here so that the file contract does not depend on the engine's types).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CoreModel {
    /// Singular line vortex (with a tiny cut-off), for checks against closed forms.
    None,
    /// Rankine: solid-body rotation inside the core.
    Rankine,
    /// Vatistas n = 2 (the usual rotor choice).
    Vatistas,
    /// Lamb-Oseen.
    LambOseen,
}

impl CoreModel {
    /// Every core model, with its label, in the order the page offers them (the usual
    /// rotor choice first).
    pub const CHOICES: [(CoreModel, &'static str); 4] = [
        (CoreModel::Vatistas, "Vatistas n=2"),
        (CoreModel::LambOseen, "Lamb-Oseen"),
        (CoreModel::Rankine, "Rankine"),
        (CoreModel::None, "none (singular)"),
    ];
}

/// Chord probe spacing (see `section::chord`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ProbeSpacingSpec {
    GaussJacobi,
    Uniform,
}

impl ProbeSpacingSpec {
    /// Every spacing, with its label, in the order the page offers them.
    pub const CHOICES: [(ProbeSpacingSpec, &'static str); 2] =
        [(ProbeSpacingSpec::GaussJacobi, "Gauss-Jacobi"), (ProbeSpacingSpec::Uniform, "uniform")];
}

/// Rotor blade geometry.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorSpec {
    /// Number of blades.
    pub blades: u32,
    /// Tip radius (m).
    pub radius_m: f64,
    /// Radius where the lifting blade starts (m). Required, except with `geometry_table`,
    /// where it defaults to the table's first station (r/R of the first row times R).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub root_cutout_m: Option<f64>,
    /// The blade in the UIUC propeller database's form: rows `[r/R, c/R, β_deg]`, r/R
    /// strictly increasing in (0, 1], the chord c/R as a fraction of the tip radius and β
    /// the absolute blade pitch (deg) against the plane of rotation. Replaces `chord_m` /
    /// `chord_table_m` and the twist fields (which must then be absent); the collective is
    /// then optional, an offset added to every β (`operation.collective_deg`, default 0),
    /// or the pitch it gives at 0.75 R (`operation.collective_075r_deg`). Linear between
    /// rows. The lifting blade starts at `root_cutout_m` (default: the first row; a cutout
    /// inboard of the first row is refused) and ends at R: a table that stops short of the
    /// tip (its last r/R at least 0.9) has its last row's c/R and β held out to the tip.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub geometry_table: Option<Vec<[f64; 3]>>,
    /// Constant chord (m); give this or `chord_table_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chord_m: Option<f64>,
    /// Chord table `[[r_m, chord_m], ...]`, r increasing, linear in between.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chord_table_m: Option<Vec<[f64; 2]>>,
    /// Linear twist (deg/m), negative for nose-down outboard; give this (with
    /// `twist_zero_station_m`) or `twist_table_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twist_deg_per_m: Option<f64>,
    /// Radius of zero twist (m); collective is the pitch there. Default 0.75 R.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twist_zero_station_m: Option<f64>,
    /// Twist table `[[r_m, twist_deg], ...]` relative to the collective.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub twist_table_deg: Option<Vec<[f64; 2]>>,
    /// Pitch (feathering) axis position as a fraction of the chord from the leading edge.
    pub pitch_axis_chord_fraction: f64,
    /// The section airfoil (the same all along the blade).
    pub airfoil: Airfoil,
}

/// Rotor operating condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Operation {
    /// Rotor speed (rev/min).
    pub rpm: f64,
    /// Axial flight speed (m/s), 0 in hover, positive climbing / flying along the thrust.
    pub axial_speed_m_s: f64,
    /// Air density (kg/m³).
    pub air_density_kg_m3: f64,
    /// Speed of sound (m/s), for the Prandtl-Glauert factor and the sections' Mach numbers.
    pub speed_of_sound_m_s: f64,
    /// Dynamic viscosity of the air (Pa s), for the sections' Reynolds numbers `ρVc/μ`
    /// (read by polars by Reynolds number, shown in the spanwise results). Absent: ISA sea
    /// level, [`ISA_SEA_LEVEL_VISCOSITY_PA_S`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dynamic_viscosity_pa_s: Option<f64>,
    /// Collective pitch at the zero-twist station (deg); give this or
    /// `collective_075r_deg`. With `rotor.geometry_table` (absolute β) both are optional
    /// and this one is an offset added to every β (absent: 0, the pitch as tabulated).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collective_deg: Option<f64>,
    /// Collective as the blade pitch at r = 0.75 R (deg), the rotorcraft convention
    /// (θ_0.75 = collective + twist(0.75 R)); give this or `collective_deg`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collective_075r_deg: Option<f64>,
    /// Trim every model to a target (thrust, `C_T`, power or torque) by collective or rpm
    /// (`driver::trim`); absent: run at the collective and rpm given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trim: Option<Trim>,
}

/// A trim: the control `by` is set, per model, so that the mean of the last revolution of
/// `target` is `value`, e.g. `{"target": "thrust_n", "value": 3254, "by": "collective_deg"}`.
/// The case's own collective and rpm are where the search starts.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Trim {
    /// What is held.
    pub target: TrimTarget,
    /// Its value, in the target's unit (N, -, W, N m).
    pub value: f64,
    /// What is moved.
    pub by: TrimControl,
    /// Reached when `|achieved − value| ≤ tolerance |value|` (relative; default
    /// [`DEFAULT_TRIM_TOLERANCE`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Runs at most (each one converged run; default [`DEFAULT_TRIM_ITERATIONS`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_iterations: Option<u32>,
}

/// A trim's relative tolerance when the case gives none: 0.05%, half the 0.1% the runs'
/// own convergence (`convergence_tolerance` 1e-3) moves the mean thrust by.
pub const DEFAULT_TRIM_TOLERANCE: f64 = 5e-4;
/// A trim's runs at most when the case gives none.
pub const DEFAULT_TRIM_ITERATIONS: u32 = 8;

/// What a trim holds: a mean of the last revolution.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimTarget {
    /// Thrust `T` (N).
    ThrustN,
    /// `C_T = T/(ρπR²(ΩR)²)` (rotorcraft convention).
    Ct,
    /// Power `P = QΩ` (W).
    PowerW,
    /// Torque `Q` (N m).
    TorqueNm,
}

impl TrimTarget {
    /// Every target, with its key and what it is (unit), in the order the page offers them.
    pub const CHOICES: [(TrimTarget, &'static str, &'static str); 4] = [
        (TrimTarget::ThrustN, "thrust_n", "thrust T (N)"),
        (TrimTarget::Ct, "ct", "C_T = T/(ρπR²(ΩR)²)"),
        (TrimTarget::PowerW, "power_w", "power P (W)"),
        (TrimTarget::TorqueNm, "torque_nm", "torque Q (N m)"),
    ];

    /// The case's key of the target.
    pub fn key(self) -> &'static str {
        Self::CHOICES.iter().find(|c| c.0 == self).map_or("", |c| c.1)
    }
}

/// What a trim moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TrimControl {
    /// The collective (deg), as the case gives it (`collective_deg` or `collective_075r_deg`).
    CollectiveDeg,
    /// The rotor speed (rev/min).
    Rpm,
}

impl TrimControl {
    /// Every control, with its key and what it is (unit), in the order the page offers them.
    pub const CHOICES: [(TrimControl, &'static str, &'static str); 2] = [
        (TrimControl::CollectiveDeg, "collective_deg", "collective (deg)"),
        (TrimControl::Rpm, "rpm", "rotor speed (rpm)"),
    ];

    /// The case's key of the control.
    pub fn key(self) -> &'static str {
        Self::CHOICES.iter().find(|c| c.0 == self).map_or("", |c| c.1)
    }
}

/// One harmonic of collective pitch: `amplitude sin(per_rev Ω t + phase)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PitchHarmonic {
    /// Amplitude (deg).
    pub amplitude_deg: f64,
    /// Frequency in multiples of the rotor speed (/rev).
    pub per_rev: f64,
    /// Phase (deg).
    #[serde(default)]
    pub phase_deg: f64,
}

/// One harmonic of rigid flapping: tip displacement `tip_amplitude sin(per_rev Ω t + phase)`,
/// proportional to r/R, positive along the thrust.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlapHarmonic {
    /// Tip displacement amplitude (m).
    pub tip_amplitude_m: f64,
    /// Frequency (/rev).
    pub per_rev: f64,
    /// Phase (deg).
    #[serde(default)]
    pub phase_deg: f64,
}

/// Rotor blade motion, the same for every blade (collective).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Motion {
    #[serde(default)]
    pub pitch: Vec<PitchHarmonic>,
    #[serde(default)]
    pub flap: Vec<FlapHarmonic>,
}

impl Motion {
    /// The frequencies (/rev) of the pitch and flap harmonics that move the blade (a
    /// non-zero amplitude), pitch first.
    pub fn moving_per_rev(&self) -> Vec<f64> {
        let pitch = self.pitch.iter().filter(|h| h.amplitude_deg != 0.0).map(|h| h.per_rev);
        pitch.chain(self.flap.iter().filter(|h| h.tip_amplitude_m != 0.0).map(|h| h.per_rev)).collect()
    }
}

/// Numerical settings (rotor and wing).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SolverSettings {
    /// Models to run, e.g. `["usll", "ll"]`.
    pub models: Vec<Model>,
    /// Wake: `"prescribed"` or `"free"`.
    pub wake: WakeKind,
    /// Rotor, prescribed wake: its shape, `"helix"` (default), `"landgrebe"` or
    /// `"kocurek-tangler"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prescribed_wake: Option<PrescribedShape>,
    /// Spanwise sections per blade (wing: across the span).
    pub sections: u32,
    /// Chord probes per section (USLL).
    pub chord_probes: u32,
    /// Lifting surface (`"uvlm"`): chordwise vortex-ring panels per section. Default
    /// [`DEFAULT_CHORDWISE_PANELS`] (the convergence test's choice).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chordwise_panels: Option<u32>,
    /// Probe spacing. Default `"gauss-jacobi"`.
    #[serde(default = "default_probe_spacing")]
    pub probe_spacing: ProbeSpacingSpec,
    /// Rotor: azimuth step (deg). Ignored by wings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub azimuth_step_deg: Option<f64>,
    /// Rotor: revolutions to run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revolutions: Option<f64>,
    /// Rotor: stop once two revolutions in a row have each changed the mean thrust by less
    /// than this fraction of it; `revolutions` is then the most that run. Absent: run
    /// exactly `revolutions`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub convergence_tolerance: Option<f64>,
    /// Rotor: revolutions of wake kept behind each blade.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wake_revolutions: Option<f64>,
    /// Rotor: merge wake rows older than one revolution in growing groups for the induced velocity
    /// on the blades (a long far wake at little cost; see `wake::lattice`). Default true.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub far_wake_coarsening: Option<bool>,
    /// Free wake, rotor: revolutions of wake behind each blade that move with the local
    /// flow; older rows are frozen (they move with the freestream plus the mean axial
    /// velocity of the oldest free row, and stay sources). Default
    /// [`DEFAULT_FREE_WAKE_REVOLUTIONS`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_wake_revolutions: Option<f64>,
    /// Free wake, rotor: `"time-marching"` (the default) or `"relaxation"` (hover and axial
    /// flight, steady or under whole-per-rev harmonics; experimental). See [`FreeWakeMethod`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_wake_method: Option<FreeWakeMethod>,
    /// Free wake, rotor, time marching: roll each row up beyond the near wake (20°) into a
    /// tip vortex and [`crate::wake::model::ROOT_BANDS`] inboard band vortices
    /// (`wake::model::FreeWake`'s docs, *The rolled-up far wake*); `false` keeps the full
    /// lattice (the reference). Default [`DEFAULT_FREE_WAKE_ROLL_UP`] (`true`, since session 19). The
    /// relaxation always rolls up.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_wake_roll_up: Option<bool>,
    /// Free wake, wing: rows that move with the local flow (default: all).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_wake_rows: Option<u32>,
    /// Free wake: steps between two evaluations of the induced velocity at the free wake's
    /// nodes (its separate wake time step, as OpenFAST OLAF's `DTfvw`; the nodes move at the
    /// Adams-Bashforth rate of the last two evaluations in between; see
    /// `wake::model::FreeWake`). 1: every step. Default: a rotor every
    /// [`DEFAULT_FREE_WAKE_UPDATE_DEG`] of azimuth (at least every step), a wing every step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub free_wake_update_steps: Option<u32>,
    /// Free wake: the tree code's opening angle θ (a cluster of radius ρ at distance r is
    /// taken by its expansion when ρ < θ r; smaller is more accurate, 0 sums every filament
    /// directly). Default [`DEFAULT_TREE_THETA`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tree_theta: Option<f64>,
    /// Wing: time step (s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_step_s: Option<f64>,
    /// Wing: number of steps.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<u32>,
    /// Wing: wake rows kept (default: all).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wake_rows: Option<u32>,
    /// Normalized change in bound circulation at which a step's iteration stops.
    pub tolerance: f64,
    /// Iteration limit per step. Default 50.
    #[serde(default = "default_max_iterations")]
    pub max_iterations: u32,
    /// Prandtl-Glauert factor on the circulatory lift.
    pub compressibility: bool,
    /// Vortex core model. Default `"vatistas"`.
    #[serde(default = "default_core_model")]
    pub core_model: CoreModel,
    /// Vortex core radius at release, `r₀`, as a fraction of the local chord (a trailed
    /// filament: the chord at its span node, the mean of the two sections beside it; a shed
    /// or bound one: its section's chord). Default 0.1.
    #[serde(default = "default_core_radius")]
    pub core_radius_chords: f64,
    /// Core growth with age, the turbulent-viscosity factor `δ` of the Lamb-Oseen / Squire
    /// law `r_c² = r₀² + 4 α δ ν t` (`α` = 1.25643; Bhagwat & Leishman 2002). 0: every core
    /// keeps `r₀`. Default 100, OpenFAST OLAF's default `CoreSpreadEddyVisc` (its theory
    /// guide: typically between 1 and 1000).
    #[serde(default = "default_core_growth_delta")]
    pub core_growth_delta: f64,
    /// Kinematic viscosity of the air for the core growth (m²/s). Default 1.4607e-5, ISA sea
    /// level (μ = 1.7894e-5 Pa s over ρ = 1.225 kg/m³).
    #[serde(default = "default_kinematic_viscosity")]
    pub kinematic_viscosity_m2_s: f64,
}

/// The lifting surface's default chordwise panels: unsteady loads within 2% of 16 panels
/// (`tests/uvlm_convergence.rs`). Equal to `solver::DEFAULT_CHORDWISE_PANELS`.
pub const DEFAULT_CHORDWISE_PANELS: u32 = 8;

/// The free wake's default free length (revolutions): the README's free-wake study.
pub const DEFAULT_FREE_WAKE_REVOLUTIONS: f64 = 3.0;
/// A rotor's free wake re-evaluates its velocities every this many degrees of azimuth by
/// default (`solver.free_wake_update_steps`): the README's free-wake study.
pub const DEFAULT_FREE_WAKE_UPDATE_DEG: f64 = 5.0;
/// The tree code's default opening angle: the README's free-wake study.
pub const DEFAULT_TREE_THETA: f64 = 0.25;
/// A rotor's time-marched free wake rolls each row up past its near wake unless a case
/// says `solver.free_wake_roll_up: false` (README, *The rolled-up time-marched free wake*;
/// the full lattice stays the reference). Since session 19.
pub const DEFAULT_FREE_WAKE_ROLL_UP: bool = true;
/// Far-wake coarsening (`solver.far_wake_coarsening`) is on unless a case turns it off.
pub const DEFAULT_FAR_WAKE_COARSENING: bool = true;
/// A wing's free wake re-evaluates its velocities every step by default.
pub const DEFAULT_WING_FREE_WAKE_UPDATE_STEPS: u32 = 1;
/// The zero-twist station's default, as a fraction of the radius (`rotor.twist_zero_station_m`).
pub const DEFAULT_TWIST_ZERO_STATION_R: f64 = 0.75;
/// The station of the rotorcraft convention's collective `θ₀.₇₅`, as a fraction of the radius.
pub const COLLECTIVE_STATION_R: f64 = 0.75;

fn default_probe_spacing() -> ProbeSpacingSpec {
    ProbeSpacingSpec::GaussJacobi
}
fn default_max_iterations() -> u32 {
    50
}
fn default_core_model() -> CoreModel {
    CoreModel::Vatistas
}
fn default_core_radius() -> f64 {
    0.1
}
/// OpenFAST OLAF's default core-spreading eddy-viscosity factor `δ` (`CoreSpreadEddyVisc`).
pub const DEFAULT_CORE_GROWTH_DELTA: f64 = 100.0;
/// ISA sea-level kinematic viscosity (m²/s): 1.7894e-5 Pa s / 1.225 kg/m³.
pub const ISA_SEA_LEVEL_KINEMATIC_VISCOSITY: f64 = 1.7894e-5 / 1.225;
fn default_core_growth_delta() -> f64 {
    DEFAULT_CORE_GROWTH_DELTA
}
fn default_kinematic_viscosity() -> f64 {
    ISA_SEA_LEVEL_KINEMATIC_VISCOSITY
}

/// A rotor case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RotorCase {
    pub schema_version: u32,
    pub name: String,
    pub rotor: RotorSpec,
    pub operation: Operation,
    #[serde(default)]
    pub motion: Motion,
    pub solver: SolverSettings,
}

/// Wing planform.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Planform {
    Rectangular,
    Elliptic,
}

impl Planform {
    /// Every planform, with its label, in the order the page offers them.
    pub const CHOICES: [(Planform, &'static str); 2] =
        [(Planform::Rectangular, "rectangular"), (Planform::Elliptic, "elliptic")];
}

/// Fixed-wing geometry. The wing spans y ∈ [−span/2, span/2], the freestream is along +x.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingSpec {
    /// Span (m).
    pub span_m: f64,
    /// Root chord (m); the chord of a rectangular wing.
    pub root_chord_m: f64,
    /// Planform (ignored when `chord_table_m` is given).
    pub planform: Planform,
    /// Optional chord table `[[y_m, chord_m], ...]` over y ∈ [0, span/2] (symmetric).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub chord_table_m: Option<Vec<[f64; 2]>>,
    /// Pitch axis as a fraction of the chord from the leading edge. Default 0.25.
    #[serde(default = "default_quarter")]
    pub pitch_axis_chord_fraction: f64,
}

fn default_quarter() -> f64 {
    0.25
}

/// Wing operating condition.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingOperation {
    /// Freestream speed (m/s).
    pub freestream_m_s: f64,
    /// Angle of attack (deg).
    pub alpha_deg: f64,
    /// Air density (kg/m³). Default 1.225.
    #[serde(default = "default_rho")]
    pub air_density_kg_m3: f64,
}

fn default_rho() -> f64 {
    1.225
}

/// Harmonic heave `amplitude sin(2π f t + phase)`, positive up.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HeaveHarmonic {
    /// Amplitude (m).
    pub amplitude_m: f64,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Phase (deg).
    #[serde(default)]
    pub phase_deg: f64,
}

/// Harmonic pitch `amplitude sin(2π f t + phase)` about the pitch axis, nose up.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingPitchHarmonic {
    /// Amplitude (deg).
    pub amplitude_deg: f64,
    /// Frequency (Hz).
    pub frequency_hz: f64,
    /// Phase (deg).
    #[serde(default)]
    pub phase_deg: f64,
}

/// Wing motion.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingMotion {
    #[serde(default)]
    pub heave: Vec<HeaveHarmonic>,
    #[serde(default)]
    pub pitch: Vec<WingPitchHarmonic>,
}

/// A fixed-wing case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WingCase {
    pub schema_version: u32,
    pub name: String,
    pub wing: WingSpec,
    pub operation: WingOperation,
    #[serde(default)]
    pub motion: WingMotion,
    pub solver: SolverSettings,
}
