//! `hydraulic_loop` (MODELS.md section 5): an oil loop driven by a pressure-compensated axial
//! piston pump, through a check valve, a distributor that opens during the first `dt_open`
//! seconds, a leaking filter and a heat exchanger whose wall is heated by an external body.
//!
//! The fluid is incompressible and its temperature one node (it propagates instantly along the
//! pipes), so the pressures are algebraic: they follow the loop from the tank back to the pump,
//! adding each component's loss 0.5 kk rho Q|Q| / Area^2. The states are the exchanger wall's
//! capacitive layer T2, the fluid Tf, the pilot piston (xk, vk) that sets the pump's swash angle,
//! and the tank volume VT, which only integrates the filter leak.

use std::f64::consts::PI;

use num_dual::DualNum;

use super::{
    BuiltIn, Constants, Equations, Model, ModelError, ModelInfo, OptionKind, OptionSpec, OptionValue, Options, Quantity,
    Settings,
};

const KIND: &str = "hydraulic_loop";

// Parameter indices, in the order of `info().parameters`.
const H: usize = 0;
const KF: usize = 1;
const KL: usize = 2;
const KD: usize = 3;
const KCV: usize = 4;
const KP: usize = 5;
const RK: usize = 6;
const F0: usize = 7;
const KAPPA: usize = 8;
const QC: usize = 9;

/// A straight pipe: its distributed loss uses kk = f L / D over the pipe section.
#[derive(Debug, Clone, Copy)]
struct Line {
    /// f L / D.
    kk: f64,
}

pub struct HydraulicLoop {
    info: ModelInfo,
    cooler: bool,
    rho: f64,
    p_tank: f64,
    line_t1: Line,
    line_34: Line,
    line_56: Line,
    line_78: Line,
    line_9t: Line,
    /// Pipe section A = pi D^2 / 4.
    pipe_area: f64,
    /// Pump: n Np Ap, the displaced volume per unit stroke and second.
    pump_rate: f64,
    /// Stroke per unit of (c_max - xk): dp / lc.
    stroke_ratio: f64,
    c_max: f64,
    p_nom: f64,
    /// Pilot piston section Ak and the ratio Ak / Akp that scales its speed into the orifice.
    ak: f64,
    ak_over_akp: f64,
    mk: f64,
    /// Distributor radius r = d0 / 2 and opening time.
    r: f64,
    dt_open: f64,
    // Exchanger wall and fluid.
    ae: f64,
    k2: f64,
    l2: f64,
    k3: f64,
    l3: f64,
    req1: f64,
    c2: f64,
    cf: f64,
    t0: f64,
    k_t: f64,
    w: f64,
}

/// The loop's algebraic variables at one instant (MODELS.md's "Derived" and pressure chain).
struct Circuit<D> {
    q1: D,
    q7: D,
    qh: D,
    /// P1..P9 in order (index 0 is P1).
    pressure: [D; 9],
    pk: D,
    ad: f64,
}

fn option_specs() -> Vec<OptionSpec> {
    vec![OptionSpec {
        name: "cooler",
        kind: OptionKind::Choice(vec!["on", "off"]),
        default: OptionValue::Text("on".into()),
        description: "the cooler removes Qc from the fluid (on) or is left out as in the report (off)",
    }]
}

