//! What rotors and wings share below the solver: harmonic motions and spanwise
//! distributions (constant, linear, tabulated). Plain numbers in SI units and radians; this
//! module uses nothing of the crate.

/// A harmonic `amplitude sin(ω t + phase)`, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Harmonic {
    /// Amplitude (rad for a pitch, m for a displacement).
    pub amplitude: f64,
    /// Angular frequency (rad/s).
    pub omega: f64,
    /// Phase (rad).
    pub phase: f64,
}

impl Harmonic {
    /// Value, first and second time derivative at `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let arg = self.omega * t + self.phase;
        let (s, c) = (libm::sin(arg), libm::cos(arg));
        (self.amplitude * s, self.amplitude * self.omega * c, -self.amplitude * self.omega * self.omega * s)
    }
}

/// Sum of harmonics: value and two derivatives.
pub fn eval_sum(h: &[Harmonic], t: f64) -> (f64, f64, f64) {
    h.iter().fold((0.0, 0.0, 0.0), |acc, h| {
        let (a, b, c) = h.eval(t);
        (acc.0 + a, acc.1 + b, acc.2 + c)
    })
}

/// Linear interpolation in a table of `[x, y]` rows, x increasing (clamped at the ends).
pub fn interpolate(table: &[[f64; 2]], x: f64) -> f64 {
    if x <= table[0][0] {
        return table[0][1];
    }
    for w in table.windows(2) {
        if x <= w[1][0] {
            let f = (x - w[0][0]) / (w[1][0] - w[0][0]);
            return w[0][1] + f * (w[1][1] - w[0][1]);
        }
    }
    table[table.len() - 1][1]
}

/// A quantity along the span (chord, twist), as a function of the span coordinate (m).
#[derive(Clone, Debug, PartialEq)]
pub enum Profile {
    /// The same value everywhere.
    Constant(f64),
    /// `slope (x − zero_at)`.
    Linear { slope: f64, zero_at: f64 },
    /// Linear interpolation in `rows` `[x, value]` (clamped at the ends), times `scale`.
    /// The scale converts the table's unit to SI after interpolating, so that a table
    /// written in degrees gives the same bits as interpolating degrees and converting.
    Table { rows: Vec<[f64; 2]>, scale: f64 },
}

impl Profile {
    /// The value at `x` (m).
    pub fn at(&self, x: f64) -> f64 {
        match self {
            Profile::Constant(c) => *c,
            Profile::Linear { slope, zero_at } => slope * (x - zero_at),
            Profile::Table { rows, scale } => interpolate(rows, x) * scale,
        }
    }
}
