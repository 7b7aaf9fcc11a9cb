//! The finite-element deck: mesh, assembled matrices, their factorization and the lowest modes.
//!
//! [`FeDeck`] is the FE counterpart of `bridge_plate_model::Plate`: built once from [`FeParams`], it
//! holds the modes ascending in frequency (mass-normalised, so every modal mass is 1 kg) and
//! evaluates a mode, or any field given in equation order, at a point with the element's own
//! shape functions. The Cholesky factor of `K` is kept for static solves.

use crate::assembly::assemble_uniform;
use crate::eigen::{EigenSettings, lowest_modes};
use crate::element::{ELEMENT_DOFS, NODE_DOFS, PlateMaterial, bfs_matrices, shape_values};
use crate::error::FeError;
use crate::mesh::Mesh;
use crate::params::{DeckModel, FeParams};
use crate::sparse::{Cholesky, SymmetricMatrix};
use crate::tbeam_model::assemble_tbeam;
use bridge_plate_model::PointLoad;
use bridge_plate_model::Rigidities;
use deck_model::ModalDeck;

/// One mode of the FE deck.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FeMode {
    /// Circular frequency ω (rad/s).
    pub omega: f64,
    /// Frequency f = ω/2π (Hz).
    pub frequency_hz: f64,
    /// Frequency parameter `λ² = ω a² √(ρh/Dy)` with the deck's `ρ, h, Dy`, as the plate
    /// reports it (for the T-beam model a label only: its mass and stiffness are the section's).
    pub lambda2: f64,
    /// Modal mass `φᵀ M φ` (kg): 1 by the normalisation.
    pub modal_mass: f64,
}

/// A meshed deck with its lowest modes.
#[derive(Debug, Clone)]
pub struct FeDeck {
    params: FeParams,
    rigidities: Rigidities,
    mesh: Mesh,
    k: SymmetricMatrix,
    m: SymmetricMatrix,
    k_factor: Cholesky,
    modes: Vec<FeMode>,
    /// Bending DOF values of every mode: `[(4·node + d)·modes + k]`, zero where constrained.
    shapes: Vec<f64>,
    /// The elastic nodal forces `K φ_k` summed over each node line `x = i·hx`: vertical
    /// forces `[i·modes + k]` (N) and moments conjugate to `w_x` (N·m).
    line_force: Vec<f64>,
    line_moment: Vec<f64>,
    iterations: usize,
}

impl FeParams {
    /// The mesh and the assembled stiffness and mass matrices of the deck model (the
    /// orthotropic plate's BFS elements, or the T-beam model).
    ///
    /// # Errors
    /// A deck parameter or mesh size that is out of range.
    pub fn assemble(&self) -> Result<(Mesh, SymmetricMatrix, SymmetricMatrix), FeError> {
        let d = &self.deck;
        match self.model {
            DeckModel::OrthotropicPlate => {
                let rigidities = d.validate()?;
                let mesh = Mesh::new(d.a, d.b, self.nx, self.ny)?;
                let mat = PlateMaterial {
                    dx: rigidities.dx,
                    dy: rigidities.dy,
                    d1: rigidities.d1,
                    dxy: rigidities.dxy,
                    mass_per_area: d.mass_per_area(),
                };
                let (ke, me) = bfs_matrices(&mat, mesh.hx(), mesh.hy());
                let (k, m) = assemble_uniform(&mesh, &ke, &me);
                Ok((mesh, k, m))
            }
            DeckModel::TBeam(section) => assemble_tbeam(&section, d, self.nx, self.ny),
        }
    }
}

impl FeDeck {
    /// Check `params`, mesh, assemble, factor and find the lowest `params.modes` modes.
    ///
    /// # Errors
    /// Any parameter error, [`FeError::NotPositiveDefinite`], [`FeError::TooManyModes`] or
    /// [`FeError::EigenNotConverged`].
    pub fn new(params: FeParams) -> Result<Self, FeError> {
        Self::with_settings(params, &EigenSettings::default())
    }

