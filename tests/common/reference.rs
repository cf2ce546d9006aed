//! Reading the 50-digit reference data in `tests/data/reference/` (JSON Lines; see its
//! README).

use serde_json::Value;
use vibration::Real;

/// Every row of `file`.
pub fn rows(file: &str) -> Vec<Value> {
    let path = format!("{}/tests/data/reference/{file}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    text.lines()
        .filter(|l| !l.trim().is_empty())
        .map(|l| serde_json::from_str(l).expect("valid JSON line"))
        .collect()
}

/// The number `key` of `row`.
pub fn num(row: &Value, key: &str) -> f64 {
    row[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{}: {key} missing", row["id"]))
}

/// The number `key` of `row`, rounded to `T`.
pub fn lit<T: Real>(row: &Value, key: &str) -> T {
    T::lit(num(row, key))
}

/// The list of numbers `key` of `row`.
pub fn list(row: &Value, key: &str) -> Vec<f64> {
    row[key]
        .as_array()
        .unwrap_or_else(|| panic!("{}: {key} missing", row["id"]))
        .iter()
        .map(|x| x.as_f64().expect("a number"))
        .collect()
}
