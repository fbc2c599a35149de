//! Scale invariance: every method gives the same result on a point set scaled by 2^k, for k
//! from the subnormals (2⁻¹⁰⁶⁰) to the top of the doubles (2¹⁰⁰⁰), as at k = 0: the same
//! indices, edges, rings and curves; lengths (α's radius, χ's length, Voronoi vertices,
//! denoised points) scaled with it; the optimal α the same critical value (so the same
//! shape, its radius scaled). Squared radii and lengths of coordinates near 2⁹⁹⁶ overflow to
//! infinity and near 2⁻¹⁰⁰⁰ underflow to zero, which gave the convex hull for α and χ.
//!
//! Every coordinate is an integer below 2¹³ times 2^k, so the scaled sets are exact (at
//! 2⁻¹⁰⁶⁰ too, where the doubles are subnormal with 14 bits to spare).
#![cfg(all(feature = "cli", unix))]

#[path = "support/run.rs"]
mod run;

use serde_json::Value;

const SCALES: [i32; 8] = [-1060, -1000, -500, 0, 500, 900, 996, 1000];

/// `x · 2^k`, exactly (in two steps, so that every factor is a double).
fn times(x: f64, k: i32) -> f64 {
    x * 2f64.powi(k / 2) * 2f64.powi(k - k / 2)
}

/// A deterministic generator of integers in `0..bound`.
fn integers(seed: u64) -> impl FnMut(u64) -> f64 {
    let mut state = seed;
    move |bound| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state % bound) as f64
    }
}

/// Three sets of integer points: a three-petalled rose with jitter (α and χ carve it), an
/// annulus of scattered points (holes), and curve samples (a closed ellipse and an open
/// spiral) for the curve methods.
fn sets() -> Vec<(&'static str, Vec<[f64; 2]>)> {
    let rose = (0..60)
        .map(|i| {
            let t = i as f64 / 60.0 * std::f64::consts::TAU;
            let r = 3000.0 * (3.0 * t).cos();
            [
                (r * t.cos()).round() + (i % 7) as f64 * 13.0,
                (r * t.sin()).round() + (i % 5) as f64 * 11.0,
            ]
        })
        .collect();
    let mut next = integers(0x2545_f491_4f6c_dd1d);
    let mut annulus = Vec::new();
    while annulus.len() < 120 {
        let (x, y) = (next(8001) - 4000.0, next(8001) - 4000.0);
        let r2 = x * x + y * y;
        if (2000.0f64.powi(2)..=4000.0f64.powi(2)).contains(&r2) {
            annulus.push([x, y]);
        }
    }
    let mut curves: Vec<[f64; 2]> = (0..48)
        .map(|i| {
            let t = i as f64 / 48.0 * std::f64::consts::TAU;
            [(2000.0 * t.cos()).round(), (1200.0 * t.sin()).round()]
        })
        .collect();
    curves.extend((0..30).map(|i| {
        let t = 0.5 + i as f64 * 0.25;
        [
            (5000.0 + 300.0 * t * t.cos()).round(),
            (300.0 * t * t.sin()).round(),
        ]
    }));
    vec![("rose", rose), ("annulus", annulus), ("curves", curves)]
}

/// Each command with its arguments; `{r}` is a length at k = 0, replaced by its value
/// scaled by 2^k.
const COMMANDS: &[&[&str]] = &[
    &["delaunay"],
    &["voronoi"],
    &["hull"],
    &["alpha", "--optimal"],
    &["alpha", "--optimal", "--components", "3"],
    &["alpha", "--radius", "{700}"],
    &["alpha", "--radius", "{700}", "--mode", "general"],
    &["alpha", "--alpha-sq", "{{490000}}"],
    &["chi"],
    &["chi", "--ratio", "0.3"],
    &["chi", "--length", "{900}"],
    &["chi", "--grid-factor", "1.5"],
    &["chi", "--ratio", "0.1", "--allow-holes"],
    &["chi", "--target-vertices", "20"],
    &["crust"],
    &["nn-crust"],
    &["nn-crust", "--open-ends"],
    &["hnn-crust"],
    &["hnn-crust", "--open-ends"],
    &["strokes"],
    &["curve"],
    &["fit"],
];

/// The arguments at scale `k`: `{x}` becomes `x · 2^k`, `{{x}}` (a squared length)
/// `x · 2^(2k)`.
fn arguments(command: &[&str], k: i32) -> Vec<String> {
    command
        .iter()
        .map(|a| {
            if let Some(inner) = a.strip_prefix("{{").and_then(|a| a.strip_suffix("}}")) {
                format!("{:?}", times(times(inner.parse().unwrap(), k), k))
            } else if let Some(inner) = a.strip_prefix('{').and_then(|a| a.strip_suffix('}')) {
                format!("{:?}", times(inner.parse().unwrap(), k))
            } else {
                a.to_string()
            }
        })
        .collect()
}

