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
    bands, near_wake_rows, period_steps, phase_count, phase_weights, FreeLayout, RigidWake, SemiEmpiricalShape,
    WakeShape, WakeTable, FINE_MARGIN_DEG, FREE_AGE_STEP_DEG, INNER_ITERATIONS, NODE_TOLERANCE, PHASES,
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
fn the_relaxation_takes_a_rotor_whose_motion_repeats_within_a_revolution() {
    let mut c = rotor_preset("bo105-pitch-2p");
    c.solver.wake = WakeKind::Free;
    c.solver.free_wake_method = Some(FreeWakeMethod::Relaxation);
    c.solver.models = vec![Model::Usll, Model::Ll];
    assert!(ullt::case::validate::validate(&Case::Rotor(c.clone())).is_ok(), "2/rev pitch: periodic");
    let mut uvlm = c.clone();
    uvlm.solver.models.push(Model::Uvlm);
    let e = ullt::case::validate::validate(&Case::Rotor(uvlm)).expect_err("the surface on a periodic wake");
    assert!(format!("{e:?}").contains("solver.models[2]"), "{e:?}");
    c.motion.pitch[0].per_rev = 1.5;
    let e = ullt::case::validate::validate(&Case::Rotor(c.clone())).expect_err("1.5/rev refused");
    assert!(format!("{e:?}").contains("solver.free_wake_method"), "{e:?}");
    c.motion.pitch.clear();
    c.motion.flap.clear();
    assert!(ullt::case::validate::validate(&Case::Rotor(c.clone())).is_ok());
    c.solver.wake = WakeKind::Prescribed;
    assert!(ullt::case::validate::validate(&Case::Rotor(c)).is_err(), "a free-wake setting on a prescribed wake");
}

#[test]
fn the_phase_weights_blend_a_first_harmonic_and_its_second_cosine_exactly() {
    // A value at the four phases of a 24-step period, a + b cos θ + c sin θ + d cos 2θ,
    // blended at every step of the period: exact to rounding (1e-14), the weights summing
    // to 1, one-hot at the phases' own instants; and 1 phase is the steady wake's weight 1.
    let (period, phases) = (24, phase_count(24));
    assert_eq!(phases, PHASES);
    let f = |t: f64| {
        let th = std::f64::consts::TAU * t / period as f64;
        0.3 + 1.7 * th.cos() - 0.9 * th.sin() + 0.4 * (2.0 * th).cos()
    };
    let samples: Vec<f64> = (0..phases).map(|m| f((m * period / phases) as f64)).collect();
    for t in 0..period {
        let w = phase_weights(t, period, phases);
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-14, "t {t}: {w:?}");
        let blend: f64 = w.iter().zip(&samples).map(|(w, s)| w * s).sum();
        assert!((blend - f(t as f64)).abs() < 1e-14, "t {t}: {blend} against {}", f(t as f64));
        if t % (period / phases) == 0 {
            assert_eq!(w.iter().filter(|&&x| x == 1.0).count(), 1, "t {t}: {w:?}");
            assert_eq!(w.iter().filter(|&&x| x == 0.0).count(), phases - 1, "t {t}: {w:?}");
        }
    }
    assert_eq!(phase_weights(0, 1, phase_count(1)), vec![1.0]);
    // Three phases (a period of 18 steps): the mean and first harmonic exact.
    let w = phase_weights(5, 18, phase_count(18));
    let g = |t: f64| 0.3 + 1.7 * (std::f64::consts::TAU * t / 18.0).cos();
    let blend: f64 = w.iter().enumerate().map(|(m, w)| w * g((m * 6) as f64)).sum();
    assert!((blend - g(5.0)).abs() < 1e-14);
}

#[test]
fn the_motions_period_is_the_least_whole_steps_in_which_every_harmonic_repeats() {
    assert_eq!(period_steps(&[], 144), Some(1));
    assert_eq!(period_steps(&[2.0], 144), Some(72));
    assert_eq!(period_steps(&[4.0], 144), Some(36));
    assert_eq!(period_steps(&[2.0, 1.0], 144), Some(144));
    assert_eq!(period_steps(&[2.0, 3.0], 72), Some(72));
    assert_eq!(period_steps(&[1.5], 144), None, "1.5/rev repeats every two revolutions");
    assert_eq!(period_steps(&[5.0], 72), Some(72), "5/rev: a revolution is its least period in whole steps");
}

