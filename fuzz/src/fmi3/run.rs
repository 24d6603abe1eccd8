//! The FMI 3.0 side of the campaign: unpacking the FMU and running one sequence in the child
//! ([`campaign::Runner`]); the fork, watchdog, sequence loop ([`campaign::drive`]) and
//! statistics are the version-neutral ones of [`crate::campaign`].

use std::path::{Path, PathBuf};

use crate::campaign::{self, Runner, SeqResult, Source};

use super::api::Api;
use super::exec::{Config, Exec};
use super::gen::Gen;
use super::md::ModelDescription;
use super::ops::Op;

campaign::impl_executor!(Exec<'_>, Op);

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
        let lib = campaign::open_binary(&target.so)?;
        // SAFETY: the symbols are FMI 3.0 functions with the standard's types.
        let api = unsafe { Api::resolve(&lib) }?;
        let mut ex = Exec::new(
            api,
            &target.md,
            cfg,
            target.resource_path.clone(),
            progress_fd,
        );
        let mut g = match source {
            Source::Seed(seed) => {
                Some(Gen::new(*seed, &target.md).with_resource_files(&target.resource_files))
            }
            Source::Script(_) => None,
        };
        let two = g.as_ref().is_some_and(|g| g.two_instances());
        let res = campaign::drive(&mut ex, source, max_calls, record, progress_fd, two, |ex| {
            g.as_mut().expect("a seed").next(ex)
        });
        drop(ex);
        lib.close().map_err(|e| format!("dlclose: {e}"))?;
        Ok(res)
    }
}
