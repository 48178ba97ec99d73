//! The case's section airfoil. In code it is [`Airfoil`], an enum that holds exactly one
//! valid choice: linear lift with a camber ([`Camber`]: a zero-lift angle or a mean line)
//! and a drag ([`Drag`]: the polynomial or the `c_l`–`c_d` table), or an airfoil polar
//! ([`PolarSource`]: a table or a shipped one by name) that gives the zero-lift angle, the
//! static lift and the drag alike. In the file it is the flat object [`AirfoilFile`],
//! field for field as it has always been written; reading one turns it into the enum, and
//! a contradictory combination (a polar beside a mean line, a drag table beside a
//! non-zero `cd0`) cannot be read: its error names the member at fault (``field `cd0`: …``,
//! which the case parser puts on `rotor.airfoil.cd0` with the value as written), says why
//! and lists the other members in conflict. Writing one gives back the flat object, the
//! fields the choice does not use at their defaults (0, or absent), so a case reads back
//! and writes out the same.

use serde::de::value::{MapAccessDeserializer, SeqAccessDeserializer};
use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer, Serialize};
use std::fmt;

/// A section airfoil (the same all along the blade).
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(into = "AirfoilFile")]
pub enum Airfoil {
    /// Linear lift `a₀ (α − α_L0)`, measured from `camber`'s zero-lift angle, and `drag`.
    Linear {
        /// Lift-curve slope (1/rad); 2π is thin-airfoil theory.
        lift_slope_per_rad: f64,
        camber: Camber,
        drag: Drag,
    },
    /// An airfoil polar: every model takes its static lift and drag from it (stall
    /// included), the linear theory measured from the polar's own zero-lift angle.
    Polar {
        /// The linear unsteady theory's slope (1/rad), which the polar's secant ratio scales.
        lift_slope_per_rad: f64,
        polar: PolarSource,
    },
}

/// Where the linear lift is measured from.
#[derive(Clone, Debug, PartialEq)]
pub enum Camber {
    /// A plain zero-lift angle (deg), `zero_lift_angle_deg` (0: a symmetric section).
    ZeroLiftAngleDeg(f64),
    /// An analytic NACA mean line by name, `mean_line` (`"naca230"`, `"naca2412"`): its
    /// camber enters the downwash and sets the zero-lift angle.
    MeanLine(String),
}

/// The profile drag of a linear airfoil.
#[derive(Clone, Debug, PartialEq)]
pub enum Drag {
    /// `cd = cd0 + cd1 α + cd2 α²`, α the section angle of attack (rad).
    Polynomial { cd0: f64, cd1_per_rad: f64, cd2_per_rad2: f64 },
    /// `drag_table_cl_cd`: rows `[c_l, c_d]`, looked up at the quasi-steady `a₀ (α − α_L0)`.
    TableClCd(Vec<[f64; 2]>),
}

/// An airfoil polar.
#[derive(Clone, Debug, PartialEq)]
pub enum PolarSource {
    /// `polar_alpha_deg_cl_cd`: rows `[α_deg, c_l, c_d]`.
    Table(Vec<[f64; 3]>),
    /// `polar_name`: a shipped polar or polar set (`ullt polars` lists them).
    Shipped(String),
    /// `polars_by_reynolds`: one airfoil's polars at several Reynolds (and Mach) numbers;
    /// each section takes the polar at its own (`section::polar::PolarSet`).
    ByReynolds(Vec<ReynoldsPolar>),
}

/// One polar of `polars_by_reynolds`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReynoldsPolar {
    /// The Reynolds number the polar was computed or measured at.
    pub reynolds: f64,
    /// Its Mach number (default 0: incompressible). Polars at M > 0 hold compressibility
    /// already: the case's `solver.compressibility` must then be off.
    #[serde(default)]
    pub mach: f64,
    /// Rows `[α_deg, c_l, c_d]`, as `polar_alpha_deg_cl_cd`.
    pub polar_alpha_deg_cl_cd: Vec<[f64; 3]>,
}

impl Airfoil {
    /// The lift-curve slope (1/rad) of either kind.
    pub fn lift_slope_per_rad(&self) -> f64 {
        match self {
            Airfoil::Linear { lift_slope_per_rad, .. } | Airfoil::Polar { lift_slope_per_rad, .. } => {
                *lift_slope_per_rad
            }
        }
    }
}

