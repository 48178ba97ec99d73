//! Semi-empirical hover wake shapes for a rotor's prescribed wake: Landgrebe's (1972) and
//! Kocurek & Tangler's (1977) in Landgrebe's generalized form ([`SemiEmpiricalShape`]), the
//! choice of formulas ([`SemiEmpirical`]) and what they need of the rotor
//! ([`LandgrebeRotor`]). [`super::PrescribedWake::semi_empirical`] lays them again every
//! revolution from the rotor's own `C_T`.

use super::{PrescribedWake, RotorWakeInputs, WakeModel};
use glam::DVec3;

/// What a semi-empirical wake ([`super::PrescribedWake::semi_empirical`]) needs of its rotor
/// besides the thrust.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LandgrebeRotor {
    /// Tip radius `R` (m).
    pub radius: f64,
    /// Blades.
    pub blades: u32,
    /// Solidity `σ = N_b c̄/(πR)`.
    pub solidity: f64,
    /// Linear twist `θ_tw` (deg) from the axis to the tip.
    pub twist_deg: f64,
    /// Tip speed `ΩR` (m/s).
    pub tip_speed: f64,
    /// The section of peak circulation of the rotor's BEMT loading (Prandtl's tip and root
    /// loss; `driver::setup::landgrebe_rotor`), held for the run: the split between tip
    /// vortex and sheet ([`SemiEmpiricalShape::tip_from`] is the node after it), and the
    /// section whose circulation the tip vortex carries.
    ///
    /// Held, not moved to the peak of the circulation the blade sheds: that circulation
    /// sees the previous blade's tip vortex, which passes a fraction of a chord under the
    /// blade and raises a spike outboard of it (a lifting line's answer to a spanwise
    /// feature narrower than its chord). A split that followed the peak jumped onto the
    /// spike, put twice the smooth peak into the tip vortex and its negative flank onto
    /// the fast sheet, which strengthened the interaction: on `bo105-hover` the thrust
    /// fell for 30 revolutions (−40% against the measurement) and, with the tip side
    /// rolled up ([`ROLL_UP_AGE`]), the run left the formulas' range. BEMT sees no wake
    /// geometry, so it cannot feed on the interaction; with its tip loss its circulation
    /// falls to zero at the tip, as the lifting lines' does (a uniform-inflow estimate
    /// rises to the last section of an untwisted blade, which put the tip-signed trailed
    /// vorticity of the falling flank onto the sheet).
    pub peak_section: usize,
    /// Where between the sections the same loading peaks ([`peak_position`]): the split
    /// of a semi-empirical shape, which lays node `q + 1` (`q` the whole part) on the tip
    /// vortex and on the sheet in proportion ([`SemiEmpiricalShape::share`]), so that the
    /// laid wake, its tip vortex's strength with it, moves continuously with the loading.
    /// The free wakes take [`Self::peak_section`].
    pub peak_position: f64,
}

/// The index of the largest `|Γ|` (the first of equals; 0 when empty).
pub fn peak_section(gamma: &[f64]) -> usize {
    let mut best = 0;
    for (j, g) in gamma.iter().enumerate() {
        if g.abs() > gamma[best].abs() {
            best = j;
        }
    }
    best
}

/// Where `|Γ|` peaks between the sections, in sections (`p + δ`, `p` = [`peak_section`]):
/// the vertex of the parabola through the peak section and its two neighbours,
/// `δ = ½ (g₋ − g₊)/(g₋ − 2g₀ + g₊)`, in `[−½, ½]` since `g₀` is the largest; `p` itself
/// at the first or last section or where the three are equal. Continuous in `Γ` where the
/// peak moves from one section to the next (at `g_p = g_{p+1}` both sides give `p + ½`),
/// which [`peak_section`] is not.
pub fn peak_position(gamma: &[f64]) -> f64 {
    let p = peak_section(gamma);
    if p == 0 || p + 1 >= gamma.len() {
        return p as f64;
    }
    let (a, b, c) = (gamma[p - 1].abs(), gamma[p].abs(), gamma[p + 1].abs());
    let curvature = a - 2.0 * b + c;
    if curvature >= 0.0 {
        return p as f64;
    }
    p as f64 + (0.5 * (a - c) / curvature).clamp(-0.5, 0.5)
}

