//! The one process-wide cache of the crate: immutable aerodynamic tables shared between
//! simulators (FMU instances, study runs) in one process — the surface integrals of a geometry
//! ([`MomentTable`], [`shared_moments`]), the pressure tables made from them for one cg
//! ([`PressureTable`], [`shared`]) and the Taylor–Maccoll cone tables of the low-speed model
//! ([`shared_cone_table`]).
//!
//! A table is a pure function of its key ([`MomentKey`]: the whole body geometry, the largest
//! nose radius covered and every pressure-model option; [`TableKey`]: the same and the cg), so a
//! table found under an equal key is the table a new build would give, bit for bit: the cache
//! cannot be stale. Entries are looked up by `==` on the key (a key holding NaN never matches and
//! is simply rebuilt). The cache holds immutable values only, no behavioural state: a simulator
//! behaves the same whether its table came from the cache or from a fresh build. A pressure table
//! for a new cg of a known geometry is made from the geometry's moment table in about a
//! millisecond: the surface is integrated once per geometry, not once per cg.
//!
//! Memory: every live table is found through a weak reference (a table lives as long as some
//! simulator uses it), and the [`RECENT`] most recently requested tables of each kind are also
//! kept alive, so a sweep that builds and drops one instance after another integrates each
//! geometry once.
//!
//! Thread safety: one `Mutex` per kind, held while a missing table is built (two threads asking
//! for the same new table build it once; the build itself uses the machine's cores,
//! [`crate::aero::table::node_values`]); the pressure-table lock is taken before the moment-table
//! lock, never the other way round. A poisoned lock (a panic during a build) is recovered: the
//! entry list is only changed after a build has succeeded.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, OnceLock, Weak};

use super::surface::{MomentKey, MomentTable, PressureTable, TableKey};

/// How many of the most recently requested tables of each kind the cache keeps alive without a
/// user.
pub const RECENT: usize = 4;

struct Cache<T> {
    /// Every table built in this process that is still alive somewhere.
    live: Vec<Weak<T>>,
    /// The most recently requested tables, newest first.
    recent: VecDeque<Arc<T>>,
    /// Builds done (for tests and benchmarks).
    builds: u64,
}

impl<T> Cache<T> {
    const fn new() -> Self {
        Self {
            live: Vec::new(),
            recent: VecDeque::new(),
            builds: 0,
        }
    }

    /// The live table `matches` accepts, or `build()` (then kept).
    fn get(&mut self, matches: impl Fn(&T) -> bool, build: impl FnOnce() -> T) -> Arc<T> {
        self.live.retain(|w| w.strong_count() > 0);
        let found = self
            .live
            .iter()
            .filter_map(Weak::upgrade)
            .find(|t| matches(t));
        let table = match found {
            Some(t) => t,
            None => {
                let t = Arc::new(build());
                self.builds += 1;
                self.live.push(Arc::downgrade(&t));
                t
            }
        };
        self.recent.retain(|t| !Arc::ptr_eq(t, &table));
        self.recent.push_front(Arc::clone(&table));
        self.recent.truncate(RECENT);
        table
    }
}

static PRESSURE: Mutex<Cache<PressureTable>> = Mutex::new(Cache::new());
static MOMENTS: Mutex<Cache<MomentTable>> = Mutex::new(Cache::new());

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// The pressure table for `key`: a shared one made earlier in this process for an equal key, or
/// one made from the geometry's moment table ([`shared_moments`]; then shared).
pub fn shared(key: TableKey) -> Arc<PressureTable> {
    lock(&PRESSURE).get(
        |t| t.key == key,
        || PressureTable::from_moments(key.clone(), &shared_moments(key.moments())),
    )
}

/// The moment table for `key`: a shared one built earlier in this process for an equal key, or a
/// new build (then shared).
pub fn shared_moments(key: MomentKey) -> Arc<MomentTable> {
    lock(&MOMENTS).get(|t| t.key == key, || MomentTable::build(key.clone()))
}

/// Number of moment tables built through [`shared_moments`] in this process so far (each one
/// surface integration per table node).
pub fn builds() -> u64 {
    lock(&MOMENTS).builds
}

/// Most cone tables kept (the oldest is dropped first; each is a few kB).
pub const CONE_TABLES: usize = 64;

/// The Taylor–Maccoll cone table of [`crate::aero::low_mach`] for a cone half-angle and a
/// highest Mach number: the one built earlier in this process for the same two values (bit for
/// bit), or `build(cone_half_angle_rad, max_mach)` (then kept). `build` must be the one function
/// that makes these tables, so that a table found is the table a build would give.
pub fn shared_cone_table(
    cone_half_angle_rad: f64,
    max_mach: f64,
    build: fn(f64, f64) -> Vec<(f64, f64)>,
) -> Vec<(f64, f64)> {
    type Cones = VecDeque<((u64, u64), Arc<Vec<(f64, f64)>>)>;
    static CONES: OnceLock<Mutex<Cones>> = OnceLock::new();
    let key = (cone_half_angle_rad.to_bits(), max_mach.to_bits());
    let mut c = CONES
        .get_or_init(|| Mutex::new(VecDeque::new()))
        .lock()
        .unwrap_or_else(|e| e.into_inner());
    if let Some((_, t)) = c.iter().find(|(k, _)| *k == key) {
        return t.as_ref().clone();
    }
    let t = Arc::new(build(cone_half_angle_rad, max_mach));
    c.push_front((key, Arc::clone(&t)));
    c.truncate(CONE_TABLES);
    t.as_ref().clone()
}

/// Drop the pressure and moment tables kept alive for reuse ([`RECENT`]); tables in use stay
/// shared (the cone tables are kept). For cold-start benchmarks.
pub fn release_recent() {
    lock(&PRESSURE).recent.clear();
    lock(&MOMENTS).recent.clear();
}
