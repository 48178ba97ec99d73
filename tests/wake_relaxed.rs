//! The relaxed free wake's parts (`wake::model::RelaxedWake`), each against what it must
//! equal, and a shrunk relaxed run.
//!
//! * `Segments::compacted` merges a run of filaments with the same ends and core into one
//!   of their summed circulation: the velocity equals the separate filaments' to rounding
//!   (1e-13 relative here); a set without such runs comes back bit for bit.
//! * A wake table laid behind a trailing edge at any azimuth puts every node where the
//!   semi-empirical shape it was tabulated from puts it (1e-12 m): the table is kept in
//!   the blade's frame, not in the frame of the instant it was built (the first version
//!   laid it at the azimuth of its relaxation, and the tip vortex of `bo105-hover` fell to
//!   0.4 R within three relaxations).
//! * The bands partition the span; the near wake ends at each band's centroid of trailed
//!   vorticity, computed here by hand.
//! * `bo105-hover` shrunk (8 sections, 10°, 4 revolutions of wake, 2 free): the relaxed run
//!   stays finite, relaxes `INNER_ITERATIONS` times at the end of every revolution, keeps
//!   its wake below the disk, and its mean thrust is within 25% of the momentum helix's on
//!   the same lattice (a sanity band, not an accuracy claim: at full size the two differ
//!   by 1.6%, README *The relaxed free wake*).

mod common;
use common::*;
use glam::DVec3;
use ullt::case::{Case, FreeWakeMethod, Model, WakeKind};
use ullt::driver::Simulation;
use ullt::wake::biot_savart::{induced_velocity, CoreModel, Segments};
use ullt::wake::lattice::{groups, trailed_strength, Merging};
use ullt::wake::model::{
    bands, near_wake_rows, FreeLayout, RigidWake, SemiEmpiricalShape, WakeShape, WakeTable, FINE_MARGIN_DEG,
    FREE_AGE_STEP_DEG, INNER_ITERATIONS,
};

#[test]
fn compacted_segments_merge_runs_on_one_line_and_keep_the_rest() {
    let (a, b, c) = (DVec3::new(0.0, 0.0, 0.0), DVec3::new(1.0, 0.2, -0.1), DVec3::new(1.5, 0.9, -0.3));
    let mut distinct = Segments::default();
    distinct.push(a, b, 1.5, 0.01);
    distinct.push(b, c, -0.5, 0.01);
    distinct.push(a, c, 0.25, 0.02);
    let kept = distinct.compacted();
    assert_eq!((kept.ax.clone(), kept.gamma.clone(), kept.rc.clone()), (distinct.ax, distinct.gamma, distinct.rc));

    let mut run = Segments::default();
    for g in [0.3, 0.7, -0.2, 1.1] {
        run.push(a, b, g, 0.01);
    }
    run.push(b, b, 5.0, 0.01);
    run.push(b, c, 0.4, 0.01);
    let merged = run.compacted();
    assert_eq!(merged.len(), 2, "four on one line and one of no length: two left");
    for p in [DVec3::new(0.3, 0.5, 0.2), DVec3::new(1.2, 0.1, -0.4), DVec3::new(-0.5, 0.0, 0.05)] {
        let (u, v) =
            (induced_velocity(p, &run, CoreModel::Vatistas), induced_velocity(p, &merged, CoreModel::Vatistas));
        assert!((u - v).length() <= 1e-13 * u.length(), "{u} against {v} at {p}");
    }
}

/// A trailing edge of `n` nodes from 0.3 to 1 m along the blade at azimuth `psi` (rad),
/// 2 cm behind the blade's axis.
fn trailing_edge(n: usize, psi: f64) -> Vec<DVec3> {
    (0..n)
        .map(|k| {
            let r = 0.3 + 0.7 * k as f64 / (n - 1) as f64;
            let (s, c) = (libm::sin(psi), libm::cos(psi));
            let p = DVec3::new(r, -0.02, 0.0);
            DVec3::new(c * p.x - s * p.y, s * p.x + c * p.y, 0.0)
        })
        .collect()
}

