//! The generator: a random walk over all 34 functions, biased toward the legal calls of the
//! current state (as the executor models it), with illegal calls and bad arguments mixed in.
//! Deterministic for a seed (and the FMU's answers).

use crate::exec::{Exec, InstView, MState};
use crate::md::{BaseType, ModelDescription, Var};
use crate::ops::*;

pub struct Gen<'a> {
    rng: fastrand::Rng,
    md: &'a ModelDescription,
    two: bool,
    /// (probed slot, calls left on the other slot before the check)
    probe: Option<(Slot, usize)>,
    unknown: Vec<u32>,
    /// Files of the FMU's resources directory (String values a model may accept).
    resource_files: Vec<String>,
}

const STATUS_FUNCS: usize = 5;

impl<'a> Gen<'a> {
    pub fn new(seed: u64, md: &'a ModelDescription) -> Self {
        let mut rng = fastrand::Rng::with_seed(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x5EED);
        let two = rng.f64() < 0.3;
        Self {
            rng,
            md,
            two,
            probe: None,
            unknown: md.unknown_vrs(),
            resource_files: Vec::new(),
        }
    }

    /// Offer the names of these resource files as String values.
    pub fn with_resource_files(mut self, files: &[String]) -> Self {
        self.resource_files = files.to_vec();
        self
    }

    /// A String value: mostly the start value or a resource file name when `legal`, else
    /// also text that names no file, NULL, invalid UTF-8, or a value far too long.
    fn string_value(&mut self, var: Option<&Var>, legal: bool) -> Str {
        let start = var.and_then(|v| v.start.clone()).unwrap_or_default();
        let r = self.rng.usize(..100);
        let bad_from = if legal { 97 } else { 70 };
        if r >= bad_from {
            return match self.rng.usize(..4) {
                0 => Str::Null,
                1 => Str::Bytes(vec![b'a', 0xff, 0xfe]),
                2 => Str::Text("x".repeat(70_000)),
                _ => Str::Bytes(vec![0xc3]),
            };
        }
        match r {
            0..=39 => Str::Text(start),
            40..=79 if !self.resource_files.is_empty() => {
                let f = self.pick(&self.resource_files.clone());
                Str::Text(f)
            }
            _ => Str::Text(self.pick(&[
                "x".to_string(),
                "no_such_file.csv".into(),
                "../resources".into(),
                "/".into(),
                "é\tü".into(),
            ])),
        }
    }

    pub fn two_instances(&self) -> bool {
        self.two
    }

    fn p(&mut self, p: f64) -> bool {
        crate::common::chance(&mut self.rng, p)
    }

    fn pick<T: Clone>(&mut self, xs: &[T]) -> T {
        crate::common::pick(&mut self.rng, xs)
    }

    fn weighted(&mut self, w: &[f64]) -> usize {
        crate::common::weighted(&mut self.rng, w)
    }

    pub fn next(&mut self, ex: &Exec) -> Op {
        // Instances first.
        if ex.view(Slot::A).is_none() {
            return self.instantiate(Slot::A);
        }
        if self.two && ex.view(Slot::B).is_none() && self.p(0.5) {
            return self.instantiate(Slot::B);
        }
        // Independence probes: B's outputs must not change while only A is called.
        if let Some((probed, left)) = self.probe {
            let other = if probed == Slot::A { Slot::B } else { Slot::A };
            if left == 0 || ex.view(probed).is_none() || ex.view(other).is_none() {
                self.probe = None;
                return Op::ProbeCheck { slot: probed };
            }
            self.probe = Some((probed, left - 1));
            let v = ex.view(other).expect("checked");
            return self.for_slot(other, v, ex);
        }
        if self.two {
            if let (Some(a), Some(b)) = (ex.view(Slot::A), ex.view(Slot::B)) {
                if self.p(0.08) {
                    let (probed, pv) = if self.p(0.5) {
                        (Slot::B, b)
                    } else {
                        (Slot::A, a)
                    };
                    if matches!(
                        pv.state,
                        MState::InitializationMode
                            | MState::StepComplete
                            | MState::StepFailed
                            | MState::Terminated
                    ) {
                        let n = self.rng.usize(2..14);
                        self.probe = Some((probed, n));
                        return Op::ProbeStart { slot: probed };
                    }
                }
            }
        }
        if self.p(0.01) {
            return self.any_op(Slot::Null, ex);
        }
        if self.p(0.02) {
            return if self.p(0.5) {
                Op::GetTypesPlatform
            } else {
                Op::GetVersion
            };
        }
        let slot = if self.two && ex.view(Slot::B).is_some() && self.p(0.5) {
            Slot::B
        } else {
            Slot::A
        };
        let v = ex.view(slot).expect("live");
        self.for_slot(slot, v, ex)
    }

