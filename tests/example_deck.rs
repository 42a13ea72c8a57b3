//! The bundled example (docs/examples/in.dryer, what scripts/run-example runs) runs and
//! writes what the README promises: the thermo table with the liquid ledger, the HDF5 file
//! with its XDMF sidecar and the VTK frames; the bed heats from the hot plate and dries, with
//! the ledger closed. A smaller, shorter run (1000 beads, 0.1 s) than the README's keeps the
//! test quick; both evaporation models are run.

mod thermo_table;

use thermo_table::tables;

fn run(model: &str) -> (tempfile::TempDir, thermo_table::Table) {
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args([
            "-in",
            &format!("{root}/docs/examples/in.dryer"),
            "-log",
            "log.wetdem",
            "-var",
            "N",
            "1000",
            "-var",
            "steps",
            "9999",
            "-var",
            "model",
            model,
        ])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let table = tables(&String::from_utf8_lossy(&out.stdout))
        .into_iter()
        .find(|t| t.headers.iter().any(|h| h == "liquid"))
        .expect("the main thermo table");
    (dir, table)
}

#[test]
fn the_bundled_dryer_example_dries_the_bed_and_writes_its_outputs() {
    for model in ["simple", "Gunn"] {
        let (dir, t) = run(model);
        let (first, last) = (t.rows[0][0] as i64, 10000);
        assert_eq!(t.at(first, "Atoms"), 1000.0);
        // Heat flows in from the 400 K plate only, and liquid leaves by evaporation only:
        // the hottest bead stays below the plate, the liquid decreases, and the ledger
        // closes (thermo prints 8 digits: the imbalance is below 1e-12 of the liquid).
        assert!(t.at(last, "tmax") < 400.0, "{model}");
        assert!(
            t.at(last, "liquid") < 0.9 * t.at(first, "liquid"),
            "{model}"
        );
        assert!(t.at(last, "evaporat") > 0.0);
        assert!(t.at(last, "imbalanc").abs() < 1e-12 * t.at(first, "supplied"));
        for file in [
            "log.wetdem",
            "post/dryer.h5",
            "post/dryer.xdmf",
            "post/dryer_10000.vtk",
        ] {
            assert!(dir.path().join(file).exists(), "{file}");
        }
        let h5 = hdf5::File::open(dir.path().join("post/dryer.h5")).unwrap();
        assert_eq!(h5.group("steps").unwrap().member_names().unwrap().len(), 2);
    }
}
