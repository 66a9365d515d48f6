//! Integration tests of the DAVE-ML reader: the NESC files' own static shots (F-16 aero and
//! propulsion), the brick and cannonball models against their documented formulas, N-D
//! tables against an independent multilinear function, and one error test per bad-file class.
//!
//! The NESC models are read from `shared/data/nesc/models/` beside the repository (found by
//! walking up from this crate; `SKYWARD_NESC_DATA` overrides the `shared/data/nesc` folder).

use skyward_daveml::{check_file, DaveError, Model, Problem, Role};
use std::path::PathBuf;

fn nesc_data() -> PathBuf {
    if let Ok(dir) = std::env::var("SKYWARD_NESC_DATA") {
        return PathBuf::from(dir);
    }
    let here = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    here.ancestors()
        .flat_map(|a| [a.join("data/nesc"), a.join("shared/data/nesc")])
        .find(|p| p.join("models/f16").is_dir())
        .unwrap_or_else(|| panic!("shared/data/nesc not found above {}", here.display()))
}

fn model(rel: &str) -> Model {
    let path = nesc_data().join("models").join(rel);
    Model::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

/// Evaluate `m` with named inputs (others at their defaults); returns a reader of any
/// variable's value by varID.
fn eval(m: &Model, inputs: &[(&str, f64)]) -> impl Fn(&str) -> f64 {
    let mut ws = m.workspace();
    for (name, value) in inputs {
        let i = m
            .input_index(name)
            .unwrap_or_else(|| panic!("no input {name}"));
        ws.inputs_mut()[i] = *value;
    }
    m.evaluate_workspace(&mut ws);
    let values = ws.values().to_vec();
    let ids: Vec<String> = m.variables().iter().map(|v| v.var_id.clone()).collect();
    move |id: &str| {
        values[ids
            .iter()
            .position(|v| v == id)
            .unwrap_or_else(|| panic!("{id}"))]
    }
}

fn assert_close(got: f64, want: f64, tol: f64, what: &str) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, want {want} (±{tol})"
    );
}

// ---------------------------------------------------------------------------------------
// The files' own check data
// ---------------------------------------------------------------------------------------

/// Prints each shot's worst output and internal value; asserts every output within its `tol`
/// and every internal value within 1e-6. Returns the worst output error as a fraction of tol.
fn run_shots(rel: &str, expected_shots: usize) -> f64 {
    let report = check_file(nesc_data().join("models").join(rel)).unwrap();
    assert_eq!(
        report.shots.len(),
        expected_shots,
        "{rel}: static shot count"
    );
    let mut worst: f64 = 0.0;
    for shot in &report.shots {
        let w = shot.worst().unwrap();
        println!(
            "{rel} `{}`: worst output {} = {} vs {} (error {:.3e}, tol {:e}, {:.4} of tol)",
            shot.name,
            w.signal,
            w.actual,
            w.expected,
            w.error(),
            w.tolerance,
            w.fraction_of_tolerance()
        );
        for s in &shot.outputs {
            assert!(s.passed(), "{rel} `{}`: {s:?}", shot.name);
        }
        for s in &shot.internal {
            assert!(s.passed(), "{rel} `{}` internal value: {s:?}", shot.name);
        }
        if let Some(wi) = shot.worst_internal() {
            println!(
                "    worst internal value {} = {} vs {} (error {:.3e})",
                wi.signal,
                wi.actual,
                wi.expected,
                wi.error()
            );
        }
        worst = worst.max(w.fraction_of_tolerance());
    }
    assert!(report.passed());
    worst
}

/// F16_aero.dml: all 16 static shots (9 outputs each, tol 1e-6) and the 50 internal values
/// of each (VALIDATION.md row "F-16 DAVE-ML static shots").
#[test]
fn val_nesc_f16_aero_static_shots() {
    let worst = run_shots("f16/F16_aero.dml", 16);
    // Measured: 8.2e-12 on CZ (`Skewed inputs`) = 8.2e-6 of the 1e-6 tolerance.
    assert!(worst < 1e-4, "worst {worst}");
    let m = model("f16/F16_aero.dml");
    let shots = m.check_cases();
    assert_eq!(shots[0].name, "Nominal");
    assert_eq!(shots[0].inputs.len(), 9);
    assert_eq!(shots[0].outputs.len(), 9);
    assert_eq!(shots[0].internal.len(), 50);
}

/// F16_prop.dml: all 9 static shots (thrust within the files' 1e-5 … 6e-4 lbf tolerances).
#[test]
fn val_nesc_f16_prop_static_shots() {
    let worst = run_shots("f16/F16_prop.dml", 9);
    // The file's expected thrusts are rounded: 9298.8926 lbf given, 9298.892031 computed
    // (|e| = 5.7e-4 lbf against tol 6e-4 lbf).
    assert!(worst <= 1.0, "worst {worst}");
}

