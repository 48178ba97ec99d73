//! Trim: a rotor run whose collective or rpm is set, per model, so that the mean of its
//! last revolution of one quantity (thrust, `C_T`, power, torque) is a target
//! (`operation.trim`).
//!
//! ## The iteration
//!
//! Each evaluation is one converged run ([`Simulation`]) at a control value `x`, giving
//! the residual `f(x) = (achieved − value)/|value|`. The first run is at the case's own
//! control `x₀`. The second is a first guess: by rpm, the loads' scaling with `Ω`
//! (thrust and torque as `Ω²`, power as `Ω³`; `C_T` has none, 10% toward it); by
//! collective, 1° toward the target (every target rises with collective over the working
//! range). From there the secant `x₊ = x − f (x − x₋)/(f − f₋)`, safeguarded:
//!
//! * a step is at most [`MAX_COLLECTIVE_STEP_DEG`] or [`MAX_RPM_STEP`] of the rpm;
//! * once two runs bracket the target (`f` of both signs), a secant step that leaves the
//!   bracket is replaced by its midpoint (a bracket's ends are the nearest runs on each
//!   side);
//! * the control stays within the case's accepted range (collective −30° to 80°, rpm 1 to
//!   20 000 and below the tip Mach limit): a candidate the case's validation refuses is
//!   pulled halfway back toward the last accepted run, up to 20 times.
//!
//! It stops when `|f| ≤ tolerance` (reached), or with a message when the target is out of
//! reach — the control at its limit and the target still beyond, or the quantity falling
//! where it should rise (stall: the best run is named) — or after `max_iterations` runs.
//!
//! ## Continuation
//!
//! Every run after the first starts from the previous run's converged state
//! (`super::continuation`), so that it takes fewer revolutions; a trimmed sweep point may
//! start its first run likewise from the neighbour point, at the neighbour's trimmed
//! control and slope ([`TrimSeed`]). The chain is fixed by the inputs, so the numbers are
//! the same natively and in the browser.

use super::continuation::Continuation;
use super::Simulation;
use crate::case::result::{ModelResult, RotorModelResult, TrimOutcome};
use crate::case::sweep::Parameter;
use crate::case::validate::{fmt_f64, validate};
use crate::case::DEFAULT_TRIM_TOLERANCE;
use crate::case::{Case, Model, RotorCase, Trim, TrimControl, TrimTarget, DEFAULT_TRIM_ITERATIONS};
use crate::solver::SolverError;

/// The largest collective step of one trim iteration (deg).
pub const MAX_COLLECTIVE_STEP_DEG: f64 = 4.0;
/// The largest rpm step of one trim iteration, as a fraction of the rpm.
pub const MAX_RPM_STEP: f64 = 0.3;

/// What a trimmed run hands to the next point of a sweep: its trimmed control and the
/// slope `df/dx` of its last secant (per deg or per rpm; `None` before two runs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrimSeed {
    pub control: f64,
    pub slope: Option<f64>,
}

/// The runs a trim makes at most (the cost model prices a trimmed run as that many).
pub fn trim_iterations(case: &Case) -> u32 {
    match case {
        Case::Rotor(c) => c.operation.trim.as_ref().map_or(1, |t| t.max_iterations.unwrap_or(DEFAULT_TRIM_ITERATIONS)),
        Case::Wing(_) => 1,
    }
}

/// The case's parameter the control sets, and its value in `case`.
fn control_of(case: &RotorCase, by: TrimControl) -> (Parameter, f64) {
    match by {
        TrimControl::Rpm => (Parameter::Rpm, case.operation.rpm),
        TrimControl::CollectiveDeg => match case.operation.collective_075r_deg {
            Some(c) => (Parameter::Collective075rDeg, c),
            None => (Parameter::CollectiveDeg, case.operation.collective_deg.unwrap_or(0.0)),
        },
    }
}

/// The target's value in a rotor result.
fn achieved(target: TrimTarget, r: &RotorModelResult) -> f64 {
    match target {
        TrimTarget::ThrustN => r.mean_last_rev.thrust_n,
        TrimTarget::Ct => r.coefficients.ct,
        TrimTarget::PowerW => r.mean_last_rev.power_w,
        TrimTarget::TorqueNm => r.mean_last_rev.torque_nm,
    }
}

/// The unit a target's values are shown with.
fn unit(target: TrimTarget) -> &'static str {
    match target {
        TrimTarget::ThrustN => " N",
        TrimTarget::Ct => "",
        TrimTarget::PowerW => " W",
        TrimTarget::TorqueNm => " N m",
    }
}

