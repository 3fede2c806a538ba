//! Reading the CSV files of the Java reference episodes (`tests/fixtures/java-episodes/`).

/// A CSV text's rows as maps from column name to field (fields may be quoted, without
/// quotes inside), as the Java reference files are written.
pub fn read_csv(text: &str) -> Vec<std::collections::BTreeMap<String, String>> {
    let split = |line: &str| -> Vec<String> {
        let mut fields = vec![String::new()];
        let mut quoted = false;
        for c in line.chars() {
            match c {
                '"' => quoted = !quoted,
                ',' if !quoted => fields.push(String::new()),
                _ => fields.last_mut().unwrap().push(c),
            }
        }
        fields
    };
    let mut lines = text.lines();
    let header = split(lines.next().unwrap_or_default());
    lines
        .map(|l| header.iter().cloned().zip(split(l)).collect())
        .collect()
}
