//! The vortex lattice behind one lifting line (blade 0; the other blades are symmetry
//! images, see `solver`): where the rows are and what strengths their filaments carry.
//! How the rows move is the business of a wake model ([`super::model`]).
//!
//! Nodes are stored in rows, newest first. At time step `n` the current trailing-edge line
//! `W_0` belongs to the blade; row `i ≥ 1` was the trailing edge at step `n − i` and has
//! since been convected. The panel between rows `i−1` and `i` is a vortex ring whose
//! strength `G_i` is the bound circulation the blade had when row `i` left it:
//! `G_i = Γ(t_{n−i})`. Adjacent rings make
//!
//! * **trailed** filaments along span node `k`, `W_{i−1,k} → W_{i,k}`, of strength
//!   `G_{i,k−1} − G_{i,k}` (spanwise differences; `G` is 0 beyond the tips), and
//! * **shed** filaments along row `i`, `W_{i,j} → W_{i,j+1}`, of strength
//!   `G_{i+1,j} − G_{i,j}` (time differences).
//!
//! Rows older than a set number are merged in growing groups for the induced velocity on
//! the blades, so a long far wake costs little.
//!
//! The oldest row's closing filament, `−G` of its ring, is the **starting vortex** while the
//! oldest row is the line the system started from (an impulsive start, nothing dropped
//! yet): it is emitted, so that the lattice's total circulation stays zero (Kelvin). Once
//! rows have been dropped, or when the wake was laid as a developed one
//! ([`WakeLattice::truncated`]), it is left out: a truncated wake ends in open trailed
//! lines, not in a spurious ring edge. The blade's own ring (bound vortex at the quarter
//! chord, chordwise sides to the trailing edge, trailing-edge segment) is built by the
//! solver, because its strength is the unknown of the time step.

use crate::wake::biot_savart::Segments;
use glam::DVec3;
use std::collections::VecDeque;
use std::ops::Range;

/// How far-wake rows are merged for the induced velocity on the blades: the first `fine`
/// rows stay single; beyond, groups double in size every further `fine` rows of age, up to
/// `max` rows. For a rotor `fine` is one revolution and `max` spans at most
/// 20° of azimuth (the driver's choice: see the README's study of the merged polygon's
/// error, +0.3% thrust on `bo105-hover` at 20°, +1.1% at 40°). With `uniform`, the rows
/// from `fine` up to its end come in groups of one size first (the relaxed free wake's
/// vortices at their own age step, [`crate::wake::model::RelaxedWake`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Merging {
    /// Rows kept single.
    pub fine: usize,
    /// The most rows in one group.
    pub max: usize,
    /// `Some((end, size))`: the rows from `fine` to `end` in groups of `size` rows (the last
    /// cut at `end`); the doubling rule from `end` on.
    pub uniform: Option<(usize, usize)>,
}

impl Merging {
    /// No merging: every row single.
    pub const NONE: Merging = Merging { fine: usize::MAX, max: 1, uniform: None };

    /// The first `fine` rows single, then groups doubling every `fine` rows up to `max`.
    pub const fn doubling(fine: usize, max: usize) -> Merging {
        Merging { fine, max, uniform: None }
    }
}

/// Lamb-Oseen's constant in the core-growth law (the same `α` as the Lamb-Oseen kernel's).
pub const CORE_GROWTH_ALPHA: f64 = crate::wake::biot_savart::LAMB_OSEEN_ALPHA;

/// The core radius (m) of a filament of age `age` (s) that started with radius `r0` (m),
/// growing by `growth` = `4 α δ ν` (m²/s): the Lamb-Oseen / Squire law
/// `r_c² = r₀² + 4 α δ ν t` (Bhagwat & Leishman 2002; OpenFAST OLAF's core spreading).
/// With `growth = 0` it is `r0` exactly.
pub fn core_radius(r0: f64, growth: f64, age: f64) -> f64 {
    if growth == 0.0 {
        r0
    } else {
        libm::sqrt(r0 * r0 + growth * age.max(0.0))
    }
}

/// The core radii of a lattice's filaments: each starts at `r0` of where it left the blade
/// (its span node for a trailed filament, its section for a shed one: a fraction of the
/// local chord) and grows with its age ([`core_radius`]). Row `i` (0-based, newest first) is
/// `(i + 1) Δt` old when the blade samples it; a trailed filament between rows takes the
/// age of its midpoint. The radii are written into every [`Segments`] the lattice emits,
/// so every velocity routine reads them per segment.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Cores {
    /// `r₀` of the filament trailed from each span node (m), `sections + 1` values.
    pub node: Vec<f64>,
    /// `r₀` of each section's shed (and bound) filaments (m).
    pub section: Vec<f64>,
    /// `4 α δ ν` (m²/s); 0: no growth.
    pub growth: f64,
    /// The time step (s) that converts a row's index into its age.
    pub dt: f64,
}

