// Tests of the seed-000 jet transport (Boeing 707-320B): every coefficient formula against a
// hand computation written here from the seed equations (spec nav4d-707 §4, §5, §7.2), the
// band continuity of eq 2-17, the spec's plausibility numbers and the §7.2 cross-checks.

use skyward_aircraft::jet_transport::{
    b707_320b, AeroFlow, AeroInput, ControlDeflections, JetTransport, B707_320B_TOML,
};
use skyward_aircraft::DataError;

const FT: f64 = 0.3048; // m per ft
const LBF: f64 = 4.448_221_615_260_5; // N per lbf
const KT: f64 = 1852.0 / 3600.0; // m/s per kt
const SLUG: f64 = LBF / FT; // kg per slug
const DEG: f64 = std::f64::consts::PI / 180.0; // rad per deg

fn ac() -> JetTransport {
    b707_320b().expect("bundled 707 builds")
}

fn rel_close(ours: f64, theirs: f64, rel: f64) -> bool {
    (ours - theirs).abs() <= rel * theirs.abs().max(1e-300)
}

#[track_caller]
fn assert_rel(ours: f64, theirs: f64, rel: f64, what: &str) {
    assert!(
        rel_close(ours, theirs, rel),
        "{what}: ours {ours:.12e} vs hand {theirs:.12e} (rel tol {rel:e})"
    );
}

#[track_caller]
fn assert_abs(ours: f64, theirs: f64, tol: f64, what: &str) {
    assert!(
        (ours - theirs).abs() <= tol,
        "{what}: ours {ours} vs reference {theirs} (abs tol {tol})"
    );
}

fn with_controls(mach: f64, alpha_deg: f64, controls: ControlDeflections) -> AeroInput {
    AeroInput {
        flow: AeroFlow {
            mach,
            alpha_rad: alpha_deg * DEG,
            tas_m_s: 200.0,
            density_kg_m3: 0.8,
            ..Default::default()
        },
        controls,
        ..Default::default()
    }
}

// ------------------------------------------------------------------ build, geometry, mass

#[test]
fn bundled_file_builds_with_si_geometry_mass_and_inertia() {
    let a = ac();
    assert_eq!(a.name, "Boeing 707-320B");
    assert_rel(a.geometry.wing_area_m2, 3010.0 * FT * FT, 1e-12, "S");
    assert_rel(a.geometry.span_m, 145.75 * FT, 1e-12, "b");
    assert_rel(a.geometry.mean_chord_m, 22.69 * FT, 1e-12, "c̄");
    assert_rel(a.mass.weight_n, 225_000.0 * LBF, 1e-12, "W");
    let i = a.mass.inertia_kg_m2;
    let slug_ft2 = SLUG * FT * FT;
    assert_rel(i[0][0], 3.820e6 * slug_ft2, 1e-12, "Ixx");
    assert_rel(i[1][1], 4.850e6 * slug_ft2, 1e-12, "Iyy");
    assert_rel(i[2][2], 8.120e6 * slug_ft2, 1e-12, "Izz");
    // Listing quotient cross-check (spec §4.1): Ixz/Ixx = 0.0974, (Izz − Iyy)/Ixx = 0.856.
    assert_abs(-i[0][2] / i[0][0], 0.0974, 0.0003, "Ixz/Ixx");
    assert_abs((i[2][2] - i[1][1]) / i[0][0], 0.856, 0.003, "(Izz−Iyy)/Ixx");
    assert_eq!(a.engines.count, 4);
}

// ------------------------------------------------------------------ lift, eqs 2-15, 2-16

#[test]
fn lift_slope_eq_2_16_at_three_machs() {
    let a = ac();
    for mach in [0.0, 0.5, 0.8] {
        let hand = 4.584 - 2.220 * mach + 5.387 * mach * mach;
        assert_rel(a.aero.cl_alpha_per_rad(mach), hand, 1e-9, "C_Lα(M)");
    }
    assert_rel(
        a.aero.cl_alpha_per_rad(0.8),
        4.584 - 2.220 * 0.8 + 5.387 * 0.64,
        1e-9,
        "M 0.8",
    );
}

