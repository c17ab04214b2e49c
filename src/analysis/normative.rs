//! Schwartz et al. 2008 normative gait (data/reference/schwartz2008/, built in).

use std::collections::HashMap;

const SAGITTAL: &str = include_str!("../../data/reference/schwartz2008/sagittal_wide.csv");
const EVENTS: &str = include_str!("../../data/reference/schwartz2008/cycle_events.csv");
const PARAMETERS: &str = include_str!("../../data/reference/schwartz2008/parameters_by_speed.csv");

pub(crate) const GROUPS: [&str; 5] = ["VerySlow", "Slow", "Free", "Fast", "VeryFast"];

/// The eight curves of Ong et al.'s Table 1 plus pelvic tilt: (our name, Schwartz column stem).
pub(crate) const CURVES: [(&str, &str); 9] = [
    ("hip_flexion", "hip_flexion_deg"),
    ("knee_flexion", "knee_flexion_deg"),
    ("ankle_dorsiflexion", "ankle_dorsiflexion_deg"),
    ("pelvic_tilt", "pelvic_tilt_ant_deg"),
    ("hip_extension_moment", "hip_ext_moment_Nm_per_kg"),
    ("knee_extension_moment", "knee_ext_moment_Nm_per_kg"),
    ("ankle_plantarflexion_moment", "ankle_plantarflex_moment_Nm_per_kg"),
    ("grf_horizontal", "grf_ap_BW"),
    ("grf_vertical", "grf_vert_BW"),
];

#[derive(Debug, Clone)]
pub struct Group {
    pub name: String,
    /// Per curve name: mean and SD at 0, 2, ..., 100 % (51 points).
    pub(crate) curves: HashMap<String, (Vec<f64>, Vec<f64>)>,
    pub(crate) dimensionless_speed: (f64, f64),
    /// Ipsilateral foot off (% cycle): mean, SD.
    pub(crate) foot_off: (f64, f64),
    /// Discrete parameters by Schwartz's name: mean, SD.
    pub(crate) parameters: HashMap<String, (f64, f64)>,
}

/// Header and rows of one of the built-in CSV tables (the csv crate: quoting as written,
/// fields trimmed, blank lines skipped).
fn parse_csv(text: &str) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::ReaderBuilder::new().trim(csv::Trim::All).flexible(true).from_reader(text.as_bytes());
    let header = r.headers().map(|h| h.iter().map(str::to_string).collect()).unwrap_or_default();
    let rows = r.records().filter_map(Result::ok).map(|rec| rec.iter().map(str::to_string).collect()).collect();
    (header, rows)
}

pub(crate) fn groups() -> Vec<Group> {
    let (h, rows) = parse_csv(SAGITTAL);
    let col = |name: &str| h.iter().position(|c| c == name);
    let (eh, erows) = parse_csv(EVENTS);
    let (ph, prows) = parse_csv(PARAMETERS);
    let pcol = |n: &str| ph.iter().position(|c| c == n).expect("parameters file columns");
    let (pp, pg, pm, ps) = (pcol("parameter"), pcol("speed_group"), pcol("mean"), pcol("sd"));
    GROUPS.iter().map(|g| {
        let mut curves = HashMap::new();
        for (name, stem) in CURVES {
            let (Some(mi), Some(si)) = (col(&format!("{g}_{stem}_mean")), col(&format!("{g}_{stem}_sd"))) else { continue };
            let mean = rows.iter().map(|r| r[mi].parse().unwrap_or(f64::NAN)).collect();
            let sd = rows.iter().map(|r| r[si].parse().unwrap_or(f64::NAN)).collect();
            curves.insert(name.to_string(), (mean, sd));
        }
        let ev = |event: &str| -> (f64, f64) {
            let r = erows.iter().find(|r| r[0] == event);
            let mi = eh.iter().position(|c| *c == format!("{g}_mean"));
            let si = eh.iter().position(|c| *c == format!("{g}_sd"));
            match (r, mi, si) {
                (Some(r), Some(m), Some(s)) => (r[m].parse().unwrap_or(f64::NAN), r[s].parse().unwrap_or(f64::NAN)),
                _ => (f64::NAN, f64::NAN),
            }
        };
        let mut parameters = HashMap::new();
        for r in prows.iter().filter(|r| r[pg] == *g) {
            parameters.insert(r[pp].clone(), (r[pm].parse().unwrap_or(f64::NAN), r[ps].parse().unwrap_or(f64::NAN)));
        }
        Group {
            name: g.to_string(),
            curves,
            dimensionless_speed: parameters.get("Dimensionless Speed").copied().unwrap_or((f64::NAN, f64::NAN)),
            foot_off: ev("Ipsilateral Foot Off"),
            parameters,
        }
    }).collect()
}

/// The group nearest in dimensionless speed (or the named one).
pub(crate) fn select(dimensionless_speed: f64, name: Option<&str>) -> Option<Group> {
    let gs = groups();
    match name {
        Some(n) => gs.into_iter().find(|g| g.name.eq_ignore_ascii_case(n)),
        None => gs.into_iter().min_by(|a, b| {
            (a.dimensionless_speed.0 - dimensionless_speed).abs().total_cmp(&(b.dimensionless_speed.0 - dimensionless_speed).abs())
        }),
    }
}
