//! Spatial sorting (`atom_modify sort`) puts the particles in LIGGGHTS's order: the deck of
//! tests/regression/atom_sort (a settling bed, sorted at set-up and every 100 steps at the
//! next neighbour rebuild) writes unsorted dumps, whose row order is the particle order.
//! Every frame's row order must equal LIGGGHTS 3.8's exactly (the values themselves are
//! compared bitwise by scripts/regress). Also: `atom_modify sort 0 0.0` keeps the creation
//! order, and a bad sort or map request is a located error.

mod common;

use std::path::Path;
use wetdem::output::dump::reader;

fn ids_per_frame(path: &Path) -> Vec<(i64, Vec<i64>)> {
    let frames = reader::read_file(path).expect("dump readable");
    frames
        .iter()
        .map(|f| {
            let id = f.column("id").expect("id column");
            (f.step, f.rows.iter().map(|r| r[id] as i64).collect())
        })
        .collect()
}

fn case() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/regression/atom_sort")
}

#[test]
fn particle_order_equals_liggghts_in_every_frame() {
    let dir = tempfile::tempdir().unwrap();
    let deck = std::fs::read_to_string(case().join("in.atom_sort")).unwrap();
    std::fs::write(dir.path().join("in.atom_sort"), &deck).unwrap();
    let run = common::run_at(dir.path(), &["-in", "in.atom_sort", "-log", "none"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let ours = ids_per_frame(&dir.path().join("dump.atom_sort.hp"));
    let theirs = ids_per_frame(&case().join("dump.atom_sort.hp"));
    assert_eq!(ours.len(), theirs.len());
    for ((step, a), (_, b)) in ours.iter().zip(&theirs) {
        assert_eq!(a, b, "particle order at step {step}");
    }
    // the order really changes during the run (sorting happens at rebuilds, not only once)
    assert_ne!(theirs[0].1, theirs.last().unwrap().1);
}

#[test]
fn sorting_off_keeps_creation_order_and_bad_requests_are_errors() {
    let deck = std::fs::read_to_string(case().join("in.atom_sort"))
        .unwrap()
        .replace(
            "atom_modify     map array sort 100 0.0",
            "atom_modify map hash sort 0 0.0",
        )
        .replace("run             3000", "run 10");
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("in.deck"), &deck).unwrap();
    let run = common::run_at(dir.path(), &["-in", "in.deck", "-log", "none"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let frames = ids_per_frame(&dir.path().join("dump.atom_sort.hp"));
    assert_eq!(frames[0].1, (1..=250).collect::<Vec<i64>>());
    let bad = "atom_style granular\natom_modify sort 10 -1.0\n";
    let run = common::deck(bad, &[]);
    assert_eq!(run.status, 1);
    assert!(
        run.stderr.contains("in.deck:2:") && run.stderr.contains("bin size"),
        "{}",
        run.stderr
    );
    let late =
        "atom_style granular\nregion r block 0 1 0 1 0 1\ncreate_box 1 r\natom_modify map hash\n";
    let run = common::deck(late, &[]);
    assert_eq!(run.status, 1);
    assert!(run.stderr.contains("before the box"), "{}", run.stderr);
}
