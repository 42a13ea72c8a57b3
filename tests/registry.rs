//! The registries are consistent: no name is both implemented and listed as "not supported
//! yet", and every implemented name has a usage line.

use wetdem::registry::Registry;

fn consistent<T>(r: &Registry<T>) {
    for name in r.names() {
        assert!(
            !r.unsupported().contains(&name),
            "{} '{name}' is registered and also listed as not supported yet",
            r.kind
        );
    }
    for entry in r.entries() {
        assert!(
            !entry.usage.is_empty(),
            "{} '{}' has no usage",
            r.kind,
            entry.name
        );
    }
}

#[test]
fn no_registered_name_is_also_listed_as_unsupported() {
    consistent(&wetdem::commands::registry());
    consistent(&wetdem::fixes::registry());
    consistent(&wetdem::computes::registry());
    consistent(&wetdem::regions::registry());
    consistent(&wetdem::output::dump::registry());
}
