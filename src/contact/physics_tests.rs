//! Physics checks of the contact models against independently derived values (closed-form
//! contact mechanics, hand evaluation of the manual's formulas). Each test states its
//! tolerance and why.

use std::f64::consts::PI;

use super::replay_tests::{model, per_pair, per_type, properties, Sim};
use super::{build, ForceField, PairList};
use crate::engine::domain::{Boundary, Domain};
use crate::engine::global_properties::{GlobalProperties, GlobalValue};
use crate::engine::particles::{NewParticle, Particles, Vec3};

fn materials(e: f64, mu: f64) -> GlobalProperties {
    properties(&[
        ("youngsModulus", per_type(&[5.0e6])),
        ("poissonsRatio", per_type(&[0.45])),
        ("coefficientRestitution", per_pair(1, &[e])),
        ("coefficientFriction", per_pair(1, &[mu])),
        ("coefficientRollingFriction", per_pair(1, &[0.05])),
        ("coefficientRollingViscousDamping", per_pair(1, &[0.3])),
        ("cohesionEnergyDensity", per_pair(1, &[3.0e5])),
        ("characteristicVelocity", GlobalValue::Scalar(1.0)),
        ("kn", per_pair(1, &[2.0e4])),
        ("kt", per_pair(1, &[1.0e4])),
        ("gamman", per_pair(1, &[50.0])),
        ("gammat", per_pair(1, &[20.0])),
        ("coefficientMaxElasticStiffness", per_pair(1, &[3.0])),
        ("coefficientAdhesionStiffness", per_pair(1, &[0.5])),
        ("coefficientPlasticityDepth", per_pair(1, &[0.1])),
    ])
}

fn domain() -> Domain {
    Domain::new(
        Vec3::new(-1.0, -1.0, -1.0),
        Vec3::new(1.0, 1.0, 1.0),
        [[Boundary::Fixed; 2]; 3],
    )
}

/// Two spheres of radius `r1`, `r2` (density 2500) along x with surface overlap `delta`,
/// particle 0 on the left; velocities and spins as given.
fn pair(r1: f64, r2: f64, delta: f64, v: [Vec3; 2], w: [Vec3; 2]) -> Particles {
    let mut p = Particles::default();
    let xs = [0.0, r1 + r2 - delta];
    for (k, (&x, r)) in xs.iter().zip([r1, r2]).enumerate() {
        let i = p.push(NewParticle {
            id: 0,
            kind: 1,
            x: Vec3::new(x, 0.0, 0.0),
            radius: r,
            density: 2500.0,
        });
        p.v[i] = v[k];
        p.omega[i] = w[k];
    }
    p
}

fn force_field(line: &str, props: &GlobalProperties) -> Box<dyn ForceField> {
    build(&model(line), props, 1, true).unwrap_or_else(|e| panic!("{line}: {e}"))
}

fn evaluate(ff: &dyn ForceField, p: &mut Particles, list: &mut PairList, dt: f64, update: bool) {
    for i in 0..p.len() {
        p.f[i] = Vec3::zeros();
        p.torque[i] = Vec3::zeros();
    }
    ff.compute_pairs(p, list, &domain(), dt, update);
}

fn listed(ff: &dyn ForceField, p: &Particles) -> PairList {
    let mut list = ff.new_pair_list();
    list.rebuild_from_pairs(&[(0, 1)], p, &domain());
    list
}

fn yeff(y: f64, nu: f64) -> f64 {
    // two equal materials: Y* = Y / (2 (1 - nu²))
    y / (2.0 * (1.0 - nu * nu))
}

/// Static Hertz overlap: `Fn = (4/3) Y* sqrt(R*) δ^{3/2}` (manual gran_model_hertz, Hertz
/// theory). Tolerance 1e-14 relative: both sides are ~6 IEEE operations on the same inputs
/// (the model forms `sqrt(R* δ) δ`, the reference `sqrt(R*) δ^1.5`), i.e. a few ulps.
#[test]
fn static_hertz_overlap() {
    let props = materials(0.5, 0.5);
    let ff = force_field("model hertz tangential history", &props);
    let (r1, r2, delta) = (0.004, 0.0025, 1.0e-5);
    let mut p = pair(r1, r2, delta, [Vec3::zeros(); 2], [Vec3::zeros(); 2]);
    let mut list = listed(ff.as_ref(), &p);
    evaluate(ff.as_ref(), &mut p, &mut list, 1e-6, false);
    let reff = r1 * r2 / (r1 + r2);
    let delta_actual = r1 + r2 - p.x[1].x; // the overlap the positions really give
    let expected = 4.0 / 3.0 * yeff(5.0e6, 0.45) * reff.sqrt() * delta_actual.powf(1.5);
    let fx = -p.f[0].x; // particle 0 is pushed to -x
    assert!(
        ((fx - expected) / expected).abs() < 1e-14,
        "{fx} vs {expected}"
    );
    assert_eq!(p.f[1].x, -p.f[0].x);
    assert_eq!(p.f[0].y, 0.0);
    assert_eq!(p.torque[0], Vec3::zeros());

    // the same against a zplane wall: R* = R, and the wall is a material of type 1
    let mut sim = Sim::new("model hertz", props, 1, 1e-6);
    sim.wall("model hertz primitive type 1 zplane 0.0");
    sim.add(
        1,
        [0.0, 0.0, 0.005 - 2.0e-5],
        0.01,
        2500.0,
        [0.0; 3],
        [0.0; 3],
    );
    sim.setup();
    let d = 0.005 - sim.p.x[0].z;
    let expected = 4.0 / 3.0 * yeff(5.0e6, 0.45) * 0.005f64.sqrt() * d.powf(1.5);
    let fz = sim.p.f[0].z;
    assert!(
        ((fz - expected) / expected).abs() < 1e-14,
        "{fz} vs {expected}"
    );
}