    fn for_slot(&mut self, slot: Slot, v: InstView, ex: &Exec) -> Op {
        if self.p(0.06) {
            return self.any_op(slot, ex);
        }
        // A steep dive from low altitude reaches the ground within a few steps: fmi2Discard,
        // fmi2Terminated, the StepFailed state.
        if matches!(v.state, MState::Instantiated | MState::InitializationMode) && self.p(0.04) {
            if let Some(dive) = self.dive(slot) {
                return dive;
            }
        }
        self.legal_op(slot, v, ex)
    }

    fn dive(&mut self, slot: Slot) -> Option<Op> {
        let fpa = self.md.by_name("initial.flight_path_angle")?.vr;
        let alt = self.md.by_name("initial.altitude")?.vr;
        Some(Op::SetReal {
            slot,
            vrs: vec![fpa, alt],
            values: vec![
                RealVal::Num(-0.3 - 1.2 * self.rng.f64()),
                RealVal::Num(self.pick(&[0.0, 50.0, 500.0, 2000.0])),
            ],
            null_vr: false,
            null_value: false,
        })
    }

    // ------------------------------------------------------------------ instantiate --

    fn instantiate(&mut self, slot: Slot) -> Op {
        let bad = self.p(0.15);
        let mut name = Str::Text(format!("fuzz-{}", slot.name()));
        let mut fmu_type = 1u32;
        let mut guid = Guid::Right;
        let mut resources = Resources::Right;
        let mut callbacks = Callbacks::Full;
        if bad {
            match self.rng.usize(..6) {
                0 => name = self.pick(&[Str::Null, Str::Text(String::new())]),
                1 => fmu_type = self.pick(&[0u32, 2, 7]),
                2 => {
                    let g = self.md.guid.clone();
                    let mut wrong = g.clone().into_bytes();
                    if let Some(b) = wrong.get_mut(3) {
                        *b = if *b == b'0' { b'1' } else { b'0' };
                    }
                    guid = Guid::Wrong(self.pick(&[
                        Str::Text(String::from_utf8_lossy(&wrong).into_owned()),
                        Str::Text(g.trim_matches(|c| c == '{' || c == '}').to_string()),
                        Str::Text(String::new()),
                        Str::Null,
                        Str::Bytes(vec![0xff, 0xfe, b'{', 0xc3]),
                    ]));
                }
                3 => callbacks = Callbacks::NullPointer,
                4 => name = Str::Bytes(vec![b'x', 0xff, 0xfe]),
                _ => callbacks = self.pick(&[Callbacks::NullLogger, Callbacks::NullMemory]),
            }
        }
        if self.p(0.15) {
            resources = Resources::Odd(self.pick(&[
                Str::Null,
                Str::Text(String::new()),
                Str::Text("file:".into()),
                Str::Text("file:////tmp/no%20such/dir%zz".into()),
                Str::Text("http://example.invalid/resources".into()),
                Str::Text(format!("file:///{}", "a/".repeat(3000))),
                Str::Bytes(vec![b'f', b'i', b'l', b'e', b':', b'/', 0xff]),
                Str::Text("file://localhost/tmp/%".into()),
            ]));
        }
        Op::Instantiate {
            slot,
            name,
            fmu_type,
            guid,
            resources,
            callbacks,
            visible: self.pick(&[0, 0, 1]),
            logging_on: self.pick(&[0, 1, 1]),
        }
    }

