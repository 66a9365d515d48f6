//! Benchmarks of DAVE-ML model evaluation (criterion; results in evaluations/s).
//!
//! `daveml/f16_aero_evaluate`: one evaluation of the NESC F-16 aerodynamic model
//! (`shared/data/nesc/models/f16/F16_aero.dml`: 18 two-dimensional and one-dimensional
//! tables, 20 calculations) at a mid-envelope point with all rates and controls non-zero;
//! `f16_prop_evaluate` (3 tables, 1 calculation); `brick_aero_evaluate` (the NESC brick's
//! six damping calculations, evaluated at every RK stage of check-cases 2 and 3);
//! `f16_aero_read_and_compile` (XML parse, checks, evaluation order).

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_daveml::Model;
use std::hint::black_box;
use std::path::PathBuf;

/// `shared/data/nesc/models/REL` beside the repository (or under `SKYWARD_NESC_DATA`).
fn nesc_model(rel: &str) -> PathBuf {
    let base = match std::env::var("SKYWARD_NESC_DATA") {
        Ok(dir) => PathBuf::from(dir),
        Err(_) => PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .ancestors()
            .flat_map(|a| [a.join("data/nesc"), a.join("shared/data/nesc")])
            .find(|p| p.join("models/f16").is_dir())
            .expect("shared/data/nesc not found above the crate (set SKYWARD_NESC_DATA)"),
    };
    base.join("models").join(rel)
}

fn evaluate(c: &mut Criterion) {
    let mut g = c.benchmark_group("daveml");
    g.throughput(Throughput::Elements(1));
    let aero = Model::from_file(nesc_model("f16/F16_aero.dml")).expect("F16_aero.dml");
    {
        let mut ws = aero.workspace();
        let mut inputs = vec![0.0; aero.inputs().len()];
        for (name, value) in [
            ("vt", 450.0),
            ("alpha", 7.5),
            ("beta", -3.0),
            ("p", 0.1),
            ("q", -0.05),
            ("r", 0.02),
            ("el", -4.0),
            ("ail", 3.0),
            ("rdr", -6.0),
        ] {
            if let Some(i) = aero.input_index(name) {
                inputs[i] = value;
            }
        }
        g.bench_function("f16_aero_evaluate", |b| {
            b.iter(|| black_box(aero.evaluate(black_box(&inputs), &mut ws))[0])
        });
    }
    let prop = Model::from_file(nesc_model("f16/F16_prop.dml")).expect("F16_prop.dml");
    {
        let mut ws = prop.workspace();
        let inputs = [70.0, 23_000.0, 0.55];
        g.bench_function("f16_prop_evaluate", |b| {
            b.iter(|| black_box(prop.evaluate(black_box(&inputs), &mut ws))[0])
        });
    }
    let brick = Model::from_file(nesc_model("brick_aero.dml")).expect("brick_aero.dml");
    {
        let mut ws = brick.workspace();
        let inputs = [95.0, 0.3, -0.2, 0.1];
        g.bench_function("brick_aero_evaluate", |b| {
            b.iter(|| black_box(brick.evaluate(black_box(&inputs), &mut ws))[0])
        });
    }
    let text = std::fs::read_to_string(nesc_model("f16/F16_aero.dml")).expect("F16_aero.dml");
    {
        g.bench_function("f16_aero_read_and_compile", |b| {
            b.iter(|| Model::from_str(black_box(&text), "F16_aero.dml").map(|m| m.step_count()))
        });
    }
    g.finish();
}

criterion_group!(benches, evaluate);
criterion_main!(benches);
