//! Acceptance tests: replays of the LIGGGHTS reference decks in
//! tests/regression (copies of the shared LIGGGHTS 3.8 reference cases) with a small velocity-Verlet driver implementing
//! docs/dev/liggghts-behaviour.md 7.1–7.4 and 8 (setup force with `update_history = false`,
//! nve/sphere kick-drift / kick, post_force fixes in definition order, neighbour rebuild on a
//! half-skin displacement with the carry-over rule of the pair list). The expected values
//! are the `%.16e` dumps LIGGGHTS wrote; the assertion is 1e-12 relative per value (the
//! Python re-implementation of the same equations is bitwise identical, so any deviation
//! means a different operation order).

use std::collections::HashMap;
use std::f64::consts::PI;

use super::spec::tests::words;
use super::{build, ForceField, ModelSpec, PairList, PrimitiveWall, WallGranSpec, WallHistory};
use crate::deck::args::Args;
use crate::engine::domain::{Boundary, Domain};
use crate::engine::global_properties::{GlobalProperties, GlobalProperty, GlobalValue};
use crate::engine::particles::{NewParticle, Particles, Vec3};

const REGRESSION: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/regression");

/// A `fix property/global` table for the tests.
pub(crate) fn properties(entries: &[(&str, GlobalValue)]) -> GlobalProperties {
    let mut p = GlobalProperties::default();
    for (k, (name, value)) in entries.iter().enumerate() {
        p.set(
            name,
            GlobalProperty {
                fix_id: format!("m{}", k + 1),
                value: value.clone(),
            },
        );
    }
    p
}

pub(crate) fn per_type(v: &[f64]) -> GlobalValue {
    GlobalValue::PerType(v.to_vec())
}

pub(crate) fn per_pair(n: usize, v: &[f64]) -> GlobalValue {
    GlobalValue::PerTypePair {
        n,
        values: v.to_vec(),
    }
}

pub(crate) fn model(line: &str) -> ModelSpec {
    let (command, w) = words(line);
    ModelSpec::parse(Args {
        command: &command,
        words: &w,
    })
    .unwrap_or_else(|e| panic!("{line}: {}", e.message))
}

fn wall_spec(line: &str, ntypes: usize) -> WallGranSpec {
    let (command, w) = words(line);
    WallGranSpec::parse(
        Args {
            command: &command,
            words: &w,
        },
        ntypes,
    )
    .unwrap_or_else(|e| panic!("{line}: {}", e.message))
}

/// A `fix ... post_force` in definition order.
enum PostForce {
    /// `fix gravity G vector x y z`: `f += m a`, `a = G (x,y,z)/|(x,y,z)|` (doc 7.4).
    Gravity(Vec3),
    /// `fix wall/gran`.
    Wall(Box<dyn ForceField>, PrimitiveWall, WallHistory),
}

/// A minimal LIGGGHTS run: nve/sphere on all particles, one granular pair style.
pub(crate) struct Sim {
    pub p: Particles,
    pair: Box<dyn ForceField>,
    pairs: PairList,
    fixes: Vec<PostForce>,
    domain: Domain,
    pub dt: f64,
    skin: f64,
    x_hold: Vec<Vec3>,
    pub builds: usize,
    ntypes: usize,
    props: GlobalProperties,
}

impl Sim {
    pub fn new(pair_line: &str, props: GlobalProperties, ntypes: usize, dt: f64) -> Self {
        let pair = build(&model(pair_line), &props, ntypes, true).unwrap();
        let pairs = pair.new_pair_list();
        Sim {
            p: Particles::default(),
            pair,
            pairs,
            fixes: Vec::new(),
            domain: Domain::new(
                Vec3::new(-1.0, -1.0, -1.0),
                Vec3::new(1.0, 1.0, 1.0),
                [[Boundary::Fixed; 2]; 3],
            ),
            dt,
            skin: 0.002,
            x_hold: Vec::new(),
            builds: 0,
            ntypes,
            props,
        }
    }

    /// `create_atoms 1 single x y z` + `set atom N diameter d density rho` (doc 7.1:
    /// `R = 0.5 d`, `m = 4π/3 R R R ρ` left to right).
    pub fn add(
        &mut self,
        kind: u32,
        x: [f64; 3],
        diameter: f64,
        density: f64,
        v: [f64; 3],
        omega: [f64; 3],
    ) {
        let r = 0.5 * diameter;
        let i = self.p.push(NewParticle {
            id: 0,
            kind,
            x: Vec3::from(x),
            radius: r,
            density,
        });
        self.p.mass[i] = 4.0 * PI / 3.0 * r * r * r * density;
        self.p.v[i] = Vec3::from(v);
        self.p.omega[i] = Vec3::from(omega);
    }

