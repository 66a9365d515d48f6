//! Grids, the sustained envelope and the doghouse (issue 10 items 5–6) on `f15-stol-simple`,
//! checked against independent closed forms written here from the data file's numbers
//! (S = 608 ft², W = 35,000 lb, C_D0 = 0.02, K = 0.25, C_Lmax = 1.6, T = 22,968 lbf at max A/B,
//! τ = 0) and the troposphere's pressure law (US 1976 below 11 km), not from the code under test.

use super::f15;
use skyward_aircraft::{PointPerformance, PowerSetting};
use skyward_core::units::M_PER_FT;
use skyward_perf::doghouse::{doghouse, DoghouseSpec};
use skyward_perf::envelope::sustained_envelopes;
use skyward_perf::grid::{ps_grid, Axis, PointSettings, PsGridSpec};
use skyward_perf::{Case, Constraint, OptimiserSettings, PerfError};

const S_FT2: f64 = 608.0;
const W_LB: f64 = 35_000.0;
const CD0: f64 = 0.02;
const K: f64 = 0.25;
const CL_MAX: f64 = 1.6;
const T_MAX_AB_LBF: f64 = 22_968.0;
/// Standard gravity in ft/s² (the crate's documented g).
const G_FPS2: f64 = 32.174_048_556;

/// Pressure, lb/ft², at pressure altitude `h_ft` below 36,089 ft (US 1976 troposphere).
fn pressure_psf(h_ft: f64) -> f64 {
    2116.2166 * (1.0 - 6.5e-3 * h_ft * M_PER_FT / 288.15).powf(5.255_876)
}

/// Speed of sound, ft/s, at pressure altitude `h_ft` in the troposphere.
fn sound_fps(h_ft: f64) -> f64 {
    let t_k = 288.15 - 6.5e-3 * h_ft * M_PER_FT;
    (1.4 * 287.052_87 * t_k).sqrt() / M_PER_FT
}

fn qbar_psf(mach: f64, h_ft: f64) -> f64 {
    0.7 * pressure_psf(h_ft) * mach * mach
}

