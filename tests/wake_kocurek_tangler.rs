//! Kocurek & Tangler's hover wake (`solver.prescribed_wake: "kocurek-tangler"`,
//! `wake::model::KocurekTangler`, laid by `wake::model::SemiEmpiricalShape::kocurek_tangler` over
//! Landgrebe's inboard sheet as the Maryland Free-Wake code does):
//!
//! * its coefficients against the formulas (Kocurek & Tangler, JAHS 22(1) 1977, as the
//!   Maryland Free-Wake code `prescr.f` and an unattributed Python rendering give them;
//!   RCAIDE_LEADS differs in the sign of m's exponent), written out here a second time:
//!   1e-15 relative;
//! * the plausibility of the exponent's sign: at C_T = 0.006, θ_tw = −8°, N_b = 4, the
//!   chosen `exp(+0.04 θ_tw)` gives a first-passage rate k₁ below the momentum inflow
//!   √(C_T/2) and nearer Landgrebe's k₁ than the other sign's (printed, and asserted);
//! * the rows a Kocurek-Tangler `PrescribedWake` lays (`advance`), hover and a 3 m/s climb:
//!   tip-vortex radius and depth and the sheet's depth at wake ages of 1 step to
//!   2 revolutions, before and after the first blade passage, against the formulas, 1e-12 m;
//! * the iteration with the rotor's own C_T on a shrunk `bo105-hover` (as `wake_landgrebe`):
//!   every laying's C_T is the mean C_T of the revolution before, from the run's thrust
//!   history (1e-12), the last one the result's; it does NOT settle there (drifts down:
//!   measured and printed, see the README);
//! * where the drift leads: run on, the same case's C_T falls to Kocurek & Tangler's
//!   `C_T0` (below it `k₂ = −√(C_T − C_T0)` has no descent), and the run stops there with
//!   an error that says so instead of laying a wake the formulas do not give; Landgrebe's
//!   shape stops the same way at `C_T ≤ 0` (its formulas' edge) and not above;
//! * validation: an unknown shape name is refused listing the three names; the shape on a
//!   free wake is refused, naming the field and the value.
//!
//! The kernels-vs-direct check of the shape is in `solver_kernels_equal_direct`.

mod common;
use common::*;
use glam::DVec3;
use std::f64::consts::PI;
use ullt::case::validate::parse_case;
use ullt::case::{Case, Model, PrescribedShape, WakeKind};
use ullt::wake::model::{KocurekTangler, SemiEmpirical, SemiEmpiricalShape, WakeModel, WakeShape};

/// Kocurek & Tangler's coefficients written out again: `(B, C, m, n, C_T0, k₁, k₂, Λ)`;
/// `sign` the sign of m's exponent (+1 the Maryland code's, −1 RCAIDE_LEADS').
fn formulas(ct: f64, tw: f64, nb: f64, sign: f64) -> [f64; 8] {
    let b = -0.000729 * tw;
    let c = -2.3 + 0.206 * tw;
    let m = 1.0 - 0.25 * (sign * 0.04 * tw).exp();
    let n = 0.5 - 0.0172 * tw;
    let ct0 = nb.powf(n) * (-b / c).powf(1.0 / m);
    let k1 = b + c * (ct / nb.powf(n)).powf(m);
    let k2 = -(ct - ct0).sqrt();
    [b, c, m, n, ct0, k1, k2, 4.0 * ct.sqrt()]
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-15 * b.abs().max(1e-300) + f64::MIN_POSITIVE
}

