//! The accepted ranges: every `pub const` bound with the reason for it, the [`Interval`]
//! and [`IntRange`] types that print them in the messages, and `fmt_f64`, the format of
//! the messages' numbers.

use std::fmt;

/// A real interval with open or closed ends and a unit, printed as `(0, 50] m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    pub lo: f64,
    pub hi: f64,
    pub lo_open: bool,
    pub hi_open: bool,
    pub unit: &'static str,
}

impl Interval {
    /// `[lo, hi]`.
    pub const fn closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self { lo, hi, lo_open: false, hi_open: false, unit }
    }
    /// `(lo, hi]`.
    pub const fn open_closed(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self { lo, hi, lo_open: true, hi_open: false, unit }
    }
    /// `[lo, hi)`.
    pub const fn closed_open(lo: f64, hi: f64, unit: &'static str) -> Self {
        Self { lo, hi, lo_open: false, hi_open: true, unit }
    }
    /// True when `x` (finite) lies in the interval.
    pub fn contains(&self, x: f64) -> bool {
        let above = if self.lo_open { x > self.lo } else { x >= self.lo };
        let below = if self.hi_open { x < self.hi } else { x <= self.hi };
        above && below
    }
}

impl fmt::Display for Interval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let l = if self.lo_open { '(' } else { '[' };
        let r = if self.hi_open { ')' } else { ']' };
        write!(f, "{l}{}, {}{r}", fmt_f64(self.lo), fmt_f64(self.hi))?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// An inclusive integer range, printed as `an integer in [1, 12]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IntRange {
    pub lo: u32,
    pub hi: u32,
}

impl fmt::Display for IntRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "an integer in [{}, {}]", self.lo, self.hi)
    }
}

