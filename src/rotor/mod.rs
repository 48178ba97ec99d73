//! Rotors in hover and axial flight: blade geometry, kinematics in the frame of the
//! undisturbed flow, the prescribed helical wake's momentum inflow, and loads.
//!
//! ## Frames and conventions
//!
//! Inertial frame fixed to the hub: the rotor turns about `+z` at `Ω > 0`, thrust is along
//! `+z`, and in axial flight the air comes at `−V∞ ẑ`. Blade 0 is at azimuth `ψ = Ω t`
//! (`ê_r = (cos ψ, sin ψ, 0)`, `ê_ψ = ẑ × ê_r`); blade `b` is blade 0 turned by
//! `2π b / N_b` — every blade moves alike (collective motions), so the solver computes
//! blade 0 and treats the others as symmetry images.
//!
//! At radius `r` the undisturbed relative flow has speed `V = √((Ω r)² + V∞²)` and inflow
//! angle `φ0 = atan2(V∞, Ω r)`; the section frame is `t̂ = −(cos φ0 ê_ψ + sin φ0 ẑ)`
//! (leading to trailing edge) and `n̂ = cos φ0 ẑ − sin φ0 ê_ψ`. The generalized
//! coordinates are measured in it (seed, "Axial Flight"): the pitch coordinate is
//! `α = θ(r, t) − φ0(r)` and the heave coordinate is the flap displacement projected on the
//! normal, `h = z_f cos φ0` (positive up). The kinematic downwash at chord point `ξ` is
//! `W = α − ḣ/V + (ξ − a) b α̇ / V + W_camber`, so
//! `Q_kin = α − ḣ/V + (1/2 − a) b α̇ / V − α_L0` and
//! `dI_kin/dt = (π/2)(α̇ − ḧ/V − a b α̈ / V)`.
//! Time is rescaled per section, `τ = t V(r)/b(r)` (seed "Extension to Rotary Wing").
//!
//! The lattice stays on the undisturbed-flow surface (linear theory): flapping and pitching
//! enter the downwash, not the geometry. The pitch axis lies on the blade's radial line.

use crate::case::{Case, RotorCase};
use crate::section::mean_line::MeanLine;
use crate::solver::{BladePose, LiftingSystem, SectionConstants, StepLoads};
use glam::{DMat3, DVec3};
use std::collections::VecDeque;
use std::f64::consts::PI;

/// A harmonic `amplitude sin(ω t + phase)`, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Harmonic {
    /// Amplitude (rad for pitch, m for tip flap).
    pub amplitude: f64,
    /// Angular frequency (rad/s).
    pub omega: f64,
    /// Phase (rad).
    pub phase: f64,
    /// Frequency in /rev, as given.
    pub per_rev: f64,
}

impl Harmonic {
    /// Value, first and second time derivative at `t`.
    pub fn eval(&self, t: f64) -> (f64, f64, f64) {
        let arg = self.omega * t + self.phase;
        let (s, c) = (libm::sin(arg), libm::cos(arg));
        (self.amplitude * s, self.amplitude * self.omega * c, -self.amplitude * self.omega * self.omega * s)
    }
}

/// Sum of harmonics: value and two derivatives.
pub fn eval_sum(h: &[Harmonic], t: f64) -> (f64, f64, f64) {
    h.iter().fold((0.0, 0.0, 0.0), |acc, h| {
        let (a, b, c) = h.eval(t);
        (acc.0 + a, acc.1 + b, acc.2 + c)
    })
}

/// Linear interpolation in a table of `[x, y]` rows, x increasing (clamped at the ends).
pub fn interpolate(table: &[[f64; 2]], x: f64) -> f64 {
    if x <= table[0][0] {
        return table[0][1];
    }
    for w in table.windows(2) {
        if x <= w[1][0] {
            let f = (x - w[0][0]) / (w[1][0] - w[0][0]);
            return w[0][1] + f * (w[1][1] - w[0][1]);
        }
    }
    table[table.len() - 1][1]
}

