//! "Did you mean ...?": the closest valid names to a misspelt one, by edit distance.

/// Levenshtein edit distance between two strings, counted in characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitution = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(row[j + 1] + 1);
        }
    }
    row[b.len()]
}

/// The candidates closest to `name` (at most three, nearest first), if any is near enough
/// to be a plausible misspelling: within a third of the name's length, and at least 1 edit;
/// a candidate that contains the name, or is contained in it, also counts.
pub fn closest<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> Vec<&'a str> {
    let limit = (name.chars().count() / 3).max(1);
    let mut scored: Vec<(usize, &str)> = candidates
        .into_iter()
        .filter_map(|c| {
            let d = edit_distance(name, c);
            let related = name.len() >= 3 && (c.contains(name) || name.contains(c));
            (d <= limit || related).then_some((d, c))
        })
        .collect();
    scored.sort();
    scored.dedup_by(|a, b| a.1 == b.1);
    scored.into_iter().take(3).map(|(_, c)| c).collect()
}

/// `" (did you mean 'a' or 'b'?)"` for the closest candidates, or an empty string.
pub fn did_you_mean<'a>(name: &str, candidates: impl IntoIterator<Item = &'a str>) -> String {
    let near = closest(name, candidates);
    match near.as_slice() {
        [] => String::new(),
        [one] => format!(" (did you mean '{one}'?)"),
        many => {
            let quoted: Vec<String> = many.iter().map(|c| format!("'{c}'")).collect();
            let (last, rest) = quoted.split_last().unwrap();
            format!(" (did you mean {} or {last}?)", rest.join(", "))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_counts_single_edits() {
        assert_eq!(edit_distance("wal/gran", "wall/gran"), 1);
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("same", "same"), 0);
        assert_eq!(edit_distance("flaw", "lawn"), 2);
        // Counted in characters, not bytes.
        assert_eq!(edit_distance("ä", "a"), 1);
    }

    #[test]
    fn suggests_the_nearest_names_only() {
        let names = ["wall/gran", "wall/reflect", "gravity", "nve/sphere"];
        assert_eq!(closest("wal/gran", names), vec!["wall/gran"]);
        assert!(closest("xyzzy", names).is_empty());
        assert_eq!(
            did_you_mean("gravty", names),
            " (did you mean 'gravity'?)".to_string()
        );
    }
}