#[test]
fn a_wake_table_lays_every_node_where_its_shape_put_it_behind_any_azimuth() {
    let n = 9;
    let shape = SemiEmpiricalShape::landgrebe(0.006, 0.08, -8.0, 4, 1.0, DVec3::Z, 6);
    let (spin, dt) = (100.0, 0.0005);
    let rigid = |shape| RigidWake { velocity: DVec3::ZERO, spin, epoch: 0, shape };
    // Tabulated behind the blade on +x: the trailing edge's tip node on +x exactly.
    let te0: Vec<DVec3> = trailing_edge(n, 0.0)
        .into_iter()
        .map(|p| {
            let tip = trailing_edge(n, 0.0)[n - 1];
            let a = -libm::atan2(tip.y, tip.x);
            DVec3::new(libm::cos(a) * p.x - libm::sin(a) * p.y, libm::sin(a) * p.x + libm::cos(a) * p.y, 0.0)
        })
        .collect();
    let ages = 40;
    let semi = rigid(WakeShape::SemiEmpirical(shape));
    let rows: Vec<Vec<DVec3>> = (0..=ages)
        .map(|a| {
            let mut row = vec![DVec3::ZERO; n];
            semi.lay_row(&te0, 0, a, dt, &mut row);
            row
        })
        .collect();
    let table = rigid(WakeShape::Table(std::sync::Arc::new(WakeTable { rows, drift: vec![DVec3::ZERO; n] })));
    for psi in [0.0, 0.7, 2.9, -1.3] {
        let te = trailing_edge(n, psi);
        for (turn, age) in [(0, 1), (5, 6), (17, 17), (39, 40)] {
            let (mut a, mut b) = (vec![DVec3::ZERO; n], vec![DVec3::ZERO; n]);
            semi.lay_row(&te, turn, age, dt, &mut a);
            table.lay_row(&te, turn, age, dt, &mut b);
            for (p, q) in a.iter().zip(&b) {
                assert!((*p - *q).length() < 1e-12, "ψ {psi}, turn {turn}, age {age}: {p} against {q}");
            }
        }
    }
}

#[test]
fn bands_partition_the_span_with_the_tip_band_outboard_of_the_peak() {
    for (nodes, peak, root_bands) in [(31, 21, 4), (9, 3, 4), (9, 7, 1), (5, 0, 3), (3, 5, 2)] {
        let b = bands(nodes, peak, root_bands);
        assert_eq!(b[0].start, 0);
        assert_eq!(b.last().unwrap().end, nodes);
        for w in b.windows(2) {
            assert_eq!(w[0].end, w[1].start, "{b:?}");
        }
        assert!(b.iter().all(|r| !r.is_empty()), "{b:?}");
        let split = peak.min(nodes - 2);
        assert_eq!(b.last().unwrap().start, split + 1, "{b:?}");
        assert_eq!(b.len(), root_bands.min(split + 1) + 1, "{b:?}");
    }
}

#[test]
fn a_uniform_stretch_of_merged_rows_comes_in_groups_of_its_size_between_the_single_and_doubling_rows() {
    // 3 rows single, then groups of 4 to row 13 (the last cut), then the doubling rule
    // (group size 2^(i/3), at most 8) from row 13 on.
    let m = Merging { fine: 3, max: 8, uniform: Some((13, 4)) };
    let expected: Vec<std::ops::Range<usize>> = vec![0..1, 1..2, 2..3, 3..7, 7..11, 11..13, 13..21, 21..29, 29..30];
    assert_eq!(groups(30, m), expected);
    assert_eq!(groups(30, Merging::doubling(3, 8)), groups(30, Merging { fine: 3, max: 8, uniform: None }));
}

#[test]
fn the_free_nodes_lie_at_the_blades_step_past_the_first_blade_passage_then_at_the_age_step() {
    // bo105-hover: 2.5° steps, 4 blades, 3 free revolutions of 20.
    let l = FreeLayout::new(144.0, 4, 432, 2880);
    let at = |deg: f64| (deg / 2.5).round() as usize;
    assert_eq!((l.near, l.fine, l.free, l.far_chord), (at(20.0), at(90.0 + FINE_MARGIN_DEG), 432, at(20.0)));
    assert_eq!(l.stride, at(FREE_AGE_STEP_DEG));
    assert_eq!(l.ages.len(), (l.fine - l.near) + (l.free - l.fine).div_ceil(l.stride) + 1);
    assert_eq!((l.ages[0], *l.ages.last().unwrap()), (l.near, l.free));
    for a in l.near..=l.free {
        let j = l.node_at_or_before(a);
        assert!(l.ages[j] <= a && l.ages.get(j + 1).is_none_or(|&next| a < next), "age {a}: node {j} of {:?}", l.ages);
    }
    // Every node a group's last row: the filaments between two nodes are one.
    let ends: Vec<usize> =
        groups(2880, l.merging()).iter().map(|g| g.end).filter(|&e| e >= l.near && e <= l.free).collect();
    assert_eq!(ends, l.ages);
    // At a 10° blade step every row is a node.
    let coarse = FreeLayout::new(36.0, 4, 72, 144);
    assert_eq!(coarse.ages, (coarse.near..=coarse.free).collect::<Vec<_>>());
}

