//! EQMOTT, the maneuver-plane point-mass-with-attitude equations of motion (spec aml-combat
//! §4.3, §2.4–§2.6, §2.8), with the spec's corrections of the seed's typos.
//!
//! ```text
//! A  every call:  M, q̄; n_max(M,H), T(throttle); n = ratio·n_max | ±cos θ_m; HUBLO;
//!                 L = nW, C_L = L/(q̄S) → AERF4 (C_L ≤ C_Lmax, α, C_D) → L, D
//! B  new command: a_n; φ_w,req = φ_m + φ_s; Δφ = wrap(φ_w,req − φ_w) (180°: canopy toward the
//!                 opponent); N = ceil(|Δφ|/(p_max dt)); hold the pre-roll L, α, D, T
//! C  transition:  φ_w += Δφ/N for N cycles with L, α, D, T held
//! D  maneuver:    ψ_m, θ_m from v_e; φ_m from a_n; φ_s = −asin(m g d̄23 / L); φ_w = φ_m + φ_s
//! then            D_w = R_T(ψ_m, θ_m, φ_w); D = Ry(α)·D_w → required Euler (ψ, θ, φ)
//!                 F_w = (T cos α − D, 0, −L − T sin α); a_e = D_wᵀ F_w / m + (0, 0, g)
//!                 (p, q, r) from the Euler-angle changes over dt at the mid-step angles
//! ```

use nalgebra::{Matrix3, Vector3};
use skyward_aircraft::aml_fighter::AmlFighter;
use skyward_core::fastmath;
use skyward_core::rotation::{euler_from_dcm_body_from_ned, wrap_pi, EulerAngles};

use super::blackout::hublo;
use super::DynamicsSettings;
use crate::command::{ManeuverCommand, ManeuverKind, SpeedBrake, Throttle};
use crate::error::AmlError;
use crate::state::{EomMode, FighterState, HeldForces, StepReadout};

/// Smallest speed the equations accept, m/s.
pub const MIN_SPEED_M_S: f64 = 1.0;
/// A bank change within this of 180° rolls toward the opponent (spec §4.3 B.3 proposal: 0.5°).
pub const HALF_TURN_TOLERANCE_RAD: f64 = 0.5 * std::f64::consts::PI / 180.0;
/// Below V_h < this · V the path is vertical and ψ_m is the body yaw (spec §2.4 proposal).
const VERTICAL_RATIO: f64 = 1e-6;

/// What EQMOTT returns for one step: the new mode and command, the accelerations and the
/// required body rates, and the readout.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EomOutput {
    /// Installed command after this call (new normal re-orthogonalised).
    pub command: ManeuverCommand,
    /// Mode for the next call.
    pub eom_mode: EomMode,
    /// Wind roll φ_w of this step, rad.
    pub wind_roll_rad: f64,
    /// Blackout state after the step.
    pub blackout: crate::state::Blackout,
    /// Inertial acceleration, earth axes, m/s².
    pub accel_m_s2: Vector3<f64>,
    /// Required body rates before FILTRT, rad/s.
    pub rates_required_rad_s: Vector3<f64>,
    /// Figure 11 quantities.
    pub readout: StepReadout,
}

/// Sine and cosine of an angle, kept as a pair so frames are built from vector components
/// without trigonometric calls (the step's hot path).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SinCos {
    /// sin of the angle.
    pub sin: f64,
    /// cos of the angle.
    pub cos: f64,
}

impl SinCos {
    /// Of `angle_rad` (core's fast kernels).
    #[inline]
    pub fn of(angle_rad: f64) -> Self {
        let (sin, cos) = fastmath::sin_cos(angle_rad);
        Self { sin, cos }
    }
    /// The angle, rad, in (−π, π].
    #[inline]
    pub fn angle(self) -> f64 {
        fastmath::atan2(self.sin, self.cos)
    }
    /// Of the sum of two angles.
    #[inline]
    pub fn plus(self, b: Self) -> Self {
        Self {
            sin: self.sin * b.cos + self.cos * b.sin,
            cos: self.cos * b.cos - self.sin * b.sin,
        }
    }
}

