//! `openapi.yaml`, generated from the handlers' and wire types' annotations.
//! `tests/openapi.rs` fails when the committed file differs from [`yaml`];
//! regenerate with `legforce openapi > openapi.yaml` (or `UPDATE_OPENAPI=1 cargo test --test openapi`).

use super::dto::*;
use super::handlers::{emg_sessions, health, injury, model, predictions, sessions, strength, subjects, tokens, tuning_runs};
use utoipa::openapi::path::Operation;
use utoipa::openapi::response::ResponseBuilder;
use utoipa::openapi::security::{HttpAuthScheme, HttpBuilder, SecurityScheme};
use utoipa::openapi::{ContentBuilder, Ref, RefOr};
use utoipa::{Modify, OpenApi};

#[derive(OpenApi)]
#[openapi(
    info(
        title = "legforce",
        description = "Lower-extremity muscle forces during emergency braking and bracing (Delp 1990 leg, min/max recruitment, per-subject strength tuning).\n\n\
Units are SI with the unit in the field name (_N, _Nm, _cm, _kg, _deg); GET /v1/model lists the sign conventions. \
Every error is application/problem+json (RFC 9457) with type, title, status, detail, and for invalid input `field` and `errors` naming the field at fault.\n\n\
Authentication: `Authorization: Bearer <token>`, scopes read < write < admin (each implies the ones before). \
Open without a token: /healthz, /readyz, GET /v1/model. A missing or unknown token is 401, a token without the scope 403, decided before the body is read.\n\n\
Limits: JSON bodies up to 2 MiB (413; POST /v1/subjects/{subject_id}/emg-sessions: 64 MiB), a per-request time limit (503), at most 1000 requests per batch.",
        version = "1.0.0"
    ),
    servers((url = "http://127.0.0.1:8080", description = "The local default: `legforce serve` listens on 127.0.0.1:8080 unless `--addr` says otherwise")),
    paths(
        health::healthz, health::readyz, health::metrics, model::get,
        subjects::create, subjects::list, subjects::get, subjects::update, subjects::delete,
        sessions::create, sessions::list, sessions::get, emg_sessions::create,
        strength::tune_subject, strength::list, strength::current, strength::version, strength::tune_inline,
        tuning_runs::create, tuning_runs::get,
        predictions::post, predictions::batch, injury::post, crate::api::web::geometry::post,
        tokens::list, tokens::create, tokens::revoke,
    ),
    // The moment-arms request and response belong to the CLI (`legforce moment-arms`);
    // they are listed so that clients generated from this document have their types too.
    components(schemas(Problem, FieldProblem, crate::tasks::moment_arms::MomentArmRequest, crate::tasks::moment_arms::MomentArmResponse)),
    modifiers(&Standard)
)]
pub struct ApiDoc;

/// Adds the bearer scheme and the problem responses every operation can give, a short
/// `summary` on every operation and `security: []` on the open routes.
struct Standard;

/// The routes that take no token (`api/router.rs`). Every other operation names its scope in
/// `#[utoipa::path(security(...))]`; one that names none and is not listed here is left without
/// `security`, which `redocly lint` (rule `security-defined`) reports.
const OPEN: &[(&str, &str)] = &[("get", "/healthz"), ("get", "/readyz"), ("get", "/v1/model")];

/// Summaries for the operations whose doc comment's first sentence does not shorten well, or
/// that have no doc comment (keyed by the final operationId).
const SUMMARIES: &[(&str, &str)] = &[
    ("model_get", "The model's muscles, coordinates and sign conventions"),
    ("subjects_list", "Lists subjects"),
    ("subjects_get", "One subject"),
    ("sessions_list", "Lists a subject's sessions"),
    ("sessions_get", "One session"),
    ("sessions_create_from_emg", "Processes raw EMG recordings into a session"),
    ("strength_tune_subject", "Tunes a subject's strength into a new profile version"),
    ("tuning_runs_create", "Starts a tuning run over subjects with newer sessions"),
    ("tokens_list", "Lists tokens (never the secret)"),
    ("tokens_revoke", "Revokes a token"),
];

/// Summaries longer than this are shortened (redocly and most renderers show the summary as a
/// one-line title); one that stays longer fails the test below: give it an entry in [`SUMMARIES`].
const SUMMARY_MAX: usize = 60;

/// A one-line summary from a doc comment's first paragraph: its first sentence without
/// parentheticals or the closing full stop, cut at the first `:` or `;` (then `,`) while over
/// [`SUMMARY_MAX`] characters.
fn short_summary(text: &str) -> String {
    let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
    let sentence = match text.find(". ") {
        Some(i) => &text[..i],
        None => text.as_str(),
    };
    let mut out = String::new();
    let mut depth = 0usize;
    for c in sentence.chars() {
        match c {
            '(' => depth += 1,
            ')' if depth > 0 => depth -= 1,
            _ if depth == 0 => out.push(c),
            _ => {}
        }
    }
    let mut out = out.split_whitespace().collect::<Vec<_>>().join(" ").replace(" ,", ",").replace(" ;", ";");
    for seps in [&[": ", "; "][..], &[", "][..]] {
        if out.chars().count() > SUMMARY_MAX {
            if let Some(i) = seps.iter().filter_map(|sep| out.find(sep)).min() {
                out.truncate(i);
            }
        }
    }
    out.trim_end_matches(['.', ' ']).to_string()
}

