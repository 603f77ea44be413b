//! Aircraft files: the shipped 747 loads and gives the conventions.md parameter
//! array; every kind of bad file is rejected with its own specific error (file,
//! field path, line, problem, fix).

use flightgen::aircraft::shipped;
use flightgen::aircraft::{Aircraft, F16Aircraft, FileError, NescF16Aircraft, Reason};
use flightgen::derivatives::DerivativeTable;
use flightgen::layout::AIRCRAFT_PARAM_NAMES;
use flightgen::rigid_body::{ParamsError, RigidBodyParams};
use flightgen::simulate::Scenario;
use flightgen::vehicle::{AnyVehicle, Model};
use flightgen_tests::bad_scenario_files::BODY;
use flightgen_tests::reference::aircraft::aero_coefficients;
use std::path::{Path, PathBuf};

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
    assert_eq!(names, AIRCRAFT_PARAM_NAMES.to_vec());
}

#[test]
fn params_are_in_conventions_order() {
    let aircraft = Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap();
    let p = aircraft.params();
    let index = |name: &str| {
        AIRCRAFT_PARAM_NAMES
            .iter()
            .position(|n| *n == name)
            .unwrap()
    };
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
    for (name, path) in AIRCRAFT_PARAM_NAMES
        .iter()
        .zip(Aircraft::param_file_paths())
    {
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
    let air = flightgen_tests::reference::atmosphere::standard_atmosphere(
        aircraft.flight_condition.altitude,
    );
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
        Model::load(fixture("light-aircraft.toml")).unwrap(),
        Model::Vehicle(AnyVehicle::Coefficients(_))
    ));
}

// ---------------------------------------------------------------- bad files

use flightgen_tests::bad_model_files::{
    apply, line_of, BadFile, Edit::Replace, Line, BAD_AIRCRAFT_FILES, BAD_DERIVATIVE_FILES,
    BAD_F16_FILES, BAD_NESC_F16_FILES,
};

