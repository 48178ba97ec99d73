//! Blade-element momentum theory (BEMT) for a rotor in hover and axial flight: the third
//! model beside USLL and LL, instant, for cross-checks and sweeps. It reads the same rotor
//! (sections, chord, pitch, lift slope with the same Prandtl-Glauert factor, and the same
//! [`Airfoil`]: zero-lift angle, drag, or polar) and needs no wake.
//!
//! ## The equations (Leishman, *Principles of Helicopter Aerodynamics*, 2nd ed., §3.4–3.5;
//! Glauert's annulus balance with Prandtl's tip-loss factor, and swirl as in wind-turbine
//! and propeller BEMT)
//!
//! Each section at radius `r` (width `dr`) is an annulus of the disk. With the axial
//! induced velocity `v` and the swirl (tangential induced) velocity `u` at the disk, the
//! section sees `U_P = V + v` through the disk and `U_T = Ω r − u` in the plane, at inflow
//! angle `φ = atan2(U_P, U_T)` and speed `W = √(U_P² + U_T²)`. The blade element gives, per
//! blade and unit span, `L' = ½ρW²c c_l(α)`, `D' = ½ρW²c c_d(α)`, `α = θ − φ`,
//! `c_l = a₀β (α − α_L0)` (with an airfoil polar `c_l = β c_l,polar(α)`, `c_d = c_d,polar(α)`,
//! stall included; the annulus equation may then have several roots, and the one nearest
//! the undisturbed angle is kept as below), and so
//! `dT = N_b (L' cos φ − D' sin φ) dr`, `dQ = N_b (L' sin φ + D' cos φ) r dr`.
//! Momentum through the annulus, with the loss factor `F`:
//! `dT = 4π r ρ F |U_P| v dr`, `dQ = 4π r² ρ F |U_P| u dr` (the far wake has `2v`, `2u`).
//! With the local solidity `σ' = N_b c / (2π r)`, `C_n = c_l cos φ − c_d sin φ`,
//! `C_t = c_l sin φ + c_d cos φ` and `k_n = σ' C_n / (4F|sin φ|)`, `k_t = σ' C_t / (4F|sin φ|)`
//! the two balances read `v = W k_n`, `u = W k_t`; putting them into `U_P = W sin φ`,
//! `U_T = W cos φ` and eliminating `W` leaves one equation in `φ`:
//!
//! `R(φ) = V (cos φ + k_t) − Ω r (sin φ − k_n) = 0`, then `W = Ω r / (cos φ + k_t)`.
//!
//! In hover (`V = 0`) it is `4F sin²φ = σ' C_n`, Leishman's eq. 3.58 without the small
//! angles. Without swirl `k_t` is dropped (`U_T = Ω r`). Prandtl's factors (Leishman eq.
//! 3.98) are `F = (2/π) acos(e^{−f})`, `f_tip = (N_b/2)(R − r)/(r |sin φ|)` and at the root
//! `f_root = (N_b/2)(r − r₀)/(r₀ |sin φ|)` (as in Ning, *Wind Energy* 17, 2014), `r₀` the
//! root cutout (no root loss when `r₀ = 0`).
//!
//! The root is found without a start guess: `R` is sampled on `φ ∈ (0, π/2)` (and on
//! `(−π/2, 0)`, reversed flow, when that half holds no root), each sign change is bisected to
//! the last bit, and of the roots with `W > 0` the one nearest the undisturbed angle
//! `φ₀ = atan2(V, Ω r)` is kept. Plain bisection and `libm` keep native and wasm equal.
//!
//! ## Motion: quasi-steady
//!
//! A rotor with pitch or flap harmonics is solved at every time step with the instantaneous
//! pitch `θ(t)` and the flap velocity added to the axial flow (`V + ż_tip r/R`), the inflow
//! in equilibrium with the loads at once: no dynamic inflow, no shed wake, no pitch-rate
//! term. Its harmonics are therefore the quasi-steady reference the unsteady models depart
//! from.

use super::Rotor;
use crate::motion::eval_sum;
use crate::section::airfoil::Airfoil;
use crate::solver::{LiftingSystem, SolverError};
use std::f64::consts::PI;

/// Which parts of the theory are on (all, by default; the closed-form tests switch them off).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BemtOptions {
    /// Prandtl's tip-loss factor.
    pub tip_loss: bool,
    /// Prandtl's root-loss factor (only with a root cutout).
    pub root_loss: bool,
    /// Swirl: the tangential induced velocity from the annulus torque balance.
    pub swirl: bool,
}

