//! Session manifest: which file holds which test and repetition, and which
//! analog label carries which of the study's channels.
//!
//! The manifest is a contract other checks rely on; its key names are fixed:
//!
//! ```json
//! {"session_date":"2026-01-31",
//!  "channels":{"EMG1":"MG", "...":"...", "Fx":"force"},
//!  "recordings":[{"file":"mvc_knee_ext_1.c3d","test":"knee_extension","repetition":1}]}
//! ```

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{self, Deserializer, MapAccess, Visitor};
use serde::ser::{SerializeMap, Serializer};
use serde::{Deserialize, Serialize};

/// The twelve muscles recorded in the study (Table 3-2), in the study's order.
pub use crate::study::Channel as Muscle;
/// The study's tests: six MVC tests, then the twelve braking/bracing conditions.
/// [`TestName::all`] gives the fixed output order.
pub use crate::study::TestName;

/// One value per muscle, serialized as a JSON object keyed by the muscle
/// names in the study's order (MG, LG, ... GMAX).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MuscleMap<T>(pub [T; 12]);

impl<T> MuscleMap<T> {
    pub fn get(&self, m: Muscle) -> &T {
        &self.0[m.index()]
    }
    pub fn iter(&self) -> impl Iterator<Item = (Muscle, &T)> {
        Muscle::ALL.iter().copied().zip(self.0.iter())
    }
}

impl<T: Serialize> Serialize for MuscleMap<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(12))?;
        for (m, v) in self.iter() {
            map.serialize_entry(m.as_str(), v)?;
        }
        map.end()
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for MuscleMap<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(std::marker::PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for V<T> {
            type Value = MuscleMap<T>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an object with one entry per muscle (MG ... GMAX)")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut a: A) -> Result<Self::Value, A::Error> {
                let mut slots: [Option<T>; 12] = Default::default();
                while let Some(k) = a.next_key::<String>()? {
                    let m: Muscle = k
                        .parse()
                        .map_err(|_| de::Error::custom(format!("unknown muscle {k:?}")))?;
                    if slots[m.index()].replace(a.next_value()?).is_some() {
                        return Err(de::Error::custom(format!("duplicate muscle {k}")));
                    }
                }
                let mut out = Vec::with_capacity(12);
                for (m, s) in Muscle::ALL.iter().zip(slots) {
                    out.push(s.ok_or_else(|| de::Error::custom(format!("missing muscle {m}")))?);
                }
                match out.try_into() {
                    Ok(arr) => Ok(MuscleMap(arr)),
                    Err(_) => unreachable!("twelve entries"),
                }
            }
        }
        d.deserialize_map(V(std::marker::PhantomData))
    }
}

/// Values for the muscles a session recorded: any subset of the twelve (a
/// 4- or 6-channel EMG system records some of them). Serialized as a JSON
/// object of the present muscles in the study's order; a session of all
/// twelve serializes exactly as a [`MuscleMap`].
#[derive(Debug, Clone, PartialEq)]
pub struct MuscleSubset<T>(pub [Option<T>; 12]);

impl<T> Default for MuscleSubset<T> {
    fn default() -> Self {
        MuscleSubset(Default::default())
    }
}

impl<T> MuscleSubset<T> {
    pub fn get(&self, m: Muscle) -> Option<&T> {
        self.0[m.index()].as_ref()
    }
    /// The present muscles, in the study's order.
    pub fn iter(&self) -> impl Iterator<Item = (Muscle, &T)> {
        Muscle::ALL.iter().copied().zip(self.0.iter()).filter_map(|(m, v)| v.as_ref().map(|v| (m, v)))
    }
    /// The muscles without a value, in the study's order.
    pub fn missing(&self) -> impl Iterator<Item = Muscle> + '_ {
        Muscle::ALL.iter().copied().filter(|m| self.0[m.index()].is_none())
    }
    pub fn len(&self) -> usize {
        self.0.iter().filter(|v| v.is_some()).count()
    }
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// The same muscles, other values.
    pub fn map<U>(&self, mut f: impl FnMut(Muscle, &T) -> U) -> MuscleSubset<U> {
        let mut out = MuscleSubset::default();
        for (m, v) in self.iter() {
            out.0[m.index()] = Some(f(m, v));
        }
        out
    }
}

