//! The acceptance checks of issue 10 item 6 on a [`ComparisonRow`] set: the Case-1 fit, the
//! predicted thrust-vectoring gains, and the identities of the seed's tables. Each check
//! counts what passes and lists every miss with its reason (what `perf tables` prints).

use skyward_aircraft::PowerSetting;

use super::calibrate::{PS_TOLERANCE_FPS, RELATIVE_TOLERANCE};
use super::reference::Quantity;
use super::tables::ComparisonRow;

/// Required share of Case-1 entries within tolerance.
pub const CASE1_REQUIRED_SHARE: f64 = 0.80;
/// Required share of gains within a factor of [`GAIN_FACTOR`].
pub const GAIN_REQUIRED_SHARE: f64 = 0.70;
/// Allowed factor between our gain and the seed's.
pub const GAIN_FACTOR: f64 = 1.5;

/// One entry that misses a check.
#[derive(Debug, Clone, PartialEq)]
pub struct Miss {
    /// Table, power, quantity (`III max-ab sustained_load_factor`).
    pub entry: String,
    /// Why it misses.
    pub reason: String,
}

/// The outcome of one check.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// Short name.
    pub name: &'static str,
    /// Entries that pass.
    pub passed: usize,
    /// Entries checked.
    pub total: usize,
    /// Required share of `total` (1.0: every entry).
    pub required_share: f64,
    /// The worst error, in words.
    pub worst: String,
    /// Every miss.
    pub misses: Vec<Miss>,
}

impl Check {
    /// Whether the check meets its required share.
    pub fn ok(&self) -> bool {
        self.total > 0 && self.passed as f64 >= self.required_share * self.total as f64 - 1e-9
    }
}

fn label(r: &ComparisonRow) -> String {
    format!("{} {} {}", r.table, r.power.as_str(), r.quantity.key())
}

/// Print resolution of the seed's tables per quantity (half a unit is its rounding).
pub fn resolution(q: Quantity) -> f64 {
    match q {
        Quantity::SpecificExcessPower(_) => 1.0,
        Quantity::SustainedLoadFactor => 0.01,
        Quantity::SustainedTurnRate | Quantity::ThrustRequired3g => 0.1,
    }
}

/// The rows of `case` grouped per entry, in the order of `rows`.
fn per_entry(rows: &[ComparisonRow]) -> Vec<[&ComparisonRow; 3]> {
    rows.chunks(3)
        .filter(|c| c.len() == 3 && c[0].case == 1 && c[1].case == 2 && c[2].case == 3)
        .map(|c| [&c[0], &c[1], &c[2]])
        .collect()
}

/// Case 1 within ±5 % (P_s within ±15 ft/s), for at least 80 % of the entries (a "—" entry
/// passes when ours is not sustainable either).
pub fn case1_fit(rows: &[ComparisonRow]) -> Check {
    let mut c = Check {
        name: "Case 1 within ±5 % (P_s ±15 ft/s) for ≥ 80 % of entries",
        passed: 0,
        total: 0,
        required_share: CASE1_REQUIRED_SHARE,
        worst: String::new(),
        misses: Vec::new(),
    };
    let mut worst = 0.0_f64;
    for r in rows.iter().filter(|r| r.case == 1) {
        c.total += 1;
        match (r.seed_value, r.value) {
            (None, None) => c.passed += 1,
            (Some(s), Some(v)) => {
                let err = v - s;
                let ps = matches!(r.quantity, Quantity::SpecificExcessPower(_));
                let rel = err / s.abs().max(1e-9);
                let ok = rel.abs() <= RELATIVE_TOLERANCE || (ps && err.abs() <= PS_TOLERANCE_FPS);
                let score = if ps {
                    (err.abs() / (RELATIVE_TOLERANCE * s.abs()).max(PS_TOLERANCE_FPS)).abs()
                } else {
                    rel.abs() / RELATIVE_TOLERANCE
                };
                if score > worst {
                    worst = score;
                    c.worst = format!(
                        "{}: seed {s}, ours {v:.2} ({:+.1} %)",
                        label(r),
                        100.0 * rel
                    );
                }
                if ok {
                    c.passed += 1;
                } else {
                    c.misses.push(Miss {
                        entry: label(r),
                        reason: format!(
                            "Case 1 seed {s}, ours {v:.2}: {:+.1} % ({:+.1} abs) outside ±5 %{}",
                            100.0 * rel,
                            err,
                            if ps { " and ±15 ft/s" } else { "" }
                        ),
                    });
                }
            }
            (Some(s), None) => c.misses.push(Miss {
                entry: label(r),
                reason: format!("Case 1 seed {s}, ours not sustainable"),
            }),
            (None, Some(v)) => c.misses.push(Miss {
                entry: label(r),
                reason: format!("Case 1 seed —, ours {v:.2}"),
            }),
        }
    }
    c
}

