//! Benchmarks of DAVE-ML model evaluation (criterion; results in evaluations/s).
//!
//! `daveml/f16_aero_evaluate`: one evaluation of the NESC F-16 aerodynamic model
//! (`shared/data/nesc/models/f16/F16_aero.dml`: 18 two-dimensional and one-dimensional
//! tables, 20 calculations) at a mid-envelope point with all rates and controls non-zero.

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use skyward_daveml::Model;
use std::hint::black_box;

const F16_AERO: &str = "../../../shared/data/nesc/models/f16/F16_aero.dml";
const F16_PROP: &str = "../../../shared/data/nesc/models/f16/F16_prop.dml";

fn evaluate(c: &mut Criterion) {
    let mut g = c.benchmark_group("daveml");
    g.throughput(Throughput::Elements(1));
    if let Ok(aero) = Model::from_file(F16_AERO) {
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
    if let Ok(prop) = Model::from_file(F16_PROP) {
        let mut ws = prop.workspace();
        let inputs = [70.0, 23_000.0, 0.55];
        g.bench_function("f16_prop_evaluate", |b| {
            b.iter(|| black_box(prop.evaluate(black_box(&inputs), &mut ws))[0])
        });
    }
    if let Ok(aero) = std::fs::read_to_string(F16_AERO) {
        g.bench_function("f16_aero_read_and_compile", |b| {
            b.iter(|| Model::from_str(black_box(&aero), "F16_aero.dml").map(|m| m.step_count()))
        });
    }
    g.finish();
}

criterion_group!(benches, evaluate);
criterion_main!(benches);
