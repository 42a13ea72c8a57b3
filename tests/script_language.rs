//! The script-language regression case (tests/regression/script_language, a copy of the
//! LIGGGHTS 3.8.0 reference): wetdem must print the same lines and the same thermo table as
//! LIGGGHTS's log. Tolerances from tests/regression/README.md: printed values relative 1e-10
//! (they pass through the same double arithmetic and %.15g formatting; 1e-10 leaves room for
//! summation-order differences in the contact forces), thermo columns identical as text
//! (%14.8g hides any round-off).

mod common;
use std::path::Path;

const CASE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/regression/script_language"
);

/// The printed lines and thermo rows of a LIGGGHTS-style output, in order.
fn observable(text: &str) -> (Vec<String>, Vec<String>) {
    let mut printed = Vec::new();
    let mut thermo = Vec::new();
    let mut in_table = false;
    for line in text.lines() {
        if line.trim_start().starts_with("Step ") {
            in_table = true;
            thermo.push(line.to_string());
            continue;
        }
        if in_table {
            if line.starts_with("Loop time") {
                in_table = false;
            } else {
                thermo.push(line.to_string());
            }
            continue;
        }
        let starts = ["arith =", "iteration ", "particle 1 moving", "final:"];
        if starts.iter().any(|s| line.starts_with(s)) {
            printed.push(line.to_string());
        }
    }
    (printed, thermo)
}

/// Compares two printed lines word by word: numbers within `rel`, other words exactly.
fn same_line(a: &str, b: &str, rel: f64) -> bool {
    let (wa, wb): (Vec<&str>, Vec<&str>) = (
        a.split_whitespace().collect(),
        b.split_whitespace().collect(),
    );
    wa.len() == wb.len()
        && wa.iter().zip(&wb).all(|(x, y)| {
            let (x, y) = (x.trim_end_matches(','), y.trim_end_matches(','));
            match (x.parse::<f64>(), y.parse::<f64>()) {
                (Ok(u), Ok(v)) => (u - v).abs() <= rel * u.abs().max(v.abs()),
                _ => x == y,
            }
        })
}

#[test]
fn script_language_deck_prints_what_liggghts_prints() {
    let reference = std::fs::read_to_string(Path::new(CASE).join("log.script_language")).unwrap();
    let run = common::run_at(
        Path::new(CASE),
        &["-in", "in.script_language", "-log", "none"],
        None,
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    let (want_printed, want_thermo) = observable(&reference);
    let (got_printed, got_thermo) = observable(&run.stdout);
    assert!(
        want_printed.len() >= 10,
        "reference has too few printed lines"
    );
    assert_eq!(got_printed.len(), want_printed.len(), "{}", run.stdout);
    for (got, want) in got_printed.iter().zip(&want_printed) {
        assert!(
            same_line(got, want, 1e-10),
            "printed\n  {got}\nLIGGGHTS printed\n  {want}"
        );
    }
    assert_eq!(got_thermo, want_thermo);
}
