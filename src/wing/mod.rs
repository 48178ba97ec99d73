//! Fixed wings in a uniform freestream: where theory gives exact answers for the 3D
//! machinery (Prandtl's elliptic wing, Theodorsen in the high-aspect-ratio limit,
//! Sclavounos' unsteady elliptic wing).
//!
//! The wing spans `y ∈ [−s/2, s/2]` with a straight quarter-chord line on `x = 0`; the
//! freestream `U` is along `+x`, lift along `+z`. Section frame: `t̂ = x̂`, `n̂ = ẑ`. The
//! kinematic downwash is that of rotor sections (see `rotor`) with `φ0 = 0`, `V = U`:
//! `Q_kin = α − ḣ/U + (1/2 − a) b α̇ / U` with heave `h` positive up. The airfoil is a flat
//! plate (`a0 = 2π`, incompressible, no profile drag).

use crate::case::{Planform, WingCase};
use crate::rotor::{eval_sum, interpolate, Harmonic};
use crate::solver::{BladePose, LiftingSystem, SectionConstants, StepLoads};
use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// A wing ready to run, SI units.
#[derive(Clone, Debug)]
pub struct WingSetup {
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

impl WingSetup {
    /// Builds the wing of a validated case. Nodes follow a cosine spacing (fine at both tips).
    pub fn from_case(case: &WingCase) -> Result<Self, String> {
        let w = &case.wing;
        let n = case.solver.sections as usize;
        let s = w.span_m;
        let c0 = w.root_chord_m;
        let chord_at = |y: f64| -> f64 {
            let e = (2.0 * y / s).abs().min(1.0);
            match (&w.chord_table_m, w.planform) {
                (Some(t), _) => interpolate(t, y.abs()),
                (None, Planform::Rectangular) => c0,
                (None, Planform::Elliptic) => c0 * libm::sqrt(1.0 - e * e),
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
        let deg = PI / 180.0;
        let a = 2.0 * w.pitch_axis_chord_fraction - 1.0;
        let consts = SectionConstants {
            semichord: chord.iter().map(|c| 0.5 * c).collect(),
            width,
            speed: vec![case.operation.freestream_m_s; n],
            lift_factor: vec![2.0 * PI; n],
            pitch_axis: vec![a; n],
        };
        let hz = |f: f64| 2.0 * PI * f;
        Ok(Self {
            span: s,
            area,
            speed: case.operation.freestream_m_s,
            rho: case.operation.air_density_kg_m3,
            alpha: case.operation.alpha_deg * deg,
            nodes_y,
            y,
            chord_nodes,
            heave: case
                .motion
                .heave
                .iter()
                .map(|h| Harmonic {
                    amplitude: h.amplitude_m,
                    omega: hz(h.frequency_hz),
                    phase: h.phase_deg * deg,
                    per_rev: 0.0,
                })
                .collect(),
            pitch: case
                .motion
                .pitch
                .iter()
                .map(|h| Harmonic {
                    amplitude: h.amplitude_deg * deg,
                    omega: hz(h.frequency_hz),
                    phase: h.phase_deg * deg,
                    per_rev: 0.0,
                })
                .collect(),
            consts,
            images: vec![DMat3::IDENTITY],
        })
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

impl LiftingSystem for WingSetup {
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
    }
    fn prescribed_wake_velocity(&self, _p: DVec3) -> DVec3 {
        DVec3::X * self.speed
    }
    fn freestream(&self) -> DVec3 {
        DVec3::X * self.speed
    }
    fn drag_coefficient(&self, _alpha: f64) -> f64 {
        0.0
    }
    fn camber_q(&self) -> f64 {
        0.0
    }
    fn after_step(&mut self, _loads: &StepLoads) {}
}
