//! # skyward-daveml
//!
//! A reader for vehicle models in the AIAA S-119 / DAVE-ML 2.0 format (the form NASA's NESC
//! check-cases publish their brick, cannonball and F-16 models in), on the `roxmltree` XML
//! parser. A file is read and compiled once into a [`Model`]: every `variableDef`, the
//! MathML-content calculations as expression trees over variable indices, the gridded tables
//! with their functions' limits and extrapolation rules, and an evaluation order (topological
//! sort of the dependencies). Evaluation then allocates nothing and looks up no string.
//!
//! | module | concept |
//! |---|---|
//! | `read` | document → [`Model`]: variables, references resolved, ports, steps |
//! | `function` | `breakpointDef`, `griddedTableDef`, `function` → table look-ups |
//! | `order` | the evaluation order (topological sort; cycles named) |
//! | `mathml` | MathML-content `calculation` → expression tree (the supported subset) |
//! | `expr` | expression trees over variable indices; constant folding |
//! | `table` | N-dimensional multilinear look-up with per-side extrapolation |
//! | [`model`] | [`Model`], [`Workspace`], [`Variable`], [`Port`]; evaluation |
//! | [`check`] | `checkData` static shots: [`StaticShot`], [`ShotResult`], [`check_file`] |
//! | [`error`] | [`DaveError`] (file, line, column, element) and [`Problem`] |
//!
//! Values are in the file's units (DAVE-ML files are usually imperial); each input and output
//! carries its `units` string. The caller converts at its boundary.
//!
//! ```
//! use skyward_daveml::Model;
//!
//! let text = r#"<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
//!   <variableDef name="trueAirspeed" varID="VRW" units="ft_s" minValue="0.5"><isInput/></variableDef>
//!   <variableDef name="bodyAngularRate_Pitch" varID="QB" units="rad_s"><isInput/></variableDef>
//!   <variableDef name="chord" varID="CBAR" units="ft" initialValue="0.5"/>
//!   <variableDef name="aeroBodyMomentCoefficient_Pitch" varID="Cm" units="nd">
//!     <calculation><math xmlns="http://www.w3.org/1998/Math/MathML">
//!       <apply><divide/>
//!         <apply><times/><cn>-1.0</cn><ci>QB</ci><ci>CBAR</ci></apply>
//!         <apply><times/><cn>2</cn><ci>VRW</ci></apply>
//!       </apply>
//!     </math></calculation>
//!     <isOutput/>
//!   </variableDef>
//! </DAVEfunc>"#;
//! let model = Model::from_str(text, "example.dml").unwrap();
//! let vrw = model.input_index("trueAirspeed").unwrap();
//! let qb = model.input_index("QB").unwrap();
//! let cm = model.output_index("Cm").unwrap();
//! let mut ws = model.workspace();
//! let mut inputs = [0.0; 2];
//! inputs[vrw] = 100.0;
//! inputs[qb] = 0.2;
//! assert_eq!(model.evaluate(&inputs, &mut ws)[cm], -0.2 * 0.5 / 200.0);
//! // minValue limits the airspeed: no division by zero at rest.
//! inputs[vrw] = 0.0;
//! assert_eq!(model.evaluate(&inputs, &mut ws)[cm], -0.2 * 0.5 / 1.0);
//!
//! let bad = text.replace("<ci>CBAR</ci>", "<ci>CHORD</ci>");
//! let err = Model::from_str(&bad, "bad.dml").unwrap_err();
//! assert!(err.to_string().starts_with("bad.dml:8:48: <ci>"), "{err}");
//! assert!(err.to_string().contains("unknown variable `CHORD`"), "{err}");
//! ```
#![warn(missing_docs)]

pub mod check;
pub mod error;
mod expr;
mod function;
mod mathml;
pub mod model;
mod order;
mod read;
mod table;
mod xml;

pub use check::{check_file, CheckReport, ExpectedSignal, ShotResult, SignalResult, StaticShot};
pub use error::{DaveError, Location, Problem};
pub use model::{Model, Port, Role, Variable, Workspace};
