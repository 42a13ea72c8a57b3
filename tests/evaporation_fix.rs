//! `fix liquidtransport/evaporation` run from decks, against references computed here
//! independently of the code under test (src/evaporation): closed forms for `simple`, the
//! Stefan–Fuchs rate evaluated by hand at a fixed temperature, a fourth-order Runge–Kutta
//! integration of the coupled heat and mass balance for `Gunn`, the d^2 law of a shrinking
//! droplet, and the liquid and energy ledgers (docs/evaporation.md, docs/validation/
//! evaporation.md).

mod thermo_table;

use std::f64::consts::PI;
use thermo_table::{close, tables, Table};

mod common;

/// Latent heat of the decks (J/kg), water's.
const L: f64 = 2.257e6;
/// tempEvaporate of the decks (K).
const T_EVAP: f64 = 373.15;
/// The sphere of the single-particle decks: radius (m) and solid density (kg/m^3).
const R: f64 = 1e-3;
const RHO: f64 = 2500.0;
/// Liquid density (kg/m^3) of the built-in water.
const RHO_L: f64 = 1000.0;
/// Molar gas constant (J/(mol K)) and water's molar mass (kg/mol).
const R_GAS: f64 = 8.314462618;
const M_WATER: f64 = 0.01801528;

fn solid_volume() -> f64 {
    4.0 / 3.0 * PI * R.powi(3)
}

fn solid_mass() -> f64 {
    RHO * solid_volume()
}

/// One single-particle deck: a 2 mm sphere at rest (no integrator), `fix heat/gran`
/// starting at `t0` with capacity `cp`, a heat source `source` (W), liquid `content` (%),
/// the evaporation fix line `fix_args`, `steps` steps of `dt`; thermo every `every` with
/// the ledger (`liq` on particles, `evap` evaporated, `imb` imbalance, `lat` latent heat),
/// the thermal energy `e` and the temperature `t`.
#[derive(Clone, Copy)]
struct Single {
    fix_args: &'static str,
    cp: f64,
    t0: f64,
    content: f64,
    source: f64,
    dt: f64,
    steps: u64,
    every: u64,
}

impl Single {
    fn deck(&self) -> String {
        format!(
            "{box}timestep {dt:e}
fix k all property/global thermalConductivity peratomtype 1.
fix c all property/global thermalCapacity peratomtype {cp:e}
fix e1 all property/global latentHeat peratomtype {L:e}
fix e2 all property/global tempEvaporate peratomtype {T_EVAP}
fix e3 all property/global liquidHeatCapacity peratomtype 4186
global_scalar lq0 surfaceLiquidContentInitial value {content:e}
fix heat all heat/gran/conduction initial_temperature {t0}
fix evap all liquidtransport/evaporation {args}
create_atoms 1 single 0 0 0 units box
set atom 1 diameter {d:e} density {RHO}
set atom 1 property/atom heatSource {source:e}
compute tp all reduce max f_Temp[0]
variable liq equal f_evap[1]
variable evap equal f_evap[2]
variable imb equal f_evap[5]
variable lat equal f_evap[6]
variable e equal f_heat
variable t equal c_tp
thermo_style custom step atoms v_liq v_evap v_imb v_lat v_e v_t
thermo_modify format float %.17g
thermo {every}
run {steps}
",
            box = common::SMALL_BOX.deck(),
            dt = self.dt,
            cp = self.cp,
            content = self.content,
            t0 = self.t0,
            args = self.fix_args,
            d = 2.0 * R,
            source = self.source,
            every = self.every,
            steps = self.steps,
        )
    }

    fn run(&self) -> Table {
        let run = common::deck(&self.deck(), &[]);
        assert_eq!(
            run.status, 0,
            "wetdem failed:\n{}\n{}",
            run.stdout, run.stderr
        );
        assert!(
            !run.stdout.contains("nan"),
            "NaN in the output:\n{}",
            run.stdout
        );
        let mut t = tables(&run.stdout);
        assert_eq!(t.len(), 1, "{}", run.stdout);
        t.pop().unwrap()
    }

    /// The thermal mass m c_p (J/K).
    fn capacity(&self) -> f64 {
        solid_mass() * self.cp
    }

    fn liquid(&self) -> f64 {
        RHO_L * solid_volume() * self.content / 100.0
    }
}

