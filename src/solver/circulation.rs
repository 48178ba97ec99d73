//! Phase 4 of a lifting-line step: the bound circulation `Γ_j = K_j (g0_j + g1_j Q_j)`
//! (with a polar, times the secant ratio `s(G_j)` at its own angle `G_j = g0_j + g1_j Q_j`,
//! [`StaticLift`]) with
//! `Q_j = Q_kin + Σ_k w_k (w_old + A Γ)`, by Newton's method on the affine fixed point,
//! starting from the last step's `Γ` (module docs of `solver`, phase 4). Free functions of
//! plain arrays: the step's samples, the sections' constants and states.

use super::dense::solve_dense;
use super::{SectionConstants, SectionModel, SolverError, StaticLift};
use crate::section::time_domain::{SectionFits, SectionState};

/// The converged circulation of a step and what the loads need of the iteration.
pub(super) struct Circulation {
    pub gamma: Vec<f64>,
    /// `a0 β V b` per section.
    pub kf: Vec<f64>,
    pub iterations: u32,
}

/// What a step's circulation equation is made of.
pub(super) struct StepSamples<'a> {
    /// Kinematic `Q` per section (rad).
    pub q_kin: &'a [f64],
    /// The known wake's samples `w_old[j·N_C + k]` and the new row's `a[(j·N_C + k)·n + m]`.
    pub w_old: &'a [f64],
    pub a: &'a [f64],
    /// The probes' weights in `Q`.
    pub w_q: &'a [f64],
}

/// The sections a step solves for: constants, sectional model, states at the step's start.
pub(super) struct StepSections<'a> {
    pub constants: &'a SectionConstants,
    pub model: SectionModel,
    /// Every section's fits.
    pub fits: &'a [SectionFits],
    pub states: &'a [SectionState],
    /// One per section.
    pub static_lift: Option<&'a [StaticLift]>,
    /// Time step (s).
    pub dt: f64,
}

/// How the iteration starts and stops.
pub(super) struct Iteration<'a> {
    /// The last step's circulation.
    pub gamma: &'a [f64],
    /// The last step's effective angles `α_E` (rad), for the frozen-ratio fallback (its
    /// ratios held at `s(α_E)`, which is `s(G)` in a steady state; only a start).
    pub alpha_e: &'a [f64],
    pub tolerance: f64,
    pub max_iterations: u32,
    pub step_no: usize,
}

/// The step's equation `Γ = F(Γ)`: `Q = qa + B Γ`, `Γ_j = kf_j (g0_j + g1_j Q_j)`, with a
/// polar times `s(g0_j + g1_j Q_j)`, the secant ratio at the section's own `G`
/// ([`StaticLift`]).
struct AffineStep<'a> {
    n: usize,
    qa: Vec<f64>,
    b: Vec<f64>,
    kf: Vec<f64>,
    g0: Vec<f64>,
    g1: Vec<f64>,
    static_lift: Option<&'a [StaticLift]>,
}

/// `kf_j = a0 β V b` per section: the bound circulation per unit `G` (both equations').
fn circulation_factors(sec: &SectionConstants) -> Vec<f64> {
    (0..sec.len()).map(|j| sec.lift_factor[j] * sec.speed[j] * sec.semichord[j]).collect()
}

fn affine_step<'a>(samples: &StepSamples, sections: &StepSections<'a>) -> AffineStep<'a> {
    let sec = sections.constants;
    let n = sec.len();
    let nc = samples.w_q.len();
    let mut qa = vec![0.0; n];
    let mut b = vec![0.0; n * n];
    for j in 0..n {
        let mut s = samples.q_kin[j];
        for k in 0..nc {
            s += samples.w_q[k] * samples.w_old[j * nc + k];
            for m in 0..n {
                b[j * n + m] += samples.w_q[k] * samples.a[(j * nc + k) * n + m];
            }
        }
        qa[j] = s;
    }
    let kf = circulation_factors(sec);
    let mut g0 = vec![0.0; n];
    let mut g1 = vec![0.0; n];
    for j in 0..n {
        let dtau = sec.speed[j] * sections.dt / sec.semichord[j];
        (g0[j], g1[j]) = sections.model.affine_circulation(&sections.fits[j], &sections.states[j], dtau);
    }
    // With a polar, Γ_j = kf_j G_j s(G_j), G_j = g0_j + g1_j Q_j: the polar's secant ratio at
    // the circulation's own angle G (`StaticLift`).
    AffineStep { n, qa, b, kf, g0, g1, static_lift: sections.static_lift }
}