/// The gain of vectoring in the better direction (Case 3 − Case 1; thrust required reversed).
fn gain(q: Quantity, c1: f64, c3: f64) -> f64 {
    if q.larger_is_better() {
        c3 - c1
    } else {
        c1 - c3
    }
}

/// The predicted gains Case 3 − Case 1: the seed's sign everywhere (a seed gain of 0 needs
/// ours within one print unit), and within a factor 1.5 for ≥ 70 % of the entries whose seed
/// gain is at least 0.1 g, 0.3 °/s or 10 ft/s. Returns (sign check, factor check).
pub fn gains(rows: &[ComparisonRow]) -> (Check, Check) {
    let mut sign = Check {
        name: "vectoring gain (Case 3 − Case 1) has the seed's sign",
        passed: 0,
        total: 0,
        required_share: 1.0,
        worst: String::new(),
        misses: Vec::new(),
    };
    let mut factor = Check {
        name: "vectoring gain within a factor 1.5 for ≥ 70 % of large seed gains",
        passed: 0,
        total: 0,
        required_share: GAIN_REQUIRED_SHARE,
        worst: String::new(),
        misses: Vec::new(),
    };
    let (mut worst_sign, mut worst_factor) = (0.0_f64, 1.0_f64);
    for [r1, _, r3] in per_entry(rows) {
        let q = r1.quantity;
        let (Some(s1), Some(s3), Some(o1), Some(o3)) =
            (r1.seed_value, r3.seed_value, r1.value, r3.value)
        else {
            continue;
        };
        let seed_gain = gain(q, s1, s3);
        let ours = gain(q, o1, o3);
        sign.total += 1;
        let unit = resolution(q);
        let sign_ok = if seed_gain == 0.0 {
            ours.abs() <= unit
        } else {
            ours * seed_gain > 0.0
        };
        if sign_ok {
            sign.passed += 1;
        } else {
            // A seed gain of one print unit is a true gain between 0 and 2 units.
            let rounding = if seed_gain.abs() <= unit && ours.abs() < unit {
                " (both within one print unit of 0)"
            } else {
                ""
            };
            sign.misses.push(Miss {
                entry: label(r1),
                reason: format!(
                    "gain seed {seed_gain:+.2}, ours {ours:+.3}: sign differs{rounding}"
                ),
            });
        }
        let off = if seed_gain == 0.0 {
            ours.abs() / unit
        } else if ours * seed_gain > 0.0 {
            0.0
        } else {
            1.0 + (ours - seed_gain).abs() / seed_gain.abs()
        };
        if off > worst_sign {
            worst_sign = off;
            sign.worst = format!("{}: seed {seed_gain:+.2}, ours {ours:+.3}", label(r1));
        }
        let threshold = match q {
            Quantity::SpecificExcessPower(_) => 10.0,
            Quantity::SustainedLoadFactor => 0.1,
            Quantity::SustainedTurnRate => 0.3,
            Quantity::ThrustRequired3g => f64::INFINITY,
        };
        if seed_gain >= threshold {
            factor.total += 1;
            let ratio = ours / seed_gain;
            let ok = (1.0 / GAIN_FACTOR..=GAIN_FACTOR).contains(&ratio);
            let how_far = if ratio > 0.0 {
                ratio.max(1.0 / ratio)
            } else {
                f64::INFINITY
            };
            if how_far > worst_factor {
                worst_factor = how_far;
                factor.worst = format!(
                    "{}: seed gain {seed_gain:+.2}, ours {ours:+.2} (×{ratio:.2})",
                    label(r1)
                );
            }
            if ok {
                factor.passed += 1;
            } else {
                factor.misses.push(Miss {
                    entry: label(r1),
                    reason: format!(
                        "gain seed {seed_gain:+.2}, ours {ours:+.2}: ratio {ratio:.2} outside 1/1.5…1.5"
                    ),
                });
            }
        }
    }
    if sign.worst.is_empty() {
        sign.worst = "every sign agrees".into();
    }
    (sign, factor)
}

