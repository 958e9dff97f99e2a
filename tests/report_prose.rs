//! The report generators write no number into their prose by hand (issue 19, part 4).
//!
//! REPORT.md and TUNING.md are written by `src/validation/*.rs` and
//! `src/tuning/report.rs`. A number typed into a sentence goes stale silently when
//! the computation moves; a number formatted from the value (or the constant) the
//! computation uses cannot. This test reads the generators' string literals (outside
//! their unit tests), drops the format placeholders, and fails on any digit left
//! that is not a reference to the study or a name: "Table 4-2", "section 3.2.3",
//! "Figure 4-5", "Appendix D", "equation 5-2", a heading's number ("## 3b."), a
//! publication year, a version ("OpenSim 4.6", "CC BY 3.0"), part of a word or
//! file name ("gait2392", "A1", "figure_4_5.svg"), or a quoted name (a trial as
//! Appendix D names it).

use std::path::Path;

const GENERATORS: [&str; 6] = ["src/validation/mod.rs", "src/validation/predictions.rs", "src/validation/emg.rs", "src/validation/injury.rs", "src/validation/plot.rs", "src/tuning/report.rs"];

/// Words after which a number is a reference into the study (or a list of them).
const REFERENCES: [&str; 13] = ["Table", "Tables", "table", "Figure", "figure", "section", "Section", "sections", "Chapter", "chapter", "Appendix", "equation", "to"];

/// The string literals of a Rust source (normal and raw), with their line numbers.
fn literals(src: &str) -> Vec<(usize, String)> {
    let b = src.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let line = |at: usize| src[..at].matches('\n').count() + 1;
    while i < b.len() {
        match b[i] {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                while i < b.len() && b[i] != b'\n' {
                    i += 1;
                }
            }
            b'\'' => {
                // a char literal ('"', '\'', 'x') or a lifetime: skip the quote's content only for chars
                if b.get(i + 2) == Some(&b'\'') {
                    i += 3;
                } else if b.get(i + 1) == Some(&b'\\') {
                    i += 4;
                } else {
                    i += 1;
                }
            }
            b'r' if (b.get(i + 1) == Some(&b'"') || b.get(i + 1) == Some(&b'#')) && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_')) => {
                let hashes = b[i + 1..].iter().take_while(|&&c| c == b'#').count();
                let start = i + 1 + hashes + 1;
                if b.get(start - 1) != Some(&b'"') {
                    i += 1;
                    continue;
                }
                let close: String = std::iter::once('"').chain(std::iter::repeat_n('#', hashes)).collect();
                let end = start + src[start..].find(&close).expect("a closed raw string");
                out.push((line(start), src[start..end].to_string()));
                i = end + close.len();
            }
            b'"' => {
                let start = i + 1;
                let mut j = start;
                while b[j] != b'"' {
                    j += if b[j] == b'\\' { 2 } else { 1 };
                }
                out.push((line(start), src[start..j].to_string()));
                i = j + 1;
            }
            _ => i += 1,
        }
    }
    out
}

/// The text without format placeholders (`{x:.2}`), with `{{`/`}}` as braces, and
/// without quoted names (`\"knee 90 Max. (one-foot)\"`: a trial as Appendix D names it,
/// a request's value as the user types it).
fn without_placeholders(s: &str) -> String {
    let unquoted: String = s.split("\\\"").step_by(2).collect::<Vec<_>>().join("\u{3}");
    let s = unquoted.replace("{{", "\u{1}").replace("}}", "\u{2}");
    let mut out = String::new();
    let mut depth = 0;
    for c in s.chars() {
        match c {
            '{' => depth += 1,
            '}' if depth > 0 => depth -= 1,
            _ if depth == 0 => out.push(c),
            _ => {}
        }
    }
    out
}

/// Numbers of a prose text that are neither a reference nor part of a name.
fn bare_numbers(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut found = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if !chars[i].is_ascii_digit() {
            i += 1;
            continue;
        }
        let start = i;
        while i < chars.len() && (chars[i].is_ascii_alphanumeric() || ((chars[i] == '.' || chars[i] == '-' || chars[i] == '_') && chars.get(i + 1).is_some_and(|c| c.is_ascii_digit()))) {
            i += 1;
        }
        let token: String = chars[start..i].iter().collect();
        let before = chars[..start].iter().rev().take_while(|c| !c.is_whitespace()).count();
        let glued = before > 0 && chars[start - 1].is_alphanumeric() || chars[start.saturating_sub(1)] == '_';
        let word_before: String = {
            let upto: String = chars[..start].iter().collect();
            upto.trim_end().rsplit(|c: char| c.is_whitespace() || c == '(').next().unwrap_or("").trim_matches(|c: char| !c.is_alphanumeric()).to_string()
        };
        let heading = chars[..start].iter().collect::<String>().trim_end().ends_with('#');
        let year = token.len() == 4 && (token.starts_with("19") || token.starts_with("20"));
        let version = ["OpenSim", "BY"].contains(&word_before.as_str());
        let named = token.chars().any(|c| c.is_ascii_alphabetic()) || glued;
        if !(named || heading || year || version || REFERENCES.contains(&word_before.as_str())) {
            found.push(token);
        }
    }
    found
}

#[test]
fn the_scanner_finds_typed_numbers_and_passes_references() {
    assert_eq!(bare_numbers("about 44 N m at 120 degrees"), ["44", "120"]);
    assert_eq!(bare_numbers("Table 4-2 and section 3.2.3, Tables 4-2 to 4-4, Figure 4-5, Appendix D"), Vec::<String>::new());
    assert_eq!(bare_numbers("## 3b. gait2392 (Delp 1990), OpenSim 4.6, A1, figure_4_5.svg"), Vec::<String>::new());
    assert_eq!(bare_numbers("the 50% trials"), ["50"]);
    assert_eq!(without_placeholders("{n} of {total:.2} {{x}} 7"), " of  \u{1}x\u{2} 7");
    assert_eq!(bare_numbers(&without_placeholders("trials named \\\"knee 90 Max.\\\" at 45 deg")), ["45"]);
    let lits = literals("let a = \"one 1\"; // \"2\"\nlet c = '\"'; let r = r#\"raw \"3\"\"#;");
    assert_eq!(lits.iter().map(|l| l.1.as_str()).collect::<Vec<_>>(), ["one 1", "raw \"3\""]);
}

#[test]
fn the_report_generators_type_no_number_into_their_prose() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut typed = Vec::new();
    for file in GENERATORS {
        let src = std::fs::read_to_string(root.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        // unit tests may state expectations as literals
        let code = src.split("#[cfg(test)]").next().unwrap();
        for (line, lit) in literals(code) {
            let numbers = bare_numbers(&without_placeholders(&lit));
            if !numbers.is_empty() {
                typed.push(format!("{file}:{line}: {numbers:?} in \"{}\"", lit.chars().take(120).collect::<String>()));
            }
        }
    }
    assert!(typed.is_empty(), "numbers typed into the reports' prose (format them from the value the report computes, or the constant it uses):\n{}", typed.join("\n"));
}
