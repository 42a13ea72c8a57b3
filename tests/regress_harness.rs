//! The regression harness (scripts/regress) passes an unchanged wetdem and fails a
//! deliberately broken one: a wrapper that perturbs the Young's modulus in the deck copy
//! (1.0e7 -> 1.2e7, a change of the contact stiffness a user could make by mistake) before
//! running wetdem must turn the script_language comparisons into failures and the exit
//! status into 1. It needs python3 and liggghts (scripts/setup installs them); without
//! liggghts the harness compares against the cached references, which serves as well.

use std::process::Command;

fn harness(wetdem: &str) -> (i32, String) {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = Command::new("python3")
        .arg(format!("{root}/scripts/regress"))
        .arg(format!("{root}/tests/regression/script_language"))
        .args(["--wetdem", wetdem])
        .output()
        .expect("python3 runs");
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    (out.status.code().unwrap_or(-1), text)
}

#[test]
fn the_harness_passes_wetdem_and_fails_a_perturbed_one() {
    let (status, text) = harness(env!("CARGO_BIN_EXE_wetdem"));
    assert_eq!(status, 0, "{text}");
    assert!(text.contains("2 passed, 0 failed"), "{text}");

    let dir = tempfile::tempdir().unwrap();
    let wrapper = dir.path().join("broken-wetdem");
    std::fs::write(
        &wrapper,
        format!(
            "#!/bin/sh\nsed -i 's/ymod equal 1.0e7/ymod equal 1.2e7/' in.script_language\nexec {} \"$@\"\n",
            env!("CARGO_BIN_EXE_wetdem")
        ),
    )
    .unwrap();
    use std::os::unix::fs::PermissionsExt;
    std::fs::set_permissions(&wrapper, std::fs::Permissions::from_mode(0o755)).unwrap();
    let (status, text) = harness(wrapper.to_str().unwrap());
    assert_eq!(status, 1, "{text}");
    assert!(text.contains("FAIL"), "{text}");
    assert!(text.contains("0 passed, 2 failed"), "{text}");
}
