//! The ops of the IR: their names, arity and algebraic properties.
//!
//! Op names are CasADi's (`casadi.OP_<NAME>` lower-cased). The IR supports a
//! fixed subset; every other CasADi op name is recognised only to give a better
//! error ("known to CasADi but not supported") than "unknown op".

/// Declares an op enum with its IR names, in one table.
macro_rules! ops {
    ($(#[$meta:meta])* $vis:vis enum $enum:ident { $($(#[$variant_meta:meta])* $variant:ident = $name:literal,)* }) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
        $vis enum $enum {
            $($(#[$variant_meta])* $variant,)*
        }

        impl $enum {
            /// Every op of this kind, in declaration order.
            #[allow(dead_code)]
            pub(crate) const ALL: &'static [$enum] = &[$($enum::$variant,)*];

            /// The op's name in the IR (and in CasADi).
            pub(crate) fn name(self) -> &'static str {
                match self {
                    $($enum::$variant => $name,)*
                }
            }

            /// The op with IR name `name`.
            pub(crate) fn from_name(name: &str) -> Option<Self> {
                match name {
                    $($name => Some($enum::$variant),)*
                    _ => None,
                }
            }
        }
    };
}

ops! {
    /// An op with one operand.
    pub(crate) enum UnaryOp {
        Neg = "neg",
        Twice = "twice",
        Sq = "sq",
        Inv = "inv",
        Sqrt = "sqrt",
        Exp = "exp",
        Log = "log",
        Log1p = "log1p",
        Expm1 = "expm1",
        Sin = "sin",
        Cos = "cos",
        Tan = "tan",
        Asin = "asin",
        Acos = "acos",
        Atan = "atan",
        Sinh = "sinh",
        Cosh = "cosh",
        Tanh = "tanh",
        Asinh = "asinh",
        Acosh = "acosh",
        Atanh = "atanh",
        Fabs = "fabs",
        Floor = "floor",
        Ceil = "ceil",
        Sign = "sign",
        Not = "not",
    }
}

ops! {
    /// An op with two operands, in the order the IR lists them.
    pub(crate) enum BinaryOp {
        Add = "add",
        Sub = "sub",
        Mul = "mul",
        Div = "div",
        Pow = "pow",
        ConstPow = "constpow",
        Atan2 = "atan2",
        Copysign = "copysign",
        Fmin = "fmin",
        Fmax = "fmax",
        Fmod = "fmod",
        Hypot = "hypot",
        Lt = "lt",
        Le = "le",
        Eq = "eq",
        Ne = "ne",
        And = "and",
        Or = "or",
        IfElseZero = "if_else_zero",
    }
}

/// CasADi's truth: 1 for true, 0 for false.
fn truth(b: bool) -> f64 {
    if b {
        1.0
    } else {
        0.0
    }
}

impl UnaryOp {
    /// What the op computes in `f64`, with CasADi's meaning: the one
    /// statement of it, shared by the reference interpreter and constant
    /// folding (the emitter's Rust for each op is in `emit/expr.rs`).
    /// Truth follows C: a value is true when it is not zero, so NaN is true.
    pub(crate) fn eval(self, a: f64) -> f64 {
        use UnaryOp::*;
        match self {
            Neg => -a,
            Twice => a + a,
            Sq => a * a,
            Inv => 1.0 / a,
            Sqrt => a.sqrt(),
            Exp => a.exp(),
            Log => a.ln(),
            Log1p => a.ln_1p(),
            Expm1 => a.exp_m1(),
            Sin => a.sin(),
            Cos => a.cos(),
            Tan => a.tan(),
            Asin => a.asin(),
            Acos => a.acos(),
            Atan => a.atan(),
            Sinh => a.sinh(),
            Cosh => a.cosh(),
            Tanh => a.tanh(),
            Asinh => a.asinh(),
            Acosh => a.acosh(),
            Atanh => a.atanh(),
            Fabs => a.abs(),
            Floor => a.floor(),
            Ceil => a.ceil(),
            // `x<0?-1:x>0?1:x`: keeps ±0 and NaN.
            Sign => {
                if a < 0.0 {
                    -1.0
                } else if a > 0.0 {
                    1.0
                } else {
                    a
                }
            }
            Not => truth(a == 0.0),
        }
    }

    /// Whether IEEE 754 defines the result exactly (correctly rounded), so
    /// that [`UnaryOp::eval`] gives the bits the kernel computes in `f64` on
    /// every machine. Math-library functions are not: their last bit
    /// depends on the library.
    pub(crate) fn is_correctly_rounded(self) -> bool {
        use UnaryOp::*;
        matches!(self, Neg | Twice | Sq | Inv | Sqrt | Fabs)
    }
}

impl BinaryOp {
    /// Whether `op(a, b)` equals `op(b, a)`, so that value numbering may put
    /// the operands in a canonical order.
    pub(crate) fn is_commutative(self) -> bool {
        use BinaryOp::*;
        matches!(self, Add | Mul | Fmin | Fmax | Eq | Ne | And | Or | Hypot)
    }

    /// What the op computes in `f64`, with CasADi's meaning; see
    /// [`UnaryOp::eval`]. `if_else_zero(c, y)` is `c != 0 ? y : 0`.
    pub(crate) fn eval(self, a: f64, b: f64) -> f64 {
        use BinaryOp::*;
        match self {
            Add => a + b,
            Sub => a - b,
            Mul => a * b,
            Div => a / b,
            Pow | ConstPow => a.powf(b),
            Atan2 => a.atan2(b),
            Copysign => a.copysign(b),
            Fmin => a.min(b),
            Fmax => a.max(b),
            // Rust's `%` on floats is C's `fmod`.
            Fmod => a % b,
            Hypot => a.hypot(b),
            Lt => truth(a < b),
            Le => truth(a <= b),
            Eq => truth(a == b),
            Ne => truth(a != b),
            And => truth(a != 0.0 && b != 0.0),
            Or => truth(a != 0.0 || b != 0.0),
            IfElseZero => {
                if a != 0.0 {
                    b
                } else {
                    0.0
                }
            }
        }
    }

    /// Whether IEEE 754 defines the result exactly; see
    /// [`UnaryOp::is_correctly_rounded`].
    pub(crate) fn is_correctly_rounded(self) -> bool {
        use BinaryOp::*;
        matches!(self, Add | Sub | Mul | Div)
    }
}

/// What an IR instruction's `op` field says.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum IrOp {
    /// Load a nonzero of an input.
    Input,
    /// Store a nonzero of an output.
    Output,
    /// A constant.
    Const,
    /// Copy a slot.
    Assign,
    /// A unary op.
    Unary(UnaryOp),
    /// A binary op.
    Binary(BinaryOp),
}

/// Why an op name was not accepted.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum OpNameError {
    /// CasADi has this op, the IR does not.
    Unsupported,
    /// Not an op name at all.
    Unknown,
}