    pub fn gravity(&mut self, g: f64, dir: [f64; 3]) {
        let len = (dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2]).sqrt();
        self.fixes.push(PostForce::Gravity(Vec3::new(
            g * (dir[0] / len),
            g * (dir[1] / len),
            g * (dir[2] / len),
        )));
    }

    pub fn wall(&mut self, line: &str) {
        let spec = wall_spec(line, self.ntypes);
        let ff = build(&spec.model, &self.props, self.ntypes, true).unwrap();
        let history = ff.new_wall_history();
        self.fixes.push(PostForce::Wall(ff, spec.wall, history));
    }

    fn all_pairs(&self) -> Vec<(usize, usize)> {
        let n = self.p.len();
        (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .collect()
    }

    fn rebuild(&mut self) {
        let candidates = self.all_pairs();
        self.pairs
            .rebuild_from_pairs(&candidates, &self.p, &self.domain);
        self.x_hold = self.p.x.clone();
        self.builds += 1;
    }

    fn forces(&mut self, update: bool) {
        for i in 0..self.p.len() {
            self.p.f[i] = Vec3::zeros();
            self.p.torque[i] = Vec3::zeros();
        }
        self.pair
            .compute_pairs(&mut self.p, &mut self.pairs, &self.domain, self.dt, update);
        for fix in &mut self.fixes {
            match fix {
                PostForce::Gravity(a) => {
                    for i in 0..self.p.len() {
                        let m = self.p.mass[i];
                        self.p.f[i].x += m * a.x;
                        self.p.f[i].y += m * a.y;
                        self.p.f[i].z += m * a.z;
                    }
                }
                PostForce::Wall(ff, wall, history) => {
                    history.track(wall.neighbours(&self.p, 1, self.skin));
                    ff.compute_wall(&mut self.p, wall, history, self.dt, update, false)
                }
            }
        }
    }

    /// `run` setup (doc 7.3): neighbour build, setup force without history update.
    pub fn setup(&mut self) {
        let max_r = self.p.radius.iter().copied().fold(0.0, f64::max);
        let cutneighmax = 2.0 * max_r + self.skin;
        for fix in &mut self.fixes {
            if let PostForce::Wall(_, wall, _) = fix {
                wall.cutneighmax = cutneighmax;
            }
        }
        self.rebuild();
        self.forces(false);
    }

    fn kick(&mut self) {
        let dtf = 0.5 * self.dt;
        for i in 0..self.p.len() {
            let m = self.p.mass[i];
            let r = self.p.radius[i];
            let dtfm = dtf / m;
            let dtirot = dtf / 0.4 / (r * r * m);
            let f = self.p.f[i];
            let t = self.p.torque[i];
            let v = &mut self.p.v[i];
            v.x += dtfm * f.x;
            v.y += dtfm * f.y;
            v.z += dtfm * f.z;
            let w = &mut self.p.omega[i];
            w.x += dtirot * t.x;
            w.y += dtirot * t.y;
            w.z += dtirot * t.z;
        }
    }

    /// One time step (doc 7.2).
    pub fn step(&mut self) {
        let dtf = 0.5 * self.dt;
        for i in 0..self.p.len() {
            let m = self.p.mass[i];
            let r = self.p.radius[i];
            let dtfm = dtf / m;
            let f = self.p.f[i];
            let v = &mut self.p.v[i];
            v.x += dtfm * f.x;
            v.y += dtfm * f.y;
            v.z += dtfm * f.z;
            let v = *v;
            let x = &mut self.p.x[i];
            x.x += self.dt * v.x;
            x.y += self.dt * v.y;
            x.z += self.dt * v.z;
            let dtirot = dtf / 0.4 / (r * r * m);
            let t = self.p.torque[i];
            let w = &mut self.p.omega[i];
            w.x += dtirot * t.x;
            w.y += dtirot * t.y;
            w.z += dtirot * t.z;
        }
        let trigger = 0.25 * self.skin * self.skin;
        let moved = self.p.x.iter().zip(&self.x_hold).any(|(x, h)| {
            let d = x - h;
            d.x * d.x + d.y * d.y + d.z * d.z > trigger
        });
        if moved {
            self.rebuild();
        }
        self.forces(true);
        self.kick();
    }

    /// The value of a dump column for particle index i.
    pub fn column(&self, i: usize, name: &str) -> f64 {
        let p = &self.p;
        match name {
            "x" => p.x[i].x,
            "y" => p.x[i].y,
            "z" => p.x[i].z,
            "vx" => p.v[i].x,
            "vy" => p.v[i].y,
            "vz" => p.v[i].z,
            "fx" => p.f[i].x,
            "fy" => p.f[i].y,
            "fz" => p.f[i].z,
            "omegax" => p.omega[i].x,
            "omegay" => p.omega[i].y,
            "omegaz" => p.omega[i].z,
            "tqx" => p.torque[i].x,
            "tqy" => p.torque[i].y,
            "tqz" => p.torque[i].z,
            other => panic!("no column {other}"),
        }
    }
}

/// A dump file: step -> id -> column -> value.
struct Dump {
    columns: Vec<String>,
    frames: Vec<(i64, HashMap<i64, Vec<f64>>)>,
}

