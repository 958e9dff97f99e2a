//! A request that openapi.yaml calls valid is not refused, except by a rule the
//! spec's `PredictionRequest` description lists. Requests are drawn at random from
//! the schema itself (ranges, enums, optional fields, `oneOf` branches, as the spec
//! states them, not as the code does), checked valid against the schema, and sent
//! through the parser, `validate` and the model-dependent checks.

mod common;
mod http_common;

use common::Rng;
use http_common::{component, spec, validate};
use legforce::model::Model;
use legforce::tasks::PredictionRequest;
use serde_json::{json, Map, Value};

fn resolve(s: &Value) -> &Value {
    match s.get("$ref").and_then(Value::as_str) {
        Some(r) => resolve(&spec()["components"]["schemas"][r.rsplit('/').next().unwrap()]),
        None => s,
    }
}

/// A random instance of `schema`. `skip` names properties left out (service-only ones).
fn draw(rng: &mut Rng, schema: &Value, skip: &[&str]) -> Value {
    let s = resolve(schema);
    if let Some(alts) = s.get("oneOf").and_then(Value::as_array) {
        let non_null: Vec<&Value> = alts.iter().filter(|a| a.get("type") != Some(&json!("null"))).collect();
        let pick = (rng.next_u64() % non_null.len() as u64) as usize;
        return draw(rng, non_null[pick], skip);
    }
    if let Some(e) = s.get("enum").and_then(Value::as_array) {
        return e[(rng.next_u64() % e.len() as u64) as usize].clone();
    }
    let ty = match s.get("type") {
        Some(Value::String(t)) => t.as_str(),
        Some(Value::Array(ts)) => ts.iter().filter_map(Value::as_str).find(|t| *t != "null").unwrap_or("null"),
        _ => "object",
    };
    let num = |rng: &mut Rng, s: &Value| {
        let lo = s.get("minimum").or_else(|| s.get("exclusiveMinimum")).and_then(Value::as_f64).unwrap_or(-1e3);
        let hi = s.get("maximum").and_then(Value::as_f64).unwrap_or(1e3);
        let x = rng.uniform(lo, hi);
        if s.get("exclusiveMinimum").is_some() && x <= lo { hi } else { x }
    };
    match ty {
        "number" => json!(num(rng, s)),
        "integer" => json!(num(rng, s).round() as i64),
        "boolean" => json!(rng.chance(0.5)),
        "array" => {
            let n = s.get("minItems").and_then(Value::as_u64).unwrap_or(0) as usize + (rng.next_u64() % 3) as usize;
            let n = s.get("maxItems").and_then(Value::as_u64).map_or(n, |m| n.min(m as usize));
            let items: Vec<Value> = (0..n).map(|_| draw(rng, &s["items"], skip)).collect();
            if s.get("uniqueItems") == Some(&json!(true)) {
                let mut u: Vec<Value> = Vec::new();
                for i in items {
                    if !u.contains(&i) {
                        u.push(i);
                    }
                }
                return Value::Array(u);
            }
            Value::Array(items)
        }
        "object" => {
            let mut o = Map::new();
            let required: Vec<&str> = s.get("required").and_then(Value::as_array).map(|r| r.iter().filter_map(Value::as_str).collect()).unwrap_or_default();
            if let Some(props) = s.get("properties").and_then(Value::as_object) {
                for (k, p) in props {
                    if skip.contains(&k.as_str()) || !(required.contains(&k.as_str()) || rng.chance(0.5)) {
                        continue;
                    }
                    o.insert(k.clone(), draw(rng, p, skip));
                }
            }
            if let (Some(names), Some(values)) = (s.pointer("/propertyNames/enum").and_then(Value::as_array), s.get("additionalProperties")) {
                for _ in 0..(rng.next_u64() % 3) {
                    let k = names[(rng.next_u64() % names.len() as u64) as usize].as_str().unwrap().to_string();
                    o.insert(k, draw(rng, values, skip));
                }
            }
            Value::Object(o)
        }
        other => panic!("the generator has no rule for type {other}: {s}"),
    }
}