/// Checks every row: liquid never negative, the liquid ledger closes to round-off (1e-12
/// of the initial liquid: a few conversions per step between content and mass), and the
/// energy ledger closes: C (T - T0) + Σ L dm = Q t for a constant source (1e-12 of the
/// thermal energy C T plus the heat supplied: the round-off of the heat fix's Euler sum and
/// of its Σ c_p m T).
fn check_ledgers(s: &Single, t: &Table) {
    let liquid0 = t.at(0, "liq");
    let e0 = t.at(0, "e");
    for row in &t.rows {
        let step = row[0] as i64;
        let liq = t.at(step, "liq");
        assert!(liq >= 0.0, "negative liquid {liq} at step {step}");
        assert!(
            t.at(step, "imb").abs() <= 1e-12 * liquid0.max(1e-300),
            "liquid ledger open by {} at step {step}",
            t.at(step, "imb")
        );
        let supplied = s.source * s.dt * step as f64;
        let balance = t.at(step, "e") - e0 + t.at(step, "lat") - supplied;
        assert!(
            balance.abs() <= 1e-12 * (supplied.abs() + e0.abs()),
            "energy ledger open by {balance} J at step {step}"
        );
    }
}

/// `simple` with a constant heat input P from T0 < T_e: the particle warms to T_e in
/// C (T_e - T0) / P, dries in L m_l / P holding T_e, then warms again, so at any later time
/// T = T_e + P (t - t_dry) / C with t_dry = (C (T_e - T0) + L m_l) / P. Decision 15 makes
/// this exact for any step: checked to 1e-9 relative (round-off of 12000 Euler steps of
/// the heat fix) with dt = 1 ms, and with one step of 10^4 s (10^3 times the drying time).
#[test]
fn simple_model_dries_in_the_closed_form_time_for_any_step() {
    for (dt, steps) in [(1e-3, 12000), (1e4, 1)] {
        let s = Single {
            fix_args: "",
            cp: 1000.0,
            t0: 363.15,
            content: 10.0,
            source: 0.1,
            dt,
            steps,
            every: steps / 12,
        };
        let t = s.run();
        check_ledgers(&s, &t);
        let c = s.capacity();
        let t_dry = (c * (T_EVAP - s.t0) + L * s.liquid()) / s.source;
        let t_end = dt * steps as f64;
        let measured = t_end - c * (t.last("t") - T_EVAP) / s.source;
        close(measured, t_dry, 1e-9);
        assert_eq!(t.last("liq"), 0.0);
        close(t.last("evap"), s.liquid(), 1e-12);
    }
}

/// The held temperature: while wet, `simple` never exceeds T_e, and a particle exactly at
/// T_e without heat input evaporates nothing (decision 13, inclusive), with heat input it
/// evaporates at once.
#[test]
fn simple_model_holds_the_evaporation_temperature() {
    let mut s = Single {
        fix_args: "evaporation_model simple",
        cp: 1000.0,
        t0: T_EVAP,
        content: 5.0,
        source: 0.0,
        dt: 1e-3,
        steps: 100,
        every: 10,
    };
    let t = s.run();
    assert_eq!(t.last("evap"), 0.0);
    assert_eq!(t.last("t"), T_EVAP);
    s.source = 0.05;
    let t = s.run();
    check_ledgers(&s, &t);
    close(t.last("evap"), 0.05 * 0.1 / L, 1e-12);
    for row in &t.rows {
        assert!(row[7] <= T_EVAP, "{row:?}");
    }
}

/// IAPWS-IF97 region 4 saturation pressure (Pa), eq. 30 of IAPWS R7-97(2012), written
/// here from the release for the test (the code under test has its own).
fn p_sat_water(t: f64) -> f64 {
    const N: [f64; 10] = [
        0.116_705_214_527_67e4,
        -0.724_213_167_032_06e6,
        -0.170_738_469_400_92e2,
        0.120_208_247_024_70e5,
        -0.323_255_503_223_33e7,
        0.149_151_086_135_30e2,
        -0.482_326_573_615_91e4,
        0.405_113_405_420_57e6,
        -0.238_555_575_678_49,
        0.650_175_348_447_98e3,
    ];
    let th = t + N[8] / (t - N[9]);
    let a = th * th + N[0] * th + N[1];
    let b = N[2] * th * th + N[3] * th + N[4];
    let c = N[5] * th * th + N[6] * th + N[7];
    (2.0 * c / (-b + (b * b - 4.0 * a * c).sqrt())).powi(4) * 1e6
}

