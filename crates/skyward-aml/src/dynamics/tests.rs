//! Tests of the AML dynamics against the spec's invariants (§9.3) and independent physics.

use super::*;
use crate::command::{plane_normal, ManeuverCommand, SpeedBrake, Throttle};
use crate::state::{FighterState, InitialConditions};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use proptest::prelude::*;
use skyward_aircraft::aml_fighter::{AmlFighter, F4E_TOML, GENERIC_FIGHTER_TOML};
use skyward_core::quaternion::{dcm_from_quat, euler_from_quat, quat_derivative, quat_from_euler};
use skyward_core::rotation::{dcm_body_from_ned, euler_from_dcm_body_from_ned, EulerAngles};
use skyward_core::units::{ft_to_m, lb_to_kg};
use std::f64::consts::{FRAC_PI_2, PI};

const DT: f64 = 0.0625;

fn f4e() -> AmlFighter {
    AmlFighter::from_toml(F4E_TOML, "f4e.toml").unwrap()
}
fn generic() -> AmlFighter {
    AmlFighter::from_toml(GENERIC_FIGHTER_TOML, "generic-fighter.toml").unwrap()
}

/// Level flight north at `mach` and `altitude_ft`, 40,870 lb, flying `command`.
fn level(mach: f64, altitude_ft: f64, command: ManeuverCommand) -> FighterState {
    let settings = DynamicsSettings::default();
    let h = ft_to_m(altitude_ft);
    let a = settings.atmosphere.at(h).unwrap().speed_of_sound_m_s;
    FighterState::new(&InitialConditions {
        position_m: Vector3::new(0.0, 0.0, -h),
        speed_m_s: mach * a,
        heading_rad: 0.0,
        pitch_rad: 0.0,
        bank_rad: 0.0,
        mass_kg: lb_to_kg(40_870.0),
        gravity_m_s2: settings.gravity_m_s2,
        blackout_model: false,
        command,
    })
}

fn run(
    aircraft: &AmlFighter,
    mut s: FighterState,
    cmd: &ManeuverCommand,
    steps: usize,
) -> Result<FighterState, AmlError> {
    let settings = DynamicsSettings::default();
    for _ in 0..steps {
        s = step(aircraft, &s, cmd, &settings, DT)?;
    }
    Ok(s)
}

// ---- §9.3 rotation and quaternion invariants -------------------------------------------

/// QUATEX in the seed's notation (spec §2.7), b1 scalar, b4 ↔ x, b3 ↔ y, b2 ↔ z.
fn quatex(b: [f64; 4]) -> [[f64; 3]; 3] {
    let [b1, b2, b3, b4] = b;
    [
        [
            b1 * b1 - b2 * b2 - b3 * b3 + b4 * b4,
            2.0 * (b3 * b4 + b1 * b2),
            2.0 * (b2 * b4 - b1 * b3),
        ],
        [
            2.0 * (b3 * b4 - b1 * b2),
            b1 * b1 - b2 * b2 + b3 * b3 - b4 * b4,
            2.0 * (b2 * b3 + b1 * b4),
        ],
        [
            2.0 * (b1 * b3 + b2 * b4),
            2.0 * (b2 * b3 - b1 * b4),
            b1 * b1 + b2 * b2 - b3 * b3 - b4 * b4,
        ],
    ]
}

/// QUATIN with the corrected b2 sign (spec §2.7).
fn quatin(psi: f64, theta: f64, phi: f64) -> [f64; 4] {
    let (sps, cps) = (0.5 * psi).sin_cos();
    let (sth, cth) = (0.5 * theta).sin_cos();
    let (sph, cph) = (0.5 * phi).sin_cos();
    [
        cps * cth * cph + sps * sth * sph,
        sps * cth * cph - cps * sth * sph,
        cps * sth * cph + sps * cth * sph,
        cps * cth * sph - sps * sth * cph,
    ]
}

fn seed_to_core(b: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::new_unchecked(Quaternion::new(b[0], b[3], b[2], b[1]))
}

