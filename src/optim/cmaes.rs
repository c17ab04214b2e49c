//! CMA-ES after N. Hansen, "The CMA Evolution Strategy: A Tutorial" (arXiv:1604.00772),
//! Table 1 defaults with positive recombination weights: weighted recombination, cumulative
//! step-size adaptation, rank-one and rank-mu covariance updates. Ask/tell interface;
//! every candidate draws from its own seeded random stream (seed, generation, index), so
//! results do not depend on evaluation order or thread count.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rand::rngs::StdRng;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};

/// CMA-ES strategy parameters for dimension n (Hansen's tutorial, Table 1), fixed for a run.
#[derive(Debug, Clone)]
pub struct CmaParams {
    pub(crate) n: usize,
    /// Population size: candidates per generation.
    pub lambda: usize,
    /// Number of parents: the best `mu` candidates recombine into the new mean.
    pub mu: usize,
    /// Positive recombination weights of the `mu` best candidates, best first; they sum to 1.
    pub weights: Vec<f64>,
    /// Variance-effective selection mass, 1 / sum(w_i^2).
    pub mu_eff: f64,
    /// Learning rate of the step-size evolution path p_sigma (cumulation for sigma).
    pub c_sigma: f64,
    pub(crate) d_sigma: f64,
    pub(crate) c_c: f64,
    /// Learning rate of the rank-one covariance update.
    pub c_1: f64,
    /// Learning rate of the rank-mu covariance update.
    pub c_mu: f64,
    /// E||N(0, I)||.
    pub(crate) chi_n: f64,
    /// Active CMA (tutorial eq. 53): negative weights of ranks mu+1..lambda for the
    /// covariance update; empty when off.
    pub negative_weights: Vec<f64>,
}

