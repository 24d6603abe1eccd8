//! # hyperspin-fuzz
//!
//! Tools that exercise a packaged FMI 2.0 or FMI 3.0 Co-Simulation FMU through its C ABI, as an
//! importer does (dlopen, the 34 `fmi2*` or the 75 `fmi3*` functions, a logger callback), to
//! find defects of the FMU:
//!
//! * `fmi2-fuzz`: a call-sequence fuzzer. Each seed is one sequence (fmi2Instantiate, sometimes
//!   with bad arguments, then a random walk over all 34 functions, biased toward the legal calls
//!   of the current state, with illegal calls and bad arguments mixed in; sometimes two
//!   instances interleaved) run in a forked child; an oracle checks every call.
//! * `fmi2-drive`: a fixed, legal session (every String parameter set to its start value and
//!   every String read back, 2 s of flight, an FMU-state round trip, every Real)
//!   for memory checking under valgrind (`./fmu-build memcheck`).
//! * `fmi3-fuzz`: the FMI 3.0 call-sequence fuzzer, with an FMI 3.0 state-machine oracle; its
//!   oracle is documented in [`fmi3`]. It shares the version-neutral parts: the fork/watchdog/
//!   pipe machinery, the child's sequence loop and the statistics of [`campaign`] (through
//!   [`campaign::Runner`] and [`campaign::Executor`]), the command line, summary, expectation
//!   ([`common::Expect`]), logger-record and state-machine rules and random draws of
//!   [`common`], the result and violation types, the XML tag reader of [`md`], the argument
//!   kinds of [`ops`] and the function-table macro of [`api`].
//!
//! ## The oracle (FMI 2.0)
//!
//! A model of the FMI 2.0 CS state machine per instance (Instantiated, InitializationMode,
//! StepComplete, StepFailed, Terminated, Error, Fatal) gives each call an expectation:
//!
//! * no crash, no hang, no call over its time bound (`--time-bound-ms`, default 5 s, plus, for
//!   fmi2DoStep, `--step-ms-per-s` × h, default 20 s per simulated second; the parent kills a
//!   call at 2 × its bound + 1 s, at most `--max-call-ms`), nothing printed on stdout/stderr by
//!   the FMU;
//! * no fmi2OK/fmi2Warning where FMI 2.0 requires an error: a call not allowed in the current
//!   state (after fmi2Error only fmi2Reset, fmi2FreeInstance, the FMU-state functions, the gets
//!   and fmi2SetDebugLogging; after fmi2Fatal only fmi2FreeInstance, and every other call must
//!   return fmi2Error or fmi2Fatal), an unknown value reference, a NULL array with n > 0, a
//!   variable that cannot be set (output, calculated parameter, independent), a fixed parameter
//!   after initialization, a non-finite Real, a value outside the declared min/max, an
//!   Enumeration value that is not an item, fmi2DoStep with h <= 0 or non-finite, with a
//!   currentCommunicationPoint off the FMU's time by more than 1e-6 (relative), or past a
//!   defined stop time, a serialization buffer smaller than fmi2SerializedFMUstateSize, a NULL
//!   pointer argument, a corrupted serialized FMU state that cannot be a valid one (see below),
//!   a derivative function whose capability flag is false (with n > 0), an fmi2Instantiate with
//!   a NULL/empty name, the wrong fmuType or GUID or NULL callbacks (must return NULL);
//! * fmi2GetReal never returns fmi2OK/fmi2Warning with a non-finite value;
//! * Strings (FMI 2.0: NUL-terminated UTF-8): fmi2SetString with a NULL element or bytes that
//!   are not UTF-8 must not return fmi2OK/fmi2Warning; an fmi2GetString that does returns a
//!   non-NULL UTF-8 string for every element, equal to the value last set with
//!   fmi2OK/fmi2Warning since fmi2Instantiate, fmi2Reset or fmi2SetFMUstate. The generator draws
//!   String values from the start values, the names of the files in the FMU's resources
//!   directory (a model may take file names relative to it), names of no file, NULL, invalid
//!   UTF-8 and a 70 000-byte text;
//! * every non-OK status comes with at least one logger call for that instance (when it has a
//!   logger), whatever fmi2SetDebugLogging said; every logger call uses a category declared in
//!   `<LogCategories>` and a safe message (`"%s"` with one argument, or text without `%`
//!   conversions), and the instance's own componentEnvironment;
//! * status queries: fmi2GetStatus, fmi2GetIntegerStatus, fmi2GetStringStatus and the status
//!   kinds a function does not provide return fmi2Discard in StepComplete/StepFailed/
//!   Terminated; fmi2GetRealStatus(fmi2LastSuccessfulTime) and
//!   fmi2GetBooleanStatus(fmi2Terminated) return fmi2OK there, with the right value;
//! * two instances are independent: the Reals of an instance that was not called do not change
//!   while the other instance is called (probes before and after);
//! * an unmodified serialization of this FMU deserializes (fmi2OK), fmi2FreeFMUstate sets the
//!   state to NULL, fmi2GetTypesPlatform/fmi2GetVersion return "default"/"2.0".
//!
//! When an instance returns fmi2Error the model enters the error state; if the FMU then accepts
//! a call that is not allowed there (a violation), the model continues from the state before
//! the error, so that the rest of the sequence is still checked. `--lenient-error-state`
//! turns the error state off (an fmi2Error then changes nothing in the model).
//!
//! The logger callback relies on the x86-64 System V calling convention (see [`api`]).
//! Determinism: the sequence of a seed depends only on the seed and the FMU's answers; only the
//! time-bound checks read the clock.
//!
//! ### Corrupted FMU states
//!
//! The FMU's serialization is a header line and a JSON document. A corruption is expected to
//! be rejected (fmi2Error from fmi2DeSerializeFMUstate) only when the bytes cannot be a valid
//! state: a strict prefix (truncation), zero bytes, a bit flip in the header line, another
//! model's header, a bit flip in the body after which the body is no longer JSON, a number
//! replaced by a string, an unknown `model_state`. A bit flip that leaves valid JSON may be a
//! valid state with another value and has no expectation (the later calls are still checked);
//! `--state-integrity` expects every body flip to be rejected (for a format with a checksum).
//! A state whose `vehicle.mass` was set to -1 in valid JSON may deserialize, but
//! fmi2SetFMUstate must refuse it.

pub mod api;
pub mod campaign;
pub mod common;
pub mod exec;
pub mod fmi3;
pub mod gen;
pub mod md;
pub mod ops;
