//! The AML fighter in SI (built by [`AmlFighterFile::to_si`]) and its AERF4 lookups
//! (spec aml-combat §4.1): load factors, thrust, α and C_D at (C_L, M) blended by the slat
//! schedule, the speed-brake increment, C_Lmax, Mach limits and the dive-recovery angle.
//!
//! Tables are [`skyward_core::table`] tables with SI axes (altitude m, Mach, C_L) and SI values
//! (N per engine, rad). A lookup never allocates; outside a grid it follows the file's
//! `grids.out_of_range` policy, and an error names the table and the value
//! ([`AmlTableError`]).

use skyward_core::table::{OutOfRange, Table1D, Table2D};
use skyward_core::units::{deg_to_rad, m_to_ft, M2_PER_FT2, M_PER_FT, N_PER_LBF};
use skyward_core::TableError;

use super::error::{AmlTableError, TableArgument};
use super::file::{AmlFighterFile, RateFilter};
use super::schedules::{SlatSchedule, SpeedBrakeSchedule};

/// Engine power setting of AML (TPOST: 0 idle, 1 military, 2 afterburner; spec §4.21).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Throttle {
    /// Idle (0); speed brakes deploy to their permissible limit (spec §4.1 step 3).
    Idle,
    /// Military (1).
    Military,
    /// Afterburner (2), THRTL's default.
    #[default]
    Afterburner,
}

impl Throttle {
    /// The printed throttle position 0, 1 or 2 (Figure 11 "THROTTLE POSITION").
    pub fn position(self) -> u8 {
        match self {
            Self::Idle => 0,
            Self::Military => 1,
            Self::Afterburner => 2,
        }
    }

    /// From the legacy/printed position 0, 1, 2 (`None` otherwise).
    pub fn from_position(position: u8) -> Option<Self> {
        match position {
            0 => Some(Self::Idle),
            1 => Some(Self::Military),
            2 => Some(Self::Afterburner),
            _ => None,
        }
    }
}

/// Body-rate limits and the rate filter (spec §4.5), SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RateLimits {
    /// Roll-rate limit p_max, rad/s; `p_max·dt` is the transition roll increment.
    pub p_max_rad_s: f64,
    /// Pitch-rate limit q_max, rad/s.
    pub q_max_rad_s: f64,
    /// Yaw-rate limit r_max, rad/s.
    pub r_max_rad_s: f64,
    /// Clamp or clamp-and-lag.
    pub filter: RateFilter,
    /// Lag time constant τ, s (used with [`RateFilter::Lag`]).
    pub tau_s: f64,
}

/// One FIRCON weapon envelope (spec §4.6), SI.
#[derive(Debug, Clone, PartialEq)]
pub struct Weapon {
    /// Name from the file.
    pub name: String,
    /// Minimum range, m.
    pub range_min_m: f64,
    /// Maximum range, m.
    pub range_max_m: f64,
    /// Largest |deviation angle|, rad.
    pub dev_max_rad: f64,
    /// Largest |angle off|, rad.
    pub ao_max_rad: f64,
}

impl Weapon {
    /// FIRCON for one weapon: `R_min ≤ R ≤ R_max`, `|dev| ≤ dev_max`, `|AO| ≤ AO_max`
    /// (range m, angles rad).
    #[inline]
    pub fn contains(&self, range_m: f64, dev_rad: f64, ao_rad: f64) -> bool {
        range_m >= self.range_min_m
            && range_m <= self.range_max_m
            && dev_rad.abs() <= self.dev_max_rad
            && ao_rad.abs() <= self.ao_max_rad
    }
}