/// The F-16 aero model's interface: nine inputs in file order with their units; the
/// coefficients and reference geometry as outputs.
#[test]
fn f16_aero_inputs_and_outputs() {
    let m = model("f16/F16_aero.dml");
    let inputs: Vec<(&str, &str)> = m
        .inputs()
        .iter()
        .map(|p| (p.var_id.as_str(), p.units.as_str()))
        .collect();
    assert_eq!(
        inputs,
        [
            ("vt", "ft_s"),
            ("alpha", "deg"),
            ("beta", "deg"),
            ("p", "rad_s"),
            ("q", "rad_s"),
            ("r", "rad_s"),
            ("el", "deg"),
            ("ail", "deg"),
            ("rdr", "deg")
        ]
    );
    assert_eq!(m.input_index("trueAirspeed"), Some(0));
    assert_eq!(m.input_index("rdr"), Some(8));
    for name in [
        "aeroBodyForceCoefficient_X",
        "aeroBodyForceCoefficient_Z",
        "aeroBodyMomentCoefficient_Pitch",
        "referenceWingArea",
    ] {
        assert!(m.output_index(name).is_some(), "{name}");
    }
    assert_eq!(m.outputs().len(), 9);
    // Basic CZ at α = 5° is the table value -0.416; half-way to 10° is the mean.
    let v = eval(
        &m,
        &[
            ("vt", 300.0),
            ("alpha", 7.5),
            ("beta", 0.0),
            ("p", 0.0),
            ("q", 0.0),
            ("r", 0.0),
            ("el", 0.0),
            ("ail", 0.0),
            ("rdr", 0.0),
        ],
    );
    assert_close(v("czt"), 0.5 * (-0.416 - 0.731), 1e-15, "CZ0(7.5°)");
    // extrapolate="neither": α beyond the last breakpoint (45°) holds the edge value -2.229.
    let v = eval(
        &m,
        &[
            ("vt", 300.0),
            ("alpha", 60.0),
            ("beta", 0.0),
            ("p", 0.0),
            ("q", 0.0),
            ("r", 0.0),
            ("el", 0.0),
            ("ail", 0.0),
            ("rdr", 0.0),
        ],
    );
    assert_close(v("czt"), -2.229, 0.0, "CZ0(60°) held");
}

/// F16_inertia.dml: constants and DXCG = 0.01·CBAR·(35 − CG_PCT_MAC) (the file's formula).
#[test]
fn f16_inertia_constants_and_cg_transfer() {
    let m = model("f16/F16_inertia.dml");
    assert_eq!(m.inputs().len(), 1);
    let v = eval(&m, &[]);
    assert_eq!(v("XMASS"), 637.1595);
    assert_eq!(
        (v("XIXX"), v("XIYY"), v("XIZZ"), v("XIZX")),
        (9496.0, 55814.0, 63100.0, 982.0)
    );
    assert_eq!(v("DXCG"), 0.0, "default CG at 35 % MAC");
    let v = eval(&m, &[("CG_PCT_MAC", 30.0)]);
    assert_close(v("DXCG"), 0.01 * 11.32 * 5.0, 1e-15, "DXCG at 30 % MAC");
}

/// F16_control.dml with stability augmentation and autopilot off is the stick-to-surface
/// mixer the file documents: δe = −25·sat(δ_long,trim + δ_long), δa = −21.5·sat(δ_lat),
/// δr = −30·sat(δ_ped) + 0.008·δa, PLA = 100·sat₀₁(throttle_trim + throttle), with sat the
/// ±1 limits (`minValue`/`maxValue`) of the total commands. The guidance file's circle course
/// checks the `atan2` csymbol's argument order.
#[test]
fn f16_control_mixer_with_sas_and_autopilot_off() {
    let m = model("f16/F16_control.dml");
    assert_eq!(m.variables().len(), 81);
    let (long_trim, throttle_trim) = (0.1296382327486013, 0.1390191130965607);
    let sat = |x: f64, lo: f64| x.clamp(lo, 1.0);
    for (long, lat, ped, thr) in [
        (0.2, -0.3, 0.1, 0.4),
        (0.95, 1.0, -1.0, 0.9),
        (-1.0, 0.05, 0.0, 0.0),
    ] {
        let v = eval(
            &m,
            &[
                ("sasOn", 0.0),
                ("apOn", 0.0),
                ("longStk", long),
                ("latStk", lat),
                ("pedal", ped),
                ("throttle", thr),
            ],
        );
        let ail = -21.5 * sat(lat, -1.0);
        assert_close(
            v("el"),
            -25.0 * sat(long_trim + long, -1.0),
            1e-13,
            "elevator",
        );
        assert_close(v("ail"), ail, 1e-13, "aileron");
        assert_close(
            v("rdr"),
            -30.0 * sat(ped, -1.0) + 0.008 * ail,
            1e-13,
            "rudder",
        );
        assert_close(
            v("PWR"),
            100.0 * sat(throttle_trim + thr, 0.0),
            1e-12,
            "power lever",
        );
    }
    let gnc = model("f16/F16_gnc.dml");
    assert_eq!(gnc.variables().len(), 94);
    // The guidance's course for a counter-clockwise circle about the equator/date-line
    // point is −atan2(N, E)·180/π: the csymbol's first argument is y. North-west of the
    // point (N > 0, E < 0, i.e. west of the date line) the course is −(90° … 180°).
    let v = eval(&gnc, &[("ownshipN_deg", 0.01), ("ownshipE_deg", 179.99)]);
    let (n, e) = (v("ownshipN_ft"), v("ownshipE_ft"));
    let pi_file: f64 = "3.14159265".parse().unwrap(); // the file's own truncated π
    assert_close(n, 0.01 * v("deg_to_ft"), 1e-9, "N ft");
    assert_close(
        v("baseChiCmdEquatorIDL"),
        -n.atan2(e) * 180.0 / pi_file,
        1e-12,
        "course",
    );
}

