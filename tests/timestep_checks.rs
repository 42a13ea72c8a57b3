//! fix check/timestep/gran and the run set-up warnings (large timestep, large overlaps).
//! The check's numbers are LIGGGHTS 3.8's for the wall_drop deck with
//! `fix ctg all check/timestep/gran 1000 0.01 0.005` (docs/dev/liggghts-behaviour.md 11):
//! its log shows `time-step is 1.588245 % of rayleigh time` and `0.694622 % of hertz time`
//! at step 1000, `0.598543 %` at step 2000, and `f_ctg[1..3]` = 0.015882448 0.0069462236
//! 0.010981 at step 1000.

mod common;
mod thermo_table;

use thermo_table::{close, tables};

const WALL_DROP: &str = include_str!("regression/wall_drop/in.wall_drop");

/// The wall_drop deck without dumps, with `extra` before the run and `run STEPS`.
fn wall_drop(extra: &str, columns: &str, steps: u64) -> String {
    let mut deck: String = WALL_DROP
        .lines()
        .filter(|l| {
            !l.starts_with("dump") && !l.starts_with("run") && !l.starts_with("thermo_style")
        })
        .map(|l| format!("{l}\n"))
        .collect();
    deck.push_str(extra);
    deck.push_str(&format!(
        "thermo_style custom step atoms ke {columns}\nrun {steps}\n"
    ));
    deck
}

#[test]
fn check_timestep_gran_reports_the_fractions_liggghts_reports() {
    let deck = wall_drop(
        "fix ctg all check/timestep/gran 1000 0.01 0.005\n",
        "f_ctg[1] f_ctg[2] f_ctg[3]",
        2000,
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let warnings: Vec<&str> = run
        .stderr
        .lines()
        .filter(|l| l.starts_with("warning:"))
        .collect();
    assert_eq!(
        warnings,
        [
            "warning: time-step is 1.588245 % of rayleigh time",
            "warning: time-step is 0.694622 % of hertz time",
            "warning: time-step is 1.588245 % of rayleigh time",
            "warning: time-step is 0.598543 % of hertz time",
        ],
        "{}",
        run.stderr
    );
    let t = &tables(&run.stdout)[0];
    assert_eq!(t.at(0, "ctg[1]"), 0.0, "not evaluated at set-up");
    close(t.at(1000, "ctg[1]"), 0.015882448, 1e-8);
    close(t.at(1000, "ctg[2]"), 0.0069462236, 1e-8);
    close(t.at(1000, "ctg[3]"), 0.010981, 1e-8);
    close(t.at(2000, "ctg[2]"), 0.0059854341, 1e-8);
}

#[test]
fn check_timestep_gran_with_error_yes_stops_the_run() {
    let deck = wall_drop(
        "fix ctg all check/timestep/gran 500 0.01 0.5 error yes\n",
        "f_ctg[1]",
        2000,
    );
    let run = common::deck(&deck, &[]);
    assert_ne!(run.status, 0);
    assert!(
        run.stderr
            .contains("error: time-step is 1.588245 % of rayleigh time"),
        "{}",
        run.stderr
    );
    let t = &tables(&run.stdout)[0];
    assert_eq!(
        t.rows.last().unwrap()[0],
        0.0,
        "stopped at step 500, before thermo 1000"
    );
}

#[test]
fn check_timestep_gran_warns_about_the_skin_and_quiet_with_warn_no() {
    // vmax 150 m/s: 300 m/s * 1e-5 s = 3 mm travel per step, more than the 2 mm skin.
    let deck = wall_drop(
        "fix ctg all check/timestep/gran 1000 0.5 0.5 vmax 150\n",
        "f_ctg[3]",
        1000,
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(
        run.stderr.contains(
            "warning: time step too large or skin too small - particles may relatively travel \
             a distance of 0.003000 per time-step, but skin is 0.002000"
        ),
        "{}",
        run.stderr
    );
    close(tables(&run.stdout)[0].at(1000, "ctg[3]"), 1.5, 1e-12);
    let quiet = wall_drop(
        "fix ctg all check/timestep/gran 1000 0.001 0.001 warn no\n",
        "f_ctg[1]",
        1000,
    );
    let run = common::deck(&quiet, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(!run.stderr.contains("warning"), "{}", run.stderr);
}

#[test]
fn set_up_warns_when_the_timestep_is_large_for_the_contact_stiffness() {
    // dt 2e-4 is 20x wall_drop's 1e-5: 31.76 % of the Rayleigh time (> 20 %), and at the
    // set-up speed of 1 m/s (v_rel 2 m/s) more than 10 % of the Hertz time.
    let deck = wall_drop("timestep 2.0e-4\n", "c_rke", 0);
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let warning = run
        .stderr
        .lines()
        .find(|l| l.contains("timestep too large for the contact stiffness"))
        .unwrap_or_else(|| panic!("no warning in {}", run.stderr));
    assert!(
        warning.starts_with(
            "warning: timestep too large for the contact stiffness at step 0: dt = 0.0002 is \
             31.764896 % of the Rayleigh time"
        ) && warning.contains("of particle 1 (limit 20 %)")
            && warning.contains("% of the Hertz time")
            && warning.contains("at the relative speed 2 (limit 10 %)"),
        "{warning}"
    );
    let fine = wall_drop("", "c_rke", 0);
    let run = common::deck(&fine, &[]);
    assert!(!run.stderr.contains("timestep too large"), "{}", run.stderr);
    // Without an integrator nothing moves, so no contact can go unstable: a fixed bed
    // (e.g. one drying with an evaporation timestep of seconds) gets no warning.
    let fixed: String = deck
        .lines()
        .filter(|l| !l.contains("nve/sphere"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_ne!(
        fixed.len(),
        deck.len(),
        "the deck has an integrator to remove"
    );
    let run = common::deck(&fixed, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert!(!run.stderr.contains("timestep too large"), "{}", run.stderr);
}

#[test]
fn set_up_warns_about_large_initial_overlaps_naming_the_pair_and_step() {
    // Particles 2 and 3 overlap by 1 mm = 20 % of their 5 mm radius; 1 and 2 by 2 %.
    let deck = wall_drop(
        "create_atoms 1 single 0.0 0.0 0.0298 units box\n\
         create_atoms 1 single 0.0 0.0 0.0388 units box\n\
         set atom 2*3 diameter 0.01 density 2500\n\
         run 10\n",
        "c_rke",
        0,
    );
    let run = common::deck(&deck, &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let warnings: Vec<&str> = run
        .stderr
        .lines()
        .filter(|l| l.contains("overlap by more than"))
        .collect();
    assert_eq!(warnings.len(), 2, "{}", run.stderr);
    assert!(
        warnings[0].starts_with(
            "warning: 1 particle pair(s) overlap by more than 10 % of the smaller radius at \
             step 0; the largest: particles 2 and 3 overlap by 0.001 (20.0 % of the smaller \
             radius)"
        ),
        "{}",
        warnings[0]
    );
    assert!(warnings[1].contains("at step 10;"), "{}", warnings[1]);
}
