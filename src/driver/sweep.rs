//! A sweep's points, each the run of its case ([`super::run_case`]), reduced to what a
//! curve needs: the last revolution's means, the coefficients, the thrust harmonics, the
//! convergence and (trimmed) the trim, per model.
//!
//! ## Chains
//!
//! The points are split into at most [`SWEEP_CHAINS`] chains of neighbouring points
//! ([`chains`]: fixed by the point count alone, never by the machine). Along a chain every
//! point's run of a model starts from the same model's converged run at the point before
//! (`super::continuation`; a trimmed point also at its trimmed control, `super::trim`), the
//! chain's first point from the blade-element estimate as a single run does. A continued
//! point lands on its single run's fixed point within the convergence tolerance in fewer
//! revolutions (README, *Speed*). The chains are independent, so natively they run side by
//! side as the cores allow ([`run_sweep`]), and the page gives each chain and model to a
//! Web Worker (`web/js/sweep.js`): the same chains, so the same numbers to the bit.

use super::cost::estimate_run;
use super::{run_case, run_case_continued, HandOn};
use crate::case::result::{Coefficients, Convergence, Harmonic, ModelResult, RevolutionMeans, RunResult, TrimOutcome};
use crate::case::sweep::Parameter;
use crate::case::validate::{fmt_f64, validate};
use crate::case::Case;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// One model at one point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PointModel {
    pub mean_last_rev: RevolutionMeans,
    pub coefficients: Coefficients,
    pub harmonics: Vec<Harmonic>,
    pub convergence: Convergence,
    /// A trimmed point: the trim's outcome (its control is this point's collective or rpm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub trim: Option<Box<TrimOutcome>>,
}

/// One point of a sweep.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SweepPoint {
    /// The parameter's value.
    pub value: f64,
    /// Per model key.
    pub models: BTreeMap<String, PointModel>,
    /// Set when a model stopped early at this point (its entry holds what was computed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    /// Wall-clock time of the point (s).
    pub wall_time_s: f64,
}

/// The validated case of every point, or the first point's errors (naming point and field).
/// A trimmed case cannot vary what its trim moves (the collective by collective, the rpm or
/// `j` by rpm).
pub fn point_cases(case: &Case, parameter: &Parameter, values: &[f64]) -> Result<Vec<Case>, String> {
    if let Case::Rotor(c) = case {
        if let Some(t) = &c.operation.trim {
            let moved = match t.by {
                crate::case::TrimControl::CollectiveDeg => {
                    matches!(parameter, Parameter::CollectiveDeg | Parameter::Collective075rDeg)
                }
                crate::case::TrimControl::Rpm => matches!(parameter, Parameter::Rpm | Parameter::AdvanceRatio),
            };
            if moved {
                return Err(format!(
                    "cannot vary {} in a case trimmed by {}: the trim sets it at every point (vary another input, \
                     e.g. axial_speed_m_s, or the trim's target value)",
                    parameter.name(),
                    t.by.key()
                ));
            }
        }
    }
    values
        .iter()
        .map(|&v| {
            let c = parameter.apply(case, v)?;
            validate(&c).map_err(|errors| {
                let lines: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
                format!("point {} = {}: {}", parameter.name(), fmt_f64(v), lines.join("; "))
            })?;
            Ok(c)
        })
        .collect()
}

/// The cost model's time for the whole sweep (s): the points one after another, each as
/// `ullt run` runs it (its models in parallel).
pub fn estimate_sweep(points: &[Case]) -> Result<f64, String> {
    points.iter().map(|c| estimate_run(c).map(|e| e.seconds)).sum()
}

/// Runs one point's case as a single run and keeps what a curve needs.
pub fn run_point(case: &Case, value: f64) -> Result<SweepPoint, String> {
    let (result, error) = run_case(case)?;
    Ok(point_of(result, error.map(|e| e.to_string()), value))
}

/// The most chains a sweep is split into (see the module docs).
pub const SWEEP_CHAINS: usize = 4;