/// Result of the aerodynamic lookup AERF4(4) at one point (spec §4.1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct AeroPoint {
    /// The lift coefficient used: the request clamped to C_Lmax(M) (the FORTRAN overwrote its
    /// argument; here it is returned).
    pub cl: f64,
    /// `true` when the request was above C_Lmax and was clamped.
    pub cl_clamped: bool,
    /// C_Lmax(M).
    pub cl_max: f64,
    /// Angle of attack, rad (blended between retracted and extended by the slat fraction;
    /// `C_L/C_Lα` for negative C_L).
    pub alpha_rad: f64,
    /// Drag coefficient including the speed-brake increment.
    pub cd: f64,
    /// The speed-brake part of `cd` (SBCDX = fraction·SBCDR(M)).
    pub cd_speed_brake: f64,
    /// Slat/flap fraction SLAPDF(M, H) ∈ [0, 1] used for the blend.
    pub flap_fraction: f64,
}

/// An AML fighter in SI: the tables of spec §7.2 with SI axes, immutable once built.
///
/// Altitudes are geometric altitude above the flat earth, m (the seed's H = −z_e).
#[derive(Debug, Clone, PartialEq)]
pub struct AmlFighter {
    /// Display name.
    pub name: String,
    /// Printed identifier (e.g. `F-4E`).
    pub id: String,
    /// Wing reference area S, m².
    pub wing_area_m2: f64,
    /// Number of engines (the thrust tables are per engine).
    pub engine_count: u32,
    /// Reference weight, N (for point-performance queries).
    pub reference_weight_n: f64,
    /// Maximum permissible load factor F4VG(H, M).
    pub load_factor_max: Table2D,
    /// Sustained load factor F4SG(H, M).
    pub load_factor_sustained: Table2D,
    /// Idle thrust of one engine TIDLE(H, M), N.
    pub thrust_idle_n: Table2D,
    /// Military thrust of one engine TMIL(H, M), N.
    pub thrust_mil_n: Table2D,
    /// Afterburner thrust of one engine TAB(H, M), N.
    pub thrust_ab_n: Table2D,
    /// α retracted F4ALP(C_L, M), rad.
    pub alpha_retracted_rad: Table2D,
    /// α extended F5ALP(C_L, M), rad.
    pub alpha_extended_rad: Table2D,
    /// C_D retracted F4CDR(C_L, M).
    pub cd_retracted: Table2D,
    /// C_D extended F5CDR(C_L, M).
    pub cd_extended: Table2D,
    /// Lift-curve slope for negative C_L, retracted, per rad, on the aero Mach grid
    /// (F4CLA = 0.2/(α(0.3) − α(0.1)), spec §4.1 recommendation).
    pub cl_alpha_retracted_per_rad: Table1D,
    /// Lift-curve slope for negative C_L, extended (F5CLA), per rad.
    pub cl_alpha_extended_per_rad: Table1D,
    /// C_Lmax(M).
    pub cl_max: Table1D,
    /// Minimum permissible Mach F4MMI(H) (unused by the 1975 program).
    pub mach_min: Table1D,
    /// Maximum permissible Mach F4MMA(H) (unused by the 1975 program).
    pub mach_max: Table1D,
    /// Dive-recovery angle RECANG(H, M), rad; no limit above its last altitude.
    pub dive_recovery_rad: Table2D,
    /// Speed-brake ΔC_D at full deflection SBCDR(M).
    pub speed_brake_cd: Table1D,
    /// SBDEF boundary lines.
    pub speed_brake: SpeedBrakeSchedule,
    /// SLAPDF boundaries.
    pub slats: SlatSchedule,
    /// Body-rate limits and filter.
    pub rates: RateLimits,
    /// FIRCON envelopes W1..W3.
    pub weapons: [Weapon; 3],
}

/// Which lookup of [`AmlFighter`] failed (the table's field in the file).
mod names {
    pub const MAX_G: &str = "load_factor.max_g";
    pub const SUSTAINED_G: &str = "load_factor.sustained_g";
    pub const IDLE: &str = "thrust.idle_lbf";
    pub const MIL: &str = "thrust.mil_lbf";
    pub const AB: &str = "thrust.ab_lbf";
    pub const ALPHA_R: &str = "aero.alpha_retracted_deg";
    pub const ALPHA_E: &str = "aero.alpha_extended_deg";
    pub const CD_R: &str = "aero.cd_retracted";
    pub const CD_E: &str = "aero.cd_extended";
    pub const CL_MAX: &str = "limits.cl_max";
    pub const MACH_MIN: &str = "limits.mach_min";
    pub const MACH_MAX: &str = "limits.mach_max";
    pub const RECOVERY: &str = "limits.dive_recovery_deg";
    pub const SBCDR: &str = "speed_brake.cd_increment";
}

