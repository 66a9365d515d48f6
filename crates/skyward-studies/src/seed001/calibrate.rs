//! The Case-1 calibration of a tabular fighter's drag polar against Tables I–IX (issue 10
//! item 1, `skyward perf calibrate`).
//!
//! Only the traditional equations (Case 1: T = F_N along the path, L = nW, no α, no trim) are
//! used, so nothing of the estimated geometry enters the fit, and the vectoring gains
//! (Case 3 − Case 1) stay predictions. The fitted parameters are the zero-lift drag cd0(M)
//! and the scale of the polar shape's lift-dependent drag, lift_drag_scale(M), at the file's
//! calibration Mach breakpoints (linear in Mach between them, held outside):
//!
//! ```text
//! D = q̄S·[cd0(M) + s(M)·(C_D,polar(C_L, M) − C_D,polar(0, M)) + ΔC_D,Re(M, h)]
//! ```
//!
//! Each Case-1 entry is linear in (cd0, s): P_s at n g (eq 45: P_s·W/V = F_N − D(nW/q̄S)),
//! the sustained load factor (F_N = D at the seed's n) and the 3 g military throttle
//! (π·F_N = D at 3 g). Each equation is written in P_s units (× V/W) and divided by its
//! tolerance (5 % of the value, and at least 15 ft/s for P_s, issue 10 item 6), and the
//! weighted least-squares problem is solved by nalgebra's SVD. Weight, thrust and the other
//! tables are not touched: the weight is the seed's 35,000 lb (see the data file).

use nalgebra::{DMatrix, DVector};
use skyward_aircraft::fighter_tvc::{FighterTvc, FighterTvcFile};
use skyward_aircraft::{PointPerformance, PowerSetting};
use skyward_core::units::{ft_to_m, M_PER_FT};
use skyward_perf::FlightPoint;

use super::reference::{seed_tables, Quantity, SeedEntry};
use super::tables::THRUST_REQUIRED_LOAD_FACTOR;
use super::Seed001Error;

/// P_s tolerance near zero, ft/s (issue 10 item 6).
pub const PS_TOLERANCE_FPS: f64 = 15.0;
/// Relative tolerance of a Case-1 entry (issue 10 item 6).
pub const RELATIVE_TOLERANCE: f64 = 0.05;

/// One fitted parameter pair at a Mach breakpoint.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FittedBreakpoint {
    /// Mach number.
    pub mach: f64,
    /// cd0 before.
    pub cd0_before: f64,
    /// cd0 after.
    pub cd0_after: f64,
    /// lift_drag_scale before.
    pub scale_before: f64,
    /// lift_drag_scale after.
    pub scale_after: f64,
    /// cl4 before.
    pub cl4_before: f64,
    /// cl4 after.
    pub cl4_after: f64,
    /// Number of equations that weigh on this breakpoint.
    pub entries: usize,
}

/// The calibration: fitted parameters and the calibrated file.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// Per-breakpoint parameters before and after.
    pub parameters: Vec<FittedBreakpoint>,
    /// The calibrated file.
    pub file: FighterTvcFile,
    /// Equations used.
    pub equations: usize,
}

/// One row of the linear system: coefficients of (cd0, s) at breakpoint weights, right side.
struct Equation {
    /// (breakpoint index, weight) pairs of the Mach interpolation.
    at: [(usize, f64); 2],
    /// Coefficient of cd0 (N), of s (N), and the right side (N), before weighting.
    cd0: f64,
    scale: f64,
    cl4: f64,
    rhs: f64,
    /// Weight (1/N).
    weight: f64,
}

/// Interpolation weights of `mach` on `axis` (linear, held outside).
fn weights(axis: &[f64], mach: f64) -> [(usize, f64); 2] {
    let n = axis.len();
    if mach <= axis[0] {
        return [(0, 1.0), (0, 0.0)];
    }
    if mach >= axis[n - 1] {
        return [(n - 1, 1.0), (n - 1, 0.0)];
    }
    let i = axis.partition_point(|&m| m <= mach) - 1;
    let t = (mach - axis[i]) / (axis[i + 1] - axis[i]);
    [(i, 1.0 - t), (i + 1, t)]
}

