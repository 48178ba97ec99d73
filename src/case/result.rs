//! The result file: what a run produces, for the command line, the web page and tests.
//! Field names carry their units; arrays are one entry per time step unless said.
//!
//! Null: a result holds `null` in the two fields of [`NULL_FIELDS`] only, both in a rotor
//! model's [`Convergence`] (`last_relative_change`: fewer than two analysis windows ran (two
//! revolutions, unless `window_revolutions` says more), so there is nothing to compare; `tolerance`: the case gives no `convergence_tolerance`, a
//! fixed number of revolutions), and `ullt run --help` says the same. Every other optional
//! field (`figure_of_merit`, `efficiency`, `span_mean_last_rev`, `wake_shape_ct`,
//! `wake_relaxation_rms_r`, `error`)
//! is left out when it has no value, and `convergence.window_revolutions` when it is 1. A NaN or an infinity never appears: validation refuses
//! the cases that would make one (the fuzz test `case_fuzz` checks both on the runs it makes).

/// The fields of a result that may be `null`, by their key within a rotor model's result,
/// with what `null` means there (the module docs).
pub const NULL_FIELDS: [(&str, &str); 2] = [
    ("convergence.last_relative_change", "fewer than two analysis windows (revolutions) ran: nothing to compare"),
    ("convergence.tolerance", "the case gives no convergence_tolerance: a fixed number of revolutions"),
];

use super::schema::Case;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// Means over the analysis window (rotor): the last whole period of the motion, one
/// revolution when every harmonic is a whole number per revolution (see
/// [`Convergence::window_revolutions`]).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RevolutionMeans {
    pub thrust_n: f64,
    pub torque_nm: f64,
    pub power_w: f64,
}

/// The last revolution's means as coefficients, in the rotorcraft and the propeller
/// conventions (easy to mix up: each field says which). `A = πR²` the disk area, `ΩR` the
/// tip speed, `n = Ω/2π` (rev/s), `D = 2R`, `V∞` the axial speed; `definitions` repeats
/// every formula in the file itself.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Coefficients {
    /// Rotorcraft: `C_T = T / (ρ A (ΩR)²)`.
    pub ct: f64,
    /// Rotorcraft: `C_Q = Q / (ρ A (ΩR)² R)`.
    pub cq: f64,
    /// Rotorcraft: `C_P = P / (ρ A (ΩR)³)` (equal to `C_Q`, since `P = Ω Q`).
    pub cp: f64,
    /// Solidity `σ = N_b c̄ / (π R)`, `c̄` the chord averaged over the lifting span
    /// (root cutout to tip); `N_b c / (π R)` for a constant chord.
    pub solidity: f64,
    /// Blade loading `C_T / σ`.
    pub ct_over_solidity: f64,
    /// Figure of merit in hover, `FM = C_T^{3/2} / (√2 C_P)`: the ideal (momentum-theory)
    /// power over the power; absent in axial flight (`V∞ ≠ 0`) or without positive thrust
    /// and power (left out then, never `null`: see the module docs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub figure_of_merit: Option<f64>,
    /// Propeller: advance ratio `J = V∞ / (n D)`.
    pub advance_ratio_j: f64,
    /// Propeller: `C_T = T / (ρ n² D⁴)`.
    pub ct_propeller: f64,
    /// Propeller: `C_P = P / (ρ n³ D⁵)`.
    pub cp_propeller: f64,
    /// Propeller efficiency in axial flight, `η = J C_T / C_P = T V∞ / P`; absent in hover
    /// and without positive thrust and power (a windmilling rotor).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub efficiency: Option<f64>,
    /// The collective as the blade pitch at r = 0.75 R (deg), without harmonics.
    pub collective_075r_deg: f64,
    /// Each field's formula, as text.
    #[serde(default)]
    pub definitions: BTreeMap<String, String>,
}

/// First harmonic of the thrust over the last revolution at one excitation frequency:
/// `T(ψ) ≈ mean + amplitude sin(per_rev ψ + phase)`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Harmonic {
    /// Frequency (/rev).
    pub per_rev: f64,
    /// Amplitude (N).
    pub thrust_amplitude_n: f64,
    /// Phase (deg) of the sine, comparable with the excitation's `phase_deg`.
    pub thrust_phase_deg: f64,
}

