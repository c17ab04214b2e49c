//! The step loop must not allocate: count heap allocations with a wrapping allocator.

use gaitsim::engine::{step, State};
use gaitsim::model::compile::load_model;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::Ordering;

struct Counting;

thread_local! {
    // Per thread: tests run in parallel threads of one process.
    static THREAD_ALLOCATIONS: Cell<usize> = const { Cell::new(0) };
}

/// Allocations made so far by the calling thread.
struct Allocations;
impl Allocations {
    fn load(&self, _: Ordering) -> usize {
        THREAD_ALLOCATIONS.with(|c| c.get())
    }
}
static ALLOCATIONS: Allocations = Allocations;

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let _ = THREAD_ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn stepping_does_not_allocate() {
    use gaitsim::model::Integrator::{Rk4, SemiExplicitEuler2};
    for (name, integrator) in [("ong2019", None), ("h0918v3", None), ("ong2019", Some(Rk4)), ("ong2019", Some(SemiExplicitEuler2)),
        ("h0918v3", Some(SemiExplicitEuler2))] {
        let mut m = load_model(&format!("{}/models/{name}.yaml", env!("CARGO_MANIFEST_DIR"))).unwrap();
        if let Some(i) = integrator {
            m.integrator = i;
        }
        let mut st = State::new(&m);
        gaitsim::scenario::start::place_on_ground(&m, &mut st);
        for (i, _) in m.muscles.iter().enumerate() {
            st.excitation[i] = 0.3;
        }
        step(&m, &mut st, 0.001);
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        for _ in 0..500 {
            step(&m, &mut st, 0.001);
        }
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(after - before, 0, "{name}: {} allocations in 500 steps", after - before);
        assert!(st.time > 0.4);
    }
}

#[test]
fn closed_loop_steps_do_not_allocate() {
    // the rollout loop itself (rollout::Rollout::step, which evaluate, optimize and bench run),
    // with and without trajectory rows, from SCONE's initialisation and from ours, with the
    // fixed step and with semi_explicit_euler2 (the published .scone file with its solution)
    let root = env!("CARGO_MANIFEST_DIR");
    let published = "ong2019/published/Unimpaired_model.scone";
    let par = format!("{root}/scenarios/ong2019/published/import/initializations/SpecifiedSpeed-125.par");
    for (file, rows, se2) in [("ong2019/healthy_self_selected.yaml", false, false), ("ong2019/healthy_self_selected.yaml", true, false),
        ("scone/h0918_rs2.yaml", false, false), ("ong2019/healthy_self_selected.yaml", true, true), (published, true, false)] {
        let mut sc = gaitsim::scenario::load(&format!("{root}/scenarios/{file}")).unwrap();
        if se2 {
            sc.override_integration(Some(gaitsim::model::Integrator::SemiExplicitEuler2), None, None).unwrap();
        }
        let x = if file == published {
            let entries = gaitsim::io::par::parse_par(&par, &std::fs::read_to_string(&par).unwrap()).unwrap();
            gaitsim::io::par::values_from_par(&par, &entries, &sc.params).unwrap().0
        } else {
            sc.params.means()
        };
        let mut r = gaitsim::rollout::Rollout::new(&sc, &x);
        let mut table = gaitsim::rollout::TrajectoryWriter::new(&r, 10, Vec::with_capacity(1 << 22)).unwrap();
        let mut run = |n: usize, r: &mut gaitsim::rollout::Rollout| {
            for _ in 0..n {
                let going = if rows { r.step_observed(&mut table) } else { r.step() };
                assert!(going, "{file}: the rollout ended early");
            }
        };
        run(10, &mut r);
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        run(300, &mut r);
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(after - before, 0, "{file}: {} allocations in 300 closed-loop steps", after - before);
        assert!(r.cs.leg_state.iter().all(|s| s.is_some()));
    }
}