/// Normal damping: `Fn = kn δ - γn v_n` with `kn = 4/3 Y* sqrt(R* δ)`,
/// `γn = -2 sqrt(5/6) β sqrt(2 Y* sqrt(R* δ) m*)`, `β = ln e / sqrt(ln² e + π²)`
/// (manual gran_model_hertz), computed here by hand from e. Tolerance 1e-13: the hand value
/// uses `sqrt(5/6)` evaluated at run time and another grouping (a few ulps each term; the
/// terms have the same sign, so no cancellation).
#[test]
fn normal_damping_from_restitution() {
    let e: f64 = 0.5;
    let props = materials(e, 0.5);
    let ff = force_field("model hertz", &props);
    let (r, delta, vapp) = (0.002, 2.0e-5, 0.3);
    let mut p = pair(
        r,
        r,
        delta,
        [Vec3::new(vapp, 0.0, 0.0), Vec3::new(-vapp, 0.0, 0.0)],
        [Vec3::zeros(); 2],
    );
    let mut list = listed(ff.as_ref(), &p);
    evaluate(ff.as_ref(), &mut p, &mut list, 1e-6, false);
    let d = 2.0 * r - p.x[1].x;
    let reff = r / 2.0;
    let m = p.mass[0];
    let meff = m / 2.0;
    let y = yeff(5.0e6, 0.45);
    let beta = e.ln() / (e.ln().powi(2) + PI * PI).sqrt();
    let kn = 4.0 / 3.0 * y * (reff * d).sqrt();
    let gamman = -2.0 * (5.0f64 / 6.0).sqrt() * beta * (2.0 * y * (reff * d).sqrt() * meff).sqrt();
    let vn = -2.0 * vapp; // v_i - v_j along n = d/|d| = -x
    let expected = kn * d - gamman * vn;
    let fn_ = -p.f[0].x;
    assert!(gamman > 0.0);
    assert!(
        ((fn_ - expected) / expected).abs() < 1e-13,
        "{fn_} vs {expected}"
    );
}

/// Coulomb limit of `tangential history`: when the shear spring exceeds `μ|Fn|`, the
/// tangential force is exactly `μ|Fn|` and the stored displacement is rescaled to `-Ft/kt`
/// (manual gran_tangential_history). Tolerance 1e-14 relative (a rescale by a ratio computed
/// in two different groupings).
#[test]
fn coulomb_limit_rescales_the_spring() {
    let mu = 0.3;
    let props = materials(0.5, mu);
    let ff = force_field("model hertz tangential history", &props);
    let (r, delta, dt) = (0.002, 1.0e-5, 1.0e-4);
    // a large sliding velocity along y: one step of shear already exceeds the limit
    let mut p = pair(
        r,
        r,
        delta,
        [Vec3::new(0.0, 2.0, 0.0), Vec3::zeros()],
        [Vec3::zeros(); 2],
    );
    let mut list = listed(ff.as_ref(), &p);
    evaluate(ff.as_ref(), &mut p, &mut list, dt, true);
    let fn_ = -p.f[0].x;
    let ft = p.f[0].y;
    assert!(ft < 0.0, "friction opposes the sliding");
    assert!(
        ((ft.abs() - mu * fn_) / (mu * fn_)).abs() < 1e-14,
        "{ft} vs {}",
        mu * fn_
    );
    let d = 2.0 * r - p.x[1].x;
    let geff = 1.0 / (2.0 * 2.0 * (2.0 - 0.45) * (1.0 + 0.45) / 5.0e6);
    let kt = 8.0 * geff * (r / 2.0 * d).sqrt();
    let u = list.history(0);
    assert!(
        ((u[1] - (-ft / kt)) / u[1]).abs() < 1e-14,
        "u = {u:?}, -Ft/kt = {}",
        -ft / kt
    );
    // without the limit the spring would have been |v| dt = 2e-4 long
    assert!(u[1] < 2.0e-4);
    // torque on particle 0: -c_i n × Ft with n = -x, c_i = R - δ/2
    let expected_tz = -(r - d / 2.0) * -ft;
    assert!(((p.torque[0].z - expected_tz) / expected_tz).abs() < 1e-14);
}