impl AmlFighter {
    fn table_error(
        &self,
        table: &'static str,
        axes: [TableArgument; 2],
        e: TableError,
    ) -> AmlTableError {
        let (axis, value, min, max) = match e {
            TableError::OutOfRange {
                axis,
                value,
                min,
                max,
            } => (axis, value, min, max),
            TableError::NonFiniteQuery { axis, value } => (axis, value, f64::NAN, f64::NAN),
            // Tables were validated when built; any other error cannot occur at lookup.
            _ => (0, f64::NAN, f64::NAN, f64::NAN),
        };
        let argument = axes[axis.min(1)];
        let to_file = |v: f64| match argument {
            TableArgument::AltitudeFt => m_to_ft(v),
            _ => v,
        };
        AmlTableError {
            aircraft: self.id.clone(),
            table,
            argument,
            value: to_file(value),
            min: to_file(min),
            max: to_file(max),
        }
    }

    /// AERF4's error exit 4: negative (or non-finite) Mach number or altitude.
    #[inline]
    fn check_arguments(
        &self,
        table: &'static str,
        mach: f64,
        altitude_m: f64,
    ) -> Result<(), AmlTableError> {
        let bad = |argument, value: f64, min: f64| AmlTableError {
            aircraft: self.id.clone(),
            table,
            argument,
            value,
            min,
            max: f64::INFINITY,
        };
        if !(mach >= 0.0 && mach.is_finite()) {
            return Err(bad(TableArgument::Mach, mach, 0.0));
        }
        if !(altitude_m >= 0.0 && altitude_m.is_finite()) {
            return Err(bad(TableArgument::AltitudeFt, m_to_ft(altitude_m), 0.0));
        }
        Ok(())
    }

    #[inline]
    fn alt_mach(
        &self,
        t: &Table2D,
        table: &'static str,
        mach: f64,
        altitude_m: f64,
    ) -> Result<f64, AmlTableError> {
        self.check_arguments(table, mach, altitude_m)?;
        t.eval(altitude_m, mach).map_err(|e| {
            self.table_error(table, [TableArgument::AltitudeFt, TableArgument::Mach], e)
        })
    }

    #[inline]
    fn of_mach(&self, t: &Table1D, table: &'static str, mach: f64) -> Result<f64, AmlTableError> {
        t.eval(mach)
            .map_err(|e| self.table_error(table, [TableArgument::Mach; 2], e))
    }

    /// Maximum permissible load factor F4VG at `mach` and `altitude_m` (AERF4(3) FLODMX).
    ///
    /// # Errors
    /// Outside the load-factor grid (policy `error`), negative Mach or altitude.
    #[inline]
    pub fn load_factor_max(&self, mach: f64, altitude_m: f64) -> Result<f64, AmlTableError> {
        self.alt_mach(&self.load_factor_max, names::MAX_G, mach, altitude_m)
    }

    /// Sustained load factor F4SG at `mach` and `altitude_m` (AERF4(3) FLODSX).
    ///
    /// # Errors
    /// As [`AmlFighter::load_factor_max`].
    #[inline]
    pub fn load_factor_sustained(&self, mach: f64, altitude_m: f64) -> Result<f64, AmlTableError> {
        self.alt_mach(
            &self.load_factor_sustained,
            names::SUSTAINED_G,
            mach,
            altitude_m,
        )
    }