    /// As [`Self::new`] with explicit eigen-solver settings.
    ///
    /// # Errors
    /// As [`Self::new`].
    pub fn with_settings(params: FeParams, settings: &EigenSettings) -> Result<Self, FeError> {
        params.check_sizes()?;
        let rigidities = params.deck.validate()?;
        let d = &params.deck;
        let (mesh, k, m) = params.assemble()?;
        let k_factor = k.cholesky()?;
        let pairs = lowest_modes(&k, &m, &k_factor, params.modes, settings)?;
        let nm = params.modes;
        let lambda_scale = d.a * d.a * (d.mass_per_area() / rigidities.dy).sqrt();
        let modes = pairs
            .values
            .iter()
            .map(|&w2| {
                let omega = w2.sqrt();
                FeMode {
                    omega,
                    frequency_hz: omega / (2.0 * std::f64::consts::PI),
                    lambda2: omega * lambda_scale,
                    modal_mass: 1.0,
                }
            })
            .collect();
        let mut shapes = vec![0.0; NODE_DOFS * mesh.node_count() * nm];
        for node in 0..mesh.node_count() {
            for dof in 0..NODE_DOFS {
                if let Some(e) = mesh.equation(node, dof) {
                    for k in 0..nm {
                        shapes[(NODE_DOFS * node + dof) * nm + k] = pairs.vector(k)[e];
                    }
                }
            }
        }
        let columns = mesh.nx() + 1;
        let (mut line_force, mut line_moment) = (vec![0.0; columns * nm], vec![0.0; columns * nm]);
        let mut elastic = vec![0.0; mesh.equation_count()];
        for kk in 0..nm {
            k.mul_vec(pairs.vector(kk), &mut elastic);
            for i in 0..columns {
                for j in 0..=mesh.ny() {
                    let node = mesh.node(i, j);
                    if let Some(e) = mesh.equation(node, 0) {
                        line_force[i * nm + kk] += elastic[e];
                    }
                    if let Some(e) = mesh.equation(node, 1) {
                        line_moment[i * nm + kk] += elastic[e];
                    }
                }
            }
        }
        Ok(Self {
            params,
            rigidities,
            mesh,
            k,
            m,
            k_factor,
            modes,
            shapes,
            line_force,
            line_moment,
            iterations: pairs.iterations,
        })
    }

    /// The parameters the deck was built from.
    pub fn params(&self) -> &FeParams {
        &self.params
    }

    /// The rigidities in use (after the plate crate's checks).
    pub fn rigidities(&self) -> &Rigidities {
        &self.rigidities
    }

    /// The mesh.
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// Assembled stiffness (constrained DOFs eliminated).
    pub fn stiffness(&self) -> &SymmetricMatrix {
        &self.k
    }

    /// Assembled consistent mass (constrained DOFs eliminated).
    pub fn mass(&self) -> &SymmetricMatrix {
        &self.m
    }

    /// The Cholesky factor of the stiffness.
    pub fn stiffness_factor(&self) -> &Cholesky {
        &self.k_factor
    }

    /// All modes kept, ascending in frequency.
    pub fn modes(&self) -> &[FeMode] {
        &self.modes
    }

    /// Natural frequencies (Hz), ascending.
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.frequency_hz).collect()
    }

    /// Subspace-iteration passes the modes took.
    pub fn eigen_iterations(&self) -> usize {
        self.iterations
    }

    /// Node DOF numbers and shape-function values of the element under `(x, y)`; `None` off
    /// the deck.
    pub(crate) fn shape_row(&self, x: f64, y: f64) -> Option<([usize; ELEMENT_DOFS], [f64; 16])> {
        let loc = self.mesh.locate(x, y)?;
        let n = shape_values(loc.xl, loc.yl, self.mesh.hx(), self.mesh.hy());
        Some((self.mesh.element_dofs(loc.ex, loc.ey), n))
    }

    /// `out[k] += f · φ_k(x, y)` for every mode (nothing off the deck). No allocation.
    pub fn accumulate_modes(&self, x: f64, y: f64, f: f64, out: &mut [f64]) {
        self.for_each_row(x, y, f, out, |out, row, c| {
            for (o, s) in out.iter_mut().zip(row) {
                *o += c * s;
            }
        });
    }

    /// `out[k] += weight[k] · f · φ_k(x, y)` (a unit weight multiplies exactly, so the numbers
    /// are those of [`Self::accumulate_modes`]). No allocation.
    fn accumulate_weighted(&self, x: f64, y: f64, f: f64, weight: &[f64], out: &mut [f64]) {
        self.for_each_row(x, y, f, out, |out, row, c| {
            for ((o, s), w) in out.iter_mut().zip(row).zip(weight) {
                *o += w * c * s;
            }
        });
    }

    /// `add(out, Φ_g, f·N_g)` for every DOF `g` of the element under `(x, y)` with a nonzero
    /// share `f·N_g` (nothing off the deck).
    fn for_each_row(
        &self,
        x: f64,
        y: f64,
        f: f64,
        out: &mut [f64],
        mut add: impl FnMut(&mut [f64], &[f64], f64),
    ) {
        let nm = self.modes.len();
        let Some((dofs, n)) = self.shape_row(x, y) else {
            return;
        };
        for (g, ni) in dofs.iter().zip(n) {
            let c = f * ni;
            if c != 0.0 {
                add(out, &self.shapes[g * nm..(g + 1) * nm], c);
            }
        }
    }

    /// `Σ_k c[k] φ_k(x, y)`; zero off the deck. No allocation.
    pub fn combine_modes(&self, x: f64, y: f64, c: &[f64]) -> f64 {
        let nm = self.modes.len();
        let Some((dofs, n)) = self.shape_row(x, y) else {
            return 0.0;
        };
        let mut w = 0.0;
        for (g, ni) in dofs.iter().zip(n) {
            if ni != 0.0 {
                let row = &self.shapes[g * nm..(g + 1) * nm];
                w += ni * row.iter().zip(c).map(|(s, q)| s * q).sum::<f64>();
            }
        }
        w
    }

    /// Mode `k` at `(x, y)` (mass-normalised); zero off the deck.
    pub fn mode_shape(&self, k: usize, x: f64, y: f64) -> f64 {
        let nm = self.modes.len();
        let Some((dofs, n)) = self.shape_row(x, y) else {
            return 0.0;
        };
        dofs.iter()
            .zip(n)
            .map(|(g, ni)| ni * self.shapes[g * nm + k])
            .sum()
    }

    /// Consistent nodal loads of point forces, in equation order (`Nᵀ F` at each load; loads
    /// off the deck act on nothing).
    pub fn load_vector(&self, loads: &[PointLoad]) -> Vec<f64> {
        let mut f = vec![0.0; self.mesh.equation_count()];
        for l in loads {
            if let Some((dofs, n)) = self.shape_row(l.x, l.y) {
                for (g, ni) in dofs.iter().zip(n) {
                    if let Some(e) = self.mesh.equation(g / NODE_DOFS, g % NODE_DOFS) {
                        f[e] += ni * l.force;
                    }
                }
            }
        }
        f
    }

    /// A field given in equation order (e.g. a static solution) interpolated at `(x, y)` with
    /// the shape functions; zero off the deck.
    pub fn interpolate(&self, u: &[f64], x: f64, y: f64) -> f64 {
        let Some((dofs, n)) = self.shape_row(x, y) else {
            return 0.0;
        };
        dofs.iter()
            .zip(n)
            .filter_map(|(g, ni)| {
                self.mesh
                    .equation(g / NODE_DOFS, g % NODE_DOFS)
                    .map(|e| ni * u[e])
            })
            .sum()
    }
}

