//! Seeded fuzz tests of the readers of a user's input, and the findings of the campaigns
//! behind them as regression tests named after the behaviour (issues 14 and 28).
//!
//! The case decoder: a few thousand mutations of the
//! presets (and of shrunk presets, cheap enough to run) through [`accept_case`], the gate
//! every edge uses. Asserted for every input:
//!
//! * no panic, and each input decided within a second (no hang);
//! * a refusal is at most `MAX_ERRORS + 1` errors, each naming a field and saying why in
//!   one short line;
//! * an accepted case is within the combined limits (steps, lattice, memory, time of the
//!   cost model), and the cheap ones (priced under 20 ms) run and write no NaN or
//!   infinity (serde_json writes them as `null` where the result has no optional field).
//!
//! Deterministic: a fixed seed and a small PRNG (SplitMix64) written here, so a failure
//! reproduces; the seed and the mutation are printed with it. The whole test takes a few
//! seconds (well under the minute the issue allows). `ULLT_FUZZ_SEED=N ULLT_FUZZ_INPUTS=M`
//! explores other inputs by hand; CI runs the fixed seed.
//!
//! Polar files: mutations of the shipped XFLR5 files and of a CSV polar through
//! [`parse_polar`] and [`linear_fit`]: each decided within a second, refused naming a line
//! of the file with one short line, or read into 2 to 1000 finite rows, α increasing.
//!
//! `--vary` specs: names and ranges from pieces (edge numbers, long lists, bad indices)
//! through [`parse_vary`] and [`point_cases`]: refused in one short line, or every point a
//! valid case priced finitely.
//!
//! APC geometry files (issue 26): mutations of the three shipped `*-PERF.PE0` files (the
//! same line mutations as the polar files) through [`parse_apc_geometry`]: each decided
//! within a second, refused naming a line of the file with one short line, or read into
//! 2 to 1000 stations rising within the radius, with positive chords, whose case table a
//! case accepts or refuses with its field errors (never a panic).

use serde_json::{json, Value};
use std::time::{Duration, Instant};
use ullt::case::apc_file::{parse_apc_geometry, MAX_APC_STATIONS};
use ullt::case::polar_file::{linear_fit, parse_polar, MAX_POLAR_ROWS};
use ullt::case::result::NULL_FIELDS;
use ullt::case::sweep::{parse_vary, MAX_POINTS};
use ullt::case::validate::{
    parse_case, MAX_ERRORS, MAX_LATTICE_NODES, MAX_MEMORY_BYTES, MAX_RUN_SECONDS, MAX_STEPS, MAX_VALUE_CHARS,
};
use ullt::case::Case;
use ullt::driver::cost::estimate_run;
use ullt::driver::sweep::{estimate_sweep, point_cases};
use ullt::driver::{accept_case, run_case};

const SEED: u64 = 0x14_0f_u64 << 32 | 2026;
const INPUTS: usize = 6000;
/// Accepted cases run to the end, at most this many (each priced under `RUN_BELOW_S`).
const MAX_RUNS: usize = 400;
const RUN_BELOW_S: f64 = 0.02;

struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }
}

/// The values a mutation writes: the edges of issue 14 and of every range, wrong types.
fn odd_value(rng: &mut Rng) -> Value {
    let numbers = [
        0.0,
        -0.0,
        5e-324,
        -5e-324,
        1e-300,
        1e-17,
        1e-10,
        1e-4,
        0.003,
        0.01,
        0.5,
        1.0,
        1.5,
        2.0,
        2.5,
        3.0,
        7.0,
        12.0,
        13.0,
        24.0,
        30.0,
        45.0,
        50.0,
        90.0,
        128.0,
        200.0,
        201.0,
        360.0,
        1000.0,
        1e5,
        200_000.0,
        1e6,
        4294967296.0,
        1e16,
        1e300,
        -1.0,
        -2.0,
        -1e300,
        0.1,
        0.9,
        1.225,
        340.3,
    ];
    match rng.below(10) {
        0 => json!(null),
        1 => json!(true),
        2 => json!([]),
        3 => json!({}),
        4 => json!(rng.pick(&["", "usll", "free", "none", "naca23012", "x", "ü∞\u{0}"]).to_string()),
        5 => json!("z".repeat(*rng.pick(&[999usize, 1001, 5000]))),
        6 => json!(rng.pick(&[0u64, 1, 2, 5, 40, 1000, 1001, 4_294_967_295, 4_294_967_296, u64::MAX])),
        _ => json!(*rng.pick(&numbers)),
    }
}