/// The `C_T` to lay the next revolution's shape with, from the `C_T` of every laying so far
/// (`laid`, the start estimate first) and the mean `C_T` the rotor returned on each
/// (`returned`, one per revolution closed: `returned[i]` ran on `laid[i]`).
///
/// The laid `C_T` is a fixed point of the map `F(C)`: the rotor's mean `C_T` on the shape
/// laid at `C`. The first two revolutions substitute (`C_{n+1} = F(C_n)`): the first ran
/// on the start estimate through the start transient, its secant would be noise. From the
/// third on, a secant step on `g(C) = F(C) − C`,
/// `C_{n+1} = C_n + (F_n − C_n)/(1 − s)`, `s = (F_n − F_{n−1})/(C_n − C_{n−1})` the map's
/// slope, held within [`SECANT_SLOPE`] (a slope near 1 is a map with no fixed point near;
/// a steep negative one a noisy secant): plain substitution converges as `s^n` and, at
/// the slope 0.5–0.9 of a split that followed the peak, needed 33–64 revolutions. The
/// step `|C_{n+1} − C_n|` is the estimated distance to the fixed point (see
/// [`fixed_point_distance`]).
///
/// Safeguarded as Dekker's method is: once two layings (the start's transient left out)
/// have `g` of opposite signs, the fixed point lies between the last laying and the latest
/// one of the other sign ([`bracket`]); a step that would leave that bracket (or land
/// within [`SECANT_BASE`] of its width from its ends) bisects it instead, and so each step
/// at least halves it. The plain step near convergence is held too: at a slope over 1
/// plain substitution diverges. Where the tip vortex passes a fraction of a chord under
/// the next blade, `F` is steep and not monotone (on a 5-bladed rotor of aspect ratio 5 it
/// rose fourfold across 8% of `C` and fell again), and unguarded the iteration cycled to
/// the revolution cap on three rotors of `tests/hover_wake_grid.rs`. The last laying is
/// therefore the last revolution's mean only where no bracket held it, and within the
/// convergence tolerance of it where one did.
pub fn next_laid_ct(laid: &[f64], returned: &[f64]) -> f64 {
    let n = returned.len();
    let f = returned[n - 1];
    if n < 3 || laid.len() < n {
        return f;
    }
    let (c, c_prev, f_prev) = (laid[n - 1], laid[n - 2], returned[n - 2]);
    let step = if (c - c_prev).abs() < SECANT_BASE * c.abs() {
        f
    } else {
        let slope = (f - f_prev) / (c - c_prev);
        c + (f - c) / (1.0 - slope.clamp(SECANT_SLOPE.0, SECANT_SLOPE.1))
    };
    match bracket(&laid[..n], returned) {
        Some((a, b)) => {
            let (lo, hi) = (a.min(b), a.max(b));
            let margin = SECANT_BASE * (hi - lo);
            if step > lo + margin && step < hi - margin {
                step
            } else {
                0.5 * (a + b)
            }
        }
        None => step,
    }
}

/// The bracket of [`next_laid_ct`]'s fixed point: the last laying `C_n` and the latest
/// earlier one, among the [`BRACKET_LAYINGS`] before it, whose `g = F − C` has the other
/// sign (`None` while each of those has the last's sign; a `g` of zero brackets nothing).
/// The first laying, the start estimate run through the start transient, is left out.
pub fn bracket(laid: &[f64], returned: &[f64]) -> Option<(f64, f64)> {
    let n = returned.len().min(laid.len());
    let g = |i: usize| returned[i] - laid[i];
    let last = g(n.checked_sub(1)?);
    let oldest = n.saturating_sub(1 + BRACKET_LAYINGS).max(1);
    (oldest..n - 1).rev().find(|&i| g(i) * last < 0.0).map(|i| (laid[n - 1], laid[i]))
}

/// How many layings back [`bracket`]'s other end may lie. `F` is not a fixed function of
/// the laid `C_T`: the wake's rows keep the circulation they were shed with for as long
/// as the wake is kept (20 revolutions on the presets), so the revolution means drift as
/// the old rows leave, by a few 0.01% a revolution on `bo105-hover`. A bracket of old
/// layings then no longer holds the fixed point: with the other end held for good
/// (Dekker's rule), `bo105-hover` with Landgrebe's shape bisected toward a laying 5
/// revolutions old and stopped with its last laying 0.17% off the rotor's `C_T`, over the
/// 0.1% tolerance (Kocurek & Tangler's 0.11%); three layings back keep the brackets of
/// the steep, non-monotone `F` of `tests/hover_wake_grid.rs`, which the iteration cycles
/// through within a few revolutions.
pub const BRACKET_LAYINGS: usize = 3;

/// The relative residual of the last revolution at its laying, `|F_n − C_n| / |C_n|`
/// (`returned[n−1]` against `laid[n−1]`; `None` before a revolution closed): with
/// [`fixed_point_distance`] below the tolerance too, the laying is at the fixed point, not
/// only no longer moving.
pub fn fixed_point_residual(laid: &[f64], returned: &[f64]) -> Option<f64> {
    let n = returned.len().min(laid.len());
    let (c, f) = (laid[n.checked_sub(1)?], returned[n - 1]);
    Some((f - c).abs() / c.abs().max(f64::MIN_POSITIVE))
}

