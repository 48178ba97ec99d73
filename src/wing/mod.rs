//! Fixed wings in a uniform freestream: where theory gives exact answers for the 3D
//! machinery (Prandtl's elliptic wing, Theodorsen in the high-aspect-ratio limit,
//! Sclavounos' unsteady elliptic wing).
//!
//! The wing spans `y ∈ [−s/2, s/2]` with a straight quarter-chord line on `x = 0`; the
//! freestream `U` is along `+x`, lift along `+z`. Section frame: `t̂ = x̂`, `n̂ = ẑ`. The
//! kinematic downwash is that of rotor sections (see `rotor`) with `φ0 = 0`, `V = U`:
//! `Q_kin = α − ḣ/U + (1/2 − a) b α̇ / U` with heave `h` positive up. The airfoil is a flat
//! plate (`a0 = 2π`, incompressible, no profile drag).
//!
//! Layer rule: `wing` uses `solver` (the [`LiftingSystem`] it implements) and
//! [`crate::motion`]; never the case files, the command line or the browser binding.

use crate::motion::{eval_sum, interpolate, Harmonic};
use crate::solver::{BladePose, LiftingSystem, SectionConstants, StepLoads};
use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// The chord distribution of a wing.
#[derive(Clone, Debug, PartialEq)]
pub enum Planform {
    /// The root chord everywhere.
    Rectangular,
    /// `c0 √(1 − (2y/s)²)`.
    Elliptic,
    /// Chord (m) against `|y|` (m), linear in between.
    Table(Vec<[f64; 2]>),
}

/// Everything that defines a wing and its motion, in SI units and radians.
#[derive(Clone, Debug)]
pub struct WingInput {
    /// Span (m).
    pub span: f64,
    /// Root chord (m).
    pub root_chord: f64,
    /// Chord distribution.
    pub planform: Planform,
    /// Pitch axis as a fraction of the chord from the leading edge.
    pub pitch_axis_chord_fraction: f64,
    /// Freestream speed (m/s).
    pub freestream: f64,
    /// Air density (kg/m³).
    pub rho: f64,
    /// Angle of attack (rad).
    pub alpha: f64,
    /// Heave harmonics (m, positive up).
    pub heave: Vec<Harmonic>,
    /// Pitch harmonics (rad, nose up).
    pub pitch: Vec<Harmonic>,
    /// Sections across the span.
    pub sections: usize,
}

/// A wing ready to run, SI units.
#[derive(Clone, Debug)]
pub struct Wing {
    /// Span (m).
    pub span: f64,
    /// Planform area (m²).
    pub area: f64,
    /// Freestream speed (m/s).
    pub speed: f64,
    /// Air density (kg/m³).
    pub rho: f64,
    /// Angle of attack (rad).
    pub alpha: f64,
    /// Span nodes (m).
    pub nodes_y: Vec<f64>,
    /// Section centres (m).
    pub y: Vec<f64>,
    /// Chord at the nodes (m).
    pub chord_nodes: Vec<f64>,
    /// Heave harmonics (m).
    pub heave: Vec<Harmonic>,
    /// Pitch harmonics (rad).
    pub pitch: Vec<Harmonic>,
    consts: SectionConstants,
    images: Vec<DMat3>,
}