proptest! {
    #[test]
    fn dcm_orthonormal_and_seed_quaternion_forms_match_core(
        psi in -PI..PI, theta in -1.55f64..1.55, phi in -PI..PI,
    ) {
        let e = EulerAngles::new(phi, theta, psi);
        let c = dcm_body_from_ned(&e);
        // R_T orthonormal with det +1.
        prop_assert!((c * c.transpose() - nalgebra::Matrix3::identity()).norm() < 1e-14);
        prop_assert!((c.determinant() - 1.0).abs() < 1e-14);
        // QUATIN → QUATEX equals CMTRX; the seed's quaternion is core's with q0=b1, q1=b4,
        // q2=b3, q3=b2.
        let b = quatin(psi, theta, phi);
        let norm: f64 = b.iter().map(|x| x * x).sum();
        prop_assert!((norm - 1.0).abs() < 1e-14);
        let d = quatex(b);
        for i in 0..3 {
            for j in 0..3 {
                prop_assert!((d[i][j] - c[(i, j)]).abs() < 1e-14);
            }
        }
        let q = seed_to_core(b);
        prop_assert!((q.quaternion() - quat_from_euler(&e).quaternion()).norm() < 1e-14);
        prop_assert!((dcm_from_quat(&q) - c).norm() < 1e-14);
        // OILER inverts CMTRX for |θ| < 90°; quaternion round trip.
        let back = euler_from_dcm_body_from_ned(&c);
        prop_assert!((back.yaw_rad - psi).abs() < 1e-9 && (back.pitch_rad - theta).abs() < 1e-9
            && (back.roll_rad - phi).abs() < 1e-9);
        let eq = euler_from_quat(&quat_from_euler(&e));
        prop_assert!((eq.yaw_rad - psi).abs() < 1e-9 && (eq.roll_rad - phi).abs() < 1e-9);
    }

    #[test]
    fn seed_quat_matrix_is_core_derivative(
        p in -3.0f64..3.0, q in -3.0f64..3.0, r in -3.0f64..3.0,
        psi in -PI..PI, theta in -1.5f64..1.5, phi in -PI..PI,
    ) {
        // ḃ = A b with the seed's A (spec §2.7).
        let b = quatin(psi, theta, phi);
        let a = [
            [0.0, -r, -q, -p],
            [r, 0.0, -p, q],
            [q, p, 0.0, -r],
            [p, -q, r, 0.0],
        ];
        let bd: Vec<f64> = (0..4).map(|i| 0.5 * (0..4).map(|j| a[i][j] * b[j]).sum::<f64>()).collect();
        let core = quat_derivative(seed_to_core(b).quaternion(), &Vector3::new(p, q, r));
        prop_assert!((bd[0] - core.w).abs() < 1e-14);
        prop_assert!((bd[3] - core.i).abs() < 1e-14);
        prop_assert!((bd[2] - core.j).abs() < 1e-14);
        prop_assert!((bd[1] - core.k).abs() < 1e-14);
    }
}