impl AffineStep<'_> {
    /// Residual `r = F(Γ) − Γ` and, when asked, the Jacobian `J = I − diag(dF_j/dQ_j) B`
    /// (`dF/dQ = K g1`, with a polar `K g1 (s + G s')`); `frozen`: the secant ratios
    /// held at these values.
    fn residual(&self, gamma: &[f64], frozen: Option<&[f64]>, jac: Option<&mut [f64]>) -> Vec<f64> {
        let n = self.n;
        let (kf, g0, g1, b) = (&self.kf, &self.g0, &self.g1, &self.b);
        let mut r = vec![0.0; n];
        let mut slope = vec![0.0; n];
        for j in 0..n {
            let q: f64 = self.qa[j] + (0..n).map(|m| b[j * n + m] * gamma[m]).sum::<f64>();
            match self.static_lift {
                None => {
                    r[j] = kf[j] * (g0[j] + g1[j] * q) - gamma[j];
                    slope[j] = kf[j] * g1[j];
                }
                Some(sl) => {
                    let g = g0[j] + g1[j] * q;
                    let (ratio, d_ratio) = match frozen {
                        Some(s) => (s[j], 0.0),
                        None => sl[j].ratio(g),
                    };
                    r[j] = kf[j] * g * ratio - gamma[j];
                    slope[j] = kf[j] * (g1[j] * ratio + g * d_ratio * g1[j]);
                }
            }
        }
        if let Some(jac) = jac {
            for j in 0..n {
                for m in 0..n {
                    jac[j * n + m] = -slope[j] * b[j * n + m];
                }
                jac[j * n + j] += 1.0;
            }
        }
        r
    }
}

fn sum_sq(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>()
}

/// How one Newton start ended.
enum Newton {
    Converged(Vec<f64>),
    /// Out of iterations or a stalled line search: the section of the largest change and
    /// the normalized change.
    Failed(usize, f64),
}

/// Phase 4: the step's bound circulation.
///
/// Newton from the last step's Γ. With a polar the equation may have several roots past
/// stall, and a root the last step sat on may vanish (the stall hysteresis), so a start
/// whose line search stalls (λ below 10⁻⁶) or that runs out of iterations gives way to the
/// next one: no circulation, then half the last step's. Where all three fail (seen with
/// USLL on the NACA 23012's abrupt stall, a rough |r|² with minima that are not roots), the
/// step is solved with the secant ratio frozen at the last step's effective angle: affine,
/// so Newton's first correction is its root (the nonlinearity one step late for that step
/// only).
pub(super) fn solve_circulation(
    samples: &StepSamples,
    sections: &StepSections,
    it: &Iteration,
) -> Result<Circulation, SolverError> {
    solve_affine(affine_step(samples, sections), it)
}

/// A lifting line's steady circulation: `Γ_j = kf_j G_j` (with a polar times `s(G_j)`),
/// `G_j = g0_j + g1_j Q_j` the sections' steady responses, `Q = q_kin + B Γ` with `B`
/// (`n × n`, row-major) every filament's influence at unit ring strength when the whole
/// wake carries the bound circulation: the same equation as a step's
/// ([`solve_circulation`]) with the steady gains in place of one step's and the whole wake
/// in place of the new row, solved by the same Newton starts.
pub(super) fn solve_steady_circulation(
    q_kin: &[f64],
    b: Vec<f64>,
    steady: &[(f64, f64)],
    sections: &StepSections,
    it: &Iteration,
) -> Result<Circulation, SolverError> {
    let sec = sections.constants;
    let n = sec.len();
    let kf = circulation_factors(sec);
    let (g0, g1) = steady.iter().copied().unzip();
    let eq = AffineStep { n, qa: q_kin.to_vec(), b, kf, g0, g1, static_lift: sections.static_lift };
    solve_affine(eq, it)
}

