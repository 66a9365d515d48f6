//! The tabular fighter in SI (built by [`FighterTvcFile::to_si`]) and its
//! [`PointPerformance`]: table lookups (skyward-core's [`Table2D`], linear, held at the edges;
//! the CLI keeps queries inside [`DataRange`]), the calibrated drag polar, and the canard trim
//! of eq 26 solved in closed form for the canard lift.

use skyward_core::table::{OutOfRange, Table1D, Table2D, Table3D};
use skyward_core::units::{deg_to_rad, KG_PER_LB, M2_PER_FT2, M_PER_FT, N_PER_LBF, PA_PER_PSF};
use skyward_core::TableError;

use super::file::{EngineTable, FighterTvcFile, TableValues};
use super::low_lift::LowLiftPolar;
use crate::performance::{
    CanardTrim, DataRange, PerformanceLimits, PointPerformance, PowerSetting, Thrust, TrimError,
};

/// Relative change at which the canard trim's secant-parabola fixed point hands over to the
/// Newton steps on the tabulated polar.
const FIXED_POINT_TOLERANCE: f64 = 1e-6;
/// Seconds per hour.
const S_PER_HR: f64 = 3600.0;

/// One power setting's engine tables in SI (all engines together).
#[derive(Debug, Clone, PartialEq)]
pub struct EngineModel {
    /// F_g(M, h), N.
    pub gross_n: Table2D,
    /// F_N(M, h), N.
    pub net_n: Table2D,
    /// SFC(M, h), kg/s per N of net thrust.
    pub sfc_kg_s_n: Table2D,
    /// SFC(π, M, h) at part power (π the throttle, 0…1), kg/s per N of net thrust; `None`
    /// when the file has no part-power table.
    pub part_power_sfc_kg_s_n: Option<Table3D>,
    /// Data span.
    pub range: DataRange,
}

/// The tabular fighter in SI.
#[derive(Debug, Clone, PartialEq)]
pub struct FighterTvc {
    /// Display name.
    pub name: String,
    /// S, m².
    pub wing_area_m2: f64,
    /// W, N.
    pub weight_n: f64,
    /// τ, rad.
    pub thrust_angle_rad: f64,
    /// Canard position (x forward, z down) from the centre of gravity, m.
    pub canard_xz_m: (f64, f64),
    /// Nozzle position (x forward, z down) from the centre of gravity, m.
    pub nozzle_xz_m: (f64, f64),
    /// C_Lmax.
    pub cl_max: f64,
    /// C_D,polar(M, C_L).
    pub polar: Table2D,
    /// The polar rows' low-lift parabolas (`None`: linear in C_L everywhere).
    pub low_lift: Option<LowLiftPolar>,
    /// cd0(M) of the calibration.
    pub cd0: Table1D,
    /// lift_drag_scale(M) of the calibration.
    pub lift_drag_scale: Table1D,
    /// cl4(M) of the calibration.
    pub cl4: Table1D,
    /// ΔC_D,Re(M, h [m]).
    pub reynolds: Table2D,
    /// α(M, C_L), rad.
    pub lift: Table2D,
    /// C_Dc(M, C_Lc).
    pub canard_cd: Table2D,
    /// dδc/dC_Lc(M), rad.
    pub canard_deflection_rad_per_cl: Table1D,
    /// Military engines.
    pub military: EngineModel,
    /// Maximum-afterburner engines.
    pub max_afterburner: EngineModel,
    /// Limits in SI.
    pub limits: PerformanceLimits,
}

fn flat(t: &TableValues, scale: f64) -> Vec<f64> {
    t.values.iter().flatten().map(|v| v * scale).collect()
}

fn grid(
    x: &[f64],
    y: &[f64],
    t: &TableValues,
    y_scale: f64,
    scale: f64,
) -> Result<Table2D, TableError> {
    Table2D::new(
        x.to_vec(),
        y.iter().map(|v| v * y_scale).collect(),
        flat(t, scale),
        OutOfRange::Clamp,
    )
}

