//! Rotor-case checks: the blade (radius, cutout, chord, twist, airfoil and mean line), the
//! operation (with the tip Mach number limit) and the pitch and flap motion.
//!
//! The airfoil arrives as one valid choice (`schema::Airfoil`: a polar, or a camber and a
//! drag; what excludes what is refused when the file is read), so only its values are
//! checked here: ranges, the mean line's name, the shipped polar's name, the tables' rows.

use super::checker::{Checker, TABLE_END_SLACK};
use super::ranges::*;
use crate::case::polars::{shipped_polar, shipped_polar_names, shipped_polar_set};
use crate::case::schema::{
    Airfoil, Camber, Drag, FreeWakeMethod, Model, Motion, Operation, PolarSource, ReynoldsPolar, RotorCase, RotorSpec,
    WakeKind,
};
use crate::section::mean_line::MeanLine;
use crate::wake::model::period_steps;

impl Checker {
    pub(super) fn rotor_case(&mut self, case: &RotorCase) {
        self.schema_version(case.schema_version);
        self.string("name", &case.name);
        let radius_ok = self.rotor_spec(&case.rotor);
        self.operation(&case.operation, &case.rotor, radius_ok, case.solver.compressibility);
        self.polar_mach(case);
        self.motion(&case.motion, &case.rotor, radius_ok);
        self.solver_common(&case.solver);
        self.solver_rotor(&case.solver);
        self.surface_rotor(case);
        self.free_wake_method(case);
        self.free_wake_roll_up(case);
        self.rotor_work(&case.solver);
    }

    /// `solver.free_wake_method`: a free-wake setting; the relaxation solves a steady or a
    /// periodic wake, so its pitch and flap harmonics must repeat within a revolution in
    /// whole steps ([`period_steps`]), and the lifting surface takes only the steady one
    /// (its kernels hold a wake rigid in the blade's frame, which a periodic one is not:
    /// with the direct sums over its wake every step it would run for hours).
    fn free_wake_method(&mut self, case: &RotorCase) {
        let Some(method) = case.solver.free_wake_method else {
            return;
        };
        let name = match method {
            FreeWakeMethod::Relaxation => "\"relaxation\"",
            FreeWakeMethod::TimeMarching => "\"time-marching\"",
        };
        let moving = case.motion.moving_per_rev();
        if case.solver.wake != WakeKind::Free {
            self.err("solver.free_wake_method", name, "a free-wake setting: leave it out, or set solver.wake \"free\"");
        } else if method == FreeWakeMethod::Relaxation && !moving.is_empty() {
            let Some(step) = case.solver.azimuth_step_deg.filter(|x| AZIMUTH_STEP_DEG.contains(*x)) else {
                return;
            };
            if period_steps(&moving, steps_per_rev(step) as usize).is_none() {
                self.err(
                    "solver.free_wake_method",
                    name,
                    "relaxes a wake that repeats within a revolution: every pitch and flap harmonic's per_rev must \
                     be a whole number; use \"time-marching\"",
                );
            } else if let Some(i) = case.solver.models.iter().position(|m| *m == Model::Uvlm) {
                self.err(
                    format!("solver.models[{i}]"),
                    "\"uvlm\"",
                    "the lifting surface takes the relaxed wake in steady flight only (no pitch or flap \
                     harmonics); run \"usll\" or \"ll\" on the periodic relaxed wake, or set free_wake_method \
                     \"time-marching\"",
                );
            }
        }
    }

    /// `solver.free_wake_roll_up`: a time-marched free wake's setting (the relaxation always
    /// rolls up).
    fn free_wake_roll_up(&mut self, case: &RotorCase) {
        let Some(v) = case.solver.free_wake_roll_up else {
            return;
        };
        if case.solver.wake != WakeKind::Free {
            self.err(
                "solver.free_wake_roll_up",
                v.to_string(),
                "a free-wake setting: leave it out, or set solver.wake \"free\"",
            );
        } else if !v && case.solver.free_wake_method == Some(FreeWakeMethod::Relaxation) {
            self.err(
                "solver.free_wake_roll_up",
                "false",
                "the relaxation always rolls its far wake up: leave it out, or set free_wake_method \"time-marching\"",
            );
        }
    }