fn check(case: &BadFile, text: &str, error: &FileError, label: &str) {
    let name = case.name;
    assert_eq!(error.reason, case.reason, "{name}: {error}");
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
fn each_bad_f16_file_gets_its_own_error() {
    for case in BAD_F16_FILES {
        let text = apply(shipped::F16, case.edits);
        let label = format!("bad/{}.toml", case.name.replace(' ', "-"));
        let error = F16Aircraft::from_toml_str(&text, &label).expect_err(case.name);
        println!("{error}");
        check(case, &text, &error, &label);
    }
    // The wrong loader for the file's kind says which one to use.
    let error = Aircraft::from_toml_str(shipped::F16, "f16.toml").unwrap_err();
    assert_eq!(error.reason, Reason::WrongFileKind);
    assert!(error.fix.contains("F16Aircraft::load"), "{error}");
}

#[test]
fn each_bad_nesc_f16_file_gets_its_own_error() {
    for case in BAD_NESC_F16_FILES {
        let text = apply(shipped::NESC_F16, case.edits);
        let label = format!("bad/{}.toml", case.name.replace(' ', "-"));
        let error = NescF16Aircraft::from_toml_str(&text, &label).expect_err(case.name);
        println!("{error}");
        check(case, &text, &error, &label);
    }
    // The wrong loader for the file's kind says which one to use.
    let error = F16Aircraft::from_toml_str(shipped::NESC_F16, "nesc-f16.toml").unwrap_err();
    assert_eq!(error.reason, Reason::WrongFileKind);
    assert!(error.fix.contains("NescF16Aircraft::load"), "{error}");
}

/// The NESC F-16 file's parameters are its sources' values in SI: the mass
/// of F16_inertia.dml (the reference's `MASS_SLUG`), the README's g and CG.
#[test]
fn the_nesc_f16_file_is_its_sources_in_si() {
    use flightgen::layout::NESC_F16_PARAM_NAMES;
    use flightgen_tests::nesc_f16_reference::mass_kg;
    let aircraft = NescF16Aircraft::from_toml_str(shipped::NESC_F16, "nesc-f16.toml").unwrap();
    assert_eq!(NESC_F16_PARAM_NAMES, ["cg", "mass", "g"]);
    let [cg, mass, g] = aircraft.params();
    assert_eq!(cg, 25.0);
    assert!((mass / mass_kg() - 1.0).abs() < 1e-15, "{mass}");
    assert!((g / (32.174 * 0.3048) - 1.0).abs() < 1e-15, "{g}");
    let deg = f64::to_radians;
    let l = aircraft.limits;
    for (value, expected) in [
        (l.alpha_min, deg(-10.0)),
        (l.alpha_max, deg(45.0)),
        (l.elevator_max, deg(25.0)),
        (l.aileron_max, deg(21.5)),
        (l.rudder_max, deg(30.0)),
    ] {
        assert!(
            (value - expected).abs() < 1e-15,
            "{value} against {expected}"
        );
    }
    assert_eq!(
        (l.elevator_min, l.aileron_min, l.rudder_min),
        (-l.elevator_max, -l.aileron_max, -l.rudder_max)
    );
    assert_eq!((l.throttle_min, l.throttle_max), (0.0, 1.0));
}

/// The F-16 file is the book's constants (Appendix A.1, A.4, A.5; the test
/// oracle `f16_reference::book`, in the book's units) converted exactly, and
/// its parameter array is the oracle's.
#[test]
fn the_f16_file_is_the_books_constants_in_si() {
    use flightgen_tests::f16_reference::{book, kernel_parameters, units};
    let file = F16Aircraft::from_toml_str(shipped::F16, "f16.toml").unwrap();
    let ft = units::METRES_PER_FOOT;
    let deg = f64::to_radians;
    let same = |name: &str, got: f64, want: f64| {
        assert!(
            (got - want).abs() <= 1e-15 * want.abs(),
            "{name}: file {got}, book {want}"
        )
    };
    for (name, got, want) in file
        .params()
        .iter()
        .zip(kernel_parameters(0.35))
        .enumerate()
        .map(|(i, (got, want))| (flightgen::layout::F16_PARAM_NAMES[i], *got, want))
    {
        same(name, got, want);
    }
    same(
        "engine",
        file.engine.angular_momentum,
        book::HX * units::KG_M2_PER_SLUG_FT2,
    );
    let l = &file.limits;
    for (name, got, want) in [
        ("alpha_min", l.alpha_min, deg(-10.0)),
        ("alpha_max", l.alpha_max, deg(45.0)),
        ("elevator_max", l.elevator_max, deg(25.0)),
        ("elevator_min", -l.elevator_min, deg(25.0)),
        ("aileron_max", l.aileron_max, deg(21.5)),
        ("aileron_min", -l.aileron_min, deg(21.5)),
        ("rudder_max", l.rudder_max, deg(30.0)),
        ("rudder_min", -l.rudder_min, deg(30.0)),
        ("elevator_rate_max", l.elevator_rate_max.unwrap(), deg(60.0)),
        ("aileron_rate_max", l.aileron_rate_max.unwrap(), deg(80.0)),
        ("rudder_rate_max", l.rudder_rate_max.unwrap(), deg(120.0)),
        ("speed", file.flight_condition.speed.unwrap(), 502.0 * ft),
    ] {
        same(name, got, want);
    }
    assert_eq!((l.throttle_min, l.throttle_max), (0.0, 1.0));
    // The library's English-units factors are the exact ones too.
    use flightgen::aircraft::english_units as e;
    same("slug", e::KILOGRAMS_PER_SLUG, units::KILOGRAMS_PER_SLUG);
    same("slug·ft²", e::KG_M2_PER_SLUG_FT2, units::KG_M2_PER_SLUG_FT2);
    same(
        "slug, by definition",
        e::KILOGRAMS_PER_SLUG,
        0.453_592_37 * 9.806_65 / 0.3048,
    );
}

/// `set_param` writes the field that `params()` reads, for every name.
#[test]
fn set_param_overrides_exactly_the_named_parameter() {
    let f16 = F16Aircraft::from_toml_str(shipped::F16, "f16.toml").unwrap();
    for (i, name) in flightgen::layout::F16_PARAM_NAMES.iter().enumerate() {
        let mut changed = f16.clone();
        changed.set_param(name, 1234.5).unwrap();
        let (before, after) = (f16.params(), changed.params());
        for j in 0..before.len() {
            assert_eq!(after[j], if j == i { 1234.5 } else { before[j] }, "{name}");
        }
    }
    assert!(f16.clone().set_param("xcgg", 0.3).is_none());
    let b747 = Aircraft::from_toml_str(shipped::B747, "b747.toml").unwrap();
    for (i, name) in flightgen::layout::AIRCRAFT_PARAM_NAMES.iter().enumerate() {
        let mut changed = b747.clone();
        changed.set_param(name, 1234.5).unwrap();
        let (before, after) = (b747.params(), changed.params());
        for j in 0..before.len() {
            assert_eq!(after[j], if j == i { 1234.5 } else { before[j] }, "{name}");
        }
    }
}

#[test]
fn english_units_errors_name_english_units() {
    let text = apply(
        shipped::B747_ETKIN_M08_40KFT_ENGLISH,
        &[Replace("iy = ", "iy = -3.31e7")],
    );
    let error = DerivativeTable::from_toml_str(&text, "english.toml").unwrap_err();
    assert_eq!(error.reason, Reason::NotPositive);
    assert_eq!(error.field.as_deref(), Some("longitudinal.iy"));
    assert!(error.fix.contains("slug·ft²"), "{error}");
}

#[test]
fn errors_from_files_on_disk_name_the_path() {
    let path = fixture("missing-mass-section.toml");
    let error = Aircraft::load(&path).unwrap_err();
    assert_eq!(error.reason, Reason::MissingField);
    assert_eq!(error.field.as_deref(), Some("mass"));
    assert_eq!(error.file, path.display().to_string());

    let path = fixture("bad-syntax.toml");
    let error = Model::load(&path).unwrap_err();
    assert_eq!(error.reason, Reason::Syntax);
    assert_eq!(error.line, Some(4));
    assert!(
        error
            .to_string()
            .starts_with(&format!("{}:4: ", path.display())),
        "{error}"
    );

    let path = fixture("does-not-exist.toml");
    let error = Aircraft::load(&path).unwrap_err();
    assert_eq!(error.reason, Reason::Unreadable);
    assert_eq!(error.field, None);
    assert!(error.problem.contains("cannot read the file"), "{error}");
}

#[test]
fn errors_caused_by_other_errors_return_them_as_source() {
    use std::error::Error;
    let error = Aircraft::load(fixture("does-not-exist.toml")).unwrap_err();
    let io = error
        .source()
        .and_then(|source| source.downcast_ref::<std::io::Error>())
        .expect("an unreadable file's error has the io::Error as its source");
    assert_eq!(io.kind(), std::io::ErrorKind::NotFound);

    let error = Model::load(fixture("bad-syntax.toml")).unwrap_err();
    let toml = error
        .source()
        .expect("a syntax error has the toml error as its source")
        .to_string();
    let message = error.problem.strip_prefix("not valid TOML: ").unwrap();
    assert!(toml.contains(message), "{toml} lacks {message}");

    // A broken rule is not caused by another error.
    let text = apply(shipped::B747, &[Replace("mass = ", "mass = 0.0")]);
    let error = Aircraft::from_toml_str(&text, "zero-mass.toml").unwrap_err();
    assert!(error.source().is_none(), "{error}");
}

/// A flat body (all mass in one plane) meets a triangle inequality with
/// equality, and its rounded sum can fall an ulp short: aircraft files,
/// scenario files and the typed rigid-body parameters share one rule, so
/// they accept and reject the same bodies.
#[test]
fn every_loader_applies_the_same_inertia_triangle_rule() {
    // Decimal Ix + Iy = Iz exactly, but the double sum is below Iz.
    let (ix, iy, iz) = (24642294.4_f64, 44185906.3_f64, 68828200.7_f64);
    assert!(ix + iy < iz);
    let aircraft = |iz: f64| {
        let text: String = shipped::B747
            .lines()
            .map(|line| match line.split_once(" = ") {
                Some(("ix", _)) => format!("ix = {ix}\n"),
                Some(("iy", _)) => format!("iy = {iy}\n"),
                Some(("iz", _)) => format!("iz = {iz}\n"),
                _ => format!("{line}\n"),
            })
            .collect();
        Aircraft::from_toml_str(&text, "flat.toml").map(drop)
    };
    let (small_ix, small_iy, small_iz) = (0.1_f64, 0.7_f64, 0.8_f64);
    assert!(small_ix + small_iy < small_iz);
    let scenario = |iz: f64| {
        let text = BODY.replace(
            "ix = 1.0, iy = 2.0, iz = 2.5",
            &format!("ix = {small_ix}, iy = {small_iy}, iz = {iz}"),
        );
        Scenario::from_toml_str(&text, "flat.toml", Path::new(".")).map(drop)
    };
    let typed = |iz: f64| RigidBodyParams::new(1.0, 9.81, small_ix, small_iy, iz, 0.0);

    assert_eq!(aircraft(iz), Ok(()));
    assert_eq!(scenario(small_iz), Ok(()));
    assert!(typed(small_iz).is_ok());
    // A part in 10¹² more is a real violation, for all three.
    let too_large = 1.0 + 1e-12;
    assert_eq!(
        aircraft(iz * too_large).unwrap_err().reason,
        Reason::InertiaTriangle
    );
    assert_eq!(
        scenario(small_iz * too_large).unwrap_err().reason,
        Reason::InertiaTriangle
    );
    assert_eq!(
        typed(small_iz * too_large),
        Err(ParamsError::TriangleInequality)
    );
}

/// The shipped 747's text without the lines of the given `[aero]` keys.
fn b747_without(keys: &[&str]) -> String {
    shipped::B747
        .lines()
        .filter(|line| {
            !keys
                .iter()
                .any(|key| line.split('=').next().map(str::trim) == Some(key))
        })
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn a_file_without_mach_terms_is_one_with_zero_mach_terms_and_says_so() {
    const MACH: [&str; 4] = ["mach_ref", "c_lift_mach", "c_drag_mach", "c_m_mach"];
    let low_speed = Aircraft::from_toml_str(&b747_without(&MACH), "low.toml").unwrap();
    let mut zeroed = Aircraft::from_toml_str(shipped::B747, "b747").unwrap();
    for name in MACH {
        zeroed.set_param(name, 0.0).unwrap();
    }
    assert_eq!(low_speed.params(), zeroed.params());
    let [note] = low_speed.notes() else {
        panic!("one note expected: {:?}", low_speed.notes());
    };
    assert!(
        note.contains("low.toml") && MACH.iter().all(|name| note.contains(name)),
        "{note}"
    );
    assert!(zeroed.notes().is_empty());
}

#[test]
fn a_mach_derivative_without_its_reference_mach_is_refused() {
    let error = Aircraft::from_toml_str(&b747_without(&["mach_ref"]), "no-ref.toml").unwrap_err();
    assert_eq!(error.field.as_deref(), Some("aero.mach_ref"));
    assert_eq!(error.reason, Reason::MissingField);
    // Every other coefficient stays required.
    let error = Aircraft::from_toml_str(&b747_without(&["c_lift_0"]), "no-cl0.toml").unwrap_err();
    assert_eq!(error.field.as_deref(), Some("aero.c_lift_0"));
}

/// A file that breaks several physical rules reports every one at once, in
/// the file's order, each with its field and line; a value that is not
/// finite stops the reading first (every rule after it would repeat it).
#[test]
fn every_broken_rule_of_a_file_is_reported_at_once() {
    let text = apply(
        shipped::B747,
        &[
            Replace("mass = ", "mass = -1.0"),
            Replace("s_ref = ", "s_ref = 0.0"),
            Replace("elevator_min = ", "elevator_min = 0.5"),
        ],
    );
    let error = Aircraft::from_toml_str(&text, "three.toml").unwrap_err();
    let fields: Vec<Option<&str>> = std::iter::once(&error)
        .chain(error.further())
        .map(|e| e.field.as_deref())
        .collect();
    assert_eq!(
        fields,
        [
            Some("mass.mass"),
            Some("geometry.s_ref"),
            Some("limits.elevator_min")
        ]
    );
    assert!(error
        .further()
        .iter()
        .all(|e| e.line.is_some() && e.further().is_empty()));
    let message = error.to_string();
    assert_eq!(
        message.matches("\n  also: three.toml:").count(),
        2,
        "{message}"
    );
    // Alone, each is the error it always was.
    let one = apply(shipped::B747, &[Replace("s_ref = ", "s_ref = 0.0")]);
    let alone = Aircraft::from_toml_str(&one, "three.toml").unwrap_err();
    assert_eq!(alone, error.further()[0]);
    // A NaN stops the reading: the rules after it are not reported.
    let nan = apply(&text, &[Replace("c_m_q = ", "c_m_q = nan")]);
    let error = Aircraft::from_toml_str(&nan, "nan.toml").unwrap_err();
    assert_eq!(error.field.as_deref(), Some("aero.c_m_q"));
    assert!(error.further().is_empty());
}
