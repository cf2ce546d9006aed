//! The frequency module: receptances, transmissibilities, steady states and frequency
//! response functions against the 50-digit reference data and closed forms.

mod response;