impl Cores {
    /// One radius `rc` for every filament, no growth.
    pub fn uniform(rc: f64, sections: usize) -> Self {
        Self { node: vec![rc; sections + 1], section: vec![rc; sections], growth: 0.0, dt: 0.0 }
    }

    /// Radius of node `k`'s trailed filament at an age of `steps` time steps.
    pub fn trailed(&self, k: usize, steps: f64) -> f64 {
        core_radius(self.node[k], self.growth, steps * self.dt)
    }

    /// Radius of section `j`'s shed filament at an age of `steps` time steps.
    pub fn shed(&self, j: usize, steps: f64) -> f64 {
        core_radius(self.section[j], self.growth, steps * self.dt)
    }
}

/// One row of wake nodes (one per span node).
#[derive(Clone, Debug, PartialEq)]
pub struct WakeRow {
    /// Node positions now (m).
    pub pos: Vec<DVec3>,
    /// Velocity of each node at the previous step (m/s), kept for a wake model whose
    /// time integration needs it (the free wake's Adams-Bashforth step); `None` until
    /// the model has moved the row once.
    pub vel_prev: Option<Vec<DVec3>>,
    /// Rate (m/s) at which each node moves between the wake model's velocity evaluations
    /// (the free wake's Adams-Bashforth combination of its last two evaluations); `None`
    /// until the model has evaluated the row once.
    pub rate: Option<Vec<DVec3>>,
    /// Ring strength `G` of the panel ahead of this row, per section (m²/s).
    pub gamma: Vec<f64>,
    /// The row's nodes on a second laying that shares the lattice's strengths
    /// ([`WakeLattice::share`]): `None` unless the wake is laid so. It differs from
    /// [`Self::pos`] at a few nodes only (a semi-empirical wake's node at its split: on
    /// the tip vortex in [`Self::pos`], on the inboard sheet here).
    pub alt: Option<Vec<DVec3>>,
}

/// The strength of the filament trailed from span node `k` (`0..=sections`) by rings of
/// strengths `gamma` (one per section): `G_{k−1} − G_k`, with `G = 0` beyond the tips. The
/// blade's own ring (see `solver`) and every wake row use it.
pub fn trailed_strength(gamma: &[f64], k: usize) -> f64 {
    let left = if k > 0 { gamma[k - 1] } else { 0.0 };
    let right = if k < gamma.len() { gamma[k] } else { 0.0 };
    left - right
}

/// How `rows` wake rows (newest first) are grouped for the induced velocity on the blades
/// ([`Merging`]): the far wake, whose velocity at the blades varies slowly, is represented
/// by longer filaments at a cost that grows only slowly with its length. A group's size
/// depends only on the age of its first row, so the groups of a shorter wake are those of
/// a longer one, the last possibly cut short.
pub fn groups(rows: usize, merging: Merging) -> Vec<Range<usize>> {
    let mut out = Vec::new();
    let mut i = 0;
    while i < rows {
        let end = (i + group_size(i, merging)).min(rows);
        out.push(i..end);
        i = end;
    }
    out
}

/// The size of the group whose first row is row `i` (see [`groups`]).
pub fn group_size(i: usize, merging: Merging) -> usize {
    let Merging { fine, max, uniform } = merging;
    if fine == 0 || i < fine {
        1
    } else if let Some((end, size)) = uniform.filter(|&(end, _)| i < end) {
        size.max(1).min(end - i)
    } else {
        (1usize << (i / fine).min(10)).min(max.max(1))
    }
}

/// One line of shed filaments ([`WakeLattice::shed_lines`]): where it lies, how old it is
/// and each section's strength.
#[derive(Clone, Debug, PartialEq)]
pub struct ShedLine {
    /// The lattice row it lies on; `None`: the trailing edge `W_0`.
    pub row: Option<usize>,
    /// Its age in time steps (0 on the trailing edge).
    pub age: usize,
    /// Each section's shed circulation (m²/s), along `W_{i,j} → W_{i,j+1}`.
    pub strength: Vec<f64>,
}

