//! Elementary functions without a libm call, for the hot path of the 6-DOF derivative.
//!
//! [`atan`] is a port of FreeBSD/Sun fdlibm `s_atan.c` (error < 1 ulp): argument reduction to
//! |x| < 7/16 with the breakpoints 7/16, 11/16, 19/16, 39/16 and fdlibm's degree-11 odd
//! polynomial (coefficients unchanged, evaluated by Estrin's scheme for latency), plain `f64`
//! arithmetic (no FMA), so it gives the same bits on every target.
//! [`atan2`] takes `atan(y/x)` for finite x > 0 and `±(π − atan|y/x|)` for finite x < 0 (what
//! fdlibm's `e_atan2.c` does there) and calls [`f64::atan2`] for zeros, infinities and NaN.
//!
//! Measured against `f64::atan2` (glibc) by the tests below: at most 1 ulp over the flight
//! range |y/x| ≤ 2 (≈ ±63°) and at most 2 ulp for any finite x > 0 (asserted, proptest and a
//! dense sweep).
//!
//! [`sin_cos`] uses fdlibm's `__kernel_sin` / `__kernel_cos` polynomials (`k_sin.c`,
//! `k_cos.c`, coefficients unchanged, Horner as there) for |x| ≤ π/4 — attitude angles of a
//! transport in normal flight, where no argument reduction is needed — and [`f64::sin_cos`]
//! otherwise. Within 1 ulp of glibc there (tests).
//!
//! [`asin`] is fdlibm `e_asin.c` for |x| < 0.5 (its rational approximation, error < 1 ulp;
//! sideslip and flight-path angles in normal flight) and [`f64::asin`] otherwise: inline, so
//! the 6-DOF stage does not spill its registers around a libm call.
//!
//! The polynomials and constants come from fdlibm, whose notice is preserved as it asks:
//!
//! > Copyright (C) 1993 by Sun Microsystems, Inc. All rights reserved.
//! >
//! > Developed at SunPro, a Sun Microsystems, Inc. business.
//! > Permission to use, copy, modify, and distribute this
//! > software is freely granted, provided that this notice
//! > is preserved.

// fdlibm's constants (shortest decimal forms of its hexadecimal words; checked in the tests).
const ATAN_HI: [f64; 4] = [
    0.4636476090008061,           // atan(0.5) hi
    core::f64::consts::FRAC_PI_4, // atan(1.0) hi
    0.982793723247329,            // atan(1.5) hi
    core::f64::consts::FRAC_PI_2, // atan(inf) hi
];
const ATAN_LO: [f64; 4] = [
    2.2698777452961687e-17,
    3.061616997868383e-17,
    1.3903311031230998e-17,
    6.123233995736766e-17,
];
const AT: [f64; 11] = [
    0.3333333333333293,
    -0.19999999999876483,
    0.14285714272503466,
    -0.11111110405462356,
    0.09090887133436507,
    -0.0769187620504483,
    0.06661073137387531,
    -0.058335701337905735,
    0.049768779946159324,
    -0.036531572744216916,
    0.016285820115365782,
];

/// 2^66 (high word 0x44100000).
const TWO_POW_66: f64 = 73_786_976_294_838_206_464.0;
/// 2^-27 (high word 0x3e400000).
const TWO_POW_M27: f64 = 1.0 / 134_217_728.0;