/// Head-on collision of two equal spheres, integrated by the test's own velocity Verlet
/// (half kick, drift, force, half kick) with dt = 1e-7: the measured coefficient of
/// restitution is within 1% of the nominal e = 0.5 (LIGGGHTS's hertz damping law is
/// calibrated to give e; the README quotes 0.69992 for e = 0.7).
#[test]
fn head_on_restitution_is_nominal() {
    let props = materials(0.5, 0.5);
    let mut sim = Sim::new("model hertz tangential history", props, 1, 1.0e-7);
    sim.add(
        1,
        [-0.0021, 0.0, 0.0],
        0.004,
        2500.0,
        [0.5, 0.0, 0.0],
        [0.0; 3],
    );
    sim.add(
        1,
        [0.0021, 0.0, 0.0],
        0.004,
        2500.0,
        [-0.5, 0.0, 0.0],
        [0.0; 3],
    );
    sim.setup();
    let before = sim.p.v[1].x - sim.p.v[0].x;
    let (mut steps, mut touched) = (0, false);
    loop {
        sim.step();
        steps += 1;
        let gap = sim.p.x[1].x - sim.p.x[0].x - 0.004;
        touched |= gap < 0.0;
        assert!(steps < 2_000_000, "no rebound");
        if touched && gap > 1e-5 {
            break;
        }
    }
    let after = sim.p.v[1].x - sim.p.v[0].x;
    let cor = -after / before;
    println!("head-on hertz e = 0.5: measured restitution {cor:.6} after {steps} steps");
    assert!((cor - 0.5).abs() < 0.005, "measured restitution {cor}");
    // momentum is conserved exactly up to rounding
    let momentum = sim.p.mass[0] * sim.p.v[0].x + sim.p.mass[1] * sim.p.v[1].x;
    assert!(momentum.abs() < 1e-18, "{momentum}");
}

/// The i/j role of a pair does not matter: swapping the owner gives exactly negated forces
/// and the same torques (doc 8: IEEE-exact antisymmetry). This holds bit for bit for the
/// normal, tangential, cdt and epsd2 formulas; LIGGGHTS's own sjkr/sjkr2 areas and the epsd
/// rolling inertia are products whose factor order depends on which particle is i, so with
/// unequal radii they agree only to rounding (checked to 1e-14 relative), with equal radii
/// exactly.
#[test]
fn pair_evaluation_is_antisymmetric_bit_for_bit() {
    let props = materials(0.6, 0.4);
    let lines = [
        ("model hertz tangential history rolling_friction cdt", true),
        (
            "model hertz tangential history rolling_friction epsd2",
            true,
        ),
        ("model hooke tangential no_history", true),
        ("model hertz/stiffness tangential history", true),
        ("model hooke/stiffness tangential history", true),
        ("model hooke/hysteresis tangential history", true),
        (
            "model hertz tangential history cohesion sjkr rolling_friction epsd2",
            false,
        ),
        (
            "model hooke tangential no_history cohesion sjkr2 rolling_friction epsd",
            false,
        ),
    ];
    for (line, exact) in lines {
        for r2 in [0.0015, 0.002] {
            let ff = force_field(line, &props);
            let v = [Vec3::new(0.1, 0.3, -0.2), Vec3::new(-0.2, 0.05, 0.1)];
            let w = [Vec3::new(3.0, -2.0, 1.0), Vec3::new(-1.0, 4.0, 2.0)];
            let mut p = pair(0.002, r2, 3.0e-5, v, w);
            p.x[1].y = 1.0e-4;
            let mut a = p.clone();
            let mut list_a = ff.new_pair_list();
            list_a.rebuild_from_pairs(&[(0, 1)], &a, &domain());
            let mut list_b = ff.new_pair_list();
            list_b.rebuild_from_pairs(&[(1, 0)], &p, &domain());
            for _ in 0..5 {
                evaluate(ff.as_ref(), &mut a, &mut list_a, 1e-5, true);
                evaluate(ff.as_ref(), &mut p, &mut list_b, 1e-5, true);
                assert_eq!(a.f[0], -a.f[1], "{line}");
                for i in 0..2 {
                    if exact || r2 == 0.002 {
                        assert_eq!(a.f[i], p.f[i], "{line} r2 {r2}");
                        assert_eq!(a.torque[i], p.torque[i], "{line} r2 {r2}");
                    } else {
                        let rel = |x: Vec3, y: Vec3| (x - y).norm() / y.norm();
                        assert!(rel(a.f[i], p.f[i]) < 1e-14, "{line}");
                        assert!(rel(a.torque[i], p.torque[i]) < 1e-14, "{line}");
                    }
                }
            }
        }
    }
}

/// History sign convention at a rebuild: re-listing a sliding, rolling pair as (j, i) in the
/// middle of a contact continues the exact same trajectory as keeping (i, j).
#[test]
fn swapped_roles_at_rebuild_keep_the_trajectory() {
    let props = materials(0.6, 0.4);
    let ff = force_field(
        "model hertz tangential history rolling_friction epsd2",
        &props,
    );
    let v = [Vec3::new(0.05, 0.3, 0.0), Vec3::zeros()];
    let w = [Vec3::new(0.0, 0.0, 30.0), Vec3::zeros()];
    let p0 = pair(0.002, 0.002, 4.0e-5, v, w);
    let mut a = p0.clone();
    let mut b = p0;
    let mut la = listed(ff.as_ref(), &a);
    let mut lb = listed(ff.as_ref(), &b);
    for step in 0..40 {
        if step == 20 {
            la.rebuild_from_pairs(&[(0, 1)], &a, &domain());
            lb.rebuild_from_pairs(&[(1, 0)], &b, &domain());
            assert!(
                la.history(0).iter().any(|&h| h != 0.0),
                "the contact has history"
            );
        }
        evaluate(ff.as_ref(), &mut a, &mut la, 1e-6, true);
        evaluate(ff.as_ref(), &mut b, &mut lb, 1e-6, true);
        assert_eq!(a.f, b.f, "step {step}");
        assert_eq!(a.torque, b.torque, "step {step}");
        for p in [&mut a, &mut b] {
            for i in 0..2 {
                let f = p.f[i];
                let t = p.torque[i];
                let m = p.mass[i];
                p.v[i] += f * (1e-6 / m);
                let v = p.v[i];
                p.x[i] += v * 1e-6;
                p.omega[i] += t * (1e-6 / (0.4 * m * 0.002 * 0.002));
            }
        }
    }
}

