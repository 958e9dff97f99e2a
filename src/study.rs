//! The study's vocabulary, defined once: its 12 surface-EMG channels
//! (Table 3-2) and its 18 test names (six MVC tests, then the 12
//! braking/bracing conditions), with their exact spellings and the study's
//! order. `subjects`, `emg` and `tasks::channels` all use these types.

use std::cmp::Ordering;
use std::fmt;
use std::str::FromStr;

use serde::{de, Deserialize, Deserializer, Serialize, Serializer};

// ---------------------------------------------------------------------------
// EMG channels
// ---------------------------------------------------------------------------

/// The twelve EMG channels (muscles) recorded in the study (Table 3-2), in the
/// study's order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Channel {
    MG,
    LG,
    SOL,
    TA,
    RF,
    VL,
    VM,
    AL,
    BFLH,
    BFSH,
    GMED,
    GMAX,
}

impl Channel {
    /// All twelve, in the study's order (the order of every output map).
    pub const ALL: [Channel; 12] = [
        Channel::MG,
        Channel::LG,
        Channel::SOL,
        Channel::TA,
        Channel::RF,
        Channel::VL,
        Channel::VM,
        Channel::AL,
        Channel::BFLH,
        Channel::BFSH,
        Channel::GMED,
        Channel::GMAX,
    ];
    /// The names of [`Channel::ALL`], in the same order.
    pub const NAMES: [&'static str; 12] = ["MG", "LG", "SOL", "TA", "RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"];
    /// The eight channels of Appendix D (the tuning channels): RF ... GMAX,
    /// the last eight of [`Channel::ALL`].
    pub const APPENDIX_D: [Channel; 8] = last_eight(Channel::ALL);
    /// The names of [`Channel::APPENDIX_D`], in the same order.
    pub const APPENDIX_D_NAMES: [&'static str; 8] = last_eight(Channel::NAMES);

    pub fn as_str(self) -> &'static str {
        Channel::NAMES[self.index()]
    }

    /// Position in [`Channel::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

const fn last_eight<T: Copy>(all: [T; 12]) -> [T; 8] {
    [all[4], all[5], all[6], all[7], all[8], all[9], all[10], all[11]]
}

impl fmt::Display for Channel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Exact names only (`"MG"`, not `"mg"`).
impl FromStr for Channel {
    type Err = ();
    fn from_str(s: &str) -> Result<Self, ()> {
        Channel::ALL.iter().copied().find(|c| c.as_str() == s).ok_or(())
    }
}

// ---------------------------------------------------------------------------
// Test names
// ---------------------------------------------------------------------------

/// Braking task of a pedal condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize, utoipa::ToSchema)]
#[serde(rename_all = "snake_case")]
pub enum Task {
    /// Right foot only on the foot plate.
    OneFootBraking,
    /// Both feet on the foot plate (forces in the files are the plate total).
    TwoFootBracing,
}

impl Task {
    pub const ALL: [Task; 2] = [Task::OneFootBraking, Task::TwoFootBracing];
    pub fn as_str(self) -> &'static str {
        match self {
            Task::OneFootBraking => "one_foot_braking",
            Task::TwoFootBracing => "two_foot_bracing",
        }
    }
}

/// Effort level: maximum, or the study's sub-maximum (50 % of maximum).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Level {
    Max,
    Half,
}

impl Level {
    pub const ALL: [Level; 2] = [Level::Max, Level::Half];
    pub fn as_str(self) -> &'static str {
        match self {
            Level::Max => "max",
            Level::Half => "half",
        }
    }
}

/// Initial (target) included knee angle of a condition, degrees.
pub const KNEE_TARGETS_DEG: [u16; 3] = [120, 105, 90];

/// One of the 12 braking/bracing conditions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Condition {
    pub task: Task,
    pub level: Level,
    /// 120, 105 or 90.
    pub knee_target_deg: u16,
}

/// The six isometric maximum-voluntary-contraction tests.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum MvcTest {
    KneeExtension,
    KneeFlexion,
    HipExtension,
    HipFlexion,
    HipAbduction,
    HipAdduction,
}

