//! A blade section's airfoil: where its linear lift is measured from (the camber), how it
//! makes drag, and whether its static lift is linear or an airfoil polar's. One value
//! holds every choice, so the models that read an airfoil (the lifting lines, the lifting
//! surface, BEMT) ask it instead of choosing between optional parts.
//!
//! ## Conventions
//!
//! * Angles in radians. `α` is the section's geometric angle of attack to the **chord
//!   line** (in a rotor `α = θ − φ` with the induced inflow; the solvers pass
//!   `α = Q + α_L0`).
//! * The linear theory's angle is `Q = α − α_L0` (seed Eq. 10–11: the steady lift is
//!   `c_l = a₀β Q`, `a₀` the lift slope, `β` the Prandtl-Glauert factor). The zero-lift
//!   angle `α_L0` ([`Airfoil::zero_lift_angle`]) is, by [`Camber`]:
//!   * [`Camber::ZeroLiftAngle`]: the number given, the camber folded into a uniform `Q`
//!     (no chordwise shape for the lifting surface);
//!   * [`Camber::MeanLine`]: the mean line's thin-airfoil `α_L0 = −Q_camber`
//!     ([`MeanLine::zero_lift_angle`]); the lifting surface also takes its slope over the
//!     chord ([`Airfoil::mean_line`]);
//!   * with a polar ([`Airfoil::polar`]): the polar's own zero-lift angle, where its `c_l`
//!     rises through 0 nearest `α = 0` ([`Polar::zero_lift_angle`]), so that the linear
//!     theory and the polar agree on where the lift vanishes.
//! * Drag, [`Airfoil::drag_coefficient`] at `α`:
//!   * [`Drag::Polynomial`] `[c_d0, c_d1, c_d2]`: `c_d = c_d0 + c_d1 α + c_d2 α²` (`α` in rad);
//!   * [`Drag::Table`] rows `[c_l, c_d]`, `c_l` strictly increasing (a measured polar):
//!     `c_d` looked up at the quasi-steady `c_l = a₀ (α − α_L0)` (no Prandtl-Glauert
//!     factor), linear between rows, the end rows held beyond ([`table_drag`]);
//!   * with a polar: the polar's `c_d(α)`, its end rows held beyond the table.
//! * Lift: linear (`a₀β Q` in the solvers), or with a polar its static nonlinearity: the
//!   solver scales the linear section by the polar's secant ratio (`solver::StaticLift`,
//!   built from [`Airfoil::polar`], [`Airfoil::zero_lift_angle`] and
//!   [`Airfoil::lift_slope`]); `a₀` stays the linear unsteady theory's slope.
//!
//! * A polar set ([`Airfoil::with_polar_set`], polars by Reynolds and Mach number,
//!   [`PolarSet`]) is the blade's airfoil only: each section takes the polar at its own
//!   Reynolds and Mach numbers ([`Airfoil::at_section`]), and everything above reads that
//!   section's airfoil (its own zero-lift angle, static lift and drag).
//!
//! A polar replaces the camber and the drag: an airfoil has either a camber and a drag
//! source with linear lift ([`Airfoil::linear`]) or a polar ([`Airfoil::with_polar`]),
//! never both, so no combination has to be refused later.

use super::mean_line::MeanLine;
use super::polar::{Polar, PolarSet};

/// Where the linear lift is measured from, without a polar.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Camber {
    /// A plain zero-lift angle `α_L0` (rad).
    ZeroLiftAngle(f64),
    /// An analytic mean line: its thin-airfoil `α_L0` and its chordwise slope.
    MeanLine(MeanLine),
}

/// The profile drag without a polar.
#[derive(Clone, Debug, PartialEq)]
pub enum Drag {
    /// `c_d = c_d0 + c_d1 α + c_d2 α²`, `[c_d0, c_d1 (1/rad), c_d2 (1/rad²)]`.
    Polynomial([f64; 3]),
    /// Rows `[c_l, c_d]`, `c_l` strictly increasing, looked up at `c_l = a₀ (α − α_L0)`.
    Table(Vec<[f64; 2]>),
}

