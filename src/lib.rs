//! # ullt — an unsteady lifting-line calculator for rotors in hover and axial flight
//!
//! This crate implements the unsteady lifting-line model (USLL) of Frassoldati, Bernardini
//! and Gennaretti, *An innovative lifting-line model for proprotors in axial flight*
//! (the "seed" paper), beside a classic lifting line (LL) that runs on the same wake.
//!
//! The method in one page:
//!
//! 1. **Sections** ([`section`]): every blade section is a 2D thin airfoil. Its downwash,
//!    sampled at chord probes, gives the 3/4-chord-weighted downwash `Q` (seed Eq. 10–11)
//!    and the apparent-mass integral. Theodorsen's lift deficiency `C(k)` in rational form
//!    (seed Eq. 12) turns `Q` into the circulatory lift; the unsteady Kutta-Joukowski
//!    transfer function `H(k)` (seed Eq. 20–22) turns that lift into bound circulation.
//!    Both are state-space models in the section's own time `τ = t V / b`.
//! 2. **Wake** ([`wake`]): a vortex lattice of trailed and shed filaments, released every
//!    step from the blades' trailing edges and moved by a wake model (a prescribed helix
//!    or the free wake); regularized Biot-Savart kernels give the induced velocity.
//! 3. **Solver** ([`solver`]): the time step of seed Fig. 1 — induced velocity of the old
//!    wake, sectional loads, bound circulation, new wake row, correction, repeat — for a
//!    fixed wing ([`wing`]) or a rotor ([`rotor`]), with USLL and LL behind one interface.
//!
//! ## Layers
//!
//! Each layer uses only those above it in this list (below it in the stack); none imports
//! a higher one:
//!
//! 1. [`section`] — 2D sectional theory; [`wake`] — kernels, lattice, wake models;
//!    [`motion`] — harmonic motions and spanwise tables (plain numbers).
//! 2. [`solver`] — the seed Fig. 1 step, generic over a [`solver::LiftingSystem`], a
//!    [`solver::SectionModel`] and a [`wake::model::WakeModel`].
//! 3. [`rotor`], [`wing`] — geometry and kinematics; they implement `LiftingSystem`.
//! 4. [`case`] — the JSON file contract (schema, validation, presets, result files); it
//!    knows no engine types (it maps its own enums) and uses only `section::mean_line`,
//!    to accept exactly the mean-line names the section model reads.
//! 5. [`driver`] — case → setup → solver → result: the one place that knows both the
//!    file contract and the engine.
//! 6. [`cli`] (the `ullt` command line) and `wasm` (the browser binding): I/O only.
//!
//! Units are SI and angles radians inside the engine; degrees, rpm and knots appear only in
//! case files, converted once in [`driver::setup`].

pub mod case;
pub mod cli;
pub mod driver;
pub mod motion;
pub mod rotor;
pub mod section;
pub mod solver;
pub mod wake;
pub mod wing;

#[cfg(target_arch = "wasm32")]
pub mod wasm;

/// The engine version, as written into every result file.
pub const ENGINE_VERSION: &str = env!("CARGO_PKG_VERSION");