/// Arctangent, rad, in (−π/2, π/2) (fdlibm `atan`, error < 1 ulp; NaN → NaN).
#[inline(always)]
pub fn atan(x: f64) -> f64 {
    // fdlibm compares the high word of |x| with 0x44100000, 0x3fdc0000, …; every breakpoint
    // has a zero low word, so comparing |x| itself with the breakpoint is the same test.
    let a = x.abs();
    let negative = x.is_sign_negative();
    if x.is_nan() {
        return x + x;
    }
    if a >= TWO_POW_66 {
        // atan(±∞) to within rounding.
        let z = ATAN_HI[3] + ATAN_LO[3];
        return if negative { -z } else { z };
    }
    let (id, t) = if a < 0.4375 {
        if a < TWO_POW_M27 {
            // |x| < 2^-27: atan x = x to within rounding (keeps the sign of zero).
            return x;
        }
        // |x| < 7/16
        (None, x)
    } else if a < 1.1875 {
        if a < 0.6875 {
            // 7/16 ≤ |x| < 11/16
            (Some(0), (2.0 * a - 1.0) / (2.0 + a))
        } else {
            // 11/16 ≤ |x| < 19/16
            (Some(1), (a - 1.0) / (a + 1.0))
        }
    } else if a < 2.4375 {
        // 19/16 ≤ |x| < 39/16
        (Some(2), (a - 1.5) / (1.0 + 1.5 * a))
    } else {
        // 39/16 ≤ |x| < 2^66
        (Some(3), -1.0 / a)
    };
    let z = t * t;
    let w = z * z;
    // fdlibm's two polynomials in w = t⁴, evaluated by Estrin's scheme instead of Horner's
    // (half the dependent multiply–add latency; the polynomials are a small correction to t,
    // so the different rounding inside them stays below the result's last place).
    let w2 = w * w;
    let w4 = w2 * w2;
    let p1 = (AT[0] + w * AT[2]) + w2 * (AT[4] + w * AT[6]) + w4 * (AT[8] + w * AT[10]);
    let p2 = (AT[1] + w * AT[3]) + w2 * (AT[5] + w * AT[7]) + w4 * AT[9];
    // t·(s1 + s2) with s1 = z·p1, s2 = w·p2 (fdlibm) as (t·z)·p1 + (t·w)·p2: the products
    // with t are formed while the polynomials are still being evaluated.
    let tz = t * z;
    let ts = tz * p1 + (tz * z) * p2;
    match id {
        None => t - ts,
        Some(i) => {
            let r = ATAN_HI[i] - ((ts - ATAN_LO[i]) - t);
            if negative {
                -r
            } else {
                r
            }
        }
    }
}

/// π split as fdlibm's `pi` + `pi_lo` (e_atan2.c).
const PI_LO: f64 = 1.2246467991473532e-16;

/// Four-quadrant arctangent of `y/x`, rad, like [`f64::atan2`]: [`atan`]`(y/x)` for finite
/// x > 0; for finite x < 0 and finite non-zero y, fdlibm's `π − atan|y/x|` (y > 0) or
/// `atan|y/x| − π` (y < 0) with π split in two; `f64::atan2` itself for zeros, infinities and
/// NaN. Within 2 ulp of `f64::atan2` (module doc).
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    if x > 0.0 && x <= f64::MAX {
        atan(y / x)
    } else {
        atan2_other(y, x)
    }
}

/// [`atan2`] outside the right half-plane, out of line (and marked cold) so the common x > 0
/// path stays small where it is inlined (the RK stage's α); still no libm call for x < 0.
#[cold]
#[inline(never)]
fn atan2_other(y: f64, x: f64) -> f64 {
    if (-f64::MAX..0.0).contains(&x) && y != 0.0 && y.is_finite() {
        let z = atan((y / x).abs());
        if y > 0.0 {
            core::f64::consts::PI - (z - PI_LO)
        } else {
            (z - PI_LO) - core::f64::consts::PI
        }
    } else {
        y.atan2(x)
    }
}

// fdlibm k_sin.c / k_cos.c coefficients (shortest decimal forms of their words; tested).
const SIN_S: [f64; 6] = [
    -0.16666666666666632,
    0.00833333333332249,
    -0.0001984126982985795,
    2.7557313707070068e-6,
    -2.5050760253406863e-8,
    1.58969099521155e-10,
];
const COS_C: [f64; 6] = [
    0.0416666666666666,
    -0.001388888888887411,
    2.480158728947673e-5,
    -2.7557314351390663e-7,
    2.087572321298175e-9,
    -1.1359647557788195e-11,
];

/// (sin x, cos x) of `x`, rad: fdlibm's kernels for |x| ≤ π/4 (no argument reduction, error
/// < 1 ulp), [`f64::sin_cos`] otherwise (and for NaN).
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= core::f64::consts::FRAC_PI_4 {
        (kernel_sin(x), kernel_cos(x))
    } else {
        sin_cos_fallback(x)
    }
}