/// How far a rotor run got toward a periodic state: at each revolution's end, the mean
/// thrust over the analysis window against the one a revolution before.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Convergence {
    /// Revolutions run.
    pub revolutions_run: f64,
    /// `|T̄_last − T̄_previous| / |T̄_last|`, the window's mean thrust at the last
    /// revolution's end against the one a revolution before; null before two windows.
    pub last_relative_change: Option<f64>,
    /// The case's `convergence_tolerance` (null: a fixed number of revolutions).
    pub tolerance: Option<f64>,
    /// True when the last two revolutions each changed the window's mean thrust by less than the
    /// tolerance (with no tolerance: `DEFAULT_CONVERGENCE_TOLERANCE`, the presets' 1e-3, so
    /// that a fixed-length run still says where it stands).
    pub converged: bool,
    /// Revolutions in the analysis window of the means, harmonics, spanwise averages and
    /// this test: the period of the motion, the smallest whole number of revolutions
    /// holding a whole number of periods of every harmonic (2 for 1.5/rev), at most
    /// `driver::MAX_WINDOW_REVOLUTIONS`; 1 when no harmonic asks for more (then absent
    /// from the file).
    #[serde(default = "one_revolution", skip_serializing_if = "is_one_revolution")]
    pub window_revolutions: u32,
    /// A steady rotor's lifting lines on a prescribed wake start at their solved fixed
    /// point (`driver::steady`): the layings of the wake its solve took (absent where the
    /// run started from the blade-element estimate).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub solved_start_layings: Option<u32>,
}

impl Default for Convergence {
    fn default() -> Self {
        Self {
            revolutions_run: 0.0,
            last_relative_change: None,
            tolerance: None,
            converged: false,
            window_revolutions: 1,
            solved_start_layings: None,
        }
    }
}

fn one_revolution() -> u32 {
    1
}

fn is_one_revolution(n: &u32) -> bool {
    *n == 1
}

/// Spanwise results averaged over the analysis window (rotor; the last revolution unless
/// [`Convergence::window_revolutions`] says more), one entry per section.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SpanMeans {
    /// Section centres as r/R.
    pub r_over_radius: Vec<f64>,
    /// Each section's Reynolds number `ρVc/μ` (`V` the undisturbed relative speed
    /// `√((Ωr)² + V∞²)`, `c` the chord, `μ` `operation.dynamic_viscosity_pa_s`): the number
    /// its polar was taken at with polars by Reynolds number.
    #[serde(default)]
    pub reynolds_number: Vec<f64>,
    /// Bound circulation (m²/s).
    pub circulation_m2_s: Vec<f64>,
    /// Sectional lift (N/m).
    pub lift_n_per_m: Vec<f64>,
    /// Induced angle (deg, positive for downwash).
    pub induced_angle_deg: Vec<f64>,
    /// Induced inflow through the disk (m/s, positive down the thrust): the lifting lines'
    /// induced velocity normal to the section `ε V(r)` projected on the axis (`cos φ₀`);
    /// BEMT's annulus inflow `v`.
    pub induced_inflow_m_s: Vec<f64>,
    /// Thrust per unit radius of all blades, `dT/dr` (N/m): summed with the sections'
    /// widths, the window's mean thrust.
    #[serde(default)]
    pub thrust_n_per_m: Vec<f64>,
    /// Torque per unit radius of all blades, `dQ/dr` (N m/m; profile drag included): summed
    /// with the sections' widths, the window's mean torque.
    #[serde(default)]
    pub torque_nm_per_m: Vec<f64>,
    /// The same quantities at up to 36 azimuths of the last revolution (every step, or
    /// every few steps when a revolution has more than 36).
    #[serde(default)]
    pub at_azimuth: Vec<SpanSample>,
}

/// Spanwise loads at one azimuth of the analysis window (see [`SpanMeans`]).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct SpanSample {
    /// Blade 1's azimuth (deg, 0–360).
    pub azimuth_deg: f64,
    /// Time (s).
    pub time_s: f64,
    pub circulation_m2_s: Vec<f64>,
    pub lift_n_per_m: Vec<f64>,
    pub induced_angle_deg: Vec<f64>,
    pub induced_inflow_m_s: Vec<f64>,
    #[serde(default)]
    pub thrust_n_per_m: Vec<f64>,
    #[serde(default)]
    pub torque_nm_per_m: Vec<f64>,
}