/// Every path to a value in `v` (objects' keys, arrays' indices).
fn paths(v: &Value, at: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    out.push(at.clone());
    match v {
        Value::Object(o) => {
            for (k, x) in o {
                at.push(k.clone());
                paths(x, at, out);
                at.pop();
            }
        }
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                at.push(i.to_string());
                paths(x, at, out);
                at.pop();
            }
        }
        _ => {}
    }
}

fn get_mut<'a>(v: &'a mut Value, path: &[String]) -> Option<&'a mut Value> {
    let mut cur = v;
    for k in path {
        cur = match cur {
            Value::Object(o) => o.get_mut(k)?,
            Value::Array(a) => a.get_mut(k.parse::<usize>().ok()?)?,
            _ => return None,
        };
    }
    Some(cur)
}

/// One mutation of the case value; returns what it did.
fn mutate_value(rng: &mut Rng, v: &mut Value) -> String {
    let mut all = Vec::new();
    paths(v, &mut Vec::new(), &mut all);
    let path = rng.pick(&all).clone();
    let shown = path.join(".");
    match rng.below(6) {
        0..=2 => {
            let new = odd_value(rng);
            let text = new.to_string();
            if let Some(x) = get_mut(v, &path) {
                *x = new;
            }
            format!("{shown} = {}", &text[..text.len().min(40)])
        }
        3 => {
            // Delete the member or element.
            if let Some((last, parent)) = path.split_last() {
                match get_mut(v, parent) {
                    Some(Value::Object(o)) => _ = o.remove(last),
                    Some(Value::Array(a)) => {
                        _ = last.parse::<usize>().ok().filter(|i| *i < a.len()).map(|i| a.remove(i))
                    }
                    _ => {}
                }
            }
            format!("delete {shown}")
        }
        4 => {
            // Grow an array (tables, harmonics, models) by repeating its elements.
            let times = *rng.pick(&[2usize, 9, 200, 1200]);
            if let Some(Value::Array(a)) = get_mut(v, &path) {
                if !a.is_empty() {
                    let copy = a.clone();
                    for _ in 0..times {
                        a.extend(copy.iter().cloned());
                        if a.len() > 5000 {
                            break;
                        }
                    }
                }
            }
            format!("grow {shown} ×{times}")
        }
        _ => {
            // Scale a number: the same field many times larger or smaller.
            let f = *rng.pick(&[1e-6, 0.1, 0.5, 2.0, 10.0, 1e3, 1e9]);
            if let Some(Value::Number(n)) = get_mut(v, &path) {
                if let Some(x) = n.as_f64() {
                    if let Some(m) = serde_json::Number::from_f64(x * f) {
                        *n = m;
                    }
                }
            }
            format!("{shown} ×{f}")
        }
    }
}

/// One mutation of the text: a cut, a byte flipped, a duplicate key, a stray character.
fn mutate_text(rng: &mut Rng, text: &str) -> (String, String) {
    let b = text.as_bytes();
    let i = rng.below(b.len().max(1));
    match rng.below(4) {
        0 => (String::from_utf8_lossy(&b[..i]).into_owned(), format!("cut at {i}")),
        1 => {
            let mut v = b.to_vec();
            v[i] = *rng.pick(b"{}[]\",:0-e.9 x\\\n\xff");
            (String::from_utf8_lossy(&v).into_owned(), format!("byte {i} replaced"))
        }
        2 => {
            let key = *rng.pick(&["\"blades\": 4,", "\"sections\": 30,", "\"name\": \"x\",", "\"kind\": \"wing\","]);
            let at = text.find('{').map_or(0, |p| p + 1);
            (format!("{}{key}{}", &text[..at], &text[at..]), format!("insert {key}"))
        }
        _ => {
            let mut s = text.to_string();
            let at = (0..=i).rev().find(|&j| s.is_char_boundary(j)).unwrap_or(0);
            const PIECES: [&str; 8] = ["[", "]", "}", "\"", ",", "1e999", "-", "null"];
            let piece = PIECES[rng.below(PIECES.len())];
            s.insert_str(at, piece);
            (s, format!("insert at {at}"))
        }
    }
}

