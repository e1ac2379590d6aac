//! The library half of `xtask`: the scenarios of the papers ([`scenarios`]) and the
//! reproductions built on them, whose logic the workspace tests (`tests/`) call directly with
//! reduced lengths, so that `cargo test --workspace` checks what `cargo xtask reproduce …`
//! writes. The binary (`main.rs`) only dispatches.

pub mod reproduce_hassan;
pub mod reproduce_identification;
pub mod reproduce_shadpey2005;
pub mod reproduce_tahboub1991;
pub mod scenarios;

/// The commit the reports come from: `` `abc1234` ``, with " with uncommitted changes" when the
/// tracked files differ from it, or "unknown (git unavailable)".
pub fn commit_description() -> String {
    let git = |args: &[&str]| {
        std::process::Command::new("git")
            .args(args)
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .output()
            .ok()
            .filter(|o| o.status.success())
            .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
    };
    match git(&["rev-parse", "--short", "HEAD"]) {
        Some(c) => {
            let dirty = git(&["status", "--porcelain", "--untracked-files=no"])
                .is_some_and(|s| !s.is_empty());
            if dirty {
                format!("`{c}` with uncommitted changes")
            } else {
                format!("`{c}`")
            }
        }
        None => "unknown (git unavailable)".to_string(),
    }
}

/// Writes `text` to `out/name` and records the path in `files`.
///
/// # Errors
/// The file system's message with the path.
pub fn write_output(
    out: &std::path::Path,
    name: &str,
    text: &str,
    files: &mut Vec<std::path::PathBuf>,
) -> Result<(), String> {
    let path = out.join(name);
    std::fs::write(&path, text).map_err(|e| format!("writing {}: {e}", path.display()))?;
    files.push(path);
    Ok(())
}

/// The line a reproduction prints when it is done.
pub fn print_written(files: usize, out: &std::path::Path) {
    eprintln!(
        "wrote {files} files under {}; see {}",
        out.display(),
        out.join("report.md").display()
    );
}

/// The folder after `--out`: present, not empty and not another option.
///
/// # Errors
/// "--out needs a folder".
pub fn out_folder(value: Option<&String>) -> Result<std::path::PathBuf, String> {
    match value {
        Some(dir) if !dir.is_empty() && !dir.starts_with("--") => Ok(std::path::PathBuf::from(dir)),
        _ => Err("--out needs a folder".to_string()),
    }
}
