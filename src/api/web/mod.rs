//! What a browser needs beside the JSON API: CORS for pages served elsewhere, compressed
//! responses, a request id on every response, the API reference at `/docs`.

use super::error::ApiError;
use axum::extract::{Path, Request};
use axum::http::{header, HeaderName, HeaderValue, Method};
use axum::middleware::Next;
use axum::response::{IntoResponse, Response};
use std::sync::{Arc, OnceLock};
use std::time::Duration;
use tower_http::cors::{AllowOrigin, CorsLayer};
use utoipa_swagger_ui::Config;

pub mod geometry;

pub const REQUEST_ID: HeaderName = HeaderName::from_static("x-request-id");

/// Longest request id echoed as sent; a longer one (or one with characters outside
/// visible ASCII) is replaced by a generated one, so a client cannot put arbitrary text
/// in the logs through it.
pub const REQUEST_ID_MAX: usize = 128;

/// The origins `--cors-origin` allows. `Off` (the default) adds no CORS headers, so a
/// page served from another origin cannot read the answers (the browser's rule).
#[derive(Clone, Debug, Default, PartialEq)]
pub enum CorsOrigins {
    #[default]
    Off,
    /// `--cors-origin '*'`: any origin. Tokens travel in `Authorization`, not cookies, so
    /// no credentials mode is needed and `*` is allowed by the CORS rules.
    Any,
    List(Vec<HeaderValue>),
}

impl CorsOrigins {
    /// From the values of `--cors-origin` (repeatable): `*`, or origins as a browser sends
    /// them, `scheme://host[:port]` without path, e.g. `http://localhost:3000`.
    pub fn parse(values: &[String]) -> Result<CorsOrigins, String> {
        if values.is_empty() {
            return Ok(CorsOrigins::Off);
        }
        if values.iter().any(|v| v == "*") {
            if values.len() > 1 {
                return Err("--cors-origin: '*' allows every origin and cannot be combined with others".into());
            }
            return Ok(CorsOrigins::Any);
        }
        let mut out = Vec::new();
        for v in values {
            out.push(parse_origin(v).map_err(|e| format!("--cors-origin {v:?}: {e}"))?);
        }
        Ok(CorsOrigins::List(out))
    }

    /// The layer, or None when CORS is off.
    pub fn layer(&self) -> Option<CorsLayer> {
        let allow = match self {
            CorsOrigins::Off => return None,
            CorsOrigins::Any => AllowOrigin::any(),
            CorsOrigins::List(list) => AllowOrigin::list(list.clone()),
        };
        Some(
            CorsLayer::new()
                .allow_origin(allow)
                .allow_methods([Method::GET, Method::POST, Method::PUT, Method::DELETE])
                .allow_headers([header::AUTHORIZATION, header::CONTENT_TYPE, HeaderName::from_static("idempotency-key"), REQUEST_ID])
                .expose_headers([REQUEST_ID, header::LOCATION, header::WWW_AUTHENTICATE])
                .max_age(Duration::from_secs(600)),
        )
    }
}

fn parse_origin(v: &str) -> Result<HeaderValue, String> {
    let (scheme, rest) = v.split_once("://").ok_or("not an origin: expected scheme://host[:port]")?;
    if scheme != "http" && scheme != "https" {
        return Err("the scheme must be http or https".into());
    }
    if rest.is_empty() || rest.contains(['/', '?', '#', '@']) || rest.chars().any(|c| c.is_whitespace() || c.is_control()) {
        return Err("an origin is scheme://host[:port], with no path, query, user or spaces".into());
    }
    let port = match rest.strip_prefix('[') {
        Some(v6) => {
            let (_, after) = v6.split_once(']').ok_or("an IPv6 host needs its closing ]")?;
            match after {
                "" => None,
                p => Some(p.strip_prefix(':').ok_or("after an IPv6 host only :port may follow")?),
            }
        }
        None => rest.split_once(':').map(|(_, p)| p),
    };
    if let Some(port) = port {
        if port.parse::<u16>().is_err() {
            return Err(format!("port {port:?} is not a number from 0 to 65535"));
        }
    }
    // Browsers send the origin's host in lower case.
    HeaderValue::from_str(&v.to_ascii_lowercase()).map_err(|e| e.to_string())
}

