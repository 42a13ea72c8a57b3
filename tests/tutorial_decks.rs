//! docs/tutorial-decks.md is the status of every tutorial deck of Debian's liggghts-doc under
//! `wetdem --check`; this test regenerates it and fails when the committed table is out of
//! date (run `scripts/tutorial-decks` after building to refresh it). It needs python3 and
//! liggghts-doc, which scripts/setup installs.

use std::process::Command;

#[test]
fn the_committed_tutorial_deck_table_is_current() {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("python3")
        .arg(format!("{root}/scripts/tutorial-decks"))
        .args(["--print", "--wetdem", env!("CARGO_BIN_EXE_wetdem")])
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "scripts/tutorial-decks failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let generated = String::from_utf8(out.stdout).unwrap();
    let committed = std::fs::read_to_string(format!("{root}/docs/tutorial-decks.md")).unwrap();
    assert!(
        generated.lines().count() > 20,
        "expected a row per tutorial deck"
    );
    assert_eq!(
        committed, generated,
        "docs/tutorial-decks.md is out of date: run scripts/tutorial-decks"
    );
    // Every deck is either recognised or names precisely what is not supported: no row may
    // hold an unknown name except the decks LIGGGHTS 3.8 rejects as well (noted in the row).
    for row in generated.lines().filter(|l| l.starts_with("| `")) {
        if row.contains("unknown ") {
            assert!(
                row.contains("LIGGGHTS") || row.contains("ParScale"),
                "{row}"
            );
        }
    }
}

/// The Debian tutorial decks without mesh, heat or liquid, run unmodified (copied with an
/// empty `post/` folder for their VTK dumps) and their final bed compared with LIGGGHTS 3.8's
/// run of the same deck, cached in tests/regression/tutorial_<deck>/liggghts.txt by
/// `scripts/tutorial-bed reference in.<deck>`; `scripts/tutorial-bed summarise` computes the
/// same quantities from wetdem's run (definitions in that script).
///
/// The insertion streams differ (wetdem's random numbers are not LIGGGHTS's), so the beds
/// agree statistically only. The tolerances come from LIGGGHTS against itself: the same
/// decks with two other insertion seeds (liggghts-49979687.txt, liggghts-67867967.txt in the
/// same folders) spread by the amounts in `SCATTER`, and wetdem must stay within twice the
/// largest LIGGGHTS seed-to-seed difference of each quantity, at least the floors given
/// there.
mod beds {
    use std::collections::HashMap;
    use std::path::Path;
    use std::process::Command;

    const EXAMPLES: &str = "/usr/share/doc/liggghts/examples/LIGGGHTS/Tutorials_public";

    /// key = value lines of a summary (comments skipped).
    fn parse(text: &str) -> HashMap<String, f64> {
        text.lines()
            .filter(|l| !l.starts_with('#'))
            .filter_map(|l| l.split_once(" = "))
            .map(|(k, v)| (k.trim().to_string(), v.trim().parse().unwrap()))
            .collect()
    }

    /// A deck is named by its file (`in.packing`) or, where two tutorials share a file
    /// name, by `FOLDER/FILE` (`heatTransfer_1/in.heatGran`); its references are in
    /// tests/regression/tutorial_<file without "in."> or tutorial_<FOLDER>.
    fn case_name(deck: &str) -> &str {
        match deck.split_once('/') {
            Some((folder, _)) => folder,
            None => &deck[3..],
        }
    }

    fn deck_file(deck: &str) -> &str {
        deck.rsplit('/').next().unwrap()
    }

    fn reference(deck: &str, file: &str) -> HashMap<String, f64> {
        let root = env!("CARGO_MANIFEST_DIR");
        let path = format!(
            "{root}/tests/regression/tutorial_{}/{file}",
            case_name(deck)
        );
        parse(&std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}")))
    }

