//! Tables of the IR (format version 2, ARCHITECTURE.md "Tables"): their
//! declaration, its validation, and the meaning of a lookup.
//!
//! A table is gridded data with linear interpolation between its
//! breakpoints. The IR stores each table once, every number as its bit
//! pattern; `table` and `table_slope` instructions read its value and its
//! slope along one axis at the instruction's arguments.

use serde_json::Value;

use crate::error::{CodegenError, Location};
use crate::ir::{is_rust_identifier, Constant};

/// The most axes a table may have.
pub(crate) const MAX_DIMENSIONS: usize = 3;

/// What a lookup gives beyond the outer breakpoints.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Edge {
    /// The end segments continue (CasADi's linear interpolant).
    Linear,
    /// The argument is held at the outer breakpoint: the end value, slope 0
    /// strictly outside.
    Clamp,
}

impl Edge {
    /// The IR name of the rule.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Edge::Linear => "linear",
            Edge::Clamp => "clamp",
        }
    }
}

/// One argument of a table.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Axis {
    /// For people (`alpha`).
    pub name: String,
    /// Unit of the argument (`deg`).
    pub unit: String,
    /// Strictly increasing, finite, at least two.
    pub breakpoints: Vec<Constant>,
}

impl Axis {
    /// The breakpoints as numbers.
    pub(crate) fn points(&self) -> impl ExactSizeIterator<Item = f64> + '_ {
        self.breakpoints.iter().map(|b| b.value())
    }

    /// `(first breakpoint, 1 / spacing)` if the axis is uniform: every cell
    /// as wide as the mean spacing to within 4 ulps, as a grid of uniform
    /// decimals rounded to binary (0, 0.2, …, 1.0) is. Then `(x − x₀) / h`
    /// costs one multiplication and moves the result by at most a few ulps;
    /// `floor` of it is the cell of `x` or a neighbour, and one comparison
    /// with each end of that cell makes the index exact.
    pub(crate) fn uniform(&self) -> Option<(f64, f64)> {
        let points: Vec<f64> = self.points().collect();
        let (first, last) = (points[0], points[points.len() - 1]);
        let cells = (points.len() - 1) as f64;
        let step = (last - first) / cells;
        let inverse = cells / (last - first);
        let tolerance = 4.0 * f64::EPSILON * step;
        let even = points
            .windows(2)
            .all(|pair| ((pair[1] - pair[0]) - step).abs() <= tolerance);
        (even && step.is_finite() && inverse.is_finite()).then_some((first, inverse))
    }
}

impl Axis {
    /// The spacing, if every cell has exactly the same width (bit for bit,
    /// as computed: `b[k + 1] − b[k]`).
    pub(crate) fn exact_step(&self) -> Option<f64> {
        let points: Vec<f64> = self.points().collect();
        let step = points[1] - points[0];
        points
            .windows(2)
            .all(|pair| (pair[1] - pair[0]).to_bits() == step.to_bits())
            .then_some(step)
    }
}

/// A table, as declared in the IR's `tables`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Table {
    /// A Rust identifier, unique in the file.
    pub name: String,
    /// What it holds, for people.
    pub doc: String,
    /// Where the data comes from.
    pub source: String,
    /// Unit of the values.
    pub unit: String,
    /// Rule beyond the outer breakpoints.
    pub edge: Edge,
    /// One to [`MAX_DIMENSIONS`] axes.
    pub axes: Vec<Axis>,
    /// In CasADi's order: the first axis runs fastest.
    pub values: Vec<Constant>,
}

/// Which result of a lookup a value is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum TablePart {
    /// The interpolated value.
    Value,
    /// The slope along one axis.
    Slope(u8),
}

/// Decodes and validates the `tables` array of `file`.
pub(crate) fn decode_tables(file: &str, tables: &[Value]) -> Result<Vec<Table>, CodegenError> {
    let mut decoded: Vec<Table> = Vec::with_capacity(tables.len());
    for (index, value) in tables.iter().enumerate() {
        let table = decode_table(file, index, value)?;
        if decoded.iter().any(|earlier| earlier.name == table.name) {
            return Err(CodegenError::invalid(
                file,
                Some(Location::Field(format!("tables[{index}].name"))),
                format!("table {:?} is declared twice", table.name),
            ));
        }
        decoded.push(table);
    }
    Ok(decoded)
}

