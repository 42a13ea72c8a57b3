//! Restart snapshots (docs/restart.md): `run 2N` and `run N; write_restart; (new process)
//! read_restart; <the deck's definitions again>; run N` give bitwise identical dumps at
//! every step after the split, with each physics module active across the split; `restart
//! N` writes the expected files atomically; damaged files are refused with a message that
//! names the file and the problem. Tolerance everywhere: none (text equality of dumps
//! printed with 17 significant digits), because the continuation must be the same
//! computation, not an approximation of it.

mod common;

use std::collections::BTreeMap;
use std::path::Path;

/// A deck cut into the parts a split run repeats: `create` makes the box and the particles
/// (the restart file replaces it), `define` is what the deck gives again after
/// read_restart (materials, pair style, fixes, timestep), `init` is what happens once
/// before the first run (`run 0` and `set` of per-particle properties).
struct Split<'a> {
    create: &'a str,
    define: &'a str,
    init: &'a str,
    /// Dump columns after `id`.
    columns: &'a str,
    /// Steps before the split (the whole run is twice as long).
    n: u64,
}

/// The frames of a dump custom file by step.
fn frames(text: &str) -> BTreeMap<i64, String> {
    let mut out = BTreeMap::new();
    let lines: Vec<&str> = text.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        if lines[i] == "ITEM: TIMESTEP" {
            let step: i64 = lines[i + 1].trim().parse().unwrap();
            let n: usize = lines[i + 3].trim().parse().unwrap();
            out.insert(step, lines[i + 9..i + 9 + n].join("\n"));
            i += 9 + n;
        } else {
            i += 1;
        }
    }
    out
}

/// The value of column `col` (0 = id) of every row of a frame.
fn column(frame: &str, col: usize) -> Vec<f64> {
    frame
        .lines()
        .map(|l| l.split_whitespace().nth(col).unwrap().parse().unwrap())
        .collect()
}

fn run_deck(dir: &Path, name: &str) -> common::Run {
    let r = common::run_at(dir, &["-in", name, "-log", "none"], None);
    assert_eq!(r.status, 0, "{name}: {}\n{}", r.stdout, r.stderr);
    r
}

/// Runs the uninterrupted deck and the two halves; returns the frames of both from step
/// N on (they are asserted equal) and part 2's screen output.
fn continuation(s: &Split) -> (BTreeMap<i64, String>, String) {
    let dir = tempfile::tempdir().unwrap();
    let ncols = s.columns.split_whitespace().count();
    let dump = |file: &str| {
        format!(
            "dump d all custom 1 {file} id {}\ndump_modify d sort id format \"%d{}\"\n",
            s.columns,
            " %.17g".repeat(ncols)
        )
    };
    let (n, create, define, init) = (s.n, s.create, s.define, s.init);
    let write = |name: &str, text: String| std::fs::write(dir.path().join(name), text).unwrap();
    write(
        "in.full",
        format!("{create}{define}{init}{}run {}\n", dump("dump.full"), 2 * n),
    );
    write(
        "in.part1",
        format!(
            "{create}{define}{init}{}run {n}\nwrite_restart snap.h5\n",
            dump("dump.part1")
        ),
    );
    write(
        "in.part2",
        format!(
            "read_restart snap.h5\n{define}{}run {n}\n",
            dump("dump.part2")
        ),
    );
    run_deck(dir.path(), "in.full");
    run_deck(dir.path(), "in.part1");
    let part2 = run_deck(dir.path(), "in.part2");
    assert!(
        !dir.path().join("snap.h5.tmp").exists(),
        "the temporary file is renamed"
    );
    let read = |f: &str| frames(&std::fs::read_to_string(dir.path().join(f)).unwrap());
    let full = read("dump.full");
    let second = read("dump.part2");
    let n = n as i64;
    let expected: Vec<i64> = (n..=2 * n).collect();
    assert_eq!(second.keys().copied().collect::<Vec<_>>(), expected);
    for (step, frame) in &second {
        assert_eq!(
            frame, &full[step],
            "step {step}: the continued run differs from the uninterrupted one"
        );
    }
    assert_eq!(read("dump.part1")[&n], full[&n]);
    (second, part2.stdout)
}

