//! Steady thin-airfoil lift: the zero-lift angle of the NACA 2412 and NACA 230 mean lines
//! from thin-airfoil theory, checked against an independent evaluation of the textbook
//! integral (and the published values), and the mean-line name parser.

use std::f64::consts::PI;
use ullt::section::mean_line::MeanLine;

/// Anderson, *Fundamentals of Aerodynamics*, Eq. 4.61, in θ0 with x/c = (1 − cos θ0)/2,
/// by a plain midpoint rule with many points (independent of the library's split rule).
fn alpha_l0_textbook(line: &MeanLine) -> f64 {
    let n = 200_000;
    let h = PI / n as f64;
    let mut s = 0.0;
    for j in 0..n {
        let th0 = (j as f64 + 0.5) * h;
        let xi = -libm::cos(th0); // ξ = 2x/c − 1
        s += line.slope(xi) * (libm::cos(th0) - 1.0) * h;
    }
    -s / PI
}

#[test]
fn naca2412_zero_lift_angle() {
    let line = MeanLine::from_name("naca2412").unwrap();
    let a = line.zero_lift_angle().to_degrees();
    println!("NACA 2412 thin-airfoil alpha_L0 = {a:.4} deg");
    // Anderson, Fundamentals of Aerodynamics, §4.8 worked example: α_L0 = −2.077° (thin-airfoil theory), to its 3 decimals.
    assert!((a - (-2.077)).abs() < 1e-3);
    assert!((line.zero_lift_angle() - alpha_l0_textbook(&line)).abs() < 1e-7);
}

#[test]
fn naca230_zero_lift_angle() {
    let line = MeanLine::from_name("naca23012").unwrap();
    assert_eq!(line, MeanLine::from_name("NACA 230").unwrap());
    let a = line.zero_lift_angle().to_degrees();
    println!("NACA 230 thin-airfoil alpha_L0 = {a:.4} deg");
    // Abbott & von Doenhoff (Theory of Wing Sections, 1959) quote about −1.09° for the 230
    // mean line; their m and k1 are rounded, so allow 0.02°.
    assert!((a - (-1.09)).abs() < 0.02);
    assert!((line.zero_lift_angle() - alpha_l0_textbook(&line)).abs() < 1e-7);
}

#[test]
fn mean_line_names() {
    assert!(matches!(MeanLine::from_name("2412"), Ok(MeanLine::Naca4 { .. })));
    assert!(MeanLine::from_name("naca23112").is_err(), "reflexed");
    assert!(MeanLine::from_name("naca2012").is_err(), "camber without position");
    assert!(MeanLine::from_name("clarky").is_err());
    assert!(MeanLine::from_name("naca123456").is_err());
    // The 4-digit line's camber peaks at (p, m).
    if let Ok(l) = MeanLine::from_name("naca2412") {
        assert!((l.camber(2.0 * 0.4 - 1.0) - 0.02).abs() < 1e-15);
        assert!(l.slope(2.0 * 0.4 - 1.0).abs() < 1e-15);
    }
}

#[test]
fn kussner_schwarz_steady_lift_is_two_pi_alpha_minus_alpha_l0() {
    // Steady (k = 0) Küssner-Schwarz lift of a cambered plate at α: C_L = 2π(α − α_L0)
    // (thin-airfoil theory), α_L0 from the mean line's own quadrature; the KS matrices
    // integrate across the camber kink with a 1024-point rule: tolerance 1e-5 relative.
    use ullt::section::complex::Complex;
    use ullt::section::kussner_schwarz::{KussnerSchwarz, Shape, DEFAULT_QUADRATURE};
    for name in ["naca2412", "naca23012"] {
        let line = MeanLine::from_name(name).unwrap();
        let ks = KussnerSchwarz::new(
            &[Shape::Pitch { axis: -0.5 }, Shape::Camber(line)],
            &[Shape::Heave],
            8,
            DEFAULT_QUADRATURE,
        );
        let f = ks.frequency_response(0.0, Complex::new(1.0, 0.0), 1.0);
        let alpha = 3f64.to_radians();
        let cl = f[0][0].re * alpha + f[0][1].re * 1.0;
        let expected = 2.0 * PI * (alpha - line.zero_lift_angle());
        println!("{name}: KS steady C_L at 3 deg = {cl:.6}, 2π(α − α_L0) = {expected:.6}");
        assert!((cl - expected).abs() < 1e-5 * expected);
    }
}