impl MvcTest {
    pub const ALL: [MvcTest; 6] = [
        MvcTest::KneeExtension,
        MvcTest::KneeFlexion,
        MvcTest::HipExtension,
        MvcTest::HipFlexion,
        MvcTest::HipAbduction,
        MvcTest::HipAdduction,
    ];
    pub fn as_str(self) -> &'static str {
        TEST_NAMES[self as usize]
    }
}

/// The 18 test names in the study's order: the six MVC tests, then the 12
/// conditions in file order (task, level, knee 120/105/90).
const TEST_NAMES: [&str; 18] = [
    "knee_extension",
    "knee_flexion",
    "hip_extension",
    "hip_flexion",
    "hip_abduction",
    "hip_adduction",
    "one_foot_braking_max_120",
    "one_foot_braking_max_105",
    "one_foot_braking_max_90",
    "one_foot_braking_half_120",
    "one_foot_braking_half_105",
    "one_foot_braking_half_90",
    "two_foot_bracing_max_120",
    "two_foot_bracing_max_105",
    "two_foot_bracing_max_90",
    "two_foot_bracing_half_120",
    "two_foot_bracing_half_105",
    "two_foot_bracing_half_90",
];

/// One of the study's 18 test names: six MVC tests and the 12 conditions
/// `{one_foot_braking,two_foot_bracing}_{max,half}_{120,105,90}`.
///
/// Ordered by [`TestName::index`] (the study's order). Serialized as its name.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum TestName {
    Mvc(MvcTest),
    Condition(Condition),
}

/// [`TestName::ALL`]: the MVC tests, then the conditions by task, level, knee.
const fn all_test_names() -> [TestName; 18] {
    let mut v = [TestName::Mvc(MvcTest::KneeExtension); 18];
    let mut i = 0;
    while i < 6 {
        v[i] = TestName::Mvc(MvcTest::ALL[i]);
        i += 1;
    }
    let mut t = 0;
    while t < 2 {
        let mut l = 0;
        while l < 2 {
            let mut k = 0;
            while k < 3 {
                v[i] = TestName::Condition(Condition { task: Task::ALL[t], level: Level::ALL[l], knee_target_deg: KNEE_TARGETS_DEG[k] });
                i += 1;
                k += 1;
            }
            l += 1;
        }
        t += 1;
    }
    v
}

impl TestName {
    /// All 18 in the study's order (the order of [`TestName::index`]).
    pub const ALL: [TestName; 18] = all_test_names();

    /// All 18 test names: the six MVC tests, then the 12 conditions in file order
    /// (task, level, knee 120/105/90). An iterator that also has `len()` and
    /// `iter()`.
    pub fn all() -> AllTestNames {
        AllTestNames(TestName::ALL.into_iter())
    }

    /// The exact name.
    pub fn as_str(self) -> &'static str {
        TEST_NAMES[self.index()]
    }

    /// Position in the study's order ([`TestName::ALL`]).
    pub fn index(self) -> usize {
        match self {
            TestName::Mvc(m) => m as usize,
            TestName::Condition(c) => {
                let knee = KNEE_TARGETS_DEG.iter().position(|&k| k == c.knee_target_deg).expect("a study knee target");
                6 + 6 * c.task as usize + 3 * c.level as usize + knee
            }
        }
    }

    /// True for the six maximum-voluntary-contraction tests.
    pub fn is_mvc(self) -> bool {
        matches!(self, TestName::Mvc(_))
    }

    pub fn condition(self) -> Option<Condition> {
        match self {
            TestName::Condition(c) => Some(c),
            TestName::Mvc(_) => None,
        }
    }

    /// Map an Appendix D "Trial" label ("knee extension", "knee 90 Max. (one-foot)",
    /// "knee 105 Max (braking)", ...) to a test name. "braking"/"one-foot" mean
    /// one-foot braking, "bracing"/"two-foot" two-foot bracing; all are maximal.
    pub fn from_trial_label(label: &str) -> Result<TestName, String> {
        let low = label.split_whitespace().collect::<Vec<_>>().join(" ").to_lowercase();
        for m in MvcTest::ALL {
            if low == m.as_str().replace('_', " ") {
                return Ok(TestName::Mvc(m));
            }
        }
        let unknown = || format!("unknown trial label {label:?}");
        let rest = low.strip_prefix("knee ").ok_or_else(unknown)?;
        let (knee, rest) = rest.split_once(' ').ok_or_else(unknown)?;
        let knee: u16 = knee.parse().map_err(|_| unknown())?;
        let rest = rest.strip_prefix("max").ok_or_else(unknown)?;
        let rest = rest.strip_prefix('.').unwrap_or(rest);
        let task = match rest {
            " (one-foot)" | " (braking)" => Task::OneFootBraking,
            " (two-foot)" | " (bracing)" => Task::TwoFootBracing,
            _ => return Err(unknown()),
        };
        if !KNEE_TARGETS_DEG.contains(&knee) {
            return Err(unknown());
        }
        Ok(TestName::Condition(Condition { task, level: Level::Max, knee_target_deg: knee }))
    }
}

