//! What Ong et al. 2019 report for their self-selected gait (data/reference/ong2019/, built
//! in): their Table 1 per curve and the spatio-temporal numbers of their Results, for the
//! paper's column of report.html.

const TABLE1: &str = include_str!("../../data/reference/ong2019/table1.csv");
const SELF_SELECTED: &str = include_str!("../../data/reference/ong2019/self_selected.csv");

/// The abstract's criterion for a curve: RMSE below 1.6 SD, and NCC above 0.8 for every
/// curve but the knee moment (whose NCC the paper reports as -0.04).
pub(crate) const RMSE_BOUND: f64 = 1.6;
pub(crate) const NCC_BOUND: f64 = 0.8;

/// One row of Table 1: RMSE (SD) and NCC, and where it stands in the article.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Table1Row {
    pub(crate) rmse: f64,
    pub(crate) ncc: f64,
    pub(crate) source: String,
}

/// The data rows of a built-in CSV table (header skipped), read by the csv crate.
fn rows(text: &str) -> Vec<Vec<String>> {
    csv::Reader::from_reader(text.as_bytes()).records().filter_map(Result::ok)
        .map(|r| r.iter().map(str::to_string).collect()).collect()
}

/// Table 1's row for one of our curve names (`analysis::CURVE_NAMES`); None for a curve the
/// paper does not report (pelvic tilt).
pub(crate) fn table1(curve: &str) -> Option<Table1Row> {
    rows(TABLE1).into_iter().find(|f| f[0] == curve).map(|f| Table1Row {
        rmse: f[1].parse().unwrap_or(f64::NAN),
        ncc: f[2].parse().unwrap_or(f64::NAN),
        source: f[3].clone(),
    })
}

/// The paper's value of a spatio-temporal measure of the self-selected gait and its source.
pub(crate) fn self_selected(measure: &str) -> Option<(f64, String)> {
    rows(SELF_SELECTED).into_iter().find(|f| f[0] == measure)
        .map(|f| (f[1].parse().unwrap_or(f64::NAN), f[3].clone()))
}

/// Whether our RMSE and NCC of `curve` meet the abstract's criterion; None where the paper
/// states none (pelvic tilt) or a number is undefined.
pub(crate) fn criterion_met(curve: &str, rmse: f64, ncc: f64) -> Option<bool> {
    table1(curve)?;
    if !rmse.is_finite() || !ncc.is_finite() {
        return None;
    }
    Some(rmse < RMSE_BOUND && (curve == "knee_extension_moment" || ncc > NCC_BOUND))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_table1_curve_is_one_of_ours_with_finite_numbers() {
        let table = rows(TABLE1);
        assert_eq!(table.len(), 8, "Table 1 has eight curves");
        for f in &table {
            assert!(super::super::CURVE_NAMES.contains(&f[0].as_str()), "unknown curve {}", f[0]);
            let r = table1(&f[0]).unwrap();
            assert!(r.rmse.is_finite() && r.ncc.is_finite() && r.source.starts_with("Table 1"), "{f:?}");
        }
        assert!(table1("pelvic_tilt").is_none());
        // the paper's own values meet its abstract's criterion (which is how the abstract reads)
        for f in &table {
            let r = table1(&f[0]).unwrap();
            assert_eq!(criterion_met(&f[0], r.rmse, r.ncc), Some(true), "{}", f[0]);
        }
    }

    #[test]
    fn the_criterion_fails_on_either_bound_and_exempts_the_knee_moment_ncc() {
        assert_eq!(criterion_met("hip_flexion", 1.7, 0.95), Some(false));
        assert_eq!(criterion_met("hip_flexion", 1.2, 0.5), Some(false));
        assert_eq!(criterion_met("knee_extension_moment", 1.2, -0.5), Some(true));
        assert_eq!(criterion_met("pelvic_tilt", 1.0, 0.9), None);
        assert_eq!(criterion_met("grf_vertical", f64::NAN, 0.9), None);
        let (v, src) = self_selected("speed").unwrap();
        assert!((v - 1.21).abs() < 1e-12 && src.contains("1.25 m/s"));
    }
}