/// One model's rotor result.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RotorModelResult {
    /// Time at the end of each step (s).
    pub time_s: Vec<f64>,
    /// Azimuth of blade 1 at the end of each step (deg, unwrapped).
    pub azimuth_deg: Vec<f64>,
    /// Total thrust, all blades (N).
    pub thrust_n: Vec<f64>,
    /// Total aerodynamic torque, all blades (N m); includes profile drag.
    pub torque_nm: Vec<f64>,
    /// Total power `Ω Q` (W).
    pub power_w: Vec<f64>,
    /// Blade count, so per-blade loads are `thrust_n / blades` (every blade moves alike).
    pub blades: u32,
    /// Means over the analysis window (the last revolution unless
    /// `convergence.window_revolutions` says more).
    pub mean_last_rev: RevolutionMeans,
    /// The means of the last revolution as coefficients (both conventions); boxed to keep
    /// the result enum's variants of a size.
    #[serde(default)]
    pub coefficients: Box<Coefficients>,
    /// The thrust's harmonic at each excitation frequency over the analysis window (whole
    /// periods of the motion: the plain projection; where none fits, a least-squares fit
    /// of mean, sine and cosine over the last revolution).
    pub harmonics: Vec<Harmonic>,
    /// Section centres (m).
    pub r_m: Vec<f64>,
    /// Bound circulation at the last step (m²/s).
    pub circulation_m2_s: Vec<f64>,
    /// Sectional lift at the last step (N/m).
    pub lift_n_per_m: Vec<f64>,
    /// Induced inflow angle at the last step (deg, positive for downwash).
    pub induced_angle_deg: Vec<f64>,
    /// The spanwise results averaged over the analysis window (absent before one).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub span_mean_last_rev: Option<Box<SpanMeans>>,
    /// Momentum-theory inflow used by the prescribed wake at the last step (m/s); for BEMT
    /// the area-weighted mean axial induced velocity over the annuli.
    pub wake_inflow_m_s: f64,
    /// A semi-empirical prescribed wake (`solver.prescribed_wake` `"landgrebe"`,
    /// `"kocurek-tangler"`): the thrust
    /// coefficient `T/(ρπR²(ΩR)²)` it was laid with, the start estimate then one per
    /// revolution (each the mean of the revolution before); absent for the helix (boxed,
    /// as `coefficients`, to keep the result enum's variants of a size).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wake_shape_ct: Option<Box<Vec<f64>>>,
    /// The relaxed free wake (`solver.free_wake_method` `"relaxation"`): the RMS move of its
    /// free nodes per relaxation, over the radius, oldest first (converged below 1e-4);
    /// absent for every other wake.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wake_relaxation_rms_r: Option<Box<Vec<f64>>>,
    /// The relaxed free wake's relaxations per update of the loads (the run stops once
    /// every move of the last update is below 1e-4 and the thrust has settled); absent for
    /// every other wake.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wake_relaxations_per_update: Option<u32>,
    /// The closest pass of another blade's tip vortex to the lifting line at the last step
    /// (lifting lines on a rotor of two or more blades; absent otherwise). Nearer than
    /// about a chord a lifting line would answer it twice as strongly as a surface does;
    /// the lines take the other blades' wake through the lifting-surface filter
    /// (`solver/near_vortex.rs`; README, *Hover wakes*), so within a chord the answer is
    /// that filter's (Weissinger's) and the vortex core's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closest_vortex_pass: Option<Box<VortexPass>>,
    /// Where the wake splits its tip vortex from the inboard vorticity and what the tip
    /// vortex carries (a semi-empirical shape, the relaxed or the rolled-up free wake;
    /// absent for the helix, the full lattice and BEMT).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tip_vortex: Option<Box<TipVortex>>,
    /// Revolution-to-revolution change of the mean thrust at the end of the run (boxed, as
    /// `coefficients`).
    pub convergence: Box<Convergence>,
    /// A trimmed run (`operation.trim`): what was reached and how; this entry is the run at
    /// the trimmed control (absent for a run without a trim).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trim: Option<Box<TrimOutcome>>,
}

