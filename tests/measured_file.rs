//! The measured-data reader (`case::measured`, the page's `parse_measured`): a file's
//! columns go to the result's names by what they are plotted against, the shipped sets
//! read to the values of their data files (row for row, the preset's rotor only), and a bad
//! file is refused with the line and the column at fault.

use ullt::case::measured::{parse_measured, shipped_for, SHIPPED};

fn column<'a>(d: &'a ullt::case::measured::MeasuredData, name: &str) -> &'a [f64] {
    &d.columns.iter().find(|(n, _)| *n == name).unwrap_or_else(|| panic!("no column {name}: {:?}", d.columns)).1
}

#[test]
fn a_propeller_table_reads_in_the_propeller_convention() {
    let d =
        parse_measured("# a comment\nJ, CT, CP, eta, Re\n0.2, 0.13, 0.07, 0.37, 1e5\n\n0.4, 0.10, 0.066, 0.61, 1e5\n")
            .unwrap();
    assert_eq!(d.abscissa, "j");
    assert_eq!(d.x, [0.2, 0.4]);
    assert_eq!(column(&d, "ct_propeller"), [0.13, 0.10]);
    assert_eq!(column(&d, "cp_propeller"), [0.07, 0.066]);
    assert_eq!(column(&d, "efficiency"), [0.37, 0.61]);
    assert_eq!(d.ignored, ["re"]);
}

#[test]
fn a_collective_table_reads_in_the_rotorcraft_convention_and_a_spanwise_one_by_the_results_names() {
    let d = parse_measured("collective_deg;ct;cp\n4;0.0012;0.0001\n8;0.0049;0.00046\n").unwrap();
    assert_eq!(d.abscissa, "collective_deg");
    assert_eq!(column(&d, "ct"), [0.0012, 0.0049]);
    assert_eq!(column(&d, "cp"), [0.0001, 0.00046]);
    let s = parse_measured("r/R circulation_m2_s lift_n_per_m\n0.5 1.5 300\n0.9 2.0 500\n").unwrap();
    assert_eq!(s.abscissa, "r_over_radius");
    assert_eq!(s.x, [0.5, 0.9]);
    assert_eq!(column(&s, "lift_n_per_m"), [300.0, 500.0]);
}

/// The data rows of a shipped file, split as the file writes them.
fn file_rows(text: &str) -> Vec<Vec<String>> {
    text.lines()
        .filter(|l| !l.trim().is_empty() && !l.starts_with('#'))
        .skip(1)
        .map(|l| {
            if l.contains(',') {
                l.split(',').map(|w| w.trim().to_string()).collect()
            } else {
                l.split_whitespace().map(str::to_string).collect()
            }
        })
        .collect()
}

#[test]
fn the_shipped_sets_are_their_files_rows() {
    let apc = &shipped_for("apc-10x7sf")[0];
    let rows = file_rows(SHIPPED[0].text);
    assert_eq!(apc.x.len(), rows.len());
    assert_eq!(rows.len(), 17, "apcsf_10x7_kt0831_5003.txt holds 17 points");
    for (k, r) in rows.iter().enumerate() {
        assert_eq!(apc.x[k], r[0].parse::<f64>().unwrap());
        assert_eq!(column(apc, "ct_propeller")[k], r[1].parse::<f64>().unwrap());
        assert_eq!(column(apc, "cp_propeller")[k], r[2].parse::<f64>().unwrap());
        assert_eq!(column(apc, "efficiency")[k], r[3].parse::<f64>().unwrap());
    }
    // The preset's measured point is one of them.
    let i = apc.x.iter().position(|&j| j == 0.430).unwrap();
    assert_eq!((column(apc, "ct_propeller")[i], column(apc, "efficiency")[i]), (0.0968, 0.642));

    let kh = &shipped_for("knight-hefner-4b")[0];
    let four: Vec<Vec<String>> = file_rows(SHIPPED[1].text).into_iter().filter(|r| r[0] == "4").collect();
    assert_eq!(kh.x.len(), 13, "13 rows of the 4-bladed rotor");
    for (k, r) in four.iter().enumerate() {
        assert_eq!(kh.x[k], r[5].parse::<f64>().unwrap());
        assert_eq!(column(kh, "ct")[k], r[6].parse::<f64>().unwrap());
        assert_eq!(column(kh, "cp")[k], r[7].parse::<f64>().unwrap());
    }
    assert_eq!(kh.x[8], 8.0);
    assert_eq!((column(kh, "ct")[8], column(kh, "cp")[8]), (0.004905, 0.000460), "the preset's measured point");

    let ct = &shipped_for("caradonna-tung")[0];
    assert_eq!(ct.x, [5.0, 8.0, 12.0, 8.0], "the 1250 rpm rows (Figs. 3-6)");
    assert_eq!(column(ct, "ct"), [0.00213, 0.00459, 0.00796, 0.00460]);
    assert!(shipped_for("bo105-hover").is_empty());
    for s in SHIPPED {
        assert!(!shipped_for(s.preset)[0].source.is_empty(), "{} cites its source", s.preset);
    }
}

/// The error of a file that must be refused, as text.
fn refused(text: &str) -> (usize, String) {
    let e = parse_measured(text).expect_err("refused");
    (e.line, e.to_string())
}

#[test]
fn a_bad_file_is_refused_with_its_line_and_column() {
    let (line, msg) = refused("J,CT,CP\n0.1,0.14,0.07\n0.2,x,0.07\n");
    assert_eq!(line, 3);
    assert_eq!(msg, "line 3: expected a number in column 2 (ct), found 'x'");
    let (line, msg) = refused("# data\nJ,CT\n0.1,0.14\n0.2\n");
    assert_eq!(line, 4);
    assert!(msg.contains("expected 2 cells"), "{msg}");
    let (line, msg) = refused("\n# header next\nrpm,thrust\n3000,2\n");
    assert_eq!(line, 3);
    assert!(msg.contains("no column to plot the points against"), "{msg}");
    let (line, msg) = refused("J,thrust_n\n0.1,2\n");
    assert_eq!(line, 1);
    assert!(msg.contains("no measured quantity beside 'j'"), "{msg}");
    let (line, msg) = refused("J,CT,ct_propeller\n0.1,0.1,0.1\n");
    assert_eq!(line, 1);
    assert!(msg.contains("two columns give ct_propeller"), "{msg}");
    let (line, msg) = refused("J,CT\n0.1,inf\n");
    assert_eq!((line, msg.contains("column 2 (ct)")), (2, true));
    assert_eq!(refused("J,CT\n").0, 0);
    assert_eq!(refused("# only a comment\n").0, 0);
    assert_eq!(refused(&"x".repeat((1 << 20) + 1)).0, 0);
}
