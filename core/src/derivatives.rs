//! Dimensional stability derivatives, derivative tables and linear models.