fn decode_table(file: &str, index: usize, value: &Value) -> Result<Table, CodegenError> {
    let mut decoder = TableDecoder {
        file,
        path: format!("tables[{index}]"),
        fields: &serde_json::Map::new(),
        name: String::new(),
    };
    let Value::Object(fields) = value else {
        return Err(decoder.at("", "expected a JSON object".to_owned()));
    };
    decoder.fields = fields;
    let name = decoder.text("name", true)?;
    if !is_rust_identifier(&name) {
        return Err(decoder.at(
            "name",
            format!("table name {name:?} is not a Rust identifier"),
        ));
    }
    decoder.name = name;
    let edge = decoder.edge()?;
    let axes = decoder.axes()?;
    let values = decoder.values(&axes)?;
    Ok(Table {
        doc: decoder.text("doc", false)?,
        source: decoder.text("source", false)?,
        unit: decoder.text("unit", false)?,
        name: decoder.name,
        edge,
        axes,
        values,
    })
}

/// One table's JSON object as it is decoded, for errors that name the
/// file, the field (`tables[3].axes[0].breakpoints`) and the table.
struct TableDecoder<'a> {
    file: &'a str,
    path: String,
    fields: &'a serde_json::Map<String, Value>,
    /// The table's name, once read (empty before).
    name: String,
}

impl TableDecoder<'_> {
    fn at(&self, field: &str, message: String) -> CodegenError {
        let location = if field.is_empty() {
            self.path.clone()
        } else {
            format!("{}.{field}", self.path)
        };
        CodegenError::invalid(self.file, Some(Location::Field(location)), message)
    }

    /// `message` about this table, by name.
    fn table(&self, message: String) -> String {
        format!("table {:?}: {message}", self.name)
    }

    fn text(&self, key: &str, required: bool) -> Result<String, CodegenError> {
        match self.fields.get(key) {
            Some(Value::String(text)) => Ok(text.clone()),
            None if !required => Ok(String::new()),
            None => Err(self.at(key, "missing field".to_owned())),
            Some(_) => Err(self.at(key, "expected a string".to_owned())),
        }
    }

    fn edge(&self) -> Result<Edge, CodegenError> {
        match self.text("edge", true)?.as_str() {
            "linear" => Ok(Edge::Linear),
            "clamp" => Ok(Edge::Clamp),
            other => Err(self.at(
                "edge",
                self.table(format!(
                    "unknown edge rule {other:?} (expected \"linear\" or \"clamp\")"
                )),
            )),
        }
    }

    /// An array of finite numbers, each as its bit pattern.
    fn numbers(&self, value: Option<&Value>, field: &str) -> Result<Vec<Constant>, CodegenError> {
        let Some(Value::Array(items)) = value else {
            return Err(self.at(
                field,
                self.table("expected an array of bit patterns".to_owned()),
            ));
        };
        items
            .iter()
            .enumerate()
            .map(|(k, item)| {
                let parsed = item.as_str().and_then(Constant::parse_bits);
                let Some(constant) = parsed else {
                    return Err(self.at(
                        field,
                        self.table(format!("entry {k} is not \"0x\" followed by 16 hex digits")),
                    ));
                };
                if !constant.value().is_finite() {
                    return Err(self.at(
                        field,
                        self.table(format!(
                            "entry {k} is {}; every number of a table must be finite",
                            constant.value()
                        )),
                    ));
                }
                Ok(constant)
            })
            .collect()
    }

    fn axes(&self) -> Result<Vec<Axis>, CodegenError> {
        let Some(Value::Array(raw_axes)) = self.fields.get("axes") else {
            return Err(self.at("axes", self.table("expected an array of axes".to_owned())));
        };
        if raw_axes.is_empty() || raw_axes.len() > MAX_DIMENSIONS {
            return Err(self.at(
                "axes",
                self.table(format!(
                    "has {} axes, expected 1 to {MAX_DIMENSIONS}",
                    raw_axes.len()
                )),
            ));
        }
        raw_axes
            .iter()
            .enumerate()
            .map(|(a, raw)| self.axis(a, raw))
            .collect()
    }

    /// Axis `a`: at least two strictly increasing breakpoints.
    fn axis(&self, a: usize, raw: &Value) -> Result<Axis, CodegenError> {
        let field = format!("axes[{a}].breakpoints");
        let Value::Object(axis) = raw else {
            return Err(self.at(
                &format!("axes[{a}]"),
                self.table("expected a JSON object".to_owned()),
            ));
        };
        let label = |key: &str| match axis.get(key) {
            Some(Value::String(text)) => text.clone(),
            _ => String::new(),
        };
        let breakpoints = self.numbers(axis.get("breakpoints"), &field)?;
        if breakpoints.len() < 2 {
            return Err(self.at(
                &field,
                self.table(format!(
                    "axis {a} has {} breakpoints, at least 2 are needed",
                    breakpoints.len()
                )),
            ));
        }
        if let Some(k) = breakpoints
            .windows(2)
            .position(|pair| pair[0].value() >= pair[1].value())
        {
            return Err(self.at(
                &field,
                self.table(format!(
                    "breakpoints of axis {a} are not strictly increasing: entry {k} is {}, entry {} is {}",
                    breakpoints[k].value(),
                    k + 1,
                    breakpoints[k + 1].value()
                )),
            ));
        }
        Ok(Axis {
            name: label("name"),
            unit: label("unit"),
            breakpoints,
        })
    }

    /// The values, as many as the axes' breakpoints need.
    fn values(&self, axes: &[Axis]) -> Result<Vec<Constant>, CodegenError> {
        let values = self.numbers(self.fields.get("values"), "values")?;
        let expected = axes.iter().try_fold(1usize, |product, axis| {
            product.checked_mul(axis.breakpoints.len())
        });
        let shape = axes
            .iter()
            .map(|axis| axis.breakpoints.len().to_string())
            .collect::<Vec<_>>()
            .join(" × ");
        if expected != Some(values.len()) {
            return Err(self.at(
                "values",
                self.table(format!(
                    "has {} values, but its axes ({shape}) need {}",
                    values.len(),
                    expected
                        .map_or_else(|| "more than fit in memory".to_owned(), |n| n.to_string())
                )),
            ));
        }
        Ok(values)
    }
}

