//! Write the tuning report: `cargo run --release --example tuning_report -- [SUBJECTS_DIR] [OUT_DIR]`
//! (defaults: subjects, target/tuning-report).

use std::path::PathBuf;

fn main() {
    let mut args = std::env::args().skip(1);
    let subjects = PathBuf::from(args.next().unwrap_or_else(|| "subjects".into()));
    let out = PathBuf::from(args.next().unwrap_or_else(|| "target/tuning-report".into()));
    let model = legforce::model::Model::embedded();
    match legforce::tuning::report::write(&model, &subjects, &out) {
        Ok(s) => {
            for (g, r) in &s.correlation {
                println!("{}: r = {r:.3}", g.name());
            }
            for (g, o, t) in &s.mean_factors {
                println!("{}: mean {o:.3} (Table 4-2 {t:.3}, x{:.2})", g.name(), o / t);
            }
        }
        Err(e) => {
            eprintln!("tuning_report: {e}");
            std::process::exit(1);
        }
    }
}
