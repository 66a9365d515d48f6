//! Engine model: per-engine bilinear max and idle thrust fits and the square throttle law
//! (seed 000 §2.7, eqs 2-23…2-26; spec nav4d-707 §5). Thrust acts along body +x.

use super::bands::LinearBands;

/// One bilinear per-engine thrust fit, exactly as the listing codes it (eqs 2-23…2-25):
/// `T(h, M) = static_sl_n + static_lapse_n_per_m·h + G(h)·M`, with G(h) the
/// [`LinearBands`] `mach_gradient` (altitude in m → N per Mach).
#[derive(Debug, Clone, PartialEq)]
pub struct ThrustFit {
    /// Static (M = 0) sea-level thrust per engine, N.
    pub static_sl_n: f64,
    /// ∂T/∂h at M = 0, N per m.
    pub static_lapse_n_per_m: f64,
    /// G(h) = ∂T/∂M: altitude bands (m) giving N per Mach.
    pub mach_gradient: LinearBands,
}

impl ThrustFit {
    /// Raw fit value, N per engine, at `altitude_m` (m) and `mach`; unguarded (may be < 0).
    #[inline(always)]
    pub fn raw_n(&self, altitude_m: f64, mach: f64) -> f64 {
        self.static_sl_n
            + self.static_lapse_n_per_m * altitude_m
            + self.mach_gradient.eval(altitude_m) * mach
    }
}

/// The engine set (spec §5): `count` identical engines, one thrust computed and multiplied
/// (listing: "thrust one engine … use as four engines").
#[derive(Debug, Clone, PartialEq)]
pub struct Engines {
    /// Engine designation (e.g. "P&W JT3D-1").
    pub designation: String,
    /// Number of engines.
    pub count: u32,
    /// Throttle law exponent n (eq 2-26: 2).
    pub throttle_exponent: f64,
    /// Maximum ("max continuous") thrust fit (eq 2-24).
    pub max_fit: ThrustFit,
    /// Idle thrust fit (eq 2-25).
    pub idle_fit: ThrustFit,
}

impl Engines {
    /// Idle thrust per engine, N: `max(0, fit)` (eq 2-25). `altitude_m` m, `mach` dimensionless.
    #[inline(always)]
    pub fn idle_thrust_per_engine_n(&self, altitude_m: f64, mach: f64) -> f64 {
        self.idle_fit.raw_n(altitude_m, mach).max(0.0)
    }

    /// Maximum thrust per engine, N (eq 2-24), guarded `T_max ≥ T_idle ≥ 0` (spec Errata §5:
    /// the raw fit goes negative above ~49,000 ft).
    #[inline]
    pub fn max_thrust_per_engine_n(&self, altitude_m: f64, mach: f64) -> f64 {
        self.max_fit
            .raw_n(altitude_m, mach)
            .max(self.idle_thrust_per_engine_n(altitude_m, mach))
    }

    /// Total idle thrust of all engines, N, along body +x.
    #[inline]
    pub fn idle_thrust_n(&self, altitude_m: f64, mach: f64) -> f64 {
        f64::from(self.count) * self.idle_thrust_per_engine_n(altitude_m, mach)
    }

    /// Total maximum thrust of all engines, N, along body +x (guarded, see
    /// [`Engines::max_thrust_per_engine_n`]).
    #[inline]
    pub fn max_thrust_n(&self, altitude_m: f64, mach: f64) -> f64 {
        f64::from(self.count) * self.max_thrust_per_engine_n(altitude_m, mach)
    }

    /// Total thrust of all engines, N, along body +x, at normalised throttle `throttle_norm`
    /// (0 = idle stop, 1 = full travel; clamped to [0, 1] as in listing VCD1), altitude
    /// `altitude_m` (m) and `mach`. Seed 000 eq 2-26: `T = T_idle + (T_max − T_idle)·τⁿ`,
    /// n = `throttle_exponent` (2 in the seed: airflow ∝ rpm ∝ throttle, 70 % rpm ≈ 50 %
    /// thrust). A NaN throttle is treated as idle.
    #[inline(always)]
    pub fn thrust_n(&self, throttle_norm: f64, altitude_m: f64, mach: f64) -> f64 {
        self.thrust_with_factor_n(self.throttle_factor(throttle_norm), altitude_m, mach)
    }

    /// The throttle law's factor τⁿ of eq 2-26 for the normalised throttle `throttle_norm`
    /// (clamped to [0, 1]; NaN → idle), in [0, 1]. Fixed while the throttle is, so a
    /// simulation forms it once per step.
    #[inline(always)]
    pub fn throttle_factor(&self, throttle_norm: f64) -> f64 {
        let tau = if throttle_norm.is_nan() {
            0.0
        } else {
            throttle_norm.clamp(0.0, 1.0)
        };
        throttle_law(tau, self.throttle_exponent)
    }

    /// [`Engines::thrust_n`] with the throttle factor τⁿ formed beforehand
    /// ([`Engines::throttle_factor`]).
    #[inline(always)]
    pub fn thrust_with_factor_n(&self, throttle_factor: f64, altitude_m: f64, mach: f64) -> f64 {
        let idle = self.idle_thrust_per_engine_n(altitude_m, mach);
        // Same guard as `max_thrust_per_engine_n`, reusing the idle value.
        let max = self.max_fit.raw_n(altitude_m, mach).max(idle);
        f64::from(self.count) * (idle + (max - idle) * throttle_factor)
    }
}

/// `τⁿ` for τ ∈ [0, 1]; the seed's n = 2 (and n = 1) by multiplication instead of `powf`
/// (equal to `powf` within its rounding, ≤ 1 ulp).
#[inline(always)]
fn throttle_law(tau: f64, exponent: f64) -> f64 {
    if exponent == 2.0 {
        tau * tau
    } else if exponent == 1.0 {
        tau
    } else {
        tau.powf(exponent)
    }
}

#[cfg(test)]
mod tests {
    use super::throttle_law;

    #[test]
    fn throttle_law_matches_powf() {
        for i in 0..=100 {
            let tau = i as f64 / 100.0;
            for n in [1.0, 2.0, 1.5, 3.0] {
                let (a, b) = (throttle_law(tau, n), tau.powf(n));
                assert!((a - b).abs() <= f64::EPSILON * b, "{tau} {n}: {a} vs {b}");
            }
        }
    }
}
