//! Fire cones of the three weapons (FIRCON, spec aml-combat §4.6).

pub use skyward_aircraft::aml_fighter::file::WEAPON_COUNT;
pub use skyward_aircraft::aml_fighter::Weapon;
use skyward_core::units::M_PER_FT;

/// A weapon envelope from the file units (ft, deg), as the aircraft file's `[[weapon]]`.
pub fn weapon_ft_deg(
    name: &str,
    range_min_ft: f64,
    range_max_ft: f64,
    dev_max_deg: f64,
    ao_max_deg: f64,
) -> Weapon {
    Weapon {
        name: name.to_owned(),
        range_min_m: range_min_ft * M_PER_FT,
        range_max_m: range_max_ft * M_PER_FT,
        dev_max_rad: dev_max_deg.to_radians(),
        ao_max_rad: ao_max_deg.to_radians(),
    }
}

/// `true` when `range_m` is inside the weapon's `[R_min, R_max]`.
pub fn in_range(weapon: &Weapon, range_m: f64) -> bool {
    range_m >= weapon.range_min_m && range_m <= weapon.range_max_m
}

/// The spec's placeholder envelopes (§4.6 `[DESIGN PROPOSAL – not in source]`; the DATA
/// statements are not in the seed): W1 gun-like 500–3000 ft, 20°, 180°; W2 rear-aspect
/// IR-missile-like 3000–9000 ft, 15°, 30°; W3 longer range 6000–12000 ft, 10°, 45°.
/// They respect the sample constraints of §4.6 (the Figure 12 target inside W1, W1 not
/// inside the 60°/60° offensive cone, no Figure 13 trial state inside any envelope).
pub fn placeholder_envelopes() -> [Weapon; WEAPON_COUNT] {
    [
        weapon_ft_deg("W1", 500.0, 3000.0, 20.0, 180.0),
        weapon_ft_deg("W2", 3000.0, 9000.0, 15.0, 30.0),
        weapon_ft_deg("W3", 6000.0, 12000.0, 10.0, 45.0),
    ]
}

/// FIRCON's answer: which weapons' conditions hold (`FIRYES` = any).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct FireSolution {
    /// Per weapon W1…W3.
    pub weapons: [bool; WEAPON_COUNT],
}

impl FireSolution {
    /// `FIRYES = 1`: some weapon can fire.
    pub fn any(&self) -> bool {
        self.weapons.iter().any(|&w| w)
    }
}

/// FIRCON: which of the weapons can fire at range `range_m` with the own deviation angle and
/// angle off (spec §4.6, definitions §4.17).
#[doc(alias = "FIRCON")]
pub fn fire_solution(
    weapons: &[Weapon; WEAPON_COUNT],
    range_m: f64,
    deviation_rad: f64,
    angle_off_rad: f64,
) -> FireSolution {
    FireSolution {
        weapons: core::array::from_fn(|k| {
            weapons[k].contains(range_m, deviation_rad, angle_off_rad)
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figure_12_target_is_inside_weapon_1_only() {
        // Figure 12 (t = 58 s): R = 2167.9 ft, target dev 15.27°, AO 10.75°.
        let f = fire_solution(
            &placeholder_envelopes(),
            2167.9 * M_PER_FT,
            15.27f64.to_radians(),
            10.75f64.to_radians(),
        );
        assert_eq!(f.weapons, [true, false, false]);
        assert!(f.any());
        // The attacker (dev 167.29°, AO 173.07°) cannot fire.
        let f = fire_solution(
            &placeholder_envelopes(),
            2167.9 * M_PER_FT,
            167.29f64.to_radians(),
            173.07f64.to_radians(),
        );
        assert!(!f.any());
    }

    #[test]
    fn weapon_1_is_not_inside_the_offensive_cone_and_no_figure_13_state_fires() {
        // §4.6 (ii): the target's W1 time exceeds its offensive time, so W1 reaches outside
        // the 60°/60° cone.
        let w = placeholder_envelopes();
        assert!(w[0].ao_max_rad > 60f64.to_radians() || w[0].dev_max_rad > 60f64.to_radians());
        // §4.6 (iv): Figure 13 trial ranges 13.7–15.8 kft are beyond every envelope.
        for r_ft in [13_677.0, 14_159.0, 15_754.0] {
            assert!(w.iter().all(|e| !in_range(e, r_ft * M_PER_FT)));
        }
    }

    #[test]
    fn boundaries_are_inclusive() {
        let e = weapon_ft_deg("W1", 500.0, 3000.0, 20.0, 180.0);
        assert!(e.contains(500.0 * M_PER_FT, 20f64.to_radians(), -1.0));
        assert!(!e.contains(499.9 * M_PER_FT, 0.0, 0.0));
        assert!(!e.contains(1000.0 * M_PER_FT, 20.01f64.to_radians(), 0.0));
    }
}
