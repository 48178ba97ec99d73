//! APC propeller geometry files: the one reader of the `*-PERF.PE0` text that APC
//! publishes for each of its propellers (APC Propellers, *Propeller Geometry Data*,
//! <https://www.apcprop.com/technical-information/file-downloads/>), used by
//! `ullt propeller FILE` and by the page (through `wasm::parse_apc_geometry`). It turns the
//! file into the blade a case gives as `rotor.geometry_table` rows `[r/R, c/R, β_deg]`.
//!
//! ## What the file holds and what is read
//!
//! A title line (the propeller's name first, e.g. `10x7SF  (10x7SF.dat)`), then the
//! definitions, then the station table: a column line `STATION CHORD PITCH PITCH PITCH SWEEP
//! THICKNESS TWIST MAX-THICK CROSS-SECTION ZHIGH CGY CGZ`, a units line `(IN) (IN) (QUOTED)
//! (LE-TE) …`, and one row of numbers per station, root to tip; the table ends at the first
//! blank line after its rows. Then `RADIUS:  5.00 …` (in), `HUBTRA: …` (in), `BLADES:  2 …`,
//! and further on `AIRFOIL1:  4.90, E63 …` / `AIRFOIL2: …` (where the blade's section
//! changes from one airfoil to the next, station in inches).
//!
//! Read: per station its radius `STATION` (in), `CHORD` (in), `TWIST` (deg) and
//! `THICKNESS` ratio; `RADIUS`, `HUBTRA`, `BLADES`, the airfoil lines. Columns are found by
//! their names on the column line (`STATION`, `CHORD`, `THICKNESS`, `TWIST`; the three
//! `PITCH` columns are not needed), and the units line must say `(IN)` for the station and
//! the chord and `(DEG)` for the twist. The blade angle β is the `TWIST` column: APC defines
//! it "with (mold) LE and TE parting line datums", the angle of the chord line to the plane
//! of rotation, the absolute pitch a geometry table holds (its `PITCH (LE-TE)` is
//! `2π r tan β`, which the test checks on the shipped files).
//!
//! The reader is strict: every row must have every column as a number, stations must rise
//! strictly and stay within the radius, chords be positive, twist in [−90, 90]°, thickness
//! in (0, 1); `RADIUS` and `BLADES` must be there. `RADIUS` is written to 0.01 in, so a last
//! station up to 0.005 in beyond it is the tip (the 4.2x4: `RADIUS: 2.09`, last station
//! 2.0915 in) and the radius is that station's; further beyond is an error. Errors name the line (1-based) and what
//! was expected there (`line 29: expected 13 numbers (STATION CHORD …), found 12`); a word of
//! the file is quoted by the case's one rule ([`shown_input`]).

use super::validate::ranges::MIN_CHORD_FRACTION;
use super::validate::{fmt_f64, shown_input};
use serde::Serialize;

/// The most bytes an APC geometry file may hold (they are about 20 kB).
pub const MAX_APC_FILE_BYTES: usize = 1 << 20;
/// The most stations a blade may have (the case's table limit).
pub const MAX_APC_STATIONS: usize = 1000;
/// The most blades a file may give.
pub const MAX_APC_BLADES: u32 = 20;
/// Half the last digit of `RADIUS`, which the files write to 0.01 in: a last station up to
/// this far beyond it is the tip, and the radius is then that station's.
pub const RADIUS_ROUNDING_IN: f64 = 0.005;
/// The decimals r/R and c/R are rounded to in [`ApcGeometry::geometry_table`].
pub const RATIO_DECIMALS: i32 = 9;
const RATIO_SCALE: f64 = 1e9;
/// Metres per inch.
pub const INCH_M: f64 = 0.0254;

/// A file that could not be read as an APC geometry file.
pub type ApcFileError = super::polar_file::LineError;