fn control_unit(by: TrimControl) -> &'static str {
    match by {
        TrimControl::CollectiveDeg => " deg",
        TrimControl::Rpm => " rpm",
    }
}

/// One model's run of a case, trimmed when the case asks (`operation.trim`), stepped like a
/// [`Simulation`]: the command line runs it to the end, a web worker in chunks.
pub struct TrimmedRun {
    base: Case,
    model: Model,
    trim: Option<(Trim, Parameter)>,
    /// The run going on (or the last one).
    sim: Simulation,
    /// Its control value.
    control: f64,
    /// Every finished run: (control, residual f, result).
    runs: Vec<(f64, f64, RotorModelResult)>,
    /// Steps of the finished runs.
    steps_before: usize,
    /// Steps of one run (each run of the same case takes at most as many).
    steps_per_run: usize,
    seed_slope: Option<f64>,
    outcome: Option<TrimOutcome>,
    error: Option<SolverError>,
}

impl TrimmedRun {
    /// `model` on `case` (validated): a plain run, or the first run of its trim.
    pub fn new(case: &Case, model: Model) -> Result<Self, String> {
        Self::continued(case, model, None, None)
    }

    /// [`Self::new`], the first run started from a neighbour's converged state `from` and
    /// (a trim) at the neighbour's trimmed control and slope `seed`.
    pub fn continued(
        case: &Case,
        model: Model,
        from: Option<&Continuation>,
        seed: Option<TrimSeed>,
    ) -> Result<Self, String> {
        let trim = match case {
            Case::Rotor(c) => c.operation.trim.clone().map(|t| {
                let (p, _) = control_of(c, t.by);
                (t, p)
            }),
            Case::Wing(_) => None,
        };
        let mut base = case.clone();
        let mut control = f64::NAN;
        if let (Some((t, p)), Case::Rotor(c)) = (&trim, case) {
            control = control_of(c, t.by).1;
            if let Some(s) = seed {
                if let Ok(moved) = p.apply(case, s.control) {
                    if validate(&moved).is_ok() {
                        base = moved;
                        control = s.control;
                    }
                }
            }
        }
        let sim = match from {
            Some(f) => Simulation::continued(&base, model, f)?,
            None => Simulation::new(&base, model)?,
        };
        let steps_per_run = sim.total_steps();
        Ok(Self {
            base,
            model,
            trim,
            sim,
            control,
            runs: Vec::new(),
            steps_before: 0,
            steps_per_run,
            seed_slope: seed.and_then(|s| s.slope),
            outcome: None,
            error: None,
        })
    }

    /// The run going on (or the last one): its wake, blades and histories.
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// The model.
    pub fn model(&self) -> Model {
        self.model
    }

    /// Steps all the runs may take: one run's, times the trim's runs at most.
    pub fn total_steps(&self) -> usize {
        self.steps_per_run * trim_iterations(&self.base) as usize
    }

    /// Steps taken, all runs.
    pub fn steps_done(&self) -> usize {
        self.steps_before + self.sim.steps_done()
    }

    /// Runs finished.
    pub fn iterations(&self) -> usize {
        self.runs.len()
    }

    /// Every finished run's `(control, achieved)` (a trim; empty otherwise).
    pub fn iterates(&self) -> Vec<[f64; 2]> {
        let Some((t, _)) = &self.trim else { return Vec::new() };
        self.runs.iter().map(|(x, _, r)| [*x, achieved(t.target, r)]).collect()
    }

    /// True when the run (and its trim) finished or stopped on an error.
    pub fn done(&self) -> bool {
        self.error.is_some()
            || self.sim.error().is_some()
            || self.outcome.is_some()
            || (self.trim.is_none() && self.sim.done())
    }

    /// The error that stopped the run or the trim, if any.
    pub fn error(&self) -> Option<&SolverError> {
        self.error.as_ref().or(self.sim.error())
    }

    /// Runs up to `max_steps` more steps (a trim moves on to its next run when one
    /// finishes); returns [`Self::steps_done`]. An error, or a trim that cannot reach its
    /// target, stops it (and is returned again by [`Self::error`]).
    pub fn advance(&mut self, max_steps: usize) -> Result<usize, SolverError> {
        if let Some(e) = &self.error {
            return Err(e.clone());
        }
        let mut left = max_steps;
        while left > 0 && !self.done() {
            let before = self.sim.steps_done();
            self.sim.advance(left)?;
            left = left.saturating_sub(self.sim.steps_done() - before);
            if self.trim.is_some() && self.sim.done() {
                if let Err(e) = self.next_run() {
                    self.error = Some(e.clone());
                    return Err(e);
                }
            }
        }
        Ok(self.steps_done())
    }

