//! Hand-written reference of the NESC F-16 aerodynamics: the build-up
//! equations of Morelli's `f16_aero.m` (Garza & Morelli, NASA TM-2003-212145,
//! as published in the NESC model `F16_aero.dml`, nasa/simupy-flight @ 70754e6),
//! with its 18 tables clamped at their edges (`extrapolate="neither"`).
//!
//! Written from the equations, not from generated code. The tables are read
//! from the project's DAVE-ML file (`derive/daveml/nesc-f16/aero.dml`) by a
//! string search for each `bpVals` and `dataTable`, independent of derive's
//! reader; the interpolation, clamping and every equation are written here.
//! Units: the model's (ft/s, deg, rad/s) inside; [`AeroReference::evaluate`]
//! takes and returns SI in the order of the kernel `nesc_f16_aero`.

use std::fs;

use crate::repo_root;

const FOOT_M: f64 = 0.3048;
const DEGREES_PER_RADIAN: f64 = 180.0 / std::f64::consts::PI;
/// The model's own rtd, 180/3.14159265 (not 180/π).
#[allow(clippy::approx_constant)]
const RTD: f64 = 180.0 / 3.14159265;
const CBAR_FT: f64 = 11.32;
const BSPAN_FT: f64 = 30.0;
const SREF_FT2: f64 = 300.0;
/// The model's lower limit on airspeed (`minValue`), ft/s.
const MIN_AIRSPEED_FT_S: f64 = 0.1;

/// A table over one or two breakpoint sets, the last running fastest (DAVE-ML order).
pub(crate) struct Grid {
    axes: Vec<Vec<f64>>,
    values: Vec<f64>,
}

/// The cell and the fraction along it of `x` held to `[first, last]`.
fn locate(points: &[f64], x: f64) -> (usize, f64) {
    let n = points.len();
    let x = x.max(points[0]).min(points[n - 1]);
    let mut i = 0;
    while i + 2 < n && x >= points[i + 1] {
        i += 1;
    }
    (i, (x - points[i]) / (points[i + 1] - points[i]))
}

impl Grid {
    fn at1(&self, a: f64) -> f64 {
        let (i, t) = locate(&self.axes[0], a);
        self.values[i] + t * (self.values[i + 1] - self.values[i])
    }

    /// Bilinear in (first, second); values[i · n₂ + j].
    pub(crate) fn at2(&self, first: f64, second: f64) -> f64 {
        let (i, s) = locate(&self.axes[0], first);
        let (j, t) = locate(&self.axes[1], second);
        let n = self.axes[1].len();
        let v = |i: usize, j: usize| self.values[i * n + j];
        let low = v(i, j) + t * (v(i, j + 1) - v(i, j));
        let high = v(i + 1, j) + t * (v(i + 1, j + 1) - v(i + 1, j));
        low + s * (high - low)
    }
}

fn numbers(text: &str) -> Vec<f64> {
    text.split(|c: char| c == ',' || c.is_whitespace())
        .filter(|w| !w.is_empty())
        .map(|w| {
            w.parse()
                .unwrap_or_else(|_| panic!("{w:?} is not a number"))
        })
        .collect()
}

/// The text between `open` and `close` after the first `key` in `text`.
fn after<'a>(text: &'a str, key: &str, open: &str, close: &str) -> &'a str {
    let start = text.find(key).unwrap_or_else(|| panic!("{key} not found"));
    let rest = &text[start..];
    let a = rest.find(open).expect(open) + open.len();
    let b = rest[a..].find(close).expect(close) + a;
    &rest[a..b]
}

pub(crate) fn grid(text: &str, gt_id: &str) -> Grid {
    let table = after(
        text,
        &format!("gtID=\"{gt_id}\">"),
        "<breakpointRefs>",
        "</griddedTableDef>",
    );
    let refs: Vec<&str> = table
        .split("bpID=\"")
        .skip(1)
        .map(|s| &s[..s.find('"').expect("a closing quote")])
        .collect();
    let axes: Vec<Vec<f64>> = refs
        .iter()
        .map(|id| {
            numbers(after(
                text,
                &format!("bpID=\"{id}\" units"),
                "<bpVals>",
                "</bpVals>",
            ))
        })
        .collect();
    let values = numbers(after(table, "<dataTable>", "<dataTable>", "</dataTable>"));
    assert_eq!(
        values.len(),
        axes.iter().map(Vec::len).product::<usize>(),
        "{gt_id}"
    );
    Grid { axes, values }
}

