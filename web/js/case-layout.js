// The case form's layout: the groups of fields of a rotor and a wing case (the case
// schema, src/case/schema.rs), each field with its label, unit and hint. What the engine
// knows comes from its catalog (catalog.js): the models offered, the placeholder of an
// optional field (the engine's default), the range in a field's tooltip. No DOM.
//
// An item is { kind, path, label, unit, ...}: the field kinds of form-fields.js, or
// "choice" (exclusive groups of fields, radio buttons), "harmonics" (a list of rows) and
// "slot" (a part of the page the form puts at that place: the airfoil polar control).
// A field's unit is the SI one written here; the form shows it in the unit system chosen
// (units.js, from the engine's SI unit of the field), a speed or the rotor speed with a menu
// of the units it may be typed in (kn, rad/s).
// An item's `overrides` lists what, when the case gives it, overrides the field (airfoil()).

import { choicesOf, defaultOf, defaultText, fieldUnits, limitOf, limitText, modelsFor, wakeShapes } from "./catalog.js";

/** Knot in m/s (1 kn = 1852 m / 3600 s, exact by definition). */
export const KNOT_M_S = 1852 / 3600;

/** The members of `rotor.airfoil` that give a polar (either one). */
export const POLAR_PATHS = ["rotor.airfoil.polar_name", "rotor.airfoil.polar_alpha_deg_cl_cd", "rotor.airfoil.polars_by_reynolds"];


/** The layout of a `kind` case ("rotor" or "wing"), from the engine's catalog. */
export function layoutFor(kind) {
  const L = new Layout(kind);
  return kind === "wing" ? L.wing() : L.rotor();
}

class Layout {
  constructor(kind) {
    this.kind = kind;
  }

  /** An item with the engine's range in its tooltip. */
  item(kind, path, label, unit, extra = {}) {
    const range = limitText(limitOf(this.kind, path));
    return { kind, path, label, unit, range: range ? `accepted: ${range}` : undefined, ...extra };
  }
  num(path, label, unit, extra) { return this.item("number", path, label, unit, extra); }
  int(path, label, unit, extra) { return this.item("int", path, label, unit, extra); }

  /** An optional field: blank is the engine's default, shown as the placeholder. */
  opt(kind, path, label, unit, extra = {}) {
    return this.item(kind, path, label, unit, { optional: true, placeholder: defaultText(defaultOf(this.kind, path), fieldUnits(path)?.[0]), ...extra });
  }

  /** An optional select: its blank option names the engine's default. */
  select(path, label, options, extra = {}) {
    const d = defaultOf(this.kind, path);
    const all = d ? [["", `default (${d.value})`], ...options] : options;
    return { kind: "select", path, label, options: all, optional: !!d, ...extra };
  }

  /** The motion block: harmonic lists of amplitude, frequency and phase. */
  motion(lists, frequency) {
    const items = lists.map(([name, label, amplitude]) => {
      const path = `motion.${name}`;
      const phase = defaultText(defaultOf(this.kind, `${path}[].phase_deg`));
      const range = (key) => {
        const t = limitText(limitOf(this.kind, `${path}[].${key}`));
        return t ? `accepted: ${t}` : undefined;
      };
      return {
        kind: "harmonics", path, label,
        columns: [
          { key: amplitude[0], label: amplitude[1], range: range(amplitude[0]) },
          { key: frequency[0], label: frequency[1], range: range(frequency[0]) },
          { key: "phase_deg", label: "phase (deg)", optional: phase !== undefined, placeholder: phase, range: range("phase_deg") },
        ],
      };
    });
    return { legend: "Motion", items };
  }

  models() {
    const ms = modelsFor(this.kind);
    return { kind: "models", path: "solver.models", label: "Models", models: ms.map((m) => m.key), hint: ms.map((m) => `${m.label}: ${m.description}`).join(". ") };
  }

