//! A run's histories and last step turned into the result file's model entry: one function
//! for a rotor, one for a wing. The means, coefficients, harmonics and spanwise averages of
//! a rotor are over the run's analysis window (`revolutions.rs`: the last whole period of
//! the motion, one revolution for integer harmonics); a wing's mean lift coefficient over
//! the last quarter of its steps.

use super::revolutions::harmonic;
use super::Simulation;
use crate::case::result::{
    Convergence, RevolutionMeans, RotorModelResult, SpanMeans, SpanSample, TipVortex, WingModelResult,
};
use crate::driver::coefficients::{coefficients, RotorScales};
use crate::rotor::Rotor;
use crate::solver::LiftingSystem;
use crate::wake::model::INNER_ITERATIONS;
use crate::wing::Wing;
use std::f64::consts::PI;

/// The histories so far as a JSON object (small: for progress plots).
pub(super) fn history_json(sim: &Simulation) -> serde_json::Value {
    let h = &sim.history;
    match sim.rotor_system() {
        Some(rotor) => {
            let omega = rotor.omega;
            serde_json::json!({
                "time_s": h.time_s,
                "azimuth_deg": h.time_s.iter().map(|t| omega * t * 180.0 / PI).collect::<Vec<_>>(),
                "thrust_n": h.force,
                "torque_nm": h.torque,
                "power_w": h.torque.iter().map(|q| q * omega).collect::<Vec<_>>(),
            })
        }
        None => {
            let super::System::Wing(wing) = sim.engine.system() else { unreachable!("a run is a rotor or a wing") };
            serde_json::json!({
                "time_s": h.time_s,
                "lift_n": h.force,
                "cl": h.force.iter().map(|l| wing.cl(*l)).collect::<Vec<_>>(),
            })
        }
    }
}

/// A rotor run's result entry.
pub(super) fn rotor(sim: &Simulation, sys: &Rotor) -> RotorModelResult {
    let h = &sim.history;
    let sections = sim.engine.sections();
    let omega = sys.omega;
    let n = h.force.len();
    let from = n.saturating_sub(sim.revolutions.window_steps());
    let last = (from..n).len().max(1) as f64;
    let mean = |v: &[f64]| if n > 0 { v[from..].iter().sum::<f64>() / last } else { 0.0 };
    let azimuth: Vec<f64> = h.time_s.iter().map(|t| omega * t).collect();
    let whole = sim.revolutions.window.is_some_and(|w| w.whole) && n - from == sim.revolutions.window_steps();
    let harmonics =
        sim.excitation_per_rev.iter().map(|&f| harmonic(&azimuth[from..n], &h.force[from..n], f, whole)).collect();
    let (thrust_mean, torque_mean) = (mean(&h.force), mean(&h.torque));
    let shape_ct = sim.engine.shape_thrust_coefficients();
    let tip_vortex = sim.tip_vortex_split.map(|(j, share)| {
        // The next section's part, where the split lies between the two (the share is
        // then under 1 and the next section exists: `setup::tip_vortex_split`).
        let next = |v: &[f64]| if share > 0.0 { (1.0 - share) * v[j] + share * v[j + 1] } else { v[j] };
        Box::new(TipVortex {
            split_section: j as u32,
            split_share: share,
            split_r_m: next(&sys.r),
            circulation_m2_s: next(&sections.circulation),
        })
    });
    let relaxation = sim.engine.wake_relaxation_changes();
    RotorModelResult {
        time_s: h.time_s.clone(),
        azimuth_deg: azimuth.iter().map(|a| a * 180.0 / PI).collect(),
        thrust_n: h.force.clone(),
        torque_nm: h.torque.clone(),
        power_w: h.torque.iter().map(|q| q * omega).collect(),
        blades: sys.blades,
        mean_last_rev: RevolutionMeans { thrust_n: thrust_mean, torque_nm: torque_mean, power_w: torque_mean * omega },
        coefficients: Box::new(coefficients(
            &scales(sys, sim.collective_075r_deg),
            thrust_mean,
            torque_mean,
            torque_mean * omega,
        )),
        harmonics,
        r_m: sys.r.clone(),
        circulation_m2_s: sections.circulation,
        lift_n_per_m: sections.lift,
        induced_angle_deg: sections.induced_angle_deg,
        span_mean_last_rev: span_means(sim, sys),
        wake_inflow_m_s: sim.engine.wake_inflow(),
        wake_shape_ct: (!shape_ct.is_empty()).then(|| Box::new(shape_ct)),
        wake_relaxations_per_update: (!relaxation.is_empty()).then_some(INNER_ITERATIONS as u32),
        wake_relaxation_rms_r: (!relaxation.is_empty()).then(|| Box::new(relaxation)),
        closest_vortex_pass: sim.closest_vortex_pass().map(Box::new),
        tip_vortex,
        convergence: Box::new(Convergence {
            revolutions_run: n as f64 / sim.steps_per_rev() as f64,
            last_relative_change: sim.last_relative_change(),
            tolerance: sim.convergence_tolerance,
            converged: sim.converged_or_default(),
            window_revolutions: sim.window_revolutions() as u32,
            solved_start_layings: sim.solved_start_layings,
        }),
        trim: None,
    }
}