/// Rolling friction cdt: a contact with a pure relative roll gets the torque
/// `μr kn δ R*` opposing the relative rotation (manual gran_rolling_friction_cdt).
/// Tolerance 1e-14 (same formula, different grouping).
#[test]
fn cdt_torque_magnitude() {
    let props = materials(0.6, 0.4);
    let ff = force_field("model hertz rolling_friction cdt", &props);
    let r = 0.002;
    let mut p = pair(
        r,
        r,
        2.0e-5,
        [Vec3::zeros(); 2],
        [Vec3::new(0.0, 0.0, 5.0), Vec3::zeros()],
    );
    let mut list = listed(ff.as_ref(), &p);
    evaluate(ff.as_ref(), &mut p, &mut list, 1e-6, false);
    let d = 2.0 * r - p.x[1].x;
    let kn = 4.0 / 3.0 * yeff(5.0e6, 0.45) * (r / 2.0 * d).sqrt();
    let expected = 0.05 * kn * d * (r / 2.0);
    assert!(((-p.torque[0].z - expected) / expected).abs() < 1e-14);
    assert_eq!(p.torque[1].z, -p.torque[0].z);
}

/// SJKR cohesion of two equal spheres: the attractive force is `k_c π a²` with the
/// intersection-disc radius `a² = R² - (r/2)²` (manual gran_cohesion_sjkr, mathworld
/// sphere-sphere intersection). Tolerance 1e-10 relative: the manual's product form
/// cancels catastrophically for small overlaps (δ/R = 1e-3 loses ~3 digits).
#[test]
fn sjkr_cohesion_is_energy_density_times_disc_area() {
    let props = materials(0.6, 0.4);
    let dry = force_field("model hertz", &props);
    let wet = force_field("model hertz cohesion sjkr", &props);
    let r = 0.002;
    let mut p = pair(r, r, 2.0e-6, [Vec3::zeros(); 2], [Vec3::zeros(); 2]);
    let mut q = p.clone();
    let mut l1 = listed(dry.as_ref(), &p);
    let mut l2 = listed(wet.as_ref(), &q);
    evaluate(dry.as_ref(), &mut p, &mut l1, 1e-6, false);
    evaluate(wet.as_ref(), &mut q, &mut l2, 1e-6, false);
    let dist = p.x[1].x;
    let area = PI * (r * r - dist * dist / 4.0);
    let cohesion = q.f[0].x - p.f[0].x; // attractive: pulls particle 0 towards +x
    let expected = 3.0e5 * area;
    assert!(
        ((cohesion - expected) / expected).abs() < 1e-10,
        "{cohesion} vs {expected}"
    );
}

/// Simple constant-coefficient models: hooke/stiffness `Fn = k̂n δ - m* γ̂n v_n`
/// (manual gran_model_hooke_stiffness) and hertz/stiffness
/// `Fn = sqrt(R* δ) (k̂n δ - m* γ̂n v_n)`. Tolerance 1e-14.
#[test]
fn stiffness_models_use_the_given_constants() {
    let props = materials(0.6, 0.4);
    let r = 0.002;
    let v = [Vec3::new(0.1, 0.0, 0.0), Vec3::zeros()];
    for (line, hertzian) in [
        ("model hooke/stiffness", false),
        ("model hertz/stiffness", true),
    ] {
        let ff = force_field(line, &props);
        let mut p = pair(r, r, 3.0e-5, v, [Vec3::zeros(); 2]);
        let mut list = listed(ff.as_ref(), &p);
        evaluate(ff.as_ref(), &mut p, &mut list, 1e-6, false);
        let d = 2.0 * r - p.x[1].x;
        let meff = p.mass[0] / 2.0;
        let scale = if hertzian { (r / 2.0 * d).sqrt() } else { 1.0 };
        let expected = scale * (2.0e4 * d + meff * 50.0 * 0.1);
        let fn_ = -p.f[0].x;
        assert!(
            ((fn_ - expected) / expected).abs() < 1e-14,
            "{line}: {fn_} vs {expected}"
        );
    }
}

