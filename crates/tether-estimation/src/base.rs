//! Base parameters: the combinations of the standard parameters that the joint torques
//! identify (Gautier & Khalil, "Direct calculation of minimum set of inertial parameters of
//! serial robots", IEEE TRA 6(3), 1990, numerically as Gautier, "Numerical calculation of the
//! base inertial parameters of robots", J. Robotic Systems 8(4), 1991).
//!
//! The regressor `W` of the standard parameters is stacked over random states. Its columns
//! are taken in a preferred order — friction coefficients, then per body from the base
//! outwards the rotational inertias (`izz, iyy, ixx, ixy, ixz, iyz`), the first moments and
//! last the mass — and a column is independent when its part orthogonal to the independent
//! columns before it (Gram–Schmidt, twice) keeps more than `tolerance` of its norm. That gives
//! the rank r, the independent columns I and the dependent ones D with `W_D = W_I K`
//! (K by least squares on W_I, exact for dependent columns). So `Y π = Y_I (π_I + K π_D)`:
//!
//! ```text
//! β = π_I + K π_D               (base parameters, r of them)
//! Y_β = Y_I                     (their regressor: the columns I of Y)
//! N = [−K; I] on (I, D)         (null space: Y N = 0 for every state)
//! ```
//!
//! The order makes the representatives those of the regrouping rules of Gautier & Khalil: an
//! outer link's mass and first moments regroup into the inner links' inertias and first
//! moments (for a planar arm `ZZ₁R = ZZ₁ + l₁² (m₂ + m₃) + …`, written `link1.izz + 1 link2.m + …`).
//! Parameters that never enter the torques (a zero column) are dependent with a zero column
//! of K. The result depends on the model only, not on the sampled states, once they excite
//! every combination (a few hundred random states do; the sampling is seeded).

use faer::linalg::solvers::SolveLstsq;
use nalgebra::{DMatrix, DVector};
use tether_control::SplitMix64;
use tether_rbd::{Data, Model};

use crate::error::{check_len, EstimationError};
use crate::parameters::{FrictionTerms, StandardParameters};

/// Options of [`BaseParameters::new`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BaseOptions {
    /// Random states stacked (> 0).
    pub samples: usize,
    /// Seed of the states.
    pub seed: u64,
    /// Relative rank tolerance on the diagonal of R (in (0, 1)).
    pub rank_tolerance: f64,
}

impl Default for BaseOptions {
    fn default() -> Self {
        Self {
            samples: 400,
            seed: 1,
            rank_tolerance: 1e-8,
        }
    }
}

/// Base parameters of a model (module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct BaseParameters {
    standard: StandardParameters,
    independent: Vec<usize>,
    dependent: Vec<usize>,
    combination: DMatrix<f64>,
}

/// Coefficients of K below this are read as zero (they are round-off of the factorisation).
const COEFFICIENT_FLOOR: f64 = 1e-9;