/// The identities: Case 3 ≥ Case 2 (ours, every entry; reversed for thrust required), Case 2
/// ≥ Case 1 where the seed shows it, the three Cases agree at 1 g within 1 ft/s, the optimum
/// nozzle angle grows with the load factor, the 9 g cap binds in Table III (max A/B, Cases 2
/// and 3). A tolerance of half the seed's print unit absorbs solver noise.
pub fn identities(rows: &[ComparisonRow]) -> Vec<Check> {
    let mk = |name| Check {
        name,
        passed: 0,
        total: 0,
        required_share: 1.0,
        worst: String::new(),
        misses: Vec::new(),
    };
    let mut c32 = mk("Case 3 ≥ Case 2 (thrust required ≤)");
    let mut c21 = mk("Case 2 ≥ Case 1 where the seed shows it");
    let mut one_g = mk("P_s at 1 g: Cases 1–3 agree within 1 ft/s");
    let mut nozzle = mk("optimum nozzle angle grows with the load factor");
    let mut cap = mk("9 g cap binds in Table III max A/B (Cases 2, 3)");
    let better = |q: Quantity, a: f64, b: f64| gain(q, b, a); // a − b in the better sense
    let entries = per_entry(rows);
    let mut worst_spread = 0.0_f64;
    for [r1, r2, r3] in &entries {
        let q = r1.quantity;
        let tol = 0.5 * resolution(q);
        if let (Some(v2), Some(v3)) = (r2.value, r3.value) {
            c32.total += 1;
            if better(q, v3, v2) >= -tol {
                c32.passed += 1;
            } else {
                c32.misses.push(Miss {
                    entry: label(r1),
                    reason: format!("Case 3 {v3:.3} worse than Case 2 {v2:.3}"),
                });
            }
        }
        if let (Some(s1), Some(s2), Some(v1), Some(v2)) =
            (r1.seed_value, r2.seed_value, r1.value, r2.value)
        {
            if better(q, s2, s1) >= 0.0 {
                c21.total += 1;
                if better(q, v2, v1) >= -tol {
                    c21.passed += 1;
                } else {
                    c21.misses.push(Miss {
                        entry: label(r1),
                        reason: format!(
                            "seed Case 2 {s2} ≥ Case 1 {s1}, ours Case 2 {v2:.3} < Case 1 {v1:.3}"
                        ),
                    });
                }
            }
        }
        if q == Quantity::SpecificExcessPower(1) {
            if let (Some(v1), Some(v2), Some(v3)) = (r1.value, r2.value, r3.value) {
                one_g.total += 1;
                let spread = v1.max(v2).max(v3) - v1.min(v2).min(v3);
                if spread > worst_spread {
                    worst_spread = spread;
                    one_g.worst = format!("{}: {spread:.2} ft/s", label(r1));
                }
                if spread <= 1.0 {
                    one_g.passed += 1;
                } else {
                    one_g.misses.push(Miss {
                        entry: label(r1),
                        reason: format!(
                            "Cases 1–3 {v1:.1}, {v2:.1}, {v3:.1}: spread {spread:.2} ft/s"
                        ),
                    });
                }
            }
        }
        if r1.table == "III"
            && r1.power == PowerSetting::MaxAfterburner
            && q == Quantity::SustainedLoadFactor
        {
            for r in [r2, r3] {
                cap.total += 1;
                match r.value {
                    Some(v) if (v - 9.0).abs() < 1e-6 => cap.passed += 1,
                    v => cap.misses.push(Miss {
                        entry: label(r),
                        reason: format!("Case {} sustained n {v:?}, the seed 9.00 (cap)", r.case),
                    }),
                }
            }
        }
    }
    // Nozzle angle of the P_s rows at increasing n, per table and power.
    let mut groups: Vec<NozzleGroup> = Vec::new();
    for [_, _, r3] in &entries {
        if let Quantity::SpecificExcessPower(n) = r3.quantity {
            match groups
                .iter_mut()
                .find(|(t, p, _)| *t == r3.table && *p == r3.power)
            {
                Some(g) => g.2.push((n, r3.nozzle_deg)),
                None => groups.push((r3.table.clone(), r3.power, vec![(n, r3.nozzle_deg)])),
            }
        }
    }
    for (table, power, mut v) in groups {
        v.sort_by_key(|(n, _)| *n);
        nozzle.total += 1;
        if v.windows(2).all(|w| w[1].1 >= w[0].1 - 0.05) {
            nozzle.passed += 1;
        } else {
            nozzle.misses.push(Miss {
                entry: format!("{table} {}", power.as_str()),
                reason: format!("nozzle angles at n = {v:?} do not grow"),
            });
        }
    }
    for c in [&mut c32, &mut c21, &mut one_g, &mut nozzle, &mut cap] {
        if c.worst.is_empty() {
            c.worst = match c.misses.first() {
                Some(m) => format!("{}: {}", m.entry, m.reason),
                None => "none".into(),
            };
        }
    }
    vec![c32, c21, one_g, nozzle, cap]
}

/// Case-3 nozzle angles (load factor, deg) of one table and power.
type NozzleGroup = (String, PowerSetting, Vec<(u8, f64)>);

/// Every check: Case-1 fit, gain sign, gain factor, then the identities.
pub fn all_checks(rows: &[ComparisonRow]) -> Vec<Check> {
    let (sign, factor) = gains(rows);
    let mut out = vec![case1_fit(rows), sign, factor];
    out.extend(identities(rows));
    out
}