/// hooke/hysteresis (doc 2.4): virgin loading follows `kn δ`; unloading from `δmax` follows
/// the stiffer branch `k2 (δ - δmax) + kn δmax` with `k2 = kn + (k2Max - kn) δmax/δlim`;
/// `δmax` is kept in the history (raised even in the setup pass). Static contacts (v = 0),
/// tolerance 1e-13 (hand evaluation in another grouping).
#[test]
fn hysteresis_loading_and_unloading() {
    let props = materials(0.6, 0.4);
    let ff = force_field("model hooke/hysteresis", &props);
    let r = 0.002;
    let mut p = pair(r, r, 4.0e-5, [Vec3::zeros(); 2], [Vec3::zeros(); 2]);
    let mut list = listed(ff.as_ref(), &p);
    evaluate(ff.as_ref(), &mut p, &mut list, 1e-6, false);
    let d_max = 2.0 * r - p.x[1].x;
    assert_eq!(list.history(0), &[d_max]);
    let meff = p.mass[0] / 2.0;
    let y = yeff(5.0e6, 0.45);
    let s = (r / 2.0f64).sqrt();
    let kn = 16.0 / 15.0 * s * y * (15.0 * meff / (16.0 * s * y)).powf(0.2);
    let loading = -p.f[0].x;
    assert!(((loading - kn * d_max) / (kn * d_max)).abs() < 1e-13);
    p.x[1].x += 2.0e-5; // unload to half the overlap
    evaluate(ff.as_ref(), &mut p, &mut list, 1e-6, true);
    let d = 2.0 * r - p.x[1].x;
    let k2max = 3.0 * kn;
    let d_lim = k2max / (k2max - kn) * 0.1 * 2.0 * (r / 2.0);
    let k2 = kn + (k2max - kn) * d_max / d_lim;
    let expected = k2 * (d - d_max) + kn * d_max;
    let unloading = -p.f[0].x;
    assert!(expected < kn * d);
    assert!(
        ((unloading - expected) / expected).abs() < 1e-12,
        "{unloading} vs {expected}"
    );
    assert_eq!(list.history(0), &[d_max]);
}

/// Missing properties are reported with the model that needs them and the line to add.
#[test]
fn missing_properties_are_named() {
    let props = properties(&[
        ("youngsModulus", per_type(&[5.0e6])),
        ("poissonsRatio", per_type(&[0.45])),
        ("coefficientRestitution", per_pair(1, &[0.5])),
    ]);
    let err = build(&model("model hertz tangential history"), &props, 1, true)
        .err()
        .unwrap();
    assert!(
        err.contains("tangential history needs the global property coefficientFriction"),
        "{err}"
    );
    assert!(
        err.contains("fix ID all property/global coefficientFriction peratomtypepair 1 1.0"),
        "{err}"
    );
    let err = build(&model("model hooke"), &props, 1, true).err().unwrap();
    assert!(
        err.contains("model hooke needs the global property characteristicVelocity"),
        "{err}"
    );
    let err = build(&model("model hertz rolling_friction epsd"), &props, 1, true)
        .err()
        .unwrap();
    assert!(err.contains("coefficientRollingFriction"), "{err}");
    let ok = build(&model("model hertz"), &props, 1, true).unwrap();
    assert_eq!(ok.history_len(), 0);
    assert_eq!(ok.contact_range_factor(), 1.0);
    let y11 = ok.effective_youngs_modulus(1, 1).unwrap();
    assert!((y11 / yeff(5.0e6, 0.45) - 1.0).abs() < 1e-15);
    assert_eq!(ok.effective_youngs_modulus(2, 1), None);
    assert_eq!(ok.stress_strain_exponent(), 1.5);
}

/// The pair loop's two ways through the list (every entry in groups of four whatever
/// their rows, or first the selection of those in range in blocks of 64 entries, see
/// `Kernel::selects`), each taking the hertz + tangential history contacts four at a time
/// where it can, give bitwise the same forces, torques, histories and touching record:
/// five particles against 19 partners each (95 entries), every second one touching, the
/// others apart but listed, all moving so that the shear histories grow, over three
/// passes. The loop over all entries packs entries 0-91 (groups across rows) and
/// evaluates the last three alone, two of them touching; the selecting loop packs those
/// two (its second block, entries 64-94, selects 16 touching pairs) and evaluates the
/// last two touching pairs of its first block alone (34 selected), so packed and scalar
/// contacts are compared both ways (and the second block starts inside a row). Both are
/// also compared with the scalar path alone (one list per pair), which checks the packed
/// lanes and the order in which their sums are added.
/// Every particle has the same radius and mass here, so the packed groups take the
/// common `R_i + R_j`, `R*` and `m*` (`Uniform` in the kernel) while the scalar path
/// computes them per pair.
#[test]
fn selecting_and_row_loops_agree_bitwise() {
    assert_pair_loops_agree(HERTZ, &materials(0.5, 0.5), 1, 0.02, |_| false, |_| 1.0);
}

/// As [`selecting_and_row_loops_agree_bitwise`] for `model hooke` (packed too), whose
/// stiffness does not depend on the overlap: with one radius, one mass and one type the
/// packed groups take coefficients computed once per pass (with unequal radii, two types
/// or frozen partners, in the tests below, they compute them per contact, with a power).
#[test]
fn hooke_loops_agree_bitwise() {
    assert_pair_loops_agree(HOOKE, &materials(0.5, 0.5), 1, 0.02, |_| false, |_| 1.0);
}

