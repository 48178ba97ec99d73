//! `ullt bench --free-wake [--quick]`: the free wake's figures, measured, never
//! asserted.
//!
//! * the tree code against the direct sums on one snapshot: the `bo105-hover` helix of
//!   3 revolutions at the presets' resolution (every node of blade 0's wake a target),
//!   time of each on one thread and the relative RMS difference, for several opening
//!   angles;
//! * `bo105-pitch-2p` with the free wake, 5 revolutions from an impulsive start, USLL
//!   and LL one after the other, the tree code on every core: wall and CPU time (all
//!   threads), the cost model's prediction (one core), the process's peak memory, and the
//!   mean thrust and 2/rev harmonic against the prescribed wake's (also started
//!   impulsively); with `--quick`, USLL again on one thread and on all, for the threads'
//!   gain in the same sitting;
//! * the same rolled up beyond its near wake (`solver.free_wake_roll_up: true`);
//! * `bo105-hover` with the relaxed free wake, USLL, to its convergence;
//! * `bo105-pitch-2p` with the periodic relaxed free wake, USLL, to its convergence;
//! * the targets: ≤ 60 s natively per model (the seed's case), ≤ 10 s (the relaxed hover),
//!   ≤ 30 s (the periodic relaxed wake).
//!
//! `--quick` shrinks all (10 sections, 10° steps): a smoke test, not the targets' cases.

use super::bench::{delta, process_cpu_s, thread_cpu_s};
use super::CliError;
use crate::case::result::ModelResult;
use crate::case::{presets, Case, Model, WakeKind, DEFAULT_TREE_THETA};
use crate::driver::Simulation;
use crate::wake::tree::TreeSettings;
use std::time::Instant;

/// The speed target for `bo105-pitch-2p`, free wake, 5 revolutions, one model (s).
pub const TARGET_FREE_WAKE_S: f64 = 60.0;

fn preset(name: &str) -> Result<Case, CliError> {
    presets::preset(name).ok_or_else(|| CliError::failure(format!("preset '{name}' is missing")))
}

/// Peak resident memory of the process (MB), from `/proc/self/status` (`VmHWM`).
fn peak_memory_mb() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse::<f64>().ok().map(|kb| kb / 1024.0)
}

fn rotor(result: ModelResult) -> Result<crate::case::result::RotorModelResult, CliError> {
    match result {
        ModelResult::Rotor(r) => Ok(r),
        _ => Err(CliError::failure("not a rotor result")),
    }
}

/// The table so far, each part also written to stderr as it is measured (a full run takes
/// many minutes).
struct Table(String);

impl Table {
    fn push_str(&mut self, text: &str) {
        eprint!("{text}");
        self.0.push_str(text);
    }
}

/// The free-wake benchmark.
pub fn run(quick: bool) -> Result<String, CliError> {
    let mut s = Table(String::new());
    let shrink = |c: &mut crate::case::RotorCase| {
        if quick {
            c.solver.sections = 10;
            c.solver.azimuth_step_deg = Some(10.0);
        }
    };
    let threads = crate::wake::tree::threads();
    // 1. One snapshot, tree against direct.
    let Case::Rotor(mut snap) = preset("bo105-hover")? else { unreachable!() };
    shrink(&mut snap);
    tree_against_direct(&mut s, snap)?;
    // 2. The seed's Fig. 7 case.
    let Case::Rotor(mut fig7) = preset("bo105-pitch-2p")? else { unreachable!() };
    shrink(&mut fig7);
    fig7_free_wake(&mut s, fig7, threads, quick)?;
    // 3. The relaxed free wake of bo105-hover, to convergence.
    let Case::Rotor(mut hover) = preset("bo105-hover")? else { unreachable!() };
    shrink(&mut hover);
    relaxed_line(&mut s, hover, TARGET_RELAXED_S, quick)?;
    // 4. The periodic relaxed free wake of bo105-pitch-2p, to convergence.
    let Case::Rotor(mut pitching) = preset("bo105-pitch-2p")? else { unreachable!() };
    shrink(&mut pitching);
    relaxed_line(&mut s, pitching, TARGET_PERIODIC_RELAXED_S, quick)?;
    s.push_str(&format!(
        "  peak memory of the process: {} MB\n",
        peak_memory_mb().map_or("-".into(), |m| format!("{m:.0}"))
    ));
    s.push_str(&format!(
        "free-wake speed target (measured, not asserted): <= {TARGET_FREE_WAKE_S} s per model natively\n"
    ));
    if quick {
        s.push_str("  (QUICK cases: the target applies to the presets' resolution)\n");
    }
    Ok(s.0)
}

