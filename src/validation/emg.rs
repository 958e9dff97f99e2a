//! Section 3b of `legforce validate`: EMG-informed recruitment on the 144 trials of
//! Appendix C, validated on held-out channels (issue 15).
//!
//! Each trial is solved with its measured activations as lower bounds on the
//! antagonists only (`"emg_use": "antagonist_lower_bounds"`), and scored only on the
//! channels that were not bounds (the held-out ones), against three controls on the
//! same trial-channel pairs: no EMG (min/max as in section 3), the EMG of another trial
//! of the same subject, and the same test's EMG of another subject (a fixed-seed
//! cyclic shuffle of the subjects). If the bounds carried information about the
//! agonists, the own-EMG run would beat both EMG controls on the held-out channels.

use super::plot::{grouped_bars, Bars};
use super::predictions::read_json;
use crate::model::{Model, Side};
use crate::tasks::response::Prediction;
use crate::tasks::{channels, predict_case, PredictionRequest};
use crate::util::SplitMix64;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::Path;

/// The four ways a trial is solved, in the report's order.
const RUNS: [&str; 4] = ["no EMG (min/max)", "own EMG", "other trial, same subject", "other subject, same test"];
const OWN: usize = 1;
/// The seed of the subjects' shuffle: fixed so the report regenerates identically.
const SHUFFLE_SEED: u64 = 15;

/// One solved trial: the right leg's channel activations, which channels the own-EMG
/// run applied as bounds, and the right knee and hip joint reaction magnitudes, N.
struct Solved {
    predicted: [f64; 12],
    applied: [bool; 12],
    /// Per channel: how far its muscles' bounds were lowered (the largest), activation.
    relaxed_by: [f64; 12],
    knee_n: f64,
    hip_n: f64,
    relaxed: usize,
}

struct Trial {
    subject: String,
    test: String,
    measured: [f64; 12],
    runs: Vec<Solved>,
    /// Own EMG without the gluteal channels: where the hip's rise comes from.
    without_gluteal: Solved,
}

/// The channels on the three-part gluteals: each part is bound at the channel's level.
const GLUTEAL: [&str; 2] = ["GMED", "GMAX"];

/// A trial's EMG as a request's `emg` map. Values below 0 (baseline noise, down to
/// -0.01 in Appendix C) enter as 0, as the service does with stored sessions; the
/// count goes into the report.
fn emg_map(c: &Value, clamped: &mut usize) -> Value {
    let mut m = serde_json::Map::new();
    for ch in channels::CHANNELS {
        let x = c["emg"][ch].as_f64().unwrap_or(f64::NAN);
        if x.is_finite() {
            if x < 0.0 {
                *clamped += 1;
            }
            m.insert(ch.into(), x.max(0.0).into());
        }
    }
    Value::Object(m)
}

