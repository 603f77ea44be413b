//! Aircraft files: the shipped 747 loads and gives the conventions.md parameter
//! array; every kind of bad file is rejected with its own specific error (file,
//! field path, line, problem, fix).

use flightgen::aircraft::shipped;
use flightgen::aircraft::{
    Aircraft, AircraftFileError, AircraftFileErrorKind as Kind, ModelFile, PARAM_NAMES,
};
use flightgen::derivatives::DerivativeTable;
use flightgen::reference::aircraft::aero_coefficients;
use std::path::PathBuf;

fn fixture(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fixtures/aircraft")
        .join(name)
}

fn shipped_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../core/aircraft")
        .join(name)
}

// ---------------------------------------------------------------- good files

#[test]
fn shipped_747_loads_from_disk_and_matches_the_compiled_in_copy() {
    let from_disk = Aircraft::load(shipped_path("b747.toml")).unwrap();
    let compiled_in = Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap();
    assert_eq!(from_disk, compiled_in);
    assert_eq!(from_disk.flight_condition.mach, Some(0.8));
    assert_eq!(from_disk.flight_condition.altitude, 12192.0);
}

#[test]
fn param_names_follow_conventions_md() {
    // The parameter table of docs/conventions.md ("Aircraft parameters"), row
    // by row, is the contract with the generated kernel.
    let conventions = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../docs/conventions.md"),
    )
    .unwrap();
    let section = conventions
        .split("Aircraft parameters `p` (44)")
        .nth(1)
        .unwrap();
    let names: Vec<&str> = section
        .lines()
        .skip_while(|line| !line.starts_with("| 0 |"))
        .take_while(|line| line.starts_with('|'))
        .map(|line| line.split('|').nth(2).unwrap().trim())
        .collect();
    assert_eq!(names, PARAM_NAMES.to_vec());
}

#[test]
fn params_are_in_conventions_order() {
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap();
    let p = aircraft.params();
    let index = |name: &str| PARAM_NAMES.iter().position(|n| *n == name).unwrap();
    assert_eq!(p[index("mass")], aircraft.mass.mass);
    assert_eq!(p[index("g")], aircraft.g);
    assert_eq!(p[index("ixz")], aircraft.mass.ixz);
    assert_eq!(p[index("b_span")], aircraft.geometry.b_span);
    assert_eq!(p[index("thrust_max")], aircraft.thrust.max_sea_level);
    assert_eq!(p[index("thrust_z_offset")], aircraft.thrust.z_offset);
    assert_eq!(p[index("mach_ref")], 0.8);
    assert_eq!(p[index("c_lift_alpha")], 4.92);
    assert_eq!(p[index("c_m_q")], -24.0);
    assert_eq!(p[index("c_roll_p")], -0.3297);
    assert_eq!(p[index("c_n_dr")], -0.1257);
    // Every entry's file path names the same quantity.
    for (name, path) in PARAM_NAMES.iter().zip(Aircraft::param_file_paths()) {
        let last = path.rsplit('.').next().unwrap();
        let expected = match *name {
            "thrust_max" => "max_sea_level",
            "thrust_density_exponent" => "density_exponent",
            "thrust_z_offset" => "z_offset",
            other => other,
        };
        assert_eq!(last, expected, "{name} ↔ {path}");
    }
}

