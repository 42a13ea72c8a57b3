//! Every class of deck error: located as file:line:column, the line shown with a caret,
//! the expected form, a hint; exit status 1 (2 for command-line errors).

mod common;
use common::{deck, run_in};

/// The first rendered diagnostic of a failed run (its first lines up to a blank line).
fn first_error(stderr: &str) -> String {
    stderr
        .split("\n\n")
        .next()
        .unwrap_or("")
        .lines()
        .take_while(|l| !l.starts_with("check:"))
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn an_unknown_command_suggests_the_closest_name() {
    let run = deck("units si\nvariabel x equal 1\n", &[]);
    assert_eq!(run.status, 1);
    assert_eq!(
        first_error(&run.stderr),
        "in.deck:2:1: error: unknown command 'variabel' (did you mean 'variable'?)
 2 | variabel x equal 1
   | ^^^^^^^^"
    );
}

#[test]
fn a_liggghts_command_wetdem_lacks_is_named_as_not_supported_yet() {
    let run = deck("minimize 1e-4 1e-6 100 1000\n", &[]);
    assert_eq!(run.status, 1);
    assert!(run
        .stderr
        .starts_with("in.deck:1:1: error: not supported yet: minimize\n"));
}

#[test]
fn wrong_arity_points_past_the_last_word_and_shows_the_expected_form() {
    let run = deck("timestep\n", &[]);
    assert_eq!(run.status, 1);
    assert_eq!(
        first_error(&run.stderr),
        "in.deck:1:9: error: 'timestep' needs 1 argument, found 0
 1 | timestep
   |         ^
  expected: timestep DT"
    );
    let run = deck("units si cgs\n", &[]);
    assert!(run
        .stderr
        .starts_with("in.deck:1:10: error: unexpected argument 'cgs': 'units' takes at most 1\n"));
}

#[test]
fn a_number_that_does_not_parse_and_a_negative_value_are_located() {
    let run = deck("timestep 1.0e-5x\n", &[]);
    assert!(run
        .stderr
        .starts_with("in.deck:1:10: error: expected a number for timestep, found '1.0e-5x'\n"));
    let run = deck("timestep -1e-5\n", &[]);
    assert!(
        run.stderr
            .starts_with("in.deck:1:10: error: timestep must be positive, found -0.00001\n"),
        "{}",
        run.stderr
    );
}

#[test]
fn an_undefined_variable_is_reported_at_its_dollar_with_suggestions() {
    let run = deck(
        "variable steps equal 10\nprint \"x\"\ntimestep ${stepz}\n",
        &[],
    );
    assert_eq!(run.status, 1);
    assert_eq!(
        first_error(&run.stderr),
        "in.deck:3:10: error: variable 'stepz' is not defined (did you mean 'steps'?)
 3 | timestep ${stepz}
   |          ^^^^^^^^"
    );
}

#[test]
fn errors_inside_included_files_name_that_file_and_line() {
    let run = run_in(
        &[
            ("in.deck", "units si\ninclude inc.txt\n"),
            ("inc.txt", "# settings\n\ndimension 2\n"),
        ],
        &["-in", "in.deck", "-log", "none"],
        None,
    );
    assert_eq!(run.status, 1);
    assert!(
        run.stderr.starts_with(
            "inc.txt:3:11: error: dimension 2 is not supported: wetdem simulates spheres in 3 dimensions\n"
        ),
        "{}",
        run.stderr
    );
}

#[test]
fn an_unreadable_file_is_an_error_at_its_name() {
    let run = deck("include missing.txt\n", &[]);
    assert_eq!(run.status, 1);
    assert!(run
        .stderr
        .starts_with("in.deck:1:9: error: cannot read file 'missing.txt': "));
    let run = run_in(&[], &["-in", "nowhere.deck", "-log", "none"], None);
    assert_eq!(run.status, 1);
    assert!(run
        .stderr
        .starts_with("error: cannot read input file 'nowhere.deck': "));
}

#[test]
fn a_bad_keyword_choice_lists_the_choices_and_suggests() {
    let run = deck("echo sceen\n", &[]);
    assert_eq!(
        first_error(&run.stderr),
        "in.deck:1:6: error: expected echo style (none|screen|log|both), found 'sceen' (did you mean 'screen'?)
 1 | echo sceen
   |      ^^^^^
  expected: echo none|screen|log|both"
    );
}

#[test]
fn formula_errors_point_into_the_formula() {
    let run = deck("variable a equal \"2*(3+4\"\n", &[]);
    assert_eq!(run.status, 1);
    let err = first_error(&run.stderr);
    assert!(err.starts_with("in.deck:1:"), "{err}");
    assert!(err.contains("invalid formula"), "{err}");
    let run = deck("variable a equal sqr(2)\nprint \"$a\"\n", &[]);
    assert!(run.stderr.contains("sqrt"), "{}", run.stderr);
}

#[test]
fn a_label_that_does_not_exist_is_reported_at_the_jump() {
    let run = deck("print a\njump SELF nowhere\nprint b\n", &[]);
    assert_eq!(run.status, 1);
    assert!(run
        .stderr
        .starts_with("in.deck:2:11: error: label 'nowhere' not found in in.deck\n"));
}

#[test]
fn unbalanced_quotes_and_dollar_without_name() {
    let run = deck("print \"abc\n", &[]);
    assert!(run
        .stderr
        .starts_with("in.deck:1:7: error: unbalanced quotes"));
    let run = deck("print $ x\n", &[]);
    assert!(run
        .stderr
        .starts_with("in.deck:1:7: error: '$' must be followed by a variable name\n"));
}

#[test]
fn check_mode_reports_every_error_and_runs_nothing() {
    let run = deck(
        "units lj\nvariabel x equal 1\nprint \"still checked\" file should_not_exist.txt\ntimestep abc\n",
        &["--check"],
    );
    assert_eq!(run.status, 1);
    assert_eq!(run.stderr.matches(": error: ").count(), 3, "{}", run.stderr);
    assert!(run.stderr.contains("check: 3 errors, 0 warnings"));
}

#[test]
fn check_mode_bounds_loops_that_never_end() {
    let run = deck("label a\nprint x screen no\njump SELF a\n", &["--check"]);
    assert_eq!(run.status, 1);
    assert!(
        run.stderr.contains("did not finish within"),
        "{}",
        run.stderr
    );
}

#[test]
fn command_line_errors_exit_with_status_2() {
    let run = run_in(&[], &["-in"], None);
    assert_eq!(run.status, 2);
    let run = run_in(&[], &["--bogus"], None);
    assert_eq!(run.status, 2);
    let run = run_in(&[], &["-echo", "loud"], None);
    assert_eq!(run.status, 2);
}

#[test]
fn help_lists_every_registered_command_and_style_by_kind() {
    let run = run_in(&[], &["-h"], None);
    assert_eq!(run.status, 0);
    for name in [
        "variable",
        "jump",
        "print",
        "timestep",
        "atom_modify",
        "wall/gran",
        "erotate/sphere",
        "block",
        "hertz",
        "epsd2",
    ] {
        assert!(run.stdout.contains(name), "{name} missing from -help");
    }
    for kind in [
        "Commands:",
        "Fix styles:",
        "Compute styles:",
        "Region styles:",
        "Normal models",
        "Cohesion models:",
    ] {
        assert!(run.stdout.contains(kind), "{kind} missing from -help");
    }
    let version = run_in(&[], &["--version"], None);
    assert_eq!(
        version.stdout.trim(),
        concat!("wetdem ", env!("CARGO_PKG_VERSION"))
    );
}

/// A deck with a box and two particles, for errors that need them.
const BOX: &str = "atom_style granular
region reg block 0 1 0 1 0 1 units box
create_box 1 reg
create_atoms 1 single 0.5 0.5 0.5 units box
";

#[test]
fn a_negative_diameter_is_refused_at_its_value() {
    let run = deck(&format!("{BOX}set atom 1 diameter -0.01\n"), &[]);
    assert_eq!(run.status, 1);
    assert!(
        run.stderr
            .starts_with("in.deck:5:21: error: diameter must be positive, found -0.01\n"),
        "{}",
        run.stderr
    );
}

#[test]
fn a_duplicate_id_is_an_error_naming_it() {
    let run = deck(
        &format!("{BOX}compute e all erotate/sphere\ncompute e all ke\n"),
        &[],
    );
    assert_eq!(run.status, 1);
    assert!(run
        .stderr
        .starts_with("in.deck:6:9: error: compute ID 'e' is already defined\n"));
    let run = deck(
        &format!("{BOX}fix g all gravity 9.81 vector 0 0 -1\nfix g all nve/sphere\n"),
        &[],
    );
    assert!(run.stderr.starts_with(
        "in.deck:6:5: error: fix ID 'g' is already used by a fix of style gravity; it cannot become nve/sphere\n"
    ));
}

#[test]
fn a_group_that_does_not_exist_is_located_with_suggestions() {
    let run = deck(
        &format!("{BOX}group mobile type 1\nfix i mobil nve/sphere\n"),
        &[],
    );
    assert_eq!(run.status, 1);
    assert!(
        run.stderr.starts_with(
            "in.deck:6:7: error: group 'mobil' does not exist (did you mean 'mobile'?)\n"
        ),
        "{}",
        run.stderr
    );
}

#[test]
fn an_undefined_id_in_a_formula_is_named() {
    let run = deck(
        &format!("{BOX}variable k equal c_rke*2\nprint \"$k\"\n"),
        &[],
    );
    assert_eq!(run.status, 1);
    assert!(
        run.stderr.contains("compute ID 'rke' does not exist"),
        "{}",
        run.stderr
    );
}

#[test]
fn a_missing_material_property_names_the_line_that_defines_it() {
    let run = deck(
        &format!(
            "{BOX}pair_style gran model hertz tangential history\npair_coeff * *\n\
             fix m1 all property/global youngsModulus peratomtype 5e6\nrun 1\n"
        ),
        &[],
    );
    assert_eq!(run.status, 1);
    assert!(run.stderr.contains("poissonsRatio"), "{}", run.stderr);
    assert!(
        run.stderr
            .contains("fix ID all property/global poissonsRatio peratomtype"),
        "{}",
        run.stderr
    );
}

#[test]
fn check_mode_leaves_out_errors_caused_by_an_earlier_failure() {
    // The group line fails (unknown style), so the fix using the group would fail too: only
    // the first error is shown, the second is counted.
    let run = deck(
        &format!("{BOX}group mobile tpye 1\nfix i mobile nve/sphere\nrun 10\n"),
        &["--check"],
    );
    assert_eq!(run.status, 1);
    assert_eq!(run.stderr.matches(": error: ").count(), 1, "{}", run.stderr);
    assert!(
        run.stderr.contains("expected group style"),
        "{}",
        run.stderr
    );
    assert!(
        run.stderr
            .contains("check: 1 error, 0 warnings (1 further error caused by these not shown)"),
        "{}",
        run.stderr
    );
}

#[test]
fn velocity_set_with_too_few_values_is_an_error_not_a_crash() {
    // Found by tests/fuzz_deck.rs: `velocity all set 0.0` used to index past the words.
    let run = deck(&format!("{BOX}velocity all set 0.0\n"), &[]);
    assert_eq!(run.status, 1);
    assert!(
        run.stderr.starts_with("in.deck:5:21: error: missing vy\n"),
        "{}",
        run.stderr
    );
}

/// `compute pair/gran/local heatFlux` reads the heat flows of a conduction fix: without one
/// the keyword is refused where it stands (LIGGGHTS refuses it at the run's set-up).
#[test]
fn a_heat_flux_column_without_a_heat_fix_is_located() {
    let root = env!("CARGO_MANIFEST_DIR");
    let text = std::fs::read_to_string(format!(
        "{root}/tests/regression/pair_gran_local_heat/in.hf"
    ))
    .unwrap();
    let text: String = text
        .lines()
        .filter(|l| !l.starts_with("fix ht") && !l.contains("property/atom Temp"))
        .map(|l| format!("{l}\n"))
        .collect();
    let line = 1 + text
        .lines()
        .position(|l| l.starts_with("compute hf"))
        .unwrap();
    let column = 1 + text
        .lines()
        .nth(line - 1)
        .unwrap()
        .find("heatFlux")
        .unwrap();
    let run = deck(&text, &[]);
    assert_eq!(run.status, 1);
    // The deck's beads overlap by 10 %, so a warning precedes the error.
    assert!(
        run.stderr.contains(&format!(
            "\nin.deck:{line}:{column}: error: compute pair/gran/local heatFlux needs"
        )),
        "{}",
        run.stderr
    );
    assert!(
        run.stderr
            .contains("define 'fix ID group heat/gran/conduction"),
        "{}",
        run.stderr
    );
}

/// What a run's thermo columns name is checked before its first thermo line, through the
/// variables' formulas, and the error stands at the column's word: `c_missng` inside
/// `v_a` (did you mean the compute 'missing'), a group inside `v_n`, a variable inside a
/// variable. `--check`, which evaluates nothing, finds the same, and also what the
/// variables of dumps and fixes name.
#[test]
fn thermo_dump_and_fix_variables_are_checked_for_what_their_formulas_name() {
    let thermo = |formula: &str| {
        format!(
            "{BOX}variable a equal {formula}\ncompute missing all ke\nthermo_style custom step v_a\nrun 10\n"
        )
    };
    for (formula, message) in [
        (
            "c_missng+1",
            "in variable 'a': compute ID 'missng' does not exist (did you mean 'missing'?) \
             (in 'c_missng+1' at 'c_missng+1')",
        ),
        (
            "1+count(fluid)",
            "in variable 'a': group 'fluid' does not exist (in '1+count(fluid)' at 'fluid)')",
        ),
        (
            "2*v_dens",
            "in variable 'a': variable 'dens' is not defined (in '2*v_dens' at 'v_dens')",
        ),
    ] {
        for mode in [&[][..], &["--check"]] {
            let run = deck(&thermo(formula), mode);
            assert_eq!(run.status, 1, "{formula}: {}", run.stderr);
            let expected = format!("in.deck:7:26: error: {message}\n");
            assert!(
                run.stderr.starts_with(&expected),
                "{formula} {mode:?}: {}",
                run.stderr
            );
            assert!(
                !run.stdout.contains("Step"),
                "no thermo table: {}",
                run.stdout
            );
        }
    }
    // A chain through a second variable names the variable whose formula fails.
    let run = deck(&thermo("v_b*2\nvariable b equal f_nofix"), &["--check"]);
    assert!(
        run.stderr.starts_with(
            "in.deck:8:26: error: in variable 'b': fix ID 'nofix' does not exist (in 'f_nofix' at 'f_nofix')\n"
        ),
        "{}",
        run.stderr
    );
    // A format-style variable names the variable it formats.
    let text =
        format!("{BOX}variable f format nothere %.3f\nthermo_style custom step v_f\nrun 10\n");
    let run = deck(&text, &["--check"]);
    assert!(
        run.stderr
            .starts_with("in.deck:6:26: error: variable 'nothere' is not defined\n"),
        "{}",
        run.stderr
    );
    // Defined and existing: the run goes on.
    let run = deck(&thermo("c_missing+count(all)"), &[]);
    assert_eq!(run.status, 0, "{}", run.stderr);
    // A dump's atom-style variable and a fix's variable, under --check.
    for (text, expected) in [
        (
            "variable b atom 2*f_nothere\ndump d all custom 10 dump.a id v_b\n",
            "in.deck:6:32: error: in variable 'b': f_nothere: no per-particle property 'nothere' exists (in '2*f_nothere' at 'f_nothere')\n",
        ),
        (
            "variable d atom 2*v_e\nfix grow all adapt 3 atom diameter v_d\n",
            "error: fix grow (adapt): in variable 'd': variable 'e' is not defined (in '2*v_e' at 'v_e')",
        ),
    ] {
        let run = deck(&format!("{BOX}{text}run 10\n"), &["--check"]);
        assert_eq!(run.status, 1, "{text}");
        assert!(run.stderr.contains(expected), "{text}: {}", run.stderr);
    }
}