  solver() {
    const isRotor = this.kind === "rotor";
    const panels = limitOf(this.kind, "solver.chordwise_panels");
    const items = [
      this.models(),
      { kind: "select", path: "solver.wake", label: "Wake", options: choicesOf("solver.wake"), hint: `prescribed: ${isRotor ? `the prescribed shape below (by default ${defaultOf("rotor", "solver.prescribed_wake").value})` : "the freestream"}; free: every node of the free rows moves with the local flow (a tree code); see the estimate` },
      this.int("solver.sections", "Sections", isRotor ? "per blade" : "span"),
      this.int("solver.chord_probes", "Chord probes", "per section"),
      this.select("solver.probe_spacing", "Probe spacing", choicesOf("solver.probe_spacing")),
      this.opt("int", "solver.chordwise_panels", "Chordwise panels", "per section", { hint: `the lifting surface's vortex rings along the chord (${panels.min}–${panels.max}); a cambered airfoil (mean line) wants ${defaultOf(this.kind, "solver.chordwise_panels").value} or more` }),
    ];
    if (isRotor) {
      items.push(
        this.num("solver.azimuth_step_deg", "Azimuth step", "deg"),
        this.num("solver.revolutions", "Revolutions", "rev"),
        this.num("solver.wake_revolutions", "Wake kept", "rev"),
        this.select("solver.prescribed_wake", "Prescribed shape", wakeShapes().map((s) => [s.name, s.label]), { hint: `prescribed wake only. ${wakeShapes().map((s) => `${s.name}: ${s.description}`).join(". ")}` }),
        this.opt("number", "solver.convergence_tolerance", "Converge to", "ΔT/T per rev", { placeholder: "off", hint: "stop once two revolutions each change the mean thrust by less than this; Revolutions is then the cap" }),
        this.select("solver.free_wake_method", "Free wake method", choicesOf("solver.free_wake_method"), { hint: "free wake only. time-marching: every node marched with the local flow from rest (transients, harmonic motions); relaxation: the wake in the blade's frame solved as a fixed point (hover or axial flight, steady or under pitch and flap harmonics at whole per-rev, the periodic wake kept at four phases of the motion; converges in seconds where marching takes hours; the lifting surface takes the steady one only)" }),
        this.select("solver.free_wake_roll_up", "Free wake roll-up", [["true", "rolled up"], ["false", "full lattice"]], { json: true, hint: "time-marched free wake only: each row past the near wake (20°) rolled into a tip vortex and four inboard band vortices, its free vortices' nodes every 10° past the first blade passage; 15–50 times quicker (the seed's 5-revolution case in under a minute natively); the full lattice is the reference (the relaxation always rolls up)" }),
        this.opt("number", "solver.free_wake_revolutions", "Free wake length", "rev", { hint: "free wake: rows older than this are frozen (they descend with the mean axial velocity of the oldest free row)" }),
      );
    } else {
      items.push(
        this.num("solver.time_step_s", "Time step", "s"),
        this.int("solver.steps", "Steps", ""),
        this.opt("int", "solver.wake_rows", "Wake rows kept", "", { placeholder: "all" }),
        this.opt("int", "solver.free_wake_rows", "Free wake rows", "", { placeholder: "all", hint: "free wake: older rows are frozen" }),
      );
    }
    items.push(
      this.opt("int", "solver.free_wake_update_steps", "Wake update", "steps", { hint: "free wake: steps between two evaluations of the wake's induced velocity (its own wake time step, as OLAF's DTfvw); the nodes move at the Adams-Bashforth rate in between" }),
      this.opt("number", "solver.tree_theta", "Tree θ", "", { hint: "free wake: the tree code's opening angle; smaller is more accurate and slower, 0 sums every filament directly" }),
      this.num("solver.tolerance", "Tolerance", "ΔΓ/Γ"),
      this.opt("int", "solver.max_iterations", "Max iterations", "per step"),
      { kind: "bool", path: "solver.compressibility", label: "Prandtl-Glauert" },
      this.select("solver.core_model", "Vortex core", choicesOf("solver.core_model")),
      this.opt("number", "solver.core_radius_chords", "Core radius", "chords"),
      this.opt("number", "solver.core_growth_delta", "Core growth δ", "", { hint: "r_c² = r₀² + 4αδνt (Lamb-Oseen/Squire); 0 keeps every core at r₀" }),
      this.opt("number", "solver.kinematic_viscosity_m2_s", "Kinematic viscosity", "m²/s"),
    );
    return { legend: "Solver", items };
  }

