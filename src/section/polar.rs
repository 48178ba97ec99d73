//! A static airfoil polar: the section's lift and drag coefficients against the angle of
//! attack, `c_l(α)` and `c_d(α)`, from a table (measured or computed, e.g. XFOIL), for the
//! nonlinear lift of stall.
//!
//! The table's angle `α` is the geometric angle of attack to the chord line (rad here; the
//! case files give degrees). Lookup is linear in `α` between rows. **Beyond the table's
//! ends** the end row's values are held (`c_l` and `c_d` constant, slope 0): a polar that
//! stops at 20° says nothing past it, and holding is the choice that neither invents a
//! post-stall recovery nor lets the lift grow without bound ([`Polar::outside`] tells
//! where that applies).
//!
//! The coefficients are incompressible (the case's Prandtl-Glauert factor multiplies `c_l`,
//! as it multiplies the linear lift).
//!
//! ## Polars by Reynolds and Mach number ([`PolarSet`])
//!
//! A set holds several polars of one airfoil, each at its Reynolds number `Re` (and Mach
//! number `M`, 0 where the source gives none). A section takes the polar at its own `Re` and
//! `M` ([`PolarSet::at`]): **linear in `Re`** between the two polars that bracket it at the
//! same `M` (as qprop.c's `interpolate_airfoil_polars` does), then linear in `M` between the
//! two bracketing Mach numbers; beyond the set's first or last `Re` (or `M`) that end polar
//! is used as it is (held, like the rows of one polar). The blend of two tables is exact: at
//! every `α` of either table `c_l = (1 − w) c_l,1(α) + w c_l,2(α)` (and `c_d` alike), each
//! table read with its own end rows held ([`Polar::blend`]); both are linear between those
//! angles, so the blend is the same function of `α` everywhere.

/// A polar table `c_l(α)`, `c_d(α)`, `α` strictly increasing (rad).
#[derive(Clone, Debug, PartialEq)]
pub struct Polar {
    alpha: Vec<f64>,
    cl: Vec<f64>,
    cd: Vec<f64>,
}

impl Polar {
    /// A polar from rows `[α (rad), c_l, c_d]`; `Err` names the first bad row (fewer than
    /// two rows, a value not finite, `α` not strictly increasing). The case validation
    /// gives the user-facing messages; this guards the engine.
    pub fn new(rows: &[[f64; 3]]) -> Result<Self, String> {
        if rows.len() < 2 {
            return Err(format!("a polar needs at least 2 rows, got {}", rows.len()));
        }
        for (i, r) in rows.iter().enumerate() {
            if !r.iter().all(|x| x.is_finite()) {
                return Err(format!("polar row {i}: not finite"));
            }
            if i > 0 && r[0] <= rows[i - 1][0] {
                return Err(format!("polar row {i}: alpha must increase strictly"));
            }
        }
        Ok(Self {
            alpha: rows.iter().map(|r| r[0]).collect(),
            cl: rows.iter().map(|r| r[1]).collect(),
            cd: rows.iter().map(|r| r[2]).collect(),
        })
    }

    /// The table's angle range `(α_first, α_last)` (rad).
    pub fn range(&self) -> (f64, f64) {
        (self.alpha[0], self.alpha[self.alpha.len() - 1])
    }

    /// True when `alpha` (rad) lies outside the table, where the end values are held.
    pub fn outside(&self, alpha: f64) -> bool {
        let (lo, hi) = self.range();
        alpha < lo || alpha > hi
    }

    /// The interval `i` with `α_i ≤ alpha < α_{i+1}` and the fraction along it, or `None`
    /// beyond the ends (with the end row's index).
    fn locate(&self, alpha: f64) -> Result<(usize, f64), usize> {
        let n = self.alpha.len();
        if alpha <= self.alpha[0] {
            return Err(0);
        }
        if alpha >= self.alpha[n - 1] {
            return Err(n - 1);
        }
        let i = self.alpha.partition_point(|&a| a <= alpha).clamp(1, n - 1) - 1;
        Ok((i, (alpha - self.alpha[i]) / (self.alpha[i + 1] - self.alpha[i])))
    }