/// Blades per rotor: from a single-bladed (counterweighted) rotor to the 12 of large
/// contra-rotating propellers.
pub const BLADES: IntRange = IntRange { lo: 1, hi: 12 };
/// Tip radius (m): a 1 cm micro rotor to the largest helicopter rotors (Mi-26: 16 m), with
/// room for wind-turbine-sized blades. Below 1 cm the induced velocities and the momentum
/// inflow underflow (found by the mutated-input campaign: R = 1e-300 wrote `null`).
pub const RADIUS_M: Interval = Interval::closed(0.01, 50.0, "m");
/// Root cutout as a fraction of R, `[0, 0.9)`: at least the outer 10% of the radius lifts.
pub const ROOT_CUTOUT_FRACTION: f64 = 0.9;
/// Chord as a fraction of R, `[1/1000, 1/2]`: a lifting line needs a slender blade; at
/// c = R/2 the aspect ratio is already 2.
pub const CHORD_FRACTION_OF_RADIUS: f64 = 0.5;
/// The least chord as a fraction of the tip radius (rotor) or of the span (wing): an
/// aspect ratio of a thousand. Thinner, the core and the chord probes collapse and the
/// iteration matrix turns singular (the fuzz test found chord 5e-324 accepted).
pub const MIN_CHORD_FRACTION: f64 = 1e-3;
/// A geometry table's station r/R, `(0, 1]`: on the blade, from the hub to the tip.
pub const GEOMETRY_R_OVER_R: Interval = Interval::open_closed(0.0, 1.0, "");
/// A geometry table's chord c/R: the chord range above, as a fraction of R.
pub const GEOMETRY_C_OVER_R: Interval = Interval::closed(MIN_CHORD_FRACTION, CHORD_FRACTION_OF_RADIUS, "");
/// A geometry table's absolute pitch β (deg): beyond ±90° the section faces backwards.
pub const GEOMETRY_BETA_DEG: Interval = Interval::closed(-90.0, 90.0, "deg");
/// The least r/R of a geometry table's last row: the last row's chord and pitch are held
/// out to the tip, over at most the outer 10% of the radius.
pub const GEOMETRY_MIN_LAST_R_OVER_R: f64 = 0.9;
/// Total twist over the lifting blade, `|twist rate|·(R − cutout)` or any table entry
/// (deg): 90° would turn the section flat to the flow.
pub const MAX_TOTAL_TWIST_DEG: f64 = 90.0;
/// Pitch (feathering) axis as a fraction of the chord from the leading edge.
pub const PITCH_AXIS_CHORD_FRACTION: Interval = Interval::closed(0.0, 1.0, "");
/// Lift-curve slope (1/rad): thin-airfoil theory gives 2π ≈ 6.28; measured slopes are
/// lower; above 10 is no airfoil.
pub const LIFT_SLOPE_PER_RAD: Interval = Interval::open_closed(0.0, 10.0, "1/rad");
/// Zero-lift angle (deg): NACA sections lie within about ±5° (Abbott & von Doenhoff).
pub const ZERO_LIFT_ANGLE_DEG: Interval = Interval::closed(-10.0, 10.0, "deg");
/// Profile drag at zero angle: smooth airfoils ≈ 0.005, rough or thick ≈ 0.02.
pub const CD0: Interval = Interval::closed(0.0, 0.2, "");
/// Linear drag term (1/rad) of `cd0 + cd1 α + cd2 α²`.
pub const CD1_PER_RAD: Interval = Interval::closed(-1.0, 1.0, "1/rad");
/// Quadratic drag term (1/rad²).
pub const CD2_PER_RAD2: Interval = Interval::closed(0.0, 10.0, "1/rad^2");
/// Lift coefficient of a drag-table row: attached-flow sections stay within about ±2.
pub const DRAG_TABLE_CL: Interval = Interval::closed(-3.0, 3.0, "");
/// Drag coefficient of a drag-table row.
pub const DRAG_TABLE_CD: Interval = Interval::open_closed(0.0, 2.0, "");
/// Angle of attack of a polar row: the whole circle (wind-turbine polars span ±180°).
pub const POLAR_ALPHA_DEG: Interval = Interval::closed(-180.0, 180.0, "deg");
/// Lift coefficient of a polar row: beyond any single-element airfoil (about ±2.5 with
/// high lift), so a unit slip (c_l in percent) is caught.
pub const POLAR_CL: Interval = Interval::closed(-5.0, 5.0, "");
/// Drag coefficient of a polar row: a flat plate broadside is about 2.
pub const POLAR_CD: Interval = Interval::open_closed(0.0, 3.0, "");
/// Reynolds number of a polar of `polars_by_reynolds`: from small models (10³) to full-size
/// wings (10⁹ is beyond any airfoil test).
pub const POLAR_REYNOLDS: Interval = Interval::closed(1.0e3, 1.0e9, "");
/// Mach number of a polar of `polars_by_reynolds`.
pub const POLAR_MACH: Interval = Interval::closed_open(0.0, 0.95, "");
/// The most polars of `polars_by_reynolds`.
pub const MAX_POLARS_BY_REYNOLDS: usize = 40;
/// Dynamic viscosity of air (Pa s): 1.79 × 10⁻⁵ at ISA sea level, 1.42 × 10⁻⁵ at the
/// tropopause, 3 × 10⁻⁵ air at about 350 °C.
pub const DYNAMIC_VISCOSITY_PA_S: Interval = Interval::closed(1.0e-6, 1.0e-4, "Pa s");
/// Rotor speed (rev/min): from slow wind turbines to small model rotors; under 1 rpm the
/// step's time and the wake's rows degenerate (the fuzz test found 5e-324 accepted, and
/// its iteration matrix singular).
pub const RPM: Interval = Interval::closed(1.0, 20000.0, "rpm");
/// Axial flight speed (m/s), hover (0) to fast propeller flight (≈ Mach 1.2 at sea level
/// would be 400 m/s: excluded).
pub const AXIAL_SPEED_M_S: Interval = Interval::closed_open(0.0, 400.0, "m/s");
/// Air density (kg/m³): sea level is 1.225; 2 is far beyond any flight condition; 0.001 is
/// below Mars' surface (≈ 0.017, where Ingenuity flew). A density near 0 made the
/// coefficients 0/0 (found by the mutated-input campaign: 5e-324 wrote `cl: null`).
pub const AIR_DENSITY_KG_M3: Interval = Interval::closed(0.001, 2.0, "kg/m^3");
/// Speed of sound (m/s): 295 m/s at the tropopause, 340.3 at ISA sea level, 500 would be
/// air at about 350 °C.
pub const SPEED_OF_SOUND_M_S: Interval = Interval::open_closed(100.0, 500.0, "m/s");
/// Collective pitch at the zero-twist station (deg): negative for windmilling, 55° for
/// a proprotor in cruise (seed Table 2), 80° for a feathering propeller.
pub const COLLECTIVE_DEG: Interval = Interval::closed(-30.0, 80.0, "deg");
/// A trim's relative tolerance: finer than 1e-6 is below what a converged run's mean holds
/// (its own convergence moves it by `convergence_tolerance`), coarser than 10% is no trim.
pub const TRIM_TOLERANCE: Interval = Interval::closed(1e-6, 0.1, "");
/// A trim's runs: at least the start and one step; 30 converged runs is hours on a big case.
pub const TRIM_ITERATIONS: IntRange = IntRange { lo: 2, hi: 30 };
/// The tip Mach number must stay below this when `compressibility` is on (the
/// Prandtl-Glauert factor `1/√(1−M²)` diverges at 1 and is wrong well before).
pub const MAX_TIP_MACH: f64 = 0.95;
/// Harmonic pitch amplitude (deg): small-amplitude theory; 20° is already large.
pub const PITCH_AMPLITUDE_DEG: Interval = Interval::closed(0.0, 20.0, "deg");
/// Flap tip amplitude as a fraction of R, `[0, 0.2]`.
pub const FLAP_TIP_FRACTION_OF_RADIUS: f64 = 0.2;
/// Harmonic frequency (/rev).
pub const PER_REV: Interval = Interval::open_closed(0.0, 24.0, "/rev");
/// Harmonics per motion list.
pub const MAX_HARMONICS: usize = 8;
/// Spanwise sections per blade (wing: across the span). From 3: the presets' wings with 2
/// sections diverge after about 170 steps ("bound circulation is not finite"; found by the
/// fuzz test, `tests/case_fuzz.rs`), and 3 run.
pub const SECTIONS: IntRange = IntRange { lo: 3, hi: 200 };
/// Lifting-surface chordwise panels per section: 1 (the ¼-¾ lattice of LL) to 32 (the
/// convergence test's loads change by under 0.5% beyond 8; the surface's matrix holds
/// (sections × panels)² numbers, 51 MB at 200 × 32).
pub const CHORDWISE_PANELS: IntRange = IntRange { lo: 1, hi: 32 };
/// Chord probes per section.
pub const CHORD_PROBES: IntRange = IntRange { lo: 1, hi: 128 };
/// Rotor azimuth step (deg): the seed converges at 2.5°; 0.01° is 36000 steps per
/// revolution, far finer than any study needs (found by the mutated-input campaign: 5e-324 made 360/step infinite).
pub const AZIMUTH_STEP_DEG: Interval = Interval::closed(0.01, 30.0, "deg");
/// Revolutions to run.
pub const REVOLUTIONS: Interval = Interval::open_closed(0.0, 200.0, "rev");
/// Revolutions of wake kept.
pub const WAKE_REVOLUTIONS: Interval = Interval::open_closed(0.0, 50.0, "rev");
/// Free-wake length (rev): as long as the wake kept at most (rows beyond the wake kept
/// do not exist; a longer free length is the whole wake).
pub const FREE_WAKE_REVOLUTIONS: Interval = Interval::open_closed(0.0, 50.0, "rev");
/// Steps between the free wake's velocity evaluations: 1 (every step) to 360 (a
/// revolution at 1° steps); more would leave the wake's self-induction out of whole
/// revolutions.
pub const FREE_WAKE_UPDATE_STEPS: IntRange = IntRange { lo: 1, hi: 360 };
/// The tree code's opening angle: 0 is the direct sum; above 1 a cluster would be
/// expanded at a point inside its own ball.
pub const TREE_THETA: Interval = Interval::closed_open(0.0, 1.0, "");
/// Relative change of the mean thrust per revolution that ends a rotor run: above 0.1 the
/// start transient alone would pass it; any positive value below is accepted
/// (`revolutions` caps the run).
pub const CONVERGENCE_TOLERANCE: Interval = Interval::open_closed(0.0, 0.1, "");
/// Normalized change in circulation that ends a step's iteration. Below about 1e-16 the
/// change is rounding and never gets under it (the mutated-input campaign): 1e-10 leaves room for the
/// rounding of a 200-section system.
pub const TOLERANCE: Interval = Interval::closed(1e-10, 0.1, "");
/// Iteration limit per step: the Newton iteration converges in one correction and the
/// second iteration measures that (see `solver`), so 1 always failed at step 1.
pub const MAX_ITERATIONS: IntRange = IntRange { lo: 2, hi: 1000 };
/// Vortex core radius (chords) with a core model; with `"none"` 0 is also accepted.
pub const CORE_RADIUS_CHORDS: Interval = Interval::open_closed(0.0, 2.0, "chords");
/// Core radius (chords) accepted with core model `"none"` (ignored by the kernel).
pub const CORE_RADIUS_CHORDS_NO_CORE: Interval = Interval::closed(0.0, 2.0, "chords");
/// Core growth factor `δ` (dimensionless): 1 is laminar; OLAF's guide puts rotors between
/// 1 and 1000.
pub const CORE_GROWTH_DELTA: Interval = Interval::closed(0.0, 1.0e5, "");
/// Kinematic viscosity (m²/s): air at sea level is 1.46e-5, water 1e-6.
pub const KINEMATIC_VISCOSITY_M2_S: Interval = Interval::open_closed(0.0, 1.0e-3, "m²/s");
/// Wing span (m): from 1 cm (found by the mutated-input campaign: 1e-300 wrote `cl: null`).
pub const SPAN_M: Interval = Interval::closed(0.01, 1000.0, "m");
/// Wing freestream speed (m/s): from 0.1 m/s, a slow walk (found by the mutated-input campaign: 1e-300 wrote
/// `cl: null`).
pub const FREESTREAM_M_S: Interval = Interval::closed(0.1, 400.0, "m/s");
/// Wing angle of attack (deg): attached flow, where a potential-flow model holds.
pub const ALPHA_DEG: Interval = Interval::closed(-20.0, 20.0, "deg");
/// Heave frequency (Hz) (wing pitch too).
pub const FREQUENCY_HZ: Interval = Interval::open_closed(0.0, 1000.0, "Hz");
/// Wing time steps.
pub const STEPS: IntRange = IntRange { lo: 1, hi: 200_000 };
/// Wing time step (s): any positive finite value (see [`WAKE_ROW_CHORDS`] for the row it
/// sheds).
pub const TIME_STEP_S: Interval = Interval::open_closed(0.0, f64::MAX, "s");
/// A wing's wake row `V∞·Δt` in root chords: from 1e-4 (shorter rows' filaments vanish
/// under the vortex core) to 100 (one row longer than a hundred chords is no wake).
pub const WAKE_ROW_CHORDS: Interval = Interval::closed(1e-4, 100.0, "root chords");

