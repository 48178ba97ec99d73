//! The lifting surface's fixed geometry ([`Surface`]: ring lines, collocation points,
//! normals; see the module docs of `uvlm.rs`, *The surface*), its influence matrix, and the
//! per-row kernels of a wake rigid in the blade's frame ([`WakeKernels`]). Plain arrays;
//! no solver state.

use super::field::{on_images, OWN_CORE};
use super::BladePose;
use crate::wake::biot_savart::{self, CoreModel, Segments};
use crate::wake::lattice::{Cores, WakeLattice};
use glam::{DMat3, DVec3};

/// Where the shed line sits behind the trailing edge, as a fraction of the step's travel
/// `V Δt`: the quarter point of the newest wake panel, by the same lumped-vortex rule that
/// puts each bound vortex a quarter panel behind its panel's leading edge (Katz & Plotkin
/// §13.12 place it at 0.2–0.3 `V Δt`). See the module docs of `uvlm.rs`, *Kutta condition*.
pub const SHED_OFFSET: f64 = 0.25;

/// The surface's fixed geometry: ring lines, collocation points, normals.
#[derive(Clone, Debug)]
pub(super) struct Surface {
    /// Sections `N`.
    pub n: usize,
    /// Chordwise panels `M`.
    pub m: usize,
    /// Ring-line points `grid[k · (M+1) + r] = P_k((r + ¼)/M)`, `r = 0..M`, and `r = M` the
    /// shed line.
    grid: Vec<DVec3>,
    /// Collocation points, `p = j·M + i`.
    pub colloc: Vec<DVec3>,
    /// `ξ` of each collocation point.
    pub xi: Vec<f64>,
    /// Normal of each collocation point (its section's).
    pub normal: Vec<DVec3>,
    /// Panel chord `Δx_j = c_j / M` (m) per section.
    pub dx: Vec<f64>,
}

impl Surface {
    /// The surface of `pose` with `m` panels per section; `speed` (m/s) per section and the
    /// time step `dt` (s) place the shed line a quarter of the step's travel behind the
    /// trailing edge.
    pub(super) fn new(pose: &BladePose, semichord: &[f64], speed: &[f64], dt: f64, m: usize) -> Self {
        let n = pose.qc.len() - 1;
        let line = |k: usize, f: f64| {
            let c = (pose.te[k] - pose.qc[k]) / 0.75;
            pose.qc[k] - c * 0.25 + c * f
        };
        let mut grid = Vec::with_capacity((n + 1) * (m + 1));
        for k in 0..=n {
            for r in 0..m {
                grid.push(line(k, (r as f64 + 0.25) / m as f64));
            }
            // The node's speed: the mean of the sections beside it.
            let v = match k {
                0 => speed[0],
                k if k == n => speed[n - 1],
                k => 0.5 * (speed[k - 1] + speed[k]),
            };
            let along = (pose.te[k] - pose.qc[k]).normalize_or_zero();
            grid.push(pose.te[k] + along * (SHED_OFFSET * v * dt));
        }
        let (mut colloc, mut xi, mut normal) = (Vec::new(), Vec::new(), Vec::new());
        for j in 0..n {
            for i in 0..m {
                let f = (i as f64 + 0.75) / m as f64;
                colloc.push((line(j, f) + line(j + 1, f)) * 0.5);
                xi.push(2.0 * f - 1.0);
                normal.push(pose.n_hat[j]);
            }
        }
        let dx = semichord.iter().map(|b| 2.0 * b / m as f64).collect();
        Self { n, m, grid, colloc, xi, normal, dx }
    }

    /// The surface turned by `r` (points and normals).
    pub(super) fn rotated(&self, r: DMat3) -> Self {
        Self {
            n: self.n,
            m: self.m,
            grid: self.grid.iter().map(|&p| r * p).collect(),
            colloc: self.colloc.iter().map(|&p| r * p).collect(),
            xi: self.xi.clone(),
            normal: self.normal.iter().map(|&v| r * v).collect(),
            dx: self.dx.clone(),
        }
    }

    fn at(&self, k: usize, r: usize) -> DVec3 {
        self.grid[k * (self.m + 1) + r]
    }

    /// The four segments of ring `(i, j)` in its sense, `A → B → C → D → A`.
    pub(super) fn ring(&self, i: usize, j: usize) -> [(DVec3, DVec3); 4] {
        let (a, b) = (self.at(j, i), self.at(j + 1, i));
        let (c, d) = (self.at(j + 1, i + 1), self.at(j, i + 1));
        [(a, b), (b, c), (c, d), (d, a)]
    }

    /// The shed line `S_k` (the lattice's `W_0`).
    pub(super) fn shed_line(&self) -> Vec<DVec3> {
        (0..=self.n).map(|k| self.at(k, self.m)).collect()
    }