const HEADER: &str = "atom_style granular
atom_modify map array sort 50 0.0
boundary f f f
newton off
communicate single vel yes
units si
";

/// 18 pre-overlapping spheres (3 x 3 x 2, spacing 4 mm, d 4.04 mm) in a 12 mm box.
const BED: &str = "region reg block 0.0 0.012 0.0 0.012 0.0 0.02 units box
create_box 2 reg
lattice sc 0.004 origin 0.5 0.5 0.5
region bed block 0.0 0.012 0.0 0.012 0.0 0.008 units box
create_atoms 1 region bed
set atom * diameter 0.00404 density 3000
set atom 5 vx 0.1 vy -0.05
";

const MATERIALS: &str = "neighbor 0.001 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 2 0.5 0.5 0.5 0.5
fix m4 all property/global coefficientFriction peratomtypepair 2 0.3 0.3 0.3 0.3
fix m5 all property/global coefficientRollingFriction peratomtypepair 2 0.05 0.05 0.05 0.05
timestep 1.0e-5
fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
";

/// The liquid bridge properties (1 % liquid, water's surface tension and viscosity).
const BRIDGES: &str = "fix lb1 all property/global surfaceLiquidContentInitial scalar 1.0
fix lb2 all property/global surfaceTension scalar 0.072
fix lb3 all property/global fluidViscosity scalar 0.001
fix lb4 all property/global contactAngle peratomtype 0.5 0.5
fix lb5 all property/global minSeparationDistanceRatio scalar 1.01
fix lb6 all property/global maxSeparationDistanceRatio scalar 1.1
";

const SIDE_WALLS: &str = "fix xw1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 xplane 0.0
fix xw2 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 xplane 0.012
fix yw1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 yplane 0.0
fix yw2 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 yplane 0.012
";

#[test]
fn a_settling_bed_with_walls_and_rolling_friction_continues_bitwise() {
    let define = format!(
        "{MATERIALS}pair_style gran model hertz tangential history rolling_friction cdt
pair_coeff * *
{SIDE_WALLS}fix zw1 all wall/gran model hertz tangential history rolling_friction cdt primitive type 1 zplane 0.0
fix integr all nve/sphere
"
    );
    let (frames, screen) = continuation(&Split {
        create: &format!("{HEADER}{BED}"),
        define: &define,
        init: "",
        columns: "x y z vx vy vz fx fy fz omegax omegay omegaz",
        n: 1237,
    });
    assert!(screen.contains("Resetting per-atom state of Fix zw1 Style wall/gran"));
    // Contacts are active across the split: the particles spin, and the bottom layer
    // (radius 2.02 mm) overlaps the floor.
    let at_split = frames.values().next().unwrap();
    assert!(column(at_split, 10).iter().any(|w| w.abs() > 1e-3));
    assert!(column(at_split, 3).iter().any(|&z| z < 0.00202));
}

#[test]
fn heat_conduction_with_a_hot_wall_continues_bitwise() {
    let define = format!(
        "{MATERIALS}pair_style gran model hertz tangential history
pair_coeff * *
fix ftco all property/global thermalConductivity peratomtype 20. 100.
fix ftca all property/global thermalCapacity peratomtype 800. 500.
fix heattransfer all heat/gran/conduction initial_temperature 300.
{SIDE_WALLS}fix zw1 all wall/gran model hertz tangential history primitive type 2 zplane 0.0 temperature 400.
fix integr all nve/sphere
"
    );
    let (frames, _) = continuation(&Split {
        create: &format!("{HEADER}{BED}"),
        define: &define,
        init: "run 0\nset atom 3 property/atom Temp 500.\n",
        columns: "z vz f_Temp[0] f_heatFlux[0]",
        n: 800,
    });
    let at_split = frames.values().next().unwrap();
    assert!(
        column(at_split, 4).iter().any(|q| q.abs() > 1e-6),
        "heat flows at the split"
    );
}