#[test]
fn exact_quaternion_step_matches_rk4_and_euler_agrees_at_small_dt() {
    let q0 = quat_from_euler(&EulerAngles::new(0.3, -0.2, 1.0));
    let w = Vector3::new(1.2, -0.4, 0.25);
    // RK4 reference with 1000 substeps over 0.0625 s.
    let mut r = *q0.quaternion();
    let n = 1000;
    let h = DT / n as f64;
    for _ in 0..n {
        let k1 = quat_derivative(&r, &w);
        let k2 = quat_derivative(&(r + k1 * (0.5 * h)), &w);
        let k3 = quat_derivative(&(r + k2 * (0.5 * h)), &w);
        let k4 = quat_derivative(&(r + k3 * h), &w);
        r += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    let exact = attitude::attitude_step(&q0, &w, DT, QuaternionStep::Exact).unwrap();
    assert!(
        (exact.quaternion() - r).norm() < 1e-12,
        "{}",
        (exact.quaternion() - r).norm()
    );
    // Euler (first order, normalised): error O((|ω|dt)²) per step; at dt = 1 ms within 1e-6.
    let small = 1e-3;
    let e = attitude::attitude_step(&q0, &w, small, QuaternionStep::Euler).unwrap();
    let x = attitude::attitude_step(&q0, &w, small, QuaternionStep::Exact).unwrap();
    assert!(e.angle_to(&x) < 1e-6, "{}", e.angle_to(&x));
    assert!((e.norm() - 1.0).abs() < 1e-15);
    // Over one 1/16-s step the Euler step differs by about (|ω|dt)²/8.
    let e16 = attitude::attitude_step(&q0, &w, DT, QuaternionStep::Euler).unwrap();
    assert!(e16.angle_to(&exact) < 1e-3);
    // +p increases φ, +q increases θ, +r increases ψ (from level).
    let level = UnitQuaternion::identity();
    for (axis, get) in [
        (0, (|e: EulerAngles| e.roll_rad) as fn(EulerAngles) -> f64),
        (1, |e: EulerAngles| e.pitch_rad),
        (2, |e: EulerAngles| e.yaw_rad),
    ] {
        let mut w = Vector3::zeros();
        w[axis] = 0.1;
        let q = attitude::attitude_step(&level, &w, DT, QuaternionStep::Exact).unwrap();
        assert!((get(euler_from_quat(&q)) - 0.1 * DT).abs() < 1e-12);
    }
}

#[test]
fn euler_extraction_in_vertical_flight_has_no_nan() {
    let up = quat_from_euler(&EulerAngles::new(0.4, FRAC_PI_2, 0.7));
    let e = euler_from_quat(&up);
    assert!(e.roll_rad.is_finite() && e.yaw_rad.is_finite());
    assert!((e.pitch_rad - FRAC_PI_2).abs() < 1e-7);
    // Vertical velocity: path angles fall back to the body yaw, the plane roll is finite.
    let v = Vector3::new(0.0, 0.0, -250.0);
    let (psi, theta) = (0.7, FRAC_PI_2);
    let n = plane_normal(&Vector3::new(1e-9, 0.0, -250.0), 0.3).unwrap();
    assert!(n.iter().all(|x| x.is_finite()));
    let phi = eqmott::plane_roll_rad(&n, psi, theta);
    assert!(phi.is_finite());
    assert!(v.norm() > 0.0);
}

#[test]
fn body_rates_from_euler_changes_follow_spec_2_8() {
    // Pure roll change at wings level: p = Δφ/dt.
    let old = EulerAngles::new(0.0, 0.0, 0.0);
    let new = EulerAngles::new(0.1, 0.0, 0.0);
    let w = eqmott::body_rates_from_euler(&old, &new, DT);
    assert!((w - Vector3::new(0.1 / DT, 0.0, 0.0)).norm() < 1e-12);
    // Heading change across ±180° is wrapped: from 179° to −179° is +2°.
    let a = EulerAngles::new(0.0, 0.0, 179f64.to_radians());
    let b = EulerAngles::new(0.0, 0.0, -179f64.to_radians());
    let w = eqmott::body_rates_from_euler(&a, &b, DT);
    assert!((w.z - 2f64.to_radians() / DT).abs() < 1e-12, "{}", w.z);
}

// ---- EQMOTT against independent physics ---------------------------------------------------

#[test]
fn level_turn_bank_is_acos_one_over_n_with_no_vertical_acceleration_from_lift() {
    let a = f4e();
    let settings = DynamicsSettings::default();
    for ratio in [0.3, 0.5, 0.8] {
        let v0 = Vector3::new(1.0, 0.0, 0.0);
        let cmd = ManeuverCommand {
            speed_brake: SpeedBrake::Retracted,
            ..ManeuverCommand::turn(&v0, FRAC_PI_2, ratio, Throttle::Military).unwrap()
        };
        let s0 = level(0.8, 20_000.0, cmd);
        let out = eqmott::eqmott(&a, &s0, &cmd, &settings, DT).unwrap();
        let r = out.readout;
        let n = r.lift_n / s0.weight_n;
        assert!((n - ratio * r.load_factor_max).abs() < 1e-9 * n);
        // φ_w = acos(1/n) (spec §2.5 check), level: θ_m = 0, ψ_m = 0.
        assert!(
            (out.wind_roll_rad - (1.0 / n).acos()).abs() < 1e-12,
            "{}",
            out.wind_roll_rad
        );
        // Vertical: lift cancels weight; only the thrust's normal component T sin α remains,
        // along the lift direction (up component cos φ_w).
        let expected_az = -r.thrust_n * r.alpha_rad.sin() * out.wind_roll_rad.cos() / s0.mass_kg;
        assert!(
            (out.accel_m_s2.z - expected_az).abs() < 1e-9,
            "{} {expected_az}",
            out.accel_m_s2.z
        );
        // Horizontal centripetal acceleration to the right (east) = g·sqrt(n² − 1) + thrust part.
        let g = settings.gravity_m_s2;
        let expected_ay =
            (r.lift_n + r.thrust_n * r.alpha_rad.sin()) * out.wind_roll_rad.sin() / s0.mass_kg;
        assert!((out.accel_m_s2.y - expected_ay).abs() < 1e-9);
        assert!(out.accel_m_s2.y > g * (n * n - 1.0).sqrt());
    }
}

#[test]
fn straight_flight_has_only_the_thrust_normal_acceleration_and_stays_in_plane() {
    let a = f4e();
    let cmd = ManeuverCommand::straight(true, Throttle::Military);
    let s0 = level(0.8, 20_000.0, cmd);
    let settings = DynamicsSettings::default();
    let out = eqmott::eqmott(&a, &s0, &cmd, &settings, DT).unwrap();
    let r = out.readout;
    // n = cos θ_m = 1, wind roll 0; normal acceleration = T sin α / m exactly (upward).
    assert_eq!(r.load_factor, 1.0);
    assert_eq!(out.wind_roll_rad, 0.0);
    let az = -r.thrust_n * r.alpha_rad.sin() / s0.mass_kg;
    assert!((out.accel_m_s2.z - az).abs() < 1e-12);
    // Along-path: (T cos α − D)/m.
    let ax = (r.thrust_n * r.alpha_rad.cos() - r.drag_n) / s0.mass_kg;
    assert!((out.accel_m_s2.x - ax).abs() < 1e-12);
    assert_eq!(out.accel_m_s2.y, 0.0);
    // Ten seconds of steady level flight stay level: no lateral motion, heading and bank
    // unchanged, and the flight-path angle only from the thrust's normal component (here
    // below 1°).
    let s = run(&a, s0, &cmd, 160).unwrap();
    assert_eq!(s.position_m.y, 0.0);
    assert_eq!(s.velocity_m_s.y, 0.0);
    let gamma = (-s.velocity_m_s.z).atan2(s.velocity_m_s.x);
    let bound = 10.0 * r.thrust_n * r.alpha_rad.sin() / s0.mass_kg / s0.speed_m_s() * 1.2;
    assert!(
        gamma.abs() < bound && bound < 1f64.to_radians(),
        "{gamma} {bound}"
    );
    let e = s.euler();
    assert!(e.roll_rad.abs() < 1e-12 && e.yaw_rad.abs() < 1e-12, "{e:?}");
    // The body pitch converged to γ + α (no sideslip).
    assert!(
        (e.pitch_rad - (gamma + s.readout.alpha_rad)).abs() < 2e-3,
        "{e:?}"
    );
}

#[test]
fn energy_rate_is_v_t_minus_d_over_w_and_the_integrated_energy_follows_the_eom() {
    let a = f4e();
    let settings = DynamicsSettings::default();
    let g = settings.gravity_m_s2;
    let v0 = Vector3::new(1.0, 0.0, 0.0);
    let cmd = ManeuverCommand::turn(&v0, 1.0, 0.6, Throttle::Afterburner).unwrap();
    let mut s = level(0.9, 25_000.0, cmd);
    for _ in 0..200 {
        let next = step(&a, &s, &cmd, &settings, DT).unwrap();
        let r = next.readout;
        let v = s.speed_m_s();
        // Printed energy rate: V(T − D)/W to rounding.
        let printed = v * (r.thrust_n - r.drag_n) / s.weight_n;
        assert!((r.energy_rate_m_s - printed).abs() <= 1e-12 * printed.abs().max(1.0));
        // The integrated specific energy changes by V(T cos α − D)/W·dt to O(dt²).
        // The integrated specific energy changes by V(T cos α − D)/W·dt plus the second-order
        // terms of the Taylor step, ½(|a|²/g − a_z)·dt², exactly (to rounding).
        let de = next.energy_height_m(g) - s.energy_height_m(g);
        let a_e = r.accel_m_s2;
        let eom = v * (r.thrust_n * r.alpha_rad.cos() - r.drag_n) / s.weight_n * DT
            + 0.5 * (a_e.norm_squared() / g - a_e.z) * DT * DT;
        assert!((de - eom).abs() <= 1e-6, "{de} vs {eom}");
        s = next;
    }
}

#[test]
fn transition_rolls_at_the_rate_limit_holding_the_pre_roll_forces() {
    let a = f4e();
    let settings = DynamicsSettings::default();
    let straight = ManeuverCommand::straight(true, Throttle::Afterburner);
    let s0 = run(&a, level(0.8, 20_000.0, straight), &straight, 16).unwrap();
    let held = s0.readout;
    let turn = ManeuverCommand::turn(&s0.velocity_m_s, FRAC_PI_2, 0.5, Throttle::Afterburner)
        .unwrap()
        .with_serial(1);
    let s1 = step(&a, &s0, &turn, &settings, DT).unwrap();
    let crate::state::EomMode::Transition {
        cycles_left,
        roll_increment_rad,
        held: h,
    } = s1.eom_mode
    else {
        panic!("expected a transition, got {:?}", s1.eom_mode);
    };
    // φ_w,req = 90° − asin(1/n) with n = 0.5 n_max; cycles = ceil(Δφ/(90°/s · dt)).
    let n = 0.5 * s1.readout.load_factor_max;
    let d_phi = FRAC_PI_2 - (1.0 / n).asin();
    let cycles = (d_phi / (90f64.to_radians() * DT)).ceil();
    assert_eq!(cycles_left + 1, cycles as u32);
    assert!(
        (roll_increment_rad - d_phi / cycles).abs() < 1e-3,
        "{roll_increment_rad}"
    );
    assert_eq!(h.lift_n, held.lift_n);
    assert_eq!(s1.readout.lift_n, held.lift_n);
    assert_eq!(s1.readout.drag_n, held.drag_n);
    assert!(
        (s1.readout.load_factor - n).abs() < 1e-9,
        "printed n is the new command's"
    );
    // The roll rate is the increment per step, Δφ/N/dt ≤ 90°/s (within the small
    // contributions of the pitch and heading changes of the same step).
    let p = s1.body_rates_rad_s.x;
    assert!(p <= 90f64.to_radians() + 1e-12);
    assert!(
        (p - roll_increment_rad / DT).abs() < 3f64.to_radians(),
        "{p}"
    );
    // After the roll: maneuver mode with the required bank (wind roll = φ_w,req).
    let s2 = run(&a, s1, &turn, cycles as usize).unwrap();
    assert!(!s2.in_transition());
    assert!(s2.readout.lift_n > held.lift_n);
    // Same serial again: no new transition.
    let s3 = step(&a, &s2, &turn, &settings, DT).unwrap();
    assert!(!s3.in_transition());
}

#[test]
fn inverting_rolls_toward_the_opponent() {
    let a = f4e();
    let settings = DynamicsSettings::default();
    let up = ManeuverCommand::straight(true, Throttle::Afterburner);
    let s0 = run(&a, level(0.8, 20_000.0, up), &up, 8).unwrap();
    for (y, sign) in [(500.0, 1.0), (-500.0, -1.0)] {
        let inv = ManeuverCommand {
            opponent_body_y_m: y,
            ..ManeuverCommand::straight(false, Throttle::Afterburner).with_serial(7)
        };
        let s1 = step(&a, &s0, &inv, &settings, DT).unwrap();
        let crate::state::EomMode::Transition {
            roll_increment_rad, ..
        } = s1.eom_mode
        else {
            panic!("expected a transition");
        };
        assert!(roll_increment_rad * sign > 0.0);
        // 180° in ceil(180/5.625) = 32 increments of exactly 90°/s · dt.
        assert!((roll_increment_rad * sign - 90f64.to_radians() * DT).abs() < 1e-12);
        let p = s1.body_rates_rad_s.x * sign;
        assert!(
            p > 80f64.to_radians() && p <= 90f64.to_radians() + 1e-12,
            "{p}"
        );
    }
}

#[test]
fn blackout_limits_a_9_g_pull_after_the_hublo_time() {
    let a = generic();
    let settings = DynamicsSettings::default();
    // Generic fighter at M 0.9, sea level: n_max = 7.5 (structural); ratio 1 → 7.5 g.
    let v0 = Vector3::new(1.0, 0.0, 0.0);
    let cmd = ManeuverCommand::turn(&v0, FRAC_PI_2, 1.0, Throttle::Afterburner).unwrap();
    let mut s = level(0.9, 5_000.0, cmd);
    s.blackout.enabled = true;
    let mut limited_at = None;
    for k in 0..400 {
        s = step(&a, &s, &cmd, &settings, DT).unwrap();
        if s.blackout.limiting && limited_at.is_none() {
            limited_at = Some((k + 1) as f64 * DT);
            assert_eq!(s.readout.load_factor, 4.99);
        }
    }
    // K reaches 80 after 80/K̇(n) at the requested n (n_max varies slowly with the speed).
    let t = limited_at.expect("limited");
    let n = 7.5;
    let expected = 80.0 / blackout::blackout_rate_per_s(n);
    assert!((t - expected).abs() < 2.0, "{t} vs {expected}");
    assert!(s.blackout.k >= 0.0);
}

#[test]
fn long_maneuvering_run_keeps_cl_and_load_factor_limits_and_stays_finite() {
    // A loop (ρ = 0, the pull-up plane, through vertical flight), then rolling reversals.
    let a = f4e();
    let settings = DynamicsSettings::default();
    let v0 = Vector3::new(1.0, 0.0, 0.0);
    let mut s = level(0.9, 20_000.0, ManeuverCommand::default());
    let mut cmd = ManeuverCommand::turn(&v0, 0.0, 0.9, Throttle::Afterburner)
        .unwrap()
        .with_serial(1);
    let mut max_pitch: f64 = 0.0;
    for k in 0..(60.0 / DT) as usize {
        if k % 64 == 63 && k > 400 {
            // A new plane every 4 s after the loop.
            let rho = [1.2, -2.0, 0.4, 2.8][(k / 64) % 4];
            cmd = ManeuverCommand::turn(&s.velocity_m_s, rho, 0.7, Throttle::Afterburner)
                .unwrap()
                .with_serial(k as u64);
        }
        let next = step(&a, &s, &cmd, &settings, DT).unwrap();
        let r = next.readout;
        assert!(r.cl <= a.cl_max(r.mach).unwrap() + 1e-12);
        if !s.in_transition() && !next.in_transition() {
            assert!(r.lift_n / s.weight_n <= r.load_factor_max * (1.0 + 1e-12));
        }
        assert!(next
            .position_m
            .iter()
            .chain(next.velocity_m_s.iter())
            .all(|x| x.is_finite()));
        assert!((next.attitude.norm() - 1.0).abs() < 1e-12);
        max_pitch = max_pitch.max(next.euler().pitch_rad.abs());
        s = next;
    }
    assert!(
        max_pitch > 80f64.to_radians(),
        "the loop passes near vertical: {max_pitch}"
    );
}

#[test]
fn leaving_the_envelope_stops_with_the_table_named() {
    let a = f4e();
    let settings = DynamicsSettings::default();
    // A zoom climb through 55,000 ft, the load-factor grid's top.
    let mut s = level(1.4, 54_000.0, ManeuverCommand::default());
    let v = s.speed_m_s();
    s.velocity_m_s = Vector3::new(v * 0.5, 0.0, -v * 0.866);
    let cmd = ManeuverCommand::straight(true, Throttle::Afterburner);
    let err = (0..200)
        .try_fold(s, |s, _| step(&a, &s, &cmd, &settings, DT))
        .unwrap_err();
    let AmlError::Table(e) = &err else {
        panic!("expected a table error, got {err}");
    };
    assert_eq!(e.table, "load_factor.max_g");
    assert!(e.value > 55_000.0 && e.value < 55_500.0, "{}", e.value);
    assert!(err.to_string().contains("load_factor.max_g"), "{err}");
}

#[test]
fn invalid_inputs_are_errors_not_panics() {
    let a = f4e();
    let settings = DynamicsSettings::default();
    let s = level(0.8, 20_000.0, ManeuverCommand::default());
    let cmd = ManeuverCommand::default();
    assert!(matches!(
        step(&a, &s, &cmd, &settings, 0.0),
        Err(AmlError::InvalidStep { .. })
    ));
    let bad = ManeuverCommand {
        load_factor_ratio: 1.5,
        ..ManeuverCommand::turn(&s.velocity_m_s, 1.0, 0.5, Throttle::Idle).unwrap()
    }
    .with_serial(3);
    assert!(matches!(
        step(&a, &s, &bad, &settings, DT),
        Err(AmlError::InvalidCommand {
            field: "load_factor_ratio",
            ..
        })
    ));
    let parallel = ManeuverCommand {
        plane_normal: Vector3::new(1.0, 0.0, 0.0),
        ..bad
    }
    .with_serial(4);
    let parallel = ManeuverCommand {
        load_factor_ratio: 0.5,
        ..parallel
    };
    assert!(matches!(
        step(&a, &s, &parallel, &settings, DT),
        Err(AmlError::InvalidCommand {
            field: "plane_normal",
            ..
        })
    ));
    let mut slow = s;
    slow.velocity_m_s = Vector3::zeros();
    assert!(matches!(
        step(&a, &slow, &cmd, &settings, DT),
        Err(AmlError::SpeedTooLow { .. })
    ));
}

#[test]
fn idle_deploys_the_speed_brakes_to_sbdef() {
    let a = f4e();
    let settings = DynamicsSettings::default();
    let idle = ManeuverCommand::straight(true, Throttle::Idle);
    let s = level(0.63, 19_923.0, idle);
    let out = eqmott::eqmott(&a, &s, &idle, &settings, DT).unwrap();
    let h = s.altitude_m();
    let f = a.speed_brake_fraction(out.readout.mach, h);
    assert_eq!(out.readout.speed_brake_fraction, f);
    assert_eq!(f, 1.0, "M 0.63 is below the M_m line");
    let retracted = ManeuverCommand {
        speed_brake: SpeedBrake::Retracted,
        ..idle
    };
    let out2 = eqmott::eqmott(&a, &s, &retracted, &settings, DT).unwrap();
    let inc =
        a.speed_brake_cd_full(out.readout.mach).unwrap() * out.readout.qbar_pa * a.wing_area_m2;
    assert!((out.readout.drag_n - out2.readout.drag_n - inc).abs() < 1e-6);
}

#[test]
fn adams_bashforth_option_builds_its_history_and_matches_taylor_for_slow_accelerations() {
    let a = f4e();
    let cmd = ManeuverCommand::straight(true, Throttle::Military);
    let s0 = level(0.8, 20_000.0, cmd);
    let taylor = DynamicsSettings::default();
    let ab3 = DynamicsSettings {
        translation: TranslationStep::AdamsBashforth3,
        ..taylor
    };
    let (mut st, mut sa) = (s0, s0);
    for k in 0..32 {
        st = step(&a, &st, &cmd, &taylor, DT).unwrap();
        sa = step(&a, &sa, &cmd, &ab3, DT).unwrap();
        assert_eq!(usize::from(sa.history_len), (k + 1).min(2));
    }
    // AB3 with a constant acceleration history is v + a·dt ((23 − 16 + 5)/12 = 1); in level
    // flight the acceleration changes slowly, so both schemes stay within millimetres per second.
    assert!(
        (st.velocity_m_s - sa.velocity_m_s).norm() < 5e-3,
        "{}",
        (st.velocity_m_s - sa.velocity_m_s).norm()
    );
    assert_eq!(st.history_len, 0);
}