    /// Every ring's filaments with strengths `gamma` (`j·M + i`): spanwise segments carry
    /// section `j`'s core, chordwise ones their node's.
    pub(super) fn segments(&self, gamma: &[f64], cores: &Cores, out: &mut Segments) {
        for j in 0..self.n {
            for i in 0..self.m {
                let g = gamma[j * self.m + i];
                if g == 0.0 {
                    continue;
                }
                let [ab, bc, cd, da] = self.ring(i, j);
                out.push(ab.0, ab.1, g, cores.section[j]);
                out.push(bc.0, bc.1, g, cores.node[j + 1]);
                out.push(cd.0, cd.1, g, cores.section[j]);
                out.push(da.0, da.1, g, cores.node[j]);
            }
        }
    }

    /// The influence matrix `a[p · NM + q]` (normal velocity at collocation point `p` of
    /// ring `q` at unit strength, every blade, `images`; the other blades' rings with the
    /// core model `cm`) and the induced angle's ring part `eps[j · NM + q]` (the mean over
    /// section `j`'s points of the same without blade 0's bound sides), with the bound sides
    /// of blade 0 divided by `kappa[j] = a₀β_j/(2π)` in the rows of section `j` (see the
    /// module docs of `uvlm.rs`, *Compressibility* and *Force direction*).
    pub(super) fn influence(
        &self,
        images: &[DMat3],
        cm: CoreModel,
        cores: &Cores,
        kappa: &[f64],
    ) -> (Vec<f64>, Vec<f64>) {
        let (n, panels) = (self.n, self.m);
        let np = n * panels;
        let mut a = vec![0.0; np * np];
        let mut eps = vec![0.0; n * np];
        for j in 0..n {
            for i in 0..panels {
                let q = j * panels + i;
                let [ab, bc, cd, da] = self.ring(i, j);
                let cored = [
                    (ab.0, ab.1, cores.section[j]),
                    (bc.0, bc.1, cores.node[j + 1]),
                    (cd.0, cd.1, cores.section[j]),
                    (da.0, da.1, cores.node[j]),
                ];
                let sides = |y: DVec3, core: CoreModel, which: &[usize]| {
                    which.iter().fold(DVec3::ZERO, |u, &e| {
                        let (s, t, rc) = cored[e];
                        u + biot_savart::segment_velocity(y, s, t, 1.0, core, rc)
                    })
                };
                for p in 0..np {
                    let x = self.colloc[p];
                    let nh = self.normal[p];
                    let others = on_images(images, x, None, Some(cm), |y, core| sides(y, core, &[0, 1, 2, 3]));
                    // Blade 0's bound vortices: the ring's leading side, and its trailing
                    // side unless that lies on the shed line (the last ring's), where it
                    // meets the wake's newest shed filament.
                    let last = i + 1 == panels;
                    let own_bound = sides(x, OWN_CORE, if last { &[0] } else { &[0, 2] });
                    let shed_side = if last { sides(x, OWN_CORE, &[2]) } else { DVec3::ZERO };
                    let own_trailed = sides(x, OWN_CORE, &[1, 3]);
                    // Compressibility: the bound vortices induce at blade 0's points as on a
                    // section of lift slope a₀β (module docs); the induced angle leaves them
                    // out but keeps the shed-line side, which with the wake's filament there
                    // makes the vorticity shed during the step.
                    a[p * np + q] = own_bound.dot(nh) / kappa[p / panels] + (shed_side + own_trailed + others).dot(nh);
                    eps[(p / panels) * np + q] += (own_trailed + shed_side + others).dot(nh) / panels as f64;
                }
            }
        }
        (a, eps)
    }

    /// Normal velocity at every collocation point of the ring between rows `ahead` and
    /// `back` of section `s` at unit strength, on every blade (`images`): blade 0's ring
    /// singular, the others' with the core model `cm` and the lattice's radii for a ring of
    /// lattice row `row` (its leading side's age `row`, its trailed sides' `row + ½`, its
    /// closing side's `row + 1`, as [`WakeLattice::trailed`] and [`WakeLattice::shed`] give
    /// them).
    #[allow(clippy::too_many_arguments)]
    pub(super) fn wake_ring_column(
        &self,
        ahead: &[DVec3],
        back: &[DVec3],
        s: usize,
        row: usize,
        images: &[DMat3],
        cm: CoreModel,
        cores: &Cores,
        out: &mut [f64],
    ) {
        let age = row as f64;
        let edges = [
            (ahead[s], ahead[s + 1], cores.shed(s, age)),
            (ahead[s + 1], back[s + 1], cores.trailed(s + 1, age + 0.5)),
            (back[s + 1], back[s], cores.shed(s, age + 1.0)),
            (back[s], ahead[s], cores.trailed(s, age + 0.5)),
        ];
        for (p, o) in out.iter_mut().enumerate() {
            let x = self.colloc[p];
            let u = on_images(images, x, Some(OWN_CORE), Some(cm), |y, core| {
                edges
                    .iter()
                    .fold(DVec3::ZERO, |u, &(a, b, rc)| u + biot_savart::segment_velocity(y, a, b, 1.0, core, rc))
            });
            *o = u.dot(self.normal[p]);
        }
    }
}