fn equation(
    model: &FighterTvc,
    axis: &[f64],
    e: &SeedEntry,
    seed: f64,
) -> Result<Option<Equation>, Seed001Error> {
    let point = FlightPoint::new(e.mach, ft_to_m(e.altitude_ft))
        .map_err(|err| Seed001Error::Calibration(err.to_string()))?;
    let w = model.weight_n();
    let qs = point.qbar_pa * model.wing_area_m2();
    let v = point.tas_m_s;
    let h = point.pressure_altitude_m;
    let reynolds_n = qs * model.reynolds_delta_cd(e.mach, h);
    let shape = |cl: f64| model.polar_shape(cl, e.mach);
    let per_ps = v / w; // N → m/s of P_s
    let (load_factor, thrust_n, sigma_m_s, rhs_extra) = match e.quantity {
        Quantity::SpecificExcessPower(n) => {
            let thrust = model.thrust(e.mach, h, e.power).net_n;
            let sigma = (RELATIVE_TOLERANCE * seed.abs()).max(PS_TOLERANCE_FPS) * M_PER_FT;
            // F_N − D = P_s·W/V.
            (f64::from(n), thrust, sigma, -seed * M_PER_FT / per_ps)
        }
        Quantity::SustainedLoadFactor => {
            let thrust = model.thrust(e.mach, h, e.power).net_n;
            (seed, thrust, PS_TOLERANCE_FPS * M_PER_FT, 0.0)
        }
        Quantity::ThrustRequired3g => {
            let thrust = seed / 100.0 * model.thrust(e.mach, h, PowerSetting::Military).net_n;
            let sigma = RELATIVE_TOLERANCE * thrust * per_ps;
            (THRUST_REQUIRED_LOAD_FACTOR, thrust, sigma, 0.0)
        }
        Quantity::SustainedTurnRate => return Ok(None),
    };
    let cl = load_factor * w / qs;
    // q̄S·cd0 + q̄S·shape·s = F_N − q̄S·ΔC_D,Re − P_s·W/V.
    Ok(Some(Equation {
        at: weights(axis, e.mach),
        cd0: qs,
        scale: qs * shape(cl),
        cl4: qs * cl.powi(4),
        rhs: thrust_n - reynolds_n + rhs_extra,
        weight: per_ps / sigma_m_s,
    }))
}

/// Calibrate `file` on the Case-1 entries of Tables I–IX.
///
/// # Errors
/// [`Seed001Error::Calibration`] if the file's tables do not build or the system is singular.
pub fn calibrate(file: &FighterTvcFile) -> Result<Calibration, Seed001Error> {
    let model = file
        .to_si()
        .map_err(|e| Seed001Error::Calibration(e.to_string()))?;
    let axis = file.aero.calibration.mach.clone();
    let k = axis.len();
    let mut eqs = Vec::new();
    for e in seed_tables()? {
        if let Some(seed) = e.cases[0] {
            if let Some(eq) = equation(&model, &axis, &e, seed)? {
                eqs.push(eq);
            }
        }
    }
    let mut a = DMatrix::<f64>::zeros(eqs.len(), 3 * k);
    let mut b = DVector::<f64>::zeros(eqs.len());
    let mut used = vec![0usize; k];
    for (r, eq) in eqs.iter().enumerate() {
        for (i, t) in eq.at {
            if t > 0.0 {
                a[(r, 3 * i)] += eq.weight * eq.cd0 * t;
                a[(r, 3 * i + 1)] += eq.weight * eq.scale * t;
                a[(r, 3 * i + 2)] += eq.weight * eq.cl4 * t;
                used[i] += 1;
            }
        }
        b[r] = eq.weight * eq.rhs;
    }
    let x = a
        .svd(true, true)
        .solve(&b, 1e-12)
        .map_err(|e| Seed001Error::Calibration(e.to_string()))?;
    let mut out = file.clone();
    let c = &mut out.aero.calibration;
    let mut parameters = Vec::with_capacity(k);
    for i in 0..k {
        let (cd0, scale, cl4) = if used[i] > 0 {
            (x[3 * i], x[3 * i + 1], x[3 * i + 2])
        } else {
            (c.cd0[i], c.lift_drag_scale[i], c.cl4[i])
        };
        parameters.push(FittedBreakpoint {
            mach: axis[i],
            cd0_before: c.cd0[i],
            cd0_after: cd0,
            scale_before: c.lift_drag_scale[i],
            scale_after: scale,
            cl4_before: c.cl4[i],
            cl4_after: cl4,
            entries: used[i],
        });
        c.cl4[i] = round_to(cl4, 6);
        c.cd0[i] = round_to(cd0, 6);
        c.lift_drag_scale[i] = round_to(scale, 5);
    }
    c.provenance = format!(
        "skyward perf calibrate: weighted least squares of cd0, lift_drag_scale and cl4 on the {} \
         Case-1 entries (traditional equations) of seed 001 Tables I-IX with a number (P_s, \
         sustained load factor, 3 g military throttle; each divided by its tolerance, 5 % or \
         15 ft/s); weight, thrust and geometry not fitted",
        eqs.len()
    );
    Ok(Calibration {
        parameters,
        file: out,
        equations: eqs.len(),
    })
}

/// `x` rounded to `digits` decimals (a calibrated file keeps readable numbers).
fn round_to(x: f64, digits: i32) -> f64 {
    let f = 10f64.powi(digits);
    (x * f).round() / f
}
