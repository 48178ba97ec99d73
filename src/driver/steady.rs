//! A steady rotor started at its fixed point: the lifting lines' steady state on the
//! prescribed wake, with the wake laid where that state's thrust lays it.
//!
//! A rotor in steady hover or axial flight (no pitch or flap harmonics) on a prescribed
//! wake settles, when it settles, where two fixed points meet:
//!
//! * the blades' steady state on the wake as laid (`Solver::steady_state`, solved at once:
//!   every kept row carries the bound circulation, see `solver/step/steady.rs`), and
//! * the wake laid by that state's thrust `T`: the helix descends at the momentum inflow
//!   `v = m(T)` ([`momentum_inflow`]), a semi-empirical shape is laid at the `C_T` of that
//!   inflow (the wake's start inflow `v` stands for the thrust `2ρA v (v + V∞)`, the `C_T`
//!   its shape is laid at, [`setup::rotor_wake_at`]).
//!
//! The second is one equation in one unknown, `g(v) = m(T(v)) − v = 0`, each `T(v)` a wake
//! laid at `v` and the blades solved on it. The time march iterates it by substitution,
//! one revolution a step, which rings where `|dm(T)/dv| > 1` (`bo105-hover` at 0° and 1°
//! collective ran to the 30-revolution cap). Here it is solved by the secant method from
//! the run's start estimate, to [`INFLOW_TOLERANCE`] of the tip speed, in at most
//! [`MAX_LAYINGS`] layings. Every laying is exact (no kept rows from older layings), so the
//! secant sees a function, not a drifting history.
//!
//! The first step, before two layings give a secant, is the substitution's (`v + g`, the
//! slope `g' = −1` of a wake that does not answer), or, where a neighbouring converged run
//! hands on its last secant slope (`driver::continuation`: the previous point of a sweep,
//! the previous iterate of a trim), Newton's step on that slope, `v − g / g'`. The
//! neighbour's slope is not this point's, so only the first step takes it; the secant
//! goes on from the two layings as before. On `bo105-hover`'s 1° collective sweep it saves
//! a laying at most points (see `SteadyStart::slope`, the test `steady_start`).
//!
//! The run then starts developed at the solution (`Solver::start_steady` at its `Q`, the
//! wake at its inflow) and marches as any run: its revolutions check the fixed point (a
//! march from it stays there to rounding) and give the histories. Where the solve finds
//! nothing (a laying whose thrust is not finite, a steady equation Newton cannot solve, no
//! convergence in [`MAX_LAYINGS`]) the run starts from the estimate as before.
//!
//! The lifting surface is started the same way ([`surface_steady_start`]): its rings'
//! steady state on a wake as laid is one linear solve (`Uvlm::steady_state`), inside the
//! same outer iteration (`solve_inflow`).

use super::setup;
use crate::case::{RotorCase, WakeKind};
use crate::rotor::Rotor;
use crate::solver::{Numerics, SectionModel, Solver, SteadyState, Uvlm};
use crate::wake::model::{momentum_inflow, HELD};

/// The outer iteration stops when a laying's inflow `v` and its thrust's momentum inflow
/// differ by less than this fraction of `v` (plus [`INFLOW_FLOOR`] of the tip speed, for
/// an inflow near 0): a quarter of [`HELD`], so that the march from the solution (whose
/// thrust is the solution's) moves the helix's inflow by under `HELD / 4` of itself and a
/// semi-empirical shape's `C_T` (`∝ v (v + V∞)`) by under `HELD / 2`, and the wake is
/// held.
pub const INFLOW_TOLERANCE: f64 = HELD / 4.0;

/// The outer iteration's absolute floor, a fraction of the tip speed (see
/// [`INFLOW_TOLERANCE`]).
pub const INFLOW_FLOOR: f64 = 1e-12;

/// The most layings the outer iteration takes before it gives up (the run then starts
/// from the estimate). The secant takes 3 to 6 on the presets and the hover validation
/// rotors; the cost model prices every one (`driver::cost`).
pub const MAX_LAYINGS: usize = 12;

/// True where a rotor run's lifting lines (and lifting surface) start at their solved
/// steady state: a prescribed wake and no pitch or flap harmonics (every step of the
/// settled run the same).
pub fn applies(case: &RotorCase) -> bool {
    case.solver.wake == WakeKind::Prescribed && setup::excitation_per_rev(case).is_empty()
}