/// How the value at `path` scales with the points: 1 for a length, 2 for a squared
/// length, 0 for what does not scale (indices, counts, ratios).
fn power(path: &[String]) -> i32 {
    let p: Vec<&str> = path.iter().map(String::as_str).collect();
    match p.as_slice() {
        ["vertices", ..]
        | ["cells", _, "vertices" | "rays", ..]
        | ["denoised", _, "point", ..]
        | ["parameters", "radius" | "length" | "grid_length"] => 1,
        ["parameters", "alpha_sq"] => 2,
        _ => 0,
    }
}

/// The index lists of a result in an order that depends on the point set only (the order
/// of triangles and edges follows the insertion order, which the scale may change): each
/// triangle and closed ring from its smallest index, edges sorted within and among
/// themselves, holes and polygons sorted; Voronoi cells with their vertices' coordinates
/// instead of the vertices' numbers, from the smallest, and the vertices sorted.
fn canonical(mut json: Value) -> Value {
    let ids = |v: &Value| -> Vec<u64> {
        v.as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_u64().unwrap())
            .collect()
    };
    let from_smallest = |mut ring: Vec<u64>| {
        if let Some(k) = (0..ring.len()).min_by_key(|&k| ring[k]) {
            ring.rotate_left(k);
        }
        ring
    };
    if let Some(list) = json["triangles"].as_array() {
        let mut list: Vec<Vec<u64>> = list.iter().map(|t| from_smallest(ids(t))).collect();
        list.sort();
        json["triangles"] = serde_json::json!(list);
    }
    if let Some(list) = json["edges"].as_array() {
        let mut list: Vec<Vec<u64>> = list
            .iter()
            .map(|e| {
                let mut e = ids(e);
                e.sort();
                e
            })
            .collect();
        list.sort();
        json["edges"] = serde_json::json!(list);
    }
    if json["hull"].is_array() {
        json["hull"] = serde_json::json!(from_smallest(ids(&json["hull"])));
    }
    if let Some(list) = json["polygons"].as_array() {
        let mut list: Vec<(Vec<u64>, Vec<Vec<u64>>)> = list
            .iter()
            .map(|p| {
                let mut holes: Vec<Vec<u64>> = p["holes"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|h| from_smallest(ids(h)))
                    .collect();
                holes.sort();
                (from_smallest(ids(&p["exterior"])), holes)
            })
            .collect();
        list.sort();
        json["polygons"] = list
            .into_iter()
            .map(|(exterior, holes)| serde_json::json!({"exterior": exterior, "holes": holes}))
            .collect();
    }
    if let Some(list) = json["curves"].as_array() {
        let mut list: Vec<(bool, Vec<u64>)> = list
            .iter()
            .map(|c| {
                let closed = c["closed"] == true;
                let vertices = ids(&c["vertices"]);
                (
                    closed,
                    if closed {
                        from_smallest(vertices)
                    } else {
                        vertices
                    },
                )
            })
            .collect();
        list.sort();
        json["curves"] = list
            .into_iter()
            .map(|(closed, v)| serde_json::json!({"closed": closed, "vertices": v}))
            .collect();
    }
    if let (Some(vertices), Some(cells)) = (json["vertices"].as_array(), json["cells"].as_array()) {
        let xy = |v: &Value| -> [f64; 2] { [v[0].as_f64().unwrap(), v[1].as_f64().unwrap()] };
        let cells: Vec<Value> = cells
            .iter()
            .map(|cell| {
                let mut ring: Vec<[f64; 2]> = ids(&cell["vertices"])
                    .iter()
                    .map(|&i| xy(&vertices[i as usize]))
                    .collect();
                if let Some(k) =
                    (0..ring.len()).min_by(|&a, &b| ring[a].partial_cmp(&ring[b]).unwrap())
                {
                    ring.rotate_left(k);
                }
                let mut cell = cell.clone();
                cell["vertices"] = serde_json::json!(ring);
                cell
            })
            .collect();
        let mut sorted: Vec<[f64; 2]> = vertices.iter().map(xy).collect();
        sorted.sort_by(|a, b| a.partial_cmp(b).unwrap());
        json["cells"] = Value::Array(cells);
        json["vertices"] = serde_json::json!(sorted);
    }
    json
}

