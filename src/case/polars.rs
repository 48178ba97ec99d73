//! Shipped airfoil polars, selectable by name in a case (`rotor.airfoil.polar_name`;
//! `ullt polars` lists them). Each table is `[α_deg, c_l, c_d]`, α to the chord line,
//! strictly increasing, copied from its source as written (no smoothing, no refit).
//!
//! * `naca0012-xflr5-re1e6`, `naca4412-xflr5-re5e5`, `clarky-xflr5-re5e5`: **computed**
//!   polars, XFLR5 v6.61 (XFOIL's method) at M = 0, free transition (`xtrf` = 1), from the
//!   files `webgui/airfoil_polars/{naca0012_Ncrit=6/NACA 0012_T1_Re1.000_M0.00_N6.0.txt,
//!   naca4412_Ncrit=6/NACA 4412_T1_Re0.500_M0.00_N6.0.txt, clark_y_Ncrit=7/CLARK Y
//!   AIRFOIL_T1_Re0.500_M0.00_N7.0.txt}` of github.com/pavanandrea/qprop.c (MIT licence,
//!   © 2025 Andrea Pavan; commit 242decd), columns alpha, CL, CD; the α at which XFOIL did
//!   not converge are missing in the files and here. They end at 15° (the 0012's c_l is
//!   still rising there, the 4412's and the Clark Y's have flattened), so beyond 15° the
//!   end row is held: they show the approach to c_l,max, not the drop after it.
//! * `naca23012-tr824-re3e6`: **measured**, NACA 23012 at R = 3 × 10⁶, smooth, Abbott, von
//!   Doenhoff & Stivers, *Summary of Airfoil Data*, NACA Report 824 (1945), p. 146, in the
//!   public-domain digitization by G. P. D. Siemens (1994), file `146.ALL`, section
//!   "Alpha, Cl, Cd(interpolated)", data set 1 (as distributed in
//!   github.com/enritoomey/Perfiles2D, `TR824-Digitized/`), sorted by α: c_l,max = 1.611 at
//!   16.2°, then the 23012's abrupt stall to 1.11 at 16.7°. The report measured no drag
//!   past c_l,max (the drag curve stops at c_l = 1.506, `c_d` = 0.021573): from 16.2° on,
//!   `c_d` is held at that last measured value, an **underestimate** of the separated
//!   drag, stated rather than invented. (Siemens' column interpolates the attached-flow drag
//!   curve at the post-stall c_l, 0.009, which is wrong there.) Its drag below stall is
//!   Siemens' interpolation of the same report's c_l–c_d curve, the one the presets use
//!   as `NACA_23012_DRAG_RE_3E6`.
//!
//! ## Polar sets (polars by Reynolds number, `polar_name` too)
//!
//! * `naca4412-xflr5-ncrit6` (Re 3 × 10⁴ … 5 × 10⁵, 10 polars), `clarky-xflr5-ncrit7`
//!   (Re 3 × 10⁴ … 5 × 10⁵, 10 polars), `e63-xflr5-ncrit6` (Re 3 × 10⁴ … 3 × 10⁶, 12 polars):
//!   **computed**, XFLR5 v6.61 at M = 0, free transition, every file of
//!   `webgui/airfoil_polars/{naca4412_Ncrit=6, clark_y_Ncrit=7, eppler_e63_Ncrit=6}/` of
//!   github.com/pavanandrea/qprop.c (MIT licence, © 2025 Andrea Pavan; commit 242decd), the
//!   sets that repository's validation runs on the APC propellers with. The files are
//!   shipped verbatim in `tests/data/polars/<set>/` and read at run time by the one polar
//!   file reader ([`super::polar_file::parse_polar`]), so the rows, Reynolds and Mach numbers
//!   are the files' own. Each section takes the polar at its own Reynolds number
//!   (`section::polar::PolarSet`).

/// A shipped polar.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShippedPolar {
    /// The name a case gives in `polar_name`.
    pub name: &'static str,
    /// One line: airfoil, Reynolds number, measured or computed, and the source.
    pub description: &'static str,
    /// `[α_deg, c_l, c_d]` rows.
    pub rows: &'static [[f64; 3]],
}