  /**
   * The section's lift and drag, all in one group: the polar menu and file (the "polar"
   * slot, polar-input.js), the linear lift, the drag polynomial and the drag table. A field
   * that something else given overrides is disabled with the note of its first `overrides`
   * entry whose `paths` the case gives (`keep`: the field stays editable, the note its hint).
   */
  airfoil() {
    const polar = { paths: POLAR_PATHS, note: "set by the polar: its c_d gives the drag" };
    return {
      legend: "Airfoil",
      items: [
        { kind: "slot", name: "polar" },
        this.num("rotor.airfoil.lift_slope_per_rad", "Lift slope", "1/rad", {
          hint: "2π = thin-airfoil theory",
          overrides: [{ paths: POLAR_PATHS, keep: true, note: "with the polar: the unsteady theory's slope, which the polar's secant ratio scales (the static lift is the polar's)" }],
        }),
        this.opt("number", "rotor.airfoil.zero_lift_angle_deg", "Zero-lift angle", "deg", {
          overrides: [
            { paths: POLAR_PATHS, note: "set by the polar: its own zero-lift angle (where its c_l rises through 0)" },
            { paths: ["rotor.airfoil.mean_line"], note: "set by the mean line (its zero-lift angle)" },
          ],
        }),
        {
          kind: "text", path: "rotor.airfoil.mean_line", label: "Mean line", optional: true, placeholder: "none (e.g. naca230)",
          overrides: [{ paths: POLAR_PATHS, note: "none with a polar: the polar sets the zero-lift angle" }],
        },
        ...[["cd0", "cd0", ""], ["cd1_per_rad", "cd1", "1/rad"], ["cd2_per_rad2", "cd2", "1/rad²"]].map(([key, label, unit]) =>
          this.opt("number", `rotor.airfoil.${key}`, label, unit, {
            overrides: [polar, { paths: ["rotor.airfoil.drag_table_cl_cd"], note: "not used: the drag table below gives c_d at the section's c_l" }],
          })),
        {
          kind: "table", path: "rotor.airfoil.drag_table_cl_cd", label: "Drag table", unit: "c_l, c_d", optional: true, shape: "c_l, c_d", wide: true, rows: 5,
          placeholder: "none: the polynomial above (one pair per line: c_l, c_d)",
          hint: "c_d at the section's quasi-steady c_l, c_l increasing; replaces the polynomial",
          overrides: [polar],
        },
      ],
    };
  }