// ---------------------------------------------------------------------------------------
// Brick and cannonball (the check-case vehicles) against their documented formulas
// ---------------------------------------------------------------------------------------

/// brick_aero.dml: Cl = Clp·p·b/(2V) + Clr·r·b/(2V), Cm = Cmq·q·c̄/(2V),
/// Cn = Cnp·p·b/(2V) + Cnr·r·b/(2V) with Clp = Cmq = Cnr = −1, Clr = Cnp = 0, b = 0.33333 ft,
/// c̄ = 0.66667 ft, S = 0.22222 ft², CD = 0.01, CL = CY = 0; V limited to ≥ 0.5 ft/s.
#[test]
fn brick_aero_matches_its_formulas() {
    let m = model("brick_aero.dml");
    let names: Vec<&str> = m.inputs().iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "trueAirspeed",
            "bodyAngularRate_Roll",
            "bodyAngularRate_Pitch",
            "bodyAngularRate_Yaw"
        ]
    );
    let (b, c) = (0.33333, 0.66667);
    for (v, p, q, r) in [
        (100.0, 0.3, -0.2, 0.1),
        (7.0, -1.0, 2.0, -3.0),
        (0.1, 0.5, 0.5, 0.5),
    ] {
        let mut ws = m.workspace();
        let out = m.evaluate(&[v, p, q, r], &mut ws).to_vec();
        let get = |n: &str| out[m.output_index(n).unwrap()];
        let vl = f64::max(v, 0.5);
        let tol = 1e-15;
        assert_close(get("Cl"), -(p * b) / (2.0 * vl), tol, "Cl");
        assert_close(get("Cm"), -(q * c) / (2.0 * vl), tol, "Cm");
        assert_close(get("Cn"), -(r * b) / (2.0 * vl), tol, "Cn");
        assert_eq!((get("CL"), get("CD"), get("CY")), (0.0, 0.01, 0.0));
        assert_eq!(
            (get("SWING"), get("BSPAN"), get("CBAR")),
            (0.22222, 0.33333, 0.66667)
        );
    }
}

/// cannonball_aero.dml: constant CD = 0.1 on S = 0.1963495 ft² (π·(0.25 ft)²), nothing else.
#[test]
fn cannonball_aero_and_inertia_are_their_constants() {
    let m = model("cannonball_aero.dml");
    assert!(m.inputs().is_empty());
    let mut ws = m.workspace();
    let out = m.evaluate(&[], &mut ws).to_vec();
    let get = |n: &str| out[m.output_index(n).unwrap()];
    assert_eq!(get("referenceWingArea"), 0.1963495);
    assert_close(
        get("SWING"),
        std::f64::consts::PI * 0.25 * 0.25,
        1e-7,
        "S = π r²",
    );
    assert_eq!(get("totalCoefficientOfDrag"), 0.1);
    for n in ["CL", "CY", "Cl", "Cm", "Cn"] {
        assert_eq!(get(n), 0.0, "{n}");
    }
    let m = model("cannonball_inertia.dml");
    let v = eval(&m, &[]);
    assert_eq!(v("XMASS"), 1.0, "1 slug");
    assert_eq!((v("XIXX"), v("XIYY"), v("XIZZ")), (3.6, 3.6, 3.6));
    assert_eq!(
        (v("XIZX"), v("XIXY"), v("XIYZ"), v("DXCG")),
        (0.0, 0.0, 0.0, 0.0)
    );
    let m = model("brick_inertia.dml");
    assert!(m.outputs().iter().any(|p| p.name == "totalMass"));
}

/// A model can be shared between threads (behind an `Arc` in a batch run); each thread
/// owns its workspace.
#[test]
fn model_is_send_and_sync() {
    fn shared<T: Send + Sync>() {}
    shared::<Model>();
    shared::<skyward_daveml::Workspace>();
}