#[test]
fn the_near_wake_ends_at_each_bands_centroid_of_trailed_vorticity() {
    let n = 7;
    let te = trailing_edge(n, 0.0);
    // Ring strengths of 6 sections, peak at section 3.
    let gamma = [1.0, 2.0, 2.5, 3.0, 2.0, 1.5];
    let gammas: Vec<&[f64]> = vec![&gamma; 5];
    let b = bands(n, 3, 2);
    let (near, step) = (4, DVec3::new(0.0, 0.0, -0.01));
    let (rows, ends) = near_wake_rows(&te, &gammas, &b, near, step);
    assert_eq!(rows.len(), near + 1);
    assert_eq!(rows[0], te);
    for (band, end) in b.iter().zip(&ends) {
        // By hand: each node carried `near` steps, weighted by its trailed circulation of the
        // band's sign.
        let total: f64 = band.clone().map(|k| trailed_strength(&gamma, k)).sum();
        let (mut c, mut w) = (DVec3::ZERO, 0.0);
        for k in band.clone() {
            let wk = (total.signum() * trailed_strength(&gamma, k)).max(0.0);
            c += (te[k] + step * near as f64) * wk;
            w += wk;
        }
        assert!((c / w - *end).length() < 1e-15, "{band:?}: {end} against {}", c / w);
        for k in band.clone() {
            assert_eq!(rows[near][k], *end, "the band is one point at the end of the near wake");
            let half = te[k] + step * 2.0 + (*end - (te[k] + step * near as f64)) * 0.5;
            assert!((rows[2][k] - half).length() < 1e-15, "half way: {} against {half}", rows[2][k]);
        }
    }
}

#[test]
fn a_shrunk_relaxed_hover_wake_stays_finite_and_near_the_helix() {
    let mut c = rotor_preset("bo105-hover");
    c.solver.models = vec![Model::Usll];
    c.solver.sections = 8;
    c.solver.azimuth_step_deg = Some(10.0);
    c.solver.revolutions = Some(5.0);
    c.solver.wake_revolutions = Some(4.0);
    c.solver.convergence_tolerance = None;
    let mut helix = Simulation::new(&Case::Rotor(c.clone()), Model::Usll).unwrap();
    helix.run().unwrap();
    c.solver.wake = WakeKind::Free;
    c.solver.free_wake_method = Some(FreeWakeMethod::Relaxation);
    c.solver.free_wake_revolutions = Some(2.0);
    let mut sim = Simulation::new(&Case::Rotor(c.clone()), Model::Usll).unwrap();
    sim.run().unwrap();
    let (relaxed, prescribed) = match (sim.result(), helix.result()) {
        (ullt::case::result::ModelResult::Rotor(a), ullt::case::result::ModelResult::Rotor(b)) => (a, b),
        _ => unreachable!(),
    };
    let changes = relaxed.wake_relaxation_rms_r.as_deref().expect("a relaxed wake reports its relaxations");
    assert_eq!(changes.len(), 5 * INNER_ITERATIONS, "one update at the end of every revolution");
    assert!(changes.iter().all(|c| c.is_finite() && *c >= 0.0), "{changes:?}");
    assert!(relaxed.thrust_n.iter().all(|t| t.is_finite()));
    let (t, t_helix) = (relaxed.mean_last_rev.thrust_n, prescribed.mean_last_rev.thrust_n);
    assert!((t / t_helix - 1.0).abs() < 0.25, "relaxed {t:.1} N against the helix's {t_helix:.1} N");
    let (xyz, _) = sim.wake_segments();
    let mean_z = xyz.chunks(3).map(|p| f64::from(p[2])).sum::<f64>() / (xyz.len() / 3) as f64;
    assert!(mean_z < -0.1 * c.rotor.radius_m, "the wake descends below the disk: mean z {mean_z:.3} m");
}

#[test]
fn the_relaxation_takes_a_steady_rotor_only() {
    let mut c = rotor_preset("bo105-pitch-2p");
    c.solver.wake = WakeKind::Free;
    c.solver.free_wake_method = Some(FreeWakeMethod::Relaxation);
    let e = ullt::case::validate::validate(&Case::Rotor(c.clone())).expect_err("harmonics refused");
    assert!(format!("{e:?}").contains("solver.free_wake_method"), "{e:?}");
    c.motion.pitch.clear();
    c.motion.flap.clear();
    assert!(ullt::case::validate::validate(&Case::Rotor(c.clone())).is_ok());
    c.solver.wake = WakeKind::Prescribed;
    assert!(ullt::case::validate::validate(&Case::Rotor(c)).is_err(), "a free-wake setting on a prescribed wake");
}