#[test]
fn lift_coefficient_eq_2_15_clean_flapped_and_elevator() {
    let a = ac();
    // Clean, α = 2° fuselage, M 0.8, δE = −3°: C_L = C_Lα(0.8)·(2° + 1.9°) + 0.0055·(−3).
    let c = ControlDeflections {
        elevator_rad: -3.0 * DEG,
        ..Default::default()
    };
    let hand = (4.584 - 2.220 * 0.8 + 5.387 * 0.64) * (3.9 * DEG) + 0.0055 * -3.0;
    assert_rel(
        a.aero_coefficients(&with_controls(0.8, 2.0, c)).cl,
        hand,
        1e-9,
        "clean",
    );
    // Flaps 30°, δE = +5°, M 0.3, α = 4°: slope + 1.081/rad, + 0.0143·(30 − 6).
    let c = ControlDeflections {
        elevator_rad: 5.0 * DEG,
        flap_rad: 30.0 * DEG,
        ..Default::default()
    };
    let slope = 4.584 - 2.220 * 0.3 + 5.387 * 0.09 + 1.081;
    let hand = slope * (5.9 * DEG) + 0.0055 * 5.0 + 0.0143 * 24.0;
    assert_rel(
        a.aero_coefficients(&with_controls(0.3, 4.0, c)).cl,
        hand,
        1e-9,
        "flaps 30",
    );
    // Flaps exactly 6°: no flap terms (only above 6°).
    let c = ControlDeflections {
        flap_rad: 6.0 * DEG,
        ..Default::default()
    };
    let hand = (4.584 - 2.220 * 0.3 + 5.387 * 0.09) * (5.9 * DEG);
    assert_rel(
        a.aero_coefficients(&with_controls(0.3, 4.0, c)).cl,
        hand,
        1e-9,
        "flaps 6",
    );
}

#[test]
fn stall_mirror_default_and_clamp_alternative() {
    let a = ac();
    // α = 18° fuselage → α0 = 19.9° > 17.9°: mirror gives 2·17.9 − 19.9 = 15.9°.
    let cla = 4.584 - 2.220 * 0.2 + 5.387 * 0.04;
    let cl = a
        .aero_coefficients(&with_controls(0.2, 18.0, ControlDeflections::default()))
        .cl;
    assert_rel(cl, cla * 15.9 * DEG, 1e-9, "mirror");
    let text = B707_320B_TOML.replace("stall_law = \"mirror\"", "stall_law = \"clamp\"");
    let b = JetTransport::from_toml(&text, "clamp.toml").unwrap();
    let cl = b
        .aero_coefficients(&with_controls(0.2, 18.0, ControlDeflections::default()))
        .cl;
    assert_rel(cl, cla * 17.9 * DEG, 1e-9, "clamp");
}

#[test]
fn plausibility_clean_cl_max_1_36_and_full_flap_2_33() {
    // Spec §4.3 [MY COMPUTATION]: clean C_Lmax ≈ 4.36 × 0.312 ≈ 1.36 (C_Lα ≈ 4.36 near M 0.2);
    // 50° flaps ≈ 5.44 × 0.312 + 0.0143 × 44 ≈ 2.33.
    let a = ac();
    let cl_max = |flap_deg: f64| {
        (0..=400)
            .map(|i| {
                let alpha = 10.0 + 0.025 * f64::from(i);
                let c = ControlDeflections {
                    flap_rad: flap_deg * DEG,
                    ..Default::default()
                };
                a.aero_coefficients(&with_controls(0.2, alpha, c)).cl
            })
            .fold(f64::MIN, f64::max)
    };
    assert_abs(cl_max(0.0), 1.36, 0.01, "clean C_Lmax");
    assert_abs(cl_max(50.0), 2.33, 0.01, "50° flap C_Lmax");
}

// ------------------------------------------------------------------ drag, eq 2-17

fn cd_min_hand(m: f64) -> f64 {
    if m < 0.70 {
        0.012
    } else if m < 0.80 {
        0.01233 + 0.0033 * (m - 0.800)
    } else if m < 0.845 {
        0.014 + 0.0371 * (m - 0.845)
    } else {
        0.014 + 0.1455 * (m - 0.845)
    }
}

fn k_hand(m: f64) -> f64 {
    if m < 0.80 {
        0.0524
    } else if m < 0.845 {
        0.063 + 0.2356 * (m - 0.845)
    } else {
        0.063 + 0.8333 * (m - 0.845)
    }
}

#[test]
fn cd_min_and_k_bands_eq_2_17_at_points_in_every_band() {
    let a = ac();
    for m in [0.3, 0.69, 0.75, 0.82, 0.85, 0.9] {
        assert_rel(a.aero.cd_min(m), cd_min_hand(m), 1e-9, "C_Dmin");
        assert_rel(a.aero.induced_drag_factor(m), k_hand(m), 1e-9, "k");
    }
}