fn engine(t: &EngineTable, engines: f64) -> Result<EngineModel, TableError> {
    let per_lbf_hr = KG_PER_LB / N_PER_LBF / S_PER_HR;
    let thrust = engines * N_PER_LBF;
    Ok(EngineModel {
        gross_n: grid(
            &t.mach,
            &t.altitude_ft,
            &t.gross_thrust_lbf,
            M_PER_FT,
            thrust,
        )?,
        net_n: grid(&t.mach, &t.altitude_ft, &t.net_thrust_lbf, M_PER_FT, thrust)?,
        sfc_kg_s_n: grid(
            &t.mach,
            &t.altitude_ft,
            &t.sfc_lbm_lbf_hr,
            M_PER_FT,
            per_lbf_hr,
        )?,
        part_power_sfc_kg_s_n: t
            .part_power_sfc
            .as_ref()
            .map(|part| {
                Table3D::new(
                    part.power_pct.iter().map(|p| p / 100.0).collect(),
                    t.mach.clone(),
                    t.altitude_ft.iter().map(|h| h * M_PER_FT).collect(),
                    part.values
                        .iter()
                        .flatten()
                        .flatten()
                        .map(|v| v * per_lbf_hr)
                        .collect(),
                    OutOfRange::Clamp,
                )
            })
            .transpose()?,
        range: DataRange {
            mach_min: t.mach[0],
            mach_max: t.mach[t.mach.len() - 1],
            pressure_altitude_min_m: t.altitude_ft[0] * M_PER_FT,
            pressure_altitude_max_m: t.altitude_ft[t.altitude_ft.len() - 1] * M_PER_FT,
        },
    })
}

impl FighterTvcFile {
    /// Convert a validated file to the SI model.
    ///
    /// # Errors
    /// [`TableError`] only for a file that was not validated (validation checks every axis
    /// and shape the tables need).
    pub fn to_si(&self) -> Result<FighterTvc, TableError> {
        let deg = deg_to_rad(1.0);
        let a = &self.aero;
        let c = &self.canard;
        let g = &self.geometry;
        let engines = f64::from(self.reference.engines);
        let one = |x: &[f64], y: &[f64]| Table1D::new(x.to_vec(), y.to_vec(), OutOfRange::Clamp);
        Ok(FighterTvc {
            name: self.aircraft.name.clone(),
            wing_area_m2: self.reference.wing_area_ft2 * M2_PER_FT2,
            weight_n: self.reference.weight_lb * N_PER_LBF,
            thrust_angle_rad: g.thrust_angle_deg * deg,
            canard_xz_m: (g.canard_x_ft * M_PER_FT, g.canard_z_ft * M_PER_FT),
            nozzle_xz_m: (g.nozzle_x_ft * M_PER_FT, g.nozzle_z_ft * M_PER_FT),
            cl_max: a.cl_max,
            polar: grid(&a.polar.mach, &a.polar.cl, &a.polar.cd, 1.0, 1.0)?,
            low_lift: a
                .polar
                .low_lift
                .as_ref()
                .map(|fit| LowLiftPolar::fit(&a.polar.mach, &a.polar.cl, &a.polar.cd.values, fit))
                .transpose()?,
            cd0: one(&a.calibration.mach, &a.calibration.cd0)?,
            lift_drag_scale: one(&a.calibration.mach, &a.calibration.lift_drag_scale)?,
            cl4: one(&a.calibration.mach, &a.calibration.cl4)?,
            reynolds: grid(
                &a.reynolds.mach,
                &a.reynolds.altitude_ft,
                &a.reynolds.delta_cd,
                M_PER_FT,
                1.0,
            )?,
            lift: grid(&a.lift.mach, &a.lift.cl, &a.lift.alpha_deg, 1.0, deg)?,
            canard_cd: grid(&c.mach, &c.cl, &c.cd, 1.0, 1.0)?,
            canard_deflection_rad_per_cl: Table1D::new(
                c.deflection_mach.clone(),
                c.deflection_deg_per_cl.iter().map(|v| v * deg).collect(),
                OutOfRange::Clamp,
            )?,
            military: engine(&self.engine.military, engines)?,
            max_afterburner: engine(&self.engine.max_afterburner, engines)?,
            limits: PerformanceLimits {
                load_factor_max: self.limits.load_factor_max,
                qbar_max_pa: self.limits.qbar_max_psf * PA_PER_PSF,
                mach_max: self.limits.mach_max,
                nozzle_max_rad: deg_to_rad(self.limits.nozzle_max_deg),
            },
        })
    }
}