impl Wing {
    /// Builds the wing. Nodes follow a cosine spacing (fine at both tips).
    pub fn new(input: WingInput) -> Self {
        let n = input.sections;
        let s = input.span;
        let c0 = input.root_chord;
        let chord_at = |y: f64| -> f64 {
            let e = (2.0 * y / s).abs().min(1.0);
            match &input.planform {
                Planform::Table(t) => interpolate(t, y.abs()),
                Planform::Rectangular => c0,
                Planform::Elliptic => c0 * libm::sqrt(1.0 - e * e),
            }
        };
        let nodes_y: Vec<f64> = (0..=n).map(|k| -0.5 * s * libm::cos(PI * k as f64 / n as f64)).collect();
        let y: Vec<f64> = nodes_y.windows(2).map(|p| 0.5 * (p[0] + p[1])).collect();
        let width: Vec<f64> = nodes_y.windows(2).map(|p| p[1] - p[0]).collect();
        let chord_nodes: Vec<f64> = nodes_y.iter().map(|&v| chord_at(v)).collect();
        // Section chord: the mean over the section (exact area for any planform).
        let chord: Vec<f64> = nodes_y
            .windows(2)
            .map(|p| {
                let m = 64;
                (0..m).map(|i| chord_at(p[0] + (p[1] - p[0]) * (i as f64 + 0.5) / m as f64)).sum::<f64>() / m as f64
            })
            .collect();
        let area = chord.iter().zip(&width).map(|(c, w)| c * w).sum();
        let a = 2.0 * input.pitch_axis_chord_fraction - 1.0;
        let consts = SectionConstants {
            semichord: chord.iter().map(|c| 0.5 * c).collect(),
            width,
            speed: vec![input.freestream; n],
            lift_factor: vec![2.0 * PI; n],
            pitch_axis: vec![a; n],
        };
        Self {
            span: s,
            area,
            speed: input.freestream,
            rho: input.rho,
            alpha: input.alpha,
            nodes_y,
            y,
            chord_nodes,
            heave: input.heave,
            pitch: input.pitch,
            consts,
            images: vec![DMat3::IDENTITY],
        }
    }

    /// The air far from the wing (m/s): `U x̂`.
    pub fn freestream(&self) -> DVec3 {
        DVec3::X * self.speed
    }

    /// Total lift (N) of a step's loads.
    pub fn lift(&self, loads: &StepLoads) -> f64 {
        loads.force.iter().zip(&self.consts.width).map(|(f, w)| f.z * w).sum()
    }

    /// Lift coefficient `L / (½ ρ U² S)`.
    pub fn cl(&self, lift: f64) -> f64 {
        lift / (0.5 * self.rho * self.speed * self.speed * self.area)
    }
}

impl LiftingSystem for Wing {
    fn sections(&self) -> &SectionConstants {
        &self.consts
    }
    fn images(&self) -> &[DMat3] {
        &self.images
    }
    fn pose(&self, t: f64, pose: &mut BladePose) {
        let a = self.consts.pitch_axis[0];
        pose.qc = self.nodes_y.iter().map(|&y| DVec3::new(0.0, y, 0.0)).collect();
        pose.te = self.nodes_y.iter().zip(&self.chord_nodes).map(|(&y, &c)| DVec3::new(0.75 * c, y, 0.0)).collect();
        let (th, th_d, th_dd) = eval_sum(&self.pitch, t);
        let (_, h_d, h_dd) = eval_sum(&self.heave, t);
        let n = self.y.len();
        pose.mid = (0..n).map(|j| DVec3::new(0.5 * self.consts.semichord[j], self.y[j], 0.0)).collect();
        pose.t_hat = vec![DVec3::X; n];
        pose.n_hat = vec![DVec3::Z; n];
        let u = self.speed;
        pose.q_kin =
            (0..n).map(|j| self.alpha + th - h_d / u + (0.5 - a) * self.consts.semichord[j] * th_d / u).collect();
        pose.di_kin_dt =
            (0..n).map(|j| 0.5 * PI * (th_d - h_dd / u - a * self.consts.semichord[j] * th_dd / u)).collect();
        pose.dq_kin_dxi = (0..n).map(|j| self.consts.semichord[j] * th_d / u).collect();
    }
    fn drag_coefficient(&self, _j: usize, _alpha: f64) -> f64 {
        0.0
    }
    fn camber_q(&self, _j: usize) -> f64 {
        0.0
    }
    fn axial_force(&self, loads: &StepLoads) -> f64 {
        self.lift(loads)
    }
    /// The lattice stays on the plane of the wing, which does not move.
    fn rigid_spin(&self) -> Option<f64> {
        Some(0.0)
    }
}