/// A rotor ready to run: everything in SI units and radians.
#[derive(Clone, Debug)]
pub struct RotorSetup {
    /// Number of blades.
    pub blades: u32,
    /// Tip radius (m).
    pub radius: f64,
    /// Rotor speed (rad/s).
    pub omega: f64,
    /// Axial flight speed (m/s).
    pub axial_speed: f64,
    /// Air density (kg/m³).
    pub rho: f64,
    /// Span node radii (m), `sections + 1`, root to tip.
    pub nodes_r: Vec<f64>,
    /// Section centre radii (m).
    pub r: Vec<f64>,
    /// Chord at the nodes (m).
    pub chord_nodes: Vec<f64>,
    /// Chord at the section centres (m).
    pub chord: Vec<f64>,
    /// Blade pitch without harmonics at the section centres (rad): collective + twist.
    pub pitch: Vec<f64>,
    /// Pitch harmonics.
    pub pitch_harmonics: Vec<Harmonic>,
    /// Tip-flap harmonics.
    pub flap_harmonics: Vec<Harmonic>,
    /// Pitch axis `a` in semichords aft of mid-chord.
    pub pitch_axis: f64,
    /// Zero-lift angle (rad), from the mean line or the case.
    pub zero_lift_angle: f64,
    /// Drag polar `cd0 + cd1 α + cd2 α²`.
    pub drag_polar: [f64; 3],
    consts: SectionConstants,
    images: Vec<DMat3>,
    /// Momentum-theory inflow of the prescribed wake (m/s), updated from the thrust.
    pub wake_inflow: f64,
    thrust_window: VecDeque<f64>,
    steps_per_rev: usize,
}

/// Momentum-theory inflow (m/s) for thrust `t` (N) on disk area `area` (m²) in axial flight
/// `v_inf` (m/s): `v = −V∞/2 + √((V∞/2)² + T/(2ρA))` (hover: `√(T/(2ρA))`).
pub fn momentum_inflow(thrust: f64, rho: f64, area: f64, v_inf: f64) -> f64 {
    let t = thrust.max(0.0);
    -0.5 * v_inf + libm::sqrt(0.25 * v_inf * v_inf + t / (2.0 * rho * area))
}