/// Tables hold at their edges (`OutOfRange::Clamp`), so a lookup never fails on a finite
/// query; a non-finite query gives NaN, which the callers' finiteness checks catch.
fn at2(t: &Table2D, x: f64, y: f64) -> f64 {
    t.eval(x, y).unwrap_or(f64::NAN)
}

fn at1(t: &Table1D, x: f64) -> f64 {
    t.eval(x).unwrap_or(f64::NAN)
}

/// The value of a row-wise table at (M, c), extended linearly beyond the ends of its second
/// axis by the slope of the end segment (the polar and the lift curve beyond C_Lmax, where
/// Case 1's traditional equations still evaluate a drag).
fn extended(t: &Table2D, mach: f64, c: f64) -> f64 {
    let y = t.y();
    let (first, last) = (y[0], y[y.len() - 1]);
    let edge = |c0: f64, c1: f64| {
        let (v0, v1) = (at2(t, mach, c0), at2(t, mach, c1));
        (v1, (v1 - v0) / (c1 - c0))
    };
    if c > last {
        let (v, slope) = edge(y[y.len() - 2], last);
        v + slope * (c - last)
    } else if c < first {
        let (_, slope) = edge(first, y[1]);
        at2(t, mach, first) + slope * (c - first)
    } else {
        at2(t, mach, c)
    }
}

impl FighterTvc {
    fn engine(&self, power: PowerSetting) -> &EngineModel {
        match power {
            PowerSetting::Military => &self.military,
            PowerSetting::MaxAfterburner => &self.max_afterburner,
        }
    }

    /// The polar C_D,polar(C_L, M): the table (linear in C_L, extended beyond its ends),
    /// read below the file's `low_lift.fit_cl_max` as the rows' least-squares parabolas
    /// ([`LowLiftPolar`]).
    pub fn polar_cd(&self, cl: f64, mach: f64) -> f64 {
        let table = extended(&self.polar, mach, cl);
        match &self.low_lift {
            Some(p) => p.blend(cl, mach, table),
            None => table,
        }
    }

    /// The polar's lift-dependent drag C_D,polar(C_L, M) − C_D,polar(0, M) (before the
    /// calibrated scale).
    pub fn polar_shape(&self, cl: f64, mach: f64) -> f64 {
        self.polar_cd(cl, mach) - self.polar_cd(0.0, mach)
    }

    /// The Reynolds-number correction ΔC_D,Re(M, h) at pressure altitude `pressure_altitude_m`.
    pub fn reynolds_delta_cd(&self, mach: f64, pressure_altitude_m: f64) -> f64 {
        at2(&self.reynolds, mach, pressure_altitude_m)
    }

    /// The canard's trim drag coefficient C_Dc(C_Lc, M) − C_Dc(0, M): the drag the canard adds
    /// by lifting. Its zero-lift drag is part of the calibrated Case-1 polar (which is the
    /// whole aircraft's), so it is not counted twice; this is what makes the three Cases agree
    /// at 1 g as the seed's Tables I–IX show (spec §13.1 item 3).
    pub fn canard_trim_drag_coefficient(&self, cl_c: f64, mach: f64) -> f64 {
        self.canard_drag_coefficient(cl_c, mach) - self.canard_drag_coefficient(0.0, mach)
    }

    /// The canard's drag coefficient (on the wing area) at canard lift coefficient `cl_c`
    /// and `mach`: the table, extended beyond its ±0.22 ends by the parabola through the end
    /// cell and the centre cell.
    pub fn canard_drag_coefficient(&self, cl_c: f64, mach: f64) -> f64 {
        let y = self.canard_cd.y();
        let end = y[y.len() - 1].min(-y[0]);
        if cl_c.abs() <= end {
            return at2(&self.canard_cd, mach, cl_c);
        }
        let centre = at2(&self.canard_cd, mach, 0.0);
        let at_end = at2(&self.canard_cd, mach, end.copysign(cl_c));
        centre + (at_end - centre) * (cl_c / end).powi(2)
    }
}