#[test]
fn shipped_747_reproduces_caughey_condition_9() {
    // At α = 4.6°, M 0.8, δe = 0, no rates: CL = 0.66, CD = 0.0415, Cm = 0,
    // and dCD/dα = CDα = 0.425 (Caughey Table 5.3, condition 9).
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap();
    let params = aircraft.params();
    let speed = aircraft.flight_condition.true_airspeed();
    let state = |alpha: f64| {
        let mut x = [0.0; 12];
        x[0] = speed * alpha.cos();
        x[2] = speed * alpha.sin();
        x[11] = -aircraft.flight_condition.altitude;
        x
    };
    let alpha = 4.6f64.to_radians();
    let c = aero_coefficients(&state(alpha), &[0.0; 4], &params, 0.0);
    assert!((c.c_lift - 0.66).abs() < 1e-12, "CL = {}", c.c_lift);
    assert!((c.c_drag - 0.0415).abs() < 1e-12, "CD = {}", c.c_drag);
    assert!(c.c_m.abs() < 1e-12, "Cm = {}", c.c_m);
    let h = 1e-6;
    let dcd = (aero_coefficients(&state(alpha + h), &[0.0; 4], &params, 0.0).c_drag
        - aero_coefficients(&state(alpha - h), &[0.0; 4], &params, 0.0).c_drag)
        / (2.0 * h);
    assert!((dcd - 0.425).abs() < 1e-7, "CDα = {dcd}");
    // Level flight at condition 9 needs CL = W/(q̄S) ≈ 0.66 (b747.md's sanity check).
    let air =
        flightgen::reference::atmosphere::standard_atmosphere(aircraft.flight_condition.altitude);
    let cl_needed = aircraft.mass.mass * aircraft.g
        / (0.5 * air.density_kg_m3 * speed * speed * aircraft.geometry.s_ref);
    assert!((cl_needed - 0.66).abs() < 0.01, "CL needed {cl_needed}");
}

#[test]
fn fixture_with_true_airspeed_loads() {
    let aircraft = Aircraft::load(fixture("light-aircraft.toml")).unwrap();
    assert_eq!(aircraft.flight_condition.true_airspeed(), 55.0);
    assert_eq!(aircraft.limits.speed_min, None);
    assert!(matches!(
        ModelFile::load(fixture("light-aircraft.toml")).unwrap(),
        ModelFile::Coefficients(_)
    ));
}

// ---------------------------------------------------------------- bad files