    /// Total thrust of all engines at `throttle`, `mach`, `altitude_m`, N
    /// (`engine_count ×` the per-engine table; the 1975 code multiplies by 2).
    ///
    /// # Errors
    /// Outside the thrust grid (policy `error`), negative Mach or altitude.
    #[inline]
    pub fn thrust_n(
        &self,
        throttle: Throttle,
        mach: f64,
        altitude_m: f64,
    ) -> Result<f64, AmlTableError> {
        let (t, name) = match throttle {
            Throttle::Idle => (&self.thrust_idle_n, names::IDLE),
            Throttle::Military => (&self.thrust_mil_n, names::MIL),
            Throttle::Afterburner => (&self.thrust_ab_n, names::AB),
        };
        Ok(f64::from(self.engine_count) * self.alt_mach(t, name, mach, altitude_m)?)
    }

    /// C_Lmax(M).
    ///
    /// # Errors
    /// Mach outside the C_Lmax grid (policy `error`).
    #[inline]
    pub fn cl_max(&self, mach: f64) -> Result<f64, AmlTableError> {
        self.of_mach(&self.cl_max, names::CL_MAX, mach)
    }

    /// Speed-brake ΔC_D at full deflection SBCDR(M).
    ///
    /// # Errors
    /// Mach outside the speed-brake grid (policy `error`).
    #[inline]
    pub fn speed_brake_cd_full(&self, mach: f64) -> Result<f64, AmlTableError> {
        self.of_mach(&self.speed_brake_cd, names::SBCDR, mach)
    }

    /// Permissible speed-brake fraction SBDEF(M, H) ∈ [0, 1] (spec §4.18).
    #[inline]
    pub fn speed_brake_fraction(&self, mach: f64, altitude_m: f64) -> f64 {
        self.speed_brake.fraction(mach, altitude_m)
    }

    /// Slat/flap fraction SLAPDF(M, H) ∈ [0, 1] (spec §4.19).
    #[inline]
    pub fn flap_fraction(&self, mach: f64, altitude_m: f64) -> f64 {
        self.slats.fraction(mach, altitude_m)
    }

