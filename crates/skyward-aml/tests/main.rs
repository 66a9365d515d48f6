//! skyward-aml integration tests (one binary).

mod tactics;