    /// The lifting surface ("uvlm") on a rotor: linear, so an airfoil polar is refused.
    /// (`solver.chordwise_panels` is range-checked for every case and read by the surface
    /// only, as on a wing.)
    fn surface_rotor(&mut self, case: &RotorCase) {
        if let Some(i) = case.solver.models.iter().position(|m| *m == Model::Uvlm) {
            if let Airfoil::Polar { polar, .. } = &case.rotor.airfoil {
                let field = match polar {
                    PolarSource::Shipped(_) => "polar_name",
                    PolarSource::Table(_) => "polar_alpha_deg_cl_cd",
                    PolarSource::ByReynolds(_) => "polars_by_reynolds",
                };
                self.err(
                    format!("solver.models[{i}]"),
                    "\"uvlm\"",
                    format!(
                        "the lifting surface is linear (no stall): it cannot run with rotor.airfoil.{field}; \
                         use lift_slope_per_rad with a mean_line, or run \"usll\", \"ll\" or \"bemt\""
                    ),
                );
            }
        }
    }

    /// Polars at a Mach number above 0 hold compressibility already: the Prandtl-Glauert
    /// factor on top of them would count it twice.
    fn polar_mach(&mut self, case: &RotorCase) {
        if let Airfoil::Polar { polar: PolarSource::ByReynolds(set), .. } = &case.rotor.airfoil {
            if let Some(i) = set.iter().position(|p| p.mach > 0.0) {
                if case.solver.compressibility {
                    self.err(
                        format!("rotor.airfoil.polars_by_reynolds[{i}].mach"),
                        fmt_f64(set[i].mach),
                        "a polar at M > 0 holds compressibility already: set solver.compressibility to false \
                         (the Prandtl-Glauert factor would count it twice)",
                    );
                }
            }
        }
    }

    /// Returns true when radius and cutout are usable for the dependent checks.
    fn rotor_spec(&mut self, r: &RotorSpec) -> bool {
        self.int("rotor.blades", r.blades, BLADES);
        let radius_ok = self.real("rotor.radius_m", r.radius_m, RADIUS_M);
        if let Some(rows) = &r.geometry_table {
            return self.geometry_table(r, rows, radius_ok);
        }
        let Some(cutout) = r.root_cutout_m else {
            self.err(
                "rotor.root_cutout_m",
                "",
                "missing: give root_cutout_m (m), or a geometry_table whose first row starts the lifting blade",
            );
            return false;
        };
        let cutout_ok = self.root_cutout(cutout, r.radius_m, radius_ok);
        let usable = radius_ok && cutout_ok;
        self.chord(r, cutout, usable);
        self.twist(r, cutout, radius_ok, usable);
        self.real("rotor.pitch_axis_chord_fraction", r.pitch_axis_chord_fraction, PITCH_AXIS_CHORD_FRACTION);
        self.airfoil("rotor.airfoil", &r.airfoil);
        usable
    }

    /// Chord: one form, within (0, R/2] (R/1000 to R/2 once radius and cutout are usable).
    fn chord(&mut self, r: &RotorSpec, cutout: f64, usable: bool) {
        let big_r = r.radius_m;
        let chord_range = Interval::closed(MIN_CHORD_FRACTION * big_r, CHORD_FRACTION_OF_RADIUS * big_r, "m");
        match (&r.chord_m, &r.chord_table_m) {
            (Some(_), Some(_)) => self.err("rotor.chord_m", "", "give chord_m or chord_table_m, not both"),
            (None, None) => self.err("rotor.chord_m", "", "missing: give chord_m (constant) or chord_table_m"),
            (Some(c), None) => {
                if usable {
                    self.real_noted("rotor.chord_m", *c, chord_range, " (R/1000 to R/2)");
                } else {
                    self.real("rotor.chord_m", *c, Interval::open_closed(0.0, f64::MAX, "m"));
                }
            }
            (None, Some(t)) => {
                if usable {
                    self.table("rotor.chord_table_m", t, cutout, big_r, "the tip radius", chord_range);
                }
            }
        }
    }

