//! Replays the fuzz corpus on stable Rust: every file kept under `fuzz/corpus/<target>/` and
//! `fuzz/artifacts/<target>/` (crashes and disagreements once found, kept as regressions) runs
//! through the same target body as `cargo +nightly fuzz run <target>`.

use isect::reference::fuzz::{TARGETS, run};
use std::fs;
use std::path::Path;

#[test]
fn the_kept_corpus_passes_every_check() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    // The published package leaves `fuzz/` out (it is a crate of its own, and its corpus is
    // megabytes): there is nothing to replay. In the repository every target must have files.
    if !root.join("Cargo.toml").exists() {
        println!("no fuzz/ directory (a packaged crate): nothing to replay");
        return;
    }
    let mut total = 0;
    for target in TARGETS {
        let mut files = 0;
        for kind in ["corpus", "artifacts"] {
            let Ok(entries) = fs::read_dir(root.join(kind).join(target)) else {
                continue;
            };
            for entry in entries {
                let path = entry.unwrap().path();
                let data = fs::read(&path).unwrap();
                if let Err(failure) = run(target, &data) {
                    panic!("{target}: {} fails: {failure}", path.display());
                }
                files += 1;
            }
        }
        println!("{target}: {files} inputs replayed");
        assert!(files > 0, "{target} has no kept corpus");
        total += files;
    }
    println!("{total} fuzz inputs replayed");
}

#[test]
fn an_unknown_target_is_an_error() {
    assert!(run("no_such_target", &[]).is_err());
}
