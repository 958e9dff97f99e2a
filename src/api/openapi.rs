//! `openapi.yaml`, generated from the handlers' and wire types' annotations.
//! `tests/openapi.rs` fails when the committed file differs from [`yaml`];
//! regenerate with `legforce openapi > openapi.yaml` (or `UPDATE_OPENAPI=1 cargo test --test openapi`).

use super::dto::*;
use super::handlers::{emg_sessions, health, model, predictions, sessions, strength, subjects, tuning_runs};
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
    paths(
        health::healthz, health::readyz, health::metrics, model::get,
        subjects::create, subjects::list, subjects::get, subjects::update, subjects::delete,
        sessions::create, sessions::list, sessions::get, emg_sessions::create,
        strength::tune_subject, strength::list, strength::current, strength::version, strength::tune_inline,
        tuning_runs::create, tuning_runs::get,
        predictions::post, predictions::batch,
    ),
    components(schemas(Problem, FieldProblem)),
    modifiers(&Standard)
)]
pub struct ApiDoc;

/// Adds the bearer scheme and the problem responses every operation can give.
struct Standard;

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
            let ops = [&mut item.get, &mut item.put, &mut item.post, &mut item.delete];
            for op in ops.into_iter().flatten() {
                // utoipa names operations after the handler fn (`list`, `get`, ...), which repeat
                // across modules; prefix the tag so every operationId is unique.
                if let (Some(tag), Some(id)) = (op.tags.as_ref().and_then(|t| t.first()), op.operation_id.as_mut()) {
                    *id = format!("{}_{id}", tag.replace(' ', "_"));
                }
                if op.security.is_some() {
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
                    add(op, "404", "No such subject, session, profile or run");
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