#[test]
fn cd_min_and_k_are_continuous_at_band_edges_to_seed_rounding() {
    // Spec §4.4: with (M − 0.845) the bands join at 0.80 (0.01233, 0.0524) and 0.845 (0.014,
    // 0.063). Residual jumps come from the seed's 4-digit constants: C_Dmin at 0.80 jumps by
    // 0.0123305 − 0.01233 = 5e-7, k at 0.80 by 0.052398 − 0.0524 = −2e-6.
    let a = ac();
    let d = &a.aero.drag;
    for (i, edge) in d.cd_min.edges().iter().enumerate().skip(1) {
        let left = d.cd_min.eval_band(i - 1, *edge);
        let right = d.cd_min.eval_band(i, *edge);
        assert_abs(right, left, 1e-6, &format!("C_Dmin jump at M {edge}"));
    }
    for (i, edge) in d.k.edges().iter().enumerate().skip(1) {
        let left = d.k.eval_band(i - 1, *edge);
        let right = d.k.eval_band(i, *edge);
        assert_abs(right, left, 3e-6, &format!("k jump at M {edge}"));
    }
    assert_eq!(d.cd_min.edges(), vec![0.0, 0.70, 0.80, 0.845]);
    assert_eq!(d.k.edges(), vec![0.0, 0.80, 0.845]);
    assert_abs(
        d.k.eval_band(1, 0.80) - d.k.eval_band(0, 0.80),
        0.063 - 0.2356 * 0.045 - 0.0524,
        1e-15,
        "k jump value",
    );
}

#[test]
fn total_drag_coefficient_with_gear_flaps_spoiler() {
    let a = ac();
    let c = ControlDeflections {
        elevator_rad: 2.0 * DEG,
        flap_rad: 25.0 * DEG,
        spoiler_rad: 10.0 * DEG,
        ..Default::default()
    };
    let mut input = with_controls(0.35, 6.0, c);
    input.gear_down = true;
    let cl = (4.584 - 2.220 * 0.35 + 5.387 * 0.35 * 0.35 + 1.081) * (7.9 * DEG)
        + 0.0055 * 2.0
        + 0.0143 * 19.0;
    let cd = 0.012 + 0.0524 * cl * cl + 0.0105 + 0.0026 * 19.0 + 0.00083 * 10.0;
    let got = a.aero_coefficients(&input);
    assert_rel(got.cl, cl, 1e-9, "C_L");
    assert_rel(got.cd, cd, 1e-9, "C_D");
    // Clean at M 0.82: C_Dmin + k·C_L².
    let input = with_controls(0.82, 1.0, ControlDeflections::default());
    let cl = (4.584 - 2.220 * 0.82 + 5.387 * 0.82 * 0.82) * (2.9 * DEG);
    let cd = cd_min_hand(0.82) + k_hand(0.82) * cl * cl;
    assert_rel(a.aero_coefficients(&input).cd, cd, 1e-9, "clean C_D");
}

// ------------------------------------------------------------------ side force and moments

#[test]
fn side_force_and_moment_coefficients_eqs_2_19_to_2_22() {
    let a = ac();
    let c = ControlDeflections {
        elevator_rad: -4.0 * DEG,
        aileron_rad: 7.0 * DEG,
        rudder_rad: -5.0 * DEG,
        flap_rad: 30.0 * DEG,
        spoiler_rad: 0.0,
    };
    let input = AeroInput {
        flow: AeroFlow {
            mach: 0.4,
            alpha_rad: 3.0 * DEG,
            beta_rad: 2.0 * DEG,
            p_rad_s: 0.1,
            q_rad_s: -0.05,
            r_rad_s: 0.02,
            tas_m_s: 130.0,
            density_kg_m3: 1.0,
        },
        controls: c,
        gear_down: false,
    };
    let got = a.aero_coefficients(&input);
    let (b, cbar, v) = (145.75 * FT, 22.69 * FT, 130.0);
    let beta = 2.0 * DEG;
    let cy = -0.917 * beta + 0.004 * -5.0;
    let cl = -0.1719 * beta + 0.00113 * 7.0 + 0.0002 * -5.0 + -0.38 * 0.1 * b / (2.0 * v);
    let cm = 0.048
        + -0.955 * (3.0 * DEG)
        + -0.0069 * -4.0
        + -0.0030 * (30.0 - 14.0)
        + -19.7 * -0.05 * cbar / (2.0 * v);
    let cn = 0.115 * beta + -0.0011 * -5.0 + -0.15 * 0.02 * b / (2.0 * v);
    assert_rel(got.cy, cy, 1e-9, "C_y");
    assert_rel(got.cl_roll, cl, 1e-9, "C_l");
    assert_rel(got.cm_pitch, cm, 1e-9, "C_m");
    assert_rel(got.cn_yaw, cn, 1e-9, "C_n");
    // Pitch trim check (spec §4.6): δE = δF = 0, C_m = 0 at α = 0.048/0.955 rad ≈ 2.9°.
    let trim = AeroInput {
        flow: AeroFlow {
            alpha_rad: 0.048 / 0.955,
            ..Default::default()
        },
        ..Default::default()
    };
    assert_abs(a.aero_coefficients(&trim).cm_pitch, 0.0, 1e-15, "trim C_m");
    assert_abs((0.048_f64 / 0.955).to_degrees(), 2.88, 0.01, "trim α");
}