impl RotorSetup {
    /// Builds the rotor of a validated case.
    pub fn from_case(case: &RotorCase) -> Result<Self, String> {
        let rs = &case.rotor;
        let op = &case.operation;
        let deg = PI / 180.0;
        let n = case.solver.sections as usize;
        let radius = rs.radius_m;
        let cutout = rs.root_cutout_m;
        let omega = op.rpm * 2.0 * PI / 60.0;
        // Half-cosine spacing: nodes crowd toward the tip, where the load falls to zero.
        let nodes_r: Vec<f64> =
            (0..=n).map(|k| cutout + (radius - cutout) * libm::sin(0.5 * PI * k as f64 / n as f64)).collect();
        let r: Vec<f64> = nodes_r.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        let width: Vec<f64> = nodes_r.windows(2).map(|w| w[1] - w[0]).collect();
        let chord_at = |x: f64| match (&rs.chord_m, &rs.chord_table_m) {
            (Some(c), _) => *c,
            (None, Some(t)) => interpolate(t, x),
            (None, None) => f64::NAN,
        };
        let twist_at = |x: f64| match (&rs.twist_deg_per_m, &rs.twist_table_deg) {
            (Some(k), _) => k * deg * (x - rs.twist_zero_station_m.unwrap_or(0.75 * radius)),
            (None, Some(t)) => interpolate(t, x) * deg,
            (None, None) => 0.0,
        };
        let chord_nodes: Vec<f64> = nodes_r.iter().map(|&x| chord_at(x)).collect();
        let chord: Vec<f64> = r.iter().map(|&x| chord_at(x)).collect();
        let pitch: Vec<f64> = r.iter().map(|&x| op.collective_deg * deg + twist_at(x)).collect();
        let zero_lift_angle = match &rs.airfoil.mean_line {
            Some(name) => MeanLine::from_name(name)?.zero_lift_angle(),
            None => rs.airfoil.zero_lift_angle_deg * deg,
        };
        let speed: Vec<f64> = r.iter().map(|&x| libm::hypot(omega * x, op.axial_speed_m_s)).collect();
        let lift_factor = speed
            .iter()
            .map(|&v| {
                rs.airfoil.lift_slope_per_rad
                    * crate::section::prandtl_glauert(v / op.speed_of_sound_m_s, case.solver.compressibility)
            })
            .collect();
        let pitch_axis = 2.0 * rs.pitch_axis_chord_fraction - 1.0;
        let consts = SectionConstants {
            semichord: chord.iter().map(|c| 0.5 * c).collect(),
            width,
            speed,
            lift_factor,
            pitch_axis: vec![pitch_axis; n],
        };
        let images = (0..rs.blades).map(|b| DMat3::from_rotation_z(2.0 * PI * b as f64 / rs.blades as f64)).collect();
        let harm = |amp: f64, per_rev: f64, phase_deg: f64| Harmonic {
            amplitude: amp,
            omega: per_rev * omega,
            phase: phase_deg * deg,
            per_rev,
        };
        let step = case.solver.azimuth_step_deg.unwrap_or(2.5);
        let mut setup = Self {
            blades: rs.blades,
            radius,
            omega,
            axial_speed: op.axial_speed_m_s,
            rho: op.air_density_kg_m3,
            nodes_r,
            r,
            chord_nodes,
            chord,
            pitch,
            pitch_harmonics: case
                .motion
                .pitch
                .iter()
                .map(|p| harm(p.amplitude_deg * deg, p.per_rev, p.phase_deg))
                .collect(),
            flap_harmonics: case.motion.flap.iter().map(|f| harm(f.tip_amplitude_m, f.per_rev, f.phase_deg)).collect(),
            pitch_axis,
            zero_lift_angle,
            drag_polar: [rs.airfoil.cd0, rs.airfoil.cd1_per_rad, rs.airfoil.cd2_per_rad2],
            consts,
            images,
            wake_inflow: 0.0,
            thrust_window: VecDeque::new(),
            steps_per_rev: (360.0 / step).round().max(1.0) as usize,
        };
        setup.wake_inflow = setup.initial_inflow();
        Ok(setup)
    }

    /// Builds from any case (errors for a wing).
    pub fn from_any(case: &Case) -> Result<Self, String> {
        match case {
            Case::Rotor(c) => Self::from_case(c),
            Case::Wing(_) => Err("not a rotor case".into()),
        }
    }

    /// Steps per revolution.
    pub fn steps_per_rev(&self) -> usize {
        self.steps_per_rev
    }

    /// Disk area (m²).
    pub fn disk_area(&self) -> f64 {
        PI * self.radius * self.radius
    }

    /// Start value of the prescribed wake's inflow: blade-element thrust with a uniform
    /// inflow, iterated with momentum theory (a start guess only; the run replaces it with
    /// the inflow of its own thrust after the first revolution).
    fn initial_inflow(&self) -> f64 {
        let mut v = 0.0;
        for _ in 0..100 {
            let mut thrust = 0.0;
            for j in 0..self.r.len() {
                let vj = self.consts.speed[j];
                let phi0 = libm::atan2(self.axial_speed, self.omega * self.r[j]);
                let q = self.pitch[j] - phi0 - self.zero_lift_angle - v * libm::cos(phi0) / vj;
                let lift = 0.5 * self.rho * vj * vj * self.chord[j] * self.consts.lift_factor[j] * q;
                thrust += lift * libm::cos(phi0) * self.consts.width[j];
            }
            thrust *= self.blades as f64;
            let target = momentum_inflow(thrust, self.rho, self.disk_area(), self.axial_speed);
            v = 0.5 * (v + target);
        }
        v
    }

    /// Total thrust (N), torque (N m) of a step's loads (all blades).
    pub fn totals(&self, loads: &StepLoads) -> (f64, f64) {
        let nb = self.blades as f64;
        let mut thrust = 0.0;
        let mut torque = 0.0;
        for j in 0..loads.force.len() {
            let w = self.consts.width[j];
            thrust += loads.force[j].z * w;
            torque -= loads.at[j].cross(loads.force[j]).z * w;
        }
        (nb * thrust, nb * torque)
    }
}

