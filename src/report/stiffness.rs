//! The stiffness analysis as Markdown and JSON (`ident stiffness`, and the fit report's section).

use serde_json::{json, Value};

use crate::stiffness::{EigenMethod, StiffnessAnalysis};

fn sig(v: f64) -> String {
    super::numbers::sig(v, 6)
}

/// A finite number, or null: JSON has no NaN or infinity.
pub fn number(v: f64) -> Value {
    if v.is_finite() { json!(v) } else { Value::Null }
}

pub fn pairs(eigenvalues: &[(f64, f64)]) -> Value {
    Value::Array(eigenvalues.iter().map(|&(re, im)| json!([number(re), number(im)])).collect())
}

/// One experiment's entry of `stiffness.json` (SPEC: name, eigenvalues_t0, eigenvalues_along,
/// ratio, stiff, integrator, reason; the step figures are extra).
pub fn experiment_json(name: &str, a: &StiffnessAnalysis) -> Value {
    json!({
        "name": name,
        "eigenvalues_t0": pairs(&a.eigenvalues_t0),
        "eigenvalues_along": a.along.iter().map(|s| json!({"t": s.t, "eigenvalues": pairs(&s.eigenvalues)})).collect::<Vec<_>>(),
        "ratio": number(a.ratio),
        "stiff": a.stiff,
        "integrator": a.integrator.name(),
        "reason": a.reason,
        "span": a.span,
        "h_stability": number(a.h_stability),
        "h_accuracy": number(a.h_accuracy),
        "explicit_steps_estimate": number(a.explicit_steps),
        "implicit_steps": a.implicit_steps,
        "eigenvalue_method": match a.eigen_method { EigenMethod::Exact => "schur", EigenMethod::GershgorinBound => "gershgorin_bound" },
    })
}

pub fn complex(re: f64, im: f64) -> String {
    let r = sig(re);
    if im == 0.0 {
        r
    } else {
        format!("{r} {} {}i", if im < 0.0 { "-" } else { "+" }, sig(im.abs()))
    }
}

/// The Markdown section for one experiment (heading level 3).
pub fn experiment_markdown(name: &str, a: &StiffnessAnalysis) -> String {
    let mut s = format!("### Experiment `{name}`\n\n");
    s.push_str(&format!(
        "**Verdict: {}.** Integrator: `{}`. {}.\n\n",
        if a.stiff { "stiff" } else { "not stiff" },
        a.integrator.name(),
        capitalise(&a.reason)
    ));
    s.push_str("| quantity | value |\n| --- | ---: |\n");
    s.push_str(&format!("| time span | {} s |\n", sig(a.span)));
    s.push_str(&format!("| stiffness ratio max\\|Re λ\\| / min\\|Re λ\\| | {} |\n", sig(a.ratio)));
    s.push_str(&format!("| explicit (dopri5) stability-limited step | {} s |\n", sig(a.h_stability)));
    s.push_str(&format!("| accuracy-limited step (median esdirk5 step) | {} s |\n", sig(a.h_accuracy)));
    s.push_str(&format!("| explicit steps needed (estimate) | {} |\n", sig(a.explicit_steps.round())));
    s.push_str(&format!("| implicit steps taken | {} |\n\n", a.implicit_steps));
    match a.eigen_method {
        EigenMethod::Exact => {
            s.push_str("Eigenvalues of the state Jacobian at t0:\n\n| # | eigenvalue (1/s) |\n| ---: | ---: |\n");
            for (i, &(re, im)) in a.eigenvalues_t0.iter().enumerate() {
                s.push_str(&format!("| {} | {} |\n", i + 1, complex(re, im)));
            }
            s.push_str("\nAlong the trajectory:\n\n| t (s) | most negative Re λ | least negative Re λ | largest \\|Im λ\\| | stability-limited step (s) |\n| ---: | ---: | ---: | ---: | ---: |\n");
            for sp in &a.along {
                let re: Vec<f64> = sp.eigenvalues.iter().map(|e| e.0).filter(|r| *r < 0.0).collect();
                let lo = re.iter().copied().fold(f64::NAN, f64::min);
                let hi = re.iter().copied().fold(f64::NAN, f64::max);
                let im = sp.eigenvalues.iter().map(|e| e.1.abs()).fold(0.0, f64::max);
                s.push_str(&format!("| {} | {} | {} | {} | {} |\n", sig(sp.t), sig(lo), sig(hi), sig(im), sig(sp.h_stability)));
            }
        }
        EigenMethod::GershgorinBound => {
            s.push_str("The model is too large for a dense eigen-decomposition at every point; the spectral radius is bounded by Gershgorin discs and the stability-limited step is taken on the negative real axis.\n");
        }
    }
    s.push('\n');
    s
}

fn capitalise(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().collect::<String>() + c.as_str(),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits() {
        assert_eq!(sig(3.872983346), "3.87298");
        assert_eq!(sig(-99996.0), "-99996");
        assert_eq!(sig(1e-5), "1e-5");
        assert_eq!(sig(0.25), "0.25");
        assert_eq!(complex(-0.25, -25.559), "-0.25 - 25.559i");
    }
}