/// As [`selecting_and_row_loops_agree_bitwise`] with EPSD2's rolling resistance (packed
/// too: each entry's history block holds the shear displacement, then the rolling torque).
#[test]
fn epsd2_loops_agree_bitwise() {
    for model in [HERTZ_EPSD2, HOOKE_EPSD2] {
        assert_pair_loops_agree(model, &materials(0.5, 0.5), 1, 0.02, |_| false, |_| 1.0);
    }
}

/// The combinations the packed path evaluates.
const HERTZ: &str = "model hertz tangential history";
/// See [`HERTZ`].
const HOOKE: &str = "model hooke tangential history";
/// See [`HERTZ`].
const HERTZ_EPSD2: &str = "model hertz tangential history rolling_friction epsd2";
/// See [`HERTZ`].
const HOOKE_EPSD2: &str = "model hooke tangential history rolling_friction epsd2";
/// Every combination the packed path evaluates.
const PACKED: [&str; 4] = [HERTZ, HOOKE, HERTZ_EPSD2, HOOKE_EPSD2];

/// As [`selecting_and_row_loops_agree_bitwise`] with partner k's radius `1 + k/500` times
/// the centre's (the same density, so the masses differ too): the packed groups gather
/// and combine each lane's radii and masses. The touching pattern is the same (partners
/// at `1.98 R` touch, those at `2.1 R` stay apart: `R + R_k <= 2.036 R`).
#[test]
fn loops_agree_with_unequal_radii() {
    let grow = |k: usize| 1.0 + k as f64 / 500.0;
    for model in PACKED {
        assert_pair_loops_agree(model, &materials(0.5, 0.5), 1, 0.02, |_| false, grow);
    }
}

/// As [`selecting_and_row_loops_agree_bitwise`] with two atom types (the touching
/// partners alternate; every type pair has its own `Y*`, `G*`, `β` and `μ`), every third
/// partner frozen (`m* = m_i`), and sliding fast enough for the Coulomb limit where the
/// friction is low: at 0.5 m/s the first step's shear displacement is 5e-6 m, and
/// `kt |u| / |Fn|` is about `6 (G*/Y*) |u| / δ` = 0.5 at the overlap of 2e-5 m, ten times
/// `μ` = 0.05 of the pairs of types 1 and 2 (they slide) and below `μ` = 0.9 of type 1
/// with type 1 (most of those stick). EPSD2's rolling torques of the pairs of types 1 and 2
/// reach their limit `|Fn| R* μr` (`μr` = 0.0005: about 2e-9 N m at that overlap) where
/// the spins differ by more than a few rad/s (the first step adds `dt kt R*² |w_t|`, about
/// 7.5e-10 N m per rad/s), and those of type 1 with type 1 (`μr` = 0.05) stay below it.
/// That the limit is reached is checked against the same contacts with `μr` = 1 for
/// unequal types, which no torque here reaches: the rolling torques of unequal types are
/// then larger for some contacts (and never smaller), those of equal types the same bits.
#[test]
fn loops_agree_with_types_frozen_partners_and_sliding() {
    const MU: [f64; 4] = [0.9, 0.05, 0.05, 0.05];
    let frozen = |k| k % 3 == 1;
    for model in PACKED {
        let props = two_types(MU);
        let limited = assert_pair_loops_agree(model, &props, 2, 0.5, frozen, |_| 1.0);
        if model.ends_with("epsd2") {
            let free = two_types_rolling(MU, [0.05, 1.0, 1.0, 0.05]);
            let free = assert_pair_loops_agree(model, &free, 2, 0.5, frozen, |_| 1.0);
            assert_rolling_limit_reached(&limited, &free);
        }
    }
}

/// For [`loops_agree_with_types_frozen_partners_and_sliding`]: the entries' histories
/// (shear displacement, then rolling torque) with the low rolling friction of unequal
/// types (`limited`) and with a high one (`free`). Entry `e`'s partner `e % 19` has type
/// `1 + (e % 19 / 2) % 2`; every centre has type 1.
fn assert_rolling_limit_reached(limited: &[Vec<f64>], free: &[Vec<f64>]) {
    let torque = |h: &[f64]| Vec3::new(h[3], h[4], h[5]).norm();
    let mut capped = 0;
    for (e, (l, f)) in limited.iter().zip(free).enumerate() {
        if (e % 19 / 2) % 2 == 0 {
            assert_eq!(l, f, "entry {e}: equal types are not limited");
        } else {
            assert!(torque(l) <= torque(f), "entry {e}: {l:?} against {f:?}");
            capped += (torque(l) < 0.99 * torque(f)) as usize;
        }
    }
    assert!(
        capped >= 5,
        "{capped} contacts of unequal types at their rolling limit"
    );
}

/// Two atom types of different `Y`, `ν` and restitution per type pair, with the friction
/// coefficients `mu` of the type pairs (1,1), (1,2), (2,1), (2,2) (and hooke's
/// characteristic velocity, and rolling friction coefficients of 0.05 for equal types and
/// 0.0005 for unequal ones).
fn two_types(mu: [f64; 4]) -> GlobalProperties {
    two_types_rolling(mu, [0.05, 0.0005, 0.0005, 0.05])
}