/// One station of the blade.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ApcStation {
    /// Radius (in).
    pub station_in: f64,
    /// Chord (in).
    pub chord_in: f64,
    /// Blade angle to the plane of rotation, LE-TE datum (deg).
    pub twist_deg: f64,
    /// Thickness ratio.
    pub thickness_ratio: f64,
}

/// Where the file says the section is an airfoil (`AIRFOIL1:  4.90, E63 …`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ApcAirfoil {
    /// Station (in).
    pub station_in: f64,
    /// The airfoil's name as written (`E63`, `APC12`, `CLARK-Y`).
    pub name: String,
}

/// An APC geometry file, read.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ApcGeometry {
    /// The propeller's name (the title line's first word, e.g. `10x7SF`).
    pub name: String,
    /// Propeller radius (in).
    pub radius_in: f64,
    /// Hub transition (in), where the file gives it.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hub_transition_in: Option<f64>,
    /// Number of blades.
    pub blades: u32,
    /// The stations, root to tip.
    pub stations: Vec<ApcStation>,
    /// The airfoil lines, in file order.
    pub airfoils: Vec<ApcAirfoil>,
}

impl ApcGeometry {
    /// The blade as `rotor.geometry_table` rows `[r/R, c/R, β_deg]`, r/R and c/R rounded to
    /// 9 decimals ([`RATIO_DECIMALS`]): the file's 0.0001 in over a radius of a few inches,
    /// exact where the radius divides them (5 in, 8 in: `0.8398 / 5` reads `0.16796`, not
    /// `0.16796000000000001`) and within 5 × 10⁻¹⁰ otherwise, so that the table reads as the
    /// file writes it.
    pub fn geometry_table(&self) -> Vec<[f64; 3]> {
        let ratio = |x: f64| (x / self.radius_in * RATIO_SCALE).round() / RATIO_SCALE;
        self.stations.iter().map(|s| [ratio(s.station_in), ratio(s.chord_in), s.twist_deg]).collect()
    }

    /// The blade as a case's `rotor.geometry_table`: [`Self::geometry_table`] with every c/R
    /// below the case's least, [`MIN_CHORD_FRACTION`] (an aspect ratio of a thousand), raised
    /// to it, and the indices of the rows raised. Only a rounded-off tip is that thin (the
    /// 4.2x4's last station, 0.0012 in on a 2.09 in radius); it carries next to no load.
    pub fn case_table(&self) -> (Vec<[f64; 3]>, Vec<usize>) {
        let mut raised = Vec::new();
        let table = self
            .geometry_table()
            .into_iter()
            .enumerate()
            .map(|(i, mut row)| {
                if row[1] < MIN_CHORD_FRACTION {
                    row[1] = MIN_CHORD_FRACTION;
                    raised.push(i);
                }
                row
            })
            .collect();
        (table, raised)
    }

    /// The radius (m).
    pub fn radius_m(&self) -> f64 {
        self.radius_in * INCH_M
    }

    /// β (deg) at `r_over_r`, linear between stations (the case's table rule).
    pub fn beta_deg_at(&self, r_over_r: f64) -> f64 {
        let t = self.geometry_table();
        let k = t.partition_point(|row| row[0] <= r_over_r).clamp(1, t.len() - 1);
        let (a, b) = (t[k - 1], t[k]);
        a[2] + (r_over_r - a[0]) / (b[0] - a[0]) * (b[2] - a[2])
    }
}

/// The shipped polar set of an airfoil an APC file names (`AIRFOILn:` lines): `APC12`
/// ("APC12 airfoil is equivalent to NACA 4412", the files say) the NACA 4412 set, `CLARK-Y`
/// the Clark Y set, `E63` the Eppler E63 set (`case::polars`); `None` for another name.
pub fn polar_set_for_airfoil(name: &str) -> Option<&'static str> {
    match name.to_ascii_uppercase().as_str() {
        "APC12" | "NACA4412" | "NACA-4412" => Some("naca4412-xflr5-ncrit6"),
        "CLARK-Y" | "CLARKY" => Some("clarky-xflr5-ncrit7"),
        "E63" => Some("e63-xflr5-ncrit6"),
        _ => None,
    }
}