// ---------------------------------------------------------------------------------------
// Combined limits: every field may be in range while their product is not (found by the mutated-input campaign: a
// valid link asked for years of compute). What a case may cost in all.
// ---------------------------------------------------------------------------------------

/// The fewest steps a run takes: a rotor's `revolutions × 360/azimuth_step_deg` must
/// round to at least one step (found by the mutated-input campaign: `revolutions: 5e-324` ran zero steps).
pub const MIN_STEPS: u64 = 1;
/// The most steps a rotor run may take (`revolutions × 360/azimuth_step_deg`): a million,
/// 200 revolutions at 0.072°; every history stays within a browser tab and the page's
/// `u32` step counters.
pub const MAX_STEPS: u64 = 1_000_000;
/// The most wake lattice nodes a run keeps, `wake rows × (sections + 1)` (rotor rows:
/// `wake_revolutions × 360/azimuth_step_deg`; wing: `wake_rows` or `steps`): four
/// million, 14× the `bo105-hover` preset's wake.
pub const MAX_LATTICE_NODES: u64 = 4_000_000;
/// The most memory a run may need by the cost model (bytes, every model together): 2 GB,
/// what a browser tab can hold (a wasm32 heap tops out at 4 GiB, and a tab is killed well
/// before on most machines).
pub const MAX_MEMORY_BYTES: f64 = 2.0e9;
/// The most a run may cost by the cost model (s on one core of the reference machine,
/// the longest model): one day. Above, the run is refused whatever `--force` says
/// (`ullt run` asks for `--force` above ten minutes).
pub const MAX_RUN_SECONDS: f64 = 86_400.0;
/// The command line runs a case (or a sweep) the cost model prices over this (s) only with
/// `--force`: ten minutes.
pub const COMMAND_LINE_ASKS_ABOVE_S: f64 = 600.0;
/// The page asks before it starts a run it prices over this (s, on the page).
pub const PAGE_ASKS_ABOVE_S: f64 = 30.0;
/// A share link starts its run by itself only up to this estimate (s, on the page).
pub const LINK_AUTORUN_MAX_S: f64 = 15.0;
/// The page runs about this much slower than one native core of the cost model's
/// reference machine (the README's speed table, `pkg-config/bench-wasm.mjs`).
pub const PAGE_SLOWDOWN: f64 = 1.3;
/// The longest string a case may hold (bytes): a name or a description.
pub const MAX_STRING_BYTES: usize = 1000;
/// The most rows a chord or twist table may hold.
pub const MAX_TABLE_ROWS: usize = 1000;
/// The largest case text read (bytes), file or share link after decompression: 1 MB,
/// a thousand times a preset.
pub const MAX_CASE_BYTES: usize = 1_000_000;
/// The deepest a case's JSON may nest (objects and arrays): a case nests 4 levels, so 64
/// leaves room for any case and refuses a nesting bomb before it is parsed, the same in the
/// engine and in the page's link decoder (`web/js/share.js`, `MAX_NESTING`).
pub const MAX_CASE_NESTING: usize = 64;