impl<T> From<MuscleMap<T>> for MuscleSubset<T> {
    fn from(m: MuscleMap<T>) -> Self {
        MuscleSubset(m.0.map(Some))
    }
}

impl<T: Serialize> Serialize for MuscleSubset<T> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut map = s.serialize_map(Some(self.len()))?;
        for (m, v) in self.iter() {
            map.serialize_entry(m.as_str(), v)?;
        }
        map.end()
    }
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for MuscleSubset<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(std::marker::PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for V<T> {
            type Value = MuscleSubset<T>;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an object with an entry per recorded muscle (of MG ... GMAX)")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut a: A) -> Result<Self::Value, A::Error> {
                let mut out = MuscleSubset::default();
                while let Some(k) = a.next_key::<String>()? {
                    let m: Muscle = k
                        .parse()
                        .map_err(|_| de::Error::custom(format!("unknown muscle {k:?}")))?;
                    if out.0[m.index()].replace(a.next_value()?).is_some() {
                        return Err(de::Error::custom(format!("duplicate muscle {k}")));
                    }
                }
                Ok(out)
            }
        }
        d.deserialize_map(V(std::marker::PhantomData))
    }
}

/// What a manifest channel label stands for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChannelRole {
    Emg(Muscle),
    /// The channel whose history defines the hold window.
    Force,
}

impl ChannelRole {
    pub fn name(self) -> &'static str {
        match self {
            ChannelRole::Emg(m) => m.as_str(),
            ChannelRole::Force => "force",
        }
    }
}

/// One line of `recordings`, exactly as the manifest gives it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RecordingEntry {
    /// Path relative to the manifest's folder.
    pub file: String,
    /// Test name as written (validated by [`Manifest::validate`]).
    pub test: String,
    pub repetition: u32,
}

/// The manifest as read from JSON, before validation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Manifest {
    pub session_date: String,
    /// Analog label (C3D `ANALOG:LABELS` entry or CSV header) -> study channel
    /// name (`MG` ... `GMAX`) or `force`.
    pub channels: BTreeMap<String, String>,
    pub recordings: Vec<RecordingEntry>,
}