#[test]
fn coefficients_are_the_formulas() {
    for (ct, tw, nb) in [(0.005, -8.0, 4u32), (0.006, -8.0, 4), (0.008, -16.0, 3), (0.004, -4.0, 2), (0.007, 0.0, 5)] {
        let kt = KocurekTangler::new(ct, tw, nb);
        let [b, c, m, n, ct0, k1, k2, lambda] = formulas(ct, tw, nb as f64, 1.0);
        let got = [kt.b, kt.c, kt.m, kt.n, kt.ct0, kt.k1, kt.k2, kt.lambda];
        for (name, (g, w)) in
            ["B", "C", "m", "n", "C_T0", "k1", "k2", "Λ"].iter().zip(got.iter().zip([b, c, m, n, ct0, k1, k2, lambda]))
        {
            assert!(close(*g, w), "C_T {ct} θ_tw {tw} N_b {nb}: {name} {g:e} vs {w:e}");
        }
        assert_eq!(kt.a, 0.78);
        // C_T0 is where k1 vanishes (zero twist: B = 0, C_T0 = 0).
        let k1_at_ct0 = KocurekTangler::new(ct0, tw, nb).k1;
        assert!(k1_at_ct0.abs() < 1e-15, "k1(C_T0) = {k1_at_ct0:e}");
        // The geometry: Kocurek & Tangler's tip vortex, Landgrebe's sheet.
        let g = SemiEmpiricalShape::kocurek_tangler(ct, tw, nb, 2.0, DVec3::Z, 7);
        let l = SemiEmpiricalShape::landgrebe(ct, 0.077, tw, nb, 2.0, DVec3::Z, 7);
        assert_eq!((g.a, g.lambda, g.k1, g.k2), (kt.a, kt.lambda, kt.k1, kt.k2));
        assert_eq!((g.kappa1, g.kappa2, g.tip_from, g.blades, g.radius), (l.kappa1, l.kappa2, 7, nb, 2.0));
        // Two rates, continuous at the first blade passage 2π/N_b.
        let p = 2.0 * PI / nb as f64;
        assert!(close(g.tip_depth(0.5 * p), k1 * 0.5 * p));
        assert!(close(g.tip_depth(p + 1.0), k1 * p + k2));
    }
    // Where the formulas leave the reals: no thrust, C_T below C_T0, positive twist.
    let z = KocurekTangler::new(-1e-3, -8.0, 4);
    assert_eq!((z.k1, z.k2, z.lambda), (-0.000729 * -8.0, 0.0, 0.0));
    let below = KocurekTangler::new(0.5 * z.ct0, -8.0, 4);
    assert_eq!(below.k2, 0.0);
    let positive = KocurekTangler::new(0.005, 5.0, 4);
    assert_eq!(positive.ct0, 0.0);
    assert!(close(positive.k2, -(0.005f64).sqrt()));
    assert!(positive.k1.is_finite() && positive.k1 < 0.0);
}

#[test]
fn the_exponents_sign_is_the_plausible_one() {
    // C_T = 0.006, θ_tw = −8°, N_b = 4 (σ = 0.077 for Landgrebe's k1).
    let (ct, tw) = (0.006, -8.0);
    let plus = formulas(ct, tw, 4.0, 1.0);
    let minus = formulas(ct, tw, 4.0, -1.0);
    let inflow = (ct / 2.0f64).sqrt();
    let l = SemiEmpiricalShape::landgrebe(ct, 0.077, tw, 4, 1.0, DVec3::Z, 0);
    println!(
        "C_T {ct}, θ_tw {tw}°, N_b 4: exp(+0.04θ): m {:.4} C_T0 {:.5} k1 {:.4} k2 {:.4} | exp(−0.04θ): m {:.4} C_T0 {:.5} k1 {:.4} k2 {:.4} | momentum inflow √(C_T/2) {:.4} | Landgrebe (σ 0.077) k1 {:.4} k2 {:.4}",
        plus[2], plus[4], plus[5], plus[6], minus[2], minus[4], minus[5], minus[6], inflow, l.k1, l.k2
    );
    // The shipped coefficients are the + sign's.
    assert!(close(KocurekTangler::new(ct, tw, 4).k1, plus[5]));
    // A tip vortex that sinks before the first blade passage more slowly than the disk's
    // mean inflow (as Landgrebe's does) is the + sign's; the − sign's sinks faster.
    assert!(-plus[5] < inflow && -minus[5] > inflow && -l.k1 < inflow, "{} {} {inflow}", plus[5], minus[5]);
    assert!((plus[5] - l.k1).abs() < (minus[5] - l.k1).abs());
}

fn laid_rows_check(v_climb: f64) {
    let laid = LaidWake::new(SemiEmpirical::KocurekTangler, v_climb);
    let ct = laid.ct_start;
    assert!((laid.wake.shape_thrust_coefficients()[0] - ct).abs() < 1e-15);
    let WakeShape::SemiEmpirical(l) = laid.wake.rigid().unwrap().shape else { panic!("a semi-empirical shape") };
    assert_eq!(l.tip_from, LaidWake::TIP_FROM);
    let [_, _, _, _, _, k1, k2, lambda] = formulas(ct, LaidWake::TWIST_DEG, 4.0, 1.0);
    let root = (ct / 2.0).sqrt();
    let worst = laid.worst_gap(0.78, lambda, [k1, k2], [-2.2 * root, -2.7 * root], 1e-12);
    assert!(worst < 1e-12, "V∞ {v_climb}: laid rows differ from the formulas by {worst:e} m");
    println!("Kocurek-Tangler rows vs formulas, V∞ {v_climb} m/s (C_T {ct:.4}): largest gap {worst:.1e} m");
}