    /// AERF4(4) (spec §4.1): α and C_D at the requested lift coefficient `cl` and `mach`,
    /// `altitude_m` (for the slat schedule), with the speed brakes at `speed_brake_fraction`
    /// of full deflection (the caller passes SBDEF at idle, 0 otherwise).
    ///
    /// Steps: C_L clamped to ±C_Lmax(M); slat fraction f = SLAPDF(M, H); α and C_D blended
    /// `retracted + f·(extended − retracted)`; for negative C_L, α = C_L/C_Lα (blended slope)
    /// and C_D = C_D(|C_L|) (spec §4.1 and §12 item 8); C_D += fraction·SBCDR(M).
    ///
    /// # Errors
    /// A table argument outside its grid (policy `error`) or negative Mach/altitude.
    pub fn aero(
        &self,
        cl: f64,
        mach: f64,
        altitude_m: f64,
        speed_brake_fraction: f64,
    ) -> Result<AeroPoint, AmlTableError> {
        self.check_arguments(names::CD_R, mach, altitude_m)?;
        let cl_max = self.cl_max(mach)?;
        let cl_clamped = cl.abs() > cl_max;
        let cl_used = cl.clamp(-cl_max, cl_max);
        let f = self.flap_fraction(mach, altitude_m);
        // The four aero tables share their axes (built from one grid): one search for all,
        // and the table a fraction of exactly 0 or 1 ignores is not evaluated (same values).
        let cl_abs = cl_used.abs();
        let axes = [TableArgument::LiftCoefficient, TableArgument::Mach];
        let cell = self
            .cd_retracted
            .locate(cl_abs, mach)
            .map_err(|e| self.table_error(names::CD_R, axes, e))?;
        let at = |t: &Table2D, name: &'static str| {
            t.eval_at(&cell)
                .map_err(|e| self.table_error(name, axes, e))
        };
        let blend = |r: &Table2D, rn: &'static str, e: &Table2D, en: &'static str| {
            if f == 0.0 {
                at(r, rn)
            } else if f == 1.0 {
                at(e, en)
            } else {
                let vr = at(r, rn)?;
                Ok(vr + f * (at(e, en)? - vr))
            }
        };
        let cd = blend(
            &self.cd_retracted,
            names::CD_R,
            &self.cd_extended,
            names::CD_E,
        )?;
        let alpha_rad = if cl_used >= 0.0 {
            blend(
                &self.alpha_retracted_rad,
                names::ALPHA_R,
                &self.alpha_extended_rad,
                names::ALPHA_E,
            )?
        } else {
            let s_r = self.of_mach(&self.cl_alpha_retracted_per_rad, names::ALPHA_R, mach)?;
            let s_e = self.of_mach(&self.cl_alpha_extended_per_rad, names::ALPHA_E, mach)?;
            cl_used / (s_r + f * (s_e - s_r))
        };
        let cd_speed_brake = if speed_brake_fraction > 0.0 {
            speed_brake_fraction * self.speed_brake_cd_full(mach)?
        } else {
            0.0
        };
        Ok(AeroPoint {
            cl: cl_used,
            cl_clamped,
            cl_max,
            alpha_rad,
            cd: cd + cd_speed_brake,
            cd_speed_brake,
            flap_fraction: f,
        })
    }

    /// Minimum and maximum permissible Mach (F4MMI, F4MMA) at `altitude_m`.
    ///
    /// # Errors
    /// Altitude outside the limit grid (policy `error`) or negative.
    pub fn mach_limits(&self, altitude_m: f64) -> Result<(f64, f64), AmlTableError> {
        self.check_arguments(names::MACH_MIN, 0.0, altitude_m)?;
        let axes = [TableArgument::AltitudeFt; 2];
        let lo = self
            .mach_min
            .eval(altitude_m)
            .map_err(|e| self.table_error(names::MACH_MIN, axes, e))?;
        let hi = self
            .mach_max
            .eval(altitude_m)
            .map_err(|e| self.table_error(names::MACH_MAX, axes, e))?;
        Ok((lo, hi))
    }

    /// Dive-recovery angle RECANG(M, H), rad; `None` above the table's last altitude ("no
    /// limit above 45,000 ft", spec §4.1).
    ///
    /// # Errors
    /// Mach outside the grid (policy `error`) or negative Mach/altitude.
    pub fn dive_recovery_angle_rad(
        &self,
        mach: f64,
        altitude_m: f64,
    ) -> Result<Option<f64>, AmlTableError> {
        let top = *self.dive_recovery_rad.x().last().unwrap_or(&0.0);
        if altitude_m > top {
            return Ok(None);
        }
        self.alt_mach(&self.dive_recovery_rad, names::RECOVERY, mach, altitude_m)
            .map(Some)
    }
}

fn table2(
    x: impl Iterator<Item = f64>,
    y: &[f64],
    rows: &[Vec<f64>],
    scale: f64,
    policy: OutOfRange,
) -> Result<Table2D, TableError> {
    let values = rows.iter().flatten().map(|v| v * scale).collect();
    Table2D::new(x.collect(), y.to_vec(), values, policy)
}