/// [`two_types`] with the rolling friction coefficients `mur` of the four type pairs.
fn two_types_rolling(mu: [f64; 4], mur: [f64; 4]) -> GlobalProperties {
    properties(&[
        ("youngsModulus", per_type(&[5.0e6, 8.0e6])),
        ("poissonsRatio", per_type(&[0.45, 0.3])),
        ("coefficientRestitution", per_pair(2, &[0.5, 0.7, 0.7, 0.9])),
        ("coefficientFriction", per_pair(2, &mu)),
        ("characteristicVelocity", GlobalValue::Scalar(0.5)),
        ("coefficientRollingFriction", per_pair(2, &mur)),
    ])
}

/// The check of the two loops for the `model_line` (a combination the packed path
/// evaluates, which the check asserts): partner `k` (0..19) of each centre has type
/// `1 + (k / 2) % ntypes`, moves at up to `speed` (m/s) times 1, 1.5, 2, 2.5 or 3 (by centre),
/// is frozen if `frozen(k)` and has `radius(k)` times the centre's radius. Returns the
/// entries' histories after the three passes.
fn assert_pair_loops_agree(
    model_line: &str,
    props: &GlobalProperties,
    ntypes: usize,
    speed: f64,
    frozen: impl Fn(usize) -> bool,
    radius: impl Fn(usize) -> f64,
) -> Vec<Vec<f64>> {
    const FROZEN: u32 = 1 << 3;
    const CENTRES: usize = 5;
    const PARTNERS: usize = 19;
    let mut ff = build(&model(model_line), props, ntypes, true).unwrap_or_else(|e| panic!("{e}"));
    // Only with frozen partners: without, hooke's coefficients of equal bodies and one type
    // are computed once per pass.
    if (0..PARTNERS).any(&frozen) {
        ff.set_frozen_group(FROZEN);
    }
    let r = 0.001;
    let mut p = Particles::default();
    let mut pairs = Vec::new();
    for c in 0..CENTRES {
        let origin = Vec3::new(0.01 * c as f64, 0.0, 0.0);
        let centre = p.push(NewParticle {
            id: 0,
            kind: 1,
            x: origin,
            radius: r,
            density: 2500.0,
        });
        for k in 0..PARTNERS {
            let angle = 0.3 * k as f64;
            let d = if k % 2 == 0 { 1.98 * r } else { 2.1 * r };
            let i = p.push(NewParticle {
                id: 0,
                kind: 1 + (k / 2 % ntypes) as u32,
                x: origin + Vec3::new(d * angle.cos(), d * angle.sin(), 0.1 * r * (k % 3) as f64),
                radius: r * radius(k),
                density: 2500.0,
            });
            let s = speed / 0.02 * (1.0 + 0.5 * c as f64);
            p.v[i] = Vec3::new(0.01 * s * angle.sin(), -0.02 * s, 0.003 * s * k as f64);
            p.omega[i] = Vec3::new(1.0, 0.5 * k as f64, -2.0);
            if frozen(k) {
                p.mask[i] |= FROZEN;
            }
            pairs.push((centre, i));
        }
    }
    let run = |interacting: usize| {
        let mut q = p.clone();
        let mut list = ff.new_pair_list();
        list.rebuild_from_pairs(&pairs, &q, &domain());
        list.record_touching(true);
        let mut forces = Vec::new();
        for _ in 0..3 {
            list.set_interacting(interacting);
            evaluate(ff.as_ref(), &mut q, &mut list, 1e-5, true);
            forces.push((q.f.clone(), q.torque.clone()));
        }
        let histories: Vec<Vec<f64>> = (0..list.len()).map(|e| list.history(e).to_vec()).collect();
        // A pass over all entries makes the owner column only for the packed path's groups.
        let packed = list.entry_owners().is_some();
        (
            forces,
            histories,
            list.touching().map(<[bool]>::to_vec),
            packed,
        )
    };
    let selected = run(0);
    let full = run(pairs.len());
    assert!(full.3, "{model_line}: the packed path");
    assert_eq!(selected.0, full.0);
    assert_eq!(selected.1, full.1);
    assert_eq!(selected.2, full.2);
    // The scalar path: one list per pair (a single entry is never packed), each step's
    // forces summed over the lists in entry order, as one pass adds them.
    let mut q = p.clone();
    let mut lists: Vec<PairList> = (pairs.iter())
        .map(|&pair| {
            let mut list = ff.new_pair_list();
            list.rebuild_from_pairs(&[pair], &q, &domain());
            list
        })
        .collect();
    let mut scalar = Vec::new();
    for _ in 0..3 {
        let mut sums = (vec![Vec3::zeros(); q.len()], vec![Vec3::zeros(); q.len()]);
        for list in &mut lists {
            evaluate(ff.as_ref(), &mut q, list, 1e-5, true);
            for x in 0..q.len() {
                sums.0[x] += q.f[x];
                sums.1[x] += q.torque[x];
            }
        }
        scalar.push(sums);
    }
    assert_eq!(selected.0, scalar, "packed and scalar forces");
    let histories: Vec<Vec<f64>> = lists.iter().map(|l| l.history(0).to_vec()).collect();
    assert_eq!(selected.1, histories, "packed and scalar histories");
    let touching = selected.2.expect("recorded");
    let pattern = (0..CENTRES * PARTNERS).map(|e| (e % PARTNERS).is_multiple_of(2));
    assert_eq!(touching, pattern.collect::<Vec<_>>());
    assert!(
        selected.1.iter().any(|h| h.iter().any(|&v| v != 0.0)),
        "histories grew"
    );
    selected.1
}