impl BaseParameters {
    /// The base parameters of `model` with the friction terms `friction`.
    ///
    /// # Errors
    /// [`EstimationError::InvalidOption`] for no samples or a tolerance outside (0, 1); model
    /// errors.
    pub fn new(
        model: &Model,
        friction: FrictionTerms,
        options: BaseOptions,
    ) -> Result<Self, EstimationError> {
        if options.samples == 0 {
            return Err(EstimationError::InvalidOption {
                name: "samples",
                value: 0.0,
                reason: "need at least one state",
            });
        }
        if !(options.rank_tolerance > 0.0 && options.rank_tolerance < 1.0) {
            return Err(EstimationError::InvalidOption {
                name: "rank_tolerance",
                value: options.rank_tolerance,
                reason: "must be in (0, 1)",
            });
        }
        let standard = StandardParameters::new(model, friction);
        let (nv, p) = (model.nv(), standard.len());
        let mut data = Data::new(model);
        let mut rng = SplitMix64(options.seed);
        let mut draw = |scale: f64| scale * (2.0 * rng.uniform() - 1.0);
        let neutral = model.neutral_configuration();
        let mut y = DMatrix::zeros(nv, p);
        let rows = options.samples * nv;
        let mut w = faer::Mat::<f64>::zeros(rows, p);
        for k in 0..options.samples {
            let dq: Vec<f64> = (0..nv).map(|_| draw(std::f64::consts::PI)).collect();
            let q = model.integrate(neutral.as_slice(), &dq, 1.0)?;
            let v: Vec<f64> = (0..nv).map(|_| draw(2.0)).collect();
            let a: Vec<f64> = (0..nv).map(|_| draw(5.0)).collect();
            standard.regressor(model, &mut data, (q.as_slice(), &v, &a), &mut y)?;
            for i in 0..nv {
                for j in 0..p {
                    w[(k * nv + i, j)] = y[(i, j)];
                }
            }
        }
        // Gram–Schmidt in the preferred order (module documentation).
        let order = preferred_order(&standard, model.nbodies());
        let mut basis: Vec<Vec<f64>> = Vec::new();
        let mut independent = Vec::new();
        let mut dependent = Vec::new();
        let scale = (0..p)
            .map(|j| (0..rows).map(|i| w[(i, j)] * w[(i, j)]).sum::<f64>().sqrt())
            .fold(0.0, f64::max);
        for &c in &order {
            let mut x: Vec<f64> = (0..rows).map(|i| w[(i, c)]).collect();
            let norm = x.iter().map(|v| v * v).sum::<f64>().sqrt();
            for _ in 0..2 {
                for e in &basis {
                    let d: f64 = e.iter().zip(&x).map(|(a, b)| a * b).sum();
                    for (xi, ei) in x.iter_mut().zip(e) {
                        *xi -= d * ei;
                    }
                }
            }
            let rest = x.iter().map(|v| v * v).sum::<f64>().sqrt();
            if norm > options.rank_tolerance * scale && rest > options.rank_tolerance * norm {
                x.iter_mut().for_each(|v| *v /= rest);
                basis.push(x);
                independent.push(c);
            } else {
                dependent.push(c);
            }
        }
        // K: least squares of the dependent columns on the independent ones.
        let wi = faer::Mat::<f64>::from_fn(rows, independent.len(), |i, j| w[(i, independent[j])]);
        let wd = faer::Mat::<f64>::from_fn(rows, dependent.len(), |i, j| w[(i, dependent[j])]);
        let k = wi.qr().solve_lstsq(&wd);
        let mut pairs_i: Vec<(usize, usize)> = independent
            .iter()
            .enumerate()
            .map(|(i, &c)| (c, i))
            .collect();
        let mut pairs_d: Vec<(usize, usize)> =
            dependent.iter().enumerate().map(|(i, &c)| (c, i)).collect();
        pairs_i.sort_unstable();
        pairs_d.sort_unstable();
        let combination = DMatrix::from_fn(pairs_i.len(), pairs_d.len(), |i, j| {
            let x = k[(pairs_i[i].1, pairs_d[j].1)];
            if x.abs() < COEFFICIENT_FLOOR {
                0.0
            } else {
                x
            }
        });
        let independent: Vec<usize> = pairs_i.iter().map(|x| x.0).collect();
        let dependent: Vec<usize> = pairs_d.iter().map(|x| x.0).collect();
        Ok(Self {
            standard,
            independent,
            dependent,
            combination,
        })
    }

    /// Number of base parameters r.
    pub fn count(&self) -> usize {
        self.independent.len()
    }

    /// The standard layout.
    pub fn standard(&self) -> &StandardParameters {
        &self.standard
    }

    /// Standard parameters that are base parameters (their representative, increasing).
    pub fn independent(&self) -> &[usize] {
        &self.independent
    }

    /// Standard parameters regrouped into the others or unidentifiable (increasing).
    pub fn dependent(&self) -> &[usize] {
        &self.dependent
    }

    /// K (r × (p − r)): `β = π_I + K π_D`.
    pub fn combination(&self) -> &DMatrix<f64> {
        &self.combination
    }

