//! The FMI 3.0 side of the campaign: unpacking the FMU and running one sequence in the child
//! ([`campaign::Runner`]); the fork, watchdog and statistics are the version-neutral ones of
//! [`crate::campaign`].

use std::path::{Path, PathBuf};

use crate::campaign::{self, Runner, SeqResult, Source};

use super::api::Api;
use super::exec::{Config, Exec};
use super::gen::Gen;
use super::md::ModelDescription;
use super::ops::Op;

/// Everything a child needs.
#[derive(Clone)]
pub struct Target {
    pub so: PathBuf,
    pub md: ModelDescription,
    /// The native path of the resources directory, with a trailing '/' (FMI 3.0
    /// `resourcePath`).
    pub resource_path: String,
    pub resource_files: Vec<String>,
}

/// Unpack the FMU into a temporary directory: the target and the directory (to remove).
pub fn prepare(fmu: &Path) -> Result<(Target, PathBuf), String> {
    let dir = crate::api::temp_dir("fmi3-fuzz");
    let xml = crate::api::unzip_fmu(fmu, &dir)?;
    let md = ModelDescription::parse(&xml)?;
    if !md.fmi_version.starts_with("3.") {
        return Err(format!(
            "fmiVersion {:?}: not an FMI 3.0 FMU",
            md.fmi_version
        ));
    }
    let so = dir
        .join("binaries")
        .join("x86_64-linux")
        .join(format!("{}.so", md.model_identifier));
    if !so.exists() {
        return Err(format!("{} is not in the FMU", so.display()));
    }
    let res = dir.join("resources");
    let resource_path = format!("{}/", res.display());
    let resource_files = campaign::file_names(&res);
    Ok((
        Target {
            so,
            md,
            resource_path,
            resource_files,
        },
        dir,
    ))
}

/// Check that the binary exports every FMI 3.0 function (a setup error otherwise).
pub fn check_binary(target: &Target) -> Result<(), String> {
    // SAFETY: loading an FMU binary runs its initializers; that is what is being tested.
    let lib = unsafe { libloading::Library::new(&target.so) }
        .map_err(|e| format!("dlopen {}: {e}", target.so.display()))?;
    // SAFETY: the symbols are FMI 3.0 functions with the standard's types.
    unsafe { Api::resolve(&lib) }?;
    Ok(())
}

/// The FMI 3.0 runner.
pub struct Fmi3Runner<'a> {
    pub target: &'a Target,
    pub cfg: &'a Config,
}

impl Runner for Fmi3Runner<'_> {
    type Op = Op;

    fn run(
        &self,
        source: &Source<Op>,
        max_calls: usize,
        record: bool,
        verbose: bool,
        progress_fd: Option<i32>,
    ) -> Result<SeqResult<Op>, String> {
        let target = self.target;
        let mut cfg = self.cfg.clone();
        cfg.verbose = verbose;
        // SAFETY: loading an FMU binary runs its initializers; that is what is being tested.
        let lib = unsafe {
            libloading::os::unix::Library::open(Some(&target.so), libc::RTLD_NOW | libc::RTLD_LOCAL)
        }
        .map_err(|e| format!("dlopen {}: {e}", target.so.display()))?;
        let lib: libloading::Library = lib.into();
        // SAFETY: the symbols are FMI 3.0 functions with the standard's types.
        let api = unsafe { Api::resolve(&lib) }?;
        let mut ex = Exec::new(
            api,
            &target.md,
            cfg,
            target.resource_path.clone(),
            progress_fd,
        );
        let mut script = Vec::new();
        let mut two = false;
        match source {
            Source::Seed(seed) => {
                let mut g = Gen::new(*seed, &target.md).with_resource_files(&target.resource_files);
                two = g.two_instances();
                let mut iterations = 0;
                while ex.calls < max_calls && iterations < max_calls * 20 {
                    let op = g.next(&ex);
                    if record {
                        if let Some(fd) = progress_fd {
                            let line =
                                format!("O {}\n", serde_json::to_string(&op).expect("plain data"));
                            campaign::write_all(fd, line.as_bytes());
                        }
                    }
                    ex.run(&op);
                    if record {
                        script.push(op);
                    }
                    iterations += 1;
                }
            }
            Source::Script(ops) => {
                for op in ops {
                    ex.run(op);
                }
            }
        }
        ex.finish();
        let res = SeqResult {
            label: String::new(),
            calls: ex.calls,
            ops: match source {
                Source::Seed(_) => script.len(),
                Source::Script(s) => s.len(),
            },
            skipped: ex.skipped,
            two_instances: two,
            by_function: std::mem::take(&mut ex.by_function),
            by_status: ex.by_status,
            violations: std::mem::take(&mut ex.violations),
            script: record.then_some(script),
            wall_ms: 0.0,
        };
        drop(ex);
        lib.close().map_err(|e| format!("dlclose: {e}"))?;
        Ok(res)
    }
}