    fn lerp(&self, y: &[f64], alpha: f64) -> f64 {
        match self.locate(alpha) {
            Ok((i, f)) => y[i] + f * (y[i + 1] - y[i]),
            Err(i) => y[i],
        }
    }

    /// `c_l` at `alpha` (rad): linear between rows, the end rows' values beyond them.
    pub fn cl(&self, alpha: f64) -> f64 {
        self.lerp(&self.cl, alpha)
    }

    /// `dc_l/dα` (1/rad) at `alpha`: the slope of the row interval holding it (the right one
    /// on a row), 0 beyond the ends.
    pub fn cl_slope(&self, alpha: f64) -> f64 {
        match self.locate(alpha) {
            Ok((i, _)) => (self.cl[i + 1] - self.cl[i]) / (self.alpha[i + 1] - self.alpha[i]),
            Err(_) => 0.0,
        }
    }

    /// `c_d` at `alpha` (rad): linear between rows, the end rows' values beyond them.
    pub fn cd(&self, alpha: f64) -> f64 {
        self.lerp(&self.cd, alpha)
    }

    /// The zero-lift angle `α₀` (rad): where `c_l` rises through 0 between two rows
    /// (`c_l,i ≤ 0 < c_l,i+1`, linear between them), the crossing nearest `α = 0` where
    /// there are several (a polar over ±180° crosses again past stall); `None` when `c_l`
    /// never rises through 0.
    pub fn zero_lift_angle(&self) -> Option<f64> {
        let mut best: Option<f64> = None;
        for i in 0..self.alpha.len() - 1 {
            let (c0, c1) = (self.cl[i], self.cl[i + 1]);
            if c0 <= 0.0 && c1 > 0.0 {
                let a = self.alpha[i] - c0 * (self.alpha[i + 1] - self.alpha[i]) / (c1 - c0);
                if best.is_none_or(|b| a.abs() < b.abs()) {
                    best = Some(a);
                }
            }
        }
        best
    }

    /// The largest `c_l` of the table and its angle (rad).
    pub fn cl_max(&self) -> (f64, f64) {
        let mut best = (self.cl[0], self.alpha[0]);
        for (a, c) in self.alpha.iter().zip(&self.cl) {
            if *c > best.0 {
                best = (*c, *a);
            }
        }
        best
    }

    /// The polar `(1 − w) a + w b` at every angle (rad) of either table (module docs: exact
    /// at every `α`, each table's end rows held beyond it); `w` in [0, 1], `a` itself at
    /// `w = 0` and `b` at `w = 1`, bit for bit.
    pub fn blend(a: &Polar, b: &Polar, w: f64) -> Polar {
        if w <= 0.0 {
            return a.clone();
        }
        if w >= 1.0 {
            return b.clone();
        }
        let mut alpha: Vec<f64> = a.alpha.iter().chain(&b.alpha).copied().collect();
        alpha.sort_by(f64::total_cmp);
        alpha.dedup();
        let mix = |x: f64, y: f64| (1.0 - w) * x + w * y;
        Polar {
            cl: alpha.iter().map(|&x| mix(a.cl(x), b.cl(x))).collect(),
            cd: alpha.iter().map(|&x| mix(a.cd(x), b.cd(x))).collect(),
            alpha,
        }
    }
}

/// One polar of a [`PolarSet`] and the Reynolds and Mach numbers it was computed or
/// measured at.
#[derive(Clone, Debug, PartialEq)]
pub struct PolarAt {
    /// Reynolds number `ρVc/μ`.
    pub reynolds: f64,
    /// Mach number (0 for an incompressible polar).
    pub mach: f64,
    /// The polar.
    pub polar: Polar,
}

