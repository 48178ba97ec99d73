//! APC's propeller geometry files (issue 26 item 1): the one reader (`case::apc_file`)
//! reads the shipped `*-PERF.PE0` files (APC Propellers, as redistributed by qprop.c) into
//! their stations; β is the file's TWIST column, which is the angle of the LE-TE line
//! whose pitch the file also gives (`PITCH (LE-TE) = 2π r tan β`, checked on every station
//! to the files' 4 digits); the presets `apc-10x7sf`, `apc-16x8e`, `apc-4.2x4` are those
//! files' blades exactly; `ullt propeller FILE --rpm N --j J` prints the preset's case;
//! a bad file is refused naming its line (the fuzz test is in `case_fuzz.rs`).

use serde_json::Value;
use ullt::case::apc_file::parse_apc_geometry;
use ullt::case::presets::{preset, APC_10X7SF_J, APC_10X7SF_RPM};
use ullt::case::Case;

fn data(name: &str) -> String {
    std::fs::read_to_string(format!("{}/tests/data/apc-geometry/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// The file's rows of numbers (13 columns), read here independently of the engine's reader.
fn raw_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .map(|l| l.split_whitespace().collect::<Vec<_>>())
        .filter(|w| w.len() == 13 && w.iter().all(|x| x.parse::<f64>().is_ok()))
        .map(|w| w.iter().map(|x| x.parse().unwrap()).collect())
        .collect()
}

#[test]
fn the_shipped_files_read_into_their_stations() {
    for (file, name, stations, radius, blades, tip_airfoil) in [
        ("10x7SF-PERF.PE0", "10x7SF", 43, 5.0, 2, "APC12"),
        ("16x8E-PERF.PE0", "16x8E", 0, 8.0, 2, "APC12"),
        ("42x4-PERF.PE0", "4.2x4", 0, 2.0915, 2, "CLARK-Y"),
    ] {
        let text = data(file);
        let g = parse_apc_geometry(&text).unwrap();
        let rows = raw_rows(&text);
        assert_eq!(g.name, name);
        if stations > 0 {
            assert_eq!(g.stations.len(), stations, "{file}");
        }
        assert_eq!(g.stations.len(), rows.len(), "{file}: every row of the table");
        assert_eq!((g.radius_in, g.blades), (radius, blades), "{file}");
        assert_eq!(g.airfoils.last().unwrap().name, tip_airfoil, "{file}");
        for (s, r) in g.stations.iter().zip(&rows) {
            assert_eq!([s.station_in, s.chord_in, s.thickness_ratio, s.twist_deg], [r[0], r[1], r[6], r[7]]);
            // PITCH (LE-TE), column 4 (in per revolution), is 2π r tan(TWIST): TWIST is the
            // LE-TE line's angle. The files write 4 decimals: 1e-3 relative covers them.
            let pitch = 2.0 * std::f64::consts::PI * r[0] * r[7].to_radians().tan();
            assert!((pitch - r[3]).abs() <= 1e-3 * r[3] + 2e-4, "{file} at {} in: {pitch} vs {}", r[0], r[3]);
        }
    }
    // The 10x7 SF's blade angle at 0.75 R (3.75 in), APC's: 16.5°, against UIUC's 14.38°.
    let g = parse_apc_geometry(&data("10x7SF-PERF.PE0")).unwrap();
    let beta = g.beta_deg_at(0.75);
    println!("APC 10x7SF: beta(0.75 R) = {beta:.3} deg");
    assert!((beta - 16.54).abs() < 0.01, "{beta}");
}

#[test]
fn the_presets_are_the_files_blades() {
    for (name, file) in
        [("apc-10x7sf", "10x7SF-PERF.PE0"), ("apc-16x8e", "16x8E-PERF.PE0"), ("apc-4.2x4", "42x4-PERF.PE0")]
    {
        let Some(Case::Rotor(c)) = preset(name) else { panic!("{name}") };
        let g = parse_apc_geometry(&data(file)).unwrap();
        let (table, raised) = g.case_table();
        assert_eq!(c.rotor.geometry_table.as_ref().unwrap(), &table, "{name}");
        assert_eq!(c.rotor.radius_m, g.radius_in * 0.0254);
        assert_eq!(c.rotor.blades, g.blades);
        assert_eq!(c.rotor.root_cutout_m, None, "the blade starts at the first station");
        // Only the 4.2x4's rounded tip (0.0012 in, c/R 0.00057) is raised to c/R 0.001.
        let want: Vec<usize> = if name == "apc-4.2x4" { vec![table.len() - 1] } else { vec![] };
        assert_eq!(raised, want, "{name}");
        // r/R and c/R to 9 decimals: within 5e-10 of the quotients.
        for (i, (t, s)) in table.iter().zip(&g.stations).enumerate() {
            assert!((t[0] - s.station_in / g.radius_in).abs() <= 5e-10, "{name} row {i}");
            assert_eq!(t[2], s.twist_deg);
            if !raised.contains(&i) {
                assert!((t[1] - s.chord_in / g.radius_in).abs() <= 5e-10, "{name} row {i}");
            }
        }
        if name == "apc-10x7sf" {
            assert_eq!(table[0], [0.16796, 0.13, 36.7926], "the first station as the file writes it, over 5 in");
        }
    }
}

#[test]
fn ullt_propeller_prints_the_presets_case() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/apc-geometry");
    let run = |args: &[&str]| std::process::Command::new(env!("CARGO_BIN_EXE_ullt")).args(args).output().unwrap();
    let (rpm, j) = (APC_10X7SF_RPM.to_string(), APC_10X7SF_J.to_string());
    let out = run(&["propeller", &format!("{dir}/10x7SF-PERF.PE0"), "--rpm", &rpm, "--j", &j]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let printed: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(printed, serde_json::to_value(preset("apc-10x7sf").unwrap()).unwrap());
    let out = run(&["propeller", &format!("{dir}/16x8E-PERF.PE0"), "--rpm", "5027", "--j", "0.406162"]);
    let printed: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(printed, serde_json::to_value(preset("apc-16x8e").unwrap()).unwrap());
    // A bad file: exit 2, the line named.
    let bad = std::env::temp_dir().join(format!("ullt-apc-{}.PE0", std::process::id()));
    std::fs::write(&bad, data("10x7SF-PERF.PE0").replacen("0.6500", "0.65oo", 1)).unwrap();
    let out = run(&["propeller", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 29: expected a number in column 2 (CHORD), found \"0.65oo\""), "{err}");
    let out = run(&["propeller", &format!("{dir}/10x7SF-PERF.PE0"), "--polar", "naca9999"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--polar naca9999: not a shipped polar"));
}

#[test]
fn errors_name_the_line_of_the_real_file() {
    let text = data("16x8E-PERF.PE0");
    let lines: Vec<&str> = text.lines().collect();
    let first = lines.iter().position(|l| !raw_rows(l).is_empty()).unwrap() + 1;
    let with = |k: usize, new: &str| {
        let mut l: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
        l[k - 1] = new.to_string();
        parse_apc_geometry(&l.join("\n")).unwrap_err().to_string()
    };
    // A station out of order, a row cut short, a missing blade count.
    let e = with(first + 1, lines[first - 1]);
    assert!(e.starts_with(&format!("line {}: STATION = ", first + 1)) && e.contains(&format!("line {first}")), "{e}");
    let short: String = lines[first].split_whitespace().take(12).collect::<Vec<_>>().join("  ");
    assert!(with(first + 1, &short).starts_with(&format!("line {}: expected 13 numbers (STATION CHORD", first + 1)));
    let blades = lines.iter().position(|l| l.contains("BLADES:")).unwrap() + 1;
    assert_eq!(with(blades, " BLADES:  two"), format!("line {blades}: expected a number after BLADES:, found \"two\""));
}