  rotor() {
    const table = (path, label, unit, extra = {}) => ({ kind: "table", path, label, unit, ...extra });
    return [
      {
        legend: "Rotor",
        items: [
          { kind: "text", path: "name", label: "Name" },
          this.int("rotor.blades", "Blades", ""),
          this.num("rotor.radius_m", "Radius R", "m"),
          this.num("rotor.root_cutout_m", "Root cutout", "m", { optional: true, placeholder: "r/R table: its first row", hint: "required unless the blade is an r/R table, which starts at its first row" }),
          {
            kind: "choice", name: "chord", label: "Chord",
            options: [
              { id: "constant", label: "constant", items: [this.num("rotor.chord_m", "Chord", "m")] },
              { id: "table", label: "table", items: [table("rotor.chord_table_m", "Chord table", "r (m), c (m)")] },
              {
                id: "uiuc", label: "r/R table (UIUC)", couple: "uiuc",
                items: [table("rotor.geometry_table", "Blade table", "r/R, c/R, β (deg)", { columns: 3, placeholder: "one row per line: r/R, c/R, β", hint: "the UIUC propeller database's form: β the absolute pitch; the last row is held out to the tip" })],
              },
            ],
          },
          {
            kind: "choice", name: "twist", label: "Twist",
            options: [
              {
                id: "linear", label: "linear", items: [
                  this.num("rotor.twist_deg_per_m", "Twist rate", "deg/m", { hint: "negative: nose-down outboard" }),
                  this.opt("number", "rotor.twist_zero_station_m", "Zero-twist station", "m"),
                ],
              },
              { id: "table", label: "table", items: [table("rotor.twist_table_deg", "Twist table", "r (m), θ (deg)")] },
              { id: "uiuc", label: "β in the r/R table", couple: "uiuc", marker: "rotor.geometry_table", items: [] },
            ],
          },
          this.num("rotor.pitch_axis_chord_fraction", "Pitch axis", "x/c"),
        ],
      },
      this.airfoil(),
      {
        legend: "Operation",
        items: [
          this.num("operation.rpm", "Rotor speed", "rpm", { derived: "rpm" }),
          this.num("operation.axial_speed_m_s", "Axial speed V∞", "m/s", { derived: "speed" }),
          {
            kind: "choice", name: "collective", label: "Collective", absent: "none",
            options: [
              { id: "zero-twist", label: "at the zero-twist station", items: [this.num("operation.collective_deg", "Collective θ", "deg", { hint: "at the zero-twist station; with an r/R table, an offset added to every β" })] },
              { id: "r075", label: "at 0.75 R", items: [this.num("operation.collective_075r_deg", "Collective θ₀.₇₅", "deg", { hint: "the blade pitch at r = 0.75 R (collective + twist there)" })] },
              { id: "none", label: "none (r/R table: β as tabulated)", items: [] },
            ],
          },
          this.num("operation.air_density_kg_m3", "Air density", "kg/m³"),
          this.num("operation.speed_of_sound_m_s", "Speed of sound", "m/s"),
          {
            kind: "choice", name: "trim", label: "Trim", absent: "none",
            options: [
              { id: "none", label: "none (run at the collective and rpm given)", items: [] },
              {
                id: "target", label: "to a target", items: [
                  { kind: "select", path: "operation.trim.target", label: "Hold", options: choicesOf("operation.trim.target") },
                  this.num("operation.trim.value", "Target value", null, { hint: "in the held quantity's unit: N, W, N m (C_T: none)" }),
                  { kind: "select", path: "operation.trim.by", label: "By", options: choicesOf("operation.trim.by"), hint: "the case's collective or rpm is where the search starts" },
                ],
              },
            ],
          },
        ],
      },
      this.motion([["pitch", "Pitch harmonics θ₁ sin(nΩt + φ)", ["amplitude_deg", "amplitude (deg)"]], ["flap", "Flap harmonics h_tip sin(nΩt + φ)", ["tip_amplitude_m", "tip amplitude (m)"]]], ["per_rev", "frequency (/rev)"]),
      this.solver(),
    ];
  }

  wing() {
    return [
      {
        legend: "Wing",
        items: [
          { kind: "text", path: "name", label: "Name" },
          this.num("wing.span_m", "Span", "m"),
          this.num("wing.root_chord_m", "Root chord", "m"),
          { kind: "select", path: "wing.planform", label: "Planform", options: choicesOf("wing.planform") },
          { kind: "table", path: "wing.chord_table_m", label: "Chord table", unit: "y (m), c (m)", optional: true, placeholder: "none: planform" },
          this.opt("number", "wing.pitch_axis_chord_fraction", "Pitch axis", "x/c"),
        ],
      },
      {
        legend: "Operation",
        items: [
          this.num("operation.freestream_m_s", "Freestream", "m/s", { derived: "speed" }),
          this.num("operation.alpha_deg", "Angle of attack", "deg"),
          this.opt("number", "operation.air_density_kg_m3", "Air density", "kg/m³"),
        ],
      },
      this.motion([["heave", "Heave h sin(2πft + φ)", ["amplitude_m", "amplitude (m)"]], ["pitch", "Pitch α₁ sin(2πft + φ)", ["amplitude_deg", "amplitude (deg)"]]], ["frequency_hz", "frequency (Hz)"]),
      this.solver(),
    ];
  }
}
