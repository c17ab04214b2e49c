//! CMA-ES on the tutorial's standard test functions in 10 dimensions, and determinism.
//!
//! Budgets: Hansen & Ostermeier 2001 (Evol. Comput. 9:159, Fig. 3/4) and Hansen's tutorial
//! report for default CMA-ES in n = 10 about 1.5e3 evaluations to reach 1e-10 on the sphere,
//! 6e3 on the ellipsoid with condition 1e6, and 6e3 to 8e3 on Rosenbrock (start around 0.1,
//! sigma 0.5; a few percent of runs end in the local optimum). Our limits are twice these
//! (3e3, 1.2e4, 1.6e4 evaluations to 1e-8) and every seed tried must make it.

use gaitsim::optim::cmaes::Cmaes;

fn sphere(x: &[f64]) -> f64 {
    x.iter().map(|v| v * v).sum()
}
fn ellipsoid(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    x.iter().enumerate().map(|(i, v)| 1e6f64.powf(i as f64 / (n - 1.0)) * v * v).sum()
}
fn rosenbrock(x: &[f64]) -> f64 {
    x.windows(2).map(|w| 100.0 * (w[0] * w[0] - w[1]).powi(2) + (w[0] - 1.0).powi(2)).sum()
}

/// Evaluations until f < target (or None within the budget).
fn evaluations(f: fn(&[f64]) -> f64, x0: f64, sigma: f64, seed: u64, budget: usize) -> Option<usize> {
    evaluations_with(f, x0, sigma, seed, budget, false)
}

fn evaluations_with(f: fn(&[f64]) -> f64, x0: f64, sigma: f64, seed: u64, budget: usize, active: bool) -> Option<usize> {
    let n = 10;
    let mut c = Cmaes::new(&vec![x0; n], &vec![sigma; n], &vec![-1e9; n], &vec![1e9; n], None, None, seed).active(active);
    let mut evals = 0;
    while evals < budget {
        let cands = c.ask();
        let costs: Vec<f64> = cands.iter().map(|k| f(&k.x)).collect();
        evals += costs.len();
        if costs.iter().any(|v| *v < 1e-8) {
            return Some(evals);
        }
        c.tell(&cands, &costs);
        if c.halted {
            return None;
        }
    }
    None
}

#[test]
fn default_parameters_follow_table_1() {
    let c = Cmaes::new(&[0.0; 10], &[1.0; 10], &[-1.0; 10], &[1.0; 10], None, None, 1);
    let p = &c.p;
    assert_eq!((p.lambda, p.mu), (10, 5), "lambda = 4 + floor(3 ln 10), mu = lambda / 2");
    assert!((p.weights.iter().sum::<f64>() - 1.0).abs() < 1e-15);
    assert!(p.weights.windows(2).all(|w| w[0] > w[1]));
    // mu_eff for lambda = 10: 3.1672 (tutorial: about lambda / 4 to lambda / 3)
    assert!((p.mu_eff - 3.1672).abs() < 1e-3, "{}", p.mu_eff);
    assert!((p.c_sigma - (p.mu_eff + 2.0) / (10.0 + p.mu_eff + 5.0)).abs() < 1e-15);
    assert!((p.c_1 - 2.0 / (11.3f64.powi(2) + p.mu_eff)).abs() < 1e-15);
    let ong = Cmaes::new(&[0.0; 90], &[1.0; 90], &[-1.0; 90], &[1.0; 90], Some(16), Some(8), 1);
    assert_eq!((ong.p.lambda, ong.p.mu), (16, 8));
}

#[test]
fn sphere_ellipsoid_and_rosenbrock_in_10_d() {
    for seed in 1..=5 {
        let s = evaluations(sphere, 1.0, 0.5, seed, 3000);
        assert!(s.is_some(), "sphere seed {seed} failed within 3000 evaluations");
        let e = evaluations(ellipsoid, 1.0, 0.5, seed, 12000);
        assert!(e.is_some(), "ellipsoid seed {seed} failed within 12000 evaluations");
        let r = evaluations(rosenbrock, 0.1, 0.5, seed, 16000);
        assert!(r.is_some(), "rosenbrock seed {seed} failed within 16000 evaluations");
        eprintln!("seed {seed}: sphere {:?}, ellipsoid {:?}, rosenbrock {:?} evaluations", s, e, r);
    }
}

#[test]
fn candidates_depend_only_on_seed_generation_and_index() {
    let mk = || Cmaes::new(&[0.5; 6], &[0.2; 6], &[0.0; 6], &[1.0; 6], Some(8), None, 42);
    let (mut a, mut b) = (mk(), mk());
    for _ in 0..20 {
        let ca = a.ask();
        let cb = b.ask();
        for (x, y) in ca.iter().zip(&cb) {
            assert_eq!(x.x, y.x);
            assert!(x.x.iter().all(|v| (0.0..=1.0).contains(v)), "candidates respect the bounds");
        }
        // evaluate b's candidates in reverse order: the update must not care
        let fa: Vec<f64> = ca.iter().map(|k| sphere(&k.x.iter().map(|v| v - 0.3).collect::<Vec<_>>())).collect();
        let mut fb = vec![0.0; cb.len()];
        for k in (0..cb.len()).rev() {
            fb[k] = sphere(&cb[k].x.iter().map(|v| v - 0.3).collect::<Vec<_>>());
        }
        a.tell(&ca, &fa);
        b.tell(&cb, &fb);
    }
    assert_eq!(a.mean, b.mean);
    let other = Cmaes::new(&[0.5; 6], &[0.2; 6], &[0.0; 6], &[1.0; 6], Some(8), None, 43);
    assert_ne!(other.ask()[0].x, mk().ask()[0].x, "another seed gives another stream");
}