/// The FE deck's modes are evaluated with the shape functions of one element: nothing to cache.
impl ModalDeck for FeDeck {
    type Evaluator = ();

    fn evaluator(&self) {}

    fn mode_count(&self) -> usize {
        self.modes.len()
    }

    fn omega(&self, k: usize) -> f64 {
        self.modes[k].omega
    }

    fn modal_mass(&self, k: usize) -> f64 {
        self.modes[k].modal_mass
    }

    fn zeta(&self) -> f64 {
        self.params.deck.zeta
    }

    fn monitor_point(&self) -> (f64, f64) {
        (self.params.deck.x_mon, self.params.deck.y_mon)
    }

    fn rigidities(&self) -> Rigidities {
        self.rigidities
    }

    /// The modes are mass-normalised (every `M_k` = 1), so the modal force is `f · φ_k`.
    fn add_modal_forces(&self, _: &mut (), x: f64, y: f64, f: f64, out: &mut [f64]) {
        self.accumulate_modes(x, y, f, out);
    }

    fn add_weighted(&self, _: &mut (), x: f64, y: f64, f: f64, weight: &[f64], out: &mut [f64]) {
        self.accumulate_weighted(x, y, f, weight, out);
    }

    fn combine(&self, _: &mut (), x: f64, y: f64, c: &[f64]) -> f64 {
        self.combine_modes(x, y, c)
    }

    fn on_deck(&self, x: f64, y: f64) -> bool {
        self.mesh.locate(x, y).is_some()
    }

    fn supports(&self) -> Vec<f64> {
        vec![0.0, self.mesh.a()]
    }

    /// The section moment and shear of the elastic nodal forces `K φ_k` of every mode, by
    /// the equilibrium of the simply supported span: each node line's vertical force `F_i`
    /// and moment `C_i` (conjugate to `w_x`) act through the beam influence lines,
    /// `M = Σ F_i G_M(x, x_i) + C_i ∂G_M/∂x_i`, `V = Σ F_i G_V(x, x_i) − C_i / a`, a node line
    /// on the section taking the mean of the two sides. The nodal forces stand for a
    /// distributed load, so between node lines the shear is that of the lumped forces
    /// (an error of order `hx/a` in the dynamic part only); the membrane forces of model 2
    /// do no work in these influence lines and are left out.
    fn section_modes(&self, x: f64, moment: &mut [f64], shear: &mut [f64]) {
        let (a, nm, hx) = (self.mesh.a(), self.modes.len(), self.mesh.hx());
        moment.fill(0.0);
        shear.fill(0.0);
        for i in 0..=self.mesh.nx() {
            let xi = i as f64 * hx;
            let left = (a - x) / a; // slope of G_M and value of G_V + x_i/a left of x
            let (g_m, dg_m, g_v) = if (xi - x).abs() <= 1e-9 * a {
                (xi * left, 0.5 * (left - x / a), 0.5 - xi / a)
            } else if xi < x {
                (xi * left, left, -xi / a)
            } else {
                (x * (a - xi) / a, -x / a, 1.0 - xi / a)
            };
            let (f, c) = (
                &self.line_force[i * nm..(i + 1) * nm],
                &self.line_moment[i * nm..(i + 1) * nm],
            );
            for k in 0..nm {
                moment[k] += f[k] * g_m + c[k] * dg_m;
                shear[k] += f[k] * g_v - c[k] / a;
            }
        }
    }

    fn frequencies_hz(&self) -> Vec<f64> {
        FeDeck::frequencies_hz(self)
    }
}