    /// Twist: one form, linear (with its zero station) or a table relative to the collective.
    fn twist(&mut self, r: &RotorSpec, cutout: f64, radius_ok: bool, usable: bool) {
        let big_r = r.radius_m;
        match (&r.twist_deg_per_m, &r.twist_table_deg) {
            (Some(_), Some(_)) => {
                self.err("rotor.twist_deg_per_m", "", "give twist_deg_per_m or twist_table_deg, not both")
            }
            (None, None) => {
                self.err("rotor.twist_deg_per_m", "", "missing: give twist_deg_per_m (linear) or twist_table_deg")
            }
            (Some(rate), None) => {
                if self.finite("rotor.twist_deg_per_m", *rate) && usable {
                    let total = rate.abs() * (big_r - cutout);
                    if total > MAX_TOTAL_TWIST_DEG {
                        self.err(
                            "rotor.twist_deg_per_m",
                            fmt_f64(*rate),
                            format!(
                                "total twist |rate|·(R − cutout) = {:.1} deg must be at most {} deg",
                                total,
                                fmt_f64(MAX_TOTAL_TWIST_DEG)
                            ),
                        );
                    }
                }
                if let Some(z) = r.twist_zero_station_m {
                    if radius_ok {
                        self.real("rotor.twist_zero_station_m", z, Interval::closed(0.0, big_r, "m"));
                    } else {
                        self.finite("rotor.twist_zero_station_m", z);
                    }
                }
            }
            (None, Some(t)) => {
                if r.twist_zero_station_m.is_some() {
                    self.err(
                        "rotor.twist_zero_station_m",
                        fmt_f64(r.twist_zero_station_m.unwrap_or(f64::NAN)),
                        "only with twist_deg_per_m: a twist table is relative to the collective as written",
                    );
                }
                if usable {
                    let range = Interval::closed(-MAX_TOTAL_TWIST_DEG, MAX_TOTAL_TWIST_DEG, "deg");
                    self.table("rotor.twist_table_deg", t, cutout, big_r, "the tip radius", range);
                }
            }
        }
    }

    /// `root_cutout_m` in `[0, 0.9 R)`; true when it is.
    fn root_cutout(&mut self, cutout: f64, big_r: f64, radius_ok: bool) -> bool {
        if radius_ok {
            let range = Interval::closed_open(0.0, ROOT_CUTOUT_FRACTION * big_r, "m");
            self.real_noted("rotor.root_cutout_m", cutout, range, &format!(" (0.9 R, R = {} m)", fmt_f64(big_r)))
        } else {
            self.finite("rotor.root_cutout_m", cutout)
        }
    }