fn norm(v: &[f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

fn solve(model: &Model, mut req: Value, emg: Option<Value>) -> Result<Solved, String> {
    if let Some(e) = emg {
        req["emg"] = e;
        req["emg_use"] = json!("antagonist_lower_bounds");
    }
    let typed: PredictionRequest = crate::input::from_value(req).map_err(|e| e.to_string())?;
    let p: Prediction = predict_case(model, &typed).map_err(|e| e.to_string())?;
    let right = |f: &dyn Fn(&crate::tasks::response::MuscleForce) -> f64| p.muscles.iter().filter(|m| m.side == Side::Right).map(f).collect::<Vec<f64>>();
    let (forces, strengths) = (right(&|m| m.force_n), right(&|m| m.strength_n));
    let mut predicted = [f64::NAN; 12];
    let mut applied = [false; 12];
    for (k, ch) in channels::CHANNELS.iter().enumerate() {
        predicted[k] = channels::channel_activation(model, Side::Right, ch, &forces, &strengths).unwrap_or(f64::NAN);
    }
    let leg = p.emg.as_ref().and_then(|e| e.legs.right.as_ref());
    if let Some(leg) = leg {
        for c in &leg.channels {
            if let Some(k) = channels::CHANNELS.iter().position(|ch| *ch == c.channel) {
                applied[k] = c.applied;
            }
        }
    }
    let mut relaxed_by = [0.0f64; 12];
    for r in leg.map_or(&[][..], |l| &l.relaxed[..]) {
        for (k, ch) in channels::CHANNELS.iter().enumerate() {
            if channels::channel_muscles(ch).is_some_and(|ms| ms.contains(&r.muscle.as_str())) {
                relaxed_by[k] = relaxed_by[k].max(r.relaxed_by);
            }
        }
    }
    let reactions = p.joint_reactions_N.right.as_ref().ok_or("no right leg in the answer")?;
    Ok(Solved { predicted, applied, relaxed_by, knee_n: norm(&reactions.knee), hip_n: norm(&reactions.hip), relaxed: leg.map_or(0, |l| l.relaxed.len()) })
}

/// Sattolo's algorithm: a random cyclic permutation, so no subject keeps its own EMG.
fn cyclic_shuffle(n: usize, seed: u64) -> Vec<usize> {
    let mut rng = SplitMix64::new(seed);
    let mut p: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        p.swap(i, rng.below(i));
    }
    p
}

/// Resamples of the trials for the bootstrap intervals, and their seed.
const BOOTSTRAP: usize = 2000;
const BOOTSTRAP_SEED: u64 = 1515;
/// Coverage of the bootstrap intervals.
const INTERVAL: f64 = 0.95;
/// The points of a distribution the joint-reaction table shows: minimum, quartiles, maximum.
const QUARTILES: [f64; 5] = [0.0, 0.25, 0.5, 0.75, 1.0];

fn run_all(model: &Model, subjects_dir: &Path, progress: &mut dyn FnMut(&str)) -> Result<(Vec<Trial>, usize, Vec<usize>), String> {
    let subjects: Vec<Value> = (1..=crate::subjects::STUDY_SUBJECTS).map(|i| read_json(&subjects_dir.join(format!("subject{i:02}.json")))).collect::<Result<_, _>>()?;
    let donor = cyclic_shuffle(subjects.len(), SHUFFLE_SEED);
    let mut clamped = 0;
    let mut trials = vec![];
    for (i, subject) in subjects.iter().enumerate() {
        let id = subject["id"].as_str().unwrap_or("?").to_string();
        progress(&format!("EMG-informed recruitment, Appendix C trials: {id}"));
        let conditions = subject["conditions"].as_array().ok_or("conditions")?;
        let factors = &subject["study"]["strength_factors"];
        for (k, c) in conditions.iter().enumerate() {
            let test = c["test"].as_str().unwrap_or("?").to_string();
            let other_trial = &conditions[(k + 1) % conditions.len()];
            let other_subject = subjects[donor[i]]["conditions"].as_array().and_then(|cs| cs.iter().find(|d| d["test"] == c["test"])).ok_or_else(|| format!("{test}: no such trial for the shuffled subject"))?;
            let req = super::predictions::condition_request(subject, c, factors, "minmax");
            let mut measured = [f64::NAN; 12];
            for (j, ch) in channels::CHANNELS.iter().enumerate() {
                measured[j] = c["emg"][ch].as_f64().unwrap_or(f64::NAN).max(0.0);
            }
            let emg = [None, Some(emg_map(c, &mut clamped)), Some(emg_map(other_trial, &mut 0)), Some(emg_map(other_subject, &mut 0))];
            let runs = emg.into_iter().map(|e| solve(model, req.clone(), e)).collect::<Result<Vec<_>, _>>().map_err(|e| format!("{id} {test}: {e}"))?;
            let mut own = emg_map(c, &mut 0);
            own.as_object_mut().expect("a map").retain(|ch, _| !GLUTEAL.contains(&ch.as_str()));
            let without_gluteal = solve(model, req.clone(), Some(own)).map_err(|e| format!("{id} {test}: {e}"))?;
            trials.push(Trial { subject: id.clone(), test, measured, runs, without_gluteal });
        }
    }
    Ok((trials, clamped, donor))
}

/// Correlation and RMS of the run's prediction against the measurement over the
/// held-out (not bound in the own-EMG run) trials of one channel, and their count.
/// `pick` lists the trials (indices, repeats allowed: a bootstrap resample).
fn held_out_stats(trials: &[Trial], pick: &[usize], run: usize, ch: usize) -> (f64, f64, usize) {
    let (p, m): (Vec<f64>, Vec<f64>) = pick.iter().map(|&i| &trials[i]).filter(|t| !t.runs[OWN].applied[ch]).map(|t| (t.runs[run].predicted[ch], t.measured[ch])).unzip();
    let n = p.len();
    let rms = (p.iter().zip(&m).map(|(a, b)| (a - b) * (a - b)).sum::<f64>() / n.max(1) as f64).sqrt();
    (if n >= 3 { crate::util::pearson(&p, &m) } else { f64::NAN }, rms, n)
}

fn quantile(sorted: &[f64], q: f64) -> f64 {
    let pos = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (pos.floor() as usize, pos.ceil() as usize);
    sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - lo as f64)
}

