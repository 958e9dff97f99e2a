//! What every handler shares: the model, the store, the CPU pool's permits, metrics, limits.

use super::error::ApiError;
use super::metrics::Metrics;
use crate::input::FieldError;
use crate::model::Model;
use crate::tasks::{Prediction, PredictionRequest};
use crate::tuning::{TuningReport, TuningRequest};
use crate::store::{Store, StoreError};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;
use tokio::sync::Semaphore;

/// Service limits.
#[derive(Clone, Debug)]
pub struct Limits {
    /// Largest JSON request body, bytes (2 MiB).
    pub body_bytes: usize,
    /// Largest body of `POST /v1/subjects/{id}/emg-sessions` (raw recordings in base64), bytes (64 MiB).
    pub emg_upload_bytes: usize,
    /// Time limit of one request, after which it answers 503 (the solve it started still finishes).
    pub request_timeout: Duration,
    /// Most requests in one `POST /v1/predictions:batch`.
    pub batch_max: usize,
    /// CPU-heavy calls (predict_value, tune_value) that run at once.
    pub cpu_workers: usize,
}

impl Default for Limits {
    fn default() -> Self {
        Limits {
            body_bytes: 2 * 1024 * 1024,
            emg_upload_bytes: 64 * 1024 * 1024,
            request_timeout: Duration::from_secs(60),
            batch_max: 1000,
            cpu_workers: std::thread::available_parallelism().map_or(2, |n| n.get()),
        }
    }
}

/// The prediction the service calls (`tasks::predict`).
pub type PredictFn = fn(&Model, &PredictionRequest) -> Result<Prediction, FieldError>;
/// The tuning the service calls (`tuning::tune_request`).
pub type TuneFn = fn(&Model, &TuningRequest) -> Result<TuningReport, FieldError>;

/// The computations the service calls (tests substitute stand-ins to exercise
/// the service around them).
#[derive(Clone, Copy)]
pub struct Engine {
    pub predict: PredictFn,
    pub tune: TuneFn,
}

impl Default for Engine {
    fn default() -> Self {
        Engine { predict: crate::tasks::predict, tune: crate::tuning::tune_request }
    }
}

#[derive(Clone)]
pub struct AppState {
    pub engine: Engine,
    pub model: Arc<Model>,
    pub store: Arc<dyn Store>,
    pub metrics: Arc<Metrics>,
    pub limits: Arc<Limits>,
    /// `--cors-origin` (off unless given).
    pub cors: Arc<super::web::CorsOrigins>,
    cpu: Arc<Semaphore>,
    stopping: Arc<AtomicBool>,
}

impl AppState {
    pub fn new(model: Arc<Model>, store: Arc<dyn Store>, limits: Limits) -> AppState {
        let cpu = Arc::new(Semaphore::new(limits.cpu_workers.max(1)));
        AppState { engine: Engine::default(), model, store, metrics: Arc::new(Metrics::default()), limits: Arc::new(limits), cors: Arc::default(), cpu, stopping: Arc::new(AtomicBool::new(false)) }
    }

    pub fn with_engine(mut self, engine: Engine) -> AppState {
        self.engine = engine;
        self
    }

    pub fn with_cors(mut self, cors: super::web::CorsOrigins) -> AppState {
        self.cors = Arc::new(cors);
        self
    }

    /// Asks background work (tuning runs) to stop at its next subject.
    pub fn stop_background(&self) {
        self.stopping.store(true, Ordering::SeqCst);
    }

    pub fn stopping(&self) -> bool {
        self.stopping.load(Ordering::SeqCst)
    }

    /// Runs a store call on the blocking pool.
    pub async fn db<T, F>(&self, f: F) -> Result<T, ApiError>
    where
        T: Send + 'static,
        F: FnOnce(&dyn Store) -> Result<T, StoreError> + Send + 'static,
    {
        let store = self.store.clone();
        tokio::task::spawn_blocking(move || f(store.as_ref()))
            .await
            .map_err(|e| ApiError::Internal(format!("store task: {e}")))?
            .map_err(ApiError::from)
    }

    /// Runs a CPU-heavy call off the async workers, at most `cpu_workers` at once,
    /// so health checks and I/O keep answering while solves run.
    pub async fn cpu<T, F>(&self, f: F) -> Result<T, ApiError>
    where
        T: Send + 'static,
        F: FnOnce(&Model) -> T + Send + 'static,
    {
        let permit = {
            let _waiting = self.metrics.cpu_waiting();
            self.cpu.clone().acquire_owned().await.map_err(|_| ApiError::Unavailable("shutting down".into()))?
        };
        let model = self.model.clone();
        let metrics = self.metrics.clone();
        tokio::task::spawn_blocking(move || {
            let _permit = permit;
            let _busy = metrics.cpu_busy();
            f(&model)
        })
        .await
        .map_err(|e| ApiError::Internal(format!("solver task: {e}")))
    }
}