    // ------------------------------------------------------------------ the walk -------

    fn legal_op(&mut self, slot: Slot, v: InstView, ex: &Exec) -> Op {
        use MState::*;
        // Weights: [setup, enter, exit, set, get, dostep, state, serde, status, terminate,
        //           reset, free, debuglog, unsupported]
        let w: [f64; 14] = match v.state {
            Instantiated => [25., 20., 0., 30., 0., 0., 4., 2., 0., 0., 2., 0.5, 3., 0.],
            InitializationMode => [0., 0., 30., 25., 20., 0., 4., 3., 0., 0., 1., 0.3, 1., 0.],
            StepComplete => [0., 0., 0., 12., 14., 45., 7., 9., 4., 1.2, 1., 0.2, 1., 0.5],
            StepFailed => [0., 0., 0., 0., 15., 0., 15., 5., 25., 10., 15., 1., 0., 0.],
            Terminated => [0., 0., 0., 0., 15., 0., 15., 5., 5., 0., 30., 4., 1., 0.],
            Error => [0., 0., 0., 0., 10., 0., 20., 6., 0., 0., 35., 4., 1., 0.],
            Fatal => [0., 0., 0., 5., 10., 10., 10., 3., 5., 2., 10., 30., 2., 2.],
            Unknown => [2., 2., 2., 5., 25., 15., 8., 3., 5., 2., 25., 2., 1., 0.],
        };
        // Time unknown: read it first.
        if v.t.is_none() && matches!(v.state, StepComplete | Unknown) {
            if let Some(tvr) = self.md.time_vr() {
                return Op::GetReal {
                    slot,
                    vrs: vec![tvr],
                    null_vr: false,
                    null_value: false,
                };
            }
        }
        match self.weighted(&w) {
            0 => self.setup(slot),
            1 => Op::EnterInitializationMode { slot },
            2 => Op::ExitInitializationMode { slot },
            3 => self.set(slot, v, true),
            4 => self.get(slot, true),
            5 => self.do_step(slot, v, true),
            6 => self.state_op(slot, ex, true),
            7 => self.serde_op(slot, ex, true),
            8 => self.status(slot, v, true),
            9 => Op::Terminate { slot },
            10 => Op::Reset { slot },
            11 => Op::FreeInstance { slot },
            12 => self.debug_logging(slot, true),
            _ => self.unsupported(slot),
        }
    }

    /// Any of the 34 functions, arguments drawn with more bad ones.
    fn any_op(&mut self, slot: Slot, ex: &Exec) -> Op {
        let v = ex.view(slot).unwrap_or(InstView {
            state: MState::Unknown,
            t: None,
            stop: None,
            probing: false,
        });
        match self.rng.usize(..20) {
            0 => self.setup(slot),
            1 => Op::EnterInitializationMode { slot },
            2 => Op::ExitInitializationMode { slot },
            3 | 4 => self.set(slot, v, false),
            5 => self.get(slot, false),
            6 | 7 => self.do_step(slot, v, false),
            8 => self.state_op(slot, ex, false),
            9 | 10 => self.serde_op(slot, ex, false),
            11 | 12 => self.status(slot, v, false),
            13 => Op::Terminate { slot },
            14 => Op::Reset { slot },
            15 => Op::CancelStep { slot },
            16 => self.debug_logging(slot, false),
            17 => self.unsupported(slot),
            18 => Op::FreeInstance { slot },
            _ => {
                if self.p(0.5) {
                    Op::GetTypesPlatform
                } else {
                    Op::GetVersion
                }
            }
        }
    }

    fn setup(&mut self, slot: Slot) -> Op {
        let start = if self.p(0.75) {
            0.0
        } else {
            self.pick(&[10.0, -5.0, 1e-3, 1e6, 100.0])
        };
        let stop_defined = i32::from(self.p(0.3));
        let stop = if self.p(0.9) {
            start + self.pick(&[0.05, 0.2, 0.5, 2.0, 60.0])
        } else {
            self.pick(&[start - 1.0, f64::NAN, f64::INFINITY, start])
        };
        Op::SetupExperiment {
            slot,
            tolerance_defined: i32::from(self.p(0.4)),
            tolerance: self.pick(&[1e-6, 1e-4, 1e-9, 0.0, -1.0, f64::NAN]),
            start,
            stop_defined,
            stop,
        }
    }