impl Default for BemtOptions {
    fn default() -> Self {
        Self { tip_loss: true, root_loss: true, swirl: true }
    }
}

/// One annulus' data, SI units and radians.
#[derive(Clone, Copy, Debug)]
pub struct Annulus<'a> {
    /// Radius of the section (m).
    pub r: f64,
    /// Tip radius (m).
    pub tip_radius: f64,
    /// Root cutout (m).
    pub root_radius: f64,
    /// Number of blades.
    pub blades: u32,
    /// Chord (m).
    pub chord: f64,
    /// Pitch θ (rad).
    pub pitch: f64,
    /// Rotor speed Ω (rad/s).
    pub omega: f64,
    /// Axial flow V through the disk without induction (m/s), positive climbing.
    pub axial_speed: f64,
    /// Lift slope times the Prandtl-Glauert factor, `a₀β` (1/rad).
    pub lift_factor: f64,
    /// The section airfoil: linear, `c_l = a₀β (α − α_L0)` with its drag
    /// ([`Airfoil::drag_coefficient`], as the lifting lines read it), or with a polar
    /// `c_l = β c_l,polar(α)`, `c_d = c_d,polar(α)` (α to the chord, `β = lift_factor / a₀`).
    pub airfoil: &'a Airfoil,
}

/// The solved annulus.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AnnulusSolution {
    /// Inflow angle φ (rad).
    pub phi: f64,
    /// Angle of attack α = θ − φ (rad).
    pub alpha: f64,
    /// Resultant speed W (m/s).
    pub speed: f64,
    /// Axial induced velocity v at the disk (m/s), positive down the thrust.
    pub induced_axial: f64,
    /// Swirl velocity u at the disk (m/s), in the sense of rotation.
    pub induced_swirl: f64,
    /// Prandtl's loss factor F (tip × root).
    pub loss: f64,
    /// Lift coefficient.
    pub cl: f64,
    /// Drag coefficient.
    pub cd: f64,
    /// Lift per unit span, one blade (N/m).
    pub lift: f64,
    /// Thrust per unit span, one blade (N/m).
    pub thrust: f64,
    /// Torque per unit span, one blade (N m/m).
    pub torque: f64,
    /// Bound circulation `½ W c c_l` (m²/s).
    pub circulation: f64,
}

/// Prandtl's loss factor `(2/π) acos(e^{−f})`.
fn prandtl(f: f64) -> f64 {
    2.0 / PI * libm::acos(libm::exp(-f))
}