#[cfg(test)]
impl Table {
    /// The value and slopes at `arguments`, as the IR defines them (and as
    /// CasADi's `casadi_interpn` computes them): the reference for the
    /// interpreter the pass tests use.
    pub(crate) fn evaluate(&self, arguments: &[f64]) -> (f64, Vec<f64>) {
        let dims = self.axes.len();
        let grids: Vec<Vec<f64>> = self.axes.iter().map(|a| a.points().collect()).collect();
        let mut points = arguments.to_vec();
        let mut outside = vec![false; dims];
        if self.edge == Edge::Clamp {
            for (i, g) in grids.iter().enumerate() {
                let (low, high) = (g[0], g[g.len() - 1]);
                outside[i] = points[i] < low || points[i] > high;
                if points[i] < low {
                    points[i] = low;
                } else if points[i] > high {
                    points[i] = high;
                }
            }
        }
        let cells: Vec<usize> = grids
            .iter()
            .zip(&points)
            .map(|(g, &x)| (1..g.len() - 1).filter(|&j| g[j] <= x).count())
            .collect();
        let alpha: Vec<f64> = (0..dims)
            .map(|i| {
                let (g, k) = (&grids[i], cells[i]);
                (points[i] - g[k]) / (g[k + 1] - g[k])
            })
            .collect();
        let mut value = 0.0;
        let mut grad = vec![0.0; dims];
        for corner in 0..(1usize << dims) {
            let bit = |i: usize| (corner >> i) & 1 == 1;
            let (mut index, mut stride) = (0, 1);
            let mut weight = 1.0;
            let mut prefix = vec![0.0; dims];
            for i in 0..dims {
                index += (cells[i] + usize::from(bit(i))) * stride;
                stride *= grids[i].len();
                prefix[i] = weight;
                weight *= if bit(i) { alpha[i] } else { 1.0 - alpha[i] };
            }
            let mut v = self.values[index].value();
            value += weight * v;
            for i in (0..dims).rev() {
                if bit(i) {
                    grad[i] += v * prefix[i];
                    v *= alpha[i];
                } else {
                    grad[i] -= v * prefix[i];
                    v *= 1.0 - alpha[i];
                }
            }
        }
        let slopes = (0..dims)
            .map(|i| {
                let (g, k) = (&grids[i], cells[i]);
                if arguments[i].is_nan() {
                    f64::NAN
                } else if outside[i] {
                    0.0
                } else {
                    grad[i] / (g[k + 1] - g[k])
                }
            })
            .collect();
        (value, slopes)
    }
}