impl LiftingSystem for RotorSetup {
    fn sections(&self) -> &SectionConstants {
        &self.consts
    }

    fn images(&self) -> &[DMat3] {
        &self.images
    }

    fn pose(&self, t: f64, pose: &mut BladePose) {
        let psi = self.omega * t;
        let e_r = DVec3::new(libm::cos(psi), libm::sin(psi), 0.0);
        let e_psi = DVec3::new(-libm::sin(psi), libm::cos(psi), 0.0);
        let a = self.pitch_axis;
        let frame = |r: f64| {
            let phi0 = libm::atan2(self.axial_speed, self.omega * r);
            let (s, c) = (libm::sin(phi0), libm::cos(phi0));
            (-(e_psi * c + DVec3::Z * s), DVec3::Z * c - e_psi * s, phi0)
        };
        pose.qc.clear();
        pose.te.clear();
        for (k, &rk) in self.nodes_r.iter().enumerate() {
            let (t_hat, _, _) = frame(rk);
            let b = 0.5 * self.chord_nodes[k];
            pose.qc.push(e_r * rk + t_hat * ((-0.5 - a) * b));
            pose.te.push(e_r * rk + t_hat * ((1.0 - a) * b));
        }
        pose.mid.clear();
        pose.t_hat.clear();
        pose.n_hat.clear();
        pose.q_kin.clear();
        pose.di_kin_dt.clear();
        let (th, th_d, th_dd) = eval_sum(&self.pitch_harmonics, t);
        let (z, z_d, z_dd) = eval_sum(&self.flap_harmonics, t);
        let _ = z;
        for j in 0..self.r.len() {
            let rj = self.r[j];
            let (t_hat, n_hat, phi0) = frame(rj);
            let b = self.consts.semichord[j];
            let v = self.consts.speed[j];
            pose.mid.push(e_r * rj + t_hat * (-a * b));
            pose.t_hat.push(t_hat);
            pose.n_hat.push(n_hat);
            let alpha = self.pitch[j] + th - phi0;
            let proj = libm::cos(phi0) * rj / self.radius;
            let (h_d, h_dd) = (z_d * proj, z_dd * proj);
            pose.q_kin.push(alpha - h_d / v + (0.5 - a) * b * th_d / v - self.zero_lift_angle);
            pose.di_kin_dt.push(0.5 * PI * (th_d - h_dd / v - a * b * th_dd / v));
        }
    }

    /// A helical surface descending at `V∞ + v` with `v` the momentum inflow: a vortex
    /// sheet moves at the mean of the velocities on its two sides, `v` between the disk's
    /// `v` … the far wake's `2v` inside and 0 outside (Joukowsky's cylinder; with its vortex
    /// density `N_b Γ/pitch` it induces exactly `v` at the disk).
    fn prescribed_wake_velocity(&self, _p: DVec3) -> DVec3 {
        -DVec3::Z * (self.axial_speed + self.wake_inflow)
    }

    fn freestream(&self) -> DVec3 {
        -DVec3::Z * self.axial_speed
    }

    fn drag_coefficient(&self, alpha: f64) -> f64 {
        let [c0, c1, c2] = self.drag_polar;
        c0 + c1 * alpha + c2 * alpha * alpha
    }

    fn camber_q(&self) -> f64 {
        -self.zero_lift_angle
    }

    fn after_step(&mut self, loads: &StepLoads) {
        let (thrust, _) = self.totals(loads);
        self.thrust_window.push_back(thrust);
        if self.thrust_window.len() > self.steps_per_rev {
            self.thrust_window.pop_front();
        }
        if self.thrust_window.len() == self.steps_per_rev {
            let mean = self.thrust_window.iter().sum::<f64>() / self.steps_per_rev as f64;
            self.wake_inflow = momentum_inflow(mean, self.rho, self.disk_area(), self.axial_speed);
        }
    }
}
