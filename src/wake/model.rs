//! Wake models: how the lattice's rows move, and what feeds back into that motion. The
//! solver releases nothing and moves nothing itself: at the end of every step it hands the
//! model the new trailing-edge row and asks it to bring the lattice to the next instant
//! ([`WakeModel::advance`]), then reports the step's force along the wake axis
//! ([`WakeModel::after_step`]).
//!
//! * [`PrescribedWake`]: every node moves with `u∞ − v â` (`â` the axis along which the
//!   system pushes the air back, i.e. the thrust or lift direction; `v` the descent
//!   inflow). For a rotor this is the helical surface of momentum theory, `v` updated from
//!   the last revolution's mean thrust ([`MomentumInflow`]); for a wing `v = 0` and the
//!   wake is a flat sheet carried by the freestream.
//! * [`FreeWake`]: every node moves with the freestream plus the velocity that all
//!   filaments induce there (second-order Adams-Bashforth, Euler for a row's first move).
//!
//! A wake model uses only this layer ([`super::lattice`], [`super::biot_savart`]) and
//! `glam`; what it needs of the lifting system comes through [`Release`] and
//! [`InducedField`].

use super::lattice::WakeLattice;
use glam::DVec3;
use std::collections::VecDeque;

/// The row a step releases, and the step it moves over.
pub struct Release<'a> {
    /// The trailing edge at the end of the step (the new row's nodes).
    pub te: &'a [DVec3],
    /// Ring strength of the new row: the step's bound circulation (m²/s).
    pub gamma: &'a [f64],
    /// Rows kept; older ones are dropped.
    pub max_rows: usize,
    /// Time step (s).
    pub dt: f64,
}

/// The velocity that every filament of the system (bound vortices, blade rings, all
/// wakes, every blade) induces, as the solver sees it at the end of a step.
pub trait InducedField {
    /// A function giving the induced velocity (m/s) at a point when the system's wake is
    /// `wake`. Building it costs a pass over the filaments; a model that does not need
    /// the induced velocity never calls it.
    fn sampler<'a>(&'a self, wake: &'a WakeLattice) -> Box<dyn Fn(DVec3) -> DVec3 + 'a>;
}

/// How a wake moves.
pub trait WakeModel: Send {
    /// Releases `release.te` as the newest row and moves the lattice from `t_n` to
    /// `t_{n+1}`. Only models that need the induced velocity sample `field`.
    fn advance(&mut self, lattice: &mut WakeLattice, release: &Release, field: &dyn InducedField);
    /// Feedback after every converged step: the total force along the wake axis (N),
    /// rotor thrust or wing lift.
    fn after_step(&mut self, axial_force: f64);
    /// The momentum-theory inflow (m/s) the model holds now (0 where there is none). The
    /// prescribed rotor wake descends with it; the free wake only reports it.
    fn inflow(&self) -> f64;
}

/// Momentum-theory inflow (m/s) for thrust `t` (N) on disk area `area` (m²) in axial flight
/// `v_inf` (m/s): `v = −V∞/2 + √((V∞/2)² + T/(2ρA))` (hover: `√(T/(2ρA))`).
pub fn momentum_inflow(thrust: f64, rho: f64, area: f64, v_inf: f64) -> f64 {
    let t = thrust.max(0.0);
    -0.5 * v_inf + libm::sqrt(0.25 * v_inf * v_inf + t / (2.0 * rho * area))
}

/// The momentum inflow of a rotor, recomputed after every step from the mean thrust of
/// the last `window` steps (one revolution) once that many have run.
#[derive(Clone, Debug)]
pub struct MomentumInflow {
    /// Air density (kg/m³).
    pub rho: f64,
    /// Disk area (m²).
    pub area: f64,
    /// Axial flight speed (m/s).
    pub axial_speed: f64,
    /// Steps averaged (one revolution).
    pub window: usize,
    /// The inflow now (m/s); its start value is the caller's estimate.
    pub inflow: f64,
    thrusts: VecDeque<f64>,
}

impl MomentumInflow {
    /// Starts from `initial` (m/s).
    pub fn new(rho: f64, area: f64, axial_speed: f64, window: usize, initial: f64) -> Self {
        Self { rho, area, axial_speed, window, inflow: initial, thrusts: VecDeque::new() }
    }

