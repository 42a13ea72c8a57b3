//! The deck language end to end: each test runs the wetdem binary on a small deck.
//! Expected printed values were produced by LIGGGHTS 3.8.0 (Debian) on the same deck
//! wherever the construct exists there (noted "liggghts"), or worked out by hand.

mod common;
use common::{deck, printed, run_in};

#[test]
fn loops_with_label_jump_and_next_run_each_value_once() {
    // liggghts: prints i=1..3, word alpha/beta, p=08 (pad to the width of N2 = 10).
    let run = deck(
        "# loops with label/jump/next, an index list and a padded loop
variable n index 3
label top
variable i loop ${n}
print \"i=$i\"
next i
jump SELF top
variable w index alpha beta
label words
print \"word ${w}\"
next w
jump SELF words
variable p loop 8 10 pad
print \"p=$p\"
",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(
        printed(&run),
        ["i=1", "i=2", "i=3", "word alpha", "word beta", "p=08"]
    );
}

#[test]
fn equal_style_arithmetic_follows_liggghts_precedence() {
    // liggghts: a=64 b=4 c=-6 d=2 e=1 f=1 g=2.5 (^ is left-associative and binds looser than
    // unary minus); imm uses %.20g.
    let run = deck(
        "variable a equal 2^3^2
variable b equal -2^2
variable c equal 2*-3
variable d equal !0+1
variable e equal 1<2<3
variable f equal 7%3
variable g equal 10/4
print \"a=$a b=$b c=$c d=$d e=$e f=$f g=$g\"
print \"imm=$(1/3) sq=$(sqrt(2))\"
variable arith equal (2^3+sqrt(16)*(1-0.5)/2)*exp(0)-abs(-1)+floor(2.7)+ceil(0.2)
variable v0 equal -sqrt(2*9.81*0.01)
print \"arith = ${arith}, v0 = ${v0}\"
",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(
        printed(&run),
        [
            "a=64 b=4 c=-6 d=2 e=1 f=1 g=2.5",
            "imm=0.33333333333333331483 sq=1.4142135623730951455",
            // By hand: 8 + 4*0.5/2 = 9, *1, -1, +2, +1 = 11; v0 from the regression log.
            "arith = 11, v0 = -0.442944691807002",
        ]
    );
}

#[test]
fn if_elif_else_runs_exactly_one_branch() {
    // liggghts: "big"; the elif chain picks its first true condition.
    let run = deck(
        "variable n index 3
if \"$n > 2\" then \"print 'big'\" elif \"$n > 1\" \"print 'medium'\" else \"print small\"
if \"$n > 5\" then \"print 'no'\" elif \"$n == 3\" \"print 'three'\" \"print 'and more'\"
if \"$n > 5\" then \"print no\" else \"print 'else branch'\"
if \"($n < 5) && !($n == 4) || 0\" then \"print yes\"
",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(
        printed(&run),
        ["big", "three", "and more", "else branch", "yes"]
    );
}