/// The tree code against the direct sums at every wake node of one `bo105-hover` helix
/// snapshot (`snap`, 3 wake revolutions), on one thread, at several θ.
fn tree_against_direct(s: &mut Table, mut snap: crate::case::RotorCase) -> Result<(), CliError> {
    snap.solver.wake_revolutions = Some(3.0);
    snap.solver.revolutions = Some(1.0);
    let mut sim = Simulation::new(&Case::Rotor(snap), Model::Usll).map_err(CliError::usage)?;
    sim.advance(1).map_err(|e| CliError::failure(e.to_string()))?;
    // The tree's own gain: one thread, as the direct sums run.
    crate::wake::tree::set_threads(1);
    let cpu0 = thread_cpu_s();
    let t0 = Instant::now();
    let direct = sim.wake_node_velocities(None);
    let direct_s = delta(cpu0, thread_cpu_s()).unwrap_or(t0.elapsed().as_secs_f64());
    s.push_str(&format!(
        "tree code against direct sums, bo105-hover helix ({} wake nodes, {} filaments), one thread:\n  direct {direct_s:.3} s\n",
        direct.len(),
        sim.wake_segment_count()
    ));
    for theta in [0.15, 0.2, DEFAULT_TREE_THETA, 0.3, 0.4] {
        let cpu0 = thread_cpu_s();
        let t0 = Instant::now();
        let tree = sim.wake_node_velocities(Some(TreeSettings { theta, leaf_size: TreeSettings::LEAF_SIZE }));
        let tree_s = delta(cpu0, thread_cpu_s()).unwrap_or(t0.elapsed().as_secs_f64());
        let (mut e2, mut u2) = (0.0, 0.0);
        for (t, d) in tree.iter().zip(&direct) {
            e2 += (*t - *d).length_squared();
            u2 += d.length_squared();
        }
        s.push_str(&format!(
            "  θ = {theta:<4}: {tree_s:.3} s ({:.1} x faster), relative RMS difference {:.2e}{}\n",
            direct_s / tree_s,
            (e2 / u2).sqrt(),
            if theta == DEFAULT_TREE_THETA { " (default)" } else { "" }
        ));
    }
    crate::wake::tree::set_threads(0);
    Ok(())
}

/// The seed's Fig. 7 case: `bo105-pitch-2p` with the free wake, 5 revolutions from rest,
/// each model against its prescribed wake; with `quick`, USLL on one thread and on all.
fn fig7_free_wake(
    s: &mut Table,
    mut fig7: crate::case::RotorCase,
    threads: usize,
    quick: bool,
) -> Result<(), CliError> {
    fig7.solver.revolutions = Some(5.0);
    fig7.solver.wake_revolutions = Some(5.0);
    fig7.solver.convergence_tolerance = None;
    let mut prescribed = Vec::new();
    for m in [Model::Usll, Model::Ll] {
        let mut p = Simulation::new_impulsive(&Case::Rotor(fig7.clone()), m).map_err(CliError::usage)?;
        p.run().map_err(|e| CliError::failure(e.to_string()))?;
        prescribed.push(rotor(p.result())?);
    }
    fig7.solver.wake = WakeKind::Free;
    let case = Case::Rotor(fig7.clone());
    s.push_str(&format!(
        "\nbo105-pitch-2p, free wake, 5 revolutions from rest ({} sections, {}°), one model at a time, the tree code on {threads} threads (velocity evaluated every {} steps):\n",
        fig7.solver.sections,
        fig7.solver.azimuth_step_deg.unwrap_or(0.0),
        crate::driver::setup::free_wake_update_steps(&fig7.solver, Some((360.0 / fig7.solver.azimuth_step_deg.unwrap_or(360.0)).round() as usize))
    ));
    for (m, pres) in [Model::Usll, Model::Ll].into_iter().zip(&prescribed) {
        free_wake_line(s, &case, m, pres, quick)?;
    }
    // The same rolled up beyond its near wake (`solver.free_wake_roll_up`).
    let mut rolled = fig7.clone();
    rolled.solver.free_wake_roll_up = Some(true);
    let rolled = Case::Rotor(rolled);
    s.push_str(
        "  rolled up (solver.free_wake_roll_up: true):
",
    );
    for (m, pres) in [Model::Usll, Model::Ll].into_iter().zip(&prescribed) {
        free_wake_line(s, &rolled, m, pres, quick)?;
    }
    // The threads' gain, in the same sitting: USLL on one thread and on all (the quick
    // case only: at full size that is two more runs of many minutes).
    if threads > 1 && quick {
        let walls: Vec<f64> = [1, 0]
            .into_iter()
            .map(|n| {
                crate::wake::tree::set_threads(n);
                let mut sim = Simulation::new(&case, Model::Usll).map_err(CliError::usage)?;
                let t0 = Instant::now();
                sim.run().map_err(|e| CliError::failure(e.to_string()))?;
                Ok(t0.elapsed().as_secs_f64())
            })
            .collect::<Result<_, CliError>>()?;
        crate::wake::tree::set_threads(0);
        s.push_str(&format!(
            "  usll on 1 thread {:.1} s wall, on {threads} threads {:.1} s: {:.2}x\n",
            walls[0],
            walls[1],
            walls[0] / walls[1]
        ));
    }
    Ok(())
}

