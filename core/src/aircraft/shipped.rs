//! The aircraft files shipped with flightgen (`core/aircraft/`), compiled in so
//! they are available without a path. Parse them with
//! [`Aircraft::from_toml_str`](super::Aircraft::from_toml_str) or
//! [`DerivativeTable::from_toml_str`](crate::derivatives::DerivativeTable::from_toml_str)
//! or [`F16Aircraft::from_toml_str`](super::F16Aircraft::from_toml_str)
//! or [`NescF16Aircraft::from_toml_str`](super::NescF16Aircraft::from_toml_str).

/// Boeing 747, coefficient form, Caughey/Heffley & Jewell condition 9
/// (M 0.8 at 40,000 ft): `core/aircraft/b747.toml`.
pub const B747: &str = include_str!("../../aircraft/b747.toml");

/// Boeing 747 derivative table, Etkin & Reid, M 0.8 at 40,000 ft, SI units:
/// `core/aircraft/b747-etkin-m08-40kft.toml`.
pub const B747_ETKIN_M08_40KFT: &str = include_str!("../../aircraft/b747-etkin-m08-40kft.toml");

/// The same Etkin & Reid longitudinal example in English units:
/// `core/aircraft/b747-etkin-m08-40kft-english.toml`.
pub const B747_ETKIN_M08_40KFT_ENGLISH: &str =
    include_str!("../../aircraft/b747-etkin-m08-40kft-english.toml");

/// The Stevens & Lewis F-16 (`kind = "f16"`): `core/aircraft/f16.toml`.
pub const F16: &str = include_str!("../../aircraft/f16.toml");

/// The NESC F-16 (`kind = "nesc-f16"`): `core/aircraft/nesc-f16.toml`.
pub const NESC_F16: &str = include_str!("../../aircraft/nesc-f16.toml");

/// Every shipped file by name: its file name without `.toml`, as a scenario's
/// `vehicle.aircraft` may give it (`aircraft = "b747"`), and its text.
pub const FILES: [(&str, &str); 5] = [
    ("b747", B747),
    ("b747-etkin-m08-40kft", B747_ETKIN_M08_40KFT),
    ("b747-etkin-m08-40kft-english", B747_ETKIN_M08_40KFT_ENGLISH),
    ("f16", F16),
    ("nesc-f16", NESC_F16),
];

/// The text of the shipped file called `name` (see [`FILES`]).
pub fn named(name: &str) -> Option<&'static str> {
    FILES
        .iter()
        .find(|(file, _)| *file == name)
        .map(|(_, text)| *text)
}
