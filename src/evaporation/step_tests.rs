//! The per-particle step against closed forms, an independent high-accuracy integration of
//! the rate law, and the hard cases of issue 6. Every test checks that no NaN appears, liquid
//! never goes negative, and energy closes: C (T' - T) + L dm = Q.

use super::film::{Solid, VariableProperties};
use super::materials::Material;
use super::stefan_fuchs::tests::gunn_in_air;
use super::stefan_fuchs::{RateLaw, SurfaceModel};
use super::step::{Evaporator, Model, Outcome, ParticleState};
use crate::engine::particles::sphere_mass;

/// Water on a glass-like solid (SI).
const WATER: Material = Material {
    latent_heat: 2.257e6,
    temp_evaporate: 373.15,
    liquid_heat_capacity: 4186.0,
};
const SOLID_DENSITY: f64 = 2500.0;
const SOLID_HEAT_CAPACITY: f64 = 800.0;
const LIQUID_DENSITY: f64 = 1000.0;

fn particle(radius: f64, content: f64, temperature: f64) -> ParticleState {
    ParticleState {
        solid: Solid {
            mass: sphere_mass(radius, SOLID_DENSITY),
            radius,
        },
        heat_capacity: SOLID_HEAT_CAPACITY,
        temperature,
        liquid_content: content,
        heat: 0.0,
        speed: 0.0,
    }
}

fn evaporator(model: Model, variable: VariableProperties) -> Evaporator {
    Evaporator {
        model,
        liquid_density: LIQUID_DENSITY,
        variable,
    }
}

fn gunn() -> Evaporator {
    evaporator(Model::rate(gunn_in_air()), VariableProperties::default())
}

fn simple() -> Evaporator {
    evaporator(Model::Simple, VariableProperties::default())
}

fn thermal_mass(p: &ParticleState) -> f64 {
    p.solid.mass * p.heat_capacity
}

/// Checks the outcome of a step without `mass` in variable_properties: finite, liquid >= 0,
/// and C (T' - T) + L dm = Q to 1e-10 of the energies involved (each sub-step closes to
/// round-off; a stiff step has up to a few hundred sub-steps).
fn check(p: &ParticleState, o: &Outcome) {
    assert!(
        o.temperature.is_finite() && o.liquid_content.is_finite(),
        "{o:?}"
    );
    assert!(o.liquid_content >= 0.0 && o.evaporated >= 0.0, "{o:?}");
    let sensible = thermal_mass(p) * (o.temperature - p.temperature);
    let latent = WATER.latent_heat * o.evaporated;
    let scale = p.heat.abs() + sensible.abs() + latent.abs() + 1e-300;
    assert!(
        (sensible + latent - p.heat).abs() <= 1e-10 * scale,
        "energy: sensible {sensible} + latent {latent} != heat {}",
        p.heat
    );
}

/// Runs steps of `dt` with heat from `heat_of(state)` until dry (at most `max` steps);
/// returns the time to dry (from the step's `dried_at`) and the last state.
fn dry(
    e: &Evaporator,
    mut p: ParticleState,
    dt: f64,
    max: usize,
    heat_of: impl Fn(&ParticleState) -> f64,
) -> (f64, ParticleState) {
    for n in 0..max {
        p.heat = heat_of(&p);
        let o = e.step(&WATER, &p, dt);
        check(&p, &o);
        p.temperature = o.temperature;
        p.liquid_content = o.liquid_content;
        if let Some(at) = o.dried_at {
            assert_eq!(o.liquid_content, 0.0);
            return (n as f64 * dt + at, p);
        }
    }
    panic!("not dry after {max} steps");
}