fn constant_specs() -> Vec<Quantity> {
    vec![
        Quantity::new("rho", 1000.0, "kg/m^3", "fluid density"),
        Quantity::new("cw", 4186.0, "J/(kg K)", "fluid specific heat"),
        Quantity::new("D", 0.02, "m", "pipe diameter"),
        Quantity::new("PT", 1e5, "Pa", "tank pressure"),
        Quantity::new("L_T1", 0.5, "m", "length of line T-1"),
        Quantity::new("f_T1", 0.032, "1", "friction factor of line T-1"),
        Quantity::new("L_34", 1.5, "m", "length of line 3-4"),
        Quantity::new("f_34", 0.032, "1", "friction factor of line 3-4"),
        Quantity::new("L_56", 2.7, "m", "length of line 5-6"),
        Quantity::new("f_56", 0.040, "1", "friction factor of line 5-6"),
        Quantity::new("L_78", 2.5, "m", "length of line 7-8"),
        Quantity::new("f_78", 0.028, "1", "friction factor of line 7-8"),
        Quantity::new("L_9T", 1.0, "m", "length of line 9-T"),
        Quantity::new("f_9T", 0.032, "1", "friction factor of line 9-T"),
        Quantity::new("Np", 9.0, "1", "number of pump pistons"),
        Quantity::new("Dp", 0.007, "m", "pump piston diameter"),
        Quantity::new("dp", 0.015, "m", "pump piston pitch radius (stroke = (dp/lc)(c_max - xk))"),
        Quantity::new("Pnom", 506625.0, "Pa", "nominal delivery pressure (5 atm)"),
        Quantity::new("n_rpm", 4000.0, "rpm", "pump speed"),
        Quantity::new("Dk", 0.01, "m", "pilot piston diameter"),
        Quantity::new("lc", 0.1, "m", "swash plate lever length"),
        Quantity::new("theta_max_deg", 20.0, "deg", "largest swash angle"),
        Quantity::new("mk", 2.0, "kg", "pilot piston mass"),
        Quantity::new("dk", 0.001, "m", "pilot orifice diameter"),
        Quantity::new("d0", 0.01, "m", "distributor port diameter"),
        Quantity::new("dt_open", 2.0, "s", "distributor opening time (half open at t = 0)"),
        Quantity::new("Le", 0.5, "m", "heat exchanger pipe length"),
        Quantity::new("Ae", 0.1, "m^2", "heat exchanger wall area"),
        Quantity::new("k1", 395.0, "W/(m K)", "conductivity of exchanger layer 1"),
        Quantity::new("l1", 0.01, "m", "thickness of exchanger layer 1"),
        Quantity::new("k2", 310.0, "W/(m K)", "conductivity of exchanger layer 2"),
        Quantity::new("rho2", 8620.0, "kg/m^3", "density of exchanger layer 2"),
        Quantity::new("c2", 100.0, "J/(kg K)", "specific heat of exchanger layer 2"),
        Quantity::new("l2", 0.025, "m", "thickness of exchanger layer 2"),
        Quantity::new("k3", 125.0, "W/(m K)", "conductivity of exchanger layer 3"),
        Quantity::new("l3", 0.01, "m", "thickness of exchanger layer 3"),
        Quantity::new("T0", 350.0, "K", "mean temperature of the external body"),
        Quantity::new("kT", 20.0, "K", "amplitude of the external temperature"),
        Quantity::new("w", 5.0, "rad/s", "angular frequency of the external temperature"),
    ]
}

pub fn build(options: &Options, constants: &Constants) -> Result<Box<dyn Model>, ModelError> {
    Ok(BuiltIn::boxed(HydraulicLoop::new(options, constants)?))
}

