//! The commands evaporation decks use before the fix: `global_scalar` (the specification's
//! syntax for the initial liquid content) and `liquid_species`.

mod common;

use common::{deck, printed};

/// `global_scalar ID NAME value V` is `fix ID all property/global NAME scalar V`: f_ID reads V,
/// and a later definition replaces it.
#[test]
fn global_scalar_defines_a_property_global_fix() {
    let run = deck(
        "global_scalar lc surfaceLiquidContentInitial value 12.5
variable a equal f_lc
print \"a=${a}\"
fix lc all property/global surfaceLiquidContentInitial scalar 3
variable b equal f_lc
print \"b=${b}\"
global_scalar lc surfaceLiquidContentInitial value 7
variable c equal f_lc
print \"c=${c}\"
",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    let lines = printed(&run);
    assert!(lines.contains(&"a=12.5"), "{lines:?}");
    assert!(lines.contains(&"b=3"), "{lines:?}");
    assert!(lines.contains(&"c=7"), "{lines:?}");
}

#[test]
fn global_scalar_errors() {
    let run = deck(
        "global_scalar lc surfaceLiquidContentInitial scalar 1\n",
        &[],
    );
    assert_eq!(run.status, 1);
    assert!(
        run.stderr
            .contains("in.deck:1:46: error: expected keyword (value), found 'scalar'"),
        "{}",
        run.stderr
    );
    let run = deck("global_scalar lc surfaceLiquidContentInitial value\n", &[]);
    assert_eq!(run.status, 1);
    assert!(
        run.stderr.contains("needs 4 arguments, found 3"),
        "{}",
        run.stderr
    );
    let run = deck(
        "fix g all gravity 9.81 vector 0 0 -1\nglobal_scalar g x value 1\n",
        &[],
    );
    assert_eq!(run.status, 1);
    assert!(
        run.stderr
            .contains("already used by a fix of style gravity"),
        "{}",
        run.stderr
    );
}

#[test]
fn liquid_species_definitions_and_errors() {
    let ok = deck(
        "liquid_species ethanol density 789 molar_mass 0.04607 antoine 5.37229 1670.409 -40.191
liquid_species water molar_mass 0.01801528 density 998.2
",
        &["--check"],
    );
    assert_eq!(ok.status, 0, "{}", ok.stderr);
    for (line, message) in [
        (
            "liquid_species oil density 900",
            "in.deck:1:31: error: liquid species 'oil' needs its molar mass",
        ),
        (
            "liquid_species oil densty 900",
            "unknown liquid_species keyword 'densty' (did you mean 'density'?)",
        ),
        (
            "liquid_species oil density -1 molar_mass 1",
            "density must be positive",
        ),
        (
            "liquid_species oil density 1 molar_mass 1 antoine 1 -2 3",
            "Antoine B must be positive",
        ),
        (
            "liquid_species oil density 1 molar_mass 1 antoine 1 2",
            "missing Antoine C",
        ),
        (
            "liquid_species oil density 1 density 2 molar_mass 1",
            "keyword density is given twice",
        ),
    ] {
        let run = deck(&format!("{line}\n"), &[]);
        assert_eq!(run.status, 1, "{line}");
        assert!(run.stderr.contains(message), "{line}: {}", run.stderr);
    }
}