/// The wake of one lifting line.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct WakeLattice {
    /// Rows, newest (`W_1`) first.
    pub rows: VecDeque<WakeRow>,
    /// True once the oldest row is no longer the line the system started from (rows were
    /// dropped, or the wake was laid as an already developed one): the oldest row's
    /// closing filament, the starting vortex, is then left out.
    pub truncated: bool,
    /// The share of every filament's strength carried on the rows' second laying
    /// ([`WakeRow::alt`]) where that laying puts the filament elsewhere: the lattice is
    /// then the superposition `(1 − s)·(laid at pos) + s·(laid at alt)` of two lattices of
    /// the same strengths, each of which keeps Helmholtz's laws, so a filament in the same
    /// place in both is one filament of its whole strength ([`push_shared`]). 0 (and no
    /// `alt`): one laying.
    pub share: f64,
}

/// Appends the filament `a → b` of strength `g` (core `rc`) of a lattice laid twice
/// ([`WakeLattice::share`]): where its second laying `other` puts it elsewhere, as two,
/// `(1 − share) g` on `a → b` and `share g` on `other`; otherwise (or with no second
/// laying) once, whole.
pub fn push_shared(
    out: &mut Segments,
    (a, b): (DVec3, DVec3),
    other: Option<(DVec3, DVec3)>,
    share: f64,
    g: f64,
    rc: f64,
) {
    match other {
        Some((a2, b2)) if (a2, b2) != (a, b) => {
            out.push(a, b, (1.0 - share) * g, rc);
            out.push(a2, b2, share * g, rc);
        }
        _ => out.push(a, b, g, rc),
    }
}

impl WakeLattice {
    /// Number of rows.
    pub fn len(&self) -> usize {
        self.rows.len()
    }

    /// True before the first release.
    pub fn is_empty(&self) -> bool {
        self.rows.is_empty()
    }

    /// Releases the trailing-edge line `te` with ring strength `gamma`, and drops rows
    /// beyond `max_rows`.
    pub fn release(&mut self, te: &[DVec3], gamma: &[f64], max_rows: usize) {
        self.rows.push_front(WakeRow {
            pos: te.to_vec(),
            vel_prev: None,
            rate: None,
            gamma: gamma.to_vec(),
            alt: None,
        });
        while self.rows.len() > max_rows {
            self.rows.pop_back();
            self.truncated = true;
        }
    }

    /// The rows that make the filaments, merged in the groups of [`groups`]. Returns
    /// `(rows of the group, ring strength)`: a group carries the mean of its rings'
    /// strengths over the merged panel (the same trailed circulation per unit length of
    /// wake; the group's shed circulation lands on its last row).
    pub fn coarse_rows(&self, merging: Merging) -> Vec<(Range<usize>, Vec<f64>)> {
        groups(self.rows.len(), merging)
            .into_iter()
            .map(|r| {
                let n = r.len() as f64;
                let mut g = vec![0.0; self.rows[r.start].gamma.len()];
                for row in self.rows.range(r.clone()) {
                    for (a, b) in g.iter_mut().zip(&row.gamma) {
                        *a += b / n;
                    }
                }
                (r, g)
            })
            .collect()
    }

    /// Appends the wake's trailed filaments, given the current trailing edge `te` (`W_0`);
    /// far rows are merged (see [`groups`]).
    pub fn trailed(&self, te: &[DVec3], cores: &Cores, merging: Merging, out: &mut Segments) {
        self.trailed_from(te, cores, merging, 0, out);
    }

    /// [`Self::trailed`] without the first `skip` groups (their filaments are left out,
    /// the later ones keep their places).
    pub fn trailed_from(&self, te: &[DVec3], cores: &Cores, merging: Merging, skip: usize, out: &mut Segments) {
        for (group, gamma) in self.coarse_rows(merging).into_iter().skip(skip) {
            self.push_trailed_group(te, &group, &gamma, cores, out);
        }
    }

    /// Appends the trailed filaments of the row group `group` (lattice rows; its panels
    /// from the trailing edge `te` or the row before the group to its last row) at ring
    /// strengths `gamma`, where not zero, each on both layings where the lattice has two
    /// ([`push_shared`]).
    pub fn push_trailed_group(
        &self,
        te: &[DVec3],
        group: &Range<usize>,
        gamma: &[f64],
        cores: &Cores,
        out: &mut Segments,
    ) {
        let (ahead, ahead_alt) = match group.start {
            0 => (te, None),
            i => (&self.rows[i - 1].pos[..], self.rows[i - 1].alt.as_deref()),
        };
        let row = &self.rows[group.end - 1];
        let age = 0.5 * (group.start + group.end) as f64;
        for (k, (&a, &b)) in ahead.iter().zip(&row.pos).enumerate() {
            let g = trailed_strength(gamma, k);
            if g != 0.0 {
                let other = row.alt.as_deref().map(|r| (ahead_alt.unwrap_or(ahead)[k], r[k]));
                push_shared(out, (a, b), other, self.share, g, cores.trailed(k, age));
            }
        }
    }