/// Path angles ψ_m, θ_m of the velocity (spec §2.4) as sine/cosine pairs:
/// cos ψ = ẋ/V_h, sin ψ = ẏ/V_h, cos θ = V_h/V, sin θ = −ż/V; ψ_m falls back to
/// `yaw_fallback` in vertical flight (V_h < 1e-6·V, spec §2.4 proposal).
#[inline]
pub fn path_angles(v: &Vector3<f64>, speed: f64, yaw_fallback: SinCos) -> (SinCos, SinCos) {
    let vh = (v.x * v.x + v.y * v.y).sqrt();
    let psi = if vh > VERTICAL_RATIO * speed {
        SinCos {
            sin: v.y / vh,
            cos: v.x / vh,
        }
    } else {
        yaw_fallback
    };
    (
        psi,
        SinCos {
            sin: -v.z / speed,
            cos: vh / speed,
        },
    )
}

/// Maneuver-plane roll φ_m of the plane with unit normal `a_n` for a velocity at ψ_m, θ_m
/// (spec §2.4 converse): a_n = cos φ_m·y'_m + sin φ_m·z'_m, so
/// (sin φ_m, cos φ_m) = (a_n·z'_m, a_n·y'_m) with y'_m = (−sin ψ, cos ψ, 0) and
/// z'_m = (sin θ cos ψ, sin θ sin ψ, cos θ). This is the spec's
/// `atan2(a_n3, cos θ_m (a_n2 cos ψ_m − a_n1 sin ψ_m))` with both arguments divided by
/// cos θ_m > 0, which keeps it defined in vertical flight. Normalised against rounding.
#[inline]
pub fn plane_roll(a_n: &Vector3<f64>, psi: SinCos, theta: SinCos) -> SinCos {
    let along_y = -a_n.x * psi.sin + a_n.y * psi.cos;
    let along_z = theta.sin * (a_n.x * psi.cos + a_n.y * psi.sin) + a_n.z * theta.cos;
    let r = (along_y * along_y + along_z * along_z).sqrt();
    if r > 0.0 {
        SinCos {
            sin: along_z / r,
            cos: along_y / r,
        }
    } else {
        SinCos { sin: 0.0, cos: 1.0 }
    }
}

/// [`plane_roll`] as an angle, rad.
pub fn plane_roll_rad(a_n: &Vector3<f64>, psi_m: f64, theta_m: f64) -> f64 {
    plane_roll(a_n, SinCos::of(psi_m), SinCos::of(theta_m)).angle()
}

/// Wind-axes roll that holds the plane: φ_w = φ_m + φ_s with
/// φ_s = −asin(m g sin φ_m cos θ_m / L) (spec §2.5, corrected parenthesis), the argument
/// clamped to ±1 (the aircraft cannot hold the plane and drifts out of it). `weight_n` = m g.
#[inline]
pub fn wind_roll(phi_m: SinCos, theta: SinCos, weight_n: f64, lift_n: f64) -> SinCos {
    let d23 = phi_m.sin * theta.cos;
    let arg = if lift_n != 0.0 {
        (weight_n * d23 / lift_n).clamp(-1.0, 1.0)
    } else {
        0.0
    };
    let phi_s = SinCos {
        sin: -arg,
        cos: (1.0 - arg * arg).sqrt(),
    };
    phi_m.plus(phi_s)
}

/// [`wind_roll`] with angles, rad.
pub fn wind_roll_rad(phi_m: f64, theta_m: f64, weight_n: f64, lift_n: f64) -> f64 {
    wind_roll(SinCos::of(phi_m), SinCos::of(theta_m), weight_n, lift_n).angle()
}

/// R_T(ψ, θ, φ) of spec §2.2 from sine/cosine pairs: core's
/// [`skyward_core::rotation::dcm_body_from_ned_sin_cos`].
#[inline]
pub fn dcm_3_2_1(psi: SinCos, theta: SinCos, phi: SinCos) -> Matrix3<f64> {
    skyward_core::rotation::dcm_body_from_ned_sin_cos(
        [psi.sin, psi.cos],
        [theta.sin, theta.cos],
        [phi.sin, phi.cos],
    )
}

/// Body-from-earth DCM D = Ry(α)·D_w (spec §2.6).
#[inline]
pub fn body_dcm(w: &Matrix3<f64>, alpha: SinCos) -> Matrix3<f64> {
    let (sa, ca) = (alpha.sin, alpha.cos);
    Matrix3::new(
        w[(0, 0)] * ca - w[(2, 0)] * sa,
        w[(0, 1)] * ca - w[(2, 1)] * sa,
        w[(0, 2)] * ca - w[(2, 2)] * sa,
        w[(1, 0)],
        w[(1, 1)],
        w[(1, 2)],
        w[(0, 0)] * sa + w[(2, 0)] * ca,
        w[(0, 1)] * sa + w[(2, 1)] * ca,
        w[(0, 2)] * sa + w[(2, 2)] * ca,
    )
}