/// [`TestName::all`]: the 18 test names in order.
#[derive(Debug, Clone)]
pub struct AllTestNames(std::array::IntoIter<TestName, 18>);

impl AllTestNames {
    /// The names not yet iterated, by reference.
    pub fn iter(&self) -> std::slice::Iter<'_, TestName> {
        self.0.as_slice().iter()
    }
}

impl Iterator for AllTestNames {
    type Item = TestName;
    fn next(&mut self) -> Option<TestName> {
        self.0.next()
    }
    fn size_hint(&self) -> (usize, Option<usize>) {
        self.0.size_hint()
    }
}

impl ExactSizeIterator for AllTestNames {}

impl<'a> IntoIterator for &'a AllTestNames {
    type Item = &'a TestName;
    type IntoIter = std::slice::Iter<'a, TestName>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl PartialOrd for TestName {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for TestName {
    fn cmp(&self, other: &Self) -> Ordering {
        self.index().cmp(&other.index())
    }
}

impl Condition {
    /// The 12 conditions in file order.
    pub fn all() -> Vec<Condition> {
        TestName::ALL.iter().filter_map(|t| t.condition()).collect()
    }

    /// The six maximal conditions (Table 3-6, 4-3, 4-4 columns), in table order.
    pub fn maximal() -> Vec<Condition> {
        Condition::all().into_iter().filter(|c| c.level == Level::Max).collect()
    }
}

impl fmt::Display for Condition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}_{}_{}", self.task.as_str(), self.level.as_str(), self.knee_target_deg)
    }
}

impl fmt::Display for TestName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Exact names only; the error is `unknown test name "<s>"`.
impl FromStr for TestName {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        TEST_NAMES.iter().position(|n| *n == s).map(|i| TestName::ALL[i]).ok_or_else(|| format!("unknown test name {s:?}"))
    }
}

impl FromStr for Condition {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.parse::<TestName>()? {
            TestName::Condition(c) => Ok(c),
            TestName::Mvc(_) => Err(format!("{s:?} is an MVC test, not a braking/bracing condition")),
        }
    }
}

impl Serialize for TestName {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.as_str())
    }
}

impl<'de> Deserialize<'de> for TestName {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse().map_err(de::Error::custom)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_index_and_order_agree() {
        for (i, t) in TestName::ALL.iter().enumerate() {
            assert_eq!(t.index(), i);
            assert_eq!(t.as_str(), TEST_NAMES[i]);
            assert_eq!(t.to_string(), t.as_str());
            assert_eq!(t.as_str().parse::<TestName>().unwrap(), *t);
            assert_eq!(t.is_mvc(), i < 6);
        }
        for (i, c) in Condition::all().iter().enumerate() {
            assert_eq!(c.to_string(), TEST_NAMES[6 + i]);
        }
        for m in MvcTest::ALL {
            assert_eq!(TestName::Mvc(m).as_str(), m.as_str());
        }
        for (i, c) in Channel::ALL.iter().enumerate() {
            assert_eq!(c.index(), i);
            assert_eq!(c.as_str().parse::<Channel>(), Ok(*c));
        }
        assert!("mg".parse::<Channel>().is_err());
        assert_eq!(Channel::APPENDIX_D.map(Channel::as_str), ["RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"]);
        assert_eq!(Channel::APPENDIX_D.map(Channel::as_str), Channel::APPENDIX_D_NAMES);
        assert_eq!("leg_press".parse::<TestName>().unwrap_err(), "unknown test name \"leg_press\"");
        let all = TestName::all();
        assert_eq!(all.len(), 18);
        assert_eq!(all.iter().count(), 18);
        assert_eq!(all.count(), 18);
    }
}