    /// Takes one step's thrust (N).
    pub fn push(&mut self, thrust: f64) {
        self.thrusts.push_back(thrust);
        if self.thrusts.len() > self.window {
            self.thrusts.pop_front();
        }
        if self.thrusts.len() == self.window {
            let mean = self.thrusts.iter().sum::<f64>() / self.window as f64;
            self.inflow = momentum_inflow(mean, self.rho, self.area, self.axial_speed);
        }
    }
}

/// A wake carried by a prescribed, uniform velocity `u∞ − v â`.
#[derive(Clone, Debug)]
pub struct PrescribedWake {
    /// Freestream (m/s), inertial frame.
    pub freestream: DVec3,
    /// Unit vector of the thrust (the wake descends along `−axis`).
    pub axis: DVec3,
    /// Where the descent `v` comes from: a rotor's momentum inflow, or none (`v = 0`).
    pub momentum: Option<MomentumInflow>,
}

impl PrescribedWake {
    /// A rotor's helical wake: descends at the momentum inflow of its own thrust.
    pub fn helix(freestream: DVec3, axis: DVec3, momentum: MomentumInflow) -> Self {
        Self { freestream, axis, momentum: Some(momentum) }
    }

    /// A wake that the freestream carries away (fixed wings).
    pub fn carried(freestream: DVec3) -> Self {
        Self { freestream, axis: DVec3::Z, momentum: None }
    }

    /// The velocity (m/s) that moves a node at `p`.
    ///
    /// A helical vortex sheet moves at the mean of the velocities on its two sides: `v`
    /// between the disk's `v` … the far wake's `2v` inside and 0 outside (Joukowsky's
    /// cylinder; with its vortex density `N_b Γ/pitch` it induces exactly `v` at the disk).
    pub fn velocity(&self, _p: DVec3) -> DVec3 {
        self.freestream - self.axis * self.inflow()
    }
}

impl WakeModel for PrescribedWake {
    /// Releases the new row, then moves every row with the explicit midpoint rule.
    fn advance(&mut self, lattice: &mut WakeLattice, release: &Release, _field: &dyn InducedField) {
        let dt = release.dt;
        lattice.release(release.te, release.gamma, release.max_rows);
        for row in lattice.rows.iter_mut() {
            for p in row.pos.iter_mut() {
                let half = *p + self.velocity(*p) * (0.5 * dt);
                *p += self.velocity(half) * dt;
            }
        }
    }

    fn after_step(&mut self, axial_force: f64) {
        if let Some(m) = &mut self.momentum {
            m.push(axial_force);
        }
    }

    fn inflow(&self) -> f64 {
        self.momentum.as_ref().map_or(0.0, |m| m.inflow)
    }
}

/// A force-free wake: every node moves with the local flow.
#[derive(Clone, Debug)]
pub struct FreeWake {
    /// Freestream (m/s), inertial frame.
    pub freestream: DVec3,
    /// A rotor's momentum inflow, tracked for the result only.
    pub momentum: Option<MomentumInflow>,
}

impl WakeModel for FreeWake {
    /// Moves every existing row from `t_n` to `t_{n+1}` with the freestream plus the
    /// induced velocity (Adams-Bashforth 2; Euler for a row's first move), then releases
    /// the new row, which leaves with the freestream for its first step: its own velocity
    /// is known from the next step on.
    fn advance(&mut self, lattice: &mut WakeLattice, release: &Release, field: &dyn InducedField) {
        let dt = release.dt;
        let u_inf = self.freestream;
        let vels: Vec<Vec<DVec3>> = {
            let induced = field.sampler(lattice);
            lattice.rows.iter().map(|row| row.pos.iter().map(|&p| u_inf + induced(p)).collect()).collect()
        };
        for (row, vel) in lattice.rows.iter_mut().zip(vels) {
            match &row.vel_prev {
                Some(prev) => {
                    for ((p, v), vp) in row.pos.iter_mut().zip(&vel).zip(prev) {
                        *p += (*v * 1.5 - *vp * 0.5) * dt;
                    }
                }
                None => {
                    for (p, v) in row.pos.iter_mut().zip(&vel) {
                        *p += *v * dt;
                    }
                }
            }
            row.vel_prev = Some(vel);
        }
        lattice.release(release.te, release.gamma, release.max_rows);
        if let Some(row) = lattice.rows.front_mut() {
            for p in row.pos.iter_mut() {
                *p += u_inf * dt;
            }
        }
    }

    fn after_step(&mut self, axial_force: f64) {
        if let Some(m) = &mut self.momentum {
            m.push(axial_force);
        }
    }

    fn inflow(&self) -> f64 {
        self.momentum.as_ref().map_or(0.0, |m| m.inflow)
    }
}