/// The workspace is reused: a second evaluation with other inputs gives the other answer,
/// and a fresh workspace gives the same bits.
#[test]
fn workspace_reuse_is_stateless() {
    let m = model("f16/F16_aero.dml");
    let a = [350.0, 12.0, -4.0, 0.2, -0.1, 0.05, 3.0, -5.0, 8.0];
    let b = [200.0, -3.0, 2.0, 0.0, 0.3, 0.0, -10.0, 2.0, 0.0];
    let mut ws = m.workspace();
    let first = m.evaluate(&a, &mut ws).to_vec();
    m.evaluate(&b, &mut ws);
    let again = m.evaluate(&a, &mut ws).to_vec();
    let fresh = m.evaluate(&a, &mut m.workspace()).to_vec();
    assert_eq!(first, again);
    assert_eq!(first, fresh);
    assert_ne!(first, m.evaluate(&b, &mut ws).to_vec());
}

// ---------------------------------------------------------------------------------------
// Small models: MathML operators, N-D tables, extrapolation, evaluation order
// ---------------------------------------------------------------------------------------

const MATH: &str = r#"xmlns="http://www.w3.org/1998/Math/MathML""#;

fn dave(body: &str) -> String {
    format!(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE DAVEfunc PUBLIC \"-//AIAA//DTD for Flight Dynamic Models - Functions 2.0//EN\" \"http://www.daveml.org/DTDs/2p0/DAVEfunc.dtd\">\n<DAVEfunc xmlns=\"http://daveml.org/2010/DAVEML\">\n{body}\n</DAVEfunc>\n"
    )
}

fn calc(id: &str, math: &str) -> String {
    format!(
        "<variableDef name=\"{id}\" varID=\"{id}\" units=\"nd\"><calculation><math {MATH}>{math}</math></calculation><isOutput/></variableDef>\n"
    )
}

fn input(id: &str) -> String {
    format!("<variableDef name=\"{id}\" varID=\"{id}\" units=\"nd\"><isInput/></variableDef>\n")
}

/// Every supported operator against Rust's own arithmetic; computed variables defined before
/// the variables they read (the evaluation order is the dependencies', not the file's).
#[test]
fn mathml_operators_match_rust_arithmetic() {
    let exprs = [
        ("plus", "<apply><plus/><ci>x</ci><ci>y</ci><cn>1.5</cn></apply>"),
        ("neg", "<apply><minus/><ci>x</ci></apply>"),
        ("sub", "<apply><minus/><ci>x</ci><ci>y</ci></apply>"),
        ("mul", "<apply><times/><ci>x</ci><ci>y</ci><cn>2</cn></apply>"),
        ("div", "<apply><divide/><ci>x</ci><ci>y</ci></apply>"),
        ("pow", "<apply><power/><ci>y</ci><cn>0.5</cn></apply>"),
        ("abs", "<apply><abs/><ci>x</ci></apply>"),
        ("sin", "<apply><sin/><ci>x</ci></apply>"),
        ("cos", "<apply><cos/><ci>x</ci></apply>"),
        ("tan", "<apply><tan/><ci>x</ci></apply>"),
        ("asin", "<apply><arcsin/><cn>0.3</cn></apply>"),
        ("acos", "<apply><arccos/><ci>w</ci></apply>"),
        ("atan", "<apply><arctan/><ci>y</ci></apply>"),
        ("exp", "<apply><exp/><ci>x</ci></apply>"),
        ("ln", "<apply><ln/><ci>y</ci></apply>"),
        ("sqrt", "<apply><root/><ci>y</ci></apply>"),
        ("log10", "<apply><log/><ci>y</ci></apply>"),
        ("atan2", "<apply><csymbol definitionURL=\"http://daveml.org/function_spaces.html#atan2\" encoding=\"text\">atan2</csymbol><ci>x</ci><ci>y</ci></apply>"),
        ("lt", "<apply><lt/><ci>x</ci><ci>y</ci></apply>"),
        ("leq", "<apply><leq/><ci>y</ci><ci>y</ci></apply>"),
        ("gt", "<apply><gt/><ci>x</ci><ci>y</ci></apply>"),
        ("geq", "<apply><geq/><ci>x</ci><ci>y</ci></apply>"),
        ("eq", "<apply><eq/><ci>x</ci><cn>-0.7</cn></apply>"),
        ("neq", "<apply><neq/><ci>x</ci><ci>y</ci></apply>"),
        ("and", "<apply><and/><apply><lt/><ci>x</ci><cn>0</cn></apply><apply><gt/><ci>y</ci><cn>0</cn></apply></apply>"),
        ("or", "<apply><or/><apply><gt/><ci>x</ci><cn>0</cn></apply><apply><gt/><ci>y</ci><cn>9</cn></apply></apply>"),
        ("not", "<apply><not/><apply><lt/><ci>x</ci><cn>0</cn></apply></apply>"),
        ("pw", "<piecewise><piece><cn>1</cn><apply><gt/><ci>x</ci><cn>0</cn></apply></piece><piece><ci>y</ci><apply><lt/><ci>x</ci><cn>0</cn></apply></piece><otherwise><cn>3</cn></otherwise></piecewise>"),
        ("enot", "<cn type=\"e-notation\">1.25<sep/>-3</cn>"),
        ("pi", "<apply><times/><pi/><ci>x</ci></apply>"),
        ("chain", "<apply><plus/><ci>sub</ci><ci>mul</ci></apply>"),
    ];
    let mut body: String = exprs.iter().map(|(id, e)| calc(id, e)).collect();
    body += &input("x");
    body += &input("y");
    body += "<variableDef name=\"w\" varID=\"w\" units=\"nd\" initialValue=\"0.25\"/>\n";
    let m = Model::from_str(&dave(&body), "ops.dml").unwrap();
    assert_eq!(
        m.variables()[m.variable_index("w").unwrap()].role,
        Role::Constant
    );
    let (x, y, w) = (-0.7f64, 2.2f64, 0.25f64);
    let v = eval(&m, &[("x", x), ("y", y)]);
    let want = [
        ("plus", x + y + 1.5),
        ("neg", -x),
        ("sub", x - y),
        ("mul", x * y * 2.0),
        ("div", x / y),
        ("pow", y.powf(0.5)),
        ("abs", x.abs()),
        ("sin", x.sin()),
        ("cos", x.cos()),
        ("tan", x.tan()),
        ("asin", 0.3f64.asin()),
        ("acos", w.acos()),
        ("atan", y.atan()),
        ("exp", x.exp()),
        ("ln", y.ln()),
        ("sqrt", y.sqrt()),
        ("log10", y.ln() / 10f64.ln()),
        ("atan2", x.atan2(y)),
        ("lt", 1.0),
        ("leq", 1.0),
        ("gt", 0.0),
        ("geq", 0.0),
        ("eq", 1.0),
        ("neq", 1.0),
        ("and", 1.0),
        ("or", 0.0),
        ("not", 0.0),
        ("pw", y),
        ("enot", 1.25e-3),
        ("pi", std::f64::consts::PI * x),
        ("chain", (x - y) + x * y * 2.0),
    ];
    for (id, value) in want {
        assert_close(v(id), value, 1e-15, id);
    }
    // The piecewise's other branches.
    assert_eq!(eval(&m, &[("x", 0.5), ("y", y)])("pw"), 1.0);
    assert_eq!(eval(&m, &[("x", 0.0), ("y", y)])("pw"), 3.0);
}

