//! Acceptance tests: replays of the LIGGGHTS reference decks in
//! `/work/shared/regression` with a small velocity-Verlet driver implementing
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

const REGRESSION: &str = "/work/shared/regression";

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
        let history = ff.new_wall_history(0);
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
        self.pairs.rebuild(&candidates, &self.p, &self.domain);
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
                    ff.compute_wall(&mut self.p, wall, history, 1, self.dt, update)
                }
            }
        }
    }

    /// `run` setup (doc 7.3): neighbour build, setup force without history update.
    pub fn setup(&mut self) {
        let max_r = self.p.radius.iter().copied().fold(0.0, f64::max);
        let cutneighmax = 2.0 * max_r + self.skin;
        for fix in &mut self.fixes {
            if let PostForce::Wall(_, wall, history) = fix {
                wall.cutneighmax = cutneighmax;
                history.resize(self.p.len());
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