/// How a model's trim went (`driver::trim`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrimOutcome {
    /// The case's target key (`thrust_n`, `ct`, `power_w`, `torque_nm`).
    pub target: String,
    /// The value asked for, in the target's unit.
    pub value: f64,
    /// The control moved (`collective_deg`, `rpm`).
    pub by: String,
    /// The control's trimmed value (deg or rpm; a collective in the case's convention,
    /// `collective_deg` or `collective_075r_deg`): the value of this entry's run.
    pub control: f64,
    /// The target's value of this entry's run (the mean of its last revolution).
    pub achieved: f64,
    /// `(achieved − value)/|value|`.
    pub residual: f64,
    /// The relative tolerance it was held to.
    pub tolerance: f64,
    /// True when `|residual| ≤ tolerance`.
    pub reached: bool,
    /// Converged runs made (each one evaluation of the target).
    pub iterations: u32,
    /// Every run's `[control, achieved]`, in order.
    pub history: Vec<[f64; 2]>,
    /// Why the trim stopped short (out of reach, out of runs); absent when reached.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
}

/// Where another blade's tip vortex passes closest to a rotor's lifting line.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct VortexPass {
    /// The least distance (m) from a section's lifting-line point to the tip vortex.
    pub distance_m: f64,
    /// The same over that section's chord.
    pub distance_chords: f64,
    /// The radius (m) of that section's centre.
    pub r_m: f64,
    /// Whose tip vortex: the blade `blade` places ahead of blade 0 in the images' order
    /// (1: the next).
    pub blade: u32,
    /// The wake age (deg) of the vortex where it passes.
    pub wake_age_deg: f64,
}

/// The split of a rotor's wake into its tip vortex and the inboard vorticity
/// (`wake::model::LandgrebeRotor::peak_section`: the peak of the rotor's BEMT loading, held
/// for the run).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TipVortex {
    /// The split section (0-based from the root): the trailed vorticity outboard of it rolls
    /// into the tip vortex.
    pub split_section: u32,
    /// How far the split lies toward the next section (0 to 1; a semi-empirical shape's
    /// fractional split, `wake::model::SemiEmpiricalShape::share`; 0 for the free wakes):
    /// that share of the trailed vorticity between the two sections rides the inboard
    /// sheet, and the radius and circulation below are interpolated by it.
    #[serde(default)]
    pub split_share: f64,
    /// The radius (m) of the split: the split section's centre, toward the next one's by
    /// the share.
    pub split_r_m: f64,
    /// The bound circulation at the split at the last step (m²/s): what the tip vortex
    /// carries (the circulation falls from it to zero at the tip).
    pub circulation_m2_s: f64,
}

/// One model's wing result.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WingModelResult {
    /// Time at the end of each step (s).
    pub time_s: Vec<f64>,
    /// Total lift (N).
    pub lift_n: Vec<f64>,
    /// Lift coefficient `L / (½ ρ U² S)`.
    pub cl: Vec<f64>,
    /// Mean lift coefficient over the last quarter of the run.
    pub mean_cl_last_quarter: f64,
    /// Section centres (m).
    pub y_m: Vec<f64>,
    /// Bound circulation at the last step (m²/s).
    pub circulation_m2_s: Vec<f64>,
    /// Sectional lift at the last step (N/m).
    pub lift_n_per_m: Vec<f64>,
}

/// A model's result, by kind of case.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum ModelResult {
    Rotor(RotorModelResult),
    Wing(WingModelResult),
}

/// Run statistics.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Stats {
    /// Wall-clock time of the whole run (s), measured by the caller.
    pub wall_time_s: f64,
    /// Time steps run (per model).
    pub steps: u64,
    /// Wake segments at the end (per model, largest).
    pub wake_segments: u64,
}

/// The result file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RunResult {
    pub schema_version: u32,
    pub engine_version: String,
    /// The case exactly as run.
    pub case: Case,
    /// Results per model key (`"usll"`, `"ll"`).
    pub models: BTreeMap<String, ModelResult>,
    pub stats: Stats,
    /// Set when a model stopped early (diverged or did not converge); the histories hold
    /// what was computed up to then.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
}