/// The least relative distance between the last two laid `C_T` that [`next_laid_ct`]
/// takes a secant over: 0.1%, the presets' convergence tolerance. Closer than that, the
/// revolution-to-revolution scatter of the returned `C_T` (a few 0.01%: the wake laid
/// anew each revolution) is a good part of the difference, and the slope noise; the
/// plain step is taken, already that close to the fixed point.
pub const SECANT_BASE: f64 = 1e-3;

/// The slopes of `F(C)` that [`next_laid_ct`]'s secant step takes, least and most: from
/// half the plain step (slope −1) to four times it (0.75).
pub const SECANT_SLOPE: (f64, f64) = (-1.0, 0.75);

/// The estimated relative distance of the laid `C_T` from the fixed point: the last step
/// of the iteration over the `C_T` laid last, `|C_n − C_{n−1}|/|C_n|` (`None` before a
/// second laying). For a secant step on a smooth map it is the remaining distance to first
/// order; for plain substitution (`s` the slope) it is `(1 − s)` times it.
pub fn fixed_point_distance(laid: &[f64]) -> Option<f64> {
    match laid {
        [.., a, b] => Some((b - a).abs() / b.abs().max(f64::MIN_POSITIVE)),
        _ => None,
    }
}

/// Which formulas give a semi-empirical wake's coefficients.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SemiEmpirical {
    /// Landgrebe (1972): [`SemiEmpiricalShape::landgrebe`].
    Landgrebe,
    /// Kocurek & Tangler (1977): [`SemiEmpiricalShape::kocurek_tangler`], [`KocurekTangler`].
    KocurekTangler,
}

impl SemiEmpirical {
    /// The shape these formulas lay at thrust coefficient `ct` for `rotor` about `axis`, the
    /// tip vortex from the section after the peak on.
    ///
    /// The split is [`LandgrebeRotor::peak_position`]: with `q` its whole part and `s` the
    /// rest, node `q + 1` goes on the tip vortex and `s` of its filaments' strengths on the
    /// sheet ([`SemiEmpiricalShape::share`]); at `s → 1` that is the shape split after
    /// section `q + 1`.
    pub fn shape(self, ct: f64, rotor: &LandgrebeRotor, axis: DVec3) -> SemiEmpiricalShape {
        let r = rotor;
        let q = r.peak_position.floor().max(0.0);
        let tip_from = q as usize + 1;
        let shape = match self {
            SemiEmpirical::Landgrebe => {
                SemiEmpiricalShape::landgrebe(ct, r.solidity, r.twist_deg, r.blades, r.radius, axis, tip_from)
            }
            SemiEmpirical::KocurekTangler => {
                SemiEmpiricalShape::kocurek_tangler(ct, r.twist_deg, r.blades, r.radius, axis, tip_from)
            }
        };
        SemiEmpiricalShape { share: r.peak_position - q, ..shape }
    }

    /// [`Self::shape`] split after [`LandgrebeRotor::peak_section`], laid once (the split
    /// the free wakes' bands take, [`super::bands`]).
    pub fn shape_at_peak_section(self, ct: f64, rotor: &LandgrebeRotor, axis: DVec3) -> SemiEmpiricalShape {
        let whole = LandgrebeRotor { peak_position: rotor.peak_section as f64, ..*rotor };
        self.shape(ct, &whole, axis)
    }

    /// Whether the formulas lay a descending wake at the thrust coefficient `ct` the
    /// iteration reached: Landgrebe's for `C_T > 0`, Kocurek & Tangler's above their
    /// `C_T0`, where the far wake's descent `k₂ = −√(C_T − C_T0)` stops. Outside, the laid
    /// wake would stay in the disk and the iteration (which has no fixed point there: a
    /// wake that descends less lowers the thrust again) runs away, so the run stops with
    /// the reason instead of going on with a shape the formulas do not give.
    ///
    /// The error names the rotor's parameters that took it there (issue 24 item 2): the
    /// `C_T` the last revolution was laid at (`laid`), its `C_T/σ`, and how far under the
    /// disk the formulas put the previous blade's tip vortex when the next blade passes,
    /// `−k₁ 2π/N_b` over the mean chord `c̄ = σπR/N_b`, i.e. `−2k₁/σ` chords (above the disk
    /// where `k₁ > 0`, Kocurek & Tangler's at a `C_T` under their `C_T0`): under about
    /// half a chord a lifting line over-reacts to the passage and the thrust falls with the
    /// descent, which is how these runs leave the range (README, *Hover wakes on public
    /// rotor tests*).
    pub fn check(self, ct: f64, laid: f64, rotor: &LandgrebeRotor, revolution: usize) -> Result<(), String> {
        let floor = match self {
            SemiEmpirical::Landgrebe => 0.0,
            SemiEmpirical::KocurekTangler => KocurekTangler::new(ct.max(0.0), rotor.twist_deg, rotor.blades).ct0,
        };
        if ct > floor {
            return Ok(());
        }
        Err(format!(
            "{} prescribed wake left its range: the mean thrust coefficient of revolution {revolution}, {ct:.5}, is at or below {floor:.5}, \
             where its wake stops descending; its iteration with the rotor's thrust has no fixed point here (use the helix, \
             or another shape). That revolution was laid at C_T {laid:.5} {}",
            self.name(),
            self.passage(laid, rotor)
        ))
    }