    /// A blade given as `[[r/R, c/R, β_deg], ...]` (the UIUC propeller database's form):
    /// the table's own checks, the fields it replaces absent, and the root cutout against
    /// its first row. Returns true when the radius and the lifting blade's start are usable.
    fn geometry_table(&mut self, r: &RotorSpec, rows: &[[f64; 3]], radius_ok: bool) -> bool {
        const FIELD: &str = "rotor.geometry_table";
        let replaced = [
            ("chord_m", r.chord_m.is_some()),
            ("chord_table_m", r.chord_table_m.is_some()),
            ("twist_deg_per_m", r.twist_deg_per_m.is_some()),
            ("twist_zero_station_m", r.twist_zero_station_m.is_some()),
            ("twist_table_deg", r.twist_table_deg.is_some()),
        ];
        for (name, given) in replaced {
            if given {
                self.err(
                    format!("rotor.{name}"),
                    "",
                    "must be absent with geometry_table: the table gives the chord (c/R) and the absolute pitch (β)",
                );
            }
        }
        self.real("rotor.pitch_axis_chord_fraction", r.pitch_axis_chord_fraction, PITCH_AXIS_CHORD_FRACTION);
        self.airfoil("rotor.airfoil", &r.airfoil);
        if rows.len() < 2 {
            self.err(FIELD, format!("{} rows", rows.len()), "a table needs at least 2 rows [r/R, c/R, beta_deg]");
            return false;
        }
        if rows.len() > MAX_TABLE_ROWS {
            self.err(FIELD, format!("{} rows", rows.len()), format!("a table holds at most {MAX_TABLE_ROWS} rows"));
            return false;
        }
        if !self.geometry_rows(rows) {
            return false;
        }
        let last = rows[rows.len() - 1][0];
        if last < GEOMETRY_MIN_LAST_R_OVER_R {
            self.err(
                format!("{FIELD}[{}][0]", rows.len() - 1),
                fmt_f64(last),
                format!(
                    "the last row must be at r/R >= {GEOMETRY_MIN_LAST_R_OVER_R}: its chord and pitch are held out to the \
                     tip, over at most the outer 10% of the radius"
                ),
            );
        }
        self.geometry_cutout(r, rows[0][0], radius_ok)
    }

    /// Every row of a geometry table: r/R in range and rising, c/R and β in range. True
    /// when the stations (r/R) are usable.
    fn geometry_rows(&mut self, rows: &[[f64; 3]]) -> bool {
        const FIELD: &str = "rotor.geometry_table";
        let mut stations_ok = true;
        for (i, row) in rows.iter().enumerate() {
            let f = format!("{FIELD}[{i}]");
            if !GEOMETRY_R_OVER_R.contains(row[0]) {
                self.err(format!("{f}[0]"), fmt_f64(row[0]), format!("r/R must be in {GEOMETRY_R_OVER_R}"));
                stations_ok = false;
            } else if !self.rises(FIELD, rows, i, "r/R", "") {
                stations_ok = false;
            }
            if !GEOMETRY_C_OVER_R.contains(row[1]) {
                self.err(
                    format!("{f}[1]"),
                    fmt_f64(row[1]),
                    format!("c/R must be in {GEOMETRY_C_OVER_R} (the chord as a fraction of the tip radius)"),
                );
            }
            if !GEOMETRY_BETA_DEG.contains(row[2]) {
                self.err(
                    format!("{f}[2]"),
                    fmt_f64(row[2]),
                    format!("beta (the absolute blade pitch) must be in {GEOMETRY_BETA_DEG}"),
                );
            }
        }
        stations_ok
    }

    /// With a geometry table whose first station is `first` (r/R): the lifting blade starts
    /// there (no `root_cutout_m`) or at a cutout not inboard of it. True when usable.
    fn geometry_cutout(&mut self, r: &RotorSpec, first: f64, radius_ok: bool) -> bool {
        const FIELD: &str = "rotor.geometry_table";
        let Some(cutout) = r.root_cutout_m else {
            if first >= ROOT_CUTOUT_FRACTION {
                self.err(
                    format!("{FIELD}[0][0]"),
                    fmt_f64(first),
                    format!(
                        "the first row starts the lifting blade (no root_cutout_m given) and must be at r/R < \
                         {ROOT_CUTOUT_FRACTION}"
                    ),
                );
                return false;
            }
            return radius_ok;
        };
        let ok = self.root_cutout(cutout, r.radius_m, radius_ok);
        if ok && radius_ok {
            let start = first * r.radius_m;
            let slack = TABLE_END_SLACK * r.radius_m.abs().max(1.0);
            if cutout < start - slack {
                self.err(
                    "rotor.root_cutout_m",
                    fmt_f64(cutout),
                    format!(
                        "must not be inboard of the geometry table's first row, r/R = {} (r = {} m): there is \
                         no blade data there; leave root_cutout_m out to start the lifting blade at the first row",
                        fmt_f64(first),
                        fmt_f64(start)
                    ),
                );
                return false;
            }
        }
        ok && radius_ok
    }