/// Every shipped polar.
pub fn shipped_polars() -> [ShippedPolar; 4] {
    [
        ShippedPolar {
            name: "naca0012-xflr5-re1e6",
            description: "NACA 0012, Re 1e6, M 0, Ncrit 6: computed (XFLR5 v6.61), -15..15 deg; qprop.c (MIT)",
            rows: &NACA_0012_XFLR5_RE_1E6,
        },
        ShippedPolar {
            name: "naca4412-xflr5-re5e5",
            description: "NACA 4412, Re 5e5, M 0, Ncrit 6: computed (XFLR5 v6.61), -15..15 deg; qprop.c (MIT)",
            rows: &NACA_4412_XFLR5_RE_5E5,
        },
        ShippedPolar {
            name: "clarky-xflr5-re5e5",
            description: "Clark Y, Re 5e5, M 0, Ncrit 7: computed (XFLR5 v6.61), -11..15 deg; qprop.c (MIT)",
            rows: &CLARK_Y_XFLR5_RE_5E5,
        },
        ShippedPolar {
            name: "naca23012-tr824-re3e6",
            description: "NACA 23012, Re 3e6, smooth: measured (NACA Report 824, Siemens' digitization), \
                          stall at 16.2 deg; drag held past c_l,max",
            rows: &NACA_23012_TR824_RE_3E6,
        },
    ]
}

/// A shipped polar set: one airfoil's polar files at several Reynolds numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShippedPolarSet {
    /// The name a case gives in `polar_name`.
    pub name: &'static str,
    /// One line: airfoil, Reynolds numbers, Ncrit, computed, and the source.
    pub description: &'static str,
    /// `(file name, file text)`, verbatim.
    pub files: &'static [(&'static str, &'static str)],
}

impl ShippedPolarSet {
    /// Every file read by the polar file reader, as the case's `polars_by_reynolds` (the
    /// Reynolds and Mach numbers from each file's header), in file order.
    pub fn polars(&self) -> Vec<super::ReynoldsPolar> {
        self.files
            .iter()
            .map(|(name, text)| {
                let p = super::polar_file::parse_polar(text)
                    .unwrap_or_else(|e| panic!("shipped polar file {name} does not read: {e}"));
                super::ReynoldsPolar {
                    reynolds: p.reynolds.unwrap_or_else(|| panic!("shipped polar file {name} gives no Re")),
                    mach: p.mach.unwrap_or(0.0),
                    polar_alpha_deg_cl_cd: p.polar_alpha_deg_cl_cd,
                }
            })
            .collect()
    }
}

/// Every shipped polar set.
pub fn shipped_polar_sets() -> [ShippedPolarSet; 3] {
    [
        ShippedPolarSet {
            name: "naca4412-xflr5-ncrit6",
            description: "NACA 4412, Re 3e4..5e5 (10 polars), M 0, Ncrit 6: computed (XFLR5 v6.61), -15..15 deg; \
                          qprop.c (MIT)",
            files: &NACA_4412_XFLR5_NCRIT_6_FILES,
        },
        ShippedPolarSet {
            name: "clarky-xflr5-ncrit7",
            description: "Clark Y, Re 3e4..5e5 (10 polars), M 0, Ncrit 7: computed (XFLR5 v6.61); qprop.c (MIT)",
            files: &CLARK_Y_XFLR5_NCRIT_7_FILES,
        },
        ShippedPolarSet {
            name: "e63-xflr5-ncrit6",
            description: "Eppler E63, Re 3e4..3e6 (12 polars), M 0, Ncrit 6: computed (XFLR5 v6.61); qprop.c (MIT)",
            files: &E63_XFLR5_NCRIT_6_FILES,
        },
    ]
}

/// The shipped polar set called `name`.
pub fn shipped_polar_set(name: &str) -> Option<ShippedPolarSet> {
    shipped_polar_sets().into_iter().find(|p| p.name == name)
}

/// Every name `polar_name` takes: the shipped polars, then the shipped sets.
pub fn shipped_polar_names() -> Vec<&'static str> {
    shipped_polars().iter().map(|p| p.name).chain(shipped_polar_sets().iter().map(|p| p.name)).collect()
}