impl AmlFighterFile {
    /// Convert to the SI model (ft → m, lbf → N, deg → rad; C_Lα for negative C_L derived
    /// per Mach column). A file that passed validation always converts.
    ///
    /// # Errors
    /// The first table problem (only for a file that was not validated).
    pub fn to_si(&self) -> Result<AmlFighter, TableError> {
        let g = &self.grids;
        let p = g.out_of_range;
        let alt = |a: &[f64]| a.iter().map(|h| h * M_PER_FT).collect::<Vec<_>>();
        let d2r = deg_to_rad(1.0);
        let lf =
            |rows: &[Vec<f64>]| table2(alt(&g.lf_alt_ft).into_iter(), &g.lf_mach, rows, 1.0, p);
        let th = |rows: &[Vec<f64>]| {
            table2(
                alt(&g.thrust_alt_ft).into_iter(),
                &g.thrust_mach,
                rows,
                N_PER_LBF,
                p,
            )
        };
        let aero =
            |rows: &[Vec<f64>], s: f64| table2(g.aero_cl.iter().copied(), &g.aero_mach, rows, s, p);
        let slope = |alpha_deg: &[Vec<f64>]| -> Result<Table1D, TableError> {
            let find = |cl: f64| g.aero_cl.iter().position(|c| (c - cl).abs() < 1e-9);
            let (i1, i3) = (find(0.1).unwrap_or(0), find(0.3).unwrap_or(0));
            let s = (0..g.aero_mach.len())
                .map(|j| 0.2 / ((alpha_deg[i3][j] - alpha_deg[i1][j]) * d2r))
                .collect();
            Table1D::new(g.aero_mach.clone(), s, p)
        };
        let w = |i: usize| {
            let s = &self.weapon[i];
            Weapon {
                name: s.name.clone(),
                range_min_m: s.range_min_ft * M_PER_FT,
                range_max_m: s.range_max_ft * M_PER_FT,
                dev_max_rad: deg_to_rad(s.dev_max_deg),
                ao_max_rad: deg_to_rad(s.ao_max_deg),
            }
        };
        if self.weapon.len() != 3 {
            return Err(TableError::SizeMismatch {
                expected: 3,
                found: self.weapon.len(),
            });
        }
        Ok(AmlFighter {
            name: self.aircraft.name.clone(),
            id: self.reference.id.clone(),
            wing_area_m2: self.reference.wing_area_ft2 * M2_PER_FT2,
            engine_count: self.reference.engine_count,
            reference_weight_n: self.reference.weight_lb * N_PER_LBF,
            load_factor_max: lf(&self.load_factor.max_g)?,
            load_factor_sustained: lf(&self.load_factor.sustained_g)?,
            thrust_idle_n: th(&self.thrust.idle_lbf)?,
            thrust_mil_n: th(&self.thrust.mil_lbf)?,
            thrust_ab_n: th(&self.thrust.ab_lbf)?,
            alpha_retracted_rad: aero(&self.aero.alpha_retracted_deg, d2r)?,
            alpha_extended_rad: aero(&self.aero.alpha_extended_deg, d2r)?,
            cd_retracted: aero(&self.aero.cd_retracted, 1.0)?,
            cd_extended: aero(&self.aero.cd_extended, 1.0)?,
            cl_alpha_retracted_per_rad: slope(&self.aero.alpha_retracted_deg)?,
            cl_alpha_extended_per_rad: slope(&self.aero.alpha_extended_deg)?,
            cl_max: Table1D::new(g.thrust_mach.clone(), self.limits.cl_max.clone(), p)?,
            mach_min: Table1D::new(alt(&g.limit_alt_ft), self.limits.mach_min.clone(), p)?,
            mach_max: Table1D::new(alt(&g.limit_alt_ft), self.limits.mach_max.clone(), p)?,
            dive_recovery_rad: table2(
                alt(&g.recovery_alt_ft).into_iter(),
                &g.lf_mach,
                &self.limits.dive_recovery_deg,
                d2r,
                p,
            )?,
            speed_brake_cd: Table1D::new(
                g.thrust_mach.clone(),
                self.speed_brake.cd_increment.clone(),
                p,
            )?,
            speed_brake: SpeedBrakeSchedule::from_file(&self.speed_brake),
            slats: SlatSchedule::from_file(&self.slats)?,
            rates: RateLimits {
                p_max_rad_s: deg_to_rad(self.rates.p_max_deg_s),
                q_max_rad_s: deg_to_rad(self.rates.q_max_deg_s),
                r_max_rad_s: deg_to_rad(self.rates.r_max_deg_s),
                filter: self.rates.rate_filter,
                tau_s: self.rates.tau_s,
            },
            weapons: [w(0), w(1), w(2)],
        })
    }
}
