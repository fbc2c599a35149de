//! The fuzz targets: each reader (through the same entry point as the command line) and
//! every method on a small point set decoded from the bytes. Shared by the fuzzing loop
//! (`examples/fuzz.rs`) and the regression test over the kept corpus and crashes
//! (`tests/fuzz_corpus.rs`). A target returns normally on any input (errors are fine);
//! a panic is a finding.

use outliner::delaunay::Triangulation;
use outliner::io::budget::PointBudget;
use outliner::io::input::{self, InputFormat, InputOptions};
use outliner::io::raster::{Foreground, ImageOptions, PixelMode, Threshold};
use outliner::reconstruct::alpha::{AlphaFiltration, AlphaOptions};
use outliner::reconstruct::{chi, curve};
use outliner::synth::sample::{CurveSampling, sample_curves};

/// The targets, by name: the folder of each one's corpus.
pub const TARGETS: &[&str] = &[
    "text",
    "geojson",
    "wkt",
    "obj",
    "gltf",
    "image",
    "las",
    "shapefile",
    "svg",
    "methods",
];

/// A budget small enough that no input takes more than a moment.
const BUDGET: u64 = 200_000;

/// Runs target `name` on `bytes`.
pub fn run(name: &str, bytes: &[u8]) {
    match name {
        "svg" => svg(bytes),
        "methods" => methods(&points_of(bytes)),
        format => read(format, bytes),
    }
}

fn read(format: &str, bytes: &[u8]) {
    let format: InputFormat = match format {
        "image" => InputFormat::Image,
        other => other.parse().expect("a target names a format"),
    };
    let options = options_for(format, bytes);
    let name = format!("fuzz.{}", format.name());
    // No folder: a glTF file's external buffers are refused, so nothing is read from disk.
    if let Ok(read) = input::read_bytes(bytes, &name, None, format, &options)
        && read.points.len() <= 2_000
    {
        methods(&read.points);
    }
}

/// The reading options, varied by a hash of the input (so that a kept input replays the
/// same way): image pixel modes, foregrounds and thresholds; mesh planes and cuts.
fn options_for(format: InputFormat, bytes: &[u8]) -> InputOptions {
    let hash = bytes.iter().fold(0x811c_9dc5u32, |h, &b| {
        (h ^ u32::from(b)).wrapping_mul(0x0100_0193)
    });
    let pick = |shift: u32, n: u32| ((hash >> shift) % n) as usize;
    let mut options = InputOptions::default()
        .with_format(format)
        .with_budget(PointBudget::new(BUDGET));
    if format == InputFormat::Image {
        let pixels = [
            PixelMode::Outline,
            PixelMode::Boundary,
            PixelMode::Fill,
            PixelMode::Blobs,
        ][pick(0, 4)];
        let foreground = [Foreground::Auto, Foreground::Bright, Foreground::Dark][pick(2, 3)];
        let threshold = [
            Threshold::Otsu,
            Threshold::Value(0.0),
            Threshold::Value(128.0),
        ][pick(4, 3)];
        let image = ImageOptions::default()
            .with_pixels(pixels)
            .with_foreground(foreground)
            .with_threshold(threshold)
            .with_stride(1 + pick(6, 3));
        options = options.with_image(image);
    }
    if format.is_mesh() {
        match pick(8, 4) {
            0 => options = options.with_plane("xz".parse().expect("a plane")),
            1 => options = options.with_slice("y=1".parse().expect("a cut")),
            2 => {
                options = options
                    .with_slice("z=0.5".parse().expect("a cut"))
                    .with_spacing([1e-9, 0.1, 1e300][pick(10, 3)])
            }
            _ => {}
        }
    }
    options
}

fn svg(bytes: &[u8]) {
    let text = String::from_utf8_lossy(bytes);
    if let Ok(shape) = outliner::synth::svg::shape_from_svg("fuzz.svg", &text) {
        let _ = sample_curves(&shape, &CurveSampling::count(40).noise(0.01).outliers(0.1));
        let _ = outliner::synth::sample::sample_region(&shape, 20, 0);
    }
}

/// A small, degenerate point set from bytes: each pair of bytes picks a coordinate from a
/// table of awkward values (zero, signs, tiny and huge magnitudes, grid steps, repeats), so
/// collinear, cocircular, duplicate and extreme inputs come up often.
pub fn points_of(bytes: &[u8]) -> Vec<[f64; 2]> {
    const VALUES: [f64; 16] = [
        0.0,
        1.0,
        -1.0,
        2.0,
        0.5,
        3.0,
        1e-300,
        -1e-300,
        1e300,
        1e-8,
        1.0 + f64::EPSILON,
        7.0,
        -0.0,
        4.0,
        0.1,
        1e15,
    ];
    bytes
        .chunks_exact(2)
        .take(64)
        .map(|c| {
            let pick = |b: u8| VALUES[usize::from(b & 15)] * f64::from((b >> 4) + 1);
            [pick(c[0]), pick(c[1])]
        })
        .collect()
}

/// Every method on `points`; their self-checks must hold whenever they succeed.
pub fn methods(points: &[[f64; 2]]) {
    let Ok(t) = Triangulation::new(points) else {
        return;
    };
    t.validate()
        .unwrap_or_else(|e| panic!("invalid triangulation of {points:?}: {e}"));
    let alpha = AlphaFiltration::new(&t);
    if let Ok(radius) = alpha.optimal_radius(1) {
        let _ = alpha.shape(radius, &AlphaOptions::default());
    }
    let _ = chi::chi_shape(&t, &chi::ChiOptions::default());
    let _ = chi::chi_shape(&t, &chi::ChiOptions::default().allow_holes(true));
    for method in curve::Method::ALL {
        let _ = curve::reconstruct(&t, method);
    }
    let voronoi = t.voronoi();
    if let Some(bounds) = outliner::geometry::BoundingBox::of(points) {
        for site in 0..points.len() {
            let cell = voronoi.clipped_cell(outliner::delaunay::VertexId::from_index(site), bounds);
            assert!(
                cell.iter().flatten().all(|c| c.is_finite()),
                "a Voronoi cell of {points:?} is not finite: {cell:?}"
            );
        }
    }
}
