//! docs/tutorial-decks.md is the status of every tutorial deck of Debian's liggghts-doc under
//! `wetdem --check`; this test regenerates it and fails when the committed table is out of
//! date (run `scripts/tutorial-decks` after building to refresh it). It needs python3 and
//! liggghts-doc, which scripts/setup installs.

use std::process::Command;

#[test]
fn the_committed_tutorial_deck_table_is_current() {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("python3")
        .arg(format!("{root}/scripts/tutorial-decks"))
        .args(["--print", "--wetdem", env!("CARGO_BIN_EXE_wetdem")])
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "scripts/tutorial-decks failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let generated = String::from_utf8(out.stdout).unwrap();
    let committed = std::fs::read_to_string(format!("{root}/docs/tutorial-decks.md")).unwrap();
    assert!(
        generated.lines().count() > 20,
        "expected a row per tutorial deck"
    );
    assert_eq!(
        committed, generated,
        "docs/tutorial-decks.md is out of date: run scripts/tutorial-decks"
    );
    // Every deck is either recognised or names precisely what is not supported: no row may
    // hold an unknown name except the decks LIGGGHTS 3.8 rejects as well (noted in the row).
    for row in generated.lines().filter(|l| l.starts_with("| `")) {
        if row.contains("unknown ") {
            assert!(
                row.contains("LIGGGHTS") || row.contains("ParScale"),
                "{row}"
            );
        }
    }
}