/// Polars of one airfoil at several Reynolds (and Mach) numbers (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct PolarSet {
    /// Sorted by Mach number, then Reynolds number; no two alike.
    entries: Vec<PolarAt>,
}

impl PolarSet {
    /// A set from its polars, in any order; `Err` when it is empty, a Reynolds number is not
    /// finite and positive, a Mach number not in [0, 1), or two polars share both numbers.
    pub fn new(mut entries: Vec<PolarAt>) -> Result<Self, String> {
        if entries.is_empty() {
            return Err("a polar set needs at least one polar".into());
        }
        for (i, e) in entries.iter().enumerate() {
            if !(e.reynolds.is_finite() && e.reynolds > 0.0) {
                return Err(format!("polar {i}: the Reynolds number must be finite and positive"));
            }
            if !(e.mach.is_finite() && (0.0..1.0).contains(&e.mach)) {
                return Err(format!("polar {i}: the Mach number must be in [0, 1)"));
            }
        }
        entries.sort_by(|a, b| a.mach.total_cmp(&b.mach).then(a.reynolds.total_cmp(&b.reynolds)));
        if let Some(w) = entries.windows(2).find(|w| w[0].mach == w[1].mach && w[0].reynolds == w[1].reynolds) {
            return Err(format!("two polars at Re = {} and M = {}", w[0].reynolds, w[0].mach));
        }
        Ok(Self { entries })
    }

    /// The polars, sorted by Mach number, then Reynolds number.
    pub fn entries(&self) -> &[PolarAt] {
        &self.entries
    }

    /// The polar at Reynolds number `reynolds` and Mach number `mach` (module docs: linear
    /// in `Re`, then in `M`, the end polars held beyond the set).
    pub fn at(&self, reynolds: f64, mach: f64) -> Polar {
        let mut machs: Vec<f64> = self.entries.iter().map(|e| e.mach).collect();
        machs.dedup();
        let (lo, hi, w) = bracket(&machs, mach);
        let at_mach = |m: f64| {
            let group: Vec<&PolarAt> = self.entries.iter().filter(|e| e.mach == m).collect();
            let res: Vec<f64> = group.iter().map(|e| e.reynolds).collect();
            let (i, k, w) = bracket(&res, reynolds);
            Polar::blend(&group[i].polar, &group[k].polar, w)
        };
        if lo == hi {
            return at_mach(machs[lo]);
        }
        Polar::blend(&at_mach(machs[lo]), &at_mach(machs[hi]), w)
    }
}