fn distribution(values: impl Iterator<Item = f64>) -> [f64; 5] {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    QUARTILES.map(|q| quantile(&v, q))
}

fn r2(x: f64) -> String {
    // Undefined when the predictions are constant (e.g. a muscle min/max never uses).
    if x.is_nan() { "undefined (constant)".into() } else { format!("{x:.2}") }
}

/// Runs the 144 trials four ways, writes `emg_held_out.csv` and `emg_held_out.svg`
/// into `out`, returns the section's Markdown.
pub fn section(model: &Model, subjects_dir: &Path, out: &Path, progress: &mut dyn FnMut(&str)) -> Result<String, String> {
    let (trials, clamped, donor) = run_all(model, subjects_dir, progress)?;
    let mut csv = String::from("subject,test,channel,measured,bound_in_own_emg_run,bound_relaxed_by");
    for r in ["no_emg", "own_emg", "other_trial", "other_subject"] {
        write!(csv, ",predicted_{r}").unwrap();
    }
    csv.push('\n');
    for t in &trials {
        for (j, ch) in channels::CHANNELS.iter().enumerate() {
            write!(csv, "{},{},{ch},{},{},{}", t.subject, t.test, t.measured[j], t.runs[OWN].applied[j], t.runs[OWN].relaxed_by[j]).unwrap();
            for r in &t.runs {
                write!(csv, ",{:.6}", r.predicted[j]).unwrap();
            }
            csv.push('\n');
        }
    }
    std::fs::write(out.join("emg_held_out.csv"), csv).map_err(|e| e.to_string())?;

    // The antagonist rule reads the moment arms and the demand, never the EMG values,
    // so every EMG run binds the same channels of a trial; the held-out sets are equal.
    let same_sets = trials.iter().all(|t| t.runs[2..].iter().all(|r| r.applied == t.runs[OWN].applied));
    if !same_sets {
        return Err("the EMG runs bound different channels of one trial: the held-out sets would differ".into());
    }

    let mut md = String::new();
    writeln!(md, "## 3b. EMG-informed recruitment: held-out channels and controls\n").unwrap();
    let names: Vec<String> = donor.iter().enumerate().map(|(i, d)| format!("{:02} takes {:02}'s", i + 1, d + 1)).collect();
    writeln!(md, "The {} trials of section 3 (seat under the thigh, `minmax`, Table 4-2 factors), each solved four ways: without EMG; with its own measured EMG and `\"emg_use\": \"antagonist_lower_bounds\"` (only the channels whose muscles oppose the leg's demand become lower bounds, docs/recruitment.md); with the EMG of the subject's next trial in Appendix C's order (the last trial takes the first's); and with the same test's EMG of another subject (a cyclic shuffle of the subjects, seed {SHUFFLE_SEED}: subject {}). Every run is scored on the held-out pairs only: the trial's channels that were not bounds (the rule reads the moment arms and the demand, not the EMG, so all three EMG runs bound the same channels). Right leg; {clamped} measured value(s) below zero (baseline noise) entered as zero. Data: [emg_held_out.csv](emg_held_out.csv); plot: [emg_held_out.svg](emg_held_out.svg).\n", trials.len(), names.join(", ")).unwrap();

    // Which channels the rule binds, and what the bounds cost.
    let bound_count = |j: usize| trials.iter().filter(|t| t.runs[OWN].applied[j]).count();
    let bound: Vec<String> = channels::CHANNELS.iter().enumerate().filter(|(j, _)| bound_count(*j) > 0).map(|(j, ch)| format!("{ch} {}", bound_count(j))).collect();
    let relaxed: Vec<usize> = (1..4).map(|r| trials.iter().filter(|t| t.runs[r].relaxed > 0).count()).collect();
    writeln!(md, "Channels bound as antagonists (number of trials): {}. Trials where a bound had to be relaxed to stay within strength: {} with own EMG, {} with the other trial's, {} with the other subject's.\n", bound.join(", "), relaxed[0], relaxed[1], relaxed[2]).unwrap();

    writeln!(md, "| channel | held-out trials | {} |\n|---|---|{}", RUNS.iter().map(|r| format!("r, {r} | RMS, {r}")).collect::<Vec<_>>().join(" | "), "---|---|".repeat(RUNS.len())).unwrap();
    let all: Vec<usize> = (0..trials.len()).collect();
    let mut corr = vec![vec![f64::NAN; 12]; RUNS.len()];
    let mut rms = vec![vec![f64::NAN; 12]; RUNS.len()];
    let mut held_out = [0usize; 12];
    for (j, ch) in channels::CHANNELS.iter().enumerate() {
        let mut cells = vec![];
        for r in 0..RUNS.len() {
            let (c, e, k) = held_out_stats(&trials, &all, r, j);
            corr[r][j] = c;
            rms[r][j] = e;
            held_out[j] = k;
            cells.push(format!("{} | {}", r2(c), if k > 0 { format!("{e:.3}") } else { "none held out".into() }));
        }
        writeln!(md, "| {ch} | {} | {} |", held_out[j], cells.join(" | ")).unwrap();
    }
    writeln!(md).unwrap();

    // The comparison the design is for: own EMG against no EMG and against both controls,
    // channel by channel, over the channels scored in all four runs.
    let scored: Vec<usize> = (0..12).filter(|&j| (0..RUNS.len()).all(|r| corr[r][j].is_finite())).collect();
    let mean = |r: usize, v: &Vec<Vec<f64>>| scored.iter().map(|&j| v[r][j]).sum::<f64>() / scored.len().max(1) as f64;
    let better = |r: usize, than: usize| scored.iter().filter(|&&j| corr[r][j] > corr[than][j]).count();
    writeln!(md, "Mean held-out correlation over the {} channels scored in all four runs: {} (no EMG), {} (own EMG), {} (other trial), {} (other subject); mean RMS {:.3}, {:.3}, {:.3}, {:.3}. Own EMG correlates better than no EMG on {} of these channels, better than the other trial's EMG on {}, better than the other subject's on {}.\n",
        scored.len(), r2(mean(0, &corr)), r2(mean(1, &corr)), r2(mean(2, &corr)), r2(mean(3, &corr)), mean(0, &rms), mean(1, &rms), mean(2, &rms), mean(3, &rms), better(OWN, 0), better(OWN, 2), better(OWN, 3)).unwrap();

    // Is own EMG's difference from each other run more than the trials' sampling noise?
    // A percentile bootstrap over trials (the held-out pairs go with their trial).
    let intervals = bootstrap_differences(&trials, &scored);
    let describe = |(lo, hi): (f64, f64)| format!("[{lo:+.3}, {hi:+.3}]");
    writeln!(md, "Own EMG minus each other run, mean held-out correlation over the same channels, {:.0}% bootstrap interval ({BOOTSTRAP} resamples of the {} trials, seed {BOOTSTRAP_SEED}): {} against no EMG, {} against the other trial's EMG, {} against the other subject's.\n", 100.0 * INTERVAL, trials.len(), describe(intervals[0]), describe(intervals[2]), describe(intervals[3])).unwrap();
    let above = |r: usize| intervals[r].0 > 0.0;
    let verdict = match (above(0), above(2) && above(3)) {
        (true, true) => "The own-EMG bounds improve the held-out channels beyond sampling noise, and beyond both controls: the trial's measured antagonist activity carries information about the other muscles.",
        (true, false) => "The own-EMG bounds improve the held-out channels beyond sampling noise, but not beyond EMG taken from the wrong trial or the wrong subject: the gain comes from adding co-contraction at all, not from this trial's measurement.",
        (false, false) => "The data show no improvement of the held-out channels (the agonists among them) from the measured antagonist activity: the own-EMG bounds are within sampling noise of min/max without EMG, and not above both controls. What the bounds do change is the co-contraction itself, and with it the joint loads below.",
        (false, true) => "The own-EMG bounds do better than both controls beyond sampling noise, but not better than min/max without EMG: wrong EMG makes the held-out channels worse, the right EMG does not make them better.",
    };
    writeln!(md, "{verdict}\n").unwrap();

    // What it does to the loads the FE stage sees.
    writeln!(md, "Joint reaction magnitudes, right leg, N, over the {} trials (minimum, quartiles, maximum), and the per-trial ratio to the run without EMG (median, range):\n", trials.len()).unwrap();
    writeln!(md, "| joint | run | min | {:.0}% | median | {:.0}% | max | ratio to no EMG: median | min | max |\n|---|---|---|---|---|---|---|---|---|---|", 100.0 * QUARTILES[1], 100.0 * QUARTILES[3]).unwrap();
    for (joint, get) in [("knee", (|s: &Solved| s.knee_n) as fn(&Solved) -> f64), ("hip", |s: &Solved| s.hip_n)] {
        for (r, name) in RUNS.iter().enumerate() {
            let d = distribution(trials.iter().map(|t| get(&t.runs[r])));
            let ratio = distribution(trials.iter().map(|t| get(&t.runs[r]) / get(&t.runs[0])));
            writeln!(md, "| {joint} | {name} | {:.0} | {:.0} | {:.0} | {:.0} | {:.0} | {:.3} | {:.3} | {:.3} |", d[0], d[1], d[2], d[3], d[4], ratio[2], ratio[0], ratio[4]).unwrap();
        }
    }
    writeln!(md).unwrap();
    let median_ratio = |r: usize, get: fn(&Solved) -> f64| distribution(trials.iter().map(|t| get(&t.runs[r]) / get(&t.runs[0])))[2];
    let median_ratio_without_gluteal = |get: fn(&Solved) -> f64| distribution(trials.iter().map(|t| get(&t.without_gluteal) / get(&t.runs[0])))[2];
    let pct = |x: f64| format!("{:+.0}%", (x - 1.0) * 100.0);
    let (knee, hip): (fn(&Solved) -> f64, fn(&Solved) -> f64) = (|s| s.knee_n, |s| s.hip_n);
    // Within this many percentage points the three EMG runs' median rises count as the same.
    const SAME_RISE: f64 = 0.05;
    let spread = |get: fn(&Solved) -> f64| {
        let r: Vec<f64> = (1..RUNS.len()).map(|k| median_ratio(k, get)).collect();
        r.iter().fold(f64::MIN, |a, &b| a.max(b)) - r.iter().fold(f64::MAX, |a, &b| a.min(b))
    };
    let same_rise = if spread(knee) <= SAME_RISE && spread(hip) <= SAME_RISE {
        format!(" The three EMG runs raise the loads alike (their median ratios within {:.0} percentage points): what the FE stage sees depends on adding measured co-contraction, not on which trial's measurement it is.", SAME_RISE * 100.0)
    } else {
        String::new()
    };
    let (hip_all, hip_rest) = (median_ratio(OWN, hip) - 1.0, median_ratio_without_gluteal(hip) - 1.0);
    let gluteal = format!(
        " Without the gluteal channels ({}; each of the three parts of gluteus medius and maximus is bound at its channel's level, docs/recruitment.md) the own EMG changes the median knee reaction by {} and the hip reaction by {}{}.",
        GLUTEAL.join(", "),
        pct(median_ratio_without_gluteal(knee)),
        pct(1.0 + hip_rest),
        if hip_all > 0.0 && hip_rest < 0.5 * hip_all { ": most of the hip's rise is the gluteal bounds'" } else { "" }
    );
    writeln!(md, "The own-EMG bounds change the median trial's knee reaction by {} and its hip reaction by {}; EMG of the other trial by {} and {}, of the other subject by {} and {}.{}{}\n", pct(median_ratio(OWN, knee)), pct(median_ratio(OWN, hip)), pct(median_ratio(2, knee)), pct(median_ratio(2, hip)), pct(median_ratio(3, knee)), pct(median_ratio(3, hip)), same_rise, gluteal).unwrap();

    let series = |v: &Vec<Vec<f64>>| RUNS.iter().enumerate().map(|(r, name)| (name.to_string(), v[r].clone())).collect::<Vec<_>>();
    let cats: Vec<String> = channels::CHANNELS.iter().enumerate().map(|(j, c)| format!("{c} (n={})", held_out[j])).collect();
    grouped_bars(
        &out.join("emg_held_out.svg"),
        &format!("Held-out channels, {} trials: own-EMG antagonist bounds against three controls", trials.len()),
        &[
            Bars { y_label: "correlation, predicted vs measured", y: (-1.0, 1.0), categories: &cats, series: series(&corr) },
            Bars { y_label: "RMS, activation", y: (0.0, (rms.iter().flatten().filter(|x| x.is_finite()).fold(0.0f64, |a, &b| a.max(b)) * 10.0).ceil() / 10.0), categories: &cats, series: series(&rms) },
        ],
    )?;
    Ok(md)
}

