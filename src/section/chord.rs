//! Chord probes: where the 3D solver samples the wake-induced downwash on every section,
//! and the quadrature weights that turn those samples into the two integrals the loads
//! need.
//!
//! With `ξ = x/b ∈ [−1, 1]` from leading to trailing edge and `W(ξ)` the dimensionless
//! downwash (positive when it raises the lift: `W = α` for a flat plate at angle of attack
//! `α`), the section needs
//!
//! * `Q = (1/π) ∫ W(ξ) √((1+ξ)/(1−ξ)) dξ` — seed Eq. (10–11), the input of `C(k)`;
//! * `I = ∫ W(ξ) √(1−ξ²) dξ` — the apparent-mass integral, `L_nc = 2ρ V² b dI/dτ`.
//!
//! The default probes are the nodes of Gauss-Jacobi quadrature for the weight of `Q`
//! (Chebyshev polynomials of the third kind): `ξ_k = cos((2k−1)π/(2N+1))`,
//! `w_k = 2(1+ξ_k)/(2N+1)`. They make `Q` exact for a downwash polynomial of degree
//! `2N−1`, and for `N = 1` the single probe is the 3/4-chord point `ξ = 1/2` of Pistolesi's
//! theorem — the classic lifting line's collocation point. The weights of `I` are
//! interpolatory on the same nodes (exact for degree `N−1`).

use std::f64::consts::PI;

/// How the chord probes are spaced.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProbeSpacing {
    /// Gauss-Jacobi nodes of `Q`'s weight (the default).
    GaussJacobi,
    /// Uniformly spaced probes at the midpoints of `N` equal chord intervals (the paper's
    /// choice), with product-integration weights of the piecewise-linear interpolant.
    Uniform,
}

/// Probe positions and weights for one section (independent of its size).
#[derive(Clone, Debug, PartialEq)]
pub struct ChordProbes {
    /// Probe positions `ξ_k` (LE = −1, TE = +1).
    pub xi: Vec<f64>,
    /// Weights of `Q`: `Q ≈ Σ w_q[k] W(ξ_k)`.
    pub w_q: Vec<f64>,
    /// Weights of `I`: `I ≈ Σ w_i[k] W(ξ_k)`.
    pub w_i: Vec<f64>,
}

impl ChordProbes {
    /// `n ≥ 1` probes with the given spacing.
    pub fn new(n: usize, spacing: ProbeSpacing) -> Self {
        assert!(n >= 1, "at least one chord probe");
        match spacing {
            ProbeSpacing::GaussJacobi => Self::gauss_jacobi(n),
            ProbeSpacing::Uniform => Self::uniform(n),
        }
    }

    fn gauss_jacobi(n: usize) -> Self {
        let m = (2 * n + 1) as f64;
        let xi: Vec<f64> = (1..=n).map(|k| libm::cos((2 * k - 1) as f64 * PI / m)).collect();
        let w_q = xi.iter().map(|x| 2.0 * (1.0 + x) / m).collect();
        let w_i = interpolatory_weights(&xi, |x| libm::sqrt((1.0 - x * x).max(0.0)));
        Self { xi, w_q, w_i }
    }

    fn uniform(n: usize) -> Self {
        let h = 2.0 / n as f64;
        let xi: Vec<f64> = (0..n).map(|k| -1.0 + h * (k as f64 + 0.5)).collect();
        let w_q = piecewise_linear_weights(&xi, |x| libm::sqrt((1.0 + x) / (1.0 - x)) / PI);
        let w_i = piecewise_linear_weights(&xi, |x| libm::sqrt((1.0 - x * x).max(0.0)));
        Self { xi, w_q, w_i }
    }

    /// Number of probes.
    pub fn len(&self) -> usize {
        self.xi.len()
    }

    /// Always false: a section has at least one probe.
    pub fn is_empty(&self) -> bool {
        self.xi.is_empty()
    }

    /// `Q` of downwash samples at the probes.
    pub fn q(&self, w: &[f64]) -> f64 {
        self.w_q.iter().zip(w).map(|(a, b)| a * b).sum()
    }

    /// `I` of downwash samples at the probes.
    pub fn apparent_mass(&self, w: &[f64]) -> f64 {
        self.w_i.iter().zip(w).map(|(a, b)| a * b).sum()
    }
}

/// `∫ φ_k(ξ) ρ(ξ) dξ` for the interpolant of probe samples that `spacing` implies on the
/// probes `xi`: the Lagrange polynomial for [`ProbeSpacing::GaussJacobi`], the piecewise-
/// linear hats (constant beyond the end probes) for [`ProbeSpacing::Uniform`]. The weights
/// of [`ChordProbes::w_i`] are this with `ρ = √(1−ξ²)`; `ρ` may have integrable
/// `1/√(1∓ξ)` end singularities.
pub fn probe_weights(xi: &[f64], spacing: ProbeSpacing, rho: impl Fn(f64) -> f64) -> Vec<f64> {
    match spacing {
        ProbeSpacing::GaussJacobi => interpolatory_weights(xi, rho),
        ProbeSpacing::Uniform => piecewise_linear_weights(xi, rho),
    }
}

/// Gauss-Legendre-free fine quadrature on [−1, 1] in θ (ξ = −cos θ), midpoint rule with
/// many points: accurate for the smooth-times-endpoint-singular integrands used here,
/// because the substitution removes the `1/√(1−ξ²)` singularity.
fn theta_quadrature(f: impl Fn(f64) -> f64) -> f64 {
    const M: usize = 4096;
    let dth = PI / M as f64;
    (0..M)
        .map(|j| {
            let th = (j as f64 + 0.5) * dth;
            let x = -libm::cos(th);
            f(x) * libm::sin(th) * dth
        })
        .sum()
}

/// `∫ ℓ_k(ξ) ρ(ξ) dξ` for the Lagrange basis `ℓ_k` on `nodes`.
fn interpolatory_weights(nodes: &[f64], rho: impl Fn(f64) -> f64) -> Vec<f64> {
    (0..nodes.len())
        .map(|k| {
            theta_quadrature(|x| {
                let mut l = 1.0;
                for (j, xj) in nodes.iter().enumerate() {
                    if j != k {
                        l *= (x - xj) / (nodes[k] - xj);
                    }
                }
                l * rho(x)
            })
        })
        .collect()
}

/// `∫ φ_k(ξ) ρ(ξ) dξ` for the piecewise-linear hat functions `φ_k` on `nodes` (constant
/// extrapolation beyond the first and last node).
fn piecewise_linear_weights(nodes: &[f64], rho: impl Fn(f64) -> f64) -> Vec<f64> {
    let n = nodes.len();
    (0..n)
        .map(|k| {
            theta_quadrature(|x| {
                let hat = if n == 1 {
                    1.0
                } else if x <= nodes[0] {
                    if k == 0 {
                        1.0
                    } else {
                        0.0
                    }
                } else if x >= nodes[n - 1] {
                    if k == n - 1 {
                        1.0
                    } else {
                        0.0
                    }
                } else {
                    let left = k.checked_sub(1).map(|j| nodes[j]);
                    let right = nodes.get(k + 1).copied();
                    if x <= nodes[k] {
                        left.map_or(0.0, |l| ((x - l) / (nodes[k] - l)).max(0.0))
                    } else {
                        right.map_or(0.0, |r| ((r - x) / (r - nodes[k])).max(0.0))
                    }
                };
                hat * rho(x)
            })
        })
        .collect()
}