    /// Runs to the end.
    pub fn run(&mut self) -> Result<(), SolverError> {
        self.advance(usize::MAX).map(|_| ())
    }

    /// A trim error at the current step.
    fn stop(&self, message: String) -> SolverError {
        SolverError { step: self.steps_done(), section: None, message }
    }

    /// The run just finished: record it, then reach, refuse or start the next.
    fn next_run(&mut self) -> Result<(), SolverError> {
        let (t, p) = self.trim.clone().expect("a trim");
        let ModelResult::Rotor(r) = self.sim.result() else { unreachable!("a trim is of a rotor") };
        let got = achieved(t.target, &r);
        let f = (got - t.value) / t.value.abs();
        let tolerance = t.tolerance.unwrap_or(DEFAULT_TRIM_TOLERANCE);
        let continuation = self.sim.continuation(&r);
        self.runs.push((self.control, f, r));
        self.steps_before += self.sim.steps_done();
        let max_runs = t.max_iterations.unwrap_or(DEFAULT_TRIM_ITERATIONS) as usize;
        if !f.is_finite() {
            return Err(self.refuse(&t, format!("the run gave {} = {}", t.target.key(), fmt_f64(got))));
        }
        if f.abs() <= tolerance {
            self.finish(&t, None);
            return Ok(());
        }
        if self.runs.len() >= max_runs {
            let message = format!(
                "trim not reached in {max_runs} runs: {} = {}{} at {} = {}{}, {:+.3}% from {}{} (raise \
                 operation.trim.max_iterations or the tolerance)",
                t.target.key(),
                fmt_f64(got),
                unit(t.target),
                t.by.key(),
                fmt_f64(self.control),
                control_unit(t.by),
                100.0 * f,
                fmt_f64(t.value),
                unit(t.target)
            );
            return Err(self.refuse(&t, message));
        }
        let next = match self.next_control(&t, &p) {
            Ok(x) => x,
            Err(message) => return Err(self.refuse(&t, message)),
        };
        let case = p.apply(&self.base, next).map_err(|e| self.stop(e))?;
        let sim = match &continuation {
            Some(c) => Simulation::continued(&case, self.model, c),
            None => Simulation::new(&case, self.model),
        }
        .map_err(|e| self.stop(e))?;
        self.sim = sim;
        self.control = next;
        Ok(())
    }

    /// The next control value by the safeguarded secant (module docs), or the refusal.
    fn next_control(&self, t: &Trim, p: &Parameter) -> Result<f64, String> {
        let (x, f, _) = &self.runs[self.runs.len() - 1];
        let (x, f) = (*x, *f);
        // The quantity rises with the control (module docs); C_T by rpm has no sign.
        let rises = !(t.by == TrimControl::Rpm && t.target == TrimTarget::Ct);
        let slope = match self.runs.len() {
            1 => self.seed_slope,
            n => {
                let (x0, f0, _) = &self.runs[n - 2];
                Some((f - f0) / (x - x0))
            }
        };
        if let Some(s) = slope {
            // f is scaled by |value|, so it rises with the quantity whatever the target's sign.
            if rises && s <= 0.0 && self.runs.len() >= 2 {
                return Err(self.out_of_reach(t, "falls"));
            }
        }
        let max_step = match t.by {
            TrimControl::CollectiveDeg => MAX_COLLECTIVE_STEP_DEG,
            TrimControl::Rpm => MAX_RPM_STEP * x,
        };
        let mut step = match (slope, t.by) {
            (Some(s), _) if s != 0.0 && s.is_finite() => -f / s,
            (_, TrimControl::CollectiveDeg) => -f.signum(),
            (_, TrimControl::Rpm) => {
                let power = match t.target {
                    TrimTarget::ThrustN | TrimTarget::TorqueNm => 2.0,
                    TrimTarget::PowerW => 3.0,
                    TrimTarget::Ct => 0.0,
                };
                let ratio = 1.0 / (1.0 + f);
                if power > 0.0 && ratio > 0.0 {
                    x * (libm::pow(ratio, 1.0 / power) - 1.0)
                } else {
                    -0.1 * x * f.signum()
                }
            }
        };
        step = step.clamp(-max_step, max_step);
        let mut next = x + step;
        // Within the bracket of the nearest runs on either side, if there is one.
        let below = self.runs.iter().filter(|r| r.1 < 0.0).min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
        let above = self.runs.iter().filter(|r| r.1 > 0.0).min_by(|a, b| a.1.abs().total_cmp(&b.1.abs()));
        if let (Some(lo), Some(hi)) = (below, above) {
            let (a, b) = (lo.0.min(hi.0), lo.0.max(hi.0));
            if !(next > a && next < b) {
                next = 0.5 * (a + b);
            }
        }
        // Within the accepted range: pulled back toward x while the case is refused.
        for _ in 0..20 {
            let ok = p.apply(&self.base, next).is_ok_and(|c| validate(&c).is_ok());
            if ok {
                if next == x {
                    break;
                }
                return Ok(next);
            }
            next = 0.5 * (next + x);
        }
        Err(self.out_of_reach(t, "limit"))
    }