/// Per other run r: the central [`INTERVAL`] (the 2.5 % and 97.5 % points) of (mean held-out correlation of own
/// EMG minus that of run r) over bootstrap resamples of the trials; a channel enters a
/// resample's mean when both runs' correlations are defined in it. Index OWN is unused.
fn bootstrap_differences(trials: &[Trial], scored: &[usize]) -> Vec<(f64, f64)> {
    let mut rng = SplitMix64::new(BOOTSTRAP_SEED);
    let mut diffs = vec![Vec::with_capacity(BOOTSTRAP); RUNS.len()];
    for _ in 0..BOOTSTRAP {
        let pick: Vec<usize> = (0..trials.len()).map(|_| rng.below(trials.len())).collect();
        let own: Vec<f64> = scored.iter().map(|&j| held_out_stats(trials, &pick, OWN, j).0).collect();
        for (r, d) in diffs.iter_mut().enumerate().filter(|(r, _)| *r != OWN) {
            let pairs: Vec<f64> = scored.iter().zip(&own).map(|(&j, &o)| o - held_out_stats(trials, &pick, r, j).0).filter(|x| x.is_finite()).collect();
            if !pairs.is_empty() {
                d.push(pairs.iter().sum::<f64>() / pairs.len() as f64);
            }
        }
    }
    diffs
        .into_iter()
        .map(|mut d| {
            if d.is_empty() {
                return (f64::NAN, f64::NAN);
            }
            d.sort_by(f64::total_cmp);
            let tail = (1.0 - INTERVAL) / 2.0;
            (quantile(&d, tail), quantile(&d, 1.0 - tail))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shuffle_is_a_permutation_that_moves_every_subject() {
        for seed in 0..50 {
            let p = cyclic_shuffle(12, seed);
            let mut sorted = p.clone();
            sorted.sort();
            assert_eq!(sorted, (0..12).collect::<Vec<_>>());
            assert!(p.iter().enumerate().all(|(i, &d)| i != d), "seed {seed}: {p:?}");
        }
    }

    #[test]
    fn quantiles_interpolate_between_order_statistics() {
        let d = distribution([4.0, 1.0, 3.0, 2.0, 5.0].into_iter());
        assert_eq!(d, [1.0, 2.0, 3.0, 4.0, 5.0]);
        assert_eq!(quantile(&[0.0, 10.0], 0.25), 2.5);
    }
}
