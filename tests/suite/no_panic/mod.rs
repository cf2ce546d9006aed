//! No public function panics or returns a silent NaN on arbitrary input, and sizes that
//! cannot be allocated are typed errors: every call gives `Err(VibrationError)` or a
//! value it documents.

mod adaptive;
mod frequency;
mod modal;
mod models;
mod structures;
mod too_large;
