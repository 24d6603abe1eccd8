//! # The FMI 3.0 call-sequence fuzzer (`fmi3-fuzz`)
//!
//! The FMI 3.0 counterpart of `fmi2-fuzz`, for a Co-Simulation FMU: the binary's 75 `fmi3*`
//! functions are resolved with the `fmi3…TYPE` typedefs of `fmi-sys` ([`api`]; a missing one
//! is a setup error), the FMI 3.0 `modelDescription.xml` is read by [`md`] (on the tag reader of
//! [`crate::md`]), and each seed is one sequence of ~200 calls ([`gen`]: fmi3InstantiateCoSimulation,
//! sometimes with bad arguments, then a random walk biased toward the legal calls of the
//! current state, with illegal calls and bad arguments mixed in; in ~30 % of the seeds two
//! instances interleaved) run in a forked child with the version-neutral watchdog of
//! [`crate::campaign`]. The executor ([`exec`]) checks every call. The command line, the
//! summary and the version-neutral oracle rules (expectations, logger records, the error and
//! fatal states) are those of [`crate::common`].
//!
//! ## The oracle
//!
//! A model of the FMI 3.0 CS state machine per instance: Instantiated, InitializationMode,
//! StepMode, StepTerminated (Step Mode after `terminateSimulation = true`), Terminated, Error
//! (after fmi3Error), Fatal (after fmi3Fatal), and Unknown (after a call whose effect cannot be
//! known). ConfigurationMode and EventMode exist only when the FMU declares structural
//! parameters / `hasEventMode`; otherwise their functions must fail. Every call must show:
//!
//! * no crash, no hang, no call over its time bound (`--time-bound-ms`, default 5 s; for
//!   fmi3DoStep plus `--step-ms-per-s` × h, default 20 s per simulated second; the parent kills
//!   a call at 2 × its bound + 1 s, at most `--max-call-ms`), nothing printed on stdout/stderr;
//! * no fmi3OK/fmi3Warning where an error is required: a call not allowed in the current state
//!   ([`exec::allowed`]; after fmi3Error only fmi3Reset, fmi3FreeInstance, the FMU-state
//!   functions, the gets and fmi3SetDebugLogging; after fmi3Fatal only fmi3FreeInstance and
//!   every other call must return fmi3Error/fmi3Fatal); a NULL instance; an unknown value
//!   reference (or one of another type: Enumerations go through fmi3Get/SetInt64); a NULL array
//!   with n > 0; nValues other than the number of values the references hold (an array counts
//!   its `<Dimension>` elements); setting an output, calculated parameter, local or the
//!   independent variable; a fixed parameter in Step Mode; a non-finite Float64; a value outside
//!   the declared min/max; an Enumeration value that is not an item; fmi3DoStep with h <= 0 or
//!   non-finite, with a currentCommunicationPoint off the FMU's time by more than 1e-6
//!   (relative), past a defined stop time, or with a NULL output argument; a corrupted FMU
//!   serialization (see below); a serialization buffer smaller than
//!   fmi3SerializedFMUStateSize; fmi3EnterInitializationMode with a non-finite start time or a
//!   stop time that is not finite and >= the start; fmi3SetDebugLogging with an undeclared
//!   category or a NULL array with n > 0; the functions of Model Exchange, Scheduled Execution,
//!   event mode, configuration mode, clocks, binaries, directional/adjoint/output derivatives and
//!   variable dependencies that the FMU does not provide (by its capability flags and
//!   variables; get/set of a type without variables with n > 0);
//! * fmi3InstantiateCoSimulation returns NULL for a NULL, empty or non-UTF-8 instanceName, a
//!   wrong or NULL instantiationToken, `eventModeUsed` without `hasEventMode`, or required
//!   intermediate variables the FMU does not have, and non-NULL otherwise (also with a NULL or
//!   nonexistent resourcePath or a NULL logMessage); fmi3InstantiateModelExchange and
//!   fmi3InstantiateScheduledExecution return NULL; fmi3GetVersion returns "3.0";
//! * the getters never return OK/Warning with a non-finite Float64, a Boolean other than
//!   false/true, an Enumeration value that is no item, a NULL or non-UTF-8 String, or a String
//!   other than the value last set with OK/Warning (or the start value) since instantiation,
//!   fmi3Reset or fmi3SetFMUState; no getter writes beyond nValues (sentinel-filled buffers);
//! * every non-OK status comes with at least one logMessage call of that instance (when it has
//!   a logger; the FMU documents that non-OK statuses always reach the logger whatever
//!   fmi3SetDebugLogging said); every logMessage call has a category declared in
//!   `<LogCategories>`, a non-NULL message, a valid status and the instance's own
//!   instanceEnvironment;
//! * two instances are independent: every Float64 of an instance that was not called is the
//!   same (bitwise, same status) before and after a stretch of calls of the other instance;
//! * FMU states: fmi3GetFMUState/fmi3DeserializeFMUState give a non-NULL state;
//!   fmi3FreeFMUState sets it to NULL; after fmi3SetFMUState every Float64 equals (bitwise) its
//!   value when the state was taken (and the String values and the state machine are those of
//!   the state); an unmodified serialization deserializes with fmi3OK; since this FMU's
//!   serialization carries a length and a CRC-32 of its body (fmi-glue `core.rs`), every
//!   corruption must be refused: a truncation, zero bytes, any bit flip of the header or body,
//!   a number replaced by a string, an unknown model state, an out-of-range parameter in valid
//!   JSON, another model's header. The one exception is a case flip of a hex letter of the
//!   CRC field, which the FMU reads case-insensitively (no expectation);
//! * fmi3DoStep's outputs: the Booleans are 0 or 1; `eventHandlingNeeded` is false without
//!   event mode; `earlyReturn` only when the instance was created with `earlyReturnAllowed` and
//!   `mightReturnEarlyFromDoStep` is declared; on fmi3OK/fmi3Warning without early return
//!   `lastSuccessfulTime` equals currentCommunicationPoint + communicationStepSize (and
//!   becomes the FMU's time); after an early return or fmi3Discard it lies within the step.
//!   The FMU documents (fmi-glue `fmi3.rs`) that the step that reaches the ground returns
//!   fmi3OK with `earlyReturn` and `terminateSimulation` when early return was allowed, else
//!   fmi3Discard with `terminateSimulation`; a discard without `terminateSimulation` or instead
//!   of an allowed early return is a violation. After `terminateSimulation` the model is in
//!   StepTerminated, where further steps and sets must fail.
//!
//! When an instance returns fmi3Error the model enters the error state; if the FMU then accepts
//! a call that is not allowed there (a violation), the model continues from the state before
//! the error.
//!
//! ### Leniencies (where FMI 3.0 leaves freedom or is unclear)
//!
//! * The state after fmi3Error: FMI 3.0 names fmi3SetFMUState, fmi3Reset and fmi3FreeInstance;
//!   the gets, fmi3SetDebugLogging and the other FMU-state functions are tolerated there (as in
//!   FMI 2.0), never required to fail.
//! * A communication point off by 1e-9..1e-6 (relative) has no expectation; a stop time is
//!   enforced with a relative tolerance of 1e-6.
//! * A discarded step without `terminateSimulation` leaves the model in Unknown (FMI 3.0 lets
//!   the importer retry or terminate); it is still reported, as this FMU documents discards only
//!   at its end.
//! * The get/set functions of types without variables (also fmi3GetClock/SetClock and
//!   fmi3GetBinary/SetBinary) with no value references are only checked for nValues = 0 (not
//!   for the state: the FMU answers by the state of the gets, and FMI 3.0 does not say whether
//!   an empty get is a call of the state machine).
//! * Values of outputs are not checked against their declared min/max.
//! * fmi3FreeFMUState with `*FMUState == NULL` has no expectation; with a NULL `fmi3FMUState*`
//!   the FMU documents fmi3Error.
//! * Calls that succeed are never required to succeed, except the deserialization of an
//!   unmodified serialization and the instantiation with valid arguments.
//!
//! Determinism: the sequence of a seed depends only on the seed and the FMU's answers; only the
//! time-bound checks read the clock.

pub mod api;
pub mod exec;
pub mod gen;
pub mod md;
pub mod ops;
pub mod run;
