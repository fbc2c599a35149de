//! Batch mode: many inputs (files, or the input files of a folder) into an output folder,
//! each run through the one pipeline on its own, in parallel.
//!
//! `outliner alpha --radius 5 a.csv b.geojson tiles/ --output-dir out -o {stem}.geojson`
//! writes `out/a.geojson`, `out/b.geojson` and one file per input of `tiles/`. Every
//! `-o` is a file name in the output folder in which `{stem}` stands for the input's name
//! without its extension. Each input is a run of its own: its files are those a run on it
//! alone writes, all or none. A failing input does not stop the others: every input gets
//! one line (`a.csv: out/a.geojson` on standard output, or its error on standard error),
//! and the run fails, naming the inputs that failed, if any did.

use super::RunArgs;
use super::atomic::check_outputs;
use super::error::CliError;
use super::pipeline::{Method, run as run_one};
use super::progress;
use outliner::io::echo::terminal_line;
use rayon::prelude::*;
use std::collections::HashMap;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The extensions a folder's files are taken by (the readable input formats); other
/// files there (a shapefile's .dbf and .shx, notes) are left alone.
const INPUT_EXTENSIONS: [&str; 18] = [
    "txt", "csv", "xyz", "pts", "p2d", "geojson", "json", "wkt", "obj", "gltf", "glb", "png",
    "jpg", "jpeg", "las", "laz", "shp", "fgb",
];

/// What `{stem}` stands for in an output name.
const STEM: &str = "{stem}";

/// Whether `args` asks for batch mode: several inputs, a folder, or an output folder.
pub fn is_batch(args: &RunArgs) -> bool {
    args.output_dir.is_some() || !args.more_inputs.is_empty() || args.input.is_dir()
}

/// One input of a batch and the files it writes.
struct Job {
    input: PathBuf,
    outputs: Vec<PathBuf>,
}

/// Runs `method` on every input of `args` into `--output-dir`.
pub fn run(method: &dyn Method, args: &RunArgs, quiet: bool) -> Result<(), CliError> {
    let Some(dir) = &args.output_dir else {
        return Err(CliError::Usage(
            "several inputs or a folder need --output-dir DIR, with -o names such as \
             {stem}.geojson"
                .into(),
        ));
    };
    if args.json {
        return Err(CliError::Usage(
            "--json prints one result; in batch mode write -o {stem}.json instead".into(),
        ));
    }
    if args.output.is_empty() {
        return Err(CliError::Usage(
            "batch mode needs -o names with {stem}, such as -o {stem}.geojson".into(),
        ));
    }
    if let Some(name) = args
        .output
        .iter()
        .find(|o| !o.to_string_lossy().contains(STEM))
    {
        return Err(CliError::Usage(format!(
            "-o {}: in batch mode every output name holds {STEM} (the input's name), so that \
             inputs do not overwrite each other's files",
            name.display()
        )));
    }
    let jobs: Vec<Job> = inputs(args)?
        .into_iter()
        .map(|input| Job {
            outputs: outputs(args, dir, &input),
            input,
        })
        .collect();
    check_unique(&jobs)?;
    std::fs::create_dir_all(dir).map_err(|error| CliError::Write {
        path: dir.display().to_string(),
        error,
    })?;
    let all_inputs: Vec<&Path> = jobs.iter().map(|j| j.input.as_path()).collect();
    let all_outputs: Vec<&Path> = jobs
        .iter()
        .flat_map(|j| &j.outputs)
        .map(PathBuf::as_path)
        .collect();
    check_outputs(&all_inputs, &all_outputs)?;
    // Two inputs at once would draw their progress lines over each other.
    progress::hide_stages();
    let results: Vec<Result<(), CliError>> = jobs
        .par_iter()
        .map(|job| {
            let one = RunArgs {
                input: job.input.clone(),
                output: job.outputs.clone(),
                more_inputs: Vec::new(),
                output_dir: None,
                ..args.clone()
            };
            run_one(method, &one, true)
        })
        .collect();
    let mut failed = Vec::new();
    let mut stdout = std::io::stdout().lock();
    for (job, result) in jobs.iter().zip(results) {
        let input = job.input.display().to_string();
        match result {
            Ok(()) if quiet => {}
            Ok(()) => {
                let written: Vec<String> = job
                    .outputs
                    .iter()
                    .map(|o| o.display().to_string())
                    .collect();
                writeln!(stdout, "{input}: {}", written.join(", ")).map_err(CliError::stdout)?;
            }
            Err(error) => {
                eprintln!(
                    "outliner: error: {}",
                    terminal_line(&naming(&input, &error))
                );
                failed.push(input);
            }
        }
    }
    stdout.flush().map_err(CliError::stdout)?;
    if !failed.is_empty() {
        return Err(CliError::Batch {
            inputs: jobs.len(),
            failed,
        });
    }
    Ok(())
}