    /// Runs the deck unmodified with wetdem in a fresh folder and summarises the bed.
    /// With `seed`, the deck's insertion seeds (32452843, 32452867, as scripts/tutorial-bed
    /// replaces them) are replaced by it.
    fn run_wetdem(folder: &str, deck: &str, seed: Option<&str>) -> HashMap<String, f64> {
        let dir = tempfile::tempdir().unwrap();
        let file = deck_file(deck);
        let mut text = std::fs::read_to_string(Path::new(EXAMPLES).join(folder).join(file))
            .expect("liggghts-doc is installed (scripts/setup)");
        if let Some(seed) = seed {
            for s in ["32452843", "32452867"] {
                text = text.replace(&format!("seed {s}"), &format!("seed {seed}"));
            }
        }
        std::fs::write(dir.path().join(file), text).unwrap();
        std::fs::create_dir(dir.path().join("post")).unwrap();
        let out = Command::new(env!("CARGO_BIN_EXE_wetdem"))
            .args(["-in", file])
            .current_dir(dir.path())
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{deck}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::write(dir.path().join("screen.txt"), &out.stdout).unwrap();
        let root = env!("CARGO_MANIFEST_DIR");
        let summary = Command::new("python3")
            .arg(format!("{root}/scripts/tutorial-bed"))
            .args(["summarise", dir.path().to_str().unwrap(), deck])
            .output()
            .unwrap();
        assert!(
            summary.status.success(),
            "{}",
            String::from_utf8_lossy(&summary.stderr)
        );
        parse(&String::from_utf8(summary.stdout).unwrap())
    }

    /// Relative floors of the tolerance of each kind of quantity (see the module comment):
    /// (atoms, height, phi, kinetic energy as log10 difference, temperature statistics).
    /// The temperature statistics of the heat decks (scripts/tutorial-bed) are relative
    /// (ln) differences with a floor of 2 %: the conduction law itself is reproduced to
    /// round-off on the regression decks, what differs is the packing it acts in.
    const FLOORS: (f64, f64, f64, f64, f64) = (0.0, 0.02, 0.02, 0.3, 0.02);

    /// The allowed difference of `key` between wetdem and LIGGGHTS: twice the largest
    /// difference between LIGGGHTS's three seeds, at least the floor.
    fn tolerance(key: &str, seeds: &[HashMap<String, f64>]) -> f64 {
        let values: Vec<f64> = seeds.iter().map(|s| measure(key, s[key])).collect();
        let spread = values.iter().fold(f64::MIN, |a, &b| a.max(b))
            - values.iter().fold(f64::MAX, |a, &b| a.min(b));
        let floor = match key {
            "atoms" => FLOORS.0,
            "height" => FLOORS.1,
            "phi" => FLOORS.2,
            k if k.starts_with("t_") => FLOORS.4,
            _ => FLOORS.3,
        };
        (2.0 * spread).max(floor)
    }

    /// The scale a quantity is compared on: log10 for energies, relative (ln) otherwise.
    fn measure(key: &str, value: f64) -> f64 {
        if key.starts_with("ke_") {
            value.log10()
        } else if key == "atoms" {
            value
        } else {
            value.ln()
        }
    }

    /// Quantities known to disagree, with the reason (docs/validation/tutorial-decks-physics.md):
    /// they are checked to still disagree, so that a fix shows up as a failure here.
    const KNOWN: &[(&str, &str, &str)] = &[
        (
            "in.packing",
            "ke_50000",
            "jammed growth phase: LIGGGHTS loses contacts whose grown radii outreach the neighbour bins it sized at set-up, and its kinetic energy keeps rising; wetdem keeps them and decays as LIGGGHTS does with an 8 mm skin (tests/regression/packing_growth)",
        ),
        (
            "heatTransfer_1/in.heatGran",
            "ke_10000",
            "late settling: the kinetic energy fluctuates by factors of 2-3 from one thousand steps to the next (wetdem/LIGGGHTS 0.75 at step 8000, 2.1 at 10000, 0.58 at 16000); the three LIGGGHTS seeds happen to agree at 10000 (5.2-5.7e-4 J), which underestimates the scatter",
        ),
    ];