/// The files of `tests/data/polars/naca4412_Ncrit=6/`, verbatim (module docs), by file name.
pub const NACA_4412_XFLR5_NCRIT_6_FILES: [(&str, &str); 10] = [
    (
        "NACA 4412_T1_Re0.030_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.030_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.040_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.040_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.060_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.060_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.080_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.080_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.100_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.100_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.130_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.130_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.160_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.160_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.200_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.200_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.300_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.300_M0.00_N6.0.txt"),
    ),
    (
        "NACA 4412_T1_Re0.500_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/naca4412_Ncrit=6/NACA 4412_T1_Re0.500_M0.00_N6.0.txt"),
    ),
];
/// The files of `tests/data/polars/clark_y_Ncrit=7/`, verbatim (module docs), by file name.
pub const CLARK_Y_XFLR5_NCRIT_7_FILES: [(&str, &str); 10] = [
    (
        "CLARK Y AIRFOIL_T1_Re0.030_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.030_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.040_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.040_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.060_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.060_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.080_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.080_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.100_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.100_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.130_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.130_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.160_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.160_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.200_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.200_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.300_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.300_M0.00_N7.0.txt"),
    ),
    (
        "CLARK Y AIRFOIL_T1_Re0.500_M0.00_N7.0.txt",
        include_str!("../../tests/data/polars/clark_y_Ncrit=7/CLARK Y AIRFOIL_T1_Re0.500_M0.00_N7.0.txt"),
    ),
];
/// The files of `tests/data/polars/eppler_e63_Ncrit=6/`, verbatim (module docs), by file name.
pub const E63_XFLR5_NCRIT_6_FILES: [(&str, &str); 12] = [
    (
        "E63_T1_Re0.030_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.030_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.040_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.040_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.060_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.060_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.080_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.080_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.100_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.100_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.130_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.130_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.160_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.160_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.200_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.200_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.300_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.300_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re0.500_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re0.500_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re1.000_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re1.000_M0.00_N6.0.txt"),
    ),
    (
        "E63_T1_Re3.000_M0.00_N6.0.txt",
        include_str!("../../tests/data/polars/eppler_e63_Ncrit=6/E63_T1_Re3.000_M0.00_N6.0.txt"),
    ),
];

/// The shipped polar called `name`.
pub fn shipped_polar(name: &str) -> Option<ShippedPolar> {
    shipped_polars().into_iter().find(|p| p.name == name)
}