fn acceptable_id(v: &HeaderValue) -> bool {
    let b = v.as_bytes();
    !b.is_empty() && b.len() <= REQUEST_ID_MAX && b.iter().all(|c| (0x21..=0x7e).contains(c))
}

/// 32 hex digits from the OS's random source.
pub fn new_request_id() -> HeaderValue {
    let mut b = [0u8; 16];
    // A failing OS random source leaves zeros: the id still answers, it is only not unique.
    let _ = getrandom::fill(&mut b);
    HeaderValue::from_str(&crate::util::hex(&b)).expect("hex is a valid header value")
}

/// Every response carries `x-request-id`: the request's own when it sent an acceptable
/// one, else a new one; the request continues with the same value, so the log span
/// (router.rs) shows it.
pub async fn request_id(mut req: Request, next: Next) -> Response {
    let id = match req.headers().get(&REQUEST_ID) {
        Some(v) if acceptable_id(v) => v.clone(),
        _ => new_request_id(),
    };
    req.headers_mut().insert(REQUEST_ID, id.clone());
    let mut resp = next.run(req).await;
    resp.headers_mut().insert(REQUEST_ID, id);
    resp
}

/// Where `/docs` loads the document from (this server, the same bytes as `legforce openapi`
/// gives as YAML).
pub const DOCS_SPEC: &str = "/docs/openapi.json";

/// What the browser may load on the pages this server serves: its own files only (and
/// data: images, Swagger UI's icons), calls to this server only. This is what keeps `/docs`
/// and `/` offline even if a bundled script tried to reach elsewhere: the browser refuses.
pub const CSP: &str = "default-src 'self'; img-src 'self' data:; style-src 'self' 'unsafe-inline'; script-src 'self'; connect-src 'self'; frame-ancestors 'none'; base-uri 'self'; form-action 'none'";

fn docs_config() -> Arc<Config<'static>> {
    static C: OnceLock<Arc<Config<'static>>> = OnceLock::new();
    C.get_or_init(|| {
        // validator_url "none": Swagger UI would otherwise send the document to an online
        // validator for its badge. The token typed into "Authorize" stays in the page
        // (persistAuthorization off, so not in localStorage).
        Arc::new(Config::new([DOCS_SPEC]).validator_url("none").try_it_out_enabled(true).persist_authorization(false).display_operation_id(false))
    })
    .clone()
}

fn spec_json() -> &'static str {
    static S: OnceLock<String> = OnceLock::new();
    S.get_or_init(|| super::openapi::json().to_string())
}

fn page(content_type: &str, bytes: impl Into<axum::body::Body>) -> Response {
    (
        [
            (header::CONTENT_TYPE, HeaderValue::from_str(content_type).unwrap_or(HeaderValue::from_static("application/octet-stream"))),
            (header::CONTENT_SECURITY_POLICY, HeaderValue::from_static(CSP)),
            (header::X_CONTENT_TYPE_OPTIONS, HeaderValue::from_static("nosniff")),
        ],
        bytes.into(),
    )
        .into_response()
}

/// `GET /docs` and `/docs/`: Swagger UI's page, with a `<base>` so that its relative
/// asset paths resolve under /docs/ whether or not the URL ends in a slash.
pub async fn docs_index() -> Response {
    docs_file(Path(String::new())).await
}