/// The packed wall path ([`Kernel::packed_wall`](super::kernel)) against the scalar one,
/// bit for bit: a pass over eleven near particles (nine touching: two groups of four
/// packed, the ninth alone; one near but apart, its history zeroed; one beyond
/// `cutneighmax`, its history kept) against eleven passes over one particle each (one
/// touching particle is never packed), over three steps with history updates. Two atom
/// types with a wall of type 2, a z-cylinder sheared across its axis (the wall's velocity
/// differs per particle, Δ has two components) and a sheared x-plane. The particles of
/// type 1 move fast enough along the wall to slide (`kt |u| / |Fn|` is about
/// `6 (G*/Y*) |u| / δ`, over 1 at the first step, against μ = 0.05 of types 1 and 2),
/// those of type 2 twenty times slower (below μ = 0.9 once the overlap exceeds 2 um).
#[test]
fn packed_and_scalar_wall_contacts_agree_bitwise() {
    for model_line in PACKED {
        assert_wall_contacts_agree(model_line);
    }
}

/// [`packed_and_scalar_wall_contacts_agree_bitwise`] for one model line.
fn assert_wall_contacts_agree(model_line: &str) {
    use super::wall::{PrimitiveWall, WallShape};
    let props = two_types([0.9, 0.05, 0.05, 0.9]);
    let ff = build(&model(model_line), &props, 2, true).unwrap_or_else(|e| panic!("{e}"));
    let cylinder = WallShape::Cylinder {
        axis: 2,
        radius: 0.02,
        c1: 0.0,
        c2: 0.0,
    };
    let plane = WallShape::Plane {
        axis: 0,
        position: 0.0,
    };
    // the walls move at 6 mm/s (0.3/s times the cylinder's radius) and 5 mm/s
    for (shape, shear_dim, speed) in [(cylinder, 0, 0.3), (plane, 1, 0.005)] {
        let mut wall = PrimitiveWall::new(shape, 2, 2)
            .and_then(|w| w.with_shear(shear_dim, speed))
            .unwrap_or_else(|e| panic!("{e}"));
        wall.cutneighmax = 0.0004;
        let r = 0.001;
        let mut p = Particles::default();
        // gap of particle k: overlaps of 1..9 um, then 0.2 mm (near), then 1 mm (far).
        let gaps: Vec<f64> = (1..=9)
            .map(|k| -1.0e-6 * k as f64)
            .chain([2e-4, 1e-3])
            .collect();
        for (k, gap) in gaps.iter().enumerate() {
            let angle = 0.5 * k as f64;
            let r = r * (1.0 + 0.05 * k as f64);
            let x = match shape {
                WallShape::Cylinder { radius, .. } => {
                    let rho = radius - r - gap;
                    Vec3::new(rho * angle.cos(), rho * angle.sin(), 0.003 * k as f64)
                }
                WallShape::Plane { .. } => Vec3::new(r + gap, 0.003 * k as f64, 0.0),
            };
            let i = p.push(NewParticle {
                id: k as i64 + 1,
                kind: 1 + (k % 2) as u32,
                x,
                radius: r,
                density: 2500.0,
            });
            // type 2 slower: its contacts stick (mixed groups for Real::select3)
            let s = if k % 2 == 0 { 1.0 } else { 0.05 };
            p.v[i] = Vec3::new(-0.01, 0.2 * s * angle.sin(), 0.05 * s * k as f64);
            p.omega[i] = Vec3::new(3.0, -(k as f64), 2.0) * s;
        }
        let n = p.len();
        let run = |passes: Vec<Vec<usize>>| {
            let mut q = p.clone();
            let mut histories: Vec<_> = (passes.iter())
                .map(|near| {
                    let mut h = ff.new_wall_history();
                    h.track(near.clone());
                    h
                })
                .collect();
            let mut out = Vec::new();
            for _ in 0..3 {
                q.f.iter_mut().for_each(|f| *f = Vec3::zeros());
                q.torque.iter_mut().for_each(|t| *t = Vec3::zeros());
                for h in &mut histories {
                    ff.compute_wall(&mut q, &wall, h, 1e-5, true, false);
                }
                let values: Vec<f64> = histories.iter().flat_map(|h| h.values().to_vec()).collect();
                out.push((q.f.clone(), q.torque.clone(), values));
            }
            out
        };
        let one_pass = run(vec![(0..n).collect()]);
        let singles = run((0..n).map(|i| vec![i]).collect());
        assert_eq!(one_pass, singles);
        let (f, _, values) = &one_pass[2];
        assert!(f[..9].iter().all(|f| f.norm() > 0.0), "nine touch: {f:?}");
        assert!(f[9..].iter().all(|f| *f == Vec3::zeros()), "two apart");
        let grew = |u: &[f64]| u.iter().any(|&u| u != 0.0);
        // Each touching particle's shear displacement and, with EPSD2, its rolling torque.
        let hl = ff.history_len();
        assert!(values[..9 * hl].chunks(3).all(grew), "histories grew");
    }
}
