//! Rotors in hover and axial flight: blade geometry, kinematics in the frame of the
//! undisturbed flow, and loads. How the wake moves (the momentum-theory helix) is a wake
//! model (`wake::model`); this module gives only the blade-element start value of its
//! inflow ([`Rotor::initial_inflow`]).
//!
//! Layer rule: `rotor` uses `solver` (the [`LiftingSystem`] it implements), `section`,
//! `wake` and [`crate::motion`]; never the case files, the command line or the browser
//! binding. Its input is a [`RotorInput`] in SI units and radians.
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

pub mod bemt;

use crate::motion::{eval_sum, Harmonic, Profile};
use crate::section::airfoil::Airfoil;
use crate::solver::{BladePose, LiftingSystem, SectionConstants, StaticLift, StepLoads};
use crate::wake::model::momentum_inflow;
use glam::{DMat3, DVec3};
use std::f64::consts::PI;

/// Everything that defines a rotor and its motion, in SI units and radians.
#[derive(Clone, Debug)]
pub struct RotorInput {
    /// Number of blades.
    pub blades: u32,
    /// Tip radius (m).
    pub radius: f64,
    /// Radius where the lifting blade starts (m).
    pub root_cutout: f64,
    /// Chord (m) against radius (m).
    pub chord: Profile,
    /// Twist (rad) against radius (m), added to the collective.
    pub twist: Profile,
    /// Collective pitch (rad).
    pub collective: f64,
    /// Pitch axis as a fraction of the chord from the leading edge.
    pub pitch_axis_chord_fraction: f64,
    /// The section airfoil, the same all along the blade: lift slope, zero-lift angle,
    /// mean line, drag, a polar, or polars by Reynolds and Mach number from which each
    /// section takes its own ([`Airfoil`], [`Airfoil::at_section`]).
    pub airfoil: Airfoil,
    /// Rotor speed (rad/s).
    pub omega: f64,
    /// Axial flight speed (m/s).
    pub axial_speed: f64,
    /// Air density (kg/m³).
    pub rho: f64,
    /// Speed of sound (m/s).
    pub speed_of_sound: f64,
    /// Dynamic viscosity of the air (Pa s), for the sections' Reynolds numbers.
    pub dynamic_viscosity: f64,
    /// Prandtl-Glauert factor on the circulatory lift.
    pub compressibility: bool,
    /// Collective pitch harmonics (rad).
    pub pitch_harmonics: Vec<Harmonic>,
    /// Rigid-flap harmonics, tip displacement (m).
    pub flap_harmonics: Vec<Harmonic>,
    /// Spanwise sections per blade.
    pub sections: usize,
}

/// A rotor ready to run: fixed geometry and prescribed motion, everything in SI units and
/// radians. It holds no state that changes during a run.
#[derive(Clone, Debug)]
pub struct Rotor {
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
    /// The blade's airfoil, as given.
    pub airfoil: Airfoil,
    /// Each section's airfoil: the blade's, or with a polar set the polar at the section's
    /// Reynolds and Mach numbers ([`Airfoil::at_section`]).
    pub section_airfoils: Vec<Airfoil>,
    /// Each section's Reynolds number `ρ V c / μ`, `V` the undisturbed relative speed
    /// `√((Ω r)² + V∞²)` that the linear theory and the loads use (the induced velocity
    /// changes the section's angle, not its speed, in the lifting lines).
    pub reynolds: Vec<f64>,
    /// Each section's Mach number `V / a`.
    pub mach: Vec<f64>,
    /// The airfoil polars' static nonlinearity for the solver, one per section, when the
    /// airfoil has polars.
    static_lift: Option<Vec<StaticLift>>,
    consts: SectionConstants,
    images: Vec<DMat3>,
}

