//! Small helpers shared across layers.

use sha2::{Digest, Sha256};

/// Lower-case hex SHA-256 of `bytes`.
pub fn sha256_hex(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// Lower-case hex of `bytes`.
pub fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// `x` times 10^`exp` as the nearest double to the decimal result: 16.7 shifted
/// by -2 is 0.167, where 16.7 / 100.0 is 0.16699999999999998.
pub fn shift10(x: f64, exp: i32) -> f64 {
    if !x.is_finite() {
        return x;
    }
    format!("{x:e}")
        .split_once('e')
        .and_then(|(m, e)| e.parse::<i32>().ok().map(|e| format!("{m}e{}", e + exp)))
        .and_then(|s| s.parse().ok())
        .unwrap_or(x * 10f64.powi(exp))
}

/// Pearson correlation of two equally long samples; NaN when either has no spread.
pub fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    if sxx == 0.0 || syy == 0.0 {
        f64::NAN
    } else {
        sxy / (sxx * syy).sqrt()
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn decimal_shifts_round_as_written() {
        assert_eq!(super::shift10(16.7, -2), 0.167);
        assert_eq!(super::shift10(42.8, -2).to_string(), "0.428");
        assert_eq!(super::shift10(0.3958, 2), 39.58);
        assert_eq!(super::shift10(-5.0, -1), -0.5);
        assert!(super::shift10(f64::NAN, 2).is_nan());
    }
}

/// Hands memory freed by a large answer back to the system. glibc's malloc keeps freed
/// blocks of its per-thread arenas for reuse, so after a batch of 1000 the server's
/// resident memory would stay at the batch's high-water mark; `malloc_trim` releases
/// what is free at the top of each arena and unused whole pages inside them.
pub fn release_freed_memory() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only walks the allocator's own free lists; it is thread-safe.
    unsafe {
        libc::malloc_trim(0);
    }
}

/// splitmix64: a small seeded generator for reproducible samples (report shuffles and
/// bootstraps, benchmark inputs); not for anything that must be unpredictable.
pub struct SplitMix64(u64);

impl SplitMix64 {
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// An index below `n` (n > 0), by remainder.
    pub fn below(&mut self, n: usize) -> usize {
        (self.next_u64() % n as u64) as usize
    }

    /// Uniform in [lo, hi), from the top 53 bits.
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}