#[test]
fn loads_use_the_seed_dynamic_pressure_and_damping_groups() {
    // Independent imperial computation with the seed's groups (spec §4.2): q̄S, q̄Sb, q̄Sc̄,
    // ¼ρVSb², ¼ρVSc̄² — then converted to SI once.
    let a = ac();
    let (rho_slug_ft3, v_ft_s) = (0.0012, 800.0);
    let input = AeroInput {
        flow: AeroFlow {
            mach: 0.78,
            alpha_rad: 2.5 * DEG,
            beta_rad: -DEG,
            p_rad_s: 0.05,
            q_rad_s: 0.03,
            r_rad_s: -0.04,
            tas_m_s: v_ft_s * FT,
            density_kg_m3: rho_slug_ft3 * SLUG / (FT * FT * FT),
        },
        controls: ControlDeflections {
            elevator_rad: 1.0 * DEG,
            aileron_rad: -3.0 * DEG,
            rudder_rad: 2.0 * DEG,
            ..Default::default()
        },
        gear_down: false,
    };
    let (s, b, c) = (3010.0, 145.75, 22.69);
    let q = 0.5 * rho_slug_ft3 * v_ft_s * v_ft_s;
    let beta = -DEG;
    let cl = (4.584 - 2.220 * 0.78 + 5.387 * 0.78 * 0.78) * (4.4 * DEG) + 0.0055;
    let cd = 0.01233 + 0.0033 * (0.78 - 0.8) + 0.0524 * cl * cl;
    let cy = -0.917 * beta + 0.004 * 2.0;
    let roll = q * s * b * (-0.1719 * beta + 0.00113 * -3.0 + 0.0002 * 2.0)
        + 0.25 * rho_slug_ft3 * v_ft_s * s * b * b * -0.38 * 0.05;
    let pitch = q * s * c * (0.048 - 0.955 * 2.5 * DEG - 0.0069)
        + 0.25 * rho_slug_ft3 * v_ft_s * s * c * c * -19.7 * 0.03;
    let yaw = q * s * b * (0.115 * beta - 0.0011 * 2.0)
        + 0.25 * rho_slug_ft3 * v_ft_s * s * b * b * -0.15 * -0.04;
    let got = a.aero_loads(&input);
    assert_rel(got.lift_n, q * s * cl * LBF, 1e-9, "lift");
    assert_rel(got.drag_n, q * s * cd * LBF, 1e-9, "drag");
    assert_rel(got.side_n, q * s * cy * LBF, 1e-9, "side");
    assert_rel(got.roll_moment_n_m, roll * LBF * FT, 1e-9, "roll");
    assert_rel(got.pitch_moment_n_m, pitch * LBF * FT, 1e-9, "pitch");
    assert_rel(got.yaw_moment_n_m, yaw * LBF * FT, 1e-9, "yaw");
    // Coefficients and loads agree: loads = q̄S·(b or c̄)·coefficient.
    let co = a.aero_coefficients(&input);
    let qs = 0.5 * input.flow.density_kg_m3 * input.flow.tas_m_s.powi(2) * a.geometry.wing_area_m2;
    assert_rel(
        got.roll_moment_n_m,
        qs * a.geometry.span_m * co.cl_roll,
        1e-9,
        "roll = q̄Sb·C_l",
    );
    assert_rel(
        got.pitch_moment_n_m,
        qs * a.geometry.mean_chord_m * co.cm_pitch,
        1e-9,
        "pitch",
    );
    assert_rel(
        got.yaw_moment_n_m,
        qs * a.geometry.span_m * co.cn_yaw,
        1e-9,
        "yaw",
    );
}

#[test]
fn zero_airspeed_gives_finite_zero_loads() {
    let a = ac();
    let input = AeroInput {
        flow: AeroFlow {
            p_rad_s: 0.3,
            q_rad_s: 0.2,
            r_rad_s: 0.1,
            density_kg_m3: 1.2,
            ..Default::default()
        },

        ..Default::default()
    };
    let l = a.aero_loads(&input);
    let c = a.aero_coefficients(&input);
    for v in [
        l.lift_n,
        l.drag_n,
        l.side_n,
        l.roll_moment_n_m,
        l.pitch_moment_n_m,
        l.yaw_moment_n_m,
    ] {
        assert_eq!(v, 0.0);
    }
    assert!(c.cl_roll.is_finite() && c.cm_pitch.is_finite() && c.cn_yaw.is_finite());
}

