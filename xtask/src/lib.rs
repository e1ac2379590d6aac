//! The library half of `xtask`: the scenarios of the papers ([`scenarios`]) and the
//! reproductions built on them, whose logic the workspace tests (`tests/`) call directly with
//! reduced lengths, so that `cargo test --workspace` checks what `cargo xtask reproduce …`
//! writes. The binary (`main.rs`) only dispatches.

pub mod reproduce_hassan;
pub mod reproduce_identification;
pub mod reproduce_shadpey2005;
pub mod reproduce_tahboub1991;
pub mod scenarios;