impl CmaParams {
    /// Tutorial Table 1. `lambda` default 4 + floor(3 ln n), `mu` default floor(lambda / 2).
    pub fn new(n: usize, lambda: Option<usize>, mu: Option<usize>) -> CmaParams {
        let nf = n as f64;
        let lambda = lambda.unwrap_or(4 + (3.0 * nf.ln()).floor() as usize).max(2);
        let mu = mu.unwrap_or(lambda / 2).clamp(1, lambda);
        // w'_i = ln((lambda + 1) / 2) - ln i for i = 1..mu, normalised to sum 1. With
        // mu < lambda/2 the tutorial's formula still gives positive weights; with the
        // default mu = lambda/2 it is exactly Table 1.
        let raw: Vec<f64> = (1..=mu).map(|i| ((lambda as f64 + 1.0) / 2.0).ln().max((mu as f64 + 0.5).ln()) - (i as f64).ln()).collect();
        let s: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / s).collect();
        let mu_eff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let c_sigma = (mu_eff + 2.0) / (nf + mu_eff + 5.0);
        let d_sigma = 1.0 + 2.0 * (((mu_eff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + c_sigma;
        let c_c = (4.0 + mu_eff / nf) / (nf + 4.0 + 2.0 * mu_eff / nf);
        let c_1 = 2.0 / ((nf + 1.3).powi(2) + mu_eff);
        let c_mu = (1.0 - c_1).min(2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((nf + 2.0).powi(2) + mu_eff));
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        CmaParams { n, lambda, mu, weights, mu_eff, c_sigma, d_sigma, c_c, c_1, c_mu, chi_n, negative_weights: Vec::new() }
    }

    /// Turn active CMA on: w'_i = ln((lambda + 1)/2) - ln i for the ranks after mu,
    /// scaled to sum to -min(1 + c_1/c_mu, 1 + 2 mu_eff^- / (mu_eff + 2),
    /// (1 - c_1 - c_mu)/(n c_mu)) (tutorial eq. 50-53; pycma's default `CMA_active`).
    pub fn with_active(mut self, on: bool) -> CmaParams {
        self.negative_weights.clear();
        if !on || self.mu >= self.lambda {
            return self;
        }
        let half = ((self.lambda as f64 + 1.0) / 2.0).ln();
        let raw: Vec<f64> = (self.mu + 1..=self.lambda).map(|i| (half - (i as f64).ln()).min(0.0)).collect();
        let abs_sum: f64 = raw.iter().map(|w| -w).sum();
        if abs_sum <= 0.0 {
            return self;
        }
        let mu_eff_neg = abs_sum * abs_sum / raw.iter().map(|w| w * w).sum::<f64>();
        let alpha_mu = 1.0 + self.c_1 / self.c_mu;
        let alpha_mu_eff = 1.0 + 2.0 * mu_eff_neg / (self.mu_eff + 2.0);
        let alpha_posdef = (1.0 - self.c_1 - self.c_mu) / (self.n as f64 * self.c_mu);
        let scale = alpha_mu.min(alpha_mu_eff).min(alpha_posdef) / abs_sum;
        self.negative_weights = raw.iter().map(|w| w * scale).collect();
        self
    }
}

/// One CMA-ES run. Search space: x = mean + sigma * B D z; the initial covariance is
/// diag(std^2) with sigma = 1, so per-parameter standard deviations come from the scenario.
#[derive(Debug, Clone)]
pub struct Cmaes {
    /// Strategy parameters.
    pub p: CmaParams,
    pub(crate) seed: u64,
    /// Generations told so far (also counted while halted).
    pub generation: u64,
    /// Distribution mean, in parameter units.
    pub mean: DVector<f64>,
    /// Overall step size; 1 at the start, the widths being in `cov`.
    pub sigma: f64,
    /// Covariance matrix C (initially diag(std^2)).
    pub cov: DMatrix<f64>,
    pub(crate) p_sigma: DVector<f64>,
    pub(crate) p_c: DVector<f64>,
    pub(crate) lower: Vec<f64>,
    pub(crate) upper: Vec<f64>,
    /// The run has stopped: an update would have left its distribution unsound (`sound`),
    /// so it keeps the last sound one and asks no more candidates (pycma's tolconditioncov).
    pub halted: bool,
    // eigen decomposition of cov, refreshed after each tell
    b: DMatrix<f64>,
    d: DVector<f64>,
}

/// Most free parameters a run takes: the paper's controller has 90; the covariance of
/// 10 000 is 800 MB, beyond which a checkpoint is taken to be damaged.
pub(crate) const MAX_DIMENSION: usize = 10_000;

/// Largest condition number of the covariance a run goes on with (pycma's tolconditioncov):
/// beyond it the eigen decomposition loses the narrow directions to round-off.
pub(crate) const MAX_CONDITION: f64 = 1e14;

/// A candidate: the point to evaluate, clipped to the bounds.
#[derive(Debug, Clone)]
pub struct Candidate {
    /// Parameter vector, within the lower and upper bounds.
    pub x: Vec<f64>,
}

/// splitmix64's output function: decorrelates nearby integers into well-mixed seeds.
pub(crate) fn splitmix_finalise(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn mix(z: u64) -> u64 {
    // (seed, generation, index) -> a stream seed
    splitmix_finalise(z.wrapping_add(0x9E37_79B9_7F4A_7C15))
}

impl Cmaes {
    /// A run from `mean` with per-parameter widths `std`, within [lower, upper]; `lambda` and `mu`
    /// default to Table 1; `seed` fixes every candidate's random stream.
    pub fn new(mean: &[f64], std: &[f64], lower: &[f64], upper: &[f64], lambda: Option<usize>, mu: Option<usize>, seed: u64) -> Cmaes {
        let n = mean.len();
        let p = CmaParams::new(n, lambda, mu);
        let cov = DMatrix::from_diagonal(&DVector::from_iterator(n, std.iter().map(|s| s * s)));
        let mut c = Cmaes {
            p,
            seed,
            generation: 0,
            mean: DVector::from_column_slice(mean),
            sigma: 1.0,
            cov,
            p_sigma: DVector::zeros(n),
            p_c: DVector::zeros(n),
            lower: lower.to_vec(),
            upper: upper.to_vec(),
            halted: false,
            b: DMatrix::identity(n, n),
            d: DVector::from_iterator(n, std.iter().copied()),
        };
        c.decompose();
        c
    }

    /// With active CMA on or off (`CmaParams::with_active`).
    pub fn active(mut self, on: bool) -> Cmaes {
        self.p = self.p.with_active(on);
        self
    }

    /// Refresh the eigen decomposition after `cov` changed (`tell`, a checkpoint's run).
    pub(crate) fn decompose(&mut self) {
        // enforce symmetry against round-off before the eigen solver
        let n = self.p.n;
        for i in 0..n {
            for j in 0..i {
                let v = 0.5 * (self.cov[(i, j)] + self.cov[(j, i)]);
                self.cov[(i, j)] = v;
                self.cov[(j, i)] = v;
            }
        }
        let e = SymmetricEigen::new(self.cov.clone());
        self.b = e.eigenvectors;
        self.d = e.eigenvalues.map(|v| v.max(1e-300).sqrt());
    }

    /// The standard-normal vector of candidate `k` of the current generation.
    pub(crate) fn draw(&self, k: usize) -> DVector<f64> {
        let s = mix(self.seed ^ mix(self.generation.wrapping_mul(0x1000_0000_01b3) ^ mix(k as u64 + 1)));
        let mut rng = StdRng::seed_from_u64(s);
        DVector::from_iterator(self.p.n, (0..self.p.n).map(|_| StandardNormal.sample(&mut rng)))
    }

    /// Whether the distribution can be sampled and updated: a finite positive step size, a
    /// finite mean and covariance, and the covariance's condition within `MAX_CONDITION`
    /// (a matrix that is not positive definite has eigenvalues clamped near 0, so it fails too).
    pub(crate) fn sound(&self) -> bool {
        let (d_min, d_max) = (self.d.min(), self.d.max());
        self.sigma.is_finite() && self.sigma > 0.0 && (self.sigma * d_max).is_finite()
            && self.mean.iter().chain(self.cov.iter()).all(|v| v.is_finite())
            && d_min > 0.0 && d_max * d_max <= MAX_CONDITION * d_min * d_min
    }

    /// The lambda candidates of this generation, clipped to the bounds; none once halted.
    pub fn ask(&self) -> Vec<Candidate> {
        let count = if self.halted { 0 } else { self.p.lambda };
        (0..count).map(|k| {
            let z = self.draw(k);
            let y = &self.b * z.component_mul(&self.d);
            let x = &self.mean + y * self.sigma;
            Candidate { x: x.iter().enumerate().map(|(i, v)| v.clamp(self.lower[i], self.upper[i])).collect() }
        }).collect()
    }

    /// Update from the costs of `ask`'s candidates (same order). The clipped points are the
    /// ones used for the update ("repair" of the tutorial's boundary handling).
    /// A halted run only counts the generation; an update that would leave the distribution
    /// unsound is undone and halts the run.
    pub fn tell(&mut self, cands: &[Candidate], costs: &[f64]) {
        if self.halted || cands.is_empty() {
            self.generation += 1;
            return;
        }
        let before = self.clone();
        self.update(cands, costs);
        if !self.sound() {
            *self = before;
            self.halted = true;
            self.generation += 1;
        }
    }

    fn update(&mut self, cands: &[Candidate], costs: &[f64]) {
        let n = self.p.n;
        let mut order: Vec<usize> = (0..cands.len()).collect();
        // NaN sorts last; ties keep candidate order (stable sort), so the update is deterministic
        order.sort_by(|&a, &b| costs[a].partial_cmp(&costs[b]).unwrap_or_else(|| costs[a].is_nan().cmp(&costs[b].is_nan())));
        // steps of the mu best (recombination) and, with active CMA, of the worst after them
        let steps: Vec<DVector<f64>> = order.iter().take(self.p.mu + self.p.negative_weights.len())
            .map(|&k| (DVector::from_column_slice(&cands[k].x) - &self.mean) / self.sigma).collect();
        let (ys, ys_worst) = steps.split_at(self.p.mu.min(steps.len()));
        let mut y_w = DVector::zeros(n);
        for (w, y) in self.p.weights.iter().zip(ys) {
            y_w += y * *w;
        }
        self.mean += &y_w * self.sigma;
        // C^(-1/2) y_w = B D^-1 B^T y_w
        let inv_sqrt_y = &self.b * (self.b.transpose() * &y_w).component_div(&self.d);
        let cs = self.p.c_sigma;
        self.p_sigma = &self.p_sigma * (1.0 - cs) + inv_sqrt_y * (cs * (2.0 - cs) * self.p.mu_eff).sqrt();
        let g1 = (self.generation + 1) as f64;
        let ps_norm = self.p_sigma.norm();
        let h_sigma = ps_norm / (1.0 - (1.0 - cs).powf(2.0 * g1)).sqrt() < (1.4 + 2.0 / (n as f64 + 1.0)) * self.p.chi_n;
        let hs = if h_sigma { 1.0 } else { 0.0 };
        let cc = self.p.c_c;
        self.p_c = &self.p_c * (1.0 - cc) + &y_w * (hs * (cc * (2.0 - cc) * self.p.mu_eff).sqrt());
        let delta_h = (1.0 - hs) * cc * (2.0 - cc);
        let (c1, cmu) = (self.p.c_1, self.p.c_mu);
        let sum_w: f64 = self.p.weights.iter().chain(&self.p.negative_weights).sum();
        let mut cov = &self.cov * (1.0 + c1 * delta_h - c1 - cmu * sum_w);
        cov += (&self.p_c * self.p_c.transpose()) * c1;
        for (w, y) in self.p.weights.iter().zip(ys) {
            cov += (y * y.transpose()) * (cmu * w);
        }
        // active CMA: the worst candidates shrink C along their directions, each weight
        // rescaled by n / ||C^(-1/2) y||^2 so long steps do not dominate (tutorial eq. 46)
        for (w, y) in self.p.negative_weights.iter().zip(ys_worst) {
            let z = (self.b.transpose() * y).component_div(&self.d);
            let w = w * n as f64 / z.norm_squared().max(1e-300);
            cov += (y * y.transpose()) * (cmu * w);
        }
        self.cov = cov;
        self.sigma *= ((cs / self.p.d_sigma) * (ps_norm / self.p.chi_n - 1.0)).exp();
        self.generation += 1;
        self.decompose();
    }

    /// Current standard deviation of each parameter, sigma * sqrt(C_ii) (a .par's std column).
    pub fn stds(&self) -> Vec<f64> {
        (0..self.mean.len()).map(|i| self.sigma * self.cov[(i, i)].sqrt()).collect()
    }

    /// Largest standard deviation along any axis (sigma * max D).
    pub fn max_std(&self) -> f64 {
        self.sigma * self.d.max()
    }
}
