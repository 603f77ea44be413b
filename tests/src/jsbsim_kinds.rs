//! The imported JSBSim aircraft that are vehicle kinds of this repository:
//! those with check data, `tests/data/jsbsim/<slug>-trims.toml`, which
//! `scripts/import-jsbsim --register` writes beside the kind's aircraft file
//! `core/aircraft/jsbsim-<slug>.toml` (docs/jsbsim.md, "As a vehicle").

use std::path::PathBuf;

use crate::repo_root;

/// One registered JSBSim kind.
#[derive(Debug, PartialEq, Eq, PartialOrd, Ord)]
pub struct JsbsimKind {
    /// The aircraft's slug: `737` for `jsbsim-737`.
    pub slug: String,
    /// JSBSim's own trims of it, `tests/data/jsbsim/<slug>-trims.toml`.
    pub trims: PathBuf,
    /// Its aircraft file, `core/aircraft/jsbsim-<slug>.toml`.
    pub aircraft: PathBuf,
}

/// Every registered JSBSim kind, by slug.
pub fn registered() -> Vec<JsbsimKind> {
    let data = repo_root().join("tests/data/jsbsim");
    let mut found: Vec<JsbsimKind> = std::fs::read_dir(&data)
        .unwrap_or_else(|e| panic!("{}: {e}", data.display()))
        .map(|entry| entry.unwrap().path())
        .filter_map(|trims| {
            let slug = trims
                .file_name()?
                .to_str()?
                .strip_suffix("-trims.toml")?
                .to_owned();
            let aircraft = repo_root().join(format!("core/aircraft/jsbsim-{slug}.toml"));
            Some(JsbsimKind {
                slug,
                trims,
                aircraft,
            })
        })
        .collect();
    found.sort();
    found
}