impl Annulus<'_> {
    fn loss(&self, sin_phi: f64, o: BemtOptions) -> f64 {
        let nb2 = 0.5 * self.blades as f64;
        let s = sin_phi.abs();
        let mut f = 1.0;
        if o.tip_loss {
            f *= prandtl(nb2 * (self.tip_radius - self.r) / (self.r * s));
        }
        if o.root_loss && self.root_radius > 0.0 {
            f *= prandtl(nb2 * (self.r - self.root_radius) / (self.root_radius * s));
        }
        f
    }

    /// `(c_l, c_d, C_n, C_t, k_n, k_t, F)` at inflow angle `phi`.
    fn coefficients(&self, phi: f64, o: BemtOptions) -> [f64; 7] {
        let (s, c) = (libm::sin(phi), libm::cos(phi));
        let alpha = self.pitch - phi;
        let (cl, cd) = match self.airfoil.polar() {
            Some(polar) => {
                let beta = self.lift_factor / self.airfoil.lift_slope();
                (beta * polar.cl(alpha), polar.cd(alpha))
            }
            None => (self.lift_factor * (alpha - self.airfoil.zero_lift_angle()), self.airfoil.drag_coefficient(alpha)),
        };
        let cn = cl * c - cd * s;
        let ct = cl * s + cd * c;
        let f = self.loss(s, o);
        let local_solidity = self.blades as f64 * self.chord / (2.0 * PI * self.r);
        let k = local_solidity / (4.0 * f * s.abs());
        let kt = if o.swirl { k * ct } else { 0.0 };
        [cl, cd, cn, ct, k * cn, kt, f]
    }

    /// The residual `R(φ)` of the annulus equation (m/s).
    pub fn residual(&self, phi: f64, o: BemtOptions) -> f64 {
        let [_, _, _, _, kn, kt, _] = self.coefficients(phi, o);
        self.axial_speed * (libm::cos(phi) + kt) - self.omega * self.r * (libm::sin(phi) - kn)
    }

    /// The resultant speed `W = Ω r / (cos φ + k_t)` at a root `phi` (m/s).
    fn speed_at(&self, phi: f64, o: BemtOptions) -> f64 {
        let [_, _, _, _, _, kt, _] = self.coefficients(phi, o);
        self.omega * self.r / (libm::cos(phi) + kt)
    }

    /// The annulus' state at a root `phi` of the residual, with air density `rho`.
    fn solution(&self, phi: f64, rho: f64, o: BemtOptions) -> AnnulusSolution {
        self.state(phi, self.speed_at(phi, o), rho, o)
    }

    /// The annulus with no induced flow, at the undisturbed inflow angle `phi0`, where its
    /// blade element carries no normal force (`C_n(φ₀) = 0`: a symmetric section at zero
    /// pitch in hover); `None` where it carries some. The momentum balance holds there with
    /// `v = 0` and the residual's root is `φ₀` itself, which the root search cannot take: in
    /// hover `φ₀ = 0`, where `k = σ'/(4F sin φ)` is infinite and `k C_n` is 0/0 (the search
    /// samples from ±1e-9 on, where the residual has one sign on each side). The section's
    /// drag still costs torque: `½ρW²c C_t r` with `W = √(V∞² + (Ωr)²)`.
    fn unloaded(&self, phi0: f64, rho: f64, o: BemtOptions) -> Option<AnnulusSolution> {
        (self.coefficients(phi0, o)[2] == 0.0)
            .then(|| self.state(phi0, libm::hypot(self.axial_speed, self.omega * self.r), rho, o))
    }

    /// The annulus' state at inflow angle `phi` and resultant speed `w` (m/s), with air
    /// density `rho`.
    fn state(&self, phi: f64, w: f64, rho: f64, o: BemtOptions) -> AnnulusSolution {
        let [cl, cd, cn, ct, _, _, f] = self.coefficients(phi, o);
        let q = 0.5 * rho * w * w * self.chord;
        let lift = q * cl;
        AnnulusSolution {
            phi,
            alpha: self.pitch - phi,
            speed: w,
            induced_axial: w * libm::sin(phi) - self.axial_speed,
            induced_swirl: if o.swirl { self.omega * self.r - w * libm::cos(phi) } else { 0.0 },
            loss: f,
            cl,
            cd,
            lift,
            thrust: q * cn,
            torque: q * ct * self.r,
            circulation: 0.5 * w * self.chord * cl,
        }
    }

    /// Bisects a sign change of the residual in `[a, b]` to the last bit.
    fn bisect(&self, mut a: f64, mut b: f64, mut ra: f64, o: BemtOptions) -> f64 {
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if m <= a || m >= b {
                break;
            }
            let rm = self.residual(m, o);
            if rm == 0.0 {
                return m;
            }
            if (rm < 0.0) == (ra < 0.0) {
                a = m;
                ra = rm;
            } else {
                b = m;
            }
        }
        0.5 * (a + b)
    }

    /// The roots of the residual with `W > 0` on one half, `sign` = +1 for `(0, π/2)`, −1 for
    /// `(−π/2, 0)`, sampled on a grid that crowds toward `φ = 0` (light loads, near the tip).
    fn roots(&self, sign: f64, o: BemtOptions) -> Vec<f64> {
        const SAMPLES: usize = 96;
        let grid = |k: usize| {
            let x = k as f64 / SAMPLES as f64;
            sign * (1e-9 + (0.5 * PI - 2e-9) * x * x)
        };
        let mut out = Vec::new();
        let mut a = grid(0);
        let mut ra = self.residual(a, o);
        for k in 1..=SAMPLES {
            let b = grid(k);
            let rb = self.residual(b, o);
            if ra.is_finite() && rb.is_finite() && (ra < 0.0) != (rb < 0.0) {
                let (lo, hi, rlo) = if a < b { (a, b, ra) } else { (b, a, rb) };
                let phi = if ra == 0.0 { a } else { self.bisect(lo, hi, rlo, o) };
                let w = self.speed_at(phi, o);
                if w.is_finite() && w > 0.0 {
                    out.push(phi);
                }
            }
            a = b;
            ra = rb;
        }
        out
    }

    /// Solves the annulus; `Err` when momentum and blade element have no common state.
    pub fn solve(&self, rho: f64, o: BemtOptions) -> Result<AnnulusSolution, String> {
        let phi0 = libm::atan2(self.axial_speed, self.omega * self.r);
        let mut roots = self.roots(1.0, o);
        if roots.is_empty() {
            roots = self.roots(-1.0, o);
        }
        let best = roots.into_iter().min_by(|a, b| (a - phi0).abs().total_cmp(&(b - phi0).abs()));
        match best {
            Some(phi) => Ok(self.solution(phi, rho, o)),
            None => self.unloaded(phi0, rho, o).ok_or_else(|| {
                format!(
                    "no blade-element momentum solution at r = {:.4} m (pitch {:.2} deg, axial flow {:.3} m/s)",
                    self.r,
                    self.pitch * 180.0 / PI,
                    self.axial_speed
                )
            }),
        }
    }
}

