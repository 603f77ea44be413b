//! The DAVE-ML trainer (`derive/daveml/trainer/`, `core/aircraft/trainer.toml`):
//! the fixture of a vehicle kind that is data alone (ARCHITECTURE.md
//! "Vehicles"). Its entry in derive/vehicles.toml names the folder; every
//! kernel, the registry entry and the layout rules are generated. This
//! file checks that
//!
//! - no hand-written source of the library, the command line, codegen or
//!   derive names it (what the capability matrix, cli/tests/capabilities.rs,
//!   then runs it through is the generic path);
//! - its flat-Earth state derivative equals a hand-written composition of
//!   its own files' kernels (each checked against the files' check data,
//!   tests/tests/daveml_check_trainer.rs) with the rigid-body and atmosphere
//!   references: wind-axis lift and drag, body side force, moments about
//!   the centre of mass, the thrust of prop.dml, the inertia of
//!   inertia.dml, the mass and g of the kernel's parameters.
//!
//! The kernels' Jacobians are checked against finite differences with every
//! other kernel's (tests/tests/registry_jacobians.rs).

use std::path::Path;

use flightgen::aircraft::DavemlModel;
use flightgen::generated::{trainer_aero, trainer_inertia, trainer_prop, trainer_xdot};
use flightgen::layout::index_of;
use flightgen_tests::compare::{assert_close, vector_label};
use flightgen_tests::reference::atmosphere::standard_atmosphere;
use flightgen_tests::reference::rigid_body::state_derivative_full_tensor;
use flightgen_tests::repo_root;

/// The hand-written trees that may not name the fixture.
const HAND_WRITTEN: [&str; 4] = [
    "core/src",
    "cli/src",
    "codegen/src",
    "derive/flightgen_derive",
];

fn hand_written_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            hand_written_files(&path, out);
        } else if matches!(path.extension().and_then(|e| e.to_str()), Some("rs" | "py")) {
            let text = std::fs::read_to_string(&path).unwrap();
            if !text.lines().next().unwrap_or("").contains("@generated") {
                out.push(path);
            }
        }
    }
}

#[test]
fn no_hand_written_source_names_the_trainer() {
    let mut files = Vec::new();
    for dir in HAND_WRITTEN {
        hand_written_files(&repo_root().join(dir), &mut files);
    }
    assert!(files.len() > 50, "found only {} sources", files.len());
    let naming: Vec<String> = files
        .iter()
        .filter(|path| {
            std::fs::read_to_string(path)
                .unwrap()
                .to_lowercase()
                .contains("trainer")
        })
        .map(|path| path.display().to_string())
        .collect();
    assert!(
        naming.is_empty(),
        "hand-written sources name the trainer: {naming:?}"
    );
}

/// Output `name` of a DAVE-ML kernel, by its labels.
fn output(labels: &[&str], y: &[f64], name: &str) -> f64 {
    y[labels
        .iter()
        .position(|l| *l == name)
        .unwrap_or_else(|| panic!("no output {name}"))]
}

/// The reference force (N) and moment about the centre of mass (N·m) at the
/// air data `air` (u_a, v_a, w_a m/s, p, q, r rad/s, h m, ρ kg/m³, a m/s),
/// controls `u` (elevator, aileron, rudder, throttle) and zero-lift drag `cd0`.
fn force_moment(air: &[f64; 9], u: &[f64; 4], cd0: f64) -> [f64; 6] {
    let (vel, rates, density) = ([air[0], air[1], air[2]], [air[3], air[4], air[5]], air[7]);
    let speed = (vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]).sqrt();
    let (alpha, beta) = (vel[2].atan2(vel[0]), (vel[1] / speed).asin());
    let mut y = [0.0; trainer_aero::Y_NNZ];
    let aero_in = [
        speed, alpha, beta, rates[0], rates[1], rates[2], u[0], u[1], u[2],
    ];
    trainer_aero::trainer_aero(&aero_in, &mut y);
    let a = |name| output(&trainer_aero::Y_ROW_LABELS, &y, name);
    // CD = CD0 + k CL²: the file's CD0 (the model's default) replaced by the parameter's.
    let file_cd0 = <flightgen::vehicle::registry::TrainerModel as DavemlModel>::DEFAULTS[0];
    let cd = a("totalCoefficientOfDrag") - file_cd0 + cd0;
    let qbar_s = 0.5 * density * speed * speed * a("referenceWingArea");
    let lift = qbar_s * a("totalCoefficientOfLift");
    let mut force = [
        -qbar_s * cd * vel[0] / speed + lift * alpha.sin(),
        -qbar_s * cd * vel[1] / speed + qbar_s * a("aeroBodyForceCoefficient_Y"),
        -qbar_s * cd * vel[2] / speed - lift * alpha.cos(),
    ];
    let mut moment = [
        qbar_s * a("referenceWingSpan") * a("aeroBodyMomentCoefficient_Roll"),
        qbar_s * a("referenceWingChord") * a("aeroBodyMomentCoefficient_Pitch"),
        qbar_s * a("referenceWingSpan") * a("aeroBodyMomentCoefficient_Yaw"),
    ];
    let mut thrust = [0.0; trainer_prop::Y_NNZ];
    trainer_prop::trainer_prop(&[u[3], density], &mut thrust);
    let t = |name: &str| output(&trainer_prop::Y_ROW_LABELS, &thrust, name);
    for (i, axis) in ["X", "Y", "Z"].into_iter().enumerate() {
        force[i] += t(&format!("thrustBodyForce_{axis}"));
    }
    for (i, axis) in ["Roll", "Pitch", "Yaw"].into_iter().enumerate() {
        moment[i] += t(&format!("thrustBodyMoment_{axis}"));
    }
    // M_cm = M_mrc − r × F, r the centre of mass from the moment reference.
    let m = mass_properties();
    let r = [
        m("bodyPositionOfCmWrtMrc_X"),
        m("bodyPositionOfCmWrtMrc_Y"),
        m("bodyPositionOfCmWrtMrc_Z"),
    ];
    moment[0] -= r[1] * force[2] - r[2] * force[1];
    moment[1] -= r[2] * force[0] - r[0] * force[2];
    moment[2] -= r[0] * force[1] - r[1] * force[0];
    [
        force[0], force[1], force[2], moment[0], moment[1], moment[2],
    ]
}