/// The cross-field rules of the spec's PredictionRequest description, as the fields they name.
fn documented_rule(field: &str, reason: &str) -> bool {
    let f = field;
    f == "power"
        || ((f == "seat_friction" || f == "seat_point_fraction") && reason.contains("only applies with"))
        || f.starts_with("bounds.")
        || f.ends_with(".right") || f.ends_with(".left")
        || (f.starts_with("loads[") && reason.contains("exceeds"))
        || (f == "foot_centre_calcn_m" && reason.contains("exceeds"))
        || (f == "emg_use" && (reason.contains("emg") || reason.contains("minmax")))
}

#[test]
fn schema_valid_requests_are_accepted_but_for_the_documented_rules() {
    let description = resolve(&component("PredictionRequest"))["description"].as_str().unwrap().to_string();
    for words in ["`power` only with the polynomial criterion", "`seat_friction` and `seat_point_fraction` only with the seat", "`bounds`", "`emg_use` with `emg`", "a model posture for every leg", "magnitudes"] {
        assert!(description.contains(words), "the spec's PredictionRequest description no longer lists {words:?}");
    }
    let model = Model::embedded();
    let mut rng = Rng::new(20261215);
    let (mut accepted, mut solved, mut by_rule) = (0, 0, std::collections::BTreeMap::<String, usize>::new());
    let mut failures: Vec<String> = Vec::new();
    for i in 0..1000 {
        let mut v = draw(&mut rng, &component("PredictionRequest"), &["subject_id", "profile", "session_id", "trial"]);
        // The seat's options need the seat (a cross-field rule): keep a fifth of the
        // requests that break it (the rule is exercised), mend the others.
        let seated = v.get("seat").map_or(v.get("task").is_some(), |s| s == "thigh");
        if !seated && rng.chance(0.8) {
            if let Some(o) = v.as_object_mut() {
                o.remove("seat_friction");
                o.remove("seat_point_fraction");
            }
        }
        // The same for the EMG fields: emg_use goes with emg (a cross-field rule).
        if v.get("emg").is_some() != v.get("emg_use").is_some() && rng.chance(0.8) {
            if let Some(o) = v.as_object_mut() {
                o.remove("emg");
                o.remove("emg_use");
            }
        }
        // and "track" follows the min/max level only
        let minmax = v.get("criterion").map_or(true, |c| c == "minmax");
        if !minmax && v.get("emg_use") == Some(&json!("track")) && rng.chance(0.8) {
            v["emg_use"] = json!("lower_bounds");
        }
        validate(&v, &component("PredictionRequest"), &format!("request {i}")).unwrap_or_else(|e| panic!("the generator drew an invalid request: {e}\n{v}"));
        let refusal = legforce::input::from_value::<PredictionRequest>(v.clone()).and_then(|r| r.validate().and_then(|_| r.load_case(&model).map(|_| ())));
        match refusal {
            Ok(()) => {
                accepted += 1;
                let req: PredictionRequest = legforce::input::from_value(v.clone()).unwrap();
                match legforce::tasks::predict(&model, &req) {
                    Ok(_) => solved += 1,
                    // Muscles only pull: at some postures their moment arms cannot produce the
                    // demand, or upper bounds forbid it. An answer (documented), naming the coordinates.
                    Err(e) if e.field == "(problem)" && e.reason.contains("infeasible") && e.reason.contains("conflict at dofs") => {
                        *by_rule.entry("(problem) infeasible".into()).or_default() += 1
                    }
                    Err(e) => {
                        failures.push(format!("{e}\n{v}"));
                    }
                }
            }
            Err(e) => {
                assert!(documented_rule(&e.field, &e.reason), "a schema-valid request refused outside the documented rules: {e}\n{v}");
                let key = e.field.split(['.', '[']).next().unwrap().to_string();
                *by_rule.entry(key).or_default() += 1;
            }
        }
    }
    for f in &failures {
        println!("NO ANSWER: {f}");
    }
    assert!(failures.is_empty(), "{} schema-valid requests accepted by validate have no answer", failures.len());
    println!("1000 schema-valid requests: {accepted} accepted ({solved} solved), refused by documented rules: {by_rule:?}");
    // Not vacuous: a fair share reaches the solver.
    assert!(solved >= 200, "{solved} of 1000 solved: the generator mostly exercises refusals");
}
