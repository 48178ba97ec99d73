//! Which engine runs a case's model, and building it: the one place in the driver that
//! turns a [`Model`] into engine types. The run ([`super::Simulation`]) then steps it
//! through [`Stepper`], and the cost model prices it by [`Engine`].
//!
//! * [`Engine::LiftingLine`]: the time-marching solver of seed Fig. 1 with a sectional
//!   model (USLL, LL), on a rotor or a wing, on the wake lattice;
//! * [`Engine::Surface`]: the unsteady vortex-lattice lifting surface (UVLM) on the same
//!   wake lattice and wake models;
//! * [`Engine::BladeElementMomentum`]: BEMT, each step solved on its own, no wake (rotors
//!   only).
//!
//! A rotor run starts developed ([`Start::Developed`]: the blade-element state with the
//! momentum inflow and the whole kept wake already on its helix, `Solver::start_steady`)
//! or impulsively; a wing always starts impulsively.

use super::continuation::Continuation;
use super::setup;
use super::steady;
use super::stepper::Stepper;
use crate::case::{Model, RotorCase, WingCase};
use crate::rotor::bemt::{Bemt, BemtOptions};
use crate::rotor::Rotor;
use crate::solver::{LiftingSystem, SectionModel, Solver, Uvlm};
use crate::wake::lattice::Merging;

/// The engine a model runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Engine {
    /// The lifting-line solver with this sectional model.
    LiftingLine(SectionModel),
    /// The lifting surface.
    Surface,
    /// Blade-element momentum theory (rotors only).
    BladeElementMomentum,
}