/// simple, constant heat input P from below tempEvaporate: it warms for C (T_e - T0) / P,
/// is held at T_e while L m_l / P evaporates, then warms again; the dry-out time is the
/// closed form t = (C (T_e - T0) + L m_l) / P to 1e-9 (round-off over ~1600 steps).
#[test]
fn simple_dry_out_time_for_constant_heat() {
    let p0 = particle(1e-3, 10.0, 293.15);
    let power = 1e-3;
    let m_l = p0.solid.liquid_mass(10.0, LIQUID_DENSITY);
    let closed = (thermal_mass(&p0) * (373.15 - 293.15) + WATER.latent_heat * m_l) / power;
    let dt = 1.0;
    let e = simple();
    let mut held = 0;
    let mut p = p0;
    for _ in 0..(closed / dt) as usize {
        p.heat = power * dt;
        let o = e.step(&WATER, &p, dt);
        check(&p, &o);
        assert!(o.temperature <= 373.15);
        held += (o.temperature == 373.15) as usize;
        p.temperature = o.temperature;
        p.liquid_content = o.liquid_content;
    }
    assert!(p.liquid_content > 0.0 && held > 0);
    let (t_dry, p) = dry(&e, p0, dt, 2000, |_| power * dt);
    assert!((t_dry / closed - 1.0).abs() < 1e-9, "{t_dry} vs {closed}");
    let n = (closed / dt).ceil();
    let expected = 373.15 + power * (n * dt - closed) / thermal_mass(&p0);
    assert!(
        (p.temperature - expected).abs() < 1e-6,
        "{} vs {expected}",
        p.temperature
    );
}

/// boil and Gunn at a fixed temperature (the heat each step is exactly L mdot dt): the
/// liquid falls linearly and dries at m_l / mdot, to 1e-9; the temperature stays put.
#[test]
fn rate_models_dry_at_fixed_temperature() {
    let boil = RateLaw {
        surface: SurfaceModel::Boil {
            surface_density: 0.13,
        },
        ..gunn_in_air()
    };
    for law in [gunn_in_air(), boil] {
        let e = evaporator(Model::rate(law), VariableProperties::default());
        let p0 = particle(1e-3, 5.0, 330.0);
        let mdot = law.rate(330.0, 2e-3, 0.0);
        let expected = p0.solid.liquid_mass(5.0, LIQUID_DENSITY) / mdot;
        let dt = expected / 100.5;
        let (t_dry, p) = dry(&e, p0, dt, 200, |_| WATER.latent_heat * mdot * dt);
        assert!(
            (t_dry / expected - 1.0).abs() < 1e-9,
            "{t_dry} vs {expected}"
        );
        // After drying the step's rest of L mdot dt warms the dry particle.
        assert!(p.temperature > 330.0);
    }
}

/// Independent reference: classical RK4 on (T, m_l) with 2e5 steps and a linear crossing
/// of m_l = 0, for Gunn with constant heat input P from 300 K. Returns the drying time.
fn reference_drying_time(law: &RateLaw, p: &ParticleState, power: f64) -> f64 {
    let c = thermal_mass(p);
    let d = 2.0 * p.solid.radius;
    let f = |t: f64, _m: f64| {
        let mdot = law.rate(t, d, 0.0);
        ((power - WATER.latent_heat * mdot) / c, -mdot)
    };
    let m0 = p.solid.liquid_mass(p.liquid_content, LIQUID_DENSITY);
    let (mut t, mut m, mut time) = (p.temperature, m0, 0.0);
    let h = 2e-2;
    loop {
        let (a1, b1) = f(t, m);
        let (a2, b2) = f(t + 0.5 * h * a1, m + 0.5 * h * b1);
        let (a3, b3) = f(t + 0.5 * h * a2, m + 0.5 * h * b2);
        let (a4, b4) = f(t + h * a3, m + h * b3);
        let m_next = m + h / 6.0 * (b1 + 2.0 * b2 + 2.0 * b3 + b4);
        if m_next <= 0.0 {
            return time + h * m / (m - m_next);
        }
        t += h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
        m = m_next;
        time += h;
    }
}

