//! The study's 12 surface-EMG channels and the model muscles each compares with.
//!
//! MG and LG both compare with the single Gastrocnemius (the model has one
//! activation for both heads). GMED and GMAX compare with the three-part
//! gluteus medius and maximus as a whole: the channel's model activation is
//! the parts' total force over their total strength (the strength-weighted
//! mean activation), since a surface electrode over the muscle belly samples
//! the muscle, not one of the model's lines of action.

use crate::model::{Model, Side};
use crate::study::Channel;

/// The channel names in the study's order ([`Channel::NAMES`]).
pub const CHANNELS: [&str; 12] = Channel::NAMES;

/// The model muscles (Table A1 names) behind a channel; None for an unknown channel
/// (channel names are exact, as [`Channel`] parses them).
pub fn channel_muscles(channel: &str) -> Option<&'static [&'static str]> {
    Some(match channel.parse::<Channel>().ok()? {
        Channel::MG | Channel::LG => &["Gastrocnemius"],
        Channel::SOL => &["Soleus"],
        Channel::TA => &["TibialisAnterior"],
        Channel::RF => &["RectusFemoris"],
        Channel::VL => &["VastusLateralis"],
        Channel::VM => &["VastusMedialis"],
        Channel::AL => &["AdductorLongus"],
        Channel::BFLH => &["BicepsFemorisCaputLongum"],
        Channel::BFSH => &["BicepsFemorisCaputBreve"],
        Channel::GMED => &["GluteusMedius1", "GluteusMedius2", "GluteusMedius3"],
        Channel::GMAX => &["GluteusMaximus1", "GluteusMaximus2", "GluteusMaximus3"],
    })
}

/// A channel's model activation from one leg's forces and strengths (Table A1 order, N):
/// sum of the muscles' forces over the sum of their strengths.
pub fn channel_activation(model: &Model, side: Side, channel: &str, forces_n: &[f64], strengths_n: &[f64]) -> Option<f64> {
    let names = channel_muscles(channel)?;
    let (mut f, mut s) = (0.0, 0.0);
    for name in names {
        let row = model.leg(side).muscles.iter().position(|&i| model.muscles[i].name == *name)?;
        f += forces_n[row];
        s += strengths_n[row];
    }
    Some(f / s)
}