/// The scales of a rotor's coefficients (`collective_075r_deg` its pitch at 0.75 R).
fn scales(sys: &Rotor, collective_075r_deg: f64) -> RotorScales {
    let width = &sys.sections().width;
    let span: f64 = width.iter().sum();
    RotorScales {
        blades: sys.blades,
        radius: sys.radius,
        mean_chord: sys.chord.iter().zip(width).map(|(c, w)| c * w).sum::<f64>() / span,
        omega: sys.omega,
        axial_speed: sys.axial_speed,
        rho: sys.rho,
        collective_075r_deg,
    }
}

/// The spanwise means over the last full window and its sampled azimuths (`None` before one).
fn span_means(sim: &Simulation, sys: &Rotor) -> Option<Box<SpanMeans>> {
    let span = &sim.revolutions.span;
    let [g, l, a, v, dt, dq] = span.last.clone()?;
    let at_azimuth = span
        .last_samples
        .iter()
        .map(|(psi, t, [g, l, a, v, dt, dq])| SpanSample {
            azimuth_deg: *psi,
            time_s: *t,
            circulation_m2_s: g.clone(),
            lift_n_per_m: l.clone(),
            induced_angle_deg: a.clone(),
            induced_inflow_m_s: v.clone(),
            thrust_n_per_m: dt.clone(),
            torque_nm_per_m: dq.clone(),
        })
        .collect();
    Some(Box::new(SpanMeans {
        r_over_radius: sys.r.iter().map(|r| r / sys.radius).collect(),
        reynolds_number: sys.reynolds.clone(),
        circulation_m2_s: g,
        lift_n_per_m: l,
        induced_angle_deg: a,
        induced_inflow_m_s: v,
        thrust_n_per_m: dt,
        torque_nm_per_m: dq,
        at_azimuth,
    }))
}

/// A wing run's result entry.
pub(super) fn wing(sim: &Simulation, sys: &Wing) -> WingModelResult {
    let h = &sim.history;
    let sections = sim.engine.sections();
    let n = h.force.len();
    let from = n - n / 4;
    let cl: Vec<f64> = h.force.iter().map(|l| sys.cl(*l)).collect();
    let q = (n - from).max(1) as f64;
    WingModelResult {
        time_s: h.time_s.clone(),
        lift_n: h.force.clone(),
        mean_cl_last_quarter: cl[from..].iter().sum::<f64>() / q,
        cl,
        y_m: sys.y.clone(),
        circulation_m2_s: sections.circulation,
        lift_n_per_m: sections.lift,
    }
}