    /// The error of a run that reached its revolution cap without its laid `C_T` settling
    /// ([`next_laid_ct`]; `laid[i]` the `C_T` revolution `i` ran on, `returned[i]` its mean):
    /// its iteration found no fixed point in that many revolutions. Named as
    /// [`Self::check`] names the range: the spread of the last layings and of what the
    /// rotor returned on them, the residual, and the first-passage depth of the previous
    /// blade's tip vortex at the last laying. On `tests/hover_wake_grid.rs`'s 5-bladed
    /// rotor of aspect ratio 5 at 12° the rotor's `C_T` fell from 0.0140 to 0.0082 across
    /// laid `C_T` from 0.0091 to 0.0119 (the tip vortex 0.06 chords under the next blade),
    /// and the layings wandered between them for the 30 revolutions (with the split held at
    /// a whole section; shared between two, [`SemiEmpiricalShape::share`], its march now
    /// converges on its fixed point, and `tests/semi_empirical_fixed_point.rs` takes a
    /// 3-bladed rotor whose march still wanders); before the residual joined the stop
    /// ([`fixed_point_residual`]) that run ended "converged" on a laying half the rotor's
    /// `C_T`.
    pub fn no_fixed_point(self, laid: &[f64], returned: &[f64], rotor: &LandgrebeRotor) -> String {
        let n = returned.len().min(laid.len());
        let from = n.saturating_sub(LAST_LAYINGS);
        let spread = |v: &[f64]| v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        let ((l0, l1), (f0, f1)) = (spread(&laid[from..n]), spread(&returned[from..n]));
        let c = laid[n.max(1) - 1];
        format!(
            "{} prescribed wake left its range: its iteration with the rotor's thrust found no fixed point in {n} revolutions \
             (use the helix, or another shape): the last {} layings' C_T ran from {l0:.5} to {l1:.5} and the rotor's mean C_T on \
             them from {f0:.5} to {f1:.5}, the last {:.1}% off its laying. At C_T {c:.5} {}",
            self.name(),
            n - from,
            100.0 * fixed_point_residual(laid, returned).unwrap_or(0.0),
            self.passage(c, rotor)
        )
    }

    /// The formulas' name, for messages.
    fn name(self) -> &'static str {
        match self {
            SemiEmpirical::Landgrebe => "Landgrebe's",
            SemiEmpirical::KocurekTangler => "Kocurek & Tangler's",
        }
    }

    /// What the formulas lay at `ct` for `rotor`, for messages: the rotor's parameters and
    /// the first-passage depth of the previous blade's tip vortex, `−2k₁/σ` chords (see
    /// [`Self::check`]), flagged under half a chord.
    fn passage(self, ct: f64, rotor: &LandgrebeRotor) -> String {
        let depth = -2.0 * self.shape(ct, rotor, DVec3::Z).k1 / rotor.solidity;
        let side = if depth >= 0.0 { "under" } else { "above" };
        format!(
            "(C_T/solidity {:.4}; solidity {:.4}, {} blades, twist {:.1} deg), where the formulas put the previous blade's tip \
             vortex {:.2} chords {side} the disk as the next blade passes{}",
            ct / rotor.solidity,
            rotor.solidity,
            rotor.blades,
            rotor.twist_deg,
            depth.abs(),
            if depth.abs() < 0.5 { ": closer than a lifting line resolves" } else { "" }
        )
    }
}

/// How many of the last layings [`SemiEmpirical::no_fixed_point`] names the spread of.
const LAST_LAYINGS: usize = 8;

/// The `"landgrebe"` row of [`super::ROTOR_WAKE_SHAPES`].
pub(super) fn landgrebe_shape(i: RotorWakeInputs) -> Box<dyn WakeModel> {
    laid_by(i, SemiEmpirical::Landgrebe)
}

/// The `"kocurek-tangler"` row of [`super::ROTOR_WAKE_SHAPES`].
pub(super) fn kocurek_tangler_shape(i: RotorWakeInputs) -> Box<dyn WakeModel> {
    laid_by(i, SemiEmpirical::KocurekTangler)
}