#[test]
fn liquid_bridges_active_across_the_split_continue_bitwise() {
    let define = format!(
        "{MATERIALS}{BRIDGES}pair_style gran model hertz tangential history cohesion easo/capillary/viscous
pair_coeff * *
{SIDE_WALLS}fix zw1 all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
"
    );
    let (frames, screen) = continuation(&Split {
        create: &format!("{HEADER}{BED}"),
        define: &define,
        init: "run 0\nset atom 1 property/atom surfaceLiquidContent 3.0\nset atom 14 vz 0.3\n",
        columns: "x y z vx vy vz fx fy fz f_surfaceLiquidContent[0] f_liquidFlux[0]",
        n: 900,
    });
    assert!(screen.contains("Style transportequation/scalar from restart file info"));
    let at_split = frames.values().next().unwrap();
    // Particle 14 (top layer, z = 6 mm) was launched upward at 0.3 m/s: free, it would
    // have risen v t - g t^2 / 2 = 2.3 mm by the split; its bridges hold it within 1 mm.
    let z14 = column(at_split, 3)[13];
    assert!(
        z14 - 0.006 < 0.001,
        "z = {z14}: the bridges hold particle 14"
    );
}

/// Evaporation (Gunn, mass and size following the liquid) on top of conduction from a hot
/// wall and liquid bridges: the films, temperatures, radii and the fix's ledger continue
/// bitwise.
#[test]
fn evaporation_with_bridges_and_heat_continues_bitwise() {
    let define = format!(
        "{MATERIALS}{BRIDGES}fix ftco all property/global thermalConductivity peratomtype 20. 100.
fix ftca all property/global thermalCapacity peratomtype 80. 50.
fix ev1 all property/global latentHeat peratomtype 2.257e6 2.257e6
fix ev2 all property/global tempEvaporate peratomtype 373.15 373.15
fix ev3 all property/global liquidHeatCapacity peratomtype 4186 4186
pair_style gran model hertz tangential history cohesion easo/capillary/viscous
pair_coeff * *
fix heattransfer all heat/gran/conduction initial_temperature 340.
fix evap all liquidtransport/evaporation evaporation_model Gunn variable_properties {{mass,size}}
{SIDE_WALLS}fix zw1 all wall/gran model hertz tangential history primitive type 2 zplane 0.0 temperature 400.
fix integr all nve/sphere
variable led equal f_evap[2]+f_evap[5]
variable ledger atom v_led
"
    );
    let (frames, screen) = continuation(&Split {
        create: &format!("{HEADER}{BED}"),
        define: &define,
        init: "run 0\nset atom 1 property/atom surfaceLiquidContent 3.0\nset atom 14 vz 0.3\n",
        columns: "x z vz radius mass f_Temp[0] f_surfaceLiquidContent[0] f_evaporatedMassAccumulated[0] v_ledger",
        n: 700,
    });
    assert!(screen.contains("Style liquidtransport/evaporation from restart file info"));
    let at_split = frames.values().next().unwrap();
    assert!(
        column(at_split, 8).iter().any(|&m| m > 0.0),
        "liquid evaporates at the split"
    );
}

