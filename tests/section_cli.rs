//! `ullt section` prints the marched time-domain response and, with `--exact`,
//! Theodorsen's closed forms; the two agree within the C fit's propagated error plus 0.2%
//! (as in section_harmonic_march), and bad arguments give a usage error (exit code 2).

use ullt::cli::run;
use ullt::section::complex::Complex;
use ullt::section::response::{closed_form, Motion};
use ullt::section::theodorsen::theodorsen;
use ullt::section::time_domain::RationalFit;

fn args(s: &str) -> Vec<String> {
    s.split_whitespace().map(String::from).collect()
}

fn rows(out: &str) -> Vec<(f64, Complex, Complex)> {
    let v: serde_json::Value = serde_json::from_str(out).unwrap();
    v["rows"]
        .as_array()
        .unwrap()
        .iter()
        .map(|r| {
            let f = |n: &str| r[n].as_f64().unwrap();
            (f("k"), Complex::new(f("cl_re"), f("cl_im")), Complex::new(f("cm_re"), f("cm_im")))
        })
        .collect()
}

#[test]
fn time_domain_agrees_with_exact() {
    for (motion, flags) in [
        (Motion::Pitch { axis: -0.5 }, "--motion pitch"),
        (Motion::Pitch { axis: 0.2 }, "--motion pitch --axis 0.2"),
        (Motion::Plunge, "--motion plunge"),
    ] {
        let td = run(&args(&format!("section {flags} --k 0.05,0.1,0.5"))).unwrap();
        let ex = run(&args(&format!("section {flags} --k 0.05,0.1,0.5 --exact"))).unwrap();
        let v: serde_json::Value = serde_json::from_str(&td).unwrap();
        assert_eq!(v["source"], "time-domain");
        assert_eq!(serde_json::from_str::<serde_json::Value>(&ex).unwrap()["source"], "exact");
        for ((k, cl_t, cm_t), (k2, cl_e, cm_e)) in rows(&td).into_iter().zip(rows(&ex)) {
            assert_eq!(k, k2);
            let (re, im) = RationalFit::jones_theodorsen().response(k);
            let dc = closed_form(motion, k, Complex::new(re, im) - theodorsen(k), Complex::default());
            assert!((cl_t - cl_e).abs() < dc.cl.abs() + 2e-3 * cl_e.abs(), "{flags} k={k}: {cl_t:?} vs {cl_e:?}");
            assert!(
                (cm_t - cm_e).abs() < 2e-3 * cm_e.abs().max(0.1 * cl_e.abs()),
                "{flags} k={k}: {cm_t:?} vs {cm_e:?}"
            );
        }
    }
}

#[test]
fn bad_arguments_are_usage_errors() {
    for bad in [
        "section --k 0.1",
        "section --motion pitch",
        "section --motion yaw --k 0.1",
        "section --motion pitch --k 0.1,abc",
        "section --motion pitch --k -1",
        "section --motion pitch --k 0.1 --axis x",
        "section --motion pitch --k 0.1 --frobnicate",
        "section --motion pitch --k",
    ] {
        let e = run(&args(bad)).unwrap_err();
        assert_eq!(e.code, 2, "{bad}");
        assert!(!e.message.contains('\n'), "one line: {}", e.message);
    }
}