    fn debug_logging(&mut self, slot: Slot, legal: bool) -> Op {
        let mut names: Vec<Str> = self
            .md
            .log_categories
            .iter()
            .map(|c| Str::Text(c.clone()))
            .collect();
        names.extend([
            Str::Text("logAll".into()),
            Str::Text("unknownCategory".into()),
        ]);
        if !legal {
            names.extend([
                Str::Text(String::new()),
                Str::Null,
                Str::Bytes(vec![0xff, b'l']),
            ]);
        }
        let n = self.rng.usize(0..4);
        let cats: Vec<Str> = (0..n)
            .map(|_| {
                if legal {
                    let k = self.rng.usize(..self.md.log_categories.len().max(1));
                    Str::Text(self.md.log_categories.get(k).cloned().unwrap_or_default())
                } else {
                    self.pick(&names)
                }
            })
            .collect();
        let null = !legal && self.p(0.2);
        Op::SetDebugLogging {
            slot,
            logging_on: self.pick(&[0, 1]),
            n: if null {
                self.rng.usize(0..3)
            } else {
                cats.len()
            },
            categories: if null { None } else { Some(cats) },
        }
    }

    // ---------------------------------------------------------------- values ----------

    fn settable_now(&self, var: &Var, state: MState) -> bool {
        match state {
            MState::Instantiated | MState::InitializationMode => var.settable(),
            MState::StepComplete => var.settable_at_communication_points(),
            _ => var.settable(),
        }
    }

    fn vars_for_set(&mut self, base: BaseType, v: InstView, legal: bool) -> Vec<u32> {
        let all: Vec<&Var> = self.md.vars_of(base).collect();
        let good: Vec<u32> = all
            .iter()
            .filter(|x| self.settable_now(x, v.state))
            .map(|x| x.vr)
            .collect();
        let mut pool: Vec<u32> = if legal && !good.is_empty() && self.p(0.92) {
            good
        } else {
            all.iter().map(|x| x.vr).collect()
        };
        if pool.is_empty() || (!legal && self.p(0.2)) || self.p(0.02) {
            pool.extend(self.unknown.iter().copied());
            // a value reference of another base type
            if let Some(o) = self.md.vars.iter().find(|x| x.base != base) {
                pool.push(o.vr);
            }
        }
        let n = match self.rng.usize(..100) {
            0..=3 => 0,
            4..=74 => 1,
            75..=94 => self.rng.usize(2..6),
            _ => pool.len().min(40),
        };
        (0..n).map(|_| self.pick(&pool)).collect()
    }

    fn real_value(&mut self, var: Option<&Var>, legal: bool) -> RealVal {
        let r = self.rng.usize(..100);
        let special = if legal { 97 } else { 80 };
        if r >= special {
            return RealVal::Num(self.pick(&[
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                1e308,
                -1e308,
                -0.0,
                0.0,
                1e-300,
                f64::MIN_POSITIVE,
            ]));
        }
        let Some(var) = var else {
            return RealVal::InRange(self.rng.f64());
        };
        match r {
            0..=44 => {
                let s = var.start_f64().unwrap_or(0.0);
                let x = if s == 0.0 {
                    self.rng.f64() * 0.2 - 0.1
                } else {
                    s * (1.0 + 0.6 * (self.rng.f64() - 0.5))
                };
                let lo = var.min.unwrap_or(f64::MIN);
                let hi = var.max.unwrap_or(f64::MAX);
                RealVal::Num(x.clamp(lo, hi))
            }
            45..=64 => RealVal::Start,
            65..=79 => RealVal::InRange(self.rng.f64()),
            80..=84 => RealVal::Min,
            85..=89 => RealVal::Max,
            90..=93 => RealVal::BelowMin,
            _ => RealVal::AboveMax,
        }
    }