// ------------------------------------------------------------------ spoiler blow-down, eq 2-18

#[test]
fn spoiler_blowdown_eq_2_18_with_kias_from_eq_3_7() {
    let a = ac();
    let sp = &a.controls.spoiler;
    assert_rel(
        sp.max_spoiler_deg_at_kias(150.0),
        60.0,
        1e-12,
        "below onset",
    );
    assert_rel(sp.max_spoiler_deg_at_kias(188.0), 60.0, 1e-12, "at onset");
    assert_rel(
        sp.max_spoiler_deg_at_kias(250.0),
        60.0 - 0.283 * 62.0,
        1e-9,
        "250 KIAS",
    );
    assert_rel(
        sp.max_spoiler_deg_at_kias(400.0),
        60.0 - 0.283 * 212.0,
        1e-9,
        "400 KIAS",
    );
    assert_eq!(sp.max_spoiler_deg_at_kias(450.0), 0.0, "floored at 0");
    // 10,000 ft, M 0.6: KIAS = (656 − 0.0091·10,000)·0.6 = 339 kt → 60 − 0.283·151.
    let got = a.spoiler_limit_at_rad(10_000.0 * FT, 0.6).to_degrees();
    assert_rel(
        got,
        60.0 - 0.283 * ((656.0 - 91.0) * 0.6 - 188.0),
        1e-9,
        "at h, M",
    );
    // Clamp helper honours the blow-down limit.
    let cas = 339.0 * KT;
    assert_rel(
        a.controls.clamp_spoiler_rad(1.0, cas),
        a.spoiler_limit_rad(cas),
        1e-15,
        "clamp",
    );
    assert_eq!(a.controls.clamp_spoiler_rad(-0.1, cas), 0.0);
}

// ------------------------------------------------------------------ control limits, Table 2-3

#[test]
fn control_limits_table_2_3_with_item_14_defaults() {
    let a = ac();
    let l = &a.controls;
    assert_rel(l.clamp_elevator_rad(1.0), 25.0 * DEG, 1e-12, "δE max");
    assert_rel(
        l.clamp_elevator_rad(-1.0),
        -25.0 * DEG,
        1e-12,
        "δE min (symmetric, §11 item 14)",
    );
    assert_rel(l.clamp_aileron_rad(-1.0), -20.0 * DEG, 1e-12, "δA");
    assert_rel(l.clamp_rudder_rad(1.0), 26.5 * DEG, 1e-12, "δR");
    assert_rel(l.clamp_flap_rad(2.0), 50.0 * DEG, 1e-12, "δF");
    assert_eq!(l.clamp_flap_rad(-0.2), 0.0);
    // Flaps: 50° in 30 s → 1.6667°/s; 3 s from 0 toward 50° gives 5°.
    assert_rel(
        l.flap_step_rad(0.0, 50.0 * DEG, 3.0),
        5.0 * DEG,
        1e-12,
        "flap rate",
    );
    assert_rel(
        l.flap_step_rad(10.0 * DEG, 11.0 * DEG, 3.0),
        11.0 * DEG,
        1e-12,
        "flap reaches",
    );
    let d = l.clamp(
        &ControlDeflections {
            elevator_rad: 0.1,
            aileron_rad: 0.9,
            rudder_rad: -0.9,
            spoiler_rad: 2.0,
            flap_rad: 0.3,
        },
        100.0 * KT,
    );
    assert_eq!(d.elevator_rad, 0.1);
    assert_rel(d.aileron_rad, 20.0 * DEG, 1e-12, "clamp δA");
    assert_rel(d.rudder_rad, -26.5 * DEG, 1e-12, "clamp δR");
    assert_rel(d.spoiler_rad, 60.0 * DEG, 1e-12, "clamp δB");
    assert_eq!(d.flap_rad, 0.3);
}

// ------------------------------------------------------------------ engines, eqs 2-23…2-26

fn tmax_engine_lbf(h_ft: f64, m: f64) -> f64 {
    let g = if h_ft < 15_000.0 {
        -7_800.0 + 0.311_676 * h_ft
    } else {
        -3_125.0 + 0.185 * (h_ft - 15_000.0)
    };
    (13_800.0 - 0.281_25 * h_ft) + g * m
}

fn tidle_engine_lbf(h_ft: f64, m: f64) -> f64 {
    let g = if h_ft < 15_000.0 {
        -2_000.0
    } else {
        -2_000.0 + 0.07 * (h_ft - 15_000.0)
    };
    (1_000.0 + g * m).max(0.0)
}