/// Compares the result at scale `k` with the one at 0: equal, lengths scaled by 2^k (to
/// rounding, which only the subnormals show), the running times and measures left out.
fn compare(path: &mut Vec<String>, want: &Value, got: &Value, k: i32, out: &mut Vec<String>) {
    if out.len() > 5 {
        return;
    }
    let here = path.join(".");
    match (want, got) {
        (Value::Object(a), Value::Object(b)) => {
            let keys: std::collections::BTreeSet<&String> = a.keys().chain(b.keys()).collect();
            for key in keys {
                if path.is_empty() && key == "stats" {
                    continue;
                }
                path.push(key.clone());
                let missing = Value::Null;
                let (x, y) = (
                    a.get(key).unwrap_or(&missing),
                    b.get(key).unwrap_or(&missing),
                );
                compare(path, x, y, k, out);
                path.pop();
            }
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => {
            for (i, (x, y)) in a.iter().zip(b).enumerate() {
                path.push(i.to_string());
                compare(path, x, y, k, out);
                path.pop();
            }
        }
        (Value::Number(a), Value::Number(b)) if power(path) > 0 => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            let p = power(path);
            let scaled = times(a, p * k);
            if (b - scaled).abs() > 1e-12 * scaled.abs() + 2f64.powi(-1070) {
                out.push(format!("{here}: {b:e}, not {a:e} · 2^{}", p * k));
            }
        }
        _ if want == got => {}
        (Value::Array(a), Value::Array(b)) => {
            out.push(format!("{here}: {} entries, not {}", b.len(), a.len()))
        }
        _ => out.push(format!("{here}: {got}, not {want}")),
    }
}

/// Voronoi vertices near 2⁻¹⁰⁶⁰ are subnormal, rounded to a few bits (so their order is
/// not that at scale 1): there the cells are compared by their sizes.
fn cell_sizes(mut json: Value) -> Value {
    for cell in json["cells"].as_array_mut().into_iter().flatten() {
        cell["vertex_count"] = cell["vertices"].as_array().map_or(0, Vec::len).into();
        cell["vertices"] = Value::Null;
        cell["rays"] = Value::Null;
    }
    json["vertex_count"] = json["vertices"].as_array().map_or(0, Vec::len).into();
    json["vertices"] = Value::Null;
    json
}

/// The result's parts that do not depend on the scale, and its lengths.
fn result(dir: &std::path::Path, args: &[String]) -> Result<Value, String> {
    let mut args: Vec<&str> = args.iter().map(String::as_str).collect();
    args.extend(["p.txt", "--json"]);
    let out = run::run_in(dir, &args);
    if !out.status.success() {
        return Err(String::from_utf8_lossy(&out.stderr).trim().to_owned());
    }
    let mut json = canonical(serde_json::from_slice(&out.stdout).map_err(|e| e.to_string())?);
    // The counts in the stats do not depend on the scale; its measures do.
    let stats = json["stats"].clone();
    for key in ["components", "holes", "branch_vertices"] {
        json[format!("stats_{key}")] = stats[key].clone();
    }
    Ok(json)
}

#[test]
fn every_method_gives_the_same_result_at_every_scale() {
    let mut failures = Vec::new();
    let mut runs = 0;
    for (name, points) in sets() {
        let dir = run::scratch(&format!("scale-{name}"));
        for command in COMMANDS {
            let write = |k: i32| {
                let text: String = points
                    .iter()
                    .map(|p| format!("{:?} {:?}\n", times(p[0], k), times(p[1], k)))
                    .collect();
                std::fs::write(dir.join("p.txt"), text).unwrap();
            };
            write(0);
            let base = match result(&dir, &arguments(command, 0)) {
                Ok(base) => base,
                Err(e) => {
                    failures.push(format!("{name} {command:?} at 0: {e}"));
                    continue;
                }
            };
            // The largest Voronoi vertex: scaled beyond the doubles, it is a clear error.
            let largest = base["vertices"]
                .as_array()
                .into_iter()
                .flatten()
                .flat_map(|v| {
                    v.as_array()
                        .unwrap()
                        .iter()
                        .map(|x| x.as_f64().unwrap().abs())
                })
                .fold(0.0, f64::max);
            for k in SCALES.into_iter().filter(|&k| k != 0) {
                let args = arguments(command, k);
                // A squared length beyond the doubles cannot be given.
                let at_one = arguments(command, 0);
                let given = |(a, b): (&String, &String)| match (a.parse::<f64>(), b.parse::<f64>())
                {
                    (Ok(x), Ok(y)) => x == y || x.is_normal(),
                    _ => true,
                };
                if !args.iter().zip(&at_one).all(given) {
                    continue;
                }
                write(k);
                runs += 1;
                match result(&dir, &args) {
                    Ok(got) => {
                        let mut problems = Vec::new();
                        let (want, got) = if command[0] == "voronoi" && k < -1000 {
                            (cell_sizes(base.clone()), cell_sizes(got))
                        } else {
                            (base.clone(), got)
                        };
                        compare(&mut Vec::new(), &want, &got, k, &mut problems);
                        if !problems.is_empty() {
                            failures
                                .push(format!("{name} {args:?} at 2^{k}: {}", problems.join("; ")));
                        }
                    }
                    Err(e) if times(largest, k).is_infinite() && e.contains("doubles") => {}
                    Err(e) => failures.push(format!("{name} {args:?} at 2^{k}: {e}")),
                }
            }
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {runs} runs differ from the same set at scale 1:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
