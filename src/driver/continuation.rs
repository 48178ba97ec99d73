//! Continuation: a rotor run started from a neighbouring converged run (the previous
//! point of a sweep, the previous iterate of a trim) instead of from the blade-element
//! estimate alone.
//!
//! A developed start (`Solver::start_steady`) lays the whole kept wake on the helix of an
//! inflow `v` and gives every section the quasi-steady state of an angle `Q_j`; from rest
//! both come from the blade-element estimate with a uniform inflow ([`Rotor::initial_inflow`],
//! [`Rotor::blade_element_q`]), which knows neither the tip loss nor the wake's
//! non-uniform induced angle, so a run spends revolutions drifting from it to its fixed
//! point. A converged neighbour knows both. What it hands on ([`Continuation`]) is how far
//! its converged state lies from its own blade-element estimate:
//!
//! * `δv = v_conv − v_BE` (m/s): the converged momentum inflow of its wake
//!   (`wake_inflow_m_s`) less its estimate;
//! * `δε_j = ε_conv,j − ε_BE,j` (rad) per section: the mean induced angle of its last
//!   revolution (`span_mean_last_rev.induced_angle_deg`, positive down) less the estimate's
//!   `v_BE cos φ₀ / V_j`.
//!
//! The next run starts at its own estimate shifted by the same amounts,
//! `v = v_BE' + δv` and `Q_j = Q_BE,j' − δε_j` (first order in the change of the
//! input: the estimate carries what the change of collective or rpm does, the neighbour
//! what the estimate leaves out). Starting from the neighbour's state unshifted does not
//! work: a 6° `bo105-hover` run started at the converged inflow of 5° took 12 revolutions
//! where the cold start took 7, and at its own converged inflow with the estimate's angles
//! 10 (the inflow and the angles of the estimate agree with each other, the converged
//! inflow and the estimate's angles do not).
//!
//! Only a converged run hands on ([`Continuation::of`]). The run is the same run
//! otherwise (same steps, same convergence test); it lands on the same fixed point within
//! its convergence tolerance, and its numbers depend only on the
//! chain of points it followed, so a chain run anywhere (natively, in a Web Worker) gives
//! the same bits. Free wakes, whose state is the wake's shape, and wings start as before.

use crate::case::result::RotorModelResult;
use crate::rotor::Rotor;

/// What a converged rotor run hands to the next (see the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct Continuation {
    /// `δv` (m/s).
    pub inflow_m_s: f64,
    /// `δε_j` (rad), per section.
    pub induced_angle_rad: Vec<f64>,
    /// The slope `g'` of its solved steady start's outer iteration (`driver::steady`), for
    /// the next run's first laying; `None` where it did not start so.
    pub inflow_slope: Option<f64>,
}

/// The blade-element estimate's inflow (m/s) and per-section induced angle `v cos φ₀ / V`
/// (rad, positive down).
fn estimate(rotor: &Rotor) -> (f64, Vec<f64>) {
    let v = rotor.initial_inflow();
    let q0 = rotor.blade_element_q(0.0);
    let qv = rotor.blade_element_q(v);
    (v, q0.iter().zip(&qv).map(|(a, b)| a - b).collect())
}

impl Continuation {
    /// What the converged run `result` on `rotor` hands on; `None` when it did not
    /// converge (its state is not a fixed point: the next run starts cold), has no spanwise
    /// means, a section count other than the rotor's, or a value that is not finite.
    ///
    /// Not converged: `bo105-hover` at 1° collective (a prescribed helix near zero thrust
    /// rings for the whole 30 revolutions) handed its state to 2°, whose USLL run then
    /// stopped 0.41% from its single run (both "converged", changing less than 0.1% a
    /// revolution while still drifting); started cold, 2° is its single run.
    pub fn of(rotor: &Rotor, result: &RotorModelResult) -> Option<Continuation> {
        if !result.convergence.converged {
            return None;
        }
        let span = result.span_mean_last_rev.as_ref()?;
        let (v, eps) = estimate(rotor);
        if span.induced_angle_deg.len() != eps.len() {
            return None;
        }
        let induced_angle_rad: Vec<f64> =
            span.induced_angle_deg.iter().zip(&eps).map(|(a, e)| a.to_radians() - e).collect();
        let inflow_m_s = result.wake_inflow_m_s - v;
        (inflow_m_s.is_finite() && induced_angle_rad.iter().all(|x| x.is_finite())).then_some(Continuation {
            inflow_m_s,
            induced_angle_rad,
            inflow_slope: None,
        })
    }

    /// The start of the next run on `rotor`: its wake inflow (m/s) and every section's `Q`
    /// (rad); `None` when the section counts differ.
    pub fn start(&self, rotor: &Rotor) -> Option<(f64, Vec<f64>)> {
        let v = rotor.initial_inflow();
        let q = rotor.blade_element_q(v);
        if q.len() != self.induced_angle_rad.len() {
            return None;
        }
        Some((v + self.inflow_m_s, q.iter().zip(&self.induced_angle_rad).map(|(q, d)| q - d).collect()))
    }
}
