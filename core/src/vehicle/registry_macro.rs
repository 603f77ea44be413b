//! [`registry!`](crate::registry): the registry of another crate's vehicle
//! kinds, from the registry file its `derive/model.py` generates
//! (`flightgen_derive.project`, docs/your-own-model.md).
//!
//! Each kind is a model of the DAVE-ML aircraft's form, which needs no code
//! of its own: the file reader is [`DavemlAircraft`](crate::aircraft::DavemlAircraft)
//! of the kind's [`DavemlModel`](crate::aircraft::DavemlModel), and the
//! kernels `crate::generated::{…}` are those `flightgen_derive.project`
//! exports for it (ẋ, the fused Jacobians, the steady trim, and over a
//! round Earth the force and moment of the air data and their Jacobians,
//! the wings-level trim and the mass properties). The macro writes, per kind, the model, the
//! vehicle type and its [`Vehicle`](crate::vehicle::Vehicle) and
//! [`RoundEarthVehicle`](crate::vehicle::RoundEarthVehicle) impls; then the
//! enum `Vehicles` of them all, which implements
//! [`Registry`](crate::vehicle::Registry), and its `KINDS`. A test registers
//! a DAVE-ML kind's kernels through it (tests/tests/daveml_aircraft.rs).

/// The registry of a crate's vehicle kinds: see the
/// [module](crate::vehicle::registry_macro) and docs/your-own-model.md.
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! registry {
    ($(
        $(#[$meta:meta])*
        $variant:ident {
            kind: $kind:literal,
            what: $what:literal,
            vehicle: $vehicle:ident,
            model: $model:ident,
            source: $source:literal,
            kernels: {
                xdot: $xdot:ident,
                fused: $fused:ident,
                trim_steady: $steady:ident,
                force_moment: $force:ident,
                force_moment_jacobian: $force_jacobian:ident,
                wgs84_trim: $trim:ident,
                earth_parameters: $earth:ident $(,)?
            },
            roles: [$($role:literal),* $(,)?],
            defaults: [$($default:expr),* $(,)?],
            default_sources: [$($default_source:literal),* $(,)?] $(,)?
        }
    )+) => {
        $(
            $crate::registry_kind!(
                $(#[$meta])* $kind, $vehicle, $model, $source, $fused,
                [$($default),*], [$($default_source),*]
            );
            $crate::vehicle_kernels!(
                $vehicle, $crate::aircraft::DavemlAircraft<$model>,
                $xdot, $fused, $steady, atmosphere, [$($role),*]
            );
            $crate::round_earth_kernels!($vehicle, $force, $force_jacobian, $trim, $earth, air);
        )+

        /// Every kind of model file of this crate, in the registry file's order.
        pub const KINDS: &[$crate::vehicle::Kind] = &[$(
            $crate::vehicle::Kind {
                name: $kind,
                what: $what,
                holds: $crate::vehicle::Holds::Vehicle,
                takes: "",
                reader: concat!("DavemlAircraft::<", stringify!($model), ">"),
            },
        )+];

        /// A vehicle of any of this crate's kinds, as loaded.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Vehicles {
            $($(#[$meta])* $variant(Box<$vehicle>),)+
        }

        impl $crate::vehicle::Registry for Vehicles {
            const KINDS: &'static [$crate::vehicle::Kind] = KINDS;
            const SHIPPED: &'static [(&'static str, &'static str)] = &[];

            fn read(
                kind: &'static $crate::vehicle::Kind,
                file: &$crate::aircraft::toml_file::TomlFile<'_>,
            ) -> Result<$crate::vehicle::Model<Self>, $crate::aircraft::FileError> {
                $(if kind.name == $kind {
                    return $crate::aircraft::DavemlAircraft::<$model>::from_file(file).map(|file| {
                        $crate::vehicle::Model::Vehicle(Vehicles::$variant(Box::new($vehicle::new(file))))
                    });
                })+
                Err($crate::vehicle::not_a_model(KINDS, kind, file))
            }
            fn kind(&self) -> &'static $crate::vehicle::Kind {
                let name = match self {
                    $(Vehicles::$variant(_) => $kind,)+
                };
                // Every variant's kind is in KINDS, written from the same list.
                KINDS.iter().find(|kind| kind.name == name).unwrap_or(&KINDS[0])
            }
            fn visit<W: $crate::vehicle::VehicleVisitor>(&self, work: W) -> W::Output {
                match self {
                    $(Vehicles::$variant(vehicle) => work.visit(vehicle.as_ref()),)+
                }
            }
            fn visit_mut<W: $crate::vehicle::VehicleVisitorMut>(&mut self, work: W) -> W::Output {
                match self {
                    $(Vehicles::$variant(vehicle) => work.visit(vehicle.as_mut()),)+
                }
            }
            fn visit_round_earth<W: $crate::vehicle::RoundEarthVisitor>(&self, work: W) -> W::Output {
                match self {
                    $(Vehicles::$variant(vehicle) => work.visit(vehicle.as_ref()),)+
                }
            }
        }
    };
}

/// One kind of [`registry!`](crate::registry): its model and its vehicle type.
#[doc(hidden)]
// `crate::generated` is the calling crate's kernels, on purpose.
#[allow(clippy::crate_in_macro_def)]
#[macro_export]
macro_rules! registry_kind {
    ($(#[$meta:meta])* $kind:literal, $vehicle:ident, $model:ident, $source:literal, $fused:ident,
     [$($default:expr),*], [$($default_source:literal),*]) => {
        #[doc = concat!("The model of `kind = \"", $kind, "\"`: its kernels' parameters and the model's values of them.")]
        #[derive(Clone, Copy, Debug, PartialEq)]
        pub struct $model;

        impl $crate::aircraft::DavemlModel for $model {
            const KIND: &'static str = $kind;
            const FOLDER: &'static str = $source;
            type Params = [f64; crate::generated::$fused::P_NROW];
            const PARAM_NAMES: &'static [&'static str] = &crate::generated::$fused::P_ROW_LABELS;
            const PARAM_UNITS: &'static [&'static str] = &crate::generated::$fused::P_ROW_UNITS;
            const DEFAULTS: Self::Params = [$($default),*];
            const DEFAULT_SOURCES: &'static [&'static str] = &[$($default_source),*];
        }

        $(#[$meta])*
        #[derive(Clone, Debug, PartialEq)]
        pub struct $vehicle {
            /// The file it came from.
            pub file: $crate::aircraft::DavemlAircraft<$model>,
            params: [f64; crate::generated::$fused::P_NROW],
        }

        impl $vehicle {
            /// The vehicle of a file, with the file's parameters.
            pub fn new(file: $crate::aircraft::DavemlAircraft<$model>) -> Self {
                let params = file.params();
                Self { file, params }
            }

            /// The parameter array (after any `Vehicle::set_param`).
            pub fn param_array(&self) -> &[f64; crate::generated::$fused::P_NROW] {
                &self.params
            }
        }
    };
}