/// NACA 0012, Re 1 × 10⁶, Ncrit 6, computed (XFLR5): `[α_deg, c_l, c_d]` (module docs).
pub const NACA_0012_XFLR5_RE_1E6: [[f64; 3]; 57] = [
    [-15.000, -1.4220, 0.02806],
    [-14.500, -1.4078, 0.02545],
    [-14.000, -1.3870, 0.02356],
    [-13.500, -1.3622, 0.02207],
    [-13.000, -1.3300, 0.02082],
    [-12.500, -1.2944, 0.01953],
    [-12.000, -1.2562, 0.01830],
    [-11.500, -1.2145, 0.01730],
    [-11.000, -1.1707, 0.01643],
    [-10.500, -1.1279, 0.01544],
    [-10.000, -1.0831, 0.01469],
    [-9.500, -1.0395, 0.01392],
    [-9.000, -0.9959, 0.01328],
    [-8.500, -0.9532, 0.01263],
    [-8.000, -0.9106, 0.01207],
    [-7.500, -0.8512, 0.01146],
    [-7.000, -0.7863, 0.01087],
    [-6.500, -0.7213, 0.01030],
    [-6.000, -0.6568, 0.00974],
    [-5.000, -0.5364, 0.00870],
    [-4.500, -0.4815, 0.00821],
    [-4.000, -0.4288, 0.00776],
    [-3.500, -0.3764, 0.00737],
    [-3.000, -0.3237, 0.00703],
    [-2.000, -0.2170, 0.00656],
    [-1.500, -0.1631, 0.00642],
    [-1.000, -0.1089, 0.00632],
    [-0.500, -0.0545, 0.00627],
    [0.000, 0.0000, 0.00624],
    [0.500, 0.0545, 0.00627],
    [1.000, 0.1089, 0.00632],
    [1.500, 0.1631, 0.00642],
    [2.000, 0.2170, 0.00656],
    [3.000, 0.3237, 0.00703],
    [3.500, 0.3764, 0.00737],
    [4.000, 0.4288, 0.00776],
    [4.500, 0.4815, 0.00821],
    [5.000, 0.5364, 0.00870],
    [6.000, 0.6568, 0.00974],
    [6.500, 0.7213, 0.01030],
    [7.000, 0.7863, 0.01087],
    [7.500, 0.8512, 0.01146],
    [8.000, 0.9105, 0.01207],
    [8.500, 0.9531, 0.01263],
    [9.000, 0.9959, 0.01328],
    [9.500, 1.0395, 0.01392],
    [10.000, 1.0831, 0.01469],
    [10.500, 1.1280, 0.01544],
    [11.000, 1.1708, 0.01643],
    [11.500, 1.2146, 0.01730],
    [12.000, 1.2564, 0.01830],
    [12.500, 1.2946, 0.01953],
    [13.000, 1.3303, 0.02082],
    [13.500, 1.3627, 0.02207],
    [14.000, 1.3876, 0.02356],
    [14.500, 1.4085, 0.02545],
    [15.000, 1.4229, 0.02806],
];
/// NACA 4412, Re 5 × 10⁵, Ncrit 6, computed (XFLR5): `[α_deg, c_l, c_d]` (module docs).
pub const NACA_4412_XFLR5_RE_5E5: [[f64; 3]; 55] = [
    [-15.000, -0.4257, 0.16433],
    [-12.500, -0.8850, 0.03630],
    [-12.000, -0.8432, 0.03101],
    [-11.500, -0.7949, 0.02724],
    [-11.000, -0.7431, 0.02417],
    [-10.500, -0.6876, 0.02163],
    [-10.000, -0.6272, 0.01990],
    [-9.500, -0.5709, 0.01833],
    [-9.000, -0.5153, 0.01688],
    [-8.500, -0.4607, 0.01563],
    [-8.000, -0.4060, 0.01469],
    [-7.500, -0.3524, 0.01368],
    [-7.000, -0.2993, 0.01292],
    [-6.500, -0.2455, 0.01219],
    [-6.000, -0.1910, 0.01156],
    [-5.500, -0.1362, 0.01102],
    [-5.000, -0.0813, 0.01056],
    [-4.500, -0.0262, 0.01016],
    [-4.000, 0.0291, 0.00982],
    [-3.500, 0.0842, 0.00954],
    [-3.000, 0.1393, 0.00929],
    [-2.500, 0.1943, 0.00910],
    [-1.500, 0.3038, 0.00882],
    [-1.000, 0.3583, 0.00873],
    [-0.500, 0.4125, 0.00865],
    [0.000, 0.4662, 0.00851],
    [0.500, 0.5179, 0.00801],
    [1.000, 0.5628, 0.00754],
    [1.500, 0.6347, 0.00761],
    [2.000, 0.6872, 0.00787],
    [2.500, 0.7399, 0.00815],
    [3.000, 0.7930, 0.00842],
    [3.500, 0.8461, 0.00871],
    [4.000, 0.8991, 0.00900],
    [4.500, 0.9518, 0.00932],
    [5.000, 1.0039, 0.00965],
    [5.500, 1.0546, 0.01006],
    [6.000, 1.1044, 0.01049],
    [6.500, 1.1521, 0.01105],
    [7.000, 1.1970, 0.01180],
    [7.500, 1.2381, 0.01279],
    [8.000, 1.2743, 0.01406],
    [8.500, 1.3059, 0.01554],
    [9.000, 1.3325, 0.01700],
    [10.000, 1.3852, 0.02003],
    [10.500, 1.4104, 0.02168],
    [11.000, 1.4339, 0.02353],
    [11.500, 1.4554, 0.02563],
    [12.000, 1.4751, 0.02800],
    [12.500, 1.4921, 0.03075],
    [13.000, 1.5035, 0.03417],
    [13.500, 1.5162, 0.03770],
    [14.000, 1.5222, 0.04212],
    [14.500, 1.5263, 0.04701],
    [15.000, 1.5299, 0.05227],
];
/// Clark Y, Re 5 × 10⁵, Ncrit 7, computed (XFLR5): `[α_deg, c_l, c_d]` (module docs).
pub const CLARK_Y_XFLR5_RE_5E5: [[f64; 3]; 53] = [
    [-11.000, -0.6887, 0.04642],
    [-10.500, -0.7307, 0.03215],
    [-10.000, -0.6717, 0.03037],
    [-9.500, -0.6174, 0.02754],
    [-9.000, -0.5667, 0.02377],
    [-8.500, -0.5103, 0.02140],
    [-8.000, -0.4555, 0.01973],
    [-7.500, -0.4042, 0.01805],
    [-7.000, -0.3537, 0.01652],
    [-6.500, -0.3042, 0.01478],
    [-6.000, -0.2525, 0.01377],
    [-5.500, -0.2002, 0.01283],
    [-5.000, -0.1472, 0.01206],
    [-4.500, -0.0950, 0.01121],
    [-4.000, -0.0417, 0.01063],
    [-3.500, 0.0121, 0.01020],
    [-3.000, 0.0661, 0.00977],
    [-2.500, 0.1204, 0.00944],
    [-2.000, 0.1742, 0.00908],
    [-1.500, 0.2276, 0.00868],
    [-1.000, 0.2813, 0.00835],
    [-0.500, 0.3345, 0.00800],
    [0.000, 0.3843, 0.00736],
    [0.500, 0.4278, 0.00673],
    [1.000, 0.5091, 0.00686],
    [1.500, 0.5881, 0.00705],
    [2.000, 0.6367, 0.00727],
    [2.500, 0.6845, 0.00756],
    [3.000, 0.7318, 0.00790],
    [3.500, 0.7785, 0.00832],
    [4.000, 0.8244, 0.00885],
    [4.500, 0.8698, 0.00949],
    [5.000, 0.9170, 0.01006],
    [5.500, 0.9658, 0.01055],
    [6.000, 1.0147, 0.01103],
    [6.500, 1.0637, 0.01150],
    [7.000, 1.1125, 0.01197],
    [7.500, 1.1598, 0.01253],
    [8.000, 1.2037, 0.01328],
    [8.500, 1.2404, 0.01452],
    [9.000, 1.2745, 0.01587],
    [9.500, 1.3061, 0.01712],
    [10.000, 1.3380, 0.01834],
    [10.500, 1.3669, 0.01976],
    [11.000, 1.3755, 0.02258],
    [11.500, 1.3925, 0.02500],
    [12.000, 1.4114, 0.02743],
    [12.500, 1.4232, 0.03060],
    [13.000, 1.4349, 0.03401],
    [13.500, 1.4394, 0.03834],
    [14.000, 1.4305, 0.04439],
    [14.500, 1.4314, 0.04985],
    [15.000, 1.4257, 0.05651],
];
/// NACA 23012, Re 3 × 10⁶, measured (NACA Report 824): `[α_deg, c_l, c_d]`, drag held from
/// 16.2° on (module docs).
pub const NACA_23012_TR824_RE_3E6: [[f64; 3]; 15] = [
    [-9.910110, -0.963758, 0.01437259],
    [-8.173400, -0.717432, 0.01091231],
    [-6.210240, -0.515059, 0.00906067],
    [-4.247050, -0.304520, 0.00821184],
    [-0.255758, 0.118247, 0.00654199],
    [2.159240, 0.301145, 0.00669521],
    [4.090740, 0.518265, 0.00703708],
    [6.151140, 0.759890, 0.00788955],
    [9.982940, 1.168120, 0.01227092],
    [14.298600, 1.499680, 0.02128925],
    [16.230900, 1.610770, 0.021573],
    [16.681600, 1.111330, 0.021573],
    [17.228800, 1.010210, 0.021573],
    [18.355400, 0.985798, 0.021573],
    [20.286400, 0.953285, 0.021573],
];