#[cold]
#[inline(never)]
fn sin_cos_fallback(x: f64) -> (f64, f64) {
    x.sin_cos()
}

/// fdlibm `__kernel_sin(x, 0, 0)` for |x| ≤ π/4: x + x³·(S1 + x²·r).
#[inline(always)]
fn kernel_sin(x: f64) -> f64 {
    if x.abs() < TWO_POW_M27 {
        return x;
    }
    let z = x * x;
    let v = z * x;
    let r = SIN_S[1] + z * (SIN_S[2] + z * (SIN_S[3] + z * (SIN_S[4] + z * SIN_S[5])));
    x + v * (SIN_S[0] + z * r)
}

/// fdlibm `__kernel_cos(x, 0)` for |x| ≤ π/4: 1 − x²/2 with the correction fdlibm applies
/// to keep the rounding of 1 − x²/2 out of the result.
#[inline(always)]
fn kernel_cos(x: f64) -> f64 {
    if x.abs() < TWO_POW_M27 {
        return 1.0;
    }
    let z = x * x;
    let w = z * z;
    let r = z * (COS_C[0] + z * (COS_C[1] + z * COS_C[2]))
        + w * w * (COS_C[3] + z * (COS_C[4] + z * COS_C[5]));
    let hz = 0.5 * z;
    let one_minus = 1.0 - hz;
    one_minus + (((1.0 - one_minus) - hz) + z * r)
}

// fdlibm e_asin.c coefficients pS0…pS5, qS1…qS4 (shortest decimal forms; tested).
const ASIN_P: [f64; 6] = [
    0.16666666666666666,
    -0.3255658186224009,
    0.20121253213486293,
    -0.04005553450067941,
    0.0007915349942898145,
    3.479331075960212e-05,
];
const ASIN_Q: [f64; 4] = [
    -2.403394911734414,
    2.0209457602335057,
    -0.6882839716054533,
    0.07703815055590194,
];
/// 2^-26 (high word 0x3e500000).
const TWO_POW_M26: f64 = 1.0 / 67_108_864.0;

/// Arcsine, rad: fdlibm's `x + x·P(x²)/Q(x²)` for |x| < 0.5 (error < 1 ulp), [`f64::asin`]
/// otherwise (and for NaN).
#[inline(always)]
pub fn asin(x: f64) -> f64 {
    let a = x.abs();
    if a < 0.5 {
        if a < TWO_POW_M26 {
            return x;
        }
        let t = x * x;
        let p = t
            * (ASIN_P[0]
                + t * (ASIN_P[1]
                    + t * (ASIN_P[2] + t * (ASIN_P[3] + t * (ASIN_P[4] + t * ASIN_P[5])))));
        let q = 1.0 + t * (ASIN_Q[0] + t * (ASIN_Q[1] + t * (ASIN_Q[2] + t * ASIN_Q[3])));
        x + x * (p / q)
    } else {
        asin_fallback(x)
    }
}

#[cold]
#[inline(never)]
fn asin_fallback(x: f64) -> f64 {
    x.asin()
}