#[test]
fn max_and_idle_thrust_eqs_2_24_2_25_against_hand_and_spec_sanity_values() {
    let a = ac();
    for (h_ft, m) in [
        (0.0, 0.0),
        (10_000.0, 0.6),
        (25_000.0, 0.8),
        (35_000.0, 0.8),
        (14_999.0, 0.5),
        (15_000.0, 0.5),
    ] {
        assert_rel(
            a.max_thrust_n(h_ft * FT, m),
            4.0 * tmax_engine_lbf(h_ft, m) * LBF,
            1e-9,
            "T_max",
        );
        let idle = 4.0 * tidle_engine_lbf(h_ft, m) * LBF;
        assert_abs(
            a.idle_thrust_n(h_ft * FT, m),
            idle,
            1e-9 * idle.max(1.0),
            "T_idle",
        );
    }
    // Spec §5 sanity values (total, lbf): SL M0 55,200; 10k M0.6 32,711; 25k M0.8 22,995;
    // 35k M0.8 17,665 (spec rounds ∂²T/∂h∂M to 0.3117); idle 35k M0.8 520 per engine.
    for (h_ft, m, lbf) in [
        (0.0, 0.0, 55_200.0),
        (10_000.0, 0.6, 32_711.0),
        (25_000.0, 0.8, 22_995.0),
        (35_000.0, 0.8, 17_665.0),
    ] {
        assert_abs(
            a.max_thrust_n(h_ft * FT, m) / LBF,
            lbf,
            1.0,
            "spec sanity T_max",
        );
    }
    assert_rel(
        a.idle_thrust_n(35_000.0 * FT, 0.8) / LBF / 4.0,
        520.0,
        1e-9,
        "idle 35k M0.8",
    );
    assert_eq!(
        a.idle_thrust_n(0.0, 0.6),
        0.0,
        "idle zero above M 0.5 at low altitude"
    );
    // G(h) continuity at 15,000 ft (spec §10.9 item 1): −7,800 + 0.311676·15,000 vs −3,125.
    let g = &a.engines.max_fit.mach_gradient;
    assert_abs(
        (g.eval_band(1, 15_000.0 * FT) - g.eval_band(0, 15_000.0 * FT)) / LBF,
        -3_125.0 - (-7_800.0 + 0.311_676 * 15_000.0),
        1e-6,
        "G jump",
    );
    assert_abs(
        (g.eval_band(1, 15_000.0 * FT) - g.eval_band(0, 15_000.0 * FT)) / LBF,
        0.0,
        0.2,
        "G nearly continuous",
    );
}

#[test]
fn thrust_guard_keeps_max_at_least_idle_above_49000_ft() {
    // Errata §5: the raw max fit goes negative above ~49,000 ft; guard T_max ≥ T_idle ≥ 0.
    let a = ac();
    let h = 50_000.0 * FT;
    assert!(tmax_engine_lbf(50_000.0, 0.0) < 0.0, "raw fit negative");
    assert_rel(
        a.max_thrust_n(h, 0.0),
        a.idle_thrust_n(h, 0.0),
        1e-12,
        "guarded",
    );
    assert!(a.idle_thrust_n(h, 0.0) >= 0.0);
}

#[test]
fn throttle_square_law_eq_2_26() {
    let a = ac();
    let (h_ft, m) = (25_000.0, 0.8);
    let (tmax, tidle) = (tmax_engine_lbf(h_ft, m), tidle_engine_lbf(h_ft, m));
    for tau in [0.0, 0.7, 1.0] {
        let hand = 4.0 * (tidle + (tmax - tidle) * tau * tau) * LBF;
        assert_rel(a.thrust_n(tau, h_ft * FT, m), hand, 1e-9, "eq 2-26");
    }
    // Out-of-range throttle is clamped to [0, 1].
    assert_eq!(a.thrust_n(1.5, h_ft * FT, m), a.thrust_n(1.0, h_ft * FT, m));
    assert_eq!(
        a.thrust_n(-0.5, h_ft * FT, m),
        a.thrust_n(0.0, h_ft * FT, m)
    );
    // Cockpit rule of thumb: 70 % travel ≈ 49 % of the idle-to-max range.
    let frac = (a.thrust_n(0.7, 0.0, 0.0) - a.idle_thrust_n(0.0, 0.0))
        / (a.max_thrust_n(0.0, 0.0) - a.idle_thrust_n(0.0, 0.0));
    assert_rel(frac, 0.49, 1e-9, "0.7² = 0.49");
}

// ------------------------------------------------------------------ MIMAS envelope, §7.2

