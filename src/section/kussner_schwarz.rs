//! The Küssner-Schwarz solution of the linearized thin airfoil in arbitrary motion
//! (seed Eqs. 1–19 and 23–25; Küssner & Schwarz 1940, NACA TM-991; Bisplinghoff, Ashley &
//! Halfman, *Aeroelasticity*, §5-6), in this crate's normalization.
//!
//! # Normalization (the seed's Eq. 4 has slips; this is the one used and tested)
//!
//! Lengths in semichords (`ξ = x/b`, LE −1, TE +1), time `τ = tV/b`, `′ = d/dτ`,
//! `θ = arccos ξ` (so `θ = π` at the LE). The section's upward displacement is
//! `w(ξ, τ) = b Σ_m ψ_m(ξ) q_m(τ)` with dimensionless shapes [`Shape`] and coordinates
//! `q_m`. The dimensionless downwash that raises the lift is
//!
//! `W(ξ, τ) = −Σ_m (ψ_m′(ξ) q_m + ψ_m(ξ) q_m′) + W_i(ξ, τ)`      (seed Eqs. 1, 3, 23)
//!
//! (`W = α` for a flat plate at angle of attack `α`); `W_i = −v_i/V` is any extra
//! downwash, e.g. the wake's, sampled at chord probes. Its cosine coefficients are
//!
//! `P_n = (1/π) ∫ W cos nθ /√(1−ξ²) dξ = (1/π) ∫_0^π W cos nθ dθ`, so that
//! `W = P0 + 2 Σ_{n≥1} P_n cos nθ`                              (seed Eq. 4, `1/(πb)` → `1/π`)
//!
//! and the pressure jump (upper minus lower) is (seed Eqs. 5–6)
//!
//! `Δp = −2ρV² [a0 √((1−ξ)/(1+ξ)) + 2 Σ_{n≥1} a_n sin nθ]`,
//! `a0 = C·Q − P1`, `a_n = P_n + (P_{n−1}′ − P_{n+1}′)/(2n)`, `Q = P0 + P1`,
//!
//! with `C·Q` Theodorsen's lift deficiency acting on `Q` (`C(k) Q̃` in the frequency
//! domain, the state-space `CQ` of [`super::time_domain`] in the time domain).
//!
//! The generalized force on shape `ψ_m`, per unit span, is `f_m = −b ∫ Δp ψ_m dξ`
//! (seed Eq. 14; the work of the pressure on `δq_m` is `b f_m δq_m`). For `ψ = 1` (heave
//! up) `f` is the lift `L`; for `ψ = −(ξ − ξ0)` (pitch nose-up about `ξ0`) `f = M/b`,
//! `M = b² ∫ (ξ − ξ0) Δp dξ` the nose-up moment. Everything here is the coefficient
//! `F_m = f_m / (ρ V² b)`; so `F` of heave is `C_L = L/(ρV²b)` and `F` of pitch is
//! `C_M = M/(ρV²b²)`.
//!
//! # Matrices (seed Eqs. 16, 18 with `1/(πb)` → `1/π`)
//!
//! `P = A q + B q′ + t`, `Q = hᵀ q + lᵀ q′ + γ`, and
//!
//! `F = 4 β g (C·Q) + 2 [C B q″ + (C A + D B) q′ + D A q + C t′ + D t]`   (seed Eqs. 19, 24)
//!
//! (`C B q″` — the seed's Eq. 24 prints `q̇`, a slip). The frequency-domain form for
//! `q = q̂ e^{ikτ}` is `F̂ = 4βg C(k)(h + ik l)ᵀ q̂ + 2[−k² CB + ik(CA + DB) + DA] q̂`
//! (seed Eqs. 15, 17). `β` is the Prandtl-Glauert factor on the circulatory part. With
//! `A, B` of `N + 1` rows (`n = 0…N`) and `C, D` of `N + 1` columns:
//!
//! * `A_nr = −(1/π)∫ cos nθ ψ_r′ /√(1−ξ²) dξ`, `B_nr = −(1/π)∫ cos nθ ψ_r /√(1−ξ²) dξ`;
//! * `C_m0 = ∫ √(1−ξ²) ψ_m`, `C_m1 = ∫ ξ√(1−ξ²) ψ_m`,
//!   `C_mn = ∫ (sin(n+1)θ/(n+1) − sin(n−1)θ/(n−1)) ψ_m` (n ≥ 2);
//! * `D_m0 = 0`, `D_m1 = ∫ (2ξ+1)√((1−ξ)/(1+ξ)) ψ_m`, `D_mn = 2∫ sin nθ ψ_m` (n ≥ 2);
//! * `g_m = ½ ∫ √((1−ξ)/(1+ξ)) ψ_m`, `h_r = −(1/π)∫ √((1+ξ)/(1−ξ)) ψ_r′`,
//!   `l_r = −(1/π)∫ √((1+ξ)/(1−ξ)) ψ_r`.
//!
//! `C` and `D` sum `a_n` up to `n = N + 1`, so the loads are exact for a downwash with
//! cosine terms up to `N`. Heave has `4g = 2π`, pitch about `ξ0` has `4g = 2π(ξ0 + ½)`.
//! All integrals are taken in `θ` with the `n_quad`-point midpoint rule, which is
//! Gauss-Chebyshev quadrature of the first kind: the `1/√(1−ξ²)` weights are exact and
//! the rule is exact for trigonometric integrands of degree below `2 n_quad`.
//!
//! # Arbitrary downwash at chord probes (seed Eqs. 23–25)
//!
//! [`ProbeProjection`] turns downwash samples `W_i(ξ_k)` at the probes of a
//! [`ChordProbes`] into `t_n = (1/π)∫ W_i cos nθ/√(1−ξ²) dξ` and
//! `γ = (1/π)∫ W_i √((1+ξ)/(1−ξ)) dξ` (seed Eq. 25 with `W_i = −v_i/V`), integrating the
//! interpolant the probe spacing implies (polynomial on Gauss-Jacobi probes, piecewise
//! linear on uniform ones).