#[test]
fn laid_rows_follow_the_formulas_in_hover() {
    laid_rows_check(0.0);
}

#[test]
fn laid_rows_follow_the_formulas_in_a_climb() {
    laid_rows_check(3.0);
}

#[test]
fn the_shape_is_laid_from_the_rotors_own_thrust() {
    // Shrunk bo105-hover, 40 revolutions (36 steps each): every laying's C_T comes from
    // the run's own thrust history, the revolution means F_n: the first two layings are
    // F_0, F_1; from the third on the secant step on F(C) − C over the last two layings,
    // its slope held within [-1, 0.75], plain where the last two layings are within 0.1%,
    // and kept inside the bracket of the fixed point once there is one (its other end at
    // most three layings back), bisecting it where the step would leave it
    // (`wake::model::next_laid_ct`, written out again here: 1e-12 relative); a step that
    // moves the laying by no more than `HELD` of it keeps the laying (the wake not laid
    // again). The march from the estimate (`run_rotor_estimated`): a run started at its
    // solved steady state has nothing to iterate.
    let Case::Rotor(case) = small_shaped_hover("kocurek-tangler") else { unreachable!() };
    let r = run_rotor_estimated(&case, Model::Usll);
    let cts = r.wake_shape_ct.as_deref().expect("a Kocurek-Tangler run reports its C_T");
    assert_eq!(cts.len(), 41);
    let rotor = ullt::driver::setup::rotor(&case).unwrap();
    let q = rotor.rho * rotor.disk_area() * (rotor.omega * rotor.radius).powi(2);
    assert_eq!(r.thrust_n.len(), 40 * 36);
    let means: Vec<f64> = r.thrust_n.chunks(36).map(|rev| rev.iter().sum::<f64>() / 36.0 / q).collect();
    let mut bisected = 0;
    for n in 1..=40 {
        let f = means[n - 1];
        let plain = n < 3 || (cts[n - 1] - cts[n - 2]).abs() < 1e-3 * cts[n - 1].abs();
        let step = if plain {
            f
        } else {
            let slope = ((f - means[n - 2]) / (cts[n - 1] - cts[n - 2])).clamp(-1.0, 0.75);
            cts[n - 1] + (f - cts[n - 1]) / (1.0 - slope)
        };
        // The step inside the bracket of the last laying and the latest earlier one (from
        // the second on, at most three layings back) whose F − C has the other sign, or
        // its midpoint.
        let g = |i: usize| means[i] - cts[i];
        let oldest = n.saturating_sub(4).max(1);
        let other = (oldest..n - 1).rev().find(|&i| n >= 3 && g(i) * g(n - 1) < 0.0);
        let want = match other {
            Some(i) => {
                let (lo, hi) = (cts[i].min(cts[n - 1]), cts[i].max(cts[n - 1]));
                let margin = 1e-3 * (hi - lo);
                if step > lo + margin && step < hi - margin {
                    step
                } else {
                    0.5 * (cts[i] + cts[n - 1])
                }
            }
            None => step,
        };
        bisected += usize::from(want != step);
        let want =
            if (want - cts[n - 1]).abs() <= ullt::wake::model::HELD * cts[n - 1].abs() { cts[n - 1] } else { want };
        assert!((cts[n] - want).abs() <= 1e-12 * want.abs(), "laying {n}: C_T {} vs {want}", cts[n]);
    }
    // Kocurek & Tangler's shape now has a fixed point on bo105-hover (it drifted down to
    // C_T0 and stopped while the split followed the peak of the circulation): the laid
    // C_T settles to the revolution means.
    println!("bisections: {bisected}");
    let n = cts.len();
    let last_change = (cts[n - 1] - cts[n - 2]).abs() / cts[n - 1];
    println!(
        "C_T laid: start {:.5}, rev 1 {:.5}, rev 10 {:.5}, rev 40 {:.5}; last change {last_change:.2e}",
        cts[0],
        cts[1],
        cts[10],
        cts[n - 1]
    );
    assert!(last_change < 1e-3, "C_T still moves {last_change:e} per revolution");
    assert!((cts[n - 1] - means[39]).abs() < 1e-3 * means[39], "laid {} vs returned {}", cts[n - 1], means[39]);
}

