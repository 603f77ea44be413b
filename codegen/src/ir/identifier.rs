//! Which names may become Rust identifiers in generated code.

/// Every keyword of Rust 2015–2024, strict and reserved. A name equal to one
/// of these cannot be a plain identifier.
const KEYWORDS: &[&str] = &[
    "Self", "abstract", "as", "async", "await", "become", "box", "break", "const", "continue",
    "crate", "do", "dyn", "else", "enum", "extern", "false", "final", "fn", "for", "gen", "if",
    "impl", "in", "let", "loop", "macro", "match", "mod", "move", "mut", "override", "priv", "pub",
    "ref", "return", "self", "static", "struct", "super", "trait", "true", "try", "type", "typeof",
    "unsafe", "unsized", "use", "virtual", "where", "while", "yield",
];

/// Whether `name` can be used as is for a function, module or argument: ASCII
/// letters, digits and `_`, not starting with a digit, not `_` alone and not a
/// keyword.
///
/// Non-ASCII identifiers are valid Rust but are refused here: the kernel
/// derives upper-case constant names and file names from these names, and
/// those must stay unambiguous.
pub(crate) fn is_rust_identifier(name: &str) -> bool {
    let mut chars = name.chars();
    let Some(first) = chars.next() else {
        return false;
    };
    (first == '_' || first.is_ascii_alphabetic())
        && chars.all(|c| c == '_' || c.is_ascii_alphanumeric())
        && name != "_"
        && !KEYWORDS.contains(&name)
}

/// Whether `name` can be a cargo feature that a generated `#[cfg(feature =
/// …)]` names: lowercase ASCII letters and digits, words joined by single
/// `-`, starting with a letter (the form of flightgen's own features; cargo
/// allows more).
pub(crate) fn is_feature_name(name: &str) -> bool {
    name.split('-').all(|word| {
        !word.is_empty()
            && word
                .chars()
                .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
    }) && name.starts_with(|c: char| c.is_ascii_lowercase())
}

#[cfg(test)]
mod tests {
    use super::{is_feature_name, is_rust_identifier};

    #[test]
    fn feature_names_are_lowercase_words_joined_by_dashes() {
        for name in ["aircraft", "rigid-body", "f16", "control-laws"] {
            assert!(is_feature_name(name), "{name}");
        }
        for name in [
            "",
            "-a",
            "a-",
            "a--b",
            "Aircraft",
            "rigid_body",
            "16f",
            "a b",
            "a\"b",
        ] {
            assert!(!is_feature_name(name), "{name}");
        }
    }

    #[test]
    fn accepts_identifiers() {
        for name in [
            "x",
            "xdot",
            "rigid_body_xdot",
            "_private",
            "X2",
            "dxdot_dx",
            "union",
        ] {
            assert!(is_rust_identifier(name), "{name}");
        }
    }

    #[test]
    fn refuses_non_identifiers() {
        for name in [
            "", "_", "2x", "x-dot", "x dot", "fn", "type", "self", "gen", "é", "x.y", "r#x",
        ] {
            assert!(!is_rust_identifier(name), "{name}");
        }
    }
}
