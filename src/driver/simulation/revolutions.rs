//! A rotor run's analysis window and what is kept over it: the means whose change tells
//! convergence, the spanwise averages, and the thrust harmonics.
//!
//! ## The window: whole periods of the motion
//!
//! A rotor's loads repeat with the period of its motion. With harmonics at `f₁ … f_m` per
//! revolution that period is `P` revolutions, the smallest whole number for which every
//! `P fᵢ` is whole (1 for every integer `/rev`, 2 for 1.5/rev, 10 for 0.1/rev). Every
//! quantity a result reports "over the last revolution" — the mean loads and coefficients,
//! the spanwise means, the thrust harmonics — and the convergence test are taken over the
//! last `P` revolutions ([`Window`]), so that they are the same from one period to the next
//! once the run is periodic. (Over one revolution a 1.5/rev run's mean moved 10% from one
//! revolution to the next and it never converged; its 1.5/rev harmonic, projected over one
//! revolution, read 381 N where the fit over two revolutions gives 920 N.)
//!
//! Where no `P` up to [`MAX_WINDOW_REVOLUTIONS`] exists (an irrational ratio, or a period
//! longer than runs are), the window is one revolution and the harmonics are least-squares
//! fits ([`harmonic`]).
//!
//! ## Harmonics
//!
//! The thrust's harmonic at `f`/rev is the least-squares fit of `T̄ + a sin(fψ) + b cos(fψ)`
//! over the window's samples `ψ_k = Ω t_k`; amplitude `√(a² + b²)` and phase
//! `atan2(b, a)`, the phase of the sine as a case gives its excitation's. Over whole periods
//! of equally spaced samples (every `P`-revolution window: `ψ_k = 2πk/N` with `N` steps per
//! revolution) the sines, cosines and constant are orthogonal, so the fit is the plain
//! projection `a = (2/n) Σ T_k sin(fψ_k)`, `b = (2/n) Σ T_k cos(fψ_k)` — what is computed
//! there; elsewhere the 3 × 3 normal equations are solved.

use crate::case::result::Harmonic;
use crate::solver::solve_dense;
use std::f64::consts::PI;

/// The longest period (revolutions) a window spans.
pub const MAX_WINDOW_REVOLUTIONS: usize = 10;

/// How close to whole `P f` must be (relative) for `P` to be a period of `f`.
const WHOLE_TOLERANCE: f64 = 1e-9;

/// A rotor run's analysis window (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Window {
    /// Revolutions it spans.
    pub revolutions: usize,
    /// True when it spans whole periods of every harmonic.
    pub whole: bool,
}

impl Window {
    /// The window of a run whose motion has harmonics at `per_rev` (per revolution).
    pub fn of(per_rev: &[f64]) -> Window {
        let whole = |p: usize| {
            per_rev.iter().all(|&f| {
                let x = p as f64 * f;
                (x - libm::round(x)).abs() <= WHOLE_TOLERANCE * x.abs().max(1.0)
            })
        };
        match (1..=MAX_WINDOW_REVOLUTIONS).find(|&p| whole(p)) {
            Some(p) => Window { revolutions: p, whole: true },
            None => Window { revolutions: 1, whole: false },
        }
    }
}

/// Spanwise sums over the window in progress (rotor): circulation, lift, induced angle
/// (deg), induced inflow (m/s), thrust and torque per unit radius per section (`Span`); and
/// their means over the last full window.
#[derive(Clone, Debug, Default)]
pub(crate) struct SpanAverages {
    sums: [Vec<f64>; 6],
    count: usize,
    pub last: Option<[Vec<f64>; 6]>,
    /// Every `stride`-th step of the window in progress: (azimuth (deg, 0–360), time (s),
    /// values).
    samples: Vec<(f64, f64, [Vec<f64>; 6])>,
    /// The samples of the last full window.
    pub last_samples: Vec<(f64, f64, [Vec<f64>; 6])>,
    /// Steps between two samples (at most [`super::SPAN_SAMPLES_PER_REV`] per revolution).
    stride: usize,
}