use super::chord::{probe_weights, ChordProbes, ProbeSpacing};
use super::complex::Complex;
use super::mean_line::MeanLine;
use std::f64::consts::PI;

/// A chordwise shape function: the upward displacement per unit generalized coordinate,
/// in semichords, `w/b = ψ(ξ) q`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Shape {
    /// `ψ = 1`: heave, `q = z/b` upward.
    Heave,
    /// `ψ = −1`: plunge, `q = h/b` positive down (Theodorsen's `h`).
    Plunge,
    /// `ψ = −(ξ − axis)`: pitch nose-up about `ξ = axis` (Theodorsen's `a`), `q = α` (rad).
    Pitch { axis: f64 },
    /// `ψ = z_c/b = 2 z_c/c`: the steady camber line, `q = 1`.
    Camber(MeanLine),
}

impl Shape {
    /// `ψ(ξ)` (dimensionless).
    pub fn value(&self, xi: f64) -> f64 {
        match *self {
            Shape::Heave => 1.0,
            Shape::Plunge => -1.0,
            Shape::Pitch { axis } => -(xi - axis),
            Shape::Camber(line) => 2.0 * line.camber(xi),
        }
    }

    /// `dψ/dξ` (dimensionless).
    pub fn slope(&self, xi: f64) -> f64 {
        match *self {
            Shape::Heave | Shape::Plunge => 0.0,
            Shape::Pitch { .. } => -1.0,
            Shape::Camber(line) => line.slope(xi),
        }
    }
}

/// Default number of quadrature points in θ.
pub const DEFAULT_QUADRATURE: usize = 1024;

/// The Küssner-Schwarz matrices for `inputs` (the motion's shapes, columns of `A`, `B`,
/// entries of `h`, `l`) and `outputs` (the shapes the loads are projected on, rows of `C`,
/// `D`, entries of `g`). All dimensionless, see the module docs.
#[derive(Clone, Debug, PartialEq)]
pub struct KussnerSchwarz {
    /// Highest cosine term `N`.
    pub n_terms: usize,
    /// `A[n][r]`, `(N+1) × inputs`.
    pub a: Vec<Vec<f64>>,
    /// `B[n][r]`, `(N+1) × inputs`.
    pub b: Vec<Vec<f64>>,
    /// `C[m][n]`, `outputs × (N+1)`.
    pub c: Vec<Vec<f64>>,
    /// `D[m][n]`, `outputs × (N+1)`.
    pub d: Vec<Vec<f64>>,
    /// `g[m]`, outputs.
    pub g: Vec<f64>,
    /// `h[r]`, inputs.
    pub h: Vec<f64>,
    /// `l[r]`, inputs.
    pub l: Vec<f64>,
}