    /// Whether a parameter changes how much work a step costs (the solver settings, the
    /// aerodynamic evaluation): those are drawn only at their start value or coarser, so that a
    /// legal step is never slow by request.
    fn costly(var: &Var) -> bool {
        var.name.starts_with("solver.") || var.name == "aero.evaluation"
    }

    fn set(&mut self, slot: Slot, v: InstView, legal: bool) -> Op {
        let null_vr = !legal && self.p(0.08);
        let null_value = !legal && self.p(0.08);
        let has_strings = self.md.vars_of(BaseType::String).next().is_some();
        let strings = match (has_strings, legal) {
            (true, _) => 4.,
            (false, true) => 0.5,
            (false, false) => 5.,
        };
        let which = self.weighted(&[70., 15., 10., strings]);
        match which {
            0 => {
                let vrs = self.vars_for_set(BaseType::Real, v, legal);
                let md = self.md;
                let values = vrs
                    .iter()
                    .map(|&vr| {
                        let var = md.var_by_vr(BaseType::Real, vr);
                        match var {
                            Some(x) if Self::costly(x) && self.p(0.95) => {
                                let s = x.start_f64().unwrap_or(0.0);
                                // Coarser only: a longer maximum step, a looser tolerance;
                                // any other cost setting at its start value.
                                RealVal::Num(match x.name.as_str() {
                                    "solver.max_step" => s * (1.0 + self.rng.f64() * 4.0),
                                    "solver.relative_tolerance" => {
                                        s * (1.0 + self.rng.f64() * 99.0)
                                    }
                                    _ => s,
                                })
                            }
                            _ => self.real_value(var, legal),
                        }
                    })
                    .collect();
                Op::SetReal {
                    slot,
                    vrs,
                    values,
                    null_vr,
                    null_value,
                }
            }
            1 => {
                let vrs = self.vars_for_set(BaseType::Integer, v, legal);
                let md = self.md;
                let values = vrs
                    .iter()
                    .map(|&vr| {
                        let var = md.var_by_vr(BaseType::Integer, vr);
                        let items = var.and_then(|x| md.items_of(x)).unwrap_or(&[]);
                        if var.is_some_and(Self::costly) && self.p(0.95) {
                            return var.and_then(|x| x.start_f64()).unwrap_or(1.0) as i32;
                        }
                        if !items.is_empty() && self.p(if legal { 0.9 } else { 0.6 }) {
                            items[self.rng.usize(..items.len())]
                        } else {
                            let mx = items.iter().copied().max().unwrap_or(0);
                            self.pick(&[mx + 1, -1, 0, i32::MAX, i32::MIN, 100])
                        }
                    })
                    .collect();
                Op::SetInteger {
                    slot,
                    vrs,
                    values,
                    null_vr,
                    null_value,
                }
            }
            2 => {
                let vrs = self.vars_for_set(BaseType::Boolean, v, legal);
                let values = vrs
                    .iter()
                    .map(|_| {
                        if self.p(0.9) {
                            self.pick(&[0, 1])
                        } else {
                            self.pick(&[2, -1, i32::MAX])
                        }
                    })
                    .collect();
                Op::SetBoolean {
                    slot,
                    vrs,
                    values,
                    null_vr,
                    null_value,
                }
            }
            _ => {
                let md = self.md;
                let vrs: Vec<u32> = if md.vars_of(BaseType::String).next().is_some() {
                    self.vars_for_set(BaseType::String, v, legal)
                } else {
                    let mut u = self.unknown.clone();
                    u.truncate(self.rng.usize(0..3));
                    u
                };
                let values = vrs
                    .iter()
                    .map(|&vr| self.string_value(md.var_by_vr(BaseType::String, vr), legal))
                    .collect();
                Op::SetString {
                    slot,
                    vrs,
                    values,
                    null_vr,
                    null_value,
                }
            }
        }
    }

