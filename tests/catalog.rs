//! The engine's catalog (`case::catalog`, the page's `catalog_json`) says what the engine
//! does: each model runs exactly on the kinds of case validation accepts it on, and has a
//! wake exactly when its run leaves one; each default is what a run does with the field
//! left out (the same result, to the bit, as the default written in) and is accepted; each
//! limit is accepted at a closed bound and refused just past it (and at an open bound),
//! the error naming the field; each sweep input is a `Parameter` that sets its field.

use serde_json::{json, Value};
use ullt::case::catalog::{catalog, catalog_json, FieldDefault, Limit};
use ullt::case::presets::preset;
use ullt::case::sweep::Parameter;
use ullt::case::validate::parse_case;
use ullt::case::{Case, Model, DEFAULT_FREE_WAKE_UPDATE_DEG};
use ullt::driver::{run_case, setup, Simulation};

/// A small rotor case: bo105-hover with 4 sections at 10° steps, 2 revolutions and 2 of
/// wake, no compressibility, one pitch and one flap harmonic.
fn rotor_base() -> Value {
    let mut v = serde_json::to_value(preset("bo105-hover").unwrap()).unwrap();
    let s = &mut v["solver"];
    s["sections"] = json!(4);
    s["azimuth_step_deg"] = json!(10.0);
    s["revolutions"] = json!(2.0);
    s["wake_revolutions"] = json!(2.0);
    s["compressibility"] = json!(false);
    s.as_object_mut().unwrap().remove("convergence_tolerance");
    v["motion"] = json!({ "pitch": [{ "amplitude_deg": 1.0, "per_rev": 2.0 }], "flap": [{ "tip_amplitude_m": 0.01, "per_rev": 2.0 }] });
    v
}

/// A small wing case: wing-heave with 4 sections and 40 steps, one heave and one pitch harmonic.
fn wing_base() -> Value {
    let mut v = serde_json::to_value(preset("wing-heave").unwrap()).unwrap();
    v["solver"]["sections"] = json!(4);
    v["solver"]["steps"] = json!(40);
    let heave = v["motion"]["heave"][0].clone();
    v["motion"] = json!({ "heave": [heave], "pitch": [{ "amplitude_deg": 1.0, "frequency_hz": 1.0 }] });
    v
}

fn base(kind: &str) -> Value {
    if kind == "rotor" {
        rotor_base()
    } else {
        wing_base()
    }
}

/// `motion.pitch[].per_rev` → the keys of its first entry.
fn keys(path: &str) -> Vec<String> {
    path.split('.')
        .flat_map(|k| k.strip_suffix("[]").map_or(vec![k.to_string()], |k| vec![k.into(), "0".into()]))
        .collect()
}

/// The error path of a field: `motion.pitch[].per_rev` → `motion.pitch[0].per_rev`.
fn error_path(path: &str) -> String {
    path.replace("[]", "[0]")
}

fn get<'a>(v: &'a Value, path: &str) -> &'a Value {
    keys(path).iter().fold(v, |o, k| if let Ok(i) = k.parse::<usize>() { &o[i] } else { &o[k.as_str()] })
}

fn slot<'a>(v: &'a mut Value, path: &str) -> &'a mut Value {
    keys(path).iter().fold(v, |o, k| if let Ok(i) = k.parse::<usize>() { &mut o[i] } else { &mut o[k.as_str()] })
}

fn remove(v: &mut Value, path: &str) {
    let mut k = keys(path);
    let last = k.pop().unwrap();
    let parent = k.iter().fold(v, |o, k| if let Ok(i) = k.parse::<usize>() { &mut o[i] } else { &mut o[k.as_str()] });
    parent.as_object_mut().unwrap().remove(&last);
}

/// The errors `parse_case` gives on `field` (none when the case parses).
fn errors_at(case: &Value, field: &str) -> Vec<String> {
    match parse_case(&case.to_string()) {
        Ok(_) => Vec::new(),
        Err(e) => e.into_iter().filter(|e| e.field == field).map(|e| e.to_string()).collect(),
    }
}

fn scale_of(v: &Value, scale: Option<&str>) -> f64 {
    scale.map_or(1.0, |s| get(v, s).as_f64().unwrap())
}

