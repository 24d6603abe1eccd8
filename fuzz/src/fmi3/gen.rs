//! The FMI 3.0 generator: a random walk over the FMI 3.0 functions, biased toward the legal
//! calls of the current state (as the executor models it), with illegal calls and bad
//! arguments mixed in. Deterministic for a seed (and the FMU's answers).

use super::exec::{Exec, InstView, MState};
use super::md::{ModelDescription, Var, VarType};
use super::ops::*;

pub struct Gen<'a> {
    rng: fastrand::Rng,
    md: &'a ModelDescription,
    two: bool,
    /// (probed slot, calls left on the other slot before the check)
    probe: Option<(Slot, usize)>,
    unknown: Vec<u32>,
    resource_files: Vec<String>,
}

/// The variable types without variables in the FMU are found from the description; these are
/// the types whose get/set functions are called with bad or empty arguments.
const OTHER_TYPES: [VarType; 9] = [
    VarType::Float32,
    VarType::Int8,
    VarType::UInt8,
    VarType::Int16,
    VarType::UInt16,
    VarType::UInt32,
    VarType::UInt64,
    VarType::Binary,
    VarType::Clock,
];

impl<'a> Gen<'a> {
    pub fn new(seed: u64, md: &'a ModelDescription) -> Self {
        let mut rng = fastrand::Rng::with_seed(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xF3);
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
        if ex.view(Slot::A).is_none() {
            return self.instantiate(Slot::A);
        }
        if self.two && ex.view(Slot::B).is_none() && self.p(0.5) {
            return self.instantiate(Slot::B);
        }
        // Independence probes: the probed instance's values must not change while only the
        // other one is called.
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
                            | MState::StepMode
                            | MState::StepTerminated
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
        if self.p(0.015) {
            return match self.rng.usize(..3) {
                0 => Op::GetVersion,
                1 => Op::InstantiateOther {
                    interface: Interface::ModelExchange,
                },
                _ => Op::InstantiateOther {
                    interface: Interface::ScheduledExecution,
                },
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
        if self.p(0.07) {
            return self.any_op(slot, ex);
        }
        // A steep dive from low altitude reaches the ground within a few steps: the end of the
        // simulation (early return or fmi3Discard with terminateSimulation).
        if matches!(v.state, MState::Instantiated | MState::InitializationMode) && self.p(0.06) {
            if let Some(dive) = self.dive(slot) {
                return dive;
            }
        }
        self.legal_op(slot, v, ex)
    }

    fn dive(&mut self, slot: Slot) -> Option<Op> {
        let fpa = self.md.by_name("initial.flight_path_angle")?.vr;
        let alt = self.md.by_name("initial.altitude")?.vr;
        Some(Op::SetFloat64 {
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

    fn instantiate(&mut self, slot: Slot) -> Op {
        let bad = self.p(0.15);
        let mut name = Str::Text(format!("fuzz-{}", slot.name()));
        let mut token = Token::Right;
        let mut resources = Resources::Right;
        let mut event_mode_used = false;
        let mut n_required = 0;
        if bad {
            match self.rng.usize(..8) {
                0 => name = Str::Null,
                1 => name = Str::Text(String::new()),
                2 => name = Str::Bytes(vec![b'n', 0xff]),
                3 => token = Token::Wrong(Str::Null),
                4 => {
                    token = Token::Wrong(Str::Text("{00000000-0000-0000-0000-000000000000}".into()))
                }
                5 => event_mode_used = true,
                6 => n_required = self.rng.usize(1..3),
                _ => {
                    resources = Resources::Odd(self.pick(&[
                        Str::Null,
                        Str::Text("/no/such/dir/".into()),
                        Str::Text(String::new()),
                    ]))
                }
            }
        }
        Op::Instantiate {
            slot,
            name,
            token,
            resources,
            visible: self.p(0.1),
            logging_on: self.p(0.5),
            event_mode_used,
            early_return_allowed: self.p(0.5),
            n_required,
            with_logger: self.p(0.92),
        }
    }

    fn legal_op(&mut self, slot: Slot, v: InstView, ex: &Exec) -> Op {
        use MState::*;
        // Weights: set, get, enter-init, exit-init, step, terminate, reset, state, serde,
        // debug logging, free, unsupported, set-other.
        let w: [f64; 13] = match v.state {
            Instantiated => [6., 0.5, 5., 0.3, 0.3, 0.2, 0.5, 1., 0.5, 0.5, 0.2, 0.3, 0.2],
            InitializationMode => [4., 3., 0.2, 5., 0.3, 0.2, 0.3, 1., 0.6, 0.3, 0.1, 0.3, 0.2],
            StepMode => [
                2., 3., 0.1, 0.1, 10., 0.3, 0.3, 2.5, 1.5, 0.3, 0.1, 0.3, 0.2,
            ],
            StepTerminated => [0.5, 3., 0.1, 0.1, 1., 4., 1., 1., 1., 0.2, 0.3, 0.3, 0.1],
            Terminated => [0.3, 3., 0.1, 0.1, 0.3, 0.3, 4., 1., 1., 0.2, 1., 0.3, 0.1],
            Error => [
                0.3, 1.5, 0.2, 0.2, 0.3, 0.3, 6., 1.5, 0.5, 0.2, 0.5, 0.2, 0.1,
            ],
            Fatal => [
                0.3, 0.3, 0.1, 0.1, 0.3, 0.1, 0.5, 0.3, 0.2, 0.1, 6., 0.2, 0.1,
            ],
            Unknown => [
                0.3, 1., 0.2, 0.2, 0.3, 0.3, 6., 0.5, 0.2, 0.1, 0.5, 0.1, 0.1,
            ],
        };
        match self.weighted(&w) {
            0 => self.set(slot, v, true),
            1 => self.get(slot, true),
            2 => self.enter_init(slot, true),
            3 => Op::ExitInitializationMode { slot },
            4 => self.do_step(slot, v, true),
            5 => Op::Terminate { slot },
            6 => Op::Reset { slot },
            7 => self.state_op(slot, ex, true),
            8 => self.serde_op(slot, ex, true),
            9 => self.debug_logging(slot, true),
            10 => Op::FreeInstance { slot },
            11 => self.unsupported(slot),
            _ => self.set_other(slot),
        }
    }

    fn any_op(&mut self, slot: Slot, ex: &Exec) -> Op {
        let v = ex.view(slot).unwrap_or(InstView {
            state: MState::Unknown,
            t: None,
            stop: None,
            probing: false,
        });
        match self.rng.usize(..13) {
            0 => self.set(slot, v, false),
            1 => self.get(slot, false),
            2 => self.enter_init(slot, false),
            3 => Op::ExitInitializationMode { slot },
            4 => self.do_step(slot, v, false),
            5 => Op::Terminate { slot },
            6 => Op::Reset { slot },
            7 => self.state_op(slot, ex, false),
            8 => self.serde_op(slot, ex, false),
            9 => self.debug_logging(slot, false),
            10 => self.unsupported(slot),
            11 => self.set_other(slot),
            _ if slot == Slot::Null => Op::FreeInstance { slot },
            _ => self.get(slot, false),
        }
    }

    fn enter_init(&mut self, slot: Slot, legal: bool) -> Op {
        let bad = !legal && self.p(0.4);
        let start = if bad && self.p(0.5) {
            self.pick(&[f64::NAN, f64::INFINITY, -f64::INFINITY])
        } else if self.p(0.9) {
            0.0
        } else {
            self.pick(&[1.0, -5.0, 100.0])
        };
        let stop_defined = self.p(0.3) || bad;
        let stop = if bad {
            self.pick(&[f64::NAN, start - 1.0, f64::INFINITY])
        } else {
            start + self.pick(&[0.05, 1.0, 60.0, 1000.0])
        };
        Op::EnterInitializationMode {
            slot,
            tolerance_defined: self.p(0.3),
            tolerance: self.pick(&[1e-6, 1e-3, 0.0, -1.0]),
            start,
            stop_defined,
            stop,
        }
    }

    fn debug_logging(&mut self, slot: Slot, legal: bool) -> Op {
        let cats = self.md.log_categories.clone();
        let bad = !legal || self.p(0.1);
        if bad {
            match self.rng.usize(..4) {
                0 => {
                    return Op::SetDebugLogging {
                        slot,
                        logging_on: self.p(0.5),
                        categories: None,
                        n: self.rng.usize(1..3),
                    }
                }
                1 => {
                    return Op::SetDebugLogging {
                        slot,
                        logging_on: true,
                        categories: Some(vec![Str::Text("logNoSuchCategory".into())]),
                        n: 1,
                    }
                }
                2 => {
                    return Op::SetDebugLogging {
                        slot,
                        logging_on: true,
                        categories: Some(vec![Str::Null]),
                        n: 1,
                    }
                }
                _ => {}
            }
        }
        let k = self.rng.usize(..=cats.len().min(3));
        let mut chosen = Vec::new();
        for _ in 0..k {
            chosen.push(Str::Text(self.pick(&cats)));
        }
        Op::SetDebugLogging {
            slot,
            logging_on: self.p(0.6),
            n: chosen.len(),
            categories: Some(chosen),
        }
    }

    fn settable_now(var: &Var, state: MState) -> bool {
        match state {
            MState::Instantiated | MState::InitializationMode => var.settable(),
            MState::StepMode => var.settable_in_step_mode(),
            _ => false,
        }
    }

    /// Whether a parameter changes how much work a step costs (the solver settings, the
    /// aerodynamic evaluation): drawn only at their start value.
    fn costly(var: &Var) -> bool {
        var.name.starts_with("solver.") || var.name == "aero.evaluation"
    }

    fn vars_for(&mut self, types: &[VarType], v: InstView, legal: bool) -> Vec<Var> {
        let pool: Vec<Var> = self
            .md
            .vars
            .iter()
            .filter(|x| types.contains(&x.ty))
            .filter(|x| !legal || Self::settable_now(x, v.state))
            .cloned()
            .collect();
        let pool = if pool.is_empty() {
            self.md
                .vars
                .iter()
                .filter(|x| types.contains(&x.ty))
                .cloned()
                .collect()
        } else {
            pool
        };
        if pool.is_empty() {
            return Vec::new();
        }
        let n = self.weighted(&[6., 3., 1.]) + 1;
        (0..n).map(|_| self.pick(&pool)).collect()
    }

    fn real_value(&mut self, var: &Var, legal: bool) -> RealVal {
        if Self::costly(var) {
            return RealVal::Start;
        }
        let r = self.rng.usize(..100);
        let bad_from = if legal { 95 } else { 60 };
        if r >= bad_from {
            return match self.rng.usize(..6) {
                0 => RealVal::BelowMin,
                1 => RealVal::AboveMax,
                2 => RealVal::Num(f64::NAN),
                3 => RealVal::Num(f64::INFINITY),
                4 => RealVal::Num(f64::NEG_INFINITY),
                _ => RealVal::Num(-1e300),
            };
        }
        match r {
            0..=49 => RealVal::Start,
            50..=79 => RealVal::InRange(0.4 + 0.2 * self.rng.f64()),
            80..=89 => RealVal::InRange(self.rng.f64()),
            90..=91 => RealVal::Min,
            _ => RealVal::Max,
        }
    }

    fn string_value(&mut self, var: Option<&Var>, legal: bool) -> Str {
        let start = var.and_then(|v| v.start.clone()).unwrap_or_default();
        let r = self.rng.usize(..100);
        let bad_from = if legal { 96 } else { 70 };
        if r >= bad_from {
            return match self.rng.usize(..3) {
                0 => Str::Null,
                1 => Str::Bytes(vec![b'a', 0xff, 0xfe]),
                _ => Str::Bytes(vec![0xc3]),
            };
        }
        match r {
            0..=44 => Str::Text(start),
            45..=79 if !self.resource_files.is_empty() => {
                let files = self.resource_files.clone();
                Str::Text(self.pick(&files))
            }
            _ => Str::Text(self.pick(&[
                "no_such_file.csv".to_string(),
                "../resources".into(),
                "é\tü".into(),
            ])),
        }
    }

    fn set(&mut self, slot: Slot, v: InstView, legal: bool) -> Op {
        let null_vr = !legal && self.p(0.08);
        let null_value = !legal && self.p(0.08);
        let kind = self.weighted(&[6., 2., 1.5, 1., 0.3]);
        let types: &[VarType] = match kind {
            0 => &[VarType::Float64],
            1 => &[VarType::Enumeration, VarType::Int64],
            2 => &[VarType::Boolean],
            3 => &[VarType::String],
            _ => &[VarType::Int32],
        };
        let mut vars = self.vars_for(types, v, legal);
        let mut vrs: Vec<u32> = vars.iter().map(|x| x.vr).collect();
        if !legal && self.p(0.25) {
            let u = self.pick(&self.unknown.clone());
            vrs.push(u);
        }
        if vrs.is_empty() {
            vrs.push(self.pick(&self.unknown.clone()));
        }
        // A value per reference, sometimes one too many or too few.
        let mut n = vrs.len();
        if !legal && self.p(0.15) {
            n = if self.p(0.5) {
                n + 1
            } else {
                n.saturating_sub(1)
            };
        }
        while vars.len() < n {
            vars.push(vars.first().cloned().unwrap_or_else(|| Var {
                name: String::new(),
                vr: 0,
                ty: types[0],
                declared_type: None,
                causality: String::new(),
                variability: String::new(),
                min: None,
                max: None,
                start: None,
                dims: Vec::new(),
            }));
        }
        match kind {
            0 => {
                let values = (0..n).map(|k| self.real_value(&vars[k], legal)).collect();
                Op::SetFloat64 {
                    slot,
                    vrs,
                    values,
                    null_vr,
                    null_value,
                }
            }
            1 | 4 => {
                let values = (0..n)
                    .map(|k| {
                        let items = self.md.items_of(&vars[k]).map(|i| i.to_vec());
                        let start = vars[k].start_f64().unwrap_or(0.0) as i64;
                        let bad = self.p(if legal { 0.05 } else { 0.4 });
                        match (items, bad) {
                            (Some(items), false) if !Self::costly(&vars[k]) => self.pick(&items),
                            (_, false) => start,
                            (items, true) => {
                                let max = items.and_then(|i| i.iter().max().copied()).unwrap_or(0);
                                self.pick(&[max + 1, -1, i64::MAX, i64::MIN, 1 << 53])
                            }
                        }
                    })
                    .map(|x| {
                        if kind == 4 {
                            x.clamp(i32::MIN as i64, i32::MAX as i64)
                        } else {
                            x
                        }
                    })
                    .collect();
                Op::SetInt {
                    slot,
                    wide: kind == 1,
                    vrs,
                    values,
                    null_vr,
                    null_value,
                }
            }
            2 => Op::SetBoolean {
                slot,
                vrs,
                values: (0..n)
                    .map(|k| {
                        let start = vars[k].start.as_deref() == Some("true");
                        if self.p(0.7) {
                            start
                        } else {
                            !start
                        }
                    })
                    .collect(),
                null_vr,
                null_value,
            },
            _ => Op::SetString {
                slot,
                vrs,
                values: (0..n)
                    .map(|k| {
                        let var = vars.get(k).cloned();
                        self.string_value(var.as_ref(), legal)
                    })
                    .collect(),
                null_vr,
                null_value,
            },
        }
    }

    fn get(&mut self, slot: Slot, legal: bool) -> Op {
        let ty = match self.weighted(&[8., 2., 1.5, 1.5, 0.5, 1.]) {
            0 => VarType::Float64,
            1 => VarType::Enumeration,
            2 => VarType::Boolean,
            3 => VarType::String,
            4 => VarType::Int32,
            _ => self.pick(&OTHER_TYPES),
        };
        let types: Vec<VarType> = match ty {
            VarType::Enumeration => vec![VarType::Enumeration, VarType::Int64],
            t => vec![t],
        };
        let pool: Vec<u32> = self
            .md
            .vars
            .iter()
            .filter(|v| types.contains(&v.ty))
            .map(|v| v.vr)
            .collect();
        let mut vrs = Vec::new();
        if !pool.is_empty() {
            let n = self.weighted(&[5., 3., 2., 1.]) + 1;
            for _ in 0..n {
                vrs.push(self.pick(&pool));
            }
            if self.p(0.05) {
                vrs.clear();
            }
        } else if self.p(0.5) {
            vrs.push(self.pick(&self.unknown.clone()));
        }
        let bad = !legal || self.p(0.05);
        let mut delta = 0;
        let (mut null_vr, mut null_value) = (false, false);
        if bad {
            match self.rng.usize(..5) {
                0 => delta = self.pick(&[-1, 1, 2]),
                1 => null_vr = !vrs.is_empty(),
                2 => null_value = true,
                3 => {
                    // Another type's reference.
                    let other: Vec<u32> = self
                        .md
                        .vars
                        .iter()
                        .filter(|v| !types.contains(&v.ty))
                        .map(|v| v.vr)
                        .collect();
                    if !other.is_empty() {
                        vrs.push(self.pick(&other));
                    }
                }
                _ => vrs.push(self.pick(&self.unknown.clone())),
            }
        }
        Op::Get {
            slot,
            ty,
            vrs,
            delta,
            null_vr,
            null_value,
        }
    }

    fn do_step(&mut self, slot: Slot, v: InstView, legal: bool) -> Op {
        let r = self.rng.usize(..100);
        let good_share = if legal { 95 } else { 60 };
        let h = if r < good_share {
            match self.rng.usize(..100) {
                0..=79 => 10f64.powf(-3.0 + 2.0 * self.rng.f64()),
                80..=89 => self.pick(&[1e-12, 1e-9, 1e-6]),
                90..=97 => self.pick(&[0.25, 0.5, 1.0]),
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
            if v.stop.is_some() || !matches!(v.state, MState::StepMode | MState::Unknown) {
                bad.extend([1e300, 1e30]);
            }
            self.pick(&bad)
        };
        let tc = if self.p(if legal { 0.96 } else { 0.75 }) {
            Tc::Current
        } else {
            match self.rng.usize(..5) {
                0 => Tc::Offset(self.pick(&[1e-3, -1e-3, 1.0, -1.0, 0.5])),
                1 => Tc::Offset(-h.abs().max(1e-3)),
                2 => Tc::Abs(f64::NAN),
                3 => Tc::Abs(f64::INFINITY),
                _ => Tc::Abs(self.pick(&[-1.0, 1e9])),
            }
        };
        let null_out = if !legal && self.p(0.2) {
            self.rng.u8(1..=4)
        } else {
            0
        };
        Op::DoStep {
            slot,
            tc,
            h,
            no_set_prior: self.p(0.5),
            null_out,
        }
    }

    fn state_op(&mut self, slot: Slot, ex: &Exec, legal: bool) -> Op {
        let live = ex.live_handles();
        let k = self.rng.usize(..8);
        let handle = if !legal && self.p(0.15) {
            Handle::Null
        } else {
            Handle::Live(k)
        };
        match self.weighted(&[
            3.,
            if live > 0 { 3. } else { 0. },
            if live > 3 { 2. } else { 0.5 },
        ]) {
            0 => Op::GetFmuState {
                slot,
                out: match self.rng.usize(..20) {
                    0..=15 => StateOut::New,
                    16..=18 => StateOut::Overwrite(k),
                    _ if !legal => StateOut::NullPointer,
                    _ => StateOut::New,
                },
            },
            1 => Op::SetFmuState { slot, handle },
            _ => Op::FreeFmuState {
                slot,
                handle: if !legal && self.p(0.1) {
                    None
                } else {
                    Some(handle)
                },
            },
        }
    }

    fn serde_op(&mut self, slot: Slot, ex: &Exec, legal: bool) -> Op {
        let k = self.rng.usize(..8);
        let handle = if !legal && self.p(0.15) {
            Handle::Null
        } else {
            Handle::Live(k)
        };
        let w = [
            if ex.live_handles() > 0 { 1. } else { 0. },
            if ex.live_handles() > 0 { 3. } else { 0. },
            if ex.blob_count() > 0 { 4. } else { 0. },
            1.,
        ];
        match self.weighted(&w) {
            0 => Op::SerializedSize {
                slot,
                handle,
                null_size: !legal && self.p(0.2),
            },
            1 => Op::Serialize {
                slot,
                handle,
                size: match self.rng.usize(..20) {
                    0..=16 => SerSize::Exact,
                    17 => SerSize::Minus(self.rng.usize(1..20)),
                    _ => SerSize::Plus(self.rng.usize(1..100)),
                },
                null_buffer: !legal && self.p(0.15),
            },
            2 => {
                let corruption = if self.p(if legal { 0.5 } else { 0.2 }) {
                    Corruption::None
                } else {
                    match self.rng.usize(..8) {
                        0 => Corruption::Truncate(self.rng.f64()),
                        1 => Corruption::FlipHeader(self.rng.usize(..200), self.rng.u8(..8)),
                        2 => Corruption::FlipBody(self.rng.f64(), self.rng.u8(..8)),
                        3 => Corruption::NumberToString(self.rng.usize(..50)),
                        4 => Corruption::BogusModelState,
                        5 => Corruption::InvalidParameter,
                        6 => Corruption::OtherModel,
                        _ => Corruption::Empty,
                    }
                };
                Op::Deserialize {
                    slot,
                    blob: self.rng.usize(..16),
                    corruption,
                    null_buffer: !legal && self.p(0.1),
                    out: match self.rng.usize(..10) {
                        0..=7 => StateOut::New,
                        8 => StateOut::Overwrite(k),
                        _ if !legal => StateOut::NullPointer,
                        _ => StateOut::New,
                    },
                }
            }
            _ => Op::GetFmuState {
                slot,
                out: StateOut::New,
            },
        }
    }

    fn unsupported(&mut self, slot: Slot) -> Op {
        Op::Unsupported {
            slot,
            func: self.pick(&Unsupported::ALL),
            n: self.rng.usize(..3),
        }
    }

    fn set_other(&mut self, slot: Slot) -> Op {
        let ty = self.pick(&OTHER_TYPES);
        let mut vrs = Vec::new();
        if self.p(0.7) {
            let all: Vec<u32> = self.md.vars.iter().map(|v| v.vr).collect();
            vrs.push(if self.p(0.5) && !all.is_empty() {
                self.pick(&all)
            } else {
                self.pick(&self.unknown.clone())
            });
        }
        let n_values = vrs.len() + usize::from(self.p(0.15));
        Op::SetOther {
            slot,
            ty,
            n_values,
            vrs,
        }
    }
}