/// Where a steady rotor's run starts: the solved inflow and state.
#[derive(Clone, Debug, PartialEq)]
pub struct SteadyStart {
    /// The wake's inflow (m/s): the momentum inflow of [`Self::state`]'s thrust.
    pub inflow: f64,
    /// The blades' steady state on the wake laid at [`Self::inflow`].
    pub state: SteadyState,
    /// Layings the outer iteration took.
    pub layings: usize,
    /// `g'(v)`, the secant slope of the last two layings (dimensionless), or the slope the
    /// iteration started with where the first laying was the solution; `None` where
    /// neither is known. What a converged run hands on for the next one's first step.
    pub slope: Option<f64>,
}

/// The steady start of `model` on `rotor` (of `case`, stepped with `num`, `steps_per_rev`
/// steps a revolution) from the estimate `(v, q)`: the inflow (m/s) and every section's
/// `Q` (rad), and a neighbour's slope `g'` for the first step (`None`: the substitution's,
/// see the module docs). Returns the solver of the last laying, started at its steady
/// state, and the start; `None` where the solve finds nothing.
pub fn steady_start(
    case: &RotorCase,
    rotor: &Rotor,
    model: SectionModel,
    num: &Numerics,
    steps_per_rev: usize,
    (v, q): (f64, Vec<f64>),
    slope: Option<f64>,
) -> Option<(Solver<Rotor>, SteadyStart)> {
    solve_inflow(rotor, (v, q), slope, |v, q| {
        let wake = setup::rotor_wake_at(case, rotor, steps_per_rev, v);
        let mut solver = Solver::new(rotor.clone(), model, num.clone(), rotor.rho, wake);
        let state = solver.steady_state(q).ok().flatten()?;
        let next = state.q.clone();
        Some((solver, state, next))
    })
}

/// [`steady_start`] for the lifting surface of `panels` chordwise panels
/// ([`Uvlm::steady_state`]: its rings' steady state on the wake as laid, one linear solve),
/// from the inflow `v` and every section's circulation `gamma` (m²/s) of the estimate.
pub fn surface_steady_start(
    case: &RotorCase,
    rotor: &Rotor,
    panels: usize,
    num: &Numerics,
    steps_per_rev: usize,
    (v, gamma): (f64, Vec<f64>),
    slope: Option<f64>,
) -> Option<(Uvlm<Rotor>, SteadyStart)> {
    solve_inflow(rotor, (v, gamma), slope, |v, gamma| {
        let wake = setup::rotor_wake_at(case, rotor, steps_per_rev, v);
        let mut surface = Uvlm::new(rotor.clone(), panels, num.clone(), rotor.rho, wake).ok()?;
        let axial_force = surface.steady_state(gamma)?;
        let g = surface.gamma();
        let state = SteadyState { q: Vec::new(), gamma: g.clone(), axial_force, iterations: 0 };
        Some((surface, state, g))
    })
}

/// The outer iteration of the module docs on `m(T(v)) = v`, each laying by `laid(v, start)`:
/// the engine on the wake laid at `v`, its steady state, and the start of the next laying.
fn solve_inflow<E>(
    rotor: &Rotor,
    (v, start): (f64, Vec<f64>),
    slope: Option<f64>,
    laid: impl Fn(f64, &[f64]) -> Option<(E, SteadyState, Vec<f64>)>,
) -> Option<(E, SteadyStart)> {
    let floor = INFLOW_FLOOR * rotor.omega.abs() * rotor.radius;
    let residual = |v: f64, state: &SteadyState| {
        let m = momentum_inflow(state.axial_force, rotor.rho, rotor.disk_area(), rotor.axial_speed);
        m - v
    };
    let first = slope.filter(|s| s.is_finite() && *s != 0.0);
    let (mut v0, mut q) = (v, start);
    let mut v1 = v0;
    let mut g0 = 0.0;
    for layings in 1..=MAX_LAYINGS {
        let (engine, state, next) = laid(v1, &q)?;
        let g1 = residual(v1, &state);
        if !g1.is_finite() {
            return None;
        }
        let secant = layings > 1 && g1 != g0;
        if g1.abs() <= INFLOW_TOLERANCE * v1.abs() + floor {
            let slope = if secant { Some((g1 - g0) / (v1 - v0)).filter(|s| s.is_finite()) } else { first };
            return Some((engine, SteadyStart { inflow: v1, state, layings, slope }));
        }
        // Newton's step on the neighbour's slope or the substitution's first, then the
        // secant's.
        let step = match first {
            _ if secant => -g1 * (v1 - v0) / (g1 - g0),
            Some(s) if layings == 1 => -g1 / s,
            _ => g1,
        };
        (v0, g0, q) = (v1, g1, next);
        v1 += step;
        if !v1.is_finite() {
            return None;
        }
    }
    None
}
