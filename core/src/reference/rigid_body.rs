//! Hand-written rigid-body equations of motion (source text, section 4.1).