/// The 18 tables of the NESC F-16 aerodynamics.
pub struct AeroReference {
    cx: Grid,
    cz0: Grid,
    cm0: Grid,
    cl0: Grid,
    cn0: Grid,
    damping: [Grid; 9],
    dlda: Grid,
    dldr: Grid,
    dnda: Grid,
    dndr: Grid,
}

impl AeroReference {
    /// Reads the tables of `derive/daveml/nesc-f16/aero.dml`.
    pub fn load() -> Self {
        let path = repo_root().join("derive/daveml/nesc-f16/aero.dml");
        let text = fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let g = |id: &str| grid(&text, id);
        Self {
            cx: g("CX_table_def"),
            cz0: g("CZ0_table_def"),
            cm0: g("Cm0_table_def"),
            cl0: g("Cl0_table_def"),
            cn0: g("Cn0_table_def"),
            damping: [
                "CXq", "CYr", "CYp", "CZq", "Clr", "Clp", "Cmq", "Cnr", "Cnp",
            ]
            .map(|name| g(&format!("{name}_table_def"))),
            dlda: g("dlda_table_def"),
            dldr: g("dldr_table_def"),
            dnda: g("dnda_table_def"),
            dndr: g("dndr_table_def"),
        }
    }

    /// The kernel's outputs (c̄ m, b m, S m², CX, CY, CZ, Cl, Cm, Cn) from its
    /// inputs (V m/s, α, β rad, p, q, r rad/s, δe, δa, δr rad).
    pub fn evaluate(&self, x: &[f64; 9]) -> [f64; 9] {
        let vt = (x[0] / FOOT_M).max(MIN_AIRSPEED_FT_S);
        let [alpha, beta] = [x[1], x[2]].map(|a| a * DEGREES_PER_RADIAN);
        let [p, q, r] = [x[3], x[4], x[5]];
        let [el, ail, rdr] = [x[6], x[7], x[8]].map(|a| a * DEGREES_PER_RADIAN);

        let (del, dail, drdr) = (el / 25.0, ail / 20.0, rdr / 30.0);
        let cxt = self.cx.at2(el, alpha);
        let cy0 = -0.02 * beta + 0.021 * dail + 0.086 * drdr;
        let czt = self.cz0.at1(alpha);
        let cz1 = czt * (1.0 - (beta / RTD).powi(2)) - 0.19 * del;
        let odd = |value: f64| if beta < 0.0 { -value } else { value };
        let clt = odd(self.cl0.at2(beta.abs(), alpha));
        let cnt = odd(self.cn0.at2(beta.abs(), alpha));
        let cmt = self.cm0.at2(el, alpha);
        let [cxq, cyr, cyp, czq, clr, clp, cmq, cnr, cnp] =
            self.damping.each_ref().map(|t| t.at1(alpha));
        let cl1 = clt + self.dlda.at2(beta, alpha) * dail + self.dldr.at2(beta, alpha) * drdr;
        let cn1 = cnt + self.dnda.at2(beta, alpha) * dail + self.dndr.at2(beta, alpha) * drdr;

        let tvt = 2.0 * vt;
        let b2v = BSPAN_FT / tvt;
        let cq2v = CBAR_FT * q / tvt;
        [
            CBAR_FT * FOOT_M,
            BSPAN_FT * FOOT_M,
            SREF_FT2 * FOOT_M * FOOT_M,
            cxt + cq2v * cxq,
            cy0 + b2v * (cyp * p + cyr * r),
            cz1 + cq2v * czq,
            cl1 + b2v * (clp * p + clr * r),
            cmt + cq2v * cmq,
            cn1 + b2v * (cnp * p + cnr * r),
        ]
    }

    /// Every breakpoint (deg) of the α, β, |β| and δe tables, for tests that
    /// keep finite differences off the kinks.
    pub fn breakpoints_deg(&self) -> [Vec<f64>; 3] {
        [
            self.cx.axes[1].clone(),
            self.dlda.axes[0].clone(),
            self.cx.axes[0].clone(),
        ]
    }
}
