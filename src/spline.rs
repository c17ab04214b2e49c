//! Cubic splines with OpenSim's SimmSpline semantics: the Forsythe-Malcolm-Moler
//! construction (end conditions from third divided differences when there are at least
//! four knots), linear extrapolation with the end slopes outside the knots, and a straight
//! line for two knots. Matching SimmSpline exactly is what makes our coupled-knee and
//! moving-point geometry reproduce OpenSim's numbers.

#[derive(Debug, Clone)]
pub(crate) struct Spline {
    x: Vec<f64>,
    y: Vec<f64>,
    b: Vec<f64>,
    c: Vec<f64>,
    d: Vec<f64>,
}

impl Spline {
    /// `x` must be strictly increasing with at least two knots (checked by the caller so the
    /// error can carry a file position).
    pub(crate) fn new(x: &[f64], y: &[f64]) -> Spline {
        let n = x.len();
        let mut b = vec![0.0; n];
        let mut c = vec![0.0; n];
        let mut d = vec![0.0; n];
        if n == 2 {
            let s = (y[1] - y[0]) / (x[1] - x[0]);
            b[0] = s;
            b[1] = s;
        } else if n > 2 {
            let nm1 = n - 1;
            let nm2 = n - 2;
            d[0] = x[1] - x[0];
            c[1] = (y[1] - y[0]) / d[0];
            for i in 1..nm1 {
                d[i] = x[i + 1] - x[i];
                b[i] = 2.0 * (d[i - 1] + d[i]);
                c[i + 1] = (y[i + 1] - y[i]) / d[i];
                c[i] = c[i + 1] - c[i];
            }
            b[0] = -d[0];
            b[nm1] = -d[nm2];
            c[0] = 0.0;
            c[nm1] = 0.0;
            if n > 3 {
                let d31 = x[3] - x[1];
                let d20 = x[2] - x[0];
                let d1 = x[nm1] - x[n - 3];
                let d2 = x[nm2] - x[n - 4];
                let d30 = x[3] - x[0];
                let d3 = x[nm1] - x[n - 4];
                c[0] = c[2] / d31 - c[1] / d20;
                c[nm1] = c[nm2] / d1 - c[n - 3] / d2;
                c[0] = c[0] * d[0] * d[0] / d30;
                c[nm1] = -c[nm1] * d[nm2] * d[nm2] / d3;
            }
            for i in 1..n {
                let t = d[i - 1] / b[i - 1];
                b[i] -= t * d[i - 1];
                c[i] -= t * c[i - 1];
            }
            c[nm1] /= b[nm1];
            for j in 0..nm1 {
                let i = nm2 - j;
                c[i] = (c[i] - d[i] * c[i + 1]) / b[i];
            }
            b[nm1] = (y[nm1] - y[nm2]) / d[nm2] + d[nm2] * (c[nm2] + 2.0 * c[nm1]);
            for i in 0..nm1 {
                b[i] = (y[i + 1] - y[i]) / d[i] - d[i] * (c[i + 1] + 2.0 * c[i]);
                d[i] = (c[i + 1] - c[i]) / d[i];
                c[i] *= 3.0;
            }
            c[nm1] *= 3.0;
            d[nm1] = d[nm2];
        }
        Spline { x: x.to_vec(), y: y.to_vec(), b, c, d }
    }

    /// Value, first and second derivative at `t`.
    #[inline]
    pub(crate) fn eval(&self, t: f64) -> (f64, f64, f64) {
        let n = self.x.len();
        if t < self.x[0] {
            return (self.y[0] + (t - self.x[0]) * self.b[0], self.b[0], 0.0);
        }
        if t > self.x[n - 1] {
            return (self.y[n - 1] + (t - self.x[n - 1]) * self.b[n - 1], self.b[n - 1], 0.0);
        }
        // Binary search for the interval; knots are few, but this stays O(log n).
        let mut lo = 0;
        let mut hi = n - 1;
        while hi - lo > 1 {
            let mid = (lo + hi) / 2;
            if t < self.x[mid] {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let k = lo;
        let dx = t - self.x[k];
        let v = self.y[k] + dx * (self.b[k] + dx * (self.c[k] + dx * self.d[k]));
        let d1 = self.b[k] + dx * (2.0 * self.c[k] + 3.0 * dx * self.d[k]);
        let d2 = 2.0 * self.c[k] + 6.0 * dx * self.d[k];
        (v, d1, d2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_cubic_exactly() {
        // FMM end conditions match third derivatives, so any cubic is reproduced exactly.
        let f = |x: f64| 0.3 * x * x * x - x * x + 2.0 * x - 1.0;
        let xs: Vec<f64> = (0..7).map(|i| -1.0 + 0.37 * i as f64 + 0.01 * (i * i) as f64).collect();
        let ys: Vec<f64> = xs.iter().map(|&x| f(x)).collect();
        let s = Spline::new(&xs, &ys);
        for i in 0..50 {
            let t = xs[0] + (xs[6] - xs[0]) * i as f64 / 49.0;
            let (v, d1, d2) = s.eval(t);
            assert!((v - f(t)).abs() < 1e-10, "value at {t}");
            assert!((d1 - (0.9 * t * t - 2.0 * t + 2.0)).abs() < 1e-9);
            assert!((d2 - (1.8 * t - 2.0)).abs() < 1e-8);
        }
    }

    #[test]
    fn interpolates_knots_and_extrapolates_linearly() {
        let xs = [0.0, 1.0, 2.5, 3.0, 4.0];
        let ys = [0.0, 2.0, -1.0, 0.5, 0.2];
        let s = Spline::new(&xs, &ys);
        for (x, y) in xs.iter().zip(ys.iter()) {
            assert!((s.eval(*x).0 - y).abs() < 1e-12);
        }
        let (v0, b0, _) = s.eval(0.0);
        assert!((s.eval(-0.5).0 - (v0 - 0.5 * b0)).abs() < 1e-12);
        let two = Spline::new(&[0.0, 2.0], &[1.0, 3.0]);
        assert!((two.eval(1.0).0 - 2.0).abs() < 1e-12);
    }
}
