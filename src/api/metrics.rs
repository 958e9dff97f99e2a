//! Prometheus text metrics: requests by route and status, request latency and
//! solve-time histograms. Kept in-process behind one mutex (a few counters per request).

use std::collections::BTreeMap;
use std::fmt::Write;
use std::sync::Mutex;

/// Histogram bucket upper bounds, seconds.
const BUCKETS_S: [f64; 14] = [0.0005, 0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 5.0, 10.0];

#[derive(Clone, Default)]
struct Histogram {
    counts: [u64; BUCKETS_S.len()],
    count: u64,
    sum: f64,
}

impl Histogram {
    fn observe(&mut self, seconds: f64) {
        for (c, &b) in self.counts.iter_mut().zip(&BUCKETS_S) {
            if seconds <= b {
                *c += 1;
            }
        }
        self.count += 1;
        self.sum += seconds;
    }

    fn write(&self, out: &mut String, name: &str, labels: &str) {
        let sep = if labels.is_empty() { "" } else { "," };
        for (c, b) in self.counts.iter().zip(&BUCKETS_S) {
            let _ = writeln!(out, "{name}_bucket{{{labels}{sep}le=\"{b}\"}} {c}");
        }
        let _ = writeln!(out, "{name}_bucket{{{labels}{sep}le=\"+Inf\"}} {}", self.count);
        let braces = if labels.is_empty() { String::new() } else { format!("{{{labels}}}") };
        let _ = writeln!(out, "{name}_sum{braces} {}", self.sum);
        let _ = writeln!(out, "{name}_count{braces} {}", self.count);
    }
}

#[derive(Default)]
struct Inner {
    requests: BTreeMap<(String, String, u16), u64>,
    latency: BTreeMap<(String, String), Histogram>,
    /// Solver time reported by predict_value (`solver.solve_time_us`).
    solve: Histogram,
    /// Wall time of tune_value calls.
    tune: Histogram,
}

#[derive(Default)]
pub struct Metrics {
    inner: Mutex<Inner>,
}

fn escape(s: &str) -> String {
    s.replace('\\', "\\\\").replace('"', "\\\"").replace('\n', "\\n")
}

impl Metrics {
    fn lock(&self) -> std::sync::MutexGuard<'_, Inner> {
        self.inner.lock().unwrap_or_else(|p| p.into_inner())
    }

    pub fn observe_request(&self, method: &str, route: &str, status: u16, seconds: f64) {
        let mut m = self.lock();
        *m.requests.entry((method.to_string(), route.to_string(), status)).or_default() += 1;
        m.latency.entry((method.to_string(), route.to_string())).or_default().observe(seconds);
    }

    /// Records `solver.solve_time_us` of a prediction response, if it has one.
    pub fn observe_prediction(&self, prediction: &crate::tasks::Prediction) {
        self.lock().solve.observe(prediction.solver.solve_time_us as f64 * 1e-6);
    }

    pub fn observe_tuning(&self, seconds: f64) {
        self.lock().tune.observe(seconds);
    }

    /// The Prometheus text exposition (format 0.0.4).
    pub fn render(&self) -> String {
        let m = self.lock();
        let mut out = String::new();
        out.push_str("# HELP legforce_http_requests_total HTTP requests by method, route template and status.\n");
        out.push_str("# TYPE legforce_http_requests_total counter\n");
        for ((method, route, status), n) in &m.requests {
            let _ = writeln!(out, "legforce_http_requests_total{{method=\"{method}\",route=\"{}\",status=\"{status}\"}} {n}", escape(route));
        }
        out.push_str("# HELP legforce_http_request_duration_seconds Request latency by method and route template.\n");
        out.push_str("# TYPE legforce_http_request_duration_seconds histogram\n");
        for ((method, route), h) in &m.latency {
            h.write(&mut out, "legforce_http_request_duration_seconds", &format!("method=\"{method}\",route=\"{}\"", escape(route)));
        }
        out.push_str("# HELP legforce_solve_seconds Recruitment solve time reported by predictions.\n");
        out.push_str("# TYPE legforce_solve_seconds histogram\n");
        m.solve.write(&mut out, "legforce_solve_seconds", "");
        out.push_str("# HELP legforce_tuning_seconds Wall time of strength tunings.\n");
        out.push_str("# TYPE legforce_tuning_seconds histogram\n");
        m.tune.write(&mut out, "legforce_tuning_seconds", "");
        out
    }
}