/// A rotor's prescribed wake on the shape `formulas` lay ([`PrescribedWake::semi_empirical`]).
fn laid_by(i: RotorWakeInputs, formulas: SemiEmpirical) -> Box<dyn WakeModel> {
    Box::new(PrescribedWake::semi_empirical(i.freestream, i.axis, i.omega, i.momentum, i.rotor, formulas))
}

/// A semi-empirical hover wake in Landgrebe's generalized form: a contracting tip vortex
/// with a two-rate descent over an inboard sheet, with Landgrebe's coefficients
/// ([`Self::landgrebe`]) or Kocurek & Tangler's tip vortex over Landgrebe's sheet
/// ([`Self::kocurek_tangler`]).
///
/// Landgrebe's generalized hover wake (Landgrebe, "The wake geometry of a hovering
/// helicopter rotor and its influence on rotor performance", JAHS 17(4), 1972; USAAMRDL
/// TR 71-24), as summarized by Leishman, *Principles of Helicopter Aerodynamics*, and by
/// Ramasamy, Gold & Bhagwat (36th ERF, 2010), for wake age `ψ_w` (rad):
///
/// * tip vortex, radius: `r/R = A + (1 − A) e^{−Λ ψ_w}`, `A = 0.78`, `Λ = 0.145 + 27 C_T`;
/// * tip vortex, depth: `z/R = k₁ ψ_w` for `ψ_w ≤ 2π/N_b`, `k₁ 2π/N_b + k₂ (ψ_w − 2π/N_b)`
///   beyond, `k₁ = −0.25 (C_T/σ + 0.001 θ_tw)`, `k₂ = −(1.41 + 0.0141 θ_tw) √(C_T/2)`
///   (`θ_tw` the linear twist in degrees, negative for wash-out);
/// * inboard sheet (two open codes, see below): a filament trailed at `r₀` sits at radius
///   `r₀ (A + (1 − A) e^{−Λ ψ_w})` and depth `z/R = (r₀/R) κ₁ ψ_w` for `ψ_w ≤ 2π/N_b`,
///   `(r₀/R)(κ₁ 2π/N_b + κ₂ (ψ_w − 2π/N_b))` beyond, `κ₁ = −2.2 √(C_T/2)`,
///   `κ₂ = −2.7 √(C_T/2)`: linear in `r₀` from no descent at the axis.
///
/// Sources checked (the rule: every coefficient against a second source): `A`,
/// `Λ` and the untwisted `k₁`, `k₂` in github.com/cibinjoseph/prescribed_wake
/// (`landgrebe.m`) and with the twist terms in at least three independent open codes (one
/// citing Ramasamy, Gold & Bhagwat 2010, one Datta's lecture notes — that one with the
/// opposite sign convention, positive down). The sheet's `κ₁ = −2.2 √(C_T/2)`,
/// `κ₂ = −2.7 √(C_T/2)` and its linear-in-`r₀` form were found in one open code only
/// (a hover free-wake study's `HoverWake`, its Python and C++ versions); since, also in the
/// Maryland Free-Wake code's `prescr.f` (`K1r1land`, `K2r1land`, linear in `r₀`; it adds a
/// descent of the sheet's root, see [`KocurekTangler`], not carried here).
///
/// The same form carries Kocurek & Tangler's tip vortex ([`Self::kocurek_tangler`],
/// [`KocurekTangler`]) over this inboard sheet.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SemiEmpiricalShape {
    /// Rotor radius `R` (m).
    pub radius: f64,
    /// Blades `N_b`.
    pub blades: u32,
    /// Unit thrust vector `â`: the wake descends along `−â`; it contracts about the `z` axis.
    pub axis: DVec3,
    /// `A`: the contracted tip vortex's far radius over `R`.
    pub a: f64,
    /// `Λ`: the contraction rate (1/rad).
    pub lambda: f64,
    /// Tip vortex depth rates `k₁` (first blade passage) and `k₂` (beyond), `z/R` per rad.
    pub k1: f64,
    pub k2: f64,
    /// Inboard sheet depth rates `κ₁`, `κ₂` at `r₀ = R`, `z/R` per rad.
    pub kappa1: f64,
    pub kappa2: f64,
    /// The first trailing-edge node (root = 0) that follows the tip vortex: the nodes
    /// outboard of the section of peak circulation, whose trailed vorticity is the one that
    /// rolls up into the tip vortex (Landgrebe's tip vortex carries the peak bound
    /// circulation); the nodes inboard of it form the sheet.
    pub tip_from: usize,
    /// The share `s` of node [`Self::tip_from`]'s filaments laid on the sheet, the rest on
    /// the tip vortex: the wake is then the superposition `(1 − s)` of this shape plus `s`
    /// of the shape split one node further out ([`Self::alternate`]; the lattice carries
    /// both layings, [`crate::wake::lattice::WakeLattice::share`]), so that the tip vortex
    /// carries `(1 − s) Γ_q + s Γ_{q+1}` (`q = tip_from − 1`), the split section's
    /// circulation moving continuously with a fractional split
    /// ([`LandgrebeRotor::peak_position`]). Every other node lies where it lies on both.
    /// 0: one laying, the whole node on the tip vortex.
    ///
    /// Why not one node between the two paths: that was tried (a node laid between the tip
    /// vortex and the sheet by the fraction): continuous, but the in-between filament passed
    /// close to the next blade, and the lifting lines parted from the lifting surface on
    /// Caradonna & Tung's rotor at 5° (−9.4%; README, *Hover wakes on public rotor tests*).
    pub share: f64,
}