impl KussnerSchwarz {
    /// Builds the matrices with cosine terms `0..=n_terms` and `n_quad` quadrature points.
    pub fn new(inputs: &[Shape], outputs: &[Shape], n_terms: usize, n_quad: usize) -> Self {
        let np = n_terms + 1;
        let mut a = vec![vec![0.0; inputs.len()]; np];
        let mut b = vec![vec![0.0; inputs.len()]; np];
        let mut c = vec![vec![0.0; np]; outputs.len()];
        let mut d = vec![vec![0.0; np]; outputs.len()];
        let mut g = vec![0.0; outputs.len()];
        let mut h = vec![0.0; inputs.len()];
        let mut l = vec![0.0; inputs.len()];
        let dth = PI / n_quad as f64;
        for j in 0..n_quad {
            let th = (j as f64 + 0.5) * dth;
            let (s1, x) = (libm::sin(th), libm::cos(th));
            for (r, shape) in inputs.iter().enumerate() {
                let (psi, dpsi) = (shape.value(x), shape.slope(x));
                for n in 0..np {
                    let cn = libm::cos(n as f64 * th);
                    a[n][r] -= cn * dpsi * dth / PI;
                    b[n][r] -= cn * psi * dth / PI;
                }
                // √((1+ξ)/(1−ξ)) dξ = (1 + cos θ) dθ
                h[r] -= (1.0 + x) * dpsi * dth / PI;
                l[r] -= (1.0 + x) * psi * dth / PI;
            }
            for (m, shape) in outputs.iter().enumerate() {
                // dξ = sin θ dθ; √((1−ξ)/(1+ξ)) dξ = (1 − cos θ) dθ
                let w = shape.value(x) * dth;
                g[m] += 0.5 * (1.0 - x) * w;
                c[m][0] += s1 * s1 * w;
                if np > 1 {
                    c[m][1] += x * s1 * s1 * w;
                    d[m][1] += (2.0 * x + 1.0) * (1.0 - x) * w;
                }
                for n in 2..np {
                    let nf = n as f64;
                    let up = libm::sin((nf + 1.0) * th) / (nf + 1.0);
                    let down = libm::sin((nf - 1.0) * th) / (nf - 1.0);
                    c[m][n] += (up - down) * s1 * w;
                    d[m][n] += 2.0 * libm::sin(nf * th) * s1 * w;
                }
            }
        }
        Self { n_terms, a, b, c, d, g, h, l }
    }

    /// Square set (`inputs = outputs`, the seed's aeroelastic form) with
    /// [`DEFAULT_QUADRATURE`] points.
    pub fn square(shapes: &[Shape], n_terms: usize) -> Self {
        Self::new(shapes, shapes, n_terms, DEFAULT_QUADRATURE)
    }

    /// `Q = hᵀ q + lᵀ q′` of the motion (seed Eq. 11, dimensionless).
    pub fn q_of_motion(&self, q: &[f64], dq: &[f64]) -> f64 {
        dot(&self.h, q) + dot(&self.l, dq)
    }

    /// Cosine coefficients `P = A q + B q′` of the motion's downwash (seed Eq. 4).
    pub fn p_of_motion(&self, q: &[f64], dq: &[f64]) -> Vec<f64> {
        (0..=self.n_terms).map(|n| dot(&self.a[n], q) + dot(&self.b[n], dq)).collect()
    }

    /// Generalized force coefficients `F_m = f_m/(ρV²b)` in the time domain (seed Eq. 24):
    /// `cq` is the state-space `C·Q` (of motion plus extra downwash), `beta` the
    /// Prandtl-Glauert factor, `q, dq, ddq` the coordinates and their τ-derivatives,
    /// `t, dt` the extra downwash's cosine coefficients and their τ-derivatives (empty
    /// slices for none).
    #[allow(clippy::too_many_arguments)]
    pub fn loads(&self, cq: f64, beta: f64, q: &[f64], dq: &[f64], ddq: &[f64], t: &[f64], dt: &[f64]) -> Vec<f64> {
        // P = A q + B q′ + t, P′ = A q′ + B q″ + t′.
        let np = self.n_terms + 1;
        let p: Vec<f64> =
            (0..np).map(|n| dot(&self.a[n], q) + dot(&self.b[n], dq) + t.get(n).copied().unwrap_or(0.0)).collect();
        let dp: Vec<f64> =
            (0..np).map(|n| dot(&self.a[n], dq) + dot(&self.b[n], ddq) + dt.get(n).copied().unwrap_or(0.0)).collect();
        (0..self.g.len())
            .map(|m| 4.0 * beta * self.g[m] * cq + 2.0 * (dot(&self.c[m], &dp) + dot(&self.d[m], &p)))
            .collect()
    }