impl HydraulicLoop {
    fn new(options: &Options, constants: &Constants) -> Result<Self, ModelError> {
        let settings = Settings::new(KIND, options, constants);
        let specs = option_specs();
        settings.check_options(&specs)?;
        let cooler = settings.choice(&specs[0])? == "on";
        let constant_specs = constant_specs();
        let values = settings.constants(&constant_specs)?;
        let c = |name: &str| {
            let i = constant_specs.iter().position(|q| q.name == name);
            values[i.expect("every constant read here is listed in constant_specs")]
        };

        let d = c("D");
        let line = |l: &str, f: &str| Line { kk: c(f) * c(l) / d };
        let circle = |diameter: f64| PI * diameter * diameter / 4.0;
        let (ae, k1, l1, k2, l2) = (c("Ae"), c("k1"), c("l1"), c("k2"), c("l2"));

        let info = ModelInfo {
            kind: KIND,
            title: "Hydraulic loop with a pressure-compensated pump and a heated exchanger",
            states: vec![
                Quantity::new("T2", 320.0, "K", "temperature of exchanger layer 2"),
                Quantity::new("Tf", 293.15, "K", "fluid temperature"),
                Quantity::new("xk", 0.0, "m", "pilot piston position"),
                Quantity::new("vk", 0.0, "m/s", "pilot piston speed"),
                Quantity::new("VT", 0.01, "m^3", "tank volume"),
            ],
            parameters: vec![
                Quantity::new("h", 20.0, "W/(m^2 K)", "convection coefficient between exchanger wall and fluid"),
                Quantity::new("kf", 35.0, "1", "filter loss coefficient"),
                Quantity::new("kl", 0.025, "1", "fraction of the flow lost by the filter leak"),
                Quantity::new("kd", 15.0, "1", "distributor loss coefficient"),
                Quantity::new("kcv", 2.0, "1", "check valve loss coefficient"),
                Quantity::new("kp", 2.5, "1", "pilot orifice loss coefficient"),
                Quantity::new("rk", 1.0, "N s/m", "pilot piston damping"),
                Quantity::new("F0", 5.0, "N", "pilot spring preload"),
                Quantity::new("kappa", 1000.0, "W", "heat flow scale of the exchanger pressure drop P8 = P9 / exp(Qh/kappa)"),
                Quantity::new("Qc", 100.0, "W", "heat removed by the cooler (no effect with cooler = \"off\")"),
            ],
            constants: constant_specs.clone(),
            options: specs,
            option_values: vec![("cooler".to_string(), OptionValue::Text(if cooler { "on" } else { "off" }.into()))],
            outputs: vec![
                Quantity::new("Q1", 0.0, "m^3/s", "pump delivery"),
                Quantity::new("Q7", 0.0, "m^3/s", "flow after the filter leak"),
                Quantity::new("Qh", 0.0, "W", "heat from the exchanger wall into the fluid"),
                Quantity::new("P1", 0.0, "Pa", "pump inlet pressure"),
                Quantity::new("P2", 0.0, "Pa", "pump delivery pressure"),
                Quantity::new("P3", 0.0, "Pa", "pressure after the check valve"),
                Quantity::new("P4", 0.0, "Pa", "distributor inlet pressure"),
                Quantity::new("P5", 0.0, "Pa", "distributor outlet pressure"),
                Quantity::new("P6", 0.0, "Pa", "filter inlet pressure"),
                Quantity::new("P7", 0.0, "Pa", "filter outlet pressure"),
                Quantity::new("P8", 0.0, "Pa", "heat exchanger inlet pressure"),
                Quantity::new("P9", 0.0, "Pa", "heat exchanger outlet pressure"),
                Quantity::new("Pk", 0.0, "Pa", "pressure sensed by the pilot piston"),
                Quantity::new("Ad", 0.0, "m^2", "distributor open area"),
                Quantity::new("T_ext", 0.0, "K", "temperature of the external body"),
            ],
        };
        Ok(HydraulicLoop {
            info,
            cooler,
            rho: c("rho"),
            p_tank: c("PT"),
            line_t1: line("L_T1", "f_T1"),
            line_34: line("L_34", "f_34"),
            line_56: line("L_56", "f_56"),
            line_78: line("L_78", "f_78"),
            line_9t: line("L_9T", "f_9T"),
            pipe_area: circle(d),
            pump_rate: c("n_rpm") / 60.0 * c("Np") * circle(c("Dp")),
            stroke_ratio: c("dp") / c("lc"),
            c_max: c("lc") * c("theta_max_deg").to_radians().tan(),
            p_nom: c("Pnom"),
            ak: circle(c("Dk")),
            ak_over_akp: circle(c("Dk")) / circle(c("dk")),
            mk: c("mk"),
            r: c("d0") / 2.0,
            dt_open: c("dt_open"),
            ae,
            k2,
            l2,
            k3: c("k3"),
            l3: c("l3"),
            req1: l1 / (k1 * ae) + l2 / (2.0 * k2 * ae),
            c2: c("rho2") * ae * l2 * c("c2"),
            cf: c("rho") * c("cw") * circle(d) * c("Le"),
            t0: c("T0"),
            k_t: c("kT"),
            w: c("w"),
        })
    }

    /// Distributor open area: a circular port of radius r uncovered by a circular spool,
    /// a = 2 acos(min(t/dt_open, 1)), Ad = pi r^2 - (r^2/2)(a - sin a): half open at t = 0,
    /// fully open from t = dt_open. The argument of acos is kept in [-1, 1] so that times before
    /// -dt_open give a closed port instead of NaN, and dt_open <= 0 means open from the start.
    fn distributor_area(&self, t: f64) -> f64 {
        let opening = if t >= self.dt_open { 1.0 } else { (t / self.dt_open).max(-1.0) };
        let a = 2.0 * opening.acos();
        PI * self.r * self.r - self.r * self.r / 2.0 * (a - a.sin())
    }