/// The Stefan–Fuchs rate (kg/s) of a sphere of diameter d at rest in still air at
/// 101325 Pa (Sh = 2 for both models at Re = 0), surface vapour density `rho_s`:
/// mdot = rho_s (pi d^2/4) (2 D / d) ln(1 / (1 - X_s)), D = 2.381065/p (T/273.15)^1.81,
/// X_s = p_sat(T) / p.
fn rate_at_rest(t: f64, d: f64, rho_s: f64) -> f64 {
    let p = 101325.0;
    let diffusion = 2.381065 / p * (t / 273.15).powf(1.81);
    let x_s = p_sat_water(t) / p;
    rho_s * PI * d * d / 4.0 * 2.0 * diffusion / d * (1.0 / (1.0 - x_s)).ln()
}

/// Gunn's surface vapour density M p_sat / (R T) (kg/m^3).
fn saturated_density(t: f64) -> f64 {
    M_WATER * p_sat_water(t) / (R_GAS * t)
}

/// At a fixed temperature (thermal capacity 10^15 J/(kg K): the latent heat moves T by
/// ~1e-10 K) and a fixed size the rate is constant, so the evaporated mass grows linearly
/// at the hand-computed rate (1e-9 relative: the temperature drift) and the particle dries
/// in the step that contains m_l / mdot.
#[test]
fn rate_models_at_a_fixed_temperature_follow_the_stefan_fuchs_rate() {
    let t = 330.0;
    let d = 2.0 * R;
    for (args, rho_s, dt) in [
        ("evaporation_model boil", 1.0, 0.05),
        ("evaporation_model Gunn", saturated_density(t), 1.0),
    ] {
        let rate = rate_at_rest(t, d, rho_s);
        let mut s = Single {
            fix_args: args,
            cp: 1e15,
            t0: t,
            content: 10.0,
            source: 0.0,
            dt,
            steps: 0,
            every: 1,
        };
        let t_dry = s.liquid() / rate;
        s.steps = (t_dry / dt).ceil() as u64 + 2;
        let table = s.run();
        check_ledgers(&s, &table);
        let half = (t_dry / dt / 2.0) as i64;
        close(table.at(half, "evap") / (half as f64 * dt), rate, 1e-9);
        let dry = table
            .rows
            .iter()
            .find(|r| r[2] == 0.0)
            .expect("the particle dries")[0];
        assert!(
            (dry - 1.0) * dt < t_dry && t_dry <= dry * dt,
            "{args}: dried in step {dry}, expected t_dry = {t_dry} s"
        );
    }
}

/// The reference for Gunn with heating: C dT/dt = P - L mdot(T), dm/dt = -mdot(T) with
/// mdot of [`rate_at_rest`] and Gunn's rho_s, integrated by classical RK4 with h = 0.05 s;
/// the drying time is located by linear interpolation inside the last step (error O(h^2)).
fn gunn_reference_drying_time(c: f64, p: f64, t0: f64, m0: f64) -> f64 {
    let d = 2.0 * R;
    let f = |t: f64| rate_at_rest(t, d, saturated_density(t));
    let deriv = |t: f64| ((p - L * f(t)) / c, -f(t));
    let h = 0.05;
    let (mut temp, mut m, mut time) = (t0, m0, 0.0);
    loop {
        let k1 = deriv(temp);
        let k2 = deriv(temp + 0.5 * h * k1.0);
        let k3 = deriv(temp + 0.5 * h * k2.0);
        let k4 = deriv(temp + h * k3.0);
        let dm = h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        if m + dm <= 0.0 {
            return time + h * m / -dm;
        }
        temp += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        m += dm;
        time += h;
    }
}

/// The drying time a run shows: the last row with liquid, extrapolated with the rate of the
/// row before it (an O(dt^2) location of the zero).
fn measured_drying_time(t: &Table, dt: f64) -> f64 {
    let k = t
        .rows
        .iter()
        .position(|r| r[2] == 0.0)
        .expect("the particle dries");
    let (a, b) = (&t.rows[k - 2], &t.rows[k - 1]);
    let rate = (a[2] - b[2]) / ((b[0] - a[0]) * dt);
    b[0] * dt + b[2] / rate
}

