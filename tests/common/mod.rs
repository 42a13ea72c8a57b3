//! Runs the `wetdem` binary on decks written into a fresh temporary directory.
#![allow(dead_code)] // each test binary uses a different subset of these helpers

use std::io::Write;
use std::path::Path;
use std::process::{Command, Stdio};

/// What a run printed and how it ended.
pub struct Run {
    pub status: i32,
    pub stdout: String,
    pub stderr: String,
    pub log: String,
}

/// Writes `files` (name, text) into a temporary directory, runs `wetdem ARGS` there and
/// collects its output; `stdin` feeds standard input.
pub fn run_in(files: &[(&str, &str)], args: &[&str], stdin: Option<&str>) -> Run {
    let dir = tempfile::tempdir().expect("temporary directory");
    for (name, text) in files {
        let path = dir.path().join(name);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(path, text).unwrap();
    }
    run_at(dir.path(), args, stdin)
}

/// Runs `wetdem ARGS` in `dir`.
pub fn run_at(dir: &Path, args: &[&str], stdin: Option<&str>) -> Run {
    let mut child = Command::new(env!("CARGO_BIN_EXE_wetdem"))
        .args(args)
        .current_dir(dir)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("wetdem starts");
    let mut input = child.stdin.take().unwrap();
    input.write_all(stdin.unwrap_or("").as_bytes()).unwrap();
    drop(input);
    let out = child.wait_with_output().unwrap();
    Run {
        status: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8_lossy(&out.stdout).into_owned(),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
        log: std::fs::read_to_string(dir.join("log.wetdem")).unwrap_or_default(),
    }
}

/// Runs one deck named `in.deck` with `-in in.deck -log none` plus `extra` arguments.
pub fn deck(text: &str, extra: &[&str]) -> Run {
    let mut args = vec!["-in", "in.deck", "-log", "none"];
    args.extend_from_slice(extra);
    run_in(&[("in.deck", text)], &args, None)
}

/// The lines a run printed, without the banner.
pub fn printed(run: &Run) -> Vec<&str> {
    run.stdout
        .lines()
        .filter(|l| !l.starts_with("wetdem (Version"))
        .collect()
}

/// The start of a deck shared by the fix and compute tests: a 0.1 m box (f f f) with one
/// material (Y 5e6, nu 0.45, e 0.5, mu 0.5), hertz contacts with tangential history,
/// skin 0.002, dt 1e-5.
pub const HERTZ_BOX: &str = "atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
region reg block -0.05 0.05 -0.05 0.05 0.0 0.1 units box
create_box 1 reg
neighbor 0.002 bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype 5.e6
fix m2 all property/global poissonsRatio peratomtype 0.45
fix m3 all property/global coefficientRestitution peratomtypepair 1 0.5
fix m4 all property/global coefficientFriction peratomtypepair 1 0.5
pair_style gran model hertz tangential history
pair_coeff * *
timestep 1.0e-5
";

/// The liquid-bridge model of a water film (easo, LIGGGHTS's tutorial values: surface
/// tension 0.072 N/m, viscosity 1 mPa s, contact angle 30°, bridges from 1.01 to 1.1 times
/// the radius sum) as the pair style, after `fix lb1 ... surfaceLiquidContentInitial`.
pub const EASO_WATER: &str = "fix lb2 all property/global surfaceTension scalar 0.072
fix lb3 all property/global fluidViscosity scalar 0.001
fix lb4 all property/global contactAngle peratomtype 30
fix lb5 all property/global minSeparationDistanceRatio scalar 1.01
fix lb6 all property/global maxSeparationDistanceRatio scalar 1.1
pair_style gran model hertz tangential history cohesion easo/capillary/viscous
pair_coeff * *
";

/// Twelve 5 mm glass spheres on a 6 mm lattice 1-2 cm above the floor of [`HERTZ_BOX`],
/// thrown sideways and down, under gravity, against the floor wall (`fix w`) and integrated
/// (`fix i`): a small run in which every particle soon collides.
pub const TWELVE_FALLING: &str = "lattice sc 0.006
region start block -0.009 0.009 -0.003 0.009 0.01 0.02 units box
create_atoms 1 region start
set atom * diameter 0.005 density 2500
velocity all set 0.1 0 -0.2 units box
fix g all gravity 9.81 vector 0 0 -1
fix w all wall/gran model hertz tangential history primitive type 1 zplane 0.0
fix i all nve/sphere
";

/// The start of a granular test deck: SI units, `atom_style granular`, the box `block`
/// (six numbers) with `boundary`, `ntypes` atom types, `neighbor SKIN bin` and
/// `neigh_modify delay 0`, and the four material properties every granular deck needs,
/// the same for every type pair (Young's modulus, Poisson ratio, restitution, friction),
/// then `pair_style gran model hertz tangential history` with `pair_coeff * *` unless
/// `pair` names another model line.
pub struct GranularBox<'a> {
    pub boundary: &'a str,
    pub block: &'a str,
    pub ntypes: usize,
    pub skin: f64,
    pub youngs: f64,
    pub poisson: f64,
    pub restitution: f64,
    pub friction: f64,
    pub pair: &'a str,
}

impl GranularBox<'_> {
    pub fn deck(&self) -> String {
        let n = self.ntypes;
        let per_type = |v: f64| format!(" {v:e}").repeat(n);
        let per_pair = |v: f64| format!(" {n}{}", format!(" {v}").repeat(n * n));
        format!(
            "atom_style granular
atom_modify map array
boundary {}
newton off
communicate single vel yes
units si
region reg block {} units box
create_box {n} reg
neighbor {} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype{}
fix m2 all property/global poissonsRatio peratomtype{}
fix m3 all property/global coefficientRestitution peratomtypepair{}
fix m4 all property/global coefficientFriction peratomtypepair{}
pair_style {}
pair_coeff * *
",
            self.boundary,
            self.block,
            self.skin,
            per_type(self.youngs),
            per_type(self.poisson),
            per_pair(self.restitution),
            per_pair(self.friction),
            self.pair,
        )
    }
}

/// A 40 mm box centred on the origin (f f f), one material: Y 5e6, nu 0.45, e 0.5, mu 0.5,
/// hertz with tangential history, skin 2 mm.
pub const SMALL_BOX: GranularBox = GranularBox {
    boundary: "f f f",
    block: "-0.02 0.02 -0.02 0.02 -0.02 0.02",
    ntypes: 1,
    skin: 0.002,
    youngs: 5e6,
    poisson: 0.45,
    restitution: 0.5,
    friction: 0.5,
    pair: "gran model hertz tangential history",
};