#[test]
fn insertion_with_its_random_state_mid_run_continues_bitwise() {
    // HERTZ_BOX up to create_box makes the box; its materials and pair style come again.
    let (create, materials) =
        common::HERTZ_BOX.split_at(common::HERTZ_BOX.find("neighbor").unwrap());
    let define = format!(
        "{materials}fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
fix zwall all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix integr all nve/sphere
fix pts1 all particletemplate/sphere 15485863 atom_type 1 density constant 2500 radius constant 0.004
fix pdd1 all particledistribution/discrete 15485867 1 pts1 1.0
region feed block -0.04 0.04 -0.04 0.04 0.01 0.05 units box
fix ins all insert/rate/region seed 32452867 distributiontemplate pdd1 verbose no nparticles INF massrate 0.5 insert_every 100 overlapcheck yes vel constant 0. 0. -0.5 region feed
"
    );
    let (frames, screen) = continuation(&Split {
        create,
        define: &define,
        init: "",
        columns: "x y z vx vy vz",
        n: 1550,
    });
    assert!(screen.contains("Resetting global state of Fix ins Style insert/rate/region"));
    let count = |f: &String| f.lines().count();
    let (first, last) = (
        frames.values().next().unwrap(),
        frames.values().last().unwrap(),
    );
    assert!(
        count(first) > 0 && count(last) > count(first),
        "particles are inserted after the split"
    );
}

/// A short run writing snapshots with `restart`; returns the folder.
fn restart_run(restart: &str, steps: u64) -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let deck = format!(
        "{}create_atoms 1 single 0 0 0.05 units box\nset atom * diameter 0.01 density 2500\n\
         fix integr all nve/sphere\n{restart}\nrun {steps}\n",
        common::HERTZ_BOX
    );
    std::fs::write(dir.path().join("in.deck"), deck).unwrap();
    run_deck(dir.path(), "in.deck");
    dir
}

fn step_of(path: &Path) -> i64 {
    let file = hdf5::File::open(path).unwrap();
    file.attr("step").unwrap().read_scalar::<i64>().unwrap()
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n != "in.deck")
        .collect();
    v.sort();
    v
}

#[test]
fn restart_n_writes_toggling_or_numbered_files_at_multiples_of_n() {
    let dir = restart_run("restart 100 a.h5 b.h5", 350);
    assert_eq!(names(dir.path()), ["a.h5", "b.h5"], "no .tmp left behind");
    assert_eq!(step_of(&dir.path().join("a.h5")), 300);
    assert_eq!(step_of(&dir.path().join("b.h5")), 200);
    let dir = restart_run("restart 100 snap.*.h5", 250);
    assert_eq!(names(dir.path()), ["snap.100.h5", "snap.200.h5"]);
    assert_eq!(step_of(&dir.path().join("snap.200.h5")), 200);
    let dir = restart_run("restart 100 snap.*.h5\nrestart 0", 250);
    assert!(names(dir.path()).is_empty(), "restart 0 turns it off");
}

/// Writes a snapshot of 2000 particles (most of the file is particle data); returns the
/// folder and the file's bytes.
fn snapshot() -> (tempfile::TempDir, Vec<u8>) {
    let dir = tempfile::tempdir().unwrap();
    let deck = format!(
        "{}lattice sc 0.004\nregion bed block -0.05 0.05 -0.05 0.05 0.0 0.02 units box\n\
         create_atoms 1 region bed\nset atom * diameter 0.001 density 2500\n\
         set atom 1 x 0.0123456789012345\nwrite_restart snap.h5\n",
        common::HERTZ_BOX
    );
    std::fs::write(dir.path().join("in.deck"), deck).unwrap();
    run_deck(dir.path(), "in.deck");
    let bytes = std::fs::read(dir.path().join("snap.h5")).unwrap();
    (dir, bytes)
}

/// Reads `snap.h5` from `dir`; returns standard error, after checking the run failed
/// cleanly (status 1, no panic).
fn refused(dir: &Path) -> String {
    std::fs::write(dir.join("in.read"), "read_restart snap.h5\nrun 1\n").unwrap();
    let r = common::run_at(dir, &["-in", "in.read", "-log", "none"], None);
    assert_eq!(r.status, 1, "{}", r.stderr);
    assert!(!r.stderr.contains("panicked"), "{}", r.stderr);
    assert!(r.stderr.contains("restart file 'snap.h5'"), "{}", r.stderr);
    r.stderr
}