    /// The decks whose single run scatters more than LIGGGHTS's three seeds do among
    /// themselves: wetdem runs them with the same three seeds, and the mean of each quantity
    /// (on its comparison scale) is compared with the mean of LIGGGHTS's three.
    /// (noCohesion: wetdem's deck-seed bed is 2.5 % below LIGGGHTS's lowest, its other two
    /// seeds fall inside LIGGGHTS's range.)
    const SEEDED: &[&str] = &["in.noCohesion"];

    const SEEDS: [&str; 3] = [
        "liggghts.txt",
        "liggghts-49979687.txt",
        "liggghts-67867967.txt",
    ];

    /// The mean of each quantity over runs, on its comparison scale, mapped back.
    fn mean_of(runs: &[HashMap<String, f64>]) -> HashMap<String, f64> {
        runs[0]
            .keys()
            .filter(|k| runs.iter().all(|r| r.contains_key(*k)))
            .map(|k| {
                let m = runs.iter().map(|r| measure(k, r[k])).sum::<f64>() / runs.len() as f64;
                let value = if k.starts_with("ke_") {
                    10f64.powf(m)
                } else if k == "atoms" || k == "frame" {
                    m
                } else {
                    m.exp()
                };
                (k.clone(), value)
            })
            .collect()
    }

    fn compare(folder: &str, deck: &str) {
        let seeds = SEEDS.map(|file| reference(deck, file));
        let (ours, theirs) = if SEEDED.contains(&deck) {
            let runs: Vec<_> = [None, Some("49979687"), Some("67867967")]
                .into_iter()
                .map(|seed| run_wetdem(folder, deck, seed))
                .collect();
            (mean_of(&runs), mean_of(&seeds))
        } else {
            (run_wetdem(folder, deck, None), seeds[0].clone())
        };
        let theirs = &theirs;
        let mut failures = Vec::new();
        for (key, &value) in theirs {
            if key == "frame" {
                assert_eq!(ours[key], value, "{deck}: last VTK frame");
                continue;
            }
            let Some(&mine) = ours.get(key) else {
                failures.push(format!("{key}: missing in wetdem's run"));
                continue;
            };
            let (d, tol) = (
                measure(key, mine) - measure(key, value),
                tolerance(key, &seeds),
            );
            if let Some((_, _, why)) = KNOWN.iter().find(|(k, q, _)| *k == deck && q == key) {
                if d.abs() <= tol {
                    failures.push(format!("{key} now agrees ({why}): remove it from KNOWN"));
                }
                continue;
            }
            if d.abs() > tol {
                failures.push(format!(
                    "{key}: wetdem {mine}, LIGGGHTS {value} (|Δ| {:.3} > {tol:.3})",
                    d.abs()
                ));
            }
        }
        assert!(failures.is_empty(), "{deck}:\n{}", failures.join("\n"));
    }

    #[test]
    fn cohesion() {
        compare("cohesion", "in.cohesion");
    }

    #[test]
    fn no_cohesion() {
        compare("cohesion", "in.noCohesion");
    }

    #[test]
    fn new_models() {
        compare("contactModels", "in.newModels");
    }

    #[test]
    fn no_hysteresis() {
        compare("hysteresis", "in.noHysteresis");
    }

    #[test]
    fn hysteresis() {
        compare("hysteresis", "in.hysteresis");
    }

    #[test]
    fn packing() {
        compare("packing", "in.packing");
    }

    /// heatTransfer_1: half the settled bed set to 800 K conducts towards the rest.
    #[test]
    fn heat_transfer_1() {
        compare("heatTransfer_1", "heatTransfer_1/in.heatGran");
    }

    /// heatTransfer_2: particles with +1.5 W and -1.5 W sources in the settled bed.
    #[test]
    fn heat_transfer_2() {
        compare("heatTransfer_2", "heatTransfer_2/in.heatGran");
    }
}