/// Gives `op` a short summary; when that drops text of the doc comment's first paragraph
/// (which utoipa puts in `summary`), the paragraph moves to the front of `description`.
fn summarise(op: &mut Operation) {
    let id = op.operation_id.clone().unwrap_or_default();
    let doc = op.summary.take().unwrap_or_default();
    let short = match SUMMARIES.iter().find(|(k, _)| *k == id) {
        Some((_, s)) => s.to_string(),
        None => short_summary(&doc),
    };
    let doc = doc.trim();
    if !doc.is_empty() && doc.trim_end_matches('.') != short {
        op.description = Some(match op.description.take() {
            Some(rest) if !rest.trim().is_empty() => format!("{doc}\n\n{rest}"),
            _ => doc.to_string(),
        });
    }
    op.summary = (!short.is_empty()).then_some(short);
}

fn problem(description: &str) -> RefOr<utoipa::openapi::Response> {
    RefOr::T(
        ResponseBuilder::new()
            .description(description)
            .content("application/problem+json", ContentBuilder::new().schema(Some(Ref::from_schema_name("Problem"))).build())
            .build(),
    )
}

fn add(op: &mut Operation, status: &str, description: &str) {
    op.responses.responses.entry(status.to_string()).or_insert_with(|| problem(description));
}

impl Modify for Standard {
    fn modify(&self, api: &mut utoipa::openapi::OpenApi) {
        let components = api.components.get_or_insert_with(Default::default);
        components.add_security_scheme(
            "bearer",
            SecurityScheme::Http(HttpBuilder::new().scheme(HttpAuthScheme::Bearer).description(Some("An opaque token from `legforce token create`")).build()),
        );
        for (path, item) in api.paths.paths.iter_mut() {
            let ops = [("get", &mut item.get), ("put", &mut item.put), ("post", &mut item.post), ("delete", &mut item.delete)];
            for (method, op) in ops.into_iter().filter_map(|(m, op)| Some((m, op.as_mut()?))) {
                // utoipa names operations after the handler fn (`list`, `get`, ...), which repeat
                // across modules; prefix the tag so every operationId is unique.
                if let (Some(tag), Some(id)) = (op.tags.as_ref().and_then(|t| t.first()), op.operation_id.as_mut()) {
                    *id = format!("{}_{id}", tag.replace(' ', "_"));
                }
                summarise(op);
                if op.security.is_none() && OPEN.contains(&(method, path.as_str())) {
                    op.security = Some(Vec::new());
                }
                if op.security.as_ref().is_some_and(|s| !s.is_empty()) {
                    add(op, "401", "No token, a malformed Authorization header, or an unknown token");
                    add(op, "403", "The token lacks the scope");
                }
                if op.request_body.is_some() {
                    add(op, "400", "Malformed JSON (including numbers beyond f64 such as 1e309)");
                    add(op, "413", "Body over 2 MiB");
                    add(op, "415", "Content-Type is not JSON");
                    add(op, "422", "A field is missing, of the wrong type or out of range; `field` names it");
                }
                if path.contains('{') {
                    add(op, "404", "No such subject, session, profile, run or token");
                }
                if op.parameters.as_ref().is_some_and(|ps| ps.iter().any(|p| p.name == "limit")) {
                    add(op, "422", "Bad limit or cursor");
                }
                if path != "/healthz" {
                    add(op, "503", "The request took longer than the time limit, or the database is unreachable");
                }
                add(op, "500", "Internal error (the cause is in the server log)");
            }
        }
    }
}

pub fn yaml() -> String {
    ApiDoc::openapi().to_yaml().expect("the OpenAPI document serialises")
}

pub fn json() -> serde_json::Value {
    serde_json::to_value(ApiDoc::openapi()).expect("the OpenAPI document serialises")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn summaries_are_first_sentences_cut_short() {
        assert_eq!(short_summary("Liveness: the process answers."), "Liveness: the process answers");
        assert_eq!(short_summary("Creates a subject. Segment lengths must be 0.5..2 times the model's baseline."), "Creates a subject");
        assert_eq!(
            short_summary("Tunes strength from inline data (a subjects/ file's shape) and answers the result;\nnothing is stored."),
            "Tunes strength from inline data and answers the result"
        );
        assert_eq!(short_summary("Prometheus text exposition: `legforce_http_requests_total{method,route,status}`,\n`legforce_http_request_duration_seconds` (histogram by method and route)."), "Prometheus text exposition");
    }

    /// What `redocly lint` (recommended) checks with `operation-summary` and `security-defined`,
    /// for machines without npm (`tools/openapi_clients/check.sh` runs the real linter).
    #[test]
    fn every_operation_has_a_short_summary_and_security() {
        let doc = json();
        assert_eq!(doc["servers"][0]["url"], "http://127.0.0.1:8080");
        let mut open = Vec::new();
        for (path, item) in doc["paths"].as_object().unwrap() {
            for (method, op) in item.as_object().unwrap() {
                let summary = op["summary"].as_str().unwrap_or_else(|| panic!("{method} {path}: no summary"));
                assert!(!summary.is_empty() && summary.chars().count() <= SUMMARY_MAX && !summary.contains('\n'), "{method} {path}: summary {summary:?} is not one line of 1 to {SUMMARY_MAX} characters (give the operation an entry in SUMMARIES)");
                assert_ne!(Some(summary), op["operationId"].as_str(), "{method} {path}");
                let security = op["security"].as_array().unwrap_or_else(|| panic!("{method} {path}: no security"));
                if security.is_empty() {
                    open.push((method.as_str(), path.as_str()));
                }
            }
        }
        open.sort();
        let mut expected = OPEN.to_vec();
        expected.sort();
        assert_eq!(open, expected);
    }
}