fn read_dump(case: &str) -> Dump {
    let path = format!("{REGRESSION}/{case}/dump.{case}.hp");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "the LIGGGHTS reference dump {path} is needed for this acceptance test but cannot \
             be read ({e}); regenerate it with {REGRESSION}/run_liggghts.sh {case}"
        )
    });
    let mut lines = text.lines().peekable();
    let mut columns = Vec::new();
    let mut frames = Vec::new();
    while let Some(line) = lines.next() {
        if line != "ITEM: TIMESTEP" {
            continue;
        }
        let step: i64 = lines.next().unwrap().trim().parse().unwrap();
        assert_eq!(lines.next(), Some("ITEM: NUMBER OF ATOMS"));
        let n: usize = lines.next().unwrap().trim().parse().unwrap();
        let mut header = lines.next().unwrap();
        while !header.starts_with("ITEM: ATOMS") {
            header = lines.next().unwrap();
        }
        columns = header["ITEM: ATOMS".len()..]
            .split_whitespace()
            .map(String::from)
            .collect();
        let mut atoms = HashMap::new();
        for _ in 0..n {
            let values: Vec<f64> = lines
                .next()
                .unwrap()
                .split_whitespace()
                .map(|v| v.parse().unwrap())
                .collect();
            atoms.insert(values[0] as i64, values[1..].to_vec());
        }
        frames.push((step, atoms));
    }
    assert!(!frames.is_empty(), "{path} has no frames");
    Dump {
        columns: columns[1..].to_vec(),
        frames,
    }
}

/// Runs the simulation through every dump frame and compares all columns; returns
/// (max relative error, number of compared values, number bitwise equal).
fn replay(sim: &mut Sim, case: &str, tolerance: f64) -> (f64, usize, usize) {
    let dump = read_dump(case);
    sim.setup();
    let mut step = 0;
    let (mut worst, mut count, mut equal) = (0.0f64, 0usize, 0usize);
    for (frame_step, atoms) in &dump.frames {
        while step < *frame_step {
            sim.step();
            step += 1;
        }
        for (&id, expected) in atoms {
            let i = sim.p.index_of(id).unwrap();
            for (name, &b) in dump.columns.iter().zip(expected) {
                let a = sim.column(i, name);
                count += 1;
                if a == b {
                    equal += 1;
                    continue;
                }
                let err = (a - b).abs() / b.abs().max(f64::MIN_POSITIVE);
                worst = worst.max(err);
                assert!(
                    err <= tolerance,
                    "{case}: step {step} id {id} {name}: wetdem {a:.16e} LIGGGHTS {b:.16e} \
                     (relative error {err:.3e})"
                );
            }
        }
    }
    println!("{case}: {count} values, {equal} bitwise equal, max relative error {worst:.3e}");
    (worst, count, equal)
}

fn head_on(pair_line: &str, extra: &[(&str, GlobalValue)]) -> Sim {
    let mut entries = vec![
        ("youngsModulus", per_type(&[5.0e6, 2.0e7])),
        ("poissonsRatio", per_type(&[0.45, 0.3])),
        ("coefficientRestitution", per_pair(2, &[0.9, 0.7, 0.7, 0.5])),
        ("coefficientFriction", per_pair(2, &[0.5, 0.4, 0.4, 0.3])),
    ];
    entries.extend(extra.iter().cloned());
    let mut sim = Sim::new(pair_line, properties(&entries), 2, 1.0e-6);
    sim.add(
        1,
        [-0.006, 0.0, 0.0],
        0.008,
        2500.0,
        [0.8, 0.0, 0.0],
        [0.0; 3],
    );
    sim.add(
        2,
        [0.006, 0.0, 0.0],
        0.005,
        7800.0,
        [-0.5, 0.0, 0.0],
        [0.0; 3],
    );
    sim
}

#[test]
fn head_on_hertz_matches_liggghts() {
    let mut sim = head_on("model hertz tangential history", &[]);
    let (_, count, equal) = replay(&mut sim, "head_on_hertz", 1e-12);
    assert_eq!(count, 401 * 2 * 3);
    assert_eq!(equal, count, "expected bitwise agreement");
}

#[test]
fn head_on_hooke_matches_liggghts() {
    let mut sim = head_on(
        "model hooke tangential history",
        &[("characteristicVelocity", GlobalValue::Scalar(1.0))],
    );
    let (_, _, _) = replay(&mut sim, "head_on_hooke", 1e-12);
}

#[test]
fn wall_drop_matches_liggghts() {
    let props = properties(&[
        ("youngsModulus", per_type(&[5.0e6])),
        ("poissonsRatio", per_type(&[0.45])),
        ("coefficientRestitution", per_pair(1, &[0.5])),
        ("coefficientFriction", per_pair(1, &[0.5])),
    ]);
    let mut sim = Sim::new("model hertz tangential history", props, 1, 1.0e-5);
    sim.gravity(9.81, [0.0, 0.0, -1.0]);
    sim.wall("model hertz tangential history primitive type 1 zplane 0.0");
    sim.add(
        1,
        [0.0, 0.0, 0.02],
        0.01,
        2500.0,
        [0.0, 0.0, -1.0],
        [0.0; 3],
    );
    let (_, count, equal) = replay(&mut sim, "wall_drop", 1e-12);
    assert_eq!(equal, count, "expected bitwise agreement");
}