/// Gunn with a heat input of 0.1 mW from 290 K: the particle warms to where heating and
/// evaporative cooling balance and dries in ~10^4 s. The time to dry converges to the RK4
/// reference at first order (backward Euler in the fix): the observed order over
/// dt = 16, 8, 4, 2 s is checked to lie in [0.8, 1.3] and the error at 2 s below 1e-6
/// (measured: 5.4e-8 at 16 s, 6.5e-9 at 2 s; the steps are far below the time scales).
#[test]
fn gunn_drying_time_converges_to_an_independent_integration() {
    let base = Single {
        fix_args: "evaporation_model Gunn",
        cp: 1000.0,
        t0: 290.0,
        content: 10.0,
        source: 1e-4,
        dt: 0.0,
        steps: 0,
        every: 1,
    };
    let reference =
        gunn_reference_drying_time(base.capacity(), base.source, base.t0, base.liquid());
    let mut errors = Vec::new();
    for dt in [16.0, 8.0, 4.0, 2.0] {
        let s = Single {
            dt,
            steps: (1.3 * reference / dt) as u64,
            ..base
        };
        let t = s.run();
        check_ledgers(&s, &t);
        errors.push(((measured_drying_time(&t, dt) - reference) / reference).abs());
    }
    eprintln!(
        "reference drying time {reference} s, relative errors at dt 16, 8, 4, 2 s: {errors:?}"
    );
    for w in errors.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!(
            (0.8..=1.3).contains(&order),
            "order {order}, errors {errors:?}"
        );
    }
    assert!(errors[3] < 1e-6, "errors {errors:?}");
}

/// The deck of the two-material tests: type 1 an ordinary 2 mm sphere, type 2 a
/// droplet_solid material (a spray droplet: a 0.1 mm solid core carrying its liquid), both
/// at rest without an integrator; `cp` is the thermal capacity of both, `body` the rest.
fn two_materials(cp: f64, args: &str, body: &str) -> String {
    let header = common::GranularBox {
        ntypes: 2,
        ..common::SMALL_BOX
    }
    .deck();
    format!(
        "{header}fix k all property/global thermalConductivity peratomtype 1. 1.
fix c all property/global thermalCapacity peratomtype {cp:e} {cp:e}
fix e1 all property/global latentHeat peratomtype {L:e} {L:e}
fix e2 all property/global tempEvaporate peratomtype {T_EVAP} {T_EVAP}
fix e3 all property/global liquidHeatCapacity peratomtype 4186 4186
fix ds all property/global dropletSolid peratomtype 0 1
global_scalar lq0 surfaceLiquidContentInitial value 1
fix heat all heat/gran/conduction initial_temperature 300
fix evap all liquidtransport/evaporation {args}
{body}"
    )
}

/// Radius of the droplets' solid core (m) and the content (%) that makes a 1 mm droplet:
/// V_l = (10^3 - 1) V_s.
const CORE: f64 = 5e-5;
const DROPLET_CONTENT: f64 = 99900.0;