/// The deepest nesting of objects and arrays in JSON text `json` (brackets inside strings
/// not counted; the text need not be valid JSON).
pub fn json_nesting(json: &str) -> usize {
    let (mut depth, mut deepest, mut in_string, mut escaped) = (0usize, 0usize, false, false);
    for b in json.bytes() {
        match (in_string, escaped, b) {
            (true, true, _) => escaped = false,
            (true, false, b'\\') => escaped = true,
            (true, false, b'"') => in_string = false,
            (true, false, _) => {}
            (false, _, b'"') => in_string = true,
            (false, _, b'[' | b'{') => {
                depth += 1;
                deepest = deepest.max(depth);
            }
            (false, _, b']' | b'}') => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    deepest
}
/// The most errors reported for one case; the rest are counted in one last line.
pub const MAX_ERRORS: usize = 20;
/// The longest piece of a user's input an error quotes (characters): a case's value, a
/// polar file's word or line, a sweep's range or name, an argument; see [`shown_input`].
pub const MAX_VALUE_CHARS: usize = 60;

/// The one rule for quoting a user's input in an error, in every reader (case, polar
/// file, sweep spec, command line; the page's `share.js` `shown` keeps the same): `text`
/// as it is up to [`MAX_VALUE_CHARS`] characters; longer, its first [`MAX_VALUE_CHARS`]
/// characters, `…` and its length, `abc… (15000 bytes)`. A number is quoted as
/// [`fmt_f64`] writes it (`1e300`, never 300 digits).
pub fn shown_input(text: &str) -> String {
    if text.chars().count() <= MAX_VALUE_CHARS {
        text.to_string()
    } else {
        let head: String = text.chars().take(MAX_VALUE_CHARS).collect();
        format!("{head}… ({} bytes)", text.len())
    }
}

/// A rotor's azimuth steps per revolution at `step_deg` a step, as
/// `driver::setup::rotor_stepping` counts them (rounded, at least one).
pub fn steps_per_rev(step_deg: f64) -> f64 {
    (360.0 / step_deg).round().max(1.0)
}

/// Shortest text that reads back as the same `f64` (`-1`, `0.121`, `NaN`, `inf`), in
/// exponent form outside `[1e-4, 1e16)` (`5e-324`, `1e300`: never hundreds of digits).
pub fn fmt_f64(x: f64) -> String {
    if x == f64::MAX {
        "∞".to_string()
    } else if x != 0.0 && x.is_finite() && (x.abs() < 1e-4 || x.abs() >= 1e16) {
        // `5e-324`, not 324 digits (the mutated-input campaign).
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}