fn run_models_json(case: &Value) -> String {
    let case: Case = parse_case(&case.to_string()).unwrap_or_else(|e| panic!("{e:?}"));
    let (result, error) = run_case(&case).unwrap();
    assert!(error.is_none(), "{error:?}");
    serde_json::to_string(&result.models).unwrap()
}

#[test]
fn the_catalog_lists_every_model_in_engine_order() {
    let c = catalog();
    let keys: Vec<&str> = c.models.iter().map(|m| m.key).collect();
    assert_eq!(keys, Model::ALL.map(Model::key));
    for m in &c.models {
        assert_eq!(Model::from_key(m.key).map(Model::key), Some(m.key));
        assert!(!m.label.is_empty() && !m.description.is_empty());
    }
    let parsed: Value = serde_json::from_str(&catalog_json()).unwrap();
    assert_eq!(parsed["models"].as_array().unwrap().len(), Model::ALL.len());
    assert!(parsed["rotor"]["limits"]["operation.rpm"]["max"].is_number());
}

#[test]
fn a_model_runs_on_the_kinds_validation_accepts_it_on() {
    for m in catalog().models {
        for kind in ["rotor", "wing"] {
            let mut v = base(kind);
            v["solver"]["models"] = json!([m.key]);
            let refused = !errors_at(&v, "solver.models[0]").is_empty();
            assert_eq!(refused, !m.runs_on.contains(&kind), "{} on a {kind}", m.key);
        }
    }
}

#[test]
fn a_model_has_a_wake_exactly_when_its_run_leaves_one() {
    for m in catalog().models {
        let kind = m.runs_on[0];
        let case = parse_case(&base(kind).to_string()).unwrap();
        let mut sim = Simulation::new(&case, Model::from_key(m.key).unwrap()).unwrap();
        sim.run().unwrap();
        assert_eq!(!sim.wake_segments().0.is_empty(), m.wake, "{}", m.key);
    }
}

/// The default as a case value: scaled, and a rotor's update interval in steps.
fn default_value(v: &Value, field: &str, d: &FieldDefault) -> Value {
    match (&d.value, d.unit) {
        (Value::Number(x), Some("deg")) => {
            let steps_per_rev = (360.0 / v["solver"]["azimuth_step_deg"].as_f64().unwrap()).round() as usize;
            assert_eq!(field, "solver.free_wake_update_steps");
            json!(((x.as_f64().unwrap() * steps_per_rev as f64 / 360.0).round() as usize).max(1))
        }
        (Value::Number(x), None) if d.scale.is_some() => json!(x.as_f64().unwrap() * scale_of(v, d.scale)),
        (value, _) => value.clone(),
    }
}

#[test]
fn a_default_is_what_a_run_does_with_the_field_left_out() {
    let c = catalog();
    for (kind, entry) in [("rotor", &c.rotor), ("wing", &c.wing)] {
        for (field, d) in &entry.defaults {
            let mut v = base(kind);
            // Every model the kind runs, on the wake the field matters to.
            v["solver"]["models"] =
                json!(c.models.iter().filter(|m| m.runs_on.contains(&kind)).map(|m| m.key).collect::<Vec<_>>());
            if field.contains("free_wake") || field.contains("tree_theta") {
                v["solver"]["wake"] = json!("free");
            }
            remove(&mut v, field);
            let left_out = run_models_json(&v);
            *slot(&mut v, field) = default_value(&v, field, d);
            assert!(errors_at(&v, &error_path(field)).is_empty(), "{kind} {field}: the default refused");
            assert_eq!(run_models_json(&v), left_out, "{kind} {field}: the default written in runs otherwise");
        }
    }
}