#[test]
fn nested_includes_return_to_the_including_line() {
    // liggghts: the same four lines then "after".
    let run = run_in(
        &[
            (
                "in.deck",
                "variable x equal 5
include sub/inc1.txt
print \"back x=${x} y=${y}\"
variable t loop 2
label l2
include sub/inc2.txt
next t
jump SELF l2
print \"after\"
",
            ),
            (
                "sub/inc1.txt",
                "variable y equal v_x*2\ninclude sub/inc2.txt\n",
            ),
            ("sub/inc2.txt", "print \"in inc2 x=$x\"\n"),
        ],
        &["-in", "in.deck", "-log", "none"],
        None,
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(
        printed(&run),
        [
            "in inc2 x=5",
            "back x=5 y=10",
            "in inc2 x=5",
            "in inc2 x=5",
            "after"
        ]
    );
}

#[test]
fn command_line_variables_override_index_variables_of_the_deck() {
    // liggghts: -var q 7 makes "variable q index 1" a no-op.
    let text = "variable q index 1\nprint \"q=$q\"\n";
    assert_eq!(printed(&deck(text, &[])), ["q=1"]);
    assert_eq!(printed(&deck(text, &["-var", "q", "7"])), ["q=7"]);
    let list = "label a\nprint \"v=$v\"\nnext v\njump SELF a\n";
    assert_eq!(
        printed(&deck(list, &["-v", "v", "x", "-2.5", "z"])),
        ["v=x", "v=-2.5", "v=z"]
    );
}

#[test]
fn continuation_comments_quotes_and_quit() {
    let run = deck(
        "print \"cont &
inued\" # a comment
print 'hash # inside quotes'   # outside
print \"\"\"triple \"quoted\" 'text'\"\"\"
variable s string \"two words\"
print \"s=${s}\"
quit
print \"never\"
",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(
        printed(&run),
        [
            // liggghts: "cont inued" (the '&' and the newline go, the space stays).
            "cont inued",
            "hash # inside quotes",
            "triple \"quoted\" 'text'",
            "s=two words"
        ]
    );
}

#[test]
fn string_format_getenv_and_delete_variables() {
    std::env::set_var("WETDEM_TEST_VALUE", "from-env");
    let run = deck(
        "variable third equal 1/3
variable f format third %.3f
variable e getenv WETDEM_TEST_VALUE
print \"f=$f e=$e\"
variable third equal 2/3
print \"f=$f\"
variable k index a
variable k delete
variable k index b
print \"k=$k\"
",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(printed(&run), ["f=0.333 e=from-env", "f=0.667", "k=b"]);
}

#[test]
fn the_deck_can_come_from_standard_input() {
    // liggghts: "from stdin 2".
    let run = run_in(
        &[],
        &["-log", "none"],
        Some("print \"from stdin $(1+1)\"\n"),
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(printed(&run), ["from stdin 2"]);
}

#[test]
fn print_writes_and_appends_files_and_the_log_echoes_substitutions() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("in.ok"),
        "variable a equal 1+1\nprint \"one $a\" file out.txt\nprint \"two\" append out.txt screen no\nvariable b equal ${a}*2\n",
    )
    .unwrap();
    let run = common::run_at(dir.path(), &["-in", "in.ok"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    let out = std::fs::read_to_string(dir.path().join("out.txt")).unwrap();
    assert_eq!(out, "one 2\ntwo\n");
    assert_eq!(printed(&run), ["one 2"]);
    // The log echoes each line, and once more after each substitution (as LIGGGHTS does).
    assert!(
        run.log
            .contains("variable b equal ${a}*2\nvariable b equal 2*2\n"),
        "{}",
        run.log
    );
}

#[test]
fn jump_to_another_file_and_label_continues_there() {
    // jump.html: the current file is closed and FILE read from LABEL on.
    let run = run_in(
        &[
            ("in.deck", "print one\njump in.other part2\nprint never\n"),
            ("in.other", "print skipped\nlabel part2\nprint two\n"),
        ],
        &["-in", "in.deck", "-log", "none"],
        None,
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(printed(&run), ["one", "two"]);
}

#[test]
fn next_advances_several_variables_and_ends_the_loop_when_one_runs_out() {
    // next.html: all named variables advance; the shortest list ends the loop and every
    // named variable is deleted.
    let run = deck(
        "variable a index x y z
variable b index 1 2
label l
print \"$a$b\"
next a b
jump SELF l
variable a index fresh
print \"$a\"
",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(printed(&run), ["x1", "y2", "fresh"]);
}

#[test]
fn echo_and_log_commands_route_the_echo() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(
        dir.path().join("in.deck"),
        "echo screen\nprint a\necho none\nprint b\nlog other.log\nprint c\nlog other.log append\nprint d\n",
    )
    .unwrap();
    let run = common::run_at(dir.path(), &["-in", "in.deck"], None);
    assert_eq!(run.status, 0, "{}", run.stderr);
    // echo screen shows "print a" before its output; after echo none only outputs.
    assert_eq!(printed(&run), ["print a", "a", "echo none", "b", "c", "d"]);
    let other = std::fs::read_to_string(dir.path().join("other.log")).unwrap();
    assert_eq!(other, "c\nd\n");
    // The default log received everything up to the switch.
    assert!(run.log.contains("a\n") && run.log.contains("b\n") && !run.log.contains("c\n"));
}

#[test]
fn screen_and_echo_flags() {
    let run = deck("print hello\n", &["-echo", "both", "-screen", "none"]);
    assert_eq!(run.status, 0);
    assert_eq!(run.stdout, "");
    let run = deck("print hello\n", &["-e", "screen"]);
    assert_eq!(printed(&run), ["print hello", "hello"]);
}

#[test]
fn errors_inside_an_if_command_point_into_the_quoted_text() {
    let run = deck(
        "variable n equal 1\nif \"$n > 0\" then \"timestep -1\"\n",
        &[],
    );
    assert_eq!(run.status, 1);
    assert!(
        run.stderr
            .starts_with("in.deck:2:28: error: timestep must be positive, found -1\n"),
        "{}",
        run.stderr
    );
}

#[test]
fn clear_keeps_variables() {
    let run = deck(
        "variable keep string here\natom_style granular\nclear\natom_style granular\nprint \"${keep}\"\n",
        &[],
    );
    assert_eq!(run.status, 0, "{}", run.stderr);
    assert_eq!(printed(&run), ["here"]);
}