#[test]
fn damaged_truncated_and_foreign_files_are_refused_naming_file_and_problem() {
    let (dir, bytes) = snapshot();
    let path = dir.path().join("snap.h5");
    let mut flipped = bytes.clone();
    let mid = bytes.len() / 2;
    for b in &mut flipped[mid..mid + 16] {
        *b ^= 0xA5;
    }
    std::fs::write(&path, &flipped).unwrap();
    let err = refused(dir.path());
    assert!(
        err.contains("corrupted") || err.contains("damaged"),
        "{err}"
    );

    // A byte of a known position value: only the checksum can see it.
    let pattern = 0.0123456789012345f64.to_le_bytes();
    let at = bytes
        .windows(8)
        .position(|w| w == pattern)
        .expect("x of particle 1");
    let mut one = bytes.clone();
    one[at] ^= 1;
    std::fs::write(&path, &one).unwrap();
    assert!(refused(dir.path()).contains("is corrupted: its checksum is"));

    std::fs::write(&path, &bytes[..bytes.len() / 2]).unwrap();
    assert!(refused(dir.path()).contains("is damaged or truncated"));

    std::fs::write(&path, "LAMMPS restart file\n").unwrap();
    assert!(refused(dir.path()).contains("is not an HDF5 file"));

    std::fs::write(&path, &bytes).unwrap();
    {
        let file = hdf5::File::open_rw(&path).unwrap();
        file.attr("format_version")
            .unwrap()
            .write_scalar(&99i64)
            .unwrap();
    }
    assert!(refused(dir.path()).contains("has format version 99; this wetdem reads version 1"));
}

#[test]
fn liggghts_binary_restart_files_are_refused_with_a_hint() {
    let dir = tempfile::tempdir().unwrap();
    let liggghts = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/regression/restart_continuity/restart.restart_continuity.2500");
    std::fs::copy(liggghts, dir.path().join("snap.h5")).unwrap();
    assert!(refused(dir.path()).contains("not LIGGGHTS binary restart files"));
}

#[test]
fn a_restarted_deck_without_pair_style_or_with_a_lost_fix_state_is_told() {
    let dir = restart_run("", 10);
    let deck = format!(
        "{}create_atoms 1 single 0 0 0.05 units box\nset atom * diameter 0.01 density 2500\n\
         fix zw all wall/gran model hertz tangential history primitive type 1 zplane 0.0\n\
         run 5\nwrite_restart snap.h5\n",
        common::HERTZ_BOX
    );
    std::fs::write(dir.path().join("in.deck"), deck).unwrap();
    run_deck(dir.path(), "in.deck");
    std::fs::write(
        dir.path().join("in.nopair"),
        "read_restart snap.h5\nrun 5\n",
    )
    .unwrap();
    let r = common::run_at(dir.path(), &["-in", "in.nopair", "-log", "none"], None);
    assert_eq!(r.status, 1);
    assert!(
        r.stderr
            .contains("holds pair_style gran model hertz tangential history")
            && r.stderr
                .contains("did not define a pair style after read_restart"),
        "{}",
        r.stderr
    );
    std::fs::write(
        dir.path().join("in.nowall"),
        "read_restart snap.h5\npair_style gran model hertz tangential history\npair_coeff * *\nrun 5\n",
    )
    .unwrap();
    let r = common::run_at(dir.path(), &["-in", "in.nowall", "-log", "none"], None);
    assert_eq!(r.status, 0, "{}", r.stderr);
    assert!(
        r.stderr
            .contains("holds the per-particle state of fix zw (wall/gran), which the deck did not define again"),
        "{}",
        r.stderr
    );
    std::fs::write(
        dir.path().join("in.twice"),
        "region reg block 0 1 0 1 0 1 units box\natom_style granular\ncreate_box 1 reg\nread_restart snap.h5\n",
    )
    .unwrap();
    let r = common::run_at(dir.path(), &["-in", "in.twice", "-log", "none"], None);
    assert_eq!(r.status, 1);
    assert!(r
        .stderr
        .contains("read_restart cannot be used after the box is defined"));
}