    /// The airfoil's values: the lift slope, then the camber, the drag or the polar of
    /// whichever choice it holds.
    fn airfoil(&mut self, path: &str, a: &Airfoil) {
        self.real(&format!("{path}.lift_slope_per_rad"), a.lift_slope_per_rad(), LIFT_SLOPE_PER_RAD);
        match a {
            Airfoil::Linear { camber, drag, .. } => {
                self.camber(path, camber);
                self.drag(path, drag);
            }
            Airfoil::Polar { polar: PolarSource::Shipped(name), .. } => self.polar_name(path, name),
            Airfoil::Polar { polar: PolarSource::Table(rows), .. } => {
                self.polar_table(&format!("{path}.polar_alpha_deg_cl_cd"), rows)
            }
            Airfoil::Polar { polar: PolarSource::ByReynolds(set), .. } => self.polars_by_reynolds(path, set),
        }
    }

    /// A zero-lift angle in range, or a mean line the section model knows.
    fn camber(&mut self, path: &str, camber: &Camber) {
        match camber {
            Camber::ZeroLiftAngleDeg(deg) => {
                self.real(&format!("{path}.zero_lift_angle_deg"), *deg, ZERO_LIFT_ANGLE_DEG);
            }
            Camber::MeanLine(name) if name.len() > 40 => self.err(
                format!("{path}.mean_line"),
                format!("{name:?}"),
                "not a mean line the section model knows (expected e.g. naca2412, naca23012, naca230, flat)",
            ),
            Camber::MeanLine(name) => {
                if let Err(why) = check_mean_line(name) {
                    self.err(format!("{path}.mean_line"), format!("{name:?}"), why);
                }
            }
        }
    }

    /// The drag polynomial's terms in range, or a `[c_l, c_d]` table: ≥ 2 rows, c_l rising.
    fn drag(&mut self, path: &str, drag: &Drag) {
        let rows = match drag {
            Drag::Polynomial { cd0, cd1_per_rad, cd2_per_rad2 } => {
                self.real(&format!("{path}.cd0"), *cd0, CD0);
                self.real(&format!("{path}.cd1_per_rad"), *cd1_per_rad, CD1_PER_RAD);
                self.real(&format!("{path}.cd2_per_rad2"), *cd2_per_rad2, CD2_PER_RAD2);
                return;
            }
            Drag::TableClCd(rows) => rows,
        };
        let field = format!("{path}.drag_table_cl_cd");
        if rows.len() < 2 {
            self.err(&field, format!("{} rows", rows.len()), "a table needs at least 2 rows [c_l, c_d]");
        }
        for (i, row) in rows.iter().enumerate() {
            let f = format!("{field}[{i}]");
            if !DRAG_TABLE_CL.contains(row[0]) {
                self.err(format!("{f}[0]"), fmt_f64(row[0]), format!("c_l must be in {DRAG_TABLE_CL}"));
            } else {
                self.rises(&field, rows, i, "c_l", "");
            }
            if !DRAG_TABLE_CD.contains(row[1]) {
                self.err(format!("{f}[1]"), fmt_f64(row[1]), format!("c_d must be in {DRAG_TABLE_CD}"));
            }
        }
    }

    /// A shipped polar's name.
    fn polar_name(&mut self, path: &str, name: &str) {
        if shipped_polar(name).is_none() && shipped_polar_set(name).is_none() {
            let names = shipped_polar_names();
            self.err(
                format!("{path}.polar_name"),
                short_name(name),
                format!("not a shipped polar (`ullt polars` lists them): {}", names.join(", ")),
            );
        }
    }