fn oblique(rolling: &str) -> Sim {
    let props = properties(&[
        ("youngsModulus", per_type(&[1.0e7])),
        ("poissonsRatio", per_type(&[0.3])),
        ("coefficientRestitution", per_pair(1, &[0.6])),
        ("coefficientFriction", per_pair(1, &[0.4])),
        ("coefficientRollingFriction", per_pair(1, &[0.05])),
    ]);
    let mut sim = Sim::new(
        &format!("model hertz tangential history rolling_friction {rolling}"),
        props,
        1,
        5.0e-6,
    );
    sim.gravity(9.81, [0.0, 0.0, -1.0]);
    sim.wall(&format!(
        "model hertz tangential history rolling_friction {rolling} primitive type 1 zplane 0.0"
    ));
    sim.add(
        1,
        [-0.05, 0.0, 0.006],
        0.008,
        2500.0,
        [0.5, 0.0, -0.5],
        [0.0, 20.0, 0.0],
    );
    sim.add(
        1,
        [0.02, -0.002, 0.08],
        0.008,
        2500.0,
        [0.6, 0.0, 0.0],
        [0.0; 3],
    );
    sim.add(
        1,
        [0.04, 0.002, 0.08],
        0.008,
        2500.0,
        [-0.6, 0.0, 0.0],
        [0.0; 3],
    );
    sim
}

#[test]
fn oblique_rolling_cdt_matches_liggghts() {
    let mut sim = oblique("cdt");
    let (_, count, equal) = replay(&mut sim, "oblique_rolling_cdt", 1e-12);
    assert_eq!(equal, count, "expected bitwise agreement");
}

#[test]
fn oblique_rolling_epsd2_matches_liggghts() {
    let mut sim = oblique("epsd2");
    let (_, count, equal) = replay(&mut sim, "oblique_rolling_epsd2", 1e-12);
    assert_eq!(equal, count, "expected bitwise agreement");
}

#[test]
fn cohesion_sjkr_matches_liggghts() {
    let props = properties(&[
        ("youngsModulus", per_type(&[5.0e6])),
        ("poissonsRatio", per_type(&[0.45])),
        ("coefficientRestitution", per_pair(1, &[0.9])),
        ("coefficientFriction", per_pair(1, &[0.05])),
        ("cohesionEnergyDensity", per_pair(1, &[300000.0])),
    ]);
    let mut sim = Sim::new(
        "model hertz tangential history cohesion sjkr",
        props,
        1,
        1.0e-6,
    );
    sim.add(
        1,
        [-0.00205, -0.02, 0.0],
        0.004,
        2500.0,
        [0.02, 0.0, 0.0],
        [0.0; 3],
    );
    sim.add(
        1,
        [0.00205, -0.02, 0.0],
        0.004,
        2500.0,
        [-0.02, 0.0, 0.0],
        [0.0; 3],
    );
    sim.add(
        1,
        [-0.0025, 0.02, 0.0],
        0.004,
        2500.0,
        [0.5, 0.0, 0.0],
        [0.0; 3],
    );
    sim.add(
        1,
        [0.0025, 0.02, 0.0],
        0.004,
        2500.0,
        [-0.5, 0.0, 0.0],
        [0.0; 3],
    );
    let (_, count, equal) = replay(&mut sim, "cohesion_sjkr", 1e-12);
    assert_eq!(equal, count, "expected bitwise agreement");
    // the log of the deck reports 8 neighbour list builds (setup excluded)
    assert_eq!(sim.builds - 1, 8);
}