/// Body rates from Euler-angle changes over `dt_s` at the mid-step angles (spec §2.8, with the
/// proposal's wrapping of Δψ and Δφ).
#[inline]
pub fn body_rates_from_euler(old: &EulerAngles, new: &EulerAngles, dt_s: f64) -> Vector3<f64> {
    let d_psi = wrap_pi(new.yaw_rad - old.yaw_rad);
    let d_theta = new.pitch_rad - old.pitch_rad;
    let d_phi = wrap_pi(new.roll_rad - old.roll_rad);
    let theta_mid = old.pitch_rad + 0.5 * d_theta;
    let phi_mid = old.roll_rad + 0.5 * d_phi;
    let (s_th, c_th) = fastmath::sin_cos(theta_mid);
    let (s_ph, c_ph) = fastmath::sin_cos(phi_mid);
    let (psi_dot, theta_dot, phi_dot) = (d_psi / dt_s, d_theta / dt_s, d_phi / dt_s);
    Vector3::new(
        phi_dot - psi_dot * s_th,
        theta_dot * c_ph + psi_dot * s_ph * c_th,
        psi_dot * c_ph * c_th - theta_dot * s_ph,
    )
}

/// Lift, α, drag, thrust and the readout values of part A for load factor `n`.
struct PartA {
    lift_n: f64,
    alpha_rad: f64,
    drag_n: f64,
    thrust_n: f64,
    cl: f64,
    cl_max: f64,
    flap_fraction: f64,
    speed_brake_fraction: f64,
}