/// Gunn with constant heat input against the RK4 reference: the error of the drying time
/// shrinks with the timestep at first order (backward Euler), observed order within
/// 0.8..1.3, and is below 1 % at 400 steps per drying time.
#[test]
fn gunn_drying_time_converges_at_first_order() {
    let law = gunn_in_air();
    let p0 = particle(1e-3, 5.0, 300.0);
    let power = 2e-4;
    let reference = reference_drying_time(&law, &p0, power);
    assert!(reference > 100.0 && reference < 1e5, "{reference}");
    let e = gunn();
    let errors: Vec<f64> = [50.0, 100.0, 200.0, 400.0]
        .iter()
        .map(|n| {
            let dt = reference / n;
            let (t_dry, _) = dry(&e, p0, dt, 2000, |_| power * dt);
            (t_dry - reference).abs() / reference
        })
        .collect();
    println!("relative errors of the drying time at 50, 100, 200, 400 steps: {errors:?}");
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        println!("observed order {order:.3}");
        assert!(
            (0.8..1.3).contains(&order),
            "errors {errors:?}, order {order}"
        );
    }
    assert!(errors[3] < 1e-2, "{errors:?}");
}

/// The d^2 law: a droplet (solid core 1e-9 of its volume) at fixed temperature with
/// variable_properties {mass,size} shrinks with d^2 = d0^2 - K t, K = rho_s Sh D ln(1/(1-X_s))
/// / rho_l (Sh = 2 at rest), to 2e-3 d0^2 with 2000 steps per lifetime while d^2 > 0.1 d0^2
/// (the diameter is taken at each step's start: first order in dt).
#[test]
fn shrinking_droplet_follows_the_d2_law() {
    let law = RateLaw {
        surface: SurfaceModel::Boil {
            surface_density: 0.13,
        },
        ..gunn_in_air()
    };
    let both = VariableProperties {
        mass: true,
        size: true,
    };
    let e = evaporator(Model::rate(law), both);
    let d0 = 1e-3;
    let core = d0 / 2.0 * 1e-3;
    let mut p = particle(core, (1e9 - 1.0) * 100.0, 330.0);
    let t = 330.0;
    let k = {
        let mdot = law.rate(t, d0, 0.0);
        // mdot = rho_s (pi d / 4) Sh D ln, so K = 4 mdot / (pi d rho_l).
        4.0 * mdot / (std::f64::consts::PI * d0 * LIQUID_DENSITY)
    };
    let lifetime = d0 * d0 / k;
    let dt = lifetime / 2000.0;
    let mut d = d0;
    for n in 1..=2000 {
        let mdot = law.rate(t, d, 0.0);
        p.heat = WATER.latent_heat * mdot * dt;
        let o = e.step(&WATER, &p, dt);
        assert!(o.temperature.is_finite() && o.liquid_content >= 0.0);
        assert!((o.temperature - t).abs() < 1e-9);
        p.liquid_content = o.liquid_content;
        d = 2.0 * o.radius;
        let law_d2 = d0 * d0 - k * n as f64 * dt;
        if law_d2 < 0.1 * d0 * d0 {
            break;
        }
        assert!(
            (d * d - law_d2).abs() < 2e-3 * d0 * d0,
            "step {n}: {} vs {law_d2}",
            d * d
        );
        let m = p.solid.mass + p.solid.liquid_mass(o.liquid_content, LIQUID_DENSITY);
        assert!((o.mass / m - 1.0).abs() < 1e-12);
    }
}

/// X_s >= 1: a particle at 400 K (above water's 373.12 K boiling point at 1 atm) flashes its
/// excess and stays at or below the boiling point; no NaN or inf.
#[test]
fn boiling_particle() {
    let e = gunn();
    let t_b = gunn_in_air().boiling_temperature();
    let mut p = particle(1e-3, 10.0, 400.0);
    for heat in [0.0, 1e-4, 1e-2, 0.0] {
        p.heat = heat;
        let o = e.step(&WATER, &p, 1e-3);
        check(&p, &o);
        assert!(o.temperature <= t_b && o.temperature > 300.0, "{o:?}");
        p.temperature = o.temperature;
        p.liquid_content = o.liquid_content;
    }
}