impl Engine {
    /// The engine of `model`: the lifting surface and BEMT by name, every other model the
    /// lifting lines with the sectional model of the same name ([`SectionModel::key`]), so a
    /// new sectional model needs no line here.
    pub fn of(model: Model) -> Engine {
        match model {
            Model::Uvlm => Engine::Surface,
            Model::Bemt => Engine::BladeElementMomentum,
            m => Engine::LiftingLine(
                SectionModel::from_key(m.key()).expect("a case model is UVLM, BEMT or a sectional model's name"),
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every case model has its engine, and every sectional model a case name.
    #[test]
    fn every_model_has_an_engine_and_every_section_model_a_name() {
        for m in Model::ALL {
            let e = Engine::of(m);
            if let Engine::LiftingLine(s) = e {
                assert_eq!(s.key(), m.key());
            }
        }
        for s in SectionModel::ALL {
            assert!(Model::ALL.iter().any(|m| m.key() == s.key()), "{s:?} has no case name");
        }
    }
}

/// How a rotor run starts.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum Start {
    /// From a developed wake: a steady rotor's lifting lines on a prescribed wake at their
    /// solved fixed point (`driver::steady`), every other run (and a steady one where the
    /// solve finds nothing) from the blade-element state with the momentum inflow.
    Developed,
    /// From the blade-element state with the momentum inflow and a developed wake, the
    /// fixed point not solved: the march alone (the reference the steady start is checked
    /// against).
    Estimated,
    /// As [`Start::Developed`], its inflow and sections' angles shifted by what a
    /// neighbouring converged run hands on ([`Continuation`]).
    Continued(Continuation),
    /// Impulsively, the wake built from nothing (the seed's start; a free wake's).
    Impulsive,
}

/// A rotor's engine, nothing run yet: the engine, the case's time stepping, and where the
/// run starts at a solved steady state (`driver::steady`), that start.
pub(crate) struct RotorEngine {
    pub engine: Box<dyn Stepper>,
    pub stepping: setup::RotorStepping,
    pub steady: Option<steady::SteadyStart>,
}

/// `model`'s engine on the rotor `case` ([`RotorEngine`]).
pub(crate) fn rotor(case: &RotorCase, model: Model, start: Start) -> Result<RotorEngine, String> {
    let rotor = setup::rotor(case)?;
    let stepping = setup::rotor_stepping(case, rotor.omega);
    let (engine, steady) = rotor_engine(case, model, rotor, &stepping, start)?;
    Ok(RotorEngine { engine, stepping, steady })
}

/// `model`'s engine on `rotor` (of `case`) stepped by `st`.
fn rotor_engine(
    case: &RotorCase,
    model: Model,
    rotor: Rotor,
    st: &setup::RotorStepping,
    start: Start,
) -> Result<(Box<dyn Stepper>, Option<steady::SteadyStart>), String> {
    let developed = start != Start::Impulsive;
    let (continued, slope) = match &start {
        Start::Continued(c) => (c.start(&rotor), c.inflow_slope),
        _ => (None, None),
    };
    let section_model = match Engine::of(model) {
        Engine::BladeElementMomentum => {
            // The same stepping, each step solved on its own (quasi-steady).
            return Ok((Box::new(Bemt::new(rotor, st.dt, BemtOptions::default())), None));
        }
        Engine::Surface => None,
        Engine::LiftingLine(m) => Some(m),
    };
    let merging = if section_model.is_some() { st.merging } else { Merging::NONE };
    let num = setup::numerics(&case.solver, st.dt, st.wake_rows, merging, &rotor.sections().semichord);
    // The start estimate: a converged neighbour's, or the blade-element downwash with the
    // momentum inflow.
    let (v0, q0) = continued.unwrap_or_else(|| {
        let v = rotor.initial_inflow();
        (v, rotor.blade_element_q(v))
    });
    // A steady rotor's lifting lines start at their solved fixed point where one is found.
    let solved = match section_model {
        Some(m) if start != Start::Estimated && steady::applies(case) => {
            steady::steady_start(case, &rotor, m, &num, st.steps_per_rev, (v0, q0.clone()), slope)
        }
        _ => None,
    };
    if let Some((solver, start)) = solved {
        return Ok((Box::new(solver), Some(start)));
    }
    let wake = setup::rotor_wake_at(case, &rotor, st.steps_per_rev, v0);
    let rho = rotor.rho;
    let Some(section_model) = section_model else {
        let sec = rotor.sections();
        let g0: Vec<f64> =
            (0..q0.len()).map(|j| sec.lift_factor[j] * sec.speed[j] * sec.semichord[j] * q0[j]).collect();
        let panels = setup::chordwise_panels(&case.solver);
        if start != Start::Estimated && steady::applies(case) {
            let solved =
                steady::surface_steady_start(case, &rotor, panels, &num, st.steps_per_rev, (v0, g0.clone()), slope);
            if let Some((surface, start)) = solved {
                return Ok((Box::new(surface), Some(start)));
            }
        }
        let mut surface = Uvlm::new(rotor, panels, num, rho, wake)?;
        if developed {
            surface.start_steady(&g0);
        }
        return Ok((Box::new(surface), None));
    };
    let mut solver = Solver::new(rotor, section_model, num, rho, wake);
    if developed {
        solver.start_steady(&q0);
    }
    Ok((Box::new(solver), None))
}

/// `model`'s engine on the wing `case` (`dt` the time step, `rows` the wake rows kept),
/// nothing run yet.
pub(crate) fn wing(case: &WingCase, model: Model, dt: f64, rows: usize) -> Result<Box<dyn Stepper>, String> {
    let wing = setup::wing(case);
    let num = setup::numerics(&case.solver, dt, rows, Merging::NONE, &wing.sections().semichord);
    let wake = setup::wing_wake(case, &wing);
    let rho = wing.rho;
    match Engine::of(model) {
        Engine::LiftingLine(m) => Ok(Box::new(Solver::new(wing, m, num, rho, wake))),
        Engine::Surface => {
            let panels = setup::chordwise_panels(&case.solver);
            Ok(Box::new(Uvlm::new(wing, panels, num, rho, wake)?))
        }
        Engine::BladeElementMomentum => {
            Err(format!("model '{}' is for rotors only (a wing runs usll, ll or uvlm)", model.key()))
        }
    }
}
