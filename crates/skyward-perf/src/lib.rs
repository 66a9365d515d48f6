//! # skyward-perf
//!
//! Point-mass aircraft performance with thrust-vector control (seed 001, spec perf-tvc),
//! written against [`skyward_aircraft::PointPerformance`] so that any model form implementing
//! it gets every quantity.
//!
//! ```text
//! (Mach, pressure altitude) ─▶ FlightPoint (V, q̄; US 1976 = NASA 1962 below 20 km)
//!        │  + power setting, load factor n, nozzle δN, Case
//!        ▼
//! equations::balance  — lift balance (eqs 42/68/74) solved for α, drag (eq 16),
//!                       axial force F_g cos ε − D − (F_g − F_N) (eqs 23/41/66/72, 81–87)
//!        ▼
//! quantities          — P_s at n g (§6.8), sustained n and turn rate (§6.9–6.10),
//!                       instantaneous turn rate (§6.8), cruise throttle (§6.2–6.3)
//!        ▼
//! optimise            — the nozzle angle δN*: Brent (default) or the seed's equal-interval
//!                       search + three-point quadratic (eqs 88–97); best of all samples
//!        ▼
//! grid / envelope /   — P_s on a Mach × altitude grid (parallel, deterministic), the
//! doghouse              sustained envelope (P_s = 0, refined by bisection) per load factor,
//!                       turn rate vs Mach at an altitude (sustained, lift, structure, corner)
//! ```
//!
//! | seed 001 | here |
//! |---|---|
//! | eq 19 ε = δN + τ + α | [`equations::balance`] |
//! | eqs 23/41/66/72 axial force, 25/42/68/74 lift balance, ν = 0 | [`equations::balance`] |
//! | eqs 44–46, 76–80 traditional (Case 1) | [`equations::balance`] with [`Case::Traditional`] |
//! | eq 26 trim | [`equations::balance`] through `PointPerformance::canard_trim` (the simple model runs with the canard off, spec §13.3) |
//! | eqs 81–87 NSEG bookkeeping | [`bookkeeping`] (equal to the complete form, tested) |
//! | eqs 88–97 equal-interval + quadratic | [`optimise::seed_search`] |
//! | §10 Cases 1–3 | [`Case`] |
//!
//! ## Choices where the seed is silent
//! * **g** is the standard gravity [`G_M_S2`] = 9.806 65 m/s² (32.174 ft/s²), the value of
//!   spec §13.3's reference values (a turn rate there moves 0.08 % with 32.2). The Errata note
//!   that the seed's own Tables I–IX fit 32.2 ft/s² to their rounding; the study reproducing
//!   them may pass that value, nothing here hides it.
//! * **Altitude is pressure altitude**: the geopotential height of the standard atmosphere
//!   (spec Errata). [`FlightPoint::new`] converts it to the geometric altitude that
//!   `skyward_atmos::us1976` takes, so the pressure is exactly the standard pressure at that
//!   pressure altitude. US 1976 and the seed's NASA 1962 atmosphere agree below 20 km.
//! * The load factor of the complete equations is n = (L_aero + F_g sin ε)/W (spec §14 item 10);
//!   C_Lmax applies to the aerodynamic C_L (item 11).
#![warn(missing_docs)]

pub mod bookkeeping;
pub mod case;
pub mod doghouse;
pub mod envelope;
pub mod equations;
pub mod error;
pub mod grid;
pub mod optimise;
pub mod point;
pub mod quantities;

pub use case::{Case, Constraint};
pub use error::PerfError;
pub use optimise::{Method, NozzleBounds, OptimiserSettings};
pub use point::FlightPoint;

/// Gravity used by every performance quantity, m/s²: standard gravity g0 (32.174 ft/s²); see
/// the crate docs for why not the seed tables' 32.2 ft/s².
pub const G_M_S2: f64 = skyward_core::units::G0_M_S2;