impl SemiEmpiricalShape {
    /// Landgrebe's coefficients for thrust coefficient `ct` (`T/(ρπR²(ΩR)²)`; a negative one is
    /// taken as 0), solidity `sigma`, linear twist `twist_deg` (deg, root to tip over the
    /// radius, negative for wash-out), `blades` blades of radius `radius` (m), thrust
    /// along `axis`.
    /// `tip_from`: see [`Self::tip_from`].
    pub fn landgrebe(
        ct: f64,
        sigma: f64,
        twist_deg: f64,
        blades: u32,
        radius: f64,
        axis: DVec3,
        tip_from: usize,
    ) -> Self {
        let ct = ct.max(0.0);
        let root = libm::sqrt(0.5 * ct);
        Self {
            a: 0.78,
            lambda: 0.145 + 27.0 * ct,
            k1: -0.25 * (ct / sigma + 0.001 * twist_deg),
            k2: -(1.41 + 0.0141 * twist_deg) * root,
            ..Self::sheet(ct, blades, radius, axis, tip_from)
        }
    }

    /// Kocurek & Tangler's tip vortex ([`KocurekTangler`]: its `A`, `Λ`, `k₁`, `k₂`) over
    /// Landgrebe's inboard sheet, as the Maryland Free-Wake code lays it (Kocurek & Tangler's
    /// model gives the tip vortex only; see [`KocurekTangler`]). Arguments as [`Self::landgrebe`]
    /// less the solidity, which Kocurek & Tangler's rates do not use.
    pub fn kocurek_tangler(ct: f64, twist_deg: f64, blades: u32, radius: f64, axis: DVec3, tip_from: usize) -> Self {
        let kt = KocurekTangler::new(ct, twist_deg, blades);
        Self { a: kt.a, lambda: kt.lambda, k1: kt.k1, k2: kt.k2, ..Self::sheet(ct, blades, radius, axis, tip_from) }
    }

    /// Landgrebe's inboard sheet (`κ₁`, `κ₂` of `C_T`, a negative `C_T` taken as 0), the
    /// tip vortex still to be set.
    fn sheet(ct: f64, blades: u32, radius: f64, axis: DVec3, tip_from: usize) -> Self {
        let root = libm::sqrt(0.5 * ct.max(0.0));
        Self {
            radius,
            blades,
            axis,
            a: 1.0,
            lambda: 0.0,
            k1: 0.0,
            k2: 0.0,
            kappa1: -2.2 * root,
            kappa2: -2.7 * root,
            tip_from,
            share: 0.0,
        }
    }

    /// The second laying of a shape laid twice ([`Self::share`]): the same shape split one
    /// node further out, and the share of the strengths it carries; `None` for a shape
    /// laid once (no share, or no node left outboard of the next split).
    pub fn alternate(&self) -> Option<(f64, SemiEmpiricalShape)> {
        (self.share > 0.0)
            .then(|| (self.share, SemiEmpiricalShape { tip_from: self.tip_from + 1, share: 0.0, ..*self }))
    }

    /// `r/r₀` at wake age `psi` (rad): `A + (1 − A) e^{−Λ ψ_w}`.
    pub fn contraction(&self, psi: f64) -> f64 {
        self.a + (1.0 - self.a) * libm::exp(-self.lambda * psi)
    }

    /// Two-rate depth `z/R` with rates `first` (up to `2π/N_b`) and `beyond`.
    fn two_rate(&self, psi: f64, first: f64, beyond: f64) -> f64 {
        let passage = 2.0 * std::f64::consts::PI / self.blades as f64;
        if psi <= passage {
            first * psi
        } else {
            first * passage + beyond * (psi - passage)
        }
    }

