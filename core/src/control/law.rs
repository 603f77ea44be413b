//! A control law: a generated kernel from its labelled inputs to its labelled
//! outputs, in SI, with its Jacobian (docs/daveml.md, "Control laws").

/// One control law of the registry ([`LAWS`](super::LAWS)).
#[derive(Debug)]
pub struct Law {
    /// The kernel's name, as a scenario's `controller.law` writes it.
    pub name: &'static str,
    /// Each input's label (the DAVE-ML variable's name) and unit.
    pub inputs: &'static [&'static str],
    /// Units of the inputs, SI.
    pub input_units: &'static [&'static str],
    /// Each output's label.
    pub outputs: &'static [&'static str],
    /// Units of the outputs, SI.
    pub output_units: &'static [&'static str],
    /// The outputs at the inputs; slices of the lengths above (anything else
    /// leaves `y` as it was).
    pub evaluate: fn(&[f64], &mut [f64]),
    /// ∂y/∂x, row-major over (output, input); slices as for `evaluate`.
    pub jacobian: fn(&[f64], &mut [f64]),
}

/// Laws are one per name in the registry.
impl PartialEq for Law {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl Law {
    /// The index of the input labelled `label`.
    pub fn input(&self, label: &str) -> Option<usize> {
        self.inputs.iter().position(|&l| l == label)
    }

    /// The index of the output labelled `label`.
    pub fn output(&self, label: &str) -> Option<usize> {
        self.outputs.iter().position(|&l| l == label)
    }
}

/// The Jacobian kernel `kernel`'s sparse ∂y/∂x (compressed columns `row`,
/// `colind`), dense and row-major into `dy_dx` (NY × NX, zeros elsewhere).
/// Wrong lengths leave `dy_dx` as it was.
pub fn dense_jacobian<const NX: usize, const NNZ: usize>(
    x: &[f64],
    dy_dx: &mut [f64],
    kernel: fn(&[f64; NX], &mut [f64; NNZ]),
    row: &[usize; NNZ],
    colind: &[usize],
) {
    let Ok(x) = <&[f64; NX]>::try_from(x) else {
        return;
    };
    let rows = dy_dx.len() / NX.max(1);
    if rows * NX != dy_dx.len() || row.iter().any(|&r| r >= rows) || colind.len() != NX + 1 {
        return;
    }
    let mut values = [0.0; NNZ];
    kernel(x, &mut values);
    dy_dx.fill(0.0);
    for column in 0..NX {
        for k in colind[column]..colind[column + 1] {
            dy_dx[row[k] * NX + column] = values[k];
        }
    }
}

/// The registry of control laws from a list of generated DAVE-ML kernels
/// `<name>` (x → y), each with its Jacobian kernel `<name>_jacobian`
/// (x → dy_dx): `pub static LAWS: &[Law]`. `control/laws.rs`, written by
/// `scripts/regen`, is its one call.
#[doc(hidden)]
#[macro_export]
macro_rules! control_laws {
    ($($kernel:ident / $jacobian:ident),* $(,)?) => {
        /// Every control law a scenario's `[controller]` can name.
        pub static LAWS: &[$crate::control::Law] = &[$(
            $crate::control::Law {
                name: stringify!($kernel),
                inputs: &$crate::generated::$kernel::X_ROW_LABELS,
                input_units: &$crate::generated::$kernel::X_ROW_UNITS,
                outputs: &$crate::generated::$kernel::Y_ROW_LABELS,
                output_units: &$crate::generated::$kernel::Y_ROW_UNITS,
                evaluate: |x, y| {
                    use $crate::generated::$kernel as k;
                    if let (Ok(x), Ok(y)) =
                        (<&[f64; k::X_NNZ]>::try_from(x), <&mut [f64; k::Y_NNZ]>::try_from(y))
                    {
                        k::$kernel(x, y);
                    }
                },
                jacobian: |x, dy_dx| {
                    use $crate::generated::$jacobian as j;
                    $crate::control::dense_jacobian(
                        x, dy_dx, j::$jacobian, &j::DY_DX_ROW, &j::DY_DX_COLIND,
                    );
                },
            }
        ),*];
    };
}