    /// Polars by Reynolds number: 1 to [`MAX_POLARS_BY_REYNOLDS`], each Reynolds and Mach
    /// number in range, no two polars at the same pair, each table a polar table.
    fn polars_by_reynolds(&mut self, path: &str, set: &[ReynoldsPolar]) {
        let field = format!("{path}.polars_by_reynolds");
        if set.is_empty() || set.len() > MAX_POLARS_BY_REYNOLDS {
            self.err(
                &field,
                format!("{} polars", set.len()),
                format!("give 1 to {MAX_POLARS_BY_REYNOLDS} polars {{reynolds, mach, polar_alpha_deg_cl_cd}}"),
            );
            return;
        }
        for (i, p) in set.iter().enumerate() {
            let f = format!("{field}[{i}]");
            self.real(&format!("{f}.reynolds"), p.reynolds, POLAR_REYNOLDS);
            self.real(&format!("{f}.mach"), p.mach, POLAR_MACH);
            if let Some(k) = set[..i].iter().position(|q| q.reynolds == p.reynolds && q.mach == p.mach) {
                self.err(
                    format!("{f}.reynolds"),
                    fmt_f64(p.reynolds),
                    format!(
                        "polars {k} and {i} are both at Re = {}, M = {}; keep one",
                        fmt_f64(p.reynolds),
                        fmt_f64(p.mach)
                    ),
                );
            }
            self.polar_table(&format!("{f}.polar_alpha_deg_cl_cd"), &p.polar_alpha_deg_cl_cd);
        }
    }

    /// A polar table `[α_deg, c_l, c_d]` at `field`: 2 to [`MAX_TABLE_ROWS`] rows, α rising,
    /// values in range, and a zero-lift angle (c_l rising through 0 between two rows).
    fn polar_table(&mut self, field: &str, rows: &[[f64; 3]]) {
        let field = field.to_string();
        if rows.len() < 2 {
            self.err(&field, format!("{} rows", rows.len()), "a polar needs at least 2 rows [alpha_deg, c_l, c_d]");
            return;
        }
        if rows.len() > MAX_TABLE_ROWS {
            self.err(&field, format!("{} rows", rows.len()), format!("a polar holds at most {MAX_TABLE_ROWS} rows"));
            return;
        }
        if !rows.windows(2).any(|w| w[0][1] <= 0.0 && w[1][1] > 0.0) {
            self.err(
                &field,
                format!("{} rows", rows.len()),
                "c_l must rise through 0 between two rows (the polar's zero-lift angle anchors the linear theory)",
            );
        }
        for (i, row) in rows.iter().enumerate() {
            let f = format!("{field}[{i}]");
            if !POLAR_ALPHA_DEG.contains(row[0]) {
                self.err(format!("{f}[0]"), fmt_f64(row[0]), format!("alpha must be in {POLAR_ALPHA_DEG}"));
            } else {
                self.rises(&field, rows, i, "alpha", " deg");
            }
            if !POLAR_CL.contains(row[1]) {
                self.err(format!("{f}[1]"), fmt_f64(row[1]), format!("c_l must be in {POLAR_CL}"));
            }
            if !POLAR_CD.contains(row[2]) {
                self.err(format!("{f}[2]"), fmt_f64(row[2]), format!("c_d must be in {POLAR_CD}"));
            }
        }
    }

