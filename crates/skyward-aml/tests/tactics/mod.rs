//! Tactics tests: the report's own numbers (spec aml-combat §9.1, §9.2) and the properties of
//! the decision logic (§9.3, §13 layer 3).

mod common;
mod engagement;
mod figure11;
mod figure12;
mod figure13;
mod properties;
