//! NSEG's thrust–drag bookkeeping (seed 001 §7, eqs 81–87): the traditional equations with the
//! **net** thrust F_N along the path and the vectoring folded into the aerodynamic
//! coefficients, ΔC_D = F_g(1 − cos ε)/(q̄S) and ΔC_L = F_g sin ε/(q̄S). For ν = 0 it gives the
//! same axial force and lift as the complete form of [`crate::equations::balance`]
//! (T = F_g, D including the throttle-dependent drags F_g − F_N, eq 81); the test below
//! checks the identity on random inputs.

/// The NSEG-form forces at one point, N and coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NsegForces {
    /// ΔC_D of eq 83.
    pub delta_cd: f64,
    /// ΔC_L of eq 85.
    pub delta_cl: f64,
    /// Total C_L = C_L,aero + ΔC_L (eq 86).
    pub cl_total: f64,
    /// Total C_D = C_D,aero + ΔC_D (eq 87).
    pub cd_total: f64,
    /// Force along the path of the traditional equations: F_N − q̄S·C_D (eq 45 with eq 87), N.
    pub axial_n: f64,
    /// Lift of the traditional equations: q̄S·C_L (eq 76 with eq 86), N.
    pub lift_n: f64,
}

/// Eqs 82–87 at dynamic pressure × area `qs_m2_pa` (q̄S, N), gross and net thrust (N), thrust
/// angle of attack `thrust_aoa_rad` (ε = δN + τ + α), and the aerodynamic coefficients
/// `cl_aero`, `cd_aero` (canard included).
pub fn nseg_forces(
    qs_n: f64,
    gross_n: f64,
    net_n: f64,
    thrust_aoa_rad: f64,
    cl_aero: f64,
    cd_aero: f64,
) -> NsegForces {
    let delta_cd = gross_n * (1.0 - thrust_aoa_rad.cos()) / qs_n; // eqs 82–83
    let delta_cl = gross_n * thrust_aoa_rad.sin() / qs_n; // eqs 84–85
    let cl_total = cl_aero + delta_cl; // eq 86
    let cd_total = cd_aero + delta_cd; // eq 87
    NsegForces {
        delta_cd,
        delta_cl,
        cl_total,
        cd_total,
        axial_n: net_n - qs_n * cd_total,
        lift_n: qs_n * cl_total,
    }
}

/// The complete form (spec §7 design proposal): T = F_g along ε, D = D_aero + (F_g − F_N),
/// returning (axial force, lift normal to the path), N.
pub fn complete_forces(
    qs_n: f64,
    gross_n: f64,
    net_n: f64,
    thrust_aoa_rad: f64,
    cl_aero: f64,
    cd_aero: f64,
) -> (f64, f64) {
    let axial = gross_n * thrust_aoa_rad.cos() - qs_n * cd_aero - (gross_n - net_n);
    let lift = qs_n * cl_aero + gross_n * thrust_aoa_rad.sin();
    (axial, lift)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small deterministic generator (no RNG crate needed for a property sweep).
    fn lcg(state: &mut u64) -> f64 {
        *state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (*state >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn nseg_bookkeeping_equals_the_complete_equations_for_any_input() {
        let mut s = 42u64;
        for _ in 0..10_000 {
            let qs = 1e4 + 2e6 * lcg(&mut s);
            let gross = 1e3 + 3e5 * lcg(&mut s);
            let net = gross * (0.3 + 0.7 * lcg(&mut s));
            let eps = (lcg(&mut s) - 0.5) * 2.0;
            let cl = 2.0 * lcg(&mut s) - 0.3;
            let cd = 0.01 + 0.8 * lcg(&mut s);
            let n = nseg_forces(qs, gross, net, eps, cl, cd);
            let (axial, lift) = complete_forces(qs, gross, net, eps, cl, cd);
            let scale = gross + qs;
            assert!((n.axial_n - axial).abs() < 1e-12 * scale, "{n:?} {axial}");
            assert!((n.lift_n - lift).abs() < 1e-12 * scale, "{n:?} {lift}");
        }
        // By hand: ε = 10°, F_g = 10,000 N, q̄S = 100,000 N: ΔC_D = 0.1·(1 − cos 10°) =
        // 0.0015192, ΔC_L = 0.1·sin 10° = 0.0173648.
        let n = nseg_forces(1e5, 1e4, 8e3, 10f64.to_radians(), 0.5, 0.05);
        assert!((n.delta_cd - 0.001_519_2).abs() < 1e-7);
        assert!((n.delta_cl - 0.017_364_8).abs() < 1e-7);
    }
}