/// The level (1 g) maximum speed in Case 1, by a bisection on thrust = drag written here.
fn level_max_mach(h_ft: f64) -> f64 {
    let excess = |m: f64| {
        let qs = qbar_psf(m, h_ft) * S_FT2;
        let cl = W_LB / qs;
        T_MAX_AB_LBF - qs * (CD0 + K * cl * cl)
    };
    let (mut lo, mut hi) = (0.6, 2.5);
    assert!(excess(lo) > 0.0 && excess(hi) < 0.0);
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

fn settings(a: &dyn PointPerformance) -> PointSettings {
    PointSettings {
        power: PowerSetting::MaxAfterburner,
        weight_n: a.weight_n(),
        optimiser: OptimiserSettings::default(),
    }
}

const ALL_CASES: [Case; 3] = [Case::Traditional, Case::Complete, Case::Vectored];

#[test]
fn val_perf_envelope_1g_boundary_meets_level_max_speed_and_stall() {
    let a = f15();
    let spec = PsGridSpec {
        mach: Axis::new("mach", 0.1, 2.5, 49).unwrap(),
        pressure_altitude_m: Axis::new("pressure_altitude_m", 0.0, 30_000.0 * M_PER_FT, 4).unwrap(),
        load_factors: vec![1.0],
        cases: ALL_CASES.to_vec(),
        settings: settings(&a),
    };
    let grid = ps_grid(&a, spec, None).unwrap();
    let envelopes = sustained_envelopes(&a, &grid, None).unwrap();
    let case1 = &envelopes[0];
    assert_eq!((case1.load_factor, case1.case), (1.0, Case::Traditional));
    let mut worst = 0.0_f64;
    for row in &case1.rows {
        let h_ft = row.pressure_altitude_m / M_PER_FT;
        assert_eq!(row.intervals.len(), 1, "{h_ft} ft: {:?}", row.intervals);
        let iv = row.intervals[0];
        let m_max = level_max_mach(h_ft);
        assert_eq!(iv.high.limited_by, Some(Constraint::Thrust), "{h_ft} ft");
        // The stall boundary: q·S·C_Lmax = W.
        let m_stall = (W_LB / (S_FT2 * CL_MAX * 0.7 * pressure_psf(h_ft))).sqrt();
        assert_eq!(iv.low.limited_by, Some(Constraint::ClMax), "{h_ft} ft");
        println!(
            "{h_ft:>7.0} ft  high M {:.7} vs bisection {m_max:.7}; low M {:.7} vs stall {m_stall:.7}",
            iv.high.mach, iv.low.mach
        );
        worst = worst
            .max((iv.high.mach - m_max).abs())
            .max((iv.low.mach - m_stall).abs());
    }
    println!("worst |ΔM| {worst:.2e}");
    assert!(worst < 2e-6, "worst |ΔM| {worst:e}");
    // At 1 g the Cases agree on the thrust boundary (spec: P_s within 1 ft/s): within
    // 0.005 Mach; the thrust lift F_g·sin(τ + α) of Cases 2–3 lowers the stall speed.
    for env in &envelopes[1..] {
        for (r, r1) in env.rows.iter().zip(&case1.rows) {
            let (iv, iv1) = (r.intervals[0], r1.intervals[0]);
            assert!((iv.high.mach - iv1.high.mach).abs() < 5e-3, "{env:?}");
            assert!(iv.low.mach < iv1.low.mach, "{env:?}");
        }
    }
}

#[test]
fn val_perf_grid_case_3_never_below_case_2_and_envelopes_nest() {
    let a = f15();
    let spec = PsGridSpec {
        mach: Axis::new("mach", 0.2, 2.5, 24).unwrap(),
        pressure_altitude_m: Axis::new("pressure_altitude_m", 0.0, 60_000.0 * M_PER_FT, 13)
            .unwrap(),
        load_factors: vec![1.0, 3.0, 5.0, 9.0],
        cases: ALL_CASES.to_vec(),
        settings: settings(&a),
    };
    let grid = ps_grid(&a, spec.clone(), None).unwrap();
    let mut worst_gain = 0.0_f64;
    let mut cells = 0;
    for alt in 0..spec.pressure_altitude_m.count {
        for m in 0..spec.mach.count {
            for n in 0..4 {
                let (p2, p3) = (grid.sample(alt, m, n, 1), grid.sample(alt, m, n, 2));
                if p2.ps_m_s.is_nan() {
                    continue; // Case 2 cannot lift n g here
                }
                assert!(
                    p3.ps_m_s >= p2.ps_m_s,
                    "alt {alt} mach {m} n {n}: case 3 {} < case 2 {}",
                    p3.ps_m_s,
                    p2.ps_m_s
                );
                worst_gain = worst_gain.max(p3.ps_m_s - p2.ps_m_s);
                cells += 1;
            }
        }
    }
    println!("{cells} cells: Case 3 ≥ Case 2 everywhere; largest gain {worst_gain:.2} m/s");
    assert!(
        worst_gain > 1.0,
        "vectoring should gain somewhere at high n"
    );
    // Higher load factors sustain less: every n g interval lies inside the 1 g envelope's.
    let envelopes = sustained_envelopes(&a, &grid, None).unwrap();
    for case in 0..3 {
        let one_g = &envelopes[case];
        for n in 1..4 {
            let env = &envelopes[n * 3 + case];
            assert_eq!(env.load_factor, spec.load_factors[n]);
            for (row, row1) in env.rows.iter().zip(&one_g.rows) {
                for iv in &row.intervals {
                    assert!(
                        row1.intervals
                            .iter()
                            .any(|o| o.low.mach <= iv.low.mach && iv.high.mach <= o.high.mach),
                        "n {} case {case}: {iv:?} not inside {:?}",
                        env.load_factor,
                        row1.intervals
                    );
                }
            }
            assert!(env.ceiling_row_m() <= one_g.ceiling_row_m());
        }
    }
}

#[test]
fn grid_is_identical_on_one_and_two_threads() {
    let a = f15();
    let spec = PsGridSpec {
        mach: Axis::new("mach", 0.3, 2.0, 9).unwrap(),
        pressure_altitude_m: Axis::new("pressure_altitude_m", 0.0, 12_000.0, 7).unwrap(),
        load_factors: vec![1.0, 5.0],
        cases: ALL_CASES.to_vec(),
        settings: settings(&a),
    };
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| {
                let g = ps_grid(&a, spec.clone(), None).unwrap();
                let e = sustained_envelopes(&a, &g, None).unwrap();
                (g, e)
            })
    };
    let bits = |(g, e): (skyward_perf::grid::PsGrid, Vec<_>)| {
        let fields: Vec<u64> = (0..2)
            .flat_map(|n| (0..3).map(move |c| (n, c)))
            .flat_map(|(n, c)| g.field(n, c))
            .map(f64::to_bits)
            .collect();
        (fields, e)
    };
    assert_eq!(bits(on(1)), bits(on(2)));
}

