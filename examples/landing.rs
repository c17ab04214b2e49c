//! What happens at each foot strike of a rollout: which contact sphere lands first and how
//! fast, the ground reaction peak and braking spike that follow, the leg's controller state
//! and the ankle muscles' excitations. For tracing the heel-strike impact (docs/analysis.md).
//!
//!     cargo run --release --example landing -- SCENARIO PAR [SKIP_STRIKES]

use gaitsim::engine::{self, State};
use gaitsim::rollout::Rollout;
use gaitsim::scenario;

/// One foot strike: the first sphere to touch, its velocity, and what the next 150 ms bring.
#[derive(Default, Clone)]
struct Strike {
    time: f64,
    side: usize,
    sphere: String,
    vx: f64,
    vy: f64,
    ankle_deg: f64,
    ankle_vel_deg: f64,
    state: String,
    peak_fy: f64,
    peak_t: f64,
    min_fx: f64,
    spheres_at_peak: String,
    tib_ant: f64,
    soleus: f64,
    gastroc: f64,
    /// The first sphere's index, and how long and how far it slid (faster than the friction
    /// law's transition velocity) before it stuck.
    first: usize,
    slide_s: f64,
    slide_m: f64,
    stuck: bool,
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 3 {
        eprintln!("usage: landing SCENARIO PAR [SKIP_STRIKES]");
        std::process::exit(2);
    }
    let skip: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(2);
    let sc = scenario::load(&args[1]).unwrap_or_else(|e| { eprintln!("error: {e}"); std::process::exit(1) });
    let entries = gaitsim::io::par::read_par(&args[2]).unwrap_or_else(|e| { eprintln!("error: {e}"); std::process::exit(1) });
    let x = gaitsim::io::par::values_from_par(&args[2], &entries, &sc.params)
        .unwrap_or_else(|e| { eprintln!("error: {e}"); std::process::exit(1) }).0;
    let strikes = record(&sc, &x);
    print_table(&strikes, skip);
}

fn record(sc: &scenario::Scenario, x: &[f64]) -> Vec<Strike> {
    let model = &*sc.model;
    let bw = model.total_mass * model.gravity.norm();
    let idx = |n: &str| model.muscle_index(n).unwrap_or(0);
    let ankle = [model.coordinate_index("ankle_angle_r"), model.coordinate_index("ankle_angle_l")];
    let mut strikes: Vec<Strike> = Vec::new();
    let mut loaded = [true, true];
    let mut open: [Option<usize>; 2] = [None, None];
    let mut r = Rollout::new(sc, x);
    let mut observe = |st: &State, cs: &gaitsim::control::ControllerState| {
        for side in 0..2 {
            let sign = if side == 0 { 1 } else { -1 };
            let fy = st.grf[side].y;
            if fy > 0.0 && !loaded[side] {
                let mut s = touchdown(model, st, sign, side);
                s.state = cs.leg_state[side].map(|g| format!("{g:?}")).unwrap_or_default();
                if let Some(a) = ankle[side] {
                    s.ankle_deg = st.q[a].to_degrees();
                    s.ankle_vel_deg = st.u[a].to_degrees();
                }
                let suffix = if side == 0 { "_r" } else { "_l" };
                s.tib_ant = st.excitation[idx(&format!("tib_ant{suffix}"))];
                s.soleus = st.excitation[idx(&format!("soleus{suffix}"))];
                s.gastroc = st.excitation[idx(&format!("gastroc{suffix}"))];
                strikes.push(s);
                open[side] = Some(strikes.len() - 1);
            }
            loaded[side] = fy > 0.0;
            if let Some(i) = open[side] {
                let s = &mut strikes[i];
                if st.time - s.time > 0.15 {
                    open[side] = None;
                    continue;
                }
                if fy / bw > s.peak_fy {
                    s.peak_fy = fy / bw;
                    s.peak_t = st.time - s.time;
                    s.spheres_at_peak = loaded_spheres(model, st, sign);
                }
                s.min_fx = s.min_fx.min(st.grf[side].x / bw);
                let sp = &model.spheres[s.first];
                if !s.stuck && let Some((_, p)) = engine::sphere_contact(model, st, sp) {
                    let vx = st.seg[sp.segment].point_velocity(&p).x;
                    if vx.abs() <= sp.material.transition_velocity {
                        s.stuck = true;
                    } else {
                        s.slide_s += sc.simulation.step;
                        s.slide_m += vx.abs() * sc.simulation.step;
                    }
                }
            }
        }
    };
    while r.step_observed(&mut observe) {}
    strikes
}

/// The sphere of leg `sign` that carries force now (the first to land) and its velocity.
fn touchdown(model: &gaitsim::model::Model, st: &State, sign: i8, side: usize) -> Strike {
    let mut s = Strike { time: st.time, side, ..Default::default() };
    for (ci, sp) in model.spheres.iter().enumerate() {
        if sp.side != sign || st.sphere_force[ci].y <= 0.0 {
            continue;
        }
        let Some((_, p)) = engine::sphere_contact(model, st, sp) else { continue };
        let v = st.seg[sp.segment].point_velocity(&p);
        if s.sphere.is_empty() || v.y < s.vy {
            s.sphere = sp.name.clone();
            s.first = ci;
            s.vx = v.x;
            s.vy = v.y;
        }
    }
    s
}

fn loaded_spheres(model: &gaitsim::model::Model, st: &State, sign: i8) -> String {
    model.spheres.iter().enumerate().filter(|(ci, sp)| sp.side == sign && st.sphere_force[*ci].y > 0.0)
        .map(|(_, sp)| sp.name.clone()).collect::<Vec<_>>().join("+")
}

fn print_table(strikes: &[Strike], skip: usize) {
    println!("time,side,first_sphere,vx_m_s,vy_m_s,ankle_deg,ankle_vel_deg_s,state,peak_fy_bw,peak_after_s,min_fx_bw,spheres_at_peak,tib_ant,soleus,gastroc,slide_s,slide_m");
    for s in strikes {
        println!("{:.3},{},{},{:.3},{:.3},{:.1},{:.0},{},{:.3},{:.3},{:.3},{},{:.3},{:.3},{:.3},{:.3},{:.4}", s.time, ["r", "l"][s.side], s.sphere,
            s.vx, s.vy, s.ankle_deg, s.ankle_vel_deg, s.state, s.peak_fy, s.peak_t, s.min_fx, s.spheres_at_peak, s.tib_ant, s.soleus, s.gastroc,
            s.slide_s, s.slide_m);
    }
    // foot strikes, not toe scuffs in swing: the landing carries at least a third of body weight
    let kept: Vec<&Strike> = strikes.iter().filter(|s| s.peak_fy > 0.33).skip(skip).collect();
    if kept.is_empty() {
        return;
    }
    let mean = |f: &dyn Fn(&Strike) -> f64| kept.iter().map(|s| f(s)).sum::<f64>() / kept.len() as f64;
    let scuffs = strikes.iter().filter(|s| s.peak_fy <= 0.33).count();
    eprintln!("{} strikes after the first {skip} ({scuffs} contacts under 1/3 BW left out): touchdown velocity {:.3} m/s forward, {:.3} m/s down; \
        slides {:.0} ms over {:.0} mm; peak {:.2} BW after {:.0} ms; braking {:.2} BW", kept.len(), mean(&|s| s.vx), -mean(&|s| s.vy),
        1000.0 * mean(&|s| s.slide_s), 1000.0 * mean(&|s| s.slide_m), mean(&|s| s.peak_fy), 1000.0 * mean(&|s| s.peak_t), mean(&|s| s.min_fx));
}