impl Rotor {
    /// Builds the rotor: half-cosine spacing of the span nodes (crowding toward the tip,
    /// where the load falls to zero), section constants, each section's airfoil at its
    /// Reynolds and Mach numbers, blade images. `Err` when a section's interpolated polar
    /// has no zero-lift angle.
    pub fn new(input: RotorInput) -> Result<Self, String> {
        let n = input.sections;
        let radius = input.radius;
        let cutout = input.root_cutout;
        let omega = input.omega;
        let nodes_r: Vec<f64> =
            (0..=n).map(|k| cutout + (radius - cutout) * libm::sin(0.5 * PI * k as f64 / n as f64)).collect();
        let r: Vec<f64> = nodes_r.windows(2).map(|w| 0.5 * (w[0] + w[1])).collect();
        let width: Vec<f64> = nodes_r.windows(2).map(|w| w[1] - w[0]).collect();
        let chord_nodes: Vec<f64> = nodes_r.iter().map(|&x| input.chord.at(x)).collect();
        let chord: Vec<f64> = r.iter().map(|&x| input.chord.at(x)).collect();
        let pitch: Vec<f64> = r.iter().map(|&x| input.collective + input.twist.at(x)).collect();
        let speed: Vec<f64> = r.iter().map(|&x| libm::hypot(omega * x, input.axial_speed)).collect();
        let lift_factor = speed
            .iter()
            .map(|&v| {
                input.airfoil.lift_slope()
                    * crate::section::prandtl_glauert(v / input.speed_of_sound, input.compressibility)
            })
            .collect();
        let reynolds: Vec<f64> =
            speed.iter().zip(&chord).map(|(v, c)| input.rho * v * c / input.dynamic_viscosity).collect();
        let mach: Vec<f64> = speed.iter().map(|v| v / input.speed_of_sound).collect();
        let section_airfoils = reynolds
            .iter()
            .zip(&mach)
            .map(|(&re, &m)| input.airfoil.at_section(re, m))
            .collect::<Result<Vec<_>, _>>()?;
        let static_lift = section_airfoils
            .iter()
            .map(|a| {
                a.polar().map(|polar| StaticLift {
                    polar: polar.clone(),
                    zero_lift_angle: a.zero_lift_angle(),
                    lift_slope: a.lift_slope(),
                })
            })
            .collect::<Option<Vec<_>>>();
        let pitch_axis = 2.0 * input.pitch_axis_chord_fraction - 1.0;
        let consts = SectionConstants {
            semichord: chord.iter().map(|c| 0.5 * c).collect(),
            width,
            speed,
            lift_factor,
            pitch_axis: vec![pitch_axis; n],
        };
        let blades = input.blades;
        let images = (0..blades).map(|b| DMat3::from_rotation_z(2.0 * PI * b as f64 / blades as f64)).collect();
        Ok(Self {
            blades,
            radius,
            omega,
            axial_speed: input.axial_speed,
            rho: input.rho,
            nodes_r,
            r,
            chord_nodes,
            chord,
            pitch,
            pitch_harmonics: input.pitch_harmonics,
            flap_harmonics: input.flap_harmonics,
            pitch_axis,
            airfoil: input.airfoil,
            section_airfoils,
            reynolds,
            mach,
            static_lift,
            consts,
            images,
        })
    }

    /// Disk area (m²).
    pub fn disk_area(&self) -> f64 {
        PI * self.radius * self.radius
    }

    /// The air far from the rotor (m/s), inertial frame: `−V∞ ẑ`.
    pub fn freestream(&self) -> DVec3 {
        -DVec3::Z * self.axial_speed
    }

    /// The thrust direction, `+ẑ`.
    pub fn axis(&self) -> DVec3 {
        DVec3::Z
    }

    /// Blade-element `Q` (rad) of every section with a uniform inflow `v` (m/s) through
    /// the disk and no harmonics: `θ − φ0 − α_L0 − v cos φ0 / V`.
    pub fn blade_element_q(&self, v: f64) -> Vec<f64> {
        (0..self.r.len())
            .map(|j| {
                let phi0 = libm::atan2(self.axial_speed, self.omega * self.r[j]);
                self.pitch[j]
                    - phi0
                    - self.section_airfoils[j].zero_lift_angle()
                    - v * libm::cos(phi0) / self.consts.speed[j]
            })
            .collect()
    }

