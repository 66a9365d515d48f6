//! `cargo run --release --example spin -- FILE N`: evaluate a model N times (for profilers).
fn main() {
    let mut args = std::env::args().skip(1);
    let file = args.next().expect("FILE");
    let n: usize = args
        .next()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1_000_000);
    let m = skyward_daveml::Model::from_file(&file).unwrap_or_else(|e| panic!("{e}"));
    let mut ws = m.workspace();
    let mut inputs = vec![0.0; m.inputs().len()];
    let mut acc = 0.0;
    let t = std::time::Instant::now();
    for k in 0..n {
        for (i, x) in inputs.iter_mut().enumerate() {
            *x = 1.0 + ((k + i) % 17) as f64;
        }
        acc += m.evaluate(&inputs, &mut ws)[0];
    }
    let dt = t.elapsed().as_secs_f64();
    println!("{} ns/eval (acc {acc})", dt / n as f64 * 1e9);
}