/// The chains of a sweep of `points` points (module docs): at most [`SWEEP_CHAINS`]
/// contiguous runs of point indices, the first ones one longer where they do not divide
/// evenly (13 points: 0–3, 4–6, 7–9, 10–12).
pub fn chains(points: usize) -> Vec<std::ops::Range<usize>> {
    let n = SWEEP_CHAINS.min(points);
    let mut out = Vec::with_capacity(n);
    let mut start = 0;
    for k in 0..n {
        let len = points / n + usize::from(k < points % n);
        out.push(start..start + len);
        start += len;
    }
    out
}

/// Runs the points of a sweep by [`chains`], as many chains at once as there are cores
/// (every point runs its models on threads of their own: two chains of USLL and LL on two
/// cores take `bo105-hover`'s 13-point sweep in 38.7 s against 65.6 s one chain at a time,
/// the same CPU time, as LL finishes in a third of USLL's time and left a core idle);
/// `done(index, point)` is called as each point finishes (from the chain's thread).
/// Returns the points in order. The numbers do not depend on the threads.
pub fn run_sweep(
    points: &[Case],
    values: &[f64],
    done: &(dyn Fn(usize, &SweepPoint) + Sync),
) -> Result<Vec<SweepPoint>, String> {
    let ranges = chains(points.len());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let lanes = cores.clamp(1, ranges.len().max(1));
    let next = std::sync::atomic::AtomicUsize::new(0);
    let run_chain = |range: std::ops::Range<usize>| -> Result<Vec<(usize, SweepPoint)>, String> {
        let mut from: BTreeMap<crate::case::Model, HandOn> = BTreeMap::new();
        let mut out = Vec::with_capacity(range.len());
        for i in range {
            let (result, error, hand) = run_case_continued(&points[i], &from)?;
            from = hand.into_iter().collect();
            let p = point_of(result, error.map(|e| e.to_string()), values[i]);
            done(i, &p);
            out.push((i, p));
        }
        Ok(out)
    };
    let outs: Vec<Result<Vec<(usize, SweepPoint)>, String>> = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..lanes)
            .map(|_| {
                scope.spawn(|| {
                    let mut mine = Vec::new();
                    loop {
                        let k = next.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                        let Some(range) = ranges.get(k) else { break };
                        match run_chain(range.clone()) {
                            Ok(v) => mine.extend(v),
                            Err(e) => return Err(e),
                        }
                    }
                    Ok(mine)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().expect("sweep chain thread panicked")).collect()
    });
    let mut all = Vec::with_capacity(points.len());
    for o in outs {
        all.extend(o?);
    }
    all.sort_by_key(|(i, _)| *i);
    Ok(all.into_iter().map(|(_, p)| p).collect())
}

/// A point's curve values from its run's result file.
fn point_of(result: RunResult, error: Option<String>, value: f64) -> SweepPoint {
    let models = result
        .models
        .into_iter()
        .filter_map(|(k, m)| match m {
            ModelResult::Rotor(r) => Some((
                k,
                PointModel {
                    mean_last_rev: r.mean_last_rev,
                    coefficients: *r.coefficients,
                    harmonics: r.harmonics,
                    convergence: *r.convergence,
                    trim: r.trim,
                },
            )),
            ModelResult::Wing(_) => None,
        })
        .collect();
    SweepPoint { value, models, error, wall_time_s: result.stats.wall_time_s }
}