fn err(line: usize, message: impl Into<String>) -> ApcFileError {
    ApcFileError { line, message: message.into() }
}

/// A word or line of the file as an error quotes it.
fn quoted(s: &str) -> String {
    shown_input(&format!("{s:?}"))
}

/// The column names the reader needs, and the unit each must have.
const NEEDED: [(&str, &str); 4] = [("STATION", "(IN)"), ("CHORD", "(IN)"), ("THICKNESS", "RATIO"), ("TWIST", "(DEG)")];

/// The number after `KEY:` on a line (`RADIUS:  5.00    PROPELLER RADIUS (IN)`).
fn keyed_number(line_no: usize, line: &str, key: &str) -> Result<f64, ApcFileError> {
    let rest = line.trim_start()[key.len()..].trim_start();
    let word = rest.split_whitespace().next().unwrap_or("");
    word.trim_end_matches(',')
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| err(line_no, format!("expected a number after {key}, found {}", quoted(word))))
}

/// Reads an APC geometry file's text (see the module docs).
pub fn parse_apc_geometry(text: &str) -> Result<ApcGeometry, ApcFileError> {
    if text.len() > MAX_APC_FILE_BYTES {
        return Err(err(
            0,
            format!("the file holds {} bytes; an APC geometry file may hold at most {MAX_APC_FILE_BYTES}", text.len()),
        ));
    }
    let lines: Vec<&str> = text.lines().collect();
    let name = lines
        .iter()
        .find_map(|l| l.split_whitespace().next())
        .map(|w| w.trim_start_matches('\u{feff}').chars().take(60).collect::<String>())
        .filter(|w| !w.is_empty())
        .ok_or_else(|| err(0, "the file is empty: expected an APC geometry file (*-PERF.PE0)"))?;
    let header = lines
        .iter()
        .position(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            w.first() == Some(&"STATION") && w.contains(&"CHORD") && w.contains(&"TWIST")
        })
        .ok_or_else(|| {
            err(0, "not an APC geometry file: expected a column line 'STATION CHORD PITCH ... TWIST ...' (*-PERF.PE0)")
        })?;
    let names: Vec<&str> = lines[header].split_whitespace().collect();
    let units_line = header + 1;
    let units: Vec<&str> = lines.get(units_line).map_or(vec![], |l| l.split_whitespace().collect());
    if units.len() != names.len() {
        return Err(err(
            units_line + 1,
            format!("expected the units line, one unit per column ({} columns), found {}", names.len(), units.len()),
        ));
    }
    let mut cols = [0usize; 4];
    for (k, (col, unit)) in NEEDED.iter().enumerate() {
        let i = names.iter().position(|w| w == col).ok_or_else(|| {
            err(
                header + 1,
                format!("expected a column named {col} on the column line, found {}", quoted(lines[header].trim())),
            )
        })?;
        if units[i] != *unit {
            return Err(err(units_line + 1, format!("expected the unit {unit} for {col}, found {}", quoted(units[i]))));
        }
        cols[k] = i;
    }
    let mut stations: Vec<(usize, ApcStation)> = Vec::new();
    let mut end = units_line + 1;
    for (k, l) in lines.iter().enumerate().skip(units_line + 1) {
        end = k;
        let t = l.trim();
        if t.is_empty() {
            if stations.is_empty() {
                continue;
            }
            break;
        }
        let line = k + 1;
        let words: Vec<&str> = t.split_whitespace().collect();
        if words.len() != names.len() {
            return Err(err(
                line,
                format!("expected {} numbers ({}), found {}: {}", names.len(), names.join(" "), words.len(), quoted(t)),
            ));
        }
        let mut v = [0.0; 4];
        for (slot, &i) in v.iter_mut().zip(&cols) {
            *slot = words[i].parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| {
                err(line, format!("expected a number in column {} ({}), found {}", i + 1, names[i], quoted(words[i])))
            })?;
        }
        for (i, w) in words.iter().enumerate() {
            if w.parse::<f64>().is_err() {
                return Err(err(
                    line,
                    format!("expected a number in column {} ({}), found {}", i + 1, names[i], quoted(w)),
                ));
            }
        }
        let s = ApcStation { station_in: v[0], chord_in: v[1], thickness_ratio: v[2], twist_deg: v[3] };
        if s.station_in <= 0.0 {
            return Err(err(line, format!("STATION = {} in must be positive", fmt_f64(s.station_in))));
        }
        if let Some((prev_line, prev)) = stations.last() {
            if s.station_in <= prev.station_in {
                return Err(err(
                    line,
                    format!(
                        "STATION = {} in must be larger than the {} in of line {prev_line}: stations rise root to tip",
                        fmt_f64(s.station_in),
                        fmt_f64(prev.station_in)
                    ),
                ));
            }
        }
        if s.chord_in <= 0.0 {
            return Err(err(line, format!("CHORD = {} in must be positive", fmt_f64(s.chord_in))));
        }
        if !(-90.0..=90.0).contains(&s.twist_deg) {
            return Err(err(line, format!("TWIST = {} deg must be in [-90, 90] deg", fmt_f64(s.twist_deg))));
        }
        if !(s.thickness_ratio > 0.0 && s.thickness_ratio < 1.0) {
            return Err(err(line, format!("THICKNESS = {} must be a ratio in (0, 1)", fmt_f64(s.thickness_ratio))));
        }
        if stations.len() == MAX_APC_STATIONS {
            return Err(err(line, format!("a blade holds at most {MAX_APC_STATIONS} stations")));
        }
        stations.push((line, s));
    }
    if stations.len() < 2 {
        return Err(err(end + 1, format!("the station table needs at least 2 rows; found {}", stations.len())));
    }
    let (mut radius, mut hub, mut blades, mut airfoils) = (None, None, None, Vec::new());
    for (k, l) in lines.iter().enumerate().skip(end) {
        let line = k + 1;
        let t = l.trim_start();
        if t.starts_with("RADIUS:") {
            let r = keyed_number(line, t, "RADIUS:")?;
            if !(r > 0.0 && r <= 1000.0) {
                return Err(err(line, format!("RADIUS = {} in must be in (0, 1000] in", fmt_f64(r))));
            }
            radius = Some((line, r));
        } else if t.starts_with("HUBTRA:") {
            hub = Some(keyed_number(line, t, "HUBTRA:")?);
        } else if t.starts_with("BLADES:") {
            let b = keyed_number(line, t, "BLADES:")?;
            if !(b >= 1.0 && b <= MAX_APC_BLADES as f64 && b.fract() == 0.0) {
                return Err(err(
                    line,
                    format!("BLADES = {} must be a whole number from 1 to {MAX_APC_BLADES}", fmt_f64(b)),
                ));
            }
            blades = Some(b as u32);
        } else if t.starts_with("AIRFOIL") && t.split_whitespace().next().is_some_and(|w| w.ends_with(':')) {
            let rest = t.split_once(':').map_or("", |x| x.1).trim();
            let (at, what) = rest.split_once(',').ok_or_else(|| {
                err(line, format!("expected 'AIRFOILn:  STATION, NAME ...', found {}", quoted(t.trim_end())))
            })?;
            let station_in = at.trim().parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| {
                err(line, format!("expected the airfoil's station (in) before the comma, found {}", quoted(at.trim())))
            })?;
            let name = what.split_whitespace().next().unwrap_or("").chars().take(40).collect::<String>();
            if name.is_empty() {
                return Err(err(line, "expected the airfoil's name after the comma"));
            }
            airfoils.push(ApcAirfoil { station_in, name });
        }
    }
    let (radius_line, radius_in) =
        radius.ok_or_else(|| err(0, "no 'RADIUS:' line: the file must give the propeller radius (in)"))?;
    let blades = blades.ok_or_else(|| err(0, "no 'BLADES:' line: the file must give the number of blades"))?;
    let (last_line, last) = stations[stations.len() - 1];
    // RADIUS is written to 0.01 in (the 4.2x4's "2.09" against its last station 2.0915): a
    // last station within that rounding is the tip.
    if last.station_in > radius_in + RADIUS_ROUNDING_IN {
        return Err(err(
            last_line,
            format!(
                "STATION = {} in lies beyond the RADIUS of {} in (line {radius_line})",
                fmt_f64(last.station_in),
                fmt_f64(radius_in)
            ),
        ));
    }
    Ok(ApcGeometry {
        name,
        radius_in: radius_in.max(last.station_in),
        hub_transition_in: hub,
        blades,
        stations: stations.into_iter().map(|(_, s)| s).collect(),
        airfoils,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const FILE: &str = "4x4 (4x4.dat)\n\n      STATION     CHORD       TWIST    THICKNESS\n       (IN)       (IN)       (DEG)     RATIO\n\n  1.0  0.5  30.0  0.10\n  2.0  0.4  20.0  0.08\n\n RADIUS:  2.00    PROPELLER RADIUS (IN)\n BLADES:  3       NUMBER OF BLADES\n AIRFOIL1:  1.00, CLARK-Y     (Transition Start, Airfoil 1)\n";

    #[test]
    fn reads_the_columns_by_name() {
        let g = parse_apc_geometry(FILE).unwrap();
        assert_eq!((g.name.as_str(), g.radius_in, g.blades, g.hub_transition_in), ("4x4", 2.0, 3, None));
        assert_eq!(g.geometry_table(), vec![[0.5, 0.25, 30.0], [1.0, 0.2, 20.0]]);
        let mut odd = g.clone();
        odd.radius_in = 3.0;
        assert_eq!(odd.geometry_table()[0], [0.333333333, 0.166666667, 30.0], "9 decimals");
        assert_eq!(g.airfoils, vec![ApcAirfoil { station_in: 1.0, name: "CLARK-Y".into() }]);
        assert!((g.beta_deg_at(0.75) - 25.0).abs() < 1e-12);
    }

    #[test]
    fn errors_name_the_line() {
        let bad = |from: &str, to: &str| parse_apc_geometry(&FILE.replace(from, to)).unwrap_err().to_string();
        assert_eq!(bad("  2.0  0.4", "  2.0  x"), "line 7: expected a number in column 2 (CHORD), found \"x\"");
        assert_eq!(
            bad("  2.0  0.4  20.0", "  2.0  0.4"),
            "line 7: expected 4 numbers (STATION CHORD TWIST THICKNESS), found 3: \"2.0  0.4  0.08\""
        );
        assert!(bad("  2.0  0.4", "  0.5  0.4")
            .starts_with("line 7: STATION = 0.5 in must be larger than the 1 in of line 6"));
        assert_eq!(bad("(DEG)", "(RAD)"), "line 4: expected the unit (DEG) for TWIST, found \"(RAD)\"");
        assert_eq!(bad(" BLADES:  3", " BLADES:  2.5"), "line 10: BLADES = 2.5 must be a whole number from 1 to 20");
        assert_eq!(
            bad("RADIUS:  2.00", "RADIUS:  1.50"),
            "line 7: STATION = 2 in lies beyond the RADIUS of 1.5 in (line 9)"
        );
        assert_eq!(bad(" RADIUS:", " RADIUS_"), "no 'RADIUS:' line: the file must give the propeller radius (in)");
        assert!(bad("STATION", "STA").starts_with("not an APC geometry file"));
        assert_eq!(bad("  30.0  0.10", "  95.0  0.10"), "line 6: TWIST = 95 deg must be in [-90, 90] deg");
        assert_eq!(parse_apc_geometry("").unwrap_err().line, 0);
    }
}