#[test]
fn a_rotor_free_wake_updates_every_default_azimuth_rounded_to_whole_steps() {
    let v = rotor_base();
    let Case::Rotor(r) = parse_case(&v.to_string()).unwrap() else { unreachable!() };
    let d = &catalog().rotor.defaults["solver.free_wake_update_steps"];
    assert_eq!(d.value, json!(DEFAULT_FREE_WAKE_UPDATE_DEG));
    for spr in [36, 144, 360, 1440] {
        let want = ((DEFAULT_FREE_WAKE_UPDATE_DEG * spr as f64 / 360.0).round() as usize).max(1);
        assert_eq!(setup::free_wake_update_steps(&r.solver, Some(spr)), want);
    }
    let wing = &catalog().wing.defaults["solver.free_wake_update_steps"];
    assert_eq!(setup::free_wake_update_steps(&r.solver, None) as u64, wing.value.as_u64().unwrap());
}

/// A value just past `b` outward (`dir` −1 below, +1 above), for a real or a whole bound.
fn past(b: f64, dir: f64, integer: bool) -> f64 {
    if integer {
        b + dir
    } else {
        b + dir * 1e-9 * b.abs().max(1e-3)
    }
}

/// The fields a field excludes (the rules of `validate` that are not ranges): one
/// collective or the other, a zero-lift angle or a mean line, a drag polynomial or a table.
fn excluded_by(field: &str) -> &'static [&'static str] {
    match field {
        "operation.collective_075r_deg" => &["operation.collective_deg"],
        "rotor.airfoil.zero_lift_angle_deg" => &["rotor.airfoil.mean_line"],
        f if f.starts_with("rotor.airfoil.cd") => &["rotor.airfoil.drag_table_cl_cd"],
        _ => &[],
    }
}