    /// Frequency response `F̂[m][r]` per unit `q̂_r` at reduced frequency `k` with lift
    /// deficiency `c_k` (seed Eqs. 15, 17).
    pub fn frequency_response(&self, k: f64, c_k: Complex, beta: f64) -> Vec<Vec<Complex>> {
        let ik = Complex::new(0.0, k);
        let np = self.n_terms + 1;
        (0..self.g.len())
            .map(|m| {
                (0..self.h.len())
                    .map(|r| {
                        // P̂_n = (A_nr + ik B_nr) q̂_r; Q̂ = (h_r + ik l_r) q̂_r
                        let q = Complex::new(self.h[r], k * self.l[r]);
                        let mut f = c_k * q * (4.0 * beta * self.g[m]);
                        for n in 0..np {
                            let p = Complex::new(self.a[n][r], k * self.b[n][r]);
                            f = f + p * (ik * self.c[m][n] + Complex::new(self.d[m][n], 0.0)) * 2.0;
                        }
                        f
                    })
                    .collect()
            })
            .collect()
    }

    /// Frequency response `F̂[m]` to an extra downwash with cosine coefficients `t̂` and
    /// `γ̂` (seed Eq. 24 in the frequency domain).
    pub fn downwash_response(&self, k: f64, c_k: Complex, beta: f64, t: &[Complex], gamma: Complex) -> Vec<Complex> {
        let ik = Complex::new(0.0, k);
        (0..self.g.len())
            .map(|m| {
                let mut f = c_k * gamma * (4.0 * beta * self.g[m]);
                for (n, tn) in t.iter().enumerate().take(self.n_terms + 1) {
                    f = f + *tn * (ik * self.c[m][n] + Complex::new(self.d[m][n], 0.0)) * 2.0;
                }
                f
            })
            .collect()
    }
}

/// Cosine coefficients `P_n = (1/π)∫_0^π W(cos θ) cos nθ dθ`, `n = 0…n_terms`, of a
/// downwash given as a function of `ξ`, and its `Q = (1/π)∫_0^π W (1 + cos θ) dθ`, by the
/// `n_quad`-point Gauss-Chebyshev rule (seed Eqs. 4, 10).
pub fn cosine_coefficients(w: impl Fn(f64) -> f64, n_terms: usize, n_quad: usize) -> (Vec<f64>, f64) {
    let dth = PI / n_quad as f64;
    let mut p = vec![0.0; n_terms + 1];
    let mut q = 0.0;
    for j in 0..n_quad {
        let th = (j as f64 + 0.5) * dth;
        let x = libm::cos(th);
        let wx = w(x) * dth / PI;
        for (n, pn) in p.iter_mut().enumerate() {
            *pn += libm::cos(n as f64 * th) * wx;
        }
        q += (1.0 + x) * wx;
    }
    (p, q)
}

/// Linear maps from downwash samples at chord probes to `t_n` (n = 0…N) and `γ`
/// (seed Eq. 25, normalized as in the module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct ProbeProjection {
    /// `t_n ≈ Σ_k t_weights[n][k] W(ξ_k)`.
    pub t_weights: Vec<Vec<f64>>,
    /// `γ ≈ Σ_k gamma_weights[k] W(ξ_k)` (the probes' `w_q`).
    pub gamma_weights: Vec<f64>,
}

impl ProbeProjection {
    /// Weights for `probes` laid out with `spacing`, cosine terms `0..=n_terms`.
    pub fn new(probes: &ChordProbes, spacing: ProbeSpacing, n_terms: usize) -> Self {
        let t_weights = (0..=n_terms)
            .map(|n| {
                probe_weights(&probes.xi, spacing, |x| {
                    let th = libm::acos(x.clamp(-1.0, 1.0));
                    libm::cos(n as f64 * th) / (PI * libm::sqrt((1.0 - x * x).max(1e-300)))
                })
            })
            .collect();
        Self { t_weights, gamma_weights: probes.w_q.clone() }
    }

    /// `t_n` of the samples `w` (one per probe).
    pub fn t(&self, w: &[f64]) -> Vec<f64> {
        self.t_weights.iter().map(|row| dot(row, w)).collect()
    }

    /// `t̂_n` of complex samples (harmonic downwash).
    pub fn t_complex(&self, w: &[Complex]) -> Vec<Complex> {
        self.t_weights.iter().map(|row| row.iter().zip(w).fold(Complex::default(), |s, (a, b)| s + *b * *a)).collect()
    }

    /// `γ` of the samples `w`.
    pub fn gamma(&self, w: &[f64]) -> f64 {
        dot(&self.gamma_weights, w)
    }

    /// `γ̂` of complex samples.
    pub fn gamma_complex(&self, w: &[Complex]) -> Complex {
        self.gamma_weights.iter().zip(w).fold(Complex::default(), |s, (a, b)| s + *b * *a)
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}
