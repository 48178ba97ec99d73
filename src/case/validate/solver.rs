//! Solver-settings checks: those every case shares, then the rotor's and the wing's (each
//! refuses the other's settings).

use super::checker::Checker;
use super::ranges::*;
use crate::case::schema::{CoreModel, Model, PrescribedShape, SolverSettings, WakeKind, WingCase};
use crate::wake::model::{rotor_wake_shape_names, DEFAULT_ROTOR_WAKE_SHAPE};

/// Relative slack on `360 / azimuth_step_deg` being a whole number (the rotor solver
/// takes a whole number of steps per revolution; a step that does not divide 360° would
/// be silently changed).
const STEPS_PER_REV_SLACK: f64 = 1e-9;

impl Checker {
    pub(super) fn solver_common(&mut self, s: &SolverSettings) {
        if s.models.is_empty() {
            self.err(
                "solver.models",
                "[]",
                "name at least one model: \"usll\", \"ll\", \"uvlm\", \"bemt\" (rotors only)",
            );
        }
        for (i, m) in s.models.iter().enumerate() {
            if s.models[..i].contains(m) {
                self.err(format!("solver.models[{i}]"), format!("\"{}\"", m.key()), "is listed twice");
            }
        }
        self.int("solver.sections", s.sections, SECTIONS);
        self.int("solver.chord_probes", s.chord_probes, CHORD_PROBES);
        if let Some(n) = s.chordwise_panels {
            self.int("solver.chordwise_panels", n, CHORDWISE_PANELS);
        }
        self.real("solver.tolerance", s.tolerance, TOLERANCE);
        self.int("solver.max_iterations", s.max_iterations, MAX_ITERATIONS);
        if let Some(k) = s.free_wake_update_steps {
            self.int("solver.free_wake_update_steps", k, FREE_WAKE_UPDATE_STEPS);
        }
        if let Some(t) = s.tree_theta {
            self.real("solver.tree_theta", t, TREE_THETA);
        }
        let range = if s.core_model == CoreModel::None { CORE_RADIUS_CHORDS_NO_CORE } else { CORE_RADIUS_CHORDS };
        self.real("solver.core_radius_chords", s.core_radius_chords, range);
        self.real("solver.core_growth_delta", s.core_growth_delta, CORE_GROWTH_DELTA);
        self.real("solver.kinematic_viscosity_m2_s", s.kinematic_viscosity_m2_s, KINEMATIC_VISCOSITY_M2_S);
    }

    pub(super) fn solver_rotor(&mut self, s: &SolverSettings) {
        self.required("solver.azimuth_step_deg", s.azimuth_step_deg, AZIMUTH_STEP_DEG, "rotors");
        if let Some(step) = s.azimuth_step_deg.filter(|x| AZIMUTH_STEP_DEG.contains(*x)) {
            let per_rev = 360.0 / step;
            if (per_rev - per_rev.round()).abs() > STEPS_PER_REV_SLACK * per_rev {
                self.err(
                    "solver.azimuth_step_deg",
                    fmt_f64(step),
                    format!(
                        "must divide a revolution into whole steps (360/{} = {per_rev:.3}); e.g. 1, 2, 2.5, 3, 5",
                        fmt_f64(step)
                    ),
                );
            }
        }
        self.required("solver.revolutions", s.revolutions, REVOLUTIONS, "rotors");
        self.required("solver.wake_revolutions", s.wake_revolutions, WAKE_REVOLUTIONS, "rotors");
        if let Some(t) = s.convergence_tolerance {
            self.real("solver.convergence_tolerance", t, CONVERGENCE_TOLERANCE);
        }
        if let Some(r) = s.free_wake_revolutions {
            self.real("solver.free_wake_revolutions", r, FREE_WAKE_REVOLUTIONS);
        }
        if let Some(v) = &s.prescribed_wake {
            if !rotor_wake_shape_names().any(|n| n == v.name()) {
                self.err("solver.prescribed_wake", shape_name(v), format!("unknown shape: use {}", known_shapes()));
            } else if v.name() != DEFAULT_ROTOR_WAKE_SHAPE && s.wake == WakeKind::Free {
                self.err(
                    "solver.prescribed_wake",
                    shape_name(v),
                    "shapes a prescribed wake: with solver.wake \"free\" leave it out (or set solver.wake \"prescribed\")",
                );
            }
        }
        if let Some(v) = s.free_wake_rows {
            self.err("solver.free_wake_rows", v.to_string(), "a wing setting; a rotor uses free_wake_revolutions");
        }
        let wing_only = "a wing setting; a rotor uses azimuth_step_deg, revolutions and wake_revolutions";
        if let Some(v) = s.time_step_s {
            self.err("solver.time_step_s", fmt_f64(v), wing_only);
        }
        if let Some(v) = s.steps {
            self.err("solver.steps", v.to_string(), wing_only);
        }
        if let Some(v) = s.wake_rows {
            self.err("solver.wake_rows", v.to_string(), wing_only);
        }
    }

