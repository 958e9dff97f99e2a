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

/// Resolves on SIGTERM or SIGINT (ctrl-c). The handlers are installed when this is
/// called (inside the runtime), so a signal right after start-up is not lost; call it
/// before announcing the listener.
pub fn shutdown_signal() -> impl std::future::Future<Output = ()> + Send + 'static {
    #[cfg(unix)]
    let signals = {
        use tokio::signal::unix::{signal, SignalKind};
        (signal(SignalKind::terminate()), signal(SignalKind::interrupt()))
    };
    async move {
        #[cfg(unix)]
        match signals {
            (Ok(mut term), Ok(mut int)) => {
                tokio::select! {
                    _ = term.recv() => {},
                    _ = int.recv() => {},
                }
            }
            _ => {
                let _ = tokio::signal::ctrl_c().await;
            }
        }
        #[cfg(not(unix))]
        let _ = tokio::signal::ctrl_c().await;
        tracing::info!("shutdown signal: finishing in-flight requests");
    }
}