    /// True when the oldest row's closing filament (the starting vortex, `−G` of the oldest
    /// group) belongs to the wake: see the module docs.
    pub fn has_starting_vortex(&self) -> bool {
        !self.truncated && !self.rows.is_empty()
    }

    /// The wake's shed filaments whose strength is known at this step, line by line: the
    /// part `+G_1` on the trailing edge `W_0` (age 0), `G_{i+1} − G_i` on the later rows
    /// (merged like [`Self::trailed`]; age: the row's index + 1 steps) and, while the wake
    /// is whole, the starting vortex `−G` on the oldest row. [`Self::shed`] emits exactly
    /// these; a sampler that needs each filament's age and section reads them here.
    pub fn shed_lines(&self, merging: Merging) -> Vec<ShedLine> {
        let rows = self.coarse_rows(merging);
        let mut out = Vec::with_capacity(rows.len() + 1);
        let Some(first) = rows.first() else {
            return out;
        };
        out.push(ShedLine { row: None, age: 0, strength: first.1.clone() });
        for w in rows.windows(2) {
            let (end, g_row, g_next) = (w[0].0.end, &w[0].1, &w[1].1);
            let strength = g_next.iter().zip(g_row).map(|(a, b)| a - b).collect();
            out.push(ShedLine { row: Some(end - 1), age: end, strength });
        }
        if self.has_starting_vortex() {
            let (range, g) = rows.last().expect("not empty");
            out.push(ShedLine { row: Some(range.end - 1), age: range.end, strength: g.iter().map(|x| -x).collect() });
        }
        out
    }

    /// [`Self::shed_lines`] as a planar 2D wake behind each section holds them (Theodorsen's,
    /// whose time-domain `C(k)` remembers every filament ever shed): the same lines and,
    /// for a wake that started at rest `since_rest` steps ago (`None`: one laid developed,
    /// whose 2D start lies infinitely far), the starting vortex after the lattice dropped
    /// it: `−G` of the oldest group, `since_rest` steps old (`row`: the oldest row kept; the
    /// 2D wake reads only its age and strengths). The shed vorticity dropped between the
    /// two ends is lumped into it: it lies beyond the kept wake either way.
    pub fn planar_lines(&self, merging: Merging, since_rest: Option<usize>) -> Vec<ShedLine> {
        let mut lines = self.shed_lines(merging);
        lines.extend(self.dropped_start(&self.coarse_rows(merging), since_rest));
        lines
    }

    /// The one line [`Self::planar_lines`] adds to [`Self::shed_lines`]: for a wake that
    /// started at rest `since_rest` steps ago and has since dropped rows, the starting
    /// vortex `−G` of the oldest of its row groups `coarse` ([`Self::coarse_rows`]),
    /// `since_rest` steps old; `None` otherwise.
    pub fn dropped_start(&self, coarse: &[(Range<usize>, Vec<f64>)], since_rest: Option<usize>) -> Option<ShedLine> {
        let (steps, (range, g)) = (since_rest.filter(|_| self.truncated)?, coarse.last()?);
        Some(ShedLine { row: Some(range.end - 1), age: steps, strength: g.iter().map(|x| -x).collect() })
    }

    /// Appends the wake's shed filaments whose strength is known at this step
    /// ([`Self::shed_lines`]), given the current trailing edge `te` (`W_0`); zero
    /// strengths are left out.
    pub fn shed(&self, te: &[DVec3], cores: &Cores, merging: Merging, out: &mut Segments) {
        for line in self.shed_lines(merging) {
            self.push_shed_line(te, line.row, &line.strength, line.age as f64, cores, out);
        }
    }

    /// Appends shed filaments of strengths `strength` (one per section) along lattice row
    /// `row` (`None`: the trailing edge `te`), `age` steps old, where not zero, each on both
    /// layings where the lattice has two ([`push_shared`]).
    pub fn push_shed_line(
        &self,
        te: &[DVec3],
        row: Option<usize>,
        strength: &[f64],
        age: f64,
        cores: &Cores,
        out: &mut Segments,
    ) {
        let (pos, alt) = match row {
            None => (te, None),
            Some(i) => (&self.rows[i].pos[..], self.rows[i].alt.as_deref()),
        };
        for (j, &g) in strength.iter().enumerate() {
            if g != 0.0 {
                let other = alt.map(|a| (a[j], a[j + 1]));
                push_shared(out, (pos[j], pos[j + 1]), other, self.share, g, cores.shed(j, age));
            }
        }
    }

    /// Number of filaments (trailed + shed) the lattice holds.
    pub fn segment_count(&self) -> usize {
        self.rows.iter().map(|r| 2 * r.pos.len() - 1).sum()
    }
}