    /// The refusal of a target out of reach: at the control's limit (`why` "limit") or
    /// where the quantity falls as the control rises ("falls"), with the best run.
    fn out_of_reach(&self, t: &Trim, why: &str) -> String {
        let best = self.runs.iter().min_by(|a, b| a.1.abs().total_cmp(&b.1.abs())).expect("a run");
        let (x, _, r) = best;
        let got = achieved(t.target, r);
        let (xl, _, rl) = &self.runs[self.runs.len() - 1];
        let reason = match why {
            "falls" => format!(
                "{} moved the wrong way between the last two runs ({} = {}{} gave {}{}): past its peak \
                 (stall) or not monotone here",
                t.target.key(),
                t.by.key(),
                fmt_f64(*xl),
                control_unit(t.by),
                fmt_f64(achieved(t.target, rl)),
                unit(t.target)
            ),
            _ => format!(
                "{} cannot move further toward it from {}{} (the case's accepted range: collective -30 to 80 deg, \
                 rpm 1 to 20000 below the tip Mach limit)",
                t.by.key(),
                fmt_f64(*xl),
                control_unit(t.by)
            ),
        };
        format!(
            "trim target {} = {}{} is out of reach by {}: {reason}; the nearest run gave {}{} at {} = {}{}",
            t.target.key(),
            fmt_f64(t.value),
            unit(t.target),
            t.by.key(),
            fmt_f64(got),
            unit(t.target),
            t.by.key(),
            fmt_f64(*x),
            control_unit(t.by)
        )
    }

    /// Ends the trim unreached with `message`: the result is the nearest run's.
    fn refuse(&mut self, t: &Trim, message: String) -> SolverError {
        let e = self.stop(message.clone());
        self.finish(t, Some(message));
        e
    }

    /// Records the outcome; the result entry is the run nearest the target (the last one
    /// when reached).
    fn finish(&mut self, t: &Trim, message: Option<String>) {
        let (i, _) = self.runs.iter().enumerate().min_by(|a, b| a.1 .1.abs().total_cmp(&b.1 .1.abs())).expect("a run");
        let i = if message.is_none() { self.runs.len() - 1 } else { i };
        let (x, f, r) = &self.runs[i];
        let tolerance = t.tolerance.unwrap_or(DEFAULT_TRIM_TOLERANCE);
        self.outcome = Some(TrimOutcome {
            target: t.target.key().to_string(),
            value: t.value,
            by: t.by.key().to_string(),
            control: *x,
            achieved: achieved(t.target, r),
            residual: *f,
            tolerance,
            reached: f.abs() <= tolerance,
            iterations: self.runs.len() as u32,
            history: self.iterates(),
            message,
        });
    }

    /// What the next point of a sweep takes from this one: its converged state and (a
    /// trim) its trimmed control and last slope.
    pub fn hand_on(&self) -> (Option<Continuation>, Option<TrimSeed>) {
        let ModelResult::Rotor(r) = self.result() else { return (None, None) };
        let cont = self.sim.continuation(&r);
        let seed = self.outcome.as_ref().filter(|o| o.reached).map(|o| {
            let n = self.runs.len();
            let slope =
                (n >= 2).then(|| (self.runs[n - 1].1 - self.runs[n - 2].1) / (self.runs[n - 1].0 - self.runs[n - 2].0));
            TrimSeed { control: o.control, slope: slope.filter(|s| s.is_finite()) }
        });
        (cont, seed)
    }

    /// This model's result entry: the run's, or a trim's run nearest the target with the
    /// trim's outcome (while a trim goes on: the run going on).
    pub fn result(&self) -> ModelResult {
        match (&self.outcome, self.trim.is_some()) {
            (Some(o), true) => {
                let i = self.runs.iter().position(|r| r.0 == o.control && r.1 == o.residual).unwrap_or(0);
                let mut r = self.runs[i].2.clone();
                r.trim = Some(Box::new(o.clone()));
                ModelResult::Rotor(r)
            }
            _ => self.sim.result(),
        }
    }

    /// The trim's outcome (when finished).
    pub fn outcome(&self) -> Option<&TrimOutcome> {
        self.outcome.as_ref()
    }
}