    /// The tip vortex's depth `z/R` (negative below the disk) at wake age `psi` (rad).
    pub fn tip_depth(&self, psi: f64) -> f64 {
        self.two_rate(psi, self.k1, self.k2)
    }

    /// The depth `z/R` of an inboard-sheet filament trailed at `r0_over_r = r₀/R`.
    pub fn sheet_depth(&self, psi: f64, r0_over_r: f64) -> f64 {
        r0_over_r * self.two_rate(psi, self.kappa1, self.kappa2)
    }

    /// Lays a row of wake age `psi` (rad): the trailing-edge points `te` turned by `(s, c)`
    /// (sine and cosine of the turn back) about `z`, the nodes from [`Self::tip_from`] on on
    /// the tip vortex, the others on the inboard sheet; each node's `x, y` scaled by the
    /// contraction and the node carried `R z/R` along `â`, plus `shift` (the freestream's).
    ///
    /// The tip side rolls up: a tip-side node starts from its own trailing-edge point and
    /// moves in a straight line onto the blade tip's, reaching it at the wake age
    /// [`ROLL_UP_AGE`] ([`roll_up`]); from there on every tip-side node is the tip's node,
    /// so their trailed filaments lie on one line, the tip vortex, whose strength is their
    /// sum: the peak bound circulation (the row's circulation at the first tip-side node
    /// less the tip's zero), and the shed filaments between them have no length.
    pub fn lay(&self, te: &[DVec3], (s, c): (f64, f64), psi: f64, shift: DVec3, out: &mut [DVec3]) {
        let f = self.contraction(psi);
        let tip_depth = self.tip_depth(psi);
        let (w, tip) = (roll_up(psi), te.last().copied().unwrap_or_default());
        for (k, (o, p)) in out.iter_mut().zip(te).enumerate() {
            let (p, depth) = if k >= self.tip_from {
                (if w == 1.0 { tip } else { *p + (tip - *p) * w }, tip_depth)
            } else {
                (*p, self.sheet_depth(psi, libm::hypot(p.x, p.y) / self.radius))
            };
            let turned = DVec3::new(f * (c * p.x - s * p.y), f * (s * p.x + c * p.y), p.z);
            *o = turned + self.axis * (self.radius * depth) + shift;
        }
    }
}

/// The wake age (rad) at which a semi-empirical wake's tip side has rolled up into one tip
/// vortex at the blade tip's node: 20°, the length of the trailed near wake in the
/// University of Maryland Free-Wake code (M. Bhagwat, 1998; `blade.f`, `dpn = 20°`; copy
/// in github.com/nathanboachie/fyp-2024, `mfw_wk_cpy/`, commit 8fdd59bb), beyond which that
/// code carries the outboard trailed vorticity as one tip vortex of the peak bound
/// circulation released at the tip, as Landgrebe's and Kocurek & Tangler's shapes lay it
/// (their tip vortex starts at `r = R`: `r/R = A + (1 − A)e^{−Λψ_w}` is 1 at `ψ_w = 0`).
pub const ROLL_UP_AGE: f64 = 20.0 * std::f64::consts::PI / 180.0;

/// How far a tip-side node has rolled up at wake age `psi` (rad): `ψ_w/ψ_r` up to the
/// roll-up age `ψ_r` ([`ROLL_UP_AGE`]), 1 beyond (0: its own trailing-edge point, 1: the
/// tip's).
pub fn roll_up(psi: f64) -> f64 {
    (psi / ROLL_UP_AGE).min(1.0)
}

