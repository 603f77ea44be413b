//! The table of bad model files: each case is an edit of a shipped file and
//! the error it must get. Checked against the library by
//! `tests/tests/aircraft_files.rs` (reason, file, field, line, problem, fix)
//! and against the real binary by `cli/tests/bad_files.rs` (exit code 2, the
//! same message on stderr, no panic).

use flightgen::aircraft::Reason;

/// How a bad file is made from a good one.
pub enum Edit {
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
pub enum Line {
    /// The (1-based) line of the first line starting with this prefix in the
    /// edited file.
    At(&'static str),
    /// No line (the problem is not at one place).
    None,
}

/// One bad file and the error it must get.
pub struct BadFile {
    /// What is wrong, in a few words; unique within its table.
    pub name: &'static str,
    /// How the bad file is made from the good one.
    pub edits: &'static [Edit],
    /// The reason the error must give.
    pub reason: Reason,
    /// The field path the error must name.
    pub field: Option<&'static str>,
    /// Where the error must point.
    pub line: Line,
    /// A phrase the problem must contain.
    pub problem: &'static str,
    /// A phrase the fix must contain.
    pub fix: &'static str,
}

/// `base` with `edits` applied, in order.
pub fn apply(base: &str, edits: &[Edit]) -> String {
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

/// The 1-based line of the first line of `text` starting with `prefix`.
pub fn line_of(text: &str, prefix: &str) -> u32 {
    let index = text.lines().position(|l| l.starts_with(prefix)).unwrap();
    u32::try_from(index).unwrap() + 1
}

use Edit::{Delete, DeleteBlock, InsertAfter, Replace};

/// Edits of the shipped 747 coefficient file.
pub const BAD_AIRCRAFT_FILES: &[BadFile] = &[
    BadFile {
        name: "syntax error",
        edits: &[Replace("ix = ", "ix = 2.4e7 2.5e7")],
        reason: Reason::Syntax,
        field: None,
        line: Line::At("ix = "),
        problem: "not valid TOML",
        fix: "TOML syntax",
    },
    BadFile {
        name: "missing field",
        edits: &[Delete("ixz = ")],
        reason: Reason::MissingField,
        field: Some("mass.ixz"),
        line: Line::At("[mass]"),
        problem: "required field `ixz` is missing from [mass]",
        fix: "add `ixz` to [mass]",
    },
    BadFile {
        name: "missing section",
        edits: &[DeleteBlock("[thrust]", "[aero]")],
        reason: Reason::MissingField,
        field: Some("thrust"),
        line: Line::None,
        problem: "required section `[thrust]` is missing",
        fix: "add a `[thrust]` table",
    },
    BadFile {
        name: "unknown field (misspelt)",
        edits: &[Replace("ixz = ", "ixx = 1315143.409851")],
        reason: Reason::UnknownField,
        field: Some("mass.ixx"),
        line: Line::At("ixx = "),
        problem: "unknown field `ixx` in [mass]",
        fix: "`ixz`",
    },
    BadFile {
        name: "unknown top-level field",
        edits: &[InsertAfter("g = ", "mach_number = 0.8")],
        reason: Reason::UnknownField,
        field: Some("mach_number"),
        line: Line::At("mach_number"),
        problem: "unknown field `mach_number` in the top level",
        fix: "check the spelling",
    },
    BadFile {
        name: "number written as a string",
        edits: &[Replace("iy = ", "iy = \"4.4877e7\"")],
        reason: Reason::WrongType,
        field: Some("mass.iy"),
        line: Line::At("iy = "),
        problem: "invalid type: string",
        fix: "without quotes",
    },
    BadFile {
        name: "missing kind",
        edits: &[Delete("kind = ")],
        reason: Reason::MissingField,
        field: Some("kind"),
        line: Line::None,
        problem: "`kind` is missing",
        fix: "kind = \"coefficients\"",
    },
    BadFile {
        name: "unknown kind",
        edits: &[Replace("kind = ", "kind = \"aircraft\"")],
        reason: Reason::InvalidValue,
        field: Some("kind"),
        line: Line::At("kind = "),
        problem: "`aircraft` is not a kind of model file",
        fix: "kind = \"derivatives\"",
    },
    BadFile {
        name: "derivative table given to the aircraft loader",
        edits: &[Replace("kind = ", "kind = \"derivatives\"")],
        reason: Reason::WrongFileKind,
        field: Some("kind"),
        line: Line::At("kind = "),
        problem: "(`kind = \"derivatives\"`), but a `coefficients` file was expected",
        fix: "DerivativeTable::load",
    },
    BadFile {
        name: "NaN",
        edits: &[Replace("c_m_q = ", "c_m_q = nan")],
        reason: Reason::NotFinite,
        field: Some("aero.c_m_q"),
        line: Line::At("c_m_q = "),
        problem: "NaN",
        fix: "finite number",
    },
    BadFile {
        name: "infinity",
        edits: &[Replace("max_sea_level = ", "max_sea_level = inf")],
        reason: Reason::NotFinite,
        field: Some("thrust.max_sea_level"),
        line: Line::At("max_sea_level = "),
        problem: "inf",
        fix: "finite number",
    },
    BadFile {
        name: "negative mass",
        edits: &[Replace("mass = ", "mass = -288773.2")],
        reason: Reason::NotPositive,
        field: Some("mass.mass"),
        line: Line::At("mass = "),
        problem: "must be greater than zero, but is -288773.2",
        fix: "positive value in kg",
    },
    BadFile {
        name: "zero moment of inertia",
        edits: &[Replace("ix = ", "ix = 0.0")],
        reason: Reason::NotPositive,
        field: Some("mass.ix"),
        line: Line::At("ix = "),
        problem: "must be greater than zero, but is 0",
        fix: "kg·m²",
    },
    BadFile {
        name: "inertia triangle inequality",
        edits: &[Replace("iz = ", "iz = 8.0e7")],
        reason: Reason::InertiaTriangle,
        field: Some("mass.iz"),
        line: Line::At("iz = "),
        problem: "Iz = 80000000 exceeds Ix + Iy",
        fix: "mistyped",
    },
    BadFile {
        name: "product of inertia too large",
        edits: &[Replace("ixz = ", "ixz = 5.0e7")],
        reason: Reason::InertiaProduct,
        field: Some("mass.ixz"),
        line: Line::At("ixz = "),
        problem: "is not below Ix·Iz",
        fix: "check Ixz",
    },
    BadFile {
        name: "zero wing area",
        edits: &[Replace("s_ref = ", "s_ref = 0.0")],
        reason: Reason::NotPositive,
        field: Some("geometry.s_ref"),
        line: Line::At("s_ref = "),
        problem: "greater than zero",
        fix: "m²",
    },
    BadFile {
        name: "zero gravity",
        edits: &[Replace("g = ", "g = 0.0")],
        reason: Reason::NotPositive,
        field: Some("g"),
        line: Line::At("g = "),
        problem: "greater than zero",
        fix: "m/s²",
    },
    BadFile {
        name: "negative thrust",
        edits: &[Replace("max_sea_level = ", "max_sea_level = -888000.0")],
        reason: Reason::Negative,
        field: Some("thrust.max_sea_level"),
        line: Line::At("max_sea_level = "),
        problem: "must not be negative",
        fix: "zero or more, in N",
    },
    BadFile {
        name: "negative induced-drag factor",
        edits: &[Replace("c_drag_k = ", "c_drag_k = -0.065")],
        reason: Reason::Negative,
        field: Some("aero.c_drag_k"),
        line: Line::At("c_drag_k = "),
        problem: "must not be negative",
        fix: "zero or more",
    },
    BadFile {
        name: "elevator limits inverted",
        edits: &[Replace("elevator_min = ", "elevator_min = 0.5")],
        reason: Reason::LimitsInverted,
        field: Some("limits.elevator_min"),
        line: Line::At("elevator_min = "),
        problem: "lower limit 0.5 is not below the upper limit `limits.elevator_max`",
        fix: "swap them",
    },
    BadFile {
        name: "equal rudder limits",
        edits: &[Replace("rudder_min = ", "rudder_min = 0.5235987755982988")],
        reason: Reason::LimitsInverted,
        field: Some("limits.rudder_min"),
        line: Line::At("rudder_min = "),
        problem: "is not below the upper limit `limits.rudder_max`",
        fix: "smaller than `limits.rudder_max`",
    },
    BadFile {
        name: "speed limits inverted",
        edits: &[Replace("speed_min = ", "speed_min = 400.0")],
        reason: Reason::LimitsInverted,
        field: Some("limits.speed_min"),
        line: Line::At("speed_min = "),
        problem: "lower limit 400",
        fix: "smaller than `limits.speed_max`",
    },
    BadFile {
        name: "throttle above one",
        edits: &[Replace("throttle_max = ", "throttle_max = 1.5")],
        reason: Reason::ThrottleOutOfRange,
        field: Some("limits.throttle_max"),
        line: Line::At("throttle_max = "),
        problem: "throttle 1.5 is outside 0…1",
        fix: "between 0 and 1",
    },
    BadFile {
        name: "negative throttle",
        edits: &[Replace("throttle_min = ", "throttle_min = -0.1")],
        reason: Reason::ThrottleOutOfRange,
        field: Some("limits.throttle_min"),
        line: Line::At("throttle_min = "),
        problem: "throttle -0.1 is outside 0…1",
        fix: "between 0 and 1",
    },
    BadFile {
        name: "angle in degrees",
        edits: &[Replace("alpha_max = ", "alpha_max = 20.0")],
        reason: Reason::AngleLooksLikeDegrees,
        field: Some("limits.alpha_max"),
        line: Line::At("alpha_max = "),
        problem: "looks like degrees",
        fix: "0.349066 rad",
    },
    BadFile {
        name: "speed and Mach both given",
        edits: &[InsertAfter("mach = ", "speed = 236.0")],
        reason: Reason::ExactlyOneOf,
        field: Some("flight_condition.mach"),
        line: Line::At("mach = "),
        problem: "both `speed` and `mach`",
        fix: "delete the other",
    },
    BadFile {
        name: "neither speed nor Mach",
        edits: &[Delete("mach = ")],
        reason: Reason::ExactlyOneOf,
        field: Some("flight_condition.speed"),
        line: Line::At("[flight_condition]"),
        problem: "neither `speed` nor `mach`",
        fix: "add `speed = ",
    },
    BadFile {
        name: "flight condition outside the speed limits",
        edits: &[Replace("speed_max = ", "speed_max = 200.0")],
        reason: Reason::OutsideLimits,
        field: Some("flight_condition.mach"),
        line: Line::At("mach = "),
        problem: "outside limits.speed_min…speed_max (60…200 m/s)",
        fix: "widen the limits",
    },
    // Added for issue 6 (robustness): the remaining syntax errors, wrong
    // types, zero and negative values and non-finite numbers users make.
    BadFile {
        name: "unterminated string",
        edits: &[Replace("name = ", "name = \"Boeing 747")],
        reason: Reason::Syntax,
        field: None,
        line: Line::At("name = "),
        problem: "not valid TOML",
        fix: "TOML syntax",
    },
    BadFile {
        name: "unclosed table header",
        edits: &[Replace("[geometry]", "[geometry")],
        reason: Reason::Syntax,
        field: None,
        line: Line::At("[geometry"),
        problem: "not valid TOML",
        fix: "TOML syntax",
    },
    BadFile {
        name: "duplicate key",
        edits: &[InsertAfter("ix = ", "ix = 2.5e7")],
        reason: Reason::Syntax,
        field: None,
        line: Line::At("ix = 2.5e7"),
        problem: "duplicate key",
        fix: "TOML syntax",
    },
    BadFile {
        name: "duplicate section",
        edits: &[InsertAfter("speed_max = ", "[mass] # again")],
        reason: Reason::Syntax,
        field: None,
        line: Line::At("[mass] # again"),
        problem: "duplicate key",
        fix: "TOML syntax",
    },
    BadFile {
        name: "decimal comma",
        edits: &[Replace("g = ", "g = 9,80665")],
        reason: Reason::Syntax,
        field: None,
        line: Line::At("g = "),
        problem: "not valid TOML",
        fix: "TOML syntax",
    },
    BadFile {
        name: "boolean for a number",
        edits: &[Replace("c_bar = ", "c_bar = true")],
        reason: Reason::WrongType,
        field: Some("geometry.c_bar"),
        line: Line::At("c_bar = "),
        problem: "invalid type: boolean",
        fix: "a single number without quotes",
    },
    BadFile {
        name: "array for a number",
        edits: &[Replace("c_m_alpha = ", "c_m_alpha = [-1.033]")],
        reason: Reason::WrongType,
        field: Some("aero.c_m_alpha"),
        line: Line::At("c_m_alpha = "),
        problem: "invalid type: sequence",
        fix: "a single number without quotes",
    },
    BadFile {
        name: "number for the name",
        edits: &[Replace("name = ", "name = 747")],
        reason: Reason::WrongType,
        field: Some("name"),
        line: Line::At("name = "),
        problem: "invalid type: integer",
        fix: "write text in quotes (e.g. `name = \"text\"`)",
    },
    BadFile {
        name: "number for a section",
        edits: &[
            DeleteBlock("[thrust]", "[aero]"),
            InsertAfter("g = ", "thrust = 888000.0"),
        ],
        reason: Reason::WrongType,
        field: Some("thrust"),
        line: Line::At("thrust = "),
        problem: "invalid type: floating point",
        fix: "`thrust` is a section: write it as a `[thrust]` header",
    },
    BadFile {
        name: "zero mass",
        edits: &[Replace("mass = ", "mass = 0.0")],
        reason: Reason::NotPositive,
        field: Some("mass.mass"),
        line: Line::At("mass = "),
        problem: "must be greater than zero, but is 0",
        fix: "positive value in kg",
    },
    BadFile {
        name: "negative moment of inertia",
        edits: &[Replace("iy = ", "iy = -44877574.08873")],
        reason: Reason::NotPositive,
        field: Some("mass.iy"),
        line: Line::At("iy = "),
        problem: "must be greater than zero, but is -44877574.08873",
        fix: "kg·m²",
    },
    BadFile {
        name: "negative infinity",
        edits: &[Replace("c_lift_alpha = ", "c_lift_alpha = -inf")],
        reason: Reason::NotFinite,
        field: Some("aero.c_lift_alpha"),
        line: Line::At("c_lift_alpha = "),
        problem: "-inf",
        fix: "finite number",
    },
    BadFile {
        name: "NaN in the flight condition",
        edits: &[Replace("altitude = ", "altitude = nan")],
        reason: Reason::NotFinite,
        field: Some("flight_condition.altitude"),
        line: Line::At("altitude = "),
        problem: "NaN",
        fix: "finite number",
    },
    BadFile {
        name: "alpha limits inverted",
        edits: &[Replace("alpha_max = ", "alpha_max = -0.2")],
        reason: Reason::LimitsInverted,
        field: Some("limits.alpha_min"),
        line: Line::At("alpha_min = "),
        problem: "is not below the upper limit `limits.alpha_max`",
        fix: "swap them",
    },
    BadFile {
        name: "unknown section",
        edits: &[InsertAfter("speed_max = ", "[engines]")],
        reason: Reason::UnknownField,
        field: Some("engines"),
        line: Line::At("[engines]"),
        problem: "unknown field `engines`",
        fix: "check the spelling",
    },
    BadFile {
        name: "unknown vehicle kind",
        edits: &[Replace("kind = ", "kind = \"rocket\"")],
        reason: Reason::InvalidValue,
        field: Some("kind"),
        line: Line::At("kind = "),
        problem: "`rocket` is not a kind of model file",
        fix: "kind = \"coefficients\"",
    },
    BadFile {
        name: "comments only",
        edits: &[
            DeleteBlock("kind = ", "[flight_condition]"),
            DeleteBlock("[flight_condition]", "gamma = "),
            Delete("gamma = "),
        ],
        reason: Reason::MissingField,
        field: Some("kind"),
        line: Line::None,
        problem: "`kind` is missing",
        fix: "kind = \"coefficients\"",
    },
];

/// Edits of the shipped Etkin & Reid 747 derivative table (SI units).
pub const BAD_DERIVATIVE_FILES: &[BadFile] = &[
    BadFile {
        name: "unknown unit system",
        edits: &[Replace("units = ", "units = \"metric\"")],
        reason: Reason::InvalidValue,
        field: Some("units"),
        line: Line::At("units = "),
        problem: "`metric` is not an allowed value",
        fix: "`si` or `english`",
    },
    BadFile {
        name: "mass and weight both given",
        edits: &[InsertAfter("weight = ", "mass = 288660.0")],
        reason: Reason::ExactlyOneOf,
        field: Some("flight_condition.weight"),
        line: Line::At("weight = "),
        problem: "both `mass` and `weight`",
        fix: "mass = weight / g",
    },
    BadFile {
        name: "m minus Zwdot not positive",
        edits: &[Replace("z_w_dot = ", "z_w_dot = 3.0e5")],
        reason: Reason::Singular,
        field: Some("longitudinal.z_w_dot"),
        line: Line::At("z_w_dot = "),
        problem: "m − Zẇ",
        fix: "N·s²/m",
    },
    BadFile {
        name: "stability-axis product of inertia too large",
        edits: &[Replace("ixz = ", "ixz = -0.5e8")],
        reason: Reason::InertiaProduct,
        field: Some("lateral.ixz"),
        line: Line::At("ixz = "),
        problem: "is not below Ix·Iz",
        fix: "check Ixz",
    },
    BadFile {
        name: "missing lateral derivative",
        edits: &[Delete("n_r = ")],
        reason: Reason::MissingField,
        field: Some("lateral.n_r"),
        line: Line::At("[lateral]"),
        problem: "`n_r` is missing from [lateral]",
        fix: "add `n_r` to [lateral]",
    },
    BadFile {
        name: "lateral controls without lateral table",
        edits: &[DeleteBlock("[lateral]", "[lateral_controls]")],
        reason: Reason::MissingField,
        field: Some("lateral_controls"),
        line: Line::At("[lateral_controls]"),
        problem: "[lateral_controls] is given but [lateral] is not",
        fix: "add a [lateral] section",
    },
    BadFile {
        name: "negative speed",
        edits: &[Replace("u0 = ", "u0 = -235.9")],
        reason: Reason::NotPositive,
        field: Some("flight_condition.u0"),
        line: Line::At("u0 = "),
        problem: "greater than zero",
        fix: "m/s",
    },
    BadFile {
        name: "coefficient file given to the derivative loader",
        edits: &[Replace("kind = ", "kind = \"coefficients\"")],
        reason: Reason::WrongFileKind,
        field: Some("kind"),
        line: Line::At("kind = "),
        problem: "a `derivatives` file was expected",
        fix: "Aircraft::load",
    },
];

/// Edits of the shipped F-16 file (`kind = "f16"`).
pub const BAD_F16_FILES: &[BadFile] = &[
    BadFile {
        name: "f16 missing moments section",
        edits: &[DeleteBlock("[moments]", "[engine]")],
        reason: Reason::MissingField,
        field: Some("moments"),
        line: Line::None,
        problem: "required section `[moments]` is missing",
        fix: "add a `[moments]` table",
    },
    BadFile {
        name: "f16 misspelt centre of mass",
        edits: &[Replace("xcg = ", "xcgg = 0.35")],
        reason: Reason::UnknownField,
        field: Some("moments.xcgg"),
        line: Line::At("xcgg = "),
        problem: "unknown field `xcgg` in [moments]",
        fix: "`xcg`",
    },
    BadFile {
        name: "f16 centre of mass NaN",
        edits: &[Replace("xcg = ", "xcg = nan")],
        reason: Reason::NotFinite,
        field: Some("moments.xcg"),
        line: Line::At("xcg = "),
        problem: "NaN",
        fix: "finite number",
    },
    BadFile {
        name: "f16 negative mass",
        edits: &[Replace("mass = ", "mass = -9295.5")],
        reason: Reason::NotPositive,
        field: Some("mass.mass"),
        line: Line::At("mass = "),
        problem: "must be greater than zero, but is -9295.5",
        fix: "positive value in kg",
    },
    BadFile {
        name: "f16 alpha in degrees",
        edits: &[Replace("alpha_max = ", "alpha_max = 45.0")],
        reason: Reason::AngleLooksLikeDegrees,
        field: Some("limits.alpha_max"),
        line: Line::At("alpha_max = "),
        problem: "looks like degrees",
        fix: "0.785398 rad",
    },
    BadFile {
        name: "f16 aileron limits inverted",
        edits: &[Replace("aileron_min = ", "aileron_min = 0.5")],
        reason: Reason::LimitsInverted,
        field: Some("limits.aileron_min"),
        line: Line::At("aileron_min = "),
        problem: "lower limit 0.5 is not below the upper limit `limits.aileron_max`",
        fix: "swap them",
    },
    BadFile {
        name: "f16 negative rate limit",
        edits: &[Replace("elevator_rate_max = ", "elevator_rate_max = -1.0")],
        reason: Reason::NotPositive,
        field: Some("limits.elevator_rate_max"),
        line: Line::At("elevator_rate_max = "),
        problem: "must be greater than zero, but is -1",
        fix: "rad/s",
    },
    BadFile {
        name: "f16 engine momentum as a string",
        edits: &[Replace(
            "angular_momentum = ",
            "angular_momentum = \"160 slug ft2/s\"",
        )],
        reason: Reason::WrongType,
        field: Some("engine.angular_momentum"),
        line: Line::At("angular_momentum = "),
        problem: "string",
        fix: "number",
    },
];

/// Edits of the shipped NESC F-16 file.
pub const BAD_NESC_F16_FILES: &[BadFile] = &[
    BadFile {
        name: "nesc-f16 another model",
        edits: &[Replace("model = ", "model = \"derive/daveml/brick\"")],
        reason: Reason::InvalidValue,
        field: Some("model"),
        line: Line::At("model = "),
        problem: "not the model the nesc_f16_* kernels were generated from",
        fix: "model = \"derive/daveml/nesc-f16\"",
    },
    BadFile {
        name: "nesc-f16 missing model",
        edits: &[Delete("model = ")],
        reason: Reason::MissingField,
        field: Some("model"),
        line: Line::None,
        problem: "required field `model` is missing from the top level",
        fix: "add `model",
    },
    BadFile {
        name: "nesc-f16 centre of mass as a fraction",
        edits: &[Replace("cg_pct_mac = ", "cg_pct_mac = 0.25")],
        reason: Reason::InvalidValue,
        field: Some("mass.cg_pct_mac"),
        line: Line::At("cg_pct_mac = "),
        problem: "0.25 % MAC is outside 1…100 %",
        fix: "looks like a fraction of the chord: write 25",
    },
    BadFile {
        name: "nesc-f16 the Stevens & Lewis centre of mass field",
        edits: &[Replace("cg_pct_mac = ", "xcg = 0.25")],
        reason: Reason::UnknownField,
        field: Some("mass.xcg"),
        line: Line::At("xcg = "),
        problem: "unknown field `xcg` in [mass]",
        fix: "`cg_pct_mac`",
    },
    BadFile {
        name: "nesc-f16 negative mass",
        edits: &[Replace("mass = ", "mass = -9298.6")],
        reason: Reason::NotPositive,
        field: Some("mass.mass"),
        line: Line::At("mass = "),
        problem: "must be greater than zero, but is -9298.6",
        fix: "positive value in kg",
    },
    BadFile {
        name: "nesc-f16 elevator in degrees",
        edits: &[Replace("elevator_max = ", "elevator_max = 25.0")],
        reason: Reason::AngleLooksLikeDegrees,
        field: Some("limits.elevator_max"),
        line: Line::At("elevator_max = "),
        problem: "looks like degrees",
        fix: "0.436332 rad",
    },
    BadFile {
        name: "nesc-f16 gravity NaN",
        edits: &[Replace("g = ", "g = nan")],
        reason: Reason::NotFinite,
        field: Some("g"),
        line: Line::At("g = "),
        problem: "NaN",
        fix: "finite number",
    },
    BadFile {
        name: "nesc-f16 missing flight condition speed",
        edits: &[Delete("speed = ")],
        reason: Reason::ExactlyOneOf,
        field: Some("flight_condition.speed"),
        line: Line::At("[flight_condition]"),
        problem: "neither `speed` nor `mach`",
        fix: "add `speed = ",
    },
];
