//! No input makes wetdem panic: random bytes and randomly mutated real decks are fed to the
//! whole interpreter in `--check` mode (which executes every command except the stepping of
//! runs). `WETDEM_FUZZ_CASES` raises the number of cases per property (default 300).

use proptest::prelude::*;
use wetdem::output::console::Console;
use wetdem::session::{Mode, Session};

/// The decks mutations start from: the regression decks shipped in tests/regression.
fn seed_decks() -> Vec<String> {
    let mut decks = Vec::new();
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/regression");
    for case in std::fs::read_dir(root).expect("tests/regression exists") {
        let case = case.unwrap().path();
        if !case.is_dir() {
            continue;
        }
        for file in std::fs::read_dir(&case).unwrap() {
            let path = file.unwrap().path();
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            if name.starts_with("in.") || name.starts_with("materials.") {
                decks.push(std::fs::read_to_string(&path).unwrap());
            }
        }
    }
    assert!(
        decks.len() >= 10,
        "expected the regression decks, found {}",
        decks.len()
    );
    decks
}

/// Runs `text` in `--check` mode from a scratch directory: the mutated decks still hold
/// commands that write files (`write_data`, `dump`, ...), which must not land in the
/// source tree.
fn check(text: &str) {
    static SCRATCH: std::sync::OnceLock<tempfile::TempDir> = std::sync::OnceLock::new();
    let dir = SCRATCH.get_or_init(|| tempfile::tempdir().expect("a scratch directory"));
    std::env::set_current_dir(dir.path()).expect("the scratch directory is usable");
    let mut session = Session::new(Mode::Check, Console::silent());
    session.check_command_limit = 5_000;
    session.run_text("fuzz.deck", text.to_string());
}

fn cases() -> u32 {
    std::env::var("WETDEM_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

/// One edit of a deck: delete, insert or replace a span, with characters that matter to the
/// language (quotes, `$`, braces, `&`, `#`, digits, newlines) over-represented.
#[derive(Clone, Debug)]
enum Edit {
    Delete(usize, usize),
    Insert(usize, String),
    Replace(usize, String),
}

fn edit() -> impl Strategy<Value = Edit> {
    let piece = prop_oneof![
        Just("$".to_string()),
        Just("${".to_string()),
        Just("$(".to_string()),
        Just("\"".to_string()),
        Just("'".to_string()),
        Just("\"\"\"".to_string()),
        Just("&\n".to_string()),
        Just("#".to_string()),
        Just("\n".to_string()),
        Just("-1e400".to_string()),
        Just("9223372036854775808".to_string()),
        Just("jump SELF".to_string()),
        Just("run 0".to_string()),
        "[ -~]{1,6}",
        any::<String>(),
    ];
    prop_oneof![
        (any::<usize>(), 1usize..20).prop_map(|(at, n)| Edit::Delete(at, n)),
        (any::<usize>(), piece.clone()).prop_map(|(at, s)| Edit::Insert(at, s)),
        (any::<usize>(), piece).prop_map(|(at, s)| Edit::Replace(at, s)),
    ]
}

fn apply(deck: &str, edits: &[Edit]) -> String {
    let mut chars: Vec<char> = deck.chars().collect();
    for e in edits {
        let len = chars.len().max(1);
        match e {
            Edit::Delete(at, n) => {
                let start = at % len;
                let end = (start + n).min(chars.len());
                chars.drain(start.min(chars.len())..end);
            }
            Edit::Insert(at, s) => {
                let at = at % (chars.len() + 1);
                chars.splice(at..at, s.chars());
            }
            Edit::Replace(at, s) => {
                let start = (at % len).min(chars.len());
                let end = (start + s.chars().count()).min(chars.len());
                chars.splice(start..end, s.chars());
            }
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(), ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        check(&String::from_utf8_lossy(&bytes));
    }

    #[test]
    fn random_printable_lines_never_panic(text in "([ -~]{0,40}\n){0,12}") {
        check(&text);
    }

    #[test]
    fn mutated_real_decks_never_panic(
        pick in any::<usize>(),
        edits in proptest::collection::vec(edit(), 1..6),
    ) {
        let decks = seed_decks();
        let deck = &decks[pick % decks.len()];
        check(&apply(deck, &edits));
    }
}