/// Kocurek & Tangler's tip vortex (Kocurek & Tangler, "A prescribed wake lifting surface
/// hover performance analysis", JAHS 22(1), 1977), in Landgrebe's generalized form
/// ([`SemiEmpiricalShape`]), for thrust coefficient `C_T` (a negative one taken as 0), `N_b` blades
/// and linear twist `θ_tw` (deg, root to tip, negative for wash-out):
///
/// * `B = −0.000729 θ_tw`, `C = −2.3 + 0.206 θ_tw`, `m = 1 − 0.25 e^{+0.04 θ_tw}`,
///   `n = 0.5 − 0.0172 θ_tw`;
/// * depth rates (`z/R` per rad, `z` up): `k₁ = B + C (C_T/N_b^n)^m` up to the first blade
///   passage `ψ_w = 2π/N_b`, `k₂ = −√(C_T − C_T0)` beyond, `C_T0 = N_b^n (−B/C)^{1/m}` (the
///   `C_T` at which `k₁` vanishes);
/// * radius: `r/R = A + (1 − A) e^{−Λ ψ_w}`, `A = 0.78`, `Λ = 4 √C_T`.
///
/// Sources: the paper itself was not at hand; two independent codes were read.
/// (1) The University of Maryland Free-Wake code (M. Bhagwat, 1998), `prescr.f`, block
/// `c-mb Kocurek-Tangler` (a copy in github.com/nathanboachie/fyp-2024, `mfw_wk_cpy/`,
/// commit 8fdd59bb): every formula above, with `exp(+0.04 twt)`, `twt` the linear twist in
/// degrees from 0 at the root (`rotor.f`), the break at `anb = 2π/N_b` (`PREWAKE.f`); it
/// flips `k₁`, `k₂` to Landgrebe's positive-down form and subtracts, i.e. `z/R = k₁ ψ_w` with
/// `z` up as here. (2) leadsgroup/RCAIDE_LEADS `initialize_wake_geometry.py` (citing the
/// paper and Johnson's *Rotorcraft Aeromechanics*): the same `B`, `C`, `n`, `C_T0`, `k₁`, `k₂`
/// (positive down), `A`, `Λ`, but `m = 1 − 0.25 e^{−0.04 θ}`. A third, unattributed Python
/// rendering whose docstring quotes the paper's title and nomenclature ("θ₁ blade linear
/// twist, washout negative") has `exp(+0.040 θ₁)` with every other coefficient as (1).
/// **The exponent's sign**: `+` here, with (1) and the third rendering, and because it is
/// the plausible one: at `C_T = 0.006`, `θ_tw = −8°`, `N_b = 4`, `+` gives `k₁ = −0.0233`
/// (slower than the momentum inflow `√(C_T/2) = 0.0548`, near Landgrebe's `−0.0175` at
/// `σ = 0.077`), `−` gives `k₁ = −0.0714`, a first-passage descent faster than the
/// inflow (`k₂` −0.0718 and −0.0767; Landgrebe's −0.0711). The `wake_kocurek_tangler`
/// test computes these numbers.
///
/// Two things the Maryland code does differently, and what is done here: its `twt` runs
/// from the root cutout to the tip (`rotor.f` spreads it over the blade segments), while
/// here `θ_tw` is Landgrebe's, the twist rate times `R` (−8° for `bo105-hover`, against
/// −6° over its blade), one twist for both shapes; and under Kocurek-Tangler its inboard
/// sheet is its Landgrebe sheet, `K1r1land = −2.2√(C_T/2)`, `K2r1land = −2.7√(C_T/2)`
/// linear in `r₀`, with the contraction of the tip vortex's `A`, `Λ` — the sheet taken here
/// ([`SemiEmpiricalShape::kocurek_tangler`]) — plus a descent of the sheet's root,
/// `(θ_tw/128)(0.45θ_tw + 18)√(C_T/2)` per rad beyond `ψ_w = π/2` (`K2r0land`), which the
/// Landgrebe sheet here does not carry (it is not in the one source of that sheet).
///
/// Where the formulas leave the reals (ours, not the sources'): `C_T0 = 0` where
/// `−B/C ≤ 0` (positive twist below 11.2°: `k₁ < 0` for every `C_T`, it never vanishes), and
/// `k₂ = 0` for `C_T < C_T0` (as the later RCAIDE versions clamp it), for laying a row; a
/// run whose iteration reaches `C_T0` stops there ([`SemiEmpirical::check`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct KocurekTangler {
    pub b: f64,
    pub c: f64,
    pub m: f64,
    pub n: f64,
    /// `C_T0 = N_b^n (−B/C)^{1/m}`.
    pub ct0: f64,
    /// Contraction: far radius `A` over `R`, rate `Λ` (1/rad).
    pub a: f64,
    pub lambda: f64,
    /// Depth rates `z/R` per rad, first blade passage and beyond (negative: down).
    pub k1: f64,
    pub k2: f64,
}

impl KocurekTangler {
    /// Landgrebe's coefficients for thrust coefficient `ct`, linear twist `twist_deg` (deg) and
    /// `blades` blades.
    pub fn new(ct: f64, twist_deg: f64, blades: u32) -> Self {
        let ct = ct.max(0.0);
        let t = twist_deg;
        let (b, c) = (-0.000729 * t, -2.3 + 0.206 * t);
        let m = 1.0 - 0.25 * libm::exp(0.04 * t);
        let n = 0.5 - 0.0172 * t;
        let nb_n = libm::pow(blades as f64, n);
        let ratio = -b / c;
        let ct0 = if ratio > 0.0 { nb_n * libm::pow(ratio, 1.0 / m) } else { 0.0 };
        Self {
            b,
            c,
            m,
            n,
            ct0,
            a: 0.78,
            lambda: 4.0 * libm::sqrt(ct),
            k1: b + c * libm::pow(ct / nb_n, m),
            k2: -libm::sqrt((ct - ct0).max(0.0)),
        }
    }
}