    /// Start value of the prescribed wake's inflow (m/s): blade-element thrust with a
    /// uniform inflow, iterated with momentum theory (a start guess only; the wake model
    /// replaces it with the inflow of the rotor's own thrust after the first revolution).
    pub fn initial_inflow(&self) -> f64 {
        let mut v = 0.0;
        for _ in 0..100 {
            let mut thrust = 0.0;
            for (j, q) in self.blade_element_q(v).into_iter().enumerate() {
                let vj = self.consts.speed[j];
                let phi0 = libm::atan2(self.axial_speed, self.omega * self.r[j]);
                let lift = match &self.static_lift {
                    None => 0.5 * self.rho * vj * vj * self.chord[j] * self.consts.lift_factor[j] * q,
                    Some(_) => 0.5 * self.rho * vj * vj * self.chord[j] * self.lift_coefficient(j, q),
                };
                thrust += lift * libm::cos(phi0) * self.consts.width[j];
            }
            thrust *= self.blades as f64;
            let target = momentum_inflow(thrust, self.rho, self.disk_area(), self.axial_speed);
            v = 0.5 * (v + target);
        }
        v
    }

    /// The static lift coefficient of section `j` at `Q` (rad; `Q = α − α_L0`):
    /// `a₀β Q`, or with a polar `β c_l,polar(α)`.
    pub fn lift_coefficient(&self, j: usize, q: f64) -> f64 {
        match &self.static_lift {
            None => self.consts.lift_factor[j] * q,
            Some(sl) => self.consts.lift_factor[j] * q * sl[j].ratio(q).0,
        }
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

    /// The thrust (N/m) and torque (N m/m) per unit radius of all blades at each section:
    /// the terms of [`Self::totals`] before the widths, `N_b F_z` and `−N_b (x × F)_z`.
    pub fn per_unit_radius(&self, loads: &StepLoads) -> (Vec<f64>, Vec<f64>) {
        let nb = self.blades as f64;
        let thrust = loads.force.iter().map(|f| nb * f.z).collect();
        let torque = loads.at.iter().zip(&loads.force).map(|(x, f)| -nb * x.cross(*f).z).collect();
        (thrust, torque)
    }
}

impl LiftingSystem for Rotor {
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
        pose.dq_kin_dxi.clear();
        let (th, th_d, th_dd) = eval_sum(&self.pitch_harmonics, t);
        let (_, z_d, z_dd) = eval_sum(&self.flap_harmonics, t);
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
            pose.q_kin.push(alpha - h_d / v + (0.5 - a) * b * th_d / v - self.section_airfoils[j].zero_lift_angle());
            pose.di_kin_dt.push(0.5 * PI * (th_d - h_dd / v - a * b * th_dd / v));
            pose.dq_kin_dxi.push(b * th_d / v);
        }
    }

    /// The section airfoil's drag ([`Airfoil::drag_coefficient`]: the polar's, the
    /// polynomial's or the `c_l`–`c_d` table's).
    fn drag_coefficient(&self, j: usize, alpha: f64) -> f64 {
        self.section_airfoils[j].drag_coefficient(alpha)
    }

    fn camber_q(&self, j: usize) -> f64 {
        -self.section_airfoils[j].zero_lift_angle()
    }

    /// `−dz_c/dx` of the mean line at `ξ`, when the airfoil has one.
    fn camber_downwash(&self, xi: f64) -> Option<f64> {
        self.airfoil.mean_line().map(|m| -m.slope(xi))
    }

    fn static_lift(&self) -> Option<&[StaticLift]> {
        self.static_lift.as_deref()
    }

    fn axial_force(&self, loads: &StepLoads) -> f64 {
        self.totals(loads).0
    }

    /// The lattice stays on the undisturbed-flow surface, which turns rigidly with the rotor.
    fn rigid_spin(&self) -> Option<f64> {
        Some(self.omega)
    }
}