/// A droplet (always mass and size following its liquid) at 300 K in still air shrinks by
/// the d^2 law: mdot = (pi/2) rho_s D ln(1/(1-X_s)) d and dV/dt = (pi/2) d^2 dd/dt give
/// d^2 = d0^2 - K t, K = 2 rho_s D ln(1/(1-X_s)) / rho_l, exactly even with the solid core.
/// Checked to 5e-4 of d0^2 (backward Euler with dt = 5 s against a lifetime of ~2e4 s;
/// measured 1.4e-4, printed). Once dry, the droplet is deleted and its solid volume booked.
#[test]
fn a_droplet_shrinks_by_the_d2_law_and_is_deleted_when_dry() {
    let d0 = 1e-3;
    let t = 300.0;
    let rho_s = saturated_density(t);
    let k = rate_at_rest(t, 1.0, rho_s) / (PI / 2.0) * 2.0 / RHO_L;
    let lifetime = (d0 * d0 - 4.0 * CORE * CORE) / k;
    let dt = 5.0;
    let first = (0.9 * lifetime / dt) as u64;
    let deck = two_materials(
        1e18,
        "evaporation_model Gunn",
        &format!(
            "timestep {dt}
create_atoms 2 single 0 0 0 units box
set atom 1 diameter {core2:e} density 2500
set atom 1 property/atom surfaceLiquidContent {DROPLET_CONTENT}
variable d2 equal (2*radius[1])^2
variable liq equal f_evap[1]
variable evap equal f_evap[2]
thermo_style custom step atoms v_d2 v_liq v_evap
thermo_modify format float %.17g
thermo 100
run {first}
variable imb equal f_evap[5]
thermo_style custom step atoms v_liq v_evap v_imb evap.total_deleted_solid_2
thermo_modify format float %.17g
run {rest}
",
            core2 = 2.0 * CORE,
            rest = (0.2 * lifetime / dt) as u64
        ),
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}\n{}", run.stdout, run.stderr);
    let t = tables(&run.stdout);
    let (shrink, dry) = (&t[0], &t[1]);
    let d2_0 = shrink.at(0, "d2");
    close(d2_0, d0 * d0, 1e-12);
    let mut worst: f64 = 0.0;
    for row in &shrink.rows {
        let expected = d0 * d0 - k * row[0] * dt;
        worst = worst.max((row[2] - expected).abs() / (d0 * d0));
    }
    eprintln!("d^2 law: largest deviation {worst:e} of d0^2");
    assert!(worst < 5e-4, "{worst}");
    let liquid0 = shrink.at(0, "liq");
    assert_eq!(dry.last("Atoms"), 0.0);
    assert_eq!(dry.last("liq"), 0.0);
    close(dry.last("evap"), liquid0, 1e-12);
    assert!(dry.last("imb").abs() < 1e-12 * liquid0);
    close(
        dry.last("total_deleted_"),
        4.0 / 3.0 * PI * CORE.powi(3),
        1e-14,
    );
}

/// Spray -> particle: a droplet touching a particle hands it all its liquid in the first
/// step (c_p += 100 m_l / (rho_l V_s,p)) and is deleted at the start of the next; the
/// liquid on the particles is unchanged (1e-14: one conversion), the solid is booked.
#[test]
fn a_droplet_touching_a_particle_wets_it_and_disappears() {
    let deck = two_materials(
        1000.0,
        "",
        "timestep 1e-5
create_atoms 1 single 0 0 0 units box
create_atoms 2 single 0.0014 0 0 units box
set atom 1 diameter 0.002 density 2500
set atom 2 diameter 0.0001 density 2500
set atom 2 property/atom surfaceLiquidContent 99900
compute cmax all reduce max f_surfaceLiquidContent[0]
variable liq equal f_evap[1]
variable imb equal f_evap[5]
thermo_style custom step atoms c_cmax v_liq v_imb evap.total_deleted_solid_2
thermo_modify format float %.17g
thermo 1
run 3
",
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}\n{}", run.stdout, run.stderr);
    let t = &tables(&run.stdout)[0];
    let droplet_liquid = RHO_L * 4.0 / 3.0 * PI * CORE.powi(3) * DROPLET_CONTENT / 100.0;
    let expected = 1.0 + 100.0 * droplet_liquid / (RHO_L * solid_volume());
    assert_eq!(t.at(0, "Atoms"), 2.0);
    assert_eq!(t.at(1, "Atoms"), 2.0);
    assert_eq!(t.at(2, "Atoms"), 1.0);
    close(t.at(1, "cmax"), expected, 1e-14);
    close(t.last("liq"), t.at(0, "liq"), 1e-14);
    assert!(t.last("imb").abs() < 1e-14 * t.at(0, "liq"));
    close(
        t.last("total_deleted_"),
        4.0 / 3.0 * PI * CORE.powi(3),
        1e-14,
    );
}