    fn operation(&mut self, o: &Operation, r: &RotorSpec, radius_ok: bool, compressibility: bool) {
        let rpm_ok = self.real("operation.rpm", o.rpm, RPM);
        let v_ok = self.real("operation.axial_speed_m_s", o.axial_speed_m_s, AXIAL_SPEED_M_S);
        self.real("operation.air_density_kg_m3", o.air_density_kg_m3, AIR_DENSITY_KG_M3);
        let a_ok = self.real("operation.speed_of_sound_m_s", o.speed_of_sound_m_s, SPEED_OF_SOUND_M_S);
        if let Some(mu) = o.dynamic_viscosity_pa_s {
            self.real("operation.dynamic_viscosity_pa_s", mu, DYNAMIC_VISCOSITY_PA_S);
        }
        let absolute_pitch = r.geometry_table.is_some();
        match (o.collective_deg, o.collective_075r_deg) {
            (Some(c), None) => _ = self.real("operation.collective_deg", c, COLLECTIVE_DEG),
            (None, None) if absolute_pitch => {}
            (Some(_), Some(_)) if absolute_pitch => self.err(
                "operation.collective_deg",
                "",
                "give at most one of collective_deg (an offset added to the geometry table's beta) or \
                 collective_075r_deg (the pitch at 0.75 R), not both",
            ),
            (None, Some(c)) => _ = self.real("operation.collective_075r_deg", c, COLLECTIVE_DEG),
            (Some(_), Some(_)) => self.err(
                "operation.collective_deg",
                "",
                "give collective_deg (at the zero-twist station) or collective_075r_deg (at 0.75 R), not both",
            ),
            (None, None) => self.err(
                "operation.collective_deg",
                "",
                "missing: give collective_deg (at the zero-twist station) or collective_075r_deg (at 0.75 R)",
            ),
        }
        if let Some(t) = &o.trim {
            if self.finite("operation.trim.value", t.value) && t.value == 0.0 {
                self.err(
                    "operation.trim.value",
                    "0",
                    format!(
                        "a trim's tolerance is relative to its target: give a nonzero {} (a rotor at no thrust: \
                         sweep the collective instead)",
                        t.target.key()
                    ),
                );
            }
            if let Some(tol) = t.tolerance {
                self.real("operation.trim.tolerance", tol, TRIM_TOLERANCE);
            }
            if let Some(n) = t.max_iterations {
                self.int("operation.trim.max_iterations", n, TRIM_ITERATIONS);
            }
        }
        if compressibility && rpm_ok && v_ok && a_ok && radius_ok {
            let omega_r = o.rpm * std::f64::consts::PI / 30.0 * r.radius_m;
            let mach = libm::sqrt(omega_r * omega_r + o.axial_speed_m_s * o.axial_speed_m_s) / o.speed_of_sound_m_s;
            if mach >= MAX_TIP_MACH {
                self.err(
                    "operation.rpm",
                    fmt_f64(o.rpm),
                    format!("tip Mach number √((ΩR)² + V∞²)/a = {mach:.3} must be below {MAX_TIP_MACH} with compressibility on"),
                );
            }
        }
    }

    fn motion(&mut self, m: &Motion, r: &RotorSpec, radius_ok: bool) {
        self.harmonic_count("motion.pitch", m.pitch.len());
        for (i, h) in m.pitch.iter().enumerate() {
            self.real(&format!("motion.pitch[{i}].amplitude_deg"), h.amplitude_deg, PITCH_AMPLITUDE_DEG);
            self.real(&format!("motion.pitch[{i}].per_rev"), h.per_rev, PER_REV);
            self.finite(&format!("motion.pitch[{i}].phase_deg"), h.phase_deg);
        }
        self.harmonic_count("motion.flap", m.flap.len());
        for (i, h) in m.flap.iter().enumerate() {
            let f = format!("motion.flap[{i}].tip_amplitude_m");
            if radius_ok {
                let range = Interval::closed(0.0, FLAP_TIP_FRACTION_OF_RADIUS * r.radius_m, "m");
                self.real_noted(&f, h.tip_amplitude_m, range, " (0.2 R)");
            } else {
                self.finite(&f, h.tip_amplitude_m);
            }
            self.real(&format!("motion.flap[{i}].per_rev"), h.per_rev, PER_REV);
            self.finite(&format!("motion.flap[{i}].phase_deg"), h.phase_deg);
        }
    }
}

/// Accepts exactly the mean-line names the section model reads
/// ([`MeanLine::from_name`]: `"naca23012"`, `"naca230"`, 4-digit `"nacaMPXX"`, `"flat"`),
/// so that validation and the solver cannot drift apart.
fn check_mean_line(name: &str) -> Result<(), String> {
    MeanLine::from_name(name).map(|_| ()).map_err(|why| format!("not a mean line the section model knows: {why}"))
}

/// A user's name as shown in an error: quoted, then cut by the one rule ([`shown_input`]).
fn short_name(name: &str) -> String {
    shown_input(&format!("{name:?}"))
}
