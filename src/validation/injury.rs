//! The study's worked example for the injury-risk curves (Chapter 5): the forces muscle
//! tension alone produced at knee contact, read through equations 5-2 and 5-3.

use crate::injury::{femur_risk, hip_risk, Population};

/// Figure 5-3's text: at knee contact (~31 ms), muscle tension alone produced approximately
/// 1.4 kN at the hip and 54.4 N m at the mid femoral shaft.
pub const HIP_KN_AT_CONTACT: f64 = 1.4;
pub const FEMUR_NM_AT_CONTACT: f64 = 54.4;
/// The time of knee contact in Figure 5-3's simulation, ms (approximate, as the study says).
const CONTACT_MS: f64 = 31.0;
/// The knee angle of the worked example's one-foot maximum braking, deg.
const KNEE_DEG: f64 = 90.0;
/// The risk the section gives each load alone for scale (a probability).
const SCALE_RISK: f64 = 0.01;

/// The report section (markdown); every number in it is computed here.
pub fn section(number: u32) -> String {
    let p = Population::default();
    let hip = hip_risk(HIP_KN_AT_CONTACT, p.stature_cm, p.hip_flexion_deg, p.hip_abduction_deg);
    let femur = femur_risk(FEMUR_NM_AT_CONTACT, p.femur_area_mm2);
    // The load that alone gives SCALE_RISK, for scale (bisection on the monotone curves).
    let at_one_percent = |f: &dyn Fn(f64) -> f64, hi: f64| {
        let (mut a, mut b) = (1e-6, hi);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if f(m) < SCALE_RISK {
                a = m
            } else {
                b = m
            }
        }
        0.5 * (a + b)
    };
    let hip_1 = at_one_percent(&|x| hip_risk(x, p.stature_cm, p.hip_flexion_deg, p.hip_abduction_deg), 1000.0);
    let femur_1 = at_one_percent(&|x| femur_risk(x, p.femur_area_mm2), 100_000.0);
    let risk_pct = 100.0 * SCALE_RISK;
    format!(
        "## {number}. Injury risk: the study's worked example (Chapter 5)\n\n\
         Section 5.3 (Figure 5-3): at knee contact (~{CONTACT_MS} ms), muscle tension alone, one-foot maximum braking at {KNEE_DEG} degrees knee angle, produced approximately {HIP_KN_AT_CONTACT} kN at the hip and {FEMUR_NM_AT_CONTACT} N m at the mid femoral shaft. Read through the printed curves (`legforce injury-risk`, `crate::injury`) for the study's population (stature {} cm, hip flexion {} deg, abduction {} deg, mid-shaft area {} mm²):\n\n\
         | load at knee contact, muscle tension alone | curve | risk | load alone giving a {risk_pct} % risk |\n|---|---|---|---|\n\
         | hip force {HIP_KN_AT_CONTACT} kN | equation 5-2 (Rupp et al. 2008) | {:.3e} | {:.2} kN |\n\
         | mid-shaft bending moment {FEMUR_NM_AT_CONTACT} N m | equation 5-3 (Kennedy et al. 2004) | {:.3e} | {:.1} N m |\n\n\
         Before any impact load, muscle tension alone carries no appreciable risk: it is {:.0} % of the hip force and {:.0} % of the mid-shaft moment that alone give a {risk_pct} % risk, and it adds to the impact's peaks (`legforce injury-risk --compare WITHOUT WITH`, docs/requests.md).\n\n",
        p.stature_cm,
        p.hip_flexion_deg,
        p.hip_abduction_deg,
        p.femur_area_mm2,
        hip,
        hip_1,
        femur,
        femur_1,
        100.0 * HIP_KN_AT_CONTACT / hip_1,
        100.0 * FEMUR_NM_AT_CONTACT / femur_1,
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The section's numbers are the curves' values, and the 1 % loads are where the curves cross 1 %.
    #[test]
    fn the_worked_example_is_computed() {
        let s = section(6);
        let p = Population::default();
        let hip = hip_risk(1.4, p.stature_cm, p.hip_flexion_deg, p.hip_abduction_deg);
        assert!(s.contains(&format!("{hip:.3e}")) && hip < 1e-6, "{s}");
        assert!(s.contains(&format!("{:.3e}", femur_risk(54.4, p.femur_area_mm2))));
        assert!((hip_risk(2.94, p.stature_cm, p.hip_flexion_deg, p.hip_abduction_deg) - 0.01).abs() < 2e-4 && s.contains("| 2.94 kN |"));
        assert!((femur_risk(251.8, p.femur_area_mm2) - 0.01).abs() < 2e-4 && s.contains("| 251.8 N m |"));
    }
}
