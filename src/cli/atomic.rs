//! Output files written all or nothing: every file of a run is first written to a
//! temporary file beside it, and only when all of them are complete are they renamed into
//! place. A failure on any of them (or a kill) leaves none of the new files, and a previous
//! file of the same name stays whole; concurrent runs writing one path each rename a whole
//! file, so the last one wins instead of interleaving. Before that, [`check_outputs`]
//! refuses an output that is an input (the same file however it is spelled: `./p.txt`, a
//! symbolic or a hard link) and one file named twice.

use super::error::CliError;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Refuses outputs that are one of `inputs` or that name one file twice, and outputs
/// whose folder does not exist, before any work is done. `-` (standard input or output)
/// is no file and is skipped.
pub fn check_outputs(inputs: &[&Path], outputs: &[&Path]) -> Result<(), CliError> {
    let stream = |p: &Path| p.as_os_str() == "-";
    for (k, output) in outputs.iter().enumerate().filter(|(_, p)| !stream(p)) {
        let shown = output.display().to_string();
        if let Some(input) = inputs
            .iter()
            .find(|input| !stream(input) && same_file(input, output))
        {
            return Err(CliError::Usage(format!(
                "{shown}: this output is the input {}; write the result elsewhere",
                input.display()
            )));
        }
        if let Some(other) = outputs[..k].iter().find(|other| same_file(other, output)) {
            return Err(CliError::Usage(format!(
                "{shown}: the same file as the output {} (each file once)",
                other.display()
            )));
        }
        let folder = folder_of(output);
        if !folder.is_dir() {
            return Err(CliError::Usage(format!(
                "{shown}: the folder {} does not exist",
                folder.display()
            )));
        }
        if output.is_dir() {
            return Err(CliError::Usage(format!("{shown}: is a folder, not a file")));
        }
    }
    Ok(())
}

/// Whether `a` and `b` name the same file: the same device and inode when both exist
/// (links and spellings alike), else the same path once the folder is resolved.
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let (Ok(x), Ok(y)) = (std::fs::metadata(a), std::fs::metadata(b)) {
            return x.dev() == y.dev() && x.ino() == y.ino();
        }
    }
    let resolved = |p: &Path| {
        let folder = folder_of(p).canonicalize().ok()?;
        Some(folder.join(p.file_name()?))
    };
    match (resolved(a), resolved(b)) {
        (Some(x), Some(y)) => x == y,
        _ => a == b,
    }
}

/// The folder a file is in (`.` for a bare name).
fn folder_of(path: &Path) -> &Path {
    match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    }
}

/// Files written to temporary names, renamed into place by [`Staged::commit`]; dropped
/// uncommitted, it removes them.
///
/// ```ignore
/// let mut staged = Staged::default();
/// staged.write(Path::new("a.json"), |w| w.write_all(b"{}"))?;
/// staged.write(Path::new("b.txt"), |w| w.write_all(b"1 2\n"))?;
/// staged.commit()?; // both appear, or (on an error above) neither
/// ```
#[derive(Default)]
pub struct Staged {
    /// (temporary file, final path)
    files: Vec<(PathBuf, PathBuf)>,
    /// Files removed once every file is in place (a stale part of a shapefile).
    removals: Vec<PathBuf>,
}

/// Distinguishes the temporary files of one process.
static NEXT: AtomicUsize = AtomicUsize::new(0);