    /// T_ext(t) = T0 + kT cos(w t).
    fn external_temperature(&self, t: f64) -> f64 {
        self.t0 + self.k_t * (self.w * t).cos()
    }

    /// Pilot spring rate K = (Pnom Ak - F0) / c_max: at xk = 0 the spring holds F0 and at full
    /// travel it balances the nominal pressure on the piston.
    fn spring_rate<D: DualNum<f64> + Copy>(&self, f0: D) -> D {
        (-f0 + self.p_nom * self.ak) / self.c_max
    }

    /// Req2 = 1/(h Ae) + l3/(k3 Ae) + l2/(2 k2 Ae): from the centre of layer 2 into the fluid.
    fn req2<D: DualNum<f64> + Copy>(&self, h: D) -> D {
        (h * self.ae).recip() + self.l3 / (self.k3 * self.ae) + self.l2 / (2.0 * self.k2 * self.ae)
    }

    /// Concentrated loss 0.5 kk rho Q|Q| / Area^2 (signed, so reversed flow reverses the drop).
    fn loss<D: DualNum<f64> + Copy>(&self, kk: D, q: D, area: f64) -> D {
        kk * q * q.abs() * (0.5 * self.rho / (area * area))
    }

    /// Distributed loss of a pipe: `loss` with kk = f L / D over the pipe section.
    fn line<D: DualNum<f64> + Copy>(&self, line: Line, q: D) -> D {
        self.loss(D::from(line.kk), q, self.pipe_area)
    }

    /// Flows, heat flow and the pressure chain at (t, x, p), as listed in MODELS.md.
    fn circuit<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D]) -> Circuit<D> {
        let (t2, tf, xk, vk) = (x[0], x[1], x[2], x[3]);
        let ad = self.distributor_area(t);
        let stroke = (-xk + self.c_max) * self.stroke_ratio;
        let q1 = stroke * self.pump_rate;
        let q7 = (-p[KL] + 1.0) * q1;
        let qh = (t2 - tf) / self.req2(p[H]);
        let p9 = self.line(self.line_9t, q7) + self.p_tank;
        let p8 = p9 / (qh / p[KAPPA]).exp();
        let p7 = p8 + self.line(self.line_78, q7);
        let p6 = p7 + self.loss(p[KF], q1, self.pipe_area);
        let p5 = p6 + self.line(self.line_56, q1);
        let p4 = p5 + self.loss(p[KD], q1, ad);
        let p3 = p4 + self.line(self.line_34, q1);
        let p2 = p3 + self.loss(p[KCV], q1, self.pipe_area);
        let p1 = -self.line(self.line_t1, q1) + self.p_tank;
        // The pilot's own flow through its orifice Akp moves at u = vk Ak / Akp.
        let u = vk * self.ak_over_akp;
        let pk = p2 - p[KP] * u * u.abs() * (0.5 * self.rho);
        Circuit { q1, q7, qh, pressure: [p1, p2, p3, p4, p5, p6, p7, p8, p9], pk, ad }
    }
}

impl Equations for HydraulicLoop {
    fn info(&self) -> &ModelInfo {
        &self.info
    }

