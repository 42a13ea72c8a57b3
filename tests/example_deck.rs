//! The bundled example (docs/examples/in.wet_bed, what scripts/run-example runs) runs and
//! writes what the README promises: the thermo table, the HDF5 file with its XDMF sidecar and
//! the VTK frames; the bed heats from the hot plate and keeps its liquid.

mod thermo_table;

use thermo_table::tables;

#[test]
fn the_bundled_wet_bed_example_runs_and_writes_its_outputs() {
    let root = env!("CARGO_MANIFEST_DIR");
    let dir = tempfile::tempdir().unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args([
            "-in",
            &format!("{root}/docs/examples/in.wet_bed"),
            "-log",
            "log.wetdem",
        ])
        .current_dir(dir.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let t = &tables(&String::from_utf8_lossy(&out.stdout))[0];
    // Heat flows in from the 350 K plate only: the bed warms, no bead passes 350 K.
    assert!(t.at(30000, "tmean") > t.at(0, "tmean"));
    assert!(t.at(30000, "tmax") > 293.0 && t.at(30000, "tmax") < 350.0);
    // Equal radii: bridges split liquid equally, so the mean content (0.01 below z = 5 mm,
    // 0.0025 above: 0.00625 for the 2 + 2 layers) stays, to the 8 digits thermo prints.
    assert_eq!(t.at(0, "liquid"), 0.00625);
    assert_eq!(t.at(30000, "liquid"), 0.00625);
    for file in [
        "log.wetdem",
        "post/wet_bed.h5",
        "post/wet_bed.xdmf",
        "post/wet_bed_30000.vtk",
    ] {
        assert!(dir.path().join(file).exists(), "{file}");
    }
    let h5 = hdf5::File::open(dir.path().join("post/wet_bed.h5")).unwrap();
    assert_eq!(h5.group("steps").unwrap().member_names().unwrap().len(), 16);
}