/// inertia.dml's outputs, by name.
fn mass_properties() -> impl Fn(&str) -> f64 {
    let mut mass = [0.0; trainer_inertia::Y_NNZ];
    trainer_inertia::trainer_inertia(&[], &mut mass);
    move |name| output(&trainer_inertia::Y_ROW_LABELS, &mass, name)
}

/// (Ix, Iy, Iz, Ixy, Iyz, Ixz) of inertia.dml, kg·m².
fn inertia() -> [f64; 6] {
    let m = mass_properties();
    ["Roll", "Pitch", "Yaw"]
        .map(|axis| m(&format!("bodyMomentOfInertia_{axis}")))
        .into_iter()
        .chain(["XY", "YZ", "ZX"].map(|axes| m(&format!("bodyProductOfInertia_{axes}"))))
        .collect::<Vec<_>>()
        .try_into()
        .unwrap()
}

/// The reference ẋ at state `x`, controls `u` (elevator, aileron, rudder,
/// throttle) and parameters `p` (CD0, mass, g), in still air of the US 1976
/// atmosphere at h = −z_d.
fn reference(x: &[f64; 12], u: &[f64; 4], p: &[f64; 3]) -> [f64; 12] {
    let air = standard_atmosphere(-x[11]);
    let data = [
        x[0],
        x[1],
        x[2],
        x[3],
        x[4],
        x[5],
        -x[11],
        air.density_kg_m3,
        air.speed_of_sound_m_s,
    ];
    let [ix, iy, iz, ixy, iyz, ixz] = inertia();
    state_derivative_full_tensor(
        x,
        &force_moment(&data, u, p[0]),
        &[p[1], p[2], ix, iy, iz, ixy, iyz, ixz],
    )
}

/// Relative (above 1) or absolute agreement of kernel and reference: both
/// sum the same terms in another order, so a few ulps of the largest.
const TOLERANCE: f64 = 1e-10;

#[test]
fn the_trainers_state_derivative_equals_the_reference() {
    let mut rng = fastrand::Rng::with_seed(21);
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    for _ in 0..500 {
        let x = [
            range(30.0, 90.0),
            range(-8.0, 8.0),
            range(-5.0, 10.0),
            range(-1.0, 1.0),
            range(-1.0, 1.0),
            range(-1.0, 1.0),
            range(-1.0, 1.0),
            range(-0.5, 0.5),
            range(-3.0, 3.0),
            range(-1e3, 1e3),
            range(-1e3, 1e3),
            range(-5_000.0, 0.0),
        ];
        let u = [
            range(-0.4, 0.4),
            range(-0.3, 0.3),
            range(-0.4, 0.4),
            range(0.0, 1.0),
        ];
        let p = [
            range(0.02, 0.05),
            range(1_000.0, 1_400.0),
            range(9.78, 9.83),
        ];
        assert_eq!(trainer_xdot::P_ROW_LABELS, ["CD0", "mass", "g"]);
        assert_eq!(index_of(&trainer_xdot::U_ROW_LABELS, "throttle"), 3);
        let mut xdot = [0.0; 12];
        trainer_xdot::trainer_xdot(&x, &u, &p, &mut xdot);
        let expected = reference(&x, &u, &p);
        assert_close(
            "trainer ẋ",
            &xdot,
            &expected,
            TOLERANCE,
            vector_label(&trainer_xdot::XDOT_ROW_LABELS),
        );
    }
}

