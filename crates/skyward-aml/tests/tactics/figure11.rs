//! Figure 11 (aircraft data at t = 58 s) relations, spec §9.1 items 1–11: speeds, energies,
//! energy rates, load factor and C_L, recomputed from the printed numbers with Skyward's
//! functions and US 1976 (= the 1962 standard below 65 kft).

use super::common::{ft, TestJet};
use skyward_aml::tactics::energy::{
    lift_coefficient, specific_energy_m, specific_excess_power_m_s, G_SEED002_M_S2,
};
use skyward_core::units::{lbf_to_n, m_s_to_kt, M_PER_FT};

/// One column of Figure 11 (imperial, as printed).
pub struct Printed {
    pub mach: f64,
    pub tas_kt: f64,
    pub ias_kt: f64,
    pub load_factor: f64,
    pub alt_ft: f64,
    pub xedot: f64,
    pub yedot: f64,
    pub altdot: f64,
    pub velocity: f64,
    pub uvw: [f64; 3],
    pub thrust_lb: f64,
    pub lift_lb: f64,
    pub drag_lb: f64,
    pub cl: f64,
    pub energy_kft: f64,
    pub energy_rate: f64,
}

pub const ATTACKER: Printed = Printed {
    mach: 0.80,
    tas_kt: 496.45,
    ias_kt: 374.29,
    load_factor: 3.08,
    alt_ft: 18096.4,
    xedot: -190.9,
    yedot: 564.1,
    altdot: -589.4,
    velocity: 837.9,
    uvw: [823.0, -8.8, 157.1],
    thrust_lb: 23474.6,
    lift_lb: 222375.1,
    drag_lb: 60246.8,
    cl: 0.50,
    energy_kft: 29.01,
    energy_rate: -753.85,
};

pub const TARGET: Printed = Printed {
    mach: 0.63,
    tas_kt: 385.81,
    ias_kt: 282.08,
    load_factor: 3.81,
    alt_ft: 19922.9,
    xedot: -269.0,
    yedot: 251.6,
    altdot: -537.0,
    velocity: 651.2,
    uvw: [616.9, 0.0, 208.4],
    thrust_lb: -617.8,
    lift_lb: 155575.0,
    drag_lb: 47119.5,
    cl: 1.09,
    energy_kft: 26.51,
    energy_rate: -760.54,
};

fn air(p: &Printed) -> skyward_atmos::AirData {
    skyward_atmos::us1976(ft(p.alt_ft), 0.0).unwrap()
}

#[test]
fn val_seed002_fig11_speeds() {
    for p in [&ATTACKER, &TARGET] {
        let v = ft(p.velocity);
        // Items 1–2: |v_e| and |(U, V, W)| equal VELOCITY.
        let ve = (p.xedot * p.xedot + p.yedot * p.yedot + p.altdot * p.altdot).sqrt();
        assert!((ve - p.velocity).abs() < 0.1, "{ve}");
        let vb = p.uvw.iter().map(|x| x * x).sum::<f64>().sqrt();
        assert!((vb - p.velocity).abs() < 0.2, "{vb}");
        // Item 3: TAS in knots (the printed 496.45 is 837.9/1.68781 to the printout's rounding).
        assert!((m_s_to_kt(v) - p.tas_kt).abs() < 0.03, "{}", m_s_to_kt(v));
        // Item 4: Mach = V/c_s(H).
        let a = air(p);
        assert!((v / a.speed_of_sound_m_s - p.mach).abs() < 0.005);
        // Item 5: INDICATED AIR SPEED is the equivalent airspeed V·√σ.
        let eas_kt =
            m_s_to_kt(v * (a.density_kg_m3 / skyward_atmos::us1976::density_sl_std_kg_m3()).sqrt());
        println!(
            "Figure 11: TAS {:.3} ({}) kt, Mach {:.4} ({}), EAS {eas_kt:.2} (IAS {}) kt",
            m_s_to_kt(v),
            p.tas_kt,
            v / a.speed_of_sound_m_s,
            p.mach,
            p.ias_kt
        );
        assert!((eas_kt - p.ias_kt).abs() < 0.2, "{eas_kt} vs {}", p.ias_kt);
    }
}

#[test]
fn val_seed002_fig11_energy_and_energy_rate() {
    // Item 6: E = H + V²/(2g) with g = 32.17 ft/s² → 29.01 / 26.51 kft.
    assert!((G_SEED002_M_S2 / M_PER_FT - 32.17).abs() < 1e-12);
    let mut weights_lb = Vec::new();
    for p in [&ATTACKER, &TARGET] {
        let e_kft = specific_energy_m(ft(p.alt_ft), ft(p.velocity)) / M_PER_FT / 1000.0;
        println!("Figure 11: E {e_kft:.4} ({}) kft", p.energy_kft);
        assert!((e_kft - p.energy_kft).abs() < 0.005, "{e_kft}");
        // Item 7: P_s = V(T − D)/W: the printed rates give one weight for both aircraft.
        let w_lb = ft(p.velocity) * (p.thrust_lb - p.drag_lb) / ft(p.energy_rate);
        weights_lb.push(w_lb);
        let ps = specific_excess_power_m_s(
            ft(p.velocity),
            lbf_to_n(p.thrust_lb),
            lbf_to_n(p.drag_lb),
            lbf_to_n(40_873.0),
        );
        assert!(
            (ps / M_PER_FT - p.energy_rate).abs() < 0.05,
            "{}",
            ps / M_PER_FT
        );
    }
    println!("Figure 11: weight from P_s {weights_lb:.1?} lb");
    assert!((weights_lb[0] - 40_872.0).abs() < 1.0, "{weights_lb:?}");
    assert!((weights_lb[1] - 40_874.0).abs() < 1.0, "{weights_lb:?}");
}

#[test]
fn val_seed002_fig11_load_factor_and_lift_coefficient() {
    let w_n = lbf_to_n(40_873.0);
    for p in [&ATTACKER, &TARGET] {
        let a = air(p);
        let qbar = 0.5 * a.density_kg_m3 * ft(p.velocity).powi(2);
        // Item 10: C SUB L = n_cmd·W/(q̄ S) with S = 530 ft² (both aircraft).
        let cl = lift_coefficient(p.load_factor, w_n, qbar, TestJet::WING_AREA_M2);
        println!("Figure 11: C_L = nW/(qS) {cl:.4} ({})", p.cl);
        assert!((cl - p.cl).abs() < 0.006, "{cl}");
    }
    // Items 8–9 (target, maneuver mode): n = L/W = 3.806 and C_L = L/(q̄S) = 1.090.
    let a = air(&TARGET);
    let qbar = 0.5 * a.density_kg_m3 * ft(TARGET.velocity).powi(2);
    let n = TARGET.lift_lb / 40_873.0;
    assert!((n - 3.806).abs() < 0.001 && (n - TARGET.load_factor).abs() < 0.005);
    let cl = lift_coefficient(1.0, lbf_to_n(TARGET.lift_lb), qbar, TestJet::WING_AREA_M2);
    assert!((cl - 1.090).abs() < 0.002, "{cl}");
    // The attacker is in a transition roll: its held lift is ≈ n_max·W (5.44 vs 5.46), not 3.08 W.
    assert!((ATTACKER.lift_lb / 40_873.0 - 5.44).abs() < 0.005);
}