    pub(super) fn solver_wing(&mut self, s: &SolverSettings) {
        if let Some((i, m)) = s.models.iter().enumerate().find(|(_, m)| !m.runs_on_wings()) {
            let wing_models: Vec<String> =
                Model::ALL.iter().filter(|m| m.runs_on_wings()).map(|m| format!("\"{}\"", m.key())).collect();
            let list = match wing_models.split_last() {
                Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
                _ => wing_models.join(""),
            };
            self.err(
                format!("solver.models[{i}]"),
                format!("\"{}\"", m.key()),
                format!("is for rotors only: a wing runs {list}"),
            );
        }
        self.required("solver.time_step_s", s.time_step_s, TIME_STEP_S, "wings");
        match s.steps {
            Some(n) => {
                self.int("solver.steps", n, STEPS);
            }
            None => self.err("solver.steps", "", format!("required for wings: {STEPS}")),
        }
        if let Some(v) = s.far_wake_coarsening {
            self.err(
                "solver.far_wake_coarsening",
                v.to_string(),
                "a rotor setting; a wing keeps its whole wake at full resolution",
            );
        }
        if let Some(n) = s.wake_rows {
            self.int("solver.wake_rows", n, STEPS);
        }
        if let Some(n) = s.free_wake_rows {
            self.int("solver.free_wake_rows", n, STEPS);
        }
        if let Some(v) = s.free_wake_revolutions {
            self.err("solver.free_wake_revolutions", fmt_f64(v), "a rotor setting; a wing uses free_wake_rows");
        }
        if s.free_wake_method.is_some() {
            self.err("solver.free_wake_method", "", "a rotor setting; a wing's free wake is marched in time");
        }
        if let Some(v) = s.free_wake_roll_up {
            self.err(
                "solver.free_wake_roll_up",
                v.to_string(),
                "a rotor setting; a wing's free wake keeps its lattice",
            );
        }
        if let Some(v) = &s.prescribed_wake {
            self.err(
                "solver.prescribed_wake",
                shape_name(v),
                "a rotor setting; a wing's prescribed wake is the flat sheet the freestream carries",
            );
        }
        let rotor_only = "a rotor setting; a wing uses time_step_s, steps and wake_rows";
        if let Some(v) = s.azimuth_step_deg {
            self.err("solver.azimuth_step_deg", fmt_f64(v), rotor_only);
        }
        if let Some(v) = s.revolutions {
            self.err("solver.revolutions", fmt_f64(v), rotor_only);
        }
        if let Some(v) = s.convergence_tolerance {
            self.err("solver.convergence_tolerance", fmt_f64(v), "a rotor setting; a wing runs its given steps");
        }
        if let Some(v) = s.wake_revolutions {
            self.err("solver.wake_revolutions", fmt_f64(v), rotor_only);
        }
        if s.compressibility {
            self.err("solver.compressibility", "true", "must be false for a wing: a wing case has no speed of sound");
        }
    }