/// The airfoil as the case file writes it: one flat object, every member optional but the
/// lift slope. What may go together is the rule of [`Airfoil`] (a polar excludes the
/// camber and drag members; a mean line a non-zero zero-lift angle; a drag table a
/// non-zero polynomial).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename = "Airfoil")]
pub struct AirfoilFile {
    /// Lift-curve slope (1/rad); 2π is thin-airfoil theory.
    pub lift_slope_per_rad: f64,
    /// Zero-lift angle (deg), used when no `mean_line` is given. Default 0.
    #[serde(default)]
    pub zero_lift_angle_deg: f64,
    /// Optional analytic NACA mean line, e.g. `"naca230"` (5-digit, 23012) or `"naca2412"`
    /// (4-digit); its camber enters the downwash and sets the zero-lift angle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mean_line: Option<String>,
    /// Profile drag polar `cd = cd0 + cd1 α + cd2 α²`, α the section angle of attack (rad).
    /// Default 0 (must be 0 with `drag_table_cl_cd`).
    #[serde(default)]
    pub cd0: f64,
    /// Linear drag term (1/rad). Default 0.
    #[serde(default)]
    pub cd1_per_rad: f64,
    /// Quadratic drag term (1/rad²). Default 0.
    #[serde(default)]
    pub cd2_per_rad2: f64,
    /// Profile drag as a function of the section lift coefficient, `[[c_l, c_d], ...]` with
    /// `c_l` strictly increasing (a measured polar): linear between rows, held at the end
    /// rows beyond. `c_l` is the section's quasi-steady `a₀ (α − α_L0)`. Replaces the
    /// polynomial (whose terms must then be 0 or absent).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_table_cl_cd: Option<Vec<[f64; 2]>>,
    /// An airfoil polar `[[α_deg, c_l, c_d], ...]`, α (deg) the angle of attack to the chord
    /// line, strictly increasing; linear in α between rows, the end rows held beyond them.
    /// Every model takes its static lift and drag from it (stall included; see the README's
    /// design note): the drag polynomial and `drag_table_cl_cd` must then be 0 or absent.
    /// The linear theory is measured from the polar's own zero-lift angle (where its c_l
    /// rises through 0; `mean_line` and `zero_lift_angle_deg` must then be absent) and
    /// `lift_slope_per_rad` stays the linear unsteady theory's slope, which the polar's
    /// secant ratio scales (give the polar's linear fit: `ullt polar FILE` prints it).
    /// `ullt polar FILE` turns a CSV or XFOIL / XFLR5 polar file into this table.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polar_alpha_deg_cl_cd: Option<Vec<[f64; 3]>>,
    /// A shipped polar by name instead of a table (`ullt polars` lists them with their
    /// sources), e.g. `"naca23012-tr824-re3e6"`, or a shipped polar set (polars by Reynolds
    /// number), e.g. `"naca4412-xflr5-ncrit6"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polar_name: Option<String>,
    /// Polars of the airfoil by Reynolds (and Mach) number, `[{reynolds, mach,
    /// polar_alpha_deg_cl_cd}, ...]` (2 to 40 polars): each section takes the polar at its
    /// own Reynolds number `ρVc/μ` and Mach number `V/a`, linear in Re between the two that
    /// bracket it (then in Mach), the end polars held beyond. The rules of
    /// `polar_alpha_deg_cl_cd` hold for each polar and for the rest of the airfoil.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub polars_by_reynolds: Option<Vec<ReynoldsPolar>>,
}

impl From<Airfoil> for AirfoilFile {
    fn from(a: Airfoil) -> Self {
        let mut file = AirfoilFile {
            lift_slope_per_rad: a.lift_slope_per_rad(),
            zero_lift_angle_deg: 0.0,
            mean_line: None,
            cd0: 0.0,
            cd1_per_rad: 0.0,
            cd2_per_rad2: 0.0,
            drag_table_cl_cd: None,
            polar_alpha_deg_cl_cd: None,
            polar_name: None,
            polars_by_reynolds: None,
        };
        match a {
            Airfoil::Linear { camber, drag, .. } => {
                match camber {
                    Camber::ZeroLiftAngleDeg(deg) => file.zero_lift_angle_deg = deg,
                    Camber::MeanLine(name) => file.mean_line = Some(name),
                }
                match drag {
                    Drag::Polynomial { cd0, cd1_per_rad, cd2_per_rad2 } => {
                        (file.cd0, file.cd1_per_rad, file.cd2_per_rad2) = (cd0, cd1_per_rad, cd2_per_rad2)
                    }
                    Drag::TableClCd(rows) => file.drag_table_cl_cd = Some(rows),
                }
            }
            Airfoil::Polar { polar: PolarSource::Table(rows), .. } => file.polar_alpha_deg_cl_cd = Some(rows),
            Airfoil::Polar { polar: PolarSource::Shipped(name), .. } => file.polar_name = Some(name),
            Airfoil::Polar { polar: PolarSource::ByReynolds(set), .. } => file.polars_by_reynolds = Some(set),
        }
        file
    }
}