/// A 3-D gridded table (breakpoints referenced, table by griddedTableRef) reproduces the
/// multilinear function it samples, inside and — per side as the extrapolate rules say —
/// outside; min/max clamp first.
#[test]
fn three_d_table_with_extrapolation_rules() {
    let f = |a: f64, b: f64, c: f64| 2.0 - 0.5 * a + 3.0 * b + 0.25 * c + a * b - 0.1 * a * b * c;
    let (pa, pb, pc) = ([0.0, 1.0, 3.0], [-2.0, 0.0, 2.0, 5.0], [10.0, 20.0]);
    let mut data = Vec::new();
    for &a in &pa {
        for &b in &pb {
            for &c in &pc {
                data.push(format!("{}", f(a, b, c)));
            }
        }
    }
    let list = |p: &[f64]| {
        p.iter()
            .map(|x| x.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let body = format!(
        r#"{}{}{}
<variableDef name="out" varID="out" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="A"><bpVals>{}</bpVals></breakpointDef>
<breakpointDef bpID="B"><bpVals>{}</bpVals></breakpointDef>
<breakpointDef bpID="C"><bpVals>{}</bpVals></breakpointDef>
<griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="A"/><bpRef bpID="B"/><bpRef bpID="C"/></breakpointRefs>
<dataTable>{}</dataTable></griddedTableDef>
<function name="F">
  <independentVarRef varID="a" extrapolate="both"/>
  <independentVarRef varID="b" min="-3" max="8" extrapolate="max"/>
  <independentVarRef varID="c" extrapolate="neither"/>
  <dependentVarRef varID="out"/>
  <functionDefn><griddedTableRef gtID="T"/></functionDefn>
</function>"#,
        input("a"),
        input("b"),
        input("c"),
        list(&pa),
        list(&pb),
        list(&pc),
        data.join(",\n")
    );
    let m = Model::from_str(&dave(&body), "table3.dml").unwrap();
    let out = |a, b, c| eval(&m, &[("a", a), ("b", b), ("c", c)])("out");
    for (a, b, c) in [
        (0.5, 1.0, 12.0),
        (2.9, -1.5, 19.0),
        (3.0, 5.0, 20.0),
        (0.0, -2.0, 10.0),
    ] {
        assert_close(out(a, b, c), f(a, b, c), 1e-12, "inside");
    }
    // a extrapolates both ways (the function is linear in a for fixed b, c).
    assert_close(out(-1.0, 1.0, 15.0), f(-1.0, 1.0, 15.0), 1e-12, "a below");
    assert_close(out(4.0, 1.0, 15.0), f(4.0, 1.0, 15.0), 1e-12, "a above");
    // b holds below its first breakpoint, extrapolates above up to its max of 8.
    assert_close(
        out(1.0, -2.5, 15.0),
        f(1.0, -2.0, 15.0),
        1e-12,
        "b held below",
    );
    assert_close(out(1.0, 7.0, 15.0), f(1.0, 7.0, 15.0), 1e-12, "b above");
    assert_close(
        out(1.0, 100.0, 15.0),
        f(1.0, 8.0, 15.0),
        1e-12,
        "b clamped to max 8",
    );
    // c never extrapolates.
    assert_close(
        out(1.0, 1.0, 35.0),
        f(1.0, 1.0, 20.0),
        1e-12,
        "c held above",
    );
}

/// The simple function form (independentVarPts / dependentVarPts) is a 1-D table.
#[test]
fn simple_function_form_is_a_one_d_table() {
    let body = format!(
        r#"{}<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<function name="f"><independentVarPts varID="x" extrapolate="min">0, 1, 2</independentVarPts>
<dependentVarPts varID="y">10, 20, 40</dependentVarPts></function>"#,
        input("x")
    );
    let m = Model::from_str(&dave(&body), "simple.dml").unwrap();
    let y = |x| eval(&m, &[("x", x)])("y");
    assert_eq!((y(0.5), y(1.5), y(-1.0), y(3.0)), (15.0, 30.0, 0.0, 40.0));
}

// ---------------------------------------------------------------------------------------
// Bad files: an error naming file, line and element, never a panic
// ---------------------------------------------------------------------------------------

/// `(line, element, problem)` of the error reading `text`; the message starts with
/// `file:line:col: <element>`.
fn bad(text: &str) -> (u32, String, Problem) {
    let err = Model::from_str(text, "bad.dml").expect_err("must not load");
    let msg = err.to_string();
    let at = err
        .location()
        .unwrap_or_else(|| panic!("no location: {msg}"))
        .clone();
    assert!(
        msg.starts_with(&format!(
            "bad.dml:{}:{}: <{}>: ",
            at.line, at.col, at.element
        )),
        "{msg}"
    );
    (at.line, at.element, err.problem().unwrap().clone())
}

/// Line of the first line of `text` containing `needle` (1-based).
fn line_of(text: &str, needle: &str) -> u32 {
    text.lines().position(|l| l.contains(needle)).unwrap() as u32 + 1
}

#[test]
fn bad_unknown_variable_in_a_calculation() {
    let text = dave(&format!(
        "{}{}",
        input("x"),
        calc("y", "<apply><plus/><ci>x</ci><ci>z</ci></apply>")
    ));
    let (line, element, problem) = bad(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "<ci>z</ci>"), "ci")
    );
    assert_eq!(problem, Problem::UnknownVariable { var_id: "z".into() });
}

