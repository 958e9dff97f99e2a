//! The HTTP service (API v1): axum on tokio over [`crate::store`].
//!
//! `router::app(state)` is the whole service as a `Router` (tests drive it without a
//! socket); [`serve`] binds it and shuts down gracefully on SIGTERM / ctrl-c.

pub mod dto;
pub mod error;
pub mod extract;
pub mod handlers;
pub mod metrics;
pub mod openapi;
pub mod router;
pub mod state;
pub mod tuning;

pub use router::app;
pub use state::{AppState, Engine, Limits};

use tokio::net::TcpListener;

/// Serves `state` on `listener` until `shutdown` resolves, then stops accepting,
/// lets in-flight requests finish, and asks background tuning runs to stop after
/// their current subject.
pub async fn serve_on(listener: TcpListener, state: AppState, shutdown: impl std::future::Future<Output = ()> + Send + 'static) -> std::io::Result<()> {
    let bg = state.clone();
    let shutdown = async move {
        shutdown.await;
        bg.stop_background();
    };
    axum::serve(listener, app(state)).with_graceful_shutdown(shutdown).await
}

/// Resolves on SIGTERM or ctrl-c.
pub async fn shutdown_signal() {
    let ctrl_c = async {
        let _ = tokio::signal::ctrl_c().await;
    };
    #[cfg(unix)]
    let term = async {
        match tokio::signal::unix::signal(tokio::signal::unix::SignalKind::terminate()) {
            Ok(mut s) => {
                s.recv().await;
            }
            Err(_) => std::future::pending::<()>().await,
        }
    };
    #[cfg(not(unix))]
    let term = std::future::pending::<()>();
    tokio::select! {
        _ = ctrl_c => {},
        _ = term => {},
    }
    tracing::info!("shutdown signal: finishing in-flight requests");
}
