//! The capability matrix: every shipped model file through every
//! subcommand that takes a model file, through the binary. Each cell is
//! what the file's kind holds (`derive/vehicles.toml`, through the
//! registry) allows: a vehicle takes every one, a derivative table only
//! `linearize --axes stability` and `modes`, and every other kind is
//! refused with exit 2 and a message that says what the file is. The same
//! cells are the table in docs/cli.md ("Capabilities"), which this test
//! checks; `FLIGHTGEN_BLESS=1` rewrites it.

use std::path::{Path, PathBuf};
use std::process::Command;

use flightgen::vehicle::{Holds, Kind};

fn repo_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// Each subcommand and option set of the matrix: its column name and words.
const COMMANDS: [(&str, &[&str]); 9] = [
    ("trim", &["trim"]),
    ("trim, climb", &["trim", "--gamma", "1"]),
    ("trim, turn", &["trim", "--turn-rate", "1"]),
    ("trim, pull-up", &["trim", "--pitch-rate", "0.5"]),
    ("linearize, body", &["linearize", "--axes", "body"]),
    (
        "linearize, stability",
        &["linearize", "--axes", "stability"],
    ),
    (
        "linearize, turn",
        &["linearize", "--axes", "body", "--turn-rate", "1"],
    ),
    ("modes", &["modes"]),
    (
        "sweep",
        &["sweep", "--speed", "+0:+0:1", "--altitude", "+0:+0:1"],
    ),
];

/// Whether a file that holds `holds` is taken by the command `column`.
fn taken(holds: Holds, column: &str) -> bool {
    match holds {
        Holds::Vehicle => true,
        Holds::Linear => matches!(column, "linearize, stability" | "modes"),
        Holds::Body | Holds::Scenario => false,
    }
}

/// Every shipped model file, with its kind (read from its `kind` line).
fn shipped_files() -> Vec<(String, &'static Kind)> {
    let mut files = Vec::new();
    for folder in ["core/aircraft", "core/vehicles"] {
        for entry in std::fs::read_dir(repo_root().join(folder)).unwrap() {
            let path = entry.unwrap().path();
            let text = std::fs::read_to_string(&path).unwrap();
            let kind = text
                .lines()
                .find_map(|line| line.strip_prefix("kind = \""))
                .and_then(|rest| rest.strip_suffix('"'))
                .and_then(Kind::named)
                .unwrap_or_else(|| panic!("{} has no registered kind line", path.display()));
            files.push((
                format!("{folder}/{}", path.file_name().unwrap().to_str().unwrap()),
                kind,
            ));
        }
    }
    files.sort_by(|a, b| a.0.cmp(&b.0));
    files
}

/// The command's words for `file`, with a sweep over the file's own
/// condition (its speed and altitude, from `trim --json`).
fn words(file: &str, command: &[&str], condition: Option<(f64, f64)>) -> Vec<String> {
    let mut words: Vec<String> = vec![command[0].to_owned(), file.to_owned()];
    for word in &command[1..] {
        words.push(match (*word, condition) {
            ("+0:+0:1", Some((v, _))) if words.last().unwrap() == "--speed" => {
                format!("{v}:{}:2", v + 10.0)
            }
            ("+0:+0:1", Some((_, h))) => format!("{h}:{h}:1"),
            ("+0:+0:1", None) => "100:110:2".to_owned(),
            (word, _) => word.to_owned(),
        });
    }
    words
}

fn run(words: &[String]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_flightgen"))
        .args(words)
        .current_dir(repo_root())
        .output()
        .unwrap()
}

/// The file's default speed and altitude, if it trims.
fn condition(file: &str) -> Option<(f64, f64)> {
    let output = run(&["trim".into(), file.into(), "--json".into()]);
    let value: serde_json::Value = serde_json::from_slice(&output.stdout).ok()?;
    Some((value["speed_m_s"].as_f64()?, value["altitude_m"].as_f64()?))
}

/// The matrix as a Markdown table: a row per file, a column per command.
fn table(cells: &[(String, &'static Kind, Vec<bool>)]) -> String {
    let mut text = String::from("| file | kind |");
    for (column, _) in COMMANDS {
        text += &format!(" {column} |");
    }
    text += "\n|---|---|";
    text += &"---|".repeat(COMMANDS.len());
    text.push('\n');
    for (file, kind, row) in cells {
        text += &format!("| `{file}` | `{}` |", kind.name);
        for &ok in row {
            text += if ok { " ✓ |" } else { " refused |" };
        }
        text.push('\n');
    }
    text
}

#[test]
fn every_shipped_file_through_every_command_does_what_its_kind_allows() {
    let mut cells = Vec::new();
    for (file, kind) in shipped_files() {
        let condition = condition(&file);
        let mut row = Vec::new();
        for (column, command) in COMMANDS {
            let words = words(&file, command, condition);
            let output = run(&words);
            let stderr = String::from_utf8_lossy(&output.stderr);
            if taken(kind.holds, column) {
                assert!(output.status.success(), "{words:?} failed: {stderr}");
            } else {
                assert_eq!(
                    output.status.code(),
                    Some(2),
                    "{words:?} was not refused: {stderr}"
                );
                assert!(
                    stderr.contains(&file) && stderr.lines().count() == 1,
                    "{words:?}: the refusal is one line naming the file: {stderr}"
                );
            }
            row.push(taken(kind.holds, column));
        }
        cells.push((file, kind, row));
    }
    let docs = repo_root().join("docs/cli.md");
    let text = std::fs::read_to_string(&docs).unwrap();
    let (start, end) = (
        "<!-- capability matrix: cli/tests/capabilities.rs -->\n",
        "<!-- end of the capability matrix -->",
    );
    let from = text
        .find(start)
        .expect("docs/cli.md has the capability matrix")
        + start.len();
    let to = from + text[from..].find(end).unwrap();
    let expected = table(&cells);
    if std::env::var_os("FLIGHTGEN_BLESS").is_some() {
        std::fs::write(&docs, format!("{}{expected}{}", &text[..from], &text[to..])).unwrap();
    } else {
        assert_eq!(
            text[from..to],
            expected,
            "docs/cli.md's capability matrix is stale: run FLIGHTGEN_BLESS=1 cargo test -p flightgen-cli --test capabilities"
        );
    }
}
