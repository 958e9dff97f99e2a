//! The HTTP service (API v1): axum on tokio over [`crate::store`].
//!
//! `router::app(state)` is the whole service as a `Router` (tests drive it without a
//! socket); [`serve_with`] serves it on a listener with connection limits and shuts
//! down gracefully when told (SIGTERM / ctrl-c: [`shutdown_signal`]).

pub mod dto;
pub mod error;
pub mod extract;
pub mod handlers;
pub mod metrics;
pub mod openapi;
pub mod router;
pub mod state;
pub mod tuning;
pub mod web;

pub use router::app;
pub use state::{AppState, Engine, Limits};

use axum::body::Body;
use hyper_util::rt::{TokioIo, TokioTimer};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;
use tokio::net::{TcpListener, TcpStream};
use tokio::sync::{watch, OwnedSemaphorePermit, Semaphore};
use tower::ServiceExt;

/// Connection limits of [`serve_with`] (flags of `legforce serve`; docs/service.md,
/// "Connections, timeouts and start-up").
#[derive(Clone, Debug)]
pub struct ConnLimits {
    /// A connection must deliver a complete request head within this time of the server
    /// starting to wait for one, or it is closed. The same timer runs while a keep-alive
    /// connection waits for its next request, so it is also the idle timeout (hyper
    /// starts it whenever it waits for a request head).
    pub header_timeout: Duration,
    /// Most client connections open at once. At the cap a new client replaces the oldest
    /// connection that has no request being handled (idle, or its head still arriving);
    /// when all are handling requests, it waits (in the listen backlog) for one to finish.
    pub max_connections: usize,
    /// After the shutdown signal: how long connections have to complete a request they
    /// have started to send; then every connection without a request being handled is closed.
    pub shutdown_drain: Duration,
    /// After the shutdown signal: the longest the server waits for requests being
    /// handled; then it exits whatever is still running.
    pub shutdown_grace: Duration,
}

impl Default for ConnLimits {
    fn default() -> Self {
        ConnLimits {
            header_timeout: Duration::from_secs(10),
            max_connections: 512,
            shutdown_drain: Duration::from_secs(2),
            shutdown_grace: Duration::from_secs(30),
        }
    }
}

/// File descriptors the process keeps beside client connections (database, WAL,
/// listener, runtime, logs).
pub const FD_RESERVE: u64 = 64;

/// Raises the soft RLIMIT_NOFILE to the hard limit where it is lower, and fits the
/// connection cap under it (leaving [`FD_RESERVE`]). Returns the cap to use and a line
/// for the log.
pub fn fit_connection_cap(requested: usize) -> (usize, String) {
    #[cfg(unix)]
    {
        // SAFETY: getrlimit/setrlimit read and write the struct passed; no other preconditions.
        let mut rl: libc::rlimit = unsafe { std::mem::zeroed() };
        if unsafe { libc::getrlimit(libc::RLIMIT_NOFILE, &mut rl) } != 0 {
            return (requested, format!("connections capped at {requested} (RLIMIT_NOFILE unknown)"));
        }
        let before = rl.rlim_cur;
        if rl.rlim_cur < rl.rlim_max {
            let raised = libc::rlimit { rlim_cur: rl.rlim_max, rlim_max: rl.rlim_max };
            if unsafe { libc::setrlimit(libc::RLIMIT_NOFILE, &raised) } == 0 {
                rl.rlim_cur = rl.rlim_max;
            }
        }
        let room = rl.rlim_cur.saturating_sub(FD_RESERVE).max(1);
        let cap = (requested as u64).min(room) as usize;
        let raised = if rl.rlim_cur != before { format!(" (raised from {before})") } else { String::new() };
        let line = if cap < requested {
            format!("--max-connections {requested} lowered to {cap}: the file-descriptor limit is {}{raised}, {FD_RESERVE} kept for the database and runtime", rl.rlim_cur)
        } else {
            format!("connections capped at {cap}; file-descriptor limit {}{raised}", rl.rlim_cur)
        };
        (cap, line)
    }
    #[cfg(not(unix))]
    (requested, format!("connections capped at {requested}"))
}

