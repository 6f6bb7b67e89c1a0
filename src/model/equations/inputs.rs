//! Measured input signals (SPEC.md, "Measured inputs"): samples u_k at times t_k, read from an
//! experiment's data, and how they are read between samples.

/// How an input is read between its samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interpolation {
    /// Linear between neighbouring samples: continuous, with a kink at each sample.
    Linear,
    /// Zero-order hold, right-continuous: u(t) = u_k for t_k <= t < t_k+1, a jump at each sample.
    Previous,
}

impl Interpolation {
    pub fn name(self) -> &'static str {
        match self {
            Interpolation::Linear => "linear",
            Interpolation::Previous => "previous",
        }
    }

    pub fn from_name(name: &str) -> Option<Interpolation> {
        [Interpolation::Linear, Interpolation::Previous].into_iter().find(|i| i.name() == name)
    }
}

/// One input's samples: times strictly increasing, values finite, at least one sample.
#[derive(Debug, Clone, PartialEq)]
pub struct Signal {
    pub interpolation: Interpolation,
    pub times: Vec<f64>,
    pub values: Vec<f64>,
}

impl Signal {
    /// A signal that is `value` everywhere (a model compiled only to be described).
    pub fn constant(interpolation: Interpolation, value: f64) -> Signal {
        Signal { interpolation, times: vec![0.0], values: vec![value] }
    }

    /// u(t); before the first sample and after the last the end value is held.
    #[inline]
    pub fn at(&self, t: f64) -> f64 {
        let (times, values) = (&self.times, &self.values);
        // The number of samples at or before t: the hold's sample is the last of them, so a
        // sample time itself reads the new value (right-continuity).
        let k = times.partition_point(|&s| s <= t);
        if values.len() != times.len() || values.is_empty() {
            // Not a signal the problem layer builds; a value that fails the integration, not a panic.
            return f64::NAN;
        }
        if k == 0 {
            return values[0];
        }
        if k >= times.len() {
            return values[times.len() - 1];
        }
        match self.interpolation {
            Interpolation::Previous => values[k - 1],
            Interpolation::Linear => {
                let (t0, t1) = (times[k - 1], times[k]);
                let (u0, u1) = (values[k - 1], values[k]);
                u0 + (u1 - u0) * ((t - t0) / (t1 - t0))
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn signal(interpolation: Interpolation) -> Signal {
        Signal { interpolation, times: vec![1.0, 2.0, 4.0], values: vec![10.0, 20.0, 0.0] }
    }

    #[test]
    fn zero_order_hold_is_right_continuous_and_holds_its_ends() {
        let s = signal(Interpolation::Previous);
        assert_eq!(s.at(0.0), 10.0);
        assert_eq!(s.at(1.0), 10.0);
        assert_eq!(s.at(1.999), 10.0);
        assert_eq!(s.at(2.0), 20.0);
        assert_eq!(s.at(3.9), 20.0);
        assert_eq!(s.at(4.0), 0.0);
        assert_eq!(s.at(100.0), 0.0);
    }

    #[test]
    fn a_malformed_signal_reads_as_nan() {
        let empty = Signal { interpolation: Interpolation::Linear, times: vec![], values: vec![] };
        assert!(empty.at(1.0).is_nan());
        let ragged = Signal { interpolation: Interpolation::Previous, times: vec![0.0, 1.0], values: vec![1.0] };
        assert!(ragged.at(0.5).is_nan());
    }

    #[test]
    fn linear_interpolates_and_holds_its_ends() {
        let s = signal(Interpolation::Linear);
        assert_eq!(s.at(0.0), 10.0);
        assert_eq!(s.at(1.5), 15.0);
        assert_eq!(s.at(2.0), 20.0);
        assert_eq!(s.at(3.0), 10.0);
        assert_eq!(s.at(5.0), 0.0);
    }
}