/// simple exactly at tempEvaporate: without heat nothing happens; with heat the temperature
/// stays exactly at tempEvaporate.
#[test]
fn simple_at_the_evaporation_temperature() {
    let mut p = particle(1e-3, 10.0, 373.15);
    let o = simple().step(&WATER, &p, 1e-5);
    assert_eq!(
        (o.temperature, o.evaporated, o.liquid_content),
        (373.15, 0.0, 10.0)
    );
    p.heat = 1e-6;
    let o = simple().step(&WATER, &p, 1e-5);
    check(&p, &o);
    assert_eq!(o.temperature, 373.15);
    assert!(o.evaporated > 0.0 && o.liquid_content < 10.0);
}

/// A step 1000x the drying time dries the particle, spending only the heat drying needs:
/// T' = T + (Q - L m_l) / C, for simple and Gunn alike.
#[test]
fn step_far_longer_than_the_drying_time() {
    for e in [simple(), gunn()] {
        let mut p = particle(1e-3, 5.0, 330.0);
        let m_l = p.solid.liquid_mass(5.0, LIQUID_DENSITY);
        // Drying takes (C (373 - 330) + L m_l) / P ~ 830 s at most; the step is 1e6 s.
        let power = 1e-3;
        let dt = 1e6;
        p.heat = power * dt;
        let o = e.step(&WATER, &p, dt);
        check(&p, &o);
        // The evaporated mass is the sum of the sub-steps' (round-off of a few additions).
        assert_eq!(o.liquid_content, 0.0);
        assert!(
            (o.evaporated / m_l - 1.0).abs() < 1e-15,
            "{} vs {m_l}",
            o.evaporated
        );
        let expected = 330.0 + (p.heat - WATER.latent_heat * m_l) / thermal_mass(&p);
        assert!((o.temperature / expected - 1.0).abs() < 1e-12);
        assert!(o.dried_at.unwrap() < 1e-3 * dt);
    }
}

/// Zero liquid: only the temperature changes, for every model.
#[test]
fn dry_particle() {
    for e in [simple(), gunn()] {
        let mut p = particle(1e-3, 0.0, 380.0);
        p.heat = -0.01;
        let o = e.step(&WATER, &p, 1e-3);
        check(&p, &o);
        assert_eq!(
            (o.liquid_content, o.evaporated, o.dried_at),
            (0.0, 0.0, None)
        );
    }
}

/// A 100 nm particle relaxes to its wet-bulb temperature far faster than a DEM step (stiff).
/// Without heat input (adiabatic) its 1 % film needs L m_l / C = 11.3 K of its own heat, so
/// it cools monotonically by about that much, never NaN, and dries within the first step of
/// 1e-6 s (its drying time is ~1e-8 s). With a 10 % film it would need 113 K and cool until
/// the rate stalls: that case only must stay finite and monotone.
#[test]
fn hundred_nanometre_particle() {
    let e = gunn();
    let p = particle(50e-9, 1.0, 350.0);
    let o = e.step(&WATER, &p, 1e-6);
    check(&p, &o);
    assert_eq!(o.liquid_content, 0.0);
    let cooled = p.solid.liquid_mass(1.0, LIQUID_DENSITY) * WATER.latent_heat / thermal_mass(&p);
    assert!(
        (350.0 - o.temperature - cooled).abs() < 1e-9 * cooled,
        "{o:?}"
    );
    let mut p = particle(50e-9, 10.0, 350.0);
    for _ in 0..100 {
        let o = e.step(&WATER, &p, 1e-6);
        check(&p, &o);
        assert!(
            o.temperature <= p.temperature && o.temperature > 200.0,
            "{o:?}"
        );
        assert!(o.liquid_content <= p.liquid_content);
        p.temperature = o.temperature;
        p.liquid_content = o.liquid_content;
    }
}

/// Below freezing (sublimation pressure) and with heat loss: finite, no condensation.
#[test]
fn cold_particle_losing_heat() {
    let mut p = particle(1e-3, 10.0, 250.0);
    p.heat = -1e-3;
    let o = gunn().step(&WATER, &p, 1e-2);
    check(&p, &o);
    assert!(o.temperature < 250.0 && o.evaporated >= 0.0);
}