#[test]
fn mimas_lines_match_the_decoded_listing_words() {
    // Errata §7.2 reference: V_min(0) = 261.9375 ft/s, slope 0.0092258 ft/s/ft (22712 B−6);
    // V_max(25k) = 874.1875 ft/s; slopes 0.0150757 / −0.0040493 ft/s/ft; V_min(25k) = 492.58 ft/s.
    let a = ac();
    let f = |ft_s: f64| ft_s * FT;
    assert_rel(a.min_tas_m_s(0.0), f(261.9375), 1e-7, "V_min(0)");
    assert_rel(
        a.min_tas_m_s(25_000.0 * FT),
        f(261.9375 + 9674.0 / 16384.0 / 64.0 * 25_000.0),
        1e-7,
        "V_min(25k)",
    );
    assert_abs(
        a.min_tas_m_s(25_000.0 * FT) / FT,
        492.58,
        0.01,
        "V_min(25k) Errata",
    );
    assert_rel(
        a.max_tas_m_s(25_000.0 * FT),
        f(874.1875),
        1e-7,
        "V_max(25k)",
    );
    assert_rel(
        a.max_tas_m_s(0.0),
        f(874.1875 - 15_808.0 / 16384.0 / 64.0 * 25_000.0),
        1e-7,
        "V_max(0)",
    );
    assert_rel(
        a.max_tas_m_s(35_000.0 * FT),
        f(874.1875 - 4_246.0 / 16384.0 / 64.0 * 10_000.0),
        1e-7,
        "V_max(35k)",
    );
    // Continuity at the break.
    let below = a.max_tas_m_s(25_000.0 * FT - 1e-6);
    assert_abs(
        below,
        a.max_tas_m_s(25_000.0 * FT),
        1e-6,
        "V_max continuous at 25k",
    );
}

#[test]
fn mimas_matches_the_rounded_section_7_2_table() {
    // Spec §7.2 table (KTAS, from the rounded 155/0.0055, 517/0.0089/−0.0024 text). The decoded
    // words differ by up to 1.2 kt (V_min at 40 kft), so the tolerance is 1.5 kt.
    let a = ac();
    let vmin = [
        155.0, 182.5, 210.0, 237.5, 265.0, 292.5, 320.0, 347.5, 375.0,
    ];
    let vmax = [
        294.5, 339.0, 383.5, 428.0, 472.5, 517.0, 505.0, 493.0, 481.0,
    ];
    for (i, (lo, hi)) in vmin.iter().zip(vmax.iter()).enumerate() {
        let h = 5_000.0 * i as f64 * FT;
        assert_abs(
            a.min_tas_m_s(h) / KT,
            *lo,
            1.5,
            &format!("V_min at {} ft", 5_000 * i),
        );
        assert_abs(
            a.max_tas_m_s(h) / KT,
            *hi,
            1.5,
            &format!("V_max at {} ft", 5_000 * i),
        );
    }
}

#[test]
fn level_flight_max_thrust_equals_drag_near_mach_0_86_at_25000_ft() {
    // Spec §7.2 physical cross-check: 225,000 lb, 25,000 ft, max thrust; drag with
    // C_L = W/(q̄S) (clean, gear up). Seed-000 atmosphere (eqs 3-2, 3-4), written out here.
    let a = ac();
    let h_ft = 25_000.0;
    let x = h_ft / 65_536.0;
    let rho = 0.002_378 * (1.0 - 1.835 * x + x * x) * SLUG / (FT * FT * FT);
    // Eq 3-4's lapse k as the listing's routine SOUND has it (the text rounds it to 3.683e-6),
    // as `seed000_fast` runs it; written out here to stay independent of skyward-atmos.
    const SOUND_LAPSE_LISTING_PER_FT: f64 = 3.6826e-6;
    let sound_m_s = 1_116.4 * (1.0 - SOUND_LAPSE_LISTING_PER_FT * h_ft) * FT;
    let weight_n = a.mass.weight_n;
    let excess = |m: f64| {
        let v = m * sound_m_s;
        let qs = 0.5 * rho * v * v * a.geometry.wing_area_m2;
        let cl = weight_n / qs;
        let cd = a.aero.drag_coefficient(m, cl, false, 0.0, 0.0);
        a.max_thrust_n(h_ft * FT, m) - qs * cd
    };
    let (mut lo, mut hi) = (0.70, 0.95);
    assert!(excess(lo) > 0.0 && excess(hi) < 0.0);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if excess(mid) > 0.0 {
            lo = mid
        } else {
            hi = mid
        }
    }
    println!(
        "thrust = drag at M {lo:.4} ({:.1} KTAS); spec: ~0.86 (516 KTAS)",
        lo * sound_m_s / KT
    );
    assert_abs(lo, 0.86, 0.02, "M(T = D) at 25,000 ft");
}

// ------------------------------------------------------------------ file errors