#[test]
fn checkpoint_text_round_trips_exactly() {
    let mut c = Cmaes::new(&[0.3; 5], &[0.1; 5], &[-1.0; 5], &[1.0; 5], None, None, 7);
    for _ in 0..5 {
        let k = c.ask();
        let f: Vec<f64> = k.iter().map(|x| rosenbrock(&x.x)).collect();
        c.tell(&k, &f);
    }
    let d = Cmaes::from_yaml("run", &c.to_yaml()).unwrap();
    assert_eq!(c.mean, d.mean);
    assert_eq!(c.cov, d.cov);
    assert_eq!(c.sigma.to_bits(), d.sigma.to_bits());
    assert_eq!(c.ask()[3].x, d.ask()[3].x, "a resumed run continues identically");
}

/// With a large population the rank-mu update carries the covariance learning (tutorial,
/// section 3.2): on the ellipsoid with lambda = 40 the default needs about 1.1e4 evaluations
/// (measured), rank-one alone about three times as many.
#[test]
fn rank_mu_update_learns_with_large_populations() {
    let n = 10;
    for seed in 1..=3 {
        let mut c = Cmaes::new(&vec![1.0; n], &vec![0.5; n], &vec![-1e9; n], &vec![1e9; n], Some(40), None, seed);
        let mut evals = 0;
        let mut reached = false;
        while evals < 16000 {
            let k = c.ask();
            let f: Vec<f64> = k.iter().map(|x| ellipsoid(&x.x)).collect();
            evals += f.len();
            if f.iter().any(|v| *v < 1e-8) {
                reached = true;
                break;
            }
            c.tell(&k, &f);
        }
        eprintln!("lambda 40 seed {seed}: {evals} evaluations");
        assert!(reached, "seed {seed}: ellipsoid with lambda 40 not solved within 16000 evaluations");
    }
}

/// Active CMA (negative weights) learns an ill-conditioned covariance faster: on the
/// ellipsoid (condition 1e6) it needs fewer evaluations than the default over the same seeds,
/// still solves the sphere and Rosenbrock within the budgets above, and the negative weights
/// sum to -min(alpha_mu, alpha_mu_eff, alpha_posdef) (tutorial eq. 53).
#[test]
fn active_cma_learns_the_ellipsoid_faster() {
    let p = gaitsim::optim::cmaes::CmaParams::new(10, None, None).with_active(true);
    let alpha_mu = 1.0 + p.c_1 / p.c_mu;
    let sum: f64 = p.negative_weights.iter().sum();
    assert_eq!(p.negative_weights.len(), p.lambda - p.mu);
    assert!(p.negative_weights.iter().all(|w| *w < 0.0) && sum < 0.0 && -sum <= alpha_mu + 1e-12, "{sum}");
    let (mut passive, mut active) = (0, 0);
    for seed in 1..=6 {
        passive += evaluations_with(ellipsoid, 1.0, 0.5, seed, 12000, false).expect("default solves the ellipsoid");
        active += evaluations_with(ellipsoid, 1.0, 0.5, seed, 12000, true).expect("active solves the ellipsoid");
        assert!(evaluations_with(sphere, 1.0, 0.5, seed, 3000, true).is_some(), "sphere, seed {seed}");
    }
    eprintln!("ellipsoid, 6 seeds: default {passive}, active {active} evaluations");
    assert!(active < passive, "active {active} vs default {passive}");
    assert!((1..=4).filter(|&s| evaluations_with(rosenbrock, 0.1, 0.5, s, 16000, true).is_some()).count() >= 3);
}

/// Widths 1e8 and 1e-2 give a starting covariance of condition 1e20, past what the eigen
/// decomposition resolves (the scenario loader refuses such widths; a caller or a damaged
/// checkpoint might not). Without a halt the narrow directions' round-off sends sigma to
/// infinity within a few generations; with it the run keeps its last sound distribution,
/// asks nothing more and still counts its generations, and the checkpoint keeps the halt.
#[test]
fn an_unsound_covariance_halts_the_run_with_finite_widths() {
    // the paper's 90 parameters, the first 15 (as many as the initial-state offsets) wide;
    // a third of the candidates tie at a fall's penalty, the rest cost in proportion to x^2
    let n = 90;
    let std: Vec<f64> = (0..n).map(|i| if i < 15 { 1e8 } else { 1e-2 }).collect();
    let mut c = Cmaes::new(&vec![0.0; n], &std, &vec![-1e8; n], &vec![1e8; n], Some(16), Some(8), 3);
    for _ in 0..20 {
        let cands = c.ask();
        let costs: Vec<f64> = cands.iter().enumerate().map(|(k, x)| if k % 3 == 0 { 1e4 } else { 1e20 * sphere(&x.x) }).collect();
        c.tell(&cands, &costs);
    }
    assert!(c.sigma.is_finite() && c.stds().iter().all(|s| s.is_finite() && *s > 0.0), "sigma {} stds {:?}", c.sigma, c.stds());
    assert!(c.halted, "a covariance of condition 1e20 must halt the run");
    assert!(c.ask().is_empty());
    assert_eq!(c.generation, 20);
    let d = Cmaes::from_yaml("run", &c.to_yaml()).unwrap();
    assert!(d.halted && d.ask().is_empty());

    // a sound start of the same size never halts on the sphere
    let mut c = Cmaes::new(&vec![1.0; n], &vec![0.3; n], &vec![-1e8; n], &vec![1e8; n], Some(16), Some(8), 3);
    for _ in 0..200 {
        let cands = c.ask();
        let costs: Vec<f64> = cands.iter().map(|k| sphere(&k.x)).collect();
        c.tell(&cands, &costs);
    }
    assert!(!c.halted && c.max_std() < 0.1, "halted {} max std {}", c.halted, c.max_std());
}

