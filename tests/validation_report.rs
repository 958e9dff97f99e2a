//! `legforce validate` regenerates docs/validation exactly (drift fails), and
//! its numbers are structurally sane. This checks structure, not a hoped-for score.

use legforce::model::Model;
use std::path::Path;

#[test]
fn validation_report_is_committed_and_sane() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let out = std::env::temp_dir().join(format!("legforce-validate-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let mut lines = 0;
    legforce::validation::run(&Model::embedded(), &root.join("subjects"), &out, &mut |_| lines += 1).unwrap();
    assert!(lines > 12, "progress is reported");
    let committed = root.join("docs/validation");
    let mut files: Vec<_> = std::fs::read_dir(&out).unwrap().map(|e| e.unwrap().file_name()).collect();
    files.sort();
    for f in &files {
        let fresh = std::fs::read(out.join(f)).unwrap();
        let old = std::fs::read(committed.join(f)).unwrap_or_else(|_| panic!("docs/validation/{} is not committed", f.to_string_lossy()));
        assert!(fresh == old, "docs/validation/{} drifted: run `legforce validate --out docs/validation`", f.to_string_lossy());
    }
    // Figure 4-5 data: 144 trials x 12 channels, finite activations in a physical range.
    let csv = std::fs::read_to_string(out.join("figure_4_5.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().skip(1).collect();
    assert_eq!(rows.len(), 144 * 12);
    for r in rows {
        let c: Vec<&str> = r.split(',').collect();
        let (measured, predicted): (f64, f64) = (c[4].parse().unwrap(), c[5].parse().unwrap());
        assert!((-0.011..=1.0).contains(&measured), "{r}");
        assert!(predicted.is_finite() && (0.0..20.0).contains(&predicted), "{r}");
    }
    // Section 3b: the own-EMG run honours every bound it applied (activation >= measured
    // within 1e-6, less what it reports as relaxed), and its no-EMG control is section
    // 3's min/max, trial by trial.
    let emg = std::fs::read_to_string(out.join("emg_held_out.csv")).unwrap();
    let emg_rows: Vec<Vec<&str>> = emg.lines().skip(1).map(|r| r.split(',').collect()).collect();
    assert_eq!(emg_rows.len(), 144 * 12);
    let mut bound = 0;
    for (c, fig) in emg_rows.iter().zip(csv.lines().skip(1).map(|r| r.split(',').collect::<Vec<_>>())) {
        assert_eq!((c[0], c[1], c[2]), (fig[0], fig[1], fig[3]), "same trial order as figure_4_5.csv");
        assert_eq!(c[6], fig[5], "{c:?}: no EMG is section 3's min/max");
        let (measured, relaxed, own): (f64, f64, f64) = (c[3].parse().unwrap(), c[5].parse().unwrap(), c[7].parse().unwrap());
        if c[4] == "true" {
            bound += 1;
            // 1e-6, the bound's promise, plus 5e-7 for the CSV's six decimals.
            assert!(own >= measured - relaxed - 1.5e-6, "{c:?}: a bound is not honoured");
        }
    }
    assert!(bound > 0 && bound < 144 * 12, "some channels are bound and some held out: {bound}");
    let report = std::fs::read_to_string(out.join("REPORT.md")).unwrap();
    for needle in ["Table 4-4 side by side", "Foot line", "Pedal signs", "Muscle mass", "Figure 4-5", "Strength tuning", "Trials solved: 144 of 144", "EMG-informed recruitment: held-out channels and controls", "Injury risk: the study's worked example", "1.4 kN at the hip and 54.4 N m"] {
        assert!(report.contains(needle), "REPORT.md lacks {needle}");
    }
    let tokens: Vec<&str> = report.split(|c: char| c.is_whitespace() || c == '|' || c == ';' || c == '/').collect();
    assert!(!tokens.iter().any(|t| ["NaN", "inf", "-inf", "n/a"].contains(t)), "no non-finite numbers in the report");
    let _ = std::fs::remove_dir_all(&out);
}
