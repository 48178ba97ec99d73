//! The blade's own vortex ring, one per section, whose strength is the step's unknown bound
//! circulation: the bound vortex on the quarter-chord line, two chordwise sides to the
//! trailing edge, and the trailing-edge segment (which becomes the newest shed vortex).
//! The one place that says which points the ring joins and in which sense.
//!
//! Ring `m` runs `qc_m → qc_{m+1}` (bound), `qc_{m+1} → te_{m+1}` (right side),
//! `te_{m+1} → te_m` (trailing edge), `te_m → qc_m` (left side): a positive `Γ_m` is the
//! bound circulation that lifts. Where two rings meet, their sides merge into one chordwise
//! filament `qc_k → te_k` of strength `Γ_{k−1} − Γ_k` ([`crate::wake::lattice::trailed_strength`]).

use super::BladePose;
use glam::DVec3;

/// The segments of section `m`'s ring in `pose`, each as `(from, to)`.
pub struct BladeRing;

impl BladeRing {
    /// The bound vortex of section `m`.
    pub fn bound(pose: &BladePose, m: usize) -> (DVec3, DVec3) {
        (pose.qc[m], pose.qc[m + 1])
    }

    /// The chordwise filament at span node `k`, leading to trailing edge.
    pub fn chordwise(pose: &BladePose, k: usize) -> (DVec3, DVec3) {
        (pose.qc[k], pose.te[k])
    }

    /// The two chordwise sides of ring `m` in its own sense: `te_m → qc_m` and
    /// `qc_{m+1} → te_{m+1}`.
    pub fn sides(pose: &BladePose, m: usize) -> [(DVec3, DVec3); 2] {
        let (q0, t0) = Self::chordwise(pose, m);
        [(t0, q0), Self::chordwise(pose, m + 1)]
    }

    /// The trailing-edge segment of ring `m`, `te_{m+1} → te_m`.
    pub fn trailing_edge(pose: &BladePose, m: usize) -> (DVec3, DVec3) {
        (pose.te[m + 1], pose.te[m])
    }
}