/// Base cases: the presets and shrunk copies cheap enough to run.
fn seeds() -> Vec<Value> {
    let mut out = Vec::new();
    for p in ullt::case::presets::presets() {
        let v = serde_json::to_value(&p.case).unwrap();
        let mut small = v.clone();
        let s = &mut small["solver"];
        s["sections"] = json!(5);
        s["chord_probes"] = json!(2);
        if v["kind"] == "rotor" {
            s["azimuth_step_deg"] = json!(30.0);
            s["revolutions"] = json!(1.0);
            s["wake_revolutions"] = json!(1.0);
        } else {
            s["steps"] = json!(6);
        }
        out.push(v);
        out.push(small);
    }
    out
}

/// The paths of nulls in a result other than the documented ones ([`NULL_FIELDS`]): a NaN
/// or an infinity, or an undocumented null.
fn bad_nulls(v: &Value, path: &str, out: &mut Vec<String>) {
    match v {
        Value::Null if !NULL_FIELDS.iter().any(|(k, _)| path.ends_with(&format!(".{k}"))) => out.push(path.to_string()),
        Value::Array(a) => a.iter().enumerate().for_each(|(i, x)| bad_nulls(x, &format!("{path}[{i}]"), out)),
        Value::Object(o) => o.iter().for_each(|(k, x)| bad_nulls(x, &format!("{path}.{k}"), out)),
        _ => {}
    }
}

/// A file reader's refusal of `text`, as every reader must give it: a line within the file
/// (0 for the whole file), one line of message under 400 characters, no long piece of the
/// file quoted.
fn assert_refused_cleanly(label: &str, text: &str, e: &ullt::case::polar_file::LineError) {
    let line = e.to_string();
    assert!(e.line <= text.lines().count() + 1, "{label}: line {} of {}", e.line, text.lines().count());
    assert!(!line.contains('\n') && line.len() < 400, "{label}: a long message: {line:?}");
    assert!(quotes_short(&line), "{label}: quotes a long piece of the file: {line:.400}");
}