/// The advance ratio `J = V∞/(nD)` at which the rotor of `case` stops giving thrust (the
/// windmill point), by blade-element theory without induced flow (at zero thrust a rotor
/// induces none): the `J` where `Σ c V² (θ − φ − α_L0) cos φ Δr = 0` over the sections,
/// `φ = atan2(J n D, Ω r)`. `None` when the rotor gives no thrust at `J = 0` (a negative
/// pitch) or still gives thrust at `J` = 10.
pub fn windmill_advance_ratio(case: &Case) -> Option<f64> {
    let Case::Rotor(c) = case else { return None };
    let rotor = super::setup::rotor(c).ok()?;
    let n_d = rotor.omega / (2.0 * std::f64::consts::PI) * 2.0 * rotor.radius;
    let alpha0 = rotor.airfoil.zero_lift_angle();
    let thrust = |j: f64| -> f64 {
        let v = j * n_d;
        (0..rotor.r.len())
            .map(|k| {
                let (r, dr) = (rotor.r[k], rotor.nodes_r[k + 1] - rotor.nodes_r[k]);
                let phi = libm::atan2(v, rotor.omega * r);
                let speed2 = v * v + rotor.omega * rotor.omega * r * r;
                rotor.chord[k] * speed2 * (rotor.pitch[k] - phi - alpha0) * libm::cos(phi) * dr
            })
            .sum()
    };
    let (mut lo, mut hi) = (0.0, 10.0);
    if thrust(lo) <= 0.0 || thrust(hi) > 0.0 {
        return None;
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if thrust(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The step of a range from `0` to about `span` in about ten steps: the nice number (1, 2,
/// 2.5 or 5 times a power of ten) nearest above `span/10`.
fn nice_step(span: f64) -> f64 {
    let raw = span / 10.0;
    let p = libm::pow(10.0, libm::floor(libm::log10(raw)));
    [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * p).find(|s| *s >= raw * (1.0 - 1e-9)).unwrap_or(10.0 * p)
}

/// `x` rounded to the decimals of `step` (so that a range prints as typed).
fn round_to(x: f64, step: f64) -> f64 {
    let decimals = (-libm::floor(libm::log10(step))).max(0.0) as i32 + 1;
    let scale = libm::pow(10.0, decimals as f64);
    libm::round(x * scale) / scale
}

/// The range a sweep of `parameter` on `case` opens with, `START:STOP:STEP`, as a user
/// would choose it (the page's sweep panel and `ullt sweep --vary PARAM` without a range):
///
/// * `j`, `axial_speed_m_s`: from 0 to 15% past the windmill point
///   ([`windmill_advance_ratio`]), about ten steps; no windmill point: to `J` = 1.5;
/// * a collective: hovering, 0° to 12° by 1° (the range of the hover tests, e.g.
///   Knight & Hefner's and Caradonna & Tung's); in axial flight, the case's value ±6° by 1°;
/// * `rpm`: 60% to 100% of the case's, by 10%, within the tip Mach limit of the case's
///   validation;
/// * a pitch harmonic's amplitude 0.5° to 3°, a flap amplitude 0.5% to 2.5% of R, a
///   harmonic's frequency 1 to 6 /rev.
pub fn default_range(case: &Case, parameter: &Parameter) -> Option<String> {
    let Case::Rotor(c) = case else { return None };
    let op = &c.operation;
    let n_d = op.rpm / 60.0 * 2.0 * c.rotor.radius_m;
    let (a, b, h) = match parameter {
        Parameter::AdvanceRatio | Parameter::AxialSpeed => {
            let stop = windmill_advance_ratio(case).map_or(1.5, |j| 1.15 * j);
            let step = nice_step(stop);
            let stop = libm::ceil(stop / step - 1e-9) * step;
            match parameter {
                Parameter::AdvanceRatio => (0.0, round_to(stop, step), step),
                _ => {
                    let step_v = nice_step(stop * n_d);
                    (0.0, round_to(libm::ceil(stop * n_d / step_v - 1e-9) * step_v, step_v), step_v)
                }
            }
        }
        Parameter::CollectiveDeg | Parameter::Collective075rDeg => {
            if op.axial_speed_m_s == 0.0 {
                (0.0, 12.0, 1.0)
            } else {
                let now = match parameter {
                    Parameter::Collective075rDeg => op.collective_075r_deg.unwrap_or(0.0),
                    _ => op.collective_deg.unwrap_or(0.0),
                };
                let now = libm::round(now);
                (now - 6.0, now + 6.0, 1.0)
            }
        }
        Parameter::Rpm => {
            let step = libm::round(op.rpm * 0.1).max(1.0);
            (libm::round(op.rpm * 0.6), libm::round(op.rpm), step)
        }
        Parameter::PitchAmplitude(_) => (0.5, 3.0, 0.5),
        Parameter::FlapAmplitude(_) => {
            let step = round_to(0.005 * c.rotor.radius_m, 0.0001);
            (step, round_to(5.0 * step, 0.0001), step)
        }
        Parameter::PitchPerRev(_) | Parameter::FlapPerRev(_) => (1.0, 6.0, 1.0),
    };
    Some(format!("{}:{}:{}", fmt_f64(a), fmt_f64(b), fmt_f64(h)))
}