/// The speed target for `bo105-hover` with the relaxed free wake, USLL, to convergence (s).
pub const TARGET_RELAXED_S: f64 = 10.0;

/// The speed target for `bo105-pitch-2p` with the periodic relaxed free wake, to
/// convergence (s).
pub const TARGET_PERIODIC_RELAXED_S: f64 = 30.0;

/// A rotor case (`hover`: `bo105-hover`, or `bo105-pitch-2p` for the periodic wake) with
/// the relaxed free wake, USLL alone, to its convergence: wall and CPU time against
/// `target` (s), the cost model's prediction, revolutions, the last update's node moves
/// and the mean thrust.
fn relaxed_line(s: &mut Table, mut hover: crate::case::RotorCase, target: f64, quick: bool) -> Result<(), CliError> {
    hover.solver.wake = WakeKind::Free;
    hover.solver.free_wake_method = Some(crate::case::FreeWakeMethod::Relaxation);
    hover.solver.models = vec![Model::Usll];
    let case = Case::Rotor(hover.clone());
    let predicted = crate::driver::cost::estimate(&case, Model::Usll).map(|e| e.seconds).unwrap_or(f64::NAN);
    let mut sim = Simulation::new(&case, Model::Usll).map_err(CliError::usage)?;
    let cpu0 = process_cpu_s();
    let t0 = Instant::now();
    sim.run().map_err(|e| CliError::failure(format!("usll stopped: {e}")))?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu = delta(cpu0, process_cpu_s());
    let r = rotor(sim.result())?;
    let moves: &[f64] = r.wake_relaxation_rms_r.as_ref().map_or(&[], |v| v.as_slice());
    let last =
        moves.iter().rev().take(r.wake_relaxations_per_update.unwrap_or(1) as usize).fold(0.0f64, |m, &x| m.max(x));
    s.push_str(&format!(
        "\n{}, relaxed free wake ({} sections, {}°), usll to convergence: {wall:.1} s wall, {} s cpu (cost model, one core, at most {} revolutions: {predicted:.1} s) {}\n        {} revolutions, largest node move of the last update {last:.1e} R, mean thrust {:.1} N\n",
        hover.name,
        hover.solver.sections,
        hover.solver.azimuth_step_deg.unwrap_or(0.0),
        cpu.map_or("-".into(), |c| format!("{c:.1}")),
        hover.solver.revolutions.unwrap_or(0.0),
        if quick { "" } else { super::bench::verdict(wall <= target) },
        r.convergence.revolutions_run,
        r.mean_last_rev.thrust_n,
    ));
    Ok(())
}

/// One model's free-wake run of `case` timed, beside its prescribed-wake result `pres`.
fn free_wake_line(
    s: &mut Table,
    case: &Case,
    m: Model,
    pres: &crate::case::result::RotorModelResult,
    quick: bool,
) -> Result<(), CliError> {
    let predicted = crate::driver::cost::estimate(case, m).map(|e| e.seconds).unwrap_or(f64::NAN);
    let mut sim = Simulation::new(case, m).map_err(CliError::usage)?;
    let cpu0 = process_cpu_s();
    let t0 = Instant::now();
    sim.run().map_err(|e| CliError::failure(format!("{} stopped: {e}", m.key())))?;
    let wall = t0.elapsed().as_secs_f64();
    let cpu = delta(cpu0, process_cpu_s());
    let free = rotor(sim.result())?;
    let h2 = |r: &crate::case::result::RotorModelResult| {
        r.harmonics.iter().find(|h| h.per_rev == 2.0).map(|h| (h.thrust_amplitude_n, h.thrust_phase_deg))
    };
    let (fa, fp) = h2(&free).unwrap_or((f64::NAN, f64::NAN));
    let (pa, pp) = h2(pres).unwrap_or((f64::NAN, f64::NAN));
    let (ft, pt) = (free.mean_last_rev.thrust_n, pres.mean_last_rev.thrust_n);
    s.push_str(&format!(
        "  {:<5} {wall:.1} s wall, {} s cpu of all threads (cost model, one core: {predicted:.1} s) {}\n",
        m.key(),
        cpu.map_or("-".into(), |c| format!("{c:.1}")),
        if quick { "" } else { super::bench::verdict(wall <= TARGET_FREE_WAKE_S) }
    ));
    s.push_str(&format!(
        "        last revolution: mean thrust {ft:.1} N (prescribed {pt:.1} N, {:+.1}%), 2/rev {fa:.1} N at {fp:.1}° (prescribed {pa:.1} N at {pp:.1}°)\n",
        100.0 * (ft / pt - 1.0)
    ));
    Ok(())
}