#[test]
fn the_run_stops_where_the_iteration_leaves_the_formulas() {
    // At 0° collective the shrunk bo105-hover's first revolution returns a C_T under
    // Kocurek & Tangler's C_T0 (≈ 0.00084 for its twist and blades): the run stops there,
    // naming C_T0, rather than laying a wake that does not descend.
    let Case::Rotor(mut case) = small_shaped_hover("kocurek-tangler") else { unreachable!() };
    case.operation.collective_deg = Some(0.0);
    let mut sim = ullt::driver::Simulation::new(&Case::Rotor(case.clone()), Model::Usll).unwrap();
    let err = sim.run().expect_err("the first revolution's C_T is under C_T0");
    let laid = ullt::driver::setup::landgrebe_rotor(&case, &ullt::driver::setup::rotor(&case).unwrap());
    let ct0 = KocurekTangler::new(0.0, laid.twist_deg, laid.blades).ct0;
    println!("stopped: {err}");
    assert!(err.message.contains("left its range") && err.message.contains(&format!("{ct0:.5}")), "{err}");
    assert!(err.message.contains("revolution 1"), "{err}");
    // Landgrebe's edge is C_T = 0.
    let rotor = laid;
    assert!(SemiEmpirical::Landgrebe.check(1e-6, 1e-6, &rotor, 3).is_ok());
    assert!(SemiEmpirical::Landgrebe.check(0.0, 0.001, &rotor, 3).unwrap_err().contains("revolution 3"));
    assert!(SemiEmpirical::KocurekTangler.check(1.01 * ct0, 1.01 * ct0, &rotor, 3).is_ok());
    assert!(SemiEmpirical::KocurekTangler.check(0.99 * ct0, ct0, &rotor, 3).is_err());
    // The error names the laid C_T, its C_T/σ and the formulas' first-passage depth of the
    // previous blade's tip vortex in chords, 2|k₁|/σ (k₁ = −0.25(C_T/σ + 0.001 θ_tw) for
    // Landgrebe's), written out again here.
    let laid_ct = 0.001;
    let text = SemiEmpirical::Landgrebe.check(-0.0001, laid_ct, &rotor, 4).unwrap_err();
    let k1 = -0.25 * (laid_ct / rotor.solidity + 0.001 * rotor.twist_deg);
    let depth = -2.0 * k1 / rotor.solidity;
    assert!(depth > 0.0);
    println!("{text}");
    assert!(text.contains(&format!("laid at C_T {laid_ct:.5}")), "{text}");
    assert!(text.contains(&format!("C_T/solidity {:.4}", laid_ct / rotor.solidity)), "{text}");
    assert!(text.contains(&format!("{depth:.2} chords under the disk")), "{text}");
    assert_eq!(text.contains("closer than a lifting line resolves"), depth < 0.5, "{text}");
}

#[test]
fn validation_names_the_choices() {
    let json = serde_json::to_string(&Case::Rotor(rotor_preset("bo105-hover")))
        .unwrap()
        .replace("\"wake\":\"prescribed\"", "\"wake\":\"prescribed\",\"prescribed_wake\":\"kocurek_tangler\"");
    let errors = parse_case(&json).expect_err("refused");
    let text = errors.iter().map(|e| e.to_string()).collect::<Vec<_>>().join("\n");
    assert!(
        text.contains("prescribed_wake") && ["helix", "landgrebe", "kocurek-tangler"].iter().all(|n| text.contains(n)),
        "{text}"
    );
    // The right name parses.
    let ok = json.replace("kocurek_tangler", "kocurek-tangler");
    assert!(parse_case(&ok).is_ok());
    // On a free wake it is refused, naming the field and the value.
    let mut rotor = rotor_preset("bo105-hover");
    rotor.solver.prescribed_wake = Some(PrescribedShape::new("kocurek-tangler"));
    rotor.solver.wake = WakeKind::Free;
    let errors = parse_case(&serde_json::to_string(&Case::Rotor(rotor)).unwrap()).expect_err("refused");
    assert!(
        errors.iter().any(|e| e.field == "solver.prescribed_wake"
            && e.value == "\"kocurek-tangler\""
            && e.message.contains("free")),
        "{errors:?}"
    );
}
