//! What the lifting lines ([`super::Solver`]) and the lifting surface ([`super::Uvlm`])
//! share about induced velocities: the sums over the blade images, the core a blade sees
//! its own lattice with, and the field of every filament that a free wake moves in
//! ([`SystemField`]). Free functions and a small struct of plain arrays, independent of
//! either solver's state.
//!
//! Every rotor blade moves as blade 0 turned by `R_b` about `+z`
//! ([`super::LiftingSystem::images`], the identity first), so only blade 0's filaments are
//! stored and a velocity at `x` is `Σ_b R_b u_0(R_bᵀ x)` ([`on_images`]).

use super::{BladePose, BladeRing};
use crate::wake::biot_savart::{self, CoreModel, Segments};
use crate::wake::lattice::{trailed_strength, Cores, Merging, WakeLattice};
use crate::wake::model::InducedField;
use crate::wake::tree::{SegmentTree, TreeSettings};
use glam::{DMat3, DVec3};

/// How a blade sees its own wake and ring (trailed filaments on its lifting line, shed ones
/// at its probes, a surface's rings and wake at its collocation points): as singular line
/// vortices, as a lifting line's horseshoes are (see the module docs of `solver`, *The
/// tip*). The other blades' filaments, and every filament seen by the wake, keep the run's
/// core.
pub(super) const OWN_CORE: CoreModel = CoreModel::None;

/// The velocity at `x` of blade 0's filaments on every blade, `velocity(y, core)` the
/// velocity they induce at `y` with core model `core`: `Σ_b R_b v(R_bᵀ x)`, blade 0 (the
/// identity, unturned) with `own`, the others with `others`. A class given `None` is left
/// out.
pub(super) fn on_images(
    images: &[DMat3],
    x: DVec3,
    own: Option<CoreModel>,
    others: Option<CoreModel>,
    velocity: impl Fn(DVec3, CoreModel) -> DVec3,
) -> DVec3 {
    let mut u = match own {
        Some(core) => velocity(x, core),
        None => DVec3::ZERO,
    };
    if let Some(cm) = others {
        for r in &images[1..] {
            u += *r * velocity(r.transpose() * x, cm);
        }
    }
    u
}

/// Blade 0's own filaments in `pose` with bound circulation `gamma`: bound vortices, the
/// ring's chordwise filaments and trailing edge.
pub(super) fn blade_segments(pose: &BladePose, gamma: &[f64], cores: &Cores) -> Segments {
    let n = gamma.len();
    let mut s = Segments::with_capacity(4 * n);
    for (j, &g) in gamma.iter().enumerate() {
        let (a, b) = BladeRing::bound(pose, j);
        s.push(a, b, g, cores.section[j]);
    }
    for k in 0..=n {
        let g = trailed_strength(gamma, k);
        if g != 0.0 {
            let (a, b) = BladeRing::chordwise(pose, k);
            s.push(a, b, g, cores.node[k]);
        }
    }
    for (j, &g) in gamma.iter().enumerate() {
        let (a, b) = BladeRing::trailing_edge(pose, j);
        s.push(a, b, g, cores.section[j]);
    }
    s
}

/// The tree of blade 0's filaments `segs` on every image (leaves of `leaf_size`).
pub(crate) fn system_tree(images: &[DMat3], segs: &Segments, leaf_size: usize) -> SegmentTree {
    let mut all = Segments::with_capacity(segs.len() * images.len());
    for r in images {
        for i in 0..segs.len() {
            let (a, b, g, rc) = segs.get(i);
            all.push(*r * a, *r * b, g, rc);
        }
    }
    SegmentTree::build(&all, leaf_size)
}

/// The induced velocity of the whole system at the end of a step, for a wake model that
/// asks (the free wake): blade 0's own filaments (`blade`: a lifting line's bound vortices
/// and ring, a surface's rings) and its wake from `origin` (the trailing edge, or the
/// surface's shed line) on, on every image. Every filament keeps the run's core.
pub(super) struct SystemField<'a> {
    /// Blade 0's filaments other than the wake, with their strengths.
    pub blade: Segments,
    /// A lifting line's pose, whose [`blade_segments`] `blade` is: the field can then carry
    /// another bound circulation ([`InducedField::with_bound`]); `None` for a surface.
    pub line: Option<&'a BladePose>,
    /// Where the wake's newest row attaches.
    pub origin: &'a [DVec3],
    /// The blades' rotations (the identity first).
    pub images: &'a [DMat3],
    pub core_model: CoreModel,
    pub cores: &'a Cores,
    /// The tree code for many points at once (`None`: the direct sums).
    pub tree: Option<TreeSettings>,
}

impl SystemField<'_> {
    /// Every filament of blade 0: its own, then the wake's trailed and shed ones, those on
    /// one line merged and those of no length left out ([`Segments::compacted`]: a wake
    /// without coincident nodes, as a time-marched free wake's, keeps every filament).
    fn segments(&self, wake: &WakeLattice, merging: Merging) -> Segments {
        let mut segs = Segments::with_capacity(self.blade.len() + wake.segment_count());
        for i in 0..self.blade.len() {
            let (a, b, g, rc) = self.blade.get(i);
            segs.push(a, b, g, rc);
        }
        wake.trailed(self.origin, self.cores, merging, &mut segs);
        wake.shed(self.origin, self.cores, merging, &mut segs);
        segs.compacted()
    }

    /// The velocity (m/s) at every node of `wake` (newest row first).
    pub fn node_velocities(&self, wake: &WakeLattice) -> Vec<DVec3> {
        let points: Vec<DVec3> = wake.rows.iter().flat_map(|r| r.pos.iter().copied()).collect();
        self.velocities(wake, &points)
    }
}

impl InducedField for SystemField<'_> {
    fn sampler<'a>(&'a self, wake: &'a WakeLattice) -> Box<dyn Fn(DVec3) -> DVec3 + 'a> {
        let segs = self.segments(wake, Merging::NONE);
        let cm = self.core_model;
        Box::new(move |p| {
            on_images(self.images, p, Some(cm), Some(cm), |y, c| biot_savart::induced_velocity(y, &segs, c))
        })
    }

    /// With a tree: one tree over every image's filaments (blade 0's turned onto each
    /// blade), so a far cluster holds all blades' wake below it; without, the direct sums.
    fn velocities(&self, wake: &WakeLattice, points: &[DVec3]) -> Vec<DVec3> {
        self.velocities_merged(wake, points, Merging::NONE)
    }

    fn with_bound(&self, gamma: &[f64]) -> Option<Box<dyn InducedField + '_>> {
        let pose = self.line?;
        Some(Box::new(SystemField { blade: blade_segments(pose, gamma, self.cores), ..*self }))
    }

    fn velocities_merged(&self, wake: &WakeLattice, points: &[DVec3], merging: Merging) -> Vec<DVec3> {
        let segs = self.segments(wake, merging);
        let Some(tree) = self.tree else {
            let cm = self.core_model;
            return points
                .iter()
                .map(|&p| {
                    on_images(self.images, p, Some(cm), Some(cm), |y, c| biot_savart::induced_velocity(y, &segs, c))
                })
                .collect();
        };
        let tree_segs = system_tree(self.images, &segs, tree.leaf_size);
        let mut out = vec![DVec3::ZERO; points.len()];
        tree_segs.velocity_many(points, self.core_model, tree.theta, &mut out);
        out
    }
}