#[test]
fn broken_file_reports_every_problem_at_once() {
    let text = B707_320B_TOML
        .replace("wing_area_ft2 = 3010.0", "wing_area_ft2 = -3010.0")
        .replace(
            "from_mach = 0.845                  # eq 2-17: M ≥ 0.845\noffset = 0.014",
            "from_mach = 0.75\noffset = 0.014",
        )
        .replace(
            "elevator_te_up_max_deg = 25.0",
            "elevator_te_up_max_deg = -15.0",
        )
        .replace("count = 4 ", "count = 0 ");
    match JetTransport::from_toml(&text, "broken.toml") {
        Err(DataError::Invalid { report, .. }) => {
            let fields: Vec<&str> = report.problems().iter().map(|p| p.field.as_str()).collect();
            assert!(fields.contains(&"geometry.wing_area_ft2"), "{fields:?}");
            // The ordering error names the offending band and carries its line (issue 9 item 12).
            let order = report
                .problems()
                .iter()
                .find(|p| p.field == "aero.drag.cd_min_bands[3].from_mach")
                .unwrap_or_else(|| panic!("{fields:?}"));
            let line = text
                .lines()
                .position(|l| l.starts_with("from_mach = 0.75\n") || l == "from_mach = 0.75")
                .unwrap()
                + 1;
            assert_eq!(order.location, Some((line, 13)), "{order:?}");
            assert!(
                fields.contains(&"controls.elevator_te_up_max_deg"),
                "{fields:?}"
            );
            assert!(fields.contains(&"engines.count"), "{fields:?}");
        }
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn more_bands_than_the_model_holds_is_a_validation_error() {
    // Nine k(M) bands (the model holds at most MAX_BANDS = 8), edges strictly increasing.
    let extra: String = (1..=6)
        .map(|i| {
            format!(
                "[[aero.drag.k_bands]]\nfrom_mach = {:.2}\noffset = 0.063\nslope_per_mach = 0.8333\nref_mach = 0.845\n",
                0.85 + 0.01 * f64::from(i)
            )
        })
        .collect();
    let text = B707_320B_TOML.replace(
        "# ---------------------------------------------------------------- side force",
        &format!(
            "{extra}# ---------------------------------------------------------------- side force"
        ),
    );
    match JetTransport::from_toml(&text, "many.toml") {
        Err(DataError::Invalid { report, .. }) => {
            let p = report
                .problems()
                .iter()
                .find(|p| p.field == "aero.drag.k_bands")
                .unwrap_or_else(|| panic!("{:?}", report.problems()));
            assert_eq!(p.expected, "at most 8 values");
            assert_eq!(p.found, "9 values");
        }
        other => panic!("expected Invalid, got {other:?}"),
    }
}

#[test]
fn unknown_field_is_a_parse_error() {
    let text = B707_320B_TOML.replace("cd_gear = 0.0105", "cd_gear = 0.0105\ncd_gaer = 0.01");
    match JetTransport::from_toml(&text, "typo.toml") {
        Err(DataError::Parse { field, .. }) => assert!(
            field.contains("aero.drag") || field.contains("cd_gaer"),
            "{field}"
        ),
        other => panic!("expected Parse, got {other:?}"),
    }
}

#[test]
fn autopilot_gains_come_from_the_file() {
    let a = ac();
    assert!((a.autopilot.bank_limit_rad - 25.0 * DEG).abs() < 1e-9);
    assert!((a.autopilot.pitch_change_limit_rad - 5.0 * DEG).abs() < 1e-9);
    let text = B707_320B_TOML.replace("bank_limit_rad = 0.436332313", "bank_limit_rad = 2.0");
    match JetTransport::from_toml(&text, "b.toml") {
        Err(DataError::Invalid { report, .. }) => {
            assert!(report
                .problems()
                .iter()
                .any(|p| p.field == "autopilot.bank_limit_rad"));
        }
        other => panic!("expected a validation error, got {other:?}"),
    }
}

#[test]
fn bundled_envelope_is_the_navigation_programs_mimas_lines() {
    // The aircraft file carries the decoded words; the controller's fallback constant the
    // rounded words of spec §7.2. They describe the same lines to the rounding.
    let (a, l) = (ac().envelope, skyward_atmos::SpeedLimits::SEED000_LISTING);
    for h_ft in [0.0, 10_000.0, 25_000.0, 35_000.0] {
        let h = h_ft * FT;
        assert_abs(a.min_tas_m_s(h) / KT, l.min_tas_m_s(h) / KT, 0.05, "V_min");
        assert_abs(a.max_tas_m_s(h) / KT, l.max_tas_m_s(h) / KT, 0.05, "V_max");
    }
}