/// `GET /docs/{file}`: Swagger UI's files from the binary (utoipa-swagger-ui's vendored
/// copy, embedded at build time) and the OpenAPI document.
pub async fn docs_file(Path(file): Path<String>) -> Response {
    if file == DOCS_SPEC.trim_start_matches("/docs/") {
        return page("application/json", spec_json());
    }
    match utoipa_swagger_ui::serve(&file, docs_config()) {
        Ok(Some(f)) if file.is_empty() || file == "index.html" => {
            let html = String::from_utf8_lossy(&f.bytes).replacen("<head>", "<head>\n    <base href=\"/docs/\">", 1);
            page("text/html; charset=utf-8", html)
        }
        Ok(Some(f)) => page(&f.content_type, f.bytes.into_owned()),
        Ok(None) => ApiError::NotFound(format!("no file /docs/{file}")).into_response(),
        Err(e) => ApiError::Internal(format!("swagger ui: {e}")).into_response(),
    }
}

/// The results page's files, in the binary (no build step, no network).
const INDEX_HTML: &str = include_str!("static/index.html");
const APP_JS: &str = include_str!("static/app.js");
const STYLE_CSS: &str = include_str!("static/style.css");

/// `GET /`: the results page (open: the token is typed into the page, which sends it).
pub async fn index() -> Response {
    page("text/html; charset=utf-8", INDEX_HTML)
}

/// `GET /web/{file}`: the page's script and style sheet.
pub async fn web_file(Path(file): Path<String>) -> Response {
    match file.as_str() {
        "app.js" => page("text/javascript; charset=utf-8", APP_JS),
        "style.css" => page("text/css; charset=utf-8", STYLE_CSS),
        _ => ApiError::NotFound(format!("no file /web/{file}")).into_response(),
    }
}

/// The validation report's figures as `legforce validate` committed them (docs/validation).
const FIGURES: [(&str, &str); 4] = [
    ("figure_4_5.svg", include_str!("../../../docs/validation/figure_4_5.svg")),
    ("factors_vs_table_4_2.svg", include_str!("../../../docs/validation/factors_vs_table_4_2.svg")),
    ("knee_capacity.svg", include_str!("../../../docs/validation/knee_capacity.svg")),
    ("belt_sensitivity.svg", include_str!("../../../docs/validation/belt_sensitivity.svg")),
];

/// `GET /web/validation/{file}`: a figure of the validation report, for the page's second view.
pub async fn validation_figure(Path(file): Path<String>) -> Response {
    match FIGURES.iter().find(|(name, _)| *name == file) {
        Some((_, svg)) => page("image/svg+xml", *svg),
        None => ApiError::NotFound(format!("no figure /web/validation/{file} (the report's figures: {})", FIGURES.map(|f| f.0).join(", "))).into_response(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn origins_parse_or_are_refused_with_the_reason() {
        assert_eq!(CorsOrigins::parse(&[]).unwrap(), CorsOrigins::Off);
        assert_eq!(CorsOrigins::parse(&["*".into()]).unwrap(), CorsOrigins::Any);
        assert_eq!(
            CorsOrigins::parse(&["http://localhost:3000".into(), "https://Lab.Example.org".into(), "http://[::1]:8000".into()]).unwrap(),
            CorsOrigins::List(vec![HeaderValue::from_static("http://localhost:3000"), HeaderValue::from_static("https://lab.example.org"), HeaderValue::from_static("http://[::1]:8000")])
        );
        for bad in ["localhost:3000", "ftp://x", "http://x/path", "http://", "http://x:99999", "http://x:ab", "http://a b", "http://[::1"] {
            let e = CorsOrigins::parse(&[bad.into()]).unwrap_err();
            assert!(e.starts_with("--cors-origin"), "{bad}: {e}");
        }
        assert!(CorsOrigins::parse(&["*".into(), "http://x".into()]).is_err());
    }

    #[test]
    fn request_ids_are_echoed_only_when_plain_and_short() {
        assert!(acceptable_id(&HeaderValue::from_static("abc-123_XYZ")));
        assert!(!acceptable_id(&HeaderValue::from_static("")));
        assert!(!acceptable_id(&HeaderValue::from_static("has space")));
        assert!(!acceptable_id(&HeaderValue::from_str(&"a".repeat(REQUEST_ID_MAX + 1)).unwrap()));
        let a = new_request_id();
        assert_eq!(a.len(), 32);
        assert_ne!(a, new_request_id());
    }
}