/// A member given beside one it excludes: the member, the rule and why.
#[derive(Clone, Debug, PartialEq)]
struct Conflict {
    field: &'static str,
    rule: &'static str,
    why: &'static str,
}

/// Why an [`AirfoilFile`] is not an [`Airfoil`]: every member in conflict, in file order.
/// Shown as ``field `NAME`: rule: why; also OTHER, … rule`` naming the first.
#[derive(Clone, Debug, PartialEq)]
pub struct AirfoilConflicts(Vec<Conflict>);

impl fmt::Display for AirfoilConflicts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let Some((first, rest)) = self.0.split_first() else {
            return f.write_str("a contradictory airfoil");
        };
        write!(f, "field `{}`: {}: {}", first.field, first.rule, first.why)?;
        // The others, grouped by rule: `; also cd0, cd1_per_rad must be 0 (or absent) with a polar`.
        let mut i = 0;
        while i < rest.len() {
            let n = rest[i..].iter().take_while(|c| c.rule == rest[i].rule).count();
            let fields: Vec<&str> = rest[i..i + n].iter().map(|c| c.field).collect();
            write!(f, "{} {} {}", if i == 0 { "; also" } else { ";" }, fields.join(", "), rest[i].rule)?;
            i += n;
        }
        Ok(())
    }
}

const WITH_POLAR_CAMBER: &str = "the polar's own zero-lift angle (where its c_l rises through 0) is used";
const WITH_POLAR_DRAG: &str = "the drag comes from the polar's c_d";

impl AirfoilFile {
    /// The members that a polar, a mean line or a drag table exclude and that are given.
    fn conflicts(&self) -> Vec<Conflict> {
        let mut out = Vec::new();
        let mut add = |field, rule, why| out.push(Conflict { field, rule, why });
        let polar =
            self.polar_alpha_deg_cl_cd.is_some() || self.polar_name.is_some() || self.polars_by_reynolds.is_some();
        let drag_terms = [("cd0", self.cd0), ("cd1_per_rad", self.cd1_per_rad), ("cd2_per_rad2", self.cd2_per_rad2)];
        if polar {
            if self.mean_line.is_some() {
                add("mean_line", "must be absent with a polar", WITH_POLAR_CAMBER);
            }
            if self.zero_lift_angle_deg != 0.0 {
                add("zero_lift_angle_deg", "must be 0 (or absent) with a polar", WITH_POLAR_CAMBER);
            }
            for (name, v) in drag_terms {
                if v != 0.0 {
                    add(name, "must be 0 (or absent) with a polar", WITH_POLAR_DRAG);
                }
            }
            if self.drag_table_cl_cd.is_some() {
                add("drag_table_cl_cd", "must be absent with a polar", WITH_POLAR_DRAG);
            }
            if self.polar_alpha_deg_cl_cd.is_some() && self.polar_name.is_some() {
                add(
                    "polar_name",
                    "must be absent with polar_alpha_deg_cl_cd",
                    "give polar_name or polar_alpha_deg_cl_cd, not both",
                );
            }
            if self.polars_by_reynolds.is_some() && (self.polar_alpha_deg_cl_cd.is_some() || self.polar_name.is_some())
            {
                add(
                    "polars_by_reynolds",
                    "must be absent with polar_alpha_deg_cl_cd or polar_name",
                    "give one polar source: polar_name, polar_alpha_deg_cl_cd or polars_by_reynolds",
                );
            }
            return out;
        }
        if self.mean_line.is_some() && self.zero_lift_angle_deg != 0.0 {
            add(
                "zero_lift_angle_deg",
                "must be 0 (or absent) with a mean_line",
                "the mean line sets the zero-lift angle",
            );
        }
        if self.drag_table_cl_cd.is_some() {
            for (name, v) in drag_terms {
                if v != 0.0 {
                    add(name, "must be 0 (or absent) with drag_table_cl_cd", "give the drag one way");
                }
            }
        }
        out
    }
}

impl TryFrom<AirfoilFile> for Airfoil {
    type Error = AirfoilConflicts;

    fn try_from(f: AirfoilFile) -> Result<Self, AirfoilConflicts> {
        let conflicts = f.conflicts();
        if !conflicts.is_empty() {
            return Err(AirfoilConflicts(conflicts));
        }
        let lift_slope_per_rad = f.lift_slope_per_rad;
        let polar = match (f.polar_alpha_deg_cl_cd, f.polar_name, f.polars_by_reynolds) {
            (Some(rows), _, _) => Some(PolarSource::Table(rows)),
            (None, Some(name), _) => Some(PolarSource::Shipped(name)),
            (None, None, Some(set)) => Some(PolarSource::ByReynolds(set)),
            (None, None, None) => None,
        };
        if let Some(polar) = polar {
            return Ok(Airfoil::Polar { lift_slope_per_rad, polar });
        }
        let camber = match f.mean_line {
            Some(name) => Camber::MeanLine(name),
            None => Camber::ZeroLiftAngleDeg(f.zero_lift_angle_deg),
        };
        let drag = match f.drag_table_cl_cd {
            Some(rows) => Drag::TableClCd(rows),
            None => Drag::Polynomial { cd0: f.cd0, cd1_per_rad: f.cd1_per_rad, cd2_per_rad2: f.cd2_per_rad2 },
        };
        Ok(Airfoil::Linear { lift_slope_per_rad, camber, drag })
    }
}

