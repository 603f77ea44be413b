//! The check data of the imported DAVE-ML models (`tests/data/daveml/<kernel>.txt`,
//! written from the `.dml` files by `derive/flightgen_derive/daveml/samples.py`
//! through `scripts/regen`, checked for staleness by `scripts/regen --check`):
//! the file's inputs and expected outputs in SI, and its absolute tolerances.
//! The generated `tests/tests/daveml_check_<model>.rs` run them.

use std::fs;

use crate::repo_root;

/// One static shot of a check-data file.
pub struct Shot {
    /// Its name in the `.dml` file.
    pub name: String,
    /// Its line in the `.dml` file.
    pub line: usize,
    /// Input values (SI), in the kernel's input order.
    pub inputs: Vec<f64>,
    /// Expected value and absolute tolerance (SI) of each kernel output; a
    /// NaN tolerance marks an output the shot does not check.
    pub outputs: Vec<(f64, f64)>,
}

fn word(word: &str, path: &str) -> f64 {
    f64::from_bits(
        u64::from_str_radix(word, 16)
            .unwrap_or_else(|_| panic!("{path}: {word:?} is not 16 hex digits")),
    )
}

/// The shots of `kernel`. Panics naming the file if it is missing or
/// malformed (run `scripts/regen`).
pub fn load(kernel: &str) -> Vec<Shot> {
    let path = repo_root().join(format!("tests/data/daveml/{kernel}.txt"));
    let shown = path.display().to_string();
    let text = fs::read_to_string(&path)
        .unwrap_or_else(|error| panic!("{shown}: {error} (run scripts/regen)"));
    let mut lines = text.lines().filter(|line| !line.starts_with('#'));
    let header: Vec<&str> = lines.next().expect("a header line").split(' ').collect();
    let (n, m): (usize, usize) = match header.as_slice() {
        ["inputs", n, "outputs", m] => (n.parse().unwrap(), m.parse().unwrap()),
        _ => panic!("{shown}: bad header {header:?}"),
    };
    let mut shots = Vec::new();
    while let Some(title) = lines.next() {
        let (line, name) = title
            .strip_prefix("shot ")
            .and_then(|rest| rest.split_once(' '))
            .unwrap_or_else(|| panic!("{shown}: expected 'shot <line> <name>', got {title:?}"));
        let data = lines.next().unwrap_or("");
        let words: Vec<f64> = data.split_whitespace().map(|w| word(w, &shown)).collect();
        assert_eq!(
            words.len(),
            n + 2 * m,
            "{shown}: shot {name:?}: {} numbers",
            words.len()
        );
        shots.push(Shot {
            name: name.to_string(),
            line: line.parse().expect("a line number"),
            inputs: words[..n].to_vec(),
            outputs: words[n..]
                .chunks(2)
                .map(|pair| (pair[0], pair[1]))
                .collect(),
        });
    }
    shots
}

/// Runs `kernel` on every shot of `name` and asserts each checked output is
/// within the file's tolerance of the file's value. Returns the number of
/// outputs checked.
pub fn assert_shots<const N: usize, const M: usize>(
    name: &str,
    kernel: impl Fn(&[f64; N], &mut [f64; M]),
) -> usize {
    let shots = load(name);
    assert!(!shots.is_empty(), "{name}: no shots");
    let mut checked = 0;
    let mut failures = Vec::new();
    for shot in &shots {
        let x: [f64; N] = shot.inputs.as_slice().try_into().expect("N inputs");
        assert_eq!(shot.outputs.len(), M, "{name}: outputs");
        let mut y = [f64::NAN; M];
        kernel(&x, &mut y);
        for (k, &(expected, tolerance)) in shot.outputs.iter().enumerate() {
            if tolerance.is_nan() {
                continue;
            }
            checked += 1;
            let error = (y[k] - expected).abs();
            // A NaN result fails: it is not within any tolerance.
            if error.is_nan() || error > tolerance {
                failures.push(format!(
                    "line {}: shot {:?}: output {k} is {:e}, the file says {expected:e} ± {tolerance:e}",
                    shot.line, shot.name, y[k]
                ));
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{name}: {} of {checked} checked outputs fail:\n{}",
        failures.len(),
        failures.join("\n")
    );
    eprintln!(
        "{name}: {} shots, {checked} outputs within the file's tolerance",
        shots.len()
    );
    checked
}

/// The inputs (SI) of every shot of `kernel`, as arrays: for calling the
/// kernel where allocation is counted.
pub fn inputs<const N: usize>(kernel: &str) -> Vec<[f64; N]> {
    load(kernel)
        .iter()
        .map(|shot| shot.inputs.as_slice().try_into().expect("N inputs"))
        .collect()
}

/// Declares, in the test binary that invokes it, a global allocator that
/// counts allocations on the counting thread, and
/// `fn allocations_during(f: impl FnOnce()) -> usize`.
#[macro_export]
macro_rules! counting_allocator {
    () => {
        struct Counting;

        thread_local! {
            static COUNTING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
            static ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
        }

        fn note() {
            if COUNTING.try_with(std::cell::Cell::get).unwrap_or(false) {
                let _ = ALLOCATIONS.try_with(|count| count.set(count.get() + 1));
            }
        }

        // SAFETY: forwards to the system allocator unchanged; only counts.
        unsafe impl std::alloc::GlobalAlloc for Counting {
            unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
                note();
                unsafe { std::alloc::System.alloc(layout) }
            }
            unsafe fn alloc_zeroed(&self, layout: std::alloc::Layout) -> *mut u8 {
                note();
                unsafe { std::alloc::System.alloc_zeroed(layout) }
            }
            unsafe fn realloc(
                &self,
                ptr: *mut u8,
                layout: std::alloc::Layout,
                size: usize,
            ) -> *mut u8 {
                note();
                unsafe { std::alloc::System.realloc(ptr, layout, size) }
            }
            unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
                unsafe { std::alloc::System.dealloc(ptr, layout) }
            }
        }

        #[global_allocator]
        static GLOBAL: Counting = Counting;

        /// Allocations made by `f` on this thread.
        fn allocations_during(f: impl FnOnce()) -> usize {
            ALLOCATIONS.with(|count| count.set(0));
            COUNTING.with(|counting| counting.set(true));
            f();
            COUNTING.with(|counting| counting.set(false));
            ALLOCATIONS.with(std::cell::Cell::get)
        }
    };
}