#[test]
fn bad_unknown_variable_in_a_function() {
    let text = dave(&format!(
        r#"{}<variableDef name="y" varID="y" units="nd"/>
<breakpointDef bpID="X"><bpVals>0, 1</bpVals></breakpointDef>
<function name="f">
<independentVarRef varID="alpha"/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="X"/></breakpointRefs><dataTable>1, 2</dataTable></griddedTableDef></functionDefn>
</function>"#,
        input("x")
    ));
    let (line, element, problem) = bad(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "varID=\"alpha\""), "independentVarRef")
    );
    assert_eq!(
        problem,
        Problem::UnknownVariable {
            var_id: "alpha".into()
        }
    );
}

#[test]
fn bad_cycle_names_its_chain() {
    let text = dave(&format!(
        "{}{}{}",
        calc("a", "<apply><plus/><ci>b</ci><cn>1</cn></apply>"),
        calc("b", "<apply><times/><ci>c</ci><cn>2</cn></apply>"),
        calc("c", "<apply><minus/><ci>a</ci></apply>")
    ));
    let (line, element, problem) = bad(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "varID=\"a\""), "variableDef")
    );
    assert_eq!(
        problem,
        Problem::Cycle {
            chain: vec!["a".into(), "b".into(), "c".into(), "a".into()]
        }
    );
    let text = dave(&calc("s", "<apply><plus/><ci>s</ci><cn>1</cn></apply>"));
    assert_eq!(
        bad(&text).2,
        Problem::Cycle {
            chain: vec!["s".into(), "s".into()]
        }
    );
}

#[test]
fn bad_table_size() {
    let text = dave(
        r#"<breakpointDef bpID="A"><bpVals>0, 1, 2</bpVals></breakpointDef>
<breakpointDef bpID="B"><bpVals>0, 1</bpVals></breakpointDef>
<griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="A"/><bpRef bpID="B"/></breakpointRefs>
<dataTable>1, 2, 3, 4, 5</dataTable></griddedTableDef>"#,
    );
    let (line, element, problem) = bad(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "gtID=\"T\""), "griddedTableDef")
    );
    assert_eq!(
        problem,
        Problem::TableSize {
            table: "T".into(),
            expected: 6,
            found: 5,
            shape: "3 × 2".into()
        }
    );
}