    fn get(&mut self, slot: Slot, legal: bool) -> Op {
        let null_vr = !legal && self.p(0.08);
        let null_value = !legal && self.p(0.08);
        let has_strings = self.md.vars_of(BaseType::String).next().is_some();
        let strings = match (has_strings, legal) {
            (true, _) => 4.,
            (false, true) => 0.5,
            (false, false) => 5.,
        };
        let base = match self.weighted(&[75., 12., 10., strings]) {
            0 => BaseType::Real,
            1 => BaseType::Integer,
            2 => BaseType::Boolean,
            _ => BaseType::String,
        };
        let mut pool: Vec<u32> = self.md.vars_of(base).map(|x| x.vr).collect();
        if pool.is_empty() || (!legal && self.p(0.25)) || self.p(0.02) {
            pool.extend(self.unknown.iter().copied());
        }
        let n = match self.rng.usize(..100) {
            0..=3 => 0,
            4..=59 => 1,
            60..=89 => self.rng.usize(2..8),
            _ => pool.len(),
        };
        let vrs = if n == pool.len() {
            pool.clone()
        } else {
            (0..n).map(|_| self.pick(&pool)).collect()
        };
        match base {
            BaseType::Real => Op::GetReal {
                slot,
                vrs,
                null_vr,
                null_value,
            },
            BaseType::Integer => Op::GetInteger {
                slot,
                vrs,
                null_vr,
                null_value,
            },
            BaseType::Boolean => Op::GetBoolean {
                slot,
                vrs,
                null_vr,
                null_value,
            },
            BaseType::String => Op::GetString {
                slot,
                vrs,
                null_vr,
                null_value,
            },
        }
    }

    fn do_step(&mut self, slot: Slot, v: InstView, legal: bool) -> Op {
        let r = self.rng.usize(..100);
        let bad_share = if legal { 94 } else { 60 };
        let h = if r < bad_share {
            match self.rng.usize(..100) {
                0..=84 => 10f64.powf(-3.0 + 2.0 * self.rng.f64()),
                85..=92 => self.pick(&[1e-12, 1e-9, 1e-6]),
                93..=98 => self.pick(&[0.25, 0.5, 1.0]),
                _ => 5.0,
            }
        } else {
            let mut bad = vec![
                0.0,
                -0.0,
                -1e-3,
                -1.0,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
            ];
            // A huge finite step is legal without a stop time (and would run for ever): only
            // where it must be refused.
            if v.stop.is_some() || !matches!(v.state, MState::StepComplete | MState::Unknown) {
                bad.extend([1e300, 1e30]);
            }
            self.pick(&bad)
        };
        let tc = if self.p(if legal { 0.96 } else { 0.75 }) {
            Tc::Current
        } else {
            match self.rng.usize(..6) {
                0 => Tc::Offset(self.pick(&[1e-3, -1e-3, 1.0, -1.0, 0.5])),
                1 => Tc::Offset(h),
                2 => Tc::Offset(-h.abs().max(1e-3)),
                3 => Tc::Abs(f64::NAN),
                4 => Tc::Abs(f64::INFINITY),
                _ => Tc::Abs(self.pick(&[-1.0, 1e9])),
            }
        };
        Op::DoStep {
            slot,
            tc,
            h,
            no_set_prior: self.pick(&[0, 1]),
        }
    }

    fn status(&mut self, slot: Slot, v: InstView, legal: bool) -> Op {
        let null_value = !legal && self.p(0.1);
        // After a discarded step the two supported queries come first.
        let f = if legal && v.state == MState::StepFailed && self.p(0.7) {
            self.pick(&[1usize, 3])
        } else {
            self.rng.usize(..STATUS_FUNCS)
        };
        let kind = if legal && self.p(0.6) {
            match f {
                1 => 2,
                3 => 3,
                _ => self.rng.u32(0..4),
            }
        } else if self.p(0.95) {
            self.rng.u32(0..4)
        } else {
            self.pick(&[4u32, 99, u32::MAX])
        };
        match f {
            0 => Op::GetStatus {
                slot,
                kind,
                null_value,
            },
            1 => Op::GetRealStatus {
                slot,
                kind,
                null_value,
            },
            2 => Op::GetIntegerStatus {
                slot,
                kind,
                null_value,
            },
            3 => Op::GetBooleanStatus {
                slot,
                kind,
                null_value,
            },
            _ => Op::GetStringStatus {
                slot,
                kind,
                null_value,
            },
        }
    }

