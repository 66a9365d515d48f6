//! [`PointPerformance`] for the AML fighter (issue 11 "Where it goes"), so the point-performance
//! code (`skyward perf envelope --aircraft f4e`) can use the AML tables.
//!
//! Choices where the AML data are silent or the trait has no error path:
//! * the trait's lookups cannot fail, so arguments are clamped to the table edges (the AML
//!   dynamics instead stops at the edge, issue 11 item 6);
//! * the aerodynamics are the slats-retracted tables (the trait has no altitude for SLAPDF);
//! * the thrust tables are net thrust: gross = net; the thrust line is the body axis (τ = 0);
//! * AML data have no fuel flow: 0 kg/s;
//! * limits: the largest permissible load factor of `F4VG`, the largest `F4MMA` Mach, no
//!   dynamic-pressure limit (infinite), no nozzle (0).

use skyward_core::table::{Table1D, Table2D};

use super::model::AmlFighter;
use crate::performance::{PerformanceLimits, PointPerformance, PowerSetting, Thrust};

fn clamp_to(axis: &[f64], v: f64) -> f64 {
    match (axis.first(), axis.last()) {
        (Some(lo), Some(hi)) if v.is_finite() => v.clamp(*lo, *hi),
        (Some(lo), _) => *lo,
        _ => v,
    }
}

fn eval2(t: &Table2D, x: f64, y: f64) -> f64 {
    t.eval(clamp_to(t.x(), x), clamp_to(t.y(), y))
        .unwrap_or(f64::NAN)
}

fn eval1(t: &Table1D, x: f64) -> f64 {
    t.eval(clamp_to(t.x(), x)).unwrap_or(f64::NAN)
}

impl PointPerformance for AmlFighter {
    fn name(&self) -> &str {
        &self.name
    }
    fn wing_area_m2(&self) -> f64 {
        self.wing_area_m2
    }
    fn weight_n(&self) -> f64 {
        self.reference_weight_n
    }
    /// TMIL or TAB × engine count (net thrust; gross = net), arguments clamped to the grid.
    fn thrust(&self, mach: f64, pressure_altitude_m: f64, power: PowerSetting) -> Thrust {
        let t = match power {
            PowerSetting::Military => &self.thrust_mil_n,
            PowerSetting::MaxAfterburner => &self.thrust_ab_n,
        };
        let n = f64::from(self.engine_count) * eval2(t, pressure_altitude_m, mach);
        Thrust {
            gross_n: n,
            net_n: n,
        }
    }
    /// The AML tables hold no fuel flow: 0.
    fn fuel_flow_kg_s(&self, _thrust_n: f64, _power: PowerSetting) -> f64 {
        0.0
    }
    fn thrust_angle_rad(&self) -> f64 {
        0.0
    }
    /// Inverse of the retracted α(C_L, M) table: piecewise linear between the C_L nodes.
    fn lift_coefficient(&self, alpha_rad: f64, mach: f64) -> f64 {
        let t = &self.alpha_retracted_rad;
        let cls = t.x();
        let m = clamp_to(t.y(), mach);
        let alpha_at = |cl: f64| t.eval(cl, m).unwrap_or(f64::NAN);
        if alpha_rad < 0.0 {
            return alpha_rad * eval1(&self.cl_alpha_retracted_per_rad, mach);
        }
        let mut prev = (cls[0], alpha_at(cls[0]));
        for &cl in &cls[1..] {
            let a = alpha_at(cl);
            if alpha_rad <= a {
                let (c0, a0) = prev;
                return if a > a0 {
                    c0 + (alpha_rad - a0) / (a - a0) * (cl - c0)
                } else {
                    cl
                };
            }
            prev = (cl, a);
        }
        prev.0
    }
    fn alpha_rad(&self, cl: f64, mach: f64) -> f64 {
        if cl < 0.0 {
            return cl / eval1(&self.cl_alpha_retracted_per_rad, mach);
        }
        eval2(&self.alpha_retracted_rad, cl, mach)
    }
    /// Central difference of [`PointPerformance::lift_coefficient`] over ±0.1°.
    fn lift_slope_per_rad(&self, alpha_rad: f64, mach: f64) -> f64 {
        let h = 0.1f64.to_radians();
        (self.lift_coefficient(alpha_rad + h, mach) - self.lift_coefficient(alpha_rad - h, mach))
            / (2.0 * h)
    }
    fn drag_coefficient(&self, cl: f64, mach: f64) -> f64 {
        eval2(&self.cd_retracted, cl.abs(), mach)
    }
    fn cl_max(&self, mach: f64) -> f64 {
        eval1(&self.cl_max, mach)
    }
    fn limits(&self) -> PerformanceLimits {
        let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        PerformanceLimits {
            load_factor_max: max(self.load_factor_max.values()),
            qbar_max_pa: f64::INFINITY,
            mach_max: max(self.mach_max.values()),
            nozzle_max_rad: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::aml_fighter::{F4E_FILE, F4E_TOML};
    use skyward_core::units::{ft_to_m, N_PER_LBF};

    #[test]
    fn point_performance_reads_the_aml_tables() {
        let a = AmlFighter::from_toml(F4E_TOML, F4E_FILE).unwrap();
        let p: &dyn PointPerformance = &a;
        // Thrust at a node equals the aircraft's own lookup.
        let h = ft_to_m(20_000.0);
        let t = p.thrust(0.8, h, PowerSetting::MaxAfterburner).net_n;
        let own = a
            .thrust_n(super::super::Throttle::Afterburner, 0.8, h)
            .unwrap();
        assert_eq!(t, own);
        // Above the grid: clamped to 60,000 ft, not an error.
        let top = p
            .thrust(0.8, ft_to_m(70_000.0), PowerSetting::Military)
            .net_n;
        let at60 = a
            .thrust_n(super::super::Throttle::Military, 0.8, ft_to_m(60_000.0))
            .unwrap();
        assert_eq!(top, at60);
        // α ↔ C_L round trip on the retracted table.
        for cl in [0.05, 0.3, 0.77, 1.2] {
            let alpha = p.alpha_rad(cl, 0.9);
            assert!((p.lift_coefficient(alpha, 0.9) - cl).abs() < 1e-12, "{cl}");
        }
        // The F-4E's lift slope at M 0.9 is 0.062 per deg (file provenance; α rounded to 0.001°).
        let slope = p.lift_slope_per_rad(5f64.to_radians(), 0.9) * 1f64.to_radians();
        assert!((slope - 0.062).abs() < 1e-5, "{slope}");
        assert_eq!(p.drag_coefficient(0.5, 0.9), p.drag_coefficient(-0.5, 0.9));
        let l = p.limits();
        assert_eq!(l.load_factor_max, 7.33);
        assert!((l.mach_max - 2.23).abs() < 1e-12);
        assert!((p.weight_n() / N_PER_LBF - 40_870.0).abs() < 1e-9);
    }
}