/// One time step's BEMT loads, all sections of blade 0.
#[derive(Clone, Debug, Default)]
pub struct BemtLoads {
    /// Time (s).
    pub t: f64,
    /// Per section, root to tip.
    pub sections: Vec<AnnulusSolution>,
    /// Total thrust, all blades (N).
    pub thrust: f64,
    /// Total torque, all blades (N m).
    pub torque: f64,
}

/// The annulus of section `j` of `rotor` at time `t` (instantaneous pitch and flap velocity).
pub fn annulus(rotor: &Rotor, j: usize, t: f64) -> Annulus<'_> {
    let (th, _, _) = eval_sum(&rotor.pitch_harmonics, t);
    let (_, z_d, _) = eval_sum(&rotor.flap_harmonics, t);
    let r = rotor.r[j];
    Annulus {
        r,
        tip_radius: rotor.radius,
        root_radius: rotor.nodes_r[0],
        blades: rotor.blades,
        chord: rotor.chord[j],
        pitch: rotor.pitch[j] + th,
        omega: rotor.omega,
        axial_speed: rotor.axial_speed + z_d * r / rotor.radius,
        lift_factor: rotor.sections().lift_factor[j],
        airfoil: &rotor.section_airfoils[j],
    }
}

/// The rotor's BEMT loads at time `t`; the error names the section (`step` is filled in by
/// the caller).
pub fn rotor_loads(rotor: &Rotor, t: f64, o: BemtOptions) -> Result<BemtLoads, SolverError> {
    let width = &rotor.sections().width;
    let nb = rotor.blades as f64;
    let mut loads = BemtLoads { t, ..BemtLoads::default() };
    for (j, &w) in width.iter().enumerate() {
        let s = annulus(rotor, j, t).solve(rotor.rho, o).map_err(|message| SolverError {
            step: 0,
            section: Some(j),
            message,
        })?;
        loads.thrust += nb * s.thrust * w;
        loads.torque += nb * s.torque * w;
        loads.sections.push(s);
    }
    Ok(loads)
}

/// A BEMT run: the rotor solved at every time step (quasi-steady), as the time-marching
/// models are stepped, so that its histories, means and harmonics read alike.
#[derive(Clone, Debug)]
pub struct Bemt {
    /// The rotor.
    pub system: Rotor,
    /// What is switched on.
    pub options: BemtOptions,
    /// Time step (s).
    pub dt: f64,
    /// Steps taken.
    pub steps: usize,
    /// The last step's loads.
    pub last: BemtLoads,
}

impl Bemt {
    /// A run of `rotor` with time step `dt` (s).
    pub fn new(rotor: Rotor, dt: f64, options: BemtOptions) -> Self {
        Self { system: rotor, options, dt, steps: 0, last: BemtLoads::default() }
    }

    /// True when nothing changes in time (no harmonics): every step has the same loads.
    pub fn is_steady(&self) -> bool {
        self.system.pitch_harmonics.is_empty() && self.system.flap_harmonics.is_empty()
    }

    /// Solves the next step (a steady rotor's first solution is kept: the same inputs give
    /// the same loads to the bit).
    pub fn step(&mut self) -> Result<(), SolverError> {
        let t = (self.steps + 1) as f64 * self.dt;
        if self.steps > 0 && self.is_steady() {
            self.last.t = t;
            self.steps += 1;
            return Ok(());
        }
        let loads = rotor_loads(&self.system, t, self.options).map_err(|mut e| {
            e.step = self.steps + 1;
            e
        })?;
        self.last = loads;
        self.steps += 1;
        Ok(())
    }

    /// Mean axial induced velocity over the disk annuli, area-weighted (m/s).
    pub fn mean_induced_axial(&self) -> f64 {
        let w = &self.system.sections().width;
        let (mut num, mut den) = (0.0, 0.0);
        for (j, s) in self.last.sections.iter().enumerate() {
            let da = 2.0 * PI * self.system.r[j] * w[j];
            num += s.induced_axial * da;
            den += da;
        }
        if den > 0.0 {
            num / den
        } else {
            0.0
        }
    }
}