/// `bo105-pitch-2p` shrunk in azimuth and wake (5° steps: a period of 36 steps, four
/// phases; 8 revolutions of wake, 3 free) on the relaxed wake, its pitch `amplitude_deg`.
/// (Shrunk in sections too, to 8–15, the periodic relaxation converged at some sizes and
/// cycled at others, as the steady one does at 8 sections and 7.5°; at the presets'
/// resolution both converge: README, *The periodic relaxed wake*.)
fn small_periodic(amplitude_deg: f64) -> Case {
    let mut c = rotor_preset("bo105-pitch-2p");
    c.motion.pitch[0].amplitude_deg = amplitude_deg;
    c.solver.models = vec![Model::Usll];
    c.solver.azimuth_step_deg = Some(5.0);
    c.solver.revolutions = Some(30.0);
    c.solver.wake_revolutions = Some(8.0);
    c.solver.wake = WakeKind::Free;
    c.solver.free_wake_method = Some(FreeWakeMethod::Relaxation);
    c.solver.free_wake_revolutions = Some(3.0);
    Case::Rotor(c)
}

fn rotor_result(sim: &Simulation) -> ullt::case::result::RotorModelResult {
    match sim.result() {
        ullt::case::result::ModelResult::Rotor(r) => r,
        _ => unreachable!(),
    }
}

/// The largest gap (R) between two tip vortices' `[age, r/R, z/R]` rows over the first
/// two revolutions of wake age.
fn tip_gap(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    a.iter()
        .zip(b)
        .take_while(|(p, _)| p[0] <= 4.0 * std::f64::consts::PI)
        .fold(0.0f64, |m, (p, q)| m.max((p[1] - q[1]).abs()).max((p[2] - q[2]).abs()))
}

#[test]
fn the_periodic_relaxed_wake_converges_moves_with_the_pitch_and_is_the_steady_one_without_it() {
    // At 1e-9 deg of pitch the periodic wake (four phases) is the steady one: its mean
    // thrust within the runs' convergence tolerance (0.1%) of the steady relaxation's
    // (no harmonics, one table). At 1 deg it converges too, its tip vortex is periodic
    // (one period on, the same within 1e-4 R: the node tolerance), and it moves with the
    // phase: half a period on it lies elsewhere by more than ten times that.
    let Case::Rotor(mut steady) = small_periodic(0.0) else { unreachable!() };
    steady.motion.pitch.clear();
    let mut s = Simulation::new(&Case::Rotor(steady), Model::Usll).unwrap();
    s.run().unwrap();
    let s = rotor_result(&s);
    assert!(s.convergence.converged, "the steady relaxation converges");
    let mut still = Simulation::new(&small_periodic(1e-9), Model::Usll).unwrap();
    still.run().unwrap();
    let still = rotor_result(&still);
    assert!(still.convergence.converged);
    let (t0, t1) = (s.mean_last_rev.thrust_n, still.mean_last_rev.thrust_n);
    assert!((t1 / t0 - 1.0).abs() < 1e-3, "periodic at no pitch {t1:.2} N against steady {t0:.2} N");

    let case = small_periodic(1.0);
    let mut sim = Simulation::new(&case, Model::Usll).unwrap();
    sim.run().unwrap();
    let r = rotor_result(&sim);
    let conv = &r.convergence;
    assert!(conv.converged, "{conv:?}");
    let changes = r.wake_relaxation_rms_r.as_deref().unwrap();
    assert!(changes.last().is_some_and(|c| *c < NODE_TOLERANCE), "{:?}", &changes[changes.len() - 8..]);
    // The same run again past its end, to look at the wake a half and a whole period on.
    let (period, steps_per_rev) = (36, 72);
    let Case::Rotor(mut on) = case else { unreachable!() };
    on.solver.convergence_tolerance = None;
    on.solver.revolutions = Some(conv.revolutions_run + 1.0);
    let mut sim = Simulation::new(&Case::Rotor(on), Model::Usll).unwrap();
    sim.advance(conv.revolutions_run as usize * steps_per_rev).unwrap();
    let a = sim.tip_vortex().unwrap();
    sim.advance(period / 2).unwrap();
    let half = sim.tip_vortex().unwrap();
    sim.advance(period / 2).unwrap();
    let whole = sim.tip_vortex().unwrap();
    let (moved, repeated) = (tip_gap(&a, &half), tip_gap(&a, &whole));
    println!("tip vortex over two revolutions: half a period on {moved:.2e} R, a period on {repeated:.2e} R");
    assert!(repeated < NODE_TOLERANCE, "periodic: a period on {repeated:e} R");
    assert!(moved > 10.0 * NODE_TOLERANCE, "moves with the phase: half a period on {moved:e} R");
}
