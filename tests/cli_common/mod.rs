//! Running the `legforce` binary from a test: with arguments and standard input, and
//! its outcome as text.
#![allow(dead_code)] // each test binary uses its own part

use std::io::Write;
use std::process::{Command, Output, Stdio};

/// The binary cargo built for this test run.
pub fn command() -> Command {
    Command::new(env!("CARGO_BIN_EXE_legforce"))
}

/// `legforce ARGS` with `input` on standard input, run to the end.
pub fn with_stdin(args: &[&str], input: &str) -> Output {
    let mut child = command().args(args).stdin(Stdio::piped()).stdout(Stdio::piped()).stderr(Stdio::piped()).spawn().unwrap();
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    child.wait_with_output().unwrap()
}

/// Exit code (None when a signal ended it), standard output, standard error.
pub fn outcome(out: &Output) -> (Option<i32>, String, String) {
    (out.status.code(), String::from_utf8(out.stdout.clone()).unwrap(), String::from_utf8(out.stderr.clone()).unwrap())
}

/// As [`outcome`], a signal counted as exit code -1.
pub fn outcome_code(out: &Output) -> (i32, String, String) {
    let (code, stdout, stderr) = outcome(out);
    (code.unwrap_or(-1), stdout, stderr)
}

/// `legforce serve --addr 127.0.0.1:0 --db DB` in the background, once it has bound: the
/// process and its address. What it prints later is drained, so that it never writes to a
/// closed pipe; its log is discarded.
pub fn serve(db: &str) -> (std::process::Child, std::net::SocketAddr) {
    use std::io::BufRead;
    let mut child = command().args(["serve", "--addr", "127.0.0.1:0", "--db", db]).stdout(Stdio::piped()).stderr(Stdio::null()).spawn().unwrap();
    let mut out = std::io::BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    out.read_line(&mut line).unwrap();
    std::thread::spawn(move || std::io::copy(&mut out, &mut std::io::sink()));
    let addr = line.trim().strip_prefix("listening on ").unwrap_or_else(|| panic!("serve printed {line:?}")).parse().unwrap();
    (child, addr)
}