/// Primitive cylinders and sheared walls against the installed LIGGGHTS 3.8 (values from
/// runs of a one-particle deck: E 5e6, ν 0.45, e 0.5, μ 0.5, d 10 mm, ρ 2500, dt 1e-6,
/// `fix wall/gran model hertz tangential history primitive type 1 WALL`, v0 = (0.1, 0.05,
/// 0.02); columns x y z vx vy vz fx fy fz tqx tqy tqz at steps 0 and 300).
#[test]
fn cylinders_and_shear_match_liggghts() {
    // (wall arguments, initial position, dump line at step 0, dump line at step 300)
    let cases = [
        (
            "zcylinder 0.02 0.001 -0.002 shear x 0.4",
            [0.016, 0.001, 0.0],
            "1.6000000000000000e-02 1.0000000000000000e-03 0.0 1.0000000000000001e-01 5.0000000000000003e-02 2.0000000000000000e-02 -1.6106068346235016e+00 -3.4702211346541950e-01 -2.0960224360874660e-02 -1.9942640874737413e-05 9.9713204373687054e-05 -1.1845928679594020e-04",
            "1.5979152879843004e-02 1.0038712031755141e-03 5.1999980311846722e-06 -2.1805332351472864e-01 -1.9955556240823215e-02 1.4729927742161418e-02 -1.0735967155556909e+00 -2.3883310615265824e-01 -1.9772213051934405e-02 -1.8899103663510179e-05 9.4242576968164052e-05 -1.1218935195671043e-04",
        ),
        (
            "ycylinder 0.02 0.001 -0.002 shear x 0.4",
            [0.001, 0.0, 0.016],
            "1.0000000000000000e-03 0.0 1.6000000000000000e-02 1.0000000000000001e-01 5.0000000000000003e-02 2.0000000000000000e-02 -4.0203138010943895e-01 -5.2400560902186644e-02 -1.5196876505027275e+00 2.4928301093421761e-04 -4.6665779646885537e-04 -4.9856602186843534e-05",
            "1.0169680861886073e-03 1.3013372582750285e-05 1.5959570578365279e-02 1.8190269775114152e-02 3.6951566105237726e-02 -2.6567628257113413e-01 -2.7386639203922702e-01 -4.8549657357770420e-02 -9.0619002025546724e-01 2.3175231471617361e-04 -4.3491800882356499e-04 -4.6738596789015503e-05",
        ),
        (
            "xcylinder 0.02 0.001 -0.002 shear y 0.4",
            [0.0, 0.016, 0.001],
            "0.0 1.6000000000000000e-02 1.0000000000000000e-03 1.0000000000000001e-01 5.0000000000000003e-02 2.0000000000000000e-02 -1.0480112180437329e-01 -1.5476507091301321e+00 -3.1347066400587087e-01 -1.8746082422253159e-05 -9.9713204373687067e-05 4.9856602186843521e-04",
            "2.6021215157264239e-05 1.5967272506418224e-02 9.9630187224578797e-04 7.3850090522788972e-02 -2.4495049099532851e-01 -4.0002010686684589e-02 -9.7480058948617457e-02 -9.5069497564483862e-01 -1.9402294242909313e-01 -1.7675478341306820e-05 -9.3146364877921232e-05 4.6528924172288750e-04",
        ),
        (
            "zcylinder 0.02 0.001 -0.002 shear z 0.4",
            [0.001, 0.0229, 0.0],
            "1.0000000000000000e-03 2.2900000000000000e-02 0.0 1.0000000000000001e-01 5.0000000000000003e-02 2.0000000000000000e-02 -7.9828031601258786e-02 2.4817143732725955e-01 3.0334652008478341e-01 -1.5015652744196774e-03 0.0 -3.9514875642623090e-04",
            "1.0280629903987404e-03 2.2922100299588501e-02 1.3370900465494287e-05 9.0468057650539210e-02 9.2428840629368958e-02 5.6309838189504920e-02 -1.5226529084140919e-02 1.2083193603512332e-01 5.8421228388377940e-02 -2.8983092162680328e-04 3.2635782189695098e-07 -7.6214648817272612e-05",
        ),
        (
            "xplane 0.003 shear y 0.4",
            [0.0, 0.0, 0.0],
            "0.0 0.0 0.0 1.0000000000000001e-01 5.0000000000000003e-02 2.0000000000000000e-02 -2.6635315913197910e+01 5.9085506642537111e-01 -3.3763146652878342e-02 0.0 1.3505258661151336e-04 2.3634202657014844e-03",
            "-6.8899018075460248e-04 3.8466036878448795e-05 4.6590836069457894e-06 -3.9123597484199615e+00 1.9676367147241439e-01 1.1613504487290625e-02 -6.9798171033453791e+00 3.8669793098996352e-01 -2.2097024627997938e-02 0.0 9.6000415008283343e-05 1.6800072626449569e-03",
        ),
    ];
    let columns = [
        "x", "y", "z", "vx", "vy", "vz", "fx", "fy", "fz", "tqx", "tqy", "tqz",
    ];
    for (wall, x0, at_0, at_300) in cases {
        let props = properties(&[
            ("youngsModulus", per_type(&[5.0e6])),
            ("poissonsRatio", per_type(&[0.45])),
            ("coefficientRestitution", per_pair(1, &[0.5])),
            ("coefficientFriction", per_pair(1, &[0.5])),
        ]);
        let mut sim = Sim::new("model hertz tangential history", props, 1, 1.0e-6);
        sim.wall(&format!(
            "model hertz tangential history primitive type 1 {wall}"
        ));
        sim.add(1, x0, 0.01, 2500.0, [0.1, 0.05, 0.02], [0.0; 3]);
        sim.setup();
        for (frame, line) in [at_0, at_300].iter().enumerate() {
            let values: Vec<f64> = line.split(' ').map(|v| v.parse().unwrap()).collect();
            assert_eq!(values.len(), columns.len());
            if frame == 1 {
                for _ in 0..300 {
                    sim.step();
                }
            }
            for (name, &b) in columns.iter().zip(&values) {
                let a = sim.column(0, name);
                let err = if a == b {
                    0.0
                } else {
                    (a - b).abs() / b.abs().max(1e-300)
                };
                assert!(
                    err <= 1e-12,
                    "{wall}: frame {frame} {name}: wetdem {a:.16e} LIGGGHTS {b:.16e} ({err:.2e})"
                );
            }
        }
    }
}