    /// The combined limits of a rotor run (ranges.rs): at least [`MIN_STEPS`] and at most
    /// [`MAX_STEPS`] steps, at most [`MAX_LATTICE_NODES`] wake nodes. Only checked when
    /// the settings they combine are each in range.
    pub(super) fn rotor_work(&mut self, s: &SolverSettings) {
        let (Some(step), Some(revs), Some(wake)) = (s.azimuth_step_deg, s.revolutions, s.wake_revolutions) else {
            return;
        };
        let in_range = AZIMUTH_STEP_DEG.contains(step)
            && REVOLUTIONS.contains(revs)
            && WAKE_REVOLUTIONS.contains(wake)
            && (SECTIONS.lo..=SECTIONS.hi).contains(&s.sections);
        if !in_range {
            return;
        }
        let per_rev = steps_per_rev(step);
        let steps = (revs * per_rev).round();
        if steps < MIN_STEPS as f64 {
            self.err(
                "solver.revolutions",
                fmt_f64(revs),
                format!(
                    "must be at least one azimuth step: at least {} rev at {} deg a step",
                    fmt_g(0.5 / per_rev),
                    fmt_f64(step)
                ),
            );
        } else if steps > MAX_STEPS as f64 {
            self.err(
                "solver.revolutions",
                fmt_f64(revs),
                format!(
                    "revolutions × 360/azimuth_step_deg = {steps} steps must be at most {MAX_STEPS}: at {} deg a \
                     step, at most {} rev",
                    fmt_f64(step),
                    fmt_f64((MAX_STEPS as f64 / per_rev * 1000.0).floor() / 1000.0)
                ),
            );
        }
        let rows = (wake * per_rev).round().max(1.0);
        let most = (MAX_LATTICE_NODES as f64 / (f64::from(s.sections) + 1.0)).floor() / per_rev;
        let note =
            format!(" (at most {} rev at {} deg a step)", fmt_f64((most * 1000.0).floor() / 1000.0), fmt_f64(step));
        self.lattice(
            "solver.wake_revolutions",
            fmt_f64(wake),
            rows,
            s.sections,
            "wake_revolutions × 360/azimuth_step_deg",
            &note,
        );
    }

    /// The combined limits of a wing run: the wake row `V∞·Δt` within
    /// [`WAKE_ROW_CHORDS`] of the root chord, at most [`MAX_LATTICE_NODES`] wake nodes.
    pub(super) fn wing_work(&mut self, case: &WingCase) {
        let s = &case.solver;
        let (v, c) = (case.operation.freestream_m_s, case.wing.root_chord_m);
        if let Some(dt) = s.time_step_s {
            let ok = TIME_STEP_S.contains(dt) && FREESTREAM_M_S.contains(v) && c.is_finite() && c > 0.0;
            if ok && dt.is_finite() {
                let row = v * dt / c;
                if !WAKE_ROW_CHORDS.contains(row) {
                    let lo = WAKE_ROW_CHORDS.lo * c / v;
                    let hi = WAKE_ROW_CHORDS.hi * c / v;
                    self.err(
                        "solver.time_step_s",
                        fmt_f64(dt),
                        format!(
                            "the wake row V∞·Δt = {} root chords must be in {WAKE_ROW_CHORDS}: Δt in [{}, {}] s \
                             at {} m/s and a {} m root chord",
                            fmt_g(row),
                            fmt_g(lo),
                            fmt_g(hi),
                            fmt_f64(v),
                            fmt_f64(c)
                        ),
                    );
                }
            }
        }
        if let Some(steps) = s.steps.filter(|n| (STEPS.lo..=STEPS.hi).contains(n)) {
            let (field, rows) = match s.wake_rows {
                Some(r) if (STEPS.lo..=STEPS.hi).contains(&r) => ("solver.wake_rows", r),
                Some(_) => return,
                None => ("solver.steps", steps),
            };
            if (SECTIONS.lo..=SECTIONS.hi).contains(&s.sections) {
                self.lattice(field, rows.to_string(), f64::from(rows), s.sections, "wake rows", "");
            }
        }
    }

    /// At most [`MAX_LATTICE_NODES`] wake nodes; `note` ends the message.
    fn lattice(&mut self, field: &str, value: String, rows: f64, sections: u32, rows_are: &str, note: &str) {
        let nodes = rows * (f64::from(sections) + 1.0);
        if nodes > MAX_LATTICE_NODES as f64 {
            self.err(
                field,
                value,
                format!(
                    "the wake lattice ({rows_are} = {rows} rows × (sections + 1) = {nodes} nodes) must hold at most \
                     {MAX_LATTICE_NODES} nodes: at most {} rows with {sections} sections{note}",
                    (MAX_LATTICE_NODES as f64 / (f64::from(sections) + 1.0)).floor()
                ),
            );
        }
    }
}

/// Three significant digits (`0.00347`, `1.5e-7`), for derived numbers in messages.
fn fmt_g(x: f64) -> String {
    fmt_f64(format!("{x:.2e}").parse().unwrap_or(x))
}

/// A prescribed shape as the case file spells it, quoted (`"helix"`), cut to 40 characters.
fn shape_name(v: &PrescribedShape) -> String {
    format!("{:?}", v.name().chars().take(40).collect::<String>())
}

/// The shapes a rotor's prescribed wake may take, quoted: `"helix", "landgrebe" or "kocurek-tangler"`.
fn known_shapes() -> String {
    let names: Vec<String> = rotor_wake_shape_names().map(|n| format!("{n:?}")).collect();
    match names.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}
