//! Reading user JSON with errors that name the field at fault.
//!
//! Requests are parsed to `serde_json::Value` first and read through these
//! helpers, so every refusal says which field (`postures[2].knee_angle`) and
//! why, rather than serde's line and column.

use serde_json::{Map, Value};
use thiserror::Error;

/// A bad input value: the field path and the reason.
#[derive(Clone, Debug, Error, PartialEq)]
#[error("{field}: {reason}")]
pub struct FieldError {
    pub field: String,
    pub reason: String,
}

impl FieldError {
    pub fn new(field: impl Into<String>, reason: impl Into<String>) -> FieldError {
        FieldError { field: field.into(), reason: reason.into() }
    }
}

impl From<crate::model::ModelError> for FieldError {
    fn from(e: crate::model::ModelError) -> FieldError {
        match e {
            crate::model::ModelError::Invalid { field, reason } => FieldError { field, reason },
            other => FieldError::new("model", other.to_string()),
        }
    }
}

pub fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_string()
    } else {
        format!("{prefix}.{key}")
    }
}

/// Parse JSON text; a syntax error is reported against the whole body.
pub fn parse(text: &str) -> Result<Value, FieldError> {
    serde_json::from_str(text).map_err(|e| FieldError::new("(body)", format!("not valid JSON: {e}")))
}

pub fn object<'a>(v: &'a Value, field: &str) -> Result<&'a Map<String, Value>, FieldError> {
    v.as_object().ok_or_else(|| FieldError::new(field, format!("must be an object, got {}", kind(v))))
}

pub fn array<'a>(v: &'a Value, field: &str) -> Result<&'a Vec<Value>, FieldError> {
    v.as_array().ok_or_else(|| FieldError::new(field, format!("must be an array, got {}", kind(v))))
}

/// A finite number. Strings such as "NaN" or "Infinity" are refused by name.
pub fn number(v: &Value, field: &str) -> Result<f64, FieldError> {
    match v {
        Value::Number(n) => match n.as_f64() {
            Some(x) if x.is_finite() => Ok(x),
            _ => Err(FieldError::new(field, "must be a finite number")),
        },
        Value::String(s) => {
            let l = s.trim().to_ascii_lowercase();
            if ["nan", "inf", "+inf", "-inf", "infinity", "+infinity", "-infinity"].contains(&l.as_str()) {
                Err(FieldError::new(field, format!("must be a finite number, got \"{s}\"")))
            } else {
                Err(FieldError::new(field, format!("must be a number, got the string \"{s}\"")))
            }
        }
        other => Err(FieldError::new(field, format!("must be a number, got {}", kind(other)))),
    }
}

pub fn string<'a>(v: &'a Value, field: &str) -> Result<&'a str, FieldError> {
    v.as_str().ok_or_else(|| FieldError::new(field, format!("must be a string, got {}", kind(v))))
}

pub fn required<'a>(obj: &'a Map<String, Value>, key: &str, prefix: &str) -> Result<&'a Value, FieldError> {
    match obj.get(key) {
        Some(Value::Null) | None => Err(FieldError::new(join(prefix, key), "is required")),
        Some(v) => Ok(v),
    }
}

pub fn optional<'a>(obj: &'a Map<String, Value>, key: &str) -> Option<&'a Value> {
    obj.get(key).filter(|v| !v.is_null())
}

/// Refuse keys outside `allowed`, naming the first unknown one.
pub fn only_keys(obj: &Map<String, Value>, allowed: &[&str], prefix: &str) -> Result<(), FieldError> {
    match obj.keys().find(|k| !allowed.contains(&k.as_str())) {
        Some(k) => Err(FieldError::new(join(prefix, k), format!("unknown field (expected one of: {})", allowed.join(", ")))),
        None => Ok(()),
    }
}

fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn numbers_refuse_non_finite_by_name() {
        assert!(number(&json!("NaN"), "a.b").unwrap_err().reason.contains("finite"));
        assert!(number(&json!("Infinity"), "a.b").unwrap_err().reason.contains("finite"));
        assert_eq!(number(&json!("12"), "x").unwrap_err().field, "x");
        assert_eq!(number(&json!(1.5), "x").unwrap(), 1.5);
    }

    #[test]
    fn unknown_keys_are_named() {
        let v = json!({"a": 1, "zz": 2});
        let e = only_keys(v.as_object().unwrap(), &["a"], "p").unwrap_err();
        assert_eq!(e.field, "p.zz");
    }
}