/// Model combinations no regression deck covers, against the installed LIGGGHTS 3.8: two
/// spheres of two materials (types 1, 2: E 5e6/1e7, ν 0.45/0.3, d 4/3 mm, ρ 2500/7800)
/// colliding obliquely with spin while falling (gravity, fix order gravity then wall) onto
/// a `zplane 0` wall of material type 2 with the same model, 3000 steps of dt 1e-6 (deck in
/// the comments of `combination_deck`). Expected: the `%.16e` dump line of each particle at
/// step 3000 (`id x y z vx vy vz omegax omegay omegaz fx fy fz`). Tolerance 1e-12 relative.
#[test]
fn model_combinations_match_liggghts() {
    let cases = [
        (
            "model hertz tangential no_history",
            "",
            "1 -2.1839235527313914e-03 1.3261005524752757e-04 1.9987284302022553e-03 -9.5913004176904001e-02 2.7821742190688246e-02 1.0338495292344842e-01 -1.3738148853373916e+01 -4.5505326244624406e+01 1.0395195931317041e+01 3.0835607882191853e-04 -2.2147023132151569e-05 -7.9529766636453544e-03",
            "2 1.8556850641942644e-03 3.9769945974008834e-04 1.8788213796350130e-03 1.6094297653266360e-01 3.6061985256828341e-02 2.6147181218195686e-01 -2.0280627617481951e+01 9.7658108835419725e+01 -1.9745826455939959e+01 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
        (
            "model hertz tangential history rolling_friction epsd",
            "",
            "1 -2.1713861526580936e-03 1.2721671601604405e-04 2.0015020513183923e-03 -8.7366719080887500e-02 2.5729609113879816e-02 1.0246513238970192e-01 -1.3142947826111207e+01 -4.7723452124013207e+01 9.0903231360170871e+00 0.0000000000000000e+00 0.0000000000000000e+00 -8.2184063817908998e-04",
            "2 1.8248360742404964e-03 3.9185221593071866e-04 1.8760102157936354e-03 1.5123460284310822e-01 3.4472886797683462e-02 2.6126069251630746e-01 -1.5221609033468576e+01 8.0178251828586539e+01 -1.8317944347039113e+01 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
        (
            "model hertz tangential history cohesion sjkr2 rolling_friction cdt",
            "tangential_reduce on",
            "1 -1.7984545924997549e-03 1.4290002026936383e-04 1.8661232333388007e-03 5.4760423567606197e-03 -1.1396419402433912e-02 4.5455954147491838e-02 -1.6038298876987667e-01 9.4719366153498952e-01 -3.5019414971480445e+00 -1.2237581699606984e-03 4.3200115401353109e-04 2.2283572459743137e-02",
            "2 1.5053900770479942e-03 3.5909902175707123e-04 1.7677025497743436e-03 1.7758603512157418e-02 1.9177021740655324e-02 2.1723740836248218e-01 -8.2263617833872029e+00 -6.1135872679775971e-01 -3.2570369958792242e+00 -5.1088322881644756e-03 -6.8731045018906442e-04 -2.4186813299270867e-03",
        ),
        (
            "model hertz tangential history cohesion sjkr rolling_friction epsd2",
            "tangential_reduce on torsionTorque on",
            "1 -1.8726026394578826e-03 1.4747003975573451e-04 1.8695301440034187e-03 6.4024937240715124e-03 2.6403969470218565e-02 -1.7361525159977397e-03 -1.3213198125579376e+01 2.4195011724284172e+00 -1.7464817004804156e+00 2.5304073314409191e-03 3.6960440679201071e-04 3.8185039013263075e-02",
            "2 1.5775203918973106e-03 3.7526765183168594e-04 1.7841942173747404e-03 2.0536971325390924e-02 2.4766330645115717e-02 2.2264833563706485e-01 -1.2800571203805593e+01 7.0194570187454790e+00 -3.3435415667342729e+00 -3.7433818339427894e-03 -2.7908816220430780e-04 -2.1071508654610079e-03",
        ),
        (
            "model hertz tangential history",
            "limitForce on tangential_damping off",
            "1 -2.2127010863971859e-03 1.0941329720140070e-04 2.0104217827202181e-03 -8.4811752196745846e-02 2.2257772681281877e-02 1.1610855461496185e-01 -1.1831752678903023e+01 -7.3948725483132549e+01 1.8953469535500962e+00 0.0000000000000000e+00 0.0000000000000000e+00 -8.2184063817908998e-04",
            "2 1.8864479128536124e-03 4.1111107157910536e-04 1.8779038666318416e-03 1.8406258727177890e-01 4.3979392585154084e-02 2.6442640383401378e-01 -2.1854003330086940e+01 1.0546563226013598e+02 -2.8242581981230629e+01 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
        (
            "model hooke tangential history",
            "ktToKnUser on limitForce on",
            "1 -2.2097839105187662e-03 1.1873943208886289e-04 2.0255698954632557e-03 -8.6208729116148713e-02 2.3673552700214793e-02 1.1200435097996489e-01 -1.3607483304690703e+01 -7.9637745676848652e+01 6.2876637063763106e+00 0.0000000000000000e+00 0.0000000000000000e+00 -8.2184063817908998e-04",
            "2 1.8505607733512058e-03 3.9130431438782825e-04 1.9138300652308811e-03 1.5526807902212608e-01 3.1819096260367802e-02 2.6710724824341148e-01 -3.5464916470082180e+01 1.4369168052464786e+02 -2.3905202222587331e+01 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
        (
            "model hooke tangential no_history rolling_friction cdt",
            "torsionTorque on",
            "1 -2.1832506179878344e-03 1.2799650207701428e-04 2.0210064748440596e-03 -9.0267495491502245e-02 2.2588281753958855e-02 1.0129649408423609e-01 -1.0426229216035081e+01 -4.1170322739866542e+01 -1.2611838259486965e+00 0.0000000000000000e+00 0.0000000000000000e+00 -8.2184063817908998e-04",
            "2 1.8409705255388754e-03 3.9848107282852311e-04 1.9050828547073420e-03 1.5093641517059142e-01 3.6227164834970592e-02 2.6047089116893862e-01 -1.9169061218179973e+01 8.1638898438775200e+01 -1.6031338398408881e+00 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
        (
            "model hertz/stiffness tangential history",
            "",
            "1 -1.1972994005579013e-03 2.2603862540227486e-04 1.6771694548803097e-03 -1.4114441065590252e-01 2.1564981483717213e-02 -1.5663772796940548e-01 -1.9245389202762031e+01 7.9115948355920253e+01 -4.9459928875092452e+00 -2.6639378415999775e-02 -3.3703248318638261e-03 1.2826722019942064e-02",
            "2 1.1821841216798860e-03 3.5111840225250369e-04 8.8691251834310000e-04 2.2487169176602451e-01 4.9596341607986753e-02 -2.3680629318686122e-01 -1.2992584780088993e+01 3.5355240513531144e-01 -3.1727441426475089e+01 2.9536318031093228e-02 1.8916584680272644e-03 1.6571599980471148e-02",
        ),
        (
            "model hooke/stiffness tangential history",
            "",
            "1 -2.8335949669624000e-03 5.4980878511348919e-05 2.0567663215993802e-03 -2.6800697195530476e-01 8.8722363673922333e-03 1.8333329439400092e-01 -6.1138326940943841e+00 -8.5983195745165318e+01 -2.8223255155731355e+00 0.0000000000000000e+00 0.0000000000000000e+00 -8.2184063817908998e-04",
            "2 2.1326189364036831e-03 4.1411790087752219e-04 2.2982057054774367e-03 2.2784706136931165e-01 3.7497757473576948e-02 3.9080654043460855e-01 -5.8529389226689176e+01 2.8864217462281061e+02 -3.3168703192448042e+01 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
        (
            "model hooke/stiffness tangential history",
            "absolute_damping on",
            "1 -2.7470951499572703e-03 6.3132699158778986e-05 2.0650462799891604e-03 -2.3643694627153944e-01 1.1447256017007742e-02 1.7736133912625174e-01 -6.6236940917919869e+00 -8.7439447944554246e+01 -1.8634262764551852e+00 0.0000000000000000e+00 0.0000000000000000e+00 -8.2184063817908998e-04",
            "2 2.1022512087092980e-03 4.1197325647835824e-04 2.2521379544878624e-03 2.1812601716528568e-01 3.6964683709575508e-02 3.6836537354544285e-01 -5.5022433439064734e+01 2.6329433759864366e+02 -3.2204410329549418e+01 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
        (
            "model hooke/hysteresis tangential history",
            "",
            "1 -1.9320356189867144e-03 1.4391401699429440e-04 2.0342831041889669e-03 -1.0778046952293452e-02 3.3834303961099967e-02 9.9013279174045649e-02 -1.6843879173185204e+01 -5.1245079530333744e+00 1.0233814884911382e+01 0.0000000000000000e+00 0.0000000000000000e+00 -8.2184063817908998e-04",
            "2 1.6872790172418812e-03 3.8318495692670358e-04 1.8161927881022550e-03 8.6480428068046789e-02 3.0219186081492204e-02 2.0598414023873021e-01 -1.7950428172572074e+01 5.4588037577604510e+01 -1.9952060522257565e+01 0.0000000000000000e+00 0.0000000000000000e+00 -1.0817477400032272e-03",
        ),
    ];
    let columns = [
        "x", "y", "z", "vx", "vy", "vz", "omegax", "omegay", "omegaz", "fx", "fy", "fz",
    ];
    for (models, keywords, line1, line2) in cases {
        let mut sim = combination_deck(models, keywords);
        sim.setup();
        for _ in 0..3000 {
            sim.step();
        }
        for line in [line1, line2] {
            let values: Vec<f64> = line.split(' ').map(|v| v.parse().unwrap()).collect();
            assert_eq!(values.len(), columns.len() + 1);
            let i = sim.p.index_of(values[0] as i64).unwrap();
            for (name, &b) in columns.iter().zip(&values[1..]) {
                let a = sim.column(i, name);
                let err = if a == b {
                    0.0
                } else {
                    (a - b).abs() / b.abs().max(1e-300)
                };
                assert!(
                    err <= 1e-12,
                    "{models} {keywords}: id {} {name}: wetdem {a:.16e} LIGGGHTS {b:.16e} ({err:.2e})",
                    values[0]
                );
            }
        }
    }
}

/// The deck of [`model_combinations_match_liggghts`]:
/// ```text
/// create_box 2 ...; neighbor 0.002 bin; neigh_modify delay 0; timestep 1.0e-6
/// youngsModulus 5.e6 1.e7; poissonsRatio 0.45 0.3; coefficientRestitution 2 0.6 0.5 0.5 0.7
/// coefficientFriction 2 0.4 0.3 0.3 0.5; coefficientRollingFriction 2 0.05 0.04 0.04 0.03
/// coefficientRollingViscousDamping 2 0.3 0.2 0.2 0.4; cohesionEnergyDensity 2 3e5 2e5 2e5 1e5
/// characteristicVelocity 1.0; kn 2e4 3e4 3e4 4e4; kt 1e4 1.5e4 1.5e4 2e4
/// gamman 50 60 60 70; gammat 20 25 25 30; gamman_abs 0.05 0.06 0.06 0.07
/// gammat_abs 0.02 0.025 0.025 0.03; coefficientMaxElasticStiffness 3 (all)
/// coefficientAdhesionStiffness 0.5 (all); coefficientPlasticityDepth 0.1 (all)
/// pair_style gran MODELS KEYWORDS
/// fix gravi all gravity 9.81 vector 0.0 0.0 -1.0
/// fix zwall all wall/gran MODELS primitive type 2 zplane 0.0 KEYWORDS
/// atom 1: type 1 at (-0.0021, 0, 0.0025), d 0.004, ρ 2500, v (0.5, 0.1, -0.3), ω (0, 0, 30)
/// atom 2: type 2 at (0.0016, 0.0003, 0.0018), d 0.003, ρ 7800, v (-0.3, 0, -0.3), ω (10, 0, 0)
/// fix nve/sphere; run 3000
/// ```
fn combination_deck(models: &str, keywords: &str) -> Sim {
    let props = properties(&[
        ("youngsModulus", per_type(&[5.0e6, 1.0e7])),
        ("poissonsRatio", per_type(&[0.45, 0.3])),
        ("coefficientRestitution", per_pair(2, &[0.6, 0.5, 0.5, 0.7])),
        ("coefficientFriction", per_pair(2, &[0.4, 0.3, 0.3, 0.5])),
        (
            "coefficientRollingFriction",
            per_pair(2, &[0.05, 0.04, 0.04, 0.03]),
        ),
        (
            "coefficientRollingViscousDamping",
            per_pair(2, &[0.3, 0.2, 0.2, 0.4]),
        ),
        (
            "cohesionEnergyDensity",
            per_pair(2, &[300000.0, 200000.0, 200000.0, 100000.0]),
        ),
        ("characteristicVelocity", GlobalValue::Scalar(1.0)),
        ("kn", per_pair(2, &[2.0e4, 3.0e4, 3.0e4, 4.0e4])),
        ("kt", per_pair(2, &[1.0e4, 1.5e4, 1.5e4, 2.0e4])),
        ("gamman", per_pair(2, &[50.0, 60.0, 60.0, 70.0])),
        ("gammat", per_pair(2, &[20.0, 25.0, 25.0, 30.0])),
        ("gamman_abs", per_pair(2, &[0.05, 0.06, 0.06, 0.07])),
        ("gammat_abs", per_pair(2, &[0.02, 0.025, 0.025, 0.03])),
        ("coefficientMaxElasticStiffness", per_pair(2, &[3.0; 4])),
        ("coefficientAdhesionStiffness", per_pair(2, &[0.5; 4])),
        ("coefficientPlasticityDepth", per_pair(2, &[0.1; 4])),
    ]);
    let mut sim = Sim::new(&format!("{models} {keywords}"), props, 2, 1.0e-6);
    sim.gravity(9.81, [0.0, 0.0, -1.0]);
    sim.wall(&format!("{models} primitive type 2 zplane 0.0 {keywords}"));
    sim.add(
        1,
        [-0.0021, 0.0, 0.0025],
        0.004,
        2500.0,
        [0.5, 0.1, -0.3],
        [0.0, 0.0, 30.0],
    );
    sim.add(
        2,
        [0.0016, 0.0003, 0.0018],
        0.003,
        7800.0,
        [-0.3, 0.0, -0.3],
        [10.0, 0.0, 0.0],
    );
    sim
}