/// Parameters (CD0, mass kg, g m/s²) near the model's.
fn parameters(rng: &mut fastrand::Rng) -> [f64; 3] {
    let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
    [
        range(0.02, 0.05),
        range(1_000.0, 1_400.0),
        range(9.78, 9.83),
    ]
}

/// The steady trim's residual is ẋ at the state of S&L §3.6's construction
/// (`flightgen_tests::steady_flight`), climbing, turning or pulling up.
#[test]
fn the_trainers_steady_trim_is_the_reference_at_the_constructed_state() {
    use flightgen::generated::trainer_trim_steady as k;
    let mut rng = fastrand::Rng::with_seed(0x7A1);
    for _ in 0..500 {
        let p = parameters(&mut rng);
        let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
        let z = [
            range(-0.05, 0.2),
            range(-0.1, 0.1),
            range(-0.3, 0.3),
            range(-0.2, 0.2),
            range(-0.2, 0.2),
            range(0.0, 1.0),
        ];
        let turning = range(0.0, 1.0) < 0.5;
        let (turn, pull) = if turning {
            (range(-0.3, 0.3), 0.0)
        } else {
            (0.0, range(-0.2, 0.2))
        };
        let c = [
            range(35.0, 90.0),
            range(0.0, 4_000.0),
            range(-0.15, 0.15),
            turn,
            pull,
        ];
        let (mut r, mut dr, mut x) = ([0.0; k::R_NROW], [0.0; k::DR_DZ_NNZ], [0.0; k::X_TRIM_NNZ]);
        k::trainer_trim_steady(&z, &c, &p, &mut r, &mut dr, &mut x);
        let state = flightgen_tests::steady_flight::body_state(z[0], z[1], &c, p[2]);
        assert_close(
            "trainer x_trim",
            &x,
            &state,
            TOLERANCE,
            vector_label(&k::X_TRIM_ROW_LABELS),
        );
        let xdot = reference(&state, &[z[2], z[3], z[4], z[5]], &p);
        assert_close(
            "trainer steady residual",
            &r,
            &xdot[..6],
            TOLERANCE,
            vector_label(&k::R_ROW_LABELS),
        );
    }
}

/// Over WGS-84: the wings-level trim's residual is the round-Earth
/// reference's (dV/dt, dv_D/dt, q̇) with the reference force and moment at
/// the reference's air data, at the one construction of the trim state;
/// and the Earth's mass properties are the kernel's mass with the file's
/// inertia.
#[test]
fn the_trainers_wgs84_trim_is_the_round_earth_reference() {
    use flightgen::generated::{trainer_earth_parameters as e, trainer_wgs84_trim as k};
    use flightgen_tests::earth_reference::{air_of, outputs, state_derivative, WGS84};
    use flightgen_tests::nesc_f16_reference::wgs84_trim::{level_flight_residual, state};
    let mut rng = fastrand::Rng::with_seed(0x7A2);
    let [ix, iy, iz, ixy, iyz, ixz] = inertia();
    for _ in 0..500 {
        let p = parameters(&mut rng);
        let mut range = |low: f64, high: f64| low + (high - low) * rng.f64();
        let (speed, course, gamma) = (range(35.0, 90.0), range(-3.1, 3.1), range(-0.05, 0.05));
        let c = [
            range(-1.4, 1.4),
            range(-3.1, 3.1),
            range(0.0, 4_000.0),
            speed * gamma.cos() * course.cos(),
            speed * gamma.cos() * course.sin(),
            -speed * gamma.sin(),
            course + range(-0.1, 0.1),
        ];
        let z = [range(-0.05, 0.2), range(0.0, 1.0), range(-0.3, 0.3)];
        let (mut r, mut dr, mut x) = ([0.0; k::R_NROW], [0.0; k::DR_DZ_NNZ], [0.0; k::X_TRIM_NNZ]);
        k::trainer_wgs84_trim(&z, &c, &p, &mut r, &mut dr, &mut x);
        let mut reference_state = state(&z, &c);
        // q and −q are one attitude: compare with the kernel's sign.
        let dot: f64 = (6..10).map(|i| x[i] * reference_state[i]).sum();
        if dot < 0.0 {
            (6..10).for_each(|i| reference_state[i] = -reference_state[i]);
        }
        assert_close(
            "trainer WGS-84 x_trim",
            &x,
            &reference_state,
            TOLERANCE,
            vector_label(&k::X_TRIM_ROW_LABELS),
        );
        let y = outputs(&WGS84, &reference_state, &[0.0; 3]);
        let fm = force_moment(&air_of(&y), &[z[2], 0.0, 0.0, z[1]], p[0]);
        let xdot = state_derivative(
            &WGS84,
            &reference_state,
            &fm,
            &[p[1], ix, iy, iz, ixy, iyz, ixz],
        );
        // The residual's terms are of order g: compared relative to max(10 m/s², |r|).
        let scale = r.iter().fold(10.0_f64, |m, v| m.max(v.abs()));
        let relative = |v: &[f64]| v.iter().map(|e| e / scale).collect::<Vec<_>>();
        let expected = level_flight_residual(&reference_state, &xdot, &y);
        assert_close(
            "trainer WGS-84 residual",
            &relative(&r),
            &relative(&expected),
            TOLERANCE,
            vector_label(&k::R_ROW_LABELS),
        );
        let mut earth = [0.0; 7];
        e::trainer_earth_parameters(&p, &mut earth);
        assert_eq!(earth, [p[1], ix, iy, iz, ixy, iyz, ixz]);
    }
}