/// [`serve_with`] with the default [`ConnLimits`].
pub async fn serve_on(listener: TcpListener, state: AppState, shutdown: impl std::future::Future<Output = ()> + Send + 'static) -> std::io::Result<()> {
    serve_with(listener, state, ConnLimits::default(), shutdown).await
}

/// Serves `state` on `listener` (HTTP/1.1, hyper) until `shutdown` resolves, under
/// `limits`: at most `max_connections` at once, each closed when it takes longer than
/// `header_timeout` to send a request head (or idles that long between requests). On
/// shutdown: stops accepting, asks background tuning runs to stop after their current
/// subject, closes idle keep-alive connections, gives started requests `shutdown_drain`
/// to arrive, then closes every connection without a request being handled, and waits
/// for those being handled at most `shutdown_grace` in all.
pub async fn serve_with(
    listener: TcpListener,
    state: AppState,
    limits: ConnLimits,
    shutdown: impl std::future::Future<Output = ()> + Send + 'static,
) -> std::io::Result<()> {
    let router = app(state.clone());
    let slots = Arc::new(Semaphore::new(limits.max_connections.max(1)));
    let registry = Arc::new(Registry::default());
    let (stop_tx, stop_rx) = watch::channel(false);
    let mut conns = tokio::task::JoinSet::new();
    let mut warned_full = false;
    tokio::pin!(shutdown);
    loop {
        let stream = tokio::select! {
            biased;
            _ = &mut shutdown => break,
            r = listener.accept() => match r {
                Ok((stream, _peer)) => stream,
                Err(e) => {
                    // EMFILE/ENFILE and the like: back off rather than spin; per-connection
                    // errors (ECONNABORTED) just skip the connection.
                    if !matches!(e.kind(), std::io::ErrorKind::ConnectionAborted | std::io::ErrorKind::ConnectionReset | std::io::ErrorKind::Interrupted) {
                        tracing::warn!(error = %e, "accept failed; retrying in 100 ms");
                        tokio::time::sleep(Duration::from_millis(100)).await;
                    }
                    continue;
                }
            },
        };
        // At the cap, a new client takes the slot of the oldest connection that has no
        // request being handled (idle keep-alive, or a request head still arriving), so
        // that half-open connections cannot lock clients out; when every connection is
        // handling a request, it waits for one to finish.
        let permit = match slots.clone().try_acquire_owned() {
            Ok(p) => p,
            Err(_) => {
                if !warned_full {
                    tracing::warn!(max_connections = limits.max_connections, "connection cap reached: new clients replace the oldest connections without a request in flight");
                    warned_full = true;
                }
                let got = loop {
                    registry.evict_oldest_idle();
                    tokio::select! {
                        biased;
                        _ = &mut shutdown => break None,
                        p = slots.clone().acquire_owned() => break Some(p.expect("the semaphore is never closed")),
                        _ = tokio::time::sleep(Duration::from_millis(50)) => {}
                    }
                };
                match got {
                    Some(p) => p,
                    None => break,
                }
            }
        };
        while conns.try_join_next().is_some() {}
        let slot = registry.register();
        conns.spawn(serve_connection(stream, router.clone(), permit, slot, limits.clone(), stop_rx.clone(), state.clone()));
    }
    drop(listener);
    state.stop_background();
    let _ = stop_tx.send(true);
    let open = conns.len();
    let waited = tokio::time::timeout(limits.shutdown_grace, async { while conns.join_next().await.is_some() {} }).await;
    if waited.is_err() {
        tracing::warn!(connections = conns.len(), of = open, grace_s = limits.shutdown_grace.as_secs_f64(), "shutdown grace period over: closing the remaining connections");
        conns.abort_all();
    }
    Ok(())
}