/// An input's error as its line shows it: starting with the input's name (most errors
/// name it already; a usage error about an option may not).
fn naming(input: &str, error: &CliError) -> String {
    let message = error.to_string();
    if message.starts_with(input) {
        message
    } else {
        format!("{input}: {message}")
    }
}

/// The inputs: the files given, and the input files of each folder given (by extension,
/// in name order), never standard input.
fn inputs(args: &RunArgs) -> Result<Vec<PathBuf>, CliError> {
    let mut inputs = Vec::new();
    for given in std::iter::once(&args.input).chain(&args.more_inputs) {
        if given.as_os_str() == "-" {
            return Err(CliError::Usage(
                "standard input (-) cannot be an input of a batch".into(),
            ));
        }
        if !given.is_dir() {
            inputs.push(given.clone());
            continue;
        }
        let unreadable = |error| CliError::ReadFile {
            path: given.display().to_string(),
            error,
        };
        let mut found = Vec::new();
        for entry in std::fs::read_dir(given).map_err(unreadable)? {
            let path = entry.map_err(unreadable)?.path();
            let ext = path
                .extension()
                .map(|e| e.to_string_lossy().to_ascii_lowercase())
                .unwrap_or_default();
            if path.is_file() && INPUT_EXTENSIONS.contains(&ext.as_str()) {
                found.push(path);
            }
        }
        if found.is_empty() {
            return Err(CliError::Usage(format!(
                "{}: no input files in this folder (taken by extension: .{})",
                given.display(),
                INPUT_EXTENSIONS.join(" .")
            )));
        }
        found.sort();
        inputs.extend(found);
    }
    Ok(inputs)
}

/// The output files of `input`: each `-o` name with `{stem}` replaced, in `dir`.
fn outputs(args: &RunArgs, dir: &Path, input: &Path) -> Vec<PathBuf> {
    let stem = input
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_default();
    args.output
        .iter()
        .map(|name| dir.join(name.to_string_lossy().replace(STEM, &stem)))
        .collect()
}

/// Refuses two inputs that would write the same file (`a.csv` and `a.geojson` with
/// `{stem}.json`, or one file given twice), before any work.
fn check_unique(jobs: &[Job]) -> Result<(), CliError> {
    let mut seen: HashMap<&Path, &Path> = HashMap::new();
    for job in jobs {
        for output in &job.outputs {
            if let Some(first) = seen.insert(output, &job.input) {
                return Err(CliError::Usage(format!(
                    "{} and {} would both write {}; rename one or run them apart",
                    first.display(),
                    job.input.display(),
                    output.display()
                )));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_inputs_with_one_stem_are_refused() {
        let job = |input: &str| Job {
            input: input.into(),
            outputs: vec!["out/a.json".into()],
        };
        let error = check_unique(&[job("a.csv"), job("b/a.geojson")])
            .unwrap_err()
            .to_string();
        assert!(
            error.contains("a.csv and b/a.geojson would both write out/a.json"),
            "{error}"
        );
        assert!(check_unique(&[job("a.csv")]).is_ok());
    }

    #[test]
    fn an_error_line_starts_with_its_input() {
        let usage = CliError::Usage("--class applies to LAS/LAZ inputs".into());
        assert_eq!(
            naming("in/a.csv", &usage),
            "in/a.csv: --class applies to LAS/LAZ inputs"
        );
        let named = CliError::Usage("in/a.csv:2: not numbers".into());
        assert_eq!(naming("in/a.csv", &named), "in/a.csv:2: not numbers");
    }
}