    /// The linear map from standard to base parameters (r × p).
    pub fn standard_to_base(&self) -> DMatrix<f64> {
        let mut m = DMatrix::zeros(self.count(), self.standard.len());
        for (i, &c) in self.independent.iter().enumerate() {
            m[(i, c)] = 1.0;
            for (j, &d) in self.dependent.iter().enumerate() {
                m[(i, d)] = self.combination[(i, j)];
            }
        }
        m
    }

    /// A basis of the null space of every regressor (p × (p − r)): column j moves dependent
    /// parameter j by 1 and the independent ones by −K[:, j].
    pub fn null_space(&self) -> DMatrix<f64> {
        let mut n = DMatrix::zeros(self.standard.len(), self.dependent.len());
        for (j, &d) in self.dependent.iter().enumerate() {
            n[(d, j)] = 1.0;
            for (i, &c) in self.independent.iter().enumerate() {
                n[(c, j)] = -self.combination[(i, j)];
            }
        }
        n
    }

    /// β of the standard parameters `standard`.
    ///
    /// # Errors
    /// `DimensionMismatch`.
    pub fn base_of(&self, standard: &DVector<f64>) -> Result<DVector<f64>, EstimationError> {
        check_len("standard parameters", self.standard.len(), standard.len())?;
        Ok(DVector::from_fn(self.count(), |i, _| {
            standard[self.independent[i]]
                + self
                    .dependent
                    .iter()
                    .enumerate()
                    .map(|(j, &d)| self.combination[(i, j)] * standard[d])
                    .sum::<f64>()
        }))
    }

    /// Names of the base parameters: each its representative's name.
    pub fn names(&self) -> Vec<String> {
        self.independent
            .iter()
            .map(|&c| self.standard.names()[c].clone())
            .collect()
    }

    /// Every base parameter written out ([`Self::describe`]).
    pub fn descriptions(&self) -> Vec<String> {
        (0..self.count()).map(|i| self.describe(i)).collect()
    }

    /// Base parameter i written out: `link2.izz + 1 link3.m + 0.5 link3.mcx`.
    pub fn describe(&self, i: usize) -> String {
        let names = self.standard.names();
        let mut s = names[self.independent[i]].clone();
        for (j, &d) in self.dependent.iter().enumerate() {
            let k = self.combination[(i, j)];
            if k != 0.0 {
                let sign = if k < 0.0 { "−" } else { "+" };
                s.push_str(&format!(
                    " {sign} {} {}",
                    format_coefficient(k.abs()),
                    names[d]
                ));
            }
        }
        s
    }

    /// The base regressor `Y_β` (nv × r) from the standard one `full` (nv × p).
    ///
    /// # Errors
    /// `DimensionMismatch`.
    pub fn select(
        &self,
        full: &DMatrix<f64>,
        out: &mut DMatrix<f64>,
    ) -> Result<(), EstimationError> {
        check_len(
            "standard regressor columns",
            self.standard.len(),
            full.ncols(),
        )?;
        check_len("base regressor rows", full.nrows(), out.nrows())?;
        check_len("base regressor columns", self.count(), out.ncols())?;
        for (i, &c) in self.independent.iter().enumerate() {
            out.column_mut(i).copy_from(&full.column(c));
        }
        Ok(())
    }
}

/// Friction columns first, then per body (base outwards) izz, iyy, ixx, ixy, ixz, iyz, mcx,
/// mcy, mcz, m (indices into `Inertia::to_parameters`: 9, 6, 4, 5, 7, 8, 1, 2, 3, 0).
fn preferred_order(standard: &StandardParameters, nbodies: usize) -> Vec<usize> {
    let rb = 10 * nbodies;
    let mut order: Vec<usize> = (rb..standard.len()).collect();
    for b in 0..nbodies {
        order.extend([9, 6, 4, 5, 7, 8, 1, 2, 3, 0].map(|k| 10 * b + k));
    }
    order
}

fn format_coefficient(k: f64) -> String {
    let rounded = (k * 1e6).round() / 1e6;
    if (k - rounded).abs() < 1e-9 {
        format!("{rounded}")
    } else {
        format!("{k:.6e}")
    }
}