#[test]
fn mutated_cases_are_refused_cleanly_or_accepted_within_the_limits() {
    let start = Instant::now();
    let env = |k: &str| std::env::var(k).ok().and_then(|v| v.parse::<u64>().ok());
    let seed = env("ULLT_FUZZ_SEED").unwrap_or(SEED);
    let inputs = env("ULLT_FUZZ_INPUTS").map_or(INPUTS, |n| n as usize);
    let mut rng = Rng(seed);
    let bases = seeds();
    let (mut accepted, mut refused, mut runs) = (0, 0, 0);
    for n in 0..inputs {
        let mut v = rng.pick(&bases).clone();
        let mut what = Vec::new();
        for _ in 0..1 + rng.below(3) {
            what.push(mutate_value(&mut rng, &mut v));
        }
        let mut text = serde_json::to_string_pretty(&v).unwrap();
        if rng.below(4) == 0 {
            let (t, w) = mutate_text(&mut rng, &text);
            text = t;
            what.push(w);
        }
        let label = format!("input {n} (seed {seed}): {}", what.join("; "));
        let t0 = Instant::now();
        let verdict = std::panic::catch_unwind(|| accept_case(&text)).unwrap_or_else(|_| panic!("panic on {label}"));
        assert!(t0.elapsed() < Duration::from_secs(1), "{label}: took {:?}", t0.elapsed());
        match verdict {
            Err(errors) => {
                refused += 1;
                assert!(!errors.is_empty() && errors.len() <= MAX_ERRORS + 1, "{label}: {} errors", errors.len());
                for e in &errors {
                    let line = e.to_string();
                    assert!(!e.field.is_empty() && !e.message.is_empty(), "{label}: {line}");
                    assert!(!line.contains('\n') && line.len() < 600, "{label}: a long message: {line:?}");
                }
            }
            Ok(case) => {
                accepted += 1;
                let run = estimate_run(&case).unwrap();
                assert!(run.seconds.is_finite() && run.seconds <= MAX_RUN_SECONDS, "{label}: {} s", run.seconds);
                assert!(run.memory_bytes <= MAX_MEMORY_BYTES, "{label}: {} bytes", run.memory_bytes);
                for (m, e) in &run.models {
                    assert!((1..=MAX_STEPS).contains(&e.steps), "{label} {m}: {} steps", e.steps);
                    assert!(e.peak_lattice_nodes <= MAX_LATTICE_NODES, "{label} {m}: {} nodes", e.peak_lattice_nodes);
                }
                if run.seconds < RUN_BELOW_S && runs < MAX_RUNS {
                    runs += 1;
                    let (result, error) = run_case(&case).unwrap();
                    assert!(error.is_none(), "{label}: an accepted case stopped: {error:?}");
                    let mut nulls = Vec::new();
                    bad_nulls(&serde_json::to_value(&result).unwrap(), "", &mut nulls);
                    assert!(nulls.is_empty(), "{label}: NaN or infinity at {:?}", &nulls[..nulls.len().min(5)]);
                }
            }
        }
    }
    println!(
        "{inputs} inputs: {accepted} accepted ({runs} run to the end), {refused} refused, in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    assert!(accepted > 100 && refused > 100, "the mutations reach both sides: {accepted} / {refused}");
    assert!(runs > 20, "enough accepted cases ran: {runs}");
}

// ---------------------------------------------------------------------------------------
// Polar files
// ---------------------------------------------------------------------------------------

const POLAR_INPUTS: usize = 1500;
const VARY_INPUTS: usize = 600;

/// A 300-digit number, as a mutated polar or range may hold.
fn long_number() -> String {
    format!("1{}", "0".repeat(299))
}

/// True when no word of `message` is longer than the quoting rule lets a piece of input be
/// ([`MAX_VALUE_CHARS`], with its quotes and `…`): a 300-digit number or a 15,000-value
/// list quoted whole fails.
fn quotes_short(message: &str) -> bool {
    message.split_whitespace().all(|w| w.chars().count() <= MAX_VALUE_CHARS + 4)
}

/// Base polar files: the three XFLR5 exports and a CSV of the measured shipped polar.
fn polar_bases() -> Vec<String> {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/polars");
    let mut out: Vec<String> = [
        "NACA 0012_T1_Re1.000_M0.00_N6.0.txt",
        "NACA 4412_T1_Re0.500_M0.00_N6.0.txt",
        "CLARK Y AIRFOIL_T1_Re0.500_M0.00_N7.0.txt",
    ]
    .iter()
    .map(|f| std::fs::read_to_string(format!("{dir}/{f}")).unwrap())
    .collect();
    let mut csv = String::from("alpha_deg,cl,cd\n");
    for r in ullt::case::polars::shipped_polar("naca23012-tr824-re3e6").unwrap().rows {
        csv.push_str(&format!("{},{},{}\n", r[0], r[1], r[2]));
    }
    out.push(csv);
    out
}

/// One mutation of a polar file's text; returns the text and what was done.
fn mutate_polar(rng: &mut Rng, text: &str) -> (String, String) {
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let i = rng.below(lines.len());
    let what = match rng.below(7) {
        0..=2 => {
            let sep = if lines[i].contains(',') { "," } else { " " };
            let mut words: Vec<String> = lines[i].split(sep).filter(|w| !w.is_empty()).map(str::to_string).collect();
            let odd = [
                "", "nan", "NaN", "inf", "-inf", "1e999", "-0", "0", "1e-320", "181", "-180", "180", "3", "3.0001",
                "5", "-5.1", "abc", "1;5", "0x10", "１", "1e300", "\u{feff}", "\"", ";", ",", "\t", "alpha",
            ];
            let new = if rng.below(8) == 0 { long_number() } else { rng.pick(&odd).to_string() };
            if !words.is_empty() {
                let j = rng.below(words.len());
                words[j] = new.clone();
            }
            lines[i] = words.join(sep);
            format!("line {} word = {:?}", i + 1, &new[..new.len().min(20)])
        }
        3 => {
            lines.remove(i);
            format!("delete line {}", i + 1)
        }
        4 => {
            let times = *rng.pick(&[1usize, 2, 1200]);
            let copy = lines[i].clone();
            for _ in 0..times {
                lines.insert(i, copy.clone());
            }
            format!("repeat line {} ×{times}", i + 1)
        }
        5 => {
            let keep = rng.below(lines.len() + 1);
            lines.truncate(keep);
            format!("cut after line {keep}")
        }
        _ => {
            let at = rng.below(lines[i].len() + 1);
            let at = (0..=at).rev().find(|&j| lines[i].is_char_boundary(j)).unwrap_or(0);
            let piece = *rng.pick(&["#", ",", "-", "e", "\u{0}", "ü", "  ", "\r"]);
            lines[i].insert_str(at, piece);
            format!("insert {piece:?} in line {}", i + 1)
        }
    };
    (lines.join("\n"), what)
}

#[test]
fn mutated_polar_files_are_refused_naming_the_line_or_read_whole() {
    let start = Instant::now();
    let mut rng = Rng(SEED ^ 0x28);
    let bases = polar_bases();
    let (mut read, mut refused) = (0, 0);
    for n in 0..POLAR_INPUTS {
        let base = rng.pick(&bases).clone();
        let (text, what) = mutate_polar(&mut rng, &base);
        let label = format!("polar {n}: {what}");
        let t0 = Instant::now();
        let verdict = std::panic::catch_unwind(|| parse_polar(&text)).unwrap_or_else(|_| panic!("panic on {label}"));
        match verdict {
            Err(e) => {
                refused += 1;
                assert_refused_cleanly(&label, &text, &e);
            }
            Ok(p) => {
                read += 1;
                let rows = &p.polar_alpha_deg_cl_cd;
                assert!((2..=MAX_POLAR_ROWS).contains(&rows.len()), "{label}: {} rows", rows.len());
                assert!(rows.windows(2).all(|w| w[0][0] < w[1][0]), "{label}: α not increasing");
                for r in rows {
                    assert!((-180.0..=180.0).contains(&r[0]) && r[1].abs() <= 5.0, "{label}: {r:?}");
                    assert!(r[2] > 0.0 && r[2] <= 3.0, "{label}: {r:?}");
                }
                if let Some(f) = linear_fit(rows) {
                    assert!(f.lift_slope_per_rad.is_finite() && f.zero_lift_angle_deg.is_finite(), "{label}: {f:?}");
                }
            }
        }
        assert!(t0.elapsed() < Duration::from_secs(1), "{label}: took {:?}", t0.elapsed());
    }
    println!("{POLAR_INPUTS} polar files: {read} read, {refused} refused, in {:.2} s", start.elapsed().as_secs_f64());
    assert!(read > 100 && refused > 100, "the mutations reach both sides: {read} / {refused}");
}

// ---------------------------------------------------------------------------------------
// `--vary` specs
// ---------------------------------------------------------------------------------------

/// One `--vary` spec from pieces: a name (good, bad, out-of-range index) and a range.
fn vary_spec(rng: &mut Rng) -> String {
    let names = [
        "collective_deg",
        "collective_075r_deg",
        "rpm",
        "axial_speed_m_s",
        "j",
        "pitch[0].amplitude_deg",
        "pitch[0].per_rev",
        "flap[0].tip_amplitude_m",
        "flap[0].per_rev",
        "pitch[7].per_rev",
        "flap[18446744073709551616].per_rev",
        "pitch[-1].per_rev",
        "",
        "x",
        "Collective_deg",
    ];
    let nums = [
        "0", "-0", "1", "2", "0.5", "-1", "1e-9", "1e9", "1e300", "-1e300", "nan", "inf", "5e-324", "300", "12",
        "0.001", "1000", "abc", "",
    ];
    let num = |rng: &mut Rng| if rng.below(20) == 0 { long_number() } else { rng.pick(&nums).to_string() };
    let range = match rng.below(9) {
        6..=8 => rng.pick(&["1", "2,4", "0:8:4", "0.5,1", "0.1:0.3:0.1", "6", "3:5:1"]).to_string(),
        0 | 1 => format!("{}:{}:{}", num(rng), num(rng), num(rng)),
        2 => (0..1 + rng.below(5)).map(|_| num(rng)).collect::<Vec<_>>().join(","),
        3 => vec![num(rng); *rng.pick(&[999usize, 1000, 1001, 15_000])].join(","),
        4 => format!("0:{}:1", rng.pick(&["998", "999", "1000", "1e9"])),
        _ => rng.pick(&["1:2", "1:2:3:4", ",", "::", "1,,2", " 1 , 2 "]).to_string(),
    };
    if rng.below(12) == 0 {
        range
    } else {
        format!("{}={range}", rng.pick(&names))
    }
}

#[test]
fn mutated_vary_specs_are_refused_in_one_short_line_or_give_valid_points() {
    let start = Instant::now();
    let mut rng = Rng(SEED ^ 0x5eed);
    let bases: Vec<Case> = seeds().into_iter().map(|v| serde_json::from_value(v).unwrap()).collect();
    let (mut swept, mut refused) = (0, 0);
    for n in 0..VARY_INPUTS {
        let spec = vary_spec(&mut rng);
        let case = rng.pick(&bases).clone();
        let label = format!("spec {n}: {:?} on {}", &spec[..spec.len().min(80)], case.name());
        let t0 = Instant::now();
        let verdict = std::panic::catch_unwind(|| {
            let (parameter, values) = parse_vary(&spec)?;
            assert!((1..=MAX_POINTS).contains(&values.len()) && values.iter().all(|v| v.is_finite()), "{values:?}");
            let points = point_cases(&case, &parameter, &values)?;
            estimate_sweep(&points)
        })
        .unwrap_or_else(|_| panic!("panic on {label}"));
        match verdict {
            Err(e) => {
                refused += 1;
                assert!(!e.contains('\n'), "{label}: {e:?}");
                assert!(quotes_short(&e), "{label}: quotes a long piece of the spec: {e:.400}");
                // A point's refusal lists its case's errors (at most MAX_ERRORS + 1, each short).
                assert!(e.len() < 400 || e.starts_with("point "), "{label}: a long message: {e:?}");
                assert!(e.len() < (MAX_ERRORS + 1) * 600, "{label}: {} bytes", e.len());
            }
            Ok(seconds) => {
                swept += 1;
                assert!(seconds.is_finite() && seconds >= 0.0, "{label}: {seconds} s");
            }
        }
        assert!(t0.elapsed() < Duration::from_secs(1), "{label}: took {:?}", t0.elapsed());
    }
    println!("{VARY_INPUTS} --vary specs: {swept} swept, {refused} refused, in {:.2} s", start.elapsed().as_secs_f64());
    assert!(swept > 30 && refused > 100, "the specs reach both sides: {swept} / {refused}");
}

// ---------------------------------------------------------------------------------------
// Findings of the campaigns, one test each
// ---------------------------------------------------------------------------------------

fn cli(args: &[&str]) -> Result<String, ullt::cli::CliError> {
    ullt::cli::run(&args.iter().map(|s| s.to_string()).collect::<Vec<_>>())
}

fn preset_value(name: &str) -> Value {
    serde_json::to_value(ullt::case::presets::preset(name).unwrap()).unwrap()
}

#[test]
fn a_note_stays_on_its_own_error_past_the_error_cap() {
    let bad_flap = json!({"tip_amplitude_m": -1, "per_rev": 2, "phase_deg": 0});
    // Thirty bad flap harmonics: twenty kept, each with its own note once, then the count.
    let mut v = preset_value("bo105-flap-2p");
    v["motion"]["flap"] = json!(vec![bad_flap.clone(); 30]);
    let errors = parse_case(&v.to_string()).unwrap_err();
    assert_eq!(errors.len(), MAX_ERRORS + 1);
    for e in &errors {
        let notes = if e.field.ends_with("tip_amplitude_m") { 1 } else { 0 };
        assert_eq!(e.message.matches("(0.2 R)").count(), notes, "{e}");
    }
    assert!(errors[MAX_ERRORS].message.contains("11 more errors"), "{}", errors[MAX_ERRORS]);
    // Ten bad pitch harmonics fill the twenty, then a bad flap: its note lands on no pitch.
    let mut v = preset_value("bo105-flap-2p");
    v["motion"]["pitch"] = json!(vec![json!({"amplitude_deg": 1e9, "per_rev": -1, "phase_deg": 0}); 10]);
    v["motion"]["flap"] = json!([bad_flap.clone()]);
    let errors = parse_case(&v.to_string()).unwrap_err();
    assert!(errors.iter().all(|e| !e.message.contains("0.2 R")), "{errors:?}");
    // Ten thousand harmonics: a bounded report (80 KB of stderr before).
    let mut v = preset_value("bo105-flap-2p");
    v["motion"]["flap"] = json!(vec![bad_flap; 10_000]);
    let errors = parse_case(&v.to_string()).unwrap_err();
    let bytes: usize = errors.iter().map(|e| e.to_string().len() + 2).sum();
    assert!(errors.len() <= MAX_ERRORS + 1 && bytes < 3000, "{} errors, {bytes} bytes", errors.len());
}

/// A tiny rotor case file (one revolution, BEMT alone: milliseconds) and its path.
fn tiny_rotor_file(tag: &str, convergence_tolerance: Option<f64>) -> std::path::PathBuf {
    let Some(Case::Rotor(mut c)) = ullt::case::presets::preset("bo105-hover") else { panic!() };
    c.solver.sections = 5;
    c.solver.azimuth_step_deg = Some(30.0);
    c.solver.revolutions = Some(1.0);
    c.solver.wake_revolutions = Some(1.0);
    c.solver.convergence_tolerance = convergence_tolerance;
    c.solver.models = vec![ullt::case::Model::Bemt];
    let path = std::env::temp_dir().join(format!("ullt-fuzz-{tag}-{}.json", std::process::id()));
    std::fs::write(&path, serde_json::to_string(&Case::Rotor(c)).unwrap()).unwrap();
    path
}

#[test]
fn a_result_holds_null_only_where_its_docs_and_the_help_say() {
    let path = tiny_rotor_file("nulls", None);
    let out: Value = serde_json::from_str(&cli(&["run", path.to_str().unwrap()]).unwrap()).unwrap();
    std::fs::remove_file(&path).ok();
    let mut nulls = Vec::new();
    bad_nulls(&out, "", &mut nulls);
    assert!(nulls.is_empty(), "undocumented nulls: {nulls:?}");
    for (key, meaning) in NULL_FIELDS {
        let (block, field) = key.split_once('.').unwrap();
        assert!(out["models"]["bemt"][block][field].is_null(), "{key} is null here (one revolution, no tolerance)");
        assert!(!meaning.is_empty());
    }
    let help = cli(&["help", "run"]).unwrap().split_whitespace().collect::<Vec<_>>().join(" ");
    for (key, _) in NULL_FIELDS {
        assert!(help.contains(key), "`ullt run --help` says what a null {key} means:\n{help}");
    }
}

#[test]
fn a_polar_without_two_rows_near_zero_lift_prints_a_documented_null_fit() {
    let path = std::env::temp_dir().join(format!("ullt-fuzz-polar-{}.csv", std::process::id()));
    std::fs::write(&path, "alpha_deg,cl,cd\n8,0.9,0.01\n12,1.2,0.02\n").unwrap();
    let out: Value = serde_json::from_str(&cli(&["polar", path.to_str().unwrap()]).unwrap()).unwrap();
    std::fs::remove_file(&path).ok();
    assert!(out["linear_fit"].is_null(), "{out}");
    let help = cli(&["help", "polar"]).unwrap().split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(help.contains("\"linear_fit\": null") && help.contains("fewer than two rows"), "{help}");
}

#[test]
fn a_second_vary_is_refused_not_dropped() {
    let path = tiny_rotor_file("vary", Some(1e-3));
    let p = path.to_str().unwrap();
    let e = cli(&["sweep", p, "--vary", "collective_deg=4,6", "--vary", "rpm=400"]).unwrap_err();
    assert!(e.code == 2 && e.message.contains("--vary given twice"), "{e:?}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn repeated_models_are_joined_not_dropped() {
    let path = tiny_rotor_file("models", Some(1e-3));
    let p = path.to_str().unwrap();
    let out: Value = serde_json::from_str(
        &cli(&["sweep", p, "--vary", "collective_deg=6", "--models", "ll", "--models", "bemt"]).unwrap(),
    )
    .unwrap();
    let keys: Vec<&String> = out["points"][0]["models"].as_object().unwrap().keys().collect();
    assert_eq!(keys, ["bemt", "ll"], "both --models ran");
    // A model named in two of them: the case's own rule refuses it.
    let e = cli(&["sweep", p, "--vary", "collective_deg=6", "--models", "ll,bemt", "--models", "bemt"]).unwrap_err();
    assert!(e.message.contains("solver.models[2]") && e.message.contains("listed twice"), "{e:?}");
    std::fs::remove_file(&path).ok();
}

#[test]
fn polar_and_sweep_errors_quote_long_input_cut_by_the_case_rule() {
    let short = |m: &str, what: &str| {
        assert!(m.len() < 300, "{what}: {} bytes: {m:.400}", m.len());
    };
    // A 300-digit α, cl and cd in a polar file.
    for (i, row) in
        [format!("{},0.1,0.01", long_number()), format!("1,{},0.01", long_number()), format!("1,0.1,{}", long_number())]
            .iter()
            .enumerate()
    {
        let e = parse_polar(&format!("alpha_deg,cl,cd\n{row}\n0,0,0.01\n")).unwrap_err();
        short(&e.to_string(), &format!("polar row {i}"));
        assert!(e.to_string().contains("1e299"), "{e}");
    }
    // A 300-character word: quoted up to the rule's length, with its size.
    let e = parse_polar(&format!("alpha_deg,cl,cd\n1,{}x,0.01\n", long_number())).unwrap_err().to_string();
    short(&e, "polar word");
    assert!(e.contains(&format!("{}… (", &format!("\"1{}", "0".repeat(MAX_VALUE_CHARS - 2)))), "{e}");
    // A 15,000-value --vary list, a long name, a 300-digit stop.
    let list = format!("collective_deg={}", vec!["1"; 15_000].join(","));
    let name = format!("{}=1,2", "p".repeat(5000));
    let stop = format!("rpm=0:{}:1", long_number());
    for spec in [list.as_str(), name.as_str(), stop.as_str()] {
        let e = cli(&["sweep", "bo105-hover", "--vary", spec]).unwrap_err();
        assert_eq!(e.code, 2);
        short(&e.message, &spec[..20]);
    }
    // A point of a sweep refused with a 300-digit value.
    let e = cli(&["sweep", "bo105-hover", "--vary", &format!("rpm={}", long_number())]).unwrap_err();
    short(&e.message, "point");
    assert!(e.message.contains("rpm = 1e299"), "{e:?}");
}

#[test]
fn mutated_apc_geometry_files_are_refused_naming_the_line_or_read_whole() {
    let start = Instant::now();
    let mut rng = Rng(SEED ^ 0xa9c);
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/apc-geometry");
    let bases: Vec<String> = ["10x7SF-PERF.PE0", "16x8E-PERF.PE0", "42x4-PERF.PE0"]
        .iter()
        .map(|f| std::fs::read_to_string(format!("{dir}/{f}")).unwrap())
        .collect();
    let (mut read, mut refused) = (0, 0);
    for n in 0..POLAR_INPUTS {
        let base = rng.pick(&bases).clone();
        let (text, what) = mutate_polar(&mut rng, &base);
        let label = format!("APC file {n}: {what}");
        let t0 = Instant::now();
        let verdict =
            std::panic::catch_unwind(|| parse_apc_geometry(&text)).unwrap_or_else(|_| panic!("panic on {label}"));
        match verdict {
            Err(e) => {
                refused += 1;
                assert_refused_cleanly(&label, &text, &e);
            }
            Ok(g) => {
                read += 1;
                assert!((2..=MAX_APC_STATIONS).contains(&g.stations.len()), "{label}: {} stations", g.stations.len());
                assert!(g.stations.windows(2).all(|w| w[0].station_in < w[1].station_in), "{label}: not rising");
                assert!(g.stations.iter().all(|s| s.chord_in > 0.0 && s.station_in <= g.radius_in), "{label}");
                assert!(g.radius_in > 0.0 && g.blades >= 1, "{label}");
                // Its case: accepted, or refused with field errors; never a panic.
                let case = ullt::case::presets::propeller_case(
                    "fuzz",
                    (g.blades, g.radius_m(), g.case_table().0),
                    ullt::case::presets::polar_set_airfoil("naca4412-xflr5-ncrit6"),
                    5000.0,
                    0.3,
                );
                let json = serde_json::to_string(&case).unwrap();
                let _ =
                    std::panic::catch_unwind(|| parse_case(&json)).unwrap_or_else(|_| panic!("case panic: {label}"));
            }
        }
        assert!(t0.elapsed() < Duration::from_secs(1), "{label}: took {:?}", t0.elapsed());
    }
    println!("{POLAR_INPUTS} APC files: {read} read, {refused} refused, in {:.2} s", start.elapsed().as_secs_f64());
    assert!(read > 100 && refused > 100, "the mutations reach both sides: {read} / {refused}");
}