/// One EQMOTT call for `state` flying `cmd` (installed first if its serial is new).
///
/// # Errors
/// Atmosphere or table lookups outside their envelope, speed below [`MIN_SPEED_M_S`], an
/// invalid command, a failed sanity check.
pub fn eqmott(
    aircraft: &AmlFighter,
    state: &FighterState,
    cmd: &ManeuverCommand,
    settings: &DynamicsSettings,
    dt_s: f64,
) -> Result<EomOutput, AmlError> {
    let t = state.time_s;
    let v_e = state.velocity_m_s;
    let speed = v_e.norm();
    if speed.is_nan() || speed < MIN_SPEED_M_S {
        return Err(AmlError::SpeedTooLow {
            speed_m_s: speed,
            min_m_s: MIN_SPEED_M_S,
            time_s: t,
        });
    }
    let altitude_m = state.altitude_m();
    let air = settings.atmosphere.at(altitude_m)?;
    let mach = speed / air.speed_of_sound_m_s;
    let qbar = 0.5 * air.density_kg_m3 * speed * speed;
    let qs = qbar * aircraft.wing_area_m2;
    let weight = state.weight_n;
    let actual = state.euler();
    let vh = (v_e.x * v_e.x + v_e.y * v_e.y).sqrt();
    let yaw_fallback = if vh > VERTICAL_RATIO * speed {
        SinCos { sin: 0.0, cos: 1.0 } // unused
    } else {
        SinCos::of(actual.yaw_rad)
    };
    let (psi_m, theta_m) = path_angles(&v_e, speed, yaw_fallback);

    // B: a new command replaces the installed one.
    let new_command = cmd.serial != state.command.serial;
    let mut command = if new_command { *cmd } else { state.command };
    command.throttle = cmd.throttle;
    command.speed_brake = cmd.speed_brake;
    command.load_factor_ratio = cmd.load_factor_ratio;
    if command.kind == ManeuverKind::Turn {
        check_turn(&command)?;
        // Re-orthogonalise a_n against the velocity (spec §4.3 proposal).
        let u = v_e / speed;
        let a = command.plane_normal - u * command.plane_normal.dot(&u);
        let norm = a.norm();
        if norm.is_nan() || norm <= 1e-9 {
            return Err(AmlError::InvalidCommand {
                field: "plane_normal",
                value: norm,
                expected: "a unit vector not parallel to the velocity",
            });
        }
        command.plane_normal = a / norm;
    }

    // A: commanded load factor, HUBLO, lift, drag, thrust.
    let n_max = aircraft.load_factor_max(mach, altitude_m)?;
    let phi_m = match command.kind {
        ManeuverKind::Turn => plane_roll(&command.plane_normal, psi_m, theta_m),
        ManeuverKind::StraightUpright => SinCos { sin: 0.0, cos: 1.0 },
        ManeuverKind::StraightInverted => SinCos {
            sin: 0.0,
            cos: -1.0,
        },
    };
    let n_requested = match command.kind {
        ManeuverKind::Turn => command.load_factor_ratio * n_max,
        ManeuverKind::StraightUpright => theta_m.cos,
        ManeuverKind::StraightInverted => -theta_m.cos,
    };
    let mut blackout = state.blackout;
    let n = if blackout.enabled {
        let s = hublo(
            n_requested,
            blackout.k,
            blackout.limiting,
            settings.blackout_hysteresis,
            dt_s,
        );
        blackout.k = s.k;
        blackout.limiting = s.limiting;
        s.load_factor
    } else {
        n_requested
    };
    let fresh = part_a(aircraft, &command, n, weight, qs, mach, altitude_m)?;

    // B/C/D: mode and wind roll.
    let mut eom_mode = state.eom_mode;
    if new_command {
        let phi_w_req = match command.kind {
            ManeuverKind::Turn => wind_roll(phi_m, theta_m, weight, fresh.lift_n).angle(),
            ManeuverKind::StraightUpright => 0.0,
            ManeuverKind::StraightInverted => std::f64::consts::PI,
        };
        let mut d_phi = wrap_pi(phi_w_req - state.wind_roll_rad);
        if (d_phi.abs() - std::f64::consts::PI).abs() <= HALF_TURN_TOLERANCE_RAD {
            // Canopy toward the opponent: roll right (p > 0) if it is right of the nose.
            d_phi = if command.opponent_body_y_m > 0.0 {
                d_phi.abs()
            } else {
                -d_phi.abs()
            };
        }
        let per_cycle = aircraft.rates.p_max_rad_s * dt_s;
        let cycles = (d_phi.abs() / per_cycle).ceil();
        eom_mode = if cycles >= 1.0 {
            // Hold the pre-roll values (spec §9.1: the rolling attacker prints the pre-roll
            // L, D, α); at the very first step there are none, so the new ones are held.
            let r = &state.readout;
            let held = if r.qbar_pa > 0.0 {
                HeldForces {
                    lift_n: r.lift_n,
                    alpha_rad: r.alpha_rad,
                    drag_n: r.drag_n,
                    thrust_n: r.thrust_n,
                }
            } else {
                HeldForces {
                    lift_n: fresh.lift_n,
                    alpha_rad: fresh.alpha_rad,
                    drag_n: fresh.drag_n,
                    thrust_n: fresh.thrust_n,
                }
            };
            EomMode::Transition {
                cycles_left: cycles as u32,
                roll_increment_rad: d_phi / cycles,
                held,
            }
        } else {
            EomMode::Maneuver
        };
    }

    let (wind_roll, forces, next_mode) = match eom_mode {
        EomMode::Transition {
            cycles_left,
            roll_increment_rad,
            held,
        } => {
            let phi_w = SinCos::of(wrap_pi(state.wind_roll_rad + roll_increment_rad));
            let next = if cycles_left > 1 {
                EomMode::Transition {
                    cycles_left: cycles_left - 1,
                    roll_increment_rad,
                    held,
                }
            } else {
                EomMode::Maneuver
            };
            (phi_w, held, next)
        }
        EomMode::Maneuver => {
            let phi_w = match command.kind {
                ManeuverKind::Turn => wind_roll(phi_m, theta_m, weight, fresh.lift_n),
                _ => phi_m,
            };
            let f = HeldForces {
                lift_n: fresh.lift_n,
                alpha_rad: fresh.alpha_rad,
                drag_n: fresh.drag_n,
                thrust_n: fresh.thrust_n,
            };
            (phi_w, f, EomMode::Maneuver)
        }
    };

    // Steps 3–7: attitude, forces, accelerations, required rates.
    let dcm_wind = dcm_3_2_1(psi_m, theta_m, wind_roll);
    let alpha = SinCos::of(forces.alpha_rad);
    let required = euler_from_dcm_body_from_ned(&body_dcm(&dcm_wind, alpha));
    // F_w = (T cos α − D, 0, −L − T sin α); a_e = D_wᵀ F_w / m + (0, 0, g) (spec §4.3 D.4–5,
    // corrected: the inverse *wind* DCM).
    let fx = forces.thrust_n * alpha.cos - forces.drag_n;
    let fz = -forces.lift_n - forces.thrust_n * alpha.sin;
    let inv_mass = 1.0 / state.mass_kg;
    let accel = Vector3::new(
        (dcm_wind[(0, 0)] * fx + dcm_wind[(2, 0)] * fz) * inv_mass,
        (dcm_wind[(0, 1)] * fx + dcm_wind[(2, 1)] * fz) * inv_mass,
        (dcm_wind[(0, 2)] * fx + dcm_wind[(2, 2)] * fz) * inv_mass + settings.gravity_m_s2,
    );
    let wind_roll = wind_roll.angle();
    let rates_required = body_rates_from_euler(&actual, &required, dt_s);

    // Issue 11 item 6: C_L ≤ C_Lmax; a turn in maneuver mode never above n_max.
    if fresh.cl > fresh.cl_max {
        return Err(AmlError::Sanity {
            check: "C_L ≤ C_Lmax",
            value: fresh.cl,
            limit: fresh.cl_max,
            time_s: t,
        });
    }
    if command.kind == ManeuverKind::Turn
        && !eom_mode.is_transition()
        && forces.lift_n > n_max * weight * (1.0 + 1e-12)
    {
        return Err(AmlError::Sanity {
            check: "L/W ≤ n_max in a turn",
            value: forces.lift_n / weight,
            limit: n_max,
            time_s: t,
        });
    }
    if !(accel.iter().all(|a| a.is_finite()) && rates_required.iter().all(|r| r.is_finite())) {
        return Err(AmlError::NonFinite {
            quantity: "EQMOTT acceleration or body rates",
            value: accel.norm() + rates_required.norm(),
            time_s: t,
        });
    }

    let readout = StepReadout {
        mach,
        qbar_pa: qbar,
        load_factor: n,
        load_factor_max: n_max,
        cl: fresh.cl,
        lift_n: forces.lift_n,
        drag_n: forces.drag_n,
        thrust_n: forces.thrust_n,
        alpha_rad: forces.alpha_rad,
        flap_fraction: fresh.flap_fraction,
        speed_brake_fraction: fresh.speed_brake_fraction,
        wind_roll_rad: wind_roll,
        plane_angles: EulerAngles::new(phi_m.angle(), theta_m.angle(), psi_m.angle()),
        required_attitude: required,
        accel_m_s2: accel,
        rates_required_rad_s: rates_required,
        energy_rate_m_s: speed * (forces.thrust_n - forces.drag_n) / weight,
    };
    Ok(EomOutput {
        command,
        eom_mode: next_mode,
        wind_roll_rad: wind_roll,
        blackout,
        accel_m_s2: accel,
        rates_required_rad_s: rates_required,
        readout,
    })
}