/// Distance in units in the last place between two finite `f64` of the same sign (test aid).
#[doc(hidden)]
pub fn ulp_distance(a: f64, b: f64) -> u64 {
    let key = |v: f64| {
        let bits = v.to_bits() as i64;
        if bits < 0 {
            i64::MIN - bits
        } else {
            bits
        }
    };
    key(a).abs_diff(key(b))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn max_ulps_sweep(range: f64, n: usize) -> u64 {
        let mut worst = 0;
        for i in 0..=n {
            let r = -range + 2.0 * range * i as f64 / n as f64;
            for x in [1e-3, 0.7, 1.0, 231.153_227_773_905, 3.0e4] {
                let y = r * x;
                worst = worst.max(ulp_distance(atan2(y, x), y.atan2(x)));
            }
        }
        worst
    }

    #[test]
    fn left_half_plane_within_two_ulp() {
        let mut worst = 0;
        let n = 200_000;
        for i in 0..=n {
            let a = -core::f64::consts::PI + 2.0 * core::f64::consts::PI * i as f64 / n as f64;
            for r in [1e-3, 1.0, 231.153_227_773_905] {
                let (y, x) = (r * a.sin(), r * a.cos());
                if x < 0.0 {
                    worst = worst.max(ulp_distance(atan2(y, x), y.atan2(x)));
                }
            }
        }
        for (y, x) in [
            (1e-300, -1.0),
            (-1e-300, -1.0),
            (1e300, -1e-300),
            (-1.0, -1e-300),
        ] {
            worst = worst.max(ulp_distance(atan2(y, x), y.atan2(x)));
        }
        println!("max ulp for x < 0: {worst}");
        assert!(worst <= 2, "{worst}");
        assert_eq!(PI_LO.to_bits(), 0x3ca1_a626_3314_5c07);
    }

    #[test]
    fn sweep_flight_range_within_one_ulp() {
        let w = max_ulps_sweep(2.0, 400_000);
        println!("max ulp |y/x| ≤ 2: {w}");
        assert!(w <= 1, "{w}");
    }

    #[test]
    fn sweep_wide_range_within_two_ulp() {
        let w = max_ulps_sweep(1e6, 400_000);
        println!("max ulp |y/x| ≤ 1e6: {w}");
        assert!(w <= 2, "{w}");
    }

    #[test]
    fn constants_are_fdlibm_words() {
        let words: [u64; 19] = [
            0x3fddac670561bb4f,
            0x3fe921fb54442d18,
            0x3fef730bd281f69b,
            0x3ff921fb54442d18,
            0x3c7a2b7f222f65e2,
            0x3c81a62633145c07,
            0x3c7007887af0cbbd,
            0x3c91a62633145c07,
            0x3fd555555555550d,
            0xbfc999999998ebc4,
            0x3fc24924920083ff,
            0xbfbc71c6fe231671,
            0x3fb745cdc54c206e,
            0xbfb3b0f2af749a6d,
            0x3fb10d66a0d03d51,
            0xbfadde2d52defd9a,
            0x3fa97b4b24760deb,
            0xbfa2b4442c6a6c2f,
            0x3f90ad3ae322da11,
        ];
        let ours = ATAN_HI
            .iter()
            .chain(&ATAN_LO)
            .chain(&AT)
            .map(|c| c.to_bits());
        assert!(ours.eq(words));
    }

    #[test]
    fn sin_cos_within_one_ulp_of_std_over_a_quarter_turn() {
        let mut worst = (0u64, 0u64);
        let n = 400_000;
        for i in 0..=n {
            let x = -core::f64::consts::FRAC_PI_4 * (1.0 - 2.0 * i as f64 / n as f64);
            let (s, c) = sin_cos(x);
            worst.0 = worst.0.max(ulp_distance(s, x.sin()));
            worst.1 = worst.1.max(ulp_distance(c, x.cos()));
        }
        println!(
            "sin_cos max ulp on [-pi/4, pi/4]: sin {}, cos {}",
            worst.0, worst.1
        );
        assert!(worst.0 <= 1 && worst.1 <= 1, "{worst:?}");
        for x in [0.0, -0.0, 1e-300, 3.0, -100.0, 1e9] {
            let (s, c) = sin_cos(x);
            assert!(
                ulp_distance(s, x.sin()) <= 1 && ulp_distance(c, x.cos()) <= 1,
                "{x}"
            );
            assert_eq!(s.is_sign_negative(), x.sin().is_sign_negative(), "{x}");
        }
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::NAN).1.is_nan());
    }

    #[test]
    fn sin_cos_constants_are_fdlibm_words() {
        let words: [u64; 12] = [
            0xbfc5555555555549,
            0x3f8111111110f8a6,
            0xbf2a01a019c161d5,
            0x3ec71de357b1fe7d,
            0xbe5ae5e68a2b9ceb,
            0x3de5d93a5acfd57c,
            0x3fa555555555554c,
            0xbf56c16c16c15177,
            0x3efa01a019cb1590,
            0xbe927e4f809c52ad,
            0x3e21ee9ebdb4b1c4,
            0xbda8fae9be8838d4,
        ];
        let ours = SIN_S.iter().chain(&COS_C).map(|c| c.to_bits());
        assert!(ours.eq(words));
    }

    #[test]
    fn asin_within_one_ulp_of_std() {
        let mut worst = 0;
        let n = 400_000;
        for i in 0..=n {
            let x = -1.0 + 2.0 * i as f64 / n as f64;
            worst = worst.max(ulp_distance(asin(x), x.asin()));
        }
        println!("asin max ulp on [-1, 1]: {worst}");
        assert!(worst <= 1, "{worst}");
        for x in [
            0.0,
            -0.0,
            1e-300,
            -1e-20,
            0.4999999999999999,
            0.5,
            -1.0,
            1.0,
        ] {
            assert!(ulp_distance(asin(x), x.asin()) <= 1, "{x}");
        }
        assert_eq!(asin(-0.0).to_bits(), (-0.0f64).to_bits());
        assert!(asin(f64::NAN).is_nan() && asin(1.5).is_nan());
        let words = [
            0x3fc5555555555555u64,
            0xbfd4d61203eb6f7d,
            0x3fc9c1550e884455,
            0xbfa48228b5688f3b,
            0x3f49efe07501b288,
            0x3f023de10dfdf709,
            0xc0033a271c8a2d4b,
            0x40002ae59c598ac8,
            0xbfe6066c1b8d0159,
            0x3fb3b8c5b12e9282,
        ];
        assert!(ASIN_P.iter().chain(&ASIN_Q).map(|c| c.to_bits()).eq(words));
        assert_eq!(TWO_POW_M26.to_bits(), 0x3e50_0000_0000_0000);
    }

    #[test]
    fn breakpoints_are_fdlibm_high_words() {
        assert_eq!(TWO_POW_66.to_bits(), 0x4410_0000_0000_0000);
        assert_eq!(TWO_POW_M27.to_bits(), 0x3e40_0000_0000_0000);
        assert_eq!(0.4375f64.to_bits(), 0x3fdc_0000_0000_0000);
        assert_eq!(0.6875f64.to_bits(), 0x3fe6_0000_0000_0000);
        assert_eq!(1.1875f64.to_bits(), 0x3ff3_0000_0000_0000);
        assert_eq!(2.4375f64.to_bits(), 0x4003_8000_0000_0000);
    }

    #[test]
    fn special_values_match_std() {
        for (y, x) in [
            (0.0, 1.0),
            (-0.0, 1.0),
            (1.0, 0.0),
            (1.0, -0.0),
            (-1.0, -1.0),
            (1.0, f64::INFINITY),
            (f64::INFINITY, 1.0),
            (f64::INFINITY, f64::INFINITY),
            (1e300, 1e-300),
            (1e-300, 1e300),
        ] {
            let (a, b) = (atan2(y, x), y.atan2(x));
            assert!(ulp_distance(a, b) <= 2, "{y} {x}: {a} vs {b}");
        }
        assert!(atan2(f64::NAN, 1.0).is_nan());
        assert!(atan2(1.0, f64::NAN).is_nan());
        assert!(atan(f64::NAN).is_nan());
        assert_eq!(atan(f64::INFINITY), core::f64::consts::FRAC_PI_2);
        assert_eq!(atan(-0.0).to_bits(), (-0.0f64).to_bits());
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20_000))]
        #[test]
        fn atan2_within_two_ulp_of_std(y in -1e8f64..1e8, x in 1e-6f64..1e8) {
            let (a, b) = (atan2(y, x), y.atan2(x));
            prop_assert!(ulp_distance(a, b) <= 2, "{} {}: {} vs {}", y, x, a, b);
        }

        #[test]
        fn atan2_flight_range_within_one_ulp(alpha in -1.1f64..1.1, v in 1.0f64..400.0) {
            let (y, x) = (v * alpha.sin(), v * alpha.cos());
            let (a, b) = (atan2(y, x), y.atan2(x));
            prop_assert!(ulp_distance(a, b) <= 1, "{} {}: {} vs {}", y, x, a, b);
        }

        #[test]
        fn atan_within_one_ulp_of_std(t in -1e20f64..1e20) {
            prop_assert!(ulp_distance(atan(t), t.atan()) <= 1);
        }
    }
}