    fn rhs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], dx: &mut [D]) {
        let (t2, xk, vk) = (x[0], x[2], x[3]);
        let c = self.circuit(t, x, p);
        let cooling = if self.cooler { p[QC] } else { D::from(0.0) };
        dx[0] = ((-t2 + self.external_temperature(t)) / self.req1 - c.qh) / self.c2;
        dx[1] = (c.qh - cooling) / self.cf;
        dx[2] = vk;
        dx[3] = (c.pk * self.ak - p[F0] - self.spring_rate(p[F0]) * xk - p[RK] * vk) / self.mk;
        // The filter leak leaves the loop (and does not return to the tank).
        dx[4] = -(c.q1 - c.q7);
    }

    fn outputs<D: DualNum<f64> + Copy>(&self, t: f64, x: &[D], p: &[D], y: &mut [D]) {
        let c = self.circuit(t, x, p);
        y[0] = c.q1;
        y[1] = c.q7;
        y[2] = c.qh;
        y[3..12].copy_from_slice(&c.pressure);
        y[12] = c.pk;
        y[13] = D::from(c.ad);
        y[14] = D::from(self.external_temperature(t));
    }

    fn breakpoints(&self, _p: &[f64]) -> Vec<f64> {
        // Ad(t) stops moving at dt_open: its second derivative jumps there.
        if self.dt_open > 0.0 { vec![self.dt_open] } else { Vec::new() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::fd::max_rel_error;
    use nalgebra::DMatrix;

    fn with_cooler(setting: &str) -> Options {
        let mut o = Options::new();
        o.insert("cooler".into(), OptionValue::Text(setting.into()));
        o
    }

    fn output(m: &dyn Model, name: &str, t: f64, x: &[f64], p: &[f64]) -> f64 {
        let mut y = vec![0.0; m.info().n_outputs()];
        m.outputs(t, x, p, &mut y);
        y[m.info().output_index(name).expect("known output")]
    }

    #[test]
    fn derivatives_match_finite_differences() {
        // At t0 and x0, inside the distributor opening and after it, with the pilot moving both
        // ways, and with parameters off their defaults.
        let states: [(f64, [f64; 5]); 5] = [
            (0.0, [320.0, 293.15, 0.0, 0.0, 0.01]),
            (0.7, [335.0, 293.0, 2e-3, 0.012, 0.0099]),
            (1.6, [342.0, 293.1, 3.1e-3, -0.02, 0.0098]),
            (5.0, [349.0, 293.1, 3.66e-3, 4e-3, 0.0097]),
            (25.0, [348.5, 293.5, 3.68e-3, -2e-4, 0.009]),
        ];
        for setting in ["on", "off"] {
            let m = build(&with_cooler(setting), &Constants::new()).expect("valid options");
            let defaults = m.info().default_parameters();
            let shifted: Vec<f64> = defaults.iter().enumerate().map(|(i, v)| v * (1.0 + 0.04 * i as f64)).collect();
            for p in [defaults, shifted] {
                for (t, x) in &states {
                    let e = max_rel_error(m.as_ref(), *t, x, &p);
                    assert!(e < 1e-6, "cooler {setting}, t = {t}: {e}");
                }
            }
        }
    }

    #[test]
    fn outputs_at_t0_match_reference() {
        // MODELS.md section 7 quotes Q1 to 7 digits, P2 to 1e-2 Pa and Qh to 1e-3 W: allow one
        // unit of the last quoted digit (the values are algebraic, no integration error).
        let m = build(&Options::new(), &Constants::new()).expect("defaults are valid");
        let (x, p) = (m.info().default_x0(), m.info().default_parameters());
        let get = |name: &str| output(m.as_ref(), name, 0.0, &x, &p);
        assert!((get("Q1") - 1.260649e-4).abs() < 1e-10, "Q1 {}", get("Q1"));
        assert!((get("P2") - 176065.95).abs() < 1e-2, "P2 {}", get("P2"));
        assert!((get("Qh") - 53.571).abs() < 1e-3, "Qh {}", get("Qh"));
        assert!((get("Q7") - 0.975 * get("Q1")).abs() < 1e-18);
        // Half open at t = 0, and no pilot flow at rest: Pk = P2.
        assert!((get("Ad") - PI * 0.005f64.powi(2) / 2.0).abs() < 1e-18);
        assert_eq!(get("Pk"), get("P2"));
        assert_eq!(get("T_ext"), 370.0);
    }

    #[test]
    fn derived_quantities_match_reference() {
        // Tolerances: one unit of the last digit quoted in MODELS.md section 7.
        let hl = HydraulicLoop::new(&Options::new(), &Constants::new()).expect("defaults are valid");
        assert!((hl.spring_rate(5.0) - 955.854).abs() < 1e-3, "K {}", hl.spring_rate(5.0));
        assert!((hl.c_max - 0.036397).abs() < 1e-6, "c_max {}", hl.c_max);
        assert!((hl.req1 - 6.5639e-4).abs() < 1e-8, "Req1 {}", hl.req1);
        assert!((hl.req2(20.0) - 0.501203).abs() < 1e-6, "Req2 {}", hl.req2(20.0));
        // 8620 * 0.1 * 0.025 * 100 = 2155 exactly; only rounding of the product remains.
        assert!((hl.c2 - 2155.0).abs() < 1e-9, "C2 {}", hl.c2);
        assert!((hl.cf - 657.535).abs() < 1e-3, "Cf {}", hl.cf);
    }

    #[test]
    fn eigenvalues_at_t0_match_reference() {
        let m = build(&Options::new(), &Constants::new()).expect("defaults are valid");
        let (x, p) = (m.info().default_x0(), m.info().default_parameters());
        let mut j = DMatrix::zeros(5, 5);
        m.jacobian_x(0.0, &x, &p, &mut |r, c, v| j[(r, c)] = v);
        let mut l: Vec<_> = j.complex_eigenvalues().iter().copied().collect();
        l.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
        // Sorted: -0.707883, the pilot pair, -0.00303037, 0. Reals quoted to 6 significant
        // digits, the imaginary part to 5: one unit of the last digit.
        assert!((l[0].re + 0.707883).abs() < 1e-6 && l[0].im == 0.0, "{}", l[0]);
        assert!((l[3].re + 0.00303037).abs() < 1e-8 && l[3].im == 0.0, "{}", l[3]);
        // VT appears in no right-hand side: its column is exactly zero, so 0 is an eigenvalue up
        // to the eigen-solver's rounding (relative to |J| of order 1e3).
        assert!(l[4].norm() < 1e-9, "{}", l[4]);
        for pilot in &l[1..3] {
            assert!((pilot.im.abs() - 25.559).abs() < 1e-3, "{pilot}");
            // The pilot pair is -rk/(2 mk) +- i w with exactly -0.25: at vk = 0 the orifice term
            // u|u| has zero slope, so vk' depends on vk through rk alone (and the thermal states
            // do not depend on xk, vk, so the Jacobian is block triangular). MODELS.md quotes
            // -0.250025: 2.5e-5 more damping, what a difference quotient of u|u| with a step of
            // about 1e-7 m/s in vk would add (981.75 1/m times the step, halved). The exact value
            // is asserted, and the quoted one within that explained gap.
            assert!((pilot.re + 0.25).abs() < 1e-12, "{pilot}");
            assert!((pilot.re + 0.250025).abs() < 3e-5, "{pilot}");
        }
    }

    #[test]
    fn cooler_and_leak_balances() {
        let t = 3.0;
        let x = [340.0, 300.0, 1e-3, 0.0, 0.01];
        let on = build(&Options::new(), &Constants::new()).expect("defaults are valid");
        let off = build(&with_cooler("off"), &Constants::new()).expect("valid options");
        let p = on.info().default_parameters();
        let (mut f_on, mut f_off) = ([0.0; 5], [0.0; 5]);
        on.rhs(t, &x, &p, &mut f_on);
        off.rhs(t, &x, &p, &mut f_off);
        let cf = HydraulicLoop::new(&Options::new(), &Constants::new()).expect("defaults are valid").cf;
        // The cooler only removes Qc / Cf from Tf'.
        assert!((f_off[1] - f_on[1] - 100.0 / cf).abs() < 1e-12);
        assert_eq!((f_on[0], f_on[2], f_on[3], f_on[4]), (f_off[0], f_off[2], f_off[3], f_off[4]));
        // The tank loses the leak, kl Q1.
        let q1 = output(on.as_ref(), "Q1", t, &x, &p);
        assert!((f_on[4] + 0.025 * q1).abs() < 1e-18);
    }

    #[test]
    fn distributor_opens_by_dt_open() {
        let hl = HydraulicLoop::new(&Options::new(), &Constants::new()).expect("defaults are valid");
        let full = PI * 0.005f64.powi(2);
        assert!((hl.distributor_area(0.0) - full / 2.0).abs() < 1e-18);
        assert!(hl.distributor_area(1.0) > full / 2.0 && hl.distributor_area(1.0) < full);
        assert!((hl.distributor_area(2.0) - full).abs() < 1e-18);
        assert_eq!(hl.distributor_area(7.0), hl.distributor_area(2.0));
        assert_eq!(hl.breakpoints(&[]), vec![2.0]);
    }

    #[test]
    fn rejects_unknown_names() {
        assert!(matches!(build(&with_cooler("maybe"), &Constants::new()), Err(ModelError::BadOption { .. })));
        let mut c = Constants::new();
        c.insert("L_12".into(), 1.0);
        assert!(matches!(build(&Options::new(), &c), Err(ModelError::UnknownConstant { .. })));
        let mut o = Options::new();
        o.insert("pump".into(), OptionValue::Text("on".into()));
        assert!(matches!(build(&o, &Constants::new()), Err(ModelError::UnknownOption { .. })));
    }
}