/// The rotation about `+z` by `angle` (rad), from `libm`'s sine and cosine.
pub(super) fn rotation_z(angle: f64) -> DMat3 {
    let (s, c) = (libm::sin(angle), libm::cos(angle));
    DMat3::from_cols(DVec3::new(c, s, 0.0), DVec3::new(-s, c, 0.0), DVec3::Z)
}

/// The wake's influence on the collocation points, ring row by ring row, while the wake is
/// rigid in the blade's frame: `rows[i][s · NM + p]`, the normal velocity at `p` of wake
/// ring `(i, s)` at unit strength on every blade, in the frame of the pose at `t = 0`.
#[derive(Clone, Debug, Default)]
pub(super) struct WakeKernels {
    pub epoch: u64,
    rows: Vec<Vec<f64>>,
}

/// The blade's frame and the lattice as the wake kernels see them.
pub(super) struct BodyFrame<'a> {
    /// The surface of the pose at `t = 0`.
    pub body: &'a Surface,
    /// The turn from the inertial frame back to the body's (`None`: a wing, no turn).
    pub back: Option<DMat3>,
    pub images: &'a [DMat3],
    pub core_model: CoreModel,
    pub cores: &'a Cores,
}

impl WakeKernels {
    /// Empty kernels of the wake's epoch `epoch`.
    pub(super) fn new(epoch: u64) -> Self {
        Self { epoch, rows: Vec::new() }
    }

    /// Builds the kernels of the wake's rings not built yet, row by row, from the rows of
    /// `wake` turned back into the body's frame by `frame.back`: the wake is rigid there, so
    /// a ring row's kernel holds until the wake is laid again (a new epoch).
    pub(super) fn extend(&mut self, frame: &BodyFrame, wake: &WakeLattice) {
        let body_row = |pos: &[DVec3]| -> Vec<DVec3> {
            match frame.back {
                Some(r) => pos.iter().map(|&p| r * p).collect(),
                None => pos.to_vec(),
            }
        };
        let (n, np) = (frame.body.n, frame.body.colloc.len());
        // A lattice laid twice (`WakeLattice::share`): a ring with a corner elsewhere on
        // the second laying is `(1 − s)` of itself there plus `s` of itself here.
        let alt_of = |i: usize| wake.rows[i].alt.as_deref().map(body_row);
        let (mut ahead, mut ahead_alt) = match self.rows.len() {
            0 => (frame.body.shed_line(), None),
            i => (body_row(&wake.rows[i - 1].pos), alt_of(i - 1)),
        };
        let mut other = vec![0.0; np];
        while self.rows.len() < wake.len() {
            let i = self.rows.len();
            let behind = body_row(&wake.rows[i].pos);
            let behind_alt = alt_of(i);
            let mut col = vec![0.0; n * np];
            for s in 0..n {
                let out = &mut col[s * np..(s + 1) * np];
                frame.body.wake_ring_column(&ahead, &behind, s, i, frame.images, frame.core_model, frame.cores, out);
                if let Some(b2) = &behind_alt {
                    let a2 = ahead_alt.as_deref().unwrap_or(&ahead);
                    let moved = [s, s + 1].iter().any(|&k| a2[k] != ahead[k] || b2[k] != behind[k]);
                    if moved {
                        frame.body.wake_ring_column(
                            a2,
                            b2,
                            s,
                            i,
                            frame.images,
                            frame.core_model,
                            frame.cores,
                            &mut other,
                        );
                        for (o, t) in out.iter_mut().zip(&other) {
                            *o = (1.0 - wake.share) * *o + wake.share * t;
                        }
                    }
                }
            }
            self.rows.push(col);
            ahead = behind;
            ahead_alt = behind_alt;
        }
    }

    /// Column `s` of `Σ_i K_i` (`np` values): the normal velocity at the collocation points
    /// of every built ring row at unit strength on section `s`.
    pub(super) fn column_sum(&self, s: usize, np: usize) -> Vec<f64> {
        let mut w = vec![0.0; np];
        for kernel in &self.rows {
            for (wp, kp) in w.iter_mut().zip(&kernel[s * np..(s + 1) * np]) {
                *wp += kp;
            }
        }
        w
    }

    /// The known wake's normal velocity at the `np` collocation points: `Σ_i K_i G_i` over
    /// the rows of `wake` (kernels built for every row).
    pub(super) fn apply(&self, wake: &WakeLattice, np: usize) -> Vec<f64> {
        let mut w = vec![0.0; np];
        for (row, kernel) in wake.rows.iter().zip(&self.rows) {
            for (s, &g) in row.gamma.iter().enumerate() {
                if g == 0.0 {
                    continue;
                }
                for (wp, kp) in w.iter_mut().zip(&kernel[s * np..(s + 1) * np]) {
                    *wp += g * kp;
                }
            }
        }
        w
    }
}
