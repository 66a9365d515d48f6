//! Runs N rotating-earth RK4 steps of check-case 6 (the cannonball), for `perf stat`
//! cycle counts that do not depend on the machine's load: `cargo run --release --example
//! nesc_steps -- 1000000`; `-- cases` runs the ten bundled cases once.
use skyward_sim::Simulation;
use skyward_studies::nesc::{bundled_case, NescScenario};

fn main() {
    if std::env::args().nth(1).as_deref() == Some("cases") {
        // All ten bundled cases, 30 s each (loading included).
        let t0 = std::time::Instant::now();
        for c in 1..=10 {
            let path = bundled_case(c).expect("case");
            let setup = NescScenario::load(&path)
                .and_then(|s| s.setup(path.parent().expect("dir")))
                .expect("setup");
            skyward_studies::nesc::run(&setup, &mut ()).expect("run");
        }
        println!("ten cases: {:.1} ms wall", t0.elapsed().as_secs_f64() * 1e3);
        return;
    }
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let path = bundled_case(6).expect("case 6");
    let setup = NescScenario::load(&path)
        .and_then(|s| s.setup(path.parent().expect("dir")))
        .expect("setup");
    let mut sim = Simulation::from_setup(setup.setup.clone(), setup.initial_state, ());
    for _ in 0..n {
        if sim.t_s > 29.0 {
            sim.state = setup.initial_state;
            sim.t_s = 0.0;
        }
        sim.step(&(), 0.0).expect("step");
    }
    println!("{:?}", sim.state.position_eci_m);
}
