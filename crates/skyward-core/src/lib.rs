//! # skyward-core
//!
//! Shared mathematics for every Skyward system: unit conversions at the boundary
//! ([`units`]), reference frames and rotations, quaternions, fixed-step integrators and
//! lookup tables. Everything inside is SI (m, kg, s, N, rad).
//!
//! ```
//! use skyward_core::units::{ft_to_m, kt_to_m_s};
//! assert!((ft_to_m(1000.0) - 304.8).abs() < 1e-12);
//! assert!((kt_to_m_s(1.0) - 1852.0 / 3600.0).abs() < 1e-15);
//! ```
#![warn(missing_docs)]

pub mod units;
