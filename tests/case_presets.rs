//! Every built-in preset passes `validate`, and survives JSON → Case → JSON unchanged.

use ullt::case::presets::{preset, presets};
use ullt::case::validate::{parse_case, validate};
use ullt::case::Case;

/// The names issue 4 and 5 require, exactly.
const REQUIRED: [&str; 9] = [
    "bo105-hover",
    "bo105-pitch-1p",
    "bo105-pitch-2p",
    "bo105-pitch-4p",
    "bo105-flap-2p",
    "proprotor-axial",
    "proprotor-pitch-2p",
    "wing-elliptic",
    "wing-heave",
];

#[test]
fn the_required_presets_exist_with_their_own_name() {
    for name in REQUIRED {
        let case = preset(name).unwrap_or_else(|| panic!("preset {name} is missing"));
        assert_eq!(case.name(), name);
    }
    assert!(preset("no-such-preset").is_none());
    let all = presets();
    for (i, p) in all.iter().enumerate() {
        assert!(all[..i].iter().all(|q| q.name != p.name), "duplicate preset name {}", p.name);
        assert!(!p.description.is_empty() && !p.description.contains('\n'), "{}: description must be one line", p.name);
    }
}

#[test]
fn every_preset_validates() {
    for p in presets() {
        if let Err(errors) = validate(&p.case) {
            let lines: Vec<String> = errors.iter().map(ToString::to_string).collect();
            panic!("preset {} fails validation:\n{}", p.name, lines.join("\n"));
        }
    }
}

#[test]
fn every_preset_round_trips_through_json() {
    for p in presets() {
        let json = serde_json::to_string_pretty(&p.case).unwrap();
        let back: Case = parse_case(&json).unwrap_or_else(|e| panic!("{}: {:?}", p.name, e));
        // serde_json writes the shortest text that reads back to the same f64, so the
        // round trip is exact: compare the cases and the texts.
        assert_eq!(back, p.case, "{}: case changed in the round trip", p.name);
        assert_eq!(serde_json::to_string_pretty(&back).unwrap(), json, "{}: JSON changed", p.name);
    }
}

#[test]
fn preset_numbers_follow_the_cited_sources() {
    use std::f64::consts::PI;
    let Some(Case::Rotor(bo)) = preset("bo105-hover") else { panic!("bo105-hover is a rotor") };
    // Seed Table 1 / DESIGN.md: 4 blades, R 2.0 m, c 0.121 m, cutout 0.25 R, −4 deg/m at 0.75 R.
    assert_eq!((bo.rotor.blades, bo.rotor.radius_m, bo.rotor.chord_m), (4, 2.0, Some(0.121)));
    assert_eq!(
        (bo.rotor.root_cutout_m, bo.rotor.twist_deg_per_m, bo.rotor.twist_zero_station_m),
        (Some(0.5), Some(-4.0), Some(1.5))
    );
    assert!(
        matches!(&bo.rotor.airfoil, ullt::case::Airfoil::Linear { camber: ullt::case::Camber::MeanLine(m), .. } if m == "naca23012")
    );
    assert_eq!((bo.operation.rpm, bo.operation.collective_deg, bo.operation.axial_speed_m_s), (1041.0, Some(5.0), 0.0));
    // Tip Mach number, DESIGN.md: "about 0.64". ΩR = 1041·π/30·2 = 218.0 m/s; /340.3.
    let mach = bo.operation.rpm * PI / 30.0 * bo.rotor.radius_m / bo.operation.speed_of_sound_m_s;
    assert!((mach - 0.64).abs() < 0.005, "BO-105 tip Mach {mach}");

    let Some(Case::Rotor(pp)) = preset("proprotor-axial") else { panic!("proprotor-axial is a rotor") };
    // Seed Table 2; 200 keas at sea level = 200 · 1852/3600 m/s (EAS = TAS at ρ0).
    assert!((pp.operation.axial_speed_m_s - 102.8889).abs() < 1e-4);
    assert_eq!((pp.rotor.radius_m, pp.rotor.chord_m, pp.rotor.twist_deg_per_m), (3.6, Some(0.25), Some(-7.64)));
    assert_eq!((pp.operation.rpm, pp.operation.collective_deg), (300.0, Some(55.0)));
    // DESIGN.md: the undisturbed inflow angle at the proprotor tip is ≈ 42°.
    let phi_tip =
        (pp.operation.axial_speed_m_s / (pp.operation.rpm * PI / 30.0 * pp.rotor.radius_m)).atan().to_degrees();
    assert!((phi_tip - 42.3).abs() < 0.5, "proprotor tip inflow angle {phi_tip} deg");

    let Some(Case::Wing(we)) = preset("wing-elliptic") else { panic!("wing-elliptic is a wing") };
    // OLAF r-test: AR = 4b/(π c0); Prandtl C_L = 2πα AR/(AR+2) = 0.4765 (to its 4 digits).
    let ar = 4.0 * we.wing.span_m / (PI * we.wing.root_chord_m);
    let cl = 2.0 * PI * we.operation.alpha_deg.to_radians() * ar / (ar + 2.0);
    assert!((cl - 0.4765).abs() < 5e-5, "elliptic wing Prandtl C_L {cl}");

    let Some(Case::Wing(wh)) = preset("wing-heave") else { panic!("wing-heave is a wing") };
    let ar = 4.0 * wh.wing.span_m / (PI * wh.wing.root_chord_m);
    assert!((ar - 4.0).abs() < 1e-12, "heave wing AR {ar}");
    let h = &wh.motion.heave[0];
    let k_span = 2.0 * PI * h.frequency_hz * (0.5 * wh.wing.span_m) / wh.operation.freestream_m_s;
    assert!((k_span - 1.0).abs() < 1e-12, "span reduced frequency {k_span}");
}

/// A preset's measured references (what the page's summary shows the run beside) are the
/// ones its description quotes, and name a result entry by a path the result has.
#[test]
fn measured_references_are_the_described_ones() {
    let mut with = 0;
    for p in presets() {
        for m in p.measured {
            assert!(p.description.contains(&m.value.to_string()), "{}: {} not in its description", p.name, m.value);
            let (block, entry) = m.result.split_once('.').expect("a path block.entry");
            assert!(["mean_last_rev", "coefficients"].contains(&block) && !entry.is_empty(), "{}", m.result);
            assert!(!m.source.is_empty());
        }
        with += usize::from(!p.measured.is_empty());
    }
    assert_eq!(
        with, 7,
        "bo105-hover, apc-10x7sf, apc-10x7sf-uiuc, apc-16x8e, apc-4.2x4, knight-hefner-4b and caradonna-tung carry \
         measurements"
    );
}