/// Reads the flat object and converts it inside the object's own visit, so that serde_json
/// gives a conflict the position of the airfoil's closing brace (`rotor.airfoil`), not of
/// whatever follows it.
impl<'de> Deserialize<'de> for Airfoil {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct FlatAirfoil;
        impl<'de> Visitor<'de> for FlatAirfoil {
            type Value = Airfoil;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("struct Airfoil")
            }
            fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Airfoil, A::Error> {
                let file = AirfoilFile::deserialize(MapAccessDeserializer::new(map))?;
                Airfoil::try_from(file).map_err(de::Error::custom)
            }
            fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Airfoil, A::Error> {
                let file = AirfoilFile::deserialize(SeqAccessDeserializer::new(seq))?;
                Airfoil::try_from(file).map_err(de::Error::custom)
            }
        }
        d.deserialize_struct("Airfoil", AIRFOIL_FIELDS, FlatAirfoil)
    }
}

/// The members of [`AirfoilFile`], as its derived `Deserialize` names them.
const AIRFOIL_FIELDS: &[&str] = &[
    "lift_slope_per_rad",
    "zero_lift_angle_deg",
    "mean_line",
    "cd0",
    "cd1_per_rad",
    "cd2_per_rad2",
    "drag_table_cl_cd",
    "polar_alpha_deg_cl_cd",
    "polar_name",
    "polars_by_reynolds",
];

#[cfg(test)]
mod tests {
    use super::*;

    fn file(edit: impl FnOnce(&mut serde_json::Value)) -> Result<Airfoil, String> {
        let mut v = serde_json::json!({"lift_slope_per_rad": 6.0, "mean_line": "naca230",
            "drag_table_cl_cd": [[0.0, 0.01], [1.0, 0.02]]});
        edit(&mut v);
        serde_json::from_value::<Airfoil>(v).map_err(|e| e.to_string())
    }

    #[test]
    fn each_valid_combination_reads_and_writes_back_the_same() {
        for edit in [
            |_: &mut serde_json::Value| {},
            |v: &mut serde_json::Value| {
                v.as_object_mut().unwrap().remove("mean_line");
                v["zero_lift_angle_deg"] = serde_json::json!(-1.5);
            },
            |v: &mut serde_json::Value| {
                v.as_object_mut().unwrap().remove("drag_table_cl_cd");
                v["cd0"] = serde_json::json!(0.01);
            },
            |v: &mut serde_json::Value| {
                *v = serde_json::json!({"lift_slope_per_rad": 6.0, "polar_name": "x", "cd0": 0.0});
            },
        ] {
            let a = file(edit).unwrap();
            let text = serde_json::to_string(&a).unwrap();
            assert_eq!(serde_json::from_str::<Airfoil>(&text).unwrap(), a, "{text}");
        }
        let a = file(|_| {}).unwrap();
        assert_eq!(
            a,
            Airfoil::Linear {
                lift_slope_per_rad: 6.0,
                camber: Camber::MeanLine("naca230".into()),
                drag: Drag::TableClCd(vec![[0.0, 0.01], [1.0, 0.02]])
            }
        );
    }

    #[test]
    fn a_contradiction_names_its_member_and_the_others() {
        let e = file(|v| v["polar_name"] = serde_json::json!("x")).unwrap_err();
        assert!(
            e.starts_with(
                "field `mean_line`: must be absent with a polar: the polar's own zero-lift angle (where its c_l \
                 rises through 0) is used; also drag_table_cl_cd must be absent with a polar"
            ),
            "{e}"
        );
        let e = file(|v| {
            v["zero_lift_angle_deg"] = serde_json::json!(1.0);
            v["cd0"] = serde_json::json!(0.01);
            v["cd2_per_rad2"] = serde_json::json!(0.1);
        })
        .unwrap_err();
        assert_eq!(
            e,
            "field `zero_lift_angle_deg`: must be 0 (or absent) with a mean_line: the mean line sets the zero-lift \
             angle; also cd0, cd2_per_rad2 must be 0 (or absent) with drag_table_cl_cd"
        );
    }
}