impl SpanAverages {
    pub fn new(steps_per_rev: usize) -> Self {
        Self { stride: steps_per_rev.div_ceil(super::SPAN_SAMPLES_PER_REV).max(1), ..Self::default() }
    }

    pub fn add(&mut self, azimuth_deg: f64, t: f64, step: [Vec<f64>; 6]) {
        if (self.count + 1).is_multiple_of(self.stride.max(1)) {
            self.samples.push((azimuth_deg, t, step.clone()));
        }
        for (sum, x) in self.sums.iter_mut().zip(step) {
            if sum.is_empty() {
                *sum = vec![0.0; x.len()];
            }
            for (a, b) in sum.iter_mut().zip(x) {
                *a += b;
            }
        }
        self.count += 1;
    }

    pub fn close(&mut self) {
        if self.count == 0 {
            return;
        }
        let n = self.count as f64;
        let sums = std::mem::take(&mut self.sums);
        self.last = Some(sums.map(|v| v.into_iter().map(|x| x / n).collect()));
        self.last_samples = std::mem::take(&mut self.samples);
        self.count = 0;
    }
}

/// The convergence record of a rotor run: the mean thrust over the window at every
/// revolution's end, and each one's relative change against the one a revolution before.
#[derive(Clone, Debug, Default)]
pub(crate) struct Revolutions {
    /// Steps per revolution.
    pub steps_per_rev: usize,
    /// The analysis window.
    pub window: Option<Window>,
    means: Vec<f64>,
    relative_changes: Vec<f64>,
    /// True when the first mean is a solved steady state's ([`Self::seed`]), not a
    /// revolution's.
    seeded: bool,
    /// Spanwise averages over the window.
    pub span: SpanAverages,
}

impl Revolutions {
    /// The record of a rotor run of `steps_per_rev` steps per revolution whose motion has
    /// harmonics at `per_rev`.
    pub fn new(steps_per_rev: usize, per_rev: &[f64]) -> Self {
        Self {
            steps_per_rev,
            window: Some(Window::of(per_rev)),
            span: SpanAverages::new(steps_per_rev),
            ..Self::default()
        }
    }

    /// Takes `mean` (N) as the window's mean before the first revolution: a run started at
    /// a solved steady state (`driver::steady`), whose thrust is the same at every step,
    /// measures its first revolution's change against it.
    pub fn seed(&mut self, mean: f64) {
        self.means.push(mean);
        self.seeded = true;
    }

    /// Steps in the window (0 for a wing).
    pub fn window_steps(&self) -> usize {
        self.window.map_or(0, |w| w.revolutions * self.steps_per_rev)
    }

    /// Called after every step with the thrust history `force`: where the step closed a
    /// revolution, records the window's mean `T̄_k` and `|T̄_k − T̄_{k−1}| / |T̄_k|` against
    /// the one a revolution before, and closes the spanwise averages where it closed a
    /// window.
    pub fn after_step(&mut self, force: &[f64]) {
        let (spr, n, w) = (self.steps_per_rev, force.len(), self.window_steps());
        if spr == 0 || n % spr != 0 || n < w {
            return;
        }
        if n % w == 0 {
            self.span.close();
        }
        let mean = force[n - w..].iter().sum::<f64>() / w as f64;
        if let Some(prev) = self.means.last() {
            self.relative_changes.push((mean - prev).abs() / mean.abs());
        }
        self.means.push(mean);
    }

    /// The relative change of the window's mean thrust at the last revolution's end
    /// (`None` before two).
    pub fn last_relative_change(&self) -> Option<f64> {
        self.relative_changes.last().copied()
    }

    /// True when the last two revolutions each changed the window's mean thrust by less
    /// than `tolerance`. Two, not one: in the start transient the mean thrust overshoots,
    /// and one revolution can land next to the previous one on its way back.
    ///
    /// A run seeded with its solved steady state ([`Self::seed`]) has no start transient:
    /// its first revolution is measured against the fixed point itself, and where that
    /// revolution stays within `tolerance` of it the run has converged after one. Where it
    /// does not (the march leaves the solved state), the rule of two applies from then on.
    pub fn converged_within(&self, tolerance: f64) -> bool {
        match self.relative_changes.as_slice() {
            [.., a, b] => *a < tolerance && *b < tolerance,
            [a] => self.seeded && *a < tolerance,
            [] => false,
        }
    }
}