/// [`solve_circulation`]'s Newton starts on the affine equation `eq`.
fn solve_affine(eq: AffineStep, it: &Iteration) -> Result<Circulation, SolverError> {
    let n = eq.n;
    let frozen: Vec<f64> = match eq.static_lift {
        Some(sl) => it.alpha_e.iter().zip(sl).map(|(&a, s)| s.ratio(a).0).collect(),
        None => Vec::new(),
    };
    let starts: Vec<(Vec<f64>, Option<&[f64]>)> = match eq.static_lift {
        None => vec![(it.gamma.to_vec(), None)],
        Some(_) => vec![
            (it.gamma.to_vec(), None),
            (vec![0.0; n], None),
            (it.gamma.iter().map(|g| 0.5 * g).collect(), None),
            (it.gamma.to_vec(), Some(&frozen[..])),
        ],
    };
    let mut iterations = 0;
    let mut failure = None;
    for (start, frozen) in starts {
        match newton(&eq, start, frozen, it, &mut iterations)? {
            Newton::Converged(gamma) => return Ok(Circulation { gamma, kf: eq.kf, iterations }),
            Newton::Failed(j, norm) => failure = Some((j, norm)),
        }
    }
    let (j, norm) = failure.unwrap_or((0, f64::NAN));
    Err(SolverError {
        step: it.step_no,
        section: Some(j),
        message: format!("no convergence in {iterations} iterations (change {norm:.3e})"),
    })
}

/// Newton's iteration on `eq` from `gamma` (with the secant ratios `frozen`, if given),
/// counting into `iterations`.
fn newton(
    eq: &AffineStep,
    mut gamma: Vec<f64>,
    frozen: Option<&[f64]>,
    it: &Iteration,
    iterations: &mut u32,
) -> Result<Newton, SolverError> {
    let n = eq.n;
    let mut tries = 0;
    loop {
        *iterations += 1;
        tries += 1;
        let mut jac = vec![0.0; n * n];
        let r = eq.residual(&gamma, frozen, Some(&mut jac));
        let r_sq = sum_sq(&r);
        let mut delta = solve_dense(&jac, &r, n).ok_or_else(|| SolverError {
            step: it.step_no,
            section: None,
            message: "singular iteration matrix".into(),
        })?;
        // The full Newton step measures the convergence.
        let mut change: f64 = 0.0;
        let mut scale: f64 = 0.0;
        for j in 0..n {
            change = change.max(delta[j].abs());
            scale = scale.max((gamma[j] + delta[j]).abs());
        }
        let norm = if scale > 0.0 { change / scale } else { change };
        let mut lambda = 1.0;
        if eq.static_lift.is_some() && norm >= it.tolerance {
            lambda = line_search(eq, &gamma, &delta, frozen, r_sq);
            delta.iter_mut().for_each(|d| *d *= lambda);
        }
        for j in 0..n {
            gamma[j] += delta[j];
        }
        if let Some(j) = gamma.iter().position(|g| !g.is_finite()) {
            return Err(SolverError {
                step: it.step_no,
                section: Some(j),
                message: "bound circulation is not finite".into(),
            });
        }
        if norm < it.tolerance {
            return Ok(Newton::Converged(gamma));
        }
        if tries >= it.max_iterations || lambda <= 1e-6 {
            let j = (0..n).max_by(|&x, &y| delta[x].abs().total_cmp(&delta[y].abs())).unwrap_or(0);
            return Ok(Newton::Failed(j, norm));
        }
    }
}

/// A polar's kinks can send a full Newton step past the root onto another interval: the
/// step `λ` halved from 1 until `|r|²` falls by Armijo's rule
/// (`|r(Γ + λδ)|² ≤ (1 − 10⁻⁴ λ)|r(Γ)|²`, `r_sq` = `|r(Γ)|²`); on the polar's linear part
/// the full step is the root and is kept. Stops below 10⁻⁶.
fn line_search(eq: &AffineStep, gamma: &[f64], delta: &[f64], frozen: Option<&[f64]>, r_sq: f64) -> f64 {
    let mut lambda = 1.0;
    while lambda > 1e-6 {
        let trial: Vec<f64> = gamma.iter().zip(delta).map(|(g, d)| g + lambda * d).collect();
        if sum_sq(&eq.residual(&trial, frozen, None)) <= (1.0 - 1e-4 * lambda) * r_sq {
            break;
        }
        lambda *= 0.5;
    }
    lambda
}
