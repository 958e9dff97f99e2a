//! The study's 12 surface-EMG channels and the model muscles each compares with.
//!
//! MG and LG both compare with the single Gastrocnemius (the model has one
//! activation for both heads). GMED and GMAX compare with the three-part
//! gluteus medius and maximus as a whole: the channel's model activation is
//! the parts' total force over their total strength (the strength-weighted
//! mean activation), since a surface electrode over the muscle belly samples
//! the muscle, not one of the model's lines of action.

use crate::model::{Model, Side};

pub const CHANNELS: [&str; 12] = ["MG", "LG", "SOL", "TA", "RF", "VL", "VM", "AL", "BFLH", "BFSH", "GMED", "GMAX"];

/// The model muscles (Table A1 names) behind a channel; None for an unknown channel.
pub fn channel_muscles(channel: &str) -> Option<&'static [&'static str]> {
    Some(match channel {
        "MG" | "LG" => &["Gastrocnemius"],
        "SOL" => &["Soleus"],
        "TA" => &["TibialisAnterior"],
        "RF" => &["RectusFemoris"],
        "VL" => &["VastusLateralis"],
        "VM" => &["VastusMedialis"],
        "AL" => &["AdductorLongus"],
        "BFLH" => &["BicepsFemorisCaputLongum"],
        "BFSH" => &["BicepsFemorisCaputBreve"],
        "GMED" => &["GluteusMedius1", "GluteusMedius2", "GluteusMedius3"],
        "GMAX" => &["GluteusMaximus1", "GluteusMaximus2", "GluteusMaximus3"],
        _ => return None,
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
