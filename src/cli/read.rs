//! Reading a command's input points, with the input options that apply to its format.

use super::error::CliError;
use super::progress;
use super::{InputFormat, RunArgs};
use outliner::io::budget::PointBudget;
use outliner::io::input::{InputError, InputFormat as Format, InputOptions, InputPoints};
use outliner::io::raster::{Foreground, ImageOptions, PixelMode};
use outliner::io::source::Source;
use outliner::io::text::{self, TextError};

/// The input as error messages and reports name it: its path, or `<stdin>` for `-`.
pub fn input_name(args: &RunArgs) -> String {
    if args.input.as_os_str() == "-" {
        text::STDIN_NAME.to_owned()
    } else {
        args.input.display().to_string()
    }
}

/// The input's format as `--format` or the extension names it, before anything is read
/// (standard input: text); for checks a command makes on its options up front.
pub fn input_format(args: &RunArgs) -> Format {
    match given_format(args) {
        Some(format) => format,
        None if args.input.as_os_str() == "-" => Format::Text,
        None => Format::from_path(&args.input),
    }
}

/// The format `--format` names, if it names one.
fn given_format(args: &RunArgs) -> Option<Format> {
    Some(match args.format? {
        InputFormat::Text => Format::Text,
        InputFormat::Geojson => Format::GeoJson,
        InputFormat::Obj => Format::Obj,
        InputFormat::Gltf => Format::Gltf,
        InputFormat::Image => Format::Image,
        InputFormat::Wkt => Format::Wkt,
        InputFormat::Las => Format::Las,
        InputFormat::Shapefile => Format::Shapefile,
        InputFormat::Flatgeobuf => Format::FlatGeobuf,
    })
}

/// Reads the points of `args.input` (`-` is standard input) in the format `--format`
/// names, or the one its content shows ([`Source::format`]), with the input options
/// of `args`; an image gives `pixels` unless `--pixels` says otherwise. Returns the points
/// with the format. An option that does not apply to the input's format is an error.
pub fn read_input(args: &RunArgs, pixels: PixelMode) -> Result<(InputPoints, Format), CliError> {
    let path = args.input.as_path();
    let _stage = progress::stage(format!("reading {}", path.display()));
    let stdin = path.as_os_str() == "-";
    let shown = if stdin {
        text::STDIN_NAME.to_owned()
    } else {
        path.display().to_string()
    };
    let budget = args
        .max_points
        .map_or_else(PointBudget::default, PointBudget::new);
    let mut source = if stdin {
        Source::stdin(budget)
    } else {
        Source::open(path, budget)
    }?;
    let format = match given_format(args) {
        Some(format) => format,
        None => match source.format() {
            // Nothing to tell a format by: with --allow-empty, no points of text.
            Err(_) if args.allow_empty && source.is_blank() => Format::Text,
            format => format?,
        },
    };
    let mesh_options = [
        ("--plane", args.plane.is_some()),
        ("--slice", args.slice.is_some()),
        ("--slice-spacing", args.slice_spacing.is_some()),
    ];
    let image_options = [
        ("--threshold", args.threshold.is_some()),
        ("--invert", args.invert),
        ("--foreground", args.foreground.is_some()),
        ("--pixels", args.pixels.is_some()),
        ("--stride", args.stride.is_some()),
        ("--smooth", args.smooth.is_some()),
    ];
    let misplaced = |options: &[(&str, bool)], applies: &str| {
        options.iter().find(|(_, given)| *given).map(|(name, _)| {
            CliError::Usage(format!(
                "{shown}: {name} applies to {applies}, not to {} input",
                format.name()
            ))
        })
    };
    if !format.is_mesh()
        && let Some(error) = misplaced(&mesh_options, "mesh inputs (.obj .gltf .glb)")
    {
        return Err(error);
    }
    if format != Format::Image
        && let Some(error) = misplaced(&image_options, "image inputs (.png .jpg)")
    {
        return Err(error);
    }
    if format != Format::Las
        && let Some(error) = misplaced(&[("--class", args.classes.is_some())], "LAS/LAZ inputs")
    {
        return Err(error);
    }
    let text_options = [("--x", args.x.is_some()), ("--y", args.y.is_some())];
    if format != Format::Text
        && let Some(error) = misplaced(&text_options, "text inputs (.txt .csv .xyz)")
    {
        return Err(error);
    }
    let pixels = args.pixels.unwrap_or(pixels);
    if args.stride.is_some() && pixels != PixelMode::Fill {
        return Err(CliError::Usage(format!(
            "{shown}: --stride applies to --pixels fill, not {pixels}"
        )));
    }
    if args.smooth.is_some() && pixels != PixelMode::Outline {
        return Err(CliError::Usage(format!(
            "{shown}: --smooth applies to --pixels outline, not {pixels}"
        )));
    }
    let mut image = ImageOptions::default()
        .with_smooth(args.smooth.unwrap_or(0))
        .with_threshold(args.threshold.unwrap_or_default())
        .with_foreground(if args.invert {
            Foreground::Dark
        } else {
            args.foreground.unwrap_or_default()
        })
        .with_pixels(pixels);
    if let Some(stride) = args.stride {
        image = image.with_stride(usize::try_from(stride).unwrap_or(usize::MAX));
    }
    let options = InputOptions {
        format: Some(format),
        plane: args.plane,
        slice: args.slice,
        spacing: args.slice_spacing,
        image,
        budget,
        classes: args.classes,
        allow_empty: args.allow_empty,
        columns: text::Columns {
            x: args.x.clone(),
            y: args.y.clone(),
            // A CSV column is read as an attribute only when it is grouped by.
            keep: args.group_by.iter().cloned().collect(),
        },
    };
    let read = source
        .read(format, &options)
        .map_err(|error| as_group_by_error(args, error))?;
    for warning in &read.warnings {
        progress::warn(&format!("{shown}: {warning}"));
    }
    Ok((read, format))
}

/// A text column that `--group-by` asks for and the input lacks, said as the error of
/// `--group-by` (as [`super::groups::split`] says it for the other formats).
fn as_group_by_error(args: &RunArgs, error: InputError) -> CliError {
    let Some(field) = &args.group_by else {
        return error.into();
    };
    match error {
        InputError::Text(TextError::NoColumn {
            input, line, names, ..
        }) => CliError::Usage(format!(
            "{input}:{line}: --group-by {field}: no such field (the header has {names})"
        )),
        InputError::Text(TextError::NoHeader { input, column }) if column == *field => {
            CliError::Usage(format!(
                "{input}: --group-by {field}: the input has no header line naming its columns, \
                 so no field to group by"
            ))
        }
        error => error.into(),
    }
}