/// The bracket `(i, i + 1, w)` of `x` in the increasing `xs`, `x = (1 − w) xs[i] + w xs[i+1]`;
/// `(0, 0, 0)` at or below the first, `(n−1, n−1, 0)` at or above the last.
fn bracket(xs: &[f64], x: f64) -> (usize, usize, f64) {
    let n = xs.len();
    if n == 1 || x <= xs[0] {
        return (0, 0, 0.0);
    }
    if x >= xs[n - 1] {
        return (n - 1, n - 1, 0.0);
    }
    let k = xs.partition_point(|&v| v <= x).clamp(1, n - 1);
    (k - 1, k, (x - xs[k - 1]) / (xs[k] - xs[k - 1]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_between_rows_and_held_beyond() {
        let p = Polar::new(&[[-0.1, -0.5, 0.02], [0.0, 0.1, 0.01], [0.2, 1.3, 0.03]]).unwrap();
        assert_eq!(p.cl(-0.05), -0.2);
        assert!((p.cl(0.1) - 0.7).abs() < 1e-15);
        assert!((p.cd(0.1) - 0.02).abs() < 1e-15);
        assert_eq!(p.cl(-1.0), -0.5);
        assert_eq!(p.cl(1.0), 1.3);
        assert_eq!(p.cd(1.0), 0.03);
        assert_eq!(p.cl_slope(1.0), 0.0);
        assert!((p.cl_slope(0.05) - 6.0).abs() < 1e-12);
        assert!(p.outside(0.21) && !p.outside(0.2));
        assert_eq!(p.cl_max(), (1.3, 0.2));
        // c_l rises through 0 between -0.1 (-0.5) and 0 (0.1): at -0.1 + 0.1 * 0.5 / 0.6.
        assert!((p.zero_lift_angle().unwrap() - (-0.1 + 0.05 / 0.6)).abs() < 1e-15);
        assert_eq!(Polar::new(&[[0.0, 0.1, 0.01], [0.1, 0.5, 0.01]]).unwrap().zero_lift_angle(), None);
    }

    #[test]
    fn refuses_bad_tables() {
        assert!(Polar::new(&[[0.0, 0.0, 0.0]]).is_err());
        assert!(Polar::new(&[[0.0, 0.0, 0.0], [0.0, 1.0, 0.0]]).is_err());
        assert!(Polar::new(&[[0.0, 0.0, 0.0], [1.0, f64::NAN, 0.0]]).is_err());
    }

    #[test]
    fn a_set_interpolates_linearly_in_reynolds_number_then_mach() {
        // Two polars at Re 1e5 and 3e5 on different α grids; at Re 1.5e5, w = 0.25.
        let p1 = Polar::new(&[[-0.1, -0.4, 0.02], [0.1, 0.8, 0.03]]).unwrap();
        let p2 = Polar::new(&[[-0.1, -0.6, 0.01], [0.0, 0.2, 0.01], [0.2, 1.4, 0.02]]).unwrap();
        let at = |reynolds, mach, polar: &Polar| PolarAt { reynolds, mach, polar: polar.clone() };
        let set = PolarSet::new(vec![at(3e5, 0.0, &p2), at(1e5, 0.0, &p1)]).unwrap();
        let p = set.at(1.5e5, 0.0);
        // By hand: α = 0 is a row of p2 only; p1 there is −0.4 + 1.2 × 0.5 = 0.2, so
        // c_l = 0.75 × 0.2 + 0.25 × 0.2 = 0.2; c_d = 0.75 × 0.025 + 0.25 × 0.01 = 0.02125.
        assert!((p.cl(0.0) - 0.2).abs() < 1e-15 && (p.cd(0.0) - 0.02125).abs() < 1e-15);
        // α = 0.2 is past p1's end (held at 0.8, 0.03): 0.75 × 0.8 + 0.25 × 1.4 = 0.95.
        assert!((p.cl(0.2) - 0.95).abs() < 1e-15 && (p.cd(0.2) - 0.0275).abs() < 1e-15);
        // Between rows the blend is exact: α = 0.05 → p1 0.5, p2 0.5 → 0.5.
        assert!((p.cl(0.05) - 0.5).abs() < 1e-15);
        // Held beyond the set: below the first Re the first polar, above the last the last.
        assert_eq!(set.at(5e4, 0.0), p1);
        assert_eq!(set.at(1e6, 0.0), p2);
        assert_eq!(set.at(1e5, 0.0), p1);
        // A second Mach number: M = 0.3 holds p2 alone, so at M = 0.1 (w = 1/3) and Re 1.5e5
        // c_l(0) = (2/3) 0.2 + (1/3) 0.2 and c_l(0.2) = (2/3) 0.95 + (1/3) 1.4 = 1.1.
        let set = PolarSet::new(vec![at(1e5, 0.0, &p1), at(3e5, 0.0, &p2), at(2e5, 0.3, &p2)]).unwrap();
        assert!((set.at(1.5e5, 0.1).cl(0.2) - 1.1).abs() < 1e-14);
        assert_eq!(set.at(1.5e5, 0.5), p2);
        assert!(PolarSet::new(vec![]).is_err());
        assert!(PolarSet::new(vec![at(1e5, 0.0, &p1), at(1e5, 0.0, &p2)]).is_err());
        assert!(PolarSet::new(vec![at(0.0, 0.0, &p1)]).is_err());
        assert!(PolarSet::new(vec![at(1e5, 1.0, &p1)]).is_err());
    }
}
