//! The capability matrix: every shipped model file through every
//! subcommand, through the binary: the ones that take a model file, and
//! `simulate` (flat, `--linear`, over WGS-84) and `montecarlo` of a
//! scenario written here that flies the file from a trim. Each cell is
//! what the file's kind holds (`derive/vehicles.toml`, through the
//! registry) allows, or a documented refusal: exit 2 and one line naming
//! the file (or the scenario's vehicle field) and what takes it. The same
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

/// Each subcommand and option set of the matrix: its column name and words
/// (`SCENARIO` is a scenario flying the file from a trim).
const COMMANDS: [(&str, &[&str]); 14] = [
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
    ("simulate", &["simulate", "SCENARIO"]),
    ("simulate --linear", &["simulate", "SCENARIO", "--linear"]),
    (
        "--earth wgs84, flat start",
        &["simulate", "SCENARIO", "--earth", "wgs84"],
    ),
    ("simulate, WGS-84", &["simulate", "WGS84_SCENARIO"]),
    ("montecarlo", &["montecarlo", "SCENARIO", "--runs", "4"]),
];

/// Why a cell is refused, for the commands a vehicle does not yet take
/// (docs/cli.md states each): `None` where the vehicle takes it. Every
/// vehicle kind takes the same commands now; the kind stays an argument for
/// a command that one kind does not take.
fn vehicle_refusal(_kind: &Kind, column: &str) -> Option<&'static str> {
    match column {
        // The scenario starts from the flat trim; a round Earth needs a place.
        "--earth wgs84, flat start" => Some("from its wings-level trim, computed in the run"),
        _ => None,
    }
}

/// Whether a file of `kind` is taken by the command `column`.
fn taken(kind: &Kind, column: &str) -> bool {
    match kind.holds {
        Holds::Vehicle => vehicle_refusal(kind, column).is_none(),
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

/// A scenario flying `file` for 5 s from its trim at its own condition,
/// written under target/: on the flat Earth (`SCENARIO` in [`COMMANDS`]),
/// or over WGS-84 from its wings-level trim flying north at the file's
/// speed and altitude (`WGS84_SCENARIO`).
fn scenario(file: &str, wgs84: Option<(f64, f64)>) -> String {
    let dir = repo_root().join("target/capabilities");
    std::fs::create_dir_all(&dir).unwrap();
    let name = file.replace('/', "_");
    let path = dir.join(if wgs84.is_some() {
        format!("wgs84-{name}")
    } else {
        name
    });
    let (environment, start) = match wgs84 {
        Some((speed, altitude)) => (
            "[environment]\nearth = \"wgs84\"\n\n".to_owned(),
            format!("[initial.wings_level_trim]\nlat = 0.6\nlon = -1.3\nh = {altitude}\nv_n = {speed}\nv_e = 0.0\nv_d = 0.0\npsi = 0.0\n"),
        ),
        None => (String::new(), "[initial]\ntrim = {}\n".to_owned()),
    };
    let text = format!(
        "kind = \"scenario\"\nname = \"capability matrix: {file}\"\nsource = \"cli/tests/capabilities.rs\"\n\
         duration = 5.0\noutput_interval = 0.5\n\n{environment}[vehicle]\naircraft = \"{}\"\n\n\
         {start}\n[integrator]\nmethod = \"rk4\"\nstep = 0.01\n",
        repo_root().join(file).display()
    );
    std::fs::write(&path, text).unwrap();
    path.display().to_string()
}

/// The command's words for `file`, with a sweep over the file's own
/// condition (its speed and altitude, from `trim --json`).
fn words(file: &str, command: &[&str], condition: Option<(f64, f64)>) -> Vec<String> {
    let subject = if command.contains(&"SCENARIO") {
        scenario(file, None)
    } else if command.contains(&"WGS84_SCENARIO") {
        scenario(file, Some(condition.unwrap_or((100.0, 1000.0))))
    } else {
        file.to_owned()
    };
    let mut words: Vec<String> = vec![command[0].to_owned(), subject];
    for word in command[1..].iter().filter(|w| !w.ends_with("SCENARIO")) {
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
            if taken(kind, column) {
                assert!(output.status.success(), "{words:?} failed: {stderr}");
            } else {
                assert_eq!(
                    output.status.code(),
                    Some(2),
                    "{words:?} was not refused: {stderr}"
                );
                let named = stderr.contains(&file) || stderr.contains("capabilities/");
                assert!(
                    named && stderr.lines().count() == 1,
                    "{words:?}: the refusal is one line naming the file: {stderr}"
                );
                let why = (kind.holds == Holds::Vehicle).then(|| vehicle_refusal(kind, column));
                if let Some(why) = why.flatten() {
                    assert!(stderr.contains(why), "{words:?}: {why:?} in {stderr}");
                }
            }
            row.push(taken(kind, column));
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