/// The kernels `flightgen::registry!` names are the calling crate's
/// `crate::generated`: here, the library's own, as another crate has its.
mod generated {
    pub use flightgen::generated::*;
}

/// The trainer's kernels registered as another crate registers its own
/// vehicle (docs/your-own-model.md): `registry!` must give the vehicle the
/// generated registry gives.
mod registered {
    use flightgen::vehicle::registry::TrainerModel;

    flightgen::registry! {
        /// The trainer, through `registry!`.
        Copy {
            kind: "trainer-copy",
            what: "the DAVE-ML trainer, registered by registry!",
            vehicle: CopyVehicle,
            model: CopyModel,
            source: "tests/tests/daveml_aircraft.rs",
            kernels: {
                xdot: trainer_xdot,
                fused: trainer_fused,
                trim_steady: trainer_trim_steady,
                force_moment: trainer_force_moment,
                force_moment_jacobian: trainer_force_moment_jacobian,
                wgs84_trim: trainer_wgs84_trim,
                earth_parameters: trainer_earth_parameters,
            },
            roles: ["elevatorDeflection", "aileronDeflection", "rudderDeflection", "throttle"],
            defaults: [
                TrainerModel::DEFAULTS[0],
                TrainerModel::DEFAULTS[1],
                TrainerModel::DEFAULTS[2],
            ],
            default_sources: ["aero.dml CD0", "inertia.dml totalMass", "standard gravity g0"],
        }
    }
}

/// The steady trim at 55 m/s, 1000 m of a loaded vehicle: its state.
struct SteadyState;

impl flightgen::vehicle::VehicleVisitor for SteadyState {
    type Output = Vec<f64>;
    fn visit<V: flightgen::vehicle::Vehicle<NX, NU>, const NX: usize, const NU: usize>(
        self,
        vehicle: &V,
    ) -> Vec<f64> {
        let request = flightgen::trim::steady::SteadyRequest::straight(55.0, 1000.0, 0.0);
        let trim = flightgen::trim::steady::trim_steady(vehicle, &request).expect("it trims");
        trim.state.to_vec()
    }
}

/// The shipped trainer file with its `kind` line set to `kind`.
fn trainer_file(kind: &str) -> String {
    std::fs::read_to_string(repo_root().join("core/aircraft/trainer.toml"))
        .unwrap()
        .replace("kind = \"trainer\"", &format!("kind = \"{kind}\""))
}

#[test]
fn a_kind_registered_by_the_registry_macro_is_the_generated_registrys_vehicle() {
    use flightgen::vehicle::{AnyVehicle, Model, Registry};
    let copy = registered::Vehicles::parse_model(&trainer_file("trainer-copy"), "copy.toml");
    let Ok(Model::Vehicle(copy)) = copy else {
        panic!("the copy loads as a vehicle: {copy:?}");
    };
    let trainer = AnyVehicle::parse_model(&trainer_file("trainer"), "trainer.toml");
    let Ok(Model::Vehicle(trainer)) = trainer else {
        panic!("the trainer loads as a vehicle: {trainer:?}");
    };
    assert_eq!(copy.kind().name, "trainer-copy");
    assert_eq!(
        copy.visit(SteadyState),
        trainer.visit(SteadyState),
        "bit for bit"
    );

    let error = registered::Vehicles::parse_model(&trainer_file("trainer"), "t.toml")
        .expect_err("the library's kind is not this registry's");
    assert!(
        error.to_string().contains("`kind = \"trainer-copy\"`"),
        "{error}"
    );
    assert!(registered::Vehicles::shipped("b747").is_none());
}