fn check_turn(cmd: &ManeuverCommand) -> Result<(), AmlError> {
    if !(0.0..=1.0).contains(&cmd.load_factor_ratio) {
        return Err(AmlError::InvalidCommand {
            field: "load_factor_ratio",
            value: cmd.load_factor_ratio,
            expected: "a ratio in [0, 1] of the maximum permissible load factor",
        });
    }
    Ok(())
}

/// Part A of EQMOTT for load factor `n`: C_L = nW/(q̄S) through AERF4 (clamped to C_Lmax,
/// slats blended, speed brakes at idle), L = C_L q̄S, D = C_D q̄S, T from the throttle.
fn part_a(
    aircraft: &AmlFighter,
    cmd: &ManeuverCommand,
    n: f64,
    weight_n: f64,
    qs: f64,
    mach: f64,
    altitude_m: f64,
) -> Result<PartA, AmlError> {
    let sb = if cmd.throttle == Throttle::Idle && cmd.speed_brake == SpeedBrake::AtIdle {
        aircraft.speed_brake_fraction(mach, altitude_m)
    } else {
        0.0
    };
    let aero = aircraft.aero(n * weight_n / qs, mach, altitude_m, sb)?;
    Ok(PartA {
        lift_n: aero.cl * qs,
        alpha_rad: aero.alpha_rad,
        drag_n: aero.cd * qs,
        thrust_n: aircraft.thrust_n(cmd.throttle, mach, altitude_m)?,
        cl: aero.cl,
        cl_max: aero.cl_max,
        flap_fraction: aero.flap_fraction,
        speed_brake_fraction: sb,
    })
}