/// The open connections, oldest first, for eviction at the cap.
#[derive(Default)]
struct Registry {
    next: std::sync::atomic::AtomicU64,
    open: std::sync::Mutex<std::collections::BTreeMap<u64, (Arc<AtomicUsize>, Arc<tokio::sync::Notify>)>>,
}

/// One connection's entry in the [`Registry`]; removes it when dropped.
struct Slot {
    id: u64,
    busy: Arc<AtomicUsize>,
    evict: Arc<tokio::sync::Notify>,
    registry: Arc<Registry>,
}

impl Registry {
    fn register(self: &Arc<Self>) -> Slot {
        let id = self.next.fetch_add(1, Ordering::Relaxed);
        let busy = Arc::new(AtomicUsize::new(0));
        let evict = Arc::new(tokio::sync::Notify::new());
        self.open.lock().unwrap_or_else(|p| p.into_inner()).insert(id, (busy.clone(), evict.clone()));
        Slot { id, busy, evict, registry: self.clone() }
    }

    /// Asks the oldest connection without a request being handled to close.
    fn evict_oldest_idle(&self) {
        let mut open = self.open.lock().unwrap_or_else(|p| p.into_inner());
        let victim = open.iter().find(|(_, (busy, _))| busy.load(Ordering::SeqCst) == 0).map(|(id, _)| *id);
        if let Some((_, evict)) = victim.and_then(|id| open.remove(&id)) {
            evict.notify_one();
        }
    }
}

impl Drop for Slot {
    fn drop(&mut self) {
        self.registry.open.lock().unwrap_or_else(|p| p.into_inner()).remove(&self.id);
    }
}

/// Counts a request being handled on one connection, until dropped.
struct Busy(Arc<AtomicUsize>);

impl Drop for Busy {
    fn drop(&mut self) {
        self.0.fetch_sub(1, Ordering::SeqCst);
    }
}

async fn serve_connection(
    stream: TcpStream,
    router: axum::Router,
    permit: OwnedSemaphorePermit,
    slot: Slot,
    limits: ConnLimits,
    mut stop: watch::Receiver<bool>,
    state: AppState,
) {
    let _permit = permit;
    let _open = state.metrics.connection_open();
    let _ = stream.set_nodelay(true);
    let busy = slot.busy.clone();
    let counter = busy.clone();
    let svc = hyper::service::service_fn(move |req: hyper::Request<hyper::body::Incoming>| {
        counter.fetch_add(1, Ordering::SeqCst);
        let guard = Busy(counter.clone());
        let router = router.clone();
        async move {
            let resp = router.oneshot(req.map(Body::new)).await;
            drop(guard);
            resp
        }
    });
    let mut builder = hyper::server::conn::http1::Builder::new();
    builder.timer(TokioTimer::new()).header_read_timeout(limits.header_timeout).keep_alive(true);
    let conn = builder.serve_connection(TokioIo::new(stream), svc);
    tokio::pin!(conn);
    loop {
        tokio::select! {
            _ = conn.as_mut() => return,
            _ = stop.wait_for(|s| *s) => break,
            _ = slot.evict.notified() => {
                if busy.load(Ordering::SeqCst) == 0 {
                    state.metrics.connection_evicted();
                    return;
                }
            }
        }
    }
    // Idle keep-alive connections close now; one answering a request closes after it.
    conn.as_mut().graceful_shutdown();
    if tokio::time::timeout(limits.shutdown_drain, conn.as_mut()).await.is_ok() {
        return;
    }
    if busy.load(Ordering::SeqCst) == 0 {
        // No complete request after the drain period (a half-sent head or body that is
        // not being handled): dropped, which closes the socket.
        return;
    }
    let _ = tokio::time::timeout(limits.shutdown_grace.saturating_sub(limits.shutdown_drain), conn.as_mut()).await;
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