impl Staged {
    /// Writes `path`'s content through `fill` into a new temporary file in its folder.
    pub fn write(
        &mut self,
        path: &Path,
        fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
    ) -> Result<(), CliError> {
        let error = |error| CliError::Write {
            path: path.display().to_string(),
            error,
        };
        let name = path
            .file_name()
            .map_or_else(|| "output".into(), |n| n.to_string_lossy().into_owned());
        let temp = folder_of(path).join(format!(
            ".{name}.{}-{}.tmp",
            std::process::id(),
            NEXT.fetch_add(1, Ordering::Relaxed)
        ));
        let file = std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&temp)
            .map_err(error)?;
        self.files.push((temp, path.to_path_buf()));
        let mut writer = std::io::BufWriter::new(file);
        fill(&mut writer).map_err(error)?;
        let file = writer.into_inner().map_err(|e| error(e.into_error()))?;
        file.sync_all().map_err(error)
    }

    /// Takes a file another writer already made as `temporary`, to be renamed to `path`
    /// with the others (and removed with them on an error).
    pub fn adopt(&mut self, temporary: PathBuf, path: PathBuf) {
        self.files.push((temporary, path));
    }

    /// Removes `path`, if it exists, when the files are committed (and not otherwise).
    pub fn remove_on_commit(&mut self, path: PathBuf) {
        self.removals.push(path);
    }

    /// Renames every file into place, then removes the files marked for removal.
    pub fn commit(mut self) -> Result<(), CliError> {
        for (temp, path) in std::mem::take(&mut self.files) {
            if let Err(error) = std::fs::rename(&temp, &path) {
                let _ = std::fs::remove_file(&temp);
                return Err(CliError::Write {
                    path: path.display().to_string(),
                    error,
                });
            }
        }
        for path in std::mem::take(&mut self.removals) {
            match std::fs::remove_file(&path) {
                Err(error) if error.kind() != std::io::ErrorKind::NotFound => {
                    return Err(CliError::Write {
                        path: path.display().to_string(),
                        error,
                    });
                }
                _ => {}
            }
        }
        Ok(())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        for (temp, _) in &self.files {
            let _ = std::fs::remove_file(temp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let dir =
            std::env::temp_dir().join(format!("outliner-atomic-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        dir
    }

    #[test]
    fn all_or_nothing() {
        let dir = scratch("all");
        let (a, b) = (dir.join("a.txt"), dir.join("b.txt"));
        std::fs::write(&a, "old").unwrap();
        {
            let mut staged = Staged::default();
            staged.write(&a, |w| w.write_all(b"new")).unwrap();
            let err = staged.write(&b, |_| Err(std::io::Error::other("disk full")));
            assert!(err.is_err());
        } // dropped uncommitted
        assert_eq!(std::fs::read_to_string(&a).unwrap(), "old");
        assert!(!b.exists());
        assert_eq!(
            std::fs::read_dir(&dir).unwrap().count(),
            1,
            "temporary files left"
        );
        let mut staged = Staged::default();
        staged.write(&a, |w| w.write_all(b"new")).unwrap();
        staged.write(&b, |w| w.write_all(b"too")).unwrap();
        staged.commit().unwrap();
        assert_eq!(std::fs::read_to_string(&a).unwrap(), "new");
        assert_eq!(std::fs::read_to_string(&b).unwrap(), "too");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
    }

    #[cfg(unix)]
    #[test]
    fn an_output_that_is_the_input_is_refused_however_spelled() {
        let dir = scratch("same");
        let input = dir.join("p.txt");
        std::fs::write(&input, "0 0\n").unwrap();
        std::fs::hard_link(&input, dir.join("hard.txt")).unwrap();
        std::os::unix::fs::symlink(&input, dir.join("soft.txt")).unwrap();
        std::fs::create_dir(dir.join("sub")).unwrap();
        for output in [
            input.clone(),
            dir.join("./p.txt"),
            dir.join("sub/../p.txt"),
            dir.join("hard.txt"),
            dir.join("soft.txt"),
        ] {
            let err = check_outputs(&[&input], &[&output]).unwrap_err();
            assert!(
                err.to_string().contains("is the input"),
                "{output:?}: {err}"
            );
        }
        let fresh = dir.join("q.json");
        assert!(check_outputs(&[&input], &[&fresh]).is_ok());
        let err = check_outputs(&[&input], &[&fresh, &dir.join("./q.json")]).unwrap_err();
        assert!(
            err.to_string().contains("the same file as the output"),
            "{err}"
        );
        let err = check_outputs(&[&input], &[&dir.join("none/q.json")]).unwrap_err();
        assert!(err.to_string().contains("does not exist"), "{err}");
        assert!(check_outputs(&[Path::new("-")], &[Path::new("-")]).is_ok());
    }
}