impl PointPerformance for FighterTvc {
    fn name(&self) -> &str {
        &self.name
    }
    fn wing_area_m2(&self) -> f64 {
        self.wing_area_m2
    }
    fn weight_n(&self) -> f64 {
        self.weight_n
    }
    fn thrust(&self, mach: f64, pressure_altitude_m: f64, power: PowerSetting) -> Thrust {
        let e = self.engine(power);
        Thrust {
            gross_n: at2(&e.gross_n, mach, pressure_altitude_m),
            net_n: at2(&e.net_n, mach, pressure_altitude_m),
        }
    }
    /// SFC at Mach 0.8, 30,000 ft (the simple model's point) for callers without a point;
    /// [`PointPerformance::fuel_flow_at_kg_s`] uses the table.
    fn fuel_flow_kg_s(&self, thrust_n: f64, power: PowerSetting) -> f64 {
        self.fuel_flow_at_kg_s(thrust_n, 1.0, power, 0.8, 30_000.0 * M_PER_FT)
    }
    /// The net thrust times SFC(π, M, h) of the part-power table (trilinear, held at its
    /// ends: below its lowest power the lowest power's SFC) where the file has one, else
    /// SFC(M, h) of the 100 % table at every throttle. π = 1 gives the 100 % table exactly
    /// (the part-power table's last slice equals it, checked by validation).
    fn fuel_flow_at_kg_s(
        &self,
        thrust_n: f64,
        throttle: f64,
        power: PowerSetting,
        mach: f64,
        pressure_altitude_m: f64,
    ) -> f64 {
        let e = self.engine(power);
        let sfc = match &e.part_power_sfc_kg_s_n {
            Some(part) => part
                .eval(throttle, mach, pressure_altitude_m)
                .unwrap_or(f64::NAN),
            None => at2(&e.sfc_kg_s_n, mach, pressure_altitude_m),
        };
        thrust_n * sfc
    }
    fn thrust_angle_rad(&self) -> f64 {
        self.thrust_angle_rad
    }
    /// The exact inverse of [`PointPerformance::alpha_rad`]: at fixed Mach the lift table is
    /// piecewise linear in C_L with the table's C_L breakpoints (strictly increasing), so a
    /// binary search over the breakpoints finds the segment and a linear solve the C_L.
    fn lift_coefficient(&self, alpha_rad: f64, mach: f64) -> f64 {
        let cl = self.lift.y();
        let n = cl.len();
        let alpha_at = |k: usize| self.alpha_rad(cl[k], mach);
        let (mut lo, mut hi) = (0usize, n - 1);
        if alpha_rad <= alpha_at(0) {
            hi = 1;
        } else if alpha_rad >= alpha_at(n - 1) {
            lo = n - 2;
        } else {
            while hi - lo > 1 {
                let mid = (lo + hi) / 2;
                if alpha_at(mid) <= alpha_rad {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
        }
        let (a0, a1) = (alpha_at(lo), alpha_at(hi));
        cl[lo] + (cl[hi] - cl[lo]) * (alpha_rad - a0) / (a1 - a0)
    }
    fn alpha_rad(&self, cl: f64, mach: f64) -> f64 {
        extended(&self.lift, mach, cl)
    }
    fn lift_slope_per_rad(&self, alpha_rad: f64, mach: f64) -> f64 {
        let cl = self.lift_coefficient(alpha_rad, mach);
        let h = 1e-4;
        2.0 * h / (self.alpha_rad(cl + h, mach) - self.alpha_rad(cl - h, mach))
    }
    /// The calibrated polar at 30,000 ft (where ΔC_D,Re ≈ 0); see
    /// [`PointPerformance::drag_coefficient_at`].
    fn drag_coefficient(&self, cl: f64, mach: f64) -> f64 {
        self.drag_coefficient_at(cl, mach, 30_000.0 * M_PER_FT)
    }
    /// C_D,WB = cd0(M) + scale(M)·[C_D,polar(C_L, M) − C_D,polar(0, M)] + cl4(M)·C_L⁴
    /// + ΔC_D,Re(M, h).
    fn drag_coefficient_at(&self, cl: f64, mach: f64, pressure_altitude_m: f64) -> f64 {
        at1(&self.cd0, mach)
            + at1(&self.lift_drag_scale, mach) * self.polar_shape(cl, mach)
            + at1(&self.cl4, mach) * cl.powi(4)
            + self.reynolds_delta_cd(mach, pressure_altitude_m)
    }
    fn cl_max(&self, _mach: f64) -> f64 {
        self.cl_max
    }
    fn limits(&self) -> PerformanceLimits {
        self.limits
    }
    fn data_range(&self, power: PowerSetting) -> Option<DataRange> {
        Some(self.engine(power).range)
    }
    /// Eq 26 as Σ(r × F)_y = 0 with signed positions (x forward, z down): the canard force on
    /// the wind axes (lift L_c up, trim drag D_c back, see
    /// [`FighterTvc::canard_trim_drag_coefficient`]) and the thrust at δN + τ from the body x
    /// axis. With D_c = q̄S·k·C_Lc² locally (the polar's curvature at the
    /// trial C_Lc, secant from the centre), the moment is quadratic in L_c; the root nearest
    /// the drag-free solution −M_N/b is taken and the curvature updated until it settles.
    fn canard_trim(
        &self,
        mach: f64,
        qbar_pa: f64,
        alpha_rad: f64,
        gross_thrust_n: f64,
        thrust_deflection_rad: f64,
    ) -> Result<Option<CanardTrim>, TrimError> {
        let qs = qbar_pa * self.wing_area_m2;
        let (xc, zc) = self.canard_xz_m;
        let (xn, zn) = self.nozzle_xz_m;
        let (sa, ca) = alpha_rad.sin_cos();
        let (st, ct) = thrust_deflection_rad.sin_cos();
        let nozzle_moment = xn * gross_thrust_n * st + zn * gross_thrust_n * ct;
        // Moment of the canard: b·L_c + d·D_c.
        let b = xc * ca + zc * sa;
        let d = xc * sa - zc * ca;
        let fail = TrimError {
            moment_n_m: nozzle_moment,
            mach,
        };
        // Drag-free first guess; then the quadratic b·L + d·q̄S·(c0 + k·(L/q̄S)²) + M = 0
        // with the polar's secant curvature k at the last C_Lc, root nearest −M/b.
        // The canard's zero-lift drag coefficient, once (canard_trim_drag_coefficient's
        // subtrahend, constant at this Mach).
        let cd_zero = self.canard_drag_coefficient(0.0, mach);
        let trim_cd = |cl_c: f64| self.canard_drag_coefficient(cl_c, mach) - cd_zero;
        let mut lift_n = -nozzle_moment / b;
        for _ in 0..30 {
            let cl_c = (lift_n / qs).abs().max(1e-3);
            let k = trim_cd(cl_c) / (cl_c * cl_c);
            let qa = d * k / qs;
            let qc = nozzle_moment;
            let disc = b * b - 4.0 * qa * qc;
            if disc.is_nan() || disc < 0.0 || b == 0.0 {
                return Err(fail);
            }
            let next = -2.0 * qc / (b + b.signum() * disc.sqrt());
            // Close enough for the Newton steps below to finish (quadratically) on the
            // tabulated polar; this fixed point itself converges only linearly.
            let converged = (next - lift_n).abs() <= FIXED_POINT_TOLERANCE * (1.0 + next.abs());
            lift_n = next;
            if converged {
                break;
            }
        }
        // Newton on the tabulated polar from there (the parabola is exact only at its
        // secant point).
        let moment = |l: f64| b * l + d * qs * trim_cd(l / qs) + nozzle_moment;
        for _ in 0..30 {
            let f = moment(lift_n);
            let h = 1e-6 * (1.0 + lift_n.abs());
            let slope = (moment(lift_n + h) - moment(lift_n - h)) / (2.0 * h);
            if slope.is_nan() || slope == 0.0 {
                return Err(fail);
            }
            let step = f / slope;
            lift_n -= step;
            if step.abs() <= 1e-12 * (1.0 + lift_n.abs()) {
                break;
            }
        }
        let drag_n = qs * trim_cd(lift_n / qs);
        let residual = b * lift_n + d * drag_n + nozzle_moment;
        let scale = 1.0 + nozzle_moment.abs() + (b * lift_n).abs() + (d * drag_n).abs();
        if !residual.is_finite() || residual.abs() > 1e-7 * scale {
            return Err(fail);
        }
        Ok(Some(CanardTrim {
            lift_n,
            drag_n,
            deflection_rad: at1(&self.canard_deflection_rad_per_cl, mach) * lift_n / qs,
        }))
    }
}