/// A section airfoil (see the module docs for the conventions).
#[derive(Clone, Debug, PartialEq)]
pub struct Airfoil {
    lift_slope: f64,
    zero_lift_angle: f64,
    kind: Kind,
}

#[derive(Clone, Debug, PartialEq)]
enum Kind {
    Linear { camber: Camber, drag: Drag },
    Polar(Polar),
    PolarSet(PolarSet),
}

impl Airfoil {
    /// Linear lift with lift slope `lift_slope` (1/rad), measured from `camber`'s zero-lift
    /// angle, and `drag`.
    pub fn linear(lift_slope: f64, camber: Camber, drag: Drag) -> Self {
        let zero_lift_angle = match camber {
            Camber::ZeroLiftAngle(a) => a,
            Camber::MeanLine(line) => line.zero_lift_angle(),
        };
        Self { lift_slope, zero_lift_angle, kind: Kind::Linear { camber, drag } }
    }

    /// An airfoil polar: its static lift and drag, the linear theory (slope `lift_slope`,
    /// 1/rad) measured from its own zero-lift angle. `Err` when its `c_l` never rises
    /// through 0.
    pub fn with_polar(lift_slope: f64, polar: Polar) -> Result<Self, String> {
        let zero_lift_angle = polar.zero_lift_angle().ok_or("the airfoil polar's c_l never rises through 0")?;
        Ok(Self { lift_slope, zero_lift_angle, kind: Kind::Polar(polar) })
    }

    /// Polars by Reynolds (and Mach) number: each section's airfoil is the polar at its own
    /// numbers ([`Airfoil::at_section`]). `Err` when a polar's `c_l` never rises through 0.
    /// The blade-level zero-lift angle (read only before the sections are built) is the
    /// first polar's.
    pub fn with_polar_set(lift_slope: f64, set: PolarSet) -> Result<Self, String> {
        let mut first = None;
        for e in set.entries() {
            let a0 = e.polar.zero_lift_angle().ok_or_else(|| {
                format!("the airfoil polar at Re = {} and M = {}: its c_l never rises through 0", e.reynolds, e.mach)
            })?;
            first.get_or_insert(a0);
        }
        let zero_lift_angle = first.ok_or("a polar set needs at least one polar")?;
        Ok(Self { lift_slope, zero_lift_angle, kind: Kind::PolarSet(set) })
    }

    /// The airfoil of a section at Reynolds number `reynolds` and Mach number `mach`: with a
    /// polar set, the polar at those numbers ([`PolarSet::at`]) as a plain polar airfoil;
    /// any other airfoil as it is. `Err` when the interpolated polar's `c_l` never rises
    /// through 0.
    pub fn at_section(&self, reynolds: f64, mach: f64) -> Result<Airfoil, String> {
        match &self.kind {
            Kind::PolarSet(set) => Airfoil::with_polar(self.lift_slope, set.at(reynolds, mach)).map_err(|e| {
                format!("{e} at the section's Re = {reynolds:.0}, M = {mach:.3} (interpolated in the polar set)")
            }),
            _ => Ok(self.clone()),
        }
    }

    /// The polar set, when the airfoil has one.
    pub fn polar_set(&self) -> Option<&PolarSet> {
        match &self.kind {
            Kind::PolarSet(set) => Some(set),
            _ => None,
        }
    }

    /// The linear theory's lift slope `a₀` (1/rad), without the Prandtl-Glauert factor.
    pub fn lift_slope(&self) -> f64 {
        self.lift_slope
    }

    /// The zero-lift angle `α_L0` (rad) that `Q` is measured from (module docs).
    pub fn zero_lift_angle(&self) -> f64 {
        self.zero_lift_angle
    }

    /// The mean line, when the airfoil has one (and no polar).
    pub fn mean_line(&self) -> Option<&MeanLine> {
        match &self.kind {
            Kind::Linear { camber: Camber::MeanLine(line), .. } => Some(line),
            _ => None,
        }
    }