/// The harmonic at `per_rev` of the samples `force` at azimuths `psi` (rad), a window of
/// whole periods (`whole`) or not (see the module docs).
pub(crate) fn harmonic(psi: &[f64], force: &[f64], per_rev: f64, whole: bool) -> Harmonic {
    let (a, b) = if whole { projection(psi, force, per_rev) } else { least_squares(psi, force, per_rev) };
    Harmonic { per_rev, thrust_amplitude_n: libm::hypot(a, b), thrust_phase_deg: libm::atan2(b, a) * 180.0 / PI }
}

/// The sine and cosine coefficients by projection (whole periods).
fn projection(psi: &[f64], force: &[f64], per_rev: f64) -> (f64, f64) {
    let (mut a, mut b) = (0.0, 0.0);
    for (&p, &f) in psi.iter().zip(force) {
        let arg = per_rev * p;
        a += f * libm::sin(arg);
        b += f * libm::cos(arg);
    }
    let n = psi.len().max(1) as f64;
    (a * (2.0 / n), b * (2.0 / n))
}

/// The sine and cosine coefficients of the least-squares fit of a constant, a sine and a
/// cosine (any window); zeros where the fit is singular (fewer than three samples).
fn least_squares(psi: &[f64], force: &[f64], per_rev: f64) -> (f64, f64) {
    let mut m = [0.0; 9];
    let mut rhs = [0.0; 3];
    for (&p, &f) in psi.iter().zip(force) {
        let row = [1.0, libm::sin(per_rev * p), libm::cos(per_rev * p)];
        for i in 0..3 {
            rhs[i] += row[i] * f;
            for j in 0..3 {
                m[3 * i + j] += row[i] * row[j];
            }
        }
    }
    match solve_dense(&m, &rhs, 3) {
        Some(x) => (x[1], x[2]),
        None => (0.0, 0.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_spans_whole_periods() {
        assert_eq!(Window::of(&[]), Window { revolutions: 1, whole: true });
        assert_eq!(Window::of(&[1.0, 2.0, 4.0]), Window { revolutions: 1, whole: true });
        assert_eq!(Window::of(&[1.5]), Window { revolutions: 2, whole: true });
        assert_eq!(Window::of(&[1.5, 0.25]), Window { revolutions: 4, whole: true });
        assert_eq!(Window::of(&[0.1]), Window { revolutions: 10, whole: true });
        assert_eq!(Window::of(&[std::f64::consts::SQRT_2]), Window { revolutions: 1, whole: false });
    }

    /// A signal `T̄ + A sin(fψ + φ)` gives back `A` and `φ` by either route, over whole
    /// periods and (least squares) over part of one.
    #[test]
    fn harmonic_recovers_a_sinusoid() {
        let (mean, amp, phase, f) = (2600.0, 900.0, 0.7, 1.5);
        let signal = |n: usize, span: f64| -> (Vec<f64>, Vec<f64>) {
            let psi: Vec<f64> = (1..=n).map(|k| span * k as f64 / n as f64).collect();
            let force = psi.iter().map(|p| mean + amp * libm::sin(f * p + phase)).collect();
            (psi, force)
        };
        let (psi, force) = signal(288, 4.0 * PI);
        for whole in [true, false] {
            let h = harmonic(&psi, &force, f, whole);
            assert!((h.thrust_amplitude_n - amp).abs() < 1e-9 * amp, "{whole}: {h:?}");
            assert!((h.thrust_phase_deg - phase * 180.0 / PI).abs() < 1e-9, "{whole}: {h:?}");
        }
        // One revolution of a 1.5/rev signal: the projection is wrong, the fit is right.
        let (psi, force) = signal(144, 2.0 * PI);
        let projected = harmonic(&psi, &force, f, true);
        assert!((projected.thrust_amplitude_n - amp).abs() > 0.1 * amp, "{projected:?}");
        let fitted = harmonic(&psi, &force, f, false);
        assert!((fitted.thrust_amplitude_n - amp).abs() < 1e-9 * amp, "{fitted:?}");
    }
}
