//! `cargo xtask`: reproductions of the papers' benchmarks and benchmark reports.
//!
//! Usage:
//! - `cargo xtask reproduce tahboub1991 [--quick] [--no-coriolis] [--out DIR] [--runs N]`
//! - `cargo xtask reproduce hassan [--out DIR] [--sampled HZ]`
//! - `cargo xtask reproduce shadpey2005 [--out DIR]`
//! - `cargo xtask reproduce identification [--quick] [--out DIR]`
//! - `cargo xtask bench rbd [--json]`, `cargo xtask bench dae [--json]`

mod bench_dae;
mod bench_dae_chains;
mod bench_rbd;

use std::process::ExitCode;

fn usage() -> ExitCode {
    eprintln!(
        "usage: cargo xtask reproduce (tahboub1991|hassan|shadpey2005|identification) [options]\n       cargo xtask bench (rbd|dae) [--json]\n(see docs/reproductions/ for the options)"
    );
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let json = args.iter().any(|a| a == "--json");
    let words: Vec<&str> = args
        .iter()
        .map(String::as_str)
        .filter(|a| !a.starts_with("--"))
        .collect();
    let result: Result<(), String> = match words.as_slice() {
        ["bench", "rbd"] => bench_rbd::run(json),
        ["bench", "dae"] => bench_dae::run(json),
        ["reproduce", "tahboub1991", ..] => xtask::reproduce_tahboub1991::run(&args),
        ["reproduce", "hassan", ..] => xtask::reproduce_hassan::run(&args),
        ["reproduce", "shadpey2005", ..] => xtask::reproduce_shadpey2005::run(&args),
        ["reproduce", "identification", ..] => xtask::reproduce_identification::run(&args),
        _ => return usage(),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