impl IrOp {
    /// Looks up an op by its IR name.
    pub(crate) fn from_name(name: &str) -> Result<Self, OpNameError> {
        let op = match name {
            "input" => IrOp::Input,
            "output" => IrOp::Output,
            "const" => IrOp::Const,
            "assign" => IrOp::Assign,
            _ => {
                if let Some(op) = UnaryOp::from_name(name) {
                    IrOp::Unary(op)
                } else if let Some(op) = BinaryOp::from_name(name) {
                    IrOp::Binary(op)
                } else if CASADI_OP_NAMES.contains(&name) {
                    return Err(OpNameError::Unsupported);
                } else {
                    return Err(OpNameError::Unknown);
                }
            }
        };
        Ok(op)
    }

    /// How many slots the instruction lists in `in`.
    pub(crate) fn arity(self) -> usize {
        match self {
            IrOp::Input | IrOp::Const => 0,
            IrOp::Output | IrOp::Assign | IrOp::Unary(_) => 1,
            IrOp::Binary(_) => 2,
        }
    }
}

/// Every `casadi.OP_*` name of CasADi 3.8.2, lower-cased. Only used to tell
/// "not supported" from "unknown" in error messages.
const CASADI_OP_NAMES: &[&str] = &[
    "acos",
    "acosh",
    "add",
    "addnonzeros",
    "addnonzeros_param",
    "and",
    "asin",
    "asinh",
    "assertion",
    "assign",
    "atan",
    "atan2",
    "atanh",
    "bilin",
    "bspline",
    "call",
    "ceil",
    "const",
    "constpow",
    "convexify",
    "copysign",
    "cos",
    "cosh",
    "determinant",
    "diagcat",
    "diagsplit",
    "div",
    "dot",
    "dump",
    "einstein",
    "eq",
    "erf",
    "erfinv",
    "exp",
    "expm1",
    "fabs",
    "find",
    "floor",
    "fmax",
    "fmin",
    "fmod",
    "getnonzeros",
    "getnonzeros_param",
    "horzcat",
    "horzrepmat",
    "horzrepsum",
    "horzsplit",
    "hypot",
    "if_else_zero",
    "input",
    "inv",
    "inverse",
    "kron",
    "kron_contract",
    "le",
    "lift",
    "log",
    "log1p",
    "logsumexp",
    "low",
    "lt",
    "map",
    "mmax",
    "mmin",
    "monitor",
    "mtimes",
    "mul",
    "ne",
    "neg",
    "norm1",
    "norm2",
    "normf",
    "norminf",
    "not",
    "or",
    "output",
    "parameter",
    "pow",
    "printme",
    "project",
    "rank1",
    "remainder",
    "reshape",
    "setnonzeros",
    "setnonzeros_param",
    "sign",
    "sin",
    "sinh",
    "solve",
    "sparsity_cast",
    "sq",
    "sqrt",
    "sub",
    "subassign",
    "subref",
    "tan",
    "tanh",
    "transpose",
    "twice",
    "vertcat",
    "vertsplit",
];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for &op in UnaryOp::ALL {
            assert_eq!(IrOp::from_name(op.name()), Ok(IrOp::Unary(op)));
        }
        for &op in BinaryOp::ALL {
            assert_eq!(IrOp::from_name(op.name()), Ok(IrOp::Binary(op)));
        }
    }

    #[test]
    fn every_supported_op_is_a_casadi_op() {
        let supported = UnaryOp::ALL
            .iter()
            .map(|op| op.name())
            .chain(BinaryOp::ALL.iter().map(|op| op.name()))
            .chain(["input", "output", "const", "assign"]);
        for name in supported {
            assert!(CASADI_OP_NAMES.contains(&name), "{name}");
        }
        assert_eq!(UnaryOp::ALL.len() + BinaryOp::ALL.len() + 4, 49);
    }

    #[test]
    fn unsupported_and_unknown_are_told_apart() {
        assert_eq!(IrOp::from_name("call"), Err(OpNameError::Unsupported));
        assert_eq!(IrOp::from_name("parameter"), Err(OpNameError::Unsupported));
        assert_eq!(IrOp::from_name("erf"), Err(OpNameError::Unsupported));
        assert_eq!(IrOp::from_name("frobnicate"), Err(OpNameError::Unknown));
        assert_eq!(IrOp::from_name("MUL"), Err(OpNameError::Unknown));
    }

    #[test]
    fn arity() {
        assert_eq!(IrOp::Input.arity(), 0);
        assert_eq!(IrOp::Output.arity(), 1);
        assert_eq!(IrOp::Unary(UnaryOp::Sin).arity(), 1);
        assert_eq!(IrOp::Binary(BinaryOp::IfElseZero).arity(), 2);
    }
}