#[test]
fn bad_unsupported_mathml_element() {
    let text = dave(&format!(
        "{}{}",
        input("x"),
        calc("y", "<apply><factorial/><ci>x</ci></apply>")
    ));
    let (line, element, problem) = bad(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "<factorial/>"), "factorial")
    );
    assert_eq!(
        problem,
        Problem::UnsupportedElement {
            name: "factorial".into()
        }
    );
    let text = dave(&format!(
        "{}{}",
        input("x"),
        calc(
            "y",
            "<apply><csymbol>hypot</csymbol><ci>x</ci><ci>x</ci></apply>"
        )
    ));
    assert_eq!(
        bad(&text).2,
        Problem::UnsupportedElement {
            name: "csymbol `hypot`".into()
        }
    );
    let text = dave("<ungriddedTableDef utID=\"U\"/>");
    assert_eq!(
        bad(&text).2,
        Problem::UnsupportedElement {
            name: "ungriddedTableDef".into()
        }
    );
}

#[test]
fn bad_references_ids_numbers_and_shapes() {
    let x = input("x");
    let y = "<variableDef name=\"y\" varID=\"y\" units=\"nd\"/>";
    let function = |refs: &str, defn: &str| {
        format!("{x}{y}<breakpointDef bpID=\"X\"><bpVals>0, 1</bpVals></breakpointDef>\n<function name=\"f\">{refs}<dependentVarRef varID=\"y\"/><functionDefn>{defn}</functionDefn></function>")
    };
    let table = "<griddedTableDef><breakpointRefs><bpRef bpID=\"X\"/></breakpointRefs><dataTable>1, 2</dataTable></griddedTableDef>";
    let cases: Vec<(String, &str, Problem)> = vec![
        (
            function(
                "<independentVarRef varID=\"x\"/>",
                "<griddedTableRef gtID=\"nope\"/>",
            ),
            "griddedTableRef",
            Problem::UnknownTable {
                gt_id: "nope".into(),
            },
        ),
        (
            function(
                "<independentVarRef varID=\"x\"/>",
                &table.replace("bpID=\"X\"", "bpID=\"Q\""),
            ),
            "bpRef",
            Problem::UnknownBreakpoint { bp_id: "Q".into() },
        ),
        (
            function(
                "<independentVarRef varID=\"x\"/><independentVarRef varID=\"x\"/>",
                table,
            ),
            "function",
            Problem::DimensionMismatch { refs: 2, dims: 1 },
        ),
        (
            function(
                "<independentVarRef varID=\"x\" extrapolate=\"sideways\"/>",
                table,
            ),
            "independentVarRef",
            Problem::BadAttribute {
                attribute: "extrapolate",
                value: "sideways".into(),
                supported: "neither, min, max, both",
            },
        ),
        (
            function(
                "<independentVarRef varID=\"x\" interpolate=\"quadraticSpline\"/>",
                table,
            ),
            "independentVarRef",
            Problem::BadAttribute {
                attribute: "interpolate",
                value: "quadraticSpline".into(),
                supported: "linear, floor, ceiling",
            },
        ),
        (
            format!("{x}{}", x.replace("<isInput/>", "")),
            "variableDef",
            Problem::Duplicate {
                kind: "varID",
                id: "x".into(),
                first_line: 4,
            },
        ),
        (
            "<breakpointDef bpID=\"X\"><bpVals>0, 2, 1</bpVals></breakpointDef>".to_string(),
            "breakpointDef",
            Problem::BadBreakpoints {
                bp_id: "X".into(),
                detail: "value 1 at index 2 follows 2".into(),
            },
        ),
        (
            "<breakpointDef bpID=\"X\"><bpVals>0, 1.2.3</bpVals></breakpointDef>".to_string(),
            "bpVals",
            Problem::BadNumber {
                text: "1.2.3".into(),
            },
        ),
        (
            "<variableDef name=\"k\" varID=\"k\" initialValue=\"fast\"/>".to_string(),
            "variableDef",
            Problem::BadNumber {
                text: "fast".into(),
            },
        ),
        (
            format!("{x}{}", calc("y", "<apply><divide/><ci>x</ci></apply>")),
            "divide",
            Problem::Arity {
                operator: "divide".into(),
                expected: "2",
                found: 1,
            },
        ),
        (
            format!(
                "{x}{}",
                calc("y", "<apply><minus/><ci>x</ci><ci>x</ci><ci>x</ci></apply>")
            ),
            "minus",
            Problem::Arity {
                operator: "minus".into(),
                expected: "1 or 2",
                found: 3,
            },
        ),
        (
            "<variableDef name=\"k\" units=\"nd\"/>".to_string(),
            "variableDef",
            Problem::MissingAttribute { attribute: "varID" },
        ),
        (
            format!(
                "{x}{}{}",
                calc("y", "<ci>x</ci>"),
                function("<independentVarRef varID=\"x\"/>", table)
                    .replace(&x, "")
                    .replace(y, "")
            ),
            "function",
            Problem::ComputedTwice {
                var_id: "y".into(),
                first: "its calculation".into(),
                second: "function `f`".into(),
            },
        ),
    ];
    for (body, element, problem) in cases {
        let text = dave(&body);
        let (_, got_element, got) = bad(&text);
        assert_eq!((got_element.as_str(), &got), (element, &problem), "{body}");
    }
}