#[test]
fn bad_grids_are_errors_naming_the_axis_or_load_factor() {
    let err = Axis::new("mach", 1.0, 0.5, 10).unwrap_err();
    assert!(err.to_string().contains("mach axis 1…0.5"), "{err}");
    assert!(Axis::new("mach", 0.5, 1.0, 1).is_err());
    let a = f15();
    let spec = PsGridSpec {
        mach: Axis::new("mach", 0.3, 2.0, 3).unwrap(),
        pressure_altitude_m: Axis::new("pressure_altitude_m", 0.0, 1000.0, 2).unwrap(),
        load_factors: vec![1.0, 0.0],
        cases: vec![Case::Traditional],
        settings: settings(&a),
    };
    assert_eq!(
        ps_grid(&a, spec, None).unwrap_err(),
        PerfError::InvalidLoadFactor { load_factor: 0.0 }
    );
}

#[test]
fn val_perf_doghouse_turn_rates_and_corner_speed() {
    let a = f15();
    let h_ft = 10_000.0;
    let spec = DoghouseSpec {
        pressure_altitude_m: h_ft * M_PER_FT,
        mach: Axis::new("mach", 0.2, 1.6, 29).unwrap(),
        turn_rate_count: 20,
        cases: ALL_CASES.to_vec(),
        settings: settings(&a),
    };
    let d = doghouse(&a, spec, None).unwrap();
    let a_fps = sound_fps(h_ft);
    let mut worst_rate = 0.0_f64;
    let mut worst_n = 0.0_f64;
    for c in &d.cases {
        for p in &c.points {
            let v_fps = p.mach * a_fps;
            // Sustained turn rate = g·√(n² − 1)/V with the reported n.
            let Some(n) = p.sustained.load_factor else {
                assert_eq!(p.sustained.turn_rate_rad_s, 0.0);
                continue; // not even 1 g is sustained
            };
            let rate = G_FPS2 * (n * n - 1.0).max(0.0).sqrt() / v_fps;
            worst_rate = worst_rate.max((p.sustained.turn_rate_rad_s - rate).abs());
            // The structure line is n_max = 9.
            let rate9 = G_FPS2 * 80f64.sqrt() / v_fps;
            assert!((p.structure_limit_turn_rate_rad_s - rate9).abs() < 1e-6 * rate9);
            if c.case == Case::Traditional {
                // Case 1 closed forms: n_lift = q·S·C_Lmax/W; thrust = drag at
                // n = √((T − q·S·C_D0)·q·S/K)/W; sustained = the lowest of them and 9.
                let qs = qbar_psf(p.mach, h_ft) * S_FT2;
                let n_lift = qs * CL_MAX / W_LB;
                assert!((p.lift_limit_load_factor - n_lift).abs() < 1e-4 * n_lift);
                let n_thrust = ((T_MAX_AB_LBF - qs * CD0) * qs / K).max(0.0).sqrt() / W_LB;
                let expected = n_thrust.min(n_lift).min(9.0);
                worst_n = worst_n.max((n - expected).abs());
                let limit = if expected == 9.0 {
                    Constraint::LoadFactor
                } else if expected == n_lift {
                    Constraint::ClMax
                } else {
                    Constraint::Thrust
                };
                if (n_thrust - n_lift).abs() > 1e-3 && (n_thrust.min(n_lift) - 9.0).abs() > 1e-3 {
                    assert_eq!(p.sustained.limited_by, limit, "M {}", p.mach);
                }
            }
        }
    }
    println!("worst |Δ turn rate| {worst_rate:.2e} rad/s, worst Case 1 |Δn| {worst_n:.2e}");
    assert!(worst_rate < 1e-5, "{worst_rate}");
    assert!(worst_n < 1e-4, "{worst_n}");
    // Corner speed: Case 1 at q·S·C_Lmax = 9 W; lift line below the structure line before it,
    // above after; Cases 2–3 turn at least as hard, so their corners come no later.
    let corner = |i: usize| d.cases[i].corner.unwrap();
    let m_corner = (9.0 * W_LB / (S_FT2 * CL_MAX * 0.7 * pressure_psf(h_ft))).sqrt();
    println!("corner M case 1 {:.6} vs {m_corner:.6}", corner(0).mach);
    assert!((corner(0).mach - m_corner).abs() < 1e-6);
    for (i, c) in d.cases.iter().enumerate() {
        let k = corner(i);
        let v_fps = k.mach * a_fps;
        assert!((k.turn_rate_rad_s - G_FPS2 * 80f64.sqrt() / v_fps).abs() < 1e-6);
        for p in &c.points {
            let (lift, structure) = (
                p.lift_limit_turn_rate_rad_s,
                p.structure_limit_turn_rate_rad_s,
            );
            if p.mach < k.mach - 1e-9 {
                assert!(lift < structure, "case {i} M {}", p.mach);
            } else if p.mach > k.mach + 1e-9 {
                assert!(lift > structure, "case {i} M {}", p.mach);
            }
        }
    }
    assert!(corner(2).mach <= corner(1).mach && corner(1).mach <= corner(0).mach);
    // The q limit: 0.7·p·M² = 2131 lb/ft².
    let m_q = (2131.0 / (0.7 * pressure_psf(h_ft))).sqrt();
    assert!(
        (d.qbar_limit_mach.unwrap() - m_q).abs() < 1e-6,
        "{:?}",
        d.qbar_limit_mach
    );
    // Case 3 sustains at least Case 2 everywhere.
    for (p2, p3) in d.cases[1].points.iter().zip(&d.cases[2].points) {
        assert!(
            p3.sustained.turn_rate_rad_s >= p2.sustained.turn_rate_rad_s,
            "M {}: case 3 {:?} case 2 {:?}",
            p2.mach,
            p3.sustained,
            p2.sustained
        );
    }
    // P_s field: the row at zero turn rate is the 1 g P_s.
    let f = &d.cases[0];
    let m = 12;
    let p = f.points[m];
    let qs = qbar_psf(p.mach, h_ft) * S_FT2;
    let cl = W_LB / qs;
    let ps_fps = p.mach * a_fps * (T_MAX_AB_LBF - qs * (CD0 + K * cl * cl)) / W_LB;
    let ours_fps = f.ps_field_m_s[m] / M_PER_FT;
    assert!(
        (ours_fps - ps_fps).abs() < 1e-3 * ps_fps.abs(),
        "{ours_fps} vs {ps_fps}"
    );
}