#[test]
fn a_limit_is_accepted_at_a_closed_bound_and_refused_past_it() {
    let c = catalog();
    let mut wrong = Vec::new();
    for (kind, entry) in [("rotor", &c.rotor), ("wing", &c.wing)] {
        for (field, l) in &entry.limits {
            let Limit { min, max, min_open, max_open, integer, .. } = *l;
            let at = error_path(field);
            let mut v = base(kind);
            for other in excluded_by(field) {
                remove(&mut v, other);
            }
            let s = scale_of(&v, l.scale);
            for (bound, open, dir) in [(min, min_open, -1.0), (max, max_open, 1.0)] {
                if bound == f64::MAX {
                    continue; // no number is past it
                }
                let b = bound * s;
                let put = |v: &mut Value, x: f64| *slot(v, field) = if integer { json!(x as i64) } else { json!(x) };
                put(&mut v, b);
                let errors = errors_at(&v, &at);
                if errors.is_empty() == open {
                    wrong.push(format!("{kind} {field} = {b} (open: {open}): {errors:?}"));
                }
                put(&mut v, past(b, dir, integer));
                if errors_at(&v, &at).is_empty() {
                    wrong.push(format!("{kind} {field} just past {b} accepted"));
                }
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

#[test]
fn a_sweep_input_is_a_parameter_that_sets_its_field() {
    let v = rotor_base();
    let case = parse_case(&v.to_string()).unwrap();
    for input in catalog().sweep {
        let p = Parameter::parse(&input.name).unwrap();
        assert_eq!(p.name(), input.name);
        let value = 3.0;
        let point = serde_json::to_value(p.apply(&case, value).unwrap()).unwrap();
        let got = get(&point, input.field).as_f64().unwrap();
        let want = if p == Parameter::AdvanceRatio {
            value * (v["operation"]["rpm"].as_f64().unwrap() / 60.0) * 2.0 * v["rotor"]["radius_m"].as_f64().unwrap()
        } else {
            value
        };
        assert_eq!(got, want, "{}", input.name);
        assert!(catalog().rotor.limits.contains_key(input.field), "{}: no limit for {}", input.name, input.field);
        // Its unit: the field's, but for the advance ratio (a number without one), and the one its label names.
        let field_unit = &catalog().rotor.limits[input.field].unit;
        if p == Parameter::AdvanceRatio {
            assert_eq!(input.unit, "", "J");
        } else {
            assert_eq!(input.unit, *field_unit, "{}", input.name);
            assert!(input.label.ends_with(&format!("({})", input.unit)), "{}: {}", input.name, input.label);
        }
    }
}

/// The catalog's cost thresholds are the ones the engine and the command line apply.
#[test]
fn the_cost_thresholds_are_the_engines() {
    let c = catalog().costs;
    assert_eq!(c.command_line_asks_above_s, ullt::cli::run::RUN_LIMIT_S);
    assert_eq!(c.max_run_s, ullt::case::validate::MAX_RUN_SECONDS);
    assert_eq!(c.max_memory_bytes, ullt::case::validate::MAX_MEMORY_BYTES);
    assert!(c.link_autorun_max_s <= c.page_asks_above_s && c.page_asks_above_s < c.command_line_asks_above_s);
    assert!(c.page_slowdown >= 1.0);
}

/// The catalog lists the wake shapes the case accepts, in the engine's order, and every one
/// of them parses as a rotor's `solver.prescribed_wake`.
#[test]
fn the_catalog_lists_the_wake_shapes_the_case_accepts() {
    let c = catalog();
    let names: Vec<&str> = c.wake_shapes.iter().map(|s| s.name).collect();
    assert_eq!(names, ullt::wake::model::rotor_wake_shape_names().collect::<Vec<_>>());
    for name in names {
        let mut case = serde_json::to_value(preset("bo105-hover").unwrap()).unwrap();
        case["solver"]["prescribed_wake"] = json!(name);
        assert!(parse_case(&case.to_string()).is_ok(), "{name}");
    }
}

/// Each field of named values offers every value the schema has (an exhaustive match here,
/// so a new value fails to compile until it is listed), and each offered value parses there.
#[test]
fn the_catalog_offers_every_named_value_and_each_parses() {
    use ullt::case::{CoreModel, FreeWakeMethod, Planform, ProbeSpacingSpec, WakeKind};
    let c = catalog();
    let offered = |path: &str| -> Vec<Value> { c.choices[path].iter().map(|(v, _)| v.clone()).collect() };
    let has = |path: &str, v: Value| assert!(offered(path).contains(&v), "{path} offers {v}");
    for k in [WakeKind::Prescribed, WakeKind::Free] {
        match k {
            WakeKind::Prescribed | WakeKind::Free => has("solver.wake", serde_json::to_value(k).unwrap()),
        }
    }
    for m in [FreeWakeMethod::TimeMarching, FreeWakeMethod::Relaxation] {
        match m {
            FreeWakeMethod::TimeMarching | FreeWakeMethod::Relaxation => {
                has("solver.free_wake_method", serde_json::to_value(m).unwrap())
            }
        }
    }
    for m in [CoreModel::None, CoreModel::Rankine, CoreModel::Vatistas, CoreModel::LambOseen] {
        match m {
            CoreModel::None | CoreModel::Rankine | CoreModel::Vatistas | CoreModel::LambOseen => {
                has("solver.core_model", serde_json::to_value(m).unwrap())
            }
        }
    }
    for p in [ProbeSpacingSpec::GaussJacobi, ProbeSpacingSpec::Uniform] {
        match p {
            ProbeSpacingSpec::GaussJacobi | ProbeSpacingSpec::Uniform => {
                has("solver.probe_spacing", serde_json::to_value(p).unwrap())
            }
        }
    }
    for p in [Planform::Rectangular, Planform::Elliptic] {
        match p {
            Planform::Rectangular | Planform::Elliptic => has("wing.planform", serde_json::to_value(p).unwrap()),
        }
    }
    for (path, values) in &c.choices {
        let name = if path.starts_with("wing.") { "wing-elliptic" } else { "bo105-hover" };
        for (v, label) in values {
            let mut case = serde_json::to_value(preset(name).unwrap()).unwrap();
            *slot(&mut case, path) = v.clone();
            if *path == "solver.core_model" && v == "none" {
                case["solver"]["core_radius_chords"] = json!(0.0);
            }
            if *path == "solver.free_wake_method" {
                case["solver"]["wake"] = json!("free");
            }
            let errs: Vec<String> = match parse_case(&case.to_string()) {
                Ok(_) => Vec::new(),
                Err(e) => e.into_iter().filter(|e| e.field == *path).map(|e| e.to_string()).collect(),
            };
            assert!(errs.is_empty(), "{path} = {v} ({label}): {errs:?}");
        }
    }
}

#[test]
fn every_presets_drag_table_is_in_the_catalog_with_its_source() {
    let tables = catalog().drag_tables;
    let mut seen = 0;
    for p in ullt::case::presets::presets() {
        let v = serde_json::to_value(&p.case).unwrap();
        let Some(rows) = v["rotor"]["airfoil"].get("drag_table_cl_cd") else { continue };
        let rows: Vec<[f64; 2]> = serde_json::from_value(rows.clone()).unwrap();
        let entry = tables.iter().find(|t| t.rows == rows);
        assert!(entry.is_some_and(|t| !t.description.is_empty()), "{}: its drag table has no catalog entry", p.name);
        seen += 1;
    }
    assert!(seen >= 2, "the BO-105 and the APC carry drag tables");
}

/// The SI unit a key's suffix names (`thrust_n` N, `lift_n_per_m` N/m), longest first.
fn suffix_unit(key: &str) -> Option<&'static str> {
    const SUFFIXES: [(&str, &str); 14] = [
        ("_nm_per_m", "N·m/m"),
        ("_n_per_m", "N/m"),
        ("_deg_per_m", "deg/m"),
        ("_m2_s", "m²/s"),
        ("_kg_m3", "kg/m^3"),
        ("_m_s", "m/s"),
        ("_nm", "N·m"),
        ("_hz", "Hz"),
        ("_deg", "deg"),
        ("_m", "m"),
        ("_n", "N"),
        ("_w", "W"),
        ("_s", "s"),
        ("rpm", "rpm"),
    ];
    SUFFIXES.iter().find(|(s, _)| key.ends_with(s)).map(|(_, u)| *u)
}

/// Every number-valued field of a case (a harmonic list's entries as `[]`), with its value.
fn number_fields(v: &Value, prefix: &str, out: &mut Vec<(String, Value)>) {
    let Value::Object(m) = v else { return };
    for (k, x) in m {
        let path = if prefix.is_empty() { k.clone() } else { format!("{prefix}.{k}") };
        match x {
            Value::Number(_) => out.push((path, x.clone())),
            Value::Array(a) if a.iter().all(Value::is_object) => {
                for e in a {
                    number_fields(e, &format!("{path}[]"), out);
                }
            }
            Value::Array(_) => out.push((path, x.clone())),
            Value::Object(_) => number_fields(x, &path, out),
            _ => {}
        }
    }
}

#[test]
fn every_dimensional_field_and_result_has_its_si_unit_in_the_catalog() {
    let c = catalog();
    let mut fields = Vec::new();
    for p in ullt::case::presets::presets() {
        number_fields(&serde_json::to_value(&p.case).unwrap(), "", &mut fields);
    }
    number_fields(&rotor_base(), "", &mut fields);
    number_fields(&wing_base(), "", &mut fields);
    let mut checked = 0;
    for (path, _) in &fields {
        let key = path.rsplit('.').next().unwrap();
        let Some(u) = suffix_unit(key) else { continue };
        let entry = c.units.fields.get(path.as_str());
        if u == "deg" && entry.is_none() {
            continue; // an angle: the same in every unit system
        }
        let entry = entry.unwrap_or_else(|| panic!("{path} ({u}) has no unit in the catalog"));
        assert_eq!(*entry.last().unwrap(), u, "{path}: the catalog's unit against its name's");
        checked += 1;
    }
    assert!(checked >= 15, "{checked} dimensional fields");
    for (path, units) in &c.units.fields {
        for kind in [&c.rotor, &c.wing] {
            if let Some(l) = kind.limits.get(*path) {
                assert_eq!(l.unit, units[0], "{path}: the unit of its limit");
            }
        }
        if let Some(u) = suffix_unit(path) {
            assert_eq!(*units.last().unwrap(), u, "{path}");
        }
    }
    for (key, unit) in &c.units.results {
        assert_eq!(suffix_unit(key), Some(*unit), "result key {key}");
    }
    let v: Value = serde_json::from_str(&catalog_json()).unwrap();
    assert_eq!(v["units"]["fields"]["rotor.chord_table_m"], json!(["m", "m"]));
    assert_eq!(v["units"]["results"]["torque_nm"], "N·m");
}
