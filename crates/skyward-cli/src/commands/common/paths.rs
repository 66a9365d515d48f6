//! Output paths checked before a run, so a bad one costs no simulation time and is reported
//! as bad input (exit 2, naming the flag and the path) instead of losing the run's summary.

use std::path::Path;

use crate::error::CliError;

/// Make sure `dir` (given with `flag`, e.g. `--svg`) is a directory we can write into:
/// create it (and its parents) when missing, refuse a file in its place, and prove it
/// writable by creating and removing a probe file.
pub fn prepare_output_dir(flag: &str, dir: &Path) -> Result<(), CliError> {
    let bad = |why: String| CliError::bad_argument(flag, format!("{}: {why}", dir.display()));
    if dir.exists() && !dir.is_dir() {
        return Err(bad("exists and is not a directory".into()));
    }
    std::fs::create_dir_all(dir).map_err(|e| bad(format!("cannot create the directory: {e}")))?;
    let probe = dir.join(format!(".skyward-write-check-{}", std::process::id()));
    std::fs::File::create(&probe)
        .map_err(|e| bad(format!("cannot write into the directory: {e}")))?;
    // The probe is ours and empty; failing to remove it changes nothing the run writes.
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::writers::test_dir;

    #[test]
    fn creates_missing_directories_and_refuses_a_file() {
        let base = test_dir("paths");
        let nested = base.join("a/b");
        prepare_output_dir("--svg", &nested).unwrap();
        assert!(nested.is_dir());
        assert_eq!(
            std::fs::read_dir(&nested).unwrap().count(),
            0,
            "probe left behind"
        );
        let file = base.join("plain");
        std::fs::write(&file, "x").unwrap();
        let e = prepare_output_dir("--out", &file).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        let text = e.to_string();
        assert!(text.contains("--out") && text.contains("plain"), "{text}");
        assert!(text.contains("not a directory"), "{text}");
        std::fs::remove_dir_all(base).unwrap();
    }
}