/// A manifest that passed [`Manifest::validate`].
#[derive(Debug, Clone, PartialEq)]
pub struct ValidManifest {
    pub session_date: String,
    /// Analog label of each recorded muscle (any subset of the twelve, at
    /// least one), in study order.
    pub emg_labels: MuscleSubset<String>,
    /// Analog label of the force channel.
    pub force_label: String,
    /// Recordings in manifest order, with parsed test names.
    pub recordings: Vec<ValidEntry>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct ValidEntry {
    pub file: String,
    pub test: TestName,
    pub repetition: u32,
}

/// Why a manifest is not usable. `file` is the recording concerned, if any.
#[derive(Debug, Clone, PartialEq)]
pub enum ManifestProblem {
    /// Message about the manifest as a whole.
    General(String),
    UnknownTest {
        file: String,
        test: String,
    },
    Duplicate {
        file: String,
        other: String,
        test: String,
        repetition: u32,
    },
    /// `recordings[index]` names the same file as `recordings[first]`: each
    /// file is one recording (and is decoded once).
    DuplicateFile {
        file: String,
        index: usize,
        first: usize,
    },
}

impl Manifest {
    /// Check channel names, test names, (test, repetition) uniqueness and that
    /// no file is named twice.
    pub fn validate(&self) -> Result<ValidManifest, ManifestProblem> {
        let d = self.session_date.as_bytes();
        let date_ok = d.len() == 10
            && d[4] == b'-'
            && d[7] == b'-'
            && d.iter()
                .enumerate()
                .all(|(i, c)| i == 4 || i == 7 || c.is_ascii_digit());
        if !date_ok {
            return Err(ManifestProblem::General(format!(
                "session_date {:?} is not YYYY-MM-DD",
                self.session_date
            )));
        }
        let mut emg: [Option<String>; 12] = Default::default();
        let mut force: Option<String> = None;
        for (label, name) in &self.channels {
            if label.trim() != label || label.is_empty() {
                return Err(ManifestProblem::General(format!(
                    "channel label {label:?} is empty or has surrounding spaces"
                )));
            }
            if name == "force" {
                if let Some(prev) = force.replace(label.clone()) {
                    return Err(ManifestProblem::General(format!(
                        "two force channels: {prev} and {label}"
                    )));
                }
            } else if let Ok(m) = name.parse::<Muscle>() {
                if let Some(prev) = emg[m.index()].replace(label.clone()) {
                    return Err(ManifestProblem::General(format!(
                        "muscle {m} is mapped twice: {prev} and {label}"
                    )));
                }
            } else {
                return Err(ManifestProblem::General(format!(
                    "channel {label}: unknown channel name {name:?} \
                     (expected one of MG LG SOL TA RF VL VM AL BFLH BFSH GMED GMAX or force)"
                )));
            }
        }
        let force_label = force.ok_or_else(|| {
            ManifestProblem::General("no channel is mapped to \"force\"".to_string())
        })?;
        // Any subset of the twelve: the muscles without a channel are reported
        // by the session and left to the tuning's fallback rules.
        let emg_labels = MuscleSubset(emg);
        if emg_labels.is_empty() {
            return Err(ManifestProblem::General(
                "no channel is mapped to a muscle (map at least one of MG LG SOL TA RF VL VM AL BFLH BFSH GMED GMAX)".to_string(),
            ));
        }

        if self.recordings.is_empty() {
            return Err(ManifestProblem::General("no recordings".to_string()));
        }
        let mut seen: BTreeMap<(TestName, u32), &str> = BTreeMap::new();
        let mut files: std::collections::HashMap<&str, usize> =
            std::collections::HashMap::with_capacity(self.recordings.len());
        let mut recordings = Vec::with_capacity(self.recordings.len());
        for (index, r) in self.recordings.iter().enumerate() {
            if r.file.is_empty() {
                return Err(ManifestProblem::General(
                    "a recording has an empty file name".into(),
                ));
            }
            if let Some(&first) = files.get(r.file.as_str()) {
                return Err(ManifestProblem::DuplicateFile {
                    file: r.file.clone(),
                    index,
                    first,
                });
            }
            files.insert(&r.file, index);
            let test: TestName = r.test.parse().map_err(|_| ManifestProblem::UnknownTest {
                file: r.file.clone(),
                test: r.test.clone(),
            })?;
            if let Some(other) = seen.insert((test, r.repetition), &r.file) {
                return Err(ManifestProblem::Duplicate {
                    file: r.file.clone(),
                    other: other.to_string(),
                    test: r.test.clone(),
                    repetition: r.repetition,
                });
            }
            recordings.push(ValidEntry {
                file: r.file.clone(),
                test,
                repetition: r.repetition,
            });
        }
        Ok(ValidManifest {
            session_date: self.session_date.clone(),
            emg_labels,
            force_label,
            recordings,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn example() -> Manifest {
        serde_json::from_str(
            r#"{"session_date":"2026-01-31","channels":{"EMG1":"MG","EMG2":"LG","EMG3":"SOL","EMG4":"TA","EMG5":"RF","EMG6":"VL","EMG7":"VM","EMG8":"AL","EMG9":"BFLH","EMG10":"BFSH","EMG11":"GMED","EMG12":"GMAX","Fx":"force"},"recordings":[{"file":"mvc_knee_ext_1.c3d","test":"knee_extension","repetition":1},{"file":"brake_max_90_1.csv","test":"one_foot_braking_max_90","repetition":1}]}"#,
        )
        .unwrap()
    }

    #[test]
    fn brief_example_validates() {
        let v = example().validate().unwrap();
        assert_eq!(v.force_label, "Fx");
        assert_eq!(v.emg_labels.get(Muscle::GMAX).unwrap(), "EMG12");
        assert_eq!(v.recordings[1].test.as_str(), "one_foot_braking_max_90");
    }

    #[test]
    fn test_names_round_trip_in_fixed_order() {
        let names: Vec<_> = TestName::all().map(|t| t.as_str()).collect();
        assert_eq!(names.len(), 18);
        assert_eq!(names[0], "knee_extension");
        assert_eq!(names[5], "hip_adduction");
        for (i, t) in TestName::all().enumerate() {
            assert_eq!(t.index(), i);
            assert_eq!(t.as_str().parse::<TestName>().unwrap(), t);
        }
        assert!("two_foot_bracing_half_90".parse::<TestName>().is_ok());
        assert!("two_foot_braking_half_90".parse::<TestName>().is_err());
    }

    #[test]
    fn unknown_test_and_duplicate_are_named() {
        let mut m = example();
        m.recordings[1].test = "leg_press".into();
        assert!(
            matches!(m.validate(), Err(ManifestProblem::UnknownTest { file, .. }) if file == "brake_max_90_1.csv")
        );
        let mut m = example();
        m.recordings[1].test = "knee_extension".into();
        assert!(
            matches!(m.validate(), Err(ManifestProblem::Duplicate { file, other, .. })
            if file == "brake_max_90_1.csv" && other == "mvc_knee_ext_1.c3d")
        );
    }

    #[test]
    fn a_file_named_twice_is_refused_naming_both_entries() {
        let mut m = example();
        m.recordings[1].file = "mvc_knee_ext_1.c3d".into();
        assert_eq!(
            m.validate(),
            Err(ManifestProblem::DuplicateFile { file: "mvc_knee_ext_1.c3d".into(), index: 1, first: 0 })
        );
    }

    #[test]
    fn a_subset_of_the_muscles_is_a_valid_mapping() {
        let mut m = example();
        m.channels.retain(|l, _| ["EMG5", "EMG6", "EMG9", "EMG4", "Fx"].contains(&l.as_str()));
        let v = m.validate().unwrap();
        assert_eq!(v.emg_labels.iter().map(|(m, l)| format!("{m}={l}")).collect::<Vec<_>>(), ["TA=EMG4", "RF=EMG5", "VL=EMG6", "BFLH=EMG9"]);
        assert_eq!(v.emg_labels.missing().count(), 8);
        m.channels.retain(|l, _| l == "Fx");
        assert!(matches!(m.validate(), Err(ManifestProblem::General(s)) if s.contains("no channel is mapped to a muscle")));
    }

    #[test]
    fn muscle_subsets_serialize_present_muscles_only() {
        let mut s = MuscleSubset::<f64>::default();
        s.0[Muscle::VL.index()] = Some(0.5);
        s.0[Muscle::MG.index()] = Some(1.0);
        let j = serde_json::to_string(&s).unwrap();
        assert_eq!(j, r#"{"MG":1.0,"VL":0.5}"#);
        assert_eq!(serde_json::from_str::<MuscleSubset<f64>>(&j).unwrap(), s);
        let full = MuscleSubset::from(MuscleMap([0.5f64; 12]));
        assert_eq!(serde_json::to_string(&full).unwrap(), serde_json::to_string(&MuscleMap([0.5f64; 12])).unwrap());
        assert!(serde_json::from_str::<MuscleSubset<f64>>(r#"{"XX":1}"#).is_err());
    }

    #[test]
    fn channel_mapping_problems() {
        let mut m = example();
        m.channels.insert("EMG13".into(), "MG".into());
        assert!(m.validate().is_err());
        let mut m = example();
        m.channels.insert("EMG3".into(), "soleus".into());
        assert!(m.validate().is_err());
    }

    #[test]
    fn muscle_map_serializes_in_study_order() {
        let m = MuscleMap([0.5f64; 12]);
        let s = serde_json::to_string(&m).unwrap();
        assert!(s.starts_with(r#"{"MG":0.5,"LG":0.5,"SOL""#), "{s}");
        let back: MuscleMap<f64> = serde_json::from_str(&s).unwrap();
        assert_eq!(back, m);
    }
}