    /// The polar, when the airfoil has one: its lift is then the polar's static lift.
    pub fn polar(&self) -> Option<&Polar> {
        match &self.kind {
            Kind::Polar(polar) => Some(polar),
            Kind::Linear { .. } | Kind::PolarSet(_) => None,
        }
    }

    /// The profile drag coefficient at the angle of attack `alpha` (rad, to the chord):
    /// the polar's `c_d(α)`, the polynomial in `α`, or the table at `c_l = a₀ (α − α_L0)`;
    /// a polar set's first polar (a section reads its own, [`Airfoil::at_section`]).
    pub fn drag_coefficient(&self, alpha: f64) -> f64 {
        match &self.kind {
            Kind::Polar(polar) => polar.cd(alpha),
            Kind::PolarSet(set) => set.entries()[0].polar.cd(alpha),
            Kind::Linear { drag: Drag::Table(rows), .. } => {
                table_drag(rows, self.lift_slope * (alpha - self.zero_lift_angle))
            }
            Kind::Linear { drag: Drag::Polynomial([c0, c1, c2]), .. } => c0 + c1 * alpha + c2 * alpha * alpha,
        }
    }
}

/// `c_d` at `cl` from rows `[[c_l, c_d], ...]` (c_l increasing): linear between rows, the end
/// rows' values beyond them.
pub fn table_drag(rows: &[[f64; 2]], cl: f64) -> f64 {
    let (first, last) = (rows[0], rows[rows.len() - 1]);
    if cl <= first[0] {
        return first[1];
    }
    if cl >= last[0] {
        return last[1];
    }
    let i = rows.partition_point(|r| r[0] <= cl).clamp(1, rows.len() - 1);
    let (a, b) = (rows[i - 1], rows[i]);
    a[1] + (cl - a[0]) / (b[0] - a[0]) * (b[1] - a[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_drag_source_reads_its_own_convention() {
        let poly = Airfoil::linear(6.0, Camber::ZeroLiftAngle(-0.02), Drag::Polynomial([0.01, -0.02, 0.4]));
        assert_eq!(poly.drag_coefficient(0.1), 0.01 - 0.02 * 0.1 + 0.4 * 0.1 * 0.1);
        assert_eq!((poly.zero_lift_angle(), poly.mean_line(), poly.polar()), (-0.02, None, None));
        // The table at c_l = a₀ (α − α_L0): α = 0.03 gives c_l = 6 × 0.05 = 0.3, half way.
        let table = Airfoil::linear(6.0, Camber::ZeroLiftAngle(-0.02), Drag::Table(vec![[0.0, 0.01], [0.6, 0.03]]));
        assert!((table.drag_coefficient(0.03) - 0.02).abs() < 1e-15);
        assert_eq!(table.drag_coefficient(1.0), 0.03);
        let polar = Polar::new(&[[-0.1, -0.5, 0.02], [0.1, 0.7, 0.04]]).unwrap();
        let with_polar = Airfoil::with_polar(6.0, polar.clone()).unwrap();
        assert_eq!(with_polar.drag_coefficient(0.0), polar.cd(0.0));
        assert_eq!(with_polar.zero_lift_angle(), polar.zero_lift_angle().unwrap());
        assert!(Airfoil::with_polar(6.0, Polar::new(&[[0.0, 0.1, 0.0], [0.1, 0.5, 0.0]]).unwrap()).is_err());
    }

    #[test]
    fn a_mean_line_sets_the_zero_lift_angle() {
        let line = MeanLine::from_name("naca2412").unwrap();
        let a = Airfoil::linear(2.0 * std::f64::consts::PI, Camber::MeanLine(line), Drag::Polynomial([0.0; 3]));
        assert_eq!(a.zero_lift_angle(), line.zero_lift_angle());
        assert_eq!(a.mean_line(), Some(&line));
    }
}