#[test]
fn bad_check_data() {
    let model = format!(
        "{}{}",
        input("x"),
        calc("y", "<apply><times/><ci>x</ci><cn>2</cn></apply>")
    );
    let shot = |inputs: &str, outputs: &str| {
        dave(&format!("{model}<checkData><staticShot name=\"s\"><checkInputs>{inputs}</checkInputs><checkOutputs>{outputs}</checkOutputs></staticShot></checkData>"))
    };
    let good_in = "<signal><signalName>x</signalName><signalUnits>nd</signalUnits><signalValue>3</signalValue></signal>";
    let good_out = "<signal><signalName>y</signalName><signalValue>6.0000001</signalValue><tol>1e-6</tol></signal>";
    let m = Model::from_str(&shot(good_in, good_out), "ok.dml").unwrap();
    let r = m.run_static_shots();
    assert!(r[0].passed(), "{r:?}");
    assert_close(r[0].outputs[0].error(), 1e-7, 1e-12, "error");
    let tight = good_out.replace("1e-6", "1e-8");
    assert!(!Model::from_str(&shot(good_in, &tight), "ok.dml")
        .unwrap()
        .run_static_shots()[0]
        .passed());

    let text = shot(&good_in.replace(">x<", ">speed<"), good_out);
    let (line, element, problem) = bad(&text);
    assert_eq!(
        (line, element.as_str()),
        (line_of(&text, "staticShot"), "signal")
    );
    assert_eq!(
        problem,
        Problem::UnknownVariable {
            var_id: "speed".into()
        }
    );
    let text = shot(&good_in.replace(">x<", ">y<"), good_out);
    assert_eq!(bad(&text).2, Problem::NotAnInput { signal: "y".into() });
    let text = shot(&good_in.replace(">nd<", ">deg<"), good_out);
    let (_, element, problem) = bad(&text);
    assert_eq!(element, "signalUnits");
    assert_eq!(
        problem,
        Problem::UnitsMismatch {
            signal: "x".into(),
            expected: "nd".into(),
            found: "deg".into()
        }
    );
}

#[test]
fn bad_xml_root_and_missing_file() {
    let err = Model::from_str(
        "<DAVEfunc><variableDef varID=\"a\"></DAVEfunc>",
        "broken.dml",
    )
    .unwrap_err();
    match &err {
        DaveError::Xml { file, line, .. } => assert_eq!((file.as_str(), *line), ("broken.dml", 1)),
        other => panic!("{other}"),
    }
    let (line, element, problem) = bad("<?xml version=\"1.0\"?>\n<model/>");
    assert_eq!((line, element.as_str()), (2, "model"));
    assert_eq!(
        problem,
        Problem::NotDaveFunc {
            found: "model".into()
        }
    );
    let err = Model::from_file("/nonexistent/dir/none.dml").unwrap_err();
    assert!(matches!(err, DaveError::Io { .. }), "{err}");
    assert!(
        err.to_string()
            .starts_with("/nonexistent/dir/none.dml: cannot read"),
        "{err}"
    );
}

/// Seeded mutations (deleted, duplicated, swapped lines, extreme numbers, junk bytes) of the
/// NESC files: every result is a model or an error with the file named, never a panic; a
/// model that loads evaluates and runs its shots without panicking, at NaN inputs too.
#[test]
fn mutated_files_never_panic() {
    use skyward_data::mutate::mutate;
    let mut outcomes = [0usize; 2];
    for (rel, cases) in [
        ("brick_aero.dml", 300u64),
        ("f16/F16_prop.dml", 300),
        ("f16/F16_aero.dml", 100),
    ] {
        let text = std::fs::read_to_string(nesc_data().join("models").join(rel)).unwrap();
        for seed in 0..cases {
            let (bad, what) = mutate(&text, seed);
            match Model::from_str(&bad, rel) {
                Ok(m) => {
                    outcomes[0] += 1;
                    m.run_static_shots();
                    let mut ws = m.workspace();
                    m.evaluate(&vec![f64::NAN; m.inputs().len()], &mut ws);
                    m.evaluate(&vec![1e300; m.inputs().len()], &mut ws);
                }
                Err(e) => {
                    outcomes[1] += 1;
                    assert!(
                        e.to_string().starts_with(&format!("{rel}:")),
                        "seed {seed} {what:?}: {e}"
                    );
                }
            }
        }
    }
    println!("mutations: {} loaded, {} refused", outcomes[0], outcomes[1]);
    assert!(outcomes[1] > 50, "{outcomes:?}");
}