/// `coupling_interval N` (decision 19): evaporatedMassAccumulated restarts after every
/// N-th step. At a fixed temperature the rate is constant, so at step 15 it holds 5 steps
/// and at 10 and 20 ten steps of evaporation (1e-9: the temperature drift).
#[test]
fn evaporated_mass_accumulates_over_the_coupling_interval() {
    let s = Single {
        fix_args: "evaporation_model Gunn coupling_interval 10",
        cp: 1e15,
        t0: 330.0,
        content: 10.0,
        source: 0.0,
        dt: 1.0,
        steps: 20,
        every: 5,
    };
    let deck = s.deck().replace(
        "thermo_style custom step atoms",
        "compute acc all reduce sum f_evaporatedMassAccumulated[0]\nthermo_style custom step atoms c_acc",
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    let per_step = rate_at_rest(330.0, 2.0 * R, saturated_density(330.0));
    close(t.at(5, "acc"), 5.0 * per_step, 1e-9);
    close(t.at(10, "acc"), 10.0 * per_step, 1e-9);
    close(t.at(15, "acc"), 5.0 * per_step, 1e-9);
    close(t.at(20, "acc"), 10.0 * per_step, 1e-9);
}

/// The deprecated `liquid_density` runs the same physics as a species of that density with
/// water's other constants (identical output), and warns. (`water` redefined without
/// Antoine coefficients keeps its IAPWS-IF97 saturation pressure.)
#[test]
fn deprecated_liquid_density_runs_the_same_physics() {
    let s = Single {
        fix_args: "evaporation_model Gunn liquid_density 800",
        cp: 1000.0,
        t0: 300.0,
        content: 10.0,
        source: 1e-4,
        dt: 10.0,
        steps: 200,
        every: 20,
    };
    let old = common::deck(&s.deck(), &[]);
    assert_eq!(old.status, 0, "{}", old.stderr);
    let text = format!("{}{}", old.stdout, old.stderr);
    assert!(text.contains("liquid_density is deprecated"), "{text}");
    let new = Single {
        fix_args: "evaporation_model Gunn liquid_species_name water",
        ..s
    };
    let deck = new.deck().replace(
        "fix evap all",
        "liquid_species water density 800 molar_mass 0.01801528\nfix evap all",
    );
    let new = common::deck(&deck, &[]);
    assert_eq!(new.status, 0, "{}", new.stderr);
    let (a, b) = (&tables(&old.stdout)[0], &tables(&new.stdout)[0]);
    assert_eq!(a.rows, b.rows);
    assert!(a.last("evap") > 0.0);
}

/// The specification's example line runs as written; with `{mass,size}` the particle's
/// mass is m_s + m_l and its radius that of V_s + V_l (decision 17), from the first run on.
#[test]
fn the_specifications_example_line_runs() {
    let s = Single {
        fix_args: "transport no liquid_species_name liquid variable_properties {mass,size}",
        cp: 1000.0,
        t0: 300.0,
        content: 10.0,
        source: 0.0,
        dt: 1e-3,
        steps: 10,
        every: 10,
    };
    let deck = s
        .deck()
        .replace(
            "fix evap all",
            "liquid_species liquid density 1000 molar_mass 0.01801528\nfix evap all",
        )
        .replace(
            "thermo_style custom step atoms",
            "variable r equal radius[1]\nvariable m equal mass[1]\nthermo_style custom step atoms v_r v_m",
        );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let t = &tables(&run.stdout)[0];
    close(t.at(0, "r"), R * 1.1f64.cbrt(), 1e-14);
    close(t.at(0, "m"), solid_mass() + s.liquid(), 1e-14);
}

/// Hard cases (issue 6): each runs without NaN, never shows negative liquid, and keeps both
/// ledgers closed ([`check_ledgers`]); the case's own expectation is checked too.
#[test]
fn hard_cases_stay_finite_and_keep_the_ledgers() {
    // X_s >= 1: a wet particle above the boiling point (373.12 K at 101325 Pa) flashes its
    // excess heat into vapour at once and never exceeds the boiling point while wet.
    let boiling = Single {
        fix_args: "evaporation_model Gunn",
        cp: 1000.0,
        t0: 400.0,
        content: 10.0,
        source: 0.0,
        dt: 1e-3,
        steps: 100,
        every: 1,
    };
    let t = boiling.run();
    check_ledgers(&boiling, &t);
    let flashed = boiling.capacity() * (400.0 - 373.2) / L;
    assert!(
        t.at(1, "evap") >= flashed,
        "{} < {flashed}",
        t.at(1, "evap")
    );
    assert!(t.rows[1..].iter().all(|r| r[7] < 373.2), "{:?}", t.rows[1]);
    // The liquid runs out within the first step: what is left of the excess heat warms the
    // dry particle, T' = T_e + (C (T0 - T_e) - L m_l) / C.
    let flash_dry = Single {
        fix_args: "",
        t0: T_EVAP + 50.0,
        content: 0.1,
        ..boiling
    };
    let t = flash_dry.run();
    check_ledgers(&flash_dry, &t);
    let c = flash_dry.capacity();
    close(
        t.at(1, "t"),
        T_EVAP + (c * 50.0 - L * flash_dry.liquid()) / c,
        1e-13,
    );
    assert_eq!(t.at(1, "liq"), 0.0);
    // A step 10^3 times the drying time (~1e4 s) with Gunn and heating.
    let long = Single {
        fix_args: "evaporation_model Gunn",
        t0: 290.0,
        source: 1e-4,
        dt: 1e7,
        steps: 2,
        ..boiling
    };
    let t = long.run();
    check_ledgers(&long, &t);
    assert_eq!(t.last("liq"), 0.0);
    close(t.last("evap"), long.liquid(), 1e-12);
    // No liquid at all: the particle only warms, T = T0 + P t / C.
    let dry = Single {
        content: 0.0,
        dt: 1.0,
        steps: 100,
        ..long
    };
    let t = dry.run();
    check_ledgers(&dry, &t);
    assert_eq!(t.last("evap"), 0.0);
    close(t.last("t"), 290.0 + 1e-4 * 100.0 / dry.capacity(), 1e-13);
    // A 100 nm particle (thermal mass 1.3e-15 J/K) without heat input: evaporating its film
    // would take 1.2e-13 J, so evaporative cooling slows it down within the first steps of
    // 1 microsecond; the temperature falls and the liquid decreases, all finite.
    let nano = Single {
        fix_args: "evaporation_model Gunn",
        t0: 330.0,
        source: 0.0,
        content: 10.0,
        dt: 1e-6,
        steps: 10,
        every: 1,
        ..boiling
    };
    let deck = nano
        .deck()
        .replace(&format!("diameter {:e}", 2.0 * R), "diameter 1e-7");
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(!run.stdout.contains("nan"));
    let t = &tables(&run.stdout)[0];
    for w in t.rows.windows(2) {
        assert!(w[1][2] < w[0][2] && w[1][2] > 0.0, "{w:?}");
        assert!(w[1][7] < w[0][7] && w[1][7] > 200.0, "{w:?}");
    }
    assert!(t.last("imb").abs() <= 1e-12 * t.at(0, "liq"));
}

/// Deck errors of the fix name the missing piece and how to define it.
#[test]
fn missing_pieces_are_named() {
    let s = Single {
        fix_args: "",
        cp: 1000.0,
        t0: 300.0,
        content: 10.0,
        source: 0.0,
        dt: 1e-3,
        steps: 1,
        every: 1,
    };
    let cases = [
        (
            s.deck().replace(
                "fix e1 all property/global latentHeat peratomtype 2.257e6\n",
                "",
            ),
            "evaporation needs latentHeat for every material",
        ),
        (
            s.deck()
                .replace(
                    "fix heat all heat/gran/conduction initial_temperature 300\n",
                    "",
                )
                .replace("f_heat", "1")
                .replace("compute tp all reduce max f_Temp[0]\n", "")
                .replace("set atom 1 property/atom heatSource 0e0\n", "")
                .replace("c_tp", "1"),
            "needs particle temperatures and heat flows: define fix heat/gran/conduction",
        ),
        (
            s.deck().replace(
                "global_scalar lq0 surfaceLiquidContentInitial value 1e1\n",
                "",
            ),
            "surfaceLiquidContentInitial",
        ),
        (
            s.deck().replace(
                "liquidtransport/evaporation ",
                "liquidtransport/evaporation fluid_pressure 1e5",
            ),
            "fluid_pressure is a keyword of evaporation_model boil and Gunn, not of simple",
        ),
        (
            s.deck()
                .replace("run 1", "fix evap2 all liquidtransport/evaporation\nrun 1"),
            "only one fix liquidtransport/evaporation may be defined",
        ),
    ];
    for (deck, message) in cases {
        let run = common::deck(&deck, &[]);
        assert_eq!(run.status, 1, "{deck}\n{}", run.stderr);
        assert!(run.stderr.contains(message), "{message}:\n{}", run.stderr);
        assert!(!run.stderr.contains("panicked"), "{}", run.stderr);
    }
}