    fn state_op(&mut self, slot: Slot, ex: &Exec, legal: bool) -> Op {
        let live = ex.live_handles();
        let k = self.rng.usize(..1000);
        let nul = !legal && self.p(0.15);
        match self.weighted(&[
            4.,
            if live > 0 { 4. } else { 0. },
            if live > 6 { 4. } else { 1. },
        ]) {
            0 => Op::GetFmuState {
                slot,
                out: if nul {
                    StateOut::NullPointer
                } else if live > 0 && self.p(0.15) {
                    StateOut::Overwrite(k)
                } else {
                    StateOut::New
                },
            },
            1 => Op::SetFmuState {
                slot,
                handle: if nul { Handle::Null } else { Handle::Live(k) },
            },
            _ => Op::FreeFmuState {
                slot,
                handle: if nul {
                    self.pick(&[None, Some(Handle::Null)])
                } else {
                    Some(Handle::Live(k))
                },
            },
        }
    }

    fn serde_op(&mut self, slot: Slot, ex: &Exec, legal: bool) -> Op {
        let live = ex.live_handles();
        let k = self.rng.usize(..1000);
        if live == 0 {
            return Op::GetFmuState {
                slot,
                out: StateOut::New,
            };
        }
        let nul = !legal && self.p(0.1);
        if !ex.handle_has_size(k) || self.p(0.1) {
            return Op::SerializedSize {
                slot,
                handle: if nul { Handle::Null } else { Handle::Live(k) },
                null_size: !legal && self.p(0.1),
            };
        }
        if ex.blob_count() == 0 || self.p(0.35) {
            let size = if self.p(if legal { 0.92 } else { 0.6 }) {
                SerSize::Exact
            } else {
                self.pick(&[SerSize::Minus(1), SerSize::Minus(1000), SerSize::Plus(3)])
            };
            return Op::Serialize {
                slot,
                handle: if nul { Handle::Null } else { Handle::Live(k) },
                size,
                null_buffer: nul && self.p(0.5),
            };
        }
        let corruption = match self.rng.usize(..100) {
            0..=44 => Corruption::None,
            45..=56 => Corruption::Truncate(self.rng.f64()),
            57..=62 => Corruption::FlipHeader(self.rng.usize(..64), self.rng.u8(..8)),
            63..=77 => Corruption::FlipBody(self.rng.f64(), self.rng.u8(..8)),
            78..=86 => Corruption::NumberToString(self.rng.usize(..10_000)),
            87..=89 => Corruption::BogusModelState,
            90..=93 => Corruption::InvalidParameter,
            94..=97 => Corruption::OtherModel,
            _ => Corruption::Empty,
        };
        Op::DeSerialize {
            slot,
            blob: self.rng.usize(..1000),
            corruption,
            null_buffer: nul && self.p(0.5),
            out: if nul && self.p(0.5) {
                StateOut::NullPointer
            } else if self.p(0.1) {
                StateOut::Overwrite(k)
            } else {
                StateOut::New
            },
        }
    }

    fn unsupported(&mut self, slot: Slot) -> Op {
        let null_arrays = self.p(0.3);
        let n = self.pick(&[0usize, 1, 3]);
        match self.rng.usize(..4) {
            0 => Op::GetDirectionalDerivative {
                slot,
                n_unknown: n,
                n_known: self.pick(&[0usize, 1, 2]),
                null_arrays,
            },
            1 => Op::SetRealInputDerivatives {
                slot,
                n,
                null_arrays,
            },
            2 => Op::GetRealOutputDerivatives {
                slot,
                n,
                null_arrays,
            },
            _ => Op::CancelStep { slot },
        }
    }
}