/// How a bad file is made from a good one.
enum Edit {
    /// Replace the first line starting with `prefix` by `line`.
    Replace(&'static str, &'static str),
    /// Delete the first line starting with `prefix`.
    Delete(&'static str),
    /// Insert `line` after the first line starting with `prefix`.
    InsertAfter(&'static str, &'static str),
    /// Delete the lines from the one starting with `from` up to (not
    /// including) the one starting with `to`.
    DeleteBlock(&'static str, &'static str),
}

/// Where the error must point.
enum Line {
    /// The (1-based) line of the first line starting with this prefix in the
    /// edited file.
    At(&'static str),
    /// No line (the problem is not at one place).
    None,
}

struct BadFile {
    name: &'static str,
    edits: &'static [Edit],
    kind: Kind,
    field: Option<&'static str>,
    line: Line,
    /// A phrase the problem must contain.
    problem: &'static str,
    /// A phrase the fix must contain.
    fix: &'static str,
}

fn apply(base: &str, edits: &[Edit]) -> String {
    let mut lines: Vec<String> = base.lines().map(str::to_owned).collect();
    let find = |lines: &[String], prefix: &str| {
        lines
            .iter()
            .position(|l| l.starts_with(prefix))
            .unwrap_or_else(|| panic!("no line starts with {prefix:?}"))
    };
    for edit in edits {
        match edit {
            Edit::Replace(prefix, line) => {
                let i = find(&lines, prefix);
                lines[i] = line.to_string();
            }
            Edit::Delete(prefix) => {
                let i = find(&lines, prefix);
                lines.remove(i);
            }
            Edit::InsertAfter(prefix, line) => {
                let i = find(&lines, prefix);
                lines.insert(i + 1, line.to_string());
            }
            Edit::DeleteBlock(from, to) => {
                let (i, j) = (find(&lines, from), find(&lines, to));
                lines.drain(i..j);
            }
        }
    }
    lines.join("\n") + "\n"
}

fn line_of(text: &str, prefix: &str) -> usize {
    text.lines().position(|l| l.starts_with(prefix)).unwrap() + 1
}

fn check(case: &BadFile, text: &str, error: &AircraftFileError, label: &str) {
    let name = case.name;
    assert_eq!(error.kind, case.kind, "{name}: {error}");
    assert_eq!(error.file, label, "{name}");
    assert_eq!(error.field.as_deref(), case.field, "{name}: {error}");
    let expected_line = match case.line {
        Line::At(prefix) => Some(line_of(text, prefix)),
        Line::None => None,
    };
    assert_eq!(error.line, expected_line, "{name}: {error}");
    assert!(
        error.problem.contains(case.problem),
        "{name}: problem {:?} lacks {:?}",
        error.problem,
        case.problem
    );
    assert!(
        error.fix.contains(case.fix),
        "{name}: fix {:?} lacks {:?}",
        error.fix,
        case.fix
    );
    // The rendered message carries all of it.
    let rendered = error.to_string();
    assert!(rendered.starts_with(label), "{name}: {rendered}");
    if let Some(line) = error.line {
        assert!(
            rendered.contains(&format!("{label}:{line}:")),
            "{name}: {rendered}"
        );
    }
    if let Some(field) = &error.field {
        assert!(
            rendered.contains(&format!("field `{field}`")),
            "{name}: {rendered}"
        );
    }
    assert!(rendered.contains("Fix: "), "{name}: {rendered}");
}

use Edit::{Delete, DeleteBlock, InsertAfter, Replace};

const BAD_AIRCRAFT_FILES: &[BadFile] = &[
    BadFile {
        name: "syntax error",
        edits: &[Replace("ix = ", "ix = 2.4e7 2.5e7")],
        kind: Kind::Syntax,
        field: None,
        line: Line::At("ix = "),
        problem: "not valid TOML",
        fix: "TOML syntax",
    },
    BadFile {
        name: "missing field",
        edits: &[Delete("ixz = ")],
        kind: Kind::MissingField,
        field: Some("mass.ixz"),
        line: Line::At("[mass]"),
        problem: "required field `ixz` is missing from [mass]",
        fix: "add `ixz` to [mass]",
    },
    BadFile {
        name: "missing section",
        edits: &[DeleteBlock("[thrust]", "[aero]")],
        kind: Kind::MissingField,
        field: Some("thrust"),
        line: Line::None,
        problem: "required field `thrust` is missing from the top level",
        fix: "add `thrust",
    },
    BadFile {
        name: "unknown field (misspelt)",
        edits: &[Replace("ixz = ", "ixx = 1315143.409851")],
        kind: Kind::UnknownField,
        field: Some("mass.ixx"),
        line: Line::At("ixx = "),
        problem: "unknown field `ixx` in [mass]",
        fix: "`ixz`",
    },
    BadFile {
        name: "unknown top-level field",
        edits: &[InsertAfter("g = ", "mach_number = 0.8")],
        kind: Kind::UnknownField,
        field: Some("mach_number"),
        line: Line::At("mach_number"),
        problem: "unknown field `mach_number` in the top level",
        fix: "check the spelling",
    },
    BadFile {
        name: "number written as a string",
        edits: &[Replace("iy = ", "iy = \"4.4877e7\"")],
        kind: Kind::WrongType,
        field: Some("mass.iy"),
        line: Line::At("iy = "),
        problem: "invalid type: string",
        fix: "without quotes",
    },
    BadFile {
        name: "missing kind",
        edits: &[Delete("kind = ")],
        kind: Kind::MissingField,
        field: Some("kind"),
        line: Line::None,
        problem: "`kind` is missing",
        fix: "kind = \"coefficients\"",
    },
    BadFile {
        name: "unknown kind",
        edits: &[Replace("kind = ", "kind = \"aircraft\"")],
        kind: Kind::InvalidValue,
        field: Some("kind"),
        line: Line::At("kind = "),
        problem: "`aircraft` is not a kind of model file",
        fix: "kind = \"derivatives\"",
    },
    BadFile {
        name: "derivative table given to the aircraft loader",
        edits: &[Replace("kind = ", "kind = \"derivatives\"")],
        kind: Kind::WrongFileKind,
        field: Some("kind"),
        line: Line::At("kind = "),
        problem: "this is a `derivatives` file, but a `coefficients` file was expected",
        fix: "DerivativeTable::load",
    },
    BadFile {
        name: "NaN",
        edits: &[Replace("c_m_q = ", "c_m_q = nan")],
        kind: Kind::NotFinite,
        field: Some("aero.c_m_q"),
        line: Line::At("c_m_q = "),
        problem: "NaN",
        fix: "finite number",
    },
    BadFile {
        name: "infinity",
        edits: &[Replace("max_sea_level = ", "max_sea_level = inf")],
        kind: Kind::NotFinite,
        field: Some("thrust.max_sea_level"),
        line: Line::At("max_sea_level = "),
        problem: "inf",
        fix: "finite number",
    },
    BadFile {
        name: "negative mass",
        edits: &[Replace("mass = ", "mass = -288773.2")],
        kind: Kind::NotPositive,
        field: Some("mass.mass"),
        line: Line::At("mass = "),
        problem: "must be greater than zero, but is -288773.2",
        fix: "positive value in kg",
    },
    BadFile {
        name: "zero moment of inertia",
        edits: &[Replace("ix = ", "ix = 0.0")],
        kind: Kind::NotPositive,
        field: Some("mass.ix"),
        line: Line::At("ix = "),
        problem: "must be greater than zero, but is 0",
        fix: "kg·m²",
    },
    BadFile {
        name: "inertia triangle inequality",
        edits: &[Replace("iz = ", "iz = 8.0e7")],
        kind: Kind::InertiaTriangle,
        field: Some("mass.iz"),
        line: Line::At("iz = "),
        problem: "Iz = 80000000 exceeds Ix + Iy",
        fix: "mistyped",
    },
    BadFile {
        name: "product of inertia too large",
        edits: &[Replace("ixz = ", "ixz = 5.0e7")],
        kind: Kind::InertiaProduct,
        field: Some("mass.ixz"),
        line: Line::At("ixz = "),
        problem: "is not below Ix·Iz",
        fix: "check Ixz",
    },
    BadFile {
        name: "zero wing area",
        edits: &[Replace("s_ref = ", "s_ref = 0.0")],
        kind: Kind::NotPositive,
        field: Some("geometry.s_ref"),
        line: Line::At("s_ref = "),
        problem: "greater than zero",
        fix: "m²",
    },
    BadFile {
        name: "zero gravity",
        edits: &[Replace("g = ", "g = 0.0")],
        kind: Kind::NotPositive,
        field: Some("g"),
        line: Line::At("g = "),
        problem: "greater than zero",
        fix: "m/s²",
    },
    BadFile {
        name: "negative thrust",
        edits: &[Replace("max_sea_level = ", "max_sea_level = -888000.0")],
        kind: Kind::Negative,
        field: Some("thrust.max_sea_level"),
        line: Line::At("max_sea_level = "),
        problem: "must not be negative",
        fix: "zero or more, in N",
    },
    BadFile {
        name: "negative induced-drag factor",
        edits: &[Replace("c_drag_k = ", "c_drag_k = -0.065")],
        kind: Kind::Negative,
        field: Some("aero.c_drag_k"),
        line: Line::At("c_drag_k = "),
        problem: "must not be negative",
        fix: "zero or more",
    },
    BadFile {
        name: "elevator limits inverted",
        edits: &[Replace("elevator_min = ", "elevator_min = 0.5")],
        kind: Kind::LimitsInverted,
        field: Some("limits.elevator_min"),
        line: Line::At("elevator_min = "),
        problem: "lower limit 0.5 is not below the upper limit `limits.elevator_max`",
        fix: "swap them",
    },
    BadFile {
        name: "equal rudder limits",
        edits: &[Replace("rudder_min = ", "rudder_min = 0.5235987755982988")],
        kind: Kind::LimitsInverted,
        field: Some("limits.rudder_min"),
        line: Line::At("rudder_min = "),
        problem: "is not below the upper limit `limits.rudder_max`",
        fix: "smaller than `limits.rudder_max`",
    },
    BadFile {
        name: "speed limits inverted",
        edits: &[Replace("speed_min = ", "speed_min = 400.0")],
        kind: Kind::LimitsInverted,
        field: Some("limits.speed_min"),
        line: Line::At("speed_min = "),
        problem: "lower limit 400",
        fix: "smaller than `limits.speed_max`",
    },
    BadFile {
        name: "throttle above one",
        edits: &[Replace("throttle_max = ", "throttle_max = 1.5")],
        kind: Kind::ThrottleOutOfRange,
        field: Some("limits.throttle_max"),
        line: Line::At("throttle_max = "),
        problem: "throttle 1.5 is outside 0…1",
        fix: "between 0 and 1",
    },
    BadFile {
        name: "negative throttle",
        edits: &[Replace("throttle_min = ", "throttle_min = -0.1")],
        kind: Kind::ThrottleOutOfRange,
        field: Some("limits.throttle_min"),
        line: Line::At("throttle_min = "),
        problem: "throttle -0.1 is outside 0…1",
        fix: "between 0 and 1",
    },
    BadFile {
        name: "angle in degrees",
        edits: &[Replace("alpha_max = ", "alpha_max = 20.0")],
        kind: Kind::AngleLooksLikeDegrees,
        field: Some("limits.alpha_max"),
        line: Line::At("alpha_max = "),
        problem: "looks like degrees",
        fix: "0.349066 rad",
    },
    BadFile {
        name: "speed and Mach both given",
        edits: &[InsertAfter("mach = ", "speed = 236.0")],
        kind: Kind::ExactlyOneOf,
        field: Some("flight_condition.mach"),
        line: Line::At("mach = "),
        problem: "both `speed` and `mach`",
        fix: "delete the other",
    },
    BadFile {
        name: "neither speed nor Mach",
        edits: &[Delete("mach = ")],
        kind: Kind::ExactlyOneOf,
        field: Some("flight_condition.speed"),
        line: Line::At("[flight_condition]"),
        problem: "neither `speed` nor `mach`",
        fix: "add `speed = ",
    },
    BadFile {
        name: "flight condition outside the speed limits",
        edits: &[Replace("speed_max = ", "speed_max = 200.0")],
        kind: Kind::OutsideLimits,
        field: Some("flight_condition.mach"),
        line: Line::At("mach = "),
        problem: "outside limits.speed_min…speed_max (60…200 m/s)",
        fix: "widen the limits",
    },
];

#[test]
fn each_bad_aircraft_file_gets_its_own_error() {
    let labels: std::collections::HashSet<_> = BAD_AIRCRAFT_FILES.iter().map(|c| c.name).collect();
    assert_eq!(
        labels.len(),
        BAD_AIRCRAFT_FILES.len(),
        "case names are unique"
    );
    assert!(BAD_AIRCRAFT_FILES.len() >= 15);
    for case in BAD_AIRCRAFT_FILES {
        let text = apply(shipped::B747, case.edits);
        let label = format!("bad/{}.toml", case.name.replace(' ', "-"));
        let error = Aircraft::from_toml_str(&text, &label).expect_err(case.name);
        println!("{error}");
        check(case, &text, &error, &label);
    }
}

const BAD_DERIVATIVE_FILES: &[BadFile] = &[
    BadFile {
        name: "unknown unit system",
        edits: &[Replace("units = ", "units = \"metric\"")],
        kind: Kind::InvalidValue,
        field: Some("units"),
        line: Line::At("units = "),
        problem: "`metric` is not an allowed value",
        fix: "`si` or `english`",
    },
    BadFile {
        name: "mass and weight both given",
        edits: &[InsertAfter("weight = ", "mass = 288660.0")],
        kind: Kind::ExactlyOneOf,
        field: Some("flight_condition.weight"),
        line: Line::At("weight = "),
        problem: "both `mass` and `weight`",
        fix: "mass = weight / g",
    },
    BadFile {
        name: "m minus Zwdot not positive",
        edits: &[Replace("z_w_dot = ", "z_w_dot = 3.0e5")],
        kind: Kind::Singular,
        field: Some("longitudinal.z_w_dot"),
        line: Line::At("z_w_dot = "),
        problem: "m − Zẇ",
        fix: "N·s²/m",
    },
    BadFile {
        name: "stability-axis product of inertia too large",
        edits: &[Replace("ixz = ", "ixz = -0.5e8")],
        kind: Kind::InertiaProduct,
        field: Some("lateral.ixz"),
        line: Line::At("ixz = "),
        problem: "is not below Ix·Iz",
        fix: "check Ixz",
    },
    BadFile {
        name: "missing lateral derivative",
        edits: &[Delete("n_r = ")],
        kind: Kind::MissingField,
        field: Some("lateral.n_r"),
        line: Line::At("[lateral]"),
        problem: "`n_r` is missing from [lateral]",
        fix: "add `n_r` to [lateral]",
    },
    BadFile {
        name: "lateral controls without lateral table",
        edits: &[DeleteBlock("[lateral]", "[lateral_controls]")],
        kind: Kind::MissingField,
        field: Some("lateral_controls"),
        line: Line::At("[lateral_controls]"),
        problem: "[lateral_controls] is given but [lateral] is not",
        fix: "add a [lateral] section",
    },
    BadFile {
        name: "negative speed",
        edits: &[Replace("u0 = ", "u0 = -235.9")],
        kind: Kind::NotPositive,
        field: Some("flight_condition.u0"),
        line: Line::At("u0 = "),
        problem: "greater than zero",
        fix: "m/s",
    },
    BadFile {
        name: "coefficient file given to the derivative loader",
        edits: &[Replace("kind = ", "kind = \"coefficients\"")],
        kind: Kind::WrongFileKind,
        field: Some("kind"),
        line: Line::At("kind = "),
        problem: "a `derivatives` file was expected",
        fix: "Aircraft::load",
    },
];

#[test]
fn each_bad_derivative_file_gets_its_own_error() {
    for case in BAD_DERIVATIVE_FILES {
        let text = apply(shipped::B747_ETKIN_M08_40KFT, case.edits);
        let label = format!("bad/{}.toml", case.name.replace(' ', "-"));
        let error = DerivativeTable::from_toml_str(&text, &label).expect_err(case.name);
        println!("{error}");
        check(case, &text, &error, &label);
    }
}

#[test]
fn english_units_errors_name_english_units() {
    let text = apply(
        shipped::B747_ETKIN_M08_40KFT_ENGLISH,
        &[Replace("iy = ", "iy = -3.31e7")],
    );
    let error = DerivativeTable::from_toml_str(&text, "english.toml").unwrap_err();
    assert_eq!(error.kind, Kind::NotPositive);
    assert_eq!(error.field.as_deref(), Some("longitudinal.iy"));
    assert!(error.fix.contains("slug·ft²"), "{error}");
}

#[test]
fn errors_from_files_on_disk_name_the_path() {
    let path = fixture("missing-mass-section.toml");
    let error = Aircraft::load(&path).unwrap_err();
    assert_eq!(error.kind, Kind::MissingField);
    assert_eq!(error.field.as_deref(), Some("mass"));
    assert_eq!(error.file, path.display().to_string());

    let path = fixture("bad-syntax.toml");
    let error = ModelFile::load(&path).unwrap_err();
    assert_eq!(error.kind, Kind::Syntax);
    assert_eq!(error.line, Some(4));
    assert!(
        error
            .to_string()
            .starts_with(&format!("{}:4: ", path.display())),
        "{error}"
    );

    let path = fixture("does-not-exist.toml");
    let error = Aircraft::load(&path).unwrap_err();
    assert_eq!(error.kind, Kind::Unreadable);
    assert_eq!(error.field, None);
    assert!(error.problem.contains("cannot read the file"), "{error}");
}
